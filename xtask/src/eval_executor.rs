//! `cargo xtask eval-executor`: run a pretrained executor for `T` steps on MDPs read
//! from a JSON graph file and compare it with exact value iteration
//! (`xlvin_executor::evaluate_graph_file`).
//!
//! File format (also written by `pretrain-executor --dump FILE`):
//! `{"gamma": 0.9, "graphs": [{"num_states": S, "num_actions": A,
//! "transitions": [[s, a, s2, p], ...], "rewards": [[R(s,0), ..., R(s,A-1)], ...]}]}`.
//! Any graphs in this format work (validated: indices in range, probabilities summing to
//! 1 per (s, a)). `mse` and `greedy_agreement` compare the executor's `v_T` with exact VI's
//! `v_T` (the same number of steps from `v_0 = 0`); the `*_vs_converged` fields compare
//! with the converged values and optimal policy.

use crate::util::print_json_line;
use anyhow::{Context, Result, bail};
use std::path::PathBuf;
use xlvin_graph::GraphFile;
use xlvin_trainer::BackendChoice;

/// Arguments of `eval-executor`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Directory of a pretrained executor (the `--out` of `pretrain-executor`).
    #[arg(long)]
    pub weights: PathBuf,
    /// JSON graph file.
    #[arg(long)]
    pub graphs: PathBuf,
    /// Executor steps T (each is one predicted VI step).
    #[arg(long)]
    pub steps: usize,
    /// Backend: cpu, flex, ndarray or wgpu.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// Print `{"mse", "greedy_agreement", "values", ...}` as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs `eval-executor`.
pub fn run(args: Args) -> Result<()> {
    if args.steps == 0 {
        bail!("--steps must be at least 1");
    }
    // The graph file's errors name the file.
    let (gamma, graphs) = GraphFile::read(&args.graphs)?;
    if graphs.is_empty() {
        bail!("{}: the file holds no graphs", args.graphs.display());
    }
    let device = args.backend.device()?;
    // The executor's errors name the file that is missing or broken.
    let (model, _) =
        xlvin_executor::load_model(&args.weights, &device).context("loading the executor")?;
    let report = xlvin_executor::evaluate_graph_file(&model, gamma, &graphs, args.steps)?;
    eprintln!("{report}");
    if args.json {
        print_json_line(&report)?;
    }
    Ok(())
}
