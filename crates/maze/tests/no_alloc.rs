//! Stepping the maze environment never allocates (checked with dhat's heap counters).
//! dhat's counters are process-global, so this file runs without libtest's harness
//! (`harness = false` in Cargo.toml): libtest's own threads could allocate during the
//! measured loop.

use std::sync::Arc;
use xlvin_envs::{Action, Env};
use xlvin_maze::{Dataset, DatasetConfig, MazeEnv, MazeEnvConfig, Sampling, Split};

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

fn main() {
    env_steps_and_dataset_resets_do_not_allocate();
    println!("no_alloc: maze steps and dataset resets allocated nothing");
}

fn env_steps_and_dataset_resets_do_not_allocate() {
    let ds = Arc::new(
        Dataset::generate(&DatasetConfig {
            sampling: Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: 8,
                per_level: 10,
            },
            ..DatasetConfig::new(16)
        })
        .unwrap(),
    );
    let mut env =
        MazeEnv::from_dataset(ds, Split::Train, Some(8), MazeEnvConfig::default()).unwrap();
    env.reset(Some(1)).unwrap();
    let actions: Vec<usize> = (0..10_000).map(|i| (i * 7 + i / 3) % 8).collect();

    let _profiler = dhat::Profiler::builder().testing().build();
    let before = dhat::HeapStats::get();
    let mut steps = 0;
    let mut episodes = 0;
    for &a in &actions {
        let done = env.step(Action::Discrete(a)).unwrap().done();
        steps += 1;
        if done {
            env.reset(None).unwrap();
            episodes += 1;
        }
    }
    let after = dhat::HeapStats::get();
    dhat::assert_eq!(
        after.total_blocks,
        before.total_blocks,
        "allocations during {steps} steps"
    );
    // The loop really ran many episodes (the step limit is 64).
    assert!(episodes >= 10_000 / 64, "{episodes}");
}
