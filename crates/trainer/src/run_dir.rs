//! Reading run directories back: the file names [`crate::run`] writes and typed readers
//! of what the reports need, so that a report is rebuilt from run directories alone.

use std::fs::{self, File};
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::config::ExperimentConfig;
use crate::eval::EvalOutcome;
use crate::plot::{CurvePoint, moving_average};
use crate::records::SeedSummary;
use xlvin_ppo::EvalReport;

/// The run directory of `seed` under an experiment directory `root` (`<root>/seed-<seed>`).
pub fn seed_dir(root: &Path, seed: u64) -> PathBuf {
    root.join(format!("seed-{seed}"))
}

/// The resolved config, written first.
pub const CONFIG: &str = "config.json";
/// One line per PPO update.
pub const METRICS: &str = "metrics.jsonl";
/// One line per finished training episode ([`EpisodeLine`]).
pub const EPISODES: &str = "episodes.jsonl";
/// The latest checkpoint (a directory).
pub const CHECKPOINT: &str = "checkpoint";
/// The final weights (burnpack).
pub const MODEL: &str = "model.bpk";
/// What rebuilds the model ([`ModelInfo`] is the part the reports read).
pub const MODEL_INFO: &str = "model.json";
/// The evaluation of the final policy ([`EvalOutcome`]).
pub const EVAL: &str = "eval.json";
/// The run's [`SeedSummary`], written last.
pub const SUMMARY: &str = "summary.json";
/// One line per evaluation during training ([`UpdateEvalLine`]; with `eval.every > 0`).
pub const UPDATE_EVALS: &str = "evals.jsonl";
/// The weights of the best update so far (a directory: [`BEST_MODEL`], [`BEST_INFO`]).
pub const BEST: &str = "best";
/// The best update's weights (burnpack), inside [`BEST`].
pub const BEST_MODEL: &str = "model.bpk";
/// The best update's [`UpdateEvalLine`], inside [`BEST`].
pub const BEST_INFO: &str = "best.json";
/// The best update's evaluation reproduced from its saved weights and its re-evaluation on
/// fresh seeds ([`BestEval`]).
pub const EVAL_BEST: &str = "eval_best.json";

/// The greedy evaluation after one PPO update, a line of [`UPDATE_EVALS`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UpdateEvalLine {
    /// Global 0-based update index (the evaluation follows this update).
    pub update: usize,
    /// The iteration (rollout) the update trained on.
    pub iteration: usize,
    /// Environment steps of training at that point.
    pub env_steps: u64,
    /// Mean greedy return.
    pub mean: f64,
    /// Population std of the returns.
    pub std: f64,
    /// Episodes.
    pub episodes: usize,
    /// Seconds the evaluation took.
    #[serde(default)]
    pub seconds: f64,
}

/// The best update of a run, evaluated twice from its saved weights: on the evaluation
/// seeds again (which must reproduce the per-update evaluation exactly) and on fresh seeds
/// ([`xlvin_seeds::reeval_env_seed`]) that no earlier evaluation used.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BestEval {
    /// The best per-update evaluation (the first maximum of the mean).
    pub best: UpdateEvalLine,
    /// Evaluations done during training.
    pub evaluations: usize,
    /// The re-evaluation on fresh seeds (greedy).
    pub reevaluated: EvalReport,
}

/// The [`UpdateEvalLine`]s of a run directory, in file order (empty without the file).
pub fn read_update_evals(dir: &Path) -> anyhow::Result<Vec<UpdateEvalLine>> {
    read_jsonl(&dir.join(UPDATE_EVALS))
}

/// Every line of a JSON-lines file as a `T`, in file order (empty when the file does not
/// exist yet); a bad line is an error naming the file and the line number.
pub fn read_jsonl<T: for<'de> Deserialize<'de>>(path: &Path) -> anyhow::Result<Vec<T>> {
    parse_jsonl(path, false)
}

/// Writes `items` to `path` as JSON lines, one object per line in order, replacing the
/// file ([`read_jsonl`] reads it back).
pub fn write_jsonl<'a, T: Serialize + 'a>(
    path: &Path,
    items: impl IntoIterator<Item = &'a T>,
) -> anyhow::Result<()> {
    let mut text = String::new();
    for item in items {
        text.push_str(&serde_json::to_string(item)?);
        text.push('\n');
    }
    fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

/// [`read_jsonl`] of a log that a killed process may have cut: a last line that does not
/// parse is left out (a resume drops it too); any other bad line is an error.
fn read_jsonl_cut<T: for<'de> Deserialize<'de>>(path: &Path) -> anyhow::Result<Vec<T>> {
    parse_jsonl(path, true)
}

/// [`read_jsonl`], leaving out an unterminated last line that does not parse when
/// `cut_tail_ok`.
fn parse_jsonl<T: for<'de> Deserialize<'de>>(
    path: &Path,
    cut_tail_ok: bool,
) -> anyhow::Result<Vec<T>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let cut_tail = cut_tail_ok && !text.is_empty() && !text.ends_with('\n');
    let n = text.lines().count();
    let mut out = Vec::with_capacity(n);
    for (i, line) in text.lines().enumerate() {
        match serde_json::from_str(line) {
            Ok(v) => out.push(v),
            Err(_) if cut_tail && i + 1 == n => {}
            Err(e) => {
                return Err(anyhow::Error::new(e).context(format!(
                    "{} line {}",
                    path.display(),
                    i + 1
                )));
            }
        }
    }
    Ok(out)
}

