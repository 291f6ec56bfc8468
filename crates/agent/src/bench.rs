//! Timing the planner alone at the paper's shapes, beside a PyTorch version of it.
//!
//! The planner is what [`XlvinPolicy`] runs after the encoder: the tree expansion by the
//! TransE transition MLP, the processor's message passing over the tree and the actor and
//! critic heads on `concat(h_s, chi_s)`. [`PAPER_SHAPES`] are the shapes (and batch 64) of
//! the reference script `planner_torch.py` (kept in `xtask/reference/`): CartPole
//! (`|A|` = 2, latent 50, transition hidden 64, K = 1..4), maze (8, 10, 128, K = 1..4) and
//! Atari (18, 50, 64, K = 1..2). Both implementations train everything in the
//! forward + backward mode (the processor included: the script's message layer is
//! trainable) with Adam at lr 1e-3 on `mean(logsumexp(logits)) + mean(v^2)`, and are
//! timed the same way: two warm-up calls, then at least 5 calls and up to 200 or 1 s.
//!
//! [`planner_macs`] counts the multiply-adds of the matrix products of one call (the
//! element-wise work, LayerNorm and ReLU, is not counted) so that a time can be read as a
//! fraction of the backend's matrix-product throughput ([`matmul_throughput`]).

use std::time::Instant;

use burn::optim::GradientsParams;
use burn::prelude::*;
use xlvin_executor::ProcessorConfig;
use xlvin_ppo::optim::{Adam, AdamSettings};
use xlvin_transition::LatentModelConfig;

use crate::config::XlvinConfig;
use crate::error::AgentError;
use crate::policy::XlvinPolicy;

/// Batch of states per call (the reference script's `B`).
pub const BATCH: usize = 64;

/// One planner shape of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlannerShape {
    /// Its name in the result keys (`<name>_K<depth>_fwd`).
    pub name: &'static str,
    /// Number of actions `|A|` (the tree's arity).
    pub actions: usize,
    /// Latent size `k` of the tree nodes (and of the processor).
    pub latent: usize,
    /// Hidden width `H` of the transition MLP.
    pub hidden: usize,
    /// The depths `K` timed.
    pub depths: &'static [usize],
}

/// The shapes of the reference script, in its order.
pub const PAPER_SHAPES: [PlannerShape; 3] = [
    PlannerShape {
        name: "cartpole",
        actions: 2,
        latent: 50,
        hidden: 64,
        depths: &[1, 2, 3, 4],
    },
    PlannerShape {
        name: "maze",
        actions: 8,
        latent: 10,
        hidden: 128,
        depths: &[1, 2, 3, 4],
    },
    PlannerShape {
        name: "atari",
        actions: 18,
        latent: 50,
        hidden: 64,
        depths: &[1, 2],
    },
];

/// What one timed call does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// The forward pass without autodiff (`fwd`).
    Forward,
    /// Forward, backward and one Adam step (`fwd_bwd`).
    ForwardBackward,
}

impl Mode {
    /// Both modes, in the reference script's order.
    pub const ALL: [Mode; 2] = [Mode::Forward, Mode::ForwardBackward];

    /// The suffix of the result keys.
    pub fn suffix(self) -> &'static str {
        match self {
            Mode::Forward => "fwd",
            Mode::ForwardBackward => "fwd_bwd",
        }
    }
}

/// The result key of a shape, depth and mode, as the reference script writes it.
pub fn key(shape: &PlannerShape, depth: usize, mode: Mode) -> String {
    format!("{}_K{depth}_{}", shape.name, mode.suffix())
}

/// The agent configuration timed for a shape and depth: an MLP encoder (never run: the
/// planner starts from latents), the transition MLP of width `H`, a processor of the same
/// latent, `root` heads, every part trainable.
pub fn planner_config(shape: &PlannerShape, depth: usize) -> XlvinConfig {
    XlvinConfig::new(LatentModelConfig::mlp(
        4,
        shape.actions,
        shape.hidden,
        shape.latent,
    ))
    .with_processor(ProcessorConfig::new().with_latent(shape.latent))
    .with_depth(depth)
    .with_fine_tune_executor(true)
}

