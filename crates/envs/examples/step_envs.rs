//! Steps CartPole-v1 with a random policy and LunarLander-v3 with Gymnasium's heuristic
//! lander, through the `Env` trait and the ids of `make`, and prints each episode.
//!
//! ```sh
//! cargo run --example step_envs
//! ```
//!
//! The same seeds give Gymnasium 1.4.0's episodes: CartPole bit for bit, LunarLander's
//! heuristic returns as `gymnasium.envs.box2d.lunar_lander.heuristic` scores them.

use rand::{Rng, SeedableRng, rngs::SmallRng};
use xlvin_envs::lunar_lander::heuristic::{HeuristicAction, heuristic};
use xlvin_envs::{Action, Env, EnvError, Space};

/// Plays one episode from `reset(Some(seed))`, choosing each action from the observation;
/// returns (return, steps, truncated).
fn episode(
    env: &mut dyn Env,
    seed: u64,
    mut policy: impl FnMut(&[f32]) -> usize,
) -> Result<(f64, usize, bool), EnvError> {
    let mut action = policy(env.reset(Some(seed))?);
    let (mut ret, mut steps) = (0.0, 0);
    loop {
        let step = env.step(Action::Discrete(action))?;
        ret += step.reward;
        steps += 1;
        if step.done() {
            return Ok((ret, steps, step.truncated));
        }
        action = policy(step.observation);
    }
}

fn main() -> Result<(), EnvError> {
    // CartPole-v1: Discrete(2), a 4-vector; +1 per step, the pole falls or 500 steps pass.
    let mut cartpole = xlvin_envs::make("CartPole-v1")?;
    let Space::Discrete { n } = *cartpole.action_space() else {
        unreachable!("CartPole's actions are discrete")
    };
    let mut rng = SmallRng::seed_from_u64(0);
    for seed in 0..3 {
        let (ret, steps, truncated) = episode(&mut cartpole, seed, |_| rng.random_range(0..n))?;
        println!(
            "CartPole-v1    seed {seed}: random policy, return {ret:6.1} in {steps:3} steps (truncated: {truncated})"
        );
    }

    // LunarLander-v3: Discrete(4), an 8-vector (position, velocity, angle, leg contacts);
    // shaped reward, +100 for landing at rest, -100 for a crash; 1000 steps at most.
    let mut lander = xlvin_envs::make("LunarLander-v3")?;
    for seed in 0..3 {
        let (ret, steps, _) = episode(&mut lander, seed, |obs| {
            let s: &[f32; 8] = obs.try_into().expect("LunarLander observes 8 numbers");
            match heuristic(s, false) {
                HeuristicAction::Discrete(a) => a,
                HeuristicAction::Continuous(_) => unreachable!("discrete lander"),
            }
        })?;
        println!(
            "LunarLander-v3 seed {seed}: heuristic lander, return {ret:7.1} in {steps:4} steps"
        );
    }
    Ok(())
}
