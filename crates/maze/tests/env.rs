//! Behaviour of the maze environment: spaces, rewards, episode end, errors, dataset
//! sampling, and agreement with the exact solution.

use std::sync::Arc;
use xlvin_envs::{Action, Env, EnvError, Space};
use xlvin_maze::solve::value_from_distance;
use xlvin_maze::{
    Cell, Dataset, DatasetConfig, Generator, Grid, Maze, MazeEnv, MazeEnvConfig, MazeGenerator,
    MazeMdp, Moves, Rewards, Sampling, Split, value_iteration,
};

/// `S.#`/`..#`/`..G` style maze from rows.
fn maze(rows: &[&str], moves: Moves) -> Maze {
    let n = rows.len();
    let mut grid = Grid::open(n);
    let (mut start, mut goal) = (Cell::new(0, 0), Cell::new(0, 0));
    for (r, row) in rows.iter().enumerate() {
        for (c, ch) in row.chars().enumerate() {
            match ch {
                '#' => grid.set_wall(Cell::new(r, c), true),
                'S' => start = Cell::new(r, c),
                'G' => goal = Cell::new(r, c),
                _ => {}
            }
        }
    }
    Maze::new(grid, start, goal, moves).unwrap()
}

fn obs_cell(obs: &[f32], n: usize, ch: usize, c: Cell) -> f32 {
    obs[ch * n * n + c.index(n)]
}

#[test]
fn spaces_follow_the_documented_shapes() {
    let env = MazeEnv::new(
        maze(&["S..", "...", "..G"], Moves::Eight),
        MazeEnvConfig::default(),
    )
    .unwrap();
    assert_eq!(env.id(), "Maze3x3-v0");
    assert_eq!(env.action_space(), &Space::Discrete { n: 8 });
    match env.observation_space() {
        Space::Box { low, high, shape } => {
            assert_eq!(shape, &vec![3, 3, 3]);
            assert!(low.iter().all(|&x| x == 0.0) && high.iter().all(|&x| x == 1.0));
        }
        other => panic!("expected a box, got {other:?}"),
    }
    assert_eq!(env.max_episode_steps(), Some(12));
    let env4 = MazeEnv::new(
        maze(&["S..", "...", "..G"], Moves::Four),
        MazeEnvConfig::default(),
    )
    .unwrap();
    assert_eq!(env4.action_space(), &Space::Discrete { n: 4 });
}

#[test]
fn observation_channels_are_walls_agent_goal_channel_major() {
    let m = maze(&["S.#", ".#.", "..G"], Moves::Eight);
    let mut env = MazeEnv::new(m.clone(), MazeEnvConfig::default()).unwrap();
    let obs = env.reset(None).unwrap().to_vec();
    assert_eq!(obs.len(), 27);
    for i in 0..9 {
        let c = Cell::from_index(i, 3);
        assert_eq!(obs[i], if m.grid().is_wall(c) { 1.0 } else { 0.0 });
        assert_eq!(obs[9 + i], if c == m.start() { 1.0 } else { 0.0 });
        assert_eq!(obs[18 + i], if c == m.goal() { 1.0 } else { 0.0 });
    }
    // After a move east the agent channel follows.
    let step = env.step(Action::Discrete(1)).unwrap();
    assert_eq!(obs_cell(step.observation, 3, 1, Cell::new(0, 1)), 1.0);
    assert_eq!(obs_cell(step.observation, 3, 1, Cell::new(0, 0)), 0.0);
    assert_eq!(step.observation.iter().skip(9).take(9).sum::<f32>(), 1.0);
}

