//! Compact run records: what a report reads of a finished run, small enough to commit.
//!
//! A run directory holds checkpoints, logs and weights (megabytes); a report needs a few
//! numbers of it: the final greedy evaluation, the best per-update evaluation and its
//! re-evaluation, the per-update evaluation curve, the environment steps and the seconds.
//! [`RunRecord::read`] takes them from a finished run directory; a [`RecordFile`] (one JSON
//! object per line, sorted by cell and seed) keeps them beside the report, so that
//! `--report-only` on a fresh clone, where no run directory exists, rebuilds the report
//! exactly from the committed file ([`gather`]).
//!
//! Floats are written by `serde_json` in their shortest round-trip form, so a record read
//! back is bit-identical to the one written, and so is the report built from it.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};
use xlvin_trainer::run_dir;

/// The best per-update evaluation of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BestRecord {
    /// The update it followed (0-based).
    pub update: usize,
    /// Its greedy mean on the run's evaluation seeds (the maximum over the evaluations).
    pub mean: f64,
    /// The same weights' greedy mean on fresh seeds.
    pub reevaluated: f64,
}

/// What a report needs of one finished run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// The cell (the run directory's parent's name).
    pub cell: String,
    /// The run seed.
    pub seed: u64,
    /// The final policy's greedy mean return.
    pub final_mean: Option<f64>,
    /// The best per-update evaluation (runs with `eval.every > 0`).
    pub best: Option<BestRecord>,
    /// Environment steps of training.
    pub env_steps: u64,
    /// Environment steps of the pretraining the run used (TransE per seed, or the shared
    /// random-policy pretraining, counted for every run that loads it).
    pub pretrain_env_steps: u64,
    /// Training seconds (collection and updates).
    pub train_s: f64,
    /// Seconds spent in the per-update evaluations.
    pub eval_s: f64,
    /// The per-update greedy evaluations: `[update (0-based), env steps, mean]`.
    pub curve: Vec<(usize, u64, f64)>,
    /// The checkout's commit when the record was taken from its run directory (`+dirty`
    /// with uncommitted changes; `unknown` outside a git checkout).
    pub commit: String,
    /// The vector extensions of the CPU the record was taken on (`avx512f`, `avx2`, or
    /// `none`; the runs of a plan run on the machine that reports them unless it was a
    /// cluster's).
    pub cpu: String,
}

impl RunRecord {
    /// The record of the run in `dir` (`<root>/<cell>/seed-<seed>`), or `None` while it has
    /// not finished. `provenance` is `(commit, cpu)`.
    pub fn read(
        dir: &Path,
        cell: &str,
        provenance: &(String, String),
    ) -> anyhow::Result<Option<Self>> {
        let Some(summary) = run_dir::read_finished(dir)? else {
            return Ok(None);
        };
        let evals = run_dir::read_update_evals(dir)?;
        Ok(Some(Self {
            cell: cell.to_string(),
            seed: summary.seed,
            final_mean: summary.greedy.map(|g| g.mean),
            best: summary.best.map(|b| BestRecord {
                update: b.update,
                mean: b.best.mean,
                reevaluated: b.reevaluated.mean,
            }),
            env_steps: summary.env_steps,
            pretrain_env_steps: run_dir::read_model_info(dir)?.pretrain_env_steps(),
            train_s: summary.wall_s,
            eval_s: evals.iter().map(|e| e.seconds).sum(),
            curve: evals
                .iter()
                .map(|e| (e.update, e.env_steps, e.mean))
                .collect(),
            commit: provenance.0.clone(),
            cpu: provenance.1.clone(),
        }))
    }

    /// The mean over the per-update evaluations (the area under the evaluation curve per
    /// evaluation), `None` without any.
    pub fn curve_mean(&self) -> Option<f64> {
        (!self.curve.is_empty())
            .then(|| self.curve.iter().map(|c| c.2).sum::<f64>() / self.curve.len() as f64)
    }
}

/// Mean, standard error and standard deviation over seeds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeedStat {
    /// Mean over seeds.
    pub mean: f64,
    /// Standard error of the mean (NaN with one seed).
    pub se: f64,
    /// Sample standard deviation over seeds (NaN with one seed).
    pub sd: f64,
}

impl SeedStat {
    /// The statistics of `xs` (`None` when empty).
    pub fn of(xs: &[f64]) -> Option<Self> {
        let (mean, se) = crate::study::mean_se(xs)?;
        Some(Self {
            mean,
            se,
            sd: se * (xs.len() as f64).sqrt(),
        })
    }
}

/// `mean ± se` with one decimal (the mean alone with one seed, `-` without any), as every
/// report built on records prints a score.
pub fn pm(x: Option<SeedStat>) -> String {
    match x {
        Some(s) if s.se.is_finite() => format!("{:.1} ± {:.1}", s.mean, s.se),
        Some(s) => format!("{:.1}", s.mean),
        None => "-".into(),
    }
}

