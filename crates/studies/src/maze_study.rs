//! The continual-maze experiment (seed appendix F, Figure 9): every maze agent on 8x8 and
//! 16x16 mazes, several seeds, and its report, rebuilt from the run directories alone.
//!
//! A [`MazeCell`] is one agent ([`MazeEntrant`]) on one maze size; its experiment is the
//! shipped config `configs/maze/<entrant>-<N>x<N>-quick.toml` (the quick protocol: levels
//! 1..=4, at most 300k PPO steps; `--set` overrides reach every run, so the full protocol is
//! the same cells with `maze.last_level` and the step budget raised). As in the protocol
//! study ([`crate::study`]), each (cell, seed) is one idempotent `cargo xtask train --resume`
//! process whose run directory `<out>/<config name>/seed-<seed>` is its key, the setup
//! commands pretrain the executors the XLVIN cells name (once, before any run, so parallel
//! runs never race to pretrain the same directory), and [`maze_report`] reads only what
//! the runs wrote: `summary.json`'s `curriculum` (one [`LevelLine`] per ended level).
//!
//! What the report counts: the levels each seed passed; per level, over the seeds that
//! ended it, the training episodes, PPO environment steps and training seconds spent on it;
//! the held-out success after each passed level, both on the passed level's own test mazes
//! (the reading of the paper's Figure 9) and pooled over the test mazes of every level up
//! to it; and the executor pretraining (synthetic graphs: no environment transitions).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use serde::{Deserialize, Serialize};
use xlvin_maze::LevelOutcome;
use xlvin_ppo::Regime;

use crate::plan::{PlanCommand, StudyPlan, named_executor};
use crate::report_file::write_keeping_analysis;
use crate::study::{mean_se, thousands};
use xlvin_trainer::config::{ConfigDir, ExperimentConfig, Override};
use xlvin_trainer::plot::{CurvePoint, plot_comparison};
use xlvin_trainer::records::LevelLine;
use xlvin_trainer::run_dir;

/// An entrant of the maze experiment: a name whose config for maze side `N` is
/// `maze/<name>-<N>x<N>-quick.toml` in the config folder, which says its agent and its
/// `[model]` table. The shipped entrants and their report order are data,
/// `configs/maze/entrants.toml` ([`MazeEntrant::shipped`]): an ablation is a config file per
/// size and a line there.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(transparent)]
pub struct MazeEntrant(String);

/// The list of the shipped entrants, in the config folder.
pub const ENTRANTS_FILE: &str = "maze/entrants.toml";

impl MazeEntrant {
    /// The entrant `name` (its configs are `maze/<name>-<N>x<N>-quick.toml`).
    pub fn new(name: impl Into<String>) -> Self {
        Self(name.into())
    }

    /// The name in config files and on the command line.
    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// The shipped entrants in report order ([`ENTRANTS_FILE`] in `configs`).
    pub fn shipped(configs: &ConfigDir) -> anyhow::Result<Vec<MazeEntrant>> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            entrants: Vec<String>,
        }
        let path = configs.path().join(ENTRANTS_FILE);
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading the maze entrants, {}", path.display()))?;
        let file: File =
            toml::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
        if file.entrants.is_empty() {
            bail!("{} lists no entrant", path.display());
        }
        Ok(file.entrants.into_iter().map(Self).collect())
    }

    /// The shipped entrant named `name` (case-insensitive); the error lists them.
    pub fn parse(name: &str, configs: &ConfigDir) -> anyhow::Result<MazeEntrant> {
        let shipped = Self::shipped(configs)?;
        shipped
            .iter()
            .find(|e| e.as_str().eq_ignore_ascii_case(name))
            .cloned()
            .ok_or_else(|| {
                let known: Vec<&str> = shipped.iter().map(MazeEntrant::as_str).collect();
                anyhow::anyhow!("unknown maze agent {name:?} (known: {})", known.join(", "))
            })
    }
}

impl std::fmt::Display for MazeEntrant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The maze sizes of the paper's appendix F.
pub const MAZE_SIZES: [usize; 2] = [8, 16];

/// The experiment's seeds when none are named (`cargo xtask reproduce mazes`).
pub const DEFAULT_SEEDS: std::ops::Range<u64> = 0..3;

/// One agent on one maze size.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct MazeCell {
    /// The agent.
    pub entrant: MazeEntrant,
    /// Maze side N (`Maze{N}x{N}-v0`).
    pub size: usize,
}

impl MazeCell {
    /// Every cell of `entrants` x `sizes`, size-major.
    pub fn all(entrants: &[MazeEntrant], sizes: &[usize]) -> Vec<MazeCell> {
        sizes
            .iter()
            .flat_map(|&size| {
                entrants.iter().map(move |entrant| MazeCell {
                    entrant: entrant.clone(),
                    size,
                })
            })
            .collect()
    }

