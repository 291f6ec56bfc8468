//! `cargo xtask eval-executor`: run a pretrained executor for `T` steps on MDPs read
//! from a JSON graph file and compare it with exact value iteration.
//!
//! File format (also written by `pretrain-executor --dump FILE`):
//! `{"gamma": 0.9, "graphs": [{"num_states": S, "num_actions": A,
//! "transitions": [[s, a, s2, p], ...], "rewards": [[R(s,0), ..., R(s,A-1)], ...]}]}`.
//! Any graphs in this format work (validated: indices in range, probabilities summing to
//! 1 per (s, a)). `mse` and `greedy_agreement` compare the executor's `v_T` with exact VI's
//! `v_T` (the same number of steps from `v_0 = 0`); the `*_vs_converged` fields compare
//! with the converged values and optimal policy.

use crate::pretrain::{Backend, device};
use crate::util::print_json_line;
use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::path::PathBuf;
use xlvin_executor::pretrain::{greedy_agreement, rollout_values, squared_error};
use xlvin_graph::{GraphFile, ViConfig, value_iteration};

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
    /// Backend.
    #[arg(long, value_enum, default_value = "cpu")]
    pub backend: Backend,
    /// Print `{"mse", "greedy_agreement", "values", ...}` as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Report {
    mse: f64,
    greedy_agreement: f64,
    values: Vec<Vec<f64>>,
    mse_vs_converged: f64,
    greedy_agreement_vs_optimal: f64,
    num_graphs: usize,
    num_states: usize,
    steps: usize,
    gamma: f64,
}

/// Runs `eval-executor`.
pub fn run(args: Args) -> Result<()> {
    if args.steps == 0 {
        bail!("--steps must be at least 1");
    }
    let (gamma, graphs) = GraphFile::read(&args.graphs)
        .with_context(|| format!("reading graph file {}", args.graphs.display()))?;
    if graphs.is_empty() {
        bail!("{}: the file holds no graphs", args.graphs.display());
    }
    let device = device(args.backend);
    let (model, _) = xlvin_executor::load_model(&args.weights, &device)
        .with_context(|| format!("loading executor from {}", args.weights.display()))?;
    let rollouts = rollout_values(&model, &graphs, gamma, args.steps)?;
    let exact_cfg = ViConfig {
        gamma,
        tol: 1e-4,
        max_steps: args.steps.max(10_000),
    };
    let (mut se, mut agree, mut se_conv, mut agree_opt, mut n) = (0.0, 0.0, 0.0, 0.0, 0usize);
    let mut values = Vec::with_capacity(graphs.len());
    for (g, roll) in graphs.iter().zip(rollouts) {
        let v_hat = roll.last().cloned().unwrap_or_default();
        // Exact v_T: T steps from v_0 = 0 (no early stop), and the converged values.
        let t_cfg = ViConfig {
            gamma,
            tol: 0.0,
            max_steps: args.steps,
        };
        let v_t = value_iteration(g, &t_cfg)?.last().to_vec();
        let v_star = value_iteration(g, &exact_cfg)?.last().to_vec();
        let s = g.num_states() as f64;
        se += squared_error(&v_hat, &v_t);
        se_conv += squared_error(&v_hat, &v_star);
        agree += greedy_agreement(g, &v_hat, &v_t, gamma) * s;
        agree_opt += greedy_agreement(g, &v_hat, &v_star, gamma) * s;
        n += g.num_states();
        values.push(v_hat);
    }
    let nf = n as f64;
    let report = Report {
        mse: se / nf,
        greedy_agreement: agree / nf,
        values,
        mse_vs_converged: se_conv / nf,
        greedy_agreement_vs_optimal: agree_opt / nf,
        num_graphs: graphs.len(),
        num_states: n,
        steps: args.steps,
        gamma,
    };
    eprintln!(
        "{} graphs, {} states, T = {}: value MSE {:.3e} (vs converged {:.3e}), greedy agreement {:.1}% (vs optimal {:.1}%)",
        report.num_graphs,
        n,
        args.steps,
        report.mse,
        report.mse_vs_converged,
        100.0 * report.greedy_agreement,
        100.0 * report.greedy_agreement_vs_optimal
    );
    if args.json {
        print_json_line(&report)?;
    }
    Ok(())
}
