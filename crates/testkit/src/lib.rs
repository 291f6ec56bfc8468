//! Test helpers shared by the tests of the burn crates (a dev-dependency only).
//!
//! - [`to_vec`], [`max_abs_diff`], [`assert_close`]: a tensor's values, the largest
//!   difference of two, and their element-wise agreement within a relative tolerance.
//! - [`Lcg`], [`values`]: seeded test inputs from a small generator of the tests' own
//!   (burn's generator is process-global, so tests never draw from it).
//! - [`grad_paths`]: which parameters of a module received a gradient.
//! - [`set`]: a parameter set to hand-picked values.
//! - [`wgpu_device`]: the tests' wgpu device, or a skip or a failure.
//!
//! [`wgpu_device`] asks the one probe of a wgpu adapter
//! (`xlvin_kernels::device::probe_wgpu`, also behind the trainer's `--backend wgpu`). On a machine without one (a user's
//! laptop without Vulkan) a wgpu test skips with a notice; where [`REQUIRE_WGPU_VAR`] is
//! set (`.ci/run` sets it, after installing Debian's software Vulkan driver) a missing
//! adapter fails the test instead, so no wgpu test can pass on CI without running on a
//! wgpu device.
#![deny(missing_docs)]

use burn::module::{Module, ModuleVisitor, Param};
use burn::tensor::{Device, Gradients, Tensor};

/// An empty scratch directory `xlvin-<name>-<pid>` under the system's temp dir (removed
/// first if a killed earlier test left it).
pub fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("xlvin-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("creating a scratch directory");
    dir
}

/// A tensor's values.
///
/// # Panics
/// When the tensor does not hold `f32` values.
pub fn to_vec<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data()
        .try_to_vec::<f32>()
        .expect("a tensor of f32 values")
}

/// Largest absolute difference of two equally long slices.
///
/// # Panics
/// When the lengths differ.
pub fn max_abs_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len(), "slices of different lengths");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

/// Asserts `|got - want| <= tol (1 + |want|)` element by element, naming `what` and the
/// first index that differs.
///
/// # Panics
/// When the lengths differ or an element is outside the tolerance.
pub fn assert_close(got: &[f32], want: &[f32], tol: f32, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= tol * (1.0 + w.abs()),
            "{what}[{i}]: {g} vs {w}"
        );
    }
}

/// A small seeded linear congruential generator (Knuth's MMIX constants) for test inputs.
#[derive(Debug, Clone)]
pub struct Lcg(u64);

impl Lcg {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Lcg(seed.wrapping_add(0x853c_49e6_748f_ea9b))
    }

    /// Uniform in `[0, 1)` (the state's top 24 bits).
    pub fn unit(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }

    /// Uniform in `[-1, 1)`.
    pub fn signed(&mut self) -> f32 {
        self.unit() * 2.0 - 1.0
    }

    /// Uniform in `0..n`.
    pub fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f32) as usize).min(n - 1)
    }
}

/// `n` seeded values in `[-1, 1)`.
pub fn values(n: usize, seed: u64) -> Vec<f32> {
    let mut g = Lcg::new(seed);
    (0..n).map(|_| g.signed()).collect()
}

/// Collects parameter paths, and those whose gradient is non-zero and finite.
struct Grads<'a> {
    grads: &'a Gradients,
    path: Vec<String>,
    with_grad: Vec<String>,
    all: Vec<String>,
}

impl ModuleVisitor for Grads<'_> {
    fn enter_module(&mut self, name: &str, _: &str) {
        self.path.push(name.to_string());
    }
    fn exit_module(&mut self, _: &str, _: &str) {
        self.path.pop();
    }
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        let path = self.path.join(".");
        if let Some(g) = param.val().grad(self.grads) {
            let norm: f32 = g.abs().sum().into_scalar();
            if norm > 0.0 && norm.is_finite() {
                self.with_grad.push(path.clone());
            }
        }
        self.all.push(path);
    }
}

/// The dotted paths of `module`'s parameters with a non-zero finite gradient in `grads`,
/// and of all its parameters.
pub fn grad_paths<M: Module>(module: &M, grads: &Gradients) -> (Vec<String>, Vec<String>) {
    let mut v = Grads {
        grads,
        path: vec![],
        with_grad: vec![],
        all: vec![],
    };
    module.visit(&mut v);
    (v.with_grad, v.all)
}

/// Set (to anything but `0` or the empty string) to make a missing wgpu adapter a test
/// failure instead of a skip.
pub const REQUIRE_WGPU_VAR: &str = "XLVIN_REQUIRE_WGPU";

/// Whether gemm runs its AVX-512 (`x86-v4`) matrix kernels on this CPU. The bit-exact pins
/// of the executor's pretraining and of PPO's statistics were recorded with them; a CPU
/// without AVX-512 computes other last bits and has its own pins.
pub fn has_avx512() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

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
    match xlvin_kernels::device::probe_wgpu() {
        Ok(device) => Some(device),
        Err(why) if wgpu_required() => panic!(
            "{test}: no usable wgpu adapter ({why}), and {REQUIRE_WGPU_VAR} is set (install a Vulkan driver, e.g. `apt-get install libvulkan1 mesa-vulkan-drivers`)"
        ),
        Err(why) => {
            eprintln!("NOTICE: no usable wgpu adapter ({why}); skipping {test}");
            None
        }
    }
}

/// `param` set to `values` (its own shape), on its device and with its gradient
/// requirement.
pub fn set<const D: usize>(param: Param<Tensor<D>>, values: Vec<f32>) -> Param<Tensor<D>> {
    xlvin_kernels::param::with_values(param, values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeded_values_repeat_per_seed_and_stay_in_range() {
        assert_eq!(values(16, 3), values(16, 3));
        assert_ne!(values(16, 3), values(16, 4));
        assert!(values(1000, 1).iter().all(|v| (-1.0..1.0).contains(v)));
        let mut g = Lcg::new(9);
        assert!((0..1000).all(|_| g.below(7) < 7));
    }

    #[test]
    fn the_largest_difference_is_found_anywhere_in_the_slices() {
        assert_eq!(max_abs_diff(&[1.0, 2.0, 3.0], &[1.0, 2.5, 2.0]), 1.0);
        assert_eq!(max_abs_diff(&[], &[]), 0.0);
    }

    #[test]
    fn the_variable_asks_for_an_adapter_unless_unset_empty_or_zero() {
        assert!(!requires(None));
        assert!(!requires(Some("")));
        assert!(!requires(Some("0")));
        assert!(requires(Some("1")));
        assert!(requires(Some("yes")));
    }
}
