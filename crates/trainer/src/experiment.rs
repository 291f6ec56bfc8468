//! An experiment: every seed of a config, then the aggregate over seeds.
//!
//! Writes `<out>/<name>/summary.json` and `<out>/<name>/summary.md` (a markdown table, one
//! row per seed plus the mean over seeds) after the last seed.

use std::fmt::Write as _;
use std::fs;

use anyhow::Context;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use xlvin_ppo::eval::mean_std;

use crate::agent::train_agent;
use crate::config::ExperimentConfig;
use crate::envs::EnvSource;
use crate::records::{EvalSummary, SeedSummary};
use crate::run::{RunOptions, seed_dir};
use crate::run_dir;

/// Evaluations of several seeds pooled: over all their episodes, and over the seeds'
/// means.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pooled {
    /// Mean over all episodes of all seeds.
    pub mean: f64,
    /// Population std over all those episodes.
    pub std: f64,
    /// Episodes in total.
    pub episodes: usize,
    /// Mean over seeds of each seed's mean.
    pub seed_mean: f64,
    /// Population std over seeds of the seeds' means.
    pub seed_std: f64,
}

impl Pooled {
    /// Pools per-seed summaries exactly from their means, stds and counts (`None` when
    /// there are none): the pooled variance is the count-weighted mean of
    /// `std^2 + mean^2` minus the pooled mean squared.
    pub fn from_seeds(seeds: &[EvalSummary]) -> Option<Self> {
        let n: usize = seeds.iter().map(|s| s.episodes).sum();
        if seeds.is_empty() || n == 0 {
            return None;
        }
        let w = |s: &EvalSummary| s.episodes as f64 / n as f64;
        let mean: f64 = seeds.iter().map(|s| w(s) * s.mean).sum();
        let second: f64 = seeds
            .iter()
            .map(|s| w(s) * (s.std * s.std + s.mean * s.mean))
            .sum();
        let means: Vec<f64> = seeds.iter().map(|s| s.mean).collect();
        let (seed_mean, seed_std) = mean_std(&means);
        Some(Self {
            mean,
            std: (second - mean * mean).max(0.0).sqrt(),
            episodes: n,
            seed_mean,
            seed_std,
        })
    }
}

/// The aggregate of an experiment's seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExperimentSummary {
    /// Agent name.
    pub agent: String,
    /// Environment id.
    pub env: String,
    /// Seeds run.
    pub seeds: Vec<u64>,
    /// Mean greedy return over all evaluation episodes of all seeds.
    pub eval_mean: f64,
    /// Population std over all those episodes.
    pub eval_std: f64,
    /// Evaluation episodes in total.
    pub eval_episodes: usize,
    /// Mean over seeds of each seed's greedy mean.
    pub seed_mean: f64,
    /// Population std over seeds of the greedy means (the paper's "± over seeds").
    pub seed_std: f64,
    /// Sampled-policy mean over all episodes, when evaluated.
    pub sampled_mean: Option<f64>,
    /// Sampled-policy std over all episodes.
    pub sampled_std: Option<f64>,
    /// The best per-update evaluation of every seed, pooled (runs with `eval.every > 0`).
    #[serde(default)]
    pub best: Option<Pooled>,
    /// The best update's weights of every seed re-evaluated on fresh seeds, pooled.
    #[serde(default)]
    pub best_reevaluated: Option<Pooled>,
    /// Training environment steps, all seeds.
    pub env_steps: u64,
    /// Training seconds, all seeds (evaluation excluded).
    pub wall_s: f64,
    /// `env_steps / wall_s`.
    pub steps_per_s: f64,
    /// Per-seed results.
    pub runs: Vec<SeedSummary>,
}

