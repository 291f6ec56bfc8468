//! The paper's classic-control table, every row at one commit and under three protocols.
//!
//! A [`TableCell`] is one environment, one agent and one transition pretraining; its runs
//! are the low-data layers (`configs/lowdata/<env>.toml` with `configs/agents/<agent>.toml`)
//! with the greedy evaluation after every `eval.every` updates that the layer sets
//! (CartPole-v0: every update, 100 evaluations; the others: every rollout's 5 updates, 20
//! evaluations). Each run therefore gives every protocol of the table:
//!
//! | protocol | cells | score |
//! |---|---|---|
//! | **strict** | pretraining `none`: the layer's data budget, nothing else seen | the final policy |
//! | **best** | the same runs | the best per-update evaluation, re-evaluated on fresh seeds |
//! | **pretrained** | pretraining `shared`: encoder + TransE pretrained on random-policy episodes ([`pretrain_episodes`]), as the authors do | final, and best re-evaluated |
//!
//! and, beside them, the mean over the per-update evaluations (**AUC**: the area under the
//! evaluation curve per evaluation). Every ± is a standard error over seeds.
//!
//! **Runs are processes** ([`StudyPlan`]), seed-major, so a plan stopped part-way has every
//! cell at fewer seeds. The report is built from [`RunRecord`]s: a finished run directory's
//! when there is one, else the record committed beside the report
//! ([`crate::run_record::gather`]), so `--report-only` rebuilds the committed table on a
//! fresh clone.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use serde::{Deserialize, Serialize};
use xlvin_graph::GraphFamily;

use crate::plan::{PlanCommand, StudyPlan, executor_sets};
use crate::report_file::write_keeping_analysis;
use crate::run_record::{CellStats, RecordFile, RunRecord, gather, pm, provenance_line};
use crate::study::{Pretraining, thousands};
use xlvin_trainer::config::{AgentKind, ConfigDir};
use xlvin_trainer::plot::{CurvePoint, plot_comparison};

/// The environments of the table.
pub const PAPER_ENVS: [&str; 4] = [
    "CartPole-v0",
    "Acrobot-v1",
    "MountainCar-v0",
    "LunarLander-v3",
];

/// The agents of the table.
pub const PAPER_AGENTS: [AgentKind; 5] = [
    AgentKind::Ppo,
    AgentKind::PpoLatent,
    AgentKind::XlvinR,
    AgentKind::XlvinCp,
    AgentKind::Atreec,
];

/// The seeds of `env` when none are named: CartPole-v0 20, the others 10.
pub fn default_seeds(env: &str) -> Vec<u64> {
    match env {
        "CartPole-v0" => (0..20).collect(),
        _ => (0..10).collect(),
    }
}

/// Random-policy episodes of the shared pretraining on LunarLander-v3, for which the
/// authors give none: MountainCar-v0's 5,000, the largest of their counts for the
/// 100-episode environments.
pub const LUNARLANDER_PRETRAIN_EPISODES: usize = 5_000;

/// Random-policy episodes of `env`'s shared pretraining: the authors' (CartPole-v0 50,000,
/// Acrobot-v1 4,000, MountainCar-v0 5,000), else [`LUNARLANDER_PRETRAIN_EPISODES`].
pub fn pretrain_episodes(env: &str) -> usize {
    xlvin_transition::default_pretrain_episodes(env).unwrap_or(LUNARLANDER_PRETRAIN_EPISODES)
}

/// The paper's number for `agent` on `env` (its Table 1; only the CartPole-v0 row is
/// confirmed by the text).
pub fn paper_score(env: &str, agent: AgentKind) -> Option<&'static str> {
    match (env, agent) {
        ("CartPole-v0", AgentKind::Ppo) => Some("104.6 ± 48.5"),
        ("CartPole-v0", AgentKind::XlvinR) => Some("199.2 ± 1.6"),
        ("CartPole-v0", AgentKind::XlvinCp) => Some("195.2 ± 5.0"),
        _ => None,
    }
}

/// Whether `agent` has a transition model to pretrain.
fn has_transition(agent: AgentKind) -> bool {
    matches!(
        agent,
        AgentKind::PpoLatent | AgentKind::XlvinR | AgentKind::XlvinCp
    )
}

