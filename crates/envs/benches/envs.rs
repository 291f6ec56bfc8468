//! Steps per second of each environment: single (boxed from `make`, with its TimeLimit,
//! as the trainer uses it), unwrapped (concrete type, static dispatch) and a 16-copy
//! `VecEnv`. Random actions are drawn beforehand (a fixed xorshift stream); episodes are
//! reset when they end, resets included in the time.
//!
//! `cargo bench -p xlvin-envs --bench envs`; with `--features gmgn`, also the pure-Rust
//! peer `gmgn` 0.4 on the same action streams.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use xlvin_envs::{Acrobot, Action, CartPole, Env, MountainCar, VecEnv, make};

/// Env steps per benchmark iteration.
const STEPS: usize = 16_384;
/// Copies in the vector benchmark.
const NUM_ENVS: usize = 16;
/// The benchmarked ids and their number of actions.
const IDS: [(&str, usize); 3] = [("CartPole-v1", 2), ("Acrobot-v1", 3), ("MountainCar-v0", 3)];

/// `len` actions in `0..k` from a seeded xorshift64* stream.
fn actions(len: usize, k: usize, seed: u64) -> Vec<usize> {
    let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..len)
        .map(|_| {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            ((x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 33) % k as u64) as usize
        })
        .collect()
}

#[inline]
fn run<E: Env + ?Sized>(env: &mut E, actions: &[usize]) -> f64 {
    let mut ret = 0.0;
    for &a in actions {
        let s = env.step(Action::Discrete(a)).expect("valid step");
        ret += s.reward;
        if s.done() {
            env.reset(None).expect("reset");
        }
    }
    ret
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

fn single(c: &mut Criterion) {
    let mut g = c.benchmark_group("single");
    g.throughput(Throughput::Elements(STEPS as u64));
    for (id, k) in IDS {
        let acts = actions(STEPS, k, 1);
        let mut env = make(id).unwrap();
        env.reset(Some(0)).unwrap();
        g.bench_function(id, |b| b.iter(|| black_box(run(&mut *env, &acts))));
    }
    g.finish();
}

fn unwrapped(c: &mut Criterion) {
    let mut g = c.benchmark_group("unwrapped");
    g.throughput(Throughput::Elements(STEPS as u64));
    let acts2 = actions(STEPS, 2, 1);
    let acts3 = actions(STEPS, 3, 1);
    let mut cp = CartPole::v1();
    cp.reset(Some(0)).unwrap();
    g.bench_function("CartPole-v1", |b| {
        b.iter(|| black_box(run(&mut cp, &acts2)))
    });
    let mut ac = Acrobot::new();
    ac.reset(Some(0)).unwrap();
    g.bench_function("Acrobot-v1", |b| b.iter(|| black_box(run(&mut ac, &acts3))));
    // Without a time limit random play never ends MountainCar; reset every 200 steps.
    let mut mc = MountainCar::new();
    g.bench_function("MountainCar-v0", |b| {
        b.iter(|| {
            let mut ret = 0.0;
            for chunk in acts3.chunks(200) {
                mc.reset(None).unwrap();
                ret += run(&mut mc, chunk);
            }
            black_box(ret)
        })
    });
    g.finish();
}

fn vec16(c: &mut Criterion) {
    let mut g = c.benchmark_group("vec16");
    g.throughput(Throughput::Elements(STEPS as u64));
    for (id, k) in IDS {
        let acts = actions(STEPS, k, 2);
        let mut venv = VecEnv::make(id, NUM_ENVS).unwrap();
        venv.reset(Some(0)).unwrap();
        g.bench_function(id, |b| {
            b.iter(|| {
                for a in acts.chunks_exact(NUM_ENVS) {
                    venv.step(a).unwrap();
                }
                black_box(venv.rewards()[0])
            })
        });
    }
    g.finish();
}

#[cfg(feature = "gmgn")]
fn gmgn_peer(c: &mut Criterion) {
    use gmgn::env::Env as GEnv;
    use gmgn::envs::classic_control::{
        AcrobotConfig, AcrobotEnv, CartPoleConfig, CartPoleEnv, MountainCarConfig, MountainCarEnv,
    };

    fn grun<E: GEnv<Act = i64>>(env: &mut E, actions: &[usize]) -> f64 {
        let mut ret = 0.0;
        for &a in actions {
            let s = env.step(&(a as i64)).expect("valid step");
            ret += s.reward;
            if s.terminated || s.truncated {
                env.reset(None).expect("reset");
            }
        }
        ret
    }

    let mut g = c.benchmark_group("gmgn");
    g.throughput(Throughput::Elements(STEPS as u64));
    let acts2 = actions(STEPS, 2, 1);
    let acts3 = actions(STEPS, 3, 1);
    let mut cp = CartPoleEnv::new(CartPoleConfig::default()).unwrap();
    cp.reset(Some(0)).unwrap();
    g.bench_function("CartPole-v1", |b| {
        b.iter(|| black_box(grun(&mut cp, &acts2)))
    });
    let mut ac = AcrobotEnv::new(AcrobotConfig::default()).unwrap();
    ac.reset(Some(0)).unwrap();
    g.bench_function("Acrobot-v1", |b| {
        b.iter(|| black_box(grun(&mut ac, &acts3)))
    });
    let mut mc = MountainCarEnv::new(MountainCarConfig::default()).unwrap();
    g.bench_function("MountainCar-v0", |b| {
        b.iter(|| {
            let mut ret = 0.0;
            for chunk in acts3.chunks(200) {
                mc.reset(None).unwrap();
                ret += grun(&mut mc, chunk);
            }
            black_box(ret)
        })
    });
    g.finish();
}

#[cfg(feature = "gmgn")]
criterion_group! { name = benches; config = config(); targets = single, unwrapped, vec16, gmgn_peer }
#[cfg(not(feature = "gmgn"))]
criterion_group! { name = benches; config = config(); targets = single, unwrapped, vec16 }
criterion_main!(benches);
