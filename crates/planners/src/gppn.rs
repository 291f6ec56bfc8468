//! The Gated Path Planning Network (Lee, Parisotto, Chaplot, Xing, Salakhutdinov, ICML
//! 2018) as a PPO actor-critic; see the crate docs for the equations and
//! `docs/planners.md` for the comparison with the reference code.

use burn::config::Config;
use burn::nn::conv::Conv2d;
use burn::nn::{Linear, LinearConfig};
use burn::prelude::*;
use burn::tensor::activation::sigmoid;
use burn::tensor::ops::PadMode;
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};
use xlvin_ppo::{ActorCritic, PolicyOutput};
use xlvin_transition::init::seeded;

use crate::error::{PlannerError, at_least_one};
use crate::grid::{heads, planes, same_conv, uniform};
use crate::planner::AgentCell;

/// Component number (for [`xlvin_seeds::derive()`]) of the LSTM gates' initial weights
/// within a GPPN's seed.
const LSTM_GATES: u64 = 1;

fn d_k() -> usize {
    GppnConfig::DEFAULT_K
}
fn d_hidden() -> usize {
    GppnConfig::DEFAULT_HIDDEN_CHANNELS
}
fn d_kernel() -> usize {
    GppnConfig::DEFAULT_KERNEL
}

/// Configuration of a [`Gppn`].
///
/// Serde (and so TOML) takes a table with `size` and `actions` and any of the other keys;
/// missing keys take the defaults below, unknown keys are an error. [`Config`] (burn's
/// JSON `save`/`load`) is implemented on the same serde form.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GppnConfig {
    /// Maze side `N` (observations are `[b, 3 N^2]`).
    pub size: usize,
    /// Number of actions (8 for the 8-connected mazes, 4 for 4-connected ones).
    pub actions: usize,
    /// Iterations `K`, counted as the reference code counts them: the initial state
    /// `(h_0, c_0)` is the first, followed by `K - 1` LSTM steps (default
    /// [`GppnConfig::DEFAULT_K`]).
    #[serde(default = "d_k")]
    pub k: usize,
    /// Hidden channels `l_h` (default 150, the reference code's default).
    #[serde(default = "d_hidden")]
    pub hidden_channels: usize,
    /// Side `F` of the recurrent convolution's kernel, odd (default
    /// [`GppnConfig::DEFAULT_KERNEL`]).
    #[serde(default = "d_kernel")]
    pub kernel: usize,
    /// Seed of the initial weights.
    #[serde(default)]
    pub seed: u64,
}

impl Config for GppnConfig {}

impl GppnConfig {
    /// Default `K` = 20: the same planning budget as [`VinConfig::DEFAULT_K`](crate::VinConfig::DEFAULT_K).
    /// The GPPN authors' best settings on 15x15 mazes used `K` = 20 (4-connected) and 30
    /// (8-connected); with `F` = 7 a step reaches 3 cells, so 20 covers 16x16 mazes.
    pub const DEFAULT_K: usize = 20;
    /// Default `l_h` = 150.
    pub const DEFAULT_HIDDEN_CHANNELS: usize = 150;
    /// Default `F` = 7: the GPPN authors' best kernel on 15x15 8-connected ("Moore")
    /// mazes with 10k and 100k training mazes (9 with 25k); the code's own default is 3.
    pub const DEFAULT_KERNEL: usize = 7;

    /// A GPPN for `size x size` mazes with `actions` actions and the default `K`, `l_h`,
    /// `F` and seed 0.
    pub fn new(size: usize, actions: usize) -> Self {
        Self {
            size,
            actions,
            k: Self::DEFAULT_K,
            hidden_channels: Self::DEFAULT_HIDDEN_CHANNELS,
            kernel: Self::DEFAULT_KERNEL,
            seed: 0,
        }
    }

    /// With `K` iterations.
    pub fn with_k(mut self, k: usize) -> Self {
        self.k = k;
        self
    }

    /// With `l_h` hidden channels.
    pub fn with_hidden_channels(mut self, hidden_channels: usize) -> Self {
        self.hidden_channels = hidden_channels;
        self
    }

    /// With an `F x F` recurrent kernel.
    pub fn with_kernel(mut self, kernel: usize) -> Self {
        self.kernel = kernel;
        self
    }

    /// With another weight seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Length `3 N^2` of the flat observations the GPPN takes.
    pub fn obs_dim(&self) -> usize {
        crate::grid::CHANNELS * self.size * self.size
    }

