//! `cargo xtask eval-maze`: evaluate a trained maze agent on the mazes of a dataset file
//! (`xlvin_studies::eval_maze::eval_maze`).
//!
//! `--run` is the `seed-N` directory of a finished maze run (`cargo xtask train --env
//! Maze8x8-v0 ...`), `--mazes` a dataset JSON file in the format of `cargo xtask mazes`
//! (every maze is played once, greedily, both splits). With `--json` the last stdout line
//! is `{"mazes": n, "success": x, "by_difficulty": {"1": x, ...}, "mean_steps": x}`.

use std::path::PathBuf;

use anyhow::Result;
use xlvin_trainer::{BackendChoice, ConfigDir};

use crate::util::print_json_line;

/// Arguments of `eval-maze`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A finished maze run: `<out>/<name>/seed-<n>`.
    #[arg(long)]
    pub run: PathBuf,
    /// A maze dataset file (`cargo xtask mazes --out FILE`).
    #[arg(long)]
    pub mazes: PathBuf,
    /// Mazes played in parallel.
    #[arg(long, default_value_t = 64)]
    pub lanes: usize,
    /// Backend: cpu, flex, ndarray or wgpu.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// Print the result as one JSON object on the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs `eval-maze`.
pub fn run(args: Args) -> Result<()> {
    if args.lanes == 0 {
        anyhow::bail!("--lanes 0 must be at least 1");
    }
    let device = args.backend.device()?;
    let configs = ConfigDir::workspace();
    let eval =
        xlvin_studies::eval_maze::eval_maze(&args.run, &args.mazes, &configs, args.lanes, &device)?;
    eprintln!(
        "{} mazes: success {:.1}%, mean steps {:.2}",
        eval.mazes,
        100.0 * eval.success,
        eval.mean_steps
    );
    for (d, s) in &eval.by_difficulty {
        eprintln!("  difficulty {d:>2}: {:.1}%", 100.0 * s);
    }
    if args.json {
        print_json_line(&eval)?;
    }
    Ok(())
}
