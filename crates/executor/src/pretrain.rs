//! Pretraining the executor on synthetic MDPs (supervised by exact value iteration) and
//! evaluating it against exact VI, both teacher-forced and on its own rollout.

use crate::ExecutorError;
use crate::model::{ExecutorModel, ExecutorModelConfig, GraphBatch, tensor_to_vec};
use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams};
use burn::tensor::{Device, Tensor, TensorData};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use std::time::Instant;
use xlvin_graph::{GraphKind, Mdp, RandomDeterministic, ViConfig, ViTrace, value_iteration};

/// Tolerance on Q-values under which the executor's greedy action counts as agreeing
/// with exact VI (ties of exact VI, e.g. absorbing states, always agree).
pub const GREEDY_TIE_TOL: f64 = 1e-6;

/// A held-out evaluation set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalSet {
    /// Name in the reports (e.g. `random-50`).
    pub name: String,
    /// Generator.
    pub graphs: GraphKind,
    /// Number of graphs.
    pub count: usize,
}

/// Everything a pretraining run needs (the TOML files in `configs/` are this struct).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PretrainConfig {
    /// Training graph generator.
    pub graphs: GraphKind,
    /// Number of training graphs.
    pub train_graphs: usize,
    /// Number of held-out graphs from the training generator (validation loss per epoch).
    pub val_graphs: usize,
    /// Discount of value iteration.
    pub gamma: f64,
    /// VI stopping tolerance on `max |v_{t+1} - v_t|`.
    pub vi_tol: f64,
    /// Cap on the number of VI steps.
    pub max_vi_steps: usize,
    /// Training epochs (passes over all supervised (graph, step) samples).
    pub epochs: usize,
    /// (graph, VI step) samples per minibatch.
    pub batch_size: usize,
    /// Adam learning rate (at the start).
    pub lr: f64,
    /// Learning rate at the end of training, reached by cosine decay over all minibatches
    /// (`None`: constant `lr`).
    pub lr_final: Option<f64>,
    /// Seed of graph generation, initialisation order and shuffling.
    pub seed: u64,
    /// The model.
    pub model: ExecutorModelConfig,
    /// Extra evaluation sets (larger graphs) besides the held-out training-size set.
    pub eval: Vec<EvalSet>,
    /// Rollouts in evaluation run for `ceil(factor * T)` steps, `T` = the most exact VI
    /// steps of the set (longer horizons test stability past convergence).
    pub horizon_factor: f64,
}

impl Default for PretrainConfig {
    fn default() -> Self {
        let random = |n| {
            GraphKind::Random(RandomDeterministic {
                num_states: n,
                num_actions: 8,
            })
        };
        Self {
            graphs: random(20),
            train_graphs: 150,
            val_graphs: 50,
            gamma: 0.9,
            vi_tol: 1e-4,
            max_vi_steps: 500,
            epochs: 8,
            batch_size: 32,
            lr: 3e-3,
            lr_final: Some(1e-5),
            seed: 0,
            model: ExecutorModelConfig::default(),
            eval: vec![
                EvalSet {
                    name: "random-50".into(),
                    graphs: random(50),
                    count: 50,
                },
                EvalSet {
                    name: "random-100".into(),
                    graphs: random(100),
                    count: 50,
                },
            ],
            horizon_factor: 2.0,
        }
    }
}

impl PretrainConfig {
    /// The learning rate of minibatch `step` of `total`: cosine decay from `lr` to
    /// `lr_final` (constant without `lr_final`).
    pub fn lr_at(&self, step: usize, total: usize) -> f64 {
        match self.lr_final {
            None => self.lr,
            Some(end) => {
                let frac = step as f64 / total.saturating_sub(1).max(1) as f64;
                end + 0.5 * (self.lr - end) * (1.0 + (std::f64::consts::PI * frac.min(1.0)).cos())
            }
        }
    }

    /// VI settings of this config.
    pub fn vi(&self) -> ViConfig {
        ViConfig {
            gamma: self.gamma,
            tol: self.vi_tol,
            max_steps: self.max_vi_steps,
        }
    }

    /// Reads a TOML config file (missing keys take the defaults of
    /// [`PretrainConfig::default`]; unknown keys are an error).
    pub fn from_toml_file(path: &std::path::Path) -> Result<Self, ExecutorError> {
        let p = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ExecutorError::Io {
            path: p.clone(),
            source,
        })?;
        let cfg: Self =
            toml::from_str(&text).map_err(|e| ExecutorError::Config(format!("{p}: {e}")))?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Checks the settings make sense.
    pub fn validate(&self) -> Result<(), ExecutorError> {
        let bad = |m: &str| Err(ExecutorError::Config(m.to_string()));
        if !(0.0..1.0).contains(&self.gamma) {
            return bad("gamma must lie in [0, 1)");
        }
        if self.train_graphs == 0 || self.batch_size == 0 || self.max_vi_steps == 0 {
            return bad("train_graphs, batch_size and max_vi_steps must be positive");
        }
        let positive = |x: f64| x > 0.0 && x.is_finite();
        if !positive(self.lr) || !positive(self.vi_tol) {
            return bad("lr and vi_tol must be positive");
        }
        if self.lr_final.is_some_and(|f| !positive(f)) {
            return bad("lr_final must be positive");
        }
        if self.horizon_factor.is_nan() || self.horizon_factor < 1.0 {
            return bad("horizon_factor must be >= 1");
        }
        if self.model.processor.edge_dim != 2 {
            return bad(
                "the pretraining model uses edge features (P, gamma): processor.edge_dim must be 2",
            );
        }
        Ok(())
    }
}

