//! Advantage estimation: GAE(lambda) and plain discounted returns.
//!
//! Transitions are laid out time-major, `index = t * lanes + lane` (one lane per parallel
//! environment). Each transition carries the value of its own state `V(s_t)` and the value
//! of the state it led to, `V(s_{t+1})`, computed from the *true* next observation (the
//! final observation when the episode ended, never the next episode's reset observation).
//!
//! - `terminated[i]`: `s_{t+1}` is absorbing, so its value is 0: never bootstrap.
//! - `ends[i]`: the trajectory does not continue at `index + lanes` (the episode
//!   terminated or was truncated, or the rollout stopped here). The recursion is cut there;
//!   a truncated episode or a rollout cut bootstraps from `V(s_{t+1})`.
//!
//! GAE (Schulman et al. 2016, eq. 16):
//! `delta_t = r_t + gamma * (1 - term_t) * V(s_{t+1}) - V(s_t)`,
//! `A_t = delta_t + gamma * lambda * (1 - end_t) * A_{t+1}`, returns `A_t + V(s_t)`.
//! With `lambda = 1` this telescopes into the discounted return minus the baseline.
//!
//! Discounted returns: `G_t = r_t + gamma * (end_t ? (1 - term_t) * V(s_{t+1}) : G_{t+1})`,
//! advantages `G_t - V(s_t)`.
//!
//! Treating time-limit truncations as terminations (the authors' code, see
//! [`PpoConfig::bootstrap_truncation`](crate::PpoConfig::bootstrap_truncation)) is passing
//! [`absorbing_mask`] as `terminated`. [`normalize_once`] is the authors' whole-batch
//! advantage normalisation.

use serde::{Deserialize, Serialize};

use crate::error::PpoError;

/// How advantages and value targets are computed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AdvantageEstimator {
    /// Generalised advantage estimation with the configured `lambda` (`lambda = 1` allowed).
    Gae,
    /// Discounted returns bootstrapped only where a trajectory is cut; advantage `G - V`.
    Discounted,
}

/// The per-transition inputs of [`compute_advantages`], all of the same length.
#[derive(Debug, Clone, Copy)]
pub struct AdvantageInputs<'a> {
    /// Rewards `r_t`.
    pub rewards: &'a [f32],
    /// `V(s_t)`.
    pub values: &'a [f32],
    /// `V(s_{t+1})` from the true next observation.
    pub next_values: &'a [f32],
    /// The step reached an absorbing state.
    pub terminated: &'a [bool],
    /// The trajectory does not continue at `index + lanes`.
    pub ends: &'a [bool],
    /// Transitions to skip (slots never filled); `None` means all are valid.
    pub valid: Option<&'a [bool]>,
    /// Number of lanes (parallel environments).
    pub lanes: usize,
}

/// Writes advantages and value targets (returns) for every valid transition.
///
/// Fails if the slices disagree in length, `lanes` does not divide them, or a valid
/// transition that does not end is followed by an invalid slot or by the end of storage.
pub fn compute_advantages(
    estimator: AdvantageEstimator,
    gamma: f64,
    lambda: f64,
    inputs: &AdvantageInputs<'_>,
    advantages: &mut [f32],
    returns: &mut [f32],
) -> Result<(), PpoError> {
    let n = inputs.rewards.len();
    let lanes = inputs.lanes;
    let lengths_ok = [
        inputs.values.len(),
        inputs.next_values.len(),
        inputs.terminated.len(),
        inputs.ends.len(),
        advantages.len(),
        returns.len(),
    ]
    .iter()
    .all(|&l| l == n)
        && inputs.valid.is_none_or(|v| v.len() == n);
    if !lengths_ok || lanes == 0 || !n.is_multiple_of(lanes) {
        return Err(PpoError::Shape(format!(
            "advantage inputs: {n} rewards, lanes {lanes}, and slices of unequal length"
        )));
    }
    let valid = |i: usize| inputs.valid.is_none_or(|v| v[i]);
    let steps = n / lanes;
    for lane in 0..lanes {
        // Carry: A_{t+1} for GAE, G_{t+1} for discounted returns.
        let mut carry = 0.0f64;
        for t in (0..steps).rev() {
            let i = t * lanes + lane;
            if !valid(i) {
                continue;
            }
            let end = inputs.ends[i];
            if !end && (t + 1 >= steps || !valid(i + lanes)) {
                return Err(PpoError::Shape(format!(
                    "transition {i} (step {t}, lane {lane}) does not end its trajectory but has no successor"
                )));
            }
            let r = inputs.rewards[i] as f64;
            let v = inputs.values[i] as f64;
            let bootstrap = if inputs.terminated[i] {
                0.0
            } else {
                inputs.next_values[i] as f64
            };
            match estimator {
                AdvantageEstimator::Gae => {
                    let delta = r + gamma * bootstrap - v;
                    let next = if end { 0.0 } else { carry };
                    carry = delta + gamma * lambda * next;
                    advantages[i] = carry as f32;
                    returns[i] = (carry + v) as f32;
                }
                AdvantageEstimator::Discounted => {
                    let next = if end { bootstrap } else { carry };
                    carry = r + gamma * next;
                    returns[i] = carry as f32;
                    advantages[i] = (carry - v) as f32;
                }
            }
        }
    }
    Ok(())
}

/// Epsilon of [`normalize_once`], the authors' (`advantages.std() + 1e-5`).
pub const ONCE_NORMALIZATION_EPS: f64 = 1e-5;

