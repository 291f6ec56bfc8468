//! PPO hyperparameters and the two data regimes.
//!
//! Defaults are CleanRL's `ppo.py` (4 envs x 128 steps, lr 2.5e-4 annealed, Adam eps 1e-5,
//! gamma 0.99, GAE 0.95, 4 minibatches, 4 epochs, clip 0.2, entropy 0.01, value 0.5, max
//! grad norm 0.5, advantage normalisation, clipped value loss).
//!
//! **Update.** One *update* is one optimisation phase over the data collected so far:
//! `update_epochs` passes over the whole batch in a fresh random order, each pass split into
//! `num_minibatches` near-equal minibatches, one Adam step per minibatch (so an update is
//! `update_epochs * num_minibatches` gradient steps, fewer if `target_kl` stops it early).
//! With `minibatch_size` set instead, each pass takes `floor(n / minibatch_size)` minibatches
//! of exactly `minibatch_size` samples and drops the remainder (PyTorch's `drop_last`).
//! In the step regime every rollout is followed by one update (CleanRL's iteration); in the
//! episode and auto-reset regimes every rollout is followed by `ppo_updates` updates on the
//! same data. For "one update = one epoch of minibatch steps", set `update_epochs = 1`.
//!
//! **The authors' phase** (CNAP's `cnap/training/classic_control.py` on CartPole-v0) is
//! `regime = { kind = "auto_reset", num_envs = 15, rollouts = 1, min_episodes = 10,
//! ppo_updates = 100 }`, `advantage = "discounted"`, `normalize_advantages_once = true`,
//! `normalize_advantages = false`, `bootstrap_truncation = false`, `minibatch_size = 128`,
//! `update_epochs = 1`, `refresh_before_update = false`, no `target_kl`,
//! `learning_rate = 1e-3`, `adam_eps = 1e-8`, `anneal_lr = false`.

use serde::{Deserialize, Serialize};

use crate::error::PpoError;
use crate::gae::AdvantageEstimator;
use crate::loss::LossSettings;

/// How much environment interaction PPO gets and how it is grouped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Regime {
    /// The usual budget: rollouts of `num_steps` steps in each of `num_envs` environments
    /// (episodes continue across rollouts), `total_steps / (num_envs * num_steps)` rollouts
    /// (integer division, as CleanRL), one update after each.
    Steps {
        /// Parallel environments.
        num_envs: usize,
        /// Steps per environment per rollout.
        num_steps: usize,
        /// Total environment steps.
        total_steps: u64,
    },
    /// The paper's low-data regime: `rollouts` times, collect `episodes_per_rollout` whole
    /// episodes with the current policy (on up to `num_envs` environments in parallel, each
    /// episode reset with its own seed), then run `ppo_updates` updates on them. Nothing else
    /// is seen from the environment.
    Episodes {
        /// Parallel environments (capped at `episodes_per_rollout`).
        num_envs: usize,
        /// Number of collect-then-update rounds.
        rollouts: usize,
        /// Whole episodes per rollout.
        episodes_per_rollout: usize,
        /// Updates on each rollout's data.
        ppo_updates: usize,
    },
    /// The authors' collection (CNAP's `gather_fixed_episodes_rollout`): `rollouts` times,
    /// step all `num_envs` environments in lock-step, resetting an environment as soon as
    /// its episode ends (Gymnasium's auto-reset), until at least `min_episodes` episodes
    /// have ended in this rollout; then `ppo_updates` updates on that data. The episodes
    /// still running when the rollout stops stay in the batch, cut there and bootstrapped
    /// from the critic. Lane `i` of rollout `r` is first reset with
    /// `train_env_seed(seed, r * num_envs + i)`, its later resets continue the
    /// environment's generator (`reset(None)`).
    AutoReset {
        /// Parallel environments (all step at every time step).
        num_envs: usize,
        /// Number of collect-then-update rounds.
        rollouts: usize,
        /// The rollout stops after the first time step at which this many episodes have
        /// ended in it.
        min_episodes: usize,
        /// Updates on each rollout's data.
        ppo_updates: usize,
    },
}

impl Regime {
    /// Parallel environments actually used.
    pub fn lanes(&self) -> usize {
        match *self {
            Regime::Steps { num_envs, .. } => num_envs,
            Regime::Episodes {
                num_envs,
                episodes_per_rollout,
                ..
            } => num_envs.min(episodes_per_rollout),
            Regime::AutoReset { num_envs, .. } => num_envs,
        }
    }

