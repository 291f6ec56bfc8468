//! `cargo xtask record-frames`: a frame dataset of an Atari game with a RAM annotation,
//! played by a seeded random policy or greedily by a trained agent (`--agent-run`, a
//! finished `seed-N` run directory), for `probe-world-model` and `pretrain-world-model`
//! (`xlvin_studies::world_model::record_dataset`). An existing file is kept (and checked
//! against the game and step count); with `--json` the last stdout line is
//! `{"dataset", "env", "policy", "records", "steps", "score"}` (`score`: the summed
//! unclipped rewards of the recorded steps).

use std::path::PathBuf;

use anyhow::Result;
use xlvin_studies::world_model::{FramePolicy, record_dataset};
use xlvin_trainer::BackendChoice;

use crate::util::print_json_line;

/// Arguments of `record-frames`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Atari id with a RAM annotation.
    #[arg(long, default_value = "FreewayNoFrameskip-v4")]
    pub env: String,
    /// Agent steps to record.
    #[arg(long, default_value_t = 20_000)]
    pub steps: usize,
    /// Seed of the first reset (and of the random policy).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A trained agent's run directory (`seed-N`): its greedy policy plays instead of the
    /// random one.
    #[arg(long)]
    pub agent_run: Option<PathBuf>,
    /// The dataset file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Worker threads of the fused convolution layers (default: every core).
    #[arg(long, value_parser = crate::util::parse_threads)]
    pub threads: Option<usize>,
    /// Print one JSON object as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs `record-frames`.
pub fn run(args: Args) -> Result<()> {
    if let Some(threads) = args.threads {
        xlvin_kernels::threads::set_threads(threads)?;
    }
    let policy = match &args.agent_run {
        Some(run) => FramePolicy::Trained(run.clone()),
        None => FramePolicy::Random,
    };
    let device = BackendChoice::Cpu.device()?;
    let data = record_dataset(
        &args.env, args.steps, args.seed, &policy, &args.out, &device,
    )?;
    let score: f64 = data.records().iter().map(|r| r.reward).sum();
    let label = match &policy {
        FramePolicy::Random => "random".to_string(),
        FramePolicy::Trained(run) => run.display().to_string(),
    };
    eprintln!(
        "{}: {} records, {} steps played by {label}, summed reward {score}; {}",
        args.env,
        data.len(),
        args.steps,
        args.out.display()
    );
    if args.json {
        print_json_line(&serde_json::json!({
            "dataset": args.out, "env": args.env, "policy": label,
            "records": data.len(), "steps": args.steps, "score": score,
        }))?;
    }
    Ok(())
}
