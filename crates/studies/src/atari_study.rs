//! The Atari experiment: agents x games x seeds, and its report, rebuilt from the run
//! directories alone.
//!
//! An [`AtariCell`] is one agent on one game; its experiment is the shipped config
//! `configs/atari/<agent>-<game>.toml` (the settings of `configs/atari/atari.toml`: 8 lanes
//! x 128 steps, 1,000,000 agent steps; `--set` overrides reach every run). As in the other
//! studies ([`crate::study`]), each (cell, seed) is one idempotent `cargo xtask train
//! --resume` process whose run directory `<out>/<agent>-<game>/seed-<seed>` is its key, and
//! the setup commands pretrain the executors the XLVIN cells name, once, before any run.
//!
//! The report reads what the runs wrote, finished or not: `games.jsonl` (every training
//! game's unclipped score and the agent steps when it ended), the last line of
//! `metrics.jsonl` (steps reached, training seconds) and `config.json` (the thread counts
//! of the run's invocations). Per run: the steps reached, the first step at which a game
//! scored above the game's floor, the mean of the last 100 games at 250k, 500k and 1M
//! steps (of the games ended by then; only once the run got there), and the training
//! time; per game one figure of every run's curve (the mean of its last 10 games against
//! agent steps); and what the whole table costs on this CPU at the runs' measured speed.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use anyhow::{Context, bail};
use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::plan::{PlanCommand, StudyPlan, executor_sets, named_executor};
use crate::report_file::write_keeping_analysis;
use crate::study::thousands;
use xlvin_trainer::config::{AgentKind, ConfigDir, ExperimentConfig, Override};
use xlvin_trainer::plot::{CurvePoint, STEPS, moving_average, plot_comparison};
use xlvin_trainer::run_dir;

/// The games of the experiment: the paper's four and Pong, the community's check that a
/// PPO on Atari learns at all.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AtariGame {
    /// Freeway: +1 per completed crossing, nothing else.
    Freeway,
    /// Alien.
    Alien,
    /// Enduro.
    Enduro,
    /// H.E.R.O.
    Hero,
    /// Pong: -21 to 21.
    Pong,
}

impl AtariGame {
    /// Every game, in the paper's order, Pong last.
    pub const ALL: [AtariGame; 5] = [
        AtariGame::Freeway,
        AtariGame::Alien,
        AtariGame::Enduro,
        AtariGame::Hero,
        AtariGame::Pong,
    ];

    /// The short name of the configs (`freeway`).
    pub fn as_str(self) -> &'static str {
        match self {
            AtariGame::Freeway => "freeway",
            AtariGame::Alien => "alien",
            AtariGame::Enduro => "enduro",
            AtariGame::Hero => "hero",
            AtariGame::Pong => "pong",
        }
    }

    /// The environment id (`FreewayNoFrameskip-v4`).
    pub fn id(self) -> &'static str {
        match self {
            AtariGame::Freeway => "FreewayNoFrameskip-v4",
            AtariGame::Alien => "AlienNoFrameskip-v4",
            AtariGame::Enduro => "EnduroNoFrameskip-v4",
            AtariGame::Hero => "HeroNoFrameskip-v4",
            AtariGame::Pong => "PongNoFrameskip-v4",
        }
    }

    /// The lowest score a game of it can end with: a game that scored is one above it
    /// (Pong's -21 is a game lost without a point).
    pub fn floor(self) -> f64 {
        match self {
            AtariGame::Pong => -21.0,
            _ => 0.0,
        }
    }
}

impl std::fmt::Display for AtariGame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for AtariGame {
    type Err = anyhow::Error;

    fn from_str(s: &str) -> anyhow::Result<Self> {
        AtariGame::ALL
            .into_iter()
            .find(|g| g.as_str() == s || g.id() == s)
            .ok_or_else(|| {
                let known: Vec<&str> = AtariGame::ALL.iter().map(|g| g.as_str()).collect();
                anyhow::anyhow!("unknown Atari game {s:?} (known: {})", known.join(", "))
            })
    }
}

/// The agents of the experiment, each a shipped config per game.
pub const ATARI_AGENTS: [AgentKind; 4] = [
    AgentKind::Ppo,
    AgentKind::PpoLatent,
    AgentKind::XlvinR,
    AgentKind::Atreec,
];

