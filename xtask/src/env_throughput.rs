//! `cargo xtask env-throughput --env ID [--num-envs N] [--steps S] [--seed K] [--json]`:
//! environment steps per second with uniformly random actions (drawn with a seeded
//! `SmallRng`), resets included, on one thread unless `--parallel`.
//!
//! `--num-envs 1` steps a single `make(ID)` environment and resets it when an episode
//! ends; `--num-envs N > 1` steps a `VecEnv` of N copies (auto-reset) and counts N env
//! steps per vector step. `steps_per_s` is env steps over wall-clock seconds of the timed
//! loop (after 10 000 warm-up steps). Compare with Gymnasium's throughput measurements
//! (`gym_throughput.json` of the reference set, gymnasium 1.4.0, numpy 2.4.6). The
//! measurement itself is `xlvin_envs::throughput`; this command parses the arguments,
//! shows progress and prints.
//!
//! Atari ids (`PongNoFrameskip-v4`, ...; with the `atari` feature, on by default) step
//! `xlvin_atari::make(id, AtariOptions::default())`: the full DQN preprocessing, one agent
//! step = 4 frames, the protocol of `throughput.py` of the Atari reference set (Gymnasium
//! 1.4.0 + ale-py 0.12.1); their default `--steps` is 20 000 instead of 2 000 000.

use std::path::PathBuf;

use anyhow::{Context, bail};
use xlvin_envs::throughput::{self, ThroughputConfig, ThroughputError};
use xlvin_envs::{Env, EnvFamily};

/// Default timed steps of an Atari id (each agent step emulates 4 frames).
const ATARI_STEPS: u64 = 20_000;
/// Default timed steps of the other environments.
const STEPS: u64 = 2_000_000;

/// One copy of `id`: an Atari game through `xlvin_atari`, anything else through
/// `xlvin_envs::make`.
fn make_env(id: &str) -> Result<Box<dyn Env + Send>, ThroughputError> {
    if EnvFamily::of(id).is_atari() {
        #[cfg(feature = "atari")]
        return xlvin_atari::make(id, xlvin_atari::AtariOptions::default())
            .map_err(|e| ThroughputError::Make(e.to_string()));
        #[cfg(not(feature = "atari"))]
        return Err(ThroughputError::Make(format!(
            "{id} is an Atari id, and this xtask was built without its `atari` feature"
        )));
    }
    Ok(xlvin_envs::make(id)?)
}

/// Arguments of `env-throughput`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Environment id (see `xlvin_envs::registry`).
    #[arg(long, default_value = "CartPole-v1")]
    pub env: String,
    /// Number of copies; more than 1 steps a `VecEnv`.
    #[arg(long, default_value_t = 1)]
    pub num_envs: usize,
    /// Env steps to time (over all copies) [default: 2000000; 20000 for Atari ids].
    #[arg(long)]
    pub steps: Option<u64>,
    /// Seed of the environments and of the action RNG.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Step the copies of a `VecEnv` on rayon's thread pool.
    #[arg(long)]
    pub parallel: bool,
    /// Also write the JSON result to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let steps = args
        .steps
        .unwrap_or(if EnvFamily::of(&args.env).is_atari() {
            ATARI_STEPS
        } else {
            STEPS
        });
    if args.num_envs == 0 || steps == 0 {
        bail!("--num-envs and --steps must be at least 1");
    }
    let bar = indicatif::ProgressBar::new(steps).with_style(
        indicatif::ProgressStyle::with_template("{msg} {wide_bar} {pos}/{len} steps")
            .context("progress bar template")?,
    );
    bar.set_message(args.env.clone());
    let config = ThroughputConfig {
        env: args.env.clone(),
        num_envs: args.num_envs,
        steps,
        seed: args.seed,
        parallel: args.parallel,
    };
    let result = throughput::measure_with(&config, &make_env, |n| bar.inc(n))?;
    bar.finish_and_clear();
    println!(
        "{}: {} env(s), {} steps in {:.3} s = {:.3e} steps/s (per CPU second: {}; {} episodes)",
        result.env,
        result.num_envs,
        result.steps,
        result.seconds,
        result.steps_per_s,
        result
            .steps_per_cpu_s
            .map_or("n/a".to_string(), |x| format!("{x:.3e}")),
        result.episodes
    );
    if let Some(out) = &args.out {
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        std::fs::write(out, serde_json::to_string_pretty(&result)?)
            .with_context(|| format!("writing {}", out.display()))?;
    }
    if args.json {
        crate::util::print_json_line(&result)?;
    }
    Ok(())
}
