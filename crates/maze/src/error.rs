//! The crate's error type.

use std::path::PathBuf;

/// Everything that can go wrong in this crate. Bad input never panics: it comes back as
/// one of these, with enough context to fix it. Wrapped errors (I/O, JSON, agent) are
/// reachable through `source()` (printed by `anyhow`'s `{:#}`), not repeated in the
/// message.
#[derive(Debug, thiserror::Error)]
pub enum MazeError {
    /// A configuration value is out of range (size too small, probability outside
    /// `[0, 1]`, empty level range, ...).
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// A maze is malformed (wrong shape, start on a wall, goal unreachable, recorded
    /// difficulty that is not the BFS distance, ...).
    #[error("invalid maze: {0}")]
    InvalidMaze(String),
    /// A dataset file is malformed (the JSON parsed but does not describe a dataset).
    #[error("invalid dataset: {0}")]
    InvalidDataset(String),
    /// The generator could not produce enough distinct mazes of one difficulty within its
    /// attempt budget (the level is too hard or too crowded for this size and generator).
    #[error(
        "could only generate {found} of {wanted} distinct mazes of difficulty {difficulty} \
         in {attempts} attempts (size {size}); lower the count or the maximum difficulty"
    )]
    CannotFill {
        /// The difficulty level that could not be filled.
        difficulty: u32,
        /// Mazes found for it.
        found: usize,
        /// Mazes wanted for it.
        wanted: usize,
        /// Attempts made in total.
        attempts: usize,
        /// Maze side length.
        size: usize,
    },
    /// A level asked for has no maze in the requested split.
    #[error("no {split} maze of difficulty {difficulty} in the dataset")]
    EmptyLevel {
        /// Split name (`train` or `test`).
        split: &'static str,
        /// The difficulty level.
        difficulty: u32,
    },
    /// Reading or writing a file failed.
    #[error("{action} {path}")]
    Io {
        /// What was being done (`reading`, `writing`, ...).
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// JSON (de)serialisation failed.
    #[error("invalid JSON in {what}")]
    Json {
        /// What was being (de)serialised, e.g. a file name.
        what: String,
        /// The underlying error.
        source: serde_json::Error,
    },
    /// PNG encoding failed.
    #[error("encoding PNG")]
    Png(#[from] png::EncodingError),
    /// An error of the environment interface.
    #[error(transparent)]
    Env(#[from] xlvin_envs::EnvError),
}

/// Shorthand for this crate's results.
pub type Result<T, E = MazeError> = std::result::Result<T, E>;
