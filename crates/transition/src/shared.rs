//! Shared pretraining of encoder + transition on random-policy episodes, as the authors
//! do: one pretrained model per environment, used by every seed of an experiment.
//!
//! The authors' code (`old_xlvin/TransE/cartpole_main.py` of `andreeadeac22/logml_xlvin`)
//! plays uniformly random actions for `num_episodes` episodes (50,000 on CartPole) and
//! records `(s, a, s')` only for steps whose `done` is false: under the old gym API that
//! `done` is `terminated or truncated` (the `TimeLimit` wrapper sets it at the step limit),
//! so the last step of *every* episode is dropped, whether the pole fell or the episode
//! was cut at 200 steps. [`collect_random_transitions_skipping_done`] does the same:
//! `transitions = env_steps - episodes`. The skipped steps still count as environment
//! data ([`SharedPretrainReport::env_steps`]).
//!
//! The model is then fitted with the TransE loss by [`crate::pretrain()`]: minibatches of
//! 128, Adam at 1e-3, one pass by default (the authors' single pass; their follow-up,
//! CNAP, uses 10 epochs on CartPole and 5 on Acrobot and MountainCar). Where the authors
//! use the batches in collection order, [`crate::pretrain()`] shuffles them (as CNAP
//! does) and takes its negatives from the next row of the shuffled minibatch.

use std::time::Instant;

use burn::prelude::*;
use xlvin_envs::Env;

use crate::error::TransitionError;
use crate::model::LatentModel;
use crate::pretrain::{PretrainConfig, Transitions, collect, pretrain};

/// The authors' number of random-policy pretraining episodes on `env_id` (CartPole-v0
/// 50,000, Acrobot-v1 4,000, MountainCar-v0 5,000; `old_xlvin` and CNAP's
/// `cnap/models/transe/arguments.py`); `None` for every other environment.
pub fn default_pretrain_episodes(env_id: &str) -> Option<usize> {
    match env_id {
        "CartPole-v0" => Some(50_000),
        "Acrobot-v1" => Some(4_000),
        "MountainCar-v0" => Some(5_000),
        _ => None,
    }
}

/// Runs a uniformly random policy for `episodes` whole episodes and records every
/// transition except the one that ends an episode (terminated or truncated), as the
/// authors do. Returns the transitions and the environment steps taken, the skipped ones
/// included.
///
/// Seeding as [`crate::collect_random_transitions`]: the first reset uses `seed`, later
/// resets continue the environment's stream, the actions come from a `StdRng` seeded with
/// `seed`.
pub fn collect_random_transitions_skipping_done(
    env: &mut dyn Env,
    episodes: usize,
    seed: u64,
) -> Result<(Transitions, usize), TransitionError> {
    collect(env, episodes, None, seed, true)
}

/// Hyper-parameters of [`pretrain_shared`]; defaults are the authors'.
#[derive(Config, Debug)]
pub struct SharedPretrainConfig {
    /// Random-policy episodes to collect.
    pub episodes: usize,
    /// Passes over the collected transitions.
    #[config(default = 1)]
    pub epochs: usize,
    /// Minibatch size.
    #[config(default = 128)]
    pub batch_size: usize,
    /// Adam learning rate.
    #[config(default = 1e-3)]
    pub learning_rate: f64,
    /// Seed of the pretraining (not a run's seed): the episodes use
    /// [`xlvin_seeds::transe_pretrain_seed`]`(seed)`, the minibatch order is derived from
    /// that.
    #[config(default = 0)]
    pub seed: u64,
    /// Show a progress bar on stderr.
    #[config(default = true)]
    pub progress: bool,
}

