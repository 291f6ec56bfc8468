//! The maze environment, in Gymnasium's shape ([`xlvin_envs::Env`]).
//!
//! An agent walks a grid maze from the start to the goal (the continual-maze task of the
//! XLVIN paper, seed appendix F; the observation, move set and rewards follow the
//! authors' maze environment as described in `docs/method.md` ("Continual maze"), marked
//! unconfirmed there, so they are all configurable).
//!
//! ## Action space
//! `Discrete(8)` (or `Discrete(4)` for 4-connected mazes): the moves of
//! [`crate::grid::MOVE_DELTAS`]: 0 N, 1 E, 2 S, 3 W, 4 NE, 5 SE, 6 SW, 7 NW. A diagonal
//! move may cut past the corner of one wall but not squeeze between two (see
//! [`crate::grid`]); BFS difficulty and value iteration use the same rule.
//!
//! ## Observation space
//! `Box(0, 1, (3, N, N), f32)`, flat and channel-major: element `ch * N * N + row * N +
//! col`.
//!
//! | channel | meaning | values |
//! |---|---|---|
//! | 0 | walls | 1 wall, 0 free |
//! | 1 | agent | 1 at the agent's cell, 0 elsewhere |
//! | 2 | goal | 1 at the goal cell, 0 elsewhere |
//!
//! ## Rewards ([`Rewards`], defaults)
//! - `goal = +1.0` for the move onto the goal (the episode terminates);
//! - `bump = -1.0` for a move into a wall or off the grid (the agent stays);
//! - `step = -0.01` for any other move.
//!
//! ## Start state
//! The agent at the maze's start cell. A single-maze env always resets onto its maze; a
//! dataset env resets onto a maze drawn uniformly from its selection (split and,
//! optionally, one difficulty), with the env's own seeded generator.
//!
//! ## Episode end
//! - Termination: the agent reaches the goal.
//! - Truncation: `step_limit` steps taken without reaching the goal; default
//!   [`DEFAULT_STEP_LIMIT_FACTOR`] x N (32 for 8x8, 64 for 16x16).
//!
//! Stepping never allocates: the observation is updated in place (two floats per move).

use crate::dataset::{Dataset, Split};
use crate::error::{MazeError, Result};
use crate::grid::{Cell, Grid, Moves};
use crate::maze::Maze;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use xlvin_envs::{Action, Env, EnvError, Space, Step};

/// The rewards of the maze MDP.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rewards {
    /// Reward of the move that reaches the goal (ends the episode).
    pub goal: f64,
    /// Reward of a move into a wall or off the grid (the agent stays).
    pub bump: f64,
    /// Reward of any other move.
    pub step: f64,
}

impl Default for Rewards {
    /// +1 at the goal, -1 for a bump, -0.01 per other step.
    fn default() -> Self {
        Rewards {
            goal: 1.0,
            bump: -1.0,
            step: -0.01,
        }
    }
}

/// Default step limit per unit of maze side: the limit is this times N.
pub const DEFAULT_STEP_LIMIT_FACTOR: usize = 4;

/// Configuration of a [`MazeEnv`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MazeEnvConfig {
    /// The rewards.
    pub rewards: Rewards,
    /// Steps after which the episode is truncated; `None`:
    /// [`DEFAULT_STEP_LIMIT_FACTOR`] x N.
    pub step_limit: Option<usize>,
}

