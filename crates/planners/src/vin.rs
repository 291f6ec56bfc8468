//! The Value Iteration Network (Tamar, Wu, Thomas, Levine, Abbeel, NeurIPS 2016) as a PPO
//! actor-critic; see the crate docs for the equations and `docs/planners.md` for the
//! comparison with the reference code.

use burn::config::Config;
use burn::nn::conv::Conv2d;
use burn::nn::{Linear, LinearConfig};
use burn::prelude::*;
use serde::{Deserialize, Serialize};
use xlvin_ppo::{ActorCritic, PolicyOutput};
use xlvin_transition::init::seeded;

use crate::error::{PlannerError, at_least_one, positive};
use crate::grid::{conv3x3_same, heads, planes, read_at, row_bound_scale, same_conv, zeros};
use crate::planner::AgentCell;

fn d_k() -> usize {
    VinConfig::DEFAULT_K
}
fn d_hidden() -> usize {
    VinConfig::DEFAULT_HIDDEN_CHANNELS
}
fn d_q() -> usize {
    VinConfig::DEFAULT_Q_CHANNELS
}
fn d_operator_bound() -> f32 {
    VinConfig::DEFAULT_OPERATOR_BOUND
}

/// Configuration of a [`Vin`].
///
/// Serde (and so TOML) takes a table with `size` and `actions` and any of the other keys;
/// missing keys take the defaults below, unknown keys are an error. [`Config`] (burn's
/// JSON `save`/`load`) is implemented on the same serde form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VinConfig {
    /// Maze side `N` (observations are `[b, 3 N^2]`).
    pub size: usize,
    /// Number of actions (8 for the 8-connected mazes, 4 for 4-connected ones).
    pub actions: usize,
    /// Value iterations `K` (default [`VinConfig::DEFAULT_K`]).
    #[serde(default = "d_k")]
    pub k: usize,
    /// Channels `l_h` of the first convolution (default 150, as the VIN paper and the
    /// reference code).
    #[serde(default = "d_hidden")]
    pub hidden_channels: usize,
    /// Q channels `l_q` of the VI module (default 10, as the VIN paper and the reference
    /// code for grid worlds).
    #[serde(default = "d_q")]
    pub q_channels: usize,
    /// Whether each Q channel's `W_v` kernel is scaled to an L1 norm of at most
    /// [`VinConfig::operator_bound`], `W_v[a] / max(1, sum |W_v[a]| / b)` (default `false`:
    /// `W_v` as trained, as the VIN paper). Value iteration's `W_v[a]` is `gamma` times a
    /// transition distribution, of norm `gamma <= 1`, so with `b = 1` exact value
    /// iteration stays representable, and `|v_t| <= t max |W_r * r|` for any weights. The
    /// untrained VIN is the same network either way (`W_v` starts at zero); what the bound
    /// stops is training growing a kernel past `b`, after which `v_K` can grow
    /// geometrically in `K`. On 8x8 it stopped that growth and cost levels
    /// (docs/maze-results.md, "VIN's value maps"). This crate's option, after
    /// [`GvinConfig::bounded_operator`](crate::GvinConfig::bounded_operator); off in the
    /// shipped configs.
    #[serde(default)]
    pub bounded_operator: bool,
    /// The largest L1 norm `b` a `W_v` kernel may keep when [`VinConfig::bounded_operator`]
    /// is on (default 1). Ignored when the bound is off.
    #[serde(default = "d_operator_bound")]
    pub operator_bound: f32,
    /// Whether the critic reads the Q vector with its gradient stopped (default `false`:
    /// the critic and the policy share the planner, as for GPPN). With `true` the value
    /// loss trains the critic's linear map alone and the planner learns from the policy
    /// loss only; the forward pass is the same numbers either way. This crate's option,
    /// after [`GvinConfig::detach_critic`](crate::GvinConfig::detach_critic), which
    /// helped GVIN on 8x8 (docs/maze-results.md, "What breaks GVIN"); off in the shipped
    /// configs.
    #[serde(default)]
    pub detach_critic: bool,
    /// Seed of the initial weights.
    #[serde(default)]
    pub seed: u64,
}

impl Config for VinConfig {}

impl VinConfig {
    /// Default `K` = 20: the VIN paper's (and the reference code's) value for 16x16 grid
    /// worlds. The paper used 10 for 8x8; this crate uses 20 for both sizes because the
    /// value of the goal travels one cell per iteration and the 8x8 GPPN-style mazes of
    /// `xlvin-maze` have shortest paths of up to 23 steps (`docs/maze.md`).
    pub const DEFAULT_K: usize = 20;
    /// Default `l_h` = 150.
    pub const DEFAULT_HIDDEN_CHANNELS: usize = 150;
    /// Default `l_q` = 10.
    pub const DEFAULT_Q_CHANNELS: usize = 10;
    /// Default `b` = 1, the norm of value iteration's `W_v[a]` at `gamma = 1`.
    pub const DEFAULT_OPERATOR_BOUND: f32 = 1.0;

