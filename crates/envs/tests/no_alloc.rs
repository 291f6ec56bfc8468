//! Stepping and resetting never allocate, for every registered environment, through
//! `make` (boxed, with `TimeLimit`) and through `VecEnv` (checked with dhat's heap
//! counters).
//!
//! dhat's counters are process-global, so this file runs without libtest's harness
//! (`harness = false` in Cargo.toml): libtest's own threads would otherwise allocate at
//! random moments during the measured loops.

use xlvin_envs::registry::SPECS;
use xlvin_envs::{Action, Env, VecEnv, make};

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

/// Deterministic action `t` of copy `i` in `0..k`.
fn action(t: usize, i: usize, k: usize) -> usize {
    (t.wrapping_mul(2_654_435_761) ^ i.wrapping_mul(40_503)) % k
}

fn main() {
    steps_and_resets_allocate_nothing();
    println!("no_alloc: stepping and resetting allocated nothing");
}

fn steps_and_resets_allocate_nothing() {
    let _profiler = dhat::Profiler::builder().testing().build();
    for spec in SPECS {
        // Single environment: seeded reset, episodes to the end, resets without seed.
        let mut env = make(spec.id).unwrap();
        let k = env.action_space().discrete_n().unwrap();
        env.reset(Some(1)).unwrap();
        let before = dhat::HeapStats::get();
        let mut episodes = 0;
        for t in 0..5_000 {
            if env.step(Action::Discrete(action(t, 0, k))).unwrap().done() {
                env.reset(None).unwrap();
                episodes += 1;
            }
        }
        env.reset(Some(2)).unwrap();
        let after = dhat::HeapStats::get();
        assert!(episodes > 0, "{}: episodes ended", spec.id);
        assert_eq!(
            after.total_blocks, before.total_blocks,
            "{} allocated",
            spec.id
        );

        // Vector of 8 copies with auto-reset.
        let mut venv = VecEnv::make(spec.id, 8).unwrap();
        let mut actions = vec![0usize; 8];
        venv.reset(Some(3)).unwrap();
        let before = dhat::HeapStats::get();
        let mut finished = 0;
        for t in 0..1_000 {
            for (i, a) in actions.iter_mut().enumerate() {
                *a = action(t, i, k);
            }
            venv.step(&actions).unwrap();
            finished += venv.finished_episodes().count();
        }
        venv.reset(Some(4)).unwrap();
        let after = dhat::HeapStats::get();
        assert!(finished > 0, "{}: vector episodes ended", spec.id);
        assert_eq!(
            after.total_blocks, before.total_blocks,
            "{} VecEnv allocated",
            spec.id
        );
    }
}
