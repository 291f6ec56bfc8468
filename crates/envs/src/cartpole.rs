//! CartPole (`CartPole-v0`, `CartPole-v1`): Gymnasium 1.x's `CartPoleEnv`, bit for bit.
//!
//! Source: `gymnasium/envs/classic_control/cartpole.py` (Gymnasium 1.4.0), itself a copy
//! of Sutton's `pole.c` (Barto, Sutton & Anderson 1983). The float64 arithmetic below
//! follows Gymnasium's expression order exactly, so replaying recorded actions from a
//! recorded state reproduces Gymnasium's states bit for bit.
//!
//! ## Description
//! A pole is attached by an un-actuated joint to a cart moving along a frictionless
//! track; the goal is to keep the pole upright by pushing the cart left or right.
//!
//! ## Action space: `Discrete(2)`
//! | Action | Meaning |
//! |---|---|
//! | 0 | push the cart to the left with force `-FORCE_MAG` = -10 N |
//! | 1 | push the cart to the right with force `+FORCE_MAG` = +10 N |
//!
//! ## Observation space: `Box(4,)`, float32
//! | Index | Observation | Min | Max | Unit |
//! |---|---|---|---|---|
//! | 0 | cart position `x` | -4.8 (`2 * X_THRESHOLD`) | 4.8 | m |
//! | 1 | cart velocity `x_dot` | -inf | inf | m/s |
//! | 2 | pole angle `theta` | -0.418879 (`2 * THETA_THRESHOLD_RADIANS`, 24°) | 0.418879 | rad |
//! | 3 | pole angular velocity `theta_dot` | -inf | inf | rad/s |
//!
//! The internal state is the same four numbers in float64; the observation is its
//! float32 cast.
//!
//! ## Dynamics
//! Euler integration (`kinematics_integrator = "euler"`, the default) with
//! `TAU` = 0.02 s per step, `GRAVITY` = 9.8 m/s², `MASSCART` = 1.0 kg, `MASSPOLE` = 0.1
//! kg, `LENGTH` = 0.5 m (half the pole's length). The semi-implicit variant is available
//! through [`CartPole::with_integrator`].
//!
//! ## Rewards
//! +1 for every step, including the step that terminates (default,
//! `sutton_barto_reward = False`). With [`CartPole::with_sutton_barto_reward`] the reward is
//! 0 on non-terminal steps and -1 on the terminating step, as Gymnasium's
//! `sutton_barto_reward=True`.
//!
//! ## Starting state
//! All four state variables uniform in `(-0.05, 0.05)`: `np_random.uniform(-0.05, 0.05,
//! size=4)`, drawn with numpy's PCG64 ([`NumpyRng`]), so `reset(Some(seed))` gives
//! Gymnasium's initial state for the same seed.
//!
//! ## Episode end
//! - Termination: `|theta| > THETA_THRESHOLD_RADIANS` (12°, 0.2094 rad) or
//!   `|x| > X_THRESHOLD` (2.4 m).
//! - Truncation (by [`TimeLimit`](crate::TimeLimit) from [`make`](crate::make)): 200 steps
//!   for `CartPole-v0` (reward threshold 195), 500 steps for `CartPole-v1` (threshold 475).
//!
//! Unlike Gymnasium, which warns and returns reward 0 when stepped after termination, a
//! step after the episode ended is [`EnvError::EpisodeOver`].

use crate::core::{Action, Env, EnvError, EpisodeStatus, Space, Step, check_state};
use crate::rng::NumpyRng;

