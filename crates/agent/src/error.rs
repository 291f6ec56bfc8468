//! Errors of this crate.

/// What can go wrong building, loading or saving an agent.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AgentError {
    /// A configuration value is out of range or inconsistent.
    #[error("invalid agent configuration: {0}")]
    Config(String),
    /// The pretrained executor could not be loaded.
    #[error("could not load the pretrained executor from {0}")]
    Executor(String),
    /// A weights file does not exist.
    #[error("weights file not found: {0}")]
    MissingFile(String),
    /// Saving or loading weights failed.
    #[error("record error: {0}")]
    Record(String),
}
