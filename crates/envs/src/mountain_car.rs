//! Mountain car (`MountainCar-v0`): Gymnasium 1.x's `MountainCarEnv` (discrete actions),
//! bit for bit.
//!
//! Source: `gymnasium/envs/classic_control/mountain_car.py` (Gymnasium 1.4.0), after
//! Moore (1990) and Sutton's `MountainCar1.cp`.
//!
//! ## Description
//! A car sits at the bottom of a sinusoidal valley (height `sin(3 x) * 0.45 + 0.55`); its
//! engine is too weak to drive straight up, so it must rock back and forth to reach the
//! flag on the right hill.
//!
//! ## Action space: `Discrete(3)`
//! | Action | Meaning |
//! |---|---|
//! | 0 | accelerate to the left |
//! | 1 | do not accelerate |
//! | 2 | accelerate to the right |
//!
//! ## Observation space: `Box(2,)`, float32
//! | Index | Observation | Min | Max | Unit |
//! |---|---|---|---|---|
//! | 0 | position of the car along the x-axis | -1.2 (`MIN_POSITION`) | 0.6 (`MAX_POSITION`) | position (m) |
//! | 1 | velocity of the car | -0.07 (`-MAX_SPEED`) | 0.07 | m per step |
//!
//! ## Dynamics
//! `velocity += (action - 1) * FORCE + cos(3 * position) * (-GRAVITY)`, clipped to
//! `±MAX_SPEED`; `position += velocity`, clipped to `[MIN_POSITION, MAX_POSITION]`; at the
//! left wall (`position == MIN_POSITION` with negative velocity) the velocity is set to 0
//! (an inelastic collision). `FORCE` = 0.001, `GRAVITY` = 0.0025.
//!
//! ## Rewards
//! -1 on every step, including the one that reaches the goal.
//!
//! ## Starting state
//! Position uniform in `[-0.6, -0.4)` (`np_random.uniform(-0.6, -0.4)`, numpy's PCG64
//! via [`NumpyRng`]), velocity 0.
//!
//! ## Episode end
//! - Termination: `position >= GOAL_POSITION` (0.5) and `velocity >= GOAL_VELOCITY` (0).
//! - Truncation (by [`TimeLimit`](crate::TimeLimit) from [`make`](crate::make)): 200 steps.
//!   Reward threshold -110.

use crate::core::{Action, Env, EnvError, EpisodeStatus, Space, Step, check_state};
use crate::rng::NumpyRng;

/// Left end of the track, m.
pub const MIN_POSITION: f64 = -1.2;
/// Right end of the track, m.
pub const MAX_POSITION: f64 = 0.6;
/// Speed limit, m per step.
pub const MAX_SPEED: f64 = 0.07;
/// Position of the flag, m.
pub const GOAL_POSITION: f64 = 0.5;
/// Minimal velocity at the flag to terminate (Gymnasium's `goal_velocity` default).
pub const GOAL_VELOCITY: f64 = 0.0;
/// Engine force per step.
pub const FORCE: f64 = 0.001;
/// Gravity factor per step.
pub const GRAVITY: f64 = 0.0025;
/// Lower bound of the initial position.
pub const RESET_LOW: f64 = -0.6;
/// Upper bound of the initial position.
pub const RESET_HIGH: f64 = -0.4;
/// Observation (and state) dimension.
pub const OBS_DIM: usize = 2;

/// The mountain-car environment (see the [module docs](self)).
#[derive(Debug, Clone)]
pub struct MountainCar {
    state: [f64; OBS_DIM],
    obs: [f32; OBS_DIM],
    rng: Option<NumpyRng>,
    status: EpisodeStatus,
    goal_velocity: f64,
    action_space: Space,
    observation_space: Space,
}

impl Default for MountainCar {
    fn default() -> Self {
        Self::new()
    }
}

