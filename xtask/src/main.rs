//! `cargo xtask <command>`: the project's entry points.
//!
//! Each command lives in its own module with a clap `Args` struct and a `run` function.
//! Commands that report results accept `--json` and then print exactly one JSON object
//! as the last line of stdout (progress bars and logs go to stderr).

use clap::{Parser, Subcommand};

mod env_throughput;
mod lunar;
mod mazes;
mod replay;
mod util;

/// Project commands of xlvin-rs.
#[derive(Debug, Parser)]
#[command(name = "cargo xtask", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Replay Gymnasium reference trajectories and report the largest deviations.
    ReplayReference(replay::Args),
    /// Measure environment steps per second with random actions.
    EnvThroughput(env_throughput::Args),
    /// Run Gymnasium's LunarLander heuristic controller and report its returns.
    LunarHeuristic(lunar::Args),
    /// Generate a maze dataset, print its difficulty histogram and render a maze.
    Mazes(mazes::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::ReplayReference(args) => replay::run(args),
        Command::EnvThroughput(args) => env_throughput::run(args),
        Command::LunarHeuristic(args) => lunar::run(args),
        Command::Mazes(args) => mazes::run(args),
    };
    if let Err(err) = result {
        eprintln!("error: {err:#}");
        std::process::exit(1);
    }
}