/// A control of XLVIN-R's executor ([`crate::controls`]): what replaces the executor
/// pretrained on random graphs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Control {
    /// The executor with random, untrained weights (`pretrain-executor --epochs 0`), frozen
    /// as the pretrained one is.
    RandomExecutor,
    /// The executor's output replaced by random features of its width and scale
    /// (`model.executor_output = "random-features"`).
    RandomFeatures,
    /// The executor's output replaced by zeros (`model.executor_output = "zeros"`).
    Zeros,
    /// The executor pretrained on Erdős–Rényi graphs (`configs/executor/erdos-renyi.toml`;
    /// CartPole trees are `xlvin-cp`'s, random graphs `xlvin-r`'s).
    ErdosRenyi,
}

impl Control {
    /// Every control, in report order.
    pub const ALL: [Control; 4] = [
        Control::RandomExecutor,
        Control::RandomFeatures,
        Control::Zeros,
        Control::ErdosRenyi,
    ];

    /// Its name in cell names.
    pub fn name(self) -> &'static str {
        match self {
            Self::RandomExecutor => "random-executor",
            Self::RandomFeatures => "random-features",
            Self::Zeros => "zeros",
            Self::ErdosRenyi => "erdos-renyi",
        }
    }
}

/// One environment, agent and pretraining, and for XLVIN-R's controls the control.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TableCell {
    /// Gymnasium id.
    pub env: String,
    /// The agent.
    pub agent: AgentKind,
    /// Transition pretraining (`None` for agents without a transition model).
    pub pretraining: Pretraining,
    /// The control of the executor (`xlvin-r` only; `None`: the agent as it is).
    #[serde(default)]
    pub control: Option<Control>,
}

impl TableCell {
    /// Every cell for `envs` x `agents`: pretraining `none`, and `shared` for the agents
    /// with a transition model.
    pub fn all(envs: &[String], agents: &[AgentKind]) -> Vec<TableCell> {
        let mut cells = Vec::new();
        for env in envs {
            for &agent in agents {
                let levels: &[Pretraining] = if has_transition(agent) {
                    &[Pretraining::None, Pretraining::Shared]
                } else {
                    &[Pretraining::None]
                };
                for &pretraining in levels {
                    cells.push(TableCell {
                        env: env.clone(),
                        agent,
                        pretraining,
                        control: None,
                    });
                }
            }
        }
        cells
    }

    /// The run-directory name: `<env lowercased>.<agent>.pre-<none|shared>`, then
    /// `.control-<control>` for a control.
    pub fn name(&self) -> String {
        let mut name = format!(
            "{}.{}.pre-{}",
            self.env.to_ascii_lowercase(),
            self.agent,
            match self.pretraining {
                Pretraining::None => "none",
                Pretraining::Shared => "shared",
            }
        );
        if let Some(c) = self.control {
            let _ = write!(name, ".control-{}", c.name());
        }
        name
    }

    /// The executor this cell's runs load under `out`, the pretraining config that makes it
    /// (relative to the workspace root) and the extra arguments of that pretraining.
    fn executor(&self, out: &Path) -> Option<(PathBuf, PathBuf, Vec<String>)> {
        let graphs = self.agent.variant().and_then(|v| v.executor_graphs())?;
        let config = |g: GraphFamily| PathBuf::from(format!("configs/executor/{g}.toml"));
        Some(match self.control {
            Some(Control::RandomExecutor) => (
                out.join(format!("executor-{graphs}-untrained")),
                config(graphs),
                vec!["--epochs".into(), "0".into()],
            ),
            Some(Control::ErdosRenyi) => (
                out.join(format!("executor-{}", GraphFamily::ErdosRenyi)),
                config(GraphFamily::ErdosRenyi),
                vec![],
            ),
            _ => (
                out.join(format!("executor-{graphs}")),
                config(graphs),
                vec![],
            ),
        })
    }

    /// The `[model] executor_output` of the cell, when it is not the executor's own.
    fn executor_output(&self) -> Option<&'static str> {
        match self.control {
            Some(Control::RandomFeatures) => Some("random-features"),
            Some(Control::Zeros) => Some("zeros"),
            _ => None,
        }
    }
}

/// The shared transition model of `env` under the table's `out`.
pub fn transition_dir(out: &Path, env: &str) -> PathBuf {
    out.join(format!("transition-{}", env.to_ascii_lowercase()))
}

