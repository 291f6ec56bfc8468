//! Acrobot (`Acrobot-v1`): Gymnasium 1.x's `AcrobotEnv` with the "book" dynamics, bit
//! for bit.
//!
//! Source: `gymnasium/envs/classic_control/acrobot.py` (Gymnasium 1.4.0, from RLPy), after
//! Sutton (1996) and Sutton & Barto's book. The float64 arithmetic follows Gymnasium's
//! `_dsdt`, `rk4`, `wrap` and `bound` in expression order. Replaying Gymnasium's
//! recordings step by step, 1684 of 1686 transitions are bit-identical; the other two
//! differ in the last bits of the state, which the chaotic dynamics grow to at most
//! 2.6e-13 within an episode; observations (float32), rewards and flags stay identical.
//! The differences look like single-ulp differences of the elementary functions (numpy's
//! vectorised float64 `cos`/`sin` against the platform libm): for one of the two steps,
//! moving a single `cos` result by one ulp reproduces Gymnasium exactly.
//!
//! ## Description
//! Two links hang in a chain from a fixed pivot; the joint between them is actuated.
//! The goal is to swing the free end above the height of one link above the pivot.
//!
//! ## Action space: `Discrete(3)`
//! | Action | Torque on the middle joint (`AVAIL_TORQUE`) | Unit |
//! |---|---|---|
//! | 0 | -1 | N·m |
//! | 1 | 0 | N·m |
//! | 2 | +1 | N·m |
//!
//! ## Observation space: `Box(6,)`, float32
//! | Index | Observation | Min | Max | Unit |
//! |---|---|---|---|---|
//! | 0 | `cos(theta1)` | -1 | 1 | |
//! | 1 | `sin(theta1)` | -1 | 1 | |
//! | 2 | `cos(theta2)` | -1 | 1 | |
//! | 3 | `sin(theta2)` | -1 | 1 | |
//! | 4 | angular velocity of `theta1` | -12.566 (`-MAX_VEL_1` = -4π) | 12.566 | rad/s |
//! | 5 | angular velocity of `theta2` | -28.274 (`-MAX_VEL_2` = -9π) | 28.274 | rad/s |
//!
//! `theta1` is the angle of the first link (0 = pointing down), `theta2` the angle of the
//! second link relative to the first. The internal state is
//! `[theta1, theta2, dtheta1, dtheta2]` in float64; angles are wrapped into `[-π, π]` and
//! velocities clipped to `±MAX_VEL_*` after each step.
//!
//! ## Dynamics
//! One step integrates the book equations (`book_or_nips = "book"`) with one classic
//! Runge–Kutta (RK4) step over `DT` = 0.2 s. Links: lengths `LINK_LENGTH_1/2` = 1 m,
//! masses `LINK_MASS_1/2` = 1 kg, centres of mass at `LINK_COM_POS_1/2` = 0.5 m, moments
//! of inertia `LINK_MOI` = 1 kg·m², `g` = 9.8 m/s². No torque noise
//! (`torque_noise_max = 0`).
//!
//! ## Rewards
//! -1 on every step that does not reach the goal, 0 on the step that reaches it.
//!
//! ## Starting state
//! All four state variables uniform in `(-0.1, 0.1)`, cast to float32 (Gymnasium does
//! `uniform(-0.1, 0.1, size=4).astype(np.float32)`), drawn with numpy's PCG64
//! ([`NumpyRng`]).
//!
//! ## Episode end
//! - Termination: `-cos(theta1) - cos(theta2 + theta1) > 1.0` (the free end is above the
//!   line one link length above the pivot).
//! - Truncation (by [`TimeLimit`](crate::TimeLimit) from [`make`](crate::make)): 500 steps.
//!   Reward threshold -100.

use std::f64::consts::PI;

use crate::core::{Action, Env, EnvError, EpisodeStatus, Space, Step, check_state};
use crate::rng::NumpyRng;