/// The milestones (agent steps) at which the report gives the mean of the last 100 games.
pub const MILESTONES: [u64; 3] = [250_000, 500_000, 1_000_000];

/// The experiment's seeds when none are named (`cargo xtask reproduce atari`).
pub const DEFAULT_SEEDS: std::ops::Range<u64> = 1..3;

/// Games a milestone's mean is over (fewer if fewer ended by then): the run's own
/// last-games window (`summary.json`'s `games`).
pub use xlvin_trainer::atari::LAST_GAMES;

/// Games each point of a figure's curves averages.
pub const CURVE_WINDOW: usize = 10;

/// One agent on one game.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct AtariCell {
    /// The agent.
    pub agent: AgentKind,
    /// The game.
    pub game: AtariGame,
}

impl AtariCell {
    /// Every cell of `agents` x `games`, game-major.
    pub fn all(agents: &[AgentKind], games: &[AtariGame]) -> Vec<AtariCell> {
        games
            .iter()
            .flat_map(|&game| agents.iter().map(move |&agent| AtariCell { agent, game }))
            .collect()
    }

    /// The cell's config, relative to the config folder.
    pub fn config(&self) -> PathBuf {
        PathBuf::from(format!("atari/{}-{}.toml", self.agent, self.game))
    }
}

/// What the Atari experiment covers and where it writes.
#[derive(Debug, Clone)]
pub struct AtariStudyOptions {
    /// Agents.
    pub agents: Vec<AgentKind>,
    /// Games.
    pub games: Vec<AtariGame>,
    /// Seeds of every cell.
    pub seeds: Vec<u64>,
    /// Root of the run directories (absolute, so the commands run from anywhere).
    pub out: PathBuf,
    /// Overrides for every run.
    pub overrides: Vec<Override>,
    /// Where the config files are.
    pub configs: ConfigDir,
    /// Worker threads of each run (`train --threads`).
    pub threads: usize,
}

/// A cell's config as its runs load it: the shipped file with the overrides.
fn load_cell(opts: &AtariStudyOptions, cell: AtariCell) -> anyhow::Result<ExperimentConfig> {
    let path = opts.configs.path().join(cell.config());
    if !path.is_file() {
        bail!(
            "{} on {} has no config {}",
            cell.agent,
            cell.game,
            path.display()
        );
    }
    let cfg = ExperimentConfig::load(&path, &opts.overrides)
        .with_context(|| format!("loading {}", path.display()))?;
    if cfg.agent != cell.agent || cfg.env != cell.game.id() {
        bail!(
            "{} trains {} on {}, not {} on {}",
            path.display(),
            cfg.agent,
            cfg.env,
            cell.agent,
            cell.game.id()
        );
    }
    Ok(cfg)
}

/// The plan: the executor pretrainings the XLVIN cells name, then one `train` command per
/// (cell, seed), seed-major. Checks the options and loads every cell's config (an error
/// names a missing or mismatched one).
pub fn atari_plan(opts: &AtariStudyOptions) -> anyhow::Result<StudyPlan<AtariCell>> {
    if opts.seeds.is_empty() || opts.agents.is_empty() || opts.games.is_empty() {
        bail!("the Atari experiment needs at least one seed, one agent and one game");
    }
    if opts.threads == 0 {
        bail!("the thread count of the Atari runs must be at least 1 (got 0)");
    }
    let cells = AtariCell::all(&opts.agents, &opts.games);
    let loaded = cells
        .iter()
        .map(|&c| load_cell(opts, c))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let executors: BTreeMap<PathBuf, PathBuf> = loaded
        .iter()
        .filter_map(|cfg| named_executor(cfg, &opts.configs))
        .collect();
    let setup = executors
        .iter()
        .map(|(dir, config)| PlanCommand::pretrain_executor(dir, config))
        .collect();
    let mut runs = Vec::new();
    for &seed in &opts.seeds {
        for (cell, cfg) in cells.iter().zip(&loaded) {
            let mut sets: Vec<String> = opts.overrides.iter().map(ToString::to_string).collect();
            // The executor the config names, where the setup pretrains it.
            if let Some((dir, config)) = named_executor(cfg, &opts.configs) {
                sets.extend(executor_sets(&dir, &config));
            }
            let mut cmd = PlanCommand::train(
                &[opts.configs.path().join(cell.config())],
                sets,
                seed,
                &opts.out,
                &cfg.run_name(),
            );
            cmd.args
                .extend(["--threads".into(), opts.threads.to_string()]);
            runs.push((*cell, seed, cmd));
        }
    }
    Ok(StudyPlan { setup, runs })
}