/// The low-data layers of `agent` on `env` (an error naming the missing file otherwise).
pub fn lowdata_layers(
    configs: &ConfigDir,
    agent: AgentKind,
    env: &str,
) -> anyhow::Result<Vec<PathBuf>> {
    let env_layer = configs.lowdata(env).with_context(|| {
        format!(
            "no low-data config for {env}: expected {}",
            configs
                .path()
                .join(format!("lowdata/{}.toml", env.to_ascii_lowercase()))
                .display()
        )
    })?;
    Ok(std::iter::once(env_layer)
        .chain(configs.agent(agent))
        .collect())
}

/// What the table covers and where it writes.
#[derive(Debug, Clone)]
pub struct PaperTableOptions {
    /// Environments (default [`PAPER_ENVS`]).
    pub envs: Vec<String>,
    /// Agents (default [`PAPER_AGENTS`]).
    pub agents: Vec<AgentKind>,
    /// Seeds of every cell (`None`: [`default_seeds`] of each environment).
    pub seeds: Option<Vec<u64>>,
    /// Root of the run directories (absolute, so commands run from anywhere).
    pub out: PathBuf,
    /// Extra overrides for every run (`KEY=VALUE`).
    pub overrides: Vec<String>,
    /// Where the config files are.
    pub configs: ConfigDir,
}

impl PaperTableOptions {
    /// The seeds of `env`'s cells.
    pub fn seeds_of(&self, env: &str) -> Vec<u64> {
        self.seeds.clone().unwrap_or_else(|| default_seeds(env))
    }

    /// The table's cells: [`TableCell::all`] of the environments and agents.
    pub fn cells(&self) -> Vec<TableCell> {
        TableCell::all(&self.envs, &self.agents)
    }

    /// Every planned `(cell, seed)` of `cells`, seed-major.
    pub(crate) fn planned_of(&self, cells: &[TableCell]) -> Vec<(TableCell, u64)> {
        let mut seeds: Vec<u64> = self.envs.iter().flat_map(|e| self.seeds_of(e)).collect();
        seeds.sort_unstable();
        seeds.dedup();
        let mut out = Vec::new();
        for seed in seeds {
            for c in cells {
                if self.seeds_of(&c.env).contains(&seed) {
                    out.push((c.clone(), seed));
                }
            }
        }
        out
    }
}

/// Checks the options: environments with low-data layers, agents, seeds.
pub fn validate(opts: &PaperTableOptions) -> anyhow::Result<()> {
    if opts.envs.is_empty() || opts.agents.is_empty() {
        bail!("the table needs at least one environment and one agent");
    }
    if opts.seeds.as_ref().is_some_and(Vec::is_empty) {
        bail!("the table needs at least one seed");
    }
    for env in &opts.envs {
        for &agent in &opts.agents {
            if agent.mazes_only() {
                bail!("{agent} runs on mazes only, not in the classic-control table");
            }
            lowdata_layers(&opts.configs, agent, env)?;
        }
    }
    Ok(())
}

/// The plan of the table: the executors and the shared transition models first, then
/// every (cell, seed) as one `cargo xtask train` command.
pub fn table_plan(opts: &PaperTableOptions) -> anyhow::Result<StudyPlan<TableCell>> {
    validate(opts)?;
    plan_cells(opts, &opts.cells())
}

