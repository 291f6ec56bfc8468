//! What the agents' builders share: [`PolicyUse`], what is done with a policy once it is
//! built, and [`model_info`], the `model.json` record of a single-config agent. Below the
//! builders ([`crate::agent`] and the agents it delegates to, [`crate::planners`],
//! [`crate::atreec`]).

use serde::Serialize;
use serde_json::{Value, json};
use xlvin_ppo::ActorCritic;

use crate::config::ExperimentConfig;

/// What `model.json` records of an agent whose `[model]` is one config (`model`): the
/// agent, the module built, the environment's sizes. (XLVIN's record adds its pretrained
/// parts, `build_policy`.)
pub fn model_info(
    cfg: &ExperimentConfig,
    module: &str,
    obs_dim: usize,
    num_actions: usize,
    model: &impl Serialize,
) -> Value {
    json!({
        "agent": cfg.agent.as_str(),
        "module": module,
        "obs_dim": obs_dim,
        "num_actions": num_actions,
        "model": model,
    })
}

/// What to do with an agent's policy once it is built: train it ([`train_agent`]) or load
/// trained weights into it and evaluate it (`cargo xtask eval-maze`). The trainer builds
/// every agent in one place ([`build_policy`]) and hands the concrete module here.
pub trait PolicyUse {
    /// What the use returns.
    type Output;
    /// Uses `model` (built on the device given to [`build_policy`]); `info` is what
    /// `model.json` records about it.
    fn apply<M: ActorCritic>(self, model: M, info: Value) -> anyhow::Result<Self::Output>;
}
