//! Runs killed anywhere and runs launched twice: a tiny low-data run is killed with SIGKILL
//! at each kind of point ([`xlvin_trainer::fault`]) and resumed each time, and must end
//! as the uninterrupted run ends; a second process on a run in use is refused.
//!
//! The killed processes are this test binary run again on the ignored test
//! [`child_resumes_the_tiny_run`], with `XLVIN_FAULT` naming where it dies.
#![cfg(unix)]

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;
use xlvin_trainer::run_dir::{self, BestEval};
use xlvin_trainer::{ExperimentConfig, RunOptions, fault, lock, run_experiment};

/// Five rollouts of 3 episodes, 2 updates each, evaluated after every update: low-data, so
/// a resume is promised to continue exactly.
const TINY: &str = r#"
agent = "ppo"
env = "CartPole-v0"
seeds = [0]
[model]
hidden = [16]
[ppo]
learning_rate = 3e-3
num_minibatches = 2
update_epochs = 2
[ppo.regime]
kind = "episodes"
num_envs = 3
rollouts = 5
episodes_per_rollout = 3
ppo_updates = 2
[eval]
episodes = 6
lanes = 3
sampled = false
every = 1
[run]
checkpoint_every = 1
"#;

mod common;
use common::tmp;

/// The child's output root.
const CHILD_OUT: &str = "XLVIN_FAULT_TEST_OUT";

fn opts(out: &Path) -> RunOptions {
    RunOptions {
        out_dir: out.to_path_buf(),
        progress: false,
        resume: true,
        ..RunOptions::default()
    }
}

fn cfg() -> ExperimentConfig {
    ExperimentConfig::from_toml_str(TINY, &[]).unwrap()
}

#[test]
#[ignore = "the child process of the fault-injection tests, run by them"]
fn child_resumes_the_tiny_run() {
    let out = std::env::var(CHILD_OUT).expect("run by the fault-injection tests");
    run_experiment(&cfg(), &opts(Path::new(&out))).unwrap();
}

/// This test binary on [`child_resumes_the_tiny_run`] into `out`, killed at `fault` if any.
fn child(out: &Path, fault: Option<&str>) -> Output {
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args([
        "--exact",
        "child_resumes_the_tiny_run",
        "--ignored",
        "--nocapture",
        "--test-threads=1",
    ])
    .env(CHILD_OUT, out)
    .env_remove(fault::VAR);
    if let Some(f) = fault {
        cmd.env(fault::VAR, f);
    }
    cmd.output().unwrap()
}

fn lines(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// A JSON-lines file without its timing fields, which differ from run to run.
fn untimed(path: &Path) -> Vec<Value> {
    lines(path)
        .into_iter()
        .map(|mut v| {
            for key in ["seconds", "elapsed_s", "steps_per_s"] {
                if let Some(o) = v.as_object_mut() {
                    o.remove(key);
                }
            }
            v
        })
        .collect()
}

fn best(dir: &Path) -> BestEval {
    let text = std::fs::read_to_string(dir.join(run_dir::EVAL_BEST)).unwrap();
    let mut b: BestEval = serde_json::from_str(&text).unwrap();
    b.best.seconds = 0.0;
    b
}

#[test]
fn a_run_killed_at_every_kind_of_point_resumes_to_the_uninterrupted_runs_numbers() {
    let whole = tmp("faults-whole");
    run_experiment(&cfg(), &opts(&whole)).unwrap();
    let a = whole.join("ppo-cartpole-v0").join("seed-0");

    // Each process dies one iteration or so further on: in a rollout, after an update, after
    // an evaluation's line, in the middle of a checkpoint's swap.
    let cut = tmp("faults-cut");
    let b = cut.join("ppo-cartpole-v0").join("seed-0");
    for fault in ["rollout:2", "update:3", "evaluation:2", "checkpoint:2"] {
        let out = child(&cut, Some(fault));
        assert_eq!(
            out.status.signal(),
            Some(9),
            "{fault}: the child was not killed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            !b.join(run_dir::SUMMARY).exists(),
            "{fault}: the run finished before its fault"
        );
    }
    let out = child(&cut, None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    // Logs in order, nothing duplicated, the same numbers as the uninterrupted run.
    run_dir::check_logs(&b).unwrap();
    let updates: Vec<u64> = lines(&b.join(run_dir::METRICS))
        .iter()
        .map(|m| m["update"].as_u64().unwrap())
        .collect();
    assert_eq!(updates, (0..10).collect::<Vec<_>>());
    for file in [run_dir::METRICS, run_dir::EPISODES, run_dir::UPDATE_EVALS] {
        assert_eq!(untimed(&a.join(file)), untimed(&b.join(file)), "{file}");
    }
    assert_eq!(best(&a), best(&b));
    let (sa, sb) = (
        run_dir::read_summary(&a).unwrap(),
        run_dir::read_summary(&b).unwrap(),
    );
    assert_eq!(sa.env_steps, sb.env_steps);
    assert_eq!(sa.greedy, sb.greedy);
    for leftover in [
        "checkpoint.tmp",
        "checkpoint.old",
        "best.pending",
        "best.tmp",
    ] {
        assert!(!b.join(leftover).exists(), "{leftover} left behind");
    }

    // A report refuses a run whose logs two processes wrote.
    let metrics = std::fs::read_to_string(a.join(run_dir::METRICS)).unwrap();
    std::fs::write(a.join(run_dir::METRICS), metrics.repeat(2)).unwrap();
    let err = run_dir::read_finished(&a).unwrap_err().to_string();
    assert!(
        err.contains(&a.display().to_string()) && err.contains("out of order or duplicated"),
        "{err}"
    );
    std::fs::remove_dir_all(&whole).unwrap();
    std::fs::remove_dir_all(&cut).unwrap();
}

#[test]
fn a_second_process_on_a_run_in_use_is_refused_and_named_and_proceeds_once_it_is_free() {
    let out = tmp("faults-twice");
    run_experiment(
        &cfg(),
        &RunOptions {
            stop_after: Some(1),
            ..opts(&out)
        },
    )
    .unwrap();
    let dir = out.join("ppo-cartpole-v0").join("seed-0");
    // This process holds the run, as a first `--resume` would.
    let held = lock::try_own(&dir).unwrap();
    let before = std::fs::read_to_string(dir.join(run_dir::METRICS)).unwrap();
    let second = child(&out, None);
    let stderr = String::from_utf8_lossy(&second.stderr);
    assert!(!second.status.success(), "{stderr}");
    assert!(
        stderr.contains("is in use by another process")
            && stderr.contains(&format!("pid {}", std::process::id())),
        "{stderr}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join(run_dir::METRICS)).unwrap(),
        before,
        "the refused process wrote nothing"
    );
    drop(held);
    let third = child(&out, None);
    assert!(
        third.status.success(),
        "{}",
        String::from_utf8_lossy(&third.stderr)
    );
    assert!(run_dir::read_finished(&dir).unwrap().is_some());
    std::fs::remove_dir_all(&out).unwrap();
}
