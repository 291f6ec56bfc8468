//! Pretraining the executor on synthetic MDPs (supervised by exact value iteration) and
//! evaluating it against exact VI, both teacher-forced and on its own rollout.
//!
//! One file per concept, every item re-exported here (`xlvin_executor::pretrain::X`):
//!
//! | file | concept | items |
//! |---|---|---|
//! | `config.rs` | what a run is: settings, TOML, validation, lr schedule, its graphs | [`PretrainConfig`], [`EvalSet`] |
//! | `data.rs` | graphs with their exact VI traces, minibatches | [`ViDataset`] |
//! | `train.rs` | the training loop | [`pretrain()`], [`Progress`], [`EpochMetrics`], [`PretrainMetrics`] |
//! | `eval.rs` | the executor against exact VI | [`evaluate`], [`EvalReport`], [`evaluate_graph_file`], [`GraphFileReport`], ... |
//! | `summary.rs` | the one-line report of a run | [`PretrainSummary`], [`SetSummary`] |
//!
//! Randomness: the graphs of a run (training, held-out, then the extra evaluation sets)
//! and the minibatch shuffling come from one private `StdRng` seeded with
//! `xlvin_seeds::executor_seed(cfg.seed)`; the initial weights come from burn's generator
//! of the training device, seeded with the same seed right before the model is built.

mod config;
mod data;
mod eval;
mod summary;
mod train;

pub use config::{EvalSet, PretrainConfig, PretrainOverrides};
pub use data::ViDataset;
pub use eval::{
    CONVERGED_MAX_STEPS, CONVERGED_TOL, EvalReport, GREEDY_TIE_TOL, GraphFileReport, RolloutPoint,
    StepMetrics, evaluate, evaluate_graph_file, greedy_agreement, rollout_values, squared_error,
    teacher_forced_mse,
};
pub use summary::{PretrainSummary, SetSummary};
pub use train::{EpochMetrics, PretrainMetrics, Progress, pretrain};