/// Gravitational acceleration, m/s².
pub const GRAVITY: f64 = 9.8;
/// Mass of the cart, kg.
pub const MASSCART: f64 = 1.0;
/// Mass of the pole, kg.
pub const MASSPOLE: f64 = 0.1;
/// `MASSPOLE + MASSCART`, kg (computed as Gymnasium does).
pub const TOTAL_MASS: f64 = MASSPOLE + MASSCART;
/// Half the pole's length, m.
pub const LENGTH: f64 = 0.5;
/// `MASSPOLE * LENGTH`, kg·m.
pub const POLEMASS_LENGTH: f64 = MASSPOLE * LENGTH;
/// Magnitude of the push, N.
pub const FORCE_MAG: f64 = 10.0;
/// Seconds between state updates.
pub const TAU: f64 = 0.02;
/// Pole angle beyond which the episode terminates: `12 * 2 * pi / 360` rad (12°).
pub const THETA_THRESHOLD_RADIANS: f64 = 12.0 * 2.0 * std::f64::consts::PI / 360.0;
/// Cart position beyond which the episode terminates, m.
pub const X_THRESHOLD: f64 = 2.4;
/// Bounds of the uniform initial-state distribution.
pub const RESET_LOW: f64 = -0.05;
/// Upper bound of the uniform initial-state distribution.
pub const RESET_HIGH: f64 = 0.05;
/// Observation (and state) dimension.
pub const OBS_DIM: usize = 4;

/// How the state is integrated over one `TAU`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Explicit Euler (Gymnasium's default, `"euler"`).
    #[default]
    Euler,
    /// Semi-implicit Euler (velocities first).
    SemiImplicitEuler,
}

/// The cart-pole environment (see the [module docs](self)).
#[derive(Debug, Clone)]
pub struct CartPole {
    id: &'static str,
    state: [f64; OBS_DIM],
    obs: [f32; OBS_DIM],
    rng: Option<NumpyRng>,
    status: EpisodeStatus,
    sutton_barto_reward: bool,
    integrator: Integrator,
    action_space: Space,
    observation_space: Space,
}

impl CartPole {
    /// A cart-pole identified as `id` (the dynamics do not depend on the id).
    pub fn new(id: &'static str) -> Self {
        let high = [
            (X_THRESHOLD * 2.0) as f32,
            f32::INFINITY,
            (THETA_THRESHOLD_RADIANS * 2.0) as f32,
            f32::INFINITY,
        ];
        let low = high.map(|h| -h);
        Self {
            id,
            state: [0.0; OBS_DIM],
            obs: [0.0; OBS_DIM],
            rng: None,
            status: EpisodeStatus::NotReset,
            sutton_barto_reward: false,
            integrator: Integrator::Euler,
            action_space: Space::Discrete { n: 2 },
            observation_space: Space::flat_box(&low, &high),
        }
    }

    /// `CartPole-v0` without its time limit (use [`make`](crate::make) for the 200-step
    /// limit).
    pub fn v0() -> Self {
        Self::new("CartPole-v0")
    }

    /// `CartPole-v1` without its time limit (use [`make`](crate::make) for the 500-step
    /// limit).
    pub fn v1() -> Self {
        Self::new("CartPole-v1")
    }

    /// Gymnasium's `sutton_barto_reward` option: 0 per step, -1 on termination.
    pub fn with_sutton_barto_reward(mut self, on: bool) -> Self {
        self.sutton_barto_reward = on;
        self
    }

    /// Chooses the integrator (Gymnasium's `kinematics_integrator`).
    pub fn with_integrator(mut self, integrator: Integrator) -> Self {
        self.integrator = integrator;
        self
    }

    #[inline]
    fn write_obs(&mut self) {
        for (o, s) in self.obs.iter_mut().zip(self.state) {
            *o = s as f32;
        }
    }
}

impl Env for CartPole {
    fn id(&self) -> &str {
        self.id
    }

    fn action_space(&self) -> &Space {
        &self.action_space
    }

