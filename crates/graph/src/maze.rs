//! Maze MDPs as executor graphs: the MDP of a generated grid maze (`xlvin-maze`), in this
//! crate's [`Mdp`] form, so an executor can be pretrained on the graphs its maze agent
//! plans over.
//!
//! The MDP is the maze crate's own ([`xlvin_maze::MazeMdp`], built on the one movement
//! rule `Grid::try_move` and the env's [`Rewards`]); this module only renumbers it. States
//! are the free cells in row-major order (walls are not states); every action of a
//! decision state has one successor with probability 1 and reward `R(s, a)` = the env's
//! reward of that move (`goal` onto the goal, `bump` into a wall or off the grid, which
//! leaves the agent in place, `step` otherwise), which is how the random family gives its
//! rewards too (one `R(s, a)` per pair, the executor's node input `(v_t(s), R(s, a))`).
//! The maze crate's goal is terminal (value 0, a move onto it earns `goal` and nothing
//! after); here it is absorbing as the CartPole trees' ends are: every action loops back
//! with reward 0, so `v_t(goal) = 0` for every iterate and `Q(s, a) = goal + gamma * 0`
//! for a move onto it — value iteration on this graph equals
//! [`xlvin_maze::value_iteration`] cell by cell (tested, to 1e-9).
//!
//! # Why this crate depends on `xlvin-maze` (and not the other way)
//! Graph families are one type, [`GraphKind`](crate::GraphKind) / [`GraphFamily`](crate::GraphFamily),
//! which every pretraining config, evaluation set and run directory names; the maze family
//! belongs in it, so this crate must see the maze generator. The other direction (the maze
//! crate converting its MDP into an `xlvin_graph::Mdp`) would leave the family without a
//! home: `GraphKind` could not name a generator of a crate above it, and a second family
//! type in the executor would split that one concept in two. `xlvin-maze` stays free of
//! graphs (usable without any of this), there is no cycle (`xlvin-maze` depends only on
//! `xlvin-envs`), and both crates stay plain Rust without tensors; the price is that this
//! crate now builds `xlvin-maze` and `xlvin-envs` too.

use crate::mdp::{Mdp, MdpError};
use rand::Rng;
use serde::{Deserialize, Serialize};
use xlvin_maze::{MazeGenerator, MazeMdp};
// The maze crate's types that `maze_graph` and `MazeGraphs` take, re-exported so they can
// be built without naming `xlvin-maze`.
pub use xlvin_maze::{Generator, Maze, Moves, Rewards};

/// Mazes drawn before [`MazeGraphs::maze`] gives up on the difficulty range (each draw is
/// a fresh layout and start; only a range that a size can hardly hold gets near it).
pub const MAX_MAZE_ATTEMPTS: usize = 1000;

/// A setting of a graph generator that is out of range: the field, its value and what it
/// must be (`size = 0 must be at least 2`). [`InvalidSetting::within`] prefixes the
/// field with where the generator sits in a config (`graphs.size`, `eval[1].graphs.size`).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{field} = {value} {requirement}")]
pub struct InvalidSetting {
    /// The field, by its config path.
    pub field: String,
    /// Its value as written.
    pub value: String,
    /// What it must be.
    pub requirement: String,
}

impl InvalidSetting {
    /// A setting `field = value` that must be `requirement`.
    pub fn new(field: &str, value: impl std::fmt::Display, requirement: impl Into<String>) -> Self {
        Self {
            field: field.to_string(),
            value: value.to_string(),
            requirement: requirement.into(),
        }
    }

    /// The same error with the field under `prefix` (`prefix.field`).
    pub fn within(mut self, prefix: &str) -> Self {
        self.field = format!("{prefix}.{}", self.field);
        self
    }
}

