//! The CartPole-v0 protocol study: where XLVIN's reported gain comes from, factor by factor.
//!
//! A [`Cell`] is one combination of the factors, for one agent:
//!
//! | factor | levels | how it is set |
//! |---|---|---|
//! | transition pretraining | `none` / `shared` (50,000 random-policy episodes, one file for all seeds) | `model.transition_weights` |
//! | PPO phase | `ours` (`configs/lowdata/cartpole-v0.toml`) / `authors` (`configs/authors/ppo-phase.toml`) | the first config layer |
//! | planner wiring (XLVIN only) | `ours` / `authors` (`configs/wiring/authors.toml`) / `per-action` (`configs/wiring/per-action.toml`) / `authors-orthogonal-heads` (the authors' wiring with our head initialisation) | a `[model]` layer, and the executor pretrained for it |
//!
//! Agents: `ppo` (the MLP agent: no transition model, so no pretraining level), `ppo-latent`
//! (the same encoder and TransE loss without a planner: the baseline XLVIN must beat),
//! `xlvin-r`, `xlvin-cp`. Every cell evaluates the greedy policy on 100 episodes after
//! every PPO update (`eval.every = 1`), so each run reports final, best and best
//! re-evaluated ([`xlvin_trainer::update_eval`]).
//!
//! **Runs are processes.** Each (cell, seed) is one `cargo xtask train` command whose run
//! directory `<out>/<cell>/seed-<seed>` is its key: the command is idempotent (a finished
//! run is skipped, an interrupted one resumes, a run killed before its first checkpoint
//! starts over). [`StudyPlan`] holds the commands; `--jobs N` runs them N at a time here,
//! `--plan FILE` writes them for GNU parallel or a Slurm job array, and the report is
//! rebuilt from the run directories alone ([`study_report`]), so a laptop run and a cluster
//! run of the same plan give the same report. The setup commands (the executors and the
//! shared transition model, each guarded by a test of its output) run first, once.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use serde::{Deserialize, Serialize};
use xlvin_graph::GraphFamily;

use crate::paper_table::records_path;
use crate::plan::{PlanCommand, StudyPlan, executor_sets};
use crate::report_file::write_keeping_analysis;
use crate::run_record::{CellStats, RecordFile, RunRecord, SeedStat, gather, pm};
use xlvin_trainer::config::{AgentKind, ConfigDir};
use xlvin_trainer::plot::{CurvePoint, plot_comparison};

/// The environment of the study.
pub const STUDY_ENV: &str = "CartPole-v0";

/// The study's seeds when none are named (`cargo xtask reproduce cartpole-protocol`).
pub const DEFAULT_SEEDS: std::ops::Range<u64> = 0..20;

/// Transition-model pretraining.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Pretraining {
    /// None: the encoder and transition model start from their initial weights.
    None,
    /// The shared random-policy pretraining (`cargo xtask pretrain-transition`).
    Shared,
}

/// The PPO phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PpoPhase {
    /// `configs/lowdata/cartpole-v0.toml`: 1 env, 10 whole episodes, 100 refreshed updates.
    Ours,
    /// `configs/authors/ppo-phase.toml`: 15 auto-resetting envs until 10 episodes end, 100
    /// updates of one epoch with everything fixed at collection.
    Authors,
}

/// The planner wiring of an XLVIN agent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Wiring {
    /// Constant `(P = 1, gamma)` edges through the pretrained edge block, frozen executor.
    Ours,
    /// `configs/wiring/authors.toml`: one-hot action edges through a trainable projection,
    /// latents re-added, the executor pretrained their way and fine-tuned.
    Authors,
    /// `configs/wiring/per-action.toml`: the authors' wiring, heads also reading the root's
    /// children.
    PerAction,
    /// `configs/wiring/authors-orthogonal-heads.toml`: the authors' wiring with this
    /// project's head initialisation (orthogonal, near-uniform initial policy) instead of
    /// PyTorch's default: isolates the head initialisation.
    AuthorsOrthogonalHeads,
}

