//! `cargo xtask reproduce paper-table`: the paper's classic-control table
//! (`xlvin_studies::paper_table`); `cargo xtask reproduce cartpole-protocol`: the protocol
//! study (`xlvin_studies::study`); `cargo xtask reproduce mazes`: the continual-maze
//! experiment (`xlvin_studies::maze_study`); `cargo xtask reproduce atari`: the Atari
//! learning curves (`xlvin_studies::atari_study`).
//!
//! Every experiment runs each (cell, seed) as its own `cargo xtask train` process:
//! `--jobs N` at a time (default: the number of cores; Atari: 1 run on every core, or the
//! cores shared among `--jobs` runs through `--threads`), or `--plan FILE` writes the
//! commands (`FILE`, one independent run per line) and their setup (`FILE.setup.sh`, the
//! shared pretrainings, run first) for GNU parallel or a Slurm job array;
//! `--report-only` rebuilds the report from the run directories alone (the paper table:
//! from its run records, those of finished run directories first, else those committed
//! beside the report, so that it rebuilds on a fresh clone). Finished runs are skipped,
//! interrupted ones resume: an interrupted reproduction continues when run again.
//!
//! A report goes beside its runs (`<out>/report.md`) unless `--report FILE` names another
//! file: a committed one under `docs/` is replaced only when it is named, so a scratch
//! study never overwrites the project's tables.

use std::fmt::Write as _;
use std::path::PathBuf;

use xlvin_studies::atari_study::{self, ATARI_AGENTS, AtariGame, AtariStudyOptions};
use xlvin_studies::maze_study::{self, MAZE_SIZES, MazeEntrant, MazeStudyOptions};
use xlvin_studies::paper_table::{self, PAPER_AGENTS, PAPER_ENVS, PaperTableOptions};
use xlvin_studies::plan::StudyPlan;
use xlvin_studies::study::{self, STUDY_AGENTS, StudyOptions};
use xlvin_trainer::{AgentKind, ConfigDir, Override, SeedList};

use crate::util::{print_json_line, workspace_root};

/// Which table to reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Table {
    /// The paper's classic-control table: CartPole-v0 (10 trajectories), Acrobot-v1,
    /// MountainCar-v0 and LunarLander-v3 (100 each), strict, best and pretrained.
    #[value(name = "paper-table")]
    Paper,
    /// The controls of XLVIN-R's executor (untrained, random features, zeros, Erdős–Rényi
    /// graphs) against ppo-latent and XLVIN-R, on `--envs` (default CartPole-v0) under
    /// `--pretraining` and `--score`; its runs share the paper table's `--out`.
    Controls,
    /// The CartPole-v0 protocol study: pretraining x PPO phase x planner wiring.
    CartpoleProtocol,
    /// The continual-maze experiment: maze agents x maze sizes (appendix F, Figure 9).
    Mazes,
    /// The Atari learning curves: agents x games (unclipped training games).
    Atari,
}

/// `--pretraining` of `reproduce controls`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PretrainingArg {
    /// None: the low-data budget alone.
    None,
    /// Encoder and TransE pretrained on random-policy episodes (the table's `pretrained`).
    Shared,
}

/// `--score` of `reproduce controls`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScoreArg {
    /// The final policy.
    Final,
    /// The best per-update evaluation, re-evaluated on fresh seeds.
    BestReevaluated,
}

