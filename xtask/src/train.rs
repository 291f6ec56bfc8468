//! `cargo xtask train`: train an agent on an environment, evaluate it, and report.
//!
//! Config resolution: built-in defaults, then the config layers (`--config FILE`, or else
//! `xlvin_trainer::ConfigDir::default_layers`: `configs/lowdata/<env>.toml` (else
//! `configs/standard/<env>.toml`) with `configs/agents/<agent>.toml`), then `--set
//! key.path=value` overrides, then the dedicated flags (`--agent`, `--env`,
//! `--seed`/`--seeds`, `--backend`). With no arguments at all this trains the default
//! agent (`xlvin_trainer::DEFAULT_AGENT`) on `xlvin_trainer::DEFAULT_ENV`. Configs are
//! found from the workspace root, whatever the working directory.
//!
//! Every run writes `<out>/<name>/seed-<n>/` (see `docs/trainer.md`); the table over seeds
//! goes to `<out>/<name>/summary.md` and to stdout. With `--json` the last stdout line is
//! `{"agent", "env", "seeds", "eval_mean", "eval_std", "eval_episodes", "eval_best_mean",
//! "eval_best_std", "eval_best_reeval_mean", "eval_best_reeval_std", "env_steps", "wall_s",
//! "steps_per_s"}`: `eval_*` the final policy's greedy evaluation, `eval_best_*` the best
//! per-update evaluation and `eval_best_reeval_*` its weights on fresh seeds (null without
//! `eval.every`), all pooled over all seeds' episodes; training wall time and steps summed
//! over seeds.

use std::path::PathBuf;

use anyhow::Context;
use xlvin_trainer::experiment::markdown_table;
use xlvin_trainer::{
    AgentKind, BackendChoice, ConfigDir, DEFAULT_AGENT, DEFAULT_ENV, ExperimentConfig, Override,
    RunOptions, SeedList, run_experiment,
};

use crate::util::{print_json_line, workspace_root};

/// Arguments of `cargo xtask train`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Agent: `ppo`, `ppo-latent`, `xlvin-r` (default), `xlvin-cp`, `atreec`; on mazes also
    /// `vin`, `gvin`, `gppn`.
    #[arg(long)]
    pub agent: Option<AgentKind>,
    /// Gymnasium environment id, e.g. `CartPole-v1`, or a maze, `Maze8x8-v0` / `Maze16x16-v0`.
    #[arg(long)]
    pub env: Option<String>,
    /// Experiment config (TOML, may `extends` others); repeat it to layer several files,
    /// each over the previous ones. Default the layers `configs/lowdata/<env>.toml` (or
    /// `configs/standard/<env>.toml`) and `configs/agents/<agent>.toml`.
    #[arg(long)]
    pub config: Vec<PathBuf>,
    /// One seed.
    #[arg(long, conflicts_with = "seeds")]
    pub seed: Option<u64>,
    /// Several seeds: `0..5`, `0..=4` or `0,1,2`.
    #[arg(long)]
    pub seeds: Option<SeedList>,
    /// Backend: `cpu` (the faster CPU backend), `flex`, `ndarray` or `wgpu`.
    #[arg(long)]
    pub backend: Option<BackendChoice>,
    /// Root directory of the runs (default `runs/` in the workspace root).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Override a config value, e.g. `--set ppo.learning_rate=1e-3` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<Override>,
    /// Continue interrupted runs from their checkpoints.
    #[arg(long)]
    pub resume: bool,
    /// Delete existing runs of the same name and seed first.
    #[arg(long, conflicts_with = "resume")]
    pub overwrite: bool,
    /// Stop each run after this many iterations (checkpointed, resumable).
    #[arg(long)]
    pub stop_after: Option<usize>,
    /// Worker threads of the fused convolution layers and the Atari lanes (default: every
    /// core). The results do not depend on it, only the speed; `config.json` records it.
    #[arg(long, value_parser = crate::util::parse_threads)]
    pub threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object as the last line of stdout.
    #[arg(long)]
    pub json: bool,
}

/// Resolves the experiment config and its layers from the arguments.
fn resolve(args: &Args, configs: &ConfigDir) -> anyhow::Result<(ExperimentConfig, Vec<PathBuf>)> {
    let agent = args.agent.unwrap_or(DEFAULT_AGENT);
    let layers = if args.config.is_empty() {
        configs.default_layers(agent, args.env.as_deref().unwrap_or(DEFAULT_ENV))
    } else {
        args.config.clone()
    };
    let mut cfg = ExperimentConfig::load_layers(&layers, &args.set)?;
    if let Some(a) = args.agent {
        cfg.agent = a;
    }
    if let Some(e) = &args.env {
        cfg.env.clone_from(e);
    }
    match (args.seed, &args.seeds) {
        (Some(s), _) => cfg.seeds = vec![s],
        (None, Some(s)) => cfg.seeds.clone_from(&s.0),
        (None, None) => {}
    }
    if let Some(b) = args.backend {
        cfg.backend = b;
    }
    cfg.validate()?;
    Ok((cfg, layers))
}

/// Runs `cargo xtask train`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let configs = ConfigDir::workspace();
    let (cfg, layers) = resolve(&args, &configs)?;
    let sources: Vec<String> = layers.iter().map(|p| p.display().to_string()).collect();
    eprintln!(
        "train: {} on {} (seeds {:?}, backend {} = {}), config {}",
        cfg.agent,
        cfg.env,
        cfg.seeds,
        cfg.backend,
        cfg.backend.resolve(),
        if sources.is_empty() {
            "built-in defaults".to_string()
        } else {
            sources.join(" + ")
        }
    );
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("runs"));
    let opts = RunOptions {
        out_dir: out.clone(),
        resume: args.resume,
        overwrite: args.overwrite,
        progress: !args.quiet,
        stop_after: args.stop_after,
        configs,
        threads: args
            .threads
            .unwrap_or_else(xlvin_kernels::threads::available),
    };
    let summary = run_experiment(&cfg, &opts).context("training")?;
    if summary.runs.iter().all(|r| r.finished) {
        println!("{}", markdown_table(&summary));
        eprintln!("train: results in {}", out.join(cfg.run_name()).display());
    } else {
        eprintln!("train: stopped early; continue with --resume");
    }
    if args.json {
        print_json_line(&summary.json_line())?;
    }
    Ok(())
}