    /// Checks that every size is at least 1 and the kernel odd; the message names the
    /// first bad setting.
    pub fn validate(&self) -> Result<(), PlannerError> {
        at_least_one("gppn", "size", self.size)?;
        at_least_one("gppn", "actions", self.actions)?;
        at_least_one("gppn", "k", self.k)?;
        at_least_one("gppn", "hidden_channels", self.hidden_channels)?;
        if self.kernel.is_multiple_of(2) {
            return Err(PlannerError::Config(format!(
                "gppn.kernel = {} must be odd (the padding (F - 1) / 2 keeps the maze's size)",
                self.kernel
            )));
        }
        Ok(())
    }

    /// Builds the GPPN on `device` (an autodiff device to train it).
    ///
    /// The convolutions and linear layers are drawn from `U(-1/sqrt(fan_in),
    /// 1/sqrt(fan_in))` by [`seeded`] from `seed`; the LSTM's weights and biases from
    /// `U(-1/sqrt(l_h), 1/sqrt(l_h))` (PyTorch's `LSTMCell`, as the reference code) with a
    /// generator seeded by `xlvin_seeds::derive(seed, 1)`.
    ///
    /// # Panics
    /// When [`GppnConfig::validate`] fails (the message names the setting).
    pub fn init(&self, device: &Device) -> Gppn {
        if let Err(e) = self.validate() {
            panic!("invalid GPPN configuration: {e}");
        }
        let l_h = self.hidden_channels;
        let gppn = Gppn {
            hid: same_conv(2, l_h, 3, true, device),
            h0: same_conv(l_h, l_h, 3, true, device),
            c0: same_conv(l_h, l_h, 3, true, device),
            lstm: ConvLstm {
                conv: same_conv(l_h, 1, self.kernel, true, device),
                ih: LinearConfig::new(1, 4 * l_h).init(device),
                hh: LinearConfig::new(l_h, 4 * l_h).init(device),
            },
            policy: LinearConfig::new(l_h, self.actions)
                .with_bias(false)
                .init(device),
            critic: LinearConfig::new(l_h, 1).init(device),
            size: self.size,
            k: self.k,
        };
        let mut gppn = seeded(gppn, self.seed);
        let mut rng = StdRng::seed_from_u64(xlvin_seeds::derive(self.seed, LSTM_GATES));
        let bound = 1.0 / (l_h as f32).sqrt();
        let lstm = &mut gppn.lstm;
        lstm.ih.weight = uniform(lstm.ih.weight.clone(), bound, &mut rng);
        lstm.hh.weight = uniform(lstm.hh.weight.clone(), bound, &mut rng);
        for bias in [&mut lstm.ih.bias, &mut lstm.hh.bias] {
            *bias = bias.take().map(|b| uniform(b, bound, &mut rng));
        }
        gppn
    }
}

/// The recurrence of a GPPN: a convolution of the hidden map feeding an LSTM cell that is
/// applied at every cell with shared weights (the reference code's `conv` and
/// `nn.LSTMCell(1, l_h)`).
///
/// Gates in PyTorch's order `i, f, g, o` along the outputs of `ih` and `hh`. Inside the
/// recurrence the state is kept cell-major, `[b N^2, l_h]` (one row per cell, as the
/// reference's `view(-1, l_h)`), so that the gates are one matrix product; [`ConvLstm::step`]
/// takes and returns channel-major maps.
#[derive(Module, Debug)]
pub struct ConvLstm {
    /// `W_F`, `b_F`: `F x F` convolution `l_h -> 1` with bias, the LSTM's input
    /// `x = W_F * h + b_F`.
    pub conv: Conv2d,
    /// `W_ih`, `b_ih`, as a linear layer `1 -> 4 l_h` (weight `[1, 4 l_h]`, PyTorch's
    /// `weight_ih` transposed): the input's part of the gates.
    pub ih: Linear,
    /// `W_hh`, `b_hh`, as a linear layer `l_h -> 4 l_h` (weight `[l_h, 4 l_h]`, PyTorch's
    /// `weight_hh` transposed): the hidden state's part of the gates.
    pub hh: Linear,
}

impl ConvLstm {
    /// One step from `(h, c)`, both `[b, l_h, N, N]`, to the next `(h, c)`:
    /// `x = W_F * h + b_F`; `[i, f, g, o] = W_ih x + b_ih + W_hh h + b_hh`;
    /// `c' = sigmoid(f) c + sigmoid(i) tanh(g)`; `h' = sigmoid(o) tanh(c')`.
    pub fn step(&self, h: Tensor<4>, c: Tensor<4>) -> (Tensor<4>, Tensor<4>) {
        let [b, _, n, _] = h.dims();
        let (h, c) = self.step_cells(to_cells(h), to_cells(c), b, n);
        (to_maps(h, b, n), to_maps(c, b, n))
    }