/// What a [`pretrain_shared`] run did.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SharedPretrainReport {
    /// Environment id.
    pub env: String,
    /// Episodes collected.
    pub episodes: usize,
    /// Transitions trained on (`env_steps` minus the episode-ending steps).
    pub transitions: usize,
    /// Environment steps taken, skipped ones included (the environment data spent).
    pub env_steps: usize,
    /// Epochs run.
    pub epochs: usize,
    /// Optimizer steps taken.
    pub updates: usize,
    /// Mean minibatch TransE loss of the first epoch.
    pub first_loss: f64,
    /// Mean minibatch TransE loss of the last epoch.
    pub final_loss: f64,
    /// Mean minibatch loss of each epoch.
    pub epoch_losses: Vec<f64>,
    /// Seconds of collection and training.
    pub wall_s: f64,
}

/// Collects `config.episodes` random-policy episodes on `env` (episode-ending steps
/// skipped, see [`collect_random_transitions_skipping_done`]) and fits `model` (built on
/// the autodiff `device`) to them with the TransE loss.
pub fn pretrain_shared(
    model: LatentModel,
    env: &mut dyn Env,
    config: &SharedPretrainConfig,
    device: &Device,
) -> Result<(LatentModel, SharedPretrainReport), TransitionError> {
    if config.episodes == 0 {
        return Err(TransitionError::Config(
            "episodes = 0 must be at least 1".into(),
        ));
    }
    if config.epochs == 0 {
        return Err(TransitionError::Config(
            "epochs = 0 must be at least 1".into(),
        ));
    }
    let start = Instant::now();
    let seed = xlvin_seeds::transe_pretrain_seed(config.seed);
    let (data, env_steps) = collect_random_transitions_skipping_done(env, config.episodes, seed)?;
    let fit = PretrainConfig::new()
        .with_episodes(config.episodes)
        .with_epochs(config.epochs)
        .with_batch_size(config.batch_size)
        .with_learning_rate(config.learning_rate)
        .with_seed(seed)
        .with_progress(config.progress);
    let (model, report) = pretrain(model, &data, &fit, device)?;
    let first_loss = report.epoch_losses.first().copied().unwrap_or(f64::NAN);
    let final_loss = report.final_loss().unwrap_or(f64::NAN);
    Ok((
        model,
        SharedPretrainReport {
            env: env.id().to_string(),
            episodes: config.episodes,
            transitions: data.len(),
            env_steps,
            epochs: report.epochs,
            updates: report.updates,
            first_loss,
            final_loss,
            epoch_losses: report.epoch_losses,
            wall_s: start.elapsed().as_secs_f64(),
        },
    ))
}

#[cfg(test)]
mod tests {
    use xlvin_envs::{Action, EnvError, Space, Step};

    use super::*;
    use crate::model::LatentModelConfig;

    /// Episode `e` lasts `e % 3 + 2` steps; even episodes end by termination, odd ones by
    /// truncation. The observation is `[episode, step]`.
    struct Counter {
        episode: usize,
        step: usize,
        started: bool,
        obs: [f32; 2],
        actions: Space,
        observations: Space,
    }

    impl Counter {
        fn new() -> Self {
            Self {
                episode: 0,
                step: 0,
                started: false,
                obs: [0.0; 2],
                actions: Space::Discrete { n: 3 },
                observations: Space::uniform_box(0.0, 100.0, 2),
            }
        }
        fn length(episode: usize) -> usize {
            episode % 3 + 2
        }
    }

    impl Env for Counter {
        fn id(&self) -> &str {
            "Counter-v0"
        }
        fn action_space(&self) -> &Space {
            &self.actions
        }
        fn observation_space(&self) -> &Space {
            &self.observations
        }
        fn reset(&mut self, _seed: Option<u64>) -> Result<&[f32], EnvError> {
            if self.started {
                self.episode += 1;
            }
            self.started = true;
            self.step = 0;
            self.obs = [self.episode as f32, 0.0];
            Ok(&self.obs)
        }
        fn step(&mut self, _action: Action<'_>) -> Result<Step<'_>, EnvError> {
            self.step += 1;
            self.obs = [self.episode as f32, self.step as f32];
            let end = self.step == Self::length(self.episode);
            Ok(Step {
                observation: &self.obs,
                reward: 1.0,
                terminated: end && self.episode.is_multiple_of(2),
                truncated: end && !self.episode.is_multiple_of(2),
            })
        }
    }

