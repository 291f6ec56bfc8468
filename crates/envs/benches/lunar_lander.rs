//! LunarLander-v3 throughput: single-thread steps/s with random actions (reset on done,
//! as Gymnasium's `gym_throughput.json` measures: ~27k steps/s for `env.unwrapped`), for
//! and one heuristic episode (about 250 steps, most of them in contact with the ground).

use criterion::{Criterion, Throughput, criterion_group};
use xlvin_envs::lunar_lander::heuristic;
use xlvin_envs::lunar_lander::{LunarLander, LunarLanderConfig};
use xlvin_envs::{Action, Env};

/// Pre-drawn actions from a fixed-seed xorshift (the bench measures the env, not an RNG).
fn actions(n: usize) -> Vec<usize> {
    let mut x = 0x9E37_79B9_7F4A_7C15u64;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x % 4) as usize
        })
        .collect()
}

fn step_loop<E: Env>(env: &mut E, acts: &[usize], i: &mut usize) {
    let a = acts[*i % acts.len()];
    *i += 1;
    let done = env
        .step(Action::Discrete(a))
        .map(|s| s.done())
        .unwrap_or(true);
    if done {
        let _ = env.reset(None);
    }
}

fn bench(c: &mut Criterion) {
    let acts = actions(4096);
    let mut g = c.benchmark_group("lunar_lander");
    g.throughput(Throughput::Elements(1));
    g.sample_size(30);

    let mut env = LunarLander::new(LunarLanderConfig::default()).expect("env");
    env.reset(Some(0)).expect("reset");
    let mut i = 0;
    g.bench_function("step_random_discrete", |b| {
        b.iter(|| step_loop(&mut env, &acts, &mut i))
    });

    g.finish();

    let mut g = c.benchmark_group("lunar_lander_episode");
    g.sample_size(10);
    let mut env = LunarLander::new(LunarLanderConfig::default()).expect("env");
    let mut seed = 0;
    g.bench_function("heuristic_episode", |b| {
        b.iter(|| {
            seed += 1;
            heuristic::run_episode(&mut env, seed % 100).expect("episode")
        })
    });
    g.finish();
}

/// User + system CPU time of this process, from `/proc/self/stat` (Linux; 10 ms ticks).
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// Gymnasium's throughput protocol (50k pre-drawn random actions, reset on done) timed in
/// CPU seconds as well as wall seconds, since the machine is often shared: compare with
/// `steps_per_cpu_s_median` of `gym_throughput.json` (28.8k for `env.unwrapped`).
fn cpu_time_throughput() {
    let acts = actions(50_000);
    let mut env = LunarLander::new(LunarLanderConfig::default()).expect("env");
    env.reset(Some(0)).expect("reset");
    let (cpu0, wall0) = (process_cpu_seconds(), std::time::Instant::now());
    let mut resets = 0;
    for &a in &acts {
        if env
            .step(Action::Discrete(a))
            .map(|s| s.done())
            .unwrap_or(true)
        {
            let _ = env.reset(None);
            resets += 1;
        }
    }
    let wall = wall0.elapsed().as_secs_f64();
    match (cpu0, process_cpu_seconds()) {
        (Some(a), Some(b)) if b > a => println!(
            "lunar_lander/gym_protocol_50k_random: {:.0} steps per CPU-second ({:.0} steps/s wall, {resets} resets)",
            50_000.0 / (b - a),
            50_000.0 / wall
        ),
        _ => println!(
            "lunar_lander/gym_protocol_50k_random: {:.0} steps/s wall ({resets} resets)",
            50_000.0 / wall
        ),
    }
}

criterion_group!(benches, bench);

fn main() {
    cpu_time_throughput();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
