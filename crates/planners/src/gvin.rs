//! The Generalized Value Iteration Network (Niu, Chen, Guo, Targonski, Smith, Kovačević,
//! "Generalized Value Iteration Networks: Life Beyond Lattices", AAAI 2018) on a maze's
//! move graph, as a PPO actor-critic; see the crate docs for the equations and
//! `docs/planners.md` for what this follows and what it leaves out.

use std::f64::consts::PI;

use burn::config::Config;
use burn::module::Param;
use burn::nn::conv::Conv2d;
use burn::nn::{Linear, LinearConfig};
use burn::prelude::*;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use xlvin_maze::grid::{MOVE_DELTAS, Moves};
use xlvin_ppo::{ActorCritic, PolicyOutput};
use xlvin_transition::init::seeded;

use crate::error::{PlannerError, at_least_one, positive};
use crate::planner::AgentCell;

/// Component number of the kernel weights' generator (`xlvin_seeds::derive(seed, _)`).
const KERNEL_WEIGHTS: u64 = 1;
use crate::grid::{conv3x3_same, heads, planes, read_at, row_bound_scale, same_conv};

fn d_k() -> usize {
    GvinConfig::DEFAULT_K
}
fn d_q() -> usize {
    GvinConfig::DEFAULT_Q_CHANNELS
}
fn d_directions() -> usize {
    GvinConfig::DEFAULT_DIRECTIONS
}
fn d_sharpness() -> u32 {
    GvinConfig::DEFAULT_SHARPNESS
}
fn d_gamma() -> f32 {
    GvinConfig::DEFAULT_GAMMA
}

fn d_operator_bound() -> f32 {
    GvinConfig::DEFAULT_OPERATOR_BOUND
}

/// Configuration of a [`Gvin`].
///
/// Serde (and so TOML) takes a table with `size` and `actions` and any of the other keys;
/// missing keys take the defaults below, unknown keys are an error. [`Config`] (burn's
/// JSON `save`/`load`) is implemented on the same serde form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GvinConfig {
    /// Maze side `N` (observations are `[b, 3 N^2]`).
    pub size: usize,
    /// Number of actions: 8 for the 8-connected mazes, 4 for 4-connected ones. It is also
    /// the move set of the graph the GVIN plans on (`xlvin_maze::grid::MOVE_DELTAS`).
    pub actions: usize,
    /// Value iterations `K` (default [`GvinConfig::DEFAULT_K`]).
    #[serde(default = "d_k")]
    pub k: usize,
    /// Q channels `l_q`, the "actions" of the graph convolution (default 10, as VIN's).
    #[serde(default = "d_q")]
    pub q_channels: usize,
    /// Reference directions `L` of the directional kernel, `theta_l = 2 pi l / L`
    /// (default 8).
    #[serde(default = "d_directions")]
    pub directions: usize,
    /// Exponent `t` of the directional kernel `((1 + cos(theta - theta_l)) / 2)^t`
    /// (default 4).
    #[serde(default = "d_sharpness")]
    pub sharpness: u32,
    /// The discount `gamma` of the update `q = P (r + gamma v)` (default 0.99).
    #[serde(default = "d_gamma")]
    pub gamma: f32,
    /// Whether the critic reads the Q vector with its gradient stopped (default `false`:
    /// the critic and the policy share the planner, as for VIN and GPPN). With `true` the
    /// value loss trains the critic's linear map alone and the planner learns from the
    /// policy loss only (docs/maze-results.md, "GVIN is given the maze's graph").
    #[serde(default)]
    pub detach_critic: bool,
    /// Whether every row of the operator is scaled to an L1 norm of at most 1, `P[a] /
    /// max(1, sum_m |P[a, m]|)` (or of at most [`GvinConfig::operator_bound`]; default
    /// `false`: `P = w K` as the paper writes it). A row of value iteration's transition
    /// matrix sums to 1, so its backup is a `gamma`-contraction; with the rows bounded
    /// to 1 the GVIN's is too, for any weights, and
    /// `|v_t| <= max |r| (1 - gamma^t) / (1 - gamma)`. The untrained GVIN is the same
    /// network either way (its rows start at norm 1, [`GvinConfig::init`]); what the bound
    /// stops is training growing a row past 1, after which `v_K` grows geometrically in
    /// `K` (docs/maze-results.md, "What the failing GVINs share").
    #[serde(default)]
    pub bounded_operator: bool,
    /// The largest L1 norm `b` a row may keep when [`GvinConfig::bounded_operator`] is on
    /// (default 1): each row becomes `P[a] / max(1, sum_m |P[a, m]| / b)`. Above 1 the
    /// backup is no longer a contraction, but its growth is capped:
    /// `|v_t| <= b max |r| sum_{j < t} (b gamma)^j`. With `b >= 1` the untrained GVIN is
    /// unchanged (its rows start at norm 1). Ignored when the bound is off.
    #[serde(default = "d_operator_bound")]
    pub operator_bound: f32,
    /// Whether `f_R` starts at 0 on free cells and above 0 on the goal: its bias 0 and its
    /// goal weight the magnitude of the drawn one (default `false`: bias and both weights
    /// as drawn, like every other layer's). GVIN scores a move that is not an edge 0, so
    /// its max over Q channels is value iteration's only while the values of legal moves
    /// are not below 0; an untrained reward below 0 at the goal makes the goal's cell the
    /// least valued (docs/maze-results.md, "What decides a GVIN run", for what this does to
    /// training). The start keeps the drawn weight's magnitude, so a weight drawn near 0
    /// starts the goal barely above 0, which training can still invert.
    #[serde(default)]
    pub positive_goal_init: bool,
    /// Seed of the initial weights.
    #[serde(default)]
    pub seed: u64,
}

