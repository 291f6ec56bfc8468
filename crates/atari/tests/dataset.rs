//! The console's RAM (checked against the game's behaviour and ALE's own reward, as no
//! ale-py reference of the RAM exists in the repository), and frame datasets: a recording
//! read back equals what the environment showed, and bad files are clear errors.

use std::path::PathBuf;

use xlvin_atari::dataset::{MAGIC, RECORD_LEN};
use xlvin_atari::{
    AtariEnv, AtariOptions, DatasetError, DatasetWriter, FRAME_LEN, FrameDataset, FreewayRam,
    OBS_LEN, Policy, RAM_SIZE, RandomPolicy, Record, record,
};
use xlvin_envs::{Action, Env};

const FREEWAY: &str = "FreewayNoFrameskip-v4";
/// Freeway's minimal action set is NOOP, UP, DOWN.
const NOOP: usize = 0;
const UP: usize = 1;

fn temp_path(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("xlvin-atari-dataset-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn freeway(options: AtariOptions) -> AtariEnv {
    AtariEnv::new(FREEWAY, options).unwrap()
}

#[test]
fn the_chicken_s_y_moves_with_up_and_stays_with_noop_while_the_cars_move() {
    let mut env = freeway(AtariOptions::default());
    env.reset(Some(0)).unwrap();
    let start = FreewayRam::decode(&env.ram());
    for _ in 0..20 {
        env.step(Action::Discrete(NOOP)).unwrap();
        assert_eq!(FreewayRam::decode(&env.ram()).player_y, start.player_y);
    }
    let after_noops = FreewayRam::decode(&env.ram());
    let moved = (0..10)
        .filter(|&c| after_noops.car_x[c] != start.car_x[c])
        .count();
    assert_eq!(moved, 10, "{start:?} -> {after_noops:?}");
    // Pressing UP moves the chicken up from the sidewalk, step after step (the first
    // lane's car is far away at the start).
    let mut ys = vec![after_noops.player_y];
    for _ in 0..5 {
        env.step(Action::Discrete(UP)).unwrap();
        ys.push(FreewayRam::decode(&env.ram()).player_y);
    }
    assert!(ys.windows(2).all(|w| w[0] < w[1]), "{ys:?}");
}

#[test]
fn the_score_byte_is_the_sum_of_ales_rewards_and_a_seeded_reset_repeats_the_ram() {
    let mut env = freeway(AtariOptions::default());
    env.reset(Some(1)).unwrap();
    let at_reset = env.ram();
    assert_eq!(FreewayRam::decode(&at_reset).score_value(), 0);
    let mut total = 0.0;
    for _ in 0..400 {
        total += env.step(Action::Discrete(UP)).unwrap().reward;
        assert_eq!(
            f64::from(FreewayRam::decode(&env.ram()).score_value()),
            total
        );
    }
    assert!(total >= 2.0, "crossings in 400 steps of UP: {total}");
    env.reset(Some(1)).unwrap();
    assert_eq!(env.ram(), at_reset);
    let mut other = freeway(AtariOptions::default());
    other.reset(Some(1)).unwrap();
    assert_eq!(other.ram(), at_reset);
}

/// Short episodes (25 agent steps), so that a small recording holds several.
fn short() -> AtariOptions {
    AtariOptions {
        max_episode_frames: 100,
        ..AtariOptions::default()
    }
}

#[test]
fn a_recording_reads_back_as_the_environment_played_it() {
    let (steps, seed, policy_seed) = (60, 3, 7);
    let path = temp_path("round-trip.frames");
    let mut env = freeway(short());
    let mut policy = RandomPolicy::new(3, policy_seed).unwrap();
    let header = record(&mut env, &mut policy, steps, seed, &path).unwrap();
    // 60 steps in episodes of 25: resets before steps 0, 25 and 50.
    assert_eq!(header.records, 63);
    assert_eq!(
        std::fs::metadata(&path).unwrap().len(),
        (header.byte_len() + 63 * RECORD_LEN) as u64
    );
    let data = FrameDataset::read(&path, FREEWAY).unwrap();
    assert_eq!(data.header(), &header);
    assert_eq!(data.len(), 63);

    // The same play again, step by step, compared with the file.
    let mut env = freeway(short());
    let mut policy = RandomPolicy::new(3, policy_seed).unwrap();
    let mut stack = vec![0f32; OBS_LEN];
    let mut check = |i: usize, env: &AtariEnv, want: Record| {
        assert_eq!(data.records()[i], want, "record {i}");
        assert_eq!(data.ram(i), &env.ram(), "record {i}");
        assert_eq!(data.frame(i), env.latest_frame(), "record {i}");
        data.stack_into(i, &mut stack).unwrap();
        assert_eq!(stack, env.observation(), "the stack of record {i}");
    };
    env.reset(Some(seed)).unwrap();
    check(0, &env, Record::reset());
    let mut i = 1;
    let mut episodes = 1;
    for t in 0..steps {
        let a = policy.act(env.observation());
        let s = env.step(Action::Discrete(a)).unwrap();
        let want = Record::step(a, s.reward, s.terminated, s.truncated);
        check(i, &env, want);
        i += 1;
        if want.done() && t + 1 < steps {
            env.reset(None).unwrap();
            check(i, &env, Record::reset());
            i += 1;
            episodes += 1;
        }
    }
    assert_eq!((i, episodes), (63, 3));
    assert_eq!(data.transitions().count(), steps);
    assert!(
        data.transitions()
            .all(|i| data.records()[i].action.is_some())
    );
    std::fs::remove_file(&path).ok();
}

/// A finished two-episode recording of Freeway written by hand (frames and RAM made up),
/// and its bytes.
fn small_file(name: &str) -> (PathBuf, Vec<u8>) {
    let path = temp_path(name);
    let mut w = DatasetWriter::create(&path, FREEWAY).unwrap();
    let frame = |v: u8| vec![v; FRAME_LEN];
    let ram = |v: u8| [v; RAM_SIZE];
    w.push(&Record::reset(), &ram(0), &frame(0)).unwrap();
    w.push(&Record::step(1, 0.0, false, false), &ram(1), &frame(1))
        .unwrap();
    w.push(&Record::step(2, 1.0, true, false), &ram(2), &frame(2))
        .unwrap();
    w.push(&Record::reset(), &ram(3), &frame(3)).unwrap();
    w.push(&Record::step(0, 0.0, false, false), &ram(4), &frame(4))
        .unwrap();
    w.finish().unwrap();
    let bytes = std::fs::read(&path).unwrap();
    (path, bytes)
}

#[test]
fn stacks_repeat_the_reset_frame_and_never_reach_into_the_previous_episode() {
    let (path, _) = small_file("stacks.frames");
    let data = FrameDataset::read(&path, FREEWAY).unwrap();
    let mut stack = vec![0u8; OBS_LEN];
    let slots = |stack: &[u8]| -> Vec<u8> { stack.chunks(FRAME_LEN).map(|f| f[0]).collect() };
    for (i, want) in [
        (0, [0, 0, 0, 0]),
        (1, [0, 0, 0, 1]),
        (2, [0, 0, 1, 2]),
        (3, [3, 3, 3, 3]),
        (4, [3, 3, 3, 4]),
    ] {
        data.stack_into(i, &mut stack).unwrap();
        assert_eq!(slots(&stack), want, "record {i}");
    }
    assert!(data.stack_into(5, &mut stack).is_err());
    assert!(data.stack_into(0, &mut stack[..10]).is_err());
    assert_eq!(data.transitions().collect::<Vec<_>>(), [1, 2, 4]);
    assert_eq!(data.ram(4), &[4; RAM_SIZE]);
    std::fs::remove_file(&path).ok();
}

#[test]
fn another_game_a_wrong_magic_another_version_and_short_or_long_files_are_named_errors() {
    let (path, bytes) = small_file("errors.frames");
    let err = FrameDataset::read(&path, "PongNoFrameskip-v4").unwrap_err();
    assert!(matches!(err, DatasetError::WrongGame { .. }), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains(FREEWAY) && msg.contains("PongNoFrameskip-v4"),
        "{msg}"
    );

    let write = |name: &str, b: &[u8]| {
        let p = temp_path(name);
        std::fs::write(&p, b).unwrap();
        p
    };
    let mut wrong = bytes.clone();
    wrong[..8].copy_from_slice(b"NOTFRAME");
    let err = FrameDataset::read(write("magic.frames", &wrong), FREEWAY).unwrap_err();
    assert!(matches!(err, DatasetError::BadMagic { .. }), "{err}");
    assert!(err.to_string().contains("not a frame dataset"), "{err}");

    let mut version = bytes.clone();
    version[8] = 9;
    let err = FrameDataset::read(write("version.frames", &version), FREEWAY).unwrap_err();
    assert!(
        matches!(err, DatasetError::Version { found: 9, .. }),
        "{err}"
    );

    // Cut inside the last record, inside the header, and inside the magic.
    for (cut, what) in [
        (bytes.len() - 1, "5 records"),
        (20, "the header"),
        (5, "the header"),
    ] {
        let err = FrameDataset::read(write("cut.frames", &bytes[..cut]), FREEWAY).unwrap_err();
        match &err {
            DatasetError::Truncated { what: w, found, .. } => {
                assert_eq!((w.as_str(), *found), (what, cut as u64), "{err}")
            }
            other => panic!("cut at {cut}: {other}"),
        }
        assert!(err.to_string().contains("truncated"), "{err}");
    }
    let mut long = bytes.clone();
    long.extend_from_slice(&[0; 3]);
    let err = FrameDataset::read(write("long.frames", &long), FREEWAY).unwrap_err();
    assert!(matches!(err, DatasetError::TrailingData { .. }), "{err}");
    assert!(matches!(
        FrameDataset::read(temp_path("missing.frames"), FREEWAY),
        Err(DatasetError::Io { .. })
    ));
    assert_eq!(&bytes[..8], &MAGIC);
    std::fs::remove_file(&path).ok();
}

#[test]
fn corrupt_records_and_records_that_break_the_rules_are_refused() {
    let (path, bytes) = small_file("corrupt.frames");
    let header = FrameDataset::read_header(&path).unwrap();
    let record_at = |i: usize| header.byte_len() + i * RECORD_LEN;
    // Record 4 (a step) claims action 3 of Freeway's 3.
    let mut bad = bytes.clone();
    bad[record_at(4) + 1] = 3;
    let p = temp_path("bad-action.frames");
    std::fs::write(&p, &bad).unwrap();
    let err = FrameDataset::read(&p, FREEWAY).unwrap_err();
    assert!(
        matches!(err, DatasetError::InvalidRecord { index: 4, .. }),
        "{err}"
    );
    // Record 3 (the reset after the episode's end) loses its reset flag.
    let mut bad = bytes.clone();
    bad[record_at(3)] = 0;
    std::fs::write(&p, &bad).unwrap();
    let err = FrameDataset::read(&p, FREEWAY).unwrap_err();
    assert!(err.to_string().contains("without a reset"), "{err}");

    // The writer refuses the same mistakes before writing them.
    let mut w = DatasetWriter::create(temp_path("refused.frames"), FREEWAY).unwrap();
    let (ram, frame) = ([0; RAM_SIZE], vec![0; FRAME_LEN]);
    let step = Record::step(0, 0.0, false, false);
    assert!(w.push(&step, &ram, &frame).is_err(), "a first step");
    assert!(
        w.push(&Record::reset(), &ram, &frame[..7]).is_err(),
        "a short frame"
    );
    w.push(&Record::reset(), &ram, &frame).unwrap();
    assert!(
        w.push(&Record::step(3, 0.0, false, false), &ram, &frame)
            .is_err()
    );
    assert_eq!(w.finish().unwrap().records, 1);
    assert!(matches!(
        DatasetWriter::create(temp_path("x.frames"), "Freeway-v5"),
        Err(DatasetError::Atari(_))
    ));
    std::fs::remove_file(&path).ok();
}

#[test]
fn the_random_policy_is_seeded_and_an_unknown_action_count_is_refused() {
    let draws = |seed| {
        let mut p = RandomPolicy::new(3, seed).unwrap();
        (0..200).map(|_| p.act(&[])).collect::<Vec<_>>()
    };
    let a = draws(5);
    assert_eq!(a, draws(5));
    assert_ne!(a, draws(6));
    assert!(a.iter().all(|&x| x < 3));
    for action in 0..3 {
        assert!(a.iter().filter(|&&x| x == action).count() > 40);
    }
    assert!(RandomPolicy::new(0, 1).is_err());
}
