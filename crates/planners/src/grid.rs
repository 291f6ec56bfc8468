//! What the planners share: the layout of a maze observation, the read-out at the
//! agent's cell, same-padded convolutions, the L1 bound on an operator's rows and
//! parameter (re)initialisation.

use burn::module::Param;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, PaddingConfig2d};
use burn::prelude::*;
use burn::tensor::module::conv2d;
use burn::tensor::ops::ConvOptions;
use rand::Rng;
use rand::rngs::StdRng;
use xlvin_ppo::PolicyOutput;

/// Channels of a maze observation: walls, agent one-hot, goal one-hot.
pub(crate) const CHANNELS: usize = 3;

/// The three planes of a batch of flat maze observations, each `[b, 1, N, N]`.
pub(crate) struct Planes {
    /// 1 = wall, 0 = free.
    pub walls: Tensor<4>,
    /// The agent's one-hot.
    pub agent: Tensor<4>,
    /// The goal's one-hot.
    pub goal: Tensor<4>,
}

/// Splits `obs` `[b, 3 N^2]` (channel-major: element `ch N^2 + row N + col`) into its
/// planes.
///
/// # Panics
/// When the second dimension is not `3 N^2`; the message names the planner, the expected
/// and the actual shape.
pub(crate) fn planes(obs: Tensor<2>, size: usize, planner: &str) -> Planes {
    let [b, d] = obs.dims();
    let expected = CHANNELS * size * size;
    assert!(
        d == expected,
        "{planner} for {size}x{size} mazes takes observations [b, {expected}] \
         (3 x {size} x {size}: walls, agent, goal, channel-major), got [{b}, {d}]"
    );
    let x: Tensor<4> = obs.reshape([b, CHANNELS, size, size]); // [b, 3, N, N]
    Planes {
        walls: x.clone().narrow(1, 0, 1), // [b, 1, N, N]
        agent: x.clone().narrow(1, 1, 1), // [b, 1, N, N]
        goal: x.narrow(1, 2, 1),          // [b, 1, N, N]
    }
}

/// The feature vector of `map` `[b, C, N, N]` at the agent's cell: `sum_cells map *
/// agent`, `[b, C]` (exactly the cell's features for a one-hot `agent` `[b, 1, N, N]`).
pub(crate) fn read_at(map: Tensor<4>, agent: Tensor<4>) -> Tensor<2> {
    let [b, c, n, m] = map.dims();
    let map: Tensor<3> = map.reshape([b, c, n * m]); // [b, C, N^2]
    let agent: Tensor<3> = agent.reshape([b, n * m, 1]); // [b, N^2, 1]
    map.matmul(agent).reshape([b, c]) // [b, C]
}

/// The heads on the read-out `psi` `[b, d]`: the policy's logits `[b, actions]` and the
/// critic's value `[b]`.
///
/// With `detach_critic` the critic reads `psi` with its gradient stopped, so the value
/// loss trains the critic's own weights and nothing of the planner.
pub(crate) fn heads(
    psi: Tensor<2>,
    policy: &Linear,
    critic: &Linear,
    detach_critic: bool,
) -> PolicyOutput {
    let [b, _] = psi.dims();
    let logits = policy.forward(psi.clone()); // [b, actions]
    let psi = if detach_critic { psi.detach() } else { psi };
    let value = critic.forward(psi).reshape([b]); // [b]
    PolicyOutput { logits, value }
}

/// A stride-1 `kernel x kernel` convolution `c_in -> c_out` with zero padding
/// `(kernel - 1) / 2` on every side (the spatial size is kept for odd kernels).
pub(crate) fn same_conv(
    c_in: usize,
    c_out: usize,
    kernel: usize,
    bias: bool,
    device: &Device,
) -> Conv2d {
    let p = (kernel - 1) / 2;
    Conv2dConfig::new([c_in, c_out], [kernel, kernel])
        .with_padding(PaddingConfig2d::Explicit(p, p, p, p))
        .with_bias(bias)
        .init(device)
}

/// `x` `[b, c_in, N, N]` convolved with `weight` `[c_out, c_in, 3, 3]`, stride 1, zero
/// padding 1, no bias: [`same_conv`]'s 3x3 convolution with weights given as a tensor,
/// `[b, c_out, N, N]`.
pub(crate) fn conv3x3_same(x: Tensor<4>, weight: Tensor<4>) -> Tensor<4> {
    conv2d(x, weight, None, ConvOptions::new([1, 1], [1, 1], [1, 1], 1))
}

/// The divisor `max(1, sum_m |rows[i, m]| / bound)` of each row of `rows` `[r, m]`,
/// `[r, 1]`: the rows divided by it have an L1 norm of at most `bound`, and rows already
/// within it are unchanged.
pub(crate) fn row_bound_scale(rows: Tensor<2>, bound: f32) -> Tensor<2> {
    rows.abs().sum_dim(1).div_scalar(bound).clamp_min(1.0) // [r, 1]
}

/// `param` with `values` (its shape), on its device and with its gradient requirement.
fn replace<const D: usize>(param: Param<Tensor<D>>, values: Vec<f32>) -> Param<Tensor<D>> {
    xlvin_kernels::param::with_values(param, values)
}

/// `param` filled with zeros.
pub(crate) fn zeros<const D: usize>(param: Param<Tensor<D>>) -> Param<Tensor<D>> {
    let n = param.lazy_shape().num_elements();
    replace(param, vec![0.0; n])
}

/// `param` redrawn from `U(-bound, bound)` with `rng`.
pub(crate) fn uniform<const D: usize>(
    param: Param<Tensor<D>>,
    bound: f32,
    rng: &mut StdRng,
) -> Param<Tensor<D>> {
    let n = param.lazy_shape().num_elements();
    let values = (0..n).map(|_| rng.random_range(-bound..bound)).collect();
    replace(param, values)
}
