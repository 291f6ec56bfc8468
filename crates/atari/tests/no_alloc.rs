//! Stepping and unseeded resets never allocate (dhat's heap counters), for every game, with
//! the default and the training options, alone and in a `VecEnv` with auto-reset; nor does
//! recording a frame dataset (the RAM and a record per step).
//! Only Rust's heap is counted: ALE's C++ allocations do not go through Rust's allocator
//! A seeded reset restores a snapshot of the loaded emulator and is outside the measured
//! loops.
//!
//! dhat's counters are process-global, so this file runs without libtest's harness
//! (`harness = false` in Cargo.toml).

use xlvin_atari::{AtariEnv, AtariOptions, DatasetWriter, GAMES, Record, make};
use xlvin_envs::{Action, Env, Stepping, VecEnv};

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

/// Deterministic action `t` of copy `i` in `0..k`.
fn action(t: usize, i: usize, k: usize) -> usize {
    (t.wrapping_mul(2_654_435_761) ^ i.wrapping_mul(40_503)) % k
}

fn main() {
    steps_and_unseeded_resets_allocate_nothing();
    println!("no_alloc: stepping and unseeded resets allocated nothing");
    recording_a_dataset_allocates_nothing_per_step();
    println!("no_alloc: reading the RAM and writing dataset records allocated nothing");
}

/// Stepping, reading the RAM and appending each step's record to a dataset file (what
/// `xlvin_atari::record` does per step).
fn recording_a_dataset_allocates_nothing_per_step() {
    let _profiler = dhat::Profiler::builder().testing().build();
    let dir = std::env::temp_dir().join(format!("xlvin-atari-no-alloc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("record.frames");
    let options = AtariOptions {
        max_episode_frames: 600,
        ..AtariOptions::default()
    };
    let mut env = AtariEnv::new("FreewayNoFrameskip-v4", options).unwrap();
    let mut writer = DatasetWriter::create(&path, "FreewayNoFrameskip-v4").unwrap();
    env.reset(Some(2)).unwrap();
    writer
        .push(&Record::reset(), &env.ram(), env.latest_frame())
        .unwrap();
    let before = dhat::HeapStats::get();
    for t in 0..300 {
        let a = action(t, 0, 3);
        let step = env.step(Action::Discrete(a)).unwrap();
        let record = Record::step(a, step.reward, step.terminated, step.truncated);
        writer
            .push(&record, &env.ram(), env.latest_frame())
            .unwrap();
        if record.done() {
            env.reset(None).unwrap();
            writer
                .push(&Record::reset(), &env.ram(), env.latest_frame())
                .unwrap();
        }
    }
    let after = dhat::HeapStats::get();
    assert_eq!(
        after.total_blocks, before.total_blocks,
        "recording a dataset allocated"
    );
    assert!(writer.finish().unwrap().records > 300);
    std::fs::remove_dir_all(&dir).ok();
}

fn steps_and_unseeded_resets_allocate_nothing() {
    let _profiler = dhat::Profiler::builder().testing().build();
    // A short frame limit so that episodes end (and resets run) within the loop.
    let short = |o: AtariOptions| AtariOptions {
        max_episode_frames: 600,
        ..o
    };
    for game in GAMES {
        for options in [
            short(AtariOptions::default()),
            short(AtariOptions::training()),
        ] {
            let mut env = make(game.id, options.clone()).unwrap();
            let k = game.action_set.len();
            env.reset(Some(1)).unwrap();
            let before = dhat::HeapStats::get();
            let mut episodes = 0;
            for t in 0..400 {
                if env.step(Action::Discrete(action(t, 0, k))).unwrap().done() {
                    env.reset(None).unwrap();
                    episodes += 1;
                }
            }
            let after = dhat::HeapStats::get();
            assert!(episodes > 0, "{}: episodes ended", game.id);
            assert_eq!(
                after.total_blocks, before.total_blocks,
                "{} {options:?} allocated",
                game.id
            );
        }
    }
    // A VecEnv of 4 copies with auto-reset, stepped on the calling thread: rayon's pool
    // itself allocates now and then (a few blocks per few hundred parallel steps, in its
    // queues and crossbeam-epoch's deferred frees), which is not the environments' doing;
    // tests/env.rs checks that parallel stepping gives the serial results.
    let envs = (0..4)
        .map(|_| make("PongNoFrameskip-v4", short(AtariOptions::training())).unwrap())
        .collect();
    let mut venv = VecEnv::new(envs).unwrap().with_stepping(Stepping::Serial);
    let mut actions = vec![0usize; 4];
    venv.reset(Some(3)).unwrap();
    let before = dhat::HeapStats::get();
    let mut finished = 0;
    for t in 0..300 {
        for (i, a) in actions.iter_mut().enumerate() {
            *a = action(t, i, 6);
        }
        venv.step(&actions).unwrap();
        finished += venv.finished_episodes().count();
    }
    let after = dhat::HeapStats::get();
    assert!(finished > 0, "vector episodes ended");
    assert_eq!(
        after.total_blocks, before.total_blocks,
        "VecEnv of Atari copies allocated"
    );
}
