//! Plays one whole game of Freeway with the DQN preprocessing (Gymnasium's
//! `AtariPreprocessing` + `FrameStackObservation`, exactly as ale-py 0.12.1 runs it), for
//! three fixed policies, and prints the unclipped score of each.
//!
//! ```sh
//! cargo run --example play_freeway
//! ```
//!
//! A game is 2 min 16 s of play (about 2,050 agent steps of 4 frames); all three take a few
//! seconds. Freeway's minimal action set is NOOP, UP, DOWN; the chicken scores a point each
//! time it crosses the road, and a car pushes it back.

use std::error::Error;

use rand::{Rng, SeedableRng, rngs::SmallRng};
use xlvin_atari::{AtariEnv, AtariOptions, FRAME_SIZE, OBS_LEN, game};
use xlvin_envs::{Action, Env};

const ID: &str = "FreewayNoFrameskip-v4";

/// Plays one game from `reset(Some(seed))` (the evaluation setting: whole games,
/// unclipped); returns (score, agent steps).
fn play(seed: u64, policy: &mut dyn FnMut() -> usize) -> Result<(f64, u64), Box<dyn Error>> {
    let mut env = AtariEnv::new(ID, AtariOptions::default())?;
    let obs = env.reset(Some(seed))?;
    assert_eq!(obs.len(), OBS_LEN); // [4, 84, 84], oldest frame first
    while !env.step(Action::Discrete(policy()))?.done() {}
    let record = env.last_game().expect("the game ended");
    Ok((record.score, record.steps))
}

fn main() -> Result<(), Box<dyn Error>> {
    let freeway = game(ID).expect("a known game");
    println!(
        "{ID}: minimal action set {:?} (ALE ids), frames {FRAME_SIZE}x{FRAME_SIZE} grayscale, values 0..=255",
        freeway.action_set
    );
    let mut rng = SmallRng::seed_from_u64(0);
    let policies: [(&str, &mut dyn FnMut() -> usize); 3] = [
        ("always NOOP", &mut || 0),
        ("uniformly random", &mut || rng.random_range(0..3)),
        ("always UP", &mut || 1),
    ];
    for (name, policy) in policies {
        let (score, steps) = play(0, policy)?;
        println!("{name:>16}: score {score:3} in {steps} agent steps");
    }
    Ok(())
}
