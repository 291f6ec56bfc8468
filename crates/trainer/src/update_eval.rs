//! Evaluation during training: the greedy policy after every `eval.every`-th PPO update,
//! the best update's weights, and their re-evaluation on fresh seeds.
//!
//! Three numbers come out of a run evaluated this way, and every table labels them:
//!
//! - **final**: the policy after the last update, evaluated on the run's evaluation seeds
//!   ([`crate::eval`]; what runs without `eval.every` report too);
//! - **best**: the largest mean over the per-update evaluations (the authors' "largest
//!   average reward"; the first maximum when tied), every evaluation on the *same* seeds
//!   as the final one, so the updates are compared on equal episodes;
//! - **best, re-evaluated**: the best update's saved weights evaluated again on
//!   [`xlvin_seeds::reeval_env_seed`]s, disjoint from every earlier evaluation. Its gap to
//!   *best* is the selection bias of taking a maximum over noisy evaluations.
//!
//! Files (see [`crate::run_dir`]): `evals.jsonl` (one [`UpdateEvalLine`] per evaluation),
//! `best/model.bpk` + `best/best.json` (the best as of the last checkpoint),
//! `eval_best.json` ([`BestEval`], at the end). A best found since the last checkpoint
//! waits in `best.pending/`; each checkpoint takes the best so far into itself
//! (`checkpoint/best/`) and then publishes it as `best/`, and a resume restores `best/`
//! from the checkpoint, so that the best weights always match the evaluations that the
//! resumed run keeps, wherever the process was killed. Before re-evaluating, the saved
//! weights are evaluated once more on the evaluation seeds and must reproduce the recorded
//! mean exactly, so a stale or mismatched `best/` is an error rather than a silent number.
//!
//! Cost: an evaluation plays `eval.episodes` episodes on `eval.lanes` lanes in lock-step
//! (one batched forward per step for all running lanes); with 100 lanes a CartPole
//! evaluation is at most 200 forwards of a batch of 100.

use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use burn::tensor::Device;
use xlvin_ppo::{ActorCritic, UpdateStats};

use crate::config::{EvalConfig, ExperimentConfig};
use crate::envs::EnvSource;
use crate::eval::{eval_seeds, evaluate_greedy, reeval_seeds};
use crate::run_dir::{self, BestEval, UpdateEvalLine, remove_dir_if_exists};

/// The state of evaluation during one run: which updates to evaluate, the lines of the
/// current iteration (written once its environment-step count is known) and the best.
#[derive(Debug)]
pub struct UpdateEvals {
    every: usize,
    env: EnvSource,
    eval: EvalConfig,
    seeds: Vec<u64>,
    dir: PathBuf,
    best: Option<UpdateEvalLine>,
    /// Evaluations of the running iteration (their `env_steps` still 0).
    pending: Vec<UpdateEvalLine>,
    /// The best of `pending` beats `best`.
    pending_best: Option<UpdateEvalLine>,
}

impl UpdateEvals {
    /// The evaluator of run `seed` of `cfg` in `dir`; `None` when `cfg.eval.every == 0`.
    /// When `resuming`, `evals.jsonl` is first cut back to the updates before
    /// `updates_done` (those the checkpoint holds) and the best so far is re-read from it.
    pub fn open(
        cfg: &ExperimentConfig,
        env: &EnvSource,
        seed: u64,
        dir: &Path,
        resuming: bool,
        updates_done: usize,
    ) -> anyhow::Result<Option<Self>> {
        if cfg.eval.every == 0 {
            return Ok(None);
        }
        let path = dir.join(run_dir::UPDATE_EVALS);
        remove_dir_if_exists(&dir.join(STAGED))?;
        let best = if resuming {
            crate::run_dir::truncate_jsonl(&path, "update", updates_done as u64)?;
            let checkpoint = dir.join(run_dir::CHECKPOINT);
            // Runs checkpointed before the best went into the checkpoint keep their `best/`.
            if checkpoint.join(run_dir::BEST).exists() {
                publish_best(dir, &checkpoint)?;
            }
            run_dir::best_update(&run_dir::read_update_evals(dir)?)
        } else {
            File::create(&path).with_context(|| format!("creating {}", path.display()))?;
            remove_dir_if_exists(&dir.join(run_dir::BEST))?;
            None
        };
        Ok(Some(Self {
            every: cfg.eval.every,
            env: env.clone(),
            eval: cfg.eval.clone(),
            seeds: eval_seeds(seed, cfg.eval.episodes),
            dir: dir.to_path_buf(),
            best,
            pending: Vec::new(),
            pending_best: None,
        }))
    }

