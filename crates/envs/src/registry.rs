//! The registry: environments by Gymnasium id, with the `TimeLimit` that `gym.make` adds.

use crate::acrobot::Acrobot;
use crate::cartpole::CartPole;
use crate::core::{Env, EnvError};
use crate::lunar_lander::{LunarLander, LunarLanderConfig};
use crate::mountain_car::MountainCar;
use crate::time_limit::TimeLimit;

/// What `gym.make` knows about a registered environment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvSpec {
    /// Gymnasium's id.
    pub id: &'static str,
    /// The `TimeLimit` that [`make`] wraps around the environment.
    pub max_episode_steps: usize,
    /// Gymnasium's `reward_threshold` (the return at which the task counts as solved).
    pub reward_threshold: f64,
}

/// The environments of this module's [`make`], with their Gymnasium 1.4.0 specs.
pub const SPECS: &[EnvSpec] = &[
    EnvSpec {
        id: "CartPole-v0",
        max_episode_steps: 200,
        reward_threshold: 195.0,
    },
    EnvSpec {
        id: "CartPole-v1",
        max_episode_steps: 500,
        reward_threshold: 475.0,
    },
    EnvSpec {
        id: "Acrobot-v1",
        max_episode_steps: 500,
        reward_threshold: -100.0,
    },
    EnvSpec {
        id: "MountainCar-v0",
        max_episode_steps: 200,
        reward_threshold: -110.0,
    },
];

/// The Box2D environments of [`make`] (LunarLander; `-v2` is an alias of `-v3` with the
/// same dynamics). Kept apart from [`SPECS`]: they have no settable float64 state.
pub const BOX2D_SPECS: &[EnvSpec] = &[
    EnvSpec {
        id: "LunarLander-v3",
        max_episode_steps: 1000,
        reward_threshold: 200.0,
    },
    EnvSpec {
        id: "LunarLander-v2",
        max_episode_steps: 1000,
        reward_threshold: 200.0,
    },
];

/// The spec registered under `id`.
pub fn spec(id: &str) -> Result<&'static EnvSpec, EnvError> {
    SPECS
        .iter()
        .chain(BOX2D_SPECS)
        .find(|s| s.id == id)
        .ok_or_else(|| unknown(id))
}

/// The registered ids.
pub fn ids() -> impl Iterator<Item = &'static str> {
    SPECS.iter().chain(BOX2D_SPECS).map(|s| s.id)
}

fn unknown(id: &str) -> EnvError {
    EnvError::UnknownEnv(id.to_string())
}

/// The environment registered under `id`, without its time limit.
pub fn make_unwrapped(id: &str) -> Result<Box<dyn Env + Send>, EnvError> {
    Ok(match id {
        "CartPole-v0" => Box::new(CartPole::v0()),
        "CartPole-v1" => Box::new(CartPole::v1()),
        "Acrobot-v1" => Box::new(Acrobot::new()),
        "MountainCar-v0" => Box::new(MountainCar::new()),
        "LunarLander-v3" | "LunarLander-v2" => {
            Box::new(LunarLander::with_id(id, LunarLanderConfig::default())?)
        }
        _ => return Err(unknown(id)),
    })
}

/// The environment registered under `id`, wrapped in its [`TimeLimit`] (as `gym.make`).
///
/// Ids: `CartPole-v0` (200 steps), `CartPole-v1` (500), `Acrobot-v1` (500),
/// `MountainCar-v0` (200), `LunarLander-v3` and its alias `LunarLander-v2` (1000; discrete,
/// no wind: build [`LunarLander`] yourself for the continuous or windy variants). Anything
/// else is [`EnvError::UnknownEnv`].
pub fn make(id: &str) -> Result<Box<dyn Env + Send>, EnvError> {
    let limit = spec(id)?.max_episode_steps;
    // Concrete `TimeLimit<E>` so a step is one dynamic call, not two.
    Ok(match id {
        "CartPole-v0" => Box::new(TimeLimit::new(CartPole::v0(), limit)),
        "CartPole-v1" => Box::new(TimeLimit::new(CartPole::v1(), limit)),
        "Acrobot-v1" => Box::new(TimeLimit::new(Acrobot::new(), limit)),
        "MountainCar-v0" => Box::new(TimeLimit::new(MountainCar::new(), limit)),
        _ => Box::new(TimeLimit::new(make_unwrapped(id)?, limit)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_spec_makes_an_env_with_its_id_and_limit() {
        for s in SPECS {
            let env = make(s.id).unwrap();
            assert_eq!(env.id(), s.id);
            assert_eq!(env.max_episode_steps(), Some(s.max_episode_steps));
        }
    }

    #[test]
    fn lunar_lander_ids_make_the_discrete_lander_with_its_limit() {
        for s in BOX2D_SPECS {
            let mut env = make(s.id).unwrap();
            assert_eq!(env.id(), s.id);
            assert_eq!(env.max_episode_steps(), Some(1000));
            assert_eq!(env.action_space().discrete_n(), Some(4));
            assert_eq!(env.reset(Some(0)).unwrap().len(), 8);
        }
    }

    #[test]
    fn unknown_id_is_an_error_naming_it() {
        match make("LunarLander-v9") {
            Err(EnvError::UnknownEnv(id)) => assert_eq!(id, "LunarLander-v9"),
            other => panic!(
                "expected UnknownEnv, got {:?}",
                other.map(|e| e.id().to_string())
            ),
        }
    }
}
