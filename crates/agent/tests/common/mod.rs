//! Helpers shared by the agent's integration tests.
#![allow(dead_code)] // each test file uses its own subset

use burn::prelude::*;
use xlvin_ppo::TransitionBatch;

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