/// Integration time per step, s.
pub const DT: f64 = 0.2;
/// Length of link 1, m.
pub const LINK_LENGTH_1: f64 = 1.0;
/// Length of link 2, m.
pub const LINK_LENGTH_2: f64 = 1.0;
/// Mass of link 1, kg.
pub const LINK_MASS_1: f64 = 1.0;
/// Mass of link 2, kg.
pub const LINK_MASS_2: f64 = 1.0;
/// Position of the centre of mass of link 1, m.
pub const LINK_COM_POS_1: f64 = 0.5;
/// Position of the centre of mass of link 2, m.
pub const LINK_COM_POS_2: f64 = 0.5;
/// Moment of inertia of both links, kg·m².
pub const LINK_MOI: f64 = 1.0;
/// Gravity used by the dynamics, m/s².
pub const GRAVITY: f64 = 9.8;
/// Velocity limit of joint 1: `4 * pi` rad/s.
pub const MAX_VEL_1: f64 = 4.0 * PI;
/// Velocity limit of joint 2: `9 * pi` rad/s.
pub const MAX_VEL_2: f64 = 9.0 * PI;
/// Torque of each action, N·m.
pub const AVAIL_TORQUE: [f64; 3] = [-1.0, 0.0, 1.0];
/// Bound of the uniform initial-state distribution.
pub const RESET_LOW: f64 = -0.1;
/// Upper bound of the uniform initial-state distribution.
pub const RESET_HIGH: f64 = 0.1;
/// Observation dimension.
pub const OBS_DIM: usize = 6;
/// State dimension.
pub const STATE_DIM: usize = 4;

/// Which equations of motion to use (Gymnasium's `book_or_nips`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dynamics {
    /// Sutton & Barto's book (Gymnasium's default, `"book"`).
    #[default]
    Book,
    /// The NeurIPS 1995 paper's equations, which omit a term (`"nips"`).
    Nips,
}

/// The acrobot environment (see the [module docs](self)).
#[derive(Debug, Clone)]
pub struct Acrobot {
    state: [f64; STATE_DIM],
    obs: [f32; OBS_DIM],
    rng: Option<NumpyRng>,
    status: EpisodeStatus,
    dynamics: Dynamics,
    action_space: Space,
    observation_space: Space,
}

impl Default for Acrobot {
    fn default() -> Self {
        Self::new()
    }
}

impl Acrobot {
    /// `Acrobot-v1` without its time limit (use [`make`](crate::make) for the 500-step
    /// limit).
    pub fn new() -> Self {
        let high = [1.0, 1.0, 1.0, 1.0, MAX_VEL_1 as f32, MAX_VEL_2 as f32];
        let low = high.map(|h| -h);
        Self {
            state: [0.0; STATE_DIM],
            obs: [0.0; OBS_DIM],
            rng: None,
            status: EpisodeStatus::NotReset,
            dynamics: Dynamics::Book,
            action_space: Space::Discrete { n: 3 },
            observation_space: Space::flat_box(&low, &high),
        }
    }

    /// Chooses the equations of motion.
    pub fn with_dynamics(mut self, dynamics: Dynamics) -> Self {
        self.dynamics = dynamics;
        self
    }

