//! Maze generators: GPPN-style (depth-first backtracker, then decimation) and VIN-style
//! (random rectangular obstacles inside a border). Everything is deterministic from a
//! seed: the random stream is `rand`'s `StdRng` (ChaCha12), which is portable.
//!
//! # GPPN style (default)
//! As in the maze generator of Lee et al. 2018 ("Gated Path Planning Networks"):
//! 1. Start all walls. The *lattice* cells are those with both coordinates even
//!    (`(size + 1) / 2` per side); a randomised depth-first backtracker carves a perfect
//!    maze (a spanning tree) between them, opening the wall cell between two lattice
//!    cells it joins.
//! 2. *Decimation*: draw `p` uniformly in `[decimation_min, decimation_max]` (GPPN's
//!    `--min-decimation 0 --max-decimation 1`), then remove every remaining wall cell that
//!    is not a *pillar* (both coordinates odd) independently with probability `p`. This
//!    opens loops and shortcuts; `p = 0` leaves a perfect maze.
//!
//! There is no extra border: the grid's edge is the border. For an even size (8, 16),
//! the last row and column have odd indices, so they start as walls and pillars and are
//! opened by decimation like any other wall.
//!
//! # VIN style
//! As the grid worlds of Tamar et al. 2016 ("Value Iteration Networks"): a one-cell wall
//! border, then `k` axis-aligned rectangles of walls, `k` uniform in
//! `0..=max_obstacles`, each of height and width uniform in `1..=max_obstacle_size`, at
//! a uniform position inside the border. Defaults: `max_obstacles = size`,
//! `max_obstacle_size = ceil(size / 4)`.
//!
//! # Start and goal
//! The start is uniform over free cells; the goal is uniform over the cells reachable
//! from it (other than itself), or over those at exactly the wanted distance
//! ([`MazeGenerator::maze_with_difficulty`]). A layout whose start reaches nothing is
//! redrawn, so every maze is connected by construction.

use crate::error::{MazeError, Result};
use crate::grid::{Bfs, Cell, Grid, Moves, UNREACHABLE};
use crate::maze::Maze;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};

/// Which generator, with its parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Generator {
    /// Depth-first backtracker maze, then walls removed with probability `p ~
    /// U[decimation_min, decimation_max]` (module docs).
    Gppn {
        /// Lower end of the decimation probability, in `[0, 1]`.
        decimation_min: f64,
        /// Upper end of the decimation probability, in `[decimation_min, 1]`.
        decimation_max: f64,
    },
    /// Random rectangular obstacles inside a border (module docs).
    Vin {
        /// Largest number of rectangles.
        max_obstacles: usize,
        /// Largest height and width of a rectangle, at least 1.
        max_obstacle_size: usize,
    },
}

impl Default for Generator {
    /// GPPN style with decimation drawn in `[0, 1]`.
    fn default() -> Self {
        Generator::Gppn {
            decimation_min: 0.0,
            decimation_max: 1.0,
        }
    }
}

impl Generator {
    /// GPPN style with decimation drawn in `[min, max]`.
    pub fn gppn(min: f64, max: f64) -> Self {
        Generator::Gppn {
            decimation_min: min,
            decimation_max: max,
        }
    }

    /// VIN style with the defaults for `size`: `max_obstacles = size`,
    /// `max_obstacle_size = ceil(size / 4)`.
    pub fn vin_default(size: usize) -> Self {
        Self::vin(size, None, None)
    }

    /// VIN style for mazes of side `size`; a parameter given as `None` takes its default
    /// of [`Generator::vin_default`].
    pub fn vin(
        size: usize,
        max_obstacles: Option<usize>,
        max_obstacle_size: Option<usize>,
    ) -> Self {
        Generator::Vin {
            max_obstacles: max_obstacles.unwrap_or(size),
            max_obstacle_size: max_obstacle_size.unwrap_or(size.div_ceil(4).max(1)),
        }
    }

    /// Which of the two generators this is.
    pub fn kind(&self) -> GeneratorKind {
        match self {
            Generator::Gppn { .. } => GeneratorKind::Gppn,
            Generator::Vin { .. } => GeneratorKind::Vin,
        }
    }

