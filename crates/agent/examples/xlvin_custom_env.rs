//! XLVIN on an environment defined outside the project's crates: the corridor of
//! `xlvin-ppo`'s example (`crates/ppo/examples/corridor/mod.rs`), trained with PPO.
//!
//! 1. Pretrain a small executor on random deterministic 2-action graphs (`xlvin-executor`)
//!    and keep its processor in a directory, as `cargo xtask pretrain-executor` does.
//! 2. Build XLVIN-R around it: MLP encoder, TransE transition, a depth-2 tree of imagined
//!    latents, the frozen processor over the tree, actor and critic on `[h ; chi]`.
//! 3. Train with PPO (the TransE loss rides along as the policy's auxiliary loss) and
//!    compare the greedy return before and after.
//!
//! ```sh
//! cargo run --example xlvin_custom_env
//! ```
//!
//! Under a minute on one core. `cargo xtask train --agent xlvin-r --env CartPole-v0` is the
//! full pipeline on the paper's environments.

#[path = "../../ppo/examples/corridor/mod.rs"]
mod corridor;

use burn::module::Module;
use burn::tensor::Device;
use corridor::{OBS, corridors, greedy_return, ppo_config};
use xlvin_agent::{Variant, XlvinConfig};
use xlvin_executor::{PretrainConfig, pretrain, save_processor};
use xlvin_graph::{GraphKind, RandomDeterministic};
use xlvin_ppo::Learner;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // 1. The executor: value iteration on 10-state, 2-action random graphs.
    let pretraining = PretrainConfig {
        graphs: GraphKind::Random(RandomDeterministic {
            num_states: 10,
            num_actions: 2,
        }),
        train_graphs: 150,
        val_graphs: 20,
        eval: Vec::new(),
        ..PretrainConfig::default()
    };
    let (executor, metrics) = pretrain(&pretraining, &Device::flex(), |_| {})?;
    println!(
        "executor: held-out one-step MSE {:.2e} ({:.0}x below predicting no change)",
        metrics.eval[0].one_step_mse, metrics.eval[0].improvement_over_trivial
    );
    let dir = std::env::temp_dir().join(format!("xlvin-example-executor-{}", std::process::id()));
    save_processor(&dir, &executor.processor, &pretraining.model.processor)?;

    // 2. XLVIN-R for the corridor: 9 inputs, 2 actions, 32 hidden units, depth K = 2.
    let seed = 0;
    let device = Device::flex().autodiff();
    let config = XlvinConfig::classic_control(OBS, 2, 32)
        .for_variant(Variant::XlvinR)
        .with_seed(seed);
    // The weights are read from the directory as they are used: keep it until the end.
    let policy = config.init_pretrained(&dir, &device)?;

    // 3. PPO with the settings of xlvin-ppo's example (8 lanes x 64 steps, 24 rollouts).
    println!(
        "before training: greedy return {:.3}",
        greedy_return(&policy.valid(), seed, &device)?
    );
    let mut learner = Learner::new(policy, corridors(8, 0), ppo_config(), seed, &device)?;
    while !learner.is_finished() {
        learner.iterate()?;
    }
    println!(
        "after training:  greedy return {:.3} (optimal: 0.95-0.99)",
        greedy_return(&learner.model().valid(), seed, &device)?
    );
    std::fs::remove_dir_all(&dir)?;
    Ok(())
}
