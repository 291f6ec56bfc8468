//! `cargo xtask pretrain-executor`: pretrain the GNN executor to perform value iteration
//! on synthetic MDPs, evaluate it on held-out and larger graphs, and save it.
//!
//! Defaults come from `configs/executor-<graphs>.toml` (or `--config FILE`); flags
//! override. Writes into `--out` (default `runs/executor-<graphs>`): `config.json` (first),
//! `epochs.jsonl` (one line per epoch, as training goes), `metrics.json`, `loss.svg`, and
//! the weights (`model.bpk` + `model.json`, `processor/processor.bpk` +
//! `processor/config.json`, which the agent loads with `xlvin_executor::load_processor`).

use crate::util::{print_json_line, workspace_root};
use anyhow::{Context, Result, bail};
use burn::tensor::Device;
use serde::Serialize;
use std::path::{Path, PathBuf};
use xlvin_executor::pretrain::{EvalReport, PretrainConfig, ViDataset};
use xlvin_graph::{GraphFile, GraphKind};

/// Which synthetic graphs to train on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Graphs {
    /// Random deterministic graphs (XLVIN-R).
    Random,
    /// CartPole-style binary trees (XLVIN-CP).
    Cartpole,
    /// Erdős–Rényi stochastic graphs.
    ErdosRenyi,
}

impl Graphs {
    fn name(self) -> &'static str {
        match self {
            Self::Random => "random",
            Self::Cartpole => "cartpole",
            Self::ErdosRenyi => "erdos-renyi",
        }
    }
}

/// Tensor backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Backend {
    /// burn's pure-Rust Flex CPU backend.
    Cpu,
    /// burn's NdArray CPU backend (deprecated upstream).
    Ndarray,
    /// wgpu (any GPU; WGSL).
    Wgpu,
}

/// The burn device of a backend.
pub fn device(backend: Backend) -> Device {
    match backend {
        Backend::Cpu => Device::flex(),
        #[allow(deprecated)]
        Backend::Ndarray => Device::ndarray(),
        Backend::Wgpu => Device::wgpu(Default::default()),
    }
}

/// Arguments of `pretrain-executor`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Graph family; selects `configs/executor-<graphs>.toml` unless `--config` is given.
    #[arg(long, value_enum, default_value = "random")]
    pub graphs: Graphs,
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
    /// Backend.
    #[arg(long, value_enum, default_value = "cpu")]
    pub backend: Backend,
    /// Output directory (default `runs/executor-<graphs>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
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

fn resolve(path: &Path) -> PathBuf {
    if path.exists() || path.is_absolute() {
        path.to_path_buf()
    } else {
        workspace_root().join(path)
    }
}

/// Builds the effective config: the file, then the flags.
fn build_config(args: &Args) -> Result<PretrainConfig> {
    let file = match &args.config {
        Some(p) => p.clone(),
        None => PathBuf::from(format!("configs/executor-{}.toml", args.graphs.name())),
    };
    let file = resolve(&file);
    let mut cfg = PretrainConfig::from_toml_file(&file)
        .with_context(|| format!("reading config {}", file.display()))?;
    match &mut cfg.graphs {
        GraphKind::Random(g) => {
            g.num_states = args.num_states.unwrap_or(g.num_states);
            g.num_actions = args.num_actions.unwrap_or(g.num_actions);
        }
        GraphKind::ErdosRenyi(g) => {
            g.num_states = args.num_states.unwrap_or(g.num_states);
            g.num_actions = args.num_actions.unwrap_or(g.num_actions);
            g.edge_prob = args.edge_prob.unwrap_or(g.edge_prob);
        }
        GraphKind::Cartpole(g) => g.depth = args.depth.unwrap_or(g.depth),
    }
    if args.depth.is_some() && !matches!(cfg.graphs, GraphKind::Cartpole(_)) {
        bail!("--depth applies to cartpole graphs only");
    }
    if (args.num_states.is_some() || args.num_actions.is_some())
        && matches!(cfg.graphs, GraphKind::Cartpole(_))
    {
        bail!("cartpole trees have 2 actions and a size set by --depth");
    }
    cfg.train_graphs = args.train_graphs.unwrap_or(cfg.train_graphs);
    cfg.val_graphs = args.val_graphs.unwrap_or(cfg.val_graphs);
    cfg.epochs = args.epochs.unwrap_or(cfg.epochs);
    cfg.batch_size = args.batch_size.unwrap_or(cfg.batch_size);
    cfg.lr = args.lr.unwrap_or(cfg.lr);
    if args.lr_final.is_some() {
        cfg.lr_final = args.lr_final;
    }
    cfg.max_vi_steps = args.max_vi_steps.unwrap_or(cfg.max_vi_steps);
    cfg.seed = args.seed.unwrap_or(cfg.seed);
    if let Some(k) = args.latent {
        cfg.model.processor.latent = k;
    }
    if args.no_extra_eval {
        cfg.eval.clear();
    }
    cfg.validate()?;
    Ok(cfg)
}

