//! [`AgentSpec`]: an XLVIN agent's settings as a config file writes them, independent of
//! the environment, and the one home of their defaults.
//!
//! A spec plus an environment (observation length, action count, id) plus a seed gives an
//! [`XlvinConfig`] ([`AgentSpec::config`]). The per-environment choice (the hidden width
//! `H`) is made here too ([`hidden_for`]), so a config names it only to override it.

use serde::{Deserialize, Serialize};
use xlvin_transition::LatentModelConfig;

use crate::config::{Variant, XlvinConfig};
use crate::error::AgentError;

/// The defaults of the agent's settings, each with its source (see `docs/agent.md`).
pub mod defaults {
    /// Latent size `k` of the encoder and the executor (authors' code, unconfirmed by the
    /// paper).
    pub const LATENT: usize = 50;
    /// Executor depth `K` (the paper uses 1 to 4 and finds no gain past 4; 2 for classic
    /// control).
    pub const DEPTH: usize = 2;
    /// The discount written on the tree's edges: the gamma of executor pretraining, so the
    /// executor sees edges of its training distribution.
    pub const TREE_GAMMA: f64 = 0.9;
    /// Coefficient `c_T` of the TransE auxiliary loss (authors' code, unconfirmed).
    pub const TRANSE_COEF: f64 = 0.001;
    /// Hidden width `H` on CartPole and on environments without a width of their own.
    pub const HIDDEN: usize = 64;
    /// Hidden width `H` on Acrobot.
    pub const HIDDEN_ACROBOT: usize = 32;
    /// Hidden width `H` on MountainCar.
    pub const HIDDEN_MOUNTAIN_CAR: usize = 16;
}

/// The hidden width `H` of the encoder (`in -> 2H -> H -> k`) and the transition MLP on
/// `env_id`: 64 CartPole, 32 Acrobot, 16 MountainCar (authors' code), else 64.
pub fn hidden_for(env_id: &str) -> usize {
    if env_id.starts_with("Acrobot") {
        defaults::HIDDEN_ACROBOT
    } else if env_id.starts_with("MountainCar") {
        defaults::HIDDEN_MOUNTAIN_CAR
    } else {
        defaults::HIDDEN
    }
}

/// The settings of an XLVIN agent (or its same-encoder baseline) that a config's `[model]`
/// table holds. Missing keys take [`defaults`]; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AgentSpec {
    /// Hidden width `H`; `None`: [`hidden_for`] the environment.
    pub hidden: Option<usize>,
    /// Latent size `k` of the encoder (the executor's latent unless `adapter`).
    pub latent: usize,
    /// Executor depth `K` (tree levels `0..=K`).
    pub depth: usize,
    /// Executor steps over the tree (`None`: `K`).
    pub executor_steps: Option<usize>,
    /// Discount written on the tree's edges.
    pub gamma: f64,
    /// Train the pretrained processor too (default: frozen).
    pub fine_tune_executor: bool,
    /// A linear map between the encoder's and the executor's latents.
    pub adapter: bool,
    /// Coefficient `c_T` of the TransE auxiliary loss.
    pub transe_coef: f64,
}

impl Default for AgentSpec {
    fn default() -> Self {
        Self {
            hidden: None,
            latent: defaults::LATENT,
            depth: defaults::DEPTH,
            executor_steps: None,
            gamma: defaults::TREE_GAMMA,
            fine_tune_executor: false,
            adapter: false,
            transe_coef: defaults::TRANSE_COEF,
        }
    }
}

impl AgentSpec {
    /// The hidden width on `env_id`.
    pub fn hidden_for(&self, env_id: &str) -> usize {
        self.hidden.unwrap_or_else(|| hidden_for(env_id))
    }

    /// Checks what serde cannot (positive sizes); the rest is checked by
    /// [`XlvinConfig::validate`] when the policy is built.
    pub fn validate(&self) -> Result<(), AgentError> {
        if self.hidden == Some(0) || self.latent == 0 {
            return Err(AgentError::Config(format!(
                "hidden and latent must be positive, got hidden = {:?}, latent = {}",
                self.hidden, self.latent
            )));
        }
        Ok(())
    }

    /// The configuration of `variant` on an environment `env_id` with flat observations of
    /// length `obs_dim` and `actions` discrete actions, all weights seeded by `seed`.
    pub fn config(
        &self,
        variant: Variant,
        env_id: &str,
        obs_dim: usize,
        actions: usize,
        seed: u64,
    ) -> Result<XlvinConfig, AgentError> {
        self.validate()?;
        let hidden = self.hidden_for(env_id);
        let config = XlvinConfig::new(LatentModelConfig::mlp(
            obs_dim,
            actions,
            hidden,
            self.latent,
        ))
        .for_variant(variant)
        .with_depth(self.depth)
        .with_executor_steps(self.executor_steps)
        .with_gamma(self.gamma)
        .with_fine_tune_executor(self.fine_tune_executor)
        .with_adapter(self.adapter)
        .with_transe_coef(self.transe_coef)
        .with_seed(seed);
        config.validate()?;
        Ok(config)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_table_is_the_default_spec_and_matches_the_config_defaults() {
        let spec: AgentSpec = serde_json::from_str("{}").unwrap();
        assert_eq!(spec, AgentSpec::default());
        let cfg = spec
            .config(Variant::XlvinR, "CartPole-v0", 4, 2, 0)
            .unwrap();
        let plain = XlvinConfig::classic_control(4, 2, 64);
        assert_eq!(cfg.depth, plain.depth);
        assert_eq!(cfg.gamma, plain.gamma);
        assert_eq!(cfg.transe_coef, plain.transe_coef);
        assert_eq!(cfg.model.encoder.latent(), plain.model.encoder.latent());
    }

    #[test]
    fn the_hidden_width_follows_the_environment_unless_set() {
        assert_eq!(hidden_for("CartPole-v0"), 64);
        assert_eq!(hidden_for("Acrobot-v1"), 32);
        assert_eq!(hidden_for("MountainCar-v0"), 16);
        assert_eq!(hidden_for("LunarLander-v3"), 64);
        let spec = AgentSpec {
            hidden: Some(8),
            ..AgentSpec::default()
        };
        assert_eq!(spec.hidden_for("Acrobot-v1"), 8);
    }

    #[test]
    fn unknown_keys_and_zero_sizes_are_errors() {
        let e = serde_json::from_str::<AgentSpec>(r#"{"depht": 3}"#).unwrap_err();
        assert!(e.to_string().contains("depht"), "{e}");
        let spec = AgentSpec {
            latent: 0,
            ..AgentSpec::default()
        };
        assert_eq!(
            spec.validate().unwrap_err().to_string(),
            "invalid agent configuration: hidden and latent must be positive, got hidden = None, latent = 0"
        );
    }
}