    /// Short name: `gppn` or `vin`.
    pub fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// Checks the parameters for mazes of side `size`.
    pub fn validate(&self, size: usize) -> Result<()> {
        match *self {
            Generator::Gppn {
                decimation_min: lo,
                decimation_max: hi,
            } => {
                if size < 2 {
                    return Err(MazeError::InvalidConfig(format!(
                        "GPPN mazes need size >= 2, got {size}"
                    )));
                }
                if !(0.0..=1.0).contains(&lo) || !(0.0..=1.0).contains(&hi) || lo > hi {
                    return Err(MazeError::InvalidConfig(format!(
                        "decimation range must satisfy 0 <= min <= max <= 1, got [{lo}, {hi}]"
                    )));
                }
            }
            Generator::Vin {
                max_obstacle_size, ..
            } => {
                if size < 4 {
                    return Err(MazeError::InvalidConfig(format!(
                        "VIN mazes need size >= 4 (a border around at least 2x2), got {size}"
                    )));
                }
                if max_obstacle_size == 0 {
                    return Err(MazeError::InvalidConfig(
                        "max_obstacle_size must be at least 1".into(),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Which generator, without its parameters: what a command line chooses with
/// `--generator gppn|vin` (parsed by [`FromStr`](std::str::FromStr)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GeneratorKind {
    /// [`Generator::Gppn`].
    Gppn,
    /// [`Generator::Vin`].
    Vin,
}

impl GeneratorKind {
    /// Every kind, in the order of [`GeneratorKind::NAMES`].
    pub const ALL: [GeneratorKind; 2] = [GeneratorKind::Gppn, GeneratorKind::Vin];

    /// The short names, as [`GeneratorKind::name`] gives them: `gppn`, `vin`.
    pub const NAMES: [&'static str; 2] = ["gppn", "vin"];

    /// Short name: `gppn` or `vin`.
    pub fn name(self) -> &'static str {
        match self {
            GeneratorKind::Gppn => Self::NAMES[0],
            GeneratorKind::Vin => Self::NAMES[1],
        }
    }
}

impl std::fmt::Display for GeneratorKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for GeneratorKind {
    type Err = MazeError;

    /// `gppn` or `vin`; anything else is [`MazeError::InvalidConfig`] naming it.
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                MazeError::InvalidConfig(format!("unknown generator {s:?} (gppn or vin)"))
            })
    }
}

/// A seeded maze generator with reusable scratch buffers.
#[derive(Debug, Clone)]
pub struct MazeGenerator {
    size: usize,
    generator: Generator,
    moves: Moves,
    rng: StdRng,
    bfs: Bfs,
    stack: Vec<usize>,
    cells: Vec<usize>,
}

/// Layout redraws allowed before a single maze gives up (only degenerate settings, such
/// as VIN rectangles filling a tiny grid, ever get near it).
const MAX_LAYOUT_REDRAWS: usize = 10_000;

impl MazeGenerator {
    /// A generator of `size` x `size` mazes, deterministic from `seed`.
    pub fn new(size: usize, generator: Generator, moves: Moves, seed: u64) -> Result<Self> {
        generator.validate(size)?;
        Ok(MazeGenerator {
            size,
            generator,
            moves,
            rng: StdRng::seed_from_u64(seed),
            bfs: Bfs::new(),
            stack: Vec::new(),
            cells: Vec::new(),
        })
    }

    /// Side length.
    pub fn size(&self) -> usize {
        self.size
    }

    /// The move set used for distances.
    pub fn moves(&self) -> Moves {
        self.moves
    }

    /// A fresh wall layout.
    pub fn layout(&mut self) -> Grid {
        match self.generator {
            Generator::Gppn {
                decimation_min,
                decimation_max,
            } => self.gppn_layout(decimation_min, decimation_max),
            Generator::Vin {
                max_obstacles,
                max_obstacle_size,
            } => self.vin_layout(max_obstacles, max_obstacle_size),
        }
    }

    fn gppn_layout(&mut self, lo: f64, hi: f64) -> Grid {
        let s = self.size;
        let mut grid = Grid::filled(s);
        let m = s.div_ceil(2); // lattice cells per side, at coordinates 0, 2, 4, ...
        let first = self.rng.random_range(0..m * m);
        let lattice_cell = |k: usize| Cell::new(2 * (k / m), 2 * (k % m));
        grid.set_wall(lattice_cell(first), false);
        self.stack.clear();
        self.stack.push(first);
        while let Some(&k) = self.stack.last() {
            let (lr, lc) = (k / m, k % m);
            let mut options = [0usize; 4];
            let mut n = 0;
            let candidates = [
                (lr > 0).then(|| k - m),
                (lc + 1 < m).then(|| k + 1),
                (lr + 1 < m).then(|| k + m),
                (lc > 0).then(|| k - 1),
            ];
            for j in candidates.into_iter().flatten() {
                if grid.is_wall(lattice_cell(j)) {
                    options[n] = j;
                    n += 1;
                }
            }
            if n == 0 {
                self.stack.pop();
                continue;
            }
            let j = options[self.rng.random_range(0..n)];
            let (a, b) = (lattice_cell(k), lattice_cell(j));
            grid.set_wall(Cell::new((a.row + b.row) / 2, (a.col + b.col) / 2), false);
            grid.set_wall(b, false);
            self.stack.push(j);
        }
        let p = if lo == hi {
            lo
        } else {
            self.rng.random_range(lo..=hi)
        };
        for r in 0..s {
            for c in 0..s {
                let cell = Cell::new(r, c);
                let pillar = r % 2 == 1 && c % 2 == 1;
                if grid.is_wall(cell) && !pillar && self.rng.random_bool(p) {
                    grid.set_wall(cell, false);
                }
            }
        }
        grid
    }

    fn vin_layout(&mut self, max_obstacles: usize, max_size: usize) -> Grid {
        let s = self.size;
        let mut grid = Grid::open(s);
        for i in 0..s {
            for c in [
                Cell::new(0, i),
                Cell::new(s - 1, i),
                Cell::new(i, 0),
                Cell::new(i, s - 1),
            ] {
                grid.set_wall(c, true);
            }
        }
        let inner = s - 2;
        let max_size = max_size.min(inner);
        let k = self.rng.random_range(0..=max_obstacles);
        for _ in 0..k {
            let h = self.rng.random_range(1..=max_size);
            let w = self.rng.random_range(1..=max_size);
            let r0 = self.rng.random_range(1..=inner + 1 - h);
            let c0 = self.rng.random_range(1..=inner + 1 - w);
            for r in r0..r0 + h {
                for c in c0..c0 + w {
                    grid.set_wall(Cell::new(r, c), true);
                }
            }
        }
        grid
    }

    /// Draws a layout and a start that reaches at least one other cell; leaves the BFS
    /// distances from the start in `self.bfs`.
    fn layout_and_start(&mut self) -> Result<(Grid, Cell)> {
        for _ in 0..MAX_LAYOUT_REDRAWS {
            let grid = self.layout();
            let free = grid.free_count();
            if free < 2 {
                continue;
            }
            let mut k = self.rng.random_range(0..free);
            let start_index = grid
                .walls()
                .iter()
                .position(|w| {
                    if *w {
                        return false;
                    }
                    if k == 0 {
                        return true;
                    }
                    k -= 1;
                    false
                })
                .expect("k < number of free cells");
            let start = Cell::from_index(start_index, self.size);
            let dist = self.bfs.run(&grid, start, self.moves);
            if dist.iter().any(|&d| d != UNREACHABLE && d > 0) {
                return Ok((grid, start));
            }
        }
        Err(MazeError::InvalidConfig(format!(
            "the {} generator produced no layout with two connected free cells in \
             {MAX_LAYOUT_REDRAWS} draws (size {})",
            self.generator.name(),
            self.size
        )))
    }

    /// A maze whose goal is uniform over the cells reachable from a uniform start.
    pub fn random_maze(&mut self) -> Result<Maze> {
        let (grid, start) = self.layout_and_start()?;
        self.cells.clear();
        self.cells.extend(
            self.bfs
                .distances()
                .iter()
                .enumerate()
                .filter(|(_, d)| **d != UNREACHABLE && **d > 0)
                .map(|(i, _)| i),
        );
        let goal = Cell::from_index(
            self.cells[self.rng.random_range(0..self.cells.len())],
            self.size,
        );
        Maze::new(grid, start, goal, self.moves)
    }

    /// One attempt at a maze of difficulty exactly `difficulty`: draws a layout and a
    /// start, then a goal uniform over the cells at that distance; `None` if there is none
    /// (draw again). See also [`MazeGenerator::maze_with_any_difficulty`].
    pub fn maze_with_difficulty(&mut self, difficulty: u32) -> Result<Option<Maze>> {
        self.maze_with_any_difficulty(|d| d == difficulty)
    }

    /// One attempt at a maze whose difficulty satisfies `wanted`: draws a layout and a
    /// start, picks a difficulty uniformly among the wanted distances present, then a goal
    /// uniformly among the cells at that distance. `None` if no wanted distance occurs.
    pub fn maze_with_any_difficulty(
        &mut self,
        mut wanted: impl FnMut(u32) -> bool,
    ) -> Result<Option<Maze>> {
        let (grid, start) = self.layout_and_start()?;
        let dist = self.bfs.distances();
        self.cells.clear();
        self.cells.extend(
            dist.iter()
                .filter(|&&d| d != UNREACHABLE && d > 0 && wanted(d))
                .map(|&d| d as usize),
        );
        self.cells.sort_unstable();
        self.cells.dedup();
        if self.cells.is_empty() {
            return Ok(None);
        }
        let d = self.cells[self.rng.random_range(0..self.cells.len())] as u32;
        self.cells.clear();
        self.cells.extend(
            dist.iter()
                .enumerate()
                .filter(|(_, x)| **x == d)
                .map(|(i, _)| i),
        );
        let goal = Cell::from_index(
            self.cells[self.rng.random_range(0..self.cells.len())],
            self.size,
        );
        Maze::new(grid, start, goal, self.moves).map(Some)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_decimation_gives_a_perfect_maze_on_the_lattice() {
        let mut g = MazeGenerator::new(9, Generator::gppn(0.0, 0.0), Moves::Four, 3).unwrap();
        let grid = g.layout();
        // A spanning tree on 5x5 lattice cells: 25 cells and 24 opened walls.
        assert_eq!(grid.free_count(), 25 + 24);
        for r in 0..9 {
            for c in 0..9 {
                if r % 2 == 0 && c % 2 == 0 {
                    assert!(grid.is_free(Cell::new(r, c)));
                }
                if r % 2 == 1 && c % 2 == 1 {
                    assert!(grid.is_wall(Cell::new(r, c)));
                }
            }
        }
    }

    #[test]
    fn full_decimation_leaves_only_pillars() {
        let mut g = MazeGenerator::new(8, Generator::gppn(1.0, 1.0), Moves::Eight, 1).unwrap();
        let grid = g.layout();
        for i in 0..64 {
            let c = Cell::from_index(i, 8);
            assert_eq!(grid.is_wall(c), c.row % 2 == 1 && c.col % 2 == 1);
        }
    }

    #[test]
    fn vin_layout_has_a_wall_border() {
        let mut g = MazeGenerator::new(8, Generator::vin_default(8), Moves::Eight, 5).unwrap();
        for _ in 0..20 {
            let grid = g.layout();
            for i in 0..8 {
                assert!(grid.is_wall(Cell::new(0, i)) && grid.is_wall(Cell::new(7, i)));
                assert!(grid.is_wall(Cell::new(i, 0)) && grid.is_wall(Cell::new(i, 7)));
            }
        }
    }

    #[test]
    fn bad_parameters_are_rejected() {
        assert!(MazeGenerator::new(1, Generator::default(), Moves::Eight, 0).is_err());
        assert!(MazeGenerator::new(8, Generator::gppn(0.5, 0.2), Moves::Eight, 0).is_err());
        assert!(MazeGenerator::new(8, Generator::gppn(-0.1, 0.2), Moves::Eight, 0).is_err());
        assert!(MazeGenerator::new(3, Generator::vin_default(3), Moves::Eight, 0).is_err());
        let bad = Generator::Vin {
            max_obstacles: 3,
            max_obstacle_size: 0,
        };
        assert!(MazeGenerator::new(8, bad, Moves::Eight, 0).is_err());
    }

    #[test]
    fn maze_with_difficulty_hits_the_level_or_returns_none() {
        let mut g = MazeGenerator::new(8, Generator::default(), Moves::Eight, 11).unwrap();
        let mut hits = 0;
        for _ in 0..50 {
            if let Some(m) = g.maze_with_difficulty(6).unwrap() {
                assert_eq!(m.difficulty(), 6);
                hits += 1;
            }
        }
        assert!(hits > 0);
    }

    #[test]
    fn a_generator_kind_parses_from_its_name_and_nothing_else() {
        for kind in GeneratorKind::ALL {
            assert_eq!(kind.name().parse::<GeneratorKind>().unwrap(), kind);
            assert_eq!(kind.to_string(), kind.name());
        }
        assert_eq!(Generator::default().kind(), GeneratorKind::Gppn);
        assert_eq!(Generator::vin_default(8).name(), "vin");
        let err = "maze".parse::<GeneratorKind>().unwrap_err().to_string();
        assert!(
            err.contains("\"maze\"") && err.contains("gppn or vin"),
            "{err}"
        );
    }

    #[test]
    fn vin_parameters_left_out_take_the_defaults_of_vin_default() {
        for size in [4, 8, 9, 16] {
            assert_eq!(
                Generator::vin(size, None, None),
                Generator::vin_default(size)
            );
        }
        assert_eq!(
            Generator::vin(16, Some(3), None),
            Generator::Vin {
                max_obstacles: 3,
                max_obstacle_size: 4
            }
        );
        assert_eq!(
            Generator::vin(16, None, Some(2)),
            Generator::Vin {
                max_obstacles: 16,
                max_obstacle_size: 2
            }
        );
    }
}
