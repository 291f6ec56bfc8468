//! Training runs: environments, a policy and PPO joined into experiments with run
//! directories, checkpoints, evaluation and plots.
//!
//! - [`backend`]: the burn backend chosen at run time (`cpu`, `flex`, `ndarray`, `wgpu`),
//!   each behind a cargo feature, with a clear error when one is compiled out or wgpu has
//!   no adapter.
//! - [`config`]: experiment configs (TOML in `configs/`, `key.path=value` overrides).
//! - [`run`]: one run per seed in its own directory (`config.json` first, metrics as JSON
//!   lines, checkpoints for `--resume`, final burnpack model, evaluation, learning curve).
//! - [`eval`]: greedy and sampled evaluation on seeds disjoint from training.
//! - [`experiment`]: all seeds of a config and the aggregate (JSON and a markdown table).
//! - [`agent`]: the only place that knows concrete agents.
//!
//! Design: the run loop is generic over [`xlvin_ppo::ActorCritic`], so the PPO baseline
//! and the XLVIN agents share every line of it; an agent is a config table plus a
//! constructor ([`agent::train_agent`]).

#![deny(missing_docs)]

pub mod agent;
pub mod backend;
pub mod config;
pub mod error;
pub mod eval;
pub mod experiment;
pub mod plot;
pub mod run;

pub use backend::{BackendChoice, CPU_BACKEND};
pub use config::{AgentKind, DEFAULT_AGENT, DEFAULT_ENV, ExperimentConfig, parse_seeds};
pub use error::TrainerError;
pub use experiment::{ExperimentSummary, run_experiment};
pub use run::{RunOptions, SeedSummary};