impl ExperimentSummary {
    /// The `--json` line of `cargo xtask train`: `eval_*` the final policy, `eval_best_*`
    /// the best per-update evaluation and `eval_best_reeval_*` its re-evaluation (pooled
    /// over all seeds' episodes; null without evaluation during training).
    pub fn json_line(&self) -> Value {
        json!({
            "agent": self.agent,
            "env": self.env,
            "seeds": self.seeds,
            "eval_mean": self.eval_mean,
            "eval_std": self.eval_std,
            "eval_episodes": self.eval_episodes,
            "eval_best_mean": self.best.map(|b| b.mean),
            "eval_best_std": self.best.map(|b| b.std),
            "eval_best_reeval_mean": self.best_reevaluated.map(|b| b.mean),
            "eval_best_reeval_std": self.best_reevaluated.map(|b| b.std),
            "env_steps": self.env_steps,
            "wall_s": self.wall_s,
            "steps_per_s": self.steps_per_s,
        })
    }
}

/// Aggregates finished runs; `greedy_returns[i]` (and `sampled_returns[i]`) are the
/// per-episode returns of `runs[i]`.
pub fn aggregate(
    runs: Vec<SeedSummary>,
    greedy_returns: &[Vec<f64>],
    sampled_returns: &[Vec<f64>],
) -> ExperimentSummary {
    let all: Vec<f64> = greedy_returns.iter().flatten().copied().collect();
    let (eval_mean, eval_std) = mean_std(&all);
    let seed_means: Vec<f64> = runs
        .iter()
        .filter_map(|r| r.greedy.map(|g| g.mean))
        .collect();
    let (seed_mean, seed_std) = mean_std(&seed_means);
    let sampled: Vec<f64> = sampled_returns.iter().flatten().copied().collect();
    let (sm, ss) = mean_std(&sampled);
    let env_steps = runs.iter().map(|r| r.env_steps).sum();
    let wall_s: f64 = runs.iter().map(|r| r.wall_s).sum();
    let bests: Vec<_> = runs.iter().filter_map(|r| r.best).collect();
    let all_best = !bests.is_empty() && bests.len() == runs.len();
    let best = all_best
        .then(|| Pooled::from_seeds(&bests.iter().map(|b| b.best).collect::<Vec<_>>()))
        .flatten();
    let best_reevaluated = all_best
        .then(|| Pooled::from_seeds(&bests.iter().map(|b| b.reevaluated).collect::<Vec<_>>()))
        .flatten();
    ExperimentSummary {
        agent: runs.first().map(|r| r.agent.clone()).unwrap_or_default(),
        env: runs.first().map(|r| r.env.clone()).unwrap_or_default(),
        seeds: runs.iter().map(|r| r.seed).collect(),
        eval_mean,
        eval_std,
        eval_episodes: all.len(),
        seed_mean,
        seed_std,
        sampled_mean: (!sampled.is_empty()).then_some(sm),
        sampled_std: (!sampled.is_empty()).then_some(ss),
        best,
        best_reevaluated,
        env_steps,
        wall_s,
        steps_per_s: env_steps as f64 / wall_s.max(1e-9),
        runs,
    }
}