/// The MDP of `maze` with `rewards` as a graph: states are its free cells in row-major
/// order, the goal absorbing (module docs).
pub fn maze_graph(maze: &Maze, rewards: Rewards) -> Result<Mdp, MdpError> {
    let mdp = MazeMdp::from_maze(maze, rewards)?;
    let (grid, n_cells, num_actions) = (maze.grid(), mdp.n_cells(), mdp.n_actions());
    let mut state_of = vec![usize::MAX; n_cells];
    let cells: Vec<usize> = (0..n_cells).filter(|&i| !grid.walls()[i]).collect();
    for (s, &i) in cells.iter().enumerate() {
        state_of[i] = s;
    }
    let mut next = Vec::with_capacity(cells.len() * num_actions);
    let mut reward = Vec::with_capacity(cells.len() * num_actions);
    for (s, &i) in cells.iter().enumerate() {
        for a in 0..num_actions {
            if mdp.is_decision_state(i) {
                // A move goes to a free cell (a bump stays on `i`), so it is a state.
                let (j, r, _terminal) = mdp.transition(i, a);
                next.push(state_of[j]);
                reward.push(r);
            } else {
                next.push(s);
                reward.push(0.0);
            }
        }
    }
    Mdp::deterministic(cells.len(), num_actions, &next, reward)
}

/// Maze MDPs ([`maze_graph`]) of generated `size` x `size` mazes whose difficulty (the
/// BFS distance from start to goal) lies in `min_difficulty..=max_difficulty`: per graph
/// a fresh layout and start, a difficulty uniform among the wanted distances present from
/// that start, then a goal uniform among the cells at that distance
/// ([`MazeGenerator::maze_with_any_difficulty`]). The graph holds every free cell (the
/// start only chose the goal).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MazeGraphs {
    /// Side length `N`, default 8.
    pub size: usize,
    /// Lowest difficulty, default 1.
    pub min_difficulty: u32,
    /// Highest difficulty, default 8.
    pub max_difficulty: u32,
    /// Move set: 8 (default) or 4 actions.
    pub moves: Moves,
    /// Layout generator, default GPPN style with decimation in `[0, 1]`
    /// (`{ kind = "gppn", decimation_min = 0.0, decimation_max = 1.0 }`).
    pub generator: Generator,
    /// The env's rewards, default `{ goal = 1.0, bump = -1.0, step = -0.01 }`.
    pub rewards: Rewards,
}

impl Default for MazeGraphs {
    fn default() -> Self {
        Self {
            size: 8,
            min_difficulty: 1,
            max_difficulty: 8,
            moves: Moves::default(),
            generator: Generator::default(),
            rewards: Rewards::default(),
        }
    }
}

impl MazeGraphs {
    /// Checks the settings: `size >= 2` (and what the generator needs of it),
    /// `1 <= min_difficulty <= max_difficulty <= size^2 - 1` (a shortest path visits each
    /// cell at most once), finite rewards.
    pub fn validate(&self) -> Result<(), InvalidSetting> {
        if self.size < 2 {
            return Err(InvalidSetting::new("size", self.size, "must be at least 2"));
        }
        if let Err(e) = self.generator.validate(self.size) {
            return Err(InvalidSetting::new(
                "generator",
                self.generator.name(),
                format!("does not fit size {}: {e}", self.size),
            ));
        }
        if self.min_difficulty < 1 {
            return Err(InvalidSetting::new(
                "min_difficulty",
                self.min_difficulty,
                "must be at least 1",
            ));
        }
        let longest = self.size.saturating_mul(self.size) - 1;
        if self.max_difficulty < self.min_difficulty || self.max_difficulty as usize > longest {
            return Err(InvalidSetting::new(
                "max_difficulty",
                self.max_difficulty,
                format!(
                    "must lie in {}..={longest} (min_difficulty..=size * size - 1)",
                    self.min_difficulty
                ),
            ));
        }
        let r = self.rewards;
        for (name, value) in [
            ("rewards.goal", r.goal),
            ("rewards.bump", r.bump),
            ("rewards.step", r.step),
        ] {
            if !value.is_finite() {
                return Err(InvalidSetting::new(name, value, "must be finite"));
            }
        }
        Ok(())
    }