    /// [`ConvLstm::step`] on cell-major states `[b N^2, l_h]`.
    fn step_cells(&self, h: Tensor<2>, c: Tensor<2>, b: usize, n: usize) -> (Tensor<2>, Tensor<2>) {
        let x = self.input_cells(h.clone(), b, n); // [b N^2, 1]
        // Both gate products in one matrix product of [x, h] with [W_ih; W_hh].
        let xh = Tensor::cat(vec![x, h], 1); // [b N^2, 1 + l_h]
        let w = Tensor::cat(vec![self.ih.weight.val(), self.hh.weight.val()], 0); // [1 + l_h, 4 l_h]
        let mut gates = xh.matmul(w); // [b N^2, 4 l_h]
        for bias in [&self.ih.bias, &self.hh.bias].into_iter().flatten() {
            gates = gates + bias.val().unsqueeze_dim(0); // [b N^2, 4 l_h]
        }
        crate::fused::lstm_cell(&gates, &c).unwrap_or_else(|| cell_composed(gates, c))
    }

    /// The LSTM's input `x = W_F * h + b_F`, `[b, 1, N, N]`, for `h` `[b, l_h, N, N]`
    /// (what `self.conv.forward(h)` computes).
    pub fn input(&self, h: Tensor<4>) -> Tensor<4> {
        let [b, _, n, _] = h.dims();
        to_maps(self.input_cells(to_cells(h), b, n), b, n)
    }

    /// [`ConvLstm::input`] on a cell-major state: `[b N^2, l_h]` -> `[b N^2, 1]`.
    ///
    /// Computed as `F^2` maps `z_uv = sum_ch W_F[ch, u, v] h[ch]` (one matrix product)
    /// followed by the sum of their shifted copies `x[i, j] = sum_uv z_uv[i + u - p, j + v
    /// - p]` (zero outside, `p = (F - 1) / 2`): the cross-correlation of the `F x F`
    /// convolution, whose single output channel makes a direct convolution a
    /// matrix-vector product (several times slower on Flex for `F = 7`, `l_h = 150`).
    fn input_cells(&self, h: Tensor<2>, b: usize, n: usize) -> Tensor<2> {
        let [_, l_h, f, _] = self.conv.weight.dims();
        let p = (f - 1) / 2;
        let w = self.conv.weight.val().reshape([l_h, f * f]); // [l_h, F^2]
        let z: Tensor<4> = h.matmul(w).reshape([b, n, n, f * f]); // [b, N, N, F^2]
        let z = z.pad([(p, p), (p, p), (0, 0)], PadMode::Constant(0.0)); // [b, N + 2p, N + 2p, F^2]
        let shifted = |uv: usize| {
            let (u, v) = (uv / f, uv % f);
            z.clone().slice([0..b, u..u + n, v..v + n, uv..uv + 1]) // [b, N, N, 1]
        };
        let mut x = shifted(0); // [b, N, N, 1]
        for uv in 1..f * f {
            x = x + shifted(uv); // [b, N, N, 1]
        }
        let x: Tensor<2> = x.reshape([b * n * n, 1]); // [b N^2, 1]
        match &self.conv.bias {
            Some(bias) => x + bias.val().unsqueeze_dim(0), // [b N^2, 1]
            None => x,
        }
    }
}

/// The LSTM cell in burn ops, on any backend (Flex runs `crate::fused` instead): gates
/// `[m, 4 l_h]` (`i, f, g, o`) and `c` `[m, l_h]` -> the next `(h, c)`.
fn cell_composed(gates: Tensor<2>, c: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
    let mut gates = gates.chunk(4, 1).into_iter(); // 4 x [m, l_h]
    let mut next = || gates.next().expect("four gate chunks");
    let (i, f, g, o) = (next(), next(), next(), next());
    let c = sigmoid(f) * c + sigmoid(i) * fast_tanh(g); // [m, l_h]
    let h = sigmoid(o) * fast_tanh(c.clone()); // [m, l_h]
    (h, c)
}

/// Channel-major maps `[b, C, N, N]` -> cell-major rows `[b N^2, C]`.
fn to_cells(maps: Tensor<4>) -> Tensor<2> {
    let [b, c, n, m] = maps.dims();
    maps.permute([0, 2, 3, 1]).reshape([b * n * m, c]) // [b N^2, C]
}

