//! The environment interface, in Gymnasium's shape.
//!
//! An [`Env`] is reset with an optional seed and stepped with an [`Action`]; each step
//! returns a [`Step`] whose `terminated` and `truncated` flags stay separate (a learner
//! must bootstrap from the value of the next state on truncation, never on termination).
//! Observations are borrowed from a buffer inside the environment, so stepping never
//! allocates.

use std::fmt;

/// An action handed to [`Env::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action<'a> {
    /// The index of a discrete action, in `0..n`.
    Discrete(usize),
    /// A continuous action vector (its length is the action space's dimension).
    Continuous(&'a [f32]),
}

impl From<usize> for Action<'static> {
    fn from(a: usize) -> Self {
        Action::Discrete(a)
    }
}

impl<'a> From<&'a [f32]> for Action<'a> {
    fn from(a: &'a [f32]) -> Self {
        Action::Continuous(a)
    }
}

impl Action<'_> {
    /// The discrete index if it is in `0..n`, else [`EnvError::InvalidAction`] (a
    /// continuous action is invalid for a discrete space).
    #[inline]
    pub fn discrete_in(self, n: usize) -> Result<usize, EnvError> {
        match self {
            Action::Discrete(a) if a < n => Ok(a),
            Action::Discrete(a) => Err(EnvError::InvalidAction(format!(
                "discrete action {a} is not in Discrete({n})"
            ))),
            Action::Continuous(v) => Err(EnvError::InvalidAction(format!(
                "continuous action of length {} given to a Discrete({n}) action space",
                v.len()
            ))),
        }
    }
}

/// An action or observation space.
#[derive(Debug, Clone, PartialEq)]
pub enum Space {
    /// `n` discrete choices `0..n` (Gymnasium's `Discrete(n)`).
    Discrete {
        /// Number of choices.
        n: usize,
    },
    /// A box of `f32` values with per-dimension bounds (Gymnasium's `Box`); `shape`'s
    /// product is `low.len()`; infinite bounds are allowed.
    Box {
        /// Lower bound of each element.
        low: Vec<f32>,
        /// Upper bound of each element.
        high: Vec<f32>,
        /// Shape of the array (e.g. `[4]`, or `[3, 8, 8]` for a maze).
        shape: Vec<usize>,
    },
}

impl Space {
    /// Number of scalar elements (1 for a discrete space).
    pub fn flat_dim(&self) -> usize {
        match self {
            Space::Discrete { .. } => 1,
            Space::Box { low, .. } => low.len(),
        }
    }

    /// A box with the same bounds for every element of a flat vector.
    pub fn uniform_box(low: f32, high: f32, dim: usize) -> Self {
        Space::Box {
            low: vec![low; dim],
            high: vec![high; dim],
            shape: vec![dim],
        }
    }

    /// A flat box with per-element bounds (`low.len()` must equal `high.len()`).
    pub fn flat_box(low: &[f32], high: &[f32]) -> Self {
        debug_assert_eq!(low.len(), high.len());
        Space::Box {
            low: low.to_vec(),
            high: high.to_vec(),
            shape: vec![low.len()],
        }
    }

    /// Whether `x` lies in the space: an index below `n`, or a vector of the right length
    /// inside the bounds (inclusive, as Gymnasium's `Box.contains`).
    pub fn contains(&self, x: &[f32]) -> bool {
        match self {
            Space::Discrete { n } => {
                x.len() == 1 && x[0] >= 0.0 && x[0].fract() == 0.0 && (x[0] as usize) < *n
            }
            Space::Box { low, high, .. } => {
                x.len() == low.len()
                    && x.iter()
                        .zip(low.iter().zip(high))
                        .all(|(v, (lo, hi))| *v >= *lo && *v <= *hi)
            }
        }
    }

    /// Number of discrete choices, or `None` for a box.
    pub fn discrete_n(&self) -> Option<usize> {
        match self {
            Space::Discrete { n } => Some(*n),
            Space::Box { .. } => None,
        }
    }
}

/// What one call of [`Env::step`] returns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<'a> {
    /// The observation after the step (borrowed from the environment).
    pub observation: &'a [f32],
    /// The reward of the transition.
    pub reward: f64,
    /// The episode reached a terminal state of the MDP (do not bootstrap).
    pub terminated: bool,
    /// The episode was cut short, e.g. by a time limit (bootstrap from `observation`).
    pub truncated: bool,
}

impl Step<'_> {
    /// `terminated || truncated`.
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// Errors of environments. Misuse never panics: it returns one of these.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EnvError {
    /// The action is not in the action space.
    InvalidAction(String),
    /// `step` was called before the first `reset`.
    NotReset,
    /// `step` was called after the episode ended, without a `reset`.
    EpisodeOver,
    /// The state became NaN or infinite.
    NonFiniteState(String),
    /// A state handed to `set_state` is malformed (wrong length, non-finite, ...).
    InvalidState(String),
    /// The environment does not support the requested operation.
    Unsupported(String),
    /// No environment is registered under this id.
    UnknownEnv(String),
}

impl fmt::Display for EnvError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnvError::InvalidAction(s) => write!(f, "invalid action: {s}"),
            EnvError::NotReset => write!(f, "step() called before reset()"),
            EnvError::EpisodeOver => {
                write!(
                    f,
                    "step() called after the episode ended; call reset() first"
                )
            }
            EnvError::NonFiniteState(s) => write!(f, "state is not finite: {s}"),
            EnvError::InvalidState(s) => write!(f, "invalid state: {s}"),
            EnvError::Unsupported(s) => write!(f, "unsupported: {s}"),
            EnvError::UnknownEnv(s) => {
                let known: Vec<&str> = crate::registry::ids().collect();
                write!(
                    f,
                    "unknown environment id {s:?} (known: {})",
                    known.join(", ")
                )
            }
        }
    }
}

