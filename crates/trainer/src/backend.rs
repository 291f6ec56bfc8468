//! Choosing the burn backend at run time.
//!
//! `cpu` means the faster CPU backend for PPO-sized networks, measured with the criterion
//! bench `crates/ppo/benches/ppo_update.rs` (see `docs/ppo.md`): [`CPU_BACKEND`]. `flex`
//! and `ndarray` name a CPU backend explicitly, `wgpu` the GPU (or software Vulkan).
//! NdArray and wgpu are cargo features of this crate (on by default); asking for one that
//! is compiled out is a clear error, not a panic.

use std::fmt;
use std::str::FromStr;

use burn::tensor::Device;
use serde::{Deserialize, Serialize};

use crate::error::TrainerError;

/// A backend as named on the command line or in a config.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BackendChoice {
    /// The faster CPU backend ([`CPU_BACKEND`]).
    #[default]
    Cpu,
    /// burn's pure-Rust Flex backend.
    Flex,
    /// The (deprecated) NdArray backend.
    Ndarray,
    /// wgpu (Vulkan, Metal, DX12 or WebGPU; lavapipe in CI).
    Wgpu,
}

/// What `cpu` resolves to: Flex, the faster of the two CPU backends on the PPO update
/// (measured; see `docs/ppo.md`).
pub const CPU_BACKEND: BackendChoice = BackendChoice::Flex;

impl BackendChoice {
    /// `cpu` replaced by the concrete CPU backend.
    pub fn resolve(self) -> BackendChoice {
        match self {
            BackendChoice::Cpu => CPU_BACKEND,
            other => other,
        }
    }

    /// The plain (inference) device of this backend. For wgpu this runs a tiny probe so a
    /// machine without any adapter gets [`TrainerError::NoAdapter`] instead of a panic
    /// later.
    pub fn device(self) -> Result<Device, TrainerError> {
        match self.resolve() {
            BackendChoice::Cpu | BackendChoice::Flex => Ok(Device::flex()),
            BackendChoice::Ndarray => ndarray_device(),
            BackendChoice::Wgpu => wgpu_device(),
        }
    }

    /// The device with autodiff, for training.
    pub fn train_device(self) -> Result<Device, TrainerError> {
        Ok(self.device()?.autodiff())
    }

    /// The name used in configs and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            BackendChoice::Cpu => "cpu",
            BackendChoice::Flex => "flex",
            BackendChoice::Ndarray => "ndarray",
            BackendChoice::Wgpu => "wgpu",
        }
    }
}

impl fmt::Display for BackendChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for BackendChoice {
    type Err = TrainerError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "cpu" => Ok(BackendChoice::Cpu),
            "flex" => Ok(BackendChoice::Flex),
            "ndarray" => Ok(BackendChoice::Ndarray),
            "wgpu" | "gpu" => Ok(BackendChoice::Wgpu),
            _ => Err(TrainerError::Value(format!(
                "unknown backend {s:?} (expected cpu, flex, ndarray or wgpu)"
            ))),
        }
    }
}

#[cfg(feature = "ndarray")]
#[allow(deprecated)] // NdArray is deprecated in burn 0.22 but kept selectable for comparison.
fn ndarray_device() -> Result<Device, TrainerError> {
    Ok(Device::ndarray())
}

#[cfg(not(feature = "ndarray"))]
fn ndarray_device() -> Result<Device, TrainerError> {
    Err(TrainerError::BackendDisabled {
        backend: "ndarray",
        feature: "ndarray",
    })
}

#[cfg(feature = "wgpu")]
fn wgpu_device() -> Result<Device, TrainerError> {
    xlvin_kernels::device::probe_wgpu().map_err(TrainerError::NoAdapter)
}

#[cfg(not(feature = "wgpu"))]
fn wgpu_device() -> Result<Device, TrainerError> {
    Err(TrainerError::BackendDisabled {
        backend: "wgpu",
        feature: "wgpu",
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_case_insensitively_and_round_trip() {
        for b in [
            BackendChoice::Cpu,
            BackendChoice::Flex,
            BackendChoice::Ndarray,
            BackendChoice::Wgpu,
        ] {
            assert_eq!(b.as_str().parse::<BackendChoice>().unwrap(), b);
            assert_eq!(
                b.as_str().to_uppercase().parse::<BackendChoice>().unwrap(),
                b
            );
        }
        let err = "cuda".parse::<BackendChoice>().unwrap_err().to_string();
        assert!(err.contains("cuda") && err.contains("wgpu"), "{err}");
    }

    #[test]
    fn cpu_resolves_to_a_cpu_backend() {
        assert!(matches!(
            BackendChoice::Cpu.resolve(),
            BackendChoice::Flex | BackendChoice::Ndarray
        ));
        assert!(BackendChoice::Cpu.train_device().unwrap().is_autodiff());
    }
}