/// Graphs with their exact VI traces.
#[derive(Debug, Clone)]
pub struct ViDataset {
    /// The graphs.
    pub graphs: Vec<Mdp>,
    /// Their VI traces.
    pub traces: Vec<ViTrace>,
    /// Discount used.
    pub gamma: f64,
}

impl ViDataset {
    /// Solves `graphs` exactly.
    pub fn from_graphs(graphs: Vec<Mdp>, vi: &ViConfig) -> Result<Self, ExecutorError> {
        let traces = graphs
            .iter()
            .map(|g| value_iteration(g, vi))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            graphs,
            traces,
            gamma: vi.gamma,
        })
    }

    /// Draws `count` graphs of `kind` and solves them.
    pub fn generate<R: Rng + ?Sized>(
        kind: &GraphKind,
        count: usize,
        vi: &ViConfig,
        rng: &mut R,
    ) -> Result<Self, ExecutorError> {
        Self::from_graphs(kind.generate_many(count, rng)?, vi)
    }

    /// All supervised samples `(graph, t)`: input `v_t`, target `v_{t+1} - v_t`.
    pub fn samples(&self) -> Vec<(usize, usize)> {
        self.traces
            .iter()
            .enumerate()
            .flat_map(|(g, tr)| (0..tr.steps()).map(move |t| (g, t)))
            .collect()
    }

    /// Most VI steps of any graph.
    pub fn max_steps(&self) -> usize {
        self.traces.iter().map(ViTrace::steps).max().unwrap_or(0)
    }

    /// Host arrays of a minibatch: the graph layout, `v_t` and the target delta.
    pub fn batch(
        &self,
        samples: &[(usize, usize)],
    ) -> Result<(GraphBatch, Vec<f32>, Vec<f32>), ExecutorError> {
        let refs: Vec<&Mdp> = samples.iter().map(|&(g, _)| &self.graphs[g]).collect();
        let gb = GraphBatch::new(&refs, self.gamma)?;
        let mut v = Vec::with_capacity(gb.num_states);
        let mut target = Vec::with_capacity(gb.num_states);
        for &(g, t) in samples {
            let tr = &self.traces[g];
            let (now, next) = (tr.iterate(t), tr.iterate(t + 1));
            v.extend(now.iter().map(|&x| x as f32));
            target.extend(next.iter().zip(now).map(|(&b, &a)| (b - a) as f32));
        }
        Ok((gb, v, target))
    }
}

/// Metrics of one epoch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpochMetrics {
    /// Epoch number, from 1.
    pub epoch: usize,
    /// Mean training loss over the epoch's minibatches.
    pub train_loss: f64,
    /// Teacher-forced MSE on the held-out graphs after the epoch.
    pub val_loss: f64,
    /// Seconds since training started.
    pub elapsed_s: f64,
}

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

/// Everything a pretraining run reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PretrainMetrics {
    /// Per-epoch losses.
    pub epochs: Vec<EpochMetrics>,
    /// Seconds spent training (without the final evaluation).
    pub train_seconds: f64,
    /// Number of training samples (graph, VI step) per epoch.
    pub train_samples: usize,
    /// Evaluation reports: the held-out set of the training generator first.
    pub eval: Vec<EvalReport>,
}

/// Progress callback events of [`pretrain`].
#[derive(Debug, Clone, PartialEq)]
pub enum Progress {
    /// Training is about to start: the total number of minibatches.
    Start {
        /// Minibatches over all epochs.
        total_batches: usize,
    },
    /// One minibatch done.
    Batch {
        /// Its loss.
        loss: f64,
    },
    /// One epoch done.
    Epoch(EpochMetrics),
    /// Evaluating a set.
    Evaluating(String),
}

