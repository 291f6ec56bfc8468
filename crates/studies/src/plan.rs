//! Plans of many independent runs: [`PlanCommand`] (one `cargo xtask` command and what
//! marks it done), [`StudyPlan`] (setup commands and one command per run), run here N at a
//! time ([`StudyPlan::execute`], [`run_commands`]) or written out for GNU parallel or a
//! Slurm job array ([`StudyPlan::write`]). Every study of this crate makes one.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::Context;
use serde::{Deserialize, Serialize};
use xlvin_trainer::config::{ConfigDir, ExperimentConfig};
use xlvin_trainer::run_dir;

/// One command of a plan: its arguments after `cargo xtask`, and the file whose presence
/// means it is done (`None`: the command itself decides, as `train --resume` does).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlanCommand {
    /// Arguments of `cargo xtask`.
    pub args: Vec<String>,
    /// Skip the command when this file exists.
    pub done_when: Option<PathBuf>,
    /// The run directory (runs only).
    pub run_dir: Option<PathBuf>,
}

fn quote(arg: &str) -> String {
    if !arg.is_empty()
        && arg
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=,:+".contains(c))
    {
        arg.to_string()
    } else {
        format!("'{}'", arg.replace('\'', "'\\''"))
    }
}

impl PlanCommand {
    /// `pretrain-executor --config CONFIG --out DIR`, done once `DIR` holds a processor.
    pub fn pretrain_executor(dir: &Path, config: &Path) -> Self {
        Self {
            args: vec![
                "pretrain-executor".into(),
                "--config".into(),
                config.display().to_string(),
                "--out".into(),
                dir.display().to_string(),
            ],
            done_when: Some(
                dir.join(xlvin_executor::io::PROCESSOR_DIR)
                    .join(xlvin_executor::io::PROCESSOR_FILE),
            ),
            run_dir: None,
        }
    }

    /// One resumable run: `train --config L... --set S... --seed SEED --out OUT --resume
    /// --quiet --json`, whose run directory is `<out>/<name>/seed-<seed>` (skipped once its
    /// summary says finished).
    pub fn train(
        layers: &[PathBuf],
        sets: impl IntoIterator<Item = String>,
        seed: u64,
        out: &Path,
        name: &str,
    ) -> Self {
        let mut args = vec!["train".to_string()];
        for layer in layers {
            args.push("--config".into());
            args.push(layer.display().to_string());
        }
        for s in sets {
            args.push("--set".into());
            args.push(s);
        }
        args.extend([
            "--seed".to_string(),
            seed.to_string(),
            "--out".to_string(),
            out.display().to_string(),
            "--resume".to_string(),
            "--quiet".to_string(),
            "--json".to_string(),
        ]);
        Self {
            args,
            done_when: None,
            run_dir: Some(run_dir::seed_dir(&out.join(name), seed)),
        }
    }

    /// The shell line: `cargo xtask ARGS`, guarded by `test -e DONE ||` when it has one.
    pub fn shell(&self) -> String {
        let cmd: Vec<String> = std::iter::once("cargo xtask".to_string())
            .chain(self.args.iter().map(|a| quote(a)))
            .collect();
        match &self.done_when {
            Some(done) => format!(
                "test -e {} || {}",
                quote(&done.display().to_string()),
                cmd.join(" ")
            ),
            None => cmd.join(" "),
        }
    }
}

/// The `--set` overrides that point a run at the executor in `dir`, pretrained with the
/// config `config` (`model.executor_dir`, `model.executor_config`).
pub fn executor_sets(dir: &Path, config: &Path) -> [String; 2] {
    [
        format!("model.executor_dir=\"{}\"", dir.display()),
        format!("model.executor_config=\"{}\"", config.display()),
    ]
}

/// The executor a config names (`model.executor_dir`, `model.executor_config`), resolved
/// against `configs`; `None` unless it names both.
pub fn named_executor(cfg: &ExperimentConfig, configs: &ConfigDir) -> Option<(PathBuf, PathBuf)> {
    let get = |k: &str| cfg.model.get(k).and_then(|v| v.as_str()).map(PathBuf::from);
    Some((
        configs.resolve(&get("executor_dir")?),
        configs.resolve(&get("executor_config")?),
    ))
}

/// Everything a many-run experiment runs: setup commands (run once, in order) and the
/// runs, one per (cell, seed); the cells are the protocol study's
/// ([`crate::study::Cell`]), the maze experiment's ([`crate::maze_study`]) or the Atari
/// experiment's ([`crate::atari_study`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyPlan<C> {
    /// Pretrainings the runs share.
    pub setup: Vec<PlanCommand>,
    /// One command per (cell, seed), seed-major (every cell's first seed first).
    pub runs: Vec<(C, u64, PlanCommand)>,
}

impl<C> StudyPlan<C> {
    /// The setup script: one guarded command per line, to run in order before the runs.
    pub fn setup_script(&self) -> String {
        let mut out =
            String::from("#!/bin/sh\n# Setup of the plan: run once, before the runs.\nset -e\n");
        for c in &self.setup {
            out.push_str(&c.shell());
            out.push('\n');
        }
        out
    }

    /// The runs: one independent command per line (for `parallel -j N < FILE` or as the
    /// lines of a Slurm job array).
    pub fn runs_file(&self) -> String {
        self.runs.iter().map(|(_, _, c)| c.shell() + "\n").collect()
    }
}

/// The result of running one command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobOutcome {
    /// The shell form of the command.
    pub command: String,
    /// Skipped because it was done already.
    pub skipped: bool,
    /// Exit status (0 ok).
    pub status: Option<i32>,
    /// Wall seconds.
    pub seconds: f64,
    /// The last lines of its stderr when it failed.
    pub error_tail: Option<String>,
}

