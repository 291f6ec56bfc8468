//! Timing the Atari learner, beside PyTorch's (`xtask/reference/atari_ppo_torch.py`).
//!
//! Two learners on 4 x 84 x 84 frames and [`ACTIONS`] actions: PPO's Nature-DQN
//! actor-critic ([`xlvin_ppo::NatureCnnActorCritic`], the reference script's network) and
//! XLVIN-R on the same trunk (`CnnEncoderConfig::atari`, latent 50, transition width 64,
//! depth [`XLVIN_DEPTH`], its TransE loss included; the executor's weights are untrained,
//! which costs the same). Each is timed as the trainer runs it:
//!
//! - `rollout_fwd_b8`: the acting forward pass of [`ROLLOUT_BATCH`] observations without
//!   autodiff, log-softmax and read-back (`Learner::act`);
//! - `update_b256`: one PPO minibatch step on [`MINIBATCH`] samples through
//!   [`PpoUpdater::update`] (one epoch, one minibatch): the gather from the batch, forward,
//!   the clipped loss with the configs' Atari settings, backward, gradient-norm clipping at
//!   0.5, Adam, and the statistics' read-back;
//! - `learner_steps_per_s`: the environment steps per second the learner alone allows under
//!   the usual Atari settings (8 lanes x 128 steps, 4 epochs x 4 minibatches):
//!   `1024 / (128 rollout_fwd_b8 + 16 update_b256)`, the script's formula, emulator excluded.
//!
//! Times are medians of repeated calls after warm-up calls, as the script takes them.
//! [`macs`] counts each call's multiply-adds so that a time reads as a fraction of the
//! machine's matrix-product rate (`bench::matmul_throughput`).

use std::time::Instant;

use burn::prelude::*;
use rand::SeedableRng;
use rand::rngs::StdRng;
use xlvin_ppo::rollout::HostBatch;
use xlvin_ppo::update::PpoUpdater;
use xlvin_ppo::{ActorCritic, NatureCnnConfig, PpoConfig};

use crate::bench::{PAPER_SHAPES, planner_macs};
use crate::config::Variant;
use crate::error::AgentError;
use crate::spec::AgentSpec;
use xlvin_envs::ATARI_OBS_LEN;

/// Actions of the timed networks (the full Atari action set, as the script's `A`).
pub const ACTIONS: usize = 18;
/// Observations of one acting forward pass (8 lanes).
pub const ROLLOUT_BATCH: usize = 8;
/// Samples of one PPO minibatch step.
pub const MINIBATCH: usize = 256;
/// Acting forward passes per iteration (128 steps of 8 lanes).
pub const ROLLOUT_CALLS: usize = 128;
/// Minibatch steps per iteration (4 epochs of 4 minibatches).
pub const UPDATE_CALLS: usize = 16;
/// Environment steps per iteration.
pub const ITERATION_STEPS: usize = 1024;
/// XLVIN's tree depth on Atari (`configs/atari/xlvin-r-*.toml`).
pub const XLVIN_DEPTH: usize = 2;

/// Which learner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AtariLearner {
    /// PPO's Nature CNN (`ppo`).
    Ppo,
    /// XLVIN-R on the same trunk (`xlvin-r`).
    XlvinR,
}

impl AtariLearner {
    /// Both, PPO first.
    pub const ALL: [AtariLearner; 2] = [AtariLearner::Ppo, AtariLearner::XlvinR];

    /// The prefix of its result keys: none for PPO (the script's keys), `xlvin_` for XLVIN.
    pub fn prefix(self) -> &'static str {
        match self {
            AtariLearner::Ppo => "",
            AtariLearner::XlvinR => "xlvin_",
        }
    }
}

/// One learner's times.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AtariTiming {
    /// Milliseconds of one acting forward pass of [`ROLLOUT_BATCH`] observations.
    pub rollout_fwd_b8_ms: f64,
    /// Milliseconds of one minibatch step of [`MINIBATCH`] samples.
    pub update_b256_ms: f64,
    /// [`learner_steps_per_s`] of the two.
    pub learner_steps_per_s: f64,
}

/// Environment steps per second the learner allows: [`ITERATION_STEPS`] over the time of
/// [`ROLLOUT_CALLS`] forward passes and [`UPDATE_CALLS`] minibatch steps.
pub fn learner_steps_per_s(rollout_fwd_ms: f64, update_ms: f64) -> f64 {
    ITERATION_STEPS as f64
        / ((ROLLOUT_CALLS as f64 * rollout_fwd_ms + UPDATE_CALLS as f64 * update_ms) / 1e3)
}

