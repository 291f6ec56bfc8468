//! Exact value iteration, keeping every iterate (the executor's supervision).

use crate::mdp::{Mdp, MdpError, check_gamma};

/// Settings of [`value_iteration`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViConfig {
    /// Discount factor, in `[0, 1)`. Default 0.9 (seed appendix E / authors' code).
    pub gamma: f64,
    /// Stop once `max_s |v_{t+1}(s) - v_t(s)| < tol`. Default 1e-4.
    pub tol: f64,
    /// Stop after at most this many updates even if not converged. Default 1000.
    pub max_steps: usize,
}

impl Default for ViConfig {
    fn default() -> Self {
        Self {
            gamma: 0.9,
            tol: 1e-4,
            max_steps: 1000,
        }
    }
}

/// All iterates `v_0 = 0, v_1, ..., v_T` of value iteration on one MDP.
#[derive(Debug, Clone, PartialEq)]
pub struct ViTrace {
    num_states: usize,
    /// Flat `[(T + 1) * S]`: iterate `t` at `t * S..(t + 1) * S`.
    values: Vec<f64>,
    /// Whether the stopping tolerance was reached (else the step cap stopped it).
    pub converged: bool,
}

impl ViTrace {
    /// Number of updates `T` (there are `T + 1` iterates).
    pub fn steps(&self) -> usize {
        self.values.len() / self.num_states - 1
    }

    /// Iterate `v_t`, `t in 0..=T`.
    pub fn iterate(&self, t: usize) -> &[f64] {
        &self.values[t * self.num_states..(t + 1) * self.num_states]
    }

    /// The last iterate `v_T` (the values VI converged to).
    pub fn last(&self) -> &[f64] {
        self.iterate(self.steps())
    }

    /// Number of states.
    pub fn num_states(&self) -> usize {
        self.num_states
    }
}

/// One Bellman optimality update `out(s) = max_a Q(s, a)` using the scratch `q` (`[S * A]`).
/// Returns `max_s |out(s) - v(s)|`. Allocation-free.
pub fn bellman_update(mdp: &Mdp, v: &[f64], gamma: f64, q: &mut [f64], out: &mut [f64]) -> f64 {
    mdp.q_values_into(v, gamma, q);
    let mut diff: f64 = 0.0;
    for ((o, qs), &old) in out.iter_mut().zip(q.chunks(mdp.num_actions())).zip(v) {
        *o = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        diff = diff.max((*o - old).abs());
    }
    diff
}

/// Runs value iteration from `v_0 = 0` until `max |v_{t+1} - v_t| < tol` or
/// `max_steps` updates, keeping every iterate.
pub fn value_iteration(mdp: &Mdp, cfg: &ViConfig) -> Result<ViTrace, MdpError> {
    check_gamma(cfg.gamma)?;
    let s = mdp.num_states();
    let mut values = vec![0.0; s];
    let mut q = vec![0.0; s * mdp.num_actions()];
    let mut next = vec![0.0; s];
    let mut converged = false;
    for t in 0..cfg.max_steps {
        let diff = bellman_update(mdp, &values[t * s..], cfg.gamma, &mut q, &mut next);
        values.extend_from_slice(&next);
        if diff < cfg.tol {
            converged = true;
            break;
        }
    }
    Ok(ViTrace {
        num_states: s,
        values,
        converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_state_chain_matches_hand_solution() {
        // State 0 --(a0, r=1)--> 1, 0 --(a1, r=0)--> 0; state 1 is absorbing with r=2.
        // v*(1) = 2 / (1 - 0.5) = 4; v*(0) = max(1 + 0.5 * 4, 0 + 0.5 v*(0)) = 3.
        let m = Mdp::deterministic(2, 2, &[1, 0, 1, 1], vec![1.0, 0.0, 2.0, 2.0]).unwrap();
        let tr = value_iteration(
            &m,
            &ViConfig {
                gamma: 0.5,
                tol: 1e-10,
                max_steps: 200,
            },
        )
        .unwrap();
        assert!(tr.converged);
        assert!((tr.last()[0] - 3.0).abs() < 1e-8 && (tr.last()[1] - 4.0).abs() < 1e-8);
        // v_1 = max_a R; v_2 by hand.
        assert_eq!(tr.iterate(0), &[0.0, 0.0]);
        assert_eq!(tr.iterate(1), &[1.0, 2.0]);
        assert_eq!(tr.iterate(2), &[2.0, 3.0]);
        assert_eq!(m.greedy_policy(tr.last(), 0.5), vec![0, 0]);
    }

    #[test]
    fn step_cap_stops_unconverged_iteration() {
        let m = Mdp::deterministic(1, 1, &[0], vec![1.0]).unwrap();
        let tr = value_iteration(
            &m,
            &ViConfig {
                gamma: 0.99,
                tol: 1e-12,
                max_steps: 5,
            },
        )
        .unwrap();
        assert!(!tr.converged);
        assert_eq!(tr.steps(), 5);
    }

    #[test]
    fn bad_gamma_is_rejected() {
        let m = Mdp::deterministic(1, 1, &[0], vec![1.0]).unwrap();
        assert!(
            value_iteration(
                &m,
                &ViConfig {
                    gamma: 1.0,
                    ..Default::default()
                }
            )
            .is_err()
        );
    }
}
