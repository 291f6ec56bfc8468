//! Training runs: environments, a policy and PPO joined into experiments with run
//! directories, checkpoints, evaluation, plots and reports.
//!
//! - [`backend`]: the burn backend chosen at run time (`cpu`, `flex`, `ndarray`, `wgpu`),
//!   each behind a cargo feature, with a clear error when one is compiled out or wgpu has
//!   no adapter. The one backend type of the workspace's commands.
//! - [`config`]: experiment configs (layered TOML files in `configs/`, found through
//!   [`ConfigDir`] from any working directory; typed `key.path=value` [`Override`]s).
//! - [`run`]: one run per seed in its own directory (`config.json` first, metrics as JSON
//!   lines, checkpoints for `--resume`, final burnpack model, evaluation, learning curve);
//!   [`records`]: what `summary.json` holds; [`run_dir`] reads those directories back,
//!   typed; [`protocol`]: what a protocol (the continual maze, the Atari games) adds to the
//!   loop.
//! - [`envs`]: where an experiment's environments come from: a registered Gymnasium id,
//!   or a grid maze (`Maze8x8-v0`, `Maze16x16-v0`) with its dataset (the `[maze]` table,
//!   [`maze_section`]);
//!   [`continual`]: the continual-maze protocol inside the training loop (curriculum
//!   lanes, held-out evaluation after each passed level, `curriculum.jsonl`);
//!   [`atari`]: the Atari games of `xlvin-atari` (feature `atari`): training lanes with
//!   the training wrappers, whole-game evaluation, the unclipped game scores
//!   (`games.jsonl`).
//! - [`eval`]: greedy and sampled evaluation on seeds disjoint from training;
//!   [`update_eval`]: evaluation after every N-th update, the best update's weights and
//!   their re-evaluation on fresh seeds (final / best / best re-evaluated).
//! - [`experiment`]: all seeds of a config and the aggregate (JSON and a markdown table).
//!   The studies that plan many runs and report them (the paper's tables, the protocol,
//!   maze and Atari studies, the probes) are the `xlvin-studies` crate, built on this one.
//! - [`agent`]: the only place that knows concrete agents ([`planners`]: VIN, GVIN and GPPN's
//!   `[model]` tables; [`atreec`]: ATreeC's; [`policy`]: what they share).
//! - [`transition`]: the shared transition-model pretraining (one directory per
//!   environment, loaded by every seed that names it in `[model] transition_weights`).
//!
//! Design: the run loop is generic over [`xlvin_ppo::ActorCritic`], so the PPO baseline
//! and the XLVIN agents share every line of it; an agent is a config table plus a
//! constructor ([`agent::build_policy`]). The agents' own settings and defaults live in
//! their crates (`xlvin_agent::AgentSpec`, `xlvin_ppo::MlpActorCriticConfig`); the trainer
//! adds only where pretrained parts come from.

#![deny(missing_docs)]

pub mod agent;
pub mod atari;
pub mod atreec;
pub mod backend;
pub mod config;
pub mod continual;
pub mod envs;
pub mod error;
pub mod eval;
pub mod experiment;
pub mod fault;
pub mod lock;
pub mod maze_section;
pub mod model_table;
pub mod planners;
pub mod plot;
pub mod policy;
pub mod protocol;
pub mod records;
pub mod run;
pub mod run_dir;
pub mod transition;
pub mod update_eval;

pub use backend::{BackendChoice, CPU_BACKEND};
pub use config::{
    AgentKind, ConfigDir, DEFAULT_AGENT, DEFAULT_ENV, ExperimentConfig, Override, SeedList,
    parse_seeds,
};
pub use error::TrainerError;
pub use experiment::{ExperimentSummary, run_experiment};
pub use records::SeedSummary;
pub use run::RunOptions;