/// One run as its directory tells it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AtariRun {
    /// The cell.
    pub cell: AtariCell,
    /// The seed.
    pub seed: u64,
    /// The run directory.
    pub run_dir: PathBuf,
    /// The run's step budget (`ppo.regime.total_steps`).
    pub budget: u64,
    /// Agent steps reached (the last line of `metrics.jsonl`).
    pub env_steps: u64,
    /// Training seconds so far (updates included, evaluation excluded).
    pub train_s: f64,
    /// The thread counts of its invocations, in order (`config.json`).
    pub threads: Vec<u64>,
    /// Training games ended.
    pub games: usize,
    /// The agent steps at the end of the first game that scored above the game's floor.
    pub first_scored_at: Option<u64>,
    /// Per [`MILESTONES`] entry, the mean unclipped score of the last [`LAST_GAMES`] games
    /// ended by then (`None` until the run gets there, or to its budget's end if that is
    /// sooner) and how many games that is.
    pub at_milestones: Vec<Option<(f64, usize)>>,
    /// Every game: the agent steps when it ended and its unclipped score.
    pub curve: Vec<CurvePoint>,
}

impl AtariRun {
    /// Agent steps per second of training.
    pub fn steps_per_s(&self) -> f64 {
        self.env_steps as f64 / self.train_s.max(1e-9)
    }
}

/// The last JSON line of a JSONL file that parses (`None` for a missing or empty file).
fn last_line(path: &Path) -> anyhow::Result<Option<Value>> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(None);
    };
    Ok(text
        .lines()
        .rev()
        .find_map(|l| serde_json::from_str::<Value>(l).ok()))
}

/// Reads the run of `cell` and `seed` under `root` (`None`: it has not started).
pub fn read_run(
    root: &Path,
    cell: AtariCell,
    name: &str,
    seed: u64,
    budget: u64,
) -> anyhow::Result<Option<AtariRun>> {
    let dir = run_dir::seed_dir(&root.join(name), seed);
    let config_path = dir.join(run_dir::CONFIG);
    if !config_path.is_file() {
        return Ok(None);
    }
    let config: Value = serde_json::from_str(
        &std::fs::read_to_string(&config_path)
            .with_context(|| format!("reading {}", config_path.display()))?,
    )
    .with_context(|| format!("parsing {}", config_path.display()))?;
    let threads = match (config.get("threads_history"), config.get("threads")) {
        (Some(Value::Array(h)), _) => h.iter().filter_map(Value::as_u64).collect(),
        (_, Some(t)) => t.as_u64().into_iter().collect(),
        // Runs made before the thread count was recorded ran on one thread.
        _ => vec![1],
    };
    // A run still being written may end in a half-written line; one that no process holds
    // must have logs in order.
    if xlvin_trainer::lock::owner(&dir).is_none() {
        run_dir::check_logs(&dir)?;
    }
    let last = last_line(&dir.join(run_dir::METRICS))?;
    let env_steps = last
        .as_ref()
        .and_then(|l| l["env_steps"].as_u64())
        .unwrap_or(0);
    let train_s = last
        .as_ref()
        .and_then(|l| l["elapsed_s"].as_f64())
        .unwrap_or(0.0);
    let games_path = dir.join(xlvin_trainer::atari::GAMES_FILE);
    let mut curve = Vec::new();
    if let Ok(text) = std::fs::read_to_string(&games_path) {
        for line in text.lines() {
            // A line cut by an interruption is skipped, as the run itself does on resume.
            let Ok(v) = serde_json::from_str::<Value>(line) else {
                continue;
            };
            let (Some(steps), Some(score)) = (v["env_steps"].as_u64(), v["score"].as_f64()) else {
                bail!(
                    "{}: a game line without env_steps or score: {line}",
                    games_path.display()
                );
            };
            curve.push((steps as f64, score));
        }
    }
    let floor = cell.game.floor();
    let first_scored_at = curve.iter().find(|p| p.1 > floor).map(|p| p.0 as u64);
    let at_milestones = MILESTONES
        .iter()
        .map(|&m| {
            // The last milestone is the budget's end (1,000,000 steps are 976 rollouts of
            // 1,024 steps: 999,424).
            (env_steps >= m.min(budget)).then(|| {
                let ended: Vec<f64> = curve
                    .iter()
                    .filter(|p| p.0 <= m as f64)
                    .map(|p| p.1)
                    .collect();
                let tail = &ended[ended.len().saturating_sub(LAST_GAMES)..];
                let mean = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
                (mean, tail.len())
            })
        })
        .collect();
    Ok(Some(AtariRun {
        cell,
        seed,
        run_dir: dir,
        budget,
        env_steps,
        train_s,
        threads,
        games: curve.len(),
        first_scored_at,
        at_milestones,
        curve,
    }))
}