    /// Draws one maze of a wanted difficulty (the generator is seeded from `rng`).
    pub fn maze<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<Maze, MdpError> {
        self.validate()?;
        let (lo, hi) = (self.min_difficulty, self.max_difficulty);
        let mut generator =
            MazeGenerator::new(self.size, self.generator, self.moves, rng.random())?;
        for _ in 0..MAX_MAZE_ATTEMPTS {
            if let Some(maze) = generator.maze_with_any_difficulty(|d| (lo..=hi).contains(&d))? {
                return Ok(maze);
            }
        }
        Err(MdpError::NoMaze {
            size: self.size,
            min_difficulty: lo,
            max_difficulty: hi,
            attempts: MAX_MAZE_ATTEMPTS,
        })
    }

    /// Draws one maze and returns its MDP ([`maze_graph`]).
    pub fn generate<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<Mdp, MdpError> {
        maze_graph(&self.maze(rng)?, self.rewards)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vi::{ViConfig, value_iteration};
    use rand::SeedableRng;
    use xlvin_maze::{Cell, Grid};

    #[test]
    fn a_three_cell_corridor_has_the_values_written_by_hand() {
        // Row 0 free, rows 1 and 2 walls; start at the left end, goal at the right end.
        let mut grid = Grid::filled(3);
        for c in 0..3 {
            grid.set_wall(Cell::new(0, c), false);
        }
        let maze = Maze::new(grid, Cell::new(0, 0), Cell::new(0, 2), Moves::Eight).unwrap();
        let g = maze_graph(&maze, Rewards::default()).unwrap();
        assert_eq!((g.num_states(), g.num_actions()), (3, 8));
        // State 1 (the middle) steps E onto the goal (+1) and W to state 0 (-0.01); every
        // other move bumps (-1, stays); the goal (state 2) loops with reward 0.
        assert_eq!(g.successors(1, 1).0, &[2]);
        assert_eq!(g.reward(1, 1), 1.0);
        assert_eq!((g.successors(1, 3).0, g.reward(1, 3)), (&[0][..], -0.01));
        assert_eq!((g.successors(1, 0).0, g.reward(1, 0)), (&[1][..], -1.0));
        assert!((0..8).all(|a| g.successors(2, a).0 == [2] && g.reward(2, a) == 0.0));
        // V*(middle) = +1 (one move onto the goal); V*(left) = -0.01 + 0.9 * 1 = 0.89.
        let cfg = ViConfig {
            gamma: 0.9,
            tol: 1e-12,
            max_steps: 100,
        };
        let trace = value_iteration(&g, &cfg).unwrap();
        let v = trace.last();
        assert!((v[0] - 0.89).abs() < 1e-12 && (v[1] - 1.0).abs() < 1e-12 && v[2] == 0.0);
        // v_1 = max_a R = (-0.01, +1, 0); v_2 has reached the fixed point.
        assert_eq!(trace.iterate(1), &[-0.01, 1.0, 0.0]);
        assert_eq!(trace.steps(), 3, "v_2 = v* and v_3 = v_2 stops it");
    }

    #[test]
    fn settings_out_of_range_name_their_field() {
        let bad = |m: MazeGraphs| m.validate().unwrap_err().to_string();
        let size0 = MazeGraphs {
            size: 0,
            ..Default::default()
        };
        assert_eq!(bad(size0), "size = 0 must be at least 2");
        let e = bad(MazeGraphs {
            max_difficulty: 64,
            ..Default::default()
        });
        assert_eq!(
            e,
            "max_difficulty = 64 must lie in 1..=63 (min_difficulty..=size * size - 1)"
        );
        let e = bad(MazeGraphs {
            min_difficulty: 0,
            ..Default::default()
        });
        assert_eq!(e, "min_difficulty = 0 must be at least 1");
        let e = MazeGraphs {
            size: 0,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .within("eval[2].graphs")
        .to_string();
        assert_eq!(e, "eval[2].graphs.size = 0 must be at least 2");
        // Generation refuses them too, before drawing anything.
        let mut rng = rand::rngs::StdRng::seed_from_u64(0);
        assert!(size0.generate(&mut rng).is_err());
    }
}
