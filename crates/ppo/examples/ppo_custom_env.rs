//! PPO on an environment defined in this example (`corridor/mod.rs`, through the `Env`
//! trait), with the crate's MLP actor-critic: the greedy return of 20 seeded episodes
//! before and after a short training run.
//!
//! ```sh
//! cargo run --example ppo_custom_env
//! ```
//!
//! Seconds on one core. The optimal return is 0.95 to 0.99; a policy blind to the goal's
//! side reaches it in half the episodes.

mod corridor;

use burn::module::Module;
use burn::tensor::Device;
use corridor::{OBS, corridors, greedy_return, ppo_config};
use xlvin_ppo::{Learner, MlpActorCriticConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let device = Device::flex().autodiff();
    let seed = 0;
    let model = MlpActorCriticConfig::new(OBS, 2)
        .with_seed(seed)
        .init(&device);
    println!(
        "before training: greedy return {:.3}",
        greedy_return(&model.valid(), seed, &device)?
    );

    let mut learner = Learner::new(model, corridors(8, 0), ppo_config(), seed, &device)?;
    while !learner.is_finished() {
        let r = learner.iterate()?;
        if !r.episodes.is_empty() && r.iteration % 4 == 3 {
            let mean = r.episodes.iter().map(|e| e.r#return).sum::<f64>() / r.episodes.len() as f64;
            println!(
                "rollout {:2}: {} episodes, mean training return {mean:.3}",
                r.iteration + 1,
                r.episodes.len()
            );
        }
    }
    println!(
        "after training:  greedy return {:.3} (optimal: 0.95-0.99)",
        greedy_return(&learner.model().valid(), seed, &device)?
    );
    Ok(())
}
