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
use corridor::{Corridor, OBS};
use xlvin_envs::Env;
use xlvin_ppo::{
    EvalMode, Learner, MlpActorCritic, MlpActorCriticConfig, PpoConfig, Regime, evaluate,
};

/// `n` corridors, each with its own first seed.
fn corridors(n: usize, first_seed: u64) -> Vec<Box<dyn Env + Send>> {
    (0..n)
        .map(|i| Box::new(Corridor::new(first_seed + i as u64)) as Box<dyn Env + Send>)
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let device = Device::flex().autodiff();
    // CleanRL's defaults except the budget: 8 lanes x 64 steps per rollout, 24 rollouts.
    let cfg = PpoConfig {
        regime: Regime::Steps {
            num_envs: 8,
            num_steps: 64,
            total_steps: 24 * 8 * 64,
        },
        learning_rate: 1e-3,
        ..PpoConfig::default()
    };
    let seed = 0;
    let model = MlpActorCriticConfig::new(OBS, 2)
        .with_seed(seed)
        .init(&device);

    // Evaluation: greedy, 20 episodes on seeds the training lanes never reset with.
    let eval_seeds: Vec<u64> = (0..20)
        .map(|i| xlvin_seeds::eval_env_seed(seed, i))
        .collect();
    let greedy = |m: &MlpActorCritic| {
        evaluate(
            &m.valid(),
            corridors(4, 1000),
            &eval_seeds,
            EvalMode::Greedy,
            seed,
            &device,
        )
        .map(|r| r.mean)
    };
    println!("before training: greedy return {:.3}", greedy(&model)?);

    let mut learner = Learner::new(model, corridors(8, 0), cfg, seed, &device)?;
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
        greedy(learner.model())?
    );
    Ok(())
}