    /// The cell's config, relative to the config folder.
    pub fn config(&self) -> PathBuf {
        PathBuf::from(format!(
            "maze/{}-{n}x{n}-quick.toml",
            self.entrant,
            n = self.size
        ))
    }
}

/// What the maze experiment covers and where it writes.
#[derive(Debug, Clone)]
pub struct MazeStudyOptions {
    /// Agents.
    pub entrants: Vec<MazeEntrant>,
    /// Maze sizes.
    pub sizes: Vec<usize>,
    /// Seeds of every cell.
    pub seeds: Vec<u64>,
    /// Root of the run directories (absolute, so the commands run from anywhere).
    pub out: PathBuf,
    /// Overrides for every run.
    pub overrides: Vec<Override>,
    /// Where the config files are.
    pub configs: ConfigDir,
}

/// A cell's config as its runs load it: the shipped file with the overrides.
fn load_cell(opts: &MazeStudyOptions, cell: &MazeCell) -> anyhow::Result<ExperimentConfig> {
    let path = opts.configs.path().join(cell.config());
    if !path.is_file() {
        bail!(
            "{} on {n}x{n} mazes has no config {} (sizes with configs: 8, 16)",
            cell.entrant,
            path.display(),
            n = cell.size
        );
    }
    let cfg = ExperimentConfig::load(&path, &opts.overrides)
        .with_context(|| format!("loading {}", path.display()))?;
    if cfg.env != format!("Maze{n}x{n}-v0", n = cell.size) {
        bail!(
            "{} trains {} on {}, not on Maze{n}x{n}-v0",
            path.display(),
            cfg.agent,
            cfg.env,
            n = cell.size
        );
    }
    Ok(cfg)
}

/// The plan: the executor pretrainings, then one `train` command per (cell, seed),
/// seed-major. Checks the options and loads every cell's config (an error names a
/// missing or mismatched one).
pub fn maze_plan(opts: &MazeStudyOptions) -> anyhow::Result<StudyPlan<MazeCell>> {
    if opts.seeds.is_empty() || opts.entrants.is_empty() || opts.sizes.is_empty() {
        bail!("the maze experiment needs at least one seed, one agent and one size");
    }
    let cells = MazeCell::all(&opts.entrants, &opts.sizes);
    let loaded = cells
        .iter()
        .map(|c| load_cell(opts, c))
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
            let cmd = PlanCommand::train(
                &[opts.configs.path().join(cell.config())],
                opts.overrides.iter().map(ToString::to_string),
                seed,
                &opts.out,
                &cfg.run_name(),
            );
            runs.push((cell.clone(), seed, cmd));
        }
    }
    Ok(StudyPlan { setup, runs })
}

/// One level of one cell, over the seeds that ended it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LevelStats {
    /// The level (difficulty).
    pub level: u32,
    /// Seeds that passed it.
    pub passed: usize,
    /// Seeds that gave it up (the episode cap).
    pub gave_up: usize,
    /// Seeds whose step budget ran out on it.
    pub unfinished: usize,
    /// Those seeds' mean success rate over the level's last window (1,000 episodes, or
    /// all of them when fewer).
    pub unfinished_window: Option<f64>,
    /// Mean training episodes on it, over the seeds that passed it.
    pub episodes: Option<f64>,
    /// Mean PPO environment steps on it, over the seeds that passed it.
    pub env_steps: Option<f64>,
    /// Mean training seconds on it, over the seeds that passed it.
    pub train_s: Option<f64>,
    /// Held-out success on this level's test mazes right after passing it: mean over the
    /// seeds that passed it, and its standard error (Figure 9's reading).
    pub held_out: Option<(f64, f64)>,
    /// Held-out success pooled over the test mazes of every level evaluated after passing
    /// it (levels up to it, by default): mean over seeds and standard error.
    pub held_out_up_to: Option<(f64, f64)>,
}

/// One seed's course through the levels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeedLevels {
    /// The seed.
    pub seed: u64,
    /// Levels passed.
    pub passed: u32,
    /// The level the run stopped on without passing it, if any.
    pub stopped_on: Option<u32>,
    /// When PPO's step budget ran out on a level: that level's training episodes and the
    /// success rate over its last window (from the run's final checkpoint).
    pub unfinished: Option<(u64, f64)>,
    /// PPO environment steps of the whole run.
    pub env_steps: u64,
    /// Training seconds of the whole run (collection and updates).
    pub train_s: f64,
}

