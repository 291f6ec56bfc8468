//! One training run (an agent, an environment, a seed) in its own directory.
//!
//! Layout of `<out>/<name>/seed-<seed>/`:
//!
//! | file | written | content |
//! |---|---|---|
//! | `config.json` | first | the resolved experiment config, seed, backend |
//! | `metrics.jsonl` | per update | losses, entropy, KL, clip fraction, explained variance, steps/s |
//! | `episodes.jsonl` | per rollout | each finished training episode's return and length |
//! | `checkpoint/` | every `run.checkpoint_every` iterations and at the end | weights, optimizer, counters |
//! | `model.bpk`, `model.json` | at the end | final weights (burnpack) and what builds the model |
//! | `eval.json` | at the end | greedy and sampled evaluation, per episode |
//! | `evals.jsonl` | per iteration (`eval.every > 0`) | the greedy evaluation after every `every`-th update |
//! | `best/` | when an evaluation beats the best (`eval.every > 0`) | the best update's weights and line |
//! | `eval_best.json` | at the end (`eval.every > 0`) | the best update, re-evaluated on fresh seeds |
//! | `learning_curve.svg`, `.png` | at the end | training returns against steps |
//! | `eval_curve.svg`, `.png` | at the end (`eval.every > 0`) | greedy evaluation against updates |
//! | `summary.json` | last | the numbers of [`SeedSummary`] |
//!
//! `--resume` reloads `checkpoint/`, cuts `metrics.jsonl` and `episodes.jsonl` back to the
//! checkpoint, and continues; without it an existing run is an error unless `--overwrite`.

use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use burn::tensor::Device;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use serde_json::{Value, json};
use xlvin_executor::ProgressDisplay;
use xlvin_ppo::{ActorCritic, IterationReport, Learner, UpdateStats};

use crate::config::{ConfigDir, ExperimentConfig};
use crate::continual::Continual;
use crate::envs::EnvSource;
use crate::error::TrainerError;
use crate::eval::{EvalOutcome, evaluate_policy};
use crate::plot::{CurvePoint, plot_learning_curve, plot_update_evals};
use crate::protocol::Protocol;
use crate::records::{BestSummary, EvalSummary, SeedSummary};
use crate::run_dir::{self, remove_dir_if_exists, truncate_jsonl};
use crate::update_eval::{UpdateEvals, reevaluate_best};

/// How a run treats its directory and the terminal.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Root of all run directories.
    pub out_dir: PathBuf,
    /// Continue from `checkpoint/` when present.
    pub resume: bool,
    /// Delete an existing run first.
    pub overwrite: bool,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Stop after this many iterations in this invocation (a checkpoint is written), as if
    /// interrupted; `None` runs to the end.
    pub stop_after: Option<usize>,
    /// Where config files named by runs (executor pretraining configs) are found.
    pub configs: ConfigDir,
    /// Worker threads of the fused layers and of the Atari lanes
    /// (`xlvin_kernels::threads`; at least 1). No result depends on it, only the speed;
    /// `config.json` records it.
    pub threads: usize,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            out_dir: PathBuf::from("runs"),
            resume: false,
            overwrite: false,
            progress: true,
            stop_after: None,
            configs: ConfigDir::workspace(),
            threads: 1,
        }
    }
}

/// The `config.json` keys a run is resumed under: a checkpoint continues only a run whose
/// keys are unchanged (evaluation settings may change; a finished run is reused only when
/// `eval` is unchanged too, [`crate::experiment`]).
pub const RUN_KEYS: [&str; 6] = ["agent", "ppo", "model", "env", "maze", "atari"];

/// A run is over when PPO's budget is spent or its protocol has ended it.
fn run_over<M: ActorCritic>(learner: &Learner<M>, protocol: &impl Protocol<M>) -> bool {
    learner.is_finished() || protocol.is_over()
}

