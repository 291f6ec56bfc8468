//! Grid-world mazes for the continual-maze task of XLVIN ("Neural Algorithmic Reasoners
//! are Implicit Planners", NeurIPS 2021, seed appendix F): the 8x8 and 16x16 mazes of
//! Lee et al. 2018 ("Gated Path Planning Networks"), their environment, exact solutions
//! and the continual-curriculum protocol. Plain Rust: no tensors, no burn.
//!
//! # Pieces
//! - [`grid`]: cells, the move set (8-connected by default, 4-connected as an option),
//!   the single movement rule (a diagonal may cut past one wall's corner but not squeeze
//!   between two) and BFS. Every other module moves through [`Grid::try_move`], so BFS
//!   difficulty, the environment and value iteration can never disagree.
//! - [`generate`]: GPPN-style (depth-first backtracker + decimation, the default) and
//!   VIN-style (random rectangles inside a border) layouts; start and goal on free,
//!   connected cells; deterministic from a seed (ChaCha12 `StdRng`, portable).
//! - [`maze`]: a [`Maze`] (walls, start, goal, difficulty = BFS shortest-path length),
//!   valid by construction.
//! - [`dataset`]: mazes per difficulty level with disjoint train/test splits, JSON on
//!   disk (a format any tool can read), checked on load.
//! - [`env`]: [`MazeEnv`], the environment ([`xlvin_envs::Env`]): 3 x N x N observation,
//!   8 (or 4) moves, +1 at the goal, -1 for a bump, -0.01 per step, step limit 4N; built
//!   from one maze or drawing from a dataset split/level on every reset. Steps never
//!   allocate.
//! - [`solve`]: the maze MDP, exact value iteration (V*, greedy optimal policy), the
//!   Bellman residual and the closed form of V* from BFS distances.
//! - [`curriculum`]: the continual-maze protocol as a driver over a
//!   [`curriculum::ContinualAgent`] trait and as bare bookkeeping
//!   ([`curriculum::Curriculum`]) for trainers with their own episode loop.
//! - [`scripted`]: scripted agents (shortest path; success with probability p).
//! - [`render`]: ASCII, PNG and an SVG difficulty histogram.
//!
//! # Design choices
//! - Cells outside the grid count as walls: moving off the edge is a bump.
//! - The goal is terminal; reaching it is the only success.
//! - Datasets never contain a maze twice, and by default never a wall layout twice, so
//!   held-out test mazes have layouts unseen in training.
//!
//! See `docs/maze.md` for the full description and measured speeds.
#![deny(missing_docs)]

pub mod curriculum;
pub mod dataset;
pub mod env;
pub mod error;
pub mod generate;
pub mod grid;
pub mod maze;
pub mod render;
pub mod scripted;
pub mod solve;

pub use crate::curriculum::{
    ContinualAgent, Curriculum, CurriculumConfig, CurriculumReport, run_curriculum,
};
pub use crate::dataset::{Dataset, DatasetConfig, Entry, LevelCount, Sampling, Split};
pub use crate::env::{MazeEnv, MazeEnvConfig, Rewards};
pub use crate::error::{MazeError, Result};
pub use crate::generate::{Generator, MazeGenerator};
pub use crate::grid::{Bfs, Cell, Grid, Moves, bfs_distance, shortest_path};
pub use crate::maze::Maze;
pub use crate::solve::{MazeMdp, ValueIteration, bellman_residual, value_iteration};
