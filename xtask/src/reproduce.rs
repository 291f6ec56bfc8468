//! `cargo xtask reproduce classic-control`: the paper's classic-control table.
//!
//! For every environment (CartPole-v0, Acrobot-v1, MountainCar-v0) and agent (PPO, PPO
//! with XLVIN's encoder, XLVIN-R, XLVIN-CP) it runs `configs/<agent>-<env>-lowdata.toml`
//! for its seeds (5), exactly as `cargo xtask train --agent A --env E` would, and writes a
//! markdown report (default `docs/results.md`) with the final policies' greedy evaluation
//! (mean ± std over seeds of the 100-episode means, and over all episodes) beside the
//! paper's numbers, the environment transitions each method used, and one learning-curve
//! plot per environment (`docs/results/<env>.svg`). Finished seeds are reused (runs resume
//! from their checkpoints; `--fresh` starts over), so an interrupted reproduction continues.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::Serialize;
use serde_json::Value;
use xlvin_trainer::experiment::ExperimentSummary;
use xlvin_trainer::{AgentKind, ExperimentConfig, RunOptions, parse_seeds, run_experiment};

use crate::util::{print_json_line, workspace_root};

/// Which table to reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Table {
    /// CartPole-v0 (10 trajectories), Acrobot-v1 and MountainCar-v0 (100 each).
    ClassicControl,
}

/// Arguments of `cargo xtask reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The table.
    #[arg(value_enum)]
    pub table: Table,
    /// Environments (comma-separated Gymnasium ids); default all three.
    #[arg(long, value_delimiter = ',')]
    pub envs: Option<Vec<String>>,
    /// Agents (comma-separated); default ppo, ppo-latent, xlvin-r, xlvin-cp.
    #[arg(long, value_delimiter = ',')]
    pub agents: Option<Vec<String>>,
    /// Seeds (`0..5`, `0,1,2`); default the configs' (0..5).
    #[arg(long)]
    pub seeds: Option<String>,
    /// Root directory of the runs.
    #[arg(long, default_value = "runs")]
    pub out: PathBuf,
    /// The report to write.
    #[arg(long, default_value = "docs/results.md")]
    pub report: PathBuf,
    /// Override a config value in every experiment (repeatable), e.g. `--set eval.episodes=20`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Delete existing runs instead of reusing finished seeds.
    #[arg(long)]
    pub fresh: bool,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
    /// Print one JSON object as the last line of stdout.
    #[arg(long)]
    pub json: bool,
}

/// A named curve of `(env steps, return)` points.
type Series = (String, Vec<(f64, f64)>);

/// Everything from this line on in an existing report is kept when it is regenerated.
const ANALYSIS_MARKER: &str = "<!-- analysis: kept when the report is regenerated -->";

const ENVS: [&str; 3] = ["CartPole-v0", "Acrobot-v1", "MountainCar-v0"];
const AGENTS: [AgentKind; 4] = [
    AgentKind::Ppo,
    AgentKind::PpoLatent,
    AgentKind::XlvinR,
    AgentKind::XlvinCp,
];

/// The paper's numbers (seed Table 1; only the CartPole-v0 row is confirmed by the text).
fn paper(env: &str, agent: AgentKind) -> Option<&'static str> {
    match (env, agent) {
        ("CartPole-v0", AgentKind::Ppo) => Some("104.6 ± 48.5"),
        ("CartPole-v0", AgentKind::XlvinR) => Some("199.2 ± 1.6"),
        ("CartPole-v0", AgentKind::XlvinCp) => Some("195.2 ± 5.0"),
        _ => None,
    }
}

#[derive(Debug, Serialize)]
struct Row {
    env: String,
    agent: String,
    seeds: Vec<u64>,
    seed_mean: f64,
    seed_std: f64,
    eval_mean: f64,
    eval_std: f64,
    eval_episodes: usize,
    env_steps_per_seed: f64,
    transe_pretrain_steps_per_seed: f64,
    wall_s: f64,
    paper: Option<&'static str>,
}

/// Runs `cargo xtask reproduce`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let Table::ClassicControl = args.table;
    let envs: Vec<String> = args
        .envs
        .clone()
        .unwrap_or_else(|| ENVS.iter().map(|s| s.to_string()).collect());
    let agents: Vec<AgentKind> = match &args.agents {
        Some(a) => a.iter().map(|s| s.parse()).collect::<Result<_, _>>()?,
        None => AGENTS.to_vec(),
    };
    let mut overrides = args.set.clone();
    if let Some(s) = &args.seeds {
        overrides.push(format!("seeds={:?}", parse_seeds(s)?));
    }
    let opts = RunOptions {
        out_dir: args.out.clone(),
        resume: !args.fresh,
        overwrite: args.fresh,
        progress: !args.quiet,
        stop_after: None,
    };
    let mut rows = Vec::new();
    let mut curves: Vec<(String, Vec<Series>)> = Vec::new();
    for env in &envs {
        let mut env_curves = Vec::new();
        for &agent in &agents {
            let file = workspace_root().join(format!(
                "configs/{}-{}-lowdata.toml",
                agent.as_str(),
                env.to_ascii_lowercase()
            ));
            if !file.exists() {
                anyhow::bail!("no config {} for {agent} on {env}", file.display());
            }
            let cfg = ExperimentConfig::load(&file, &overrides)?;
            eprintln!("reproduce: {agent} on {env}, seeds {:?}", cfg.seeds);
            let summary =
                run_experiment(&cfg, &opts).with_context(|| format!("{agent} on {env}"))?;
            let root = opts.out_dir.join(cfg.run_name());
            env_curves.push((agent.as_str().to_string(), pooled_curve(&root, &cfg.seeds)?));
            rows.push(row(env, agent, &summary, &root, &cfg.seeds)?);
        }
        curves.push((env.clone(), env_curves));
    }
    let report = if args.report.is_absolute() {
        args.report.clone()
    } else {
        workspace_root().join(&args.report)
    };
    let plot_dir = report.with_file_name("results");
    std::fs::create_dir_all(&plot_dir)?;
    let mut plots = Vec::new();
    for (env, series) in &curves {
        let file = plot_dir.join(format!("{}.svg", env.to_ascii_lowercase()));
        xlvin_trainer::plot::plot_comparison(
            &file,
            &format!("{env}: training episode returns"),
            series,
        )?;
        plots.push((env.clone(), file));
    }
    // Hand-written analysis below the marker survives regeneration.
    let kept = std::fs::read_to_string(&report)
        .ok()
        .and_then(|old| old.find(ANALYSIS_MARKER).map(|i| old[i..].to_string()))
        .unwrap_or_else(|| format!("{ANALYSIS_MARKER}\n"));
    let text = markdown(&rows, &plots, &report, &args) + "\n" + &kept;
    std::fs::write(&report, text).with_context(|| format!("writing {}", report.display()))?;
    eprintln!("reproduce: wrote {}", report.display());
    if args.json {
        print_json_line(
            &serde_json::json!({ "report": report.display().to_string(), "rows": rows }),
        )?;
    }
    Ok(())
}