/// One cell's numbers over its finished seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MazeCellResult {
    /// The cell.
    pub cell: MazeCell,
    /// The run name (directory under the output root).
    pub name: String,
    /// Finished seeds, one record each.
    pub seeds: Vec<SeedLevels>,
    /// Seeds planned but not (yet) finished.
    pub missing: Vec<u64>,
    /// Every level some seed ended or stopped on, in order.
    pub levels: Vec<LevelStats>,
    /// Levels passed: mean over seeds and standard error.
    pub passed: Option<(f64, f64)>,
    /// Environment steps per training second, over all finished seeds.
    pub steps_per_s: Option<f64>,
}

fn success(line: &LevelLine, own_only: bool) -> Option<f64> {
    let (s, n) = line
        .eval
        .iter()
        .filter(|e| !own_only || e.level == line.level)
        .fold((0usize, 0usize), |(s, n), e| {
            (s + e.successes, n + e.episodes)
        });
    (n > 0).then(|| s as f64 / n as f64)
}

/// Reads the finished runs of `cell` under `out` (run directories `<out>/<name>/seed-N`).
pub fn cell_result(
    out: &Path,
    cell: MazeCell,
    name: &str,
    seeds: &[u64],
) -> anyhow::Result<MazeCellResult> {
    let root = out.join(name);
    let mut done = Vec::new();
    let mut missing = Vec::new();
    let mut summaries = Vec::new();
    for &seed in seeds {
        let dir = run_dir::seed_dir(&root, seed);
        let Some(summary) = run_dir::read_finished(&dir)? else {
            missing.push(seed);
            continue;
        };
        let curriculum = summary.curriculum.clone().with_context(|| {
            format!(
                "{}: summary.json has no curriculum (not a maze run)",
                dir.display()
            )
        })?;
        let unfinished = match curriculum.unfinished_level {
            Some(l) => {
                let c = xlvin_trainer::continual::read_final_curriculum(&dir)?;
                if c.level() != Some(l) {
                    bail!(
                        "{}: the final checkpoint is on level {:?}, the summary stopped on {l}",
                        dir.display(),
                        c.level()
                    );
                }
                Some((c.episodes_on_level(), c.window_success_rate()))
            }
            None => None,
        };
        let gave_up = curriculum
            .levels
            .iter()
            .find(|l| l.outcome == LevelOutcome::GaveUp)
            .map(|l| l.level);
        done.push(SeedLevels {
            seed,
            passed: curriculum
                .levels
                .iter()
                .filter(|l| l.outcome == LevelOutcome::Passed)
                .count() as u32,
            stopped_on: gave_up.or(curriculum.unfinished_level),
            unfinished,
            env_steps: summary.env_steps,
            train_s: summary.wall_s,
        });
        summaries.push(curriculum);
    }
    // Every level some seed ended, and those the step budget ran out on.
    let mut by_level: BTreeMap<u32, Vec<&LevelLine>> = BTreeMap::new();
    for l in summaries.iter().flat_map(|c| &c.levels) {
        by_level.entry(l.level).or_default().push(l);
    }
    for l in summaries.iter().filter_map(|c| c.unfinished_level) {
        by_level.entry(l).or_default();
    }
    let mean = |xs: Vec<f64>| mean_se(&xs).map(|(m, _)| m);
    let levels = by_level
        .into_iter()
        .map(|(level, lines)| {
            let passed: Vec<&&LevelLine> = lines
                .iter()
                .filter(|l| l.outcome == LevelOutcome::Passed)
                .collect();
            // The seeds whose budget ran out on this level: their last windows.
            let windows: Vec<f64> = done
                .iter()
                .filter(|s| s.stopped_on == Some(level))
                .filter_map(|s| s.unfinished.map(|(_, rate)| rate))
                .collect();
            LevelStats {
                level,
                passed: passed.len(),
                gave_up: lines.len() - passed.len(),
                unfinished: windows.len(),
                unfinished_window: mean(windows),
                episodes: mean(passed.iter().map(|l| l.train_episodes as f64).collect()),
                env_steps: mean(passed.iter().map(|l| l.env_steps as f64).collect()),
                train_s: mean(passed.iter().map(|l| l.train_s).collect()),
                held_out: mean_se(
                    &passed
                        .iter()
                        .filter_map(|l| success(l, true))
                        .collect::<Vec<_>>(),
                ),
                held_out_up_to: mean_se(
                    &passed
                        .iter()
                        .filter_map(|l| success(l, false))
                        .collect::<Vec<_>>(),
                ),
            }
        })
        .collect();
    let (steps, secs) = done
        .iter()
        .fold((0u64, 0.0), |(n, t), s| (n + s.env_steps, t + s.train_s));
    Ok(MazeCellResult {
        cell,
        name: name.to_string(),
        passed: mean_se(&done.iter().map(|s| f64::from(s.passed)).collect::<Vec<_>>()),
        steps_per_s: (secs > 0.0).then(|| steps as f64 / secs),
        seeds: done,
        missing,
        levels,
    })
}

