//! Helpers shared by the agent's integration tests.
#![allow(dead_code)] // each test file uses its own subset

use burn::module::{Module, ModuleVisitor, Param};
use burn::prelude::*;
use burn::tensor::Gradients;
use xlvin_agent::XlvinPolicy;
use xlvin_ppo::{ActorCritic, TransitionBatch};

/// A tensor's values.
pub fn to_vec<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data().try_to_vec::<f32>().unwrap()
}

/// Largest absolute difference of two equally long slices.
pub fn max_abs_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

/// Seeded values in [-1, 1) (a small LCG; burn's generator is process-global).
pub fn values(n: usize, seed: u64) -> Vec<f32> {
    let mut s = seed.wrapping_add(0x853c_49e6_748f_ea9b);
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        })
        .collect()
}

/// A seeded observation batch `[b, d]`.
pub fn obs(b: usize, d: usize, seed: u64, device: &Device) -> Tensor<2> {
    Tensor::from_data(TensorData::new(values(b * d, seed), [b, d]), device)
}

/// Eight CartPole-sized transitions with fixed actions.
pub fn batch(device: &Device) -> TransitionBatch {
    TransitionBatch {
        obs: obs(8, 4, 1, device),
        actions: Tensor::from_data(
            TensorData::new(vec![0i64, 1, 1, 0, 1, 0, 0, 1], [8]),
            device,
        ),
        next_obs: obs(8, 4, 2, device),
        terminated: Tensor::zeros([8], device),
    }
}

/// A scalar loss that reaches every output: weighted logits plus half the values.
pub fn forward_loss(policy: &XlvinPolicy, o: Tensor<2>) -> Tensor<1> {
    let out = policy.forward(o);
    let [b, a] = out.logits.dims();
    let w = Tensor::<2>::from_data(
        TensorData::new(values(b * a, 77), [b, a]),
        &out.logits.device(),
    );
    (out.logits * w).sum() + out.value.sum().mul_scalar(0.5)
}

/// Parameter paths with a non-zero gradient, and all parameter paths.
pub struct Grads<'a> {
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
            if norm > 0.0 {
                self.with_grad.push(path.clone());
            }
        }
        self.all.push(path);
    }
}

pub fn grad_paths(policy: &XlvinPolicy, grads: &Gradients) -> (Vec<String>, Vec<String>) {
    let mut v = Grads {
        grads,
        path: vec![],
        with_grad: vec![],
        all: vec![],
    };
    policy.visit(&mut v);
    (v.with_grad, v.all)
}