/// What a report says of one cell: its records' statistics over seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellStats {
    /// Seeds with a record.
    pub seeds: Vec<u64>,
    /// Seeds planned without one (not run, or not finished).
    pub missing: Vec<u64>,
    /// Final policy (greedy mean).
    pub final_score: Option<SeedStat>,
    /// Best per-update evaluation.
    pub best: Option<SeedStat>,
    /// The best update re-evaluated on fresh seeds.
    pub best_reevaluated: Option<SeedStat>,
    /// Mean over the per-update evaluations.
    pub auc: Option<SeedStat>,
    /// Per-update evaluations per run (mean).
    pub evaluations: f64,
    /// Mean best update (0-based).
    pub best_update: Option<f64>,
    /// PPO's environment transitions per seed (mean).
    pub env_steps: f64,
    /// Pretraining's environment transitions per seed (mean; a shared pretraining is
    /// counted for every seed that loads it).
    pub pretrain_env_steps: f64,
    /// Mean training seconds per run (collection and updates).
    pub train_s: f64,
    /// Mean per-update evaluation seconds per run.
    pub eval_s: f64,
    /// Mean greedy evaluation after each update over seeds, `(update + 1, mean)`.
    pub curve: Vec<(f64, f64)>,
}

impl CellStats {
    /// The statistics of `records` (one cell's), with the `planned` seeds that have none
    /// named as missing.
    pub fn of(planned: &[u64], records: &[&RunRecord]) -> Self {
        let seeds: Vec<u64> = records.iter().map(|r| r.seed).collect();
        let missing = planned
            .iter()
            .copied()
            .filter(|s| !seeds.contains(s))
            .collect();
        let stat = |f: &dyn Fn(&RunRecord) -> Option<f64>| {
            SeedStat::of(&records.iter().filter_map(|r| f(r)).collect::<Vec<_>>())
        };
        let n = records.len().max(1) as f64;
        let mean_of = |f: &dyn Fn(&RunRecord) -> f64| records.iter().map(|r| f(r)).sum::<f64>() / n;
        let mut curve: BTreeMap<usize, (f64, usize)> = BTreeMap::new();
        for r in records {
            for &(update, _, mean) in &r.curve {
                let slot = curve.entry(update).or_insert((0.0, 0));
                slot.0 += mean;
                slot.1 += 1;
            }
        }
        let best_updates: Vec<f64> = records
            .iter()
            .filter_map(|r| r.best.map(|b| b.update as f64))
            .collect();
        Self {
            seeds,
            missing,
            final_score: stat(&|r| r.final_mean),
            best: stat(&|r| r.best.map(|b| b.mean)),
            best_reevaluated: stat(&|r| r.best.map(|b| b.reevaluated)),
            auc: stat(&RunRecord::curve_mean),
            evaluations: mean_of(&|r| r.curve.len() as f64),
            best_update: crate::study::mean_se(&best_updates).map(|(m, _)| m),
            env_steps: mean_of(&|r| r.env_steps as f64),
            pretrain_env_steps: mean_of(&|r| r.pretrain_env_steps as f64),
            train_s: mean_of(&|r| r.train_s),
            eval_s: mean_of(&|r| r.eval_s),
            curve: curve
                .into_iter()
                .map(|(u, (s, k))| ((u + 1) as f64, s / k as f64))
                .collect(),
        }
    }
}

/// `(commit, cpu)` of this checkout and machine, for [`RunRecord::read`].
pub fn provenance(workspace: &Path) -> (String, String) {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .current_dir(workspace)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let commit = match git(&["rev-parse", "--short=12", "HEAD"]) {
        Some(c) => match git(&["status", "--porcelain", "--untracked-files=no"]) {
            Some(s) if !s.is_empty() => format!("{c}+dirty"),
            _ => c,
        },
        None => "unknown".to_string(),
    };
    (commit, cpu_features().to_string())
}

/// The widest vector extension the fused kernels can use here.
pub fn cpu_features() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            return "avx512f";
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            return "avx2";
        }
    }
    "none"
}