impl Config for GvinConfig {}

impl GvinConfig {
    /// Default `K` = 20, as [`VinConfig::DEFAULT_K`](crate::VinConfig::DEFAULT_K): the
    /// value of the goal travels one edge per iteration.
    pub const DEFAULT_K: usize = 20;
    /// Default `l_q` = 10.
    pub const DEFAULT_Q_CHANNELS: usize = 10;
    /// Default `L` = 8: one reference direction per move of an 8-connected maze.
    pub const DEFAULT_DIRECTIONS: usize = 8;
    /// Default `t` = 4: the smallest exponent at which the kernel of the 8 lattice
    /// directions against 8 reference directions is invertible (`cos^(2t)(x / 2)` has
    /// frequencies up to `t`; 8 directions need 4), so every per-direction weighting is
    /// reachable. The GVIN paper treats `t` as a hyper-parameter; its value for mazes is
    /// not known here.
    pub const DEFAULT_SHARPNESS: u32 = 4;
    /// Default `gamma` = 0.99.
    pub const DEFAULT_GAMMA: f32 = 0.99;
    /// Default row bound `b` = 1: a row of value iteration's transition matrix sums to 1.
    pub const DEFAULT_OPERATOR_BOUND: f32 = 1.0;

    /// A GVIN for `size x size` mazes with `actions` actions and the default settings and
    /// seed 0.
    pub fn new(size: usize, actions: usize) -> Self {
        Self {
            size,
            actions,
            k: Self::DEFAULT_K,
            q_channels: Self::DEFAULT_Q_CHANNELS,
            directions: Self::DEFAULT_DIRECTIONS,
            sharpness: Self::DEFAULT_SHARPNESS,
            gamma: Self::DEFAULT_GAMMA,
            detach_critic: false,
            bounded_operator: false,
            operator_bound: Self::DEFAULT_OPERATOR_BOUND,
            positive_goal_init: false,
            seed: 0,
        }
    }

    /// With `K` value iterations.
    pub fn with_k(mut self, k: usize) -> Self {
        self.k = k;
        self
    }

    /// With `l_q` Q channels.
    pub fn with_q_channels(mut self, q_channels: usize) -> Self {
        self.q_channels = q_channels;
        self
    }

    /// With `L` reference directions.
    pub fn with_directions(mut self, directions: usize) -> Self {
        self.directions = directions;
        self
    }

    /// With the kernel exponent `t`.
    pub fn with_sharpness(mut self, sharpness: u32) -> Self {
        self.sharpness = sharpness;
        self
    }

    /// With the discount `gamma`.
    pub fn with_gamma(mut self, gamma: f32) -> Self {
        self.gamma = gamma;
        self
    }