/// Multiply-adds of the matrix products of one planner call on `batch` states.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct PlannerMacs {
    /// The forward pass.
    pub forward: u64,
    /// Forward and backward (every product's input and weight gradients: 3x the forward
    /// of the trained products, less the input gradient of products whose input needs none).
    pub forward_backward: u64,
}

/// Counts the multiply-adds of the planner at `shape`, depth `depth`, `batch` states, as
/// [`XlvinPolicy`] computes it (see the module docs for what is counted).
pub fn planner_macs(shape: &PlannerShape, depth: usize, batch: usize) -> PlannerMacs {
    let (a, k, h) = (
        shape.actions as u64,
        shape.latent as u64,
        shape.hidden as u64,
    );
    let b = batch as u64;
    // Nodes per level and in all: level l has A^l nodes per tree.
    let levels: Vec<u64> = (0..=depth as u32).map(|l| a.pow(l)).collect();
    let nodes: u64 = levels.iter().sum();
    let internal: u64 = levels[..depth].iter().sum();
    let children = nodes - 1;
    // Expansion: one [n, k] x [k, H] per parent (the action rows of the first layer are
    // added, not multiplied), then [H, H] and [H, k] per child.
    let expand = b * (internal * k * h + children * (h * h + h * k));
    // Processor (K steps, root heads): step s updates levels 0..=K-s, each level d < K
    // with its A^d receivers and their A^(d+1) senders; the edge block runs once on the
    // tree's edges (shared by the batch).
    let mut messages = 0;
    for s in 1..=depth {
        for d in 0..=depth - s {
            messages += levels[d] + levels[d + 1];
        }
    }
    let process = b * messages * k * k + children * 2 * k;
    // Heads: [2k] -> A logits and 1 value.
    let heads = b * 2 * k * (a + 1);
    let forward = expand + process + heads;
    // Backward: weight gradient of every product, input gradient of every product except
    // the first expansion product of the roots (the latents given need no gradient).
    let forward_backward = forward + 2 * forward - b * k * h;
    PlannerMacs {
        forward,
        forward_backward,
    }
}

/// PPO epochs assumed by [`projected_hours_per_million`] (the ikostrikov defaults the
/// authors adapted: 4 epochs over every rollout).
pub const PROJECTION_EPOCHS: u32 = 4;

/// Projected planner hours per million environment transitions of PPO training: every
/// transition is one forward pass when it is collected and [`PROJECTION_EPOCHS`]
/// forward + backward passes in the updates, at the timed batch of [`BATCH`]. The
/// encoder, the environment and everything else are not included: a lower bound.
pub fn projected_hours_per_million(forward_ms: f64, forward_backward_ms: f64) -> f64 {
    let per_transition_ms =
        (forward_ms + f64::from(PROJECTION_EPOCHS) * forward_backward_ms) / BATCH as f64;
    per_transition_ms * 1e6 / 3.6e6
}

/// `mean(logsumexp(logits)) + mean(v^2)`, the reference script's loss (`[1]`).
fn loss(policy: &XlvinPolicy, h: Tensor<2>) -> Tensor<1> {
    let out = planner_forward(policy, h);
    let logits = out.0; // [b, A]
    let max = logits.clone().detach().max_dim(1); // [b, 1]
    let lse = (logits - max.clone()).exp().sum_dim(1).log() + max; // [b, 1]
    lse.mean() + out.1.square().mean()
}

/// The planner from latents: logits `[b, A]` and values `[b]`.
pub fn planner_forward(policy: &XlvinPolicy, h: Tensor<2>) -> (Tensor<2>, Tensor<1>) {
    let executed = policy.plan_for_heads(h.clone());
    let out = policy.heads(policy.features_from_levels(h, executed));
    (out.logits, out.value)
}

