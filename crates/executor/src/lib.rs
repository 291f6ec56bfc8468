//! The XLVIN executor: a message-passing GNN pretrained to execute value iteration.
//!
//! Following "Neural Algorithmic Reasoners are Implicit Planners" (Deac et al., NeurIPS
//! 2021; seed appendices B and E), the executor is the *processor* of an
//! encode-process-decode network trained on synthetic MDPs to predict
//! `v_{t+1} - v_t` of exact value iteration. The XLVIN agent keeps only the processor
//! and runs it over its imagined local tree.
//!
//! - [`Processor`] ([`ProcessorConfig`]): messages `W [x_sender ; x_receiver ; e]`
//!   (optional ReLU), aggregation max (default) or sum over a fixed, optionally masked
//!   fan-in, update `LayerNorm(x + aggregated)` (LayerNorm optional).
//!   [`Processor::step`] is one update of `n` receivers; [`Processor::run_tree`] runs
//!   `steps` updates over batched complete trees in BFS order with slices and reshapes
//!   only; [`Processor::run_tree_with`] also takes an edge term computed by the caller
//!   ([`TreeEdges::Projected`]) and can re-add the inputs before every step after the
//!   first (the authors' wiring). Both run on [`Processor::run_tree_levels`], which keeps
//!   the trees level by level (one batched message computation per level and step, the
//!   edge block once per call) and updates only the nodes the requested levels depend on:
//!   the agent's forward pass asks for the root (and its children), so at step `s` of `K`
//!   only levels `0..=K-s` are updated. This is the fixed API the agent calls.
//! - [`ExecutorModel`] ([`ExecutorModelConfig`]): node encoder of `(v_t(s), R(s, a))` per
//!   (state, action), edge features `(P(s'|s, a), gamma)`, processor, max over actions,
//!   decoder of `v_{t+1} - v_t`. Graphs are batched as one disjoint union
//!   ([`GraphBatch`]): senders are gathered with one `select` and reshaped to a fixed
//!   fan-in (1 for deterministic graphs; the largest successor count, padded and masked,
//!   for stochastic ones), so no Rust loop runs over nodes.
//! - [`pretrain`](mod@pretrain), one file per concept: the run's settings
//!   ([`PretrainConfig`], with [`PretrainConfig::for_family`] and
//!   [`PretrainConfig::held_out_graphs`]), the supervised data ([`ViDataset`]), the
//!   training loop ([`pretrain()`]: Adam on the MSE over all supervised VI steps with
//!   teacher forcing, input the exact `v_t`; or, with [`PretrainConfig::chained_steps`],
//!   the authors' chained loss on each of several latent-chained steps), the evaluation ([`evaluate`] also runs the
//!   executor's own multi-step rollout, feeding back its predicted values, and reports
//!   value MSE and agreement of the greedy action with exact VI per step;
//!   [`evaluate_graph_file`] does the same for any graphs) and the run's summary
//!   ([`PretrainSummary`]).
//! - [`io`]: burnpack save/load of the whole model and of the processor alone with its
//!   `config.json`; [`load_processor`] is what the agent uses.
//! - [`run`]: [`pretrain_to_dir`], a whole pretraining run written to a directory
//!   (config, per-epoch losses, metrics, loss plot, weights).
//!
//! Randomness: a pretraining run seeded `s` is a deterministic function of
//! `xlvin_seeds::executor_seed(s)`. The executor's initial weights come from burn's
//! generator of the training device, which [`pretrain()`] seeds with it right before
//! building the model (the one place the project seeds burn's generator; the published
//! executors depend on it). Everything else (the training, held-out and evaluation graphs,
//! the minibatch shuffling) comes from a private `StdRng` seeded with it. A model built
//! directly with [`ExecutorModelConfig::init`] or [`ProcessorConfig::init`] draws from
//! burn's device generator in whatever state it is.
//!
//! Every model runs on any burn device: Flex and NdArray on the CPU, wgpu on GPUs.
//!
//! # Example
//! ```
//! use burn::tensor::Device;
//! use xlvin_executor::{ExecutorModelConfig, GraphBatch, ProcessorConfig};
//!
//! let device = Device::flex();
//! let mdp = xlvin_graph::Mdp::deterministic(2, 2, &[0, 1, 1, 1], vec![0.0, 1.0, 0.0, 0.0])?;
//! let graphs = GraphBatch::new(&[&mdp], 0.9)?.to_tensors(&device);
//! // An untrained executor; `pretrain` (or `pretrain_to_dir`) teaches it value iteration.
//! let model = ExecutorModelConfig::new(ProcessorConfig::new()).init(&device);
//! let values = model.rollout(&graphs, 3); // v_1..=v_3 of its own rollout, per state
//! assert_eq!((values.len(), values[0].len()), (3, 2));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `examples/pretrain_small.rs` pretrains a small executor and checks it against exact
//! value iteration (`cargo run --example pretrain_small`).
#![deny(missing_docs)]