impl std::error::Error for EnvError {}

/// A reinforcement-learning environment in Gymnasium's shape.
///
/// Object safe: the trainer holds `Box<dyn Env + Send>` chosen by id at run time.
pub trait Env {
    /// Gymnasium's id, e.g. `"CartPole-v1"`.
    fn id(&self) -> &str;

    /// The action space.
    fn action_space(&self) -> &Space;

    /// The observation space.
    fn observation_space(&self) -> &Space;

    /// Starts a new episode. `Some(seed)` reseeds the environment's random number
    /// generator first (as Gymnasium's `reset(seed=...)`); `None` continues its stream.
    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError>;

    /// Advances one step.
    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError>;

    /// The internal physical state (e.g. CartPole's `[x, x_dot, theta, theta_dot]`), as
    /// float64, in Gymnasium's order. Environments without one return `Unsupported`.
    fn state(&self) -> Result<Vec<f64>, EnvError> {
        Err(EnvError::Unsupported(format!(
            "{} has no settable state",
            self.id()
        )))
    }

    /// Sets the internal state (as Gymnasium's `env.unwrapped.state = ...`) and marks the
    /// episode as running from it, so replaying recorded actions from a recorded initial
    /// state reproduces a recorded episode.
    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        let _ = state;
        Err(EnvError::Unsupported(format!(
            "{} has no settable state",
            self.id()
        )))
    }

    /// The step limit after which `truncated` is set, if any.
    fn max_episode_steps(&self) -> Option<usize> {
        None
    }
}

/// A boxed environment is an environment (so wrappers such as
/// [`TimeLimit`](crate::TimeLimit) can wrap `Box<dyn Env + Send>`).
impl<E: Env + ?Sized> Env for Box<E> {
    fn id(&self) -> &str {
        (**self).id()
    }
    fn action_space(&self) -> &Space {
        (**self).action_space()
    }
    fn observation_space(&self) -> &Space {
        (**self).observation_space()
    }
    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        (**self).reset(seed)
    }
    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        (**self).step(action)
    }
    fn state(&self) -> Result<Vec<f64>, EnvError> {
        (**self).state()
    }
    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        (**self).set_state(state)
    }
    fn max_episode_steps(&self) -> Option<usize> {
        (**self).max_episode_steps()
    }
}

/// Where an environment is in its episode; shared by the environments of this crate to
/// turn misuse into [`EnvError`]s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EpisodeStatus {
    /// Never reset.
    #[default]
    NotReset,
    /// An episode is running: `step` is allowed.
    Running,
    /// The episode ended (terminated, truncated, or its state became non-finite).
    Over,
}

impl EpisodeStatus {
    /// `Ok` while running, else the matching error.
    #[inline]
    pub fn check_running(self) -> Result<(), EnvError> {
        match self {
            EpisodeStatus::Running => Ok(()),
            EpisodeStatus::NotReset => Err(EnvError::NotReset),
            EpisodeStatus::Over => Err(EnvError::EpisodeOver),
        }
    }
}

/// Checks that a state handed to `set_state` has `expected` finite elements.
pub fn check_state(env_id: &str, state: &[f64], expected: usize) -> Result<(), EnvError> {
    if state.len() != expected {
        return Err(EnvError::InvalidState(format!(
            "{env_id} expects a state of {expected} values, got {}",
            state.len()
        )));
    }
    if let Some(i) = state.iter().position(|v| !v.is_finite()) {
        return Err(EnvError::InvalidState(format!(
            "{env_id} state element {i} is {} (not finite)",
            state[i]
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn discrete_in_accepts_only_indices_below_n() {
        assert_eq!(Action::Discrete(1).discrete_in(2), Ok(1));
        assert!(matches!(
            Action::Discrete(2).discrete_in(2),
            Err(EnvError::InvalidAction(_))
        ));
        assert!(matches!(
            Action::Continuous(&[0.0]).discrete_in(2),
            Err(EnvError::InvalidAction(_))
        ));
    }

    #[test]
    fn box_contains_checks_length_and_inclusive_bounds() {
        let s = Space::flat_box(&[-1.0, f32::NEG_INFINITY], &[1.0, f32::INFINITY]);
        assert_eq!(s.flat_dim(), 2);
        assert_eq!(s.discrete_n(), None);
        assert!(s.contains(&[1.0, -1e30]));
        assert!(!s.contains(&[1.5, 0.0]));
        assert!(!s.contains(&[0.0]));
        assert!(!s.contains(&[f32::NAN, 0.0]));
        let d = Space::Discrete { n: 3 };
        assert!(d.contains(&[2.0]) && !d.contains(&[3.0]) && !d.contains(&[0.5]));
        assert_eq!(Space::uniform_box(0.0, 1.0, 5).flat_dim(), 5);
    }

    #[test]
    fn status_maps_to_misuse_errors() {
        assert_eq!(EpisodeStatus::Running.check_running(), Ok(()));
        assert_eq!(
            EpisodeStatus::NotReset.check_running(),
            Err(EnvError::NotReset)
        );
        assert_eq!(
            EpisodeStatus::Over.check_running(),
            Err(EnvError::EpisodeOver)
        );
    }

    #[test]
    fn check_state_rejects_wrong_length_and_non_finite() {
        assert!(check_state("X", &[0.0, 1.0], 2).is_ok());
        assert!(matches!(
            check_state("X", &[0.0], 2),
            Err(EnvError::InvalidState(_))
        ));
        assert!(matches!(
            check_state("X", &[0.0, f64::NAN], 2),
            Err(EnvError::InvalidState(_))
        ));
    }
}