/// A markdown table of the summary: one row per seed and the mean over seeds. Runs
/// evaluated during training add two columns: the best per-update evaluation (and its
/// update) and that update's weights re-evaluated on fresh seeds.
pub fn markdown_table(s: &ExperimentSummary) -> String {
    let fmt =
        |m: Option<(f64, f64)>| m.map_or("-".to_string(), |(a, b)| format!("{a:.1} ± {b:.1}"));
    let with_best = s.best.is_some();
    let mut out = String::new();
    let _ = writeln!(out, "## {} on {}\n", s.agent, s.env);
    let (best_head, best_rule) = if with_best {
        (" best greedy (update) | best re-evaluated |", "---:|---:|")
    } else {
        ("", "")
    };
    let _ = writeln!(
        out,
        "| seed | greedy return |{best_head} sampled return | final train return (last 20) | env steps | train s | steps/s |"
    );
    let _ = writeln!(out, "|---:|---:|{best_rule}---:|---:|---:|---:|---:|");
    for r in &s.runs {
        let best = match (with_best, r.best) {
            (false, _) => String::new(),
            (true, None) => " - | - |".to_string(),
            (true, Some(b)) => format!(
                " {} ({}) | {} |",
                fmt(Some((b.best.mean, b.best.std))),
                b.update,
                fmt(Some((b.reevaluated.mean, b.reevaluated.std)))
            ),
        };
        let _ = writeln!(
            out,
            "| {} | {} |{best} {} | {} | {} | {:.1} | {:.0} |",
            r.seed,
            fmt(r.greedy.map(|g| (g.mean, g.std))),
            fmt(r.sampled.map(|g| (g.mean, g.std))),
            r.final_train_return
                .map_or("-".into(), |x| format!("{x:.1}")),
            r.env_steps,
            r.wall_s,
            r.steps_per_s
        );
    }
    let best = match (s.best, s.best_reevaluated) {
        (Some(b), Some(r)) => format!(
            " {} | {} |",
            fmt(Some((b.seed_mean, b.seed_std))),
            fmt(Some((r.seed_mean, r.seed_std)))
        ),
        _ if with_best => " - | - |".to_string(),
        _ => String::new(),
    };
    let _ = writeln!(
        out,
        "| **mean over {} seeds** | {} |{best} {} | | {} | {:.1} | {:.0} |",
        s.runs.len(),
        fmt(Some((s.seed_mean, s.seed_std))),
        fmt(s.sampled_mean.map(|m| {
            let means: Vec<f64> = s
                .runs
                .iter()
                .filter_map(|r| r.sampled.map(|x| x.mean))
                .collect();
            (m, mean_std(&means).1)
        })),
        s.env_steps,
        s.wall_s,
        s.steps_per_s
    );
    let _ = writeln!(
        out,
        "\nGreedy return of the final policy over all {} evaluation episodes: {:.1} ± {:.1} (± is the std over episodes; the seed row's ± is the std over seed means).",
        s.eval_episodes, s.eval_mean, s.eval_std
    );
    if let (Some(b), Some(r)) = (s.best, s.best_reevaluated) {
        let _ = writeln!(
            out,
            "Best over the per-update evaluations (the authors' \"largest average reward\"): {:.1} ± {:.1} over all {} episodes; the same weights re-evaluated on fresh seeds: {:.1} ± {:.1}.",
            b.mean, b.std, b.episodes, r.mean, r.std
        );
    }
    out
}

/// With `--resume`, a seed whose run finished under the same config is not trained again:
/// its `summary.json` is reused.
pub fn finished_run(
    cfg: &ExperimentConfig,
    dir: &std::path::Path,
    opts: &RunOptions,
) -> Option<SeedSummary> {
    if !opts.resume {
        return None;
    }
    let summary = run_dir::read_summary(dir).ok()?;
    let old: Value =
        serde_json::from_str(&fs::read_to_string(dir.join(run_dir::CONFIG)).ok()?).ok()?;
    let now = serde_json::to_value(cfg).ok()?;
    let same = crate::run::RUN_KEYS
        .iter()
        .chain(&["eval"])
        .all(|k| old["config"][*k] == now[*k]);
    (summary.finished && same && dir.join(run_dir::EVAL).exists()).then_some(summary)
}