/// The report: every started run, and the projected cost of the whole table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AtariReport {
    /// The runs that have started, cell by cell, seed by seed.
    pub runs: Vec<AtariRun>,
    /// Cells x seeds of the table.
    pub planned_runs: usize,
    /// Per agent, the measured training seconds per million agent steps (over its runs'
    /// steps and seconds pooled), where it has run.
    pub seconds_per_million: BTreeMap<String, f64>,
    /// The whole table's budget at those speeds, in hours of one run at a time on this
    /// machine (`None` while an agent of the table has no measured speed).
    pub projected_hours: Option<f64>,
}

/// Rebuilds the report from the run directories under `opts.out`.
pub fn atari_report(opts: &AtariStudyOptions) -> anyhow::Result<AtariReport> {
    let cells = AtariCell::all(&opts.agents, &opts.games);
    let mut runs = Vec::new();
    let mut budgets = Vec::new();
    for &cell in &cells {
        let cfg = load_cell(opts, cell)?;
        // Agent steps the run will have taken: its iterations of every lane's rollout.
        let budget = match cfg.ppo.regime {
            xlvin_ppo::Regime::Steps {
                num_envs,
                num_steps,
                ..
            } => (cfg.ppo.regime.iterations() * num_envs * num_steps) as u64,
            _ => bail!(
                "{}: an Atari config trains in the steps regime",
                cell.config().display()
            ),
        };
        for &seed in &opts.seeds {
            budgets.push((cell.agent, budget));
            if let Some(run) = read_run(&opts.out, cell, &cfg.run_name(), seed, budget)? {
                runs.push(run);
            }
        }
    }
    let mut pooled: BTreeMap<String, (f64, f64)> = BTreeMap::new();
    for r in runs.iter().filter(|r| r.env_steps > 0) {
        let e = pooled.entry(r.cell.agent.to_string()).or_default();
        e.0 += r.env_steps as f64;
        e.1 += r.train_s;
    }
    let seconds_per_million: BTreeMap<String, f64> = pooled
        .into_iter()
        .map(|(agent, (steps, secs))| (agent, secs / steps * 1e6))
        .collect();
    let projected_hours = budgets
        .iter()
        .map(|(agent, budget)| {
            seconds_per_million
                .get(agent.as_str())
                .map(|s| s * *budget as f64 / 1e6 / 3600.0)
        })
        .sum::<Option<f64>>();
    Ok(AtariReport {
        runs,
        planned_runs: budgets.len(),
        seconds_per_million,
        projected_hours,
    })
}

