//! The PPO objective (Schulman et al. 2017), in CleanRL's form.
//!
//! With `ratio = exp(log pi(a|s) - log pi_old(a|s))` and advantages `A` (normalised per
//! minibatch when enabled: `(A - mean) / (std + 1e-8)`, `std` with Bessel's correction as
//! `torch.std`):
//!
//! - policy loss `L_pi = mean(max(-A * ratio, -A * clip(ratio, 1 - c, 1 + c)))`;
//! - value loss `L_v = 0.5 * mean((V - R)^2)`, or with clipping
//!   `0.5 * mean(max((V - R)^2, (V_old + clip(V - V_old, -c, c) - R)^2))`;
//! - entropy `H = mean(-sum_a pi(a|s) log pi(a|s))`;
//! - total `L = L_pi - c_e * H + c_v * L_v` (+ the policy's auxiliary loss, added by the
//!   update).
//!
//! Diagnostics: `approx_kl = mean((ratio - 1) - log ratio)` (the low-variance k3 estimator)
//! and the clip fraction `mean(|ratio - 1| > c)`.

use burn::tensor::activation::log_softmax;
use burn::tensor::{Int, Tensor};
use serde::{Deserialize, Serialize};

/// The entropy `-sum_a pi(a|s) log pi(a|s)` of each row of `log_probs` `[b, actions]`
/// (`log_softmax` of the logits): `[b]`, in nats. Finite for saturated logits, where
/// `log_softmax` is stable and `0 log 0` comes out 0. [`ppo_loss`]'s `H` is its mean.
pub fn entropies(log_probs: Tensor<2>) -> Tensor<1> {
    let [b, _] = log_probs.dims();
    (log_probs.clone().exp() * log_probs)
        .sum_dim(1)
        .neg()
        .reshape([b]) // [b]
}

/// Coefficients and switches of the PPO loss.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LossSettings {
    /// Surrogate clipping range `c` (also the value clipping range).
    pub clip_coef: f32,
    /// Clip the value loss around the old values.
    pub clip_value_loss: bool,
    /// Value-loss coefficient `c_v`.
    pub value_coef: f32,
    /// Entropy-bonus coefficient `c_e`.
    pub entropy_coef: f32,
    /// Normalise advantages per minibatch.
    pub normalize_advantages: bool,
}

/// Bound on `|log pi - log pi_old|` before it is exponentiated (see [`ppo_loss`]).
pub const LOG_RATIO_LIMIT: f64 = 20.0;

/// The parts of the PPO loss for one minibatch.
///
/// `total` carries the autodiff graph; the other fields are detached copies on the inner
/// (non-autodiff) device, shape `[1]`, for diagnostics.
#[derive(Debug, Clone)]
pub struct PpoLoss {
    /// `L_pi - c_e H + c_v L_v`, shape `[1]`, differentiable.
    pub total: Tensor<1>,
    /// Clipped surrogate `L_pi`.
    pub policy: Tensor<1>,
    /// Value loss `L_v` (without `c_v`).
    pub value: Tensor<1>,
    /// Mean entropy `H`.
    pub entropy: Tensor<1>,
    /// `mean((ratio - 1) - log ratio)`.
    pub approx_kl: Tensor<1>,
    /// Fraction of samples with `|ratio - 1| > c`.
    pub clip_fraction: Tensor<1>,
}

/// The PPO loss for logits `[b, actions]` and values `[b]` of the current policy, given the
/// minibatch's actions `[b]`, old log-probabilities `[b]`, advantages `[b]`, value targets
/// `[b]` and old values `[b]`.
#[allow(clippy::too_many_arguments)] // the tensors of one minibatch, named as in the paper
pub fn ppo_loss(
    logits: Tensor<2>,
    values: Tensor<1>,
    actions: Tensor<1, Int>,
    old_log_probs: Tensor<1>,
    advantages: Tensor<1>,
    returns: Tensor<1>,
    old_values: Tensor<1>,
    settings: &LossSettings,
) -> PpoLoss {
    let [b, _] = logits.dims();
    let c = settings.clip_coef as f64;

    let log_probs_all = log_softmax(logits, 1); // [b, actions]
    let new_log_probs = log_probs_all
        .clone()
        .gather(1, actions.reshape([b, 1]))
        .reshape([b]); // [b]
    let entropy = entropies(log_probs_all).mean(); // [1]

    // The log-ratio is clamped to +-LOG_RATIO_LIMIT before `exp`: a nearly deterministic
    // policy can put -60 or less on an old action, and `exp` of that difference overflows
    // f32 to inf, turning the surrogate into inf - inf = NaN. Inside the limit nothing
    // changes (a ratio of e^20 is clipped by the surrogate anyway).
    let log_ratio = (new_log_probs - old_log_probs).clamp(-LOG_RATIO_LIMIT, LOG_RATIO_LIMIT); // [b]
    let ratio = log_ratio.clone().exp(); // [b]

    let mut adv = advantages; // [b]
    if settings.normalize_advantages && b > 1 {
        let (var, mean) = adv.clone().var_mean(0); // [1], [1]
        adv = (adv - mean).div(var.sqrt().add_scalar(1e-8));
    }
    let surrogate = ratio.clone() * adv.clone().neg(); // [b]
    let clipped = ratio.clone().clamp(1.0 - c, 1.0 + c) * adv.neg(); // [b]
    let policy_loss = surrogate.max_pair(clipped).mean(); // [1]

    let value_loss = if settings.clip_value_loss {
        let unclipped = (values.clone() - returns.clone()).square(); // [b]
        let v_clipped = old_values.clone() + (values - old_values).clamp(-c, c); // [b]
        let clipped = (v_clipped - returns).square(); // [b]
        unclipped.max_pair(clipped).mean().mul_scalar(0.5)
    } else {
        (values - returns).square().mean().mul_scalar(0.5)
    }; // [1]

    let total = policy_loss.clone() - entropy.clone().mul_scalar(settings.entropy_coef as f64)
        + value_loss.clone().mul_scalar(settings.value_coef as f64);

    let ratio_d = ratio.inner();
    let log_ratio_d = log_ratio.inner();
    let approx_kl = (ratio_d.clone().sub_scalar(1.0) - log_ratio_d).mean();
    let clip_fraction = ratio_d.sub_scalar(1.0).abs().greater_elem(c).float().mean();
    PpoLoss {
        total,
        policy: policy_loss.inner(),
        value: value_loss.inner(),
        entropy: entropy.inner(),
        approx_kl,
        clip_fraction,
    }
}