    /// A VIN for `size x size` mazes with `actions` actions and the default `K`, `l_h`,
    /// `l_q` and seed 0.
    pub fn new(size: usize, actions: usize) -> Self {
        Self {
            size,
            actions,
            k: Self::DEFAULT_K,
            hidden_channels: Self::DEFAULT_HIDDEN_CHANNELS,
            q_channels: Self::DEFAULT_Q_CHANNELS,
            bounded_operator: false,
            operator_bound: Self::DEFAULT_OPERATOR_BOUND,
            detach_critic: false,
            seed: 0,
        }
    }

    /// With `K` value iterations.
    pub fn with_k(mut self, k: usize) -> Self {
        self.k = k;
        self
    }

    /// With `l_h` hidden channels.
    pub fn with_hidden_channels(mut self, hidden_channels: usize) -> Self {
        self.hidden_channels = hidden_channels;
        self
    }

    /// With `l_q` Q channels.
    pub fn with_q_channels(mut self, q_channels: usize) -> Self {
        self.q_channels = q_channels;
        self
    }

    /// With each `W_v` kernel bounded to an L1 norm of [`VinConfig::operator_bound`]
    /// (`true`) or as trained (`false`).
    pub fn with_bounded_operator(mut self, bounded_operator: bool) -> Self {
        self.bounded_operator = bounded_operator;
        self
    }

    /// With another bound `b` on the L1 norm of a `W_v` kernel.
    pub fn with_operator_bound(mut self, operator_bound: f32) -> Self {
        self.operator_bound = operator_bound;
        self
    }

    /// With the critic's gradient stopped at the Q vector (or not).
    pub fn with_detach_critic(mut self, detach_critic: bool) -> Self {
        self.detach_critic = detach_critic;
        self
    }

    /// With another weight seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Length `3 N^2` of the flat observations the VIN takes.
    pub fn obs_dim(&self) -> usize {
        crate::grid::CHANNELS * self.size * self.size
    }

    /// Checks that every size is at least 1 and the bound is a positive number; the
    /// message names the first bad setting.
    pub fn validate(&self) -> Result<(), PlannerError> {
        at_least_one("vin", "size", self.size)?;
        at_least_one("vin", "actions", self.actions)?;
        at_least_one("vin", "k", self.k)?;
        at_least_one("vin", "hidden_channels", self.hidden_channels)?;
        at_least_one("vin", "q_channels", self.q_channels)?;
        positive(
            "vin",
            "operator_bound",
            self.operator_bound,
            "the largest L1 norm of a bounded W_v kernel",
        )
    }

    /// Builds the VIN on `device` (an autodiff device to train it).
    ///
    /// Weights and biases are drawn from `U(-1/sqrt(fan_in), 1/sqrt(fan_in))` (PyTorch's
    /// default, as the reference code) by [`seeded`] from `seed`, in field order; `W_v`
    /// ([`Vin::w`]) starts at zero, as in the reference code.
    ///
    /// # Panics
    /// When [`VinConfig::validate`] fails (the message names the setting).
    pub fn init(&self, device: &Device) -> Vin {
        if let Err(e) = self.validate() {
            panic!("invalid VIN configuration: {e}");
        }
        let (l_h, l_q) = (self.hidden_channels, self.q_channels);
        let vin = Vin {
            h: same_conv(2, l_h, 3, true, device),
            r: same_conv(l_h, 1, 1, false, device),
            q: same_conv(1, l_q, 3, false, device),
            w: same_conv(1, l_q, 3, false, device),
            fc: LinearConfig::new(l_q, self.actions)
                .with_bias(false)
                .init(device),
            critic: LinearConfig::new(l_q, 1).init(device),
            size: self.size,
            k: self.k,
            bounded_operator: self.bounded_operator,
            operator_bound: self.operator_bound,
            detach_critic: self.detach_critic,
        };
        let mut vin = seeded(vin, self.seed);
        vin.w.weight = zeros(vin.w.weight);
        vin
    }
}

/// The maps a VIN computes before its read-out (for inspection and tests).
#[derive(Debug, Clone)]
pub struct VinMaps {
    /// The reward map `r = f_R([walls, goal])`, `[b, N, N]`.
    pub reward: Tensor<3>,
    /// `v_K`, the value map after the `K` iterations, `[b, N, N]`.
    pub value: Tensor<3>,
    /// `Q_{K+1} = W_r * r + W_v * v_K`, the Q map the policy reads, `[b, l_q, N, N]`.
    pub q: Tensor<4>,
}