/// The markdown of the report; `figures` are `(game, path relative to the report)`.
pub fn atari_markdown(
    report: &AtariReport,
    command: &str,
    figures: &[(AtariGame, PathBuf)],
) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Atari: learning curves\n");
    let _ = writeln!(
        md,
        "Rebuilt from the run directories by `{command} --report-only` (generated; edit below the analysis marker only).\n"
    );
    let _ = writeln!(
        md,
        "Scores are the **unclipped training games** (`games.jsonl`: every game a training lane finished, all lives, \
         rewards unclipped), the numbers the paper's Atari curves plot; PPO learns from clipped per-life episodes. \
         Steps are agent steps (4 frames each) of the training lanes, the only environment transitions the agents use \
         (the XLVIN executors are pretrained on synthetic graphs). A milestone's mean is over the last {LAST_GAMES} \
         games ended by then (fewer if fewer ended), given once the run has reached it. Each run is one seed; no ± \
         is given for a single run.\n"
    );
    let _ = writeln!(
        md,
        "| game | agent | seed | steps reached / budget | first scoring game at | {} | games | training h | steps/s | threads |",
        MILESTONES
            .iter()
            .map(|m| format!("last {LAST_GAMES} at {}k", m / 1000))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(
        md,
        "|---|---|---|---|---|{}---|---|---|---|",
        "---|".repeat(MILESTONES.len())
    );
    for r in &report.runs {
        let milestones: Vec<String> = r
            .at_milestones
            .iter()
            .map(|m| m.map_or_else(|| "-".into(), |(mean, n)| format!("{mean:.1} ({n})")))
            .collect();
        let threads: Vec<String> = r.threads.iter().map(u64::to_string).collect();
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} / {} | {} | {} | {} | {:.2} | {:.0} | {} |",
            r.cell.game,
            r.cell.agent,
            r.seed,
            thousands(r.env_steps),
            thousands(r.budget),
            r.first_scored_at
                .map_or_else(|| "none yet".into(), thousands),
            milestones.join(" | "),
            r.games,
            r.train_s / 3600.0,
            r.steps_per_s(),
            threads.join(", "),
        );
    }
    let unfinished = report
        .runs
        .iter()
        .filter(|r| r.env_steps < r.budget)
        .count();
    let _ = writeln!(
        md,
        "\n{} of {} planned runs started; {unfinished} of them short of their budget (continue them with the same command: runs resume).",
        report.runs.len(),
        report.planned_runs
    );
    let _ = writeln!(md, "\n## Cost\n");
    for (agent, s) in &report.seconds_per_million {
        let _ = writeln!(
            md,
            "- `{agent}`: {:.2} training hours per million agent steps on this CPU (its runs' steps and seconds pooled).",
            s / 3600.0
        );
    }
    match report.projected_hours {
        Some(h) => {
            let _ = writeln!(
                md,
                "- The whole table ({} runs at their budgets): {h:.0} hours of one run at a time on this CPU.",
                report.planned_runs
            );
        }
        None => {
            let _ = writeln!(
                md,
                "- The whole table ({} runs): not projected until every agent of it has run.",
                report.planned_runs
            );
        }
    }
    let _ = writeln!(md, "- On a GPU: not measured.");
    for (game, file) in figures {
        let _ = writeln!(
            md,
            "\n![{game}: mean unclipped score of the last {CURVE_WINDOW} training games against agent steps, one line per run]({})",
            file.display()
        );
    }
    md.push('\n');
    md
}