    /// Called after every update with the updated (autodiff) `model`: evaluates it when
    /// the update is an `every`-th one and keeps its weights when they beat the best.
    pub fn after_update<M: ActorCritic>(
        &mut self,
        model: &M,
        stats: &UpdateStats,
        device: &Device,
    ) -> anyhow::Result<()> {
        if !(stats.update + 1).is_multiple_of(self.every) {
            return Ok(());
        }
        let t0 = std::time::Instant::now();
        let report = evaluate_greedy(&model.valid(), &self.env, &self.eval, &self.seeds, device)?;
        let line = UpdateEvalLine {
            update: stats.update,
            iteration: stats.iteration,
            env_steps: 0, // filled in by `end_iteration`
            mean: report.mean,
            std: report.std,
            episodes: report.episodes,
            seconds: t0.elapsed().as_secs_f64(),
        };
        let leader = self.pending_best.or(self.best);
        if leader.is_none_or(|b| line.mean > b.mean) {
            self.save_best_weights(model)?;
            self.pending_best = Some(line);
        }
        self.pending.push(line);
        Ok(())
    }

    /// Writes `model` into `best.pending/model.bpk` (through a temporary file).
    fn save_best_weights<M: ActorCritic>(&self, model: &M) -> anyhow::Result<()> {
        let best_dir = self.dir.join(STAGED);
        fs::create_dir_all(&best_dir)
            .with_context(|| format!("creating {}", best_dir.display()))?;
        let tmp = best_dir.join("model.tmp.bpk");
        model
            .clone()
            .save_file(&tmp)
            .map_err(|e| anyhow::anyhow!("saving {}: {e:?}", tmp.display()))?;
        let path = best_dir.join(run_dir::BEST_MODEL);
        fs::rename(&tmp, &path).with_context(|| format!("moving weights into {}", path.display()))
    }

    /// Ends an iteration that reached `env_steps` environment steps: appends its
    /// evaluations to `evals.jsonl` and records the new best, if any.
    pub fn end_iteration(&mut self, env_steps: u64) -> anyhow::Result<()> {
        let path = self.dir.join(run_dir::UPDATE_EVALS);
        let file = OpenOptions::new()
            .append(true)
            .create(true)
            .open(&path)
            .with_context(|| format!("opening {}", path.display()))?;
        let mut out = BufWriter::new(file);
        for mut line in self.pending.drain(..) {
            line.env_steps = env_steps;
            writeln!(out, "{}", serde_json::to_string(&line)?)?;
        }
        out.flush()?;
        crate::fault::point("evaluation");
        if let Some(mut best) = self.pending_best.take() {
            best.env_steps = env_steps;
            let info = self.dir.join(STAGED).join(run_dir::BEST_INFO);
            fs::write(&info, serde_json::to_string_pretty(&best)? + "\n")
                .with_context(|| format!("writing {}", info.display()))?;
            self.best = Some(best);
        }
        Ok(())
    }

    /// Copies the best so far (found since the last checkpoint, else the published one)
    /// into the checkpoint being written at `checkpoint`.
    pub fn save_into(&self, checkpoint: &Path) -> anyhow::Result<()> {
        let staged = self.dir.join(STAGED);
        let published = self.dir.join(run_dir::BEST);
        let source = if staged.join(run_dir::BEST_INFO).exists() {
            staged
        } else if published.join(run_dir::BEST_INFO).exists() {
            published
        } else {
            return Ok(());
        };
        copy_files(&source, &checkpoint.join(run_dir::BEST))
    }

