//! Seeded parameter initialisation.
//!
//! burn's initialisers draw from the backend's random generator, which is global to the
//! process (Flex keeps one generator behind a mutex): two models initialised at the same
//! time on two threads (parallel tests, two trainer workers) interleave their draws, so the
//! weights depend on scheduling. [`seeded`] re-draws every `weight`/`bias` parameter of a
//! module from a private [`StdRng`] seeded by the caller instead, in the module's field
//! order, so a config plus a seed always gives the same weights on every backend.
//!
//! The distribution is PyTorch's (and burn's) default for linear and convolution layers:
//! `U(-1/sqrt(fan_in), 1/sqrt(fan_in))` for weights and biases, with `fan_in = d_input` for a
//! row-major [`Linear`](burn::nn::Linear) weight `[d_input, d_output]` and
//! `fan_in = c_in * k_h * k_w` for a convolution weight `[c_out, c_in, k_h, k_w]`. A bias
//! uses the fan-in of the weight visited just before it (its own layer). Other parameters
//! (LayerNorm's `gamma = 1` and `beta = 0`) keep their deterministic initial values.
//!
//! The seeds of a model's sub-modules (the layers of an encoder, the encoder and the
//! transition of a [`LatentModel`](crate::LatentModel)) come from [`xlvin_seeds::derive()`],
//! with the component numbers of [`xlvin_seeds::component`].
//!
//! Parameters are replaced without triggering burn's lazy initialisation, on the device and
//! with the gradient requirement the parameter was built with.

use burn::module::{Module, ModuleMapper, Param};
use burn::prelude::*;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Re-draws every `weight` and `bias` parameter of `module` from a generator seeded with
/// `seed` (see the module docs for the distribution). Deterministic and independent of any
/// other random state of the process.
pub fn seeded<M: Module>(module: M, seed: u64) -> M {
    let mut mapper = SeededInit {
        rng: StdRng::seed_from_u64(seed),
        path: Vec::new(),
        last_fan_in: 1,
    };
    module.map(&mut mapper)
}

struct SeededInit {
    rng: StdRng,
    path: Vec<String>,
    last_fan_in: usize,
}

impl ModuleMapper for SeededInit {
    fn enter_module(&mut self, name: &str, _container_type: &str) {
        self.path.push(name.to_string());
    }

    fn exit_module(&mut self, _name: &str, _container_type: &str) {
        self.path.pop();
    }

    fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
        let name = self.path.last().map(String::as_str).unwrap_or("");
        let shape = param.lazy_shape();
        let fan_in = match (name, D) {
            ("weight", 2) => shape[0],
            ("weight", d) if d > 2 => shape[1..].iter().product(),
            ("bias", 1) => self.last_fan_in,
            _ => return param,
        };
        if name == "weight" {
            self.last_fan_in = fan_in;
        }
        let bound = 1.0 / (fan_in.max(1) as f32).sqrt();
        let values: Vec<f32> = (0..shape.num_elements())
            .map(|_| self.rng.random_range(-bound..bound))
            .collect();
        xlvin_kernels::param::with_values(param, values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::nn::LinearConfig;

    #[test]
    fn same_seed_gives_same_weights_and_bounds_hold() {
        let device = Device::flex();
        let a = seeded(LinearConfig::new(16, 4).init(&device), 7);
        let b = seeded(LinearConfig::new(16, 4).init(&device), 7);
        let c = seeded(LinearConfig::new(16, 4).init(&device), 8);
        let wa: Vec<f32> = a.weight.val().into_data().try_to_vec().unwrap();
        let wb: Vec<f32> = b.weight.val().into_data().try_to_vec().unwrap();
        let wc: Vec<f32> = c.weight.val().into_data().try_to_vec().unwrap();
        assert_eq!(wa, wb);
        assert_ne!(wa, wc);
        // fan_in = 16 -> bound 0.25, for the weight and for the bias.
        assert!(wa.iter().all(|w| w.abs() <= 0.25));
        let bias: Vec<f32> = a.bias.unwrap().val().into_data().try_to_vec().unwrap();
        assert!(bias.iter().all(|w| w.abs() <= 0.25));
        assert!(bias.iter().any(|w| *w != 0.0));
    }

    #[test]
    fn seeded_parameters_keep_gradient_tracking_on_autodiff_devices() {
        let device = Device::flex().autodiff();
        let layer = seeded(LinearConfig::new(3, 2).init(&device), 1);
        assert!(layer.weight.val().is_require_grad());
        let plain = seeded(LinearConfig::new(3, 2).init(&Device::flex()), 1);
        assert!(!plain.weight.val().is_require_grad());
    }
}