/// Arguments of `cargo xtask reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The table.
    #[arg(value_enum)]
    pub table: Table,
    /// paper-table, controls: environments (comma-separated Gymnasium ids); default all four
    /// (paper-table), CartPole-v0 (controls).
    #[arg(long, value_delimiter = ',')]
    pub envs: Option<Vec<String>>,
    /// Agents (comma-separated); the defaults of each table are listed by `--help`
    /// ([`agents_help`]).
    #[arg(long, value_delimiter = ',', help = agents_help())]
    pub agents: Option<Vec<String>>,
    /// mazes: maze sizes (comma-separated); the default is listed by `--help`.
    #[arg(long, value_delimiter = ',', help = sizes_help())]
    pub sizes: Option<Vec<usize>>,
    /// atari: games (comma-separated: freeway, alien, enduro, hero, pong); default all five.
    #[arg(long, value_delimiter = ',')]
    pub games: Option<Vec<AtariGame>>,
    /// atari: worker threads of each run (default: the cores shared among `--jobs`).
    #[arg(long, value_parser = crate::util::parse_threads)]
    pub threads: Option<usize>,
    /// Seeds (`0..5`, `0,1,2`); the defaults of each table are listed by `--help`
    /// ([`seeds_help`]).
    #[arg(long, help = seeds_help())]
    pub seeds: Option<SeedList>,
    /// Root directory of the runs (default `runs/` in the workspace root).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The report to write (relative paths from the workspace root); default: beside the
    /// runs, `<out>/report.md`. A committed report (`docs/results.md`, `docs/protocol-study.md`,
    /// `docs/maze-results.md`, `docs/atari-results.md`) is replaced only when named here.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Runs at once, at least 1 (default: the number of cores; atari: 1).
    #[arg(long, value_parser = crate::util::parse_jobs)]
    pub jobs: Option<usize>,
    /// Write the plan (FILE: one run command per line; FILE.setup.sh:
    /// the setup to run first) instead of running it.
    #[arg(long, value_name = "FILE")]
    pub plan: Option<PathBuf>,
    /// Rebuild the report from the run directories, run nothing (paper-table: from the run
    /// records, a finished run directory's else the one committed beside the report).
    #[arg(long, conflicts_with = "plan")]
    pub report_only: bool,
    /// controls: the protocol's transition pretraining.
    #[arg(long, value_enum, default_value = "none")]
    pub pretraining: PretrainingArg,
    /// controls: the protocol's score.
    #[arg(long, value_enum, default_value = "best-reevaluated")]
    pub score: ScoreArg,
    /// Override a config value in every experiment (repeatable), e.g. `--set eval.episodes=20`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<Override>,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object as the last line of stdout.
    #[arg(long)]
    pub json: bool,
}

use atari_study::DEFAULT_SEEDS as ATARI_SEEDS;
use maze_study::DEFAULT_SEEDS as MAZE_SEEDS;
use study::DEFAULT_SEEDS as PROTOCOL_SEEDS;

/// `--agents`' help, built from the default agent lists it names, so it cannot drift
/// from them.
fn agents_help() -> String {
    fn list<'a>(names: impl Iterator<Item = &'a str>) -> String {
        names.collect::<Vec<_>>().join(", ")
    }
    format!(
        "Agents (comma-separated); default {} (paper-table), {} (cartpole-protocol), {} (mazes), {} (atari)",
        list(PAPER_AGENTS.iter().map(|a| a.as_str())),
        list(STUDY_AGENTS.iter().map(|a| a.as_str())),
        list(
            MazeEntrant::shipped(&ConfigDir::workspace())
                .unwrap_or_default()
                .iter()
                .map(|e| e.as_str()),
        ),
        list(ATARI_AGENTS.iter().map(|a| a.as_str())),
    )
}

/// `--sizes`' help, built from [`MAZE_SIZES`].
fn sizes_help() -> String {
    let sizes: Vec<String> = MAZE_SIZES.iter().map(ToString::to_string).collect();
    format!(
        "mazes: maze sizes (comma-separated); default {}",
        sizes.join(",")
    )
}

/// `--seeds`' help, built from the defaults it names.
fn seeds_help() -> String {
    format!(
        "Seeds (`0..5`, `0,1,2`); default 0..20 on CartPole-v0 and 0..10 on the others (paper-table), {:?} (cartpole-protocol), {:?} (mazes), {:?} (atari)",
        PROTOCOL_SEEDS, MAZE_SEEDS, ATARI_SEEDS
    )
}