/// The maze experiment's report: every cell, in plan order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MazeReport {
    /// The cells.
    pub cells: Vec<MazeCellResult>,
    /// The protocols the cells were trained under ([`protocol`]), each once, in cell
    /// order: one when every cell shares the levels and the budget.
    pub protocols: Vec<String>,
}

/// The continual protocol of a maze config, in words: its levels, PPO's step budget and
/// the give-up cap (e.g. "levels 1..=4, at most 300,000 PPO steps, a level given up after
/// 1,000,000 episodes").
pub fn protocol(cfg: &ExperimentConfig) -> String {
    // The section the trainer runs: a config without `[maze]` gets the defaults.
    let maze = cfg.maze.clone().unwrap_or_default();
    let levels = match maze.last_level {
        Some(last) => format!("levels {}..={last}", maze.first_level),
        None => format!("levels {} to the dataset's highest", maze.first_level),
    };
    let budget = match cfg.ppo.regime {
        Regime::Steps { total_steps, .. } => {
            format!("at most {} PPO steps", thousands(total_steps))
        }
        other => format!("{} PPO iterations", other.iterations()),
    };
    format!(
        "{levels}, {budget}, a level given up after {} episodes",
        thousands(maze.max_episodes_per_level)
    )
}

/// Rebuilds the report from the run directories under `opts.out`.
pub fn maze_report(opts: &MazeStudyOptions) -> anyhow::Result<MazeReport> {
    let mut cells = Vec::new();
    let mut protocols: Vec<String> = Vec::new();
    for c in MazeCell::all(&opts.entrants, &opts.sizes) {
        let cfg = load_cell(opts, &c)?;
        let p = protocol(&cfg);
        if !protocols.contains(&p) {
            protocols.push(p);
        }
        cells.push(cell_result(&opts.out, c, &cfg.run_name(), &opts.seeds)?);
    }
    Ok(MazeReport { cells, protocols })
}

fn pm(x: Option<(f64, f64)>, digits: usize) -> String {
    match x {
        Some((m, s)) if s.is_finite() => format!("{m:.digits$} ± {s:.digits$}"),
        Some((m, _)) => format!("{m:.digits$}"),
        None => "-".into(),
    }
}

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "-".into(), |v| format!("{v:.digits$}"))
}

/// Where a report's figures go: the folder named after the report (`docs/maze-results.md`
/// -> `docs/maze-results/`).
pub fn figure_dir(report: &Path) -> PathBuf {
    let stem = report
        .file_stem()
        .map_or_else(|| "maze-results".into(), |s| s.to_os_string());
    report.with_file_name(stem)
}

/// A figure of the report: the maze size it shows, its title and its path relative to the
/// report.
pub type Figure = (usize, String, PathBuf);

impl MazeReport {
    /// The maze sizes of the cells, in order.
    fn sizes(&self) -> Vec<usize> {
        let mut sizes: Vec<usize> = self.cells.iter().map(|c| c.cell.size).collect();
        sizes.dedup();
        sizes
    }
}

