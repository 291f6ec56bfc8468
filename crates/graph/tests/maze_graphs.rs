//! The maze family against the maze crate's own exact solver: the converted graph has one
//! state per free cell, and value iteration on it gives `xlvin_maze::value_iteration`'s
//! V* in every cell.

use rand::SeedableRng;
use rand::rngs::StdRng;
use xlvin_graph::maze::{Generator, Moves, Rewards};
use xlvin_graph::{GraphKind, MazeGraphs, ViConfig, maze_graph, value_iteration};

/// The settings of the check: both generators, both move sets, 8x8 and 16x16.
fn families() -> Vec<MazeGraphs> {
    let mut out = Vec::new();
    for (size, max_difficulty) in [(8, 8), (16, 16)] {
        for moves in [Moves::Eight, Moves::Four] {
            for generator in [Generator::default(), Generator::vin_default(size)] {
                out.push(MazeGraphs {
                    size,
                    max_difficulty,
                    moves,
                    generator,
                    ..Default::default()
                });
            }
        }
    }
    out
}

#[test]
fn maze_graphs_have_one_state_per_free_cell_and_mazes_of_the_wanted_difficulty() {
    let mut rng = StdRng::seed_from_u64(3);
    for family in families() {
        for _ in 0..20 {
            let maze = family.maze(&mut rng).unwrap();
            assert!((family.min_difficulty..=family.max_difficulty).contains(&maze.difficulty()));
            let g = maze_graph(&maze, family.rewards).unwrap();
            assert_eq!(g.num_states(), maze.grid().free_count(), "{family:?}");
            assert_eq!(g.num_actions(), family.moves.n_actions());
            assert!(g.is_deterministic());
        }
    }
}

#[test]
fn value_iteration_on_the_maze_graph_equals_the_maze_crates_value_iteration() {
    let mut rng = StdRng::seed_from_u64(11);
    for family in families() {
        for gamma in [0.9, 0.99] {
            for _ in 0..10 {
                let maze = family.maze(&mut rng).unwrap();
                let mdp = xlvin_maze::MazeMdp::from_maze(&maze, family.rewards).unwrap();
                let exact = xlvin_maze::value_iteration(&mdp, gamma, 1e-12, 100_000).unwrap();
                let g = maze_graph(&maze, family.rewards).unwrap();
                let cfg = ViConfig {
                    gamma,
                    tol: 1e-12,
                    max_steps: 100_000,
                };
                let trace = value_iteration(&g, &cfg).unwrap();
                assert!(trace.converged);
                let free = (0..maze.size() * maze.size()).filter(|&i| !maze.grid().walls()[i]);
                for (s, cell) in free.enumerate() {
                    let (ours, theirs) = (trace.last()[s], exact.values[cell]);
                    assert!(
                        (ours - theirs).abs() <= 1e-9,
                        "cell {cell} (state {s}): {ours} vs {theirs}, {family:?}, gamma {gamma}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_maze_kind_draws_the_same_graphs_from_the_same_seed() {
    let kind = GraphKind::Maze(MazeGraphs::default());
    let a = kind
        .generate_many(5, &mut StdRng::seed_from_u64(1))
        .unwrap();
    let b = kind
        .generate_many(5, &mut StdRng::seed_from_u64(1))
        .unwrap();
    let c = kind
        .generate_many(5, &mut StdRng::seed_from_u64(2))
        .unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn custom_rewards_reach_the_graph() {
    let family = MazeGraphs {
        rewards: Rewards {
            goal: 10.0,
            bump: -2.0,
            step: -0.5,
        },
        ..Default::default()
    };
    let g = family.generate(&mut StdRng::seed_from_u64(5)).unwrap();
    let mut seen: Vec<f64> = g.rewards().to_vec();
    seen.sort_by(f64::total_cmp);
    seen.dedup();
    // Bumps, steps, the absorbing goal's 0 and at least one move onto the goal.
    assert_eq!(seen, [-2.0, -0.5, 0.0, 10.0]);
}
