//! `cargo xtask <command>`: the project's entry points.
//!
//! Each command lives in its own module with a clap `Args` struct and a `run` function.
//! Commands that report results accept `--json` and then print exactly one JSON object
//! as the last line of stdout (progress bars and logs go to stderr).

use clap::{Parser, Subcommand};

mod bench_atari;
mod bench_planner;
mod env_throughput;
mod eval_executor;
mod eval_maze;
mod lunar;
mod mazes;
mod pretrain;
mod pretrain_transition;
#[cfg(feature = "atari")]
mod pretrain_world_model;
mod probe_maze;
#[cfg(feature = "atari")]
mod probe_world_model;
#[cfg(feature = "atari")]
mod record_frames;
mod replay;
mod reproduce;
mod train;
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
    /// Train an agent (default: XLVIN-R on CartPole-v0 from 10 trajectories), evaluate, report.
    Train(train::Args),
    /// Reproduce a table or study of the paper and write its report (beside its runs, or `--report FILE`).
    Reproduce(reproduce::Args),
    /// Pretrain the GNN executor to run value iteration on synthetic MDPs.
    PretrainExecutor(pretrain::Args),
    /// Pretrain an environment's encoder + TransE transition on random-policy episodes, shared by all seeds.
    PretrainTransition(pretrain_transition::Args),
    /// Train appendix G's pixel VAE or XLVIN's encoder + TransE on random-policy Atari frames.
    #[cfg(feature = "atari")]
    PretrainWorldModel(pretrain_world_model::Args),
    /// Collapse and RAM probes of world models' latents beside a random network; Figure 10's PNG.
    #[cfg(feature = "atari")]
    ProbeWorldModel(probe_world_model::Args),
    /// Record an Atari frame dataset (frames, actions, rewards, RAM) played by a random or a trained policy.
    #[cfg(feature = "atari")]
    RecordFrames(record_frames::Args),
    /// Evaluate a pretrained executor on MDPs from a JSON file against exact value iteration.
    EvalExecutor(eval_executor::Args),
    /// Evaluate a trained maze agent on the mazes of a dataset file (success per difficulty).
    EvalMaze(eval_maze::Args),
    /// Linear probes of V* on held-out mazes: a maze agent's latent and executor vs a random network.
    ProbeMaze(probe_maze::Args),
    /// Replay Gymnasium reference trajectories and report the largest deviations.
    ReplayReference(replay::Args),
    /// Time the planner alone at the paper's shapes (optionally beside PyTorch).
    BenchPlanner(bench_planner::Args),
    /// Time the Atari learner (PPO's Nature CNN, XLVIN-R) per thread count (optionally beside PyTorch).
    BenchAtari(bench_atari::Args),
    /// Measure environment steps per second with random actions.
    EnvThroughput(env_throughput::Args),
    /// Run Gymnasium's LunarLander heuristic controller and report its returns.
    LunarHeuristic(lunar::Args),
    /// Generate a maze dataset, print its difficulty histogram and render a maze.
    Mazes(mazes::Args),
}

fn main() {
    let cli = Cli::parse();
    warn_without_malloc_tunables();
    let result = match cli.command {
        Command::Train(args) => train::run(args),
        Command::PretrainExecutor(args) => pretrain::run(args),
        Command::PretrainTransition(args) => pretrain_transition::run(args),
        #[cfg(feature = "atari")]
        Command::PretrainWorldModel(args) => pretrain_world_model::run(args),
        #[cfg(feature = "atari")]
        Command::ProbeWorldModel(args) => probe_world_model::run(args),
        #[cfg(feature = "atari")]
        Command::RecordFrames(args) => record_frames::run(args),
        Command::Reproduce(args) => reproduce::run(args),
        Command::EvalExecutor(args) => eval_executor::run(args),
        Command::EvalMaze(args) => eval_maze::run(args),
        Command::ProbeMaze(args) => probe_maze::run(args),
        Command::ReplayReference(args) => replay::run(args),
        Command::BenchPlanner(args) => bench_planner::run(args),
        Command::BenchAtari(args) => bench_atari::run(args),
        Command::EnvThroughput(args) => env_throughput::run(args),
        Command::LunarHeuristic(args) => lunar::run(args),
        Command::Mazes(args) => mazes::run(args),
    };
    if let Err(err) = result {
        eprintln!("error: {err:#}");
        std::process::exit(1);
    }
}

/// On glibc, `cargo xtask` runs with the malloc settings of `.cargo/config.toml`'s
/// `GLIBC_TUNABLES`, without which burn's CPU tensors are mapped and unmapped on every op
/// (training 1.7x slower: docs/architecture.md). The binary run directly (a copy of it, a
/// hand-written job script; `--plan` files call `cargo xtask`) does not get them: say so
/// once, on stderr.
fn warn_without_malloc_tunables() {
    if cfg!(all(target_os = "linux", target_env = "gnu"))
        && std::env::var_os("GLIBC_TUNABLES").is_none()
    {
        eprintln!(
            "note: GLIBC_TUNABLES is not set, so glibc's malloc returns burn's tensor buffers \
             to the kernel after every op (up to 1.7x slower training); run through `cargo \
             xtask`, or export the value in .cargo/config.toml"
        );
    }
}
