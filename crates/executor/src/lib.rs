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
//!   only. This is the fixed API the agent calls.
//! - [`ExecutorModel`] ([`ExecutorModelConfig`]): node encoder of `(v_t(s), R(s, a))` per
//!   (state, action), edge features `(P(s'|s, a), gamma)`, processor, max over actions,
//!   decoder of `v_{t+1} - v_t`. Graphs are batched as one disjoint union
//!   ([`GraphBatch`]): senders are gathered with one `select` and reshaped to a fixed
//!   fan-in (1 for deterministic graphs; the largest successor count, padded and masked,
//!   for stochastic ones), so no Rust loop runs over nodes.
//! - [`pretrain()`]: Adam on the MSE over all supervised VI steps with teacher forcing
//!   (input the exact `v_t`); [`evaluate`] also runs the executor's own multi-step
//!   rollout (feeding back its predicted values) and reports value MSE and agreement of
//!   the greedy action with exact VI per step.
//! - [`io`]: burnpack save/load of the whole model and of the processor alone with its
//!   `config.json`; [`load_processor`] is what the agent uses.
//! - [`run`]: [`pretrain_to_dir`], a whole pretraining run written to a directory
//!   (config, per-epoch losses, metrics, loss plot, weights).
//!
//! Every model runs on any burn device: Flex and NdArray on the CPU, wgpu on GPUs.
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
    EvalReport, EvalSet, PretrainConfig, PretrainMetrics, Progress, ViDataset, evaluate, pretrain,
};
pub use processor::{Aggregation, Processor, ProcessorConfig};
pub use run::pretrain_to_dir;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
pub enum ExecutorError {
    /// A graph is invalid.
    #[error(transparent)]
    Graph(#[from] xlvin_graph::MdpError),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// A JSON file is malformed.
    #[error("{path}: {source}")]
    Json {
        /// The file.
        path: String,
        /// Cause.
        source: serde_json::Error,
    },
    /// burn could not save or load weights.
    #[error("{path}: cannot save/load weights: {message}")]
    Record {
        /// The file.
        path: String,
        /// burn's message.
        message: String,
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
    #[error("{path}: cannot draw plot: {message}")]
    Plot {
        /// The file.
        path: String,
        /// Cause.
        message: String,
    },
}
