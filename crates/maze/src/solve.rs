//! Exact solutions of the maze MDP: value iteration (V* and a greedy optimal policy) and
//! the closed form of V* from BFS distances.
//!
//! The MDP is the environment's ([`crate::env`]): states are the free cells, the goal is
//! terminal (value 0), action `a` in state `s` leads to the target of the move if it is
//! legal (reward `goal` if that is the goal, `step` otherwise) and leaves the agent in
//! place with reward `bump` otherwise. Moves and corner rule are [`crate::grid`]'s.
//!
//! With the default rewards (and whenever `bump <= step < 0 < goal` and `0 < gamma <
//! 1`), a state at BFS distance `d >= 1` from the goal has
//! `V*(d) = step * (1 - gamma^(d-1)) / (1 - gamma) + gamma^(d-1) * goal`, which strictly
//! decreases in `d`, so the greedy policy walks a shortest path: from the start it reaches
//! the goal in exactly `difficulty` steps. [`value_from_distance`] computes this
//! independently of value iteration. (In floating point the values of distances `d` and
//! `d + 1` differ by about `gamma^d`, so for small `gamma` and long paths, e.g. `gamma =
//! 0.5` and `d > 40`, they become equal and greedy ties may no longer follow a shortest
//! path; use `gamma >= 0.9` for mazes.)

use crate::env::Rewards;
use crate::error::{MazeError, Result};
use crate::grid::{Cell, Grid, Moves};
use crate::maze::Maze;

/// The maze MDP as transition tables over all `size * size` cells (walls are flagged and
/// never visited).
#[derive(Debug, Clone)]
pub struct MazeMdp {
    size: usize,
    n_actions: usize,
    goal: Cell,
    free: Vec<bool>,
    next: Vec<usize>,
    reward: Vec<f64>,
    terminal: Vec<bool>,
}

impl MazeMdp {
    /// The MDP of walking `grid` to `goal` with `moves` and `rewards`.
    pub fn new(grid: &Grid, goal: Cell, moves: Moves, rewards: Rewards) -> Result<Self> {
        if grid.is_wall(goal) {
            return Err(MazeError::InvalidMaze(format!(
                "goal [{}, {}] is a wall or outside the grid",
                goal.row, goal.col
            )));
        }
        let s = grid.size();
        let na = moves.n_actions();
        let mut next = vec![0; s * s * na];
        let mut reward = vec![0.0; s * s * na];
        let mut terminal = vec![false; s * s * na];
        for i in 0..s * s {
            let cell = Cell::from_index(i, s);
            for a in 0..na {
                let k = i * na + a;
                match grid.try_move(cell, a) {
                    None => {
                        next[k] = i;
                        reward[k] = rewards.bump;
                    }
                    Some(t) => {
                        next[k] = t.index(s);
                        reward[k] = if t == goal {
                            rewards.goal
                        } else {
                            rewards.step
                        };
                        terminal[k] = t == goal;
                    }
                }
            }
        }
        let free = grid.walls().iter().map(|w| !w).collect();
        Ok(MazeMdp {
            size: s,
            n_actions: na,
            goal,
            free,
            next,
            reward,
            terminal,
        })
    }

    /// The MDP of `maze` (its goal and move set).
    pub fn from_maze(maze: &Maze, rewards: Rewards) -> Result<Self> {
        Self::new(maze.grid(), maze.goal(), maze.moves(), rewards)
    }

    /// Number of cells (states are the free ones).
    pub fn n_cells(&self) -> usize {
        self.size * self.size
    }

    /// Number of actions.
    pub fn n_actions(&self) -> usize {
        self.n_actions
    }

    /// The goal (terminal) cell.
    pub fn goal(&self) -> Cell {
        self.goal
    }

    /// Whether cell `i` (row-major) is a non-terminal state (free and not the goal).
    pub fn is_decision_state(&self, i: usize) -> bool {
        self.free[i] && i != self.goal.index(self.size)
    }

    /// `(next cell, reward, next is terminal)` of action `a` in cell `i`.
    pub fn transition(&self, i: usize, a: usize) -> (usize, f64, bool) {
        let k = i * self.n_actions + a;
        (self.next[k], self.reward[k], self.terminal[k])
    }

    /// `Q(i, a) = r + gamma * V(next)` (0 after a terminal transition).
    pub fn q_value(&self, values: &[f64], i: usize, a: usize, gamma: f64) -> f64 {
        let (j, r, term) = self.transition(i, a);
        if term { r } else { r + gamma * values[j] }
    }

    /// The greedy action in cell `i`: highest Q, ties to the lowest index.
    pub fn greedy_action(&self, values: &[f64], i: usize, gamma: f64) -> usize {
        let mut best = 0;
        let mut best_q = f64::NEG_INFINITY;
        for a in 0..self.n_actions {
            let q = self.q_value(values, i, a, gamma);
            if q > best_q {
                best_q = q;
                best = a;
            }
        }
        best
    }
}

/// The result of [`value_iteration`].
#[derive(Debug, Clone)]
pub struct ValueIteration {
    /// V* per cell, row-major (0 for walls and the goal).
    pub values: Vec<f64>,
    /// A greedy optimal action per cell (`None` for walls and the goal).
    pub policy: Vec<Option<usize>>,
    /// Sweeps run.
    pub iterations: usize,
    /// Largest value change of the last sweep.
    pub last_change: f64,
}