    /// With the critic's gradient stopped at the Q vector (or not).
    pub fn with_detach_critic(mut self, detach_critic: bool) -> Self {
        self.detach_critic = detach_critic;
        self
    }

    /// With the operator's rows bounded to an L1 norm of [`GvinConfig::operator_bound`]
    /// (or not).
    pub fn with_bounded_operator(mut self, bounded_operator: bool) -> Self {
        self.bounded_operator = bounded_operator;
        self
    }

    /// With the largest L1 norm `b` of a bounded row.
    pub fn with_operator_bound(mut self, operator_bound: f32) -> Self {
        self.operator_bound = operator_bound;
        self
    }

    /// With `f_R` started at 0 on free cells and above 0 on the goal (or not).
    pub fn with_positive_goal_init(mut self, positive_goal_init: bool) -> Self {
        self.positive_goal_init = positive_goal_init;
        self
    }

    /// With another weight seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Length `3 N^2` of the flat observations the GVIN takes.
    pub fn obs_dim(&self) -> usize {
        crate::grid::CHANNELS * self.size * self.size
    }

    /// Checks every setting; the message names the first bad one, its value and what it
    /// must be.
    pub fn validate(&self) -> Result<(), PlannerError> {
        at_least_one("gvin", "size", self.size)?;
        if Moves::from_n(self.actions).is_none() {
            return Err(PlannerError::Config(format!(
                "gvin.actions = {} must be 4 or 8 (the move sets of the mazes, whose graph \
                 the GVIN plans on)",
                self.actions
            )));
        }
        at_least_one("gvin", "k", self.k)?;
        at_least_one("gvin", "q_channels", self.q_channels)?;
        at_least_one("gvin", "directions", self.directions)?;
        if !(self.gamma.is_finite() && self.gamma > 0.0 && self.gamma <= 1.0) {
            return Err(PlannerError::Config(format!(
                "gvin.gamma = {} must be in (0, 1]",
                self.gamma
            )));
        }
        positive(
            "gvin",
            "operator_bound",
            self.operator_bound,
            "the largest L1 norm of a bounded operator row",
        )
    }

    /// Builds the GVIN on `device` (an autodiff device to train it).
    ///
    /// `f_R` and the linear heads are drawn from `U(-1/sqrt(fan_in), 1/sqrt(fan_in))` by
    /// [`seeded`] from `seed`. The kernel weights `w` are drawn from `U(-1, 1)` with a
    /// generator seeded by `xlvin_seeds::derive(seed, 1)`, then each row `a` is scaled so
    /// that `sum_m |P[a, m]| = 1`: every Q channel of the untrained GVIN weighs its
    /// neighbours like a transition distribution, whose rows sum to 1 in value iteration,
    /// so the iterations neither blow up nor vanish (`|v_t| <= max |r| / (1 - gamma)`).
    /// Drawn like a linear layer's instead (`U(-1/sqrt(L), 1/sqrt(L))`), the operator's
    /// gain is about 2 per iteration, and an untrained GVIN's values reached 1e4 after 10
    /// iterations on 8x8 and 1e8 after 20 on 16x16, which saturates the policy; from zero
    /// (as VIN's `W_v`) the planner starts silent and learned more slowly
    /// (docs/planners.md). With [`GvinConfig::positive_goal_init`], `f_R`'s bias is then
    /// set to 0 and its goal weight to its absolute value.
    ///
    /// # Panics
    /// When [`GvinConfig::validate`] fails (the message names the setting).
    pub fn init(&self, device: &Device) -> Gvin {
        if let Err(e) = self.validate() {
            panic!("invalid GVIN configuration: {e}");
        }
        let (l_q, l) = (self.q_channels, self.directions);
        let gvin = Gvin {
            reward: same_conv(2, 1, 1, true, device),
            // `seeded` below re-draws `weight` and `bias` parameters only, not `w`.
            w: Param::from_tensor(Tensor::from_data(
                TensorData::new(self.initial_kernel_weights(), [l_q, l]),
                device,
            )),
            fc: LinearConfig::new(l_q, self.actions)
                .with_bias(false)
                .init(device),
            critic: LinearConfig::new(l_q, 1).init(device),
            size: self.size,
            k: self.k,
            sharpness: self.sharpness,
            gamma: self.gamma,
            detach_critic: self.detach_critic,
            bounded_operator: self.bounded_operator,
            operator_bound: self.operator_bound,
        };
        let mut gvin = seeded(gvin, self.seed);
        if self.positive_goal_init {
            gvin.reward = positive_goal(gvin.reward);
        }
        gvin
    }