/// The plan of `cells` (the table's, or the controls' of [`crate::controls`]).
pub(crate) fn plan_cells(
    opts: &PaperTableOptions,
    cells: &[TableCell],
) -> anyhow::Result<StudyPlan<TableCell>> {
    let mut setup = Vec::new();
    let mut executors: BTreeMap<PathBuf, (PathBuf, Vec<String>)> = BTreeMap::new();
    for c in cells {
        if let Some((dir, config, extra)) = c.executor(&opts.out) {
            executors.insert(dir, (config, extra));
        }
    }
    for (dir, (config, extra)) in &executors {
        let mut cmd = PlanCommand::pretrain_executor(dir, &opts.configs.resolve(config));
        cmd.args.extend(extra.iter().cloned());
        setup.push(cmd);
    }
    let mut envs: Vec<&str> = Vec::new();
    for c in cells {
        if c.pretraining == Pretraining::Shared && !envs.contains(&c.env.as_str()) {
            envs.push(&c.env);
        }
    }
    for env in envs {
        let dir = transition_dir(&opts.out, env);
        setup.push(PlanCommand {
            args: vec![
                "pretrain-transition".into(),
                "--env".into(),
                env.to_string(),
                "--episodes".into(),
                pretrain_episodes(env).to_string(),
                "--out".into(),
                dir.display().to_string(),
                "--no-progress".into(),
            ],
            done_when: Some(dir.join("summary.json")),
            run_dir: None,
        });
    }
    let mut runs = Vec::new();
    for (c, seed) in opts.planned_of(cells) {
        let mut sets = vec![
            format!("name=\"{}\"", c.name()),
            "eval.sampled=false".to_string(),
        ];
        if let Some((dir, config, _)) = c.executor(&opts.out) {
            sets.extend(executor_sets(&dir, &opts.configs.resolve(&config)));
        }
        if let Some(output) = c.executor_output() {
            sets.push(format!("model.executor_output=\"{output}\""));
        }
        if c.pretraining == Pretraining::Shared {
            sets.push(format!(
                "model.transition_weights=\"{}\"",
                transition_dir(&opts.out, &c.env).display()
            ));
        }
        sets.extend(opts.overrides.iter().cloned());
        let layers: Vec<PathBuf> = lowdata_layers(&opts.configs, c.agent, &c.env)?;
        let cmd = PlanCommand::train(&layers, sets, seed, &opts.out, &c.name());
        runs.push((c, seed, cmd));
    }
    Ok(StudyPlan { setup, runs })
}

/// One cell's numbers over its recorded seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    /// The cell.
    pub cell: TableCell,
    /// Its name.
    pub name: String,
    /// Its records' statistics.
    #[serde(flatten)]
    pub stats: CellStats,
    /// The paper's number.
    pub paper: Option<String>,
}

impl TableRow {
    fn from_records(cell: TableCell, planned: &[u64], records: &[&RunRecord]) -> Self {
        Self {
            name: cell.name(),
            paper: match (cell.pretraining, cell.control) {
                (Pretraining::None, None) => paper_score(&cell.env, cell.agent).map(str::to_string),
                _ => None,
            },
            cell,
            stats: CellStats::of(planned, records),
        }
    }
}

/// The table: its rows and the records they were built from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperTable {
    /// One row per cell, in plan order.
    pub rows: Vec<TableRow>,
    /// The records behind the rows.
    pub records: Vec<RunRecord>,
}

/// Where the records and plots of the report `path` go: the directory beside it named
/// after its stem (`docs/results.md` -> `docs/results/`).
pub fn report_dir(path: &Path) -> PathBuf {
    let stem = path
        .file_stem()
        .map_or_else(|| "results".into(), |s| s.to_os_string());
    path.with_file_name(stem)
}

/// The record file of the report `path`: `<report dir>/records.jsonl`.
pub fn records_path(report: &Path) -> PathBuf {
    report_dir(report).join("records.jsonl")
}

/// Builds the table from the run directories under `opts.out` and the records kept beside
/// `report` (a finished run directory's record replaces a kept one).
pub fn table_report(
    opts: &PaperTableOptions,
    report: &Path,
    provenance: &(String, String),
) -> anyhow::Result<PaperTable> {
    cells_report(opts, &opts.cells(), report, provenance)
}

/// [`table_report`] of `cells`.
pub(crate) fn cells_report(
    opts: &PaperTableOptions,
    cells: &[TableCell],
    report: &Path,
    provenance: &(String, String),
) -> anyhow::Result<PaperTable> {
    let kept = RecordFile::load(&records_path(report))?;
    let keys: Vec<(String, u64)> = opts
        .planned_of(cells)
        .iter()
        .map(|(c, s)| (c.name(), *s))
        .collect();
    let found = gather(&opts.out, &keys, &kept, provenance)?;
    Ok(cells_from_records(
        opts,
        cells,
        found.into_values().collect(),
    ))
}

/// The table of `opts`' cells from `records` alone.
pub fn table_from_records(opts: &PaperTableOptions, records: Vec<RunRecord>) -> PaperTable {
    cells_from_records(opts, &opts.cells(), records)
}

/// The rows of `cells` from `records` alone.
pub(crate) fn cells_from_records(
    opts: &PaperTableOptions,
    cells: &[TableCell],
    records: Vec<RunRecord>,
) -> PaperTable {
    let rows = cells
        .iter()
        .cloned()
        .map(|c| {
            let name = c.name();
            let mine: Vec<&RunRecord> = records.iter().filter(|r| r.cell == name).collect();
            let planned = opts.seeds_of(&c.env);
            TableRow::from_records(c, &planned, &mine)
        })
        .collect();
    PaperTable { rows, records }
}

