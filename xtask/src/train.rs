//! `cargo xtask train`: train an agent on an environment, evaluate it, and report.
//!
//! Config resolution: built-in defaults, then the TOML file (`--config`, or else
//! `configs/<agent>-<env>.toml` / `configs/<agent>-<env>-lowdata.toml` when one exists),
//! then `--set key.path=value` overrides, then the dedicated flags (`--agent`, `--env`,
//! `--seed`/`--seeds`, `--backend`). With no arguments at all this trains the default
//! agent (`xlvin_trainer::DEFAULT_AGENT`) on `xlvin_trainer::DEFAULT_ENV`.
//!
//! Every run writes `<out>/<name>/seed-<n>/` (see `docs/trainer.md`); the table over seeds
//! goes to `<out>/<name>/summary.md` and to stdout. With `--json` the last stdout line is
//! `{"agent", "env", "seeds", "eval_mean", "eval_std", "eval_episodes", "env_steps",
//! "wall_s", "steps_per_s"}` (greedy evaluation pooled over all seeds' episodes; training
//! wall time and steps summed over seeds).

use std::path::PathBuf;

use anyhow::Context;
use xlvin_trainer::experiment::markdown_table;
use xlvin_trainer::{
    AgentKind, BackendChoice, DEFAULT_AGENT, DEFAULT_ENV, ExperimentConfig, RunOptions,
    parse_seeds, run_experiment,
};

use crate::util::{print_json_line, workspace_root};

/// Arguments of `cargo xtask train`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Agent: `ppo`, `ppo-latent`, `xlvin-r` (default) or `xlvin-cp`.
    #[arg(long)]
    pub agent: Option<String>,
    /// Gymnasium environment id, e.g. `CartPole-v1`.
    #[arg(long)]
    pub env: Option<String>,
    /// Experiment config (TOML); default `configs/<agent>-<env>[-lowdata].toml` if present.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// One seed.
    #[arg(long, conflicts_with = "seeds")]
    pub seed: Option<u64>,
    /// Several seeds: `0..5`, `0..=4` or `0,1,2`.
    #[arg(long)]
    pub seeds: Option<String>,
    /// Backend: `cpu` (the faster CPU backend), `flex`, `ndarray` or `wgpu`.
    #[arg(long)]
    pub backend: Option<String>,
    /// Root directory of the runs.
    #[arg(long, default_value = "runs")]
    pub out: PathBuf,
    /// Override a config value, e.g. `--set ppo.learning_rate=1e-3` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Continue interrupted runs from their checkpoints.
    #[arg(long)]
    pub resume: bool,
    /// Delete existing runs of the same name and seed first.
    #[arg(long, conflicts_with = "resume")]
    pub overwrite: bool,
    /// Stop each run after this many iterations (checkpointed, resumable).
    #[arg(long)]
    pub stop_after: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object as the last line of stdout.
    #[arg(long)]
    pub json: bool,
}

/// The config file used when `--config` is absent, if any.
fn default_config(agent: AgentKind, env: &str) -> Option<PathBuf> {
    let dir = workspace_root().join("configs");
    let stem = format!("{}-{}", agent.as_str(), env.to_ascii_lowercase());
    [format!("{stem}.toml"), format!("{stem}-lowdata.toml")]
        .into_iter()
        .map(|f| dir.join(f))
        .find(|p| p.exists())
}

/// Resolves the experiment config from the arguments.
fn resolve(args: &Args) -> anyhow::Result<(ExperimentConfig, Option<PathBuf>)> {
    let agent: AgentKind = match &args.agent {
        Some(a) => a.parse()?,
        None => DEFAULT_AGENT,
    };
    let mut overrides = args.set.clone();
    if let Some(a) = &args.agent {
        overrides.push(format!("agent={:?}", a.to_ascii_lowercase()));
    }
    if let Some(e) = &args.env {
        overrides.push(format!("env={e:?}"));
    }
    let seeds = match (&args.seed, &args.seeds) {
        (Some(s), _) => Some(vec![*s]),
        (None, Some(s)) => Some(parse_seeds(s)?),
        (None, None) => None,
    };
    if let Some(seeds) = seeds {
        overrides.push(format!("seeds={seeds:?}"));
    }
    if let Some(b) = &args.backend {
        let b: BackendChoice = b.parse()?;
        overrides.push(format!("backend={:?}", b.as_str()));
    }
    let path = match &args.config {
        Some(p) => Some(p.clone()),
        None => default_config(agent, args.env.as_deref().unwrap_or(DEFAULT_ENV)),
    };
    let cfg = match &path {
        Some(p) => ExperimentConfig::load(p, &overrides)?,
        None => ExperimentConfig::from_toml_str("", &overrides)?,
    };
    Ok((cfg, path))
}

/// Runs `cargo xtask train`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let (cfg, path) = resolve(&args)?;
    eprintln!(
        "train: {} on {} (seeds {:?}, backend {} = {}), config {}",
        cfg.agent,
        cfg.env,
        cfg.seeds,
        cfg.backend,
        cfg.backend.resolve(),
        path.as_ref()
            .map_or("built-in defaults".to_string(), |p| p.display().to_string())
    );
    let opts = RunOptions {
        out_dir: args.out.clone(),
        resume: args.resume,
        overwrite: args.overwrite,
        progress: !args.quiet,
        stop_after: args.stop_after,
    };
    let summary = run_experiment(&cfg, &opts).context("training")?;
    if summary.runs.iter().all(|r| r.finished) {
        println!("{}", markdown_table(&summary));
        eprintln!(
            "train: results in {}",
            args.out.join(cfg.run_name()).display()
        );
    } else {
        eprintln!("train: stopped early; continue with --resume");
    }
    if args.json {
        print_json_line(&summary.json_line())?;
    }
    Ok(())
}
