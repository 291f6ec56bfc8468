//! Test helpers shared by the tests of the burn crates (a dev-dependency only).
//!
//! [`wgpu_device`] is the one probe of a wgpu adapter. On a machine without one (a user's
//! laptop without Vulkan) a wgpu test skips with a notice; where [`REQUIRE_WGPU_VAR`] is
//! set (`.ci/run` sets it, after installing Debian's software Vulkan driver) a missing
//! adapter fails the test instead, so no wgpu test can pass on CI without running on a
//! wgpu device.
#![deny(missing_docs)]

use burn::tensor::{Device, Tensor, TensorData};

/// Set (to anything but `0` or the empty string) to make a missing wgpu adapter a test
/// failure instead of a skip.
pub const REQUIRE_WGPU_VAR: &str = "XLVIN_REQUIRE_WGPU";

/// Whether the environment asks for a wgpu adapter ([`REQUIRE_WGPU_VAR`]).
pub fn wgpu_required() -> bool {
    requires(std::env::var(REQUIRE_WGPU_VAR).ok().as_deref())
}

/// Whether a value of [`REQUIRE_WGPU_VAR`] asks for an adapter.
fn requires(value: Option<&str>) -> bool {
    value.is_some_and(|v| !v.is_empty() && v != "0")
}

/// A working wgpu device (a tiny computation checked on it), or `None` with a notice
/// naming `test` when there is no adapter.
///
/// # Panics
/// When there is no adapter and [`wgpu_required`]: the test fails, naming the cause.
pub fn wgpu_device(test: &str) -> Option<Device> {
    let probe = std::panic::catch_unwind(|| {
        let device = Device::wgpu(Default::default());
        let t = Tensor::<1>::from_data(TensorData::new(vec![1.0f32, 2.0], [2]), &device);
        let back = t.add_scalar(1.0).try_into_vec_as::<f32>().ok()?;
        (back == [2.0, 3.0]).then_some(device)
    });
    match probe {
        Ok(Some(device)) => Some(device),
        _ if wgpu_required() => panic!(
            "{test}: no usable wgpu adapter, and {REQUIRE_WGPU_VAR} is set (install a Vulkan driver, e.g. `apt-get install libvulkan1 mesa-vulkan-drivers`)"
        ),
        _ => {
            eprintln!("NOTICE: no usable wgpu adapter; skipping {test}");
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variable_asks_for_an_adapter_unless_unset_empty_or_zero() {
        assert!(!requires(None));
        assert!(!requires(Some("")));
        assert!(!requires(Some("0")));
        assert!(requires(Some("1")));
        assert!(requires(Some("yes")));
    }
}