/// Writes the report to `path` (keeping everything from [`crate::report_file::ANALYSIS_MARKER`] on in an
/// existing file) and one figure per game in the folder named after the report.
pub fn write_atari_markdown(
    report: &AtariReport,
    path: &Path,
    command: &str,
) -> anyhow::Result<()> {
    let stem = path
        .file_stem()
        .map_or_else(|| "atari-results".into(), |s| s.to_os_string());
    let dir = path.with_file_name(stem);
    let mut games: Vec<AtariGame> = report.runs.iter().map(|r| r.cell.game).collect();
    games.sort();
    games.dedup();
    let mut figures = Vec::new();
    for game in games {
        let series: Vec<(String, Vec<CurvePoint>)> = report
            .runs
            .iter()
            .filter(|r| r.cell.game == game && !r.curve.is_empty())
            .map(|r| {
                (
                    format!("{} seed {}", r.cell.agent, r.seed),
                    moving_average(&r.curve, CURVE_WINDOW),
                )
            })
            .collect();
        if series.is_empty() {
            continue;
        }
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let file = dir.join(format!("{game}.svg"));
        plot_comparison(
            &file,
            &format!(
                "{}: unclipped training games (mean of the last {CURVE_WINDOW})",
                game.id()
            ),
            (STEPS, "game score"),
            &series,
        )?;
        let rel = file
            .strip_prefix(path.parent().unwrap_or(Path::new(".")))
            .unwrap_or(&file)
            .to_path_buf();
        figures.push((game, rel));
    }
    let md = atari_markdown(report, command, &figures);
    write_keeping_analysis(path, &md)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(out: &Path) -> AtariStudyOptions {
        AtariStudyOptions {
            agents: ATARI_AGENTS.to_vec(),
            games: AtariGame::ALL.to_vec(),
            seeds: vec![1, 2],
            out: out.to_path_buf(),
            overrides: vec![],
            configs: ConfigDir::workspace(),
            threads: 2,
        }
    }

    #[test]
    #[cfg(feature = "atari")] // the configs name Atari games
    fn every_cell_has_a_shipped_config_and_the_plan_pretrains_each_executor_once() {
        let out = std::env::temp_dir().join("xlvin-atari-plan");
        let plan = atari_plan(&opts(&out)).unwrap();
        assert_eq!(plan.runs.len(), 4 * 5 * 2);
        // Freeway 3, Pong 6, Enduro 9, Alien and H.E.R.O. 18 actions.
        assert_eq!(plan.setup.len(), 4, "{:?}", plan.setup);
        for (cell, seed, cmd) in &plan.runs {
            let line = cmd.shell();
            assert!(line.contains(&format!("--seed {seed}")), "{line}");
            assert!(line.contains("--threads 2"), "{line}");
            assert!(
                line.contains(&format!("{}-{}.toml", cell.agent, cell.game)),
                "{line}"
            );
            assert_eq!(
                line.contains("executor_dir"),
                cell.agent == AgentKind::XlvinR,
                "{line}"
            );
        }
    }

    #[test]
    fn bad_options_name_what_is_wrong() {
        let out = std::env::temp_dir().join("xlvin-atari-plan-bad");
        let err = "Tetris".parse::<AtariGame>().unwrap_err().to_string();
        assert!(err.contains("Tetris") && err.contains("freeway"), "{err}");
        assert_eq!(
            "PongNoFrameskip-v4".parse::<AtariGame>().unwrap(),
            AtariGame::Pong
        );
        let zero = AtariStudyOptions {
            threads: 0,
            ..opts(&out)
        };
        assert!(
            atari_plan(&zero)
                .unwrap_err()
                .to_string()
                .contains("at least 1")
        );
        let none = AtariStudyOptions {
            seeds: vec![],
            ..opts(&out)
        };
        assert!(atari_plan(&none).is_err());
    }

    #[test]
    fn a_run_directory_gives_its_milestones_first_score_and_threads() {
        let root = std::env::temp_dir().join(format!("xlvin-atari-read-{}", std::process::id()));
        let cell = AtariCell {
            agent: AgentKind::Ppo,
            game: AtariGame::Freeway,
        };
        let dir = run_dir::seed_dir(&root.join("ppo-freeway"), 1);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join(run_dir::CONFIG),
            r#"{"threads": 1, "threads_history": [2, 1]}"#,
        )
        .unwrap();
        std::fs::write(
            dir.join(run_dir::METRICS),
            "{\"update\": 0, \"env_steps\": 300000, \"elapsed_s\": 1500.0}\n{\"update\": 1, \"env_steps\": 600000, \"elapsed_s\": 3000.0}\n{\"env_st",
        )
        .unwrap();
        // Games at 100k (0), 200k (0), 260k (3), 550k (5): the first score at 260k; at
        // 250k the last games are [0, 0], at 500k [0, 0, 3]; 1M not reached.
        let games: String = [
            (100_000, 0.0),
            (200_000, 0.0),
            (260_000, 3.0),
            (550_000, 5.0),
        ]
        .iter()
        .map(|(s, g)| format!("{{\"env_steps\": {s}, \"score\": {g}}}\n"))
        .collect();
        std::fs::write(dir.join(xlvin_trainer::atari::GAMES_FILE), games).unwrap();
        let run = read_run(&root, cell, "ppo-freeway", 1, 1_000_000)
            .unwrap()
            .unwrap();
        assert_eq!(run.env_steps, 600_000);
        assert_eq!(run.threads, vec![2, 1]);
        assert_eq!(run.first_scored_at, Some(260_000));
        assert_eq!(
            run.at_milestones,
            vec![Some((0.0, 2)), Some((1.0, 3)), None]
        );
        assert!((run.steps_per_s() - 200.0).abs() < 1e-9);
        assert!(
            read_run(&root, cell, "ppo-freeway", 2, 1_000_000)
                .unwrap()
                .is_none()
        );
        let _ = std::fs::remove_dir_all(&root);
    }
}