/// The markdown of the report (the figures it links are written by [`write_maze_markdown`]).
pub fn maze_markdown(
    report: &MazeReport,
    command: &str,
    seeds: &[u64],
    figures: &[Figure],
) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# The continual-maze experiment (appendix F, Figure 9)\n"
    );
    let _ = writeln!(
        md,
        "Generated by `{command}` from the run directories alone (`--report-only` rebuilds it).\n\
         Every cell: one shipped config `configs/maze/<agent>-<N>x<N>-quick.toml` (the\n\
         continual protocol on a generated dataset: {}; a level passed at 95% success over its\n\
         last 1,000 training episodes, held-out test mazes never trained on), {} seed(s)\n\
         planned. Environment transitions: every number below counts PPO's training steps only\n\
         (the held-out evaluations are greedy, one episode per test maze, and train nothing);\n\
         the XLVIN executors are pretrained on synthetic graphs (random graphs or maze MDPs\n\
         from the generator and the exact solver), no environment transitions. Means are over\n\
         the seeds that finished (± standard error); per-level costs over the seeds that\n\
         passed the level.\n",
        match report.protocols.as_slice() {
            [] => "as configured".to_string(),
            [one] => one.clone(),
            several => format!("one of {}", several.join("; ")),
        },
        seeds.len()
    );
    for size in report.sizes() {
        let cells: Vec<&MazeCellResult> = report
            .cells
            .iter()
            .filter(|c| c.cell.size == size)
            .collect();
        let _ = writeln!(md, "## {size}x{size} mazes\n");
        let _ = writeln!(
            md,
            "| agent | run | seeds | levels passed | per seed (passed; stopped on, or the steps to pass every level) | PPO steps per seed | train s per seed | steps/s |"
        );
        let _ = writeln!(md, "|---|---|---:|---:|---|---:|---:|---:|");
        for c in &cells {
            let n = c.seeds.len().max(1) as f64;
            let per_seed: Vec<String> = c
                .seeds
                .iter()
                .map(|s| match (s.stopped_on, s.unfinished) {
                    (Some(l), Some((episodes, rate))) => format!(
                        "s{}: {} (level {l}: {:.1}% of the last window, {episodes} episodes)",
                        s.seed,
                        s.passed,
                        100.0 * rate
                    ),
                    (Some(l), None) => format!("s{}: {} (gave up level {l})", s.seed, s.passed),
                    (None, _) => format!("s{}: {} in {} steps", s.seed, s.passed, s.env_steps),
                })
                .collect();
            let _ = writeln!(
                md,
                "| `{}` | `{}` | {}{} | {} | {} | {} | {} | {} |",
                c.cell.entrant,
                c.name,
                c.seeds.len(),
                if c.missing.is_empty() {
                    String::new()
                } else {
                    format!(" ({} missing)", c.missing.len())
                },
                pm(c.passed, 1),
                if per_seed.is_empty() {
                    "-".into()
                } else {
                    per_seed.join("; ")
                },
                if c.seeds.is_empty() {
                    "-".into()
                } else {
                    format!(
                        "{:.0}",
                        c.seeds.iter().map(|s| s.env_steps as f64).sum::<f64>() / n
                    )
                },
                if c.seeds.is_empty() {
                    "-".into()
                } else {
                    format!("{:.0}", c.seeds.iter().map(|s| s.train_s).sum::<f64>() / n)
                },
                opt(c.steps_per_s, 0),
            );
        }
        let _ = writeln!(
            md,
            "\nPer level: seeds that passed / gave up / ran out of steps on it; the mean\n\
             training episodes, PPO steps and seconds it took (seeds that passed it); the\n\
             held-out success right after passing it, on its own test mazes and pooled over\n\
             the test mazes of every level up to it; for the seeds that ran out of steps on\n\
             it, their mean training success over its last window (1,000 episodes; 95%\n\
             passes).\n"
        );
        let _ = writeln!(
            md,
            "| agent | level | passed / gave up / unfinished | episodes | PPO steps | train s | held-out, this level | held-out, levels up to it | unfinished: last window |"
        );
        let _ = writeln!(md, "|---|---:|---|---:|---:|---:|---:|---:|---:|");
        for c in &cells {
            for l in &c.levels {
                let _ = writeln!(
                    md,
                    "| `{}` | {} | {} / {} / {} | {} | {} | {} | {} | {} | {} |",
                    c.cell.entrant,
                    l.level,
                    l.passed,
                    l.gave_up,
                    l.unfinished,
                    opt(l.episodes, 0),
                    opt(l.env_steps, 0),
                    opt(l.train_s, 0),
                    pm(l.held_out, 2),
                    pm(l.held_out_up_to, 2),
                    l.unfinished_window
                        .map_or_else(|| "-".into(), |w| format!("{:.1}%", 100.0 * w)),
                );
            }
        }
        for (_, title, file) in figures.iter().filter(|f| f.0 == size) {
            let _ = writeln!(md, "\n![{title}]({})", file.display());
        }
        md.push('\n');
    }
    md
}

