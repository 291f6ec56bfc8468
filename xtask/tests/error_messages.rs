//! What a user sees on bad input: one message per command family, checked word for word.
//!
//! Each command is run as a user runs it (the built `xtask` binary) on an input that is
//! wrong in one way, and its last stderr line must be exactly the message that names the
//! cause once (file, field, value, what was expected), with exit status 1 (2 for a flag
//! value that does not parse, as clap reports it) and no panic.
//! Every case fails before any real work, so the file runs in about a second.

use std::path::{Path, PathBuf};
use std::process::Command;

const XTASK: &str = env!("CARGO_BIN_EXE_xtask");

/// A fresh, empty directory for one test.
fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("xlvin-errors-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `xtask args` and returns its stderr; it must fail with status 1, not panic.
fn fails(args: &[&str]) -> String {
    fails_with(1, args)
}

/// Runs `xtask args` and returns its stderr; it must exit with `code` (clap's usage
/// errors: 2), not panic.
fn fails_with(code: i32, args: &[&str]) -> String {
    let o = Command::new(XTASK).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(code), "xtask {args:?}: {err}");
    assert!(!err.contains("panicked"), "xtask {args:?} panicked: {err}");
    err
}

/// The last non-empty line of `text`.
fn last_line(text: &str) -> &str {
    text.lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("")
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn train_names_an_unknown_environment_and_the_known_ones_before_any_run_starts() {
    let out = tmp("train-env");
    let err = fails(&["train", "--env", "Nope-v0", "--out", s(&out)]);
    assert_eq!(
        last_line(&err),
        "error: invalid configuration: unknown environment id \"Nope-v0\" (known: CartPole-v0, \
         CartPole-v1, Acrobot-v1, MountainCar-v0, LunarLander-v3, LunarLander-v2, the mazes \
         Maze{N}x{N}-v0: Maze8x8-v0, Maze16x16-v0, and the Atari games <Game>NoFrameskip-v4)"
    );
    // Nothing was written.
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
}

#[test]
fn train_names_a_bad_flag_value_once_and_the_accepted_ones() {
    let err = fails_with(2, &["train", "--agent", "nope"]);
    assert_eq!(
        err.lines().next().unwrap(),
        "error: invalid value 'nope' for '--agent <AGENT>': unknown agent \"nope\" \
         (known: ppo, ppo-latent, xlvin-r, xlvin-cp, vin, gvin, gppn, atreec)"
    );
}

#[test]
fn train_names_a_bad_ppo_setting_by_its_config_path_and_value() {
    let out = tmp("train-ppo");
    let err = fails(&[
        "train",
        "--agent",
        "ppo",
        "--env",
        "CartPole-v1",
        "--set",
        "ppo.learning_rate=-1",
        "--out",
        s(&out),
    ]);
    assert_eq!(
        last_line(&err),
        "error: invalid configuration: ppo.learning_rate = -1 must be positive"
    );
}

#[test]
fn pretrain_executor_rejects_a_zero_latent_and_keeps_a_finished_directory() {
    let out = tmp("executor");
    let err = fails(&["pretrain-executor", "--latent", "0", "--out", s(&out)]);
    assert_eq!(
        last_line(&err),
        "error: invalid pretraining config: model.processor.latent = 0 must be at least 1"
    );
    // A directory holding a finished pretraining is not overwritten.
    std::fs::create_dir_all(out.join("processor")).unwrap();
    std::fs::write(out.join("processor/processor.bpk"), b"weights").unwrap();
    let err = fails(&["pretrain-executor", "--out", s(&out)]);
    assert_eq!(
        last_line(&err),
        format!(
            "error: {} already holds a pretrained processor (processor.bpk): \
             pass --overwrite to replace it",
            out.display()
        )
    );
    assert_eq!(
        std::fs::read(out.join("processor/processor.bpk")).unwrap(),
        b"weights"
    );
}

#[test]
fn pretrain_transition_names_the_bad_count() {
    let out = tmp("transition");
    let err = fails(&[
        "pretrain-transition",
        "--episodes",
        "0",
        "--out",
        s(&out.join("t")),
    ]);
    assert_eq!(
        last_line(&err),
        "error: pretraining the transition model of CartPole-v0: invalid configuration: \
         episodes = 0 must be at least 1"
    );
}

#[test]
fn eval_executor_names_a_missing_graph_file_once() {
    let dir = tmp("eval-executor");
    let graphs = dir.join("graphs.json");
    let err = fails(&[
        "eval-executor",
        "--weights",
        s(&dir),
        "--graphs",
        s(&graphs),
        "--steps",
        "2",
    ]);
    assert_eq!(
        last_line(&err),
        format!(
            "error: cannot read graph file {}: No such file or directory (os error 2)",
            graphs.display()
        )
    );
}

#[test]
fn reproduce_paper_table_report_only_refuses_to_replace_a_report_with_an_empty_one() {
    let dir = tmp("reproduce-cc");
    let report = dir.join("results.md");
    std::fs::write(&report, "results").unwrap();
    let err = fails(&[
        "reproduce",
        "paper-table",
        "--report-only",
        "--envs",
        "CartPole-v0",
        "--out",
        s(&dir.join("runs")),
        "--report",
        s(&report),
    ]);
    assert_eq!(
        last_line(&err),
        format!(
            "error: no finished run of the table under {} and no record in {}: nothing to report, {} left as it is",
            dir.join("runs").display(),
            dir.join("results").join("records.jsonl").display(),
            report.display()
        )
    );
    assert_eq!(std::fs::read_to_string(&report).unwrap(), "results");
}

#[test]
fn reproduce_refuses_to_replace_a_report_with_an_empty_one() {
    let dir = tmp("reproduce");
    let report = dir.join("report.md");
    std::fs::write(&report, "results").unwrap();
    let err = fails(&[
        "reproduce",
        "cartpole-protocol",
        "--report-only",
        "--seeds",
        "0",
        "--out",
        s(&dir.join("runs")),
        "--report",
        s(&report),
    ]);
    assert_eq!(
        last_line(&err),
        format!(
            "error: no finished run of the study under {}: nothing to report, {} left as it is",
            dir.join("runs").display(),
            report.display()
        )
    );
    assert_eq!(std::fs::read_to_string(&report).unwrap(), "results");
}

#[test]
fn reproduce_rejects_zero_jobs_before_running_anything() {
    let dir = tmp("reproduce-jobs0");
    let err = fails_with(
        2,
        &[
            "reproduce",
            "cartpole-protocol",
            "--seeds",
            "0",
            "--jobs",
            "0",
            "--out",
            s(&dir.join("runs")),
        ],
    );
    assert!(
        err.contains("--jobs must be at least 1 (got 0): the number of runs at once"),
        "{err}"
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}

#[test]
fn reproduce_names_a_plan_path_it_cannot_write() {
    let dir = tmp("reproduce-plan");
    let plan = dir.join("no-such-dir").join("plan.txt");
    let err = fails(&[
        "reproduce",
        "cartpole-protocol",
        "--seeds",
        "0",
        "--agents",
        "ppo",
        "--out",
        s(&dir.join("runs")),
        "--plan",
        s(&plan),
    ]);
    assert!(
        err.contains(&format!("error: --plan: cannot write {}", plan.display())),
        "{err}"
    );
}

#[test]
fn replay_reference_names_a_file_that_is_not_a_recording() {
    let dir = tmp("replay");
    let file = dir.join("ref.json");
    std::fs::write(&file, "{\"x\": 1").unwrap();
    let err = fails(&["replay-reference", s(&file)]);
    assert_eq!(
        last_line(&err),
        format!(
            "error: {} is not a reference recording (no env_id): EOF while parsing an object at line 1 column 7",
            file.display()
        )
    );
}

#[test]
fn bench_planner_names_an_unknown_shape_and_the_known_ones() {
    let err = fails(&["bench-planner", "--only", "maze_K9"]);
    assert_eq!(
        last_line(&err),
        "error: --only \"maze_K9\" is not a shape of the bench (known: cartpole_K1, cartpole_K2, \
         cartpole_K3, cartpole_K4, maze_K1, maze_K2, maze_K3, maze_K4, atari_K1, atari_K2)"
    );
}

#[test]
fn env_throughput_names_an_unknown_environment() {
    let err = fails(&["env-throughput", "--env", "Nope-v1", "--steps", "10"]);
    assert_eq!(
        last_line(&err),
        "error: unknown environment id \"Nope-v1\" (known: CartPole-v0, CartPole-v1, \
         Acrobot-v1, MountainCar-v0, LunarLander-v3, LunarLander-v2)"
    );
}

#[cfg(feature = "atari")]
#[test]
fn env_throughput_names_an_unknown_atari_game_and_the_known_ones() {
    let err = fails(&[
        "env-throughput",
        "--env",
        "TetrisNoFrameskip-v4",
        "--steps",
        "10",
    ]);
    assert_eq!(
        last_line(&err),
        "error: unknown Atari environment id \"TetrisNoFrameskip-v4\" (known: \
         FreewayNoFrameskip-v4, AlienNoFrameskip-v4, EnduroNoFrameskip-v4, HeroNoFrameskip-v4, \
         PongNoFrameskip-v4, BreakoutNoFrameskip-v4)"
    );
}

#[test]
fn lunar_heuristic_names_the_bad_flag() {
    let err = fails(&["lunar-heuristic", "--episodes", "0"]);
    assert_eq!(last_line(&err), "error: --episodes must be at least 1");
}

#[test]
fn mazes_names_a_zero_count_and_writes_nothing() {
    let dir = tmp("mazes");
    let err = fails(&["mazes", "--count", "0", "--out", s(&dir.join("m.json"))]);
    assert_eq!(
        last_line(&err),
        "error: generating the dataset: invalid configuration: per_level = 0 must be at least 1"
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}