/// A run whose `summary.json` says it finished: nothing left to do.
fn run_finished(dir: &Path) -> bool {
    run_dir::read_summary(dir).is_ok_and(|s| s.finished)
}

/// Runs `commands` through the binary `exe` (the `cargo xtask` binary itself), `jobs` at a
/// time, each with its own process; done commands are skipped. `progress` is called after
/// each command with (done, total, outcome).
pub fn run_commands(
    exe: &Path,
    commands: &[PlanCommand],
    jobs: usize,
    mut progress: impl FnMut(usize, usize, &JobOutcome),
) -> anyhow::Result<Vec<JobOutcome>> {
    use std::sync::mpsc;
    let total = commands.len();
    let mut outcomes: Vec<Option<JobOutcome>> = vec![None; total];
    let (tx, rx) = mpsc::channel::<(usize, JobOutcome)>();
    let mut next = 0usize;
    let mut running = 0usize;
    let mut done = 0usize;
    let jobs = jobs.max(1);
    while done < total {
        while running < jobs && next < total {
            let i = next;
            next += 1;
            let cmd = commands[i].clone();
            let skip = cmd.done_when.as_ref().is_some_and(|p| p.exists())
                || cmd.run_dir.as_ref().is_some_and(|d| run_finished(d));
            if skip {
                let o = JobOutcome {
                    command: cmd.shell(),
                    skipped: true,
                    status: Some(0),
                    seconds: 0.0,
                    error_tail: None,
                };
                done += 1;
                progress(done, total, &o);
                outcomes[i] = Some(o);
                continue;
            }
            running += 1;
            let tx = tx.clone();
            let exe = exe.to_path_buf();
            std::thread::spawn(move || {
                let t0 = std::time::Instant::now();
                let out = Command::new(&exe)
                    .args(&cmd.args)
                    .stdin(Stdio::null())
                    .stdout(Stdio::piped())
                    .stderr(Stdio::piped())
                    .output();
                let (status, tail) = match out {
                    Ok(o) => {
                        let err = String::from_utf8_lossy(&o.stderr);
                        let lines: Vec<&str> = err.lines().collect();
                        let tail = lines[lines.len().saturating_sub(12)..].join("\n");
                        (o.status.code(), (!o.status.success()).then_some(tail))
                    }
                    Err(e) => (
                        None,
                        Some(format!("could not start {}: {e}", exe.display())),
                    ),
                };
                let _ = tx.send((
                    i,
                    JobOutcome {
                        command: cmd.shell(),
                        skipped: false,
                        status,
                        seconds: t0.elapsed().as_secs_f64(),
                        error_tail: tail,
                    },
                ));
            });
        }
        if running == 0 {
            continue;
        }
        let (i, o) = rx.recv().context("a job thread vanished")?;
        running -= 1;
        done += 1;
        progress(done, total, &o);
        outcomes[i] = Some(o);
    }
    Ok(outcomes.into_iter().flatten().collect())
}

impl<C> StudyPlan<C> {
    /// Writes the plan for a scheduler: the runs to `file` ([`Self::runs_file`]) and the setup
    /// to `<file>.setup.sh` ([`Self::setup_script`]); returns the setup script's path. The
    /// error names the path that cannot be written.
    pub fn write(&self, file: &Path) -> anyhow::Result<PathBuf> {
        let setup = PathBuf::from(format!("{}.setup.sh", file.display()));
        for (path, text) in [(file, self.runs_file()), (&setup, self.setup_script())] {
            std::fs::write(path, text)
                .with_context(|| format!("--plan: cannot write {}", path.display()))?;
        }
        Ok(setup)
    }

    /// Runs the plan here through the binary `exe` (the `cargo xtask` binary): its setup
    /// commands, then its runs, `jobs` at a time ([`run_commands`]; done ones are skipped).
    /// `progress` is called after each command with its phase (`"setup"` or `"run"`),
    /// (done, total) and its outcome. A failed setup command is an error (no run starts);
    /// failed runs are counted in the outcome, the others still run.
    pub fn execute(
        &self,
        exe: &Path,
        jobs: usize,
        mut progress: impl FnMut(&'static str, usize, usize, &JobOutcome),
    ) -> anyhow::Result<PlanOutcome> {
        let t0 = std::time::Instant::now();
        // The pretrainings are independent processes with their own output directories.
        let setup = run_commands(exe, &self.setup, jobs, |d, t, o| progress("setup", d, t, o))?;
        if let Some(bad) = setup.iter().find(|o| o.status != Some(0)) {
            anyhow::bail!("setup failed: {}", bad.command);
        }
        let cmds: Vec<PlanCommand> = self.runs.iter().map(|(_, _, c)| c.clone()).collect();
        let runs = run_commands(exe, &cmds, jobs, |d, t, o| progress("run", d, t, o))?;
        Ok(PlanOutcome {
            runs,
            seconds: t0.elapsed().as_secs_f64(),
        })
    }
}

/// What [`StudyPlan::execute`] did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanOutcome {
    /// One outcome per run, in the plan's order.
    pub runs: Vec<JobOutcome>,
    /// Wall seconds of the setup and the runs.
    pub seconds: f64,
}

impl PlanOutcome {
    /// Runs done before (skipped).
    pub fn skipped(&self) -> usize {
        self.runs.iter().filter(|o| o.skipped).count()
    }

    /// Runs that failed.
    pub fn failed(&self) -> usize {
        self.runs.iter().filter(|o| o.status != Some(0)).count()
    }
}
