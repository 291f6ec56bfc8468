//! Optional pretraining of encoder + transition on random-policy episodes.
//!
//! [`collect_random_transitions`] runs a uniformly random policy in an environment for a
//! given number of episodes and records every `(s, a, s')`; [`pretrain`] fits a
//! [`LatentModel`] to them with the TransE loss (Adam, shuffled minibatches, negatives =
//! the next row of the shuffled minibatch). [`pretrain_random_policy`] does both. The number
//! of environment transitions used is in the [`PretrainReport`], so a low-data experiment
//! can count them against its budget.

use burn::optim::{AdamConfig, GradientsParams};
use burn::prelude::*;
use indicatif::{ProgressBar, ProgressStyle};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use xlvin_envs::{Action, Env, Space};

use crate::error::TransitionError;
use crate::loss::Negatives;
use crate::model::LatentModel;

/// Recorded transitions `(s, a, s')`, stored flat (row-major, `obs_dim` floats a row).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Transitions {
    /// Observations `s`, `len * obs_dim` floats.
    pub obs: Vec<f32>,
    /// Actions `a`, `len` values.
    pub actions: Vec<i64>,
    /// Next observations `s'`, `len * obs_dim` floats.
    pub next_obs: Vec<f32>,
    /// Observation dimension.
    pub obs_dim: usize,
    /// Number of actions of the environment.
    pub num_actions: usize,
    /// Number of episodes the transitions came from.
    pub episodes: usize,
}

impl Transitions {
    /// Number of transitions.
    pub fn len(&self) -> usize {
        self.actions.len()
    }

    /// No transitions.
    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }

    /// The rows `rows` as tensors `(obs [n, d], actions [n], next_obs [n, d])` on `device`.
    pub fn batch(&self, rows: &[usize], device: &Device) -> (Tensor<2>, Tensor<1, Int>, Tensor<2>) {
        let d = self.obs_dim;
        let mut obs = Vec::with_capacity(rows.len() * d);
        let mut next = Vec::with_capacity(rows.len() * d);
        let mut actions = Vec::with_capacity(rows.len());
        for &r in rows {
            obs.extend_from_slice(&self.obs[r * d..(r + 1) * d]);
            next.extend_from_slice(&self.next_obs[r * d..(r + 1) * d]);
            actions.push(self.actions[r]);
        }
        let n = rows.len();
        (
            Tensor::from_data(TensorData::new(obs, [n, d]), device),
            Tensor::from_data(TensorData::new(actions, [n]), device),
            Tensor::from_data(TensorData::new(next, [n, d]), device),
        )
    }
}

/// Runs a uniformly random policy for `episodes` episodes and records every transition.
///
/// The first reset is seeded with `seed` (later ones continue the environment's stream, as
/// Gymnasium does), the actions come from a generator seeded with `seed` too. An episode
/// ends when the environment terminates or truncates it, or after `max_steps` steps.
pub fn collect_random_transitions(
    env: &mut dyn Env,
    episodes: usize,
    max_steps: Option<usize>,
    seed: u64,
) -> Result<Transitions, TransitionError> {
    collect(env, episodes, max_steps, seed, false).map(|(data, _)| data)
}

/// The random-policy loop of [`collect_random_transitions`]; with `skip_done` the step
/// that ends an episode (terminated or truncated by the environment) is not recorded.
/// Returns the transitions and the environment steps taken (recorded or not).
pub(crate) fn collect(
    env: &mut dyn Env,
    episodes: usize,
    max_steps: Option<usize>,
    seed: u64,
    skip_done: bool,
) -> Result<(Transitions, usize), TransitionError> {
    let num_actions = match env.action_space() {
        Space::Discrete { n } => *n,
        other => {
            return Err(TransitionError::NotDiscrete(
                env.id().to_string(),
                format!("{other:?}"),
            ));
        }
    };
    let obs_dim = env.observation_space().flat_dim();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut data = Transitions {
        obs_dim,
        num_actions,
        episodes,
        ..Default::default()
    };
    let mut env_steps = 0usize;
    let mut current = vec![0.0f32; obs_dim];
    for episode in 0..episodes {
        let first = env.reset(if episode == 0 { Some(seed) } else { None })?;
        let len = first.len();
        if len == obs_dim {
            current.copy_from_slice(first);
        } else {
            return Err(wrong_length(env, len, obs_dim));
        }
        let mut steps = 0usize;
        loop {
            let action = rng.random_range(0..num_actions);
            let step = env.step(Action::Discrete(action))?;
            let len = step.observation.len();
            if len != obs_dim {
                return Err(wrong_length(env, len, obs_dim));
            }
            let done = step.done();
            if !(skip_done && done) {
                data.obs.extend_from_slice(&current);
                data.actions.push(action as i64);
                data.next_obs.extend_from_slice(step.observation);
            }
            current.copy_from_slice(step.observation);
            steps += 1;
            env_steps += 1;
            if done || max_steps.is_some_and(|m| steps >= m) {
                break;
            }
        }
    }
    Ok((data, env_steps))
}

fn wrong_length(env: &dyn Env, len: usize, obs_dim: usize) -> TransitionError {
    TransitionError::Shape(format!(
        "{} returned an observation of {len} floats, its space has {obs_dim}",
        env.id()
    ))
}

