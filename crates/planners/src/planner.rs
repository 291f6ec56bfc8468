//! [`Planner`] / [`PlannerConfig`]: any of the planners, chosen at run time (one model type for
//! a trainer).

use burn::config::Config;
use burn::prelude::*;
use serde::{Deserialize, Serialize};
use xlvin_ppo::{ActorCritic, PolicyOutput};

use crate::error::PlannerError;
use crate::gppn::{Gppn, GppnConfig};
use crate::grid::read_at;
use crate::gvin::{Gvin, GvinConfig};
use crate::vin::{Vin, VinConfig};

/// Configuration of a [`Planner`]. In serde (TOML) form the table carries a `kind` key,
/// `"vin"`, `"gvin"` or `"gppn"`, beside the keys of [`VinConfig`], [`GvinConfig`] or
/// [`GppnConfig`]:
/// `{ kind = "gppn", size = 8, actions = 8, kernel = 5 }`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PlannerConfig {
    /// A Value Iteration Network.
    Vin(VinConfig),
    /// A Generalized Value Iteration Network.
    Gvin(GvinConfig),
    /// A Gated Path Planning Network.
    Gppn(GppnConfig),
}

impl Config for PlannerConfig {}

impl PlannerConfig {
    /// Checks the settings ([`VinConfig::validate`], [`GvinConfig::validate`],
    /// [`GppnConfig::validate`]).
    pub fn validate(&self) -> Result<(), PlannerError> {
        match self {
            PlannerConfig::Vin(c) => c.validate(),
            PlannerConfig::Gvin(c) => c.validate(),
            PlannerConfig::Gppn(c) => c.validate(),
        }
    }

    /// Length `3 N^2` of the flat observations the planner takes.
    pub fn obs_dim(&self) -> usize {
        match self {
            PlannerConfig::Vin(c) => c.obs_dim(),
            PlannerConfig::Gvin(c) => c.obs_dim(),
            PlannerConfig::Gppn(c) => c.obs_dim(),
        }
    }

    /// Builds the planner on `device`.
    ///
    /// # Panics
    /// When [`PlannerConfig::validate`] fails.
    pub fn init(&self, device: &Device) -> Planner {
        match self {
            PlannerConfig::Vin(c) => Planner::Vin(c.init(device)),
            PlannerConfig::Gvin(c) => Planner::Gvin(c.init(device)),
            PlannerConfig::Gppn(c) => Planner::Gppn(c.init(device)),
        }
    }
}

/// What a planner computes at the agent's cell, for probes of its representations
/// (`cargo xtask probe-maze`); [`Planner::at_agent`].
#[derive(Debug, Clone)]
pub struct AgentCell {
    /// `psi`, the read-out that both heads take, `[b, d]`: the Q vector at the agent's
    /// cell (VIN's `Q_{K+1}`, GVIN's `q_K`; `d = l_q`) or GPPN's `h_K` there (`d = l_h`).
    pub readout: Tensor<2>,
    /// The value map at the agent's cell, `[b, 1]`: `v_K` of VIN and GVIN; `None` for
    /// GPPN, whose LSTM state is not a value map.
    pub value: Option<Tensor<2>>,
    /// The heads on `readout`: what [`ActorCritic::forward`] returns for the same
    /// observations (logits `[b, actions]`, the critic's value `[b]`).
    pub output: PolicyOutput,
}

impl AgentCell {
    /// The Q map `q` `[b, l_q, N, N]` and the value map `value` `[b, N, N]` of a VIN or a
    /// GVIN read at the one-hot `agent` `[b, 1, N, N]`, with the planner's `heads` on the
    /// read-out.
    pub(crate) fn of_value_maps(
        q: Tensor<4>,
        value: Tensor<3>,
        agent: Tensor<4>,
        heads: impl FnOnce(Tensor<2>) -> PolicyOutput,
    ) -> Self {
        let [b, n, m] = value.dims();
        let value = read_at(value.reshape([b, 1, n, m]), agent.clone()); // [b, 1]
        let readout = read_at(q, agent); // [b, l_q]
        AgentCell {
            output: heads(readout.clone()),
            readout,
            value: Some(value),
        }
    }
}

/// A [`Vin`], a [`Gvin`] or a [`Gppn`].
// One planner per run: the size difference of the variants is irrelevant, and burn's
// `Module` derive does not see through a `Box`.
#[allow(clippy::large_enum_variant)]
#[derive(Module, Debug)]
pub enum Planner {
    /// A Value Iteration Network.
    Vin(Vin),
    /// A Generalized Value Iteration Network.
    Gvin(Gvin),
    /// A Gated Path Planning Network.
    Gppn(Gppn),
}

impl Planner {
    /// The read-out, the value map and the heads' output at the agent's cell of `obs`
    /// `[b, 3 N^2]` ([`AgentCell`]), from one planning pass.
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    pub fn at_agent(&self, obs: Tensor<2>) -> AgentCell {
        match self {
            Planner::Vin(p) => p.at_agent(obs),
            Planner::Gvin(p) => p.at_agent(obs),
            Planner::Gppn(p) => p.at_agent(obs),
        }
    }
}

impl ActorCritic for Planner {
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        match self {
            Planner::Vin(p) => p.forward(obs),
            Planner::Gvin(p) => p.forward(obs),
            Planner::Gppn(p) => p.forward(obs),
        }
    }

    fn logits(&self, obs: Tensor<2>) -> Tensor<2> {
        match self {
            Planner::Vin(p) => p.logits(obs),
            Planner::Gvin(p) => p.logits(obs),
            Planner::Gppn(p) => p.logits(obs),
        }
    }
}
