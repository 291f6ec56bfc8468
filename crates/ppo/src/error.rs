//! Errors of the PPO crate.

use xlvin_envs::EnvError;

/// Everything that can go wrong while configuring or running PPO.
#[derive(Debug, thiserror::Error)]
pub enum PpoError {
    /// A hyperparameter or regime setting is out of range.
    #[error("invalid PPO configuration: {0}")]
    Config(String),
    /// Buffers or tensors have inconsistent shapes.
    #[error("shape mismatch: {0}")]
    Shape(String),
    /// The environment only supports discrete action spaces here.
    #[error("unsupported environment: {0}")]
    Unsupported(String),
    /// An environment returned an error.
    #[error("environment error: {0}")]
    Env(#[from] EnvError),
    /// Reading or writing a checkpoint failed.
    #[error("checkpoint {path}: {message}")]
    Checkpoint {
        /// The file involved.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A tensor could not be read back from the device.
    #[error("reading a tensor from the device failed: {0}")]
    Readback(String),
    /// The loss or the gradients became NaN or infinite.
    #[error("non-finite values: {0}")]
    NonFinite(String),
}
