//! `cargo xtask reproduce mazes`: a one-cell experiment (VIN on 8x8, one seed) shrunk by
//! overrides to one PPO iteration runs through `--jobs`, its report is rebuilt from the run
//! directory, a second call reuses the finished run, and `--plan` writes the same command.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

const XTASK: &str = env!("CARGO_BIN_EXE_xtask");

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("xlvin-mazes-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn mazes(out: &Path, report: &Path, extra: &[&str]) -> std::process::Output {
    let o = Command::new(XTASK)
        .args(["reproduce", "mazes", "--agents", "vin", "--sizes", "8"])
        .args(["--seeds", "0", "--quiet"])
        .args(["--set", "ppo.regime.total_steps=1024"])
        .args(["--set", "eval.episodes=5", "--set", "model.k=2"])
        .arg("--out")
        .arg(out)
        .arg("--report")
        .arg(report)
        .args(extra)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

fn last_json(o: &std::process::Output) -> Value {
    let stdout = String::from_utf8_lossy(&o.stdout);
    serde_json::from_str(stdout.lines().last().expect("a JSON line")).unwrap()
}

#[test]
fn a_maze_cell_runs_reports_from_its_directory_and_is_reused_and_planned() {
    let root = tmp("root");
    let out = root.join("runs");
    let report = root.join("docs").join("maze-results.md");
    std::fs::create_dir_all(report.parent().unwrap()).unwrap();

    let first = last_json(&mazes(&out, &report, &["--jobs", "1", "--json"]));
    let cell = &first["cells"][0];
    assert_eq!(cell["name"], "vin-maze8x8-quick");
    assert_eq!(cell["seeds"][0]["seed"], 0);
    // One iteration of 16 lanes x 64 steps: PPO's steps, as the run counted them.
    assert_eq!(cell["seeds"][0]["env_steps"], 1024);
    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("vin-maze8x8-quick/seed-0/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["finished"], true);
    let md = std::fs::read_to_string(&report).unwrap();
    assert!(md.contains("| `vin` | `vin-maze8x8-quick` | 1 |"), "{md}");
    assert!(md.contains("--set ppo.regime.total_steps=1024"), "{md}");

    // Again: the finished run is reused (its summary untouched), the report rebuilt.
    let before =
        std::fs::read_to_string(out.join("vin-maze8x8-quick/seed-0/summary.json")).unwrap();
    let again = mazes(&out, &report, &["--jobs", "1"]);
    assert!(
        String::from_utf8_lossy(&again.stderr).contains("done before"),
        "{}",
        String::from_utf8_lossy(&again.stderr)
    );
    let after = std::fs::read_to_string(out.join("vin-maze8x8-quick/seed-0/summary.json")).unwrap();
    assert_eq!(before, after);

    // Without --report the report goes beside the runs, and the one named before is left
    // as it is.
    let o = Command::new(XTASK)
        .args(["reproduce", "mazes", "--agents", "vin", "--sizes", "8"])
        .args(["--seeds", "0", "--quiet", "--report-only"])
        .args(["--set", "ppo.regime.total_steps=1024"])
        .args(["--set", "eval.episodes=5", "--set", "model.k=2"])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let beside = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        beside.contains("| `vin` | `vin-maze8x8-quick` | 1 |"),
        "{beside}"
    );
    assert_eq!(std::fs::read_to_string(&report).unwrap(), md);

    // The plan holds the one run command, with every override and the run's output root.
    let plan = root.join("plan.txt");
    mazes(&out, &report, &["--plan", plan.to_str().unwrap()]);
    let lines: Vec<String> = std::fs::read_to_string(&plan)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    assert_eq!(lines.len(), 1);
    assert!(
        lines[0].starts_with("cargo xtask train --config "),
        "{}",
        lines[0]
    );
    assert!(
        lines[0].contains("vin-8x8-quick.toml")
            && lines[0].contains("--set model.k=2")
            && lines[0].contains("--resume"),
        "{}",
        lines[0]
    );
    let _ = std::fs::remove_dir_all(&root);
}
