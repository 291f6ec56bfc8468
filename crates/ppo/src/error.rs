//! Errors of the PPO crate.
//!
//! A variant caused by another error keeps it as its [`source`](std::error::Error::source)
//! and does not repeat it in its own message, so `{:#}` of an `anyhow` chain names every
//! cause once: `reading checkpoint ckpt/state.json failed: No such file or directory`.

use burn::tensor::TensorReadError;
use xlvin_envs::EnvError;

/// A boxed error from a file, serialisation or record library, kept as a source.
pub type BoxedSource = Box<dyn std::error::Error + Send + Sync + 'static>;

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
    #[error("an environment failed")]
    Env(#[from] EnvError),
    /// A checkpoint file (or its directory) could not be written, read or parsed.
    #[error("{operation} checkpoint {path} failed")]
    CheckpointFile {
        /// What was being done: `"creating"`, `"writing"`, `"reading"`, `"parsing"`, ...
        operation: &'static str,
        /// The file or directory involved.
        path: String,
        /// The file system, JSON or record error.
        #[source]
        source: BoxedSource,
    },
    /// A checkpoint was read but does not fit this run.
    #[error("checkpoint {path}: {message}")]
    Checkpoint {
        /// The file involved.
        path: String,
        /// What does not fit.
        message: String,
    },
    /// A tensor could not be read back from the device.
    #[error("reading {what} from the device failed")]
    Readback {
        /// The tensor, e.g. `"the update statistics"`.
        what: &'static str,
        /// burn's error.
        #[source]
        source: TensorReadError,
    },
    /// The loss or the gradients became NaN or infinite.
    #[error("non-finite values: {0}")]
    NonFinite(String),
}

impl PpoError {
    /// Wraps a failed read-back of `what` (for `map_err`).
    pub(crate) fn readback<E: Into<TensorReadError>>(what: &'static str) -> impl FnOnce(E) -> Self {
        move |source| PpoError::Readback {
            what,
            source: source.into(),
        }
    }

    /// Wraps a failed `operation` on the checkpoint file `path` (for `map_err`).
    pub(crate) fn checkpoint_file<E: Into<BoxedSource>>(
        operation: &'static str,
        path: &std::path::Path,
    ) -> impl FnOnce(E) -> Self {
        let path = path.display().to_string();
        move |source| PpoError::CheckpointFile {
            operation,
            path,
            source: source.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::error::Error;

    use super::*;

    #[test]
    fn a_checkpoint_file_error_names_the_file_once_and_keeps_its_cause_as_source() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "no such file");
        let err = PpoError::checkpoint_file("reading", std::path::Path::new("ckpt/state.json"))(io);
        assert_eq!(err.to_string(), "reading checkpoint ckpt/state.json failed");
        let source = err.source().expect("the io error is the source");
        assert_eq!(source.to_string(), "no such file");
    }

    #[test]
    fn an_environment_error_is_the_source_not_part_of_the_message() {
        let err = PpoError::from(EnvError::NotReset);
        assert_eq!(err.to_string(), "an environment failed");
        let source = err.source().expect("the environment error is the source");
        assert_eq!(source.to_string(), "step() called before reset()");
    }

    #[test]
    fn ppo_errors_cross_threads_and_convert_into_boxed_errors() {
        fn send_sync_static<T: Send + Sync + 'static>() {}
        send_sync_static::<PpoError>();
        let boxed: BoxedSource = PpoError::Config("x".into()).into();
        assert_eq!(boxed.to_string(), "invalid PPO configuration: x");
    }
}