fn kebab<T: Serialize>(v: T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// One combination of the factors for one agent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Cell {
    /// The agent.
    pub agent: AgentKind,
    /// Transition pretraining (always `None` for `ppo`).
    pub pretraining: Pretraining,
    /// The PPO phase.
    pub phase: PpoPhase,
    /// The planner wiring (XLVIN agents only).
    pub wiring: Option<Wiring>,
}

/// The agents of the study.
pub const STUDY_AGENTS: [AgentKind; 4] = [
    AgentKind::Ppo,
    AgentKind::PpoLatent,
    AgentKind::XlvinR,
    AgentKind::XlvinCp,
];

impl Cell {
    /// Every cell of the factorial for `agents`.
    pub fn all(agents: &[AgentKind]) -> Vec<Cell> {
        let mut cells = Vec::new();
        for &agent in agents {
            let pretraining: &[Pretraining] = match agent {
                AgentKind::Ppo => &[Pretraining::None],
                _ => &[Pretraining::None, Pretraining::Shared],
            };
            let wirings: &[Option<Wiring>] = match agent.variant().and_then(|v| v.executor_graphs())
            {
                Some(_) => &[
                    Some(Wiring::Ours),
                    Some(Wiring::Authors),
                    Some(Wiring::PerAction),
                    Some(Wiring::AuthorsOrthogonalHeads),
                ],
                None => &[None],
            };
            for &pretraining in pretraining {
                for phase in [PpoPhase::Ours, PpoPhase::Authors] {
                    for &wiring in wirings {
                        cells.push(Cell {
                            agent,
                            pretraining,
                            phase,
                            wiring,
                        });
                    }
                }
            }
        }
        cells
    }

    /// The run-directory name: `<agent>.pre-<p>.ppo-<phase>[.wiring-<w>]`.
    pub fn name(&self) -> String {
        let mut name = format!(
            "{}.pre-{}.ppo-{}",
            self.agent,
            kebab(self.pretraining),
            kebab(self.phase)
        );
        if let Some(w) = self.wiring {
            let _ = write!(name, ".wiring-{}", kebab(w));
        }
        name
    }

    /// The executor's graph family (XLVIN agents).
    fn graphs(&self) -> Option<GraphFamily> {
        self.agent.variant().and_then(|v| v.executor_graphs())
    }

    /// The config layers of the cell, relative to the workspace root.
    pub fn layers(&self) -> Vec<PathBuf> {
        let mut layers = vec![PathBuf::from(match self.phase {
            PpoPhase::Ours => "configs/lowdata/cartpole-v0.toml",
            PpoPhase::Authors => "configs/authors/ppo-phase.toml",
        })];
        layers.push(PathBuf::from(format!("configs/agents/{}.toml", self.agent)));
        match self.wiring {
            Some(Wiring::Authors) => layers.push("configs/wiring/authors.toml".into()),
            Some(Wiring::PerAction) => layers.push("configs/wiring/per-action.toml".into()),
            Some(Wiring::AuthorsOrthogonalHeads) => {
                layers.push("configs/wiring/authors-orthogonal-heads.toml".into())
            }
            Some(Wiring::Ours) | None => {}
        }
        layers
    }

    /// The executor directory this cell's agent needs under the study's `out`, with the
    /// pretraining config that creates it (relative to the workspace root).
    pub fn executor(&self, out: &Path) -> Option<(PathBuf, PathBuf)> {
        let graphs = self.graphs()?;
        Some(match self.wiring {
            Some(Wiring::Authors | Wiring::PerAction | Wiring::AuthorsOrthogonalHeads) => (
                out.join(format!("executor-authors-{graphs}")),
                PathBuf::from(format!("configs/executor/authors-{graphs}.toml")),
            ),
            _ => (
                out.join(format!("executor-{graphs}")),
                PathBuf::from(format!("configs/executor/{graphs}.toml")),
            ),
        })
    }
}

/// The shared transition model's directory under the study's `out`.
pub fn transition_dir(out: &Path) -> PathBuf {
    out.join(format!("transition-{}", STUDY_ENV.to_ascii_lowercase()))
}

/// The settings every run of the study gets (beside its layers).
pub const STUDY_SETTINGS: [&str; 3] = ["eval.every=1", "eval.lanes=100", "eval.sampled=false"];

