//! The controls that decide whether XLVIN's gain comes from value-iteration pretraining.
//!
//! On one environment and one protocol (the transition pretraining and the score), beside
//! the table's `ppo-latent`, `xlvin-r` and `xlvin-cp` cells, XLVIN-R runs with
//! ([`Control`]):
//!
//! - the executor's weights **random and untrained**, frozen as the pretrained ones are;
//! - the executor's output replaced by **random features** of its width and scale, and by
//!   **zeros** (`xlvin_agent::ExecutorOutput`);
//! - the executor pretrained on **Erdős–Rényi** graphs (the other families: random graphs
//!   are `xlvin-r`'s own, CartPole trees `xlvin-cp`'s).
//!
//! Each is compared with `ppo-latent` (does it still beat the planner-less baseline?) and
//! with the pretrained `xlvin-r` (does it lose what pretraining gave?); `xlvin-r` and
//! `xlvin-cp` are compared with `ppo-latent` too. A comparison is a two-sided permutation
//! test of the difference of the seed means ([`permutation_p`]: unpaired, seeded, so the
//! report is deterministic), and the p-values of every comparison of the report are
//! corrected together with Holm–Bonferroni ([`holm`]); a difference *survives* when its
//! corrected p-value is below [`ALPHA`].
//!
//! The runs share the paper table's run directories (same `--out`), so the baselines are
//! the table's runs; the records of every cell the report reads are committed beside it.

use std::fmt::Write as _;
use std::path::Path;

use rand::SeedableRng;
use rand::seq::SliceRandom;
use serde::{Deserialize, Serialize};
use xlvin_trainer::config::AgentKind;

use crate::paper_table::{
    Control, PaperTable, PaperTableOptions, TableCell, cells_from_records, cells_report, plan_cells,
};
use crate::plan::StudyPlan;
use crate::report_file::write_keeping_analysis;
use crate::run_record::{RecordFile, RunRecord, pm, provenance_line};
use crate::study::Pretraining;

/// The family-wise error rate of the report.
pub const ALPHA: f64 = 0.05;

/// Resamples of each permutation test.
pub const RESAMPLES: usize = 20_000;

/// The score a comparison reads of each run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Score {
    /// The final policy's greedy mean.
    Final,
    /// The best per-update evaluation's weights re-evaluated on fresh seeds.
    BestReevaluated,
}

impl Score {
    /// Its name in reports and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Final => "final",
            Self::BestReevaluated => "best-reevaluated",
        }
    }

    fn of(self, r: &RunRecord) -> Option<f64> {
        match self {
            Self::Final => r.final_mean,
            Self::BestReevaluated => r.best.map(|b| b.reevaluated),
        }
    }
}

/// What the controls cover.
#[derive(Debug, Clone)]
pub struct ControlsOptions {
    /// The table's options: its `envs` are the controls' environments (the agents are not
    /// read), its seeds and `out` the runs'.
    pub table: PaperTableOptions,
    /// The protocol's transition pretraining.
    pub pretraining: Pretraining,
    /// The protocol's score.
    pub score: Score,
}

fn cell(
    env: &str,
    agent: AgentKind,
    pretraining: Pretraining,
    control: Option<Control>,
) -> TableCell {
    TableCell {
        env: env.to_string(),
        agent,
        pretraining,
        control,
    }
}

/// The cells of the controls on `env`: the baselines `ppo-latent`, `xlvin-r`, `xlvin-cp`,
/// then `xlvin-r` under every [`Control`].
pub fn control_cells(env: &str, pretraining: Pretraining) -> Vec<TableCell> {
    let mut cells = vec![
        cell(env, AgentKind::PpoLatent, pretraining, None),
        cell(env, AgentKind::XlvinR, pretraining, None),
        cell(env, AgentKind::XlvinCp, pretraining, None),
    ];
    cells.extend(
        Control::ALL
            .iter()
            .map(|&c| cell(env, AgentKind::XlvinR, pretraining, Some(c))),
    );
    cells
}

fn all_cells(opts: &ControlsOptions) -> Vec<TableCell> {
    opts.table
        .envs
        .iter()
        .flat_map(|e| control_cells(e, opts.pretraining))
        .collect()
}

/// The plan: the table's setup that the cells need, then every (cell, seed); the baseline
/// runs are the table's (skipped when the table ran them).
pub fn controls_plan(opts: &ControlsOptions) -> anyhow::Result<StudyPlan<TableCell>> {
    crate::paper_table::validate(&PaperTableOptions {
        agents: vec![AgentKind::PpoLatent, AgentKind::XlvinR, AgentKind::XlvinCp],
        ..opts.table.clone()
    })?;
    plan_cells(&opts.table, &all_cells(opts))
}

