//! `cargo xtask lunar-heuristic [--episodes N] [--continuous] [--seed S] [--out DIR]
//! [--render FILE.svg] [--json]`: runs Gymnasium's LunarLander heuristic controller on
//! seeds `S .. S+N` (each episode until it terminates or hits the 1000-step limit) and
//! reports the mean, standard deviation (ddof 0), minimum and the fraction of returns of
//! at least 200. Gymnasium 1.4.0 scores (seeds 0..99) mean 252.8 / std 78.5 / 91% ≥ 200
//! discrete and 280.3 / 48.4 / 99% continuous (`lunarlander_heuristic.json` of the Gymnasium
//! reference set, gymnasium 1.4.0 with pybox2d 2.3.10; trimmed copy in
//! `crates/envs/tests/fixtures/lunar_heuristic.json`).
//!
//! With `--out DIR` it writes `DIR/lunar_heuristic.json` (the summary and every episode)
//! and `DIR/lunar_heuristic_returns.svg` (returns per seed, with the 200 line); with
//! `--render FILE.svg` a picture of the last state of the first episode. With `--json`
//! the last stdout line is `{"episodes", "mean", "std", "min", "frac_ge_200"}`. The run,
//! its report and the chart are `xlvin_envs::lunar_lander::heuristic`'s; this command
//! parses the arguments, shows progress, prints and writes the files.

use std::path::{Path, PathBuf};

use anyhow::Context;
use xlvin_envs::lunar_lander::heuristic::{self, HeuristicReport};
use xlvin_envs::lunar_lander::render::render_svg;
use xlvin_envs::lunar_lander::{LunarLander, LunarLanderConfig};

/// Arguments of `lunar-heuristic`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Number of episodes (seeds `seed .. seed + episodes`).
    #[arg(long, default_value_t = 100)]
    pub episodes: usize,
    /// Use the continuous action space (`LunarLander-v3`, `continuous=True`).
    #[arg(long)]
    pub continuous: bool,
    /// First seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Directory for the JSON results and the SVG plot of the returns.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write an SVG picture of the first episode's last state to this file.
    #[arg(long)]
    pub render: Option<PathBuf>,
    /// Print one JSON object as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.episodes > 0, "--episodes must be at least 1");
    let config = if args.continuous {
        LunarLanderConfig::continuous()
    } else {
        LunarLanderConfig::default()
    };
    let bar = indicatif::ProgressBar::new(args.episodes as u64).with_style(
        indicatif::ProgressStyle::with_template("lunar heuristic {pos}/{len} {wide_bar} {msg}")
            .context("progress bar template")?,
    );
    let start = std::time::Instant::now();
    let results = heuristic::evaluate(config, args.seed, args.episodes, |r| {
        bar.set_message(format!("seed {} return {:.1}", r.seed, r.episode_return));
        bar.inc(1);
    })
    .context("running the heuristic")?;
    bar.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();

    let report =
        HeuristicReport::new(args.continuous, args.seed, results).context("no episodes")?;
    let (stats, steps, kind) = (report.stats, report.steps(), report.kind());
    println!(
        "LunarLander-v3 ({kind}) heuristic, seeds {}..{}: mean {:.2}, std {:.2}, min {:.2}, \
         {:.0}% >= 200; mean length {:.1} ({steps} steps in {elapsed:.2} s, {:.0} steps/s)",
        args.seed,
        args.seed + args.episodes as u64 - 1,
        stats.mean,
        stats.std,
        stats.min,
        100.0 * stats.frac_ge_200,
        report.mean_length,
        steps as f64 / elapsed.max(1e-9),
    );

    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let path = dir.join("lunar_heuristic.json");
        std::fs::write(&path, serde_json::to_string_pretty(&report)?)
            .with_context(|| format!("writing {}", path.display()))?;
        let plot = dir.join("lunar_heuristic_returns.svg");
        std::fs::write(&plot, report.returns_svg())
            .with_context(|| format!("writing {}", plot.display()))?;
        eprintln!("wrote {} and {}", path.display(), plot.display());
    }

    if let Some(path) = &args.render {
        render_first_episode(config, args.seed, path)?;
        eprintln!("wrote {}", path.display());
    }

    if args.json {
        crate::util::print_json_line(&stats)?;
    }
    Ok(())
}

/// Replays the first episode and writes an SVG of its last state.
fn render_first_episode(config: LunarLanderConfig, seed: u64, path: &Path) -> anyhow::Result<()> {
    let mut env = LunarLander::new(config).context("building LunarLander")?;
    heuristic::run_episode(&mut env, seed).context("running the heuristic")?;
    let svg = render_svg(&env).context("rendering")?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, svg).with_context(|| format!("writing {}", path.display()))
}
