//! The executor against exact value iteration: teacher-forced one-step errors, the
//! executor's own multi-step rollout (value MSE, greedy-action agreement), on a dataset
//! ([`evaluate`]) or on any graphs, e.g. those of a graph file ([`evaluate_graph_file`]).

use super::data::ViDataset;
use crate::ExecutorError;
use crate::model::{ExecutorModel, GraphBatch, tensor_to_vec};
use burn::tensor::{Tensor, TensorData};
use serde::{Deserialize, Serialize};
use std::fmt;
use xlvin_graph::{Mdp, ViConfig, value_iteration};

/// Tolerance on Q-values under which the executor's greedy action counts as agreeing
/// with exact VI (ties of exact VI, e.g. absorbing states, always agree).
pub const GREEDY_TIE_TOL: f64 = 1e-6;

/// VI tolerance on `max |v_{t+1} - v_t|` of the "converged" values of
/// [`evaluate_graph_file`].
pub const CONVERGED_TOL: f64 = 1e-4;

/// The least cap on VI steps of the converged values of [`evaluate_graph_file`] (the cap
/// is the larger of this and the executor's step count).
pub const CONVERGED_MAX_STEPS: usize = 10_000;

/// Metrics at one VI step `t` of an evaluation set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepMetrics {
    /// VI step `t` (the rollout's `v_t` is compared with the exact `v_t`; past a graph's
    /// convergence the exact value is its last iterate).
    pub t: usize,
    /// Teacher-forced MSE of the predicted `v_t - v_{t-1}` (from the exact `v_{t-1}`),
    /// over graphs that have a step `t` (`null` past the last exact step).
    pub teacher_forced_mse: Option<f64>,
    /// MSE of the trivial predictor `v_t = v_{t-1}` on the same samples.
    pub trivial_mse: Option<f64>,
    /// MSE of the executor's own rollout value `v_t` against exact VI.
    pub rollout_mse: f64,
    /// Fraction of states whose greedy action w.r.t. the rollout's `v_t` is greedy w.r.t.
    /// the exact `v_t` (within [`GREEDY_TIE_TOL`]).
    pub greedy_agreement: f64,
}

/// Rollout quality at one step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RolloutPoint {
    /// Step.
    pub t: usize,
    /// Value MSE against the converged exact values.
    pub mse: f64,
    /// Greedy-action agreement with the optimal (converged) policy.
    pub greedy_agreement: f64,
}

/// Evaluation of an executor on one set of graphs.
///
/// Its [`Display`](fmt::Display) is the one-line human summary that
/// `cargo xtask pretrain-executor` prints per set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvalReport {
    /// Set name.
    pub name: String,
    /// Number of graphs.
    pub num_graphs: usize,
    /// Mean states per graph.
    pub mean_states: f64,
    /// Most exact VI steps of any graph (`T`).
    pub exact_steps: usize,
    /// Teacher-forced MSE over all supervised steps.
    pub one_step_mse: f64,
    /// Trivial predictor's MSE over the same samples.
    pub trivial_mse: f64,
    /// `trivial_mse / one_step_mse` (target >= 100 on 20-state random graphs).
    pub improvement_over_trivial: f64,
    /// The rollout at `t = T` against the converged values and the optimal policy.
    pub at_exact_steps: RolloutPoint,
    /// The rollout at the end of the long horizon.
    pub at_horizon: RolloutPoint,
    /// Per-step metrics, `t = 1..=horizon`.
    pub per_step: Vec<StepMetrics>,
}

impl fmt::Display for EvalReport {
    /// `NAME one-step MSE .. (trivial .., x..)  rollout@T=.. MSE .. greedy ..%  @H greedy ..%`
    /// (the name padded to 45 characters).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:<45} one-step MSE {:.3e} (trivial {:.3e}, x{:.0})  rollout@T={} MSE {:.3e} greedy {:.1}%  @{} greedy {:.1}%",
            self.name,
            self.one_step_mse,
            self.trivial_mse,
            self.improvement_over_trivial,
            self.exact_steps,
            self.at_exact_steps.mse,
            100.0 * self.at_exact_steps.greedy_agreement,
            self.at_horizon.t,
            100.0 * self.at_horizon.greedy_agreement
        )
    }
}