    /// The initial `w` `[l_q, L]`, row-major (see [`GvinConfig::init`]).
    fn initial_kernel_weights(&self) -> Vec<f32> {
        let (l_q, l, moves) = (self.q_channels, self.directions, self.actions);
        let mut rng = StdRng::seed_from_u64(xlvin_seeds::derive(self.seed, KERNEL_WEIGHTS));
        let kernel = directional_kernel(l, moves, self.sharpness); // [L, moves]
        let mut w: Vec<f32> = (0..l_q * l).map(|_| rng.random_range(-1.0..1.0)).collect();
        for row in w.chunks_mut(l) {
            // sum_m |P[a, m]|, P[a, m] = sum_l w[a, l] K[l, m]
            let gain: f32 = (0..moves)
                .map(|m| {
                    (0..l)
                        .map(|j| row[j] * kernel[j * moves + m])
                        .sum::<f32>()
                        .abs()
                })
                .sum();
            if gain > 0.0 {
                row.iter_mut().for_each(|x| *x /= gain);
            }
        }
        w
    }
}

/// `f_R` (`[walls, goal] -> 1`, 1x1 with bias) with its bias 0 and its goal weight made
/// non-negative: the reward is then 0 on free cells and `|w_goal|` on the goal. The new
/// values are loaded into the same parameters (as [`seeded`] loads its draws), so they stay
/// leaves that train.
fn positive_goal(mut reward: Conv2d) -> Conv2d {
    let weight = reward.weight;
    let mut w: Vec<f32> = weight
        .val()
        .into_data()
        .try_to_vec()
        .expect("f32 parameters");
    // [1, 2, 1, 1]: channel 0 the walls, 1 the goal.
    w[1] = w[1].abs();
    reward.weight = xlvin_kernels::param::with_values(weight, w);
    reward.bias = reward.bias.map(|b| {
        let (id, shape, device) = (b.id, b.lazy_shape(), b.lazy_device());
        b.transform_for_load(Tensor::zeros(shape, &device), id)
    });
    reward
}

/// The direction `theta` of move `(d_row, d_col)` in the plane, rows growing downwards:
/// east 0, north `pi / 2`.
pub fn move_angle((dr, dc): (isize, isize)) -> f64 {
    (-(dr as f64)).atan2(dc as f64)
}

/// The directional kernel `K[l][d] = ((1 + cos(theta_d - theta_l)) / 2)^t` of the first
/// `moves` moves of `MOVE_DELTAS` against `directions` reference directions `theta_l = 2
/// pi l / L`, `[L, moves]`, row-major.
pub fn directional_kernel(directions: usize, moves: usize, sharpness: u32) -> Vec<f32> {
    let mut k = Vec::with_capacity(directions * moves);
    for l in 0..directions {
        let theta_l = 2.0 * PI * l as f64 / directions as f64;
        for &d in &MOVE_DELTAS[..moves] {
            let c = (1.0 + (move_angle(d) - theta_l).cos()) / 2.0;
            k.push(c.powi(sharpness as i32) as f32);
        }
    }
    k
}

/// The maps a GVIN computes before its read-out (for inspection and tests).
#[derive(Debug, Clone)]
pub struct GvinMaps {
    /// The reward graph signal `r = f_R([walls, goal])`, `[b, N, N]`.
    pub reward: Tensor<3>,
    /// The edges: `edges[b, d, i, j] = 1` when move `d` from cell `(i, j)` is legal in the
    /// maze (the target inside the grid and free, the diagonal corner rule of
    /// `xlvin_maze::grid`), else 0; `[b, moves, N, N]`.
    pub edges: Tensor<4>,
    /// The graph convolution operator per Q channel and move, `P = w K` (its rows scaled
    /// to an L1 norm of at most [`GvinConfig::operator_bound`] with
    /// [`GvinConfig::bounded_operator`]), `[l_q, moves]`.
    pub operator: Tensor<2>,
    /// `v_K`, the value map after the `K` iterations, `[b, N, N]`.
    pub value: Tensor<3>,
    /// `Q_K`, the Q map of the last iteration (the one the policy reads),
    /// `[b, l_q, N, N]`.
    pub q: Tensor<4>,
}

