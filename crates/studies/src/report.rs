//! The paper's classic-control table: every agent on every environment under the
//! low-data layers, reported beside the paper's numbers.
//!
//! [`reproduce_classic_control`] runs (or, for finished seeds, reuses) each experiment
//! exactly as `cargo xtask train --agent A --env E` would, then rebuilds the report from
//! the run directories: the final policies' greedy evaluation (mean ± std over seeds of
//! the 100-episode means, and over all episodes), the environment transitions each method
//! used (TransE pretraining included) and one learning-curve plot per environment.
//! Everything from [`crate::report_file::ANALYSIS_MARKER`] on in an existing report (the written analysis) is
//! kept when it is regenerated.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::Serialize;

use xlvin_trainer::config::{AgentKind, ConfigDir, ExperimentConfig, Override};
use xlvin_trainer::experiment::{ExperimentSummary, Pooled, run_experiment};
use xlvin_trainer::plot::{CurvePoint, STEPS, plot_comparison};
use xlvin_trainer::run::RunOptions;
use xlvin_trainer::run_dir;

use crate::report_file::write_keeping_analysis;

/// A named learning curve.
type Series = (String, Vec<CurvePoint>);

/// The environments of the table.
pub const CLASSIC_CONTROL_ENVS: [&str; 4] = [
    "CartPole-v0",
    "Acrobot-v1",
    "MountainCar-v0",
    "LunarLander-v3",
];

/// The agents of the table.
pub const CLASSIC_CONTROL_AGENTS: [AgentKind; 5] = [
    AgentKind::Ppo,
    AgentKind::PpoLatent,
    AgentKind::XlvinR,
    AgentKind::XlvinCp,
    AgentKind::Atreec,
];

/// The paper's number for `agent` on `env` (seed Table 1; only the CartPole-v0 row is
/// confirmed by the text).
pub fn paper_score(env: &str, agent: AgentKind) -> Option<&'static str> {
    match (env, agent) {
        ("CartPole-v0", AgentKind::Ppo) => Some("104.6 ± 48.5"),
        ("CartPole-v0", AgentKind::XlvinR) => Some("199.2 ± 1.6"),
        ("CartPole-v0", AgentKind::XlvinCp) => Some("195.2 ± 5.0"),
        _ => None,
    }
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Environment id.
    pub env: String,
    /// Agent name.
    pub agent: String,
    /// Seeds run.
    pub seeds: Vec<u64>,
    /// Mean over seeds of each seed's greedy mean.
    pub seed_mean: f64,
    /// Std over seeds of those means.
    pub seed_std: f64,
    /// Greedy mean over all evaluation episodes.
    pub eval_mean: f64,
    /// Std over all those episodes.
    pub eval_std: f64,
    /// Evaluation episodes in all.
    pub eval_episodes: usize,
    /// PPO's environment transitions per seed.
    pub env_steps_per_seed: f64,
    /// Pretraining's environment transitions per seed (per-seed TransE pretraining and the
    /// shared transition-model pretraining).
    pub transe_pretrain_steps_per_seed: f64,
    /// Training seconds, all seeds.
    pub wall_s: f64,
    /// The best per-update greedy evaluation of every seed (runs with `eval.every > 0`).
    pub best: Option<Pooled>,
    /// The best update's weights of every seed re-evaluated on fresh seeds.
    pub best_reevaluated: Option<Pooled>,
    /// The paper's number.
    pub paper: Option<&'static str>,
}

impl Row {
    /// The row of an experiment whose runs live under `root`.
    pub fn from_runs(
        env: &str,
        agent: AgentKind,
        s: &ExperimentSummary,
        root: &Path,
    ) -> anyhow::Result<Self> {
        let mut pretrain = 0.0;
        for seed in &s.seeds {
            let info = run_dir::read_model_info(&run_dir::seed_dir(root, *seed))?;
            pretrain += info.pretrain_env_steps() as f64;
        }
        let n = s.seeds.len().max(1) as f64;
        Ok(Self {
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
            best: s.best,
            best_reevaluated: s.best_reevaluated,
            paper: paper_score(env, agent),
        })
    }
}