/// What the study covers and where it writes.
#[derive(Debug, Clone)]
pub struct StudyOptions {
    /// Agents (default [`STUDY_AGENTS`]).
    pub agents: Vec<AgentKind>,
    /// Seeds of every cell.
    pub seeds: Vec<u64>,
    /// Root of the study's run directories (absolute, so commands run from anywhere).
    pub out: PathBuf,
    /// Extra overrides for every run (`KEY=VALUE`).
    pub overrides: Vec<String>,
    /// Where the config files are.
    pub configs: ConfigDir,
}

/// The plan of the study.
pub fn study_plan(opts: &StudyOptions) -> StudyPlan<Cell> {
    let cells = Cell::all(&opts.agents);
    let mut setup = Vec::new();
    let mut executors: BTreeMap<PathBuf, PathBuf> = BTreeMap::new();
    for c in &cells {
        if let Some((dir, config)) = c.executor(&opts.out) {
            executors.insert(dir, config);
        }
    }
    for (dir, config) in &executors {
        setup.push(PlanCommand::pretrain_executor(
            dir,
            &opts.configs.resolve(config),
        ));
    }
    if cells.iter().any(|c| c.pretraining == Pretraining::Shared) {
        let dir = transition_dir(&opts.out);
        setup.push(PlanCommand {
            args: vec![
                "pretrain-transition".into(),
                "--env".into(),
                STUDY_ENV.into(),
                "--out".into(),
                dir.display().to_string(),
            ],
            done_when: Some(dir.join("summary.json")),
            run_dir: None,
        });
    }
    // Seed-major: a study stopped part-way has every cell at fewer seeds rather than some
    // cells complete and others empty.
    let mut runs = Vec::new();
    for &seed in &opts.seeds {
        for c in &cells {
            let mut sets: Vec<String> = vec![format!("name=\"{}\"", c.name())];
            sets.extend(STUDY_SETTINGS.iter().map(|s| s.to_string()));
            if let Some((dir, config)) = c.executor(&opts.out) {
                sets.extend(executor_sets(&dir, &opts.configs.resolve(&config)));
            }
            if c.pretraining == Pretraining::Shared {
                sets.push(format!(
                    "model.transition_weights=\"{}\"",
                    transition_dir(&opts.out).display()
                ));
            }
            sets.extend(opts.overrides.iter().cloned());
            let layers: Vec<PathBuf> = c.layers().iter().map(|l| opts.configs.resolve(l)).collect();
            let cmd = PlanCommand::train(&layers, sets, seed, &opts.out, &c.name());
            runs.push((*c, seed, cmd));
        }
    }
    StudyPlan { setup, runs }
}

/// `1234567` -> `"1,234,567"`, as the study reports print step counts.
pub(crate) fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// Mean and standard error (sample std / sqrt(n)) of `xs`.
pub fn mean_se(xs: &[f64]) -> Option<(f64, f64)> {
    let n = xs.len();
    if n == 0 {
        return None;
    }
    let mean = xs.iter().sum::<f64>() / n as f64;
    if n == 1 {
        return Some((mean, f64::NAN));
    }
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    Some((mean, (var / n as f64).sqrt()))
}

/// One cell's numbers over its finished seeds, rebuilt from its run records.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellResult {
    /// The cell.
    pub cell: Cell,
    /// Its name.
    pub name: String,
    /// Its records' statistics (final, best, re-evaluated; steps, seconds, curve).
    #[serde(flatten)]
    pub stats: CellStats,
}

/// One cell's result from `records` (the study's, any cell's).
pub fn cell_result(cell: Cell, seeds: &[u64], records: &[RunRecord]) -> CellResult {
    let name = cell.name();
    let mine: Vec<&RunRecord> = records.iter().filter(|r| r.cell == name).collect();
    CellResult {
        cell,
        name,
        stats: CellStats::of(seeds, &mine),
    }
}

/// An XLVIN cell beside the `ppo-latent` cell of the same pretraining and PPO phase.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// The XLVIN cell's name.
    pub xlvin: String,
    /// The baseline cell's name.
    pub baseline: String,
    /// `(difference of means, its standard error)` for final, best and re-evaluated.
    pub final_diff: Option<(f64, f64)>,
    /// Best.
    pub best_diff: Option<(f64, f64)>,
    /// Best, re-evaluated.
    pub reeval_diff: Option<(f64, f64)>,
}