#[derive(Debug, Clone)]
enum Source {
    Single(Arc<Maze>),
    Pool {
        dataset: Arc<Dataset>,
        split: Split,
        level: Option<u32>,
        indices: Vec<usize>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Status {
    NotReset,
    Running,
    Over,
}

/// A grid-maze environment (module docs for spaces, rewards and episode end).
#[derive(Debug, Clone)]
pub struct MazeEnv {
    id: String,
    size: usize,
    moves: Moves,
    action_space: Space,
    observation_space: Space,
    rewards: Rewards,
    step_limit: usize,
    source: Source,
    grid: Grid,
    start: Cell,
    goal: Cell,
    difficulty: u32,
    entry: Option<usize>,
    loaded: bool,
    agent: Cell,
    steps: usize,
    status: Status,
    obs: Vec<f32>,
    rng: StdRng,
}

impl MazeEnv {
    fn blank(size: usize, moves: Moves, config: MazeEnvConfig, source: Source) -> Result<Self> {
        let step_limit = config
            .step_limit
            .unwrap_or(DEFAULT_STEP_LIMIT_FACTOR * size);
        if step_limit == 0 {
            return Err(MazeError::InvalidConfig(
                "step_limit must be at least 1".into(),
            ));
        }
        let r = config.rewards;
        if ![r.goal, r.bump, r.step].iter().all(|x| x.is_finite()) {
            return Err(MazeError::InvalidConfig(format!(
                "rewards must be finite, got {r:?}"
            )));
        }
        let n = 3 * size * size;
        Ok(MazeEnv {
            id: format!("Maze{size}x{size}-v0"),
            size,
            moves,
            action_space: Space::Discrete {
                n: moves.n_actions(),
            },
            observation_space: Space::Box {
                low: vec![0.0; n],
                high: vec![1.0; n],
                shape: vec![3, size, size],
            },
            rewards: config.rewards,
            step_limit,
            source,
            grid: Grid::open(size),
            start: Cell::new(0, 0),
            goal: Cell::new(0, 0),
            difficulty: 0,
            entry: None,
            loaded: false,
            agent: Cell::new(0, 0),
            steps: 0,
            status: Status::NotReset,
            obs: vec![0.0; n],
            rng: StdRng::seed_from_u64(0),
        })
    }

    /// An env that always resets onto `maze` (its move set is the maze's).
    pub fn new(maze: Maze, config: MazeEnvConfig) -> Result<Self> {
        let maze = Arc::new(maze);
        let mut env = Self::blank(
            maze.size(),
            maze.moves(),
            config,
            Source::Single(Arc::clone(&maze)),
        )?;
        env.load(&maze, None);
        Ok(env)
    }

    /// An env that resets onto a uniformly drawn maze of `dataset`'s `split`, of
    /// difficulty `level` (any difficulty if `None`). Fails if the selection is empty.
    pub fn from_dataset(
        dataset: Arc<Dataset>,
        split: Split,
        level: Option<u32>,
        config: MazeEnvConfig,
    ) -> Result<Self> {
        let (size, moves) = (dataset.size(), dataset.moves());
        let source = Source::Pool {
            dataset,
            split,
            level: None,
            indices: Vec::new(),
        };
        let mut env = Self::blank(size, moves, config, source)?;
        env.set_selection(split, level)?;
        Ok(env)
    }

    /// Changes the mazes a dataset env resets onto (takes effect at the next reset).
    /// Fails for a single-maze env or an empty selection.
    pub fn set_selection(&mut self, split: Split, level: Option<u32>) -> Result<()> {
        let Source::Pool {
            dataset,
            split: s,
            level: l,
            indices,
        } = &mut self.source
        else {
            return Err(MazeError::InvalidConfig(
                "set_selection needs an env built from a dataset".into(),
            ));
        };
        indices.clear();
        match level {
            Some(d) => indices.extend_from_slice(dataset.indices(split, d)),
            None => indices.extend(
                dataset
                    .entries()
                    .iter()
                    .enumerate()
                    .filter(|(_, e)| e.split == split)
                    .map(|(i, _)| i),
            ),
        }
        if indices.is_empty() {
            return Err(MazeError::EmptyLevel {
                split: split.name(),
                difficulty: level.unwrap_or(0),
            });
        }
        *s = split;
        *l = level;
        Ok(())
    }

    /// Shorthand for [`MazeEnv::set_selection`] keeping the split.
    pub fn set_level(&mut self, level: u32) -> Result<()> {
        let split = self.split().unwrap_or(Split::Train);
        self.set_selection(split, Some(level))
    }

    /// The split a dataset env draws from (`None` for a single-maze env).
    pub fn split(&self) -> Option<Split> {
        match &self.source {
            Source::Pool { split, .. } => Some(*split),
            Source::Single(_) => None,
        }
    }

    /// The difficulty a dataset env draws from, if restricted to one.
    pub fn level(&self) -> Option<u32> {
        match &self.source {
            Source::Pool { level, .. } => *level,
            Source::Single(_) => None,
        }
    }

    /// Number of mazes a reset draws from (1 for a single-maze env).
    pub fn selection_len(&self) -> usize {
        match &self.source {
            Source::Pool { indices, .. } => indices.len(),
            Source::Single(_) => 1,
        }
    }

    /// The dataset of a dataset env.
    pub fn dataset(&self) -> Option<&Arc<Dataset>> {
        match &self.source {
            Source::Pool { dataset, .. } => Some(dataset),
            Source::Single(_) => None,
        }
    }

    fn load(&mut self, maze: &Maze, entry: Option<usize>) {
        let s = self.size;
        let nn = s * s;
        self.grid.copy_from(maze.grid());
        self.start = maze.start();
        self.goal = maze.goal();
        self.difficulty = maze.difficulty();
        self.entry = entry;
        self.loaded = true;
        for (o, &w) in self.obs[..nn].iter_mut().zip(maze.grid().walls()) {
            *o = if w { 1.0 } else { 0.0 };
        }
        self.obs[nn..].fill(0.0);
        self.obs[2 * nn + self.goal.index(s)] = 1.0;
        self.place_agent(self.start);
    }

    fn place_agent(&mut self, cell: Cell) {
        let nn = self.size * self.size;
        if self.loaded {
            self.obs[nn + self.agent.index(self.size)] = 0.0;
        }
        self.agent = cell;
        self.obs[nn + cell.index(self.size)] = 1.0;
        self.steps = 0;
        self.status = Status::Running;
    }

    /// Starts an episode on dataset entry `index` (any split) of a dataset env.
    pub fn reset_to_entry(&mut self, index: usize) -> Result<&[f32]> {
        let Source::Pool { dataset, .. } = &self.source else {
            return Err(MazeError::InvalidConfig(
                "reset_to_entry needs a dataset env".into(),
            ));
        };
        let dataset = Arc::clone(dataset);
        let entry = dataset.entries().get(index).ok_or_else(|| {
            MazeError::InvalidConfig(format!(
                "entry {index} out of range (dataset of {})",
                dataset.len()
            ))
        })?;
        self.load(&entry.maze, Some(index));
        Ok(&self.obs)
    }

    /// Starts an episode on `maze` (same size and move set as the env).
    pub fn reset_to_maze(&mut self, maze: &Maze) -> Result<&[f32]> {
        if maze.size() != self.size || maze.moves() != self.moves {
            return Err(MazeError::InvalidMaze(format!(
                "env is {}x{} with {} moves, maze {}x{} with {}",
                self.size,
                self.size,
                self.moves.n_actions(),
                maze.size(),
                maze.size(),
                maze.moves().n_actions()
            )));
        }
        self.load(maze, None);
        Ok(&self.obs)
    }

    /// The current observation (module docs for the layout).
    pub fn observation(&self) -> &[f32] {
        &self.obs
    }

    /// The agent's cell.
    pub fn agent(&self) -> Cell {
        self.agent
    }

    /// The current maze's start.
    pub fn start(&self) -> Cell {
        self.start
    }

    /// The current maze's goal.
    pub fn goal(&self) -> Cell {
        self.goal
    }

    /// The current maze's difficulty.
    pub fn difficulty(&self) -> u32 {
        self.difficulty
    }

    /// The current maze's layout.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The dataset entry of the current maze, if it came from the dataset.
    pub fn current_entry(&self) -> Option<usize> {
        self.entry
    }

    /// Steps taken in the current episode.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The step limit.
    pub fn step_limit(&self) -> usize {
        self.step_limit
    }

    /// The move set.
    pub fn moves(&self) -> Moves {
        self.moves
    }

    /// The rewards.
    pub fn rewards(&self) -> Rewards {
        self.rewards
    }

    /// Maze side length.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Whether the episode is over (a reset is needed before stepping).
    pub fn is_over(&self) -> bool {
        self.status == Status::Over
    }
}

impl Env for MazeEnv {
    fn id(&self) -> &str {
        &self.id
    }

    fn action_space(&self) -> &Space {
        &self.action_space
    }

    fn observation_space(&self) -> &Space {
        &self.observation_space
    }

    fn reset(&mut self, seed: Option<u64>) -> std::result::Result<&[f32], EnvError> {
        if let Some(seed) = seed {
            self.rng = StdRng::seed_from_u64(seed);
        }
        match &self.source {
            Source::Single(maze) => {
                let maze = Arc::clone(maze);
                self.load(&maze, None);
            }
            Source::Pool {
                dataset, indices, ..
            } => {
                let index = indices[self.rng.random_range(0..indices.len())];
                let dataset = Arc::clone(dataset);
                self.load(&dataset.entries()[index].maze, Some(index));
            }
        }
        Ok(&self.obs)
    }

    fn step(&mut self, action: Action<'_>) -> std::result::Result<Step<'_>, EnvError> {
        match self.status {
            Status::NotReset => return Err(EnvError::NotReset),
            Status::Over => return Err(EnvError::EpisodeOver),
            Status::Running => {}
        }
        let n = self.moves.n_actions();
        let a = match action {
            Action::Discrete(a) if a < n => a,
            Action::Discrete(a) => {
                return Err(EnvError::InvalidAction(format!("{a} is not in 0..{n}")));
            }
            Action::Continuous(_) => {
                return Err(EnvError::InvalidAction("maze actions are discrete".into()));
            }
        };
        self.steps += 1;
        let (reward, terminated) = match self.grid.try_move(self.agent, a) {
            None => (self.rewards.bump, false),
            Some(target) => {
                let nn = self.size * self.size;
                self.obs[nn + self.agent.index(self.size)] = 0.0;
                self.obs[nn + target.index(self.size)] = 1.0;
                self.agent = target;
                if target == self.goal {
                    (self.rewards.goal, true)
                } else {
                    (self.rewards.step, false)
                }
            }
        };
        let truncated = !terminated && self.steps >= self.step_limit;
        if terminated || truncated {
            self.status = Status::Over;
        }
        Ok(Step {
            observation: &self.obs,
            reward,
            terminated,
            truncated,
        })
    }

    /// `[row, col]` of the agent.
    fn state(&self) -> std::result::Result<Vec<f64>, EnvError> {
        if !self.loaded {
            return Err(EnvError::NotReset);
        }
        Ok(vec![self.agent.row as f64, self.agent.col as f64])
    }

    /// Puts the agent at `[row, col]` (a free cell other than the goal) in the current
    /// maze and restarts the step count.
    fn set_state(&mut self, state: &[f64]) -> std::result::Result<(), EnvError> {
        if !self.loaded {
            return Err(EnvError::NotReset);
        }
        let &[r, c] = state else {
            return Err(EnvError::InvalidState(format!(
                "expected [row, col], got {} values",
                state.len()
            )));
        };
        let s = self.size as f64;
        let ok = |x: f64| x.is_finite() && x.fract() == 0.0 && x >= 0.0 && x < s;
        if !ok(r) || !ok(c) {
            return Err(EnvError::InvalidState(format!(
                "[{r}, {c}] is not a cell of the {0}x{0} grid",
                self.size
            )));
        }
        let cell = Cell::new(r as usize, c as usize);
        if self.grid.is_wall(cell) {
            return Err(EnvError::InvalidState(format!("[{r}, {c}] is a wall")));
        }
        if cell == self.goal {
            return Err(EnvError::InvalidState(format!(
                "[{r}, {c}] is the goal (terminal)"
            )));
        }
        self.place_agent(cell);
        Ok(())
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(self.step_limit)
    }
}
