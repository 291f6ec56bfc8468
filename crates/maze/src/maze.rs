//! One maze: a wall layout with a start and a goal, and its difficulty.

use crate::error::{MazeError, Result};
use crate::grid::{Cell, Grid, Moves, bfs_distance};

/// A maze: walls, start, goal and difficulty (the BFS shortest-path length from start
/// to goal under the dataset's move set and the corner rule of [`crate::grid`]).
///
/// Construct with [`Maze::new`], which checks everything; the fields are read-only so a
/// `Maze` is valid by construction.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Maze {
    grid: Grid,
    start: Cell,
    goal: Cell,
    difficulty: u32,
    moves: Moves,
}

impl Maze {
    /// A maze from a layout, a start and a goal; computes the difficulty by BFS. Fails if
    /// start or goal is outside the grid or on a wall, if they coincide, or if the goal is
    /// unreachable from the start.
    pub fn new(grid: Grid, start: Cell, goal: Cell, moves: Moves) -> Result<Self> {
        for (name, c) in [("start", start), ("goal", goal)] {
            if !grid.contains(c) {
                return Err(MazeError::InvalidMaze(format!(
                    "{name} [{}, {}] is outside the {}x{} grid",
                    c.row,
                    c.col,
                    grid.size(),
                    grid.size()
                )));
            }
            if grid.is_wall(c) {
                return Err(MazeError::InvalidMaze(format!(
                    "{name} [{}, {}] is on a wall",
                    c.row, c.col
                )));
            }
        }
        if start == goal {
            return Err(MazeError::InvalidMaze(format!(
                "start and goal are the same cell [{}, {}]",
                start.row, start.col
            )));
        }
        let difficulty = bfs_distance(&grid, start, goal, moves).ok_or_else(|| {
            MazeError::InvalidMaze(format!(
                "goal [{}, {}] is unreachable from start [{}, {}] with {} moves",
                goal.row,
                goal.col,
                start.row,
                start.col,
                moves.n_actions()
            ))
        })?;
        Ok(Maze {
            grid,
            start,
            goal,
            difficulty,
            moves,
        })
    }

    /// The wall layout.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Side length.
    pub fn size(&self) -> usize {
        self.grid.size()
    }

    /// The start cell.
    pub fn start(&self) -> Cell {
        self.start
    }

    /// The goal cell.
    pub fn goal(&self) -> Cell {
        self.goal
    }

    /// Shortest-path length from start to goal (at least 1).
    pub fn difficulty(&self) -> u32 {
        self.difficulty
    }

    /// The move set the difficulty was computed under.
    pub fn moves(&self) -> Moves {
        self.moves
    }

    /// Walls as rows of 0/1 (1 = wall), the JSON form.
    pub fn wall_rows(&self) -> Vec<Vec<u8>> {
        self.grid
            .walls()
            .chunks(self.size())
            .map(|r| r.iter().map(|&w| w as u8).collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_rejects_wall_start_same_cells_and_unreachable_goal() {
        let mut g = Grid::open(3);
        g.set_wall(Cell::new(1, 0), true);
        g.set_wall(Cell::new(1, 1), true);
        g.set_wall(Cell::new(1, 2), true);
        assert!(Maze::new(g.clone(), Cell::new(1, 1), Cell::new(0, 0), Moves::Eight).is_err());
        assert!(Maze::new(g.clone(), Cell::new(0, 0), Cell::new(0, 0), Moves::Eight).is_err());
        assert!(Maze::new(g.clone(), Cell::new(0, 0), Cell::new(2, 2), Moves::Eight).is_err());
        assert!(Maze::new(g.clone(), Cell::new(0, 0), Cell::new(3, 0), Moves::Eight).is_err());
        let m = Maze::new(g, Cell::new(0, 0), Cell::new(0, 2), Moves::Eight).unwrap();
        assert_eq!(m.difficulty(), 2);
    }

    #[test]
    fn wall_rows_are_row_major_zero_one() {
        let mut g = Grid::open(2);
        g.set_wall(Cell::new(0, 1), true);
        let m = Maze::new(g, Cell::new(0, 0), Cell::new(1, 1), Moves::Eight).unwrap();
        assert_eq!(m.wall_rows(), vec![vec![0, 1], vec![0, 0]]);
    }
}