fn pretraining_label(p: Pretraining) -> &'static str {
    match p {
        Pretraining::None => "none",
        Pretraining::Shared => "random-policy",
    }
}

/// The generated part of the report (the tables and the plot links), without the plots.
pub fn markdown(
    table: &PaperTable,
    plots: &[(String, PathBuf)],
    report: &Path,
    command: &str,
) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Results: the paper's classic-control table\n");
    let _ = writeln!(
        md,
        "Generated by `{command}` from its run records (`--report-only` rebuilds it; the\n\
         records are committed in `{}`). Runs: {}.\n\
         Every run: the low-data layers `configs/lowdata/<env>.toml` + `configs/agents/<agent>.toml`,\n\
         greedy evaluations on 100 episodes. **strict**: pretraining none, the final policy;\n\
         **best**: the same runs, the best of the per-update evaluations re-evaluated on 100\n\
         fresh episodes; **pretrained**: encoder and TransE pretrained on random-policy episodes\n\
         (CartPole-v0 50,000, Acrobot-v1 4,000, MountainCar-v0 5,000: the authors' counts;\n\
         LunarLander-v3 5,000: our choice), final and best re-evaluated. **AUC**: the mean over\n\
         the per-update evaluations. Every entry is the mean over seeds ± its **standard error**.\n\
         The paper's ± is not said to be either.\n",
        records_path(Path::new(
            report
                .file_name()
                .map_or(Path::new("results.md"), Path::new)
        ))
        .display(),
        provenance_line(&table.records)
    );
    let _ = writeln!(md, "## The table\n");
    let _ = writeln!(
        md,
        "| env | agent | seeds | strict | best | pretrained, final | pretrained, best | env steps (strict) | pretraining steps | paper |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let find = |env: &str, agent: AgentKind, p: Pretraining| {
        table
            .rows
            .iter()
            .find(|r| r.cell.env == env && r.cell.agent == agent && r.cell.pretraining == p)
    };
    let mut pairs: Vec<(&str, AgentKind)> = Vec::new();
    for r in &table.rows {
        if !pairs.contains(&(r.cell.env.as_str(), r.cell.agent)) {
            pairs.push((r.cell.env.as_str(), r.cell.agent));
        }
    }
    for (env, agent) in pairs {
        let strict = find(env, agent, Pretraining::None);
        let pre = find(env, agent, Pretraining::Shared);
        let seeds = |r: Option<&TableRow>| {
            r.map_or("-".to_string(), |r| {
                format!(
                    "{}/{}",
                    r.stats.seeds.len(),
                    r.stats.seeds.len() + r.stats.missing.len()
                )
            })
        };
        let _ = writeln!(
            md,
            "| {env} | {agent} | {}{} | {} | {} | {} | {} | {} | {} | {} |",
            seeds(strict),
            pre.map_or(String::new(), |p| format!(" + {}", seeds(Some(p)))),
            pm(strict.and_then(|r| r.stats.final_score)),
            pm(strict.and_then(|r| r.stats.best_reevaluated)),
            pm(pre.and_then(|r| r.stats.final_score)),
            pm(pre.and_then(|r| r.stats.best_reevaluated)),
            strict.map_or("-".into(), |r| thousands(r.stats.env_steps.round() as u64)),
            pre.map_or("-".into(), |r| thousands(
                r.stats.pretrain_env_steps.round() as u64
            )),
            strict
                .and_then(|r| r.paper.clone())
                .unwrap_or_else(|| "-".into()),
        );
    }
    let _ = writeln!(
        md,
        "\n\"seeds\": finished / planned, strict + pretrained. \"env steps\": the PPO phase's\n\
         transitions per seed (the pretrained runs see as many in their PPO phase, plus the\n\
         pretraining's, counted once per seed although one file serves them all).\n"
    );
    let _ = writeln!(md, "## Every cell\n");
    let _ = writeln!(
        md,
        "| cell | seeds | final | best | best, re-eval | AUC | sd of final | evaluations | best update | PPO steps | pretraining steps | train s | eval s |"
    );
    let _ = writeln!(
        md,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for r in &table.rows {
        let _ = writeln!(
            md,
            "| `{}` | {}/{} | {} | {} | {} | {} | {} | {:.0} | {} | {:.0} | {:.0} | {:.1} | {:.1} |",
            r.name,
            r.stats.seeds.len(),
            r.stats.seeds.len() + r.stats.missing.len(),
            pm(r.stats.final_score),
            pm(r.stats.best),
            pm(r.stats.best_reevaluated),
            pm(r.stats.auc),
            r.stats
                .final_score
                .filter(|s| s.sd.is_finite())
                .map_or("-".into(), |s| format!("{:.1}", s.sd)),
            r.stats.evaluations,
            r.stats
                .best_update
                .map_or("-".into(), |u| format!("{u:.0}")),
            r.stats.env_steps,
            r.stats.pretrain_env_steps,
            r.stats.train_s,
            r.stats.eval_s,
        );
    }
    let _ = writeln!(
        md,
        "\nCells: `pre-none`, no pretraining (strict and best); `pre-shared`, the shared\n\
         random-policy pretraining (pretrained). \"best\": the largest per-update evaluation on the\n\
         evaluation seeds; \"best, re-eval\": its weights on fresh seeds, the number the first\n\
         table quotes. \"sd of final\": the standard deviation over seeds.\n"
    );
    if !plots.is_empty() {
        let _ = writeln!(
            md,
            "## Greedy evaluation after each update (mean over seeds)\n"
        );
    }
    for (env, file) in plots {
        let rel = file
            .strip_prefix(report.parent().unwrap_or(Path::new(".")))
            .unwrap_or(file);
        let _ = writeln!(md, "![{env}]({})\n", rel.display());
    }
    md
}

