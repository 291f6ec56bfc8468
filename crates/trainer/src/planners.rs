//! The grid planners of `xlvin-planners` (`vin`, `gvin`, `gppn`) as trainer agents.
//!
//! Their `[model]` table is the planner's config (`xlvin_planners::VinConfig`,
//! `GvinConfig`, `GppnConfig`: `k`, channel counts, kernels) without `size`, `actions`
//! and `seed`, which come from the maze and the run seed.

use anyhow::Context;
use xlvin_planners::{GppnConfig, GvinConfig, PlannerConfig, VinConfig};

use crate::config::{AgentKind, ExperimentConfig};
use crate::envs::EnvSource;
use crate::model_table::read_over;

/// The keys of the `[model]` table that the trainer fills in.
const FILLED: [&str; 3] = ["size", "actions", "seed"];

/// Where the [`FILLED`] keys come from, for the error of a table that sets one.
const FILLED_FROM: &str = "the maze and the run seed";

/// The planner config of `cfg.agent` on `env` for `seed` (what `model.json` records): the
/// planner's defaults for the maze's size and moves with the `[model]` table over them
/// ([`crate::model_table`]).
pub fn config(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
) -> anyhow::Result<PlannerConfig> {
    let agent = cfg.agent;
    let maze = env
        .maze()
        .ok_or_else(|| anyhow::anyhow!(crate::config::needs_maze(agent, env.id())))?;
    let context = format!("[model] of agent {agent}");
    let (size, table) = (maze.size, &cfg.model);
    let planner = match agent {
        AgentKind::Vin => PlannerConfig::Vin(read_over(
            table,
            &VinConfig::new(size, num_actions).with_seed(seed),
            &FILLED,
            FILLED_FROM,
            &context,
        )?),
        AgentKind::Gvin => PlannerConfig::Gvin(read_over(
            table,
            &GvinConfig::new(size, num_actions).with_seed(seed),
            &FILLED,
            FILLED_FROM,
            &context,
        )?),
        AgentKind::Gppn => PlannerConfig::Gppn(read_over(
            table,
            &GppnConfig::new(size, num_actions).with_seed(seed),
            &FILLED,
            FILLED_FROM,
            &context,
        )?),
        other => anyhow::bail!("agent {other} is not a grid planner"),
    };
    planner.validate().with_context(|| context.clone())?;
    if planner.obs_dim() != obs_dim {
        anyhow::bail!(
            "{context}: the planner expects observations of {} values, {} gives {obs_dim}",
            planner.obs_dim(),
            env.id(),
        );
    }
    Ok(planner)
}