#[derive(Serialize)]
struct RunConfig {
    command: &'static str,
    graphs: Graphs,
    backend: Backend,
}

#[derive(Serialize)]
struct SetSummary<'a> {
    name: &'a str,
    mean_states: f64,
    one_step_mse: f64,
    trivial_mse: f64,
    improvement_over_trivial: f64,
    exact_steps: usize,
    rollout_mse_at_exact_steps: f64,
    greedy_agreement_at_exact_steps: f64,
    horizon: usize,
    greedy_agreement_at_horizon: f64,
}

impl<'a> From<&'a EvalReport> for SetSummary<'a> {
    fn from(r: &'a EvalReport) -> Self {
        Self {
            name: &r.name,
            mean_states: r.mean_states,
            one_step_mse: r.one_step_mse,
            trivial_mse: r.trivial_mse,
            improvement_over_trivial: r.improvement_over_trivial,
            exact_steps: r.exact_steps,
            rollout_mse_at_exact_steps: r.at_exact_steps.mse,
            greedy_agreement_at_exact_steps: r.at_exact_steps.greedy_agreement,
            horizon: r.at_horizon.t,
            greedy_agreement_at_horizon: r.at_horizon.greedy_agreement,
        }
    }
}

#[derive(Serialize)]
struct Summary<'a> {
    out: String,
    backend: Backend,
    graphs: Graphs,
    epochs: usize,
    train_seconds: f64,
    final_train_loss: f64,
    final_val_loss: f64,
    eval: Vec<SetSummary<'a>>,
}

/// Runs `pretrain-executor`.
pub fn run(args: Args) -> Result<()> {
    let cfg = build_config(&args)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("runs/executor-{}", args.graphs.name())));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let run_cfg = RunConfig {
        command: "pretrain-executor",
        graphs: args.graphs,
        backend: args.backend,
    };
    if let Some(dump) = &args.dump {
        // The same held-out graphs `pretrain` evaluates on: drawn after the training set.
        let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(cfg.seed);
        let vi = cfg.vi();
        let _train = ViDataset::generate(&cfg.graphs, cfg.train_graphs, &vi, &mut rng)?;
        let val = cfg.graphs.generate_many(cfg.val_graphs, &mut rng)?;
        GraphFile::from_mdps(cfg.gamma, &val).write(dump)?;
        eprintln!("wrote {} held-out graphs to {}", val.len(), dump.display());
    }
    let device = device(args.backend);
    let (_model, metrics) = xlvin_executor::pretrain_to_dir(
        &cfg,
        serde_json::to_value(&run_cfg)?,
        &device,
        &out,
        &format!("executor pretraining on {} graphs", args.graphs.name()),
        !args.quiet,
    )?;
    for r in &metrics.eval {
        eprintln!(
            "{:<45} one-step MSE {:.3e} (trivial {:.3e}, x{:.0})  rollout@T={} MSE {:.3e} greedy {:.1}%  @{} greedy {:.1}%",
            r.name,
            r.one_step_mse,
            r.trivial_mse,
            r.improvement_over_trivial,
            r.exact_steps,
            r.at_exact_steps.mse,
            100.0 * r.at_exact_steps.greedy_agreement,
            r.at_horizon.t,
            100.0 * r.at_horizon.greedy_agreement
        );
    }
    eprintln!(
        "trained in {:.1} s; wrote {}",
        metrics.train_seconds,
        out.display()
    );
    if args.json {
        let last = metrics.epochs.last();
        print_json_line(&Summary {
            out: out.display().to_string(),
            backend: args.backend,
            graphs: args.graphs,
            epochs: metrics.epochs.len(),
            train_seconds: metrics.train_seconds,
            final_train_loss: last.map_or(f64::NAN, |m| m.train_loss),
            final_val_loss: last.map_or(f64::NAN, |m| m.val_loss),
            eval: metrics.eval.iter().map(SetSummary::from).collect(),
        })?;
    }
    Ok(())
}
