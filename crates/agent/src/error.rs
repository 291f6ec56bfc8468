//! Errors of this crate.

use std::path::PathBuf;

/// What can go wrong building, loading or saving an agent. Each variant names its cause
/// once and keeps the underlying error as its [`source`](std::error::Error::source).
#[derive(Debug, thiserror::Error)]
pub enum AgentError {
    /// A configuration value is out of range or inconsistent.
    #[error("invalid agent configuration: {0}")]
    Config(String),
    /// The pretrained executor could not be loaded.
    #[error("could not load the pretrained executor from {}", dir.display())]
    Executor {
        /// The executor directory.
        dir: PathBuf,
        /// Why.
        #[source]
        source: xlvin_executor::ExecutorError,
    },
    /// A weights file does not exist.
    #[error("weights file not found: {}", .0.display())]
    MissingFile(PathBuf),
    /// Saving or loading weights failed.
    #[error("{action} {}", path.display())]
    Record {
        /// `"saving"` or `"loading"`.
        action: &'static str,
        /// The weights file.
        path: PathBuf,
        /// Why.
        #[source]
        source: burn::store::RecordError,
    },
}
