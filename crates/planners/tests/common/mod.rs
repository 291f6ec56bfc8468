//! Helpers shared by the planners' integration tests.
#![allow(dead_code, unused_imports)] // each test file uses its own subset

use burn::module::Param;
use burn::prelude::*;

pub use xlvin_testkit::{Lcg, max_abs_diff, to_vec, values};

/// The flat observation (walls, agent, goal; channel-major) of an `n x n` maze.
pub fn observation(n: usize, walls: &[bool], agent: usize, goal: usize) -> Vec<f32> {
    assert_eq!(walls.len(), n * n);
    let mut obs = vec![0.0f32; 3 * n * n];
    for (i, &w) in walls.iter().enumerate() {
        obs[i] = if w { 1.0 } else { 0.0 };
    }
    obs[n * n + agent] = 1.0;
    obs[2 * n * n + goal] = 1.0;
    obs
}

/// One maze observation as a batch `[1, 3 n^2]` on Flex.
pub fn one_observation(n: usize, walls: &[bool], agent: usize, goal: usize) -> Tensor<2> {
    Tensor::from_data(
        TensorData::new(observation(n, walls, agent, goal), [1, 3 * n * n]),
        &Device::flex(),
    )
}

/// Checks a planner's map against plain-loop (`f64`) values to 1e-5, naming the map, the
/// index and both values.
pub fn assert_matches_loops(planner: &str, what: &str, got: &[f32], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (*g as f64 - w).abs() < 1e-5,
            "{what}[{i}]: {planner} {g}, value iteration {w}"
        );
    }
}

/// The largest `|x|` of a map, in `f64`.
pub fn max_abs(map: &[f32]) -> f64 {
    map.iter().fold(0.0f64, |m, x| m.max(f64::from(x.abs())))
}

/// Checks that a bounded planner's `v_K` stays within `bound` (to a relative 1e-5) and
/// that the unbounded planner of the same weights is more than 10 times past it (else the
/// test would be weak); `b` is the operator bound, for the messages.
pub fn assert_bounded_values(raw_value: &[f32], value: &[f32], bound: f64, b: f64) {
    let (v_raw, v) = (max_abs(raw_value), max_abs(value));
    assert!(
        v <= bound * (1.0 + 1e-5),
        "bounded max |v_K| {v} above the bound {bound} (b = {b})"
    );
    assert!(
        v_raw > 10.0 * bound,
        "unbounded max |v_K| {v_raw} not past the bound {bound} (b = {b})"
    );
}

/// A random wall layout (about 30 % walls) with two distinct free cells (agent, goal).
pub fn random_maze(n: usize, g: &mut Lcg) -> (Vec<bool>, usize, usize) {
    let mut walls: Vec<bool> = (0..n * n).map(|_| g.unit() < 0.3).collect();
    let agent = g.below(n * n);
    let mut goal = g.below(n * n);
    while goal == agent {
        goal = g.below(n * n);
    }
    walls[agent] = false;
    walls[goal] = false;
    (walls, agent, goal)
}

/// `b` random maze observations `[b, 3 n^2]`.
pub fn random_obs(n: usize, b: usize, seed: u64, device: &Device) -> Tensor<2> {
    let mut g = Lcg::new(seed);
    let mut flat = Vec::with_capacity(b * 3 * n * n);
    for _ in 0..b {
        let (walls, agent, goal) = random_maze(n, &mut g);
        flat.extend(observation(n, &walls, agent, goal));
    }
    Tensor::from_data(TensorData::new(flat, [b, 3 * n * n]), device)
}

pub use xlvin_testkit::{grad_paths, set};