/// Removes the directory `dir` and everything in it, if it exists.
pub(crate) fn remove_dir_if_exists(dir: &Path) -> anyhow::Result<()> {
    if dir.exists() {
        fs::remove_dir_all(dir).with_context(|| format!("removing {}", dir.display()))?;
    }
    Ok(())
}

/// The best of `evals`: the first one with the largest mean (`None` when empty).
pub fn best_update(evals: &[UpdateEvalLine]) -> Option<UpdateEvalLine> {
    evals
        .iter()
        .copied()
        .fold(None, |best: Option<UpdateEvalLine>, e| match best {
            Some(b) if b.mean >= e.mean => Some(b),
            _ => Some(e),
        })
}

/// One finished training episode, a line of [`EPISODES`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeLine {
    /// The iteration whose rollout finished it.
    pub iteration: usize,
    /// Environment steps of training when that iteration ended.
    pub env_steps: u64,
    /// Undiscounted return.
    #[serde(rename = "return")]
    pub episode_return: f64,
    /// Steps.
    pub length: usize,
    /// Whether it ended by termination (not truncation).
    pub terminated: bool,
}

/// The part of [`MODEL_INFO`] that the reports read.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelInfo {
    /// Environment transitions of the random-policy TransE pretraining (0: none; absent
    /// for agents without one).
    #[serde(default)]
    pub transe_pretrain_env_steps: u64,
    /// Environment transitions of the shared transition-model pretraining the run loaded
    /// (`model.transition_weights`; 0: none).
    #[serde(default)]
    pub transition_pretrain_env_steps: u64,
}

impl ModelInfo {
    /// Every environment transition spent before PPO (both pretrainings).
    pub fn pretrain_env_steps(&self) -> u64 {
        self.transe_pretrain_env_steps + self.transition_pretrain_env_steps
    }
}

/// The `(env steps, return)` points of an episodes file, in file order (empty when the
/// file does not exist yet).
pub fn read_curve(path: &Path) -> anyhow::Result<Vec<CurvePoint>> {
    let lines: Vec<EpisodeLine> = read_jsonl(path)?;
    Ok(lines
        .iter()
        .map(|e| (e.env_steps as f64, e.episode_return))
        .collect())
}