/// Times `call` as the reference script does: two warm-up calls, then at least 5 and until
/// 1 s or 200 calls; milliseconds per call.
fn time_calls(mut call: impl FnMut()) -> f64 {
    call();
    call();
    let (mut n, start) = (0u32, Instant::now());
    while n < 5 || (start.elapsed().as_secs_f64() < 1.0 && n < 200) {
        call();
        n += 1;
    }
    start.elapsed().as_secs_f64() / f64::from(n) * 1e3
}

/// Milliseconds per call of the planner at `shape`, depth `depth`, in `mode`, on `device`
/// (a plain device; the forward + backward mode adds autodiff itself). Every call reads a
/// result back, so asynchronous backends are timed to completion.
pub fn time_planner(
    shape: &PlannerShape,
    depth: usize,
    mode: Mode,
    device: &Device,
) -> Result<f64, AgentError> {
    let config = planner_config(shape, depth);
    let seed_input = |device: &Device| {
        Tensor::<2>::random(
            [BATCH, shape.latent],
            burn::tensor::Distribution::Normal(0.0, 1.0),
            device,
        )
    };
    match mode {
        Mode::Forward => {
            let policy = config.init(device)?;
            let h = seed_input(device);
            Ok(time_calls(|| {
                let (logits, value) = planner_forward(&policy, h.clone());
                let _ = (logits.into_data(), value.into_data());
            }))
        }
        Mode::ForwardBackward => {
            let ad = device.clone().autodiff();
            let mut policy = Some(config.init(&ad)?);
            let h = seed_input(&ad);
            let mut adam = Adam::new(AdamSettings::default());
            Ok(time_calls(|| {
                let p = policy.take().expect("policy present between calls");
                let total = loss(&p, h.clone());
                let grads = GradientsParams::from_grads(total.backward(), &p);
                let (p, _) = adam.step(1e-3, p, grads, None);
                let _ = p.critic.bias.as_ref().map(|b| b.val().into_data());
                policy = Some(p);
            }))
        }
    }
}

/// Matrix-product throughput of `device` in multiply-adds per second, measured on the
/// planner's dominant product: `[m, H] x [H, H]` (the transition's second layer at the
/// leaves), timed like the planner.
pub fn matmul_throughput(m: usize, hidden: usize, device: &Device) -> f64 {
    let x = Tensor::<2>::random([m, hidden], burn::tensor::Distribution::Default, device);
    let w = Tensor::<2>::random(
        [hidden, hidden],
        burn::tensor::Distribution::Default,
        device,
    );
    let ms = time_calls(|| {
        let _ = x.clone().matmul(w.clone()).slice([0..1, 0..1]).into_data();
    });
    (m * hidden * hidden) as f64 / (ms * 1e-3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_multiply_add_count_of_a_depth_one_tree_is_its_products_by_hand() {
        // A = 2, k = 3, H = 4, one state: the root's [3] x [3, 4]; two children with
        // [4] x [4, 4] and [4] x [4, 3]; one step: two senders and one receiver [3] x [3, 3],
        // the edge block on 2 edges [2] x [2, 3]; heads [6] x [6, 3].
        let shape = PlannerShape {
            name: "t",
            actions: 2,
            latent: 3,
            hidden: 4,
            depths: &[1],
        };
        let macs = planner_macs(&shape, 1, 1);
        let forward = 12 + 2 * (16 + 12) + (2 * 9 + 9) + 2 * 6 + 6 * 3;
        assert_eq!(macs.forward, forward);
        assert_eq!(macs.forward_backward, 3 * forward - 12);
    }

    #[test]
    fn the_keys_are_the_reference_scripts() {
        assert_eq!(
            key(&PAPER_SHAPES[1], 4, Mode::ForwardBackward),
            "maze_K4_fwd_bwd"
        );
        assert_eq!(key(&PAPER_SHAPES[0], 2, Mode::Forward), "cartpole_K2_fwd");
    }
}