    /// Number of rollouts (iterations).
    pub fn iterations(&self) -> usize {
        match *self {
            Regime::Steps {
                num_envs,
                num_steps,
                total_steps,
            } => (total_steps / (num_envs * num_steps).max(1) as u64) as usize,
            Regime::Episodes { rollouts, .. } | Regime::AutoReset { rollouts, .. } => rollouts,
        }
    }

    /// Updates after each rollout.
    pub fn updates_per_iteration(&self) -> usize {
        match *self {
            Regime::Steps { .. } => 1,
            Regime::Episodes { ppo_updates, .. } | Regime::AutoReset { ppo_updates, .. } => {
                ppo_updates
            }
        }
    }
}

fn d_lr() -> f64 {
    2.5e-4
}
fn d_true() -> bool {
    true
}
fn d_eps() -> f64 {
    1e-5
}
fn d_gamma() -> f64 {
    0.99
}
fn d_adv() -> AdvantageEstimator {
    AdvantageEstimator::Gae
}
fn d_lambda() -> f64 {
    0.95
}
fn d_four() -> usize {
    4
}
fn d_clip() -> f32 {
    0.2
}
fn d_ent() -> f32 {
    0.01
}
fn d_vf() -> f32 {
    0.5
}
fn d_mgn() -> f32 {
    0.5
}
fn d_regime() -> Regime {
    Regime::Steps {
        num_envs: 4,
        num_steps: 128,
        total_steps: 500_000,
    }
}

/// All PPO settings. Every field has CleanRL's default, so a TOML table may set only a few.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PpoConfig {
    /// Data regime.
    #[serde(default = "d_regime")]
    pub regime: Regime,
    /// Adam learning rate (the initial one when annealed).
    #[serde(default = "d_lr")]
    pub learning_rate: f64,
    /// Anneal the learning rate linearly to 0 over all updates.
    #[serde(default = "d_true")]
    pub anneal_lr: bool,
    /// Adam's epsilon.
    #[serde(default = "d_eps")]
    pub adam_eps: f64,
    /// Discount factor.
    #[serde(default = "d_gamma")]
    pub gamma: f64,
    /// `gae` or `discounted`.
    #[serde(default = "d_adv")]
    pub advantage: AdvantageEstimator,
    /// GAE's lambda (1 gives Monte Carlo advantages).
    #[serde(default = "d_lambda")]
    pub gae_lambda: f64,
    /// Passes over the batch per update.
    #[serde(default = "d_four")]
    pub update_epochs: usize,
    /// Minibatches per pass (ignored when `minibatch_size` is set).
    #[serde(default = "d_four")]
    pub num_minibatches: usize,
    /// Samples per minibatch: when set, each pass takes `floor(n / minibatch_size)`
    /// minibatches of exactly this size from the shuffled order and drops the remainder
    /// (PyTorch's `BatchSampler(drop_last=True)`, as the authors); a batch smaller than
    /// `minibatch_size` is used whole as one minibatch (where PyTorch would take no step).
    /// Default unset: `num_minibatches` near-equal minibatches.
    #[serde(default)]
    pub minibatch_size: Option<usize>,
    /// Normalise advantages per minibatch.
    #[serde(default = "d_true")]
    pub normalize_advantages: bool,
    /// Normalise advantages once over the whole batch right after estimation, before any
    /// update, as the authors (`(A - mean) / (std + 1e-5)`, `std` with Bessel's correction
    /// as `torch.std`; a batch of one sample gets advantage 0). The normalised advantages
    /// are kept for every update of the rollout (and re-normalised after each
    /// `refresh_before_update` re-estimation). Independent of the per-minibatch
    /// `normalize_advantages`. Default false.
    #[serde(default)]
    pub normalize_advantages_once: bool,
    /// Bootstrap the value after a time-limit truncation from the critic (true, the
    /// default); false treats a truncation as termination (value 0 after it), as the
    /// authors' code does. Episodes cut by the end of a rollout are bootstrapped either way.
    #[serde(default = "d_true")]
    pub bootstrap_truncation: bool,
    /// Surrogate (and value) clipping range.
    #[serde(default = "d_clip")]
    pub clip_coef: f32,
    /// Clip the value loss.
    #[serde(default = "d_true")]
    pub clip_value_loss: bool,
    /// Entropy-bonus coefficient.
    #[serde(default = "d_ent")]
    pub entropy_coef: f32,
    /// Value-loss coefficient.
    #[serde(default = "d_vf")]
    pub value_coef: f32,
    /// Global gradient-norm clip; 0 disables clipping.
    #[serde(default = "d_mgn")]
    pub max_grad_norm: f32,
    /// Stop an update's epochs early once the epoch's mean approximate KL exceeds this.
    #[serde(default)]
    pub target_kl: Option<f32>,
    /// Before every update after the first on the same rollout, recompute `pi_old`, `V_old`
    /// and the advantages with the current networks, so that each of the low-data regime's
    /// `ppo_updates` is a full PPO iteration on the stored episodes (a trust-region step
    /// from the current policy) instead of drifting ever further from the collecting
    /// policy, where the clipped objective has no gradient left. No effect with one update
    /// per rollout. Default false (plain PPO).
    #[serde(default)]
    pub refresh_before_update: bool,
}