/// The command line that regenerates the report with these arguments.
fn command_line(args: &Args) -> String {
    let mut cmd = String::from(match args.table {
        Table::Paper => "cargo xtask reproduce paper-table",
        Table::Controls => "cargo xtask reproduce controls",
        Table::CartpoleProtocol => "cargo xtask reproduce cartpole-protocol",
        Table::Mazes => "cargo xtask reproduce mazes",
        Table::Atari => "cargo xtask reproduce atari",
    });
    if let Some(e) = &args.envs {
        let _ = write!(cmd, " --envs {}", e.join(","));
    }
    if args.table == Table::Controls {
        let _ = write!(
            cmd,
            " --pretraining {} --score {}",
            match args.pretraining {
                PretrainingArg::None => "none",
                PretrainingArg::Shared => "shared",
            },
            match args.score {
                ScoreArg::Final => "final",
                ScoreArg::BestReevaluated => "best-reevaluated",
            }
        );
    }
    if let Some(a) = &args.agents {
        let _ = write!(cmd, " --agents {}", a.join(","));
    }
    if let Some(games) = &args.games {
        let games: Vec<&str> = games.iter().map(|g| g.as_str()).collect();
        let _ = write!(cmd, " --games {}", games.join(","));
    }
    if let Some(sizes) = &args.sizes {
        let sizes: Vec<String> = sizes.iter().map(usize::to_string).collect();
        let _ = write!(cmd, " --sizes {}", sizes.join(","));
    }
    if let Some(s) = &args.seeds {
        let seeds: Vec<String> = s.0.iter().map(u64::to_string).collect();
        let _ = write!(cmd, " --seeds {}", seeds.join(","));
    }
    for s in &args.set {
        let _ = write!(cmd, " --set {s}");
    }
    // Runs kept elsewhere than the default are named, so that the command finds them.
    if let Some(o) = &args.out {
        let _ = write!(cmd, " --out {}", o.display());
    }
    // A report written elsewhere than the default names its file, so that the command
    // rewrites that report and not the default one.
    if let Some(r) = &args.report {
        let _ = write!(cmd, " --report {}", r.display());
    }
    cmd
}

/// Runs `cargo xtask reproduce`.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.table != Table::Atari && (args.games.is_some() || args.threads.is_some()) {
        anyhow::bail!("--games and --threads belong to `reproduce atari`");
    }
    if args.table != Table::Mazes && args.sizes.is_some() {
        anyhow::bail!("--sizes belongs to `reproduce mazes`");
    }
    if !matches!(args.table, Table::Paper | Table::Controls) && args.envs.is_some() {
        anyhow::bail!("--envs belongs to `reproduce paper-table` and `reproduce controls`");
    }
    match args.table {
        Table::Paper => table(args),
        Table::Controls => controls(args),
        Table::CartpoleProtocol => protocol(args),
        Table::Mazes => mazes(args),
        Table::Atari => atari(args),
    }
}

/// `cargo xtask reproduce paper-table`.
fn table(args: Args) -> anyhow::Result<()> {
    let opts = PaperTableOptions {
        envs: args
            .envs
            .clone()
            .unwrap_or_else(|| PAPER_ENVS.iter().map(|s| s.to_string()).collect()),
        agents: match &args.agents {
            Some(a) => agent_kinds(a)?,
            None => PAPER_AGENTS.to_vec(),
        },
        seeds: args.seeds.as_ref().map(|s| s.0.clone()),
        out: plan_out(&args, "paper-table")?,
        overrides: args.set.iter().map(ToString::to_string).collect(),
        configs: ConfigDir::workspace(),
    };
    let report_path = report_path(&args, &opts.out.join("report.md"));
    let plan = paper_table::table_plan(&opts)?;
    if execute(&plan, &args)? {
        return Ok(());
    }
    let provenance = xlvin_studies::run_record::provenance(&workspace_root());
    let table = paper_table::table_report(&opts, &report_path, &provenance)?;
    if table.records.is_empty() {
        anyhow::bail!(
            "no finished run of the table under {} and no record in {}: nothing to report, {} left as it is",
            opts.out.display(),
            paper_table::records_path(&report_path).display(),
            report_path.display()
        );
    }
    paper_table::write_table_markdown(&table, &report_path, &command_line(&args))?;
    eprintln!("reproduce: wrote {}", report_path.display());
    if args.json {
        print_json_line(&table.rows)?;
    }
    Ok(())
}