/// Writes the report (keeping its analysis), its plots and its records beside it.
pub fn write_table_markdown(table: &PaperTable, path: &Path, command: &str) -> anyhow::Result<()> {
    let dir = report_dir(path);
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut plots = Vec::new();
    let mut envs: Vec<&str> = Vec::new();
    for r in &table.rows {
        if !envs.contains(&r.cell.env.as_str()) {
            envs.push(&r.cell.env);
        }
    }
    for env in envs {
        let series: Vec<(String, Vec<CurvePoint>)> = table
            .rows
            .iter()
            .filter(|r| r.cell.env == env && !r.stats.curve.is_empty())
            .map(|r| {
                (
                    format!(
                        "{} ({})",
                        r.cell.agent,
                        pretraining_label(r.cell.pretraining)
                    ),
                    r.stats.curve.clone(),
                )
            })
            .collect();
        if series.is_empty() {
            continue;
        }
        let file = dir.join(format!("{}.svg", env.to_ascii_lowercase()));
        plot_comparison(
            &file,
            &format!("{env}: greedy evaluation after each update"),
            ("PPO updates", "greedy evaluation mean"),
            &series,
        )?;
        plots.push((env.to_string(), file));
    }
    RecordFile::save(&records_path(path), &table.records)?;
    write_keeping_analysis(path, &(markdown(table, &plots, path, command) + "\n"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run_record::BestRecord;

    fn opts(envs: &[&str], agents: &[AgentKind], seeds: Option<Vec<u64>>) -> PaperTableOptions {
        PaperTableOptions {
            envs: envs.iter().map(|s| s.to_string()).collect(),
            agents: agents.to_vec(),
            seeds,
            out: PathBuf::from("/runs/table"),
            overrides: vec![],
            configs: ConfigDir::workspace(),
        }
    }

    #[test]
    fn the_table_has_eight_cells_per_environment_with_unique_names() {
        let cells = TableCell::all(
            &PAPER_ENVS.iter().map(|s| s.to_string()).collect::<Vec<_>>(),
            &PAPER_AGENTS,
        );
        // ppo and atreec: none; ppo-latent, xlvin-r, xlvin-cp: none and shared.
        assert_eq!(cells.len(), 4 * 8);
        let mut names: Vec<String> = cells.iter().map(TableCell::name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 32);
        assert!(names.contains(&"lunarlander-v3.xlvin-cp.pre-shared".to_string()));
    }

    #[test]
    fn the_plan_runs_cartpole_on_twenty_seeds_the_others_on_ten_seed_major() {
        let o = opts(
            &["CartPole-v0", "Acrobot-v1"],
            &[AgentKind::Ppo, AgentKind::XlvinR],
            None,
        );
        let plan = table_plan(&o).unwrap();
        // CartPole: 3 cells x 20; Acrobot: 3 cells x 10.
        assert_eq!(plan.runs.len(), 60 + 30);
        assert_eq!(plan.runs[0].1, 0);
        assert!(plan.runs.windows(2).all(|w| w[0].1 <= w[1].1));
        let last: Vec<&str> = plan.runs[80..].iter().map(|r| r.0.env.as_str()).collect();
        assert!(last.iter().all(|e| *e == "CartPole-v0"));
        // The executor once, a shared transition model per environment, with its episodes.
        let setup: Vec<String> = plan.setup.iter().map(PlanCommand::shell).collect();
        assert_eq!(setup.len(), 3, "{setup:?}");
        assert!(setup[0].contains("pretrain-executor"));
        assert!(
            setup
                .iter()
                .any(|s| s.contains("--env Acrobot-v1 --episodes 4000"))
        );
        assert!(
            setup
                .iter()
                .any(|s| s.contains("--env CartPole-v0 --episodes 50000"))
        );
        let shared = plan
            .runs
            .iter()
            .find(|r| r.0.pretraining == Pretraining::Shared && r.0.env == "Acrobot-v1")
            .unwrap();
        let line = shared.2.shell();
        assert!(line.contains("transition-acrobot-v1"), "{line}");
        assert!(line.contains("acrobot-v1.toml"), "{line}");
    }

    #[test]
    fn an_environment_without_a_low_data_layer_is_refused_by_name() {
        let e = table_plan(&opts(&["Pendulum-v1"], &[AgentKind::Ppo], None)).unwrap_err();
        assert!(
            e.to_string().contains("no low-data config for Pendulum-v1"),
            "{e}"
        );
        let e = table_plan(&opts(&["CartPole-v0"], &[AgentKind::Vin], None)).unwrap_err();
        assert!(e.to_string().contains("mazes only"), "{e}");
    }

    fn record(cell: &str, seed: u64, fin: f64, curve: &[f64]) -> RunRecord {
        RunRecord {
            cell: cell.into(),
            seed,
            final_mean: Some(fin),
            best: Some(BestRecord {
                update: 1,
                mean: fin + 10.0,
                reevaluated: fin + 8.0,
            }),
            env_steps: 200,
            pretrain_env_steps: 0,
            train_s: 2.0,
            eval_s: 1.0,
            curve: curve
                .iter()
                .enumerate()
                .map(|(i, &m)| (i, 200, m))
                .collect(),
            commit: "c0ffee".into(),
            cpu: "avx2".into(),
        }
    }

    #[test]
    fn a_row_is_the_textbook_statistics_of_its_records() {
        let o = opts(&["CartPole-v0"], &[AgentKind::Ppo], Some(vec![0, 1, 2]));
        let table = table_from_records(
            &o,
            vec![
                record("cartpole-v0.ppo.pre-none", 0, 100.0, &[10.0, 30.0]),
                record("cartpole-v0.ppo.pre-none", 1, 200.0, &[20.0, 40.0]),
            ],
        );
        let r = &table.rows[0];
        assert_eq!(r.stats.seeds, [0, 1]);
        assert_eq!(r.stats.missing, [2]);
        let f = r.stats.final_score.unwrap();
        // mean 150, sample sd 70.71, se 50.
        assert_eq!(f.mean, 150.0);
        assert!((f.se - 50.0).abs() < 1e-9 && (f.sd - 50.0 * 2f64.sqrt()).abs() < 1e-9);
        assert_eq!(r.stats.best_reevaluated.unwrap().mean, 158.0);
        // AUC: seed means 20 and 30.
        assert_eq!(r.stats.auc.unwrap().mean, 25.0);
        assert_eq!(r.stats.curve, [(1.0, 15.0), (2.0, 35.0)]);
        let md = markdown(
            &table,
            &[],
            Path::new("docs/results.md"),
            "cargo xtask reproduce paper-table",
        );
        assert!(
            md.contains("| CartPole-v0 | ppo | 2/3 | 150.0 ± 50.0 | 158.0 ± 50.0 | - | - | 200 | - | 104.6 ± 48.5 |"),
            "{md}"
        );
        assert!(
            md.contains("2 at commit `c0ffee` on a CPU with avx2"),
            "{md}"
        );
        assert!(md.contains("`results/records.jsonl`"), "{md}");
    }
}
