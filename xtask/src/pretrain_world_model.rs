//! `cargo xtask pretrain-world-model`: appendix G's pixel VAE (`--kind vae`) or XLVIN's
//! encoder + TransE (`--kind transe`) trained on frames of an Atari game with a RAM
//! annotation (FreewayNoFrameskip-v4) played by a seeded random policy
//! (`xlvin_studies::world_model::pretrain_world_model`).
//!
//! The dataset (`--dataset`, default `runs/world-model-data/<env>-random-<steps>-seed<seed>.frames`)
//! is recorded when missing and shared by both kinds. `--out` gets `config.json` (first),
//! `log.jsonl` (one epoch a line), `checkpoint/` after every epoch (`--resume` continues
//! from it), `model.bpk` and `summary.json` (last). With `--json` the last stdout line is
//! the summary: `{"config", "records", "transitions", "env_steps", "epochs", "log",
//! "epochs_run_now", "wall_s"}`.

use std::path::PathBuf;

use anyhow::Result;
use xlvin_studies::world_model::{
    RunControl, WorldModelConfig, WorldModelKind, pretrain_world_model,
};
use xlvin_trainer::BackendChoice;

use crate::util::{print_json_line, workspace_root};

/// Arguments of `pretrain-world-model`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Atari id (it needs a RAM annotation: FreewayNoFrameskip-v4).
    #[arg(long, default_value = "FreewayNoFrameskip-v4")]
    pub env: String,
    /// `vae` or `transe`.
    #[arg(long)]
    pub kind: WorldModelKind,
    /// Random-policy agent steps of the dataset.
    #[arg(long, default_value_t = 20_000)]
    pub steps: usize,
    /// Passes over the transitions.
    #[arg(long, default_value_t = 1)]
    pub epochs: usize,
    /// Seed of the recording, the weights and the minibatches.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Latent width.
    #[arg(long, default_value_t = 50)]
    pub latent: usize,
    /// Minibatch size.
    #[arg(long, default_value_t = 32)]
    pub batch_size: usize,
    /// Adam's learning rate.
    #[arg(long, default_value_t = 1e-4)]
    pub lr: f64,
    /// The VAE's KL weight.
    #[arg(long, default_value_t = 1.0)]
    pub beta: f64,
    /// Train on the first N transitions only.
    #[arg(long)]
    pub max_transitions: Option<usize>,
    /// The dataset file (recorded when missing).
    #[arg(long)]
    pub dataset: Option<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Continue the run in `--out` from its last checkpoint.
    #[arg(long)]
    pub resume: bool,
    /// Replace the run in `--out`.
    #[arg(long)]
    pub overwrite: bool,
    /// Worker threads of the fused convolution layers (default: every core).
    #[arg(long, value_parser = crate::util::parse_threads)]
    pub threads: Option<usize>,
    /// Backend: cpu, flex, ndarray or wgpu.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// No progress bar.
    #[arg(long)]
    pub no_progress: bool,
    /// Print the summary as one JSON object on the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs `pretrain-world-model`.
pub fn run(args: Args) -> Result<()> {
    if let Some(threads) = args.threads {
        xlvin_kernels::threads::set_threads(threads)?;
    }
    let dataset = args.dataset.clone().unwrap_or_else(|| {
        workspace_root().join("runs/world-model-data").join(format!(
            "{}-random-{}-seed{}.frames",
            args.env.to_lowercase(),
            args.steps,
            args.seed
        ))
    });
    let mut config = WorldModelConfig::new(&args.env, args.kind, dataset, args.steps, args.seed);
    config.epochs = args.epochs;
    config.latent = args.latent;
    config.batch_size = args.batch_size;
    config.learning_rate = args.lr;
    config.beta = args.beta;
    config.max_transitions = args.max_transitions;
    let control = RunControl {
        resume: args.resume,
        overwrite: args.overwrite,
        progress: !args.no_progress,
    };
    let summary = pretrain_world_model(&config, &args.out, control, &args.backend.train_device()?)?;
    let first = summary.log.first().map_or(f64::NAN, |l| l.loss);
    let last = summary.log.last().map_or(f64::NAN, |l| l.loss);
    eprintln!(
        "{} {}: {} transitions of {} env steps, {} epochs, loss {first:.4} (first epoch) -> {last:.4} (last), {:.1} s; wrote {}",
        config.env,
        config.kind.as_str(),
        summary.transitions,
        summary.env_steps,
        summary.epochs,
        summary.wall_s,
        args.out.display()
    );
    if args.json {
        print_json_line(&summary)?;
    }
    Ok(())
}
