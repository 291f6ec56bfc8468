//! Building each agent's policy and handing it to the generic run.
//!
//! The trainer is generic over the policy ([`crate::run::run_seed`] takes any
//! [`xlvin_ppo::ActorCritic`]); this module is the only place that knows the concrete
//! agents. Adding one (e.g. XLVIN-R from `xlvin-agent`) is one [`AgentKind`] variant and one
//! match arm in [`train_agent`] that parses the `[model]` table and builds the module.

use std::path::Path;

use anyhow::Context;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};
use serde_json::json;
use xlvin_ppo::{Activation, MlpActorCriticConfig};

use crate::config::{AgentKind, ExperimentConfig};
use crate::eval::make_env;
use crate::run::{RunOptions, SeedSummary, run_seed};

/// Hidden-layer nonlinearity, as written in configs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ActivationName {
    /// `tanh`.
    Tanh,
    /// `relu`.
    Relu,
}

fn d_hidden() -> Vec<usize> {
    vec![64, 64]
}
fn d_act() -> ActivationName {
    ActivationName::Tanh
}

/// The `[model]` table of the `ppo` agent: separate actor and critic MLPs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MlpModelConfig {
    /// Hidden widths (CleanRL: 64, 64).
    #[serde(default = "d_hidden")]
    pub hidden: Vec<usize>,
    /// Nonlinearity (CleanRL: tanh).
    #[serde(default = "d_act")]
    pub activation: ActivationName,
}

impl MlpModelConfig {
    /// Parses the `[model]` table.
    pub fn from_table(table: &toml::Table) -> anyhow::Result<Self> {
        let cfg: Self = toml::Value::Table(table.clone())
            .try_into()
            .context("[model] of agent ppo")?;
        if cfg.hidden.is_empty() || cfg.hidden.contains(&0) {
            anyhow::bail!(
                "[model] hidden = {:?}: need at least one positive width",
                cfg.hidden
            );
        }
        Ok(cfg)
    }
}

/// Observation length and action count of an environment id.
pub fn env_dims(env_id: &str) -> anyhow::Result<(usize, usize)> {
    let env = make_env(env_id)?;
    let n = env.action_space().discrete_n().ok_or_else(|| {
        anyhow::anyhow!("{env_id} has a continuous action space; the agents need discrete actions")
    })?;
    Ok((env.observation_space().flat_dim(), n))
}

/// Builds the policy of `cfg.agent` for `seed` on the autodiff `device` and runs it in
/// `dir`.
pub fn train_agent(
    cfg: &ExperimentConfig,
    seed: u64,
    dir: &Path,
    device: &Device,
    opts: &RunOptions,
) -> anyhow::Result<SeedSummary> {
    let (obs_dim, num_actions) = env_dims(&cfg.env)?;
    match cfg.agent {
        AgentKind::Ppo => {
            let m = MlpModelConfig::from_table(&cfg.model)?;
            let activation = match m.activation {
                ActivationName::Tanh => Activation::Tanh,
                ActivationName::Relu => Activation::Relu,
            };
            let model = MlpActorCriticConfig::new(obs_dim, num_actions)
                .with_hidden(m.hidden.clone())
                .with_activation(activation)
                .with_seed(seed)
                .init(device);
            let info = json!({
                "agent": "ppo",
                "module": "xlvin_ppo::MlpActorCritic",
                "obs_dim": obs_dim,
                "num_actions": num_actions,
                "model": m,
            });
            run_seed(model, info, cfg, seed, dir, device, opts)
        }
    }
}
