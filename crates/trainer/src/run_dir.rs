//! Reading run directories back: the file names [`crate::run`] writes and typed readers
//! of what the reports need, so that a report is rebuilt from run directories alone.

use std::fs::{self, File};
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::{Deserialize, Serialize};

use crate::eval::EvalOutcome;
use crate::plot::{CurvePoint, moving_average};
use crate::run::SeedSummary;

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
}

/// The `(env steps, return)` points of an episodes file, in file order (empty when the
/// file does not exist yet).
pub fn read_curve(path: &Path) -> anyhow::Result<Vec<CurvePoint>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let file = File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let mut pts = Vec::new();
    for (i, line) in BufReader::new(file).lines().enumerate() {
        let e: EpisodeLine = serde_json::from_str(&line?)
            .with_context(|| format!("{} line {}", path.display(), i + 1))?;
        pts.push((e.env_steps as f64, e.episode_return));
    }
    Ok(pts)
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

/// The [`SUMMARY`] of a run directory.
pub fn read_summary(dir: &Path) -> anyhow::Result<SeedSummary> {
    read_json(&dir.join(SUMMARY))
}

/// The [`EVAL`] of a run directory.
pub fn read_eval(dir: &Path) -> anyhow::Result<EvalOutcome> {
    read_json(&dir.join(EVAL))
}

/// The [`ModelInfo`] of a run directory (the default when the run wrote none yet).
pub fn read_model_info(dir: &Path) -> anyhow::Result<ModelInfo> {
    let path = dir.join(MODEL_INFO);
    if !path.exists() {
        return Ok(ModelInfo::default());
    }
    read_json(&path)
}

#[cfg(test)]
mod tests {
    use super::*;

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