impl Default for PpoConfig {
    fn default() -> Self {
        Self {
            regime: d_regime(),
            learning_rate: d_lr(),
            anneal_lr: true,
            adam_eps: d_eps(),
            gamma: d_gamma(),
            advantage: d_adv(),
            gae_lambda: d_lambda(),
            update_epochs: 4,
            num_minibatches: 4,
            minibatch_size: None,
            normalize_advantages: true,
            normalize_advantages_once: false,
            bootstrap_truncation: true,
            clip_coef: d_clip(),
            clip_value_loss: true,
            entropy_coef: d_ent(),
            value_coef: d_vf(),
            max_grad_norm: d_mgn(),
            target_kl: None,
            refresh_before_update: false,
        }
    }
}

fn positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

impl PpoConfig {
    /// Checks ranges; the message names the first bad setting, its value and what it must
    /// be (`regime.num_envs = 0 must be at least 1`).
    pub fn validate(&self) -> Result<(), PpoError> {
        let bad = |m: String| Err(PpoError::Config(m));
        // The first count of `counts` that is zero.
        let zero = |counts: &[(&str, usize)]| {
            counts
                .iter()
                .find(|(_, v)| *v == 0)
                .map(|(name, _)| PpoError::Config(format!("{name} = 0 must be at least 1")))
        };
        let counts: &[(&str, usize)] = match self.regime {
            Regime::Steps {
                num_envs,
                num_steps,
                ..
            } => &[
                ("regime.num_envs", num_envs),
                ("regime.num_steps", num_steps),
            ],
            Regime::Episodes {
                num_envs,
                rollouts,
                episodes_per_rollout,
                ppo_updates,
            } => &[
                ("regime.num_envs", num_envs),
                ("regime.rollouts", rollouts),
                ("regime.episodes_per_rollout", episodes_per_rollout),
                ("regime.ppo_updates", ppo_updates),
            ],
            Regime::AutoReset {
                num_envs,
                rollouts,
                min_episodes,
                ppo_updates,
            } => &[
                ("regime.num_envs", num_envs),
                ("regime.rollouts", rollouts),
                ("regime.min_episodes", min_episodes),
                ("regime.ppo_updates", ppo_updates),
            ],
        };
        if let Some(e) = zero(counts) {
            return Err(e);
        }
        if let Regime::Steps {
            num_envs,
            num_steps,
            total_steps,
        } = self.regime
            && total_steps < (num_envs * num_steps) as u64
        {
            return bad(format!(
                "regime.total_steps = {total_steps} is less than one rollout ({num_envs} x {num_steps})"
            ));
        }
        if !positive(self.learning_rate) {
            return bad(format!(
                "learning_rate = {} must be positive",
                self.learning_rate
            ));
        }
        if !positive(self.adam_eps) {
            return bad(format!("adam_eps = {} must be positive", self.adam_eps));
        }
        if !(0.0..=1.0).contains(&self.gamma) {
            return bad(format!("gamma = {} must be in [0, 1]", self.gamma));
        }
        if !(0.0..=1.0).contains(&self.gae_lambda) {
            return bad(format!(
                "gae_lambda = {} must be in [0, 1]",
                self.gae_lambda
            ));
        }
        if let Some(e) = zero(&[
            ("update_epochs", self.update_epochs),
            ("num_minibatches", self.num_minibatches),
        ]) {
            return Err(e);
        }
        if self.minibatch_size == Some(0) {
            return bad("minibatch_size = 0 must be at least 1 (or unset)".into());
        }
        if !positive(self.clip_coef as f64) {
            return bad(format!("clip_coef = {} must be positive", self.clip_coef));
        }
        if self.max_grad_norm.is_nan() || self.max_grad_norm < 0.0 {
            return bad(format!(
                "max_grad_norm = {} must be >= 0 (0 disables)",
                self.max_grad_norm
            ));
        }
        if !self.entropy_coef.is_finite() {
            return bad(format!(
                "entropy_coef = {} must be finite",
                self.entropy_coef
            ));
        }
        if !self.value_coef.is_finite() {
            return bad(format!("value_coef = {} must be finite", self.value_coef));
        }
        Ok(())
    }

