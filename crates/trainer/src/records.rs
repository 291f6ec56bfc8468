//! The records of a run: what `summary.json` holds ([`SeedSummary`]) and the parts that
//! the protocols add to it (the continual-maze levels, [`ContinualSummary`]; the Atari
//! games, [`GamesSummary`]). Plain data, below everything that writes or reads it: the
//! run loop ([`crate::run`]), the protocols ([`crate::continual`], [`crate::atari`]) and
//! the readers of run directories ([`crate::run_dir`]).

use serde::{Deserialize, Serialize};
use xlvin_maze::{EvalRecord, LevelOutcome};
use xlvin_ppo::EvalReport;

/// Mean, std and count of an evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EvalSummary {
    /// Mean return.
    pub mean: f64,
    /// Population std of the returns.
    pub std: f64,
    /// Episodes.
    pub episodes: usize,
}

impl From<&EvalReport> for EvalSummary {
    fn from(r: &EvalReport) -> Self {
        Self {
            mean: r.mean,
            std: r.std,
            episodes: r.episodes,
        }
    }
}

/// The best update of a run and its re-evaluation ([`crate::update_eval`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BestSummary {
    /// The best update (0-based).
    pub update: usize,
    /// Environment steps of training at that update.
    pub env_steps: u64,
    /// Its greedy evaluation on the run's evaluation seeds (the maximum over updates).
    pub best: EvalSummary,
    /// Its weights evaluated again on fresh seeds.
    pub reevaluated: EvalSummary,
    /// Evaluations during training.
    pub evaluations: usize,
}

/// The outcome of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeedSummary {
    /// Agent name.
    pub agent: String,
    /// Environment id.
    pub env: String,
    /// Run seed.
    pub seed: u64,
    /// Concrete backend.
    pub backend: String,
    /// Whether the run finished all iterations (false after `stop_after`).
    pub finished: bool,
    /// Environment steps of training.
    pub env_steps: u64,
    /// Iterations done.
    pub iterations: usize,
    /// Updates done.
    pub updates: usize,
    /// Training episodes finished.
    pub train_episodes: u64,
    /// Training seconds (collection and updates, across resumes; evaluation excluded).
    pub wall_s: f64,
    /// `env_steps / wall_s`.
    pub steps_per_s: f64,
    /// Mean return of the last 20 training episodes.
    pub final_train_return: Option<f64>,
    /// Greedy evaluation.
    pub greedy: Option<EvalSummary>,
    /// Sampled evaluation.
    pub sampled: Option<EvalSummary>,
    /// The best update and its re-evaluation (runs with `eval.every > 0`).
    #[serde(default)]
    pub best: Option<BestSummary>,
    /// The run directory.
    pub run_dir: String,
    /// The continual-maze protocol's levels (maze runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curriculum: Option<ContinualSummary>,
    /// Atari runs: the unclipped scores of the training games.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub games: Option<GamesSummary>,
}

/// What `summary.json` says of the training games (`games`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GamesSummary {
    /// Training games finished (all lanes).
    pub games: u64,
    /// Mean unclipped score of the last [`crate::atari::LAST_GAMES`] of them (fewer if fewer finished).
    pub last_mean_score: Option<f64>,
    /// How many games that mean is over.
    pub last_games: usize,
    /// The best score of a training game.
    pub best_score: Option<f64>,
}

/// One ended level, a line of `curriculum.jsonl`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LevelLine {
    /// The level (difficulty).
    pub level: u32,
    /// Passed or given up.
    pub outcome: LevelOutcome,
    /// Training episodes on it.
    pub train_episodes: u64,
    /// Of which reached the goal.
    pub train_successes: u64,
    /// Success rate over the final window.
    pub window_success_rate: f64,
    /// Environment steps of training on it (counted from the end of the iteration in which
    /// the previous level ended, so an iteration that spans two levels counts for the one
    /// that ends in it).
    pub env_steps: u64,
    /// Training seconds on it (the same convention).
    pub train_s: f64,
    /// The iteration in which it ended (1-based: iterations done).
    pub iteration: usize,
    /// Environment steps of the whole run when it ended.
    pub total_env_steps: u64,
    /// Held-out evaluations after a pass (empty when given up).
    pub eval: Vec<EvalRecord>,
    /// Seconds spent in those evaluations.
    pub eval_s: f64,
}

/// What a continual run reports in its `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContinualSummary {
    /// The ended levels, in order.
    pub levels: Vec<LevelLine>,
    /// The highest passed level, if any.
    pub highest_passed: Option<u32>,
    /// Every level passed.
    pub completed: bool,
    /// The level being trained when the run ended without passing or giving it up (PPO's
    /// step budget ran out), if any.
    pub unfinished_level: Option<u32>,
}