/// The steps after which nothing is bootstrapped: `terminated`, and also `truncated` when
/// `bootstrap_truncation` is false (a time limit then counts as termination). Same length
/// as the inputs (the shorter one's).
pub fn absorbing_mask(
    terminated: &[bool],
    truncated: &[bool],
    bootstrap_truncation: bool,
) -> Vec<bool> {
    terminated
        .iter()
        .zip(truncated)
        .map(|(&term, &trunc)| term || (!bootstrap_truncation && trunc))
        .collect()
}

/// Normalises the valid advantages in place over the whole batch, as the authors do once
/// per rollout: `(A - mean) / (std + 1e-5)` with `std` the sample standard deviation
/// (Bessel's correction, `torch.std`), computed in `f64`. With a single valid sample the
/// standard deviation is taken as 0 (PyTorch would give NaN), so its advantage becomes 0.
/// Invalid slots (`valid[i] == false`) are left untouched.
pub fn normalize_once(advantages: &mut [f32], valid: Option<&[bool]>) {
    let is_valid = |i: usize| valid.is_none_or(|v| v.get(i).copied().unwrap_or(false));
    let idx: Vec<usize> = (0..advantages.len()).filter(|&i| is_valid(i)).collect();
    let n = idx.len();
    if n == 0 {
        return;
    }
    let mean = idx.iter().map(|&i| advantages[i] as f64).sum::<f64>() / n as f64;
    let std = if n > 1 {
        let ss: f64 = idx
            .iter()
            .map(|&i| (advantages[i] as f64 - mean).powi(2))
            .sum();
        (ss / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    for &i in &idx {
        advantages[i] = ((advantages[i] as f64 - mean) / (std + ONCE_NORMALIZATION_EPS)) as f32;
    }
}

/// `1 - Var(returns - values) / Var(returns)` (NaN when the returns have no variance).
pub fn explained_variance(values: &[f32], returns: &[f32]) -> f64 {
    let n = values.len().min(returns.len());
    if n == 0 {
        return f64::NAN;
    }
    let mean = |f: &dyn Fn(usize) -> f64| (0..n).map(f).sum::<f64>() / n as f64;
    let my = mean(&|i| returns[i] as f64);
    let var_y = mean(&|i| (returns[i] as f64 - my).powi(2));
    let md = mean(&|i| returns[i] as f64 - values[i] as f64);
    let var_d = mean(&|i| (returns[i] as f64 - values[i] as f64 - md).powi(2));
    if var_y == 0.0 {
        f64::NAN
    } else {
        1.0 - var_d / var_y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn explained_variance_is_one_for_perfect_values_and_zero_for_constant_mean() {
        let r = [1.0f32, 2.0, 4.0];
        assert!((explained_variance(&r, &r) - 1.0).abs() < 1e-12);
        let mean = 7.0 / 3.0;
        let v = [mean, mean, mean];
        assert!(explained_variance(&v, &r).abs() < 1e-6);
        assert!(explained_variance(&r, &[2.0, 2.0, 2.0]).is_nan());
    }

    #[test]
    fn normalize_once_uses_the_sample_std_and_the_authors_epsilon() {
        // mean 2.5, sample variance (2.25 + 0.25 + 0.25 + 2.25) / 3 = 5 / 3.
        let mut a = [1.0f32, 2.0, 3.0, 4.0, 99.0];
        let valid = [true, true, true, true, false];
        normalize_once(&mut a, Some(&valid));
        let std = (5.0f64 / 3.0).sqrt() + 1e-5;
        let want = [-1.5 / std, -0.5 / std, 0.5 / std, 1.5 / std];
        for (got, want) in a.iter().zip(want) {
            assert!((*got as f64 - want).abs() < 1e-6, "{got} vs {want}");
        }
        assert_eq!(a[4], 99.0, "invalid slots are untouched");
        let mut one = [3.0f32];
        normalize_once(&mut one, None);
        assert_eq!(one, [0.0]);
    }

    #[test]
    fn truncations_are_absorbing_only_without_bootstrapping() {
        let term = [true, false, false];
        let trunc = [false, true, false];
        assert_eq!(
            absorbing_mask(&term, &trunc, true),
            vec![true, false, false]
        );
        assert_eq!(
            absorbing_mask(&term, &trunc, false),
            vec![true, true, false]
        );
    }

    #[test]
    fn mismatched_lengths_are_an_error() {
        let inputs = AdvantageInputs {
            rewards: &[1.0, 1.0],
            values: &[0.0],
            next_values: &[0.0, 0.0],
            terminated: &[false, false],
            ends: &[false, true],
            valid: None,
            lanes: 1,
        };
        let (mut a, mut r) = ([0.0; 2], [0.0; 2]);
        let err = compute_advantages(AdvantageEstimator::Gae, 0.9, 0.9, &inputs, &mut a, &mut r);
        assert!(matches!(err, Err(PpoError::Shape(_))));
    }

    #[test]
    fn an_open_trajectory_without_successor_is_an_error() {
        let inputs = AdvantageInputs {
            rewards: &[1.0],
            values: &[0.0],
            next_values: &[0.0],
            terminated: &[false],
            ends: &[false],
            valid: None,
            lanes: 1,
        };
        let (mut a, mut r) = ([0.0; 1], [0.0; 1]);
        let err = compute_advantages(AdvantageEstimator::Gae, 0.9, 0.9, &inputs, &mut a, &mut r);
        assert!(err.is_err());
    }
}