/// Cell-major rows `[b N^2, C]` -> channel-major maps `[b, C, N, N]`.
fn to_maps(cells: Tensor<2>, b: usize, n: usize) -> Tensor<4> {
    let [_, c] = cells.dims();
    cells.reshape([b, n, n, c]).permute([0, 3, 1, 2]) // [b, C, N, N]
}

/// `tanh(x) = 1 - 2 / (exp(2x) + 1)`, on `x` clamped to `[-15, 15]` (where `tanh` is
/// `+-1` in `f32`; the clamp keeps `exp` finite, so no `inf * 0` reaches the gradient).
/// Flex computes `tanh` with a scalar library call, 3x slower than this on the GPPN's
/// gate maps; the two differ by at most about `1e-7`.
fn fast_tanh(x: Tensor<2>) -> Tensor<2> {
    x.clamp(-15.0, 15.0)
        .mul_scalar(2.0)
        .exp()
        .add_scalar(1.0)
        .recip()
        .mul_scalar(-2.0)
        .add_scalar(1.0)
}

/// The final LSTM state of a GPPN (for inspection and tests).
#[derive(Debug, Clone)]
pub struct GppnMaps {
    /// `h_K`, `[b, l_h, N, N]`: the map the policy and the critic read.
    pub h: Tensor<4>,
    /// `c_K`, `[b, l_h, N, N]`.
    pub c: Tensor<4>,
}

/// A Gated Path Planning Network actor-critic for `N x N` mazes (crate docs: equations).
///
/// The parameter fields are public so that tests and tools can read and set them through
/// burn's [`Param`](burn::module::Param) API; the names are those of the reference code.
#[derive(Module, Debug)]
pub struct Gppn {
    /// 3x3 convolution `[free, goal]` (2 channels, free = 1 - walls) `-> l_h`, with bias.
    pub hid: Conv2d,
    /// 3x3 convolution `l_h -> l_h` with bias: `h_0`.
    pub h0: Conv2d,
    /// 3x3 convolution `l_h -> l_h` with bias: `c_0`.
    pub c0: Conv2d,
    /// The recurrence.
    pub lstm: ConvLstm,
    /// The policy: linear `l_h -> actions`, no bias, on `h_K` at the agent's cell (the
    /// reference code's 1x1 `policy` convolution, evaluated at that one cell).
    pub policy: Linear,
    /// The critic (this crate's addition): linear `l_h -> 1` on the same vector.
    pub critic: Linear,
    size: usize,
    k: usize,
}

impl Gppn {
    /// Maze side `N`.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Iterations `K` (the initial state and `K - 1` LSTM steps).
    pub fn iterations(&self) -> usize {
        self.k
    }

    /// Number of actions.
    pub fn actions(&self) -> usize {
        self.policy.weight.lazy_shape()[1]
    }

    /// The final state `(h_K, c_K)` for `obs` `[b, 3 N^2]`; it depends on the walls and
    /// the goal only, not on where the agent is.
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    pub fn maps(&self, obs: Tensor<2>) -> GppnMaps {
        let [b, _] = obs.dims();
        let (h, c, _) = self.plan(obs);
        GppnMaps {
            h: to_maps(h, b, self.size), // [b, l_h, N, N]
            c: to_maps(c, b, self.size), // [b, l_h, N, N]
        }
    }

    /// The final cell-major state `(h_K, c_K)`, `[b N^2, l_h]` each, and the agent's
    /// one-hot plane `[b, 1, N, N]`.
    fn plan(&self, obs: Tensor<2>) -> (Tensor<2>, Tensor<2>, Tensor<4>) {
        let [b, _] = obs.dims();
        let n = self.size;
        let p = planes(obs, n, "GPPN");
        let free = p.walls.neg().add_scalar(1.0); // [b, 1, N, N]  1 = free, as the reference
        let x = Tensor::cat(vec![free, p.goal], 1); // [b, 2, N, N]
        let hid = self.hid.forward(x); // [b, l_h, N, N]
        let mut h = to_cells(self.h0.forward(hid.clone())); // [b N^2, l_h]
        let mut c = to_cells(self.c0.forward(hid)); // [b N^2, l_h]
        for _ in 1..self.k {
            (h, c) = self.lstm.step_cells(h, c, b, n); // [b N^2, l_h] each
        }
        (h, c, p.agent)
    }

