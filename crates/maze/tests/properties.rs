//! Property tests over many seeds: connectivity, difficulty = BFS distance (checked
//! against a reference distance written out here from the movement rule's definition),
//! determinism, disjoint splits, JSON round trips, exact solutions.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use std::collections::HashSet;
use xlvin_maze::solve::{rollout, value_from_distance};
use xlvin_maze::{
    Dataset, DatasetConfig, Generator, Grid, Maze, MazeGenerator, MazeMdp, Moves, Rewards,
    Sampling, Split, bellman_residual, value_iteration,
};

/// Reference shortest-path length, by Bellman-Ford relaxation over the move rule as
/// specified in the docs (independent of `Grid::try_move` and of BFS): a move goes to an
/// in-grid free cell; a diagonal is forbidden when both orthogonally adjacent cells it
/// passes are walls.
fn reference_distance(
    walls: &[bool],
    n: usize,
    moves: Moves,
    from: usize,
    to: usize,
) -> Option<u32> {
    let wall = |r: i64, c: i64| {
        r < 0 || c < 0 || r >= n as i64 || c >= n as i64 || walls[r as usize * n + c as usize]
    };
    let mut deltas = vec![(-1i64, 0i64), (1, 0), (0, -1), (0, 1)];
    if moves == Moves::Eight {
        deltas.extend([(-1, -1), (-1, 1), (1, -1), (1, 1)]);
    }
    let mut dist = vec![u32::MAX; n * n];
    dist[from] = 0;
    loop {
        let mut changed = false;
        for i in 0..n * n {
            if dist[i] == u32::MAX {
                continue;
            }
            let (r, c) = ((i / n) as i64, (i % n) as i64);
            for &(dr, dc) in &deltas {
                let (tr, tc) = (r + dr, c + dc);
                if wall(tr, tc) || (dr != 0 && dc != 0 && wall(r + dr, c) && wall(r, c + dc)) {
                    continue;
                }
                let j = tr as usize * n + tc as usize;
                if dist[i] + 1 < dist[j] {
                    dist[j] = dist[i] + 1;
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
    (dist[to] != u32::MAX).then_some(dist[to])
}

/// A fixed seed, so the suite is deterministic; no regression files are written.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(0x6d61_7a65),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn generator_strategy() -> impl Strategy<Value = Generator> {
    prop_oneof![
        (0.0f64..=1.0, 0.0f64..=1.0).prop_map(|(a, b)| Generator::gppn(a.min(b), a.max(b))),
        (0usize..20, 1usize..5).prop_map(|(k, s)| Generator::Vin {
            max_obstacles: k,
            max_obstacle_size: s
        }),
    ]
}

fn moves_strategy() -> impl Strategy<Value = Moves> {
    prop_oneof![Just(Moves::Four), Just(Moves::Eight)]
}

fn check_maze(m: &Maze, moves: Moves) {
    let n = m.size();
    assert!(m.grid().is_free(m.start()) && m.grid().is_free(m.goal()));
    assert_ne!(m.start(), m.goal());
    let d = reference_distance(
        m.grid().walls(),
        n,
        moves,
        m.start().index(n),
        m.goal().index(n),
    );
    assert_eq!(
        d,
        Some(m.difficulty()),
        "difficulty must be the shortest-path length"
    );
}

proptest! {
    #![proptest_config(config(128))]

    #[test]
    fn every_maze_is_connected_and_its_difficulty_is_the_shortest_path(
        seed in any::<u64>(), size in 4usize..=17, generator in generator_strategy(),
        moves in moves_strategy(),
    ) {
        let mut g = MazeGenerator::new(size, generator, moves, seed).unwrap();
        for _ in 0..4 {
            let m = g.random_maze().unwrap();
            prop_assert_eq!(m.size(), size);
            check_maze(&m, moves);
        }
    }

    #[test]
    fn generation_is_deterministic_from_the_seed(
        seed in any::<u64>(), size in 2usize..=16, moves in moves_strategy(),
    ) {
        let mut a = MazeGenerator::new(size, Generator::default(), moves, seed).unwrap();
        let mut b = MazeGenerator::new(size, Generator::default(), moves, seed).unwrap();
        for _ in 0..5 {
            prop_assert_eq!(a.random_maze().unwrap(), b.random_maze().unwrap());
        }
    }

    #[test]
    fn mazes_of_a_wanted_difficulty_have_it(
        seed in any::<u64>(), size in 6usize..=16, d in 1u32..10, moves in moves_strategy(),
    ) {
        let mut g = MazeGenerator::new(size, Generator::default(), moves, seed).unwrap();
        for _ in 0..10 {
            if let Some(m) = g.maze_with_difficulty(d).unwrap() {
                prop_assert_eq!(m.difficulty(), d);
                check_maze(&m, moves);
            }
        }
    }

    #[test]
    fn value_iteration_is_a_bellman_fixed_point_and_greedy_walks_the_shortest_path(
        seed in any::<u64>(), size in 4usize..=12, moves in moves_strategy(),
        gamma in prop_oneof![Just(0.9), Just(0.95), Just(0.99)],
    ) {
        let mut g = MazeGenerator::new(size, Generator::default(), moves, seed).unwrap();
        let m = g.random_maze().unwrap();
        let r = Rewards::default();
        let mdp = MazeMdp::from_maze(&m, r).unwrap();
        let vi = value_iteration(&mdp, gamma, 1e-12, 1_000_000).unwrap();
        prop_assert!(bellman_residual(&mdp, &vi.values, gamma) <= 1e-9);
        let path = rollout(&mdp, &vi.policy, m.start(), 10 * size * size);
        prop_assert_eq!(path.len() - 1, m.difficulty() as usize);
        prop_assert_eq!(*path.last().unwrap(), m.goal());
        // V* of every state that reaches the goal equals the closed form of its distance.
        let n = size;
        for i in 0..n * n {
            if !mdp.is_decision_state(i) { continue; }
            if let Some(d) = reference_distance(m.grid().walls(), n, moves, i, m.goal().index(n)) {
                let want = value_from_distance(d, gamma, r);
                prop_assert!((vi.values[i] - want).abs() < 1e-9, "cell {i}: {} vs {want}", vi.values[i]);
            }
        }
    }
}

fn dataset_config(seed: u64, size: usize, generator: Generator, distinct: bool) -> DatasetConfig {
    DatasetConfig {
        generator,
        sampling: Sampling::PerLevel {
            min_difficulty: 1,
            max_difficulty: 4,
            per_level: 6,
        },
        test_fraction: 0.5,
        distinct_layouts: distinct,
        seed,
        ..DatasetConfig::new(size)
    }
}

proptest! {
    #![proptest_config(config(32))]

    #[test]
    fn splits_are_disjoint_and_counts_exact(
        seed in any::<u64>(), size in 6usize..=12, distinct in any::<bool>(),
        vin in any::<bool>(),
    ) {
        let generator = if vin { Generator::vin_default(size) } else { Generator::default() };
        let ds = Dataset::generate(&dataset_config(seed, size, generator, distinct)).unwrap();
        let key = |m: &Maze| (m.grid().walls().to_vec(), m.start(), m.goal());
        let train: HashSet<_> =
            ds.entries().iter().filter(|e| e.split == Split::Train).map(|e| key(&e.maze)).collect();
        for e in ds.entries().iter().filter(|e| e.split == Split::Test) {
            prop_assert!(!train.contains(&key(&e.maze)), "a test maze is also a train maze");
        }
        if distinct {
            let layouts: HashSet<_> = ds.entries().iter().map(|e| e.maze.grid().walls().to_vec()).collect();
            prop_assert_eq!(layouts.len(), ds.len());
        }
        for d in 1..=4 {
            prop_assert_eq!(ds.indices(Split::Train, d).len(), 3);
            prop_assert_eq!(ds.indices(Split::Test, d).len(), 3);
            for &i in ds.indices(Split::Test, d) {
                check_maze(&ds.entries()[i].maze, Moves::Eight);
                prop_assert_eq!(ds.entries()[i].maze.difficulty(), d);
            }
        }
    }

    #[test]
    fn datasets_are_deterministic_and_survive_json(seed in any::<u64>(), size in 6usize..=10) {
        let cfg = dataset_config(seed, size, Generator::default(), true);
        let a = Dataset::generate(&cfg).unwrap();
        let b = Dataset::generate(&cfg).unwrap();
        prop_assert_eq!(a.entries(), b.entries());
        let json = a.to_json().unwrap();
        prop_assert_eq!(&json, &b.to_json().unwrap());
        let back = Dataset::from_json(&json).unwrap();
        prop_assert_eq!(back.entries(), a.entries());
    }
}

#[test]
fn grids_from_generators_only_use_the_documented_lattice_rule() {
    // GPPN layouts: pillars (both coordinates odd) are always walls, lattice cells (both
    // even) always free, whatever the decimation.
    for seed in 0..50 {
        for size in [8, 9, 16] {
            let mut g = MazeGenerator::new(size, Generator::default(), Moves::Eight, seed).unwrap();
            let grid: Grid = g.layout();
            for r in 0..size {
                for c in 0..size {
                    let cell = xlvin_maze::Cell::new(r, c);
                    if r % 2 == 1 && c % 2 == 1 {
                        assert!(grid.is_wall(cell));
                    }
                    if r % 2 == 0 && c % 2 == 0 {
                        assert!(grid.is_free(cell));
                    }
                }
            }
        }
    }
}
