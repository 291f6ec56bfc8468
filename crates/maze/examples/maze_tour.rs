//! Generates a small 8x8 maze dataset, renders one maze (ASCII on stdout, a PNG file), and
//! plays it: the optimal policy of exact value iteration walks to the goal, a step at a
//! time, in the environment the agents train on.
//!
//! ```sh
//! cargo run --example maze_tour            # PNG in the temp directory
//! cargo run --example maze_tour -- m.png   # PNG where you say
//! ```

use std::sync::Arc;

use xlvin_envs::{Action, Env};
use xlvin_maze::render::{ascii, write_png};
use xlvin_maze::{
    Dataset, DatasetConfig, MazeEnv, MazeEnvConfig, MazeMdp, Rewards, Sampling, Split,
    shortest_path, value_iteration,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // GPPN-style 8x8 mazes (depth-first backtracker + decimation), 5 per difficulty
    // (the BFS length from start to goal) 1..=6, 20 % held out with unseen layouts.
    let config = DatasetConfig {
        sampling: Sampling::PerLevel {
            min_difficulty: 1,
            max_difficulty: 6,
            per_level: 5,
        },
        ..DatasetConfig::new(8)
    };
    let dataset = Arc::new(Dataset::generate(&config)?);
    println!(
        "{} mazes: train levels {:?}, test levels {:?}",
        dataset.entries().len(),
        dataset.levels(Split::Train),
        dataset.levels(Split::Test)
    );

    // One test maze of difficulty 6, drawn by the environment's seeded reset.
    let mut env = MazeEnv::from_dataset(dataset, Split::Test, Some(6), MazeEnvConfig::default())?;
    env.reset(Some(0))?;
    let maze = env.dataset().expect("built from a dataset").entries()
        [env.current_entry().expect("reset picked an entry")]
    .maze
    .clone();
    let path = shortest_path(maze.grid(), maze.start(), maze.goal(), maze.moves());
    println!(
        "difficulty {}, the shortest path marked:\n{}",
        maze.difficulty(),
        ascii(&maze, path.as_deref())
    );
    let png = std::env::args()
        .nth(1)
        .map_or_else(|| std::env::temp_dir().join("maze_tour.png"), Into::into);
    write_png(&maze, path.as_deref(), 16, &png)?;
    println!("wrote {}", png.display());

    // Play: exact value iteration on the maze's MDP gives V* and a greedy optimal policy.
    let mdp = MazeMdp::new(env.grid(), env.goal(), env.moves(), Rewards::default())?;
    let vi = value_iteration(&mdp, 0.99, 1e-12, 100_000)?;
    let (mut ret, mut steps) = (0.0, 0);
    loop {
        let cell = env.agent();
        let a = vi.policy[cell.index(env.size())].expect("not at the goal yet");
        let step = env.step(Action::Discrete(a))?;
        ret += step.reward;
        steps += 1;
        if step.done() {
            println!(
                "optimal policy: {steps} steps (difficulty {}), return {ret:.2}, reached the goal: {}",
                maze.difficulty(),
                step.terminated
            );
            break;
        }
    }
    Ok(())
}
