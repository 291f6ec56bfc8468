//! The standard implicit planners that XLVIN is compared with on grid mazes, as burn
//! modules that PPO trains ([`xlvin_ppo::ActorCritic`]):
//!
//! - [`Vin`]: the Value Iteration Network (Tamar, Wu, Thomas, Levine, Abbeel, "Value
//!   Iteration Networks", NeurIPS 2016), after the PyTorch reference code
//!   (kentsommer/pytorch-value-iteration-networks, `model.py`);
//! - [`Gvin`]: the Generalized Value Iteration Network (Niu, Chen, Guo, Targonski, Smith,
//!   Kovačević, "Generalized Value Iteration Networks: Life Beyond Lattices", AAAI 2018),
//!   on the maze's move graph with the paper's directional kernel (no reference code was
//!   found; written from the paper);
//! - [`Gppn`]: the Gated Path Planning Network (Lee, Parisotto, Chaplot, Xing,
//!   Salakhutdinov, "Gated Path Planning Networks", ICML 2018), after the authors' code
//!   (lileee/gated-path-planning-networks, `models/GPPN.py`);
//! - [`Planner`] / [`PlannerConfig`]: any of them, chosen at run time.
//!
//! # Observations
//! All take the maze observations of `xlvin-maze` *flat*, `[b, 3 N^2]`, channel-major
//! (element `ch N^2 + row N + col`): channel 0 the walls (1 = wall), 1 the agent's one-hot,
//! 2 the goal's one-hot. A wrong length panics with a message naming the planner, the
//! expected and the actual shape (a programming error, as in burn itself).
//!
//! # VIN
//! With `x = [walls, goal]` (`2 x N x N`), `*` a same-padded convolution (zero padding),
//! `l_h` hidden and `l_q` Q channels:
//!
//! ```text
//! r       = W_r1 * (W_h * x + b_h)                 reward map, 1 x N x N  (f_R, linear)
//! Q_1     = W_r * r,             v_1 = max_a Q_1   l_q x N x N, 1 x N x N
//! Q_{t+1} = W_r * r + W_v * v_t, v_{t+1} = max_a Q_{t+1}     t = 1 .. K-1
//! Q_{K+1} = W_r * r + W_v * v_K
//! psi     = Q_{K+1}[:, agent]                      l_q  (attention: the agent's cell)
//! logits  = W_pi psi                               actions
//! value   = w_c . psi + b_c                        (this crate's critic)
//! ```
//!
//! This is the VI module of the paper (section 3: `Q_{a,i',j'} = sum_{l,i,j} W^R_{a,l,i,j}
//! R_{l,i'-i,j'-j} + W^V_{a,i,j} V_{i'-i,j'-j}`, `V_{i,j} = max_a Q_{a,i,j}`, the
//! attention `psi(s) = Q(., i_s, j_s)` and the reactive policy on `psi`), with the
//! reference code's iteration count: `K` max-poolings and `K + 1` Q maps, the last one
//! read. With `W_r` the centre tap and `W_v[a]` = `gamma` at the neighbour of move `a`, one
//! iteration is exactly one Bellman backup `v_{t+1}(s) = max_a r(s) + gamma v_t(s + d_a)`
//! (tested against a hand-written value iteration). `VinConfig::bounded_operator` divides
//! each kernel `W_v[a]` by `max(1, sum |W_v[a]| / b)` (`b` = `VinConfig::operator_bound`,
//! default 1): value iteration's kernels have norm `gamma`, so it stays representable,
//! and `|v_K| <= max |W_r * r| sum_{j < K} b^j` for any weights.
//! `VinConfig::detach_critic` stops the critic's gradient at the Q vector, as GVIN's
//! option does: the same forward pass, the planner trained by the policy loss alone.
//!
//! # GVIN
//! The maze as a graph: a node per cell, an edge `i -> i + d_m` for every move `m` of the
//! maze's move set (`xlvin_maze::grid::MOVE_DELTAS`, 4 or 8 moves) that is legal there
//! (target inside the grid and free, the diagonal corner rule), `theta_m` the move's
//! direction. With `l_q` Q channels and `L` reference directions `theta_l = 2 pi l / L`:
//!
//! ```text
//! r        = w_R . [walls, goal] + b_R                 reward of entering a node
//! K[l, m]  = ((1 + cos(theta_m - theta_l)) / 2)^t      the directional kernel
//! P[a, m]  = sum_l w[a, l] K[l, m]                     graph convolution per Q channel
//! q_t(a,i) = sum_m P[a, m] edge_m(i) (r + gamma v_{t-1})(i + d_m),   v_0 = 0
//! v_t(i)   = max_a q_t(a, i)                           t = 1 .. K
//! psi      = q_K[:, agent]                             l_q
//! logits   = W_pi psi,   value = w_c . psi + b_c
//! ```
//!
//! GVIN's update `q^(a) = P^(a) (r + gamma v)`, `P^(a)_ij = 1[j in N(i)] sum_l w_l^(a)
//! K(theta_ij, theta_l)`, on the graph of legal moves: the walls enter through the edges,
//! not through the reward. On a lattice `theta_ij` takes one value per move, so `P` is an
//! `l_q x moves` matrix. With `L` = `moves`, `w = K^-1` and `gamma` the discount, one
//! iteration is one Bellman backup over the legal moves (tested against a hand-written
//! value iteration). `GvinConfig::bounded_operator` divides each row `P[a]` by
//! `max(1, sum_m |P[a, m]|)`, which makes the backup a `gamma`-contraction for any
//! weights, as value iteration's is; `GvinConfig::operator_bound` `b` lets a row keep an
//! L1 norm up to `b` instead (`max(1, sum_m |P[a, m]| / b)`), capping the values' growth
//! at `(b gamma)^K` rather than ruling it out. A move that is not an edge scores 0, so
//! the max over Q channels is value iteration's only while the legal moves' values are
//! not below 0; `GvinConfig::positive_goal_init` starts `r` at 0 on free cells and above 0
//! on the goal (bias 0, the goal weight's magnitude), where a drawn `r` can start the
//! goal as the least valued cell.
//!
//! # GPPN
//! With `x = [1 - walls, goal]` (the reference's map design has 1 = free):
//!
//! ```text
//! hid          = W_hid * x + b_hid                           l_h x N x N
//! h_1, c_1     = W_h0 * hid + b_h0,  W_c0 * hid + b_c0       (the reference's h0, c0)
//! x_t          = W_F * h_t + b_F                             1 x N x N, F x F kernel
//! i, f, g, o   = W_ih x_t + b_ih + W_hh h_t + b_hh           per cell, 4 l_h channels
//! c_{t+1}      = s(f) c_t + s(i) tanh(g)
//! h_{t+1}      = s(o) tanh(c_{t+1})                          t = 1 .. K-1
//! psi          = h_K[:, agent]                               l_h
//! logits       = W_pi psi                                    actions
//! value        = w_c . psi + b_c                             (this crate's critic)
//! ```
//!
//! The paper's GPPN replaces VIN's `max_a` update by an LSTM whose input gathers the
//! neighbourhood through a convolution; the official code's LSTM input is the
//! convolution of the previous hidden map alone (no separate reward map), and the maze
//! enters through the initial state. This crate follows the code.
//!
//! # Design choices
//! - The agent's channel is not an input of the planning maps: as in both references, the
//!   maps depend on the walls and the goal only and the agent's position selects the cell
//!   that the heads read (`psi`); GVIN is given the maze's graph, as in its paper.
//!   Moving the agent changes the logits only through that cell.
//! - The read-out multiplies the map by the agent's one-hot and sums over the cells (a
//!   batched matrix product), which equals the references' gather for a one-hot channel.
//!   GPPN's 1x1 policy convolution is applied to the one cell read, which is the same map.
//! - Critic (neither reference has one; PPO needs one): a linear layer on the same
//!   read-out `psi` as the policy.
//! - In VIN, `W_r * r` is computed once and reused by every iteration (the reference
//!   convolves `[r, v]` with `[W_r, W_v]` each time: the same sum).
//! - Initialisation as the references, drawn from the config's `seed` on the host
//!   ([`xlvin_transition::init::seeded`]), so a seed gives the same weights on every
//!   backend: `U(-1/sqrt(fan_in), 1/sqrt(fan_in))` for convolutions and linear layers,
//!   VIN's `W_v` zero, GPPN's LSTM `U(-1/sqrt(l_h), 1/sqrt(l_h))`. The policy's output is
//!   not scaled down (CleanRL's gain 0.01 is an MLP convention; the references do not).
//! - Configs are plain serde structs with defaults (so a TOML table may give only `size`
//!   and `actions`) that also implement burn's [`Config`](burn::config::Config) and offer
//!   burn-style `new` / `with_*` builders; `init` panics on an invalid config, `validate`
//!   reports it as a [`PlannerError`].
//! - Parameter fields are public (named as in the references) so tests set weights through
//!   burn's `Param` API; [`Vin::maps`], [`Gvin::maps`] and [`Gppn::maps`] expose the
//!   planning maps, and [`Planner::at_agent`] the read-out and value at the agent's cell
//!   (what the value probe of `cargo xtask probe-maze` reads).
//!
//! See `docs/planners.md` for the defaults and their sources, the deviations from the
//! reference code, the tests and the benchmark.
#![deny(missing_docs)]

mod error;
mod fused;
pub mod gppn;
mod grid;
pub mod gvin;
pub mod planner;
pub mod vin;

pub use error::PlannerError;
pub use gppn::{ConvLstm, Gppn, GppnConfig, GppnMaps};
pub use gvin::{Gvin, GvinConfig, GvinMaps};
pub use planner::{AgentCell, Planner, PlannerConfig};
pub use vin::{Vin, VinConfig, VinMaps};