    /// Once `checkpoint` is in place: publishes its best as `best/` and drops
    /// `best.pending/`.
    pub fn publish(&self, checkpoint: &Path) -> anyhow::Result<()> {
        if checkpoint.join(run_dir::BEST).exists() {
            publish_best(&self.dir, checkpoint)?;
        }
        remove_dir_if_exists(&self.dir.join(STAGED))
    }
}

/// Where a best found since the last checkpoint waits for the next one.
const STAGED: &str = "best.pending";

/// `dir/best` := `checkpoint/best`, through `dir/best.tmp` (a process killed in between
/// leaves the checkpoint's copy, which the resume publishes again).
fn publish_best(dir: &Path, checkpoint: &Path) -> anyhow::Result<()> {
    let tmp = dir.join("best.tmp");
    remove_dir_if_exists(&tmp)?;
    copy_files(&checkpoint.join(run_dir::BEST), &tmp)?;
    let best = dir.join(run_dir::BEST);
    remove_dir_if_exists(&best)?;
    fs::rename(&tmp, &best).with_context(|| format!("moving {} into place", best.display()))
}

/// Copies the files of `from` (no subdirectories) into a new directory `to`.
fn copy_files(from: &Path, to: &Path) -> anyhow::Result<()> {
    fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    for entry in fs::read_dir(from).with_context(|| format!("reading {}", from.display()))? {
        let path = entry?.path();
        if path.is_file() {
            let target = to.join(path.file_name().expect("a file has a name"));
            fs::copy(&path, &target)
                .with_context(|| format!("copying {} to {}", path.display(), target.display()))?;
        }
    }
    Ok(())
}

/// At the end of a finished run in `dir` whose `evals.jsonl` holds `evals`: loads the best
/// update's weights into `model` (any instance of the run's architecture), checks that they
/// reproduce that update's evaluation exactly, re-evaluates them on fresh seeds and writes
/// `eval_best.json`. `None` when the run did not evaluate during training.
pub fn reevaluate_best<M: ActorCritic>(
    dir: &Path,
    evals: &[UpdateEvalLine],
    model: M,
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    device: &Device,
) -> anyhow::Result<Option<BestEval>> {
    let Some(best) = run_dir::best_update(evals) else {
        return Ok(None);
    };
    let best_dir = dir.join(run_dir::BEST);
    let info_path = best_dir.join(run_dir::BEST_INFO);
    let saved: UpdateEvalLine = serde_json::from_str(
        &fs::read_to_string(&info_path)
            .with_context(|| format!("reading {}", info_path.display()))?,
    )
    .with_context(|| format!("parsing {}", info_path.display()))?;
    if saved.update != best.update || saved.mean != best.mean {
        bail!(
            "{} holds update {} but {} says the best is update {}: rerun with --overwrite",
            best_dir.display(),
            saved.update,
            run_dir::UPDATE_EVALS,
            best.update
        );
    }
    let weights = best_dir.join(run_dir::BEST_MODEL);
    let policy = model
        .try_load_file(&weights)
        .map_err(|e| anyhow::anyhow!("loading {}: {e:?}", weights.display()))?
        .valid();
    let again = evaluate_greedy(
        &policy,
        env,
        &cfg.eval,
        &eval_seeds(seed, best.episodes),
        device,
    )?;
    if again.mean != best.mean {
        bail!(
            "the weights in {} evaluate to {} on the evaluation seeds, but update {} recorded {}",
            weights.display(),
            again.mean,
            best.update,
            best.mean
        );
    }
    let reevaluated = evaluate_greedy(
        &policy,
        env,
        &cfg.eval,
        &reeval_seeds(seed, best.episodes),
        device,
    )?;
    let out = BestEval {
        best,
        evaluations: evals.len(),
        reevaluated,
    };
    let path = dir.join(run_dir::EVAL_BEST);
    fs::write(&path, serde_json::to_string_pretty(&out)? + "\n")
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(Some(out))
}