fn diff(a: Option<SeedStat>, b: Option<SeedStat>) -> Option<(f64, f64)> {
    let (a, b) = (a?, b?);
    Some((a.mean - b.mean, (a.se * a.se + b.se * b.se).sqrt()))
}

/// Every XLVIN cell against its same-data `ppo-latent` cell.
pub fn comparisons(results: &[CellResult]) -> Vec<Comparison> {
    let mut out = Vec::new();
    for r in results.iter().filter(|r| r.cell.wiring.is_some()) {
        let Some(base) = results.iter().find(|b| {
            b.cell.agent == AgentKind::PpoLatent
                && b.cell.pretraining == r.cell.pretraining
                && b.cell.phase == r.cell.phase
        }) else {
            continue;
        };
        out.push(Comparison {
            xlvin: r.name.clone(),
            baseline: base.name.clone(),
            final_diff: diff(r.stats.final_score, base.stats.final_score),
            best_diff: diff(r.stats.best, base.stats.best),
            reeval_diff: diff(r.stats.best_reevaluated, base.stats.best_reevaluated),
        });
    }
    out
}

/// The study's report: every cell and every comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyReport {
    /// Cells in plan order.
    pub cells: Vec<CellResult>,
    /// XLVIN against the same-encoder baseline.
    pub comparisons: Vec<Comparison>,
    /// The records behind the cells.
    pub records: Vec<RunRecord>,
}

/// Rebuilds the report of the plan's cells from the run directories under `opts.out` and,
/// for runs without one, the records kept beside `report` ([`crate::run_record::gather`]).
pub fn study_report(
    opts: &StudyOptions,
    report: &Path,
    provenance: &(String, String),
) -> anyhow::Result<StudyReport> {
    let cells = Cell::all(&opts.agents);
    let kept = RecordFile::load(&records_path(report))?;
    let planned: Vec<(String, u64)> = opts
        .seeds
        .iter()
        .flat_map(|&s| cells.iter().map(move |c| (c.name(), s)))
        .collect();
    let records: Vec<RunRecord> = gather(&opts.out, &planned, &kept, provenance)?
        .into_values()
        .collect();
    Ok(report_from_records(opts, records))
}

/// The report of the plan's cells from `records` alone.
pub fn report_from_records(opts: &StudyOptions, records: Vec<RunRecord>) -> StudyReport {
    let cells: Vec<CellResult> = Cell::all(&opts.agents)
        .into_iter()
        .map(|c| cell_result(c, &opts.seeds, &records))
        .collect();
    let comparisons = comparisons(&cells);
    StudyReport {
        cells,
        comparisons,
        records,
    }
}

fn flag(d: Option<(f64, f64)>) -> String {
    match d {
        Some((m, s)) if s.is_finite() && s > 0.0 && m.abs() > 2.0 * s => {
            format!("**{m:+.1} ± {s:.1}**")
        }
        Some((m, s)) => format!("{m:+.1} ± {s:.1}"),
        None => "-".into(),
    }
}

