//! The training loop: Adam on the teacher-forced MSE of `v_{t+1} - v_t` over all
//! supervised (graph, VI step) samples, then the final evaluation.

use super::config::PretrainConfig;
use super::data::ViDataset;
use super::eval::{EvalReport, evaluate, teacher_forced_mse};
use crate::ExecutorError;
use crate::model::ExecutorModel;
use burn::module::Module;
use burn::optim::{AdamConfig, GradientsParams};
use burn::tensor::{Device, Tensor, TensorData};
use rand::seq::SliceRandom;
use serde::{Deserialize, Serialize};
use std::time::Instant;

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
///
/// Randomness, all from `seed = xlvin_seeds::executor_seed(cfg.seed)`: one private
/// `StdRng` seeded with it draws the training graphs, the held-out graphs
/// ([`PretrainConfig::held_out_graphs`]), the shuffle of every epoch and then the graphs of
/// each extra evaluation set, in that order; burn's generator of the autodiff device is
/// seeded with it right before the model is built, so the initial weights come from there.
pub fn pretrain(
    cfg: &PretrainConfig,
    device: &Device,
    mut progress: impl FnMut(Progress),
) -> Result<(ExecutorModel, PretrainMetrics), ExecutorError> {
    cfg.validate()?;
    let vi = cfg.vi();
    let seed = xlvin_seeds::executor_seed(cfg.seed);
    let mut rng = cfg.data_rng();
    let (train_graphs, val_graphs) = cfg.draw_graphs(&mut rng)?;
    let train = ViDataset::from_graphs(train_graphs, &vi)?;
    let val = ViDataset::from_graphs(val_graphs, &vi)?;
    let ad = device.clone().autodiff();
    // The initial weights come from burn's generator of this device, seeded here (the one
    // place the project seeds it; see `xlvin_seeds`): the published executors depend on it.
    burn::tensor::Device::seed(&ad, seed);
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
            let loss = if cfg.chained_steps > 1 {
                chained_loss(&model, &train, chunk, cfg.chained_steps, &ad)?
            } else {
                let (gb, v, target) = train.batch(chunk)?;
                let bt = gb.to_tensors(&ad);
                let n = gb.num_states;
                let v = Tensor::<1>::from_data(TensorData::new(v, [n]), &ad);
                let target = Tensor::<1>::from_data(TensorData::new(target, [n]), &ad);
                (model.forward(&bt, v) - target).powi_scalar(2).mean()
            };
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

/// The authors' chained loss of one minibatch (`train` of `old_xlvin/gnn_executor/main.py`):
/// `sum_i MSE_i`, `MSE_i` the mean squared error of chain step `i`'s output against
/// `v_{t+i+1} - v_{t+i}` over the states whose graph has step `t + i` (step 0: all states,
/// the one-step loss). Returns `[1]`.
fn chained_loss(
    model: &ExecutorModel,
    data: &ViDataset,
    chunk: &[(usize, usize)],
    steps: usize,
    device: &Device,
) -> Result<Tensor<1>, ExecutorError> {
    let (gb, v, targets, masks) = data.batch_chained(chunk, steps)?;
    let bt = gb.to_tensors(device);
    let n = gb.num_states;
    let v = Tensor::<1>::from_data(TensorData::new(v, [n]), device);
    let outputs = model.forward_chained(&bt, v, steps);
    let mut loss: Option<Tensor<1>> = None;
    for ((out, target), mask) in outputs.into_iter().zip(targets).zip(masks) {
        let count: f32 = mask.iter().sum();
        if count == 0.0 {
            continue;
        }
        let target = Tensor::<1>::from_data(TensorData::new(target, [n]), device);
        let mask = Tensor::<1>::from_data(TensorData::new(mask, [n]), device);
        let term = ((out - target).powi_scalar(2) * mask)
            .sum()
            .div_scalar(count); // [1]
        loss = Some(match loss {
            Some(l) => l + term,
            None => term,
        });
    }
    loss.ok_or(ExecutorError::EmptyBatch)
}
