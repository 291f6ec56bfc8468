//! `cargo xtask reproduce classic-control`: the paper's classic-control table.
//!
//! For every environment (CartPole-v0, Acrobot-v1, MountainCar-v0) and agent (PPO, PPO
//! with XLVIN's encoder, XLVIN-R, XLVIN-CP) it runs the low-data layers
//! (`configs/lowdata/<env>.toml` with `configs/agents/<agent>.toml`) for their seeds (5),
//! exactly as `cargo xtask train --agent A --env E` would, and writes a markdown report
//! (default `docs/results.md`); see `xlvin_trainer::report`. Finished seeds are reused
//! (runs resume from their checkpoints; `--fresh` starts over), so an interrupted
//! reproduction continues.

use std::fmt::Write as _;
use std::path::PathBuf;

use xlvin_trainer::report::{
    CLASSIC_CONTROL_AGENTS, CLASSIC_CONTROL_ENVS, ReproduceOptions, reproduce_classic_control,
};
use xlvin_trainer::{AgentKind, ConfigDir, Override, RunOptions, SeedList};

use crate::util::{print_json_line, workspace_root};

/// Which table to reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Table {
    /// CartPole-v0 (10 trajectories), Acrobot-v1 and MountainCar-v0 (100 each).
    ClassicControl,
}

/// Arguments of `cargo xtask reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The table.
    #[arg(value_enum)]
    pub table: Table,
    /// Environments (comma-separated Gymnasium ids); default all three.
    #[arg(long, value_delimiter = ',')]
    pub envs: Option<Vec<String>>,
    /// Agents (comma-separated); default ppo, ppo-latent, xlvin-r, xlvin-cp.
    #[arg(long, value_delimiter = ',')]
    pub agents: Option<Vec<AgentKind>>,
    /// Seeds (`0..5`, `0,1,2`); default the configs' (0..5).
    #[arg(long)]
    pub seeds: Option<SeedList>,
    /// Root directory of the runs (default `runs/` in the workspace root).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The report to write (relative paths from the workspace root).
    #[arg(long, default_value = "docs/results.md")]
    pub report: PathBuf,
    /// Override a config value in every experiment (repeatable), e.g. `--set eval.episodes=20`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<Override>,
    /// Delete existing runs instead of reusing finished seeds.
    #[arg(long)]
    pub fresh: bool,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object as the last line of stdout.
    #[arg(long)]
    pub json: bool,
}

/// The command line that regenerates the report with these arguments.
fn command_line(args: &Args) -> String {
    let mut cmd = String::from("cargo xtask reproduce classic-control");
    if let Some(e) = &args.envs {
        let _ = write!(cmd, " --envs {}", e.join(","));
    }
    if let Some(a) = &args.agents {
        let names: Vec<&str> = a.iter().map(|a| a.as_str()).collect();
        let _ = write!(cmd, " --agents {}", names.join(","));
    }
    if let Some(s) = &args.seeds {
        let seeds: Vec<String> = s.0.iter().map(u64::to_string).collect();
        let _ = write!(cmd, " --seeds {}", seeds.join(","));
    }
    for s in &args.set {
        let _ = write!(cmd, " --set {s}");
    }
    cmd
}

/// Runs `cargo xtask reproduce`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let Table::ClassicControl = args.table;
    let root = workspace_root();
    let opts = ReproduceOptions {
        envs: args
            .envs
            .clone()
            .unwrap_or_else(|| CLASSIC_CONTROL_ENVS.iter().map(|s| s.to_string()).collect()),
        agents: args
            .agents
            .clone()
            .unwrap_or_else(|| CLASSIC_CONTROL_AGENTS.to_vec()),
        seeds: args.seeds.as_ref().map(|s| s.0.clone()),
        overrides: args.set.clone(),
        report: root.join(&args.report),
        command: command_line(&args),
        run: RunOptions {
            out_dir: args.out.clone().unwrap_or_else(|| root.join("runs")),
            resume: !args.fresh,
            overwrite: args.fresh,
            progress: !args.quiet,
            stop_after: None,
            configs: ConfigDir::workspace(),
        },
    };
    let report = reproduce_classic_control(&opts)?;
    eprintln!("reproduce: wrote {}", report.report.display());
    if args.json {
        print_json_line(&report)?;
    }
    Ok(())
}
