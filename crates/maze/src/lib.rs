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
//! - [`env`](mod@env): [`MazeEnv`], the environment ([`xlvin_envs::Env`]): 3 x N x N
//!   observation, 8 (or 4) moves, +1 at the goal, -1 for a bump, -0.01 per step, step
//!   limit 4N; built from one maze or drawing from a dataset split/level on every reset.
//!   Steps never allocate.
//! - [`solve`]: the maze MDP, exact value iteration (V*, greedy optimal policy), the
//!   Bellman residual and the closed form of V* from BFS distances.
//! - [`curriculum`]: the continual-maze protocol's bookkeeping
//!   ([`curriculum::Curriculum`]) for trainers with their own episode loop.
//! - [`render`]: ASCII, PNG and an SVG difficulty histogram.
//!
//! # Design choices
//! - Cells outside the grid count as walls: moving off the edge is a bump.
//! - The goal is terminal; reaching it is the only success.
//! - Datasets never contain a maze twice, and by default never a wall layout twice, so
//!   held-out test mazes have layouts unseen in training.
//!
//! # Example
//! ```
//! use std::sync::Arc;
//! use xlvin_envs::{Action, Env};
//! use xlvin_maze::{Dataset, DatasetConfig, MazeEnv, MazeEnvConfig, MazeMdp, Rewards, Sampling, Split};
//!
//! // 8x8 GPPN-style mazes, 10 per difficulty 1..=4, 20 % held out.
//! let config = DatasetConfig {
//!     sampling: Sampling::PerLevel { min_difficulty: 1, max_difficulty: 4, per_level: 10 },
//!     ..DatasetConfig::new(8)
//! };
//! let dataset = Arc::new(Dataset::generate(&config)?);
//! // An env that resets onto a random train maze of difficulty 3.
//! let mut env = MazeEnv::from_dataset(dataset, Split::Train, Some(3), MazeEnvConfig::default())?;
//! env.reset(Some(0))?;
//! // Walk the optimal policy of exact value iteration: exactly 3 steps to the goal.
//! let mdp = MazeMdp::new(env.grid(), env.goal(), env.moves(), Rewards::default())?;
//! let vi = xlvin_maze::value_iteration(&mdp, 0.99, 1e-12, 100_000)?;
//! let mut steps = 0;
//! loop {
//!     let a = vi.policy[env.agent().index(env.size())].expect("not at the goal yet");
//!     steps += 1;
//!     if env.step(Action::Discrete(a))?.terminated {
//!         break;
//!     }
//! }
//! assert_eq!(steps, 3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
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
pub mod solve;

pub use crate::curriculum::{
    Curriculum, CurriculumConfig, EvalLevels, EvalRecord, Event, LevelOutcome, LevelStats,
};
pub use crate::dataset::{
    Dataset, DatasetConfig, DatasetOptions, DatasetSummary, Entry, LevelCount, Sampling, Split,
};
pub use crate::env::{MazeEnv, MazeEnvConfig, Rewards};
pub use crate::error::{MazeError, Result};
pub use crate::generate::{Generator, GeneratorKind, MazeGenerator};
pub use crate::grid::{Bfs, Cell, Grid, Moves, bfs_distance, shortest_path};
pub use crate::maze::Maze;
pub use crate::solve::{MazeMdp, ValueIteration, bellman_residual, value_iteration};