/// Multiply-adds of one call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct AtariMacs {
    /// The acting forward pass of [`ROLLOUT_BATCH`] observations.
    pub rollout_fwd_b8: u64,
    /// One minibatch step of [`MINIBATCH`] samples.
    pub update_b256: u64,
}

/// Multiply-adds of the Nature-DQN trunk on one 4 x 84 x 84 frame, layer by layer:
/// `(output elements) x (fan-in)` of the three convolutions and the 3136 -> 512 layer.
pub const TRUNK_LAYER_MACS: [u64; 4] = [
    32 * 20 * 20 * (4 * 8 * 8),
    64 * 9 * 9 * (32 * 4 * 4),
    64 * 7 * 7 * (64 * 3 * 3),
    3136 * 512,
];

/// Counts the multiply-adds of `learner`'s calls. A backward pass costs twice its forward
/// (input and weight gradients), less the input gradient of the first convolution (the
/// frames need none); the element-wise work is not counted.
pub fn macs(learner: AtariLearner) -> AtariMacs {
    let trunk: u64 = TRUNK_LAYER_MACS.iter().sum();
    let trunk_train = 3 * trunk - TRUNK_LAYER_MACS[0];
    let a = ACTIONS as u64;
    match learner {
        AtariLearner::Ppo => {
            let heads = 512 * (a + 1);
            AtariMacs {
                rollout_fwd_b8: ROLLOUT_BATCH as u64 * (trunk + heads),
                update_b256: MINIBATCH as u64 * (trunk_train + 3 * heads),
            }
        }
        AtariLearner::XlvinR => {
            let shape = PAPER_SHAPES[2];
            let (k, h) = (shape.latent as u64, shape.hidden as u64);
            // The encoder: trunk, then 512 -> k.
            let encoder = trunk + 512 * k;
            let encoder_train = trunk_train + 3 * 512 * k;
            // TransE: the transition of (s, a) (k -> H -> H -> k per sample).
            let transe = k * h + h * h + h * k;
            let plan = |b: usize| planner_macs(&shape, XLVIN_DEPTH, b);
            AtariMacs {
                rollout_fwd_b8: ROLLOUT_BATCH as u64 * encoder + plan(ROLLOUT_BATCH).forward,
                // s and s' are both encoded with gradients (the TransE loss trains the
                // encoder through both).
                update_b256: MINIBATCH as u64 * (2 * encoder_train + 3 * transe)
                    + plan(MINIBATCH).forward_backward,
            }
        }
    }
}

/// A policy of `learner` on `device`, weights seeded by `seed`.
fn build(learner: AtariLearner, seed: u64, device: &Device) -> Result<Policy, AgentError> {
    Ok(match learner {
        AtariLearner::Ppo => Policy::Ppo(Box::new(
            NatureCnnConfig::new(ACTIONS).with_seed(seed).init(device),
        )),
        AtariLearner::XlvinR => {
            let config = AgentSpec {
                depth: XLVIN_DEPTH,
                ..AgentSpec::default()
            }
            .config(
                Variant::XlvinR,
                "FreewayNoFrameskip-v4",
                ATARI_OBS_LEN,
                ACTIONS,
                seed,
            )?;
            Policy::Xlvin(Box::new(config.init(device)?))
        }
    })
}

/// The two policies behind one type, so that one timing routine serves both.
enum Policy {
    Ppo(Box<xlvin_ppo::NatureCnnActorCritic>),
    Xlvin(Box<crate::XlvinPolicy>),
}