/// Hyper-parameters of [`pretrain`] and [`pretrain_random_policy`].
#[derive(Config, Debug)]
pub struct PretrainConfig {
    /// Random-policy episodes to collect ([`pretrain_random_policy`] only).
    #[config(default = 10)]
    pub episodes: usize,
    /// Step cap per episode (`None`: the environment's own end).
    #[config(default = "None")]
    pub max_steps_per_episode: Option<usize>,
    /// Passes over the collected transitions.
    #[config(default = 20)]
    pub epochs: usize,
    /// Minibatch size.
    #[config(default = 64)]
    pub batch_size: usize,
    /// Adam learning rate.
    #[config(default = 1e-3)]
    pub learning_rate: f64,
    /// Seed of the episodes, the actions and the minibatch order.
    #[config(default = 0)]
    pub seed: u64,
    /// Show a progress bar on stderr.
    #[config(default = true)]
    pub progress: bool,
}

/// What a pretraining run did.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PretrainReport {
    /// Episodes the transitions came from.
    pub episodes: usize,
    /// Environment transitions used (count these against a low-data budget).
    pub transitions: usize,
    /// Epochs run.
    pub epochs: usize,
    /// Optimizer steps taken.
    pub updates: usize,
    /// Mean minibatch loss of each epoch.
    pub epoch_losses: Vec<f64>,
}

impl PretrainReport {
    /// The mean loss of the last epoch, if any epoch ran.
    pub fn final_loss(&self) -> Option<f64> {
        self.epoch_losses.last().copied()
    }
}

/// Fits `model` (which must live on the autodiff device `device`) to `data` with the TransE
/// loss; returns the trained model and a report.
pub fn pretrain(
    model: LatentModel,
    data: &Transitions,
    config: &PretrainConfig,
    device: &Device,
) -> Result<(LatentModel, PretrainReport), TransitionError> {
    if !device.is_autodiff() {
        return Err(TransitionError::NotAutodiff(format!("{device:?}")));
    }
    if data.is_empty() {
        return Err(TransitionError::Empty);
    }
    if config.batch_size < 2 {
        return Err(TransitionError::Config(format!(
            "batch_size must be at least 2 (negatives come from the batch), got {}",
            config.batch_size
        )));
    }
    if data.obs_dim != model.input_dim() {
        return Err(TransitionError::Shape(format!(
            "transitions have observations of {} floats, the encoder expects {}",
            data.obs_dim,
            model.input_dim()
        )));
    }
    if data.num_actions != model.actions() {
        return Err(TransitionError::Shape(format!(
            "transitions come from {} actions, the transition model has {}",
            data.num_actions,
            model.actions()
        )));
    }
    if let Some(bad) = data
        .actions
        .iter()
        .find(|&&a| a < 0 || a as usize >= model.actions())
    {
        return Err(TransitionError::Shape(format!(
            "action {bad} is outside 0..{}",
            model.actions()
        )));
    }

    let mut model = model;
    let mut optim = AdamConfig::new().init();
    let mut rng = StdRng::seed_from_u64(xlvin_seeds::transe_minibatch_seed(config.seed));
    let mut order: Vec<usize> = (0..data.len()).collect();
    let batches_per_epoch = data.len().div_ceil(config.batch_size);
    let bar = if config.progress {
        ProgressBar::new((config.epochs * batches_per_epoch) as u64)
    } else {
        ProgressBar::hidden()
    };
    if let Ok(style) =
        ProgressStyle::with_template("TransE pretraining {bar:30} {pos}/{len} {msg} [{elapsed}]")
    {
        bar.set_style(style);
    }
    let mut report = PretrainReport {
        episodes: data.episodes,
        transitions: data.len(),
        epochs: config.epochs,
        updates: 0,
        epoch_losses: Vec::with_capacity(config.epochs),
    };
    for epoch in 0..config.epochs {
        order.shuffle(&mut rng);
        let (mut total, mut batches) = (0.0f64, 0usize);
        for rows in order.chunks(config.batch_size) {
            bar.inc(1);
            if rows.len() < 2 {
                continue; // a lone row has no negative
            }
            let (obs, actions, next) = data.batch(rows, device);
            let loss = model.transe_loss(obs, actions, next, Negatives::Roll(1));
            let value: f64 = loss.clone().into_scalar::<f32>() as f64;
            if !value.is_finite() {
                bar.finish_and_clear();
                return Err(TransitionError::NonFinite(value, epoch));
            }
            let grads = GradientsParams::from_grads(loss.backward(), &model);
            model = optim.step(config.learning_rate, model, grads);
            total += value;
            batches += 1;
            report.updates += 1;
        }
        let mean = if batches > 0 {
            total / batches as f64
        } else {
            f64::NAN
        };
        bar.set_message(format!("loss {mean:.4}"));
        report.epoch_losses.push(mean);
    }
    bar.finish_and_clear();
    Ok((model, report))
}

/// Collects `config.episodes` random-policy episodes from `env` and pretrains `model` on
/// them (see [`collect_random_transitions`] and [`pretrain`]).
pub fn pretrain_random_policy(
    model: LatentModel,
    env: &mut dyn Env,
    config: &PretrainConfig,
    device: &Device,
) -> Result<(LatentModel, PretrainReport), TransitionError> {
    let data = collect_random_transitions(
        env,
        config.episodes,
        config.max_steps_per_episode,
        config.seed,
    )?;
    pretrain(model, &data, config, device)
}