/// Where `records` were made: `"N at commit `C` on a CPU with F"` for each distinct
/// (commit, CPU), joined by commas (`"none yet"` without records).
pub fn provenance_line(records: &[RunRecord]) -> String {
    let mut made: BTreeMap<(&str, &str), usize> = BTreeMap::new();
    for r in records {
        *made.entry((r.commit.as_str(), r.cpu.as_str())).or_default() += 1;
    }
    if made.is_empty() {
        return "none yet".to_string();
    }
    made.iter()
        .map(|((c, cpu), n)| format!("{n} at commit `{c}` on a CPU with {cpu}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A file of run records, one JSON object per line, sorted by cell and seed.
#[derive(Debug)]
pub struct RecordFile;

impl RecordFile {
    /// The records in `path` (none when it does not exist); a bad line is an error naming
    /// the file and the line.
    pub fn load(path: &Path) -> anyhow::Result<Vec<RunRecord>> {
        if !path.exists() {
            return Ok(Vec::new());
        }
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        text.lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(i, l)| {
                serde_json::from_str(l)
                    .with_context(|| format!("{} line {}: not a run record", path.display(), i + 1))
            })
            .collect()
    }

    /// Writes `records` to `path`, sorted by cell and seed.
    pub fn save(path: &Path, records: &[RunRecord]) -> anyhow::Result<()> {
        let mut sorted: Vec<&RunRecord> = records.iter().collect();
        sorted.sort_by(|a, b| (&a.cell, a.seed).cmp(&(&b.cell, b.seed)));
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating {}", parent.display()))?;
        }
        run_dir::write_jsonl(path, sorted)
    }
}

/// The records of the planned `(cell, seed)` runs: from the run directory under `out` when
/// it has finished (a fresh record), else from `kept` (the report's committed records),
/// else left out. The result is keyed by `(cell, seed)`.
pub fn gather(
    out: &Path,
    planned: &[(String, u64)],
    kept: &[RunRecord],
    provenance: &(String, String),
) -> anyhow::Result<BTreeMap<(String, u64), RunRecord>> {
    let kept: BTreeMap<(&str, u64), &RunRecord> = kept
        .iter()
        .map(|r| ((r.cell.as_str(), r.seed), r))
        .collect();
    let mut found = BTreeMap::new();
    for (cell, seed) in planned {
        let dir = run_dir::seed_dir(&out.join(cell), *seed);
        let record = match RunRecord::read(&dir, cell, provenance)? {
            Some(r) => Some(r),
            None => kept.get(&(cell.as_str(), *seed)).map(|r| (*r).clone()),
        };
        if let Some(r) = record {
            found.insert((cell.clone(), *seed), r);
        }
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(cell: &str, seed: u64, mean: f64) -> RunRecord {
        RunRecord {
            cell: cell.into(),
            seed,
            final_mean: Some(mean),
            best: Some(BestRecord {
                update: 3,
                mean: mean + 1.0,
                reevaluated: mean + 0.5,
            }),
            env_steps: 220,
            pretrain_env_steps: 0,
            train_s: 1.5,
            eval_s: 0.25,
            curve: vec![(0, 220, 0.1 + 0.2), (1, 220, 1.0 / 3.0), (2, 220, mean)],
            commit: "abc".into(),
            cpu: "avx2".into(),
        }
    }

    #[test]
    fn a_record_file_round_trips_bit_for_bit_and_sorts_its_lines() {
        let dir = xlvin_testkit::scratch_dir("run-record-file");
        let path = dir.join("records.jsonl");
        let records = vec![
            record("b", 1, 7.25),
            record("a", 2, 1e-17),
            record("a", 0, 123.456),
        ];
        RecordFile::save(&path, &records).unwrap();
        let back = RecordFile::load(&path).unwrap();
        let keys: Vec<(&str, u64)> = back.iter().map(|r| (r.cell.as_str(), r.seed)).collect();
        assert_eq!(keys, [("a", 0), ("a", 2), ("b", 1)]);
        for r in &records {
            let b = back
                .iter()
                .find(|b| b.cell == r.cell && b.seed == r.seed)
                .unwrap();
            assert_eq!(b, r);
            assert_eq!(b.curve[0].2.to_bits(), r.curve[0].2.to_bits());
        }
        std::fs::write(&path, "{\"cell\": 3}\n").unwrap();
        let e = RecordFile::load(&path).unwrap_err();
        assert!(
            format!("{e:#}").contains("line 1: not a run record"),
            "{e:#}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_curve_mean_is_the_mean_of_the_evaluations() {
        let r = record("a", 0, 3.0);
        let want = ((0.1 + 0.2) + 1.0 / 3.0 + 3.0) / 3.0;
        assert_eq!(r.curve_mean(), Some(want));
        let empty = RunRecord { curve: vec![], ..r };
        assert_eq!(empty.curve_mean(), None);
    }

    #[test]
    fn gather_prefers_a_finished_run_directory_and_falls_back_to_the_kept_records() {
        let out = xlvin_testkit::scratch_dir("run-record-gather");
        let kept = vec![record("a", 0, 5.0), record("a", 9, 6.0)];
        let planned = vec![("a".to_string(), 0), ("a".to_string(), 1)];
        let found = gather(&out, &planned, &kept, &("c".into(), "none".into())).unwrap();
        // No run directory: seed 0 comes from the kept records, seed 1 is missing and the
        // kept seed 9 is not planned.
        assert_eq!(found.len(), 1);
        assert_eq!(found[&("a".to_string(), 0)], kept[0]);
        std::fs::remove_dir_all(&out).unwrap();
    }
}