    /// The loss coefficients.
    pub fn loss_settings(&self) -> LossSettings {
        LossSettings {
            clip_coef: self.clip_coef,
            clip_value_loss: self.clip_value_loss,
            value_coef: self.value_coef,
            entropy_coef: self.entropy_coef,
            normalize_advantages: self.normalize_advantages,
        }
    }

    /// Updates over the whole run (the horizon of learning-rate annealing).
    pub fn total_updates(&self) -> usize {
        self.regime.iterations() * self.regime.updates_per_iteration()
    }

    /// The learning rate of update `u` (0-based): `lr * (1 - u / total)` when annealed.
    pub fn learning_rate_at(&self, update: usize) -> f64 {
        if self.anneal_lr {
            let total = self.total_updates().max(1) as f64;
            self.learning_rate * (1.0 - update as f64 / total)
        } else {
            self.learning_rate
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cleanrl_iteration_count_uses_integer_division() {
        let cfg = PpoConfig::default();
        assert_eq!(cfg.regime.iterations(), 976); // 500_000 / 512
        assert_eq!(cfg.total_updates(), 976);
    }

    #[test]
    fn annealing_starts_at_the_base_rate_and_decreases_linearly() {
        let cfg = PpoConfig::default();
        assert_eq!(cfg.learning_rate_at(0), 2.5e-4);
        let half = cfg.learning_rate_at(488);
        assert!((half - 1.25e-4).abs() < 1e-12);
        let flat = PpoConfig {
            anneal_lr: false,
            ..PpoConfig::default()
        };
        assert_eq!(flat.learning_rate_at(900), 2.5e-4);
    }

    #[test]
    fn bad_settings_are_rejected_with_the_field_name() {
        let cfg = PpoConfig {
            gamma: 1.5,
            ..PpoConfig::default()
        };
        let msg = cfg.validate().unwrap_err().to_string();
        assert!(msg.contains("gamma"), "{msg}");
        let cfg = PpoConfig {
            regime: Regime::Episodes {
                num_envs: 1,
                rollouts: 0,
                episodes_per_rollout: 10,
                ppo_updates: 100,
            },
            ..PpoConfig::default()
        };
        assert!(cfg.validate().is_err());
    }

    #[test]
    fn the_new_settings_default_to_todays_behaviour() {
        let cfg: PpoConfig = serde_json::from_str("{}").unwrap();
        assert_eq!(cfg, PpoConfig::default());
        assert_eq!(cfg.minibatch_size, None);
        assert!(!cfg.normalize_advantages_once);
        assert!(cfg.bootstrap_truncation);
    }

    #[test]
    fn the_auto_reset_regime_reads_from_its_kind_and_counts_its_rollouts_and_updates() {
        let text = r#"{"regime": {"kind": "auto_reset", "num_envs": 15, "rollouts": 1,
            "min_episodes": 10, "ppo_updates": 100}, "minibatch_size": 128,
            "normalize_advantages_once": true, "bootstrap_truncation": false}"#;
        let cfg: PpoConfig = serde_json::from_str(text).unwrap();
        assert_eq!(
            cfg.regime,
            Regime::AutoReset {
                num_envs: 15,
                rollouts: 1,
                min_episodes: 10,
                ppo_updates: 100
            }
        );
        assert_eq!(cfg.regime.lanes(), 15);
        assert_eq!(cfg.regime.iterations(), 1);
        assert_eq!(cfg.regime.updates_per_iteration(), 100);
        assert_eq!(cfg.total_updates(), 100);
        assert_eq!(cfg.minibatch_size, Some(128));
        cfg.validate().unwrap();
        let zero = PpoConfig {
            minibatch_size: Some(0),
            ..cfg
        };
        let msg = zero.validate().unwrap_err().to_string();
        assert!(msg.contains("minibatch_size"), "{msg}");
    }

    #[test]
    fn episode_regime_lanes_are_capped_by_the_episode_quota() {
        let r = Regime::Episodes {
            num_envs: 8,
            rollouts: 20,
            episodes_per_rollout: 5,
            ppo_updates: 10,
        };
        assert_eq!(r.lanes(), 5);
        assert_eq!(r.iterations(), 20);
        assert_eq!(r.updates_per_iteration(), 10);
    }
}