/// Median milliseconds of `reps` calls of `call` after `warm` warm-up calls.
fn median_ms(warm: usize, reps: usize, mut call: impl FnMut()) -> f64 {
    for _ in 0..warm {
        call();
    }
    let mut times: Vec<f64> = (0..reps)
        .map(|_| {
            let t = Instant::now();
            call();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Frames of `n` observations: pixel values 0..=255 from a seeded generator.
fn frames(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n * ATARI_OBS_LEN)
        .map(|_| f32::from(rand::Rng::random::<u8>(&mut rng)))
        .collect()
}

/// A batch of [`MINIBATCH`] transitions of random frames, actions and targets.
fn batch() -> HostBatch {
    let n = MINIBATCH;
    let mut rng = StdRng::seed_from_u64(7);
    let mut normal = || rand::Rng::random::<f32>(&mut rng) * 2.0 - 1.0;
    let values: Vec<f32> = (0..n).map(|_| normal()).collect();
    HostBatch {
        obs_dim: ATARI_OBS_LEN,
        obs: frames(n, 1),
        next_obs: frames(n, 2),
        actions: (0..n as i64).map(|i| i * 7 % ACTIONS as i64).collect(),
        log_probs: (0..n).map(|_| normal() - 3.0).collect(),
        advantages: (0..n).map(|_| normal()).collect(),
        returns: values.iter().map(|v| v + 0.1).collect(),
        values,
        terminated: vec![0.0; n],
        rewards: vec![0.0; n],
    }
}

/// The PPO settings of `configs/atari/atari.toml` with one epoch of one minibatch, so
/// that one update is one minibatch step.
fn update_config() -> PpoConfig {
    PpoConfig {
        learning_rate: 2.5e-4,
        adam_eps: 1e-5,
        update_epochs: 1,
        num_minibatches: 1,
        normalize_advantages: true,
        clip_coef: 0.1,
        clip_value_loss: true,
        entropy_coef: 0.01,
        value_coef: 0.5,
        max_grad_norm: 0.5,
        ..PpoConfig::default()
    }
}

/// Times `learner` on `device` (a plain device; the update adds autodiff itself) with
/// the current worker threads (`xlvin_kernels::threads`).
pub fn time_atari(learner: AtariLearner, device: &Device) -> Result<AtariTiming, AgentError> {
    let obs8 = Tensor::<2>::from_data(
        TensorData::new(frames(ROLLOUT_BATCH, 3), [ROLLOUT_BATCH, ATARI_OBS_LEN]),
        device,
    );
    let rollout = |policy: &dyn Fn(Tensor<2>) -> (Tensor<2>, Tensor<1>)| {
        median_ms(3, 50, || {
            let (logits, value) = policy(obs8.clone());
            let log_probs = burn::tensor::activation::log_softmax(logits, 1);
            let _ = (log_probs.into_data(), value.into_data());
        })
    };
    let rollout_fwd_b8_ms = match build(learner, 0, device)? {
        Policy::Ppo(p) => rollout(&|o| {
            let out = p.forward(o);
            (out.logits, out.value)
        }),
        Policy::Xlvin(p) => rollout(&|o| {
            let out = p.forward(o);
            (out.logits, out.value)
        }),
    };
    let ad = device.clone().autodiff();
    let batch = batch().upload(device);
    let mut updater = PpoUpdater::new(update_config());
    let mut rng = StdRng::seed_from_u64(11);
    let update_b256_ms = match build(learner, 0, &ad)? {
        Policy::Ppo(p) => time_updates(*p, &mut updater, &batch, &mut rng)?,
        Policy::Xlvin(p) => time_updates(*p, &mut updater, &batch, &mut rng)?,
    };
    Ok(AtariTiming {
        rollout_fwd_b8_ms,
        update_b256_ms,
        learner_steps_per_s: learner_steps_per_s(rollout_fwd_b8_ms, update_b256_ms),
    })
}

/// Median milliseconds of one update (one minibatch step) of `model`.
fn time_updates<M: ActorCritic>(
    model: M,
    updater: &mut PpoUpdater,
    batch: &xlvin_ppo::rollout::DeviceBatch,
    rng: &mut StdRng,
) -> Result<f64, AgentError> {
    let mut model = Some(model);
    let mut failure = None;
    let ms = median_ms(3, 15, || {
        let m = model.take().expect("the model between calls");
        match updater.update(m.clone(), batch, 2.5e-4, 0, rng) {
            Ok((m, _)) => model = Some(m),
            Err(e) => {
                failure = Some(e);
                model = Some(m);
            }
        }
    });
    match failure {
        Some(e) => Err(AgentError::Config(format!(
            "a timed PPO update failed: {e}"
        ))),
        None => Ok(ms),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trunk_multiply_adds_are_the_layers_by_hand() {
        // 84 -> 20 -> 9 -> 7 spatially; 3.28M + 2.65M + 1.81M + 1.61M.
        assert_eq!(TRUNK_LAYER_MACS.iter().sum::<u64>(), 9_342_976);
        let ppo = macs(AtariLearner::Ppo);
        assert_eq!(ppo.rollout_fwd_b8, 8 * (9_342_976 + 512 * 19));
        assert_eq!(
            ppo.update_b256,
            256 * (3 * 9_342_976 - 3_276_800 + 3 * 512 * 19)
        );
    }

    #[test]
    fn the_learner_rate_is_the_scripts_formula() {
        // 128 x 5 ms + 16 x 100 ms = 2.24 s per 1024 steps.
        assert!((learner_steps_per_s(5.0, 100.0) - 1024.0 / 2.24).abs() < 1e-9);
    }
}
