//! LunarLander-v3 throughput: single-thread steps/s with random actions (reset on done,
//! as Gymnasium's `gym_throughput.json` measures: ~27k steps/s for `env.unwrapped`), for
//! and one heuristic episode (about 250 steps, most of them in contact with the ground).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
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

criterion_group!(benches, bench);
criterion_main!(benches);
