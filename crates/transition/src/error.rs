//! Errors of this crate.
//!
//! A variant caused by another error keeps it as its [`source`](std::error::Error::source)
//! and does not repeat it in its own message, so `{:#}` of an `anyhow` chain names every
//! cause once.

use burn::store::RecordError;
use xlvin_envs::EnvError;

/// What can go wrong outside a forward pass (collecting data, pretraining, files).
#[derive(Debug, thiserror::Error)]
pub enum TransitionError {
    /// The environment failed.
    #[error("an environment failed")]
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
    /// Saving or loading a weights record (burnpack file) failed.
    #[error("{operation} the weights record {path} failed")]
    Record {
        /// `"saving"` or `"loading"`.
        operation: &'static str,
        /// The file.
        path: String,
        /// burn's error.
        #[source]
        source: RecordError,
    },
}

#[cfg(test)]
mod tests {
    use std::error::Error;

    use super::*;

    #[test]
    fn a_record_error_names_the_file_once_and_keeps_burns_error_as_source() {
        let err = TransitionError::Record {
            operation: "loading",
            path: "latent.bpk".into(),
            source: RecordError::Validation("shape mismatch".into()),
        };
        assert_eq!(
            err.to_string(),
            "loading the weights record latent.bpk failed"
        );
        let source = err.source().expect("burn's error is the source");
        assert_eq!(
            source.to_string(),
            "Record validation error: shape mismatch"
        );
    }

    #[test]
    fn an_environment_error_is_the_source_not_part_of_the_message() {
        let err = TransitionError::from(EnvError::NotReset);
        assert_eq!(err.to_string(), "an environment failed");
        assert!(err.source().is_some());
    }
}