/// A Generalized Value Iteration Network actor-critic for `N x N` mazes (crate docs:
/// equations).
///
/// The parameter fields are public so that tests and tools can read and set them through
/// burn's [`Param`] API.
#[derive(Module, Debug)]
pub struct Gvin {
    /// `f_R`: 1x1 convolution `[walls, goal]` (2 channels) `-> 1` with bias, the reward
    /// of entering each node.
    pub reward: Conv2d,
    /// `w`: the directional kernel's weights `[l_q, L]`, `P[a, d] = sum_l w[a, l]
    /// K[l, d]`.
    pub w: Param<Tensor<2>>,
    /// The policy: linear `l_q -> actions`, no bias, on the Q vector at the agent's node.
    pub fc: Linear,
    /// The critic (this crate's addition): linear `l_q -> 1` on the same Q vector.
    pub critic: Linear,
    size: usize,
    k: usize,
    sharpness: u32,
    gamma: f32,
    /// [`GvinConfig::detach_critic`] (not in the record: old checkpoints load).
    detach_critic: bool,
    /// [`GvinConfig::bounded_operator`] (not in the record: old checkpoints load).
    bounded_operator: bool,
    /// [`GvinConfig::operator_bound`] (not in the record).
    operator_bound: f32,
}

impl Gvin {
    /// Maze side `N`.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Value iterations `K`.
    pub fn iterations(&self) -> usize {
        self.k
    }

    /// Number of actions (and moves of the graph).
    pub fn actions(&self) -> usize {
        self.fc.weight.lazy_shape()[1]
    }

    /// The graph convolution operator `P = w K` per Q channel and move (its rows scaled to
    /// an L1 norm of at most [`GvinConfig::operator_bound`] with
    /// [`GvinConfig::bounded_operator`]), `[l_q, moves]`: the weights' alone, the same for
    /// every maze ([`GvinMaps::operator`]).
    pub fn operator(&self) -> Tensor<2> {
        let w = self.w.val(); // [l_q, L]
        let [_, l] = w.dims();
        let moves = self.actions();
        let kernel = Tensor::<2>::from_data(
            TensorData::new(directional_kernel(l, moves, self.sharpness), [l, moves]),
            &w.device(),
        ); // [L, moves]
        let operator = w.matmul(kernel); // [l_q, moves]
        if self.bounded_operator {
            let scale = row_bound_scale(operator.clone(), self.operator_bound); // [l_q, 1]
            operator / scale // [l_q, moves]
        } else {
            operator
        }
    }

    /// Reward, edges, operator, value and Q maps of `obs` `[b, 3 N^2]` (see [`GvinMaps`]);
    /// they depend on the walls and the goal only, not on where the agent is.
    ///
    /// # Panics
    /// When `obs` is not `[b, 3 N^2]` (the message gives both shapes).
    pub fn maps(&self, obs: Tensor<2>) -> GvinMaps {
        self.plan(obs).0
    }