/// A Value Iteration Network actor-critic for `N x N` mazes (crate docs: equations).
///
/// The parameter fields are public so that tests and tools can read and set them through
/// burn's [`Param`](burn::module::Param) API; the names are those of the reference code.
#[derive(Module, Debug)]
pub struct Vin {
    /// `f_R`'s first layer: 3x3 convolution `[walls, goal]` (2 channels) `-> l_h`, with
    /// bias.
    pub h: Conv2d,
    /// `f_R`'s second layer: 1x1 convolution `l_h -> 1`, no bias; its output is the reward
    /// map `r`.
    pub r: Conv2d,
    /// `W_r`: 3x3 convolution `1 -> l_q`, no bias, the reward's part of every Q update.
    pub q: Conv2d,
    /// `W_v`: 3x3 convolution `1 -> l_q`, no bias, the value's part of every Q update;
    /// initialised to zero (the reference code's `self.w`). The update applies
    /// [`Vin::operator`], which is this kernel unless [`VinConfig::bounded_operator`].
    pub w: Conv2d,
    /// The policy: linear `l_q -> actions`, no bias, on the Q vector at the agent's cell.
    pub fc: Linear,
    /// The critic (this crate's addition): linear `l_q -> 1` on the same Q vector (with
    /// its gradient stopped there under [`VinConfig::detach_critic`]).
    pub critic: Linear,
    size: usize,
    k: usize,
    /// [`VinConfig::bounded_operator`] (not in the record: old checkpoints load).
    bounded_operator: bool,
    /// [`VinConfig::operator_bound`] (not in the record).
    operator_bound: f32,
    /// [`VinConfig::detach_critic`] (not in the record).
    detach_critic: bool,
}

impl Vin {
    /// Maze side `N`.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Value iterations `K`.
    pub fn iterations(&self) -> usize {
        self.k
    }

    /// Number of actions.
    pub fn actions(&self) -> usize {
        self.fc.weight.lazy_shape()[1]
    }

    /// The `W_v` kernels the value update applies, `[l_q, 1, 3, 3]`: [`Vin::w`]'s weight,
    /// each channel's kernel scaled to an L1 norm of at most [`VinConfig::operator_bound`]
    /// with [`VinConfig::bounded_operator`].
    pub fn operator(&self) -> Tensor<4> {
        let w = self.w.weight.val(); // [l_q, 1, 3, 3]
        if !self.bounded_operator {
            return w;
        }
        let [l_q, c, kh, kw] = w.dims();
        let kernels = w.clone().reshape([l_q, c * kh * kw]); // [l_q, 9]
        let scale = row_bound_scale(kernels, self.operator_bound).reshape([l_q, 1, 1, 1]);
        w / scale // [l_q, 1, 3, 3]
    }

    /// Reward, value and Q maps of `obs` `[b, 3 N^2]` (see [`VinMaps`]); they depend on
    /// the walls and the goal only, not on where the agent is.
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    pub fn maps(&self, obs: Tensor<2>) -> VinMaps {
        self.plan(obs).0
    }

    /// The maps and the agent's one-hot plane `[b, 1, N, N]`.
    fn plan(&self, obs: Tensor<2>) -> (VinMaps, Tensor<4>) {
        let [b, _] = obs.dims();
        let n = self.size;
        let p = planes(obs, n, "VIN");
        let x = Tensor::cat(vec![p.walls, p.goal], 1); // [b, 2, N, N]
        let h = self.h.forward(x); // [b, l_h, N, N]
        let r = self.r.forward(h); // [b, 1, N, N]
        // W_r * r is the same in every iteration: computed once (the reference convolves
        // [r, v] with [W_r, W_v] each time, which is the same sum).
        let q_r = self.q.forward(r.clone()); // [b, l_q, N, N]
        let w_v = self.operator(); // [l_q, 1, 3, 3]
        let mut v = q_r.clone().max_dim(1); // [b, 1, N, N]  v_1 = max_a W_r * r
        for _ in 1..self.k {
            let q = q_r.clone() + conv3x3_same(v, w_v.clone()); // [b, l_q, N, N]
            v = q.max_dim(1); // [b, 1, N, N]
        }
        let q = q_r + conv3x3_same(v.clone(), w_v); // [b, l_q, N, N]  Q_{K+1}
        let maps = VinMaps {
            reward: r.reshape([b, n, n]), // [b, N, N]
            value: v.reshape([b, n, n]),  // [b, N, N]
            q,
        };
        (maps, p.agent)
    }

    /// The Q vector at the agent's cell, `[b, l_q]`.
    fn features(&self, obs: Tensor<2>) -> Tensor<2> {
        let (maps, agent) = self.plan(obs);
        read_at(maps.q, agent) // [b, l_q]
    }

    /// The Q vector, `v_K` and the heads' output at the agent's cell of `obs` `[b, 3 N^2]`
    /// ([`AgentCell`]).
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    pub fn at_agent(&self, obs: Tensor<2>) -> AgentCell {
        let (maps, agent) = self.plan(obs);
        AgentCell::of_value_maps(maps.q, maps.value, agent, |psi| self.heads(psi))
    }

    /// The policy and the critic on the read-out `psi` `[b, l_q]`.
    fn heads(&self, psi: Tensor<2>) -> PolicyOutput {
        heads(psi, &self.fc, &self.critic, self.detach_critic)
    }
}

impl ActorCritic for Vin {
    /// `obs` `[b, 3 N^2]` -> logits `[b, actions]`, value `[b]`.
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        self.heads(self.features(obs))
    }

    /// The policy alone (skips the critic).
    fn logits(&self, obs: Tensor<2>) -> Tensor<2> {
        self.fc.forward(self.features(obs)) // [b, actions]
    }
}