impl MountainCar {
    /// `MountainCar-v0` without its time limit (use [`make`](crate::make) for the 200-step
    /// limit).
    pub fn new() -> Self {
        let low = [MIN_POSITION as f32, -MAX_SPEED as f32];
        let high = [MAX_POSITION as f32, MAX_SPEED as f32];
        Self {
            state: [0.0; OBS_DIM],
            obs: [0.0; OBS_DIM],
            rng: None,
            status: EpisodeStatus::NotReset,
            goal_velocity: GOAL_VELOCITY,
            action_space: Space::Discrete { n: 3 },
            observation_space: Space::flat_box(&low, &high),
        }
    }

    /// Gymnasium's `goal_velocity` argument.
    pub fn with_goal_velocity(mut self, goal_velocity: f64) -> Self {
        self.goal_velocity = goal_velocity;
        self
    }

    #[inline]
    fn write_obs(&mut self) {
        self.obs = [self.state[0] as f32, self.state[1] as f32];
    }
}

/// `np.clip(x, lo, hi)` for scalars: `min(max(x, lo), hi)`, NaN propagating (so a NaN
/// state is detected, not clipped away).
#[inline]
fn clip(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() { x } else { x.max(lo).min(hi) }
}

impl Env for MountainCar {
    fn id(&self) -> &str {
        "MountainCar-v0"
    }

    fn action_space(&self) -> &Space {
        &self.action_space
    }

    fn observation_space(&self) -> &Space {
        &self.observation_space
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        let rng = NumpyRng::for_reset(&mut self.rng, seed);
        self.state = [rng.uniform(RESET_LOW, RESET_HIGH), 0.0];
        self.status = EpisodeStatus::Running;
        self.write_obs();
        Ok(&self.obs)
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        let action = action.discrete_in(3)?;
        self.status.check_running()?;
        let [mut position, mut velocity] = self.state;
        velocity += (action as f64 - 1.0) * FORCE + (3.0 * position).cos() * (-GRAVITY);
        velocity = clip(velocity, -MAX_SPEED, MAX_SPEED);
        position += velocity;
        position = clip(position, MIN_POSITION, MAX_POSITION);
        if position == MIN_POSITION && velocity < 0.0 {
            velocity = 0.0;
        }
        self.state = [position, velocity];
        if !(position.is_finite() && velocity.is_finite()) {
            self.status = EpisodeStatus::Over;
            return Err(EnvError::NonFiniteState(format!(
                "MountainCar-v0 state {:?} after action {action}",
                self.state
            )));
        }
        let terminated = position >= GOAL_POSITION && velocity >= self.goal_velocity;
        if terminated {
            self.status = EpisodeStatus::Over;
        }
        self.write_obs();
        Ok(Step {
            observation: &self.obs,
            reward: -1.0,
            terminated,
            truncated: false,
        })
    }

    fn state(&self) -> Result<Vec<f64>, EnvError> {
        Ok(self.state.to_vec())
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        check_state("MountainCar-v0", state, OBS_DIM)?;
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
    fn left_wall_stops_the_car() {
        let mut env = MountainCar::new();
        env.set_state(&[MIN_POSITION, -MAX_SPEED]).unwrap();
        let s = env.step(Action::Discrete(0)).unwrap();
        assert_eq!(s.observation, &[MIN_POSITION as f32, 0.0]);
    }

    #[test]
    fn speed_is_clipped() {
        let mut env = MountainCar::new();
        env.set_state(&[-0.5, MAX_SPEED]).unwrap();
        let s = env.step(Action::Discrete(2)).unwrap();
        assert!(f64::from(s.observation[1]) <= MAX_SPEED as f32 as f64);
    }

    #[test]
    fn reaching_the_flag_terminates_with_minus_one() {
        let mut env = MountainCar::new();
        env.set_state(&[0.49, 0.05]).unwrap();
        let s = env.step(Action::Discrete(2)).unwrap();
        assert!(s.terminated);
        assert_eq!(s.reward, -1.0);
    }
}