/// One comparison of two cells.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// The cell compared.
    pub cell: String,
    /// The cell it is compared with.
    pub baseline: String,
    /// Seeds of each.
    pub seeds: (usize, usize),
    /// Difference of the seed means (cell - baseline).
    pub diff: f64,
    /// Its standard error (`sqrt(se_a^2 + se_b^2)`).
    pub se: f64,
    /// The permutation test's two-sided p-value.
    pub p: f64,
    /// The Holm–Bonferroni corrected p-value over every comparison of the report.
    pub p_holm: f64,
    /// Whether `p_holm < ALPHA`.
    pub survives: bool,
}

/// The two-sided permutation p-value of the difference of the means of `a` and `b`:
/// the share of `resamples` random relabellings (seeded by `seed`) whose absolute
/// difference is at least the observed one, counting the observed labelling once
/// (`(k + 1) / (resamples + 1)`, never 0).
pub fn permutation_p(a: &[f64], b: &[f64], resamples: usize, seed: u64) -> f64 {
    let mean = |xs: &[f64]| xs.iter().sum::<f64>() / xs.len() as f64;
    let observed = (mean(a) - mean(b)).abs();
    let mut pooled: Vec<f64> = a.iter().chain(b).copied().collect();
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut at_least = 0usize;
    for _ in 0..resamples {
        pooled.shuffle(&mut rng);
        let (x, y) = pooled.split_at(a.len());
        // A tolerance for the float sums of the same values in another order.
        if (mean(x) - mean(y)).abs() >= observed - 1e-9 * (1.0 + observed) {
            at_least += 1;
        }
    }
    (at_least + 1) as f64 / (resamples + 1) as f64
}

/// Holm–Bonferroni adjusted p-values, in the order of `ps`: the i-th smallest of m is
/// multiplied by `m - i` (0-based i), made non-decreasing in that order, capped at 1.
pub fn holm(ps: &[f64]) -> Vec<f64> {
    let m = ps.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&i, &j| ps[i].total_cmp(&ps[j]));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        running = running.max(((m - rank) as f64 * ps[i]).min(1.0));
        adjusted[i] = running;
    }
    adjusted
}

/// The controls' report: the rows of every cell and the comparisons.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlsReport {
    /// The rows and records (as the paper table's).
    pub table: PaperTable,
    /// The comparisons, in report order.
    pub comparisons: Vec<Comparison>,
    /// The protocol.
    pub pretraining: Pretraining,
    /// The score compared.
    pub score: Score,
}

/// The comparisons of the report: on every environment, each of `xlvin-r`, `xlvin-cp` and
/// the controls against `ppo-latent`, then `xlvin-cp` and the controls against `xlvin-r`;
/// cells without two seeds on both sides are left out. Holm–Bonferroni over all of them.
pub fn comparisons(
    table: &PaperTable,
    envs: &[String],
    pretraining: Pretraining,
    score: Score,
) -> Vec<Comparison> {
    let scores = |c: &TableCell| -> Vec<f64> {
        let name = c.name();
        table
            .records
            .iter()
            .filter(|r| r.cell == name)
            .filter_map(|r| score.of(r))
            .collect()
    };
    let mut out = Vec::new();
    for env in envs {
        let cells = control_cells(env, pretraining);
        let (latent, xlvin) = (&cells[0], &cells[1]);
        let pairs = cells[1..]
            .iter()
            .map(|c| (c, latent))
            .chain(cells[2..].iter().map(|c| (c, xlvin)));
        for (c, base) in pairs {
            let (a, b) = (scores(c), scores(base));
            if a.len() < 2 || b.len() < 2 {
                continue;
            }
            let ((ma, sa), (mb, sb)) = (
                crate::study::mean_se(&a).unwrap_or_default(),
                crate::study::mean_se(&b).unwrap_or_default(),
            );
            // One seed per comparison, derived from its position: deterministic.
            let p = permutation_p(&a, &b, RESAMPLES, out.len() as u64);
            out.push(Comparison {
                cell: c.name(),
                baseline: base.name(),
                seeds: (a.len(), b.len()),
                diff: ma - mb,
                se: (sa * sa + sb * sb).sqrt(),
                p,
                p_holm: f64::NAN,
                survives: false,
            });
        }
    }
    let adjusted = holm(&out.iter().map(|c| c.p).collect::<Vec<_>>());
    for (c, p) in out.iter_mut().zip(adjusted) {
        c.p_holm = p;
        c.survives = p < ALPHA;
    }
    out
}

