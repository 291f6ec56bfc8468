//! `cargo xtask replay-reference FILE...`: replays Gymnasium reference recordings
//! (`/work/shared/refs/trajectories/*.json` or the trimmed copies in
//! `crates/envs/tests/fixtures/`) through our environments and reports, per env id, the
//! steps compared, the largest absolute deviations of observation, state and reward, and
//! the flag mismatches. Exits non-zero if a deviation exceeds the env's tolerance (1e-9
//! for classic control) or a flag differs. With `--json`, the last stdout line is one
//! object keyed by env id.
//!
//! LunarLander recordings (float32 Box2D, which drifts) are replayed by
//! `xlvin_envs::lunar_lander::reference`: their lines report the per-step deviation and how
//! many leading steps stay within 1e-3 of Gymnasium's; drift is reported, not failed; a
//! recorded episode setup (terrain, initial force) that we do not redraw exactly fails.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{Context, bail};
use serde::Serialize;
use xlvin_envs::lunar_lander::reference as lunar_reference;
use xlvin_envs::reference::{self, ReplayStats};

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

/// One env's line of the report.
#[derive(Debug, Serialize)]
struct EnvReport {
    episodes: usize,
    steps: usize,
    max_obs_dev: f64,
    max_state_dev: f64,
    max_reward_dev: f64,
    flag_mismatches: usize,
    max_reset_obs_dev: f64,
    max_reset_state_dev: f64,
    tolerance: f64,
    passed: bool,
    notes: Vec<String>,
}

/// A LunarLander file's line of the report.
#[derive(Debug, Serialize)]
struct LunarReport {
    episodes: usize,
    steps: usize,
    max_obs_dev: f64,
    max_reward_dev: f64,
    tolerance: f64,
    min_steps_within_tolerance: usize,
    mean_steps_within_tolerance: f64,
    setups_matching: usize,
    endings_matching: usize,
    passed: bool,
}

/// Just the env id of a recording, to pick the replayer.
#[derive(Debug, serde::Deserialize)]
struct Probe {
    env_id: String,
}

fn env_id_of(path: &std::path::Path) -> anyhow::Result<String> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let probe: Probe = serde_json::from_str(&text).with_context(|| {
        format!(
            "{} is not a reference recording (no env_id)",
            path.display()
        )
    })?;
    Ok(probe.env_id)
}

fn replay_lunar(
    path: &std::path::Path,
    tolerance: Option<f64>,
) -> anyhow::Result<(String, LunarReport)> {
    let tolerance = tolerance.unwrap_or(lunar_reference::DEFAULT_TOLERANCE);
    let r = lunar_reference::replay_file_with_tolerance(path, tolerance)
        .with_context(|| format!("replaying {}", path.display()))?;
    let steps = r.episodes.iter().map(|e| e.replayed_steps).sum();
    let max_of = |f: fn(&lunar_reference::EpisodeReport) -> &Vec<f64>| {
        r.episodes
            .iter()
            .flat_map(|e| f(e).iter().copied())
            .fold(0.0_f64, f64::max)
    };
    let id = if r.continuous {
        format!("{}-continuous", r.env_id)
    } else {
        r.env_id.clone()
    };
    let report = LunarReport {
        episodes: r.summary.episodes,
        steps,
        max_obs_dev: max_of(|e| &e.obs_max_abs_dev),
        max_reward_dev: max_of(|e| &e.reward_abs_dev),
        tolerance,
        min_steps_within_tolerance: r.summary.min_steps_within_tolerance,
        mean_steps_within_tolerance: r.summary.mean_steps_within_tolerance,
        setups_matching: r.summary.setups_matching,
        endings_matching: r.summary.endings_matching,
        passed: r.summary.setups_matching == r.summary.episodes,
    };
    Ok((id, report))
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut per_env: BTreeMap<String, ReplayStats> = BTreeMap::new();
    let mut lunar: BTreeMap<String, LunarReport> = BTreeMap::new();
    let bar = indicatif::ProgressBar::new(args.files.len() as u64).with_style(
        indicatif::ProgressStyle::with_template("replaying {pos}/{len} {wide_bar} {msg}")
            .context("progress bar template")?,
    );
    for path in &args.files {
        bar.set_message(path.display().to_string());
        if env_id_of(path)?.starts_with("LunarLander") {
            let (id, r) = replay_lunar(path, args.tolerance)?;
            lunar.insert(id, r);
            bar.inc(1);
            continue;
        }
        let file = reference::load(path)?;
        let stats =
            reference::replay(&file).with_context(|| format!("replaying {}", path.display()))?;
        per_env.entry(file.env_id).or_default().merge(&stats);
        bar.inc(1);
    }
    bar.finish_and_clear();

    let mut report: BTreeMap<String, serde_json::Value> = BTreeMap::new();
    let mut failed = Vec::new();
    println!(
        "{:<16} {:>8} {:>7} {:>11} {:>11} {:>11} {:>6} {:>11}  result",
        "env", "episodes", "steps", "max_obs", "max_state", "max_reward", "flags", "max_reset"
    );
    for (id, s) in &per_env {
        let tolerance = match args.tolerance.or_else(|| reference::tolerance(id)) {
            Some(t) => t,
            None => bail!("no replay tolerance known for env id {id:?}; pass --tolerance"),
        };
        let passed = s.passes(tolerance);
        if !passed {
            failed.push(id.clone());
        }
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
            if passed {
                format!("ok (tolerance {tolerance:e})")
            } else {
                format!("FAILED (tolerance {tolerance:e})")
            }
        );
        for n in &s.notes {
            println!("    {n}");
        }
        let line = EnvReport {
            episodes: s.episodes,
            steps: s.steps,
            max_obs_dev: s.max_obs_dev,
            max_state_dev: s.max_state_dev,
            max_reward_dev: s.max_reward_dev,
            flag_mismatches: s.flag_mismatches,
            max_reset_obs_dev: s.max_reset_obs_dev,
            max_reset_state_dev: s.max_reset_state_dev,
            tolerance,
            passed,
            notes: s.notes.clone(),
        };
        report.insert(id.clone(), serde_json::to_value(line)?);
    }
    for (id, r) in lunar {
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
        if !r.passed {
            failed.push(id.clone());
        }
        report.insert(id, serde_json::to_value(r)?);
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
    if !failed.is_empty() {
        bail!("replay deviates beyond tolerance for {}", failed.join(", "));
    }
    Ok(())
}
