//! Proximal Policy Optimisation (Schulman et al. 2017) for discrete actions, on any burn
//! device, for any policy that implements [`ActorCritic`].
//!
//! The algorithm follows CleanRL's `ppo.py` (names from the paper, readable top to
//! bottom in [`Learner::iterate_with`]): rollouts in preallocated `steps x envs` storage
//! ([`RolloutBuffer`]) with `terminated` and `truncated` kept apart; GAE(lambda) or plain
//! discounted returns ([`gae`]) that bootstrap from the final observation of truncated
//! episodes and never from terminated ones; the clipped surrogate, optionally clipped value
//! loss and entropy bonus ([`loss`]); per-minibatch advantage normalisation; several epochs
//! of shuffled minibatches; global gradient-norm clipping and Adam with `eps`
//! ([`optim::Adam`]); optional linear learning-rate annealing.
//!
//! Three data regimes ([`Regime`]): the usual step budget (`envs x steps` per rollout), the
//! XLVIN paper's low-data regime (`rollouts x episodes_per_rollout` whole episodes, each
//! rollout followed by `ppo_updates` updates, nothing else seen from the environment), and
//! the authors' auto-reset collection (all envs in lock-step until `min_episodes` episodes
//! have ended, unfinished ones cut and bootstrapped). [`config`] defines an *update*
//! precisely and lists the settings of the authors' PPO phase.
//!
//! Design choices:
//! - The policy is a trait, not a type: PPO only calls [`ActorCritic::forward`] and
//!   [`ActorCritic::auxiliary_loss`] (the XLVIN agent adds its TransE loss there). The
//!   baseline policies live here: [`MlpActorCritic`] (CleanRL's separate MLPs, vector
//!   observations) and [`NatureCnnActorCritic`] (the Nature-DQN network of PytorchRL's
//!   `CNNBase`, stacked Atari frames).
//! - Acting and advantage estimation happen on the host: a rollout step needs one batched
//!   forward pass and one read-back of `[envs, actions]` log-probabilities, and GAE is a
//!   short sequential recursion. The update is pure tensor work: the batch is uploaded once
//!   per rollout, minibatches are gathered on the device with `select`, and diagnostics are
//!   accumulated on the device and read once per update (and once per epoch with
//!   `target_kl`).
//! - All randomness (initial weights, actions, minibatch order, environment seeds) comes
//!   from seeded host generators, so runs are reproducible and backends can be compared
//!   sample for sample. The seeds themselves (per iteration, per environment reset, per
//!   evaluation episode) are derived in the `xlvin-seeds` crate
//!   ([`xlvin_seeds::iteration_seed`], [`xlvin_seeds::train_env_seed`],
//!   [`xlvin_seeds::eval_env_seed`]); this crate re-exports none of them.
//! - Errors ([`PpoError`]) that are caused by another error (an environment's, burn's
//!   read-back or record error, a file or JSON error) keep it as their `source` and name
//!   it once: `{:#}` of an `anyhow` chain reads `reading checkpoint ckpt/state.json failed:
//!   No such file or directory (os error 2)`.
//! - The optimizer is written here rather than taken from `burn-optim` because PPO clips the
//!   *global* gradient norm (burn clips per parameter) and because its checkpoint must load
//!   on the training device (burn's loads onto the default device, which is the GPU when
//!   wgpu is compiled in).
//!
//! # Example
//! ```
//! use burn::tensor::{Device, Tensor};
//! use xlvin_ppo::{ActorCritic, MlpActorCriticConfig};
//!
//! let device = Device::flex();
//! let policy = MlpActorCriticConfig::new(4, 2).with_seed(0).init(&device);
//! let out = policy.forward(Tensor::zeros([8, 4], &device));
//! assert_eq!(out.logits.dims(), [8, 2]); // [batch, actions]
//! assert_eq!(out.value.dims(), [8]);
//! ```
//!
//! Training with [`Learner`] on an environment of your own: `examples/ppo_custom_env.rs`
//! (`cargo run --example ppo_custom_env`).
#![deny(missing_docs)]
// Rollout storage is parallel arrays indexed by slot; index loops say what they mean.
#![allow(clippy::needless_range_loop)]

pub mod cnn;
pub mod config;
pub mod error;
pub mod eval;
pub mod gae;
pub mod init;
pub mod learner;
pub mod loss;
pub mod mlp;
pub mod optim;
pub mod policy;
pub mod rollout;
pub mod update;

pub use cnn::{NatureCnnActorCritic, NatureCnnConfig};
pub use config::{PpoConfig, Regime};
pub use error::PpoError;
pub use eval::{EvalMode, EvalReport, evaluate};
pub use gae::{
    AdvantageEstimator, AdvantageInputs, absorbing_mask, compute_advantages, normalize_once,
};
pub use learner::{IterationReport, Learner, LearnerProgress};
pub use loss::{LossSettings, PpoLoss, ppo_loss};
pub use mlp::{Activation, MlpActorCritic, MlpActorCriticConfig};
pub use optim::{Adam, AdamSettings};
pub use policy::{ActorCritic, PolicyOutput, TransitionBatch};
pub use rollout::{DeviceBatch, EnvPool, EpisodeStats, HostBatch, RolloutBuffer};
pub use update::{PpoUpdater, UpdateStats, minibatch_ranges};
