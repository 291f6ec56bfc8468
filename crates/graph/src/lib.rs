//! Synthetic MDP graphs, exact value iteration and the XLVIN tree index (plain Rust,
//! no tensors).
//!
//! This crate is the ground truth the GNN executor (`xlvin-executor`) learns from and
//! is checked against:
//!
//! - [`Mdp`]: a finite MDP as compact CSR arrays (for each `(s, a)` its successors with
//!   probabilities, and `R(s, a)`), validated on construction (indices in range,
//!   probabilities summing to 1); [`Mdp::union`] joins many graphs into one
//!   [`MdpBatch`] with state offsets, which is how the executor batches graphs.
//! - Seeded generators ([`generate`]): random deterministic graphs (seed appendix E,
//!   eqs. 8-10: |S| = 20, |A| = 8, uniform successor, `R ~ N(0, 1)`), Erdős–Rényi
//!   stochastic graphs, CartPole-style binary trees (seed Figure 8, right), and the MDPs
//!   of generated grid mazes ([`maze`]: the maze crate's own MDP, renumbered; why this
//!   crate depends on `xlvin-maze` is explained there).
//! - [`value_iteration`]: exact VI from `v_0 = 0` keeping every iterate (each one is a
//!   supervised step of executor pretraining), with the greedy policy.
//! - [`TreeIndex`]: the BFS-numbered complete `A`-ary tree the XLVIN agent expands, laid
//!   out so that the children of all internal nodes are one contiguous slice.
//! - [`GraphFile`]: the JSON exchange format read by `cargo xtask eval-executor`.
//!
//! Values are `f64` here (exact reference); the executor converts to `f32`.
//!
//! # Example
//! ```
//! use xlvin_graph::{Mdp, ViConfig, value_iteration};
//!
//! // Two states, two actions: from state 0, action 1 moves to state 1 with reward 1;
//! // every other (state, action) stays where it is with reward 0.
//! let next = [0, 1, 1, 1]; // next[s * A + a]
//! let mdp = Mdp::deterministic(2, 2, &next, vec![0.0, 1.0, 0.0, 0.0])?;
//! let vi = value_iteration(&mdp, &ViConfig::default())?; // gamma 0.9, from v_0 = 0
//! // V*(0) = max(0.9 V*(0), 1 + 0.9 V*(1)) = 1 and V*(1) = 0, reached after one update.
//! assert_eq!(vi.last(), &[1.0, 0.0]);
//! # Ok::<(), xlvin_graph::MdpError>(())
//! ```
#![deny(missing_docs)]

pub mod generate;
pub mod maze;
pub mod mdp;
pub mod tree;
pub mod vi;

pub use generate::{
    CartPoleTree, ErdosRenyi, GraphFamily, GraphKind, RandomDeterministic, UnknownGraphFamily,
};
pub use maze::{InvalidSetting, MazeGraphs, maze_graph};
pub use mdp::{GraphFile, GraphRecord, Mdp, MdpBatch, MdpError, argmax};
pub use tree::{TreeError, TreeIndex};
pub use vi::{ViConfig, ViTrace, bellman_update, value_iteration};