/// Writes the markdown report (keeping everything from [`crate::report_file::ANALYSIS_MARKER`] on in an
/// existing file), its plots in `results/` beside it and its run records in
/// [`records_path`] (`<stem>/records.jsonl`), from which `--report-only` rebuilds it where
/// the run directories are gone.
pub fn write_study_markdown(
    report: &StudyReport,
    path: &Path,
    command: &str,
    seeds: &[u64],
) -> anyhow::Result<()> {
    let plot_dir = path.with_file_name("results");
    std::fs::create_dir_all(&plot_dir)
        .with_context(|| format!("creating {}", plot_dir.display()))?;
    let mut md = String::new();
    let _ = writeln!(md, "# The CartPole-v0 protocol study\n");
    let _ = writeln!(
        md,
        "Generated by `{command}` from its run records (`--report-only` rebuilds it: from the run\n\
         directories, else from the records written beside this report). Runs: {}.\n\
         Every cell: {} seeds planned; greedy policy; 100 evaluation episodes per evaluation,\n\
         after every PPO update. **final**: the policy after the last update; **best**: the\n\
         maximum over the per-update evaluations (the authors' \"largest average reward\");\n\
         **re-eval**: the best update's weights on 100 fresh episodes (disjoint seeds). Each\n\
         entry: mean over seeds ± standard error. \"PPO steps\": environment transitions of the\n\
         PPO phase per seed; \"pretrain steps\": those of the shared transition-model\n\
         pretraining (random policy), which every seed of the cell used. Time: mean seconds per\n\
         run in training (collection + updates) and in the per-update evaluations.\n",
        crate::run_record::provenance_line(&report.records),
        seeds.len()
    );
    let _ = writeln!(
        md,
        "| cell | agent | pretraining | PPO phase | wiring | seeds | final | best | re-eval | best update | PPO steps | pretrain steps | train s | eval s |"
    );
    let _ = writeln!(
        md,
        "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for r in &report.cells {
        let _ = writeln!(
            md,
            "| `{}` | {} | {} | {} | {} | {}{} | {} | {} | {} | {} | {:.0} | {:.0} | {:.1} | {:.1} |",
            r.name,
            r.cell.agent,
            kebab(r.cell.pretraining),
            kebab(r.cell.phase),
            r.cell.wiring.map_or("-".into(), kebab),
            r.stats.seeds.len(),
            if r.stats.missing.is_empty() {
                String::new()
            } else {
                format!(" ({} missing)", r.stats.missing.len())
            },
            pm(r.stats.final_score),
            pm(r.stats.best),
            pm(r.stats.best_reevaluated),
            r.stats
                .best_update
                .map_or("-".into(), |u| format!("{u:.0}")),
            r.stats.env_steps,
            r.stats.pretrain_env_steps,
            r.stats.train_s,
            r.stats.eval_s
        );
    }
    let _ = writeln!(
        md,
        "\n## XLVIN against the same-encoder baseline (`ppo-latent`, same data)\n\n\
         Difference of the means ± its standard error; **bold** where it exceeds two standard errors.\n"
    );
    let _ = writeln!(
        md,
        "| XLVIN cell | baseline cell | final | best | re-eval |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|");
    for c in &report.comparisons {
        let _ = writeln!(
            md,
            "| `{}` | `{}` | {} | {} | {} |",
            c.xlvin,
            c.baseline,
            flag(c.final_diff),
            flag(c.best_diff),
            flag(c.reeval_diff)
        );
    }
    let _ = writeln!(
        md,
        "\n## Greedy evaluation after each update (mean over seeds)\n"
    );
    for phase in [PpoPhase::Ours, PpoPhase::Authors] {
        for pre in [Pretraining::None, Pretraining::Shared] {
            let series: Vec<(String, Vec<CurvePoint>)> = report
                .cells
                .iter()
                .filter(|r| {
                    r.cell.phase == phase
                        && (r.cell.pretraining == pre || r.cell.agent == AgentKind::Ppo)
                        && !r.stats.curve.is_empty()
                })
                .map(|r| {
                    let label = match r.cell.wiring {
                        Some(w) => format!("{} ({} wiring)", r.cell.agent, kebab(w)),
                        None => r.cell.agent.to_string(),
                    };
                    (label, r.stats.curve.clone())
                })
                .collect();
            if series.is_empty() {
                continue;
            }
            let file = plot_dir.join(format!(
                "protocol-ppo-{}-pre-{}.svg",
                kebab(phase),
                kebab(pre)
            ));
            plot_comparison(
                &file,
                &format!(
                    "CartPole-v0, PPO phase {}, pretraining {}",
                    kebab(phase),
                    kebab(pre)
                ),
                ("PPO updates", "greedy evaluation mean"),
                &series,
            )?;
            let rel = file
                .strip_prefix(path.parent().unwrap_or(Path::new(".")))
                .unwrap_or(&file);
            let _ = writeln!(
                md,
                "![PPO phase {}, pretraining {}]({})\n",
                kebab(phase),
                kebab(pre),
                rel.display()
            );
        }
    }
    RecordFile::save(&records_path(path), &report.records)?;
    write_keeping_analysis(path, &(md + "\n"))
}