/// `cargo xtask reproduce controls`.
fn controls(args: Args) -> anyhow::Result<()> {
    use xlvin_studies::controls::{self, ControlsOptions, Score};
    use xlvin_studies::study::Pretraining;
    if args.agents.is_some() {
        anyhow::bail!("--agents does not apply to `reproduce controls` (its cells are fixed)");
    }
    let opts = ControlsOptions {
        table: PaperTableOptions {
            envs: args
                .envs
                .clone()
                .unwrap_or_else(|| vec!["CartPole-v0".to_string()]),
            agents: vec![],
            seeds: args.seeds.as_ref().map(|s| s.0.clone()),
            out: plan_out(&args, "paper-table")?,
            overrides: args.set.iter().map(ToString::to_string).collect(),
            configs: ConfigDir::workspace(),
        },
        pretraining: match args.pretraining {
            PretrainingArg::None => Pretraining::None,
            PretrainingArg::Shared => Pretraining::Shared,
        },
        score: match args.score {
            ScoreArg::Final => Score::Final,
            ScoreArg::BestReevaluated => Score::BestReevaluated,
        },
    };
    let report_path = report_path(&args, &opts.table.out.join("controls.md"));
    let plan = controls::controls_plan(&opts)?;
    if execute(&plan, &args)? {
        return Ok(());
    }
    let provenance = xlvin_studies::run_record::provenance(&workspace_root());
    let report = controls::controls_report(&opts, &report_path, &provenance)?;
    if report.table.records.is_empty() {
        anyhow::bail!(
            "no finished run of the controls under {} and no record in {}: nothing to report, {} left as it is",
            opts.table.out.display(),
            paper_table::records_path(&report_path).display(),
            report_path.display()
        );
    }
    controls::write_controls_markdown(&report, &report_path, &command_line(&args))?;
    eprintln!("reproduce: wrote {}", report_path.display());
    if args.json {
        print_json_line(&report.comparisons)?;
    }
    Ok(())
}

/// `cargo xtask reproduce cartpole-protocol`.
fn protocol(args: Args) -> anyhow::Result<()> {
    let out = plan_out(&args, "cartpole-protocol")?;
    let opts = StudyOptions {
        agents: match &args.agents {
            Some(a) => agent_kinds(a)?,
            None => STUDY_AGENTS.to_vec(),
        },
        seeds: args
            .seeds
            .as_ref()
            .map_or_else(|| PROTOCOL_SEEDS.collect(), |s| s.0.clone()),
        out,
        overrides: args.set.iter().map(ToString::to_string).collect(),
        configs: ConfigDir::workspace(),
    };
    study::validate(&opts)?;
    let report_path = report_path(&args, &opts.out.join("report.md"));
    let plan = study::study_plan(&opts);
    if execute(&plan, &args)? {
        return Ok(());
    }
    let provenance = xlvin_studies::run_record::provenance(&workspace_root());
    let report = study::study_report(&opts, &report_path, &provenance)?;
    if report.records.is_empty() {
        // An empty table would replace the report's results.
        anyhow::bail!(
            "no finished run of the study under {}: nothing to report, {} left as it is",
            opts.out.display(),
            report_path.display()
        );
    }
    study::write_study_markdown(&report, &report_path, &command_line(&args), &opts.seeds)?;
    eprintln!("reproduce: wrote {}", report_path.display());
    if args.json {
        print_json_line(&report)?;
    }
    Ok(())
}

/// Parses `--agents` as trainer agents.
fn agent_kinds(names: &[String]) -> anyhow::Result<Vec<AgentKind>> {
    names
        .iter()
        .map(|a| a.parse::<AgentKind>().map_err(anyhow::Error::from))
        .collect()
}

/// The root of a many-run experiment's run directories, absolute (the commands run from
/// anywhere): `--out`, else `runs/<default>` in the workspace root.
fn plan_out(args: &Args, default: &str) -> anyhow::Result<PathBuf> {
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("runs").join(default));
    Ok(if out.is_absolute() {
        out
    } else {
        std::env::current_dir()?.join(out)
    })
}

/// The report to write: `--report` (relative paths from the workspace root), else
/// `beside_runs`. A file under `docs/` is thus written only when the user names it.
fn report_path(args: &Args, beside_runs: &std::path::Path) -> PathBuf {
    match &args.report {
        Some(r) => workspace_root().join(r),
        None => beside_runs.to_path_buf(),
    }
}