    /// Gymnasium's `_dsdt` on the state augmented with the torque `a`; the derivative of
    /// the torque (0) is left out.
    #[inline(always)]
    fn dsdt(&self, s: &[f64; STATE_DIM], a: f64) -> [f64; STATE_DIM] {
        let m1 = LINK_MASS_1;
        let m2 = LINK_MASS_2;
        let l1 = LINK_LENGTH_1;
        let lc1 = LINK_COM_POS_1;
        let lc2 = LINK_COM_POS_2;
        let i1 = LINK_MOI;
        let i2 = LINK_MOI;
        let g = GRAVITY;
        let [theta1, theta2, dtheta1, dtheta2] = *s;
        let cos_t2 = theta2.cos();
        let sin_t2 = theta2.sin();
        let d1 = m1 * (lc1 * lc1) + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * cos_t2) + i1 + i2;
        let d2 = m2 * (lc2 * lc2 + l1 * lc2 * cos_t2) + i2;
        let phi2 = m2 * lc2 * g * (theta1 + theta2 - PI / 2.0).cos();
        let phi1 = -m2 * l1 * lc2 * (dtheta2 * dtheta2) * sin_t2
            - 2.0 * m2 * l1 * lc2 * dtheta2 * dtheta1 * sin_t2
            + (m1 * lc1 + m2 * l1) * g * (theta1 - PI / 2.0).cos()
            + phi2;
        let ddtheta2 = match self.dynamics {
            Dynamics::Book => {
                (a + d2 / d1 * phi1 - m2 * l1 * lc2 * (dtheta1 * dtheta1) * sin_t2 - phi2)
                    / (m2 * (lc2 * lc2) + i2 - (d2 * d2) / d1)
            }
            Dynamics::Nips => {
                (a + d2 / d1 * phi1 - phi2) / (m2 * (lc2 * lc2) + i2 - (d2 * d2) / d1)
            }
        };
        let ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
        [dtheta1, dtheta2, ddtheta1, ddtheta2]
    }

    /// One step of Gymnasium's `rk4(derivs, y0, [0, dt])`.
    #[inline(always)]
    fn rk4(&self, y0: &[f64; STATE_DIM], a: f64) -> [f64; STATE_DIM] {
        let dt = DT - 0.0;
        let dt2 = dt / 2.0;
        let add = |y: &[f64; STATE_DIM], h: f64, k: &[f64; STATE_DIM]| -> [f64; STATE_DIM] {
            std::array::from_fn(|i| y[i] + h * k[i])
        };
        let k1 = self.dsdt(y0, a);
        let k2 = self.dsdt(&add(y0, dt2, &k1), a);
        let k3 = self.dsdt(&add(y0, dt2, &k2), a);
        let k4 = self.dsdt(&add(y0, dt, &k3), a);
        std::array::from_fn(|i| y0[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    #[inline]
    fn write_obs(&mut self) {
        let s = self.state;
        self.obs = [
            s[0].cos() as f32,
            s[0].sin() as f32,
            s[1].cos() as f32,
            s[1].sin() as f32,
            s[2] as f32,
            s[3] as f32,
        ];
    }

    #[inline]
    fn terminal(&self) -> bool {
        let s = self.state;
        -s[0].cos() - (s[1] + s[0]).cos() > 1.0
    }
}

/// Gymnasium's `wrap(x, m, M)`: shifts `x` by multiples of `M - m` into `[m, M]`.
#[inline]
pub fn wrap(mut x: f64, m: f64, big_m: f64) -> f64 {
    let diff = big_m - m;
    while x > big_m {
        x -= diff;
    }
    while x < m {
        x += diff;
    }
    x
}

/// Gymnasium's `bound(x, m, M)`: `min(max(x, m), M)` with Python's `min`/`max`.
#[inline]
pub fn bound(x: f64, m: f64, big_m: f64) -> f64 {
    // Python's max(x, m) returns x unless m > x; min(y, M) returns y unless M < y.
    let y = if m > x { m } else { x };
    if big_m < y { big_m } else { y }
}

impl Env for Acrobot {
    fn id(&self) -> &str {
        "Acrobot-v1"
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
            // `.astype(np.float32)`; the state becomes float64 after the first step.
            *s = f64::from(rng.uniform(RESET_LOW, RESET_HIGH) as f32);
        }
        self.status = EpisodeStatus::Running;
        self.write_obs();
        Ok(&self.obs)
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        let action = action.discrete_in(3)?;
        self.status.check_running()?;
        let torque = AVAIL_TORQUE[action];
        let mut ns = self.rk4(&self.state, torque);
        ns[0] = wrap(ns[0], -PI, PI);
        ns[1] = wrap(ns[1], -PI, PI);
        ns[2] = bound(ns[2], -MAX_VEL_1, MAX_VEL_1);
        ns[3] = bound(ns[3], -MAX_VEL_2, MAX_VEL_2);
        if !ns.iter().all(|v| v.is_finite()) {
            self.state = ns;
            self.status = EpisodeStatus::Over;
            return Err(EnvError::NonFiniteState(format!(
                "Acrobot-v1 state {ns:?} after action {action}"
            )));
        }
        self.state = ns;
        let terminated = self.terminal();
        let reward = if terminated { 0.0 } else { -1.0 };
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
        check_state("Acrobot-v1", state, STATE_DIM)?;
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
    fn wrap_maps_into_interval() {
        assert_eq!(wrap(0.5, -PI, PI), 0.5);
        assert!((wrap(3.0 * PI + 0.1, -PI, PI) - (PI + 0.1 - 2.0 * PI)).abs() < 1e-12);
        assert!((wrap(-PI - 0.25, -PI, PI) - (PI - 0.25)).abs() < 1e-12);
    }

    #[test]
    fn bound_clips_like_python_min_max() {
        assert_eq!(bound(5.0, -1.0, 1.0), 1.0);
        assert_eq!(bound(-5.0, -1.0, 1.0), -1.0);
        assert_eq!(bound(0.25, -1.0, 1.0), 0.25);
    }

    #[test]
    fn hanging_still_stays_still_without_torque() {
        let mut env = Acrobot::new();
        env.set_state(&[0.0; 4]).unwrap();
        let s = env.step(Action::Discrete(1)).unwrap();
        assert_eq!(s.reward, -1.0);
        assert!(!s.terminated);
        assert!(s.observation[4].abs() < 1e-12 && s.observation[5].abs() < 1e-12);
    }

    #[test]
    fn upright_state_is_terminal_with_zero_reward() {
        let mut env = Acrobot::new();
        env.set_state(&[PI, 0.0, 0.0, 0.0]).unwrap();
        let s = env.step(Action::Discrete(1)).unwrap();
        assert!(s.terminated);
        assert_eq!(s.reward, 0.0);
    }
}