    /// The maps and the agent's one-hot plane `[b, 1, N, N]`.
    fn plan(&self, obs: Tensor<2>) -> (GvinMaps, Tensor<4>) {
        let [b, _] = obs.dims();
        let (n, moves) = (self.size, self.actions());
        let device = obs.device();
        let p = planes(obs, n, "GVIN");
        let free = p.walls.clone().neg().add_scalar(1.0); // [b, 1, N, N]
        let shift = Shifts::new(moves, &device);
        let edges = shift.edges(free, p.walls.clone()); // [b, moves, N, N]
        let r = self.reward.forward(Tensor::cat(vec![p.walls, p.goal], 1)); // [b, 1, N, N]

        let operator = self.operator(); // [l_q, moves]
        let [l_q, _] = operator.dims();
        let op: Tensor<3> = operator.clone().reshape([1, l_q, moves]); // [1, l_q, moves]

        // q_t[a, i] = sum_d P[a, d] edge_d(i) (r + gamma v_{t-1})(i + d),  v_0 = 0.
        let mut v = Tensor::<4>::zeros([b, 1, n, n], &device); // [b, 1, N, N]
        let mut q = None;
        for _ in 0..self.k {
            let u = r.clone() + v.mul_scalar(self.gamma); // [b, 1, N, N]
            let x = shift.apply(u) * edges.clone(); // [b, moves, N, N]
            let x: Tensor<3> = x.reshape([b, moves, n * n]); // [b, moves, N^2]
            let q_t: Tensor<3> = op.clone().matmul(x); // [b, l_q, N^2]
            v = q_t.clone().max_dim(1).reshape([b, 1, n, n]); // [b, 1, N, N]
            q = Some(q_t);
        }
        let q = q.expect("k >= 1 (validated)").reshape([b, l_q, n, n]); // [b, l_q, N, N]
        let maps = GvinMaps {
            reward: r.reshape([b, n, n]), // [b, N, N]
            edges,
            operator,
            value: v.reshape([b, n, n]), // [b, N, N]
            q,
        };
        (maps, p.agent)
    }

    /// The Q vector at the agent's node, `[b, l_q]`.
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

    /// The policy and the critic on the read-out `psi` `[b, l_q]` (the critic's gradient
    /// stopped at `psi` with [`GvinConfig::detach_critic`]).
    fn heads(&self, psi: Tensor<2>) -> PolicyOutput {
        heads(psi, &self.fc, &self.critic, self.detach_critic)
    }
}

/// The neighbours of every cell along the first `moves` moves of `MOVE_DELTAS`, as one
/// convolution with one-hot 3x3 kernels (zero beyond the border).
struct Shifts {
    /// `[moves, 1, 3, 3]`: kernel `d` is 1 at tap `(1 + d_row, 1 + d_col)`.
    kernel: Tensor<4>,
}

impl Shifts {
    fn new(moves: usize, device: &Device) -> Self {
        let mut k = vec![0.0f32; moves * 9];
        for (d, &(dr, dc)) in MOVE_DELTAS[..moves].iter().enumerate() {
            // Convolutions are cross-correlations: tap (1 + dr, 1 + dc) reads cell
            // (row + dr, col + dc).
            k[d * 9 + ((1 + dr) as usize) * 3 + (1 + dc) as usize] = 1.0;
        }
        let kernel = Tensor::from_data(TensorData::new(k, [moves, 1, 3, 3]), device);
        Self { kernel }
    }

    /// `out[b, d, i, j] = x[b, 0, (i, j) + d]`, 0 off the grid; `x` `[b, 1, N, N]` ->
    /// `[b, moves, N, N]`.
    fn apply(&self, x: Tensor<4>) -> Tensor<4> {
        conv3x3_same(x, self.kernel.clone())
    }

    /// The legal moves of every cell (see [`GvinMaps::edges`]) from the `free` and `walls`
    /// planes `[b, 1, N, N]`.
    fn edges(&self, free: Tensor<4>, walls: Tensor<4>) -> Tensor<4> {
        // From a free cell to a free cell inside the grid (the padding is 0 = not free).
        let legal = self.apply(free.clone()) * free; // [b, moves, N, N]
        if self.kernel.dims()[0] == 4 {
            return legal;
        }
        // A diagonal is illegal when both cells beside it, on its row and on its column,
        // are walls (the corner rule): NE = N, E; SE = S, E; SW = S, W; NW = N, W.
        let device = walls.device();
        let beside = self.apply(walls).narrow(1, 0, 4); // [b, 4, N, N]  N, E, S, W
        let index = |ids: [i64; 4]| Tensor::<1, Int>::from_data(TensorData::from(ids), &device);
        let vertical = beside.clone().select(1, index([0, 2, 2, 0])); // [b, 4, N, N]
        let horizontal = beside.select(1, index([1, 1, 3, 3])); // [b, 4, N, N]
        let corner = (vertical * horizontal).neg().add_scalar(1.0); // [b, 4, N, N]
        let ones = corner.ones_like(); // [b, 4, N, N]
        legal * Tensor::cat(vec![ones, corner], 1) // [b, 8, N, N]
    }
}

impl ActorCritic for Gvin {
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
