//! `cargo xtask env-throughput --env ID [--num-envs N] [--steps S] [--seed K] [--json]`:
//! environment steps per second with uniformly random actions (drawn with a seeded
//! `SmallRng`), resets included, on one thread unless `--parallel`.
//!
//! `--num-envs 1` steps a single `make(ID)` environment and resets it when an episode
//! ends; `--num-envs N > 1` steps a `VecEnv` of N copies (auto-reset) and counts N env
//! steps per vector step. `steps_per_s` is env steps over wall-clock seconds of the timed
//! loop (after 10 000 warm-up steps). Compare with Gymnasium's numbers in
//! `/work/shared/refs/gym_throughput.json`.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use serde::Serialize;
use xlvin_envs::{Action, Env, Space, Stepping, VecEnv, make};

/// Arguments of `env-throughput`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Environment id (see `xlvin_envs::registry`).
    #[arg(long, default_value = "CartPole-v1")]
    pub env: String,
    /// Number of copies; more than 1 steps a `VecEnv`.
    #[arg(long, default_value_t = 1)]
    pub num_envs: usize,
    /// Env steps to time (over all copies).
    #[arg(long, default_value_t = 2_000_000)]
    pub steps: u64,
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

/// The measurement.
#[derive(Debug, Serialize)]
struct Throughput {
    env: String,
    num_envs: usize,
    steps: u64,
    steps_per_s: f64,
    seconds: f64,
    /// Steps per second of this thread's CPU time (Linux; `None` when parallel), less
    /// sensitive than `steps_per_s` to other processes competing for the cores.
    steps_per_cpu_s: Option<f64>,
    episodes: u64,
    parallel: bool,
}

/// Env steps between progress-bar updates.
const TICK: u64 = 1 << 16;
/// Untimed steps before the timed loop.
const WARMUP: u64 = 10_000;

/// This thread's CPU time in nanoseconds (first field of Linux's
/// `/proc/thread-self/schedstat`), if available.
fn thread_cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Seconds of wall clock and (if known) of this thread's CPU time since `start`.
fn elapsed(start: (Instant, Option<u64>)) -> (f64, Option<f64>) {
    let cpu = match (start.1, thread_cpu_ns()) {
        (Some(a), Some(b)) => Some(b.saturating_sub(a) as f64 * 1e-9),
        _ => None,
    };
    (start.0.elapsed().as_secs_f64(), cpu)
}

/// Draws one random action into `cont` (continuous) or returns a discrete one.
#[inline]
fn draw(rng: &mut SmallRng, space: &Space, cont: &mut [f32]) -> usize {
    match space {
        Space::Discrete { n } => rng.random_range(0..*n),
        Space::Box { low, high, .. } => {
            for ((c, lo), hi) in cont.iter_mut().zip(low).zip(high) {
                *c = rng.random_range(*lo..=*hi);
            }
            0
        }
    }
}

/// Wall seconds, CPU seconds, episodes finished.
type Timing = (f64, Option<f64>, u64);

fn run_single(args: &Args, bar: &indicatif::ProgressBar) -> anyhow::Result<Timing> {
    let mut env = make(&args.env)?;
    let space = env.action_space().clone();
    let mut cont = vec![0f32; space.flat_dim()];
    let discrete = space.discrete_n().is_some();
    let mut rng = SmallRng::seed_from_u64(args.seed);
    env.reset(Some(args.seed))?;
    let mut go = |env: &mut Box<dyn Env + Send>, n: u64, bar: Option<&indicatif::ProgressBar>| {
        let mut episodes = 0u64;
        for i in 0..n {
            let a = draw(&mut rng, &space, &mut cont);
            let action = if discrete {
                Action::Discrete(a)
            } else {
                Action::Continuous(&cont)
            };
            if env.step(action)?.done() {
                episodes += 1;
                env.reset(None)?;
            }
            if let Some(bar) = bar
                && i % TICK == TICK - 1
            {
                bar.inc(TICK);
            }
        }
        anyhow::Ok(episodes)
    };
    go(&mut env, WARMUP, None)?;
    let start = (Instant::now(), thread_cpu_ns());
    let episodes = go(&mut env, args.steps, Some(bar))?;
    let (wall, cpu) = elapsed(start);
    Ok((wall, cpu, episodes))
}

fn run_vec(args: &Args, bar: &indicatif::ProgressBar) -> anyhow::Result<Timing> {
    let n = args.num_envs;
    let stepping = if args.parallel {
        Stepping::Parallel
    } else {
        Stepping::Serial
    };
    let mut venv = VecEnv::make(&args.env, n)?.with_stepping(stepping);
    let space = venv.action_space().clone();
    let discrete = space.discrete_n().is_some();
    let d = space.flat_dim();
    let mut actions = vec![0usize; n];
    let mut cont = vec![0f32; n * d];
    let mut rng = SmallRng::seed_from_u64(args.seed);
    venv.reset(Some(args.seed))?;
    let mut go = |venv: &mut VecEnv, vsteps: u64, bar: Option<&indicatif::ProgressBar>| {
        let mut episodes = 0u64;
        let mut since_tick = 0;
        for _ in 0..vsteps {
            if discrete {
                for a in actions.iter_mut() {
                    *a = draw(&mut rng, &space, &mut []);
                }
                venv.step(&actions)?;
            } else {
                for c in cont.chunks_exact_mut(d) {
                    draw(&mut rng, &space, c);
                }
                venv.step_continuous(&cont)?;
            }
            episodes += venv.finished_episodes().count() as u64;
            since_tick += n as u64;
            if let Some(bar) = bar
                && since_tick >= TICK
            {
                bar.inc(since_tick);
                since_tick = 0;
            }
        }
        anyhow::Ok(episodes)
    };
    go(&mut venv, WARMUP.div_ceil(n as u64), None)?;
    let start = (Instant::now(), thread_cpu_ns());
    let episodes = go(&mut venv, args.steps.div_ceil(n as u64), Some(bar))?;
    let (wall, cpu) = elapsed(start);
    Ok((wall, if args.parallel { None } else { cpu }, episodes))
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.num_envs == 0 || args.steps == 0 {
        bail!("--num-envs and --steps must be at least 1");
    }
    let bar = indicatif::ProgressBar::new(args.steps).with_style(
        indicatif::ProgressStyle::with_template("{msg} {wide_bar} {pos}/{len} steps")
            .context("progress bar template")?,
    );
    bar.set_message(args.env.clone());
    let ((seconds, cpu_seconds, episodes), steps) = if args.num_envs == 1 {
        (run_single(&args, &bar)?, args.steps)
    } else {
        let vsteps = args.steps.div_ceil(args.num_envs as u64);
        (run_vec(&args, &bar)?, vsteps * args.num_envs as u64)
    };
    bar.finish_and_clear();
    let result = Throughput {
        env: args.env.clone(),
        num_envs: args.num_envs,
        steps,
        steps_per_s: steps as f64 / seconds,
        seconds,
        steps_per_cpu_s: cpu_seconds.map(|c| steps as f64 / c),
        episodes,
        parallel: args.parallel,
    };
    println!(
        "{}: {} env(s), {} steps in {:.3} s = {:.3e} steps/s (per CPU second: {}; {} episodes)",
        result.env,
        result.num_envs,
        result.steps,
        seconds,
        result.steps_per_s,
        result
            .steps_per_cpu_s
            .map_or("n/a".to_string(), |x| format!("{x:.3e}")),
        episodes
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