/// Trains a fresh model per `cfg` on `device` (a plain device: autodiff is enabled
/// internally) and evaluates it. Returns the model (without autodiff) and the metrics.
pub fn pretrain(
    cfg: &PretrainConfig,
    device: &Device,
    mut progress: impl FnMut(Progress),
) -> Result<(ExecutorModel, PretrainMetrics), ExecutorError> {
    cfg.validate()?;
    let vi = cfg.vi();
    let mut rng = StdRng::seed_from_u64(cfg.seed);
    let train = ViDataset::generate(&cfg.graphs, cfg.train_graphs, &vi, &mut rng)?;
    let val = ViDataset::generate(&cfg.graphs, cfg.val_graphs, &vi, &mut rng)?;
    let ad = device.clone().autodiff();
    burn::tensor::Device::seed(&ad, cfg.seed);
    let mut model = cfg.model.init(&ad);
    let mut optim = AdamConfig::new().init();
    let mut samples = train.samples();
    let per_epoch = samples.len().div_ceil(cfg.batch_size);
    progress(Progress::Start {
        total_batches: per_epoch * cfg.epochs,
    });
    let start = Instant::now();
    let total_batches = per_epoch * cfg.epochs;
    let mut step = 0usize;
    let mut epochs = Vec::with_capacity(cfg.epochs);
    for epoch in 1..=cfg.epochs {
        samples.shuffle(&mut rng);
        let mut total = 0.0;
        for chunk in samples.chunks(cfg.batch_size) {
            let (gb, v, target) = train.batch(chunk)?;
            let bt = gb.to_tensors(&ad);
            let n = gb.num_states;
            let v = Tensor::<1>::from_data(TensorData::new(v, [n]), &ad);
            let target = Tensor::<1>::from_data(TensorData::new(target, [n]), &ad);
            let loss = (model.forward(&bt, v) - target).powi_scalar(2).mean();
            let value = f64::from(loss.clone().into_scalar::<f32>());
            if !value.is_finite() {
                return Err(ExecutorError::Diverged { epoch });
            }
            total += value;
            let grads = GradientsParams::from_grads(loss.backward(), &model);
            model = optim.step(cfg.lr_at(step, total_batches), model, grads);
            step += 1;
            progress(Progress::Batch { loss: value });
        }
        let val_loss = teacher_forced_mse(&model.valid(), &val)?;
        let m = EpochMetrics {
            epoch,
            train_loss: total / per_epoch as f64,
            val_loss,
            elapsed_s: start.elapsed().as_secs_f64(),
        };
        progress(Progress::Epoch(m.clone()));
        epochs.push(m);
    }
    let train_seconds = start.elapsed().as_secs_f64();
    let model = model.valid();
    let mut eval = Vec::with_capacity(cfg.eval.len() + 1);
    let held_out_name = format!("held-out ({} graphs of the training kind)", cfg.val_graphs);
    progress(Progress::Evaluating(held_out_name.clone()));
    eval.push(evaluate(&model, &val, &held_out_name, cfg.horizon_factor)?);
    for set in &cfg.eval {
        progress(Progress::Evaluating(set.name.clone()));
        let data = ViDataset::generate(&set.graphs, set.count, &vi, &mut rng)?;
        eval.push(evaluate(&model, &data, &set.name, cfg.horizon_factor)?);
    }
    Ok((
        model,
        PretrainMetrics {
            epochs,
            train_seconds,
            train_samples: samples.len(),
            eval,
        },
    ))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_targets_are_vi_differences() {
        let mut rng = StdRng::seed_from_u64(0);
        let kind = GraphKind::Random(RandomDeterministic {
            num_states: 4,
            num_actions: 2,
        });
        let d = ViDataset::generate(&kind, 2, &ViConfig::default(), &mut rng).unwrap();
        let (gb, v, target) = d.batch(&[(1, 0), (0, 3)]).unwrap();
        assert_eq!(gb.num_states, 8);
        // Step 0: v_0 = 0 and the target is v_1 = max_a R(s, a).
        assert!(v[..4].iter().all(|&x| x == 0.0));
        for (s, &y) in target.iter().take(4).enumerate() {
            let best = d.graphs[1].reward(s, 0).max(d.graphs[1].reward(s, 1));
            assert!((f64::from(y) - best).abs() < 1e-6);
        }
        let tr = &d.traces[0];
        assert!((f64::from(target[5]) - (tr.iterate(4)[1] - tr.iterate(3)[1])).abs() < 1e-6);
    }

    #[test]
    fn cosine_schedule_runs_from_lr_to_lr_final() {
        let cfg = PretrainConfig {
            lr: 1e-2,
            lr_final: Some(1e-4),
            ..Default::default()
        };
        assert!((cfg.lr_at(0, 11) - 1e-2).abs() < 1e-12);
        assert!((cfg.lr_at(5, 11) - 0.5 * (1e-2 + 1e-4)).abs() < 1e-12);
        assert!((cfg.lr_at(10, 11) - 1e-4).abs() < 1e-12);
        let constant = PretrainConfig {
            lr_final: None,
            ..Default::default()
        };
        assert_eq!(constant.lr_at(7, 11), constant.lr);
    }

    #[test]
    fn invalid_config_is_rejected() {
        let cfg = PretrainConfig {
            gamma: 1.5,
            ..Default::default()
        };
        assert!(matches!(cfg.validate(), Err(ExecutorError::Config(_))));
    }
}