/// Checks that `seeds` and `agents` are usable.
pub fn validate(opts: &StudyOptions) -> anyhow::Result<()> {
    if opts.seeds.is_empty() {
        bail!("the study needs at least one seed");
    }
    if opts.agents.is_empty() {
        bail!("the study needs at least one agent");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_factorial_has_thirty_eight_cells_with_unique_names() {
        let cells = Cell::all(&STUDY_AGENTS);
        // ppo: 2 phases; ppo-latent: 2 x 2; each XLVIN: 2 x 2 x 4.
        assert_eq!(cells.len(), 2 + 4 + 16 + 16);
        let mut names: Vec<String> = cells.iter().map(Cell::name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 38);
        assert!(names.contains(&"xlvin-r.pre-shared.ppo-authors.wiring-per-action".to_string()));
        assert!(names.contains(&"ppo.pre-none.ppo-ours".to_string()));
    }

    #[test]
    fn every_layer_of_every_cell_exists() {
        let configs = ConfigDir::workspace();
        for c in Cell::all(&STUDY_AGENTS) {
            for l in c.layers() {
                assert!(
                    configs.resolve(&l).exists(),
                    "{}: {}",
                    c.name(),
                    l.display()
                );
            }
            if let Some((_, cfg)) = c.executor(Path::new("/tmp")) {
                assert!(configs.resolve(&cfg).exists(), "{}", cfg.display());
            }
        }
    }

    #[test]
    fn shell_lines_quote_what_the_shell_would_split() {
        let c = PlanCommand {
            args: vec!["train".into(), "--set".into(), "name=\"a b\"".into()],
            done_when: Some(PathBuf::from("/r/x y")),
            run_dir: None,
        };
        assert_eq!(
            c.shell(),
            "test -e '/r/x y' || cargo xtask train --set 'name=\"a b\"'"
        );
    }

    #[test]
    fn the_report_rebuilds_from_the_records_written_beside_it() {
        let dir = xlvin_testkit::scratch_dir("study-records");
        let opts = StudyOptions {
            agents: vec![AgentKind::Ppo],
            seeds: vec![0, 1, 2],
            out: dir.join("no-runs"),
            overrides: vec![],
            configs: ConfigDir::workspace(),
        };
        let record = |seed: u64, mean: f64| RunRecord {
            cell: "ppo.pre-none.ppo-ours".into(),
            seed,
            final_mean: Some(mean),
            best: None,
            env_steps: 230,
            pretrain_env_steps: 0,
            train_s: 1.0,
            eval_s: 0.5,
            curve: vec![(0, 230, mean / 2.0), (1, 230, mean)],
            commit: "c".into(),
            cpu: "none".into(),
        };
        let report = report_from_records(&opts, vec![record(0, 100.0), record(2, 150.5)]);
        let r = &report.cells[0];
        assert_eq!(
            (r.stats.seeds.clone(), r.stats.missing.clone()),
            (vec![0, 2], vec![1])
        );
        let path = dir.join("report.md");
        write_study_markdown(
            &report,
            &path,
            "cargo xtask reproduce cartpole-protocol",
            &opts.seeds,
        )
        .unwrap();
        let rebuilt = study_report(&opts, &path, &("x".into(), "none".into())).unwrap();
        assert_eq!(rebuilt, report);
        let md = std::fs::read_to_string(&path).unwrap();
        assert!(
            md.contains(
                "| `ppo.pre-none.ppo-ours` | ppo | none | ours | - | 2 (1 missing) | 125.2 ± 25.2 |"
            ),
            "{md}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn standard_errors_and_differences_are_the_textbook_ones() {
        let (m, se) = mean_se(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert!((m - 2.5).abs() < 1e-12);
        // sample variance 5/3, se = sqrt(5/3 / 4)
        assert!((se - (5.0f64 / 12.0).sqrt()).abs() < 1e-12);
        let stat = |mean, se| SeedStat {
            mean,
            se,
            sd: f64::NAN,
        };
        let (d, s) = diff(Some(stat(10.0, 3.0)), Some(stat(4.0, 4.0))).unwrap();
        assert_eq!((d, s), (6.0, 5.0));
        assert_eq!(flag(Some((11.0, 5.0))), "**+11.0 ± 5.0**");
        assert_eq!(flag(Some((9.0, 5.0))), "+9.0 ± 5.0");
    }
}
