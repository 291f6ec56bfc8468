//! A pretraining run written to a directory: what `cargo xtask pretrain-executor` does,
//! and what the trainer does when an XLVIN agent finds no pretrained executor.
//!
//! Layout of `DIR` (written in this order):
//!
//! | file | content |
//! |---|---|
//! | `config.json` | the caller's description of the run, with the [`PretrainConfig`] |
//! | `epochs.jsonl` | one [`EpochMetrics`](crate::pretrain::EpochMetrics) line per epoch |
//! | `metrics.json` | [`PretrainMetrics`]: losses, held-out and larger-graph evaluations |
//! | `loss.svg` | the loss curves |
//! | `model.bpk`, `model.json`, `processor/` | the weights ([`crate::io`]) |

use std::io::{IsTerminal, Write};
use std::path::Path;

use burn::tensor::Device;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::pretrain::{PretrainConfig, PretrainMetrics, Progress, pretrain};
use crate::{ExecutorError, ExecutorModel, io_err, save_model};

/// How a long step shows its progress on stderr: a bar redrawn in place on a terminal
/// that can redraw a line, plain lines (one per epoch, per block of iterations, per phase)
/// anywhere else (a log file, a pipe, CI, `TERM=dumb`), or nothing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProgressDisplay {
    /// A redrawn progress bar (indicatif).
    Bar,
    /// Plain lines, one per step worth telling.
    Lines,
    /// No progress output.
    Off,
}

impl ProgressDisplay {
    /// `Off` unless `progress`; else `Bar` when stderr is a terminal whose `TERM` is not
    /// `dumb`, else `Lines`.
    pub fn detect(progress: bool) -> Self {
        let dumb = std::env::var_os("TERM").is_some_and(|t| t == "dumb");
        if !progress {
            Self::Off
        } else if std::io::stderr().is_terminal() && !dumb {
            Self::Bar
        } else {
            Self::Lines
        }
    }
}

/// Pretrains per `cfg` on `device` and writes everything into `out` (created if
/// missing). `description` is stored in `config.json` beside the config under the key
/// `"pretrain"`; `title` labels the plot and the progress lines. With `progress`, stderr
/// shows a bar, or plain lines where a bar cannot be drawn ([`ProgressDisplay`]).
pub fn pretrain_to_dir(
    cfg: &PretrainConfig,
    description: serde_json::Value,
    device: &Device,
    out: &Path,
    title: &str,
    progress: bool,
) -> Result<(ExecutorModel, PretrainMetrics), ExecutorError> {
    cfg.validate()?;
    std::fs::create_dir_all(out).map_err(io_err("create directory", out))?;
    let mut description = description;
    if let serde_json::Value::Object(map) = &mut description {
        map.insert(
            "pretrain".into(),
            serde_json::to_value(cfg).map_err(|source| ExecutorError::Json {
                path: out.display().to_string(),
                source,
            })?,
        );
    }
    let config_path = out.join("config.json");
    write_json(&config_path, &description)?;
    let display = ProgressDisplay::detect(progress);
    let bar = ProgressBar::new(0);
    if display != ProgressDisplay::Bar {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    let lines = display == ProgressDisplay::Lines;
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} batches {msg}",
    ) {
        bar.set_style(style);
    }
    let epochs_path = out.join("epochs.jsonl");
    let mut epochs_file =
        std::fs::File::create(&epochs_path).map_err(io_err("write", &epochs_path))?;
    let mut write_err = None;
    let (model, metrics) = pretrain(cfg, device, |p| match p {
        Progress::Start { total_batches } => {
            bar.set_length(total_batches as u64);
            if lines {
                eprintln!(
                    "{title}: {} epochs, {total_batches} batches in all",
                    cfg.epochs
                );
            }
        }
        Progress::Batch { loss } => {
            bar.inc(1);
            if bar.position().is_multiple_of(20) {
                bar.set_message(format!("loss {loss:.2e}"));
            }
        }
        Progress::Epoch(m) => {
            let line = format!(
                "epoch {:>3}: train {:.3e}  held-out {:.3e}  ({:.0} s)",
                m.epoch, m.train_loss, m.val_loss, m.elapsed_s
            );
            if lines {
                eprintln!("{title}: {line}");
            } else {
                bar.println(line);
            }
            let line = serde_json::to_string(&m)
                .map_err(std::io::Error::other)
                .and_then(|s| writeln!(epochs_file, "{s}"));
            if let Err(e) = line {
                write_err.get_or_insert(e);
            }
        }
        Progress::Evaluating(name) => {
            if lines {
                eprintln!("{title}: evaluating {name}");
            }
            bar.set_message(format!("evaluating {name}"));
        }
    })?;
    bar.finish_and_clear();
    if let Some(e) = write_err {
        return Err(io_err("write", &epochs_path)(e));
    }
    write_json(&out.join("metrics.json"), &metrics)?;
    crate::plot::plot_losses(&out.join("loss.svg"), &metrics.epochs, title)?;
    save_model(out, &model, &cfg.model)?;
    Ok((model, metrics))
}

fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<(), ExecutorError> {
    let text = serde_json::to_string_pretty(value).map_err(|source| ExecutorError::Json {
        path: path.display().to_string(),
        source,
    })?;
    std::fs::write(path, text + "\n").map_err(io_err("write", path))
}