/// Runs every seed of `cfg` (on `cfg.backend`) and writes the aggregate.
pub fn run_experiment(
    cfg: &ExperimentConfig,
    opts: &RunOptions,
) -> anyhow::Result<ExperimentSummary> {
    cfg.validate()?;
    let env = EnvSource::new(cfg, &opts.configs)?;
    crate::agent::check_model_table(cfg, &env)?;
    let device = cfg.backend.train_device()?;
    let mut runs = Vec::with_capacity(cfg.seeds.len());
    let mut greedy = Vec::new();
    let mut sampled = Vec::new();
    for &seed in &cfg.seeds {
        let dir = seed_dir(cfg, &opts.out_dir, seed);
        let summary = match finished_run(cfg, &dir, opts) {
            Some(done) => done,
            None => train_agent(cfg, &env, seed, &dir, &device, opts)
                .with_context(|| format!("seed {seed} in {}", dir.display()))?,
        };
        if summary.finished {
            let eval = run_dir::read_eval(&dir)?;
            greedy.push(eval.greedy.returns);
            sampled.push(eval.sampled.map(|s| s.returns).unwrap_or_default());
        }
        runs.push(summary);
    }
    let summary = aggregate(runs, &greedy, &sampled);
    if summary.runs.iter().all(|r| r.finished) {
        let root = opts.out_dir.join(cfg.run_name());
        fs::write(
            root.join(run_dir::SUMMARY),
            serde_json::to_string_pretty(&summary)? + "\n",
        )?;
        fs::write(root.join("summary.md"), markdown_table(&summary))?;
    }
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::records::EvalSummary;

    fn run(seed: u64, mean: f64) -> SeedSummary {
        SeedSummary {
            agent: "ppo".into(),
            env: "CartPole-v0".into(),
            seed,
            backend: "flex".into(),
            finished: true,
            env_steps: 1000,
            iterations: 1,
            updates: 100,
            train_episodes: 10,
            wall_s: 2.0,
            steps_per_s: 500.0,
            final_train_return: Some(20.0),
            greedy: Some(EvalSummary {
                mean,
                std: 0.0,
                episodes: 2,
            }),
            sampled: None,
            best: None,
            run_dir: String::new(),
            curriculum: None,
            games: None,
        }
    }

    #[test]
    fn pooling_from_means_and_stds_equals_pooling_the_episodes() {
        let a = [1.0, 3.0, 8.0];
        let b = [10.0, 20.0];
        let summary = |xs: &[f64]| {
            let (mean, std) = mean_std(xs);
            EvalSummary {
                mean,
                std,
                episodes: xs.len(),
            }
        };
        let p = Pooled::from_seeds(&[summary(&a), summary(&b)]).unwrap();
        let all: Vec<f64> = a.iter().chain(&b).copied().collect();
        let (mean, std) = mean_std(&all);
        assert!((p.mean - mean).abs() < 1e-12);
        assert!((p.std - std).abs() < 1e-12);
        assert_eq!(p.episodes, 5);
        assert!((p.seed_mean - 9.5).abs() < 1e-12); // (4 + 15) / 2
        assert_eq!(Pooled::from_seeds(&[]), None);
    }

    #[test]
    fn aggregate_pools_episodes_and_reports_the_spread_over_seeds() {
        let s = aggregate(
            vec![run(0, 10.0), run(1, 30.0)],
            &[vec![10.0, 10.0], vec![20.0, 40.0]],
            &[],
        );
        assert_eq!(s.eval_episodes, 4);
        assert!((s.eval_mean - 20.0).abs() < 1e-12);
        assert!((s.eval_std - 150f64.sqrt()).abs() < 1e-12);
        assert!((s.seed_mean - 20.0).abs() < 1e-12);
        assert!((s.seed_std - 10.0).abs() < 1e-12);
        assert_eq!(s.env_steps, 2000);
        assert!((s.steps_per_s - 500.0).abs() < 1e-9);
        assert_eq!(s.sampled_mean, None);
        let line = s.json_line();
        assert!(line["eval_best_mean"].is_null());
        for key in [
            "agent",
            "env",
            "seeds",
            "eval_mean",
            "eval_std",
            "eval_episodes",
            "env_steps",
            "wall_s",
            "steps_per_s",
        ] {
            assert!(line.get(key).is_some(), "{key}");
        }
        let md = markdown_table(&s);
        assert!(md.contains("| 1 | 30.0 ± 0.0 |"), "{md}");
        assert!(md.contains("20.0 ± 10.0"), "{md}");
    }
}
