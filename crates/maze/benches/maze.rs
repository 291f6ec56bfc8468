//! Speed of maze generation, BFS, value iteration and environment steps.
//!
//! `cargo bench -p xlvin-maze` (numbers are recorded in docs/maze.md).

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::sync::Arc;
use xlvin_envs::{Action, Env};
use xlvin_maze::{
    Bfs, Dataset, DatasetConfig, Generator, MazeEnv, MazeEnvConfig, MazeGenerator, MazeMdp, Moves,
    Rewards, Sampling, Split, value_iteration,
};

fn generation(c: &mut Criterion) {
    let mut group = c.benchmark_group("generate");
    group.throughput(Throughput::Elements(1));
    for size in [8, 16] {
        for (name, generator) in [
            ("gppn", Generator::default()),
            ("vin", Generator::vin_default(size)),
        ] {
            let mut g = MazeGenerator::new(size, generator, Moves::Eight, 1).unwrap();
            group.bench_function(format!("{name}_{size}x{size}_random_maze"), |b| {
                b.iter(|| black_box(g.random_maze().unwrap()))
            });
        }
    }
    group.finish();
    let mut group = c.benchmark_group("dataset");
    group.sample_size(10);
    for size in [8, 16] {
        let cfg = DatasetConfig {
            sampling: Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: size as u32,
                per_level: 100,
            },
            ..DatasetConfig::new(size)
        };
        group.throughput(Throughput::Elements(100 * size as u64));
        group.bench_function(format!("gppn_{size}x{size}_levels_1_to_{size}_x100"), |b| {
            b.iter(|| black_box(Dataset::generate(&cfg).unwrap()))
        });
    }
    group.finish();
}

fn solvers(c: &mut Criterion) {
    let mut group = c.benchmark_group("solve");
    for size in [8, 16] {
        let mut g = MazeGenerator::new(size, Generator::default(), Moves::Eight, 2).unwrap();
        let maze = g.random_maze().unwrap();
        let mut bfs = Bfs::new();
        group.bench_function(format!("bfs_{size}x{size}"), |b| {
            b.iter(|| black_box(bfs.run(maze.grid(), maze.start(), Moves::Eight)[0]))
        });
        let mdp = MazeMdp::from_maze(&maze, Rewards::default()).unwrap();
        group.bench_function(format!("value_iteration_{size}x{size}_gamma0.99"), |b| {
            b.iter(|| {
                black_box(
                    value_iteration(&mdp, 0.99, 1e-12, 1_000_000)
                        .unwrap()
                        .iterations,
                )
            })
        });
    }
    group.finish();
}

fn env_steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("env");
    const STEPS: usize = 10_000;
    group.throughput(Throughput::Elements(STEPS as u64));
    for size in [8, 16] {
        let ds = Arc::new(
            Dataset::generate(&DatasetConfig {
                sampling: Sampling::PerLevel {
                    min_difficulty: 1,
                    max_difficulty: 8,
                    per_level: 20,
                },
                ..DatasetConfig::new(size)
            })
            .unwrap(),
        );
        let mut env =
            MazeEnv::from_dataset(ds, Split::Train, None, MazeEnvConfig::default()).unwrap();
        env.reset(Some(0)).unwrap();
        let actions: Vec<usize> = (0..STEPS).map(|i| (i * 7 + i / 3) % 8).collect();
        group.bench_function(
            format!("step_{size}x{size}_random_actions_with_resets"),
            |b| {
                b.iter_batched(
                    || (),
                    |_| {
                        let mut total = 0.0;
                        for &a in &actions {
                            let s = env.step(Action::Discrete(a)).unwrap();
                            total += s.reward;
                            if s.done() {
                                env.reset(None).unwrap();
                            }
                        }
                        black_box(total)
                    },
                    BatchSize::SmallInput,
                )
            },
        );
    }
    group.finish();
}

criterion_group!(benches, generation, solvers, env_steps);
criterion_main!(benches);