/// Every seed's training episodes under an experiment directory `root`, pooled, sorted by
/// environment steps and smoothed over `20 x seeds` episodes (seeds not run yet are
/// skipped).
pub fn pooled_curve(root: &Path, seeds: &[u64]) -> anyhow::Result<Vec<CurvePoint>> {
    let mut pts = Vec::new();
    for seed in seeds {
        pts.extend(read_curve(&seed_dir(root, *seed).join(EPISODES))?);
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(moving_average(&pts, 20 * seeds.len().max(1)))
}

fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> anyhow::Result<T> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

/// The experiment config and the run seed a run directory's [`CONFIG`] records.
pub fn read_config(dir: &Path) -> anyhow::Result<(ExperimentConfig, u64)> {
    #[derive(Deserialize)]
    struct Record {
        seed: u64,
        config: ExperimentConfig,
    }
    let r: Record = read_json(&dir.join(CONFIG))?;
    Ok((r.config, r.seed))
}

/// The [`SUMMARY`] of a run directory.
pub fn read_summary(dir: &Path) -> anyhow::Result<SeedSummary> {
    read_json(&dir.join(SUMMARY))
}

/// The [`SUMMARY`] of a run directory that says it finished, its logs checked
/// ([`check_logs`]); `None` when the run has no summary yet or did not finish. A run whose
/// logs are out of order or duplicated is an error naming it, never averaged in.
pub fn read_finished(dir: &Path) -> anyhow::Result<Option<SeedSummary>> {
    if !dir.join(SUMMARY).exists() {
        return Ok(None);
    }
    let summary = read_summary(dir)?;
    if !summary.finished {
        return Ok(None);
    }
    check_logs(dir)?;
    Ok(Some(summary))
}

/// Checks that a run directory's logs are what one process writing them in order leaves:
/// [`METRICS`] numbers its updates 0, 1, 2, ... once each, [`UPDATE_EVALS`] names
/// increasing updates, and [`EPISODES`] never goes back in iterations or steps. Two
/// processes appending to one run (a requeued job beside the first) break all three.
pub fn check_logs(dir: &Path) -> anyhow::Result<()> {
    #[derive(Deserialize)]
    struct Update {
        update: u64,
    }
    #[derive(Deserialize)]
    struct Episode {
        iteration: u64,
        env_steps: u64,
    }
    let bad = |file: &str, line: usize, what: String| {
        anyhow::anyhow!(
            "{}: {file} line {line} {what}: its logs are out of order or duplicated (two processes wrote it?); rerun it with --overwrite",
            dir.display()
        )
    };
    for (i, m) in read_jsonl_cut::<Update>(&dir.join(METRICS))?
        .iter()
        .enumerate()
    {
        if m.update != i as u64 {
            return Err(bad(
                METRICS,
                i + 1,
                format!("is update {}, not {i}", m.update),
            ));
        }
    }
    let evals = read_jsonl_cut::<Update>(&dir.join(UPDATE_EVALS))?;
    for (i, pair) in evals.windows(2).enumerate() {
        if pair[1].update <= pair[0].update {
            return Err(bad(
                UPDATE_EVALS,
                i + 2,
                format!(
                    "is update {} after update {}",
                    pair[1].update, pair[0].update
                ),
            ));
        }
    }
    let episodes = read_jsonl_cut::<Episode>(&dir.join(EPISODES))?;
    for (i, pair) in episodes.windows(2).enumerate() {
        if pair[1].iteration < pair[0].iteration || pair[1].env_steps < pair[0].env_steps {
            return Err(bad(
                EPISODES,
                i + 2,
                format!(
                    "goes back to iteration {} (step {}) after iteration {} (step {})",
                    pair[1].iteration, pair[1].env_steps, pair[0].iteration, pair[0].env_steps
                ),
            ));
        }
    }
    Ok(())
}

/// The [`EVAL`] of a run directory.
pub fn read_eval(dir: &Path) -> anyhow::Result<EvalOutcome> {
    read_json(&dir.join(EVAL))
}

/// The [`EVAL_BEST`] of a run directory, when it evaluated during training.
pub fn read_eval_best(dir: &Path) -> anyhow::Result<Option<BestEval>> {
    let path = dir.join(EVAL_BEST);
    if !path.exists() {
        return Ok(None);
    }
    read_json(&path).map(Some)
}

/// The [`ModelInfo`] of a run directory (the default when the run wrote none yet).
pub fn read_model_info(dir: &Path) -> anyhow::Result<ModelInfo> {
    let path = dir.join(MODEL_INFO);
    if !path.exists() {
        return Ok(ModelInfo::default());
    }
    read_json(&path)
}

/// Keeps the lines of a JSONL file whose `key` is below `limit` (what `--resume` does to
/// the logs of a run: back to its checkpoint).
pub fn truncate_jsonl(path: &Path, key: &str, limit: u64) -> anyhow::Result<()> {
    if !path.exists() {
        return Ok(());
    }
    let file = File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let mut kept = Vec::new();
    for line in BufReader::new(file).lines() {
        let line = line?;
        let v: Value = match serde_json::from_str(&line) {
            Ok(v) => v,
            Err(_) => continue, // a line cut by the interruption
        };
        if v.get(key)
            .and_then(Value::as_u64)
            .is_some_and(|k| k < limit)
        {
            kept.push(line);
        }
    }
    let mut text = kept.join("\n");
    if !text.is_empty() {
        text.push('\n');
    }
    // Through a temporary file: a process killed while rewriting leaves the old file.
    let mut tmp = path.as_os_str().to_os_string();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    fs::rename(&tmp, path).with_context(|| format!("rewriting {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(update: usize, mean: f64) -> UpdateEvalLine {
        UpdateEvalLine {
            update,
            iteration: 0,
            env_steps: 100,
            mean,
            std: 0.0,
            episodes: 10,
            seconds: 0.0,
        }
    }

    #[test]
    fn the_best_update_is_the_first_largest_mean() {
        let evals = [line(0, 10.0), line(1, 30.0), line(2, 30.0), line(3, 5.0)];
        assert_eq!(best_update(&evals).unwrap().update, 1);
        assert_eq!(best_update(&[]), None);
    }

    #[test]
    fn an_episodes_file_reads_back_as_its_curve() {
        let dir = std::env::temp_dir().join(format!("xlvin-run-dir-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join(EPISODES);
        let lines = [
            EpisodeLine {
                iteration: 0,
                env_steps: 30,
                episode_return: 12.0,
                length: 12,
                terminated: true,
            },
            EpisodeLine {
                iteration: 0,
                env_steps: 30,
                episode_return: 18.0,
                length: 18,
                terminated: false,
            },
        ];
        let text: String = lines
            .iter()
            .map(|l| serde_json::to_string(l).unwrap() + "\n")
            .collect();
        assert!(text.contains("\"return\":12.0"), "{text}");
        fs::write(&path, text).unwrap();
        assert_eq!(read_curve(&path).unwrap(), vec![(30.0, 12.0), (30.0, 18.0)]);
        assert_eq!(read_curve(&dir.join("none.jsonl")).unwrap(), vec![]);
        assert_eq!(read_model_info(&dir).unwrap(), ModelInfo::default());
        fs::write(&path, "{\"env_steps\": 3}\n").unwrap();
        let e = format!("{:#}", read_curve(&path).unwrap_err());
        assert!(
            e.starts_with(&format!("{} line 1: missing field", path.display())),
            "{e}"
        );
    }
}
