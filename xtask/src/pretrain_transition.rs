//! `cargo xtask pretrain-transition`: pretrain an environment's encoder and TransE
//! transition model on random-policy episodes, once, for every seed and agent that names
//! the directory in `[model] transition_weights` (the authors' shared pretraining).
//!
//! Writes into `--out` (default `runs/transition-<env id lowercased>` in the workspace
//! root): `config.json` (first), `latent_model.bpk`, `summary.json` (last). The defaults
//! are the authors': the environment's episode count (CartPole-v0 50,000, Acrobot-v1 4,000,
//! MountainCar-v0 5,000; other environments need `--episodes`), one epoch, batch 128,
//! Adam 1e-3, and the default agents' hidden width and latent size. The logic lives in
//! `xlvin_trainer::transition`.

use std::path::PathBuf;

use anyhow::Result;
use xlvin_trainer::BackendChoice;
use xlvin_trainer::transition::{
    TransitionPretrainOptions, default_transition_dir, pretrain_transition_to_dir,
};

use crate::util::{print_json_line, workspace_root};

/// Arguments of `pretrain-transition`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Environment id.
    #[arg(long, default_value = "CartPole-v0")]
    pub env: String,
    /// Random-policy episodes (default: the authors' count for the environment).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Passes over the transitions.
    #[arg(long, default_value_t = 1)]
    pub epochs: usize,
    /// Seed of the pretraining (shared by every run that loads it).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Hidden width (default: the agents' width for the environment).
    #[arg(long)]
    pub hidden: Option<usize>,
    /// Latent size (default: the agents' latent size).
    #[arg(long)]
    pub latent: Option<usize>,
    /// Backend: `cpu` (Flex, the default; what `train` uses when it creates a missing
    /// directory, so both give the same weights), `flex`, `ndarray` or `wgpu`.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// Output directory (default `runs/transition-<env lowercased>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace a finished directory.
    #[arg(long)]
    pub overwrite: bool,
    /// Print a one-line JSON summary as the last stdout line.
    #[arg(long)]
    pub json: bool,
    /// No progress bar.
    #[arg(long)]
    pub no_progress: bool,
}

/// Runs `pretrain-transition`.
pub fn run(args: Args) -> Result<()> {
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| default_transition_dir(&workspace_root().join("runs"), &args.env));
    let opts = TransitionPretrainOptions {
        episodes: args.episodes,
        epochs: args.epochs,
        seed: args.seed,
        hidden: args.hidden,
        latent: args.latent,
        overwrite: args.overwrite,
        progress: !args.no_progress,
        ..TransitionPretrainOptions::default()
    };
    let (_, summary) = pretrain_transition_to_dir(&args.env, &opts, &out, &args.backend.device()?)?;
    let r = &summary.report;
    eprintln!(
        "{}: {} episodes, {} transitions of {} env steps, TransE loss {:.4} (first epoch) -> {:.4} (last), {:.1} s; wrote {}",
        r.env,
        r.episodes,
        r.transitions,
        r.env_steps,
        r.first_loss,
        r.final_loss,
        r.wall_s,
        out.display()
    );
    if args.json {
        print_json_line(&summary)?;
    }
    Ok(())
}
