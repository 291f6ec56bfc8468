//! Grids, cells, the move set and the one movement rule shared by BFS, the environment
//! and value iteration.
//!
//! # Actions
//! Action `a` moves the agent by `MOVE_DELTAS[a]` = (d_row, d_col), rows growing
//! downwards:
//!
//! | action | 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 |
//! |---|---|---|---|---|---|---|---|---|
//! | move | N (-1, 0) | E (0, +1) | S (+1, 0) | W (0, -1) | NE (-1, +1) | SE (+1, +1) | SW (+1, -1) | NW (-1, -1) |
//!
//! The 4-connected move set is the first four actions, so an action index means the same
//! move under both sets.
//!
//! # Corner-cutting rule
//! A move is *legal* when its target cell is inside the grid and free. A diagonal move
//! must additionally not squeeze between two walls: it is illegal when **both** cells it
//! passes by orthogonally (`(r + dr, c)` and `(r, c + dc)`) are walls. Cutting past the
//! corner of a single wall is allowed. The relation is symmetric (a to b is legal iff b
//! to a is), so distances *to* the goal equal distances *from* it.

use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// A cell of a grid, `(row, col)` with row 0 at the top. Serialised as `[row, col]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(from = "[usize; 2]", into = "[usize; 2]")]
pub struct Cell {
    /// Row index, `0..size`, top to bottom.
    pub row: usize,
    /// Column index, `0..size`, left to right.
    pub col: usize,
}

impl Cell {
    /// The cell at `(row, col)`.
    pub const fn new(row: usize, col: usize) -> Self {
        Cell { row, col }
    }

    /// Row-major index in a grid of side `size`.
    pub const fn index(self, size: usize) -> usize {
        self.row * size + self.col
    }

    /// The cell of row-major index `i` in a grid of side `size`.
    pub const fn from_index(i: usize, size: usize) -> Self {
        Cell {
            row: i / size,
            col: i % size,
        }
    }
}

impl From<[usize; 2]> for Cell {
    fn from([row, col]: [usize; 2]) -> Self {
        Cell { row, col }
    }
}

impl From<Cell> for [usize; 2] {
    fn from(c: Cell) -> Self {
        [c.row, c.col]
    }
}

/// The (d_row, d_col) of each action; see the module docs for the table.
pub const MOVE_DELTAS: [(isize, isize); 8] = [
    (-1, 0),
    (0, 1),
    (1, 0),
    (0, -1),
    (-1, 1),
    (1, 1),
    (1, -1),
    (-1, -1),
];

/// Short names of the actions, in action order.
pub const MOVE_NAMES: [&str; 8] = ["N", "E", "S", "W", "NE", "SE", "SW", "NW"];

/// The move set: 4-connected (N, E, S, W) or 8-connected (plus the diagonals).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(try_from = "u8", into = "u8")]
pub enum Moves {
    /// N, E, S, W.
    Four,
    /// N, E, S, W, NE, SE, SW, NW (the paper's default).
    #[default]
    Eight,
}

impl Moves {
    /// Number of actions (4 or 8).
    pub const fn n_actions(self) -> usize {
        match self {
            Moves::Four => 4,
            Moves::Eight => 8,
        }
    }

    /// The move set with `n` actions (4 or 8), or `None`.
    pub const fn from_n(n: usize) -> Option<Self> {
        match n {
            4 => Some(Moves::Four),
            8 => Some(Moves::Eight),
            _ => None,
        }
    }
}

impl TryFrom<u8> for Moves {
    type Error = String;
    fn try_from(n: u8) -> Result<Self, String> {
        Moves::from_n(n as usize).ok_or_else(|| format!("moves must be 4 or 8, got {n}"))
    }
}

impl From<Moves> for u8 {
    fn from(m: Moves) -> u8 {
        m.n_actions() as u8
    }
}

/// A square grid of walls and free cells, row-major.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Grid {
    size: usize,
    walls: Vec<bool>,
}

impl Grid {
    /// A `size` x `size` grid, all free.
    pub fn open(size: usize) -> Self {
        Grid {
            size,
            walls: vec![false; size * size],
        }
    }

    /// A `size` x `size` grid, all walls.
    pub fn filled(size: usize) -> Self {
        Grid {
            size,
            walls: vec![true; size * size],
        }
    }

    /// A grid from row-major wall flags; `None` if `walls.len() != size * size`.
    pub fn from_walls(size: usize, walls: Vec<bool>) -> Option<Self> {
        (walls.len() == size * size).then_some(Grid { size, walls })
    }