    /// `h_K` at the agent's cell of `obs` `[b, 3 N^2]` as [`AgentCell::readout`], with the
    /// heads' output on it; GPPN has no value map ([`AgentCell::value`] is `None`).
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    pub fn at_agent(&self, obs: Tensor<2>) -> AgentCell {
        let readout = self.features(obs); // [b, l_h]
        AgentCell {
            output: self.heads(readout.clone()),
            readout,
            value: None,
        }
    }

    /// The policy and the critic on the read-out `psi` `[b, l_h]`.
    fn heads(&self, psi: Tensor<2>) -> PolicyOutput {
        heads(psi, &self.policy, &self.critic, false)
    }

    /// `h_K` at the agent's cell, `[b, l_h]`.
    fn features(&self, obs: Tensor<2>) -> Tensor<2> {
        let [b, _] = obs.dims();
        let (h, _, agent) = self.plan(obs);
        let [_, l_h] = h.dims();
        let cells = self.size * self.size;
        let h: Tensor<3> = h.reshape([b, cells, l_h]); // [b, N^2, l_h]
        let agent: Tensor<3> = agent.reshape([b, 1, cells]); // [b, 1, N^2]
        agent.matmul(h).reshape([b, l_h]) // [b, l_h]
    }
}

impl ActorCritic for Gppn {
    /// `obs` `[b, 3 N^2]` -> logits `[b, actions]`, value `[b]`.
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        self.heads(self.features(obs))
    }

    /// The policy alone (skips the critic).
    fn logits(&self, obs: Tensor<2>) -> Tensor<2> {
        self.policy.forward(self.features(obs)) // [b, actions]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use xlvin_testkit::{assert_close, to_vec};

    /// A `[rows, cols]` tensor of varied values in `[-scale, scale)`.
    fn varied(rows: usize, cols: usize, scale: f32, salt: usize, device: &Device) -> Tensor<2> {
        let v: Vec<f32> = (0..rows * cols)
            .map(|k| (((k * 37 + salt) % 101) as f32 / 50.5 - 1.0) * scale)
            .collect();
        Tensor::from_data(TensorData::new(v, [rows, cols]), device)
    }

    #[test]
    fn fused_lstm_cell_equals_the_composed_one_forward_and_gradients() {
        // Gates up to +-20 reach both saturations of sigmoid and tanh (and tanh's clamp).
        let device = Device::flex().autodiff();
        let (m, hidden) = (37, 6);
        let gates = varied(m, 4 * hidden, 20.0, 3, &device).require_grad();
        let c = varied(m, hidden, 2.0, 11, &device).require_grad();
        let (hf, cf) = crate::fused::lstm_cell(&gates, &c).expect("Flex runs the fused cell");
        let (hc, cc) = cell_composed(gates.clone(), c.clone());
        assert_close(&to_vec(hf.clone()), &to_vec(hc.clone()), 1e-5, "h");
        assert_close(&to_vec(cf.clone()), &to_vec(cc.clone()), 1e-5, "c");
        // A loss weighting h and c differently, so both output gradients matter.
        let (wh, wc) = (
            varied(m, hidden, 1.0, 5, &device),
            varied(m, hidden, 1.0, 7, &device),
        );
        let gf = (hf * wh.clone() + cf * wc.clone()).sum().backward();
        let gc = (hc * wh + cc * wc).sum().backward();
        assert_close(
            &to_vec(gates.grad(&gf).unwrap()),
            &to_vec(gates.grad(&gc).unwrap()),
            1e-4,
            "gates",
        );
        assert_close(
            &to_vec(c.grad(&gf).unwrap()),
            &to_vec(c.grad(&gc).unwrap()),
            1e-4,
            "c",
        );
    }

    #[test]
    fn fused_lstm_cell_runs_without_autodiff_and_only_on_flex() {
        let device = Device::flex();
        let gates = varied(5, 8, 3.0, 1, &device);
        let c = varied(5, 2, 1.0, 2, &device);
        let (h, c2) = crate::fused::lstm_cell(&gates, &c).expect("Flex runs the fused cell");
        let (h_ref, c_ref) = cell_composed(gates, c);
        assert_close(&to_vec(h), &to_vec(h_ref), 1e-5, "h");
        assert_close(&to_vec(c2), &to_vec(c_ref), 1e-5, "c");
        #[cfg(feature = "ndarray")]
        {
            #[allow(deprecated)] // kept selectable beside Flex
            let nd = Device::ndarray();
            let (g, c) = (varied(5, 8, 3.0, 1, &nd), varied(5, 2, 1.0, 2, &nd));
            assert!(crate::fused::lstm_cell(&g, &c).is_none());
        }
    }
}
