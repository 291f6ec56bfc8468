//! The grid planners of `xlvin-planners` (`vin`, `gvin`, `gppn`) as trainer agents.
//!
//! Their `[model]` table is the planner's config (`xlvin_planners::VinConfig`,
//! `GvinConfig`, `GppnConfig`: `k`, channel counts, kernels) without `size`, `actions`
//! and `seed`, which come from the maze and the run seed.

use anyhow::Context;
use burn::tensor::Device;
use xlvin_planners::{GppnConfig, GvinConfig, VinConfig};

use crate::agent::PolicyUse;
use crate::config::{AgentKind, ExperimentConfig};
use crate::envs::EnvSource;

/// The keys of the `[model]` table that the trainer fills in.
const FILLED: [&str; 3] = ["size", "actions", "seed"];

/// The planner config of `cfg.agent` on `env` for `seed` (what `model.json` records).
pub(crate) fn config(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
) -> anyhow::Result<xlvin_planners::PlannerConfig> {
    let agent = cfg.agent;
    let maze = env
        .maze()
        .ok_or_else(|| anyhow::anyhow!(crate::envs::needs_maze(agent, env.id())))?;
    let mut table = cfg.model.clone();
    if let Some(key) = FILLED.iter().find(|k| table.contains_key(**k)) {
        anyhow::bail!(
            "[model] of agent {agent}: `{key}` comes from the maze and the run seed; remove it"
        );
    }
    table.insert("size".into(), toml::Value::Integer(maze.size as i64));
    table.insert("actions".into(), toml::Value::Integer(num_actions as i64));
    // Run seeds are below `xlvin_seeds::MAX_RUN_SEED` (checked by the config), so they fit.
    table.insert("seed".into(), toml::Value::Integer(seed as i64));
    let context = || format!("[model] of agent {agent}");
    let planner = match agent {
        AgentKind::Vin => xlvin_planners::PlannerConfig::Vin(
            toml::Value::Table(table)
                .try_into::<VinConfig>()
                .with_context(context)?,
        ),
        AgentKind::Gvin => xlvin_planners::PlannerConfig::Gvin(
            toml::Value::Table(table)
                .try_into::<GvinConfig>()
                .with_context(context)?,
        ),
        AgentKind::Gppn => xlvin_planners::PlannerConfig::Gppn(
            toml::Value::Table(table)
                .try_into::<GppnConfig>()
                .with_context(context)?,
        ),
        other => anyhow::bail!("agent {other} is not a grid planner"),
    };
    planner.validate().with_context(context)?;
    if planner.obs_dim() != obs_dim {
        anyhow::bail!(
            "{context}: the planner expects observations of {} values, {} gives {obs_dim}",
            planner.obs_dim(),
            env.id(),
            context = context()
        );
    }
    Ok(planner)
}

/// Checks the `[model]` table of a planner agent before any run directory is written.
pub fn check(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
) -> anyhow::Result<()> {
    config(cfg, env, seed, obs_dim, num_actions).map(|_| ())
}

/// Builds the planner agent of `cfg` for `seed` on `device` and hands it to `use_`.
pub fn build<U: PolicyUse>(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
    device: &Device,
    use_: U,
) -> anyhow::Result<U::Output> {
    let planner = config(cfg, env, seed, obs_dim, num_actions)?;
    let model = planner.init(device);
    let info = crate::agent::model_info(
        cfg,
        "xlvin_planners::Planner",
        obs_dim,
        num_actions,
        &planner,
    );
    use_.apply(model, info)
}