    /// Side length.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Row-major wall flags (`true` = wall).
    pub fn walls(&self) -> &[bool] {
        &self.walls
    }

    /// Whether `cell` is inside the grid.
    pub fn contains(&self, cell: Cell) -> bool {
        cell.row < self.size && cell.col < self.size
    }

    /// Whether `cell` is a wall (cells outside the grid count as walls).
    pub fn is_wall(&self, cell: Cell) -> bool {
        !self.contains(cell) || self.walls[cell.index(self.size)]
    }

    /// Whether `cell` is inside the grid and free.
    pub fn is_free(&self, cell: Cell) -> bool {
        !self.is_wall(cell)
    }

    /// Sets `cell` to a wall (`true`) or free; ignores cells outside the grid.
    pub fn set_wall(&mut self, cell: Cell, wall: bool) {
        if self.contains(cell) {
            self.walls[cell.index(self.size)] = wall;
        }
    }

    /// Number of free cells.
    pub fn free_count(&self) -> usize {
        self.walls.iter().filter(|w| !**w).count()
    }

    /// Where `action` leads from `from`: `Some(target)` if the move is legal under the
    /// corner rule (module docs), `None` if it bumps a wall or the border. `action` must
    /// be `< 8`; the caller checks it against its move set.
    #[inline]
    pub fn try_move(&self, from: Cell, action: usize) -> Option<Cell> {
        let (dr, dc) = MOVE_DELTAS[action];
        let r = from.row as isize + dr;
        let c = from.col as isize + dc;
        let n = self.size as isize;
        if r < 0 || c < 0 || r >= n || c >= n {
            return None;
        }
        let (r, c) = (r as usize, c as usize);
        let s = self.size;
        if self.walls[r * s + c] {
            return None;
        }
        if dr != 0 && dc != 0 {
            // Both orthogonal neighbours are inside the grid because the target is.
            let side_a = self.walls[r * s + from.col];
            let side_b = self.walls[from.row * s + c];
            if side_a && side_b {
                return None;
            }
        }
        Some(Cell::new(r, c))
    }

    /// Copies `other` into `self`, reusing `self`'s buffer (no allocation when the sizes
    /// match).
    pub fn copy_from(&mut self, other: &Grid) {
        self.size = other.size;
        self.walls.clone_from(&other.walls);
    }

    /// Compact key of the wall layout (one bit per cell), for de-duplication.
    pub fn layout_key(&self) -> Vec<u64> {
        let mut key = vec![0u64; self.walls.len().div_ceil(64)];
        for (i, w) in self.walls.iter().enumerate() {
            if *w {
                key[i / 64] |= 1 << (i % 64);
            }
        }
        key
    }
}

/// Distance value of cells that BFS cannot reach.
pub const UNREACHABLE: u32 = u32::MAX;

/// Breadth-first search with reusable buffers (no allocation after the first call on a
/// grid of a given size).
#[derive(Debug, Clone, Default)]
pub struct Bfs {
    dist: Vec<u32>,
    queue: VecDeque<usize>,
}

impl Bfs {
    /// A BFS with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Shortest-path distances (number of moves) from `from` to every cell under `moves`
    /// and the corner rule; walls and unreachable cells get [`UNREACHABLE`]. Returns the
    /// distances, row-major. If `from` is a wall, everything is unreachable.
    pub fn run(&mut self, grid: &Grid, from: Cell, moves: Moves) -> &[u32] {
        let s = grid.size();
        self.dist.clear();
        self.dist.resize(s * s, UNREACHABLE);
        self.queue.clear();
        if grid.is_free(from) {
            self.dist[from.index(s)] = 0;
            self.queue.push_back(from.index(s));
        }
        while let Some(i) = self.queue.pop_front() {
            let cell = Cell::from_index(i, s);
            let d = self.dist[i] + 1;
            for a in 0..moves.n_actions() {
                if let Some(t) = grid.try_move(cell, a) {
                    let j = t.index(s);
                    if self.dist[j] == UNREACHABLE {
                        self.dist[j] = d;
                        self.queue.push_back(j);
                    }
                }
            }
        }
        &self.dist
    }

    /// The distances of the last [`Bfs::run`].
    pub fn distances(&self) -> &[u32] {
        &self.dist
    }
}

/// Shortest-path length from `from` to `to`, or `None` if `to` is unreachable.
pub fn bfs_distance(grid: &Grid, from: Cell, to: Cell, moves: Moves) -> Option<u32> {
    if !grid.contains(to) {
        return None;
    }
    let d = Bfs::new().run(grid, from, moves)[to.index(grid.size())];
    (d != UNREACHABLE).then_some(d)
}

