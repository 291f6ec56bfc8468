//! The short report of a pretraining run: what `cargo xtask pretrain-executor --json`
//! prints as its last line.

use super::eval::EvalReport;
use super::train::PretrainMetrics;
use serde::Serialize;
use std::path::Path;
use xlvin_graph::GraphFamily;

/// The headline numbers of one evaluation set ([`EvalReport`] without the per-step
/// metrics).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SetSummary {
    /// Set name.
    pub name: String,
    /// Mean states per graph.
    pub mean_states: f64,
    /// Teacher-forced MSE over all supervised steps.
    pub one_step_mse: f64,
    /// Trivial predictor's MSE over the same samples.
    pub trivial_mse: f64,
    /// `trivial_mse / one_step_mse`.
    pub improvement_over_trivial: f64,
    /// Most exact VI steps of any graph (`T`).
    pub exact_steps: usize,
    /// Rollout value MSE at `t = T` against the converged values.
    pub rollout_mse_at_exact_steps: f64,
    /// Greedy agreement with the optimal policy at `t = T`.
    pub greedy_agreement_at_exact_steps: f64,
    /// The long horizon (last rollout step).
    pub horizon: usize,
    /// Greedy agreement with the optimal policy at the horizon.
    pub greedy_agreement_at_horizon: f64,
}

impl From<&EvalReport> for SetSummary {
    fn from(r: &EvalReport) -> Self {
        Self {
            name: r.name.clone(),
            mean_states: r.mean_states,
            one_step_mse: r.one_step_mse,
            trivial_mse: r.trivial_mse,
            improvement_over_trivial: r.improvement_over_trivial,
            exact_steps: r.exact_steps,
            rollout_mse_at_exact_steps: r.at_exact_steps.mse,
            greedy_agreement_at_exact_steps: r.at_exact_steps.greedy_agreement,
            horizon: r.at_horizon.t,
            greedy_agreement_at_horizon: r.at_horizon.greedy_agreement,
        }
    }
}

/// The summary of a pretraining run: where it was written, on what, its final losses and
/// the headline numbers of every evaluation set (the held-out set first).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PretrainSummary {
    /// Output directory.
    pub out: String,
    /// Backend name (e.g. `cpu`).
    pub backend: String,
    /// Graph family trained on (serialised by name: `random`, `cartpole`, `erdos-renyi`,
    /// `maze`).
    pub graphs: GraphFamily,
    /// Epochs trained.
    pub epochs: usize,
    /// Seconds spent training.
    pub train_seconds: f64,
    /// Training loss of the last epoch (NaN, serialised `null`, without epochs).
    pub final_train_loss: f64,
    /// Held-out loss of the last epoch (NaN, serialised `null`, without epochs).
    pub final_val_loss: f64,
    /// Every evaluation set.
    pub eval: Vec<SetSummary>,
}

impl PretrainSummary {
    /// The summary of a run written to `out` on `backend` (its name) trained on `graphs`.
    pub fn new(out: &Path, backend: &str, graphs: GraphFamily, metrics: &PretrainMetrics) -> Self {
        let last = metrics.epochs.last();
        Self {
            out: out.display().to_string(),
            backend: backend.to_string(),
            graphs,
            epochs: metrics.epochs.len(),
            train_seconds: metrics.train_seconds,
            final_train_loss: last.map_or(f64::NAN, |m| m.train_loss),
            final_val_loss: last.map_or(f64::NAN, |m| m.val_loss),
            eval: metrics.eval.iter().map(SetSummary::from).collect(),
        }
    }
}
