//! `cargo xtask probe-maze`: how well a linear map of a trained maze agent's
//! representations recovers the exact `V*` of held-out mazes, beside a randomly
//! initialised network of the same shape (`xlvin_studies::probe::probe_maze`).
//!
//! `--run` is the `seed-N` directory of a finished maze run of `ppo-latent`, `xlvin-r`,
//! `xlvin-cp`, `vin`, `gvin` or `gppn`; `--mazes` a dataset JSON file (`cargo xtask
//! mazes`): the probe is fitted on its train split and scored (`R^2`) on its test split.
//! For the XLVIN family `latent` is the encoder's latent and `executor` the executor's
//! output at the tree root; for a grid planner `latent` is the read-out at the agent's
//! cell that both heads take (VIN's and GVIN's Q vector, GPPN's `h_K`) and `executor` the
//! value map `v_K` at that cell (VIN, GVIN; `null` for GPPN). `critic` is the critic's own
//! value (one feature, mapped like the others). With `--json` the last stdout line is
//! the `MazeProbe` object: `{"run", "mazes", "agent", "planner", "gamma", "random_seed",
//! "train_mazes", "test_mazes", "train_states", "test_states", "unreachable_states",
//! "latent_dim", "executor_dim", "trained": {"latent": r2, "executor": r2 | null,
//! "latent_fit": r2, "executor_fit": r2 | null, "critic": r2, "critic_fit": r2,
//! "latent_max_abs": x, "executor_max_abs": x | null, "entropy": nats, "cell_rewards":
//! {"free": x, "goal": x, "wall": x} | null}, "random": {...}, "operator_rows": {"norms":
//! [x, ...], "sums": [x, ...], "peaks": [x, ...]} | null}`
//! (`*_fit`: in sample, on the train states; `*_max_abs` the largest `|feature|` over the
//! test states, `entropy` the policy's mean there; `operator_rows` GVIN's and VIN's only,
//! the L1 norm, the sum and the share of the norm on the largest entry of each row of
//! the operator their value update applies (GVIN's `P`, VIN's `W_v` kernels);
//! `cell_rewards` GVIN's only, its reward signal on a free cell, the goal and a wall, the
//! random network's with `--seed` the run's own being the run's initial one). A value
//! map that has blown up shows there as a read-out far above the rewards' scale and an
//! entropy near 0.

use std::path::PathBuf;

use anyhow::Result;
use xlvin_studies::probe::ProbeScores;
use xlvin_trainer::{BackendChoice, ConfigDir};

use crate::util::print_json_line;

/// Arguments of `probe-maze`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A finished maze run: `<out>/<name>/seed-<n>` (ppo-latent, xlvin-r, xlvin-cp, vin,
    /// gvin or gppn).
    #[arg(long)]
    pub run: PathBuf,
    /// A maze dataset file (`cargo xtask mazes --out FILE`): fitted on train, scored on test.
    #[arg(long)]
    pub mazes: PathBuf,
    /// Seed of the randomly initialised network (the run's own seed gives the run's
    /// initial encoder, transition and heads, with a random executor).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Backend: cpu, flex, ndarray or wgpu.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// Print the result as one JSON object on the last stdout line.
    #[arg(long)]
    pub json: bool,
}

fn scores(s: &ProbeScores, planner: bool) -> String {
    let (latent, executor) = if planner {
        ("read-out", "value map")
    } else {
        ("latent", "executor")
    };
    let first = format!("{latent} R^2 {:.4} (train {:.4})", s.latent, s.latent_fit);
    let second = match (s.executor, s.executor_fit) {
        (Some(e), Some(f)) => format!("{executor} R^2 {e:.4} (train {f:.4})"),
        _ => format!("no {executor}"),
    };
    let scale = match s.executor_max_abs {
        Some(e) => format!(
            "max |{latent}| {:.3e}, max |{executor}| {e:.3e}",
            s.latent_max_abs
        ),
        None => format!("max |{latent}| {:.3e}", s.latent_max_abs),
    };
    format!(
        "{first}, {second}, critic R^2 {:.4} (train {:.4}); {scale}, entropy {:.3}",
        s.critic, s.critic_fit, s.entropy
    )
}

/// Runs `probe-maze`.
pub fn run(args: Args) -> Result<()> {
    let device = args.backend.device()?;
    let configs = ConfigDir::workspace();
    let probe =
        xlvin_studies::probe::probe_maze(&args.run, &args.mazes, &configs, args.seed, &device)?;
    eprintln!(
        "{}: V* (gamma {}) of {} train states ({} mazes) -> {} test states ({} mazes)",
        probe.agent,
        probe.gamma,
        probe.train_states,
        probe.train_mazes,
        probe.test_states,
        probe.test_mazes
    );
    let planner = probe.planner;
    eprintln!("  trained: {}", scores(&probe.trained, planner));
    eprintln!(
        "  random (seed {}): {}",
        probe.random_seed,
        scores(&probe.random, planner)
    );
    if let Some(rows) = &probe.operator_rows {
        let list = |xs: &[f64]| xs.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>();
        eprintln!(
            "  trained operator's rows: L1 norms {}; sums {}; peak shares {}",
            list(&rows.norms).join(", "),
            list(&rows.sums).join(", "),
            list(&rows.peaks).join(", ")
        );
    }
    for (which, scores) in [("trained", &probe.trained), ("random", &probe.random)] {
        if let Some(r) = &scores.cell_rewards {
            eprintln!(
                "  {which} reward signal: free cell {:.4}, goal {:.4}, wall {:.4}",
                r.free, r.goal, r.wall
            );
        }
    }
    if args.json {
        print_json_line(&probe)?;
    }
    Ok(())
}
