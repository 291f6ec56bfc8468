//! `cargo xtask pretrain-executor`: pretrain the GNN executor to perform value iteration
//! on synthetic MDPs, evaluate it on held-out and larger graphs, and save it.
//!
//! Defaults come from `configs/executor/<graphs>.toml` (or `--config FILE`); flags
//! override. Writes into `--out` (default `runs/executor-<graphs>` in the workspace root):
//! `config.json` (first), `epochs.jsonl` (one line per epoch, as training goes),
//! `metrics.json`, `loss.svg`, and
//! the weights (`model.bpk` + `model.json`, `processor/processor.bpk` +
//! `processor/config.json`, which the agent loads with `xlvin_executor::load_processor`).
//! A directory that already holds a processor (`xlvin_executor::io::has_processor`) is
//! left alone unless `--overwrite` is given.

use crate::util::{print_json_line, workspace_root};
use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::path::PathBuf;
use xlvin_executor::{PretrainConfig, PretrainOverrides, PretrainSummary};
use xlvin_graph::{GraphFamily, GraphFile};
use xlvin_trainer::{BackendChoice, ConfigDir};

/// Arguments of `pretrain-executor`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Graph family (`random`, `cartpole`, `erdos-renyi` or `maze`); selects
    /// `configs/executor/<graphs>.toml` unless `--config` is given (whose `[graphs]`
    /// then name the family the run reports).
    #[arg(long, default_value = "random")]
    pub graphs: GraphFamily,
    /// Config file (TOML) to start from.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// States per training graph (random, erdos-renyi).
    #[arg(long)]
    pub num_states: Option<usize>,
    /// Actions per training graph (random, erdos-renyi).
    #[arg(long)]
    pub num_actions: Option<usize>,
    /// Tree depth (cartpole).
    #[arg(long)]
    pub depth: Option<usize>,
    /// Edge probability (erdos-renyi).
    #[arg(long)]
    pub edge_prob: Option<f64>,
    /// Number of training graphs.
    #[arg(long)]
    pub train_graphs: Option<usize>,
    /// Number of held-out graphs of the training kind.
    #[arg(long)]
    pub val_graphs: Option<usize>,
    /// Training epochs.
    #[arg(long)]
    pub epochs: Option<usize>,
    /// Samples (graph, VI step) per minibatch.
    #[arg(long)]
    pub batch_size: Option<usize>,
    /// Adam learning rate.
    #[arg(long)]
    pub lr: Option<f64>,
    /// Final learning rate of a cosine decay over all minibatches.
    #[arg(long)]
    pub lr_final: Option<f64>,
    /// Cap on VI steps per graph.
    #[arg(long)]
    pub max_vi_steps: Option<usize>,
    /// Seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Latent size k of the processor.
    #[arg(long)]
    pub latent: Option<usize>,
    /// Skip the evaluation sets of the config (larger graphs); the held-out set stays.
    #[arg(long)]
    pub no_extra_eval: bool,
    /// Backend: `cpu` (the faster CPU backend), `flex`, `ndarray` or `wgpu`.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// Output directory (default `runs/executor-<graphs>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace a finished pretraining in `--out` (without it, one is an error).
    #[arg(long)]
    pub overwrite: bool,
    /// Also write the held-out graphs to this JSON graph file (for `eval-executor`).
    #[arg(long)]
    pub dump: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print a one-line JSON summary as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Builds the effective config: the file, then the flags.
fn build_config(args: &Args) -> Result<PretrainConfig> {
    let configs = ConfigDir::workspace();
    let file = match &args.config {
        Some(p) => p.clone(),
        None => configs.executor(args.graphs).with_context(|| {
            format!(
                "no pretraining config for {} graphs in {}",
                args.graphs,
                configs.path().join("executor").display()
            )
        })?,
    };
    // The config's own errors name the file.
    let mut cfg = PretrainConfig::from_toml_file(&file)?;
    cfg.apply(&PretrainOverrides {
        num_states: args.num_states,
        num_actions: args.num_actions,
        depth: args.depth,
        edge_prob: args.edge_prob,
        train_graphs: args.train_graphs,
        val_graphs: args.val_graphs,
        epochs: args.epochs,
        batch_size: args.batch_size,
        lr: args.lr,
        lr_final: args.lr_final,
        max_vi_steps: args.max_vi_steps,
        seed: args.seed,
        latent: args.latent,
        no_extra_eval: args.no_extra_eval,
    })?;
    Ok(cfg)
}

#[derive(Serialize)]
struct RunConfig {
    command: &'static str,
    graphs: GraphFamily,
    backend: BackendChoice,
}

/// Runs `pretrain-executor`.
pub fn run(args: Args) -> Result<()> {
    let cfg = build_config(&args)?;
    // What the run trains on is the config's family (`--config` may name another one).
    let graphs = cfg.graphs.family();
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join(format!("runs/executor-{}", args.graphs)));
    if xlvin_executor::io::has_processor(&out) && !args.overwrite {
        bail!(
            "{} already holds a pretrained processor (processor.bpk): pass --overwrite to replace it",
            out.display()
        );
    }
    let run_cfg = RunConfig {
        command: "pretrain-executor",
        graphs,
        backend: args.backend,
    };
    if let Some(dump) = &args.dump {
        let held_out = cfg.held_out_graphs()?;
        GraphFile::from_mdps(cfg.gamma, &held_out).write(dump)?;
        eprintln!(
            "wrote {} held-out graphs to {}",
            held_out.len(),
            dump.display()
        );
    }
    let device = args.backend.device()?;
    let (_model, metrics) = xlvin_executor::pretrain_to_dir(
        &cfg,
        serde_json::to_value(&run_cfg)?,
        &device,
        &out,
        &format!("executor pretraining on {graphs} graphs"),
        !args.quiet,
    )?;
    for r in &metrics.eval {
        eprintln!("{r}");
    }
    eprintln!(
        "trained in {:.1} s; wrote {}",
        metrics.train_seconds,
        out.display()
    );
    if args.json {
        print_json_line(&PretrainSummary::new(
            &out,
            args.backend.as_str(),
            graphs,
            &metrics,
        ))?;
    }
    Ok(())
}
