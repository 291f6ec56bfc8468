//! The crates composed as a user would: environments of two crates stepped through the
//! envs crate's `VecEnv`, checked against invariants and Gymnasium's recorded returns.

use std::sync::Arc;

use xlvin_envs::lunar_lander::heuristic::{HeuristicAction, heuristic};
use xlvin_envs::{Env, VecEnv};
use xlvin_maze::{Dataset, DatasetConfig, MazeEnv, MazeEnvConfig, Split};

/// Maze environments (xlvin-maze) run in a `VecEnv` (xlvin-envs): on every termination the
/// kept final observation shows the agent on the goal (its agent plane equals its goal
/// plane), the reward is the goal reward, and the observation after auto-reset shows a
/// fresh episode with the agent off the goal.
#[test]
fn maze_envs_in_a_vec_env_keep_the_final_observation_of_reaching_the_goal() {
    let mut config = DatasetConfig::new(8);
    config.seed = 3;
    let dataset = Arc::new(Dataset::generate(&config).expect("dataset"));
    let envs: Vec<Box<dyn Env + Send>> = (0..4)
        .map(|_| {
            Box::new(
                MazeEnv::from_dataset(
                    dataset.clone(),
                    Split::Train,
                    Some(1),
                    MazeEnvConfig::default(),
                )
                .expect("maze env"),
            ) as Box<dyn Env + Send>
        })
        .collect();
    let mut venv = VecEnv::new(envs).expect("vec env");
    let n_actions = venv.action_space().discrete_n().expect("discrete");
    let plane = 8 * 8;
    venv.reset(Some(11)).expect("reset");
    let mut goals_reached = 0;
    let mut actions = vec![0usize; venv.num_envs()];
    // A fixed, seeded action stream (a linear congruential sequence): no RNG crate needed.
    let mut x: u64 = 12345;
    for _ in 0..2_000 {
        for a in actions.iter_mut() {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *a = ((x >> 33) % n_actions as u64) as usize;
        }
        venv.step(&actions).expect("step");
        for i in 0..venv.num_envs() {
            if venv.terminated()[i] {
                goals_reached += 1;
                let fin = venv.final_observation(i).expect("final observation");
                assert_eq!(
                    &fin[plane..2 * plane],
                    &fin[2 * plane..3 * plane],
                    "agent on the goal"
                );
                assert_eq!(venv.rewards()[i], 1.0);
                let next = venv.observation(i).expect("observation");
                assert_ne!(&next[plane..2 * plane], &next[2 * plane..3 * plane]);
            }
        }
    }
    // Difficulty-1 mazes: random play reaches the goal often.
    assert!(goals_reached > 50, "only {goals_reached} goals reached");
}

/// LunarLander built by the registry (`make`, as the trainer will) and stepped in a
/// `VecEnv` by Gymnasium's heuristic lands on seeds 0 and 1 with Gymnasium's returns
/// (`lunarlander_heuristic.json` of the Gymnasium reference set, gymnasium 1.4.0: 297.353
/// in 152 steps and 260.944 in 205 steps, both ending asleep on the pad).
#[test]
fn lunar_lander_from_the_registry_lands_like_gymnasium_under_its_heuristic() {
    const GYMNASIUM: [(f64, usize); 2] = [(297.35305860799826, 152), (260.9438325461483, 205)];
    let mut venv = VecEnv::make("LunarLander-v3", 2).expect("vec env");
    venv.reset(Some(0)).expect("reset");
    let mut finished: [Option<(f64, usize)>; 2] = [None, None];
    let mut actions = [0usize; 2];
    for _ in 0..1_000 {
        for (i, a) in actions.iter_mut().enumerate() {
            let obs: [f32; 8] = venv.observation(i).expect("obs").try_into().expect("8");
            *a = match heuristic(&obs, false) {
                HeuristicAction::Discrete(a) => a,
                HeuristicAction::Continuous(_) => unreachable!("discrete lander"),
            };
        }
        venv.step(&actions).expect("step");
        let ended: Vec<(usize, f64, usize)> = venv.finished_episodes().collect();
        for (i, ret, len) in ended {
            if finished[i].is_none() {
                assert!(venv.terminated()[i], "seed {i} ended by termination");
                finished[i] = Some((ret, len));
            }
        }
        if finished.iter().all(Option::is_some) {
            break;
        }
    }
    for (seed, (got, want)) in finished.iter().zip(GYMNASIUM).enumerate() {
        let (ret, len) = got.expect("episode finished within 1000 steps");
        assert_eq!(len, want.1, "seed {seed} length");
        assert!(
            (ret - want.0).abs() < 0.5,
            "seed {seed}: {ret} vs {}",
            want.0
        );
    }
}