/// The run directory of `seed`.
pub fn seed_dir(cfg: &ExperimentConfig, out: &Path, seed: u64) -> PathBuf {
    run_dir::seed_dir(&out.join(cfg.run_name()), seed)
}

#[derive(Serialize)]
struct MetricsLine<'a> {
    env_steps: u64,
    elapsed_s: f64,
    steps_per_s: f64,
    rollout_steps: usize,
    rollout_episodes: usize,
    rollout_return_mean: Option<f64>,
    #[serde(flatten)]
    stats: &'a UpdateStats,
}

fn config_json(cfg: &ExperimentConfig, seed: u64, threads: usize) -> Value {
    json!({
        "agent": cfg.agent.as_str(),
        "env": cfg.env,
        "seed": seed,
        "backend": cfg.backend.as_str(),
        "backend_resolved": cfg.backend.resolve().as_str(),
        "threads": threads,
        "threads_history": [threads],
        "xlvin_trainer_version": env!("CARGO_PKG_VERSION"),
        "config": cfg,
    })
}

/// On a resume, carries the thread counts of the earlier invocations (`old`'s
/// `threads_history`, or its `threads`) into `new`'s `threads_history`, and says so when
/// this invocation's count differs from the last one. The count changes no result
/// (`xlvin_kernels::threads`), so a resume may change it; it is never changed silently.
fn record_threads(old: &Value, new: &mut Value, dir: &Path) {
    let mut history: Vec<Value> = match (old.get("threads_history"), old.get("threads")) {
        (Some(Value::Array(h)), _) => h.clone(),
        (_, Some(t)) => vec![t.clone()],
        _ => Vec::new(),
    };
    let now = new["threads"].clone();
    if let Some(last) = history.last().filter(|&last| *last != now) {
        eprintln!(
            "{}: resuming with {now} threads where the run last used {last} (the thread count changes no result, only the speed; recorded in config.json's threads_history)",
            dir.display()
        );
    }
    history.push(now);
    new["threads_history"] = Value::Array(history);
}

fn write_json(path: &Path, value: &impl Serialize) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value)?;
    fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
}

fn append(path: &Path) -> anyhow::Result<BufWriter<File>> {
    let f = OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .with_context(|| format!("opening {}", path.display()))?;
    Ok(BufWriter::new(f))
}

