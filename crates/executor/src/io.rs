//! Saving and loading with burn's own format (burnpack, `save_file` / `load_file`).
//!
//! Layout of a saved executor directory:
//!
//! ```text
//! DIR/model.bpk             the whole pretraining model
//! DIR/model.json            its ExecutorModelConfig
//! DIR/processor/processor.bpk   the processor alone (what the agent loads)
//! DIR/processor/config.json     its ProcessorConfig
//! ```

use crate::model::{ExecutorModel, ExecutorModelConfig};
use crate::processor::{Processor, ProcessorConfig};
use crate::{ExecutorError, io_err};
use burn::config::Config;
use burn::module::Module;
use burn::tensor::Device;
use std::path::{Path, PathBuf};

/// File of the whole model inside a saved directory.
pub const MODEL_FILE: &str = "model.bpk";
/// Config of the whole model.
pub const MODEL_CONFIG_FILE: &str = "model.json";
/// Sub-directory holding the processor alone.
pub const PROCESSOR_DIR: &str = "processor";
/// File of the processor weights.
pub const PROCESSOR_FILE: &str = "processor.bpk";
/// Config of the processor (beside its weights).
pub const PROCESSOR_CONFIG_FILE: &str = "config.json";

fn record_err(path: &Path) -> impl FnOnce(burn::store::RecordError) -> ExecutorError + '_ {
    move |source| ExecutorError::Record {
        path: path.display().to_string(),
        source,
    }
}

fn read_config<C: Config>(path: &Path) -> Result<C, ExecutorError> {
    let text = std::fs::read_to_string(path).map_err(io_err("read", path))?;
    serde_json::from_str(&text).map_err(|source| ExecutorError::Json {
        path: path.display().to_string(),
        source,
    })
}

/// Saves a processor and its config into `dir` (created if missing).
pub fn save_processor(
    dir: &Path,
    processor: &Processor,
    config: &ProcessorConfig,
) -> Result<(), ExecutorError> {
    std::fs::create_dir_all(dir).map_err(io_err("create directory", dir))?;
    let cfg_path = dir.join(PROCESSOR_CONFIG_FILE);
    config.save(&cfg_path).map_err(io_err("write", &cfg_path))?;
    let w = dir.join(PROCESSOR_FILE);
    processor.clone().save_file(&w).map_err(record_err(&w))
}

/// Saves the whole pretraining model into `dir`, and its processor into
/// `dir/processor/` (created if missing).
pub fn save_model(
    dir: &Path,
    model: &ExecutorModel,
    config: &ExecutorModelConfig,
) -> Result<(), ExecutorError> {
    std::fs::create_dir_all(dir).map_err(io_err("create directory", dir))?;
    let cfg_path = dir.join(MODEL_CONFIG_FILE);
    config.save(&cfg_path).map_err(io_err("write", &cfg_path))?;
    let w = dir.join(MODEL_FILE);
    model.clone().save_file(&w).map_err(record_err(&w))?;
    save_processor(
        &dir.join(PROCESSOR_DIR),
        &model.processor,
        &config.processor,
    )
}

/// The processor directory: `dir` itself if it holds a processor, else `dir/processor`.
fn processor_dir(dir: &Path) -> PathBuf {
    if dir.join(PROCESSOR_FILE).exists() {
        dir.to_path_buf()
    } else {
        dir.join(PROCESSOR_DIR)
    }
}

/// Whether `dir` holds a processor that [`load_processor`] can load (a processor
/// directory, or a pretraining run directory with one in `processor/`).
pub fn has_processor(dir: &Path) -> bool {
    processor_dir(dir).join(PROCESSOR_FILE).exists()
}

/// Loads a pretrained processor for the agent: `dir` is a processor directory
/// (`processor.bpk` + `config.json`) or a pretraining run directory containing one in
/// `processor/`.
pub fn load_processor(
    dir: &Path,
    device: &Device,
) -> Result<(Processor, ProcessorConfig), ExecutorError> {
    let pdir = processor_dir(dir);
    let w = pdir.join(PROCESSOR_FILE);
    if !w.exists() {
        return Err(ExecutorError::Missing {
            path: w.display().to_string(),
            what: "processor weights (run `cargo xtask pretrain-executor` first)",
        });
    }
    let config: ProcessorConfig = read_config(&pdir.join(PROCESSOR_CONFIG_FILE))?;
    let processor = config
        .init(device)
        .try_load_file(&w)
        .map_err(record_err(&w))?;
    Ok((processor, config))
}

/// Loads the whole pretraining model saved by [`save_model`].
pub fn load_model(
    dir: &Path,
    device: &Device,
) -> Result<(ExecutorModel, ExecutorModelConfig), ExecutorError> {
    let w = dir.join(MODEL_FILE);
    if !w.exists() {
        return Err(ExecutorError::Missing {
            path: w.display().to_string(),
            what: "executor model weights",
        });
    }
    let config: ExecutorModelConfig = read_config(&dir.join(MODEL_CONFIG_FILE))?;
    let model = config
        .init(device)
        .try_load_file(&w)
        .map_err(record_err(&w))?;
    Ok((model, config))
}
