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
#[derive(Debug, Clone, PartialEq)]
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
                write!(f, "step() called after the episode ended; call reset() first")
            }
            EnvError::NonFiniteState(s) => write!(f, "state is not finite: {s}"),
            EnvError::InvalidState(s) => write!(f, "invalid state: {s}"),
            EnvError::Unsupported(s) => write!(f, "unsupported: {s}"),
            EnvError::UnknownEnv(s) => write!(f, "unknown environment id {s:?}"),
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
        Err(EnvError::Unsupported(format!("{} has no settable state", self.id())))
    }

    /// Sets the internal state (as Gymnasium's `env.unwrapped.state = ...`) and marks the
    /// episode as running from it, so replaying recorded actions from a recorded initial
    /// state reproduces a recorded episode.
    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        let _ = state;
        Err(EnvError::Unsupported(format!("{} has no settable state", self.id())))
    }

    /// The step limit after which `truncated` is set, if any.
    fn max_episode_steps(&self) -> Option<usize> {
        None
    }
}