/// Samples per teacher-forced evaluation chunk.
const EVAL_CHUNK: usize = 64;

/// Teacher-forced MSE over all supervised steps of `data`.
pub fn teacher_forced_mse(model: &ExecutorModel, data: &ViDataset) -> Result<f64, ExecutorError> {
    let (sq, n, _, _) = teacher_forced(model, data)?;
    Ok(sq.iter().sum::<f64>() / n.iter().sum::<usize>().max(1) as f64)
}

/// Per-step sums of squared errors, counts and trivial squared errors.
#[allow(clippy::type_complexity)]
fn teacher_forced(
    model: &ExecutorModel,
    data: &ViDataset,
) -> Result<(Vec<f64>, Vec<usize>, Vec<f64>, usize), ExecutorError> {
    let device = model.device();
    let t_max = data.max_steps();
    let (mut sq, mut count, mut trivial) =
        (vec![0.0; t_max], vec![0usize; t_max], vec![0.0; t_max]);
    let samples = data.samples();
    for chunk in samples.chunks(EVAL_CHUNK) {
        let (gb, v, target) = data.batch(chunk)?;
        let bt = gb.to_tensors(&device);
        let pred = tensor_to_vec(model.forward(
            &bt,
            Tensor::from_data(TensorData::new(v, [gb.num_states]), &device),
        ));
        for (i, &(_, t)) in chunk.iter().enumerate() {
            let r = gb.state_offsets[i]..gb.state_offsets[i + 1];
            for (p, y) in pred[r.clone()].iter().zip(&target[r]) {
                sq[t] += f64::from(p - y).powi(2);
                trivial[t] += f64::from(*y).powi(2);
                count[t] += 1;
            }
        }
    }
    Ok((sq, count, trivial, t_max))
}

/// Graphs per rollout batch in [`evaluate`] (keeps memory bounded for big graphs).
const ROLLOUT_GRAPHS: usize = 64;

/// Evaluates `model` on `data`: teacher-forced one-step MSE per VI step (with the trivial
/// predictor's), and the model's own rollout from `v_0 = 0` for
/// `ceil(horizon_factor * T)` steps against exact VI (value MSE, greedy agreement).
pub fn evaluate(
    model: &ExecutorModel,
    data: &ViDataset,
    name: &str,
    horizon_factor: f64,
) -> Result<EvalReport, ExecutorError> {
    let (sq, count, trivial, t_max) = teacher_forced(model, data)?;
    let horizon = ((t_max as f64 * horizon_factor).ceil() as usize).max(1);
    let rollouts = rollout_values(model, &data.graphs, data.gamma, horizon)?;
    let total_states: usize = data.graphs.iter().map(Mdp::num_states).sum();
    let mut per_step = Vec::with_capacity(horizon);
    let point_vs_optimum = |t: usize| -> RolloutPoint {
        let (mut se, mut agree) = (0.0, 0.0);
        for (g, (m, tr)) in data.graphs.iter().zip(&data.traces).enumerate() {
            let vhat = &rollouts[g][t - 1];
            se += squared_error(vhat, tr.last());
            agree += greedy_agreement(m, vhat, tr.last(), data.gamma) * m.num_states() as f64;
        }
        RolloutPoint {
            t,
            mse: se / total_states as f64,
            greedy_agreement: agree / total_states as f64,
        }
    };
    for t in 1..=horizon {
        let (mut se, mut agree) = (0.0, 0.0);
        for (g, (m, tr)) in data.graphs.iter().zip(&data.traces).enumerate() {
            let exact = tr.iterate(t.min(tr.steps()));
            let vhat = &rollouts[g][t - 1];
            se += squared_error(vhat, exact);
            agree += greedy_agreement(m, vhat, exact, data.gamma) * m.num_states() as f64;
        }
        let tf = (t <= t_max && count[t - 1] > 0).then(|| {
            (
                sq[t - 1] / count[t - 1] as f64,
                trivial[t - 1] / count[t - 1] as f64,
            )
        });
        per_step.push(StepMetrics {
            t,
            teacher_forced_mse: tf.map(|x| x.0),
            trivial_mse: tf.map(|x| x.1),
            rollout_mse: se / total_states as f64,
            greedy_agreement: agree / total_states as f64,
        });
    }
    let n: usize = count.iter().sum::<usize>().max(1);
    let one_step_mse = sq.iter().sum::<f64>() / n as f64;
    let trivial_mse = trivial.iter().sum::<f64>() / n as f64;
    Ok(EvalReport {
        name: name.to_string(),
        num_graphs: data.graphs.len(),
        mean_states: total_states as f64 / data.graphs.len().max(1) as f64,
        exact_steps: t_max,
        one_step_mse,
        trivial_mse,
        improvement_over_trivial: trivial_mse / one_step_mse.max(f64::MIN_POSITIVE),
        at_exact_steps: point_vs_optimum(t_max.clamp(1, horizon)),
        at_horizon: point_vs_optimum(horizon),
        per_step,
    })
}