/// Rebuilds the report from the run directories and the records kept beside `report`.
pub fn controls_report(
    opts: &ControlsOptions,
    report: &Path,
    provenance: &(String, String),
) -> anyhow::Result<ControlsReport> {
    let table = cells_report(&opts.table, &all_cells(opts), report, provenance)?;
    Ok(report_of(opts, table))
}

/// The report of `records` alone.
pub fn controls_from_records(opts: &ControlsOptions, records: Vec<RunRecord>) -> ControlsReport {
    report_of(
        opts,
        cells_from_records(&opts.table, &all_cells(opts), records),
    )
}

fn report_of(opts: &ControlsOptions, table: PaperTable) -> ControlsReport {
    ControlsReport {
        comparisons: comparisons(&table, &opts.table.envs, opts.pretraining, opts.score),
        table,
        pretraining: opts.pretraining,
        score: opts.score,
    }
}

fn label(name: &str) -> String {
    format!("`{name}`")
}

/// A p-value with four decimals, or in scientific notation below 0.001 (a permutation
/// p-value is never 0).
fn p_value(p: f64) -> String {
    if p < 1e-3 {
        format!("{p:.1e}")
    } else {
        format!("{p:.4}")
    }
}

/// The generated part of the report.
pub fn markdown(report: &ControlsReport, path: &Path, command: &str) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Controls: does XLVIN's gain come from value-iteration pretraining?\n"
    );
    let _ = writeln!(
        md,
        "Generated by `{command}` from its run records (`--report-only` rebuilds it; the\n\
         records are committed in `{}`). Runs: {}. Protocol: transition pretraining **{}**, score\n\
         **{}** (greedy, 100 episodes). Every entry: mean over seeds ± standard error.\n\
         Comparisons: two-sided permutation tests of the difference of the seed means\n\
         ({RESAMPLES} resamples), Holm–Bonferroni over the {} comparisons of this report;\n\
         **survives**: corrected p < {ALPHA}.\n",
        crate::paper_table::records_path(Path::new(
            path.file_name().map_or(Path::new("controls.md"), Path::new)
        ))
        .display(),
        provenance_line(&report.table.records),
        match report.pretraining {
            Pretraining::None => "none",
            Pretraining::Shared => "random-policy episodes",
        },
        report.score.name(),
        report.comparisons.len()
    );
    let _ = writeln!(
        md,
        "| cell | seeds | final | best, re-eval | AUC | PPO steps | pretraining steps |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
    for r in &report.table.rows {
        let _ = writeln!(
            md,
            "| {} | {}/{} | {} | {} | {} | {:.0} | {:.0} |",
            label(&r.name),
            r.stats.seeds.len(),
            r.stats.seeds.len() + r.stats.missing.len(),
            pm(r.stats.final_score),
            pm(r.stats.best_reevaluated),
            pm(r.stats.auc),
            r.stats.env_steps,
            r.stats.pretrain_env_steps
        );
    }
    let _ = writeln!(md, "\n## Comparisons\n");
    let _ = writeln!(
        md,
        "| cell | against | seeds | difference | p | p (Holm) | survives |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---|");
    for c in &report.comparisons {
        let _ = writeln!(
            md,
            "| {} | {} | {} vs {} | {:+.1} ± {:.1} | {} | {} | {} |",
            label(&c.cell),
            label(&c.baseline),
            c.seeds.0,
            c.seeds.1,
            c.diff,
            c.se,
            p_value(c.p),
            p_value(c.p_holm),
            if c.survives { "**yes**" } else { "no" }
        );
    }
    md
}

