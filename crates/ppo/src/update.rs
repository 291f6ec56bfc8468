//! One PPO update on a batch already on the device.
//!
//! [`PpoUpdater::update`] is the optimisation phase of CleanRL's iteration: `update_epochs`
//! passes over the batch in a fresh random order (drawn from the caller's generator), each
//! split into `num_minibatches` near-equal minibatches gathered on the device; per
//! minibatch the PPO loss plus the policy's auxiliary loss, backward, global gradient-norm
//! clipping and one Adam step. Diagnostics are summed on the device and read back once.

use burn::optim::GradientsParams;
use burn::tensor::{Device, Int, Tensor, TensorData};
use rand::Rng;
use rand::seq::SliceRandom;
use serde::{Deserialize, Serialize};

use crate::config::PpoConfig;
use crate::error::PpoError;
use crate::loss::ppo_loss;
use crate::optim::{Adam, AdamSettings};
use crate::policy::{ActorCritic, TransitionBatch};
use crate::rollout::DeviceBatch;

/// Diagnostics of one update (means over its minibatch steps).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UpdateStats {
    /// Global 0-based update index.
    pub update: usize,
    /// The rollout it trained on.
    pub iteration: usize,
    /// Learning rate used.
    pub learning_rate: f64,
    /// Epochs run (fewer than configured after a `target_kl` stop).
    pub epochs: usize,
    /// Adam steps taken.
    pub minibatch_steps: usize,
    /// Transitions in the batch.
    pub batch_size: usize,
    /// Clipped surrogate loss.
    pub policy_loss: f64,
    /// Value loss (without its coefficient).
    pub value_loss: f64,
    /// Mean policy entropy.
    pub entropy: f64,
    /// Mean approximate KL(old || new).
    pub approx_kl: f64,
    /// Fraction of samples whose ratio was clipped.
    pub clip_fraction: f64,
    /// `1 - Var(R - V_old) / Var(R)` of the batch (NaN until the caller fills it in).
    pub explained_variance: f64,
    /// Mean global gradient norm before clipping.
    pub grad_norm: f64,
    /// Mean auxiliary loss, when the policy has one.
    pub aux_loss: Option<f64>,
}

/// The optimiser state of PPO and the settings of its updates.
#[derive(Debug, Clone)]
pub struct PpoUpdater {
    config: PpoConfig,
    optim: Adam,
}

impl PpoUpdater {
    /// A fresh updater (Adam with `config.adam_eps`, no moments yet).
    pub fn new(config: PpoConfig) -> Self {
        let optim = Adam::new(AdamSettings {
            eps: config.adam_eps,
            ..AdamSettings::default()
        });
        Self { config, optim }
    }

    /// The settings.
    pub fn config(&self) -> &PpoConfig {
        &self.config
    }

    /// The optimizer.
    pub fn optimizer(&self) -> &Adam {
        &self.optim
    }

    /// Replaces the optimizer (after loading a checkpoint).
    pub fn set_optimizer(&mut self, optim: Adam) {
        self.optim = optim;
    }

