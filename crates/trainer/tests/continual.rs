//! The continual-maze protocol through the trainer's own training lanes and run loop:
//! the level switch at exactly 95% of the last 1,000 episodes (a scripted player), and a
//! whole `train` run on a maze with its records.

use std::path::PathBuf;

use xlvin_envs::{Action, Env};
use xlvin_maze::{Cell, Grid};
use xlvin_trainer::continual::Continual;
use xlvin_trainer::envs::EnvSource;
mod common;

use common::tmp;
use xlvin_trainer::{ConfigDir, ExperimentConfig};

fn maze_config(extra: &str) -> ExperimentConfig {
    ExperimentConfig::from_toml_str(
        &format!(
            "env = \"Maze8x8-v0\"\nagent = \"ppo\"\n[maze]\nper_level = 20\nmax_difficulty = 3\n{extra}"
        ),
        &[],
    )
    .unwrap()
}

/// Walls, agent and goal of a maze observation (channel-major `3 x n x n`).
fn parse(obs: &[f32], n: usize) -> (Grid, Cell, Cell) {
    let nn = n * n;
    let walls = obs[..nn].iter().map(|&w| w > 0.5).collect();
    let find = |ch: usize| {
        let i = obs[ch * nn..(ch + 1) * nn]
            .iter()
            .position(|&v| v > 0.5)
            .unwrap();
        Cell::from_index(i, n)
    };
    (Grid::from_walls(n, walls).unwrap(), find(1), find(2))
}

/// Plays one episode of a level-1 maze (the goal one move away): onto the goal when
/// `succeed`, else never onto it until the step limit. Returns whether it terminated.
fn play(env: &mut dyn Env, seed: u64, succeed: bool) -> bool {
    let obs = env.reset(Some(seed)).unwrap().to_vec();
    let (grid, mut agent, goal) = parse(&obs, 8);
    loop {
        let onto_goal = (0..8).find(|&a| grid.try_move(agent, a) == Some(goal));
        let a = if succeed {
            onto_goal.expect("level 1: the goal is one move away")
        } else {
            (0..8).find(|&a| Some(a) != onto_goal).unwrap()
        };
        let step = env.step(Action::Discrete(a)).unwrap();
        let (terminated, truncated) = (step.terminated, step.truncated);
        if terminated || truncated {
            return terminated;
        }
        agent = grid.try_move(agent, a).unwrap_or(agent);
    }
}

#[test]
fn a_level_is_passed_at_exactly_95_percent_of_its_last_1000_training_episodes() {
    let cfg = maze_config("window = 1000\nthreshold = 0.95");
    let env = EnvSource::new(&cfg, &ConfigDir::workspace()).unwrap();
    let dir = tmp("window");
    let protocol = Continual::new(env.maze().unwrap().clone(), &dir, 4).unwrap();
    let mut lanes = protocol.lane_envs(1).unwrap();
    let lane = lanes[0].as_mut();
    assert_eq!(protocol.level(), Some(1));
    // 50 failures, then successes: the window of 1,000 holds 950 successes (95%) exactly
    // at the 1,000th episode, not before.
    for i in 0..50 {
        assert!(!play(lane, i, false));
    }
    for i in 50..999 {
        assert!(play(lane, i, true));
        assert_eq!(
            protocol.level(),
            Some(1),
            "passed early, at episode {}",
            i + 1
        );
    }
    assert!(play(lane, 999, true));
    assert_eq!(protocol.level(), Some(2));
    // The next reset is on level 2: the goal is two moves away.
    let obs = lane.reset(Some(7)).unwrap().to_vec();
    let (grid, agent, goal) = parse(&obs, 8);
    assert_eq!(
        xlvin_maze::bfs_distance(&grid, agent, goal, xlvin_maze::Moves::Eight),
        Some(2)
    );
}

#[test]
fn a_maze_run_records_its_levels_and_resumes_the_protocol_where_it_stopped() {
    // A small window so that PPO on 16 lanes passes level 1 (the goal one move away)
    // within the budget; the run ends at the budget or after the last level.
    let cfg = maze_config(
        "last_level = 2\nwindow = 20\nthreshold = 0.5\n[ppo.regime]\nkind = \"steps\"\nnum_envs = 8\nnum_steps = 32\ntotal_steps = 2048\n[eval]\nepisodes = 10\nlanes = 10\nsampled = false\n[run]\ncheckpoint_every = 1",
    );
    let run = &common::interrupted_then_resumed(&cfg, &tmp("run"), 3);
    let curriculum = run
        .curriculum
        .as_ref()
        .expect("a maze run reports its levels");
    let dir = PathBuf::from(&run.run_dir);
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(dir.join("curriculum.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), curriculum.levels.len());
    for (k, (line, level)) in lines.iter().zip(&curriculum.levels).enumerate() {
        assert_eq!(line["level"], level.level);
        assert_eq!(level.level, k as u32 + 1, "levels in order from 1");
        if line["outcome"] == "passed" {
            // Every level up to the passed one, on its held-out mazes (4 of 20 per level).
            let evals = line["eval"].as_array().unwrap();
            assert_eq!(evals.len(), k + 1);
            assert!(evals.iter().all(|e| e["episodes"] == 4));
        }
    }
    // The whole-run records agree with the levels.
    let steps: u64 = curriculum.levels.iter().map(|l| l.env_steps).sum();
    assert!(steps <= run.env_steps);
    assert_eq!(
        curriculum.unfinished_level.is_none(),
        curriculum.completed
            || curriculum
                .levels
                .iter()
                .any(|l| l.outcome == xlvin_maze::LevelOutcome::GaveUp)
    );
}

#[test]
fn grid_planners_need_a_maze_and_mazes_refuse_what_they_cannot_use() {
    let err = ExperimentConfig::from_toml_str("agent = \"vin\"\nenv = \"CartPole-v1\"", &[])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("agent vin plans on a grid") && err.contains("CartPole-v1"),
        "{err}"
    );
    let err = ExperimentConfig::from_toml_str("env = \"CartPole-v1\"\n[maze]\nwindow = 10", &[])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("[maze]") && err.contains("CartPole-v1"),
        "{err}"
    );
    // The planner's size, actions and seed come from the maze and the run.
    let cfg = maze_config("");
    let cfg = ExperimentConfig {
        agent: xlvin_trainer::AgentKind::Vin,
        model: "size = 16".parse().unwrap(),
        ..cfg
    };
    let env = EnvSource::new(&cfg, &ConfigDir::workspace()).unwrap();
    let err = format!(
        "{:#}",
        xlvin_trainer::agent::check_model_table(&cfg, &env).unwrap_err()
    );
    assert!(err.contains("`size` comes from the maze"), "{err}");
    // A dataset file of another size than the env.
    let dir = tmp("size");
    let file = dir.join("m16.json");
    let d16 = xlvin_maze::Dataset::generate(&xlvin_maze::DatasetConfig {
        sampling: xlvin_maze::Sampling::PerLevel {
            min_difficulty: 1,
            max_difficulty: 2,
            per_level: 5,
        },
        ..xlvin_maze::DatasetConfig::new(16)
    })
    .unwrap();
    d16.save(&file).unwrap();
    let cfg = maze_config(&format!("dataset = {:?}", file.display().to_string()));
    let err = format!(
        "{:#}",
        EnvSource::new(&cfg, &ConfigDir::workspace()).unwrap_err()
    );
    assert!(err.contains("16x16") && err.contains("Maze8x8-v0"), "{err}");
}