/// Writes the report (keeping its analysis) and its records beside it.
pub fn write_controls_markdown(
    report: &ControlsReport,
    path: &Path,
    command: &str,
) -> anyhow::Result<()> {
    RecordFile::save(
        &crate::paper_table::records_path(path),
        &report.table.records,
    )?;
    write_keeping_analysis(path, &(markdown(report, path, command) + "\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holm_multiplies_by_the_remaining_count_and_stays_monotone() {
        // Sorted: 0.01 (x4 = 0.04), 0.02 (x3 = 0.06), 0.03 (x2 = 0.06), 0.5 (x1 = 0.5).
        let adj = holm(&[0.03, 0.5, 0.01, 0.02]);
        let want = [0.06, 0.5, 0.04, 0.06];
        for (a, w) in adj.iter().zip(want) {
            assert!((a - w).abs() < 1e-12, "{adj:?}");
        }
        // Monotone step-down: a later smaller product takes the earlier larger one.
        let adj = holm(&[0.04, 0.011]);
        assert!((adj[1] - 0.022).abs() < 1e-12 && (adj[0] - 0.04).abs() < 1e-12);
        assert_eq!(holm(&[0.9, 0.8]), vec![1.0, 1.0]);
    }

    #[test]
    fn the_permutation_test_separates_shifted_samples_and_not_equal_ones() {
        let a: Vec<f64> = (0..10).map(|i| 100.0 + i as f64).collect();
        let b: Vec<f64> = (0..10).map(|i| 50.0 + i as f64).collect();
        // No relabelling reaches the observed difference: p = 1 / (N + 1).
        assert_eq!(permutation_p(&a, &b, 999, 1), 1.0 / 1000.0);
        // Identical samples: every relabelling is at least as extreme (difference 0).
        assert_eq!(permutation_p(&a, &a, 999, 1), 1.0);
        // Exact for a tiny case: a = [1, 2], b = [3, 4]: of the 6 splits, 2 reach |diff| = 2.
        let p = permutation_p(&[1.0, 2.0], &[3.0, 4.0], 60_000, 7);
        assert!((p - 1.0 / 3.0).abs() < 0.01, "{p}");
        assert_eq!(permutation_p(&a, &b, 500, 3), permutation_p(&a, &b, 500, 3));
    }

    #[test]
    fn the_controls_are_seven_cells_each_compared_with_its_baselines() {
        let cells = control_cells("CartPole-v0", Pretraining::None);
        let names: Vec<String> = cells.iter().map(TableCell::name).collect();
        assert_eq!(names[0], "cartpole-v0.ppo-latent.pre-none");
        assert_eq!(names[1], "cartpole-v0.xlvin-r.pre-none");
        assert_eq!(names[2], "cartpole-v0.xlvin-cp.pre-none");
        assert_eq!(
            names[3],
            "cartpole-v0.xlvin-r.pre-none.control-random-executor"
        );
        assert_eq!(names.len(), 7);
        let opts = ControlsOptions {
            table: PaperTableOptions {
                envs: vec!["CartPole-v0".into()],
                agents: vec![],
                seeds: Some(vec![0, 1, 2]),
                out: "/runs/t".into(),
                overrides: vec![],
                configs: xlvin_trainer::config::ConfigDir::workspace(),
            },
            pretraining: Pretraining::None,
            score: Score::BestReevaluated,
        };
        let plan = controls_plan(&opts).unwrap();
        assert_eq!(plan.runs.len(), 21);
        let setup: Vec<String> = plan.setup.iter().map(|c| c.shell()).collect();
        assert!(
            setup
                .iter()
                .any(|s| s.contains("executor-random-untrained") && s.ends_with("--epochs 0")),
            "{setup:?}"
        );
        assert!(
            setup.iter().any(|s| s.contains("erdos-renyi.toml")),
            "{setup:?}"
        );
        let zeros = plan
            .runs
            .iter()
            .find(|r| r.0.control == Some(Control::Zeros))
            .unwrap();
        assert!(zeros.2.shell().contains("model.executor_output=\"zeros\""));
        // Records of 3 seeds per cell: 6 against ppo-latent + 5 against xlvin-r, Holm over
        // all 11.
        let mut records = Vec::new();
        for (i, c) in cells.iter().enumerate() {
            for seed in 0..3u64 {
                records.push(RunRecord {
                    cell: c.name(),
                    seed,
                    final_mean: Some(100.0 + 10.0 * i as f64 + seed as f64),
                    best: Some(crate::run_record::BestRecord {
                        update: 0,
                        mean: 150.0,
                        reevaluated: 100.0 + 10.0 * i as f64 + seed as f64,
                    }),
                    env_steps: 200,
                    pretrain_env_steps: 0,
                    train_s: 1.0,
                    eval_s: 1.0,
                    curve: vec![],
                    commit: "c".into(),
                    cpu: "none".into(),
                });
            }
        }
        let report = controls_from_records(&opts, records);
        assert_eq!(report.comparisons.len(), 11);
        let first = &report.comparisons[0];
        assert_eq!(first.cell, "cartpole-v0.xlvin-r.pre-none");
        assert!((first.diff - 10.0).abs() < 1e-12);
        assert!(report.comparisons.iter().all(|c| c.p_holm >= c.p));
        let md = markdown(
            &report,
            Path::new("docs/controls.md"),
            "cargo xtask reproduce controls",
        );
        assert!(md.contains("`controls/records.jsonl`"), "{md}");
        assert!(
            md.contains("Holm–Bonferroni over the 11 comparisons"),
            "{md}"
        );
    }
}