/// The executor's rollout values `v_1..=v_steps` for every graph: `out[g][t - 1][s]`.
/// Graphs are grouped by action count and batched.
pub fn rollout_values(
    model: &ExecutorModel,
    graphs: &[Mdp],
    gamma: f64,
    steps: usize,
) -> Result<Vec<Vec<Vec<f64>>>, ExecutorError> {
    let device = model.device();
    let mut out = vec![Vec::new(); graphs.len()];
    let mut by_actions: Vec<(usize, Vec<usize>)> = Vec::new();
    for (i, g) in graphs.iter().enumerate() {
        match by_actions.iter_mut().find(|(a, _)| *a == g.num_actions()) {
            Some((_, v)) => v.push(i),
            None => by_actions.push((g.num_actions(), vec![i])),
        }
    }
    for (_, idx) in by_actions {
        for group in idx.chunks(ROLLOUT_GRAPHS) {
            let refs: Vec<&Mdp> = group.iter().map(|&i| &graphs[i]).collect();
            let gb = GraphBatch::new(&refs, gamma)?;
            let values = model.rollout(&gb.to_tensors(&device), steps);
            for (j, &gi) in group.iter().enumerate() {
                let r = gb.state_offsets[j]..gb.state_offsets[j + 1];
                out[gi] = values
                    .iter()
                    .map(|v| v[r.clone()].iter().map(|&x| f64::from(x)).collect())
                    .collect();
            }
        }
    }
    Ok(out)
}

/// Sum of squared differences.
pub fn squared_error(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum()
}

/// Fraction of states where the greedy action w.r.t. `v_hat` is greedy w.r.t. `v_exact`.
pub fn greedy_agreement(m: &Mdp, v_hat: &[f64], v_exact: &[f64], gamma: f64) -> f64 {
    let pi = m.greedy_policy(v_hat, gamma);
    m.policy_agreement(&pi, v_exact, gamma, GREEDY_TIE_TOL)
}