/// What to reproduce and where.
#[derive(Debug, Clone)]
pub struct ReproduceOptions {
    /// Environments (default [`CLASSIC_CONTROL_ENVS`]).
    pub envs: Vec<String>,
    /// Agents (default [`CLASSIC_CONTROL_AGENTS`]).
    pub agents: Vec<AgentKind>,
    /// Seeds of every experiment (default: each config's).
    pub seeds: Option<Vec<u64>>,
    /// Overrides applied to every experiment.
    pub overrides: Vec<Override>,
    /// The markdown report to write (its plots go to the directory beside it named after
    /// its stem: `docs/results.md` -> `docs/results/`).
    pub report: PathBuf,
    /// The command line that regenerates the report, quoted in it.
    pub command: String,
    /// How the runs treat their directories.
    pub run: RunOptions,
    /// Train nothing: report the experiments whose seeds have all finished, and name the
    /// others in the report.
    pub report_only: bool,
}

/// The report written.
#[derive(Debug, Clone, Serialize)]
pub struct ClassicControlReport {
    /// The markdown file.
    pub report: PathBuf,
    /// Its rows.
    pub rows: Vec<Row>,
}

/// The low-data layers of `agent` on `env` (an error naming the missing file otherwise).
pub fn lowdata_layers(
    configs: &ConfigDir,
    agent: AgentKind,
    env: &str,
) -> anyhow::Result<Vec<PathBuf>> {
    let env_layer = configs.lowdata(env).with_context(|| {
        format!(
            "no low-data config for {env}: expected {}",
            configs
                .path()
                .join(format!("lowdata/{}.toml", env.to_ascii_lowercase()))
                .display()
        )
    })?;
    Ok(std::iter::once(env_layer)
        .chain(configs.agent(agent))
        .collect())
}

/// Where the plots of `report` go: the directory beside it named after its stem
/// (`docs/results.md` -> `docs/results/`), so that a report of a subset
/// (`--report docs/x.md`) never overwrites the plots of another.
fn plot_dir(report: &Path) -> PathBuf {
    let stem = report
        .file_stem()
        .map_or_else(|| "results".into(), |s| s.to_os_string());
    report.with_file_name(stem)
}

/// Runs the table's experiments and writes the report (see the module docs).
pub fn reproduce_classic_control(opts: &ReproduceOptions) -> anyhow::Result<ClassicControlReport> {
    let mut rows = Vec::new();
    let mut missing = Vec::new();
    let mut curves: Vec<(String, Vec<Series>)> = Vec::new();
    for env in &opts.envs {
        let mut env_curves = Vec::new();
        for &agent in &opts.agents {
            let layers = lowdata_layers(&opts.run.configs, agent, env)?;
            let mut cfg = ExperimentConfig::load_layers(&layers, &opts.overrides)?;
            if let Some(seeds) = &opts.seeds {
                cfg.seeds.clone_from(seeds);
                cfg.validate()?;
            }
            let Some(summary) = experiment(&cfg, opts, &mut missing)? else {
                continue;
            };
            let root = opts.run.out_dir.join(cfg.run_name());
            env_curves.push((
                agent.as_str().to_string(),
                run_dir::pooled_curve(&root, &cfg.seeds)?,
            ));
            rows.push(Row::from_runs(env, agent, &summary, &root)?);
        }
        if let Some(row) = usual_budget_reference(env, opts, &mut missing)? {
            rows.push(row);
        }
        if !env_curves.is_empty() {
            curves.push((env.clone(), env_curves));
        }
    }
    if rows.is_empty() {
        anyhow::bail!(
            "no finished experiment of the table under {}: nothing to report, {} left as it is",
            opts.run.out_dir.display(),
            opts.report.display()
        );
    }
    let plot_dir = plot_dir(&opts.report);
    std::fs::create_dir_all(&plot_dir)
        .with_context(|| format!("creating {}", plot_dir.display()))?;
    let mut plots = Vec::new();
    for (env, series) in &curves {
        let file = plot_dir.join(format!("{}.svg", env.to_ascii_lowercase()));
        plot_comparison(
            &file,
            &format!("{env}: training episode returns"),
            (STEPS, "training return (moving mean)"),
            series,
        )?;
        plots.push((env.clone(), file));
    }
    let mut text = markdown(&rows, &plots, &opts.report, &opts.command);
    if !missing.is_empty() {
        let _ = writeln!(
            text,
            "Not in this report (runs not finished when it was written): {}.\n",
            missing.join("; ")
        );
    }
    write_keeping_analysis(&opts.report, &(text + "\n"))?;
    Ok(ClassicControlReport {
        report: opts.report.clone(),
        rows,
    })
}