fn log_iteration(
    report: &IterationReport,
    metrics: &mut impl Write,
    episodes: &mut impl Write,
) -> anyhow::Result<()> {
    let n = report.episodes.len();
    let mean = (n > 0).then(|| report.episodes.iter().map(|e| e.r#return).sum::<f64>() / n as f64);
    for stats in &report.updates {
        let line = MetricsLine {
            env_steps: report.env_steps,
            elapsed_s: report.elapsed_s,
            steps_per_s: report.steps_per_s,
            rollout_steps: report.rollout_steps,
            rollout_episodes: n,
            rollout_return_mean: mean,
            stats,
        };
        writeln!(metrics, "{}", serde_json::to_string(&line)?)?;
    }
    for ep in &report.episodes {
        let line = run_dir::EpisodeLine {
            iteration: report.iteration,
            env_steps: report.env_steps,
            episode_return: ep.r#return,
            length: ep.length,
            terminated: ep.terminated,
        };
        writeln!(episodes, "{}", serde_json::to_string(&line)?)?;
    }
    metrics.flush()?;
    episodes.flush()?;
    Ok(())
}

fn save_checkpoint<M: ActorCritic>(
    learner: &Learner<M>,
    protocol: &impl Protocol<M>,
    evals: Option<&UpdateEvals>,
    dir: &Path,
) -> anyhow::Result<()> {
    let (tmp, fin, old) = checkpoint_paths(dir);
    remove_dir_if_exists(&tmp)?;
    learner.save_checkpoint(&tmp)?;
    protocol.save(&tmp)?;
    if let Some(e) = evals {
        e.save_into(&tmp)?;
    }
    // The swap: the old checkpoint aside, the new one in, the old one gone. Killed at any
    // point, a whole checkpoint remains under one of the two names ([`recover_checkpoint`]).
    if fin.exists() {
        remove_dir_if_exists(&old)?;
        fs::rename(&fin, &old).with_context(|| format!("moving {} aside", fin.display()))?;
    }
    crate::fault::point("checkpoint");
    fs::rename(&tmp, &fin).with_context(|| format!("moving checkpoint into {}", fin.display()))?;
    remove_dir_if_exists(&old)?;
    if let Some(e) = evals {
        e.publish(&fin)?;
    }
    Ok(())
}

/// The checkpoint being written, the checkpoint, and the one it replaces.
fn checkpoint_paths(dir: &Path) -> (PathBuf, PathBuf, PathBuf) {
    (
        dir.join("checkpoint.tmp"),
        dir.join(run_dir::CHECKPOINT),
        dir.join("checkpoint.old"),
    )
}

/// Finishes or undoes a checkpoint swap that a killed process left half done: the
/// previous checkpoint back in place when the new one never arrived; a partial new one
/// removed.
fn recover_checkpoint(dir: &Path) -> anyhow::Result<()> {
    let (tmp, fin, old) = checkpoint_paths(dir);
    if !fin.exists() && old.exists() {
        eprintln!(
            "{}: the last checkpoint swap was cut short: restoring the previous checkpoint",
            dir.display()
        );
        fs::rename(&old, &fin).with_context(|| format!("restoring {}", fin.display()))?;
    }
    remove_dir_if_exists(&tmp)?;
    remove_dir_if_exists(&old)
}

/// The files of a run directory as [`run_seed`] writes them.
struct RunFiles {
    /// Held for as long as this process writes the directory ([`crate::lock`]).
    _lock: crate::lock::DirLock,
    dir: PathBuf,
    seed: u64,
    checkpoint: PathBuf,
    metrics: PathBuf,
    episodes: PathBuf,
    resuming: bool,
}

impl RunFiles {
    /// Opens `dir` for run `seed` of `cfg`: starts it over (`--overwrite`), resumes it
    /// (`--resume`, same config) or refuses to touch an existing run; writes `config.json`.
    fn open(
        cfg: &ExperimentConfig,
        seed: u64,
        dir: &Path,
        opts: &RunOptions,
    ) -> anyhow::Result<Self> {
        let mut cfg_json = config_json(cfg, seed, opts.threads);
        let config_path = dir.join(run_dir::CONFIG);
        let checkpoint = dir.join(run_dir::CHECKPOINT);
        // Before anything in `dir` is read or written: a second process launched on the
        // same run (a requeued array task) fails here, naming the owner.
        let lock = crate::lock::try_own(dir)?;
        recover_checkpoint(dir)?;
        let resuming = opts.resume
            && checkpoint
                .join(xlvin_ppo::learner::CHECKPOINT_STATE)
                .exists();
        if config_path.exists() && !resuming {
            if opts.overwrite {
                clear_run_dir(dir)?;
            } else if opts.resume {
                // Interrupted before its first checkpoint: nothing to keep, start over.
                eprintln!(
                    "{} has no checkpoint to resume from: starting it over",
                    dir.display()
                );
                clear_run_dir(dir)?;
            } else {
                return Err(TrainerError::RunExists(dir.display().to_string()).into());
            }
        }
        fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        if resuming {
            let old: Value = serde_json::from_str(
                &fs::read_to_string(&config_path)
                    .with_context(|| format!("reading {}", config_path.display()))?,
            )?;
            for key in RUN_KEYS {
                if old["config"][key] != cfg_json["config"][key] {
                    bail!(
                        "cannot resume {}: its config.json has a different `{key}` ({} vs {})",
                        dir.display(),
                        old["config"][key],
                        cfg_json["config"][key]
                    );
                }
            }
            record_threads(&old, &mut cfg_json, dir);
        }
        write_json(&config_path, &cfg_json)?;
        Ok(Self {
            _lock: lock,
            dir: dir.to_path_buf(),
            seed,
            checkpoint,
            metrics: dir.join(run_dir::METRICS),
            episodes: dir.join(run_dir::EPISODES),
            resuming,
        })
    }

    /// Restores `learner` from the checkpoint when resuming (cutting the logs back to it),
    /// else starts empty logs; returns the logs opened for appending.
    fn start<M: ActorCritic>(
        &self,
        learner: &mut Learner<M>,
        protocol: &mut impl Protocol<M>,
    ) -> anyhow::Result<(BufWriter<File>, BufWriter<File>)> {
        protocol.start(self.resuming.then_some(self.checkpoint.as_path()))?;
        if self.resuming {
            learner
                .load_checkpoint(&self.checkpoint)
                .with_context(|| format!("resuming from {}", self.checkpoint.display()))?;
            let p = learner.progress();
            truncate_jsonl(&self.metrics, "update", p.updates as u64)?;
            truncate_jsonl(&self.episodes, "iteration", p.iteration as u64)?;
        } else {
            File::create(&self.metrics)?;
            File::create(&self.episodes)?;
        }
        Ok((append(&self.metrics)?, append(&self.episodes)?))
    }
}

/// Removes everything in the run directory `dir` but its lock file, which this process
/// holds (removing it would let another process lock a new one).
fn clear_run_dir(dir: &Path) -> anyhow::Result<()> {
    for entry in fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        if path.file_name() == Some(std::ffi::OsStr::new(crate::lock::LOCK)) {
            continue;
        }
        if path.is_dir() {
            fs::remove_dir_all(&path)
        } else {
            fs::remove_file(&path)
        }
        .with_context(|| format!("removing {}", path.display()))?;
    }
    Ok(())
}

/// The training progress: a bar on a terminal that can redraw it, else (with `progress`)
/// plain lines ([`xlvin_executor::ProgressDisplay`]).
fn progress_bar(
    cfg: &ExperimentConfig,
    seed: u64,
    total: usize,
    opts: &RunOptions,
) -> (ProgressBar, ProgressDisplay) {
    let display = ProgressDisplay::detect(opts.progress);
    let bar = if display == ProgressDisplay::Bar {
        ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} it {msg} ({elapsed} / eta {eta})",
        )
        .expect("a valid template")
        .progress_chars("=> "),
    );
    bar.set_prefix(format!("{} {} seed {seed}", cfg.agent, cfg.env));
    (bar, display)
}