/// The executor's `T`-step rollout on some graphs against exact value iteration
/// ([`evaluate_graph_file`]; what `cargo xtask eval-executor --json` prints). MSEs and
/// agreements are over all states of all graphs.
///
/// Its [`Display`](fmt::Display) is the one-line human summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GraphFileReport {
    /// MSE of the executor's `v_T` against exact VI's `v_T` (`T` steps from `v_0 = 0`).
    pub mse: f64,
    /// Fraction of states whose greedy action w.r.t. the executor's `v_T` is greedy
    /// w.r.t. exact VI's `v_T` (within [`GREEDY_TIE_TOL`]).
    pub greedy_agreement: f64,
    /// The executor's `v_T`, per graph and state.
    pub values: Vec<Vec<f64>>,
    /// MSE of the executor's `v_T` against the converged values (VI until
    /// `max |v_{t+1} - v_t| <` [`CONVERGED_TOL`]).
    pub mse_vs_converged: f64,
    /// Greedy agreement of the executor's `v_T` with the optimal (converged) policy.
    pub greedy_agreement_vs_optimal: f64,
    /// Number of graphs.
    pub num_graphs: usize,
    /// Number of states of all graphs.
    pub num_states: usize,
    /// Executor steps `T`.
    pub steps: usize,
    /// Discount.
    pub gamma: f64,
}

impl fmt::Display for GraphFileReport {
    /// `G graphs, S states, T = ..: value MSE .. (vs converged ..), greedy agreement ..%
    /// (vs optimal ..%)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} graphs, {} states, T = {}: value MSE {:.3e} (vs converged {:.3e}), greedy agreement {:.1}% (vs optimal {:.1}%)",
            self.num_graphs,
            self.num_states,
            self.steps,
            self.mse,
            self.mse_vs_converged,
            100.0 * self.greedy_agreement,
            100.0 * self.greedy_agreement_vs_optimal
        )
    }
}

/// Runs `model` for `steps` predicted VI steps from `v_0 = 0` on `graphs` (e.g. read from
/// a graph file with `xlvin_graph::GraphFile::read`) with discount `gamma`, and compares
/// its `v_T` with exact VI's `v_T` (the same `T` steps, no early stop) and with the
/// converged values and optimal policy (see [`GraphFileReport`]).
///
/// Errors: `steps == 0` ([`ExecutorError::NoSteps`]), no graphs
/// ([`ExecutorError::EmptyBatch`]), an invalid `gamma` or graph
/// ([`ExecutorError::Graph`]).
pub fn evaluate_graph_file(
    model: &ExecutorModel,
    gamma: f64,
    graphs: &[Mdp],
    steps: usize,
) -> Result<GraphFileReport, ExecutorError> {
    if steps == 0 {
        return Err(ExecutorError::NoSteps);
    }
    if graphs.is_empty() {
        return Err(ExecutorError::EmptyBatch);
    }
    let rollouts = rollout_values(model, graphs, gamma, steps)?;
    // Exact v_T: T steps from v_0 = 0 (no early stop), and the converged values.
    let t_cfg = ViConfig {
        gamma,
        tol: 0.0,
        max_steps: steps,
    };
    let converged_cfg = ViConfig {
        gamma,
        tol: CONVERGED_TOL,
        max_steps: steps.max(CONVERGED_MAX_STEPS),
    };
    let (mut se, mut agree, mut se_conv, mut agree_opt, mut n) = (0.0, 0.0, 0.0, 0.0, 0usize);
    let mut values = Vec::with_capacity(graphs.len());
    for (g, roll) in graphs.iter().zip(rollouts) {
        let v_hat = roll.last().cloned().unwrap_or_default();
        let v_t = value_iteration(g, &t_cfg)?.last().to_vec();
        let v_star = value_iteration(g, &converged_cfg)?.last().to_vec();
        let s = g.num_states() as f64;
        se += squared_error(&v_hat, &v_t);
        se_conv += squared_error(&v_hat, &v_star);
        agree += greedy_agreement(g, &v_hat, &v_t, gamma) * s;
        agree_opt += greedy_agreement(g, &v_hat, &v_star, gamma) * s;
        n += g.num_states();
        values.push(v_hat);
    }
    let nf = n as f64;
    Ok(GraphFileReport {
        mse: se / nf,
        greedy_agreement: agree / nf,
        values,
        mse_vs_converged: se_conv / nf,
        greedy_agreement_vs_optimal: agree_opt / nf,
        num_graphs: graphs.len(),
        num_states: n,
        steps,
        gamma,
    })
}
