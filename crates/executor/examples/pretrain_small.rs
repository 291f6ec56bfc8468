//! Pretrains a small executor on random deterministic graphs (seed appendix E), then checks
//! it against exact value iteration (`xlvin-graph`) on a graph it never saw: its own
//! rollout `v_{t+1} = v_t + f(v_t)` from `v_0 = 0` beside VI's iterates, and the greedy
//! actions of both.
//!
//! ```sh
//! cargo run --example pretrain_small
//! ```
//!
//! About half a minute on one core. `cargo xtask pretrain-executor` is the full run the
//! agents use (configs/executor/random.toml: 20 states, 8 actions, 150 graphs).

use burn::tensor::Device;
use rand::{SeedableRng, rngs::StdRng};
use xlvin_executor::{GraphBatch, PretrainConfig, Progress, pretrain};
use xlvin_graph::{GraphKind, RandomDeterministic, argmax, value_iteration};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let graphs = RandomDeterministic {
        num_states: 10,
        num_actions: 4,
    };
    let cfg = PretrainConfig {
        graphs: GraphKind::Random(graphs),
        train_graphs: 150,
        val_graphs: 20,
        eval: Vec::new(), // only the held-out set of the training size
        ..PretrainConfig::default()
    };
    let device = Device::flex();
    let (model, metrics) = pretrain(&cfg, &device, |p| {
        if let Progress::Epoch(e) = p {
            println!("epoch {}: train loss {:.2e}", e.epoch, e.train_loss);
        }
    })?;
    let held_out = &metrics.eval[0];
    println!(
        "held-out graphs: one-step MSE {:.2e}, {:.0}x below predicting no change; greedy agreement with VI after {} steps: {:.1}%",
        held_out.one_step_mse,
        held_out.improvement_over_trivial,
        held_out.exact_steps,
        100.0 * held_out.at_exact_steps.greedy_agreement
    );

    // A fresh graph, from a generator stream the pretraining never drew from.
    let mdp = graphs.generate(&mut StdRng::seed_from_u64(12345))?;
    let exact = value_iteration(&mdp, &cfg.vi())?;
    let steps = exact.steps();
    let batch = GraphBatch::new(&[&mdp], cfg.gamma)?.to_tensors(&device);
    let rollout = model.rollout(&batch, steps);
    let greedy = |v: &[f64]| -> Vec<usize> {
        let mut q = vec![0.0; mdp.num_states() * mdp.num_actions()];
        mdp.q_values_into(v, cfg.gamma, &mut q);
        q.chunks(mdp.num_actions()).map(argmax).collect()
    };
    for t in [1, steps / 4, steps / 2, steps]
        .into_iter()
        .filter(|&t| t >= 1)
    {
        let ours: Vec<f64> = rollout[t - 1].iter().map(|&x| f64::from(x)).collect();
        let err = ours
            .iter()
            .zip(exact.iterate(t))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let agree = greedy(&ours)
            .iter()
            .zip(greedy(exact.iterate(t)))
            .filter(|(a, b)| **a == *b)
            .count();
        println!(
            "step {t:3}: max |v_executor - v_VI| = {err:.3}, greedy actions agree on {agree}/{} states",
            mdp.num_states()
        );
    }
    Ok(())
}