/// Iterates `learner` to its end (or `opts.stop_after` iterations), logging every
/// iteration and checkpointing every `run.checkpoint_every` iterations and at the end.
#[allow(clippy::too_many_arguments)]
fn train_loop<M: ActorCritic>(
    learner: &mut Learner<M>,
    protocol: &mut impl Protocol<M>,
    files: &RunFiles,
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    opts: &RunOptions,
) -> anyhow::Result<()> {
    let (mut metrics, mut episodes) = files.start(learner, protocol)?;
    let mut evals = UpdateEvals::open(
        cfg,
        env,
        seed,
        &files.dir,
        files.resuming,
        learner.progress().updates,
    )?;
    let device = learner.device().clone();
    let total = learner.total_iterations();
    let (bar, display) = progress_bar(cfg, seed, total, opts);
    // Plain lines: about 20 per run, and the last iteration.
    let every = total.div_ceil(20).max(1);
    bar.set_position(learner.progress().iteration as u64);
    let mut recent: Vec<f64> = Vec::with_capacity(20);
    let mut done_here = 0usize;
    while !run_over(learner, protocol) {
        if opts.stop_after.is_some_and(|s| done_here >= s) {
            break;
        }
        crate::fault::point("rollout");
        let report = learner.iterate_with(|model, stats| {
            crate::fault::point("update");
            match evals.as_mut() {
                Some(e) => e.after_update(model, stats, &device),
                None => Ok(()),
            }
        })?;
        if let Some(e) = evals.as_mut() {
            e.end_iteration(report.env_steps)?;
        }
        log_iteration(&report, &mut metrics, &mut episodes)?;
        protocol.after_iteration(learner.model(), &learner.progress(), &device)?;
        for ep in &report.episodes {
            if recent.len() == 20 {
                recent.remove(0);
            }
            recent.push(ep.r#return);
        }
        done_here += 1;
        let it = learner.progress().iteration;
        if it.is_multiple_of(cfg.run.checkpoint_every) || run_over(learner, protocol) {
            save_checkpoint(learner, protocol, evals.as_ref(), &files.dir)?;
        }
        let ret = if recent.is_empty() {
            f64::NAN
        } else {
            recent.iter().sum::<f64>() / recent.len() as f64
        };
        let status = format!(
            "steps {} ret20 {ret:.1} {:.0} steps/s",
            report.env_steps, report.steps_per_s
        );
        if display == ProgressDisplay::Lines
            && (it.is_multiple_of(every) || run_over(learner, protocol))
        {
            eprintln!(
                "{} {} seed {seed}: iteration {it}/{total}, {status}, {:.0} s",
                cfg.agent, cfg.env, report.elapsed_s
            );
        }
        bar.set_message(status);
        bar.set_position(it as u64);
    }
    if run_over(learner, protocol) {
        bar.finish();
    } else {
        save_checkpoint(learner, protocol, evals.as_ref(), &files.dir)?;
        bar.abandon_with_message(format!(
            "stopped at iteration {}",
            learner.progress().iteration
        ));
    }
    Ok(())
}

/// Saves the trained model, evaluates it and writes `eval.json`, the learning curve and
/// `summary.json` into the run directory `dir`.
#[allow(clippy::too_many_arguments)]
fn finish<M: ActorCritic>(
    dir: &Path,
    model: M,
    model_info: &Value,
    cfg: &ExperimentConfig,
    env: &EnvSource,
    curve: &[CurvePoint],
    mut summary: SeedSummary,
    device: &Device,
) -> anyhow::Result<SeedSummary> {
    let model_path = dir.join(run_dir::MODEL);
    model
        .clone()
        .save_file(&model_path)
        .map_err(|e| anyhow::anyhow!("saving {}: {e:?}", model_path.display()))?;
    write_json(&dir.join(run_dir::MODEL_INFO), model_info)?;

    let policy = model.valid();
    let outcome: EvalOutcome = evaluate_policy(&policy, env, &cfg.eval, summary.seed, device)?;
    write_json(&dir.join(run_dir::EVAL), &outcome)?;
    summary.greedy = Some((&outcome.greedy).into());
    summary.sampled = outcome.sampled.as_ref().map(Into::into);
    let evals = run_dir::read_update_evals(dir)?;
    if let Some(best) = reevaluate_best(dir, &evals, model, cfg, env, summary.seed, device)? {
        summary.best = Some(BestSummary {
            update: best.best.update,
            env_steps: best.best.env_steps,
            best: EvalSummary {
                mean: best.best.mean,
                std: best.best.std,
                episodes: best.best.episodes,
            },
            reevaluated: (&best.reevaluated).into(),
            evaluations: best.evaluations,
        });
        let points: Vec<(f64, f64)> = evals
            .iter()
            .map(|e| ((e.update + 1) as f64, e.mean))
            .collect();
        plot_update_evals(
            &dir.join("eval_curve.svg"),
            Some(&dir.join("eval_curve.png")),
            &format!(
                "{} on {} (seed {}): greedy evaluation",
                cfg.agent, cfg.env, summary.seed
            ),
            &points,
            Some(((best.best.update + 1) as f64, best.best.mean)),
            Some(best.reevaluated.mean),
        )?;
    }

    let title = format!("{} on {} (seed {})", cfg.agent, cfg.env, summary.seed);
    plot_learning_curve(
        &dir.join("learning_curve.svg"),
        Some(&dir.join("learning_curve.png")),
        &title,
        curve,
        Some(outcome.greedy.mean),
    )?;
    write_json(&dir.join(run_dir::SUMMARY), &summary)?;
    Ok(summary)
}

/// Trains `model` (built on `device`, an autodiff device) on `env` (the environments of
/// `cfg`) with `seed` in `dir`, then evaluates and plots. `model_info` is written to
/// `model.json` (what rebuilds it). A maze runs the continual protocol
/// ([`crate::continual`]).
#[allow(clippy::too_many_arguments)]
pub fn run_seed<M: ActorCritic>(
    model: M,
    model_info: Value,
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    dir: &Path,
    device: &Device,
    opts: &RunOptions,
) -> anyhow::Result<SeedSummary> {
    let files = RunFiles::open(cfg, seed, dir, opts)?;
    let lanes = cfg.ppo.regime.lanes();
    match env {
        EnvSource::Registry(_) => {
            let envs = (0..lanes)
                .map(|_| env.make())
                .collect::<anyhow::Result<Vec<_>>>()?;
            run_with(model, model_info, cfg, env, envs, (), files, device, opts)
        }
        EnvSource::Atari(source) => {
            let (envs, protocol) = crate::atari::training_lanes(source, lanes, dir)?;
            run_with(
                model, model_info, cfg, env, envs, protocol, files, device, opts,
            )
        }
        EnvSource::Maze(source) => {
            let protocol = Continual::new(source.clone(), dir, cfg.eval.lanes)?;
            let envs = protocol.lane_envs(lanes)?;
            run_with(
                model, model_info, cfg, env, envs, protocol, files, device, opts,
            )
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn run_with<M: ActorCritic, P: Protocol<M>>(
    model: M,
    model_info: Value,
    cfg: &ExperimentConfig,
    env: &EnvSource,
    envs: Vec<Box<dyn xlvin_envs::Env + Send>>,
    mut protocol: P,
    files: RunFiles,
    device: &Device,
    opts: &RunOptions,
) -> anyhow::Result<SeedSummary> {
    let seed = files.seed;
    let dir = files.dir.as_path();
    xlvin_kernels::threads::set_threads(opts.threads)?;
    let mut learner = Learner::new(model, envs, cfg.ppo.clone(), seed, device)?;
    // An emulator step costs far more than handing it to a thread; a CartPole step does not.
    learner.set_parallel_lanes(matches!(env, EnvSource::Atari(_)));
    train_loop(&mut learner, &mut protocol, &files, cfg, env, seed, opts)?;

    let progress = learner.progress();
    let finished = run_over(&learner, &protocol);
    let curve = run_dir::read_curve(&files.episodes)?;
    let final_train_return = (!curve.is_empty()).then(|| {
        let tail = &curve[curve.len().saturating_sub(20)..];
        tail.iter().map(|p| p.1).sum::<f64>() / tail.len() as f64
    });
    let summary = SeedSummary {
        agent: cfg.agent.to_string(),
        env: cfg.env.clone(),
        seed,
        backend: cfg.backend.resolve().to_string(),
        finished,
        env_steps: progress.env_steps,
        iterations: progress.iteration,
        updates: progress.updates,
        train_episodes: progress.episodes,
        wall_s: progress.elapsed_s,
        steps_per_s: progress.env_steps as f64 / progress.elapsed_s.max(1e-9),
        final_train_return,
        greedy: None,
        sampled: None,
        best: None,
        run_dir: dir.display().to_string(),
        curriculum: protocol.summary(),
        games: protocol.games(),
    };
    if !finished {
        return Ok(summary);
    }
    finish(
        dir,
        learner.into_model(),
        &model_info,
        cfg,
        env,
        &curve,
        summary,
        device,
    )
}