/// Value iteration (synchronous sweeps) from V = 0 until the largest change of a sweep
/// is at most `tol`. `gamma` must be in `[0, 1)`. Fails if it has not converged after
/// `max_iterations` sweeps.
pub fn value_iteration(
    mdp: &MazeMdp,
    gamma: f64,
    tol: f64,
    max_iterations: usize,
) -> Result<ValueIteration> {
    if !(0.0..1.0).contains(&gamma) {
        return Err(MazeError::InvalidConfig(format!(
            "gamma must be in [0, 1), got {gamma}"
        )));
    }
    if tol.is_nan() || tol <= 0.0 {
        return Err(MazeError::InvalidConfig(format!(
            "tol must be positive, got {tol}"
        )));
    }
    let n = mdp.n_cells();
    let mut v = vec![0.0; n];
    let mut v_new = vec![0.0; n];
    let mut iterations = 0;
    let mut change = f64::INFINITY;
    while change > tol {
        if iterations == max_iterations {
            return Err(MazeError::InvalidConfig(format!(
                "value iteration did not converge to {tol} in {max_iterations} sweeps \
                 (last change {change})"
            )));
        }
        change = 0.0;
        for i in 0..n {
            if !mdp.is_decision_state(i) {
                continue;
            }
            let best = (0..mdp.n_actions())
                .map(|a| mdp.q_value(&v, i, a, gamma))
                .fold(f64::NEG_INFINITY, f64::max);
            change = f64::max(change, (best - v[i]).abs());
            v_new[i] = best;
        }
        std::mem::swap(&mut v, &mut v_new);
        iterations += 1;
    }
    let policy = (0..n)
        .map(|i| {
            mdp.is_decision_state(i)
                .then(|| mdp.greedy_action(&v, i, gamma))
        })
        .collect();
    Ok(ValueIteration {
        values: v,
        policy,
        iterations,
        last_change: change,
    })
}

/// `max_s |V(s) - max_a Q(s, a)|` over non-terminal states: 0 exactly for V*.
pub fn bellman_residual(mdp: &MazeMdp, values: &[f64], gamma: f64) -> f64 {
    (0..mdp.n_cells())
        .filter(|&i| mdp.is_decision_state(i))
        .map(|i| {
            let best = (0..mdp.n_actions())
                .map(|a| mdp.q_value(values, i, a, gamma))
                .fold(f64::NEG_INFINITY, f64::max);
            (values[i] - best).abs()
        })
        .fold(0.0, f64::max)
}

/// Follows `policy` from `from` until the goal or `max_steps` moves; returns the visited
/// cells (including `from`).
pub fn rollout(mdp: &MazeMdp, policy: &[Option<usize>], from: Cell, max_steps: usize) -> Vec<Cell> {
    let s = mdp.size;
    let mut i = from.index(s);
    let mut path = vec![from];
    for _ in 0..max_steps {
        let Some(a) = policy[i] else { break };
        let (j, _, term) = mdp.transition(i, a);
        i = j;
        path.push(Cell::from_index(j, s));
        if term {
            break;
        }
    }
    path
}

/// The optimal value of a state at BFS distance `d` from the goal, in closed form (0 for
/// the goal itself, `d = 0`):
/// `step * (1 - gamma^(d-1)) / (1 - gamma) + gamma^(d-1) * goal` (valid when bumping
/// never pays, `bump <= step`, and reaching the goal beats wandering, as with the default
/// rewards; see the module docs).
pub fn value_from_distance(d: u32, gamma: f64, rewards: Rewards) -> f64 {
    if d == 0 {
        return 0.0;
    }
    let g = gamma.powi(d as i32 - 1);
    rewards.step * (1.0 - g) / (1.0 - gamma) + g * rewards.goal
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corridor_values_match_the_closed_form() {
        let g = Grid::open(5);
        let goal = Cell::new(0, 4);
        let mdp = MazeMdp::new(&g, goal, Moves::Four, Rewards::default()).unwrap();
        let vi = value_iteration(&mdp, 0.9, 1e-13, 100_000).unwrap();
        let v = vi.values[Cell::new(0, 0).index(5)];
        assert!((v - value_from_distance(4, 0.9, Rewards::default())).abs() < 1e-10);
        assert_eq!(vi.policy[goal.index(5)], None);
    }

    #[test]
    fn gamma_outside_unit_interval_is_rejected() {
        let mdp = MazeMdp::new(
            &Grid::open(3),
            Cell::new(0, 0),
            Moves::Eight,
            Rewards::default(),
        )
        .unwrap();
        assert!(value_iteration(&mdp, 1.0, 1e-9, 10).is_err());
        assert!(value_iteration(&mdp, -0.1, 1e-9, 10).is_err());
        assert!(value_iteration(&mdp, 0.9, 1e-9, 1).is_err());
    }

    #[test]
    fn closed_form_value_strictly_decreases_with_distance() {
        // Exactly decreasing; numerically resolvable while gamma^d stays well above the
        // f64 resolution of the values (~1e-16).
        for (gamma, max_d) in [(0.5, 30), (0.9, 200), (0.99, 1000)] {
            for d in 1..max_d {
                let r = Rewards::default();
                assert!(value_from_distance(d, gamma, r) > value_from_distance(d + 1, gamma, r));
            }
        }
    }
}
