//! `cargo xtask probe-world-model`: what world models' latents know of the game
//! (`xlvin_studies::world_model::probe_world_models`). For each `--models` directory
//! (finished `pretrain-world-model` runs) and a random network of XLVIN's Atari encoder
//! shape (`--random-seed`), and the encoders of trained agents (`--agents`, their
//! `seed-N` run directories): the per-dimension variance of the latents over the dataset
//! and the active dimensions (variance above 1e-2 of the largest; `active_absolute`:
//! above 1e-2), and ridge probes to the RAM variables (Freeway: player_y, score,
//! enemy_car_x_0..9), fitted on the first 80% of the records and scored (`R^2`) on the
//! last 20% (a split by time). `--png` writes frames above the first VAE's
//! reconstructions. With `--json` the last stdout line is the `WorldModelProbe` object.

use std::path::PathBuf;

use anyhow::Result;
use xlvin_studies::world_model::probe_world_models;
use xlvin_trainer::BackendChoice;

use crate::util::print_json_line;

/// Arguments of `probe-world-model`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The dataset file (`pretrain-world-model` records one).
    #[arg(long)]
    pub dataset: PathBuf,
    /// Run directories of `pretrain-world-model`, comma-separated.
    #[arg(long, value_delimiter = ',')]
    pub models: Vec<PathBuf>,
    /// Run directories (`seed-N`) of trained Atari agents with XLVIN's encoder (`xlvin-r`,
    /// `xlvin-cp`, `ppo-latent`), comma-separated: their encoders are probed too.
    #[arg(long, value_delimiter = ',')]
    pub agents: Vec<PathBuf>,
    /// Seed of the random network.
    #[arg(long, default_value_t = 0)]
    pub random_seed: u64,
    /// Write frames above the first VAE's reconstructions to this PNG.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Frames in the PNG.
    #[arg(long, default_value_t = 8)]
    pub png_frames: usize,
    /// Worker threads of the fused convolution layers (default: every core).
    #[arg(long, value_parser = crate::util::parse_threads)]
    pub threads: Option<usize>,
    /// Backend: cpu, flex, ndarray or wgpu.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// Print the result as one JSON object on the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs `probe-world-model`.
pub fn run(args: Args) -> Result<()> {
    if let Some(threads) = args.threads {
        xlvin_kernels::threads::set_threads(threads)?;
    }
    let probe = probe_world_models(
        &args.dataset,
        &args.models,
        &args.agents,
        args.random_seed,
        args.png.as_deref(),
        args.png_frames,
        &args.backend.device()?,
    )?;
    println!(
        "{} records of {} (probes fitted on the first {}, scored on the rest)",
        probe.records, probe.env, probe.train_records
    );
    for r in &probe.representations {
        let scores: Vec<String> = r
            .probes
            .iter()
            .map(|p| match p.r_squared {
                Some(v) => format!("{} {v:.3}", p.variable),
                None => format!("{} n/a", p.variable),
            })
            .collect();
        println!(
            "{} (k = {}): {} active dims (> 1e-2 of max var {:.3e}), {} above 1e-2; R^2: {}",
            r.kind,
            r.latent,
            r.collapse.active,
            r.collapse.max_variance,
            r.collapse.active_absolute,
            scores.join(", ")
        );
    }
    if args.json {
        print_json_line(&probe)?;
    }
    Ok(())
}