/// One shortest path from `from` to `to` (both included; `[from]` when equal), or
/// `None` if `to` is unreachable. Among equally short paths it takes, at every step, the
/// lowest-index action.
pub fn shortest_path(grid: &Grid, from: Cell, to: Cell, moves: Moves) -> Option<Vec<Cell>> {
    if !grid.contains(to) || !grid.contains(from) {
        return None;
    }
    let mut bfs = Bfs::new();
    // Distances to the goal (the move relation is symmetric).
    let dist = bfs.run(grid, to, moves);
    let s = grid.size();
    let mut d = dist[from.index(s)];
    if d == UNREACHABLE {
        return None;
    }
    let mut path = Vec::with_capacity(d as usize + 1);
    let mut cell = from;
    path.push(cell);
    while d > 0 {
        let next = (0..moves.n_actions())
            .filter_map(|a| grid.try_move(cell, a))
            .find(|t| dist[t.index(s)] == d - 1)?;
        cell = next;
        d -= 1;
        path.push(cell);
    }
    Some(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(rows: &[&str]) -> Grid {
        let size = rows.len();
        let walls = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| c == '#'))
            .collect();
        Grid::from_walls(size, walls).unwrap()
    }

    #[test]
    fn diagonal_between_two_walls_is_blocked_past_one_is_allowed() {
        let g = grid(&[".#", "#."]);
        assert_eq!(g.try_move(Cell::new(0, 0), 5), None);
        assert_eq!(g.try_move(Cell::new(1, 1), 7), None);
        let g = grid(&[".#", ".."]);
        assert_eq!(g.try_move(Cell::new(0, 0), 5), Some(Cell::new(1, 1)));
        assert_eq!(g.try_move(Cell::new(1, 1), 7), Some(Cell::new(0, 0)));
    }

    #[test]
    fn moves_off_the_grid_or_into_walls_bump() {
        let g = grid(&["..", ".#"]);
        assert_eq!(g.try_move(Cell::new(0, 0), 0), None);
        assert_eq!(g.try_move(Cell::new(0, 0), 3), None);
        assert_eq!(g.try_move(Cell::new(0, 1), 2), None);
        assert_eq!(g.try_move(Cell::new(0, 0), 1), Some(Cell::new(0, 1)));
    }

    #[test]
    fn four_connected_distance_is_manhattan_on_open_grid_eight_is_chebyshev() {
        let g = Grid::open(6);
        let (a, b) = (Cell::new(1, 0), Cell::new(4, 5));
        assert_eq!(bfs_distance(&g, a, b, Moves::Four), Some(3 + 5));
        assert_eq!(bfs_distance(&g, a, b, Moves::Eight), Some(5));
    }

    #[test]
    fn walls_are_unreachable_and_separated_regions_too() {
        let g = grid(&["..#..", "..#..", "..#..", "..#..", "..#.."]);
        let d = Bfs::new().run(&g, Cell::new(0, 0), Moves::Eight).to_vec();
        assert_eq!(d[Cell::new(0, 2).index(5)], UNREACHABLE);
        assert_eq!(d[Cell::new(0, 3).index(5)], UNREACHABLE);
        assert_eq!(d[Cell::new(4, 1).index(5)], 4);
    }

    #[test]
    fn shortest_path_has_distance_plus_one_cells_each_a_legal_move() {
        let g = grid(&["....#", ".##.#", ".#...", ".#.#.", "...#."]);
        let (a, b) = (Cell::new(4, 2), Cell::new(0, 3));
        let path = shortest_path(&g, a, b, Moves::Eight).unwrap();
        let d = bfs_distance(&g, a, b, Moves::Eight).unwrap();
        assert_eq!(path.len(), d as usize + 1);
        assert_eq!((path[0], *path.last().unwrap()), (a, b));
        for w in path.windows(2) {
            assert!((0..8).any(|act| g.try_move(w[0], act) == Some(w[1])));
        }
    }

    #[test]
    fn cell_serialises_as_row_col_pair() {
        let json = serde_json::to_string(&Cell::new(3, 5)).unwrap();
        assert_eq!(json, "[3,5]");
        let back: Cell = serde_json::from_str(&json).unwrap();
        assert_eq!(back, Cell::new(3, 5));
    }

    #[test]
    fn moves_parse_only_four_or_eight() {
        assert_eq!(serde_json::from_str::<Moves>("8").unwrap(), Moves::Eight);
        assert_eq!(serde_json::from_str::<Moves>("4").unwrap(), Moves::Four);
        assert!(serde_json::from_str::<Moves>("6").is_err());
    }
}