    /// One update of `model` (on an autodiff device) on `batch` (on its inner device) with
    /// learning rate `lr`; minibatch orders come from `rng`. `update` labels the stats.
    pub fn update<M: ActorCritic, R: Rng + ?Sized>(
        &mut self,
        mut model: M,
        batch: &DeviceBatch,
        lr: f64,
        update: usize,
        rng: &mut R,
    ) -> Result<(M, UpdateStats), PpoError> {
        let n = batch.len;
        if n == 0 {
            return Err(PpoError::Shape("an update needs a non-empty batch".into()));
        }
        let k = self.config.num_minibatches.min(n);
        let settings = self.config.loss_settings();
        let max_norm = (self.config.max_grad_norm > 0.0).then_some(self.config.max_grad_norm);
        let inner: Device = batch.log_probs.device();
        let zero = Tensor::<1>::zeros([1], &inner);
        let mut order: Vec<i64> = (0..n as i64).collect();
        // Sums over minibatch steps of [policy, value, entropy, kl, clipfrac, grad norm, aux].
        let mut acc: Option<Tensor<1>> = None;
        let (mut steps, mut epochs, mut has_aux) = (0usize, 0usize, false);
        for _ in 0..self.config.update_epochs {
            order.shuffle(rng);
            let perm = Tensor::<1, Int>::from_data(TensorData::new(order.clone(), [n]), &inner);
            let mut epoch_kl: Option<Tensor<1>> = None;
            for j in 0..k {
                let (start, end) = (j * n / k, (j + 1) * n / k);
                let idx = perm.clone().slice(start..end); // [mb]
                let obs = batch.obs.clone().select(0, idx.clone()); // [mb, obs_dim]
                let actions = batch.actions.clone().select(0, idx.clone()); // [mb]
                let out = model.forward(obs.clone());
                let loss = ppo_loss(
                    out.logits,
                    out.value,
                    actions.clone(),
                    batch.log_probs.clone().select(0, idx.clone()),
                    batch.advantages.clone().select(0, idx.clone()),
                    batch.returns.clone().select(0, idx.clone()),
                    batch.values.clone().select(0, idx.clone()),
                    &settings,
                );
                let aux = model.auxiliary_loss(&TransitionBatch {
                    obs,
                    actions,
                    next_obs: batch.next_obs.clone().select(0, idx.clone()),
                    terminated: batch.terminated.clone().select(0, idx),
                });
                let (total, aux_value) = match aux {
                    Some(aux) => {
                        has_aux = true;
                        (loss.total + aux.clone(), aux.inner())
                    }
                    None => (loss.total, zero.clone()),
                };
                let grads = GradientsParams::from_grads(total.backward(), &model);
                let (stepped, norm) = self.optim.step(lr, model, grads, max_norm);
                model = stepped;
                epoch_kl = Some(match epoch_kl {
                    Some(s) => s + loss.approx_kl.clone(),
                    None => loss.approx_kl.clone(),
                });
                let row = Tensor::cat(
                    vec![
                        loss.policy,
                        loss.value,
                        loss.entropy,
                        loss.approx_kl,
                        loss.clip_fraction,
                        norm.unwrap_or_else(|| zero.clone()),
                        aux_value,
                    ],
                    0,
                ); // [7]
                acc = Some(match acc {
                    Some(a) => a + row,
                    None => row,
                });
                steps += 1;
            }
            epochs += 1;
            if let (Some(target), Some(kl)) = (self.config.target_kl, epoch_kl) {
                let kl = kl
                    .try_into_vec_as::<f32>()
                    .map_err(|e| PpoError::Readback(format!("{e:?}")))?[0]
                    as f64
                    / k as f64;
                if kl > target as f64 {
                    break;
                }
            }
        }
        let sums = acc
            .ok_or_else(|| PpoError::Shape("an update without minibatch steps".into()))?
            .try_into_vec_as::<f32>()
            .map_err(|e| PpoError::Readback(format!("{e:?}")))?;
        let mean: Vec<f64> = sums.iter().map(|&s| s as f64 / steps as f64).collect();
        if mean.iter().any(|m| !m.is_finite()) {
            return Err(PpoError::NonFinite(format!(
                "update {update}: means {mean:?} of (policy, value, entropy, kl, clipfrac, grad norm, aux)"
            )));
        }
        let stats = UpdateStats {
            update,
            iteration: 0,
            learning_rate: lr,
            epochs,
            minibatch_steps: steps,
            batch_size: n,
            policy_loss: mean[0],
            value_loss: mean[1],
            entropy: mean[2],
            approx_kl: mean[3],
            clip_fraction: mean[4],
            explained_variance: f64::NAN,
            grad_norm: mean[5],
            aux_loss: has_aux.then_some(mean[6]),
        };
        Ok((model, stats))
    }
}
