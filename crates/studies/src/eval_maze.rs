//! `cargo xtask eval-maze`: a finished maze run's trained agent on every maze of another
//! dataset file ([`eval_maze`]), and the opening of such a run that it shares with the
//! value probe ([`open_maze_run`], [`crate::probe`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::Context;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};
use xlvin_ppo::ActorCritic;
use xlvin_trainer::agent::build_policy;
use xlvin_trainer::config::{ConfigDir, ExperimentConfig};
use xlvin_trainer::continual::maze_success;
use xlvin_trainer::envs::{EnvSource, MazeSource, load_dataset};
use xlvin_trainer::policy::PolicyUse;
use xlvin_trainer::run::RunOptions;
use xlvin_trainer::run_dir;

/// What `cargo xtask eval-maze` reports: greedy success of a trained agent on every maze of
/// a dataset file, one episode per maze.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MazeEval {
    /// Mazes played (every entry of the file, both splits).
    pub mazes: usize,
    /// Fraction that reached the goal.
    pub success: f64,
    /// Success per difficulty (keys are the difficulties, as strings for JSON).
    pub by_difficulty: BTreeMap<String, f64>,
    /// Mean episode length over all mazes (a failed maze counts its full step limit or the
    /// step at which it ended).
    pub mean_steps: f64,
}

/// A finished maze run opened for use on the mazes of another dataset file (what
/// [`eval_maze`] and the value probe, [`crate::probe`], share).
#[derive(Debug)]
pub struct MazeRun {
    /// The run's resolved config.
    pub cfg: ExperimentConfig,
    /// The run's seed.
    pub seed: u64,
    /// Its environment source as trained.
    pub env: EnvSource,
    /// The maze source it trained on.
    pub trained: Arc<MazeSource>,
    /// The trained weights (`model.bpk`).
    pub weights: PathBuf,
    /// The dataset file's mazes (checked non-empty, of the run's size and moves).
    pub dataset: xlvin_maze::Dataset,
    /// Options that find the run's pretrained parts (its output directory) and configs.
    pub opts: RunOptions,
}

/// The config and seed of the run directory `run` (`seed-N`), an error saying it is none.
pub(crate) fn read_run(run: &Path) -> anyhow::Result<(ExperimentConfig, u64)> {
    run_dir::read_config(run)
        .with_context(|| format!("{} is not a run directory (seed-N)", run.display()))
}

/// The trained weights of the run directory `run` (`model.bpk`), an error saying the run
/// has not finished when they are missing.
pub(crate) fn trained_weights(run: &Path) -> anyhow::Result<PathBuf> {
    let weights = run.join(run_dir::MODEL);
    if !weights.is_file() {
        anyhow::bail!(
            "{} has no {}: the run has not finished",
            run.display(),
            run_dir::MODEL
        );
    }
    Ok(weights)
}

/// Options that rebuild the policy of the run directory `run` as it was trained: its
/// pretrained parts found under its output directory (`run`'s grandparent), `configs`, no
/// progress bars.
pub(crate) fn reading_options(run: &Path, configs: &ConfigDir) -> RunOptions {
    RunOptions {
        out_dir: run
            .parent()
            .and_then(Path::parent)
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf),
        progress: false,
        configs: configs.clone(),
        ..RunOptions::default()
    }
}

/// Opens the finished maze run `run` (a `seed-N` directory: `config.json`, `model.bpk`)
/// and the dataset file `mazes` (`cargo xtask mazes` format), checking that the run trained
/// on a maze of the file's size and moves. Config files and pretrained executors are found
/// as for training (`configs`; executors under the run's output directory).
pub fn open_maze_run(run: &Path, mazes: &Path, configs: &ConfigDir) -> anyhow::Result<MazeRun> {
    let (cfg, seed) = read_run(run)?;
    let env = EnvSource::new(&cfg, configs)?;
    let Some(trained) = env.maze().cloned() else {
        anyhow::bail!(
            "{} trained {} on {}, not on a maze",
            run.display(),
            cfg.agent,
            cfg.env
        );
    };
    let weights = trained_weights(run)?;
    let dataset = load_dataset(mazes)?;
    if dataset.is_empty() {
        anyhow::bail!("{}: the file holds no mazes", mazes.display());
    }
    if (dataset.size(), dataset.moves()) != (trained.dataset.size(), trained.dataset.moves()) {
        anyhow::bail!(
            "{} holds {m}x{m} mazes with {} moves; the agent in {} was trained on {n}x{n} mazes with {} moves",
            mazes.display(),
            dataset.moves().n_actions(),
            run.display(),
            trained.dataset.moves().n_actions(),
            m = dataset.size(),
            n = trained.size
        );
    }
    let opts = reading_options(run, configs);
    Ok(MazeRun {
        cfg,
        seed,
        env,
        trained,
        weights,
        dataset,
        opts,
    })
}

/// Loads the trained agent of the run directory `run` (a `seed-N` directory of a finished
/// maze run: `config.json`, `model.bpk`) and evaluates it greedily on every maze of the
/// dataset file `mazes` (`cargo xtask mazes` format), on `lanes` lanes on `device`
/// ([`open_maze_run`]).
pub fn eval_maze(
    run: &Path,
    mazes: &Path,
    configs: &ConfigDir,
    lanes: usize,
    device: &Device,
) -> anyhow::Result<MazeEval> {
    let MazeRun {
        cfg,
        seed,
        env,
        trained,
        weights,
        dataset,
        opts,
    } = open_maze_run(run, mazes, configs)?;
    let source = MazeSource {
        dataset: Arc::new(dataset),
        origin: mazes.display().to_string(),
        ..(*trained).clone()
    };
    struct Eval<'a> {
        weights: &'a Path,
        source: &'a MazeSource,
        lanes: usize,
        device: &'a Device,
    }
    impl PolicyUse for Eval<'_> {
        type Output = MazeEval;
        fn apply<M: ActorCritic>(
            self,
            model: M,
            _info: serde_json::Value,
        ) -> anyhow::Result<MazeEval> {
            let policy = model
                .try_load_file(self.weights)
                .map_err(|e| anyhow::anyhow!("loading {}: {e:?}", self.weights.display()))?
                .valid();
            let all: Vec<usize> = (0..self.source.dataset.len()).collect();
            let report = maze_success(&policy, self.source, &all, self.lanes, self.device)?;
            let mut per: BTreeMap<u32, (usize, usize)> = BTreeMap::new();
            for (&i, &t) in all.iter().zip(&report.terminated) {
                let d = self.source.dataset.entries()[i].maze.difficulty();
                let e = per.entry(d).or_default();
                e.0 += t as usize;
                e.1 += 1;
            }
            Ok(MazeEval {
                mazes: all.len(),
                success: report.terminated_fraction(),
                by_difficulty: per
                    .into_iter()
                    .map(|(d, (s, n))| (d.to_string(), s as f64 / n as f64))
                    .collect(),
                mean_steps: report.mean_length,
            })
        }
    }
    let eval = Eval {
        weights: &weights,
        source: &source,
        lanes,
        device,
    };
    build_policy(&cfg, &env, seed, run, device, &opts, false, eval)
}
