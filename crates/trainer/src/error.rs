//! Typed errors of configuration and backend selection (run orchestration uses `anyhow`
//! with context on top of these).

/// Errors a user can cause with a config, a flag or a machine without a GPU.
#[derive(Debug, thiserror::Error)]
pub enum TrainerError {
    /// A config value or command-line override is invalid.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// A value that does not parse (a flag's or a `--set` override's); the message names
    /// the value and what was expected, and a command line's parser adds which flag.
    #[error("{0}")]
    Value(String),
    /// A config file could not be read.
    #[error("cannot read config file {}", path.display())]
    ReadConfig {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The backend was compiled out.
    #[error(
        "backend {backend} is not compiled in: rebuild with `--features {feature}` (a default feature of xlvin-trainer)"
    )]
    BackendDisabled {
        /// The requested backend.
        backend: &'static str,
        /// The cargo feature that enables it.
        feature: &'static str,
    },
    /// wgpu found no usable adapter.
    #[error(
        "no usable wgpu adapter: {0} (install a Vulkan driver, e.g. `apt-get install libvulkan1 mesa-vulkan-drivers`)"
    )]
    NoAdapter(String),
    /// A run directory already holds a run.
    #[error("{0} already holds a run: pass --resume to continue it or --overwrite to start over")]
    RunExists(String),
}
