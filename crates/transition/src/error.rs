//! Errors of this crate.

use xlvin_envs::EnvError;

/// What can go wrong outside a forward pass (collecting data, pretraining, files).
#[derive(Debug, thiserror::Error)]
pub enum TransitionError {
    /// The environment failed.
    #[error("environment error: {0}")]
    Env(#[from] EnvError),
    /// The environment's action space is not discrete.
    #[error("the TransE model needs a discrete action space, {0} has {1}")]
    NotDiscrete(String, String),
    /// Observation or action dimensions disagree with the model.
    #[error("shape mismatch: {0}")]
    Shape(String),
    /// No transitions to train on.
    #[error("no transitions collected (episodes = 0?)")]
    Empty,
    /// A configuration value is out of range.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// Pretraining needs gradients.
    #[error("pretraining needs an autodiff device (Device::autodiff()), got {0}")]
    NotAutodiff(String),
    /// The loss became NaN or infinite.
    #[error("the TransE loss is not finite ({0}) at epoch {1}")]
    NonFinite(f64, usize),
    /// A weights file does not exist.
    #[error("weights file not found: {0}")]
    MissingFile(String),
    /// Saving or loading weights failed.
    #[error("record error: {0}")]
    Record(String),
}