pub mod io;
pub mod model;
pub mod plot;
pub mod pretrain;
pub mod processor;
pub mod run;

pub use io::{load_model, load_processor, save_model, save_processor};
pub use model::{BatchTensors, ExecutorModel, ExecutorModelConfig, GraphBatch};
pub use pretrain::{
    EpochMetrics, EvalReport, EvalSet, GraphFileReport, PretrainConfig, PretrainMetrics,
    PretrainOverrides, PretrainSummary, Progress, SetSummary, ViDataset, evaluate,
    evaluate_graph_file, pretrain,
};
pub use processor::{Aggregation, Processor, ProcessorConfig, TreeEdges, levels_to_tree};
pub use run::{ProgressDisplay, pretrain_to_dir};

/// The [`ExecutorError::Io`] of `action` (`read`, `write`, `create directory`) on `path`.
pub(crate) fn io_err<'a>(
    action: &'static str,
    path: &'a std::path::Path,
) -> impl FnOnce(std::io::Error) -> ExecutorError + 'a {
    move |source| ExecutorError::Io {
        action,
        path: path.display().to_string(),
        source,
    }
}

/// Errors of this crate. Variants caused by another error hold it as their
/// [`source`](std::error::Error::source) and do not repeat its message: print the chain
/// (e.g. anyhow's `{:#}`) to see every cause once.
#[derive(Debug, thiserror::Error)]
pub enum ExecutorError {
    /// A graph is invalid.
    #[error(transparent)]
    Graph(#[from] xlvin_graph::MdpError),
    /// A file could not be read or written, or a directory not created.
    #[error("cannot {action} {path}")]
    Io {
        /// What failed: `read`, `write` or `create directory`.
        action: &'static str,
        /// The file.
        path: String,
        /// Cause.
        #[source]
        source: std::io::Error,
    },
    /// A JSON file is malformed, or a value cannot be written as JSON.
    #[error("{path}: invalid JSON")]
    Json {
        /// The file.
        path: String,
        /// Cause.
        #[source]
        source: serde_json::Error,
    },
    /// A pretraining config file is not valid TOML of the expected shape.
    #[error("{path}: invalid pretraining config file")]
    Toml {
        /// The file.
        path: String,
        /// Cause (names the offending key; boxed: it is large, and other crates' errors
        /// embed this one).
        #[source]
        source: Box<toml::de::Error>,
    },
    /// burn could not save or load weights.
    #[error("{path}: cannot save/load weights")]
    Record {
        /// The file.
        path: String,
        /// burn's error.
        #[source]
        source: burn::store::RecordError,
    },
    /// A required file is missing.
    #[error("{path} not found: {what}")]
    Missing {
        /// The file.
        path: String,
        /// What it should hold.
        what: &'static str,
    },
    /// An empty batch of graphs.
    #[error("a batch needs at least one graph")]
    EmptyBatch,
    /// An evaluation asked for zero executor steps.
    #[error("the executor must run at least one step")]
    NoSteps,
    /// Invalid settings.
    #[error("invalid pretraining config: {0}")]
    Config(String),
    /// The loss became NaN or infinite.
    #[error("training diverged (non-finite loss) in epoch {epoch}")]
    Diverged {
        /// Epoch.
        epoch: usize,
    },
    /// Plotting failed.
    #[error("{path}: cannot draw plot")]
    Plot {
        /// The file.
        path: String,
        /// plotters' error.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_stay_small_enough_to_embed() {
        // Other crates hold an ExecutorError as a source; clippy's result_large_err
        // threshold is 128 bytes for the whole Result.
        assert!(std::mem::size_of::<ExecutorError>() <= 64);
    }

    #[test]
    fn errors_name_their_cause_once() {
        let io = io_err("read", std::path::Path::new("/x.json"))(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            "gone",
        ));
        assert_eq!(io.to_string(), "cannot read /x.json");
        assert_eq!(std::error::Error::source(&io).unwrap().to_string(), "gone");
    }
}
