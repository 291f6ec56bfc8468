//! `cargo xtask replay-reference FILE...`: replays Gymnasium reference recordings (the
//! reference set's `trajectories/*.json`, made with gymnasium 1.4.0, numpy 2.4.6 and
//! pybox2d 2.3.10, or the trimmed copies in `crates/envs/tests/fixtures/`) through our
//! environments and reports, per env id, the steps compared, the largest absolute
//! deviations of observation, state and reward, and the flag mismatches. Exits non-zero if
//! a deviation exceeds the env's tolerance (1e-9 for classic control) or a flag differs.
//! With `--json`, the last stdout line is one object keyed by env id.
//!
//! LunarLander recordings (float32 Box2D, which drifts) are replayed by
//! `xlvin_envs::lunar_lander::reference`: their lines report the per-step deviation and how
//! many leading steps stay within 1e-3 of Gymnasium's; drift is reported, not failed; a
//! recorded episode setup (terrain, initial force) that we do not redraw exactly fails.
//!
//! The replaying, the lines and the verdicts are `xlvin_envs::reference::replay_files`;
//! this command parses the arguments, shows progress and prints the table and the JSON.

use std::path::PathBuf;

use anyhow::{Context, bail};
use xlvin_envs::reference::{self, FileProgress};

/// Arguments of `replay-reference`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Recording files (Gymnasium reference trajectory JSON), any number of seeds each.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Tolerance for every env, instead of each env's own (1e-9 for classic control).
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// Also write the JSON report to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let bar = indicatif::ProgressBar::new(args.files.len() as u64).with_style(
        indicatif::ProgressStyle::with_template("replaying {pos}/{len} {wide_bar} {msg}")
            .context("progress bar template")?,
    );
    let report = reference::replay_files(&args.files, args.tolerance, |p| match p {
        FileProgress::Started(path) => bar.set_message(path.display().to_string()),
        FileProgress::Finished(_) => bar.inc(1),
    })?;
    bar.finish_and_clear();

    println!(
        "{:<16} {:>8} {:>7} {:>11} {:>11} {:>11} {:>6} {:>11}  result",
        "env", "episodes", "steps", "max_obs", "max_state", "max_reward", "flags", "max_reset"
    );
    for (id, line) in &report.classic {
        let (s, tolerance) = (&line.stats, line.tolerance);
        println!(
            "{:<16} {:>8} {:>7} {:>11.3e} {:>11.3e} {:>11.3e} {:>6} {:>11.3e}  {}",
            id,
            s.episodes,
            s.steps,
            s.max_obs_dev,
            s.max_state_dev,
            s.max_reward_dev,
            s.flag_mismatches,
            s.max_reset_obs_dev.max(s.max_reset_state_dev),
            if line.passed {
                format!("ok (tolerance {tolerance:e})")
            } else {
                format!("FAILED (tolerance {tolerance:e})")
            }
        );
        for n in &s.notes {
            println!("    {n}");
        }
    }
    for (id, r) in &report.lunar {
        println!(
            "{:<16} {:>8} {:>7} {:>11.3e} {:>11} {:>11.3e} {:>6} {:>11}  {} (steps within {:e}: min {}, mean {:.1}; endings matching {}/{})",
            id,
            r.episodes,
            r.steps,
            r.max_obs_dev,
            "-",
            r.max_reward_dev,
            "-",
            "-",
            if r.passed {
                "drift reported"
            } else {
                "FAILED: setup differs"
            },
            r.tolerance,
            r.min_steps_within_tolerance,
            r.mean_steps_within_tolerance,
            r.endings_matching,
            r.episodes,
        );
    }
    if let Some(out) = &args.out {
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        std::fs::write(out, serde_json::to_string_pretty(&report)?)
            .with_context(|| format!("writing {}", out.display()))?;
        eprintln!("wrote {}", out.display());
    }
    if args.json {
        crate::util::print_json_line(&report)?;
    }
    let failed = report.failed();
    if !failed.is_empty() {
        bail!("replay deviates beyond tolerance for {}", failed.join(", "));
    }
    Ok(())
}
