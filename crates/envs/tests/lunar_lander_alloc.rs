//! LunarLander steps allocate nothing (checked with dhat's heap counters), in flight and
//! on the ground: heuristic landings (contacts, sleeping) and random-action crashes (time
//! of impact). Resets build a new world and may allocate; they are not counted.
//!
//! dhat's counters are process-global, so this file runs without libtest's harness
//! (`harness = false` in Cargo.toml, like `no_alloc.rs`): libtest's main thread allocated
//! at random moments during the measured steps on a loaded CI machine (4 blocks counted in
//! one run of 1963 steps, none in any other).

use xlvin_envs::lunar_lander::heuristic::{HeuristicAction, heuristic};
use xlvin_envs::lunar_lander::{LunarLander, LunarLanderConfig};
use xlvin_envs::{Action, Env};

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

fn main() {
    stepping_allocates_nothing();
    println!("lunar_lander_alloc: stepping allocated nothing");
}

fn stepping_allocates_nothing() {
    let _profiler = dhat::Profiler::builder().testing().build();
    let mut steps = 0;
    let mut allocated = 0;
    for continuous in [false, true] {
        let config = if continuous {
            LunarLanderConfig::continuous()
        } else {
            LunarLanderConfig::default()
        };
        let mut env = LunarLander::new(config).expect("env");
        for seed in 0..6u64 {
            env.reset(Some(seed)).expect("reset");
            let random = seed % 2 == 1; // odd seeds: random actions, they crash
            let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
            for _ in 0..1000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let obs = *env.observation();
                let before = dhat::HeapStats::get().total_blocks;
                let done = match (random, heuristic(&obs, continuous)) {
                    (true, _) if continuous => {
                        let a = [
                            ((x % 200) as f32 / 100.0) - 1.0,
                            (((x >> 8) % 200) as f32 / 100.0) - 1.0,
                        ];
                        env.step(Action::Continuous(&a)).expect("step").terminated
                    }
                    (true, _) => {
                        env.step(Action::Discrete((x % 4) as usize))
                            .expect("step")
                            .terminated
                    }
                    (false, HeuristicAction::Discrete(a)) => {
                        env.step(Action::Discrete(a)).expect("step").terminated
                    }
                    (false, HeuristicAction::Continuous(a)) => {
                        env.step(Action::Continuous(&a)).expect("step").terminated
                    }
                };
                allocated += dhat::HeapStats::get().total_blocks - before;
                steps += 1;
                if done {
                    break;
                }
            }
        }
    }
    assert!(steps > 1000, "{steps} steps");
    assert_eq!(allocated, 0, "{allocated} allocations in {steps} steps");
}