#[test]
fn rewards_bump_step_and_goal() {
    let r = Rewards::default();
    let mut env = MazeEnv::new(
        maze(&["S.#", "...", "..G"], Moves::Eight),
        MazeEnvConfig::default(),
    )
    .unwrap();
    env.reset(None).unwrap();
    // North is off the grid: a bump, the agent stays.
    let s = env.step(Action::Discrete(0)).unwrap();
    assert_eq!(
        (s.reward, s.terminated, s.truncated),
        (r.bump, false, false)
    );
    assert_eq!(env.agent(), Cell::new(0, 0));
    // East onto a free cell, then east into the wall.
    assert_eq!(env.step(Action::Discrete(1)).unwrap().reward, r.step);
    assert_eq!(env.step(Action::Discrete(1)).unwrap().reward, r.bump);
    assert_eq!(env.agent(), Cell::new(0, 1));
    // SE to (1, 2), then S onto the goal.
    assert_eq!(env.step(Action::Discrete(5)).unwrap().reward, r.step);
    let s = env.step(Action::Discrete(2)).unwrap();
    assert_eq!((s.reward, s.terminated, s.truncated), (r.goal, true, false));
    assert_eq!(env.step(Action::Discrete(0)), Err(EnvError::EpisodeOver));
}

#[test]
fn diagonal_between_two_walls_bumps_in_the_env_too() {
    let m = maze(&["....", ".S#.", ".#..", "...G"], Moves::Eight);
    let mut env = MazeEnv::new(m.clone(), MazeEnvConfig::default()).unwrap();
    env.reset(None).unwrap();
    // SE from (1, 1) would squeeze between the walls at (1, 2) and (2, 1).
    let s = env.step(Action::Discrete(5)).unwrap();
    assert_eq!(s.reward, Rewards::default().bump);
    assert_eq!(env.agent(), Cell::new(1, 1));
    // BFS walks around the squeeze: NE (0, 2), SE (1, 3), S (2, 3), S (3, 3).
    assert_eq!(m.difficulty(), 4);
    // Cutting past a single wall's corner is allowed: NE from (1, 1) to (0, 2).
    let s = env.step(Action::Discrete(4)).unwrap();
    assert_eq!(s.reward, Rewards::default().step);
    assert_eq!(env.agent(), Cell::new(0, 2));
}

#[test]
fn step_limit_sets_truncated_not_terminated() {
    let cfg = MazeEnvConfig {
        step_limit: Some(3),
        ..MazeEnvConfig::default()
    };
    let mut env = MazeEnv::new(maze(&["S...", "....", "....", "...G"], Moves::Eight), cfg).unwrap();
    env.reset(None).unwrap();
    assert!(!env.step(Action::Discrete(0)).unwrap().done());
    assert!(!env.step(Action::Discrete(0)).unwrap().done());
    let s = env.step(Action::Discrete(0)).unwrap();
    assert!(s.truncated && !s.terminated);
    assert_eq!(env.step(Action::Discrete(0)), Err(EnvError::EpisodeOver));
    env.reset(None).unwrap();
    assert_eq!(env.steps(), 0);
}

#[test]
fn misuse_returns_errors() {
    let ds = Arc::new(small_dataset(1));
    let mut env =
        MazeEnv::from_dataset(ds, Split::Train, Some(1), MazeEnvConfig::default()).unwrap();
    assert_eq!(env.step(Action::Discrete(0)), Err(EnvError::NotReset));
    assert_eq!(env.state(), Err(EnvError::NotReset));
    env.reset(Some(0)).unwrap();
    assert!(matches!(
        env.step(Action::Discrete(8)),
        Err(EnvError::InvalidAction(_))
    ));
    assert!(matches!(
        env.step(Action::Continuous(&[0.0])),
        Err(EnvError::InvalidAction(_))
    ));
    assert!(matches!(
        env.set_state(&[0.5, 0.0]),
        Err(EnvError::InvalidState(_))
    ));
    assert!(matches!(
        env.set_state(&[0.0]),
        Err(EnvError::InvalidState(_))
    ));
    assert!(matches!(
        env.set_state(&[99.0, 0.0]),
        Err(EnvError::InvalidState(_))
    ));
    assert!(env.set_level(999).is_err());
    let cfg = MazeEnvConfig {
        step_limit: Some(0),
        ..MazeEnvConfig::default()
    };
    assert!(MazeEnv::new(maze(&["S.", ".G"], Moves::Eight), cfg).is_err());
}

