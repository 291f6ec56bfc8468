//! `cargo xtask reproduce cartpole-protocol`: the plan's commands, run by hand, give the
//! same run directories as `--jobs`, and `--report-only` rebuilds the same report.
//!
//! A two-cell study (the `ppo` agent under both PPO phases, one seed) shrunk by overrides
//! to 3 updates and 5 evaluation episodes, so it runs in seconds.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

const XTASK: &str = env!("CARGO_BIN_EXE_xtask");

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("xlvin-protocol-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn study(out: &Path, report: &Path, extra: &[&str]) -> std::process::Output {
    let mut cmd = Command::new(XTASK);
    cmd.args([
        "reproduce",
        "cartpole-protocol",
        "--agents",
        "ppo",
        "--seeds",
        "0",
    ])
    .args([
        "--set",
        "ppo.regime.ppo_updates=3",
        "--set",
        "eval.episodes=5",
    ])
    .arg("--out")
    .arg(out)
    .arg("--report")
    .arg(report)
    .args(extra);
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// A run directory's results without its timings and paths.
fn results(dir: &Path) -> Vec<Value> {
    let json = |f: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join(f)).unwrap()).unwrap()
    };
    let mut summary = json("summary.json");
    for key in ["wall_s", "steps_per_s", "run_dir"] {
        summary.as_object_mut().unwrap().remove(key);
    }
    let evals: Vec<Value> = std::fs::read_to_string(dir.join("evals.jsonl"))
        .unwrap()
        .lines()
        .map(|l| {
            let mut v: Value = serde_json::from_str(l).unwrap();
            v.as_object_mut().unwrap().remove("seconds");
            v
        })
        .collect();
    let mut best = json("eval_best.json");
    best["best"].as_object_mut().unwrap().remove("seconds");
    vec![summary, json("eval.json"), Value::Array(evals), best]
}

#[test]
fn the_plan_run_by_hand_equals_the_jobs_run_and_the_report_rebuilds_from_directories() {
    let root = tmp("root");
    let (jobs_out, plan_out) = (root.join("jobs"), root.join("plan"));
    let report = root.join("docs").join("protocol-study.md");

    let o = study(&jobs_out, &report, &["--jobs", "2", "--json"]);
    let last = String::from_utf8_lossy(&o.stdout)
        .lines()
        .last()
        .unwrap()
        .to_string();
    let json: Value = serde_json::from_str(&last).unwrap();
    assert_eq!(json["cells"].as_array().unwrap().len(), 2);
    let written = std::fs::read_to_string(&report).unwrap();

    // --report-only from the same directories: the same report.
    study(&jobs_out, &report, &["--report-only"]);
    assert_eq!(std::fs::read_to_string(&report).unwrap(), written);

    // --plan, then every line run by hand (with this binary for `cargo xtask`).
    let plan = root.join("plan.txt");
    study(
        &plan_out,
        &root.join("unused.md"),
        &["--plan", plan.to_str().unwrap()],
    );
    let setup = std::fs::read_to_string(root.join("plan.txt.setup.sh")).unwrap();
    assert!(setup.starts_with("#!/bin/sh"), "{setup}");
    let lines = std::fs::read_to_string(&plan).unwrap();
    assert_eq!(lines.lines().count(), 2);
    for line in lines.lines() {
        let line = line.replacen("cargo xtask", XTASK, 1);
        let o = Command::new("sh").arg("-c").arg(&line).output().unwrap();
        assert!(
            o.status.success(),
            "{line}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    for cell in ["ppo.pre-none.ppo-ours", "ppo.pre-none.ppo-authors"] {
        let a = jobs_out.join(cell).join("seed-0");
        let b = plan_out.join(cell).join("seed-0");
        assert_eq!(results(&a), results(&b), "{cell}");
    }

    // A finished study runs nothing again.
    let o = study(&jobs_out, &report, &["--jobs", "2"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("2 done before"), "{err}");
    std::fs::remove_dir_all(&root).unwrap();
}