/// Runs (or reuses) the experiment `cfg`; with `opts.report_only`, reuses it only when
/// every seed has finished under the same config, else adds its name to `missing` and
/// returns `None`.
fn experiment(
    cfg: &ExperimentConfig,
    opts: &ReproduceOptions,
    missing: &mut Vec<String>,
) -> anyhow::Result<Option<ExperimentSummary>> {
    let what = format!("{} on {} ({})", cfg.agent, cfg.env, cfg.run_name());
    // Reporting only reuses finished runs, whatever `--fresh` asked of the runs.
    let reuse;
    let run = if opts.report_only {
        reuse = RunOptions {
            resume: true,
            overwrite: false,
            ..opts.run.clone()
        };
        let finished = cfg.seeds.iter().all(|&seed| {
            let dir = xlvin_trainer::run::seed_dir(cfg, &reuse.out_dir, seed);
            xlvin_trainer::experiment::finished_run(cfg, &dir, &reuse).is_some()
        });
        if !finished {
            eprintln!("reproduce: {what}: not every seed has finished; left out of the report");
            missing.push(what);
            return Ok(None);
        }
        &reuse
    } else {
        &opts.run
    };
    eprintln!("reproduce: {what}, seeds {:?}", cfg.seeds);
    run_experiment(cfg, run)
        .with_context(|| what.clone())
        .map(Some)
}

/// The label of the usual-budget PPO row of an environment.
pub const USUAL_BUDGET_LABEL: &str = "ppo, usual budget";

/// The reference row of `env` when it has a usual-budget layer
/// (`configs/standard/<env>.toml`, e.g. LunarLander-v3's): `ppo` trained with that layer
/// alone, as `cargo xtask train --agent ppo --config configs/standard/<env>.toml` trains it
/// (the MLP at its defaults), the run named `ppo-<env>-usual` so it never meets the
/// low-data `ppo` run. `None` when the environment has no such layer or `ppo` is not among
/// the table's agents.
fn usual_budget_reference(
    env: &str,
    opts: &ReproduceOptions,
    missing: &mut Vec<String>,
) -> anyhow::Result<Option<Row>> {
    let configs = &opts.run.configs;
    let Some(layer) = configs.standard(env) else {
        return Ok(None);
    };
    if !opts.agents.contains(&AgentKind::Ppo) {
        return Ok(None);
    }
    let mut cfg = ExperimentConfig::load_layers(&[layer], &opts.overrides)?;
    cfg.agent = AgentKind::Ppo;
    cfg.name = Some(format!("ppo-{}-usual", env.to_ascii_lowercase()));
    if let Some(seeds) = &opts.seeds {
        cfg.seeds.clone_from(seeds);
    }
    cfg.validate()?;
    let Some(summary) = experiment(&cfg, opts, missing)? else {
        return Ok(None);
    };
    let root = opts.run.out_dir.join(cfg.run_name());
    let mut row = Row::from_runs(env, AgentKind::Ppo, &summary, &root)?;
    row.agent = USUAL_BUDGET_LABEL.to_string();
    row.paper = None;
    Ok(Some(row))
}