    #[test]
    fn the_last_step_of_every_episode_is_skipped_whether_terminated_or_truncated() {
        // Lengths 2, 3, 4, 2, 3: 14 steps, 5 of them end an episode.
        let (data, env_steps) =
            collect_random_transitions_skipping_done(&mut Counter::new(), 5, 7).unwrap();
        assert_eq!(env_steps, 14);
        assert_eq!(data.len(), 9);
        assert_eq!(data.episodes, 5);
        // Every kept next observation is an inner step: step < episode length.
        for r in 0..data.len() {
            let (episode, step) = (data.next_obs[2 * r] as usize, data.next_obs[2 * r + 1]);
            assert!((step as usize) < Counter::length(episode), "row {r}");
            assert_eq!(data.obs[2 * r + 1] + 1.0, step, "row {r}: s' follows s");
        }
        // Without skipping, the same loop keeps all 14.
        let all = crate::collect_random_transitions(&mut Counter::new(), 5, None, 7).unwrap();
        assert_eq!(all.len(), 14);
        assert_eq!(all.actions[..2], data.actions[..2], "same action stream");
    }

    #[test]
    fn cartpole_keeps_all_but_one_step_per_episode_and_the_loss_falls() {
        let device = Device::flex().autodiff();
        let mut env = xlvin_envs::make("CartPole-v0").unwrap();
        let model = LatentModelConfig::mlp(4, 2, 16, 8).init(&device);
        let config = SharedPretrainConfig::new(30)
            .with_epochs(3)
            .with_progress(false);
        let (_, report) = pretrain_shared(model, env.as_mut(), &config, &device).unwrap();
        assert_eq!(report.env, "CartPole-v0");
        assert_eq!(report.episodes, 30);
        assert_eq!(report.transitions, report.env_steps - 30);
        assert_eq!(report.epoch_losses.len(), 3);
        assert_eq!(report.updates, 3 * report.transitions.div_ceil(128));
        assert!(
            report.final_loss < report.first_loss,
            "{:?}",
            report.epoch_losses
        );
        // The same seed gives the same run.
        let again = pretrain_shared(
            LatentModelConfig::mlp(4, 2, 16, 8).init(&device),
            env.as_mut(),
            &config,
            &device,
        )
        .unwrap()
        .1;
        assert_eq!(again.epoch_losses, report.epoch_losses);
    }

    #[test]
    fn zero_episodes_or_epochs_are_configuration_errors() {
        let device = Device::flex().autodiff();
        let model = || LatentModelConfig::mlp(2, 3, 4, 4).init(&device);
        let err = pretrain_shared(
            model(),
            &mut Counter::new(),
            &SharedPretrainConfig::new(0),
            &device,
        )
        .unwrap_err();
        assert!(
            err.to_string().contains("episodes = 0 must be at least 1"),
            "{err}"
        );
        let err = pretrain_shared(
            model(),
            &mut Counter::new(),
            &SharedPretrainConfig::new(3).with_epochs(0),
            &device,
        )
        .unwrap_err();
        assert!(
            err.to_string().contains("epochs = 0 must be at least 1"),
            "{err}"
        );
    }

    #[test]
    fn the_authors_episode_counts_are_the_defaults() {
        assert_eq!(default_pretrain_episodes("CartPole-v0"), Some(50_000));
        assert_eq!(default_pretrain_episodes("Acrobot-v1"), Some(4_000));
        assert_eq!(default_pretrain_episodes("MountainCar-v0"), Some(5_000));
        assert_eq!(default_pretrain_episodes("CartPole-v1"), None);
    }
}
