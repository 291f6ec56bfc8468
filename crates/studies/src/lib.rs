//! The experiments built on `xlvin-trainer`'s runs: the paper's tables and this project's
//! studies, each a plan of independent, resumable run processes, reported from their run
//! directories alone; and the probes of trained agents.
//!
//! - [`paper_table`]: the paper's classic-control table (every agent on every
//!   environment under the low-data layers, strict, best and pretrained), rebuilt from
//!   run records ([`run_record`]: compact, committed beside the report); [`controls`]:
//!   XLVIN-R's executor replaced (untrained, random features, zeros, another graph family),
//!   compared with Holm–Bonferroni-corrected permutation tests.
//! - [`plan`]: a study as a plan of independent commands ([`plan::StudyPlan`]: setup
//!   commands and one command per run), run N at a time here or written out for GNU
//!   parallel or a Slurm job array.
//! - [`study`]: the CartPole-v0 protocol study, a factorial of runs.
//! - [`maze_study`]: the continual-maze experiment on the same machinery;
//!   [`atari_study`]: the Atari learning curves.
//! - [`eval_maze`]: a trained maze agent on every maze of another dataset file;
//!   [`probe`]: what a trained agent's latent values know of the true values (a ridge
//!   regression from the agent's internals to exact value iteration).
//! - `world_model` (feature `atari`): appendix G's pixel VAE beside TransE on Freeway,
//!   trained on a recorded frame dataset and measured with RAM probes.
//! - [`report_file`]: a generated report that keeps its written analysis when rebuilt.
//!
//! Design: the trainer builds agents, environments and runs and writes their records; this
//! crate only plans runs (as `cargo xtask train` command lines, so that each is a process
//! of its own that a cluster can schedule) and reads their directories back
//! (`xlvin_trainer::run_dir`). A report therefore never depends on the process that ran
//! the runs, and a killed study resumes by running its plan again.

#![deny(missing_docs)]

pub mod atari_study;
pub mod controls;
pub mod eval_maze;
pub mod maze_study;
pub mod paper_table;
pub mod plan;
pub mod probe;
pub mod report_file;
pub mod run_record;
pub mod study;
#[cfg(feature = "atari")]
pub mod world_model;