/// The generated part of the report: the table and the plots.
pub fn markdown(rows: &[Row], plots: &[(String, PathBuf)], report: &Path, command: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# Results: the paper's classic-control table\n");
    let _ = writeln!(
        out,
        "Generated by `{command}` (configs `configs/lowdata/<env>.toml` with\n\
         `configs/agents/<agent>.toml`). Scores are the\n\
         **final** policy's greedy return: mean ± std over seeds of each seed's mean over its\n\
         evaluation episodes (the paper's convention), and mean ± std over all episodes.\n\
         **best**: the best of the greedy evaluations made during training (every\n\
         `eval.every` updates, on the same evaluation seeds as the final one; the authors'\n\
         protocol), mean ± std over seeds; **re-eval**: that update's weights played again on\n\
         fresh seeds, the number to quote for the best-over-updates protocol.\n\
         \"env steps\" are the environment transitions each run used for training (per\n\
         seed), TransE pretraining included (its share in parentheses).\n"
    );
    let _ = writeln!(
        out,
        "| env | agent | seeds | final greedy return (over seeds) | over all episodes | best | best, re-eval | env steps / seed | paper |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in rows {
        let steps = r.env_steps_per_seed + r.transe_pretrain_steps_per_seed;
        let steps = if r.transe_pretrain_steps_per_seed > 0.0 {
            format!("{steps:.0} ({:.0})", r.transe_pretrain_steps_per_seed)
        } else {
            format!("{steps:.0}")
        };
        let over_seeds = |p: &Option<Pooled>| {
            p.map_or("-".to_string(), |p| {
                format!("{:.1} ± {:.1}", p.seed_mean, p.seed_std)
            })
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {:.1} ± {:.1} | {:.1} ± {:.1} ({} ep.) | {} | {} | {} | {} |",
            r.env,
            r.agent,
            r.seeds.len(),
            r.seed_mean,
            r.seed_std,
            r.eval_mean,
            r.eval_std,
            r.eval_episodes,
            over_seeds(&r.best),
            over_seeds(&r.best_reevaluated),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_report_keeps_its_plots_in_its_own_directory() {
        assert_eq!(
            plot_dir(Path::new("docs/results.md")),
            PathBuf::from("docs/results")
        );
        assert_eq!(
            plot_dir(Path::new("docs/atreec-lunarlander.md")),
            PathBuf::from("docs/atreec-lunarlander")
        );
    }

    #[test]
    fn a_row_with_pretraining_shows_its_share_of_the_transitions() {
        let row = Row {
            env: "CartPole-v0".into(),
            agent: "xlvin-r".into(),
            seeds: vec![0, 1],
            seed_mean: 100.5,
            seed_std: 69.1,
            eval_mean: 100.5,
            eval_std: 80.0,
            eval_episodes: 200,
            env_steps_per_seed: 220.0,
            transe_pretrain_steps_per_seed: 242.0,
            wall_s: 10.0,
            best: Some(Pooled {
                mean: 180.0,
                std: 30.0,
                episodes: 200,
                seed_mean: 180.0,
                seed_std: 12.5,
            }),
            best_reevaluated: None,
            paper: paper_score("CartPole-v0", AgentKind::XlvinR),
        };
        let md = markdown(
            &[row],
            &[],
            Path::new("docs/results.md"),
            "cargo xtask reproduce",
        );
        assert!(
            md.contains(
                "| CartPole-v0 | xlvin-r | 2 | 100.5 ± 69.1 | 100.5 ± 80.0 (200 ep.) | 180.0 ± 12.5 | - | 462 (242) | 199.2 ± 1.6 |"
            ),
            "{md}"
        );
        assert!(md.starts_with("# Results: the paper's classic-control table"));
    }

    #[test]
    fn every_agent_has_a_low_data_layer_on_every_environment() {
        let configs = ConfigDir::workspace();
        for env in CLASSIC_CONTROL_ENVS {
            for agent in CLASSIC_CONTROL_AGENTS {
                assert_eq!(lowdata_layers(&configs, agent, env).unwrap().len(), 2);
            }
        }
        let e = lowdata_layers(&configs, AgentKind::Ppo, "Pong-v5").unwrap_err();
        assert!(
            e.to_string().starts_with("no low-data config for Pong-v5"),
            "{e}"
        );
    }
}
