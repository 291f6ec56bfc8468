//! Helpers of the trainer's integration tests.
#![allow(dead_code)] // each test file uses some of them

use std::path::{Path, PathBuf};

use xlvin_trainer::{ExperimentConfig, RunOptions, SeedSummary, run_experiment};

/// An empty scratch directory `xlvin-<name>-<pid>` under the system's temp dir.
pub fn tmp(name: &str) -> PathBuf {
    xlvin_testkit::scratch_dir(name)
}

/// Trains the first seed of `cfg` into `out` for `iterations` iterations (checked to stop
/// unfinished), then resumes it to its end; returns the finished run's summary.
pub fn interrupted_then_resumed(
    cfg: &ExperimentConfig,
    out: &Path,
    iterations: usize,
) -> SeedSummary {
    let opts = RunOptions {
        out_dir: out.to_path_buf(),
        progress: false,
        stop_after: Some(iterations),
        ..RunOptions::default()
    };
    let interrupted = run_experiment(cfg, &opts).unwrap();
    assert!(!interrupted.runs[0].finished);
    let resumed = run_experiment(
        cfg,
        &RunOptions {
            resume: true,
            stop_after: None,
            ..opts
        },
    )
    .unwrap();
    let run = resumed.runs.into_iter().next().unwrap();
    assert!(run.finished);
    run
}