fn row(
    env: &str,
    agent: AgentKind,
    s: &ExperimentSummary,
    root: &Path,
    seeds: &[u64],
) -> anyhow::Result<Row> {
    let mut pretrain = 0.0;
    for seed in seeds {
        let p = root.join(format!("seed-{seed}")).join("model.json");
        if let Ok(text) = std::fs::read_to_string(&p) {
            let v: Value = serde_json::from_str(&text)?;
            pretrain += v["transe_pretrain_env_steps"].as_f64().unwrap_or(0.0);
        }
    }
    let n = seeds.len().max(1) as f64;
    Ok(Row {
        env: env.to_string(),
        agent: agent.as_str().to_string(),
        seeds: s.seeds.clone(),
        seed_mean: s.seed_mean,
        seed_std: s.seed_std,
        eval_mean: s.eval_mean,
        eval_std: s.eval_std,
        eval_episodes: s.eval_episodes,
        env_steps_per_seed: s.env_steps as f64 / n,
        transe_pretrain_steps_per_seed: pretrain / n,
        wall_s: s.wall_s,
        paper: paper(env, agent),
    })
}

/// Every seed's training episodes `(env steps, return)`, pooled and sorted by steps.
fn pooled_curve(root: &Path, seeds: &[u64]) -> anyhow::Result<Vec<(f64, f64)>> {
    let mut pts = Vec::new();
    for seed in seeds {
        let p = root.join(format!("seed-{seed}")).join("episodes.jsonl");
        let Ok(text) = std::fs::read_to_string(&p) else {
            continue;
        };
        for line in text.lines() {
            let v: Value = serde_json::from_str(line)?;
            if let (Some(x), Some(y)) = (v["env_steps"].as_f64(), v["return"].as_f64()) {
                pts.push((x, y));
            }
        }
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(xlvin_trainer::plot::moving_average(
        &pts,
        20 * seeds.len().max(1),
    ))
}

fn markdown(rows: &[Row], plots: &[(String, PathBuf)], report: &Path, args: &Args) -> String {
    let mut out = String::new();
    let mut cmd = String::from("cargo xtask reproduce classic-control");
    if let Some(e) = &args.envs {
        let _ = write!(cmd, " --envs {}", e.join(","));
    }
    if let Some(a) = &args.agents {
        let _ = write!(cmd, " --agents {}", a.join(","));
    }
    if let Some(s) = &args.seeds {
        let _ = write!(cmd, " --seeds {s}");
    }
    for s in &args.set {
        let _ = write!(cmd, " --set {s}");
    }
    let _ = writeln!(out, "# Results: the paper's classic-control table\n");
    let _ = writeln!(
        out,
        "Generated by `{cmd}` (configs `configs/<agent>-<env>-lowdata.toml`). Scores are the\n\
         **final** policy's greedy return: mean ± std over seeds of each seed's mean over its\n\
         evaluation episodes (the paper's convention), and mean ± std over all episodes.\n\
         \"env steps\" are the environment transitions each run used for training (per\n\
         seed), TransE pretraining included (its share in parentheses).\n"
    );
    let _ = writeln!(
        out,
        "| env | agent | seeds | final greedy return (over seeds) | over all episodes | env steps / seed | paper |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|");
    for r in rows {
        let steps = r.env_steps_per_seed + r.transe_pretrain_steps_per_seed;
        let steps = if r.transe_pretrain_steps_per_seed > 0.0 {
            format!("{steps:.0} ({:.0})", r.transe_pretrain_steps_per_seed)
        } else {
            format!("{steps:.0}")
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {:.1} ± {:.1} | {:.1} ± {:.1} ({} ep.) | {} | {} |",
            r.env,
            r.agent,
            r.seeds.len(),
            r.seed_mean,
            r.seed_std,
            r.eval_mean,
            r.eval_std,
            r.eval_episodes,
            steps,
            r.paper.unwrap_or("-")
        );
    }
    let _ = writeln!(out, "\n## Learning curves\n");
    for (env, file) in plots {
        let rel = file
            .strip_prefix(report.parent().unwrap_or(Path::new(".")))
            .unwrap_or(file);
        let _ = writeln!(out, "![{env}]({})\n", rel.display());
    }
    out
}