/// Writes the plan (`--plan FILE`: then returns `true`) or runs its setup and its runs
/// `--jobs` at a time (unless `--report-only`); the caller then rebuilds the report.
fn execute<C>(plan: &StudyPlan<C>, args: &Args) -> anyhow::Result<bool> {
    if let Some(file) = &args.plan {
        let setup = plan.write(file)?;
        eprintln!(
            "reproduce: wrote {} ({} setup commands) and {} ({} runs); then `{}`",
            setup.display(),
            plan.setup.len(),
            file.display(),
            plan.runs.len(),
            format_args!(
                "sh {} && parallel -j 8 < {} && {} --report-only",
                setup.display(),
                file.display(),
                command_line(args)
            ),
        );
        if args.json {
            print_json_line(&serde_json::json!({
                "setup": setup, "plan": file, "setup_commands": plan.setup.len(), "runs": plan.runs.len()
            }))?;
        }
        return Ok(true);
    }
    if args.report_only {
        return Ok(false);
    }
    let exe = std::env::current_exe()?;
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let outcome = plan.execute(&exe, jobs, |what, done, total, o| {
        let state = match (o.skipped, o.status) {
            (true, _) => "done before".to_string(),
            (false, Some(0)) => format!("ok in {:.0} s", o.seconds),
            (false, s) => format!("FAILED (status {s:?})"),
        };
        eprintln!("[{what} {done}/{total}] {state}: {}", o.command);
        if let Some(tail) = &o.error_tail {
            eprintln!("{tail}");
        }
    })?;
    eprintln!(
        "reproduce: {} runs ({} done before, {} failed) in {:.0} s with {jobs} jobs",
        outcome.runs.len(),
        outcome.skipped(),
        outcome.failed(),
        outcome.seconds
    );
    Ok(false)
}

/// `cargo xtask reproduce mazes`.
fn mazes(args: Args) -> anyhow::Result<()> {
    let opts = MazeStudyOptions {
        entrants: match &args.agents {
            Some(a) => a
                .iter()
                .map(|a| MazeEntrant::parse(a, &ConfigDir::workspace()))
                .collect::<anyhow::Result<_>>()?,
            None => MazeEntrant::shipped(&ConfigDir::workspace())?,
        },
        sizes: args.sizes.clone().unwrap_or_else(|| MAZE_SIZES.to_vec()),
        seeds: args
            .seeds
            .as_ref()
            .map_or_else(|| MAZE_SEEDS.collect(), |s| s.0.clone()),
        out: plan_out(&args, "mazes")?,
        overrides: args.set.clone(),
        configs: ConfigDir::workspace(),
    };
    let report_path = report_path(&args, &opts.out.join("report.md"));
    let plan = maze_study::maze_plan(&opts)?;
    if execute(&plan, &args)? {
        return Ok(());
    }
    let report = maze_study::maze_report(&opts)?;
    if report.cells.iter().all(|c| c.seeds.is_empty()) {
        anyhow::bail!(
            "no finished maze run under {}: nothing to report, {} left as it is",
            opts.out.display(),
            report_path.display()
        );
    }
    maze_study::write_maze_markdown(&report, &report_path, &command_line(&args), &opts.seeds)?;
    eprintln!("reproduce: wrote {}", report_path.display());
    if args.json {
        print_json_line(&report)?;
    }
    Ok(())
}

/// `cargo xtask reproduce atari`.
fn atari(args: Args) -> anyhow::Result<()> {
    let cores = xlvin_kernels::threads::available();
    let jobs = args.jobs.unwrap_or(1);
    let opts = AtariStudyOptions {
        agents: match &args.agents {
            Some(a) => agent_kinds(a)?,
            None => ATARI_AGENTS.to_vec(),
        },
        games: args
            .games
            .clone()
            .unwrap_or_else(|| AtariGame::ALL.to_vec()),
        seeds: args
            .seeds
            .as_ref()
            .map_or_else(|| ATARI_SEEDS.collect(), |s| s.0.clone()),
        out: plan_out(&args, "atari")?,
        overrides: args.set.clone(),
        configs: ConfigDir::workspace(),
        threads: args.threads.unwrap_or((cores / jobs).max(1)),
    };
    let report_path = report_path(&args, &opts.out.join("report.md"));
    let plan = atari_study::atari_plan(&opts)?;
    let args = Args {
        jobs: Some(jobs),
        ..args
    };
    if execute(&plan, &args)? {
        return Ok(());
    }
    let report = atari_study::atari_report(&opts)?;
    if report.runs.is_empty() {
        anyhow::bail!(
            "no Atari run under {}: nothing to report, {} left as it is",
            opts.out.display(),
            report_path.display()
        );
    }
    atari_study::write_atari_markdown(&report, &report_path, &command_line(&args))?;
    eprintln!("reproduce: wrote {}", report_path.display());
    if args.json {
        print_json_line(&report)?;
    }
    Ok(())
}