    fn observation_space(&self) -> &Space {
        &self.observation_space
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        let rng = NumpyRng::for_reset(&mut self.rng, seed);
        for s in &mut self.state {
            *s = rng.uniform(RESET_LOW, RESET_HIGH);
        }
        self.status = EpisodeStatus::Running;
        self.write_obs();
        Ok(&self.obs)
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        let action = action.discrete_in(2)?;
        self.status.check_running()?;
        let [mut x, mut x_dot, mut theta, mut theta_dot] = self.state;
        let force = if action == 1 { FORCE_MAG } else { -FORCE_MAG };
        let costheta = theta.cos();
        let sintheta = theta.sin();

        let temp = (force + POLEMASS_LENGTH * (theta_dot * theta_dot) * sintheta) / TOTAL_MASS;
        let thetaacc = (GRAVITY * sintheta - costheta * temp)
            / (LENGTH * (4.0 / 3.0 - MASSPOLE * (costheta * costheta) / TOTAL_MASS));
        let xacc = temp - POLEMASS_LENGTH * thetaacc * costheta / TOTAL_MASS;

        match self.integrator {
            Integrator::Euler => {
                x += TAU * x_dot;
                x_dot += TAU * xacc;
                theta += TAU * theta_dot;
                theta_dot += TAU * thetaacc;
            }
            Integrator::SemiImplicitEuler => {
                x_dot += TAU * xacc;
                x += TAU * x_dot;
                theta_dot += TAU * thetaacc;
                theta += TAU * theta_dot;
            }
        }
        self.state = [x, x_dot, theta, theta_dot];
        if !self.state.iter().all(|v| v.is_finite()) {
            self.status = EpisodeStatus::Over;
            return Err(EnvError::NonFiniteState(format!(
                "{} state {:?} after action {action}",
                self.id, self.state
            )));
        }

        // Gymnasium: x < -x_threshold or x > x_threshold or theta < -theta_threshold or
        // theta > theta_threshold (the state is finite here, so this is the same test).
        let terminated = !(-X_THRESHOLD..=X_THRESHOLD).contains(&x)
            || !(-THETA_THRESHOLD_RADIANS..=THETA_THRESHOLD_RADIANS).contains(&theta);
        let reward = match (terminated, self.sutton_barto_reward) {
            (false, false) => 1.0,
            (false, true) => 0.0,
            (true, false) => 1.0,
            (true, true) => -1.0,
        };
        if terminated {
            self.status = EpisodeStatus::Over;
        }
        self.write_obs();
        Ok(Step {
            observation: &self.obs,
            reward,
            terminated,
            truncated: false,
        })
    }

    fn state(&self) -> Result<Vec<f64>, EnvError> {
        Ok(self.state.to_vec())
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        check_state(self.id, state, OBS_DIM)?;
        self.state.copy_from_slice(state);
        self.status = EpisodeStatus::Running;
        self.write_obs();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn theta_threshold_is_twelve_degrees() {
        assert!((THETA_THRESHOLD_RADIANS - 12f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn reset_draws_inside_reset_bounds() {
        let mut env = CartPole::v1();
        for seed in 0..50 {
            let obs = env.reset(Some(seed)).unwrap();
            assert!(obs.iter().all(|v| (-0.05..0.05).contains(v)));
        }
    }

    #[test]
    fn pushing_right_accelerates_cart_right() {
        let mut env = CartPole::v1();
        env.set_state(&[0.0; 4]).unwrap();
        let s = env.step(Action::Discrete(1)).unwrap();
        assert_eq!(s.observation[0], 0.0); // Euler: x uses the old velocity
        assert!(s.observation[1] > 0.0);
        assert!(s.observation[3] < 0.0); // the pole falls back
    }

    #[test]
    fn sutton_barto_reward_is_zero_then_minus_one() {
        let mut env = CartPole::v1().with_sutton_barto_reward(true);
        env.set_state(&[0.0; 4]).unwrap();
        assert_eq!(env.step(Action::Discrete(0)).unwrap().reward, 0.0);
        env.set_state(&[0.0, 0.0, 0.25, 0.0]).unwrap();
        let s = env.step(Action::Discrete(0)).unwrap();
        assert!(s.terminated);
        assert_eq!(s.reward, -1.0);
    }
}