#[test]
fn state_round_trips_and_set_state_restarts_the_episode() {
    let mut env = MazeEnv::new(
        maze(&["S...", "....", "....", "...G"], Moves::Eight),
        MazeEnvConfig::default(),
    )
    .unwrap();
    env.reset(None).unwrap();
    env.step(Action::Discrete(2)).unwrap();
    assert_eq!(env.state().unwrap(), vec![1.0, 0.0]);
    env.set_state(&[2.0, 2.0]).unwrap();
    assert_eq!(env.steps(), 0);
    let s = env.step(Action::Discrete(5)).unwrap();
    assert!(s.terminated);
    assert!(matches!(
        env.set_state(&[3.0, 3.0]),
        Err(EnvError::InvalidState(_))
    ));
}

fn small_dataset(seed: u64) -> Dataset {
    Dataset::generate(&DatasetConfig {
        sampling: Sampling::PerLevel {
            min_difficulty: 1,
            max_difficulty: 6,
            per_level: 10,
        },
        seed,
        ..DatasetConfig::new(8)
    })
    .unwrap()
}

#[test]
fn dataset_env_draws_only_from_its_split_and_level_deterministically() {
    let ds = Arc::new(small_dataset(2));
    let mut env = MazeEnv::from_dataset(
        Arc::clone(&ds),
        Split::Train,
        Some(3),
        MazeEnvConfig::default(),
    )
    .unwrap();
    let mut seen = std::collections::HashSet::new();
    env.reset(Some(7)).unwrap();
    let mut first = Vec::new();
    for _ in 0..200 {
        env.reset(None).unwrap();
        let i = env.current_entry().unwrap();
        let e = &ds.entries()[i];
        assert_eq!((e.split, e.maze.difficulty()), (Split::Train, 3));
        assert_eq!(env.difficulty(), 3);
        seen.insert(i);
        first.push(i);
    }
    // Uniform over the 8 train mazes: all of them show up in 200 draws.
    assert_eq!(seen.len(), ds.indices(Split::Train, 3).len());
    env.reset(Some(7)).unwrap();
    let again: Vec<usize> = (0..200)
        .map(|_| {
            env.reset(None).unwrap();
            env.current_entry().unwrap()
        })
        .collect();
    assert_eq!(first, again);
    env.set_selection(Split::Test, Some(5)).unwrap();
    env.reset(None).unwrap();
    let e = &ds.entries()[env.current_entry().unwrap()];
    assert_eq!((e.split, e.maze.difficulty()), (Split::Test, 5));
}

#[test]
fn greedy_value_iteration_policy_earns_the_optimal_return_in_the_env() {
    let gamma = 0.95;
    let r = Rewards::default();
    let mut g = MazeGenerator::new(16, Generator::default(), Moves::Eight, 42).unwrap();
    for _ in 0..20 {
        let m = g.random_maze().unwrap();
        let mdp = MazeMdp::from_maze(&m, r).unwrap();
        let vi = value_iteration(&mdp, gamma, 1e-12, 1_000_000).unwrap();
        let cfg = MazeEnvConfig {
            step_limit: Some(10_000),
            ..MazeEnvConfig::default()
        };
        let mut env = MazeEnv::new(m.clone(), cfg).unwrap();
        env.reset(None).unwrap();
        let (mut ret, mut discount, mut steps) = (0.0, 1.0, 0);
        loop {
            let a = vi.policy[env.agent().index(16)].unwrap();
            let s = env.step(Action::Discrete(a)).unwrap();
            ret += discount * s.reward;
            discount *= gamma;
            steps += 1;
            if s.done() {
                assert!(s.terminated);
                break;
            }
        }
        assert_eq!(steps, m.difficulty());
        assert!((ret - value_from_distance(m.difficulty(), gamma, r)).abs() < 1e-9);
        assert!((ret - vi.values[m.start().index(16)]).abs() < 1e-9);
    }
}