/// Writes the report to `path` (keeping everything from [`crate::report_file::ANALYSIS_MARKER`] on in an
/// existing file) and its figures, one per maze size and reading, in [`figure_dir`].
pub fn write_maze_markdown(
    report: &MazeReport,
    path: &Path,
    command: &str,
    seeds: &[u64],
) -> anyhow::Result<()> {
    let dir = figure_dir(path);
    let mut figures = Vec::new();
    for size in report.sizes() {
        for (suffix, what, pick) in [
            (
                "",
                "on the passed level's test mazes",
                (|l: &LevelStats| l.held_out) as fn(&LevelStats) -> Option<(f64, f64)>,
            ),
            (
                "-up-to",
                "on the test mazes of every level up to it",
                |l: &LevelStats| l.held_out_up_to,
            ),
        ] {
            let series: Vec<(String, Vec<CurvePoint>)> = report
                .cells
                .iter()
                .filter(|c| c.cell.size == size)
                .map(|c| {
                    let pts: Vec<CurvePoint> = c
                        .levels
                        .iter()
                        .filter_map(|l| pick(l).map(|(m, _)| (f64::from(l.level), m)))
                        .collect();
                    (c.cell.entrant.to_string(), pts)
                })
                .filter(|(_, pts)| !pts.is_empty())
                .collect();
            if series.is_empty() {
                continue;
            }
            std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
            let file = dir.join(format!("maze{size}x{size}{suffix}.svg"));
            let title = format!("{size}x{size}: held-out success after passing level d, {what}");
            plot_comparison(
                &file,
                &title,
                ("level passed d", "held-out success"),
                &series,
            )?;
            let rel = file
                .strip_prefix(path.parent().unwrap_or(Path::new(".")))
                .unwrap_or(&file)
                .to_path_buf();
            figures.push((size, title, rel));
        }
    }
    let md = maze_markdown(report, command, seeds, &figures);
    write_keeping_analysis(path, &md)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report_file::ANALYSIS_MARKER;

    fn opts(out: &Path) -> MazeStudyOptions {
        MazeStudyOptions {
            entrants: MazeEntrant::shipped(&ConfigDir::workspace()).unwrap(),
            sizes: MAZE_SIZES.to_vec(),
            seeds: vec![0, 1],
            out: out.to_path_buf(),
            overrides: vec![],
            configs: ConfigDir::workspace(),
        }
    }

    #[test]
    fn every_cell_has_a_config_that_trains_its_agent_on_its_size() {
        maze_plan(&opts(&std::env::temp_dir().join("maze-study"))).unwrap();
    }

    #[test]
    fn the_gvin_remedy_entrant_is_the_detached_gvin_with_the_goal_start_and_the_row_bound() {
        let o = opts(Path::new("/r"));
        for size in MAZE_SIZES {
            let model = |name: &str| {
                let entrant = MazeEntrant::new(name);
                load_cell(&o, &MazeCell { entrant, size }).unwrap().model
            };
            let remedy = model("gvin-goal-bounded");
            let get = |key: &str| remedy.get(key).cloned();
            assert_eq!(get("detach_critic"), Some(toml::Value::Boolean(true)));
            assert_eq!(get("positive_goal_init"), Some(toml::Value::Boolean(true)));
            assert_eq!(get("bounded_operator"), Some(toml::Value::Boolean(true)));
            assert_eq!(get("operator_bound"), Some(toml::Value::Float(1.5)));
            assert_eq!(get("k"), model("gvin").get("k").cloned());
        }
    }

    #[test]
    fn the_detached_vin_entrant_is_the_vin_with_its_critic_detached_and_nothing_else() {
        let o = opts(Path::new("/r"));
        for size in MAZE_SIZES {
            let cell = |name: &str| {
                let entrant = MazeEntrant::new(name);
                load_cell(&o, &MazeCell { entrant, size }).unwrap()
            };
            let (vin, detached) = (cell("vin"), cell("vin-detached"));
            assert_eq!(detached.agent, xlvin_trainer::AgentKind::Vin);
            let mut model = detached.model.clone();
            assert_eq!(
                model.remove("detach_critic"),
                Some(toml::Value::Boolean(true))
            );
            assert_eq!(model, vin.model);
            assert_eq!(detached.ppo, vin.ppo);
            assert_eq!(detached.maze, vin.maze);
        }
    }

    #[test]
    fn the_protocol_line_names_the_levels_and_the_budget_the_configs_train_under() {
        let cell = MazeCell {
            entrant: MazeEntrant::new("vin"),
            size: 8,
        };
        let mut o = opts(Path::new("/r"));
        assert_eq!(
            protocol(&load_cell(&o, &cell).unwrap()),
            "levels 1..=4, at most 300,000 PPO steps, a level given up after 1,000,000 episodes"
        );
        o.overrides = vec!["maze.last_level=8".parse().unwrap()];
        assert!(protocol(&load_cell(&o, &cell).unwrap()).starts_with("levels 1..=8, "));
        assert_eq!(thousands(999), "999");
        assert_eq!(thousands(1_000), "1,000");
        assert_eq!(thousands(61_440), "61,440");
    }

    #[test]
    fn the_plan_pretrains_each_named_executor_once_then_runs_every_cell_seed_major() {
        let plan = maze_plan(&opts(Path::new("/r"))).unwrap();
        // xlvin-r and xlvin-r-agent-goal (both sizes) share one executor, xlvin-mdp and
        // xlvin-mdp-agent-goal (both sizes) another.
        assert_eq!(plan.setup.len(), 2);
        assert!(plan.setup.iter().all(|c| c.args[0] == "pretrain-executor"));
        assert_eq!(plan.runs.len(), 2 * 12 * 2);
        assert!(plan.runs[..24].iter().all(|(_, s, _)| *s == 0));
        let (cell, _, cmd) = &plan.runs[6];
        assert_eq!(
            *cell,
            MazeCell {
                entrant: MazeEntrant::new("vin"),
                size: 8
            }
        );
        assert_eq!(
            cmd.run_dir.as_deref(),
            Some(Path::new("/r/vin-maze8x8-quick/seed-0"))
        );
        assert!(cmd.shell().contains("--resume"), "{}", cmd.shell());
    }

    #[test]
    fn unknown_agents_and_sizes_without_configs_are_named() {
        let err = MazeEntrant::parse("gvn", &ConfigDir::workspace())
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("gvn") && err.contains("gvin, gvin-detached, gvin-goal-bounded, gppn"),
            "{err}"
        );
        let mut o = opts(Path::new("/r"));
        o.sizes = vec![12];
        let err = maze_plan(&o).unwrap_err().to_string();
        assert!(err.contains("12x12"), "{err}");
    }

    fn line(
        level: u32,
        outcome: LevelOutcome,
        steps: u64,
        eval: &[(u32, usize, usize)],
    ) -> LevelLine {
        LevelLine {
            level,
            outcome,
            train_episodes: steps / 10,
            train_successes: steps / 20,
            window_success_rate: 0.95,
            env_steps: steps,
            train_s: steps as f64 / 100.0,
            iteration: 1,
            total_env_steps: steps,
            eval: eval
                .iter()
                .map(|&(level, episodes, successes)| xlvin_maze::EvalRecord {
                    level,
                    episodes,
                    successes,
                    success_rate: successes as f64 / episodes as f64,
                })
                .collect(),
            eval_s: 0.0,
        }
    }

    fn write_run(
        root: &Path,
        seed: u64,
        finished: bool,
        levels: Vec<LevelLine>,
        unfinished: Option<u32>,
    ) {
        let dir = run_dir::seed_dir(root, seed);
        std::fs::create_dir_all(&dir).unwrap();
        let env_steps = levels.iter().map(|l| l.env_steps).sum::<u64>() + 1000;
        let highest_passed = levels
            .iter()
            .filter(|l| l.outcome == LevelOutcome::Passed)
            .map(|l| l.level)
            .max();
        let summary = xlvin_trainer::SeedSummary {
            agent: "vin".into(),
            env: "Maze8x8-v0".into(),
            seed,
            backend: "flex".into(),
            finished,
            env_steps,
            iterations: 1,
            updates: 1,
            train_episodes: 1,
            wall_s: env_steps as f64 / 100.0,
            steps_per_s: 100.0,
            final_train_return: None,
            greedy: None,
            sampled: None,
            best: None,
            run_dir: dir.display().to_string(),
            curriculum: Some(xlvin_trainer::records::ContinualSummary {
                levels,
                highest_passed,
                completed: false,
                unfinished_level: unfinished,
            }),
            games: None,
        };
        std::fs::write(
            dir.join(run_dir::SUMMARY),
            serde_json::to_string(&summary).unwrap(),
        )
        .unwrap();
        // The final checkpoint's curriculum: on the unfinished level, 7 of its 10 episodes
        // successful.
        if let Some(level) = unfinished {
            let mut c = xlvin_maze::Curriculum::new(level, 4, 10, 0.95, 1000).unwrap();
            for i in 0..10 {
                c.record(i < 7);
            }
            let checkpoint = dir.join(run_dir::CHECKPOINT);
            std::fs::create_dir_all(&checkpoint).unwrap();
            let state = serde_json::json!({
                "curriculum": c, "level_start_steps": 0, "level_start_s": 0.0, "lines": []
            });
            std::fs::write(
                checkpoint.join(xlvin_trainer::continual::CURRICULUM_STATE),
                state.to_string(),
            )
            .unwrap();
        }
    }

    #[test]
    fn the_report_counts_levels_costs_and_held_out_success_from_the_run_directories() {
        let out = std::env::temp_dir().join(format!("xlvin-maze-study-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        let root = out.join("vin-maze8x8-quick");
        let passed = LevelOutcome::Passed;
        // Seed 0 passes levels 1 and 2, then runs out of steps on 3; seed 1 passes level 1
        // and gives level 2 up; seed 2 was interrupted (not finished): missing.
        write_run(
            &root,
            0,
            true,
            vec![
                line(1, passed, 2000, &[(1, 20, 19)]),
                line(2, passed, 4000, &[(1, 20, 18), (2, 20, 14)]),
            ],
            Some(3),
        );
        write_run(
            &root,
            1,
            true,
            vec![
                line(1, passed, 3000, &[(1, 20, 17)]),
                line(2, LevelOutcome::GaveUp, 9000, &[]),
            ],
            None,
        );
        write_run(&root, 2, false, vec![], Some(1));
        let cell = MazeCell {
            entrant: MazeEntrant::new("vin"),
            size: 8,
        };
        let r = cell_result(&out, cell, "vin-maze8x8-quick", &[0, 1, 2]).unwrap();
        assert_eq!(r.missing, vec![2]);
        assert_eq!(
            r.seeds
                .iter()
                .map(|s| (s.passed, s.stopped_on, s.unfinished))
                .collect::<Vec<_>>(),
            vec![(2, Some(3), Some((10, 0.7))), (1, Some(2), None)]
        );
        let (m, se) = r.passed.unwrap();
        assert_eq!((m, se), (1.5, 0.5));
        assert_eq!(r.levels.len(), 3);
        let l1 = &r.levels[0];
        assert_eq!((l1.passed, l1.gave_up, l1.unfinished), (2, 0, 0));
        assert_eq!(l1.env_steps, Some(2500.0));
        // 19/20 and 17/20 on level 1's own test mazes.
        let (m, se) = l1.held_out.unwrap();
        assert!(
            (m - 0.9).abs() < 1e-12 && (se - 0.05).abs() < 1e-12,
            "{m} {se}"
        );
        let l2 = &r.levels[1];
        assert_eq!((l2.passed, l2.gave_up), (1, 1));
        assert_eq!(l2.env_steps, Some(4000.0), "over the seeds that passed it");
        assert_eq!(l2.held_out.unwrap().0, 0.7);
        // Pooled over levels 1 and 2: (18 + 14) / 40.
        assert_eq!(l2.held_out_up_to.unwrap().0, 0.8);
        assert_eq!(
            (
                r.levels[2].level,
                r.levels[2].passed,
                r.levels[2].unfinished,
                r.levels[2].unfinished_window
            ),
            (3, 0, 1, Some(0.7))
        );
        // All steps over all seconds: 100 steps/s by construction.
        assert!((r.steps_per_s.unwrap() - 100.0).abs() < 1e-9);

        let report = MazeReport {
            cells: vec![r],
            protocols: vec!["levels 1..=4, at most 300,000 PPO steps".into()],
        };
        let md_path = out.join("maze-results.md");
        std::fs::write(
            &md_path,
            format!("old table\n{ANALYSIS_MARKER}\nkept analysis\n"),
        )
        .unwrap();
        write_maze_markdown(&report, &md_path, "cargo xtask reproduce mazes", &[0, 1, 2]).unwrap();
        let md = std::fs::read_to_string(&md_path).unwrap();
        assert!(
            !md.contains("old table") && md.ends_with("kept analysis\n"),
            "{md}"
        );
        assert!(
            md.contains("| `vin` | `vin-maze8x8-quick` | 2 (1 missing) | 1.5 ± 0.5 |"),
            "{md}"
        );
        assert!(
            md.contains("on a generated dataset: levels 1..=4, at most 300,000 PPO steps;"),
            "{md}"
        );
        assert!(
            md.contains(
                "| `vin` | 1 | 2 / 0 / 0 | 250 | 2500 | 25 | 0.90 ± 0.05 | 0.90 ± 0.05 | - |"
            ),
            "{md}"
        );
        assert!(
            md.contains(
                "s0: 2 (level 3: 70.0% of the last window, 10 episodes); s1: 1 (gave up level 2)"
            ),
            "{md}"
        );
        assert!(
            md.contains("| `vin` | 3 | 0 / 0 / 1 | - | - | - | - | - | 70.0% |"),
            "{md}"
        );
        assert!(out.join("maze-results/maze8x8.svg").is_file());
        assert!(md.contains("](maze-results/maze8x8-up-to.svg)"), "{md}");
        let _ = std::fs::remove_dir_all(&out);
    }

    #[test]
    fn a_seed_that_passed_every_level_is_reported_with_the_steps_it_took() {
        let out =
            std::env::temp_dir().join(format!("xlvin-maze-study-steps-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        let root = out.join("vin-maze8x8-quick");
        let passed = LevelOutcome::Passed;
        // Levels 1-4 passed in 2,000 + 1,000 + 3,000 + 4,000 steps; `write_run` adds 1,000
        // steps of the run beyond the levels' (the rollout the last level passed in).
        let levels = (1..=4)
            .zip([2000, 1000, 3000, 4000])
            .map(|(level, steps)| line(level, passed, steps, &[(level, 20, 19)]))
            .collect();
        write_run(&root, 7, true, levels, None);
        let cell = MazeCell {
            entrant: MazeEntrant::new("vin"),
            size: 8,
        };
        let r = cell_result(&out, cell, "vin-maze8x8-quick", &[7]).unwrap();
        assert_eq!(r.seeds[0].stopped_on, None);
        let report = MazeReport {
            cells: vec![r],
            protocols: vec![],
        };
        let md_path = out.join("maze-results.md");
        write_maze_markdown(&report, &md_path, "cargo xtask reproduce mazes", &[7]).unwrap();
        let md = std::fs::read_to_string(&md_path).unwrap();
        assert!(
            md.contains("| 4.0 | s7: 4 in 11000 steps | 11000 |"),
            "{md}"
        );
        let _ = std::fs::remove_dir_all(&out);
    }
}
