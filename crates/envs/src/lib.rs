//! Gymnasium-faithful environments in pure Rust (placeholder, being written).
#![deny(missing_docs)]

pub mod core;
pub use crate::core::{Action, Env, EnvError, Space, Step};
pub mod lunar_lander;
