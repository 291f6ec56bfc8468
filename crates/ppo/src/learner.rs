//! The PPO loop: collect a rollout, estimate advantages, update; with checkpoints.
//!
//! Read [`Learner::iterate_with`] top to bottom: it is CleanRL's `ppo.py` main loop, with
//! the episode and auto-reset regimes beside the step regime, and a per-update hook (the
//! trainer evaluates the policy after every update with it).
//!
//! Randomness: every iteration draws actions and minibatch orders from its own generator,
//! seeded from `(run seed, iteration)` ([`xlvin_seeds::iteration_seed`]), and environments
//! are reset with seeds from [`xlvin_seeds::train_env_seed`] (after a resume, the step
//! regime's lanes from [`xlvin_seeds::resumed_lane_seed`]); a run is therefore a
//! deterministic function of its seed and configuration on a given backend, and a resumed
//! episode- or auto-reset-regime run is identical to an uninterrupted one. The per-update
//! hook sees the model and the update's statistics, never the training generator.

use std::path::Path;
use std::time::Instant;

use burn::tensor::activation::log_softmax;
use burn::tensor::{Device, Tensor, TensorData, Transaction};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use xlvin_envs::Env;
use xlvin_seeds::train_env_seed;

use crate::config::{PpoConfig, Regime};
use crate::error::PpoError;
use crate::gae::{
    AdvantageInputs, absorbing_mask, compute_advantages, explained_variance, normalize_once,
};
use crate::optim::Adam;
use crate::policy::ActorCritic;
use crate::rollout::{
    EnvPool, EpisodeStats, HostBatch, LaneStep, RolloutBuffer, sample_categorical,
};
use crate::update::{PpoUpdater, UpdateStats};

/// The generator of iteration `iteration` of run `seed` ([`xlvin_seeds::iteration_seed`]).
pub fn iteration_rng(seed: u64, iteration: usize) -> StdRng {
    StdRng::seed_from_u64(xlvin_seeds::iteration_seed(seed, iteration))
}

/// What one iteration (rollout plus its updates) did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IterationReport {
    /// 0-based iteration index.
    pub iteration: usize,
    /// Environment steps so far (all iterations).
    pub env_steps: u64,
    /// Steps collected in this rollout.
    pub rollout_steps: usize,
    /// Episodes that finished during this rollout.
    pub episodes: Vec<EpisodeStats>,
    /// The updates that followed.
    pub updates: Vec<UpdateStats>,
    /// Seconds spent collecting.
    pub collect_s: f64,
    /// Seconds spent updating.
    pub update_s: f64,
    /// Training seconds so far (all iterations, across resumes).
    pub elapsed_s: f64,
    /// `env_steps / elapsed_s`.
    pub steps_per_s: f64,
}

/// Counters saved in a checkpoint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LearnerProgress {
    /// Iterations completed.
    pub iteration: usize,
    /// Updates completed.
    pub updates: usize,
    /// Environment steps taken.
    pub env_steps: u64,
    /// Episodes finished.
    pub episodes: u64,
    /// Training seconds.
    pub elapsed_s: f64,
    /// The run seed.
    pub seed: u64,
}

/// File names inside a checkpoint directory.
pub const CHECKPOINT_MODEL: &str = "model.bpk";
/// Optimizer moments.
pub const CHECKPOINT_OPTIM: &str = "optim.json";
/// [`LearnerProgress`].
pub const CHECKPOINT_STATE: &str = "state.json";

/// PPO training state for a policy `M`.
#[derive(Debug)]
pub struct Learner<M: ActorCritic> {
    config: PpoConfig,
    model: M,
    updater: PpoUpdater,
    device: Device,
    pool: EnvPool,
    buffer: RolloutBuffer,
    host: HostBatch,
    progress: LearnerProgress,
    /// The step regime's lanes hold running episodes (false at start and after a resume).
    lanes_live: bool,
    /// Scratch: current observations as the next forward's input.
    scratch_obs: Vec<f32>,
    /// The step regime steps its lanes in parallel ([`Learner::set_parallel_lanes`]).
    parallel_lanes: bool,
    /// Scratch: the actions of one time step, per lane.
    scratch_actions: Vec<usize>,
}

impl<M: ActorCritic> Learner<M> {
    /// Sets up PPO for `model` (on an autodiff `device`) with one environment per lane
    /// (`config.regime.lanes()` of them).
    pub fn new(
        model: M,
        envs: Vec<Box<dyn Env + Send>>,
        config: PpoConfig,
        seed: u64,
        device: &Device,
    ) -> Result<Self, PpoError> {
        config.validate()?;
        let lanes = config.regime.lanes();
        if envs.len() != lanes {
            return Err(PpoError::Config(format!(
                "the regime needs {lanes} environments, got {}",
                envs.len()
            )));
        }
        if !device.is_autodiff() {
            return Err(PpoError::Config(
                "PPO trains on an autodiff device: pass `device.autodiff()`".into(),
            ));
        }
        let pool = EnvPool::new(envs)?;
        let steps = match config.regime {
            Regime::Steps { num_steps, .. } => num_steps,
            Regime::Episodes {
                episodes_per_rollout,
                ..
            } => {
                let max = pool.max_episode_steps().ok_or_else(|| {
                    PpoError::Config(format!(
                        "the episode regime needs a step limit, and {} has none",
                        pool.env_id()
                    ))
                })?;
                (episodes_per_rollout - lanes + 1) * max
            }
            Regime::AutoReset { min_episodes, .. } => {
                let max = pool.max_episode_steps().ok_or_else(|| {
                    PpoError::Config(format!(
                        "the auto-reset regime needs a step limit, and {} has none",
                        pool.env_id()
                    ))
                })?;
                // Every lane ends an episode at least every `max` steps, so the quota is
                // met within `min_episodes * max` time steps.
                min_episodes * max
            }
        };
        let buffer = RolloutBuffer::new(steps, lanes, pool.obs_dim());
        Ok(Self {
            scratch_obs: Vec::with_capacity(lanes * pool.obs_dim()),
            updater: PpoUpdater::new(config.clone()),
            config,
            model,
            device: device.clone(),
            pool,
            buffer,
            host: HostBatch::default(),
            progress: LearnerProgress {
                iteration: 0,
                updates: 0,
                env_steps: 0,
                episodes: 0,
                elapsed_s: 0.0,
                seed,
            },
            lanes_live: false,
            parallel_lanes: false,
            scratch_actions: Vec::with_capacity(lanes),
        })
    }

    /// Steps the step regime's lanes in parallel on `xlvin_kernels`' worker threads
    /// (`xlvin_kernels::threads::set_threads`) instead of one after another. The run's
    /// numbers are the same either way (the lanes' environments are independent and the
    /// actions are drawn before the lanes step, in lane order, as before); only the time
    /// changes: worth it where a step is expensive (an Atari emulator), not for CartPole.
    pub fn set_parallel_lanes(&mut self, parallel: bool) {
        self.parallel_lanes = parallel;
    }

    /// The configuration.
    pub fn config(&self) -> &PpoConfig {
        &self.config
    }

    /// The policy being trained.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Gives the trained policy back.
    pub fn into_model(self) -> M {
        self.model
    }

    /// Counters.
    pub fn progress(&self) -> LearnerProgress {
        self.progress
    }

    /// Number of iterations of the whole run.
    pub fn total_iterations(&self) -> usize {
        self.config.regime.iterations()
    }

    /// All iterations done.
    pub fn is_finished(&self) -> bool {
        self.progress.iteration >= self.total_iterations()
    }

    /// The storage of the last rollout (advantages and returns filled in).
    pub fn last_rollout(&self) -> &RolloutBuffer {
        &self.buffer
    }

    /// The device the policy trains on.
    pub fn device(&self) -> &Device {
        &self.device
    }

    /// One iteration: a rollout with the current policy, advantage estimation, then the
    /// regime's updates ([`Learner::iterate_with`] without a hook).
    pub fn iterate(&mut self) -> Result<IterationReport, PpoError> {
        self.iterate_with(|_, _| Ok::<(), PpoError>(()))
    }

    /// One iteration, calling `after_update` after every update with the just-updated
    /// (autodiff) model and that update's statistics (`stats.update` the global 0-based
    /// update index, `stats.iteration` and `stats.explained_variance` filled in), e.g. to
    /// evaluate the policy after every update. The hook's time is not counted in
    /// `update_s` or `elapsed_s`, and it has no access to the training generator, so the
    /// run does not depend on it. An error from the hook ends the iteration at once: the
    /// updates made so far stay in the model and in [`LearnerProgress::updates`], the
    /// iteration is not counted.
    pub fn iterate_with<E: From<PpoError>>(
        &mut self,
        mut after_update: impl FnMut(&M, &UpdateStats) -> Result<(), E>,
    ) -> Result<IterationReport, E> {
        let iteration = self.progress.iteration;
        let mut rng = iteration_rng(self.progress.seed, iteration);
        let t0 = Instant::now();

        // 1. Collect with the current policy (no autodiff).
        let policy = self.model.valid();
        let episodes = self.collect_rollout(&policy, &mut rng)?;
        let rollout_steps = self.buffer.valid[..self.buffer.used_slots()]
            .iter()
            .filter(|&&v| v)
            .count();

        // 2. Bootstrap values of truncated episodes and rollout cuts, then advantages.
        self.estimate_advantages(&policy)?;
        let explained_var = explained_variance(&self.host.values, &self.host.returns);
        let collect_s = t0.elapsed().as_secs_f64();

        // 3. Updates on this rollout's data (the hook's time taken out).
        let t1 = Instant::now();
        let (updates, hook_s) =
            self.update_on_rollout(iteration, explained_var, &mut rng, &mut after_update)?;
        let update_s = (t1.elapsed().as_secs_f64() - hook_s).max(0.0);

        // 4. Bookkeeping.
        self.progress.iteration += 1;
        self.progress.env_steps += rollout_steps as u64;
        self.progress.episodes += episodes.len() as u64;
        self.progress.elapsed_s += collect_s + update_s;
        Ok(IterationReport {
            iteration,
            env_steps: self.progress.env_steps,
            rollout_steps,
            episodes,
            updates,
            collect_s,
            update_s,
            elapsed_s: self.progress.elapsed_s,
            steps_per_s: self.progress.env_steps as f64 / self.progress.elapsed_s.max(1e-9),
        })
    }

    /// Collects the regime's rollout with `policy` into the buffer; the episodes that
    /// finished during it.
    fn collect_rollout(
        &mut self,
        policy: &M,
        rng: &mut StdRng,
    ) -> Result<Vec<EpisodeStats>, PpoError> {
        let mut episodes = Vec::new();
        match self.config.regime {
            Regime::Steps { .. } => self.collect_steps(policy, rng, &mut episodes)?,
            Regime::Episodes {
                episodes_per_rollout,
                ..
            } => self.collect_episodes(policy, episodes_per_rollout, rng, &mut episodes)?,
            Regime::AutoReset { min_episodes, .. } => {
                self.collect_auto_reset(policy, min_episodes, rng, &mut episodes)?
            }
        }
        Ok(episodes)
    }

    /// The regime's updates on the rollout in the host batch (uploaded once, and again after
    /// each refresh of the old policy); `explained_variance` is the rollout's, reported with
    /// every update. Calls `after_update` after each update; returns the updates' statistics
    /// and the seconds spent in the hook. Without `refresh_before_update`, nothing here
    /// touches `pi_old`, `V_old` or the advantages: every update trains on the batch as
    /// collected.
    fn update_on_rollout<E: From<PpoError>>(
        &mut self,
        iteration: usize,
        explained_variance: f64,
        rng: &mut StdRng,
        after_update: &mut impl FnMut(&M, &UpdateStats) -> Result<(), E>,
    ) -> Result<(Vec<UpdateStats>, f64), E> {
        let inner = self.device.clone().without_autodiff();
        let mut batch = self.host.upload(&inner);
        let mut updates = Vec::with_capacity(self.config.regime.updates_per_iteration());
        let mut hook_s = 0.0;
        for u in 0..self.config.regime.updates_per_iteration() {
            if u > 0 && self.config.refresh_before_update {
                let current = self.model.valid();
                self.refresh_old_policy(&current)?;
                self.estimate_advantages(&current)?;
                batch = self.host.upload(&inner);
            }
            let lr = self.config.learning_rate_at(self.progress.updates);
            let model = self.model.clone();
            let (model, mut stats) =
                self.updater
                    .update(model, &batch, lr, self.progress.updates, rng)?;
            self.model = model;
            stats.iteration = iteration;
            stats.explained_variance = explained_variance;
            self.progress.updates += 1;
            let t_hook = Instant::now();
            let hooked = after_update(&self.model, &stats);
            hook_s += t_hook.elapsed().as_secs_f64();
            hooked?;
            updates.push(stats);
        }
        Ok((updates, hook_s))
    }

    /// Bootstraps the values of truncated episodes (unless `bootstrap_truncation` is off)
    /// and rollout cuts, estimates advantages and returns, normalises the advantages once
    /// over the batch when `normalize_advantages_once` is set, and copies the rollout into
    /// the host batch.
    fn estimate_advantages(&mut self, policy: &M) -> Result<(), PpoError> {
        self.bootstrap_values(policy)?;
        let n = self.buffer.used_slots();
        // Without truncation bootstrapping, a time limit is absorbing like a termination.
        let absorbing = (!self.config.bootstrap_truncation).then(|| {
            absorbing_mask(
                &self.buffer.terminated[..n],
                &self.buffer.truncated[..n],
                false,
            )
        });
        let inputs = AdvantageInputs {
            rewards: &self.buffer.rewards[..n],
            values: &self.buffer.values[..n],
            next_values: &self.buffer.next_values[..n],
            terminated: absorbing.as_deref().unwrap_or(&self.buffer.terminated[..n]),
            ends: &self.buffer.ends[..n],
            valid: Some(&self.buffer.valid[..n]),
            lanes: self.buffer.lanes,
        };
        compute_advantages(
            self.config.advantage,
            self.config.gamma,
            self.config.gae_lambda,
            &inputs,
            &mut self.buffer.advantages[..n],
            &mut self.buffer.returns[..n],
        )?;
        if self.config.normalize_advantages_once {
            normalize_once(
                &mut self.buffer.advantages[..n],
                Some(&self.buffer.valid[..n]),
            );
        }
        self.host.fill_from(&self.buffer);
        Ok(())
    }

    /// Recomputes `log pi_old(a_t | s_t)` and `V_old(s_t)` of every stored transition with
    /// `policy` (see [`PpoConfig::refresh_before_update`]).
    fn refresh_old_policy(&mut self, policy: &M) -> Result<(), PpoError> {
        const CHUNK: usize = 4096;
        let d = self.buffer.obs_dim;
        let n = self.buffer.used_slots();
        let rows: Vec<usize> = (0..n).filter(|&i| self.buffer.valid[i]).collect();
        let a_n = self.pool.num_actions();
        for chunk in rows.chunks(CHUNK) {
            self.scratch_obs.clear();
            for &i in chunk {
                self.scratch_obs
                    .extend_from_slice(&self.buffer.obs[i * d..(i + 1) * d]);
            }
            let (log_probs, values) = self.act(policy, chunk.len())?;
            for (j, &i) in chunk.iter().enumerate() {
                self.buffer.log_probs[i] = log_probs[j * a_n + self.buffer.actions[i]];
                self.buffer.values[i] = values[j];
            }
        }
        Ok(())
    }

    /// Log-probabilities `[lanes * actions]` and values `[lanes]` of the current observations.
    fn act(&mut self, policy: &M, rows: usize) -> Result<(Vec<f32>, Vec<f32>), PpoError> {
        let d = self.pool.obs_dim();
        let device = self.device.clone().without_autodiff();
        let obs = Tensor::<2>::from_data(
            TensorData::new(self.scratch_obs.clone(), [rows, d]),
            &device,
        ); // [rows, obs_dim]
        let out = policy.forward(obs);
        let log_probs = log_softmax(out.logits, 1); // [rows, actions]
        let data = Transaction::default()
            .register(log_probs)
            .register(out.value)
            .try_execute()
            .map_err(PpoError::readback(
                "the acting log-probabilities and values",
            ))?;
        let read = |d: &TensorData, what: &'static str| {
            d.try_to_vec::<f32>().map_err(PpoError::readback(what))
        };
        Ok((
            read(&data[0], "the acting log-probabilities")?,
            read(&data[1], "the acting values")?,
        ))
    }

    /// The step regime: `num_steps` steps in every lane; finished episodes reset at once.
    fn collect_steps(
        &mut self,
        policy: &M,
        rng: &mut StdRng,
        episodes: &mut Vec<EpisodeStats>,
    ) -> Result<(), PpoError> {
        let lanes = self.buffer.lanes;
        let a_n = self.pool.num_actions();
        if !self.lanes_live {
            // Gymnasium's VecEnv seeds lane i with seed + i; after a resume, fresh seeds.
            let (seed, iteration) = (self.progress.seed, self.progress.iteration);
            for lane in 0..lanes {
                let lane_seed = if iteration == 0 {
                    train_env_seed(seed, lane as u64)
                } else {
                    xlvin_seeds::resumed_lane_seed(seed, iteration, lanes, lane)
                };
                self.pool.reset(lane, Some(lane_seed))?;
            }
            self.lanes_live = true;
        }
        self.buffer.clear();
        let steps = self.buffer.steps;
        for t in 0..steps {
            self.scratch_obs.clear();
            self.scratch_obs.extend_from_slice(self.pool.observations());
            let (log_probs, values) = self.act(policy, lanes)?;
            if self.parallel_lanes {
                let lane_steps = self.step_lanes_in_parallel(t, &log_probs, &values, rng)?;
                for (lane, s) in lane_steps.into_iter().enumerate() {
                    self.end_lane_step(t, lane, s, episodes)?;
                }
            } else {
                for lane in 0..lanes {
                    let i = t * lanes + lane;
                    let lp = &log_probs[lane * a_n..(lane + 1) * a_n];
                    let s = self.record_step(i, lane, lp, values[lane], rng.random::<f64>())?;
                    self.end_lane_step(t, lane, s, episodes)?;
                }
            }
        }
        self.buffer.used_steps = steps;
        Ok(())
    }

    /// After lane `lane`'s step at time `t` of the step regime: the rollout's last step cuts
    /// its trajectory, and a finished episode is counted and its lane reset.
    fn end_lane_step(
        &mut self,
        t: usize,
        lane: usize,
        s: LaneStep,
        episodes: &mut Vec<EpisodeStats>,
    ) -> Result<(), PpoError> {
        self.buffer.ends[t * self.buffer.lanes + lane] |= t + 1 == self.buffer.steps;
        if let Some(ep) = s.episode {
            episodes.push(ep);
            self.pool.reset(lane, None)?;
        }
        Ok(())
    }

    /// Samples lane `lane`'s action from its log-probabilities `lp` (with the uniform draw
    /// `u`), steps it, and records the transition in slot `i` (`ends` marks the episode's
    /// end; the caller adds rollout cuts).
    fn record_step(
        &mut self,
        i: usize,
        lane: usize,
        lp: &[f32],
        value: f32,
        u: f64,
    ) -> Result<LaneStep, PpoError> {
        let d = self.buffer.obs_dim;
        let a = sample_categorical(lp, u);
        self.buffer.obs[i * d..(i + 1) * d].copy_from_slice(self.pool.observation(lane));
        let s = self
            .pool
            .step(lane, a, &mut self.buffer.next_obs[i * d..(i + 1) * d])?;
        self.record_outcome(i, a, lp[a], value, &s);
        Ok(s)
    }

    /// Records in slot `i` (whose observations are stored) the action `a` taken, its
    /// log-probability, the value and the step's outcome `s`.
    fn record_outcome(&mut self, i: usize, a: usize, log_prob: f32, value: f32, s: &LaneStep) {
        self.buffer.actions[i] = a;
        self.buffer.log_probs[i] = log_prob;
        self.buffer.values[i] = value;
        self.buffer.rewards[i] = s.reward as f32;
        self.buffer.terminated[i] = s.terminated;
        self.buffer.truncated[i] = s.truncated;
        self.buffer.ends[i] = s.terminated || s.truncated;
        self.buffer.valid[i] = true;
    }

    /// Time step `t` of the step regime with every lane stepped at once
    /// ([`EnvPool::step_all`]): the actions drawn first, in lane order, then the lanes
    /// stepped, then each transition recorded as [`Learner::record_step`] records it.
    fn step_lanes_in_parallel(
        &mut self,
        t: usize,
        log_probs: &[f32],
        values: &[f32],
        rng: &mut StdRng,
    ) -> Result<Vec<LaneStep>, PpoError> {
        let (lanes, d, a_n) = (
            self.buffer.lanes,
            self.buffer.obs_dim,
            self.pool.num_actions(),
        );
        let rows = t * lanes * d..(t + 1) * lanes * d;
        self.scratch_actions.clear();
        for lane in 0..lanes {
            let lp = &log_probs[lane * a_n..(lane + 1) * a_n];
            self.scratch_actions
                .push(sample_categorical(lp, rng.random::<f64>()));
        }
        self.buffer.obs[rows.clone()].copy_from_slice(self.pool.observations());
        let steps = self
            .pool
            .step_all(&self.scratch_actions, &mut self.buffer.next_obs[rows])?;
        for (lane, s) in steps.iter().enumerate() {
            let (i, a) = (t * lanes + lane, self.scratch_actions[lane]);
            self.record_outcome(i, a, log_probs[lane * a_n + a], values[lane], s);
        }
        Ok(steps)
    }

    /// The episode regime: exactly `quota` whole episodes, each reset with its own seed.
    fn collect_episodes(
        &mut self,
        policy: &M,
        quota: usize,
        rng: &mut StdRng,
        episodes: &mut Vec<EpisodeStats>,
    ) -> Result<(), PpoError> {
        let lanes = self.buffer.lanes;
        let a_n = self.pool.num_actions();
        let first_episode = (self.progress.iteration * quota) as u64;
        let mut started = 0usize;
        let mut active = vec![false; lanes];
        for (lane, on) in active.iter_mut().enumerate() {
            if started < quota {
                self.pool.reset(
                    lane,
                    Some(train_env_seed(
                        self.progress.seed,
                        first_episode + started as u64,
                    )),
                )?;
                started += 1;
                *on = true;
            }
        }
        self.buffer.clear();
        let mut t = 0;
        let mut rows = Vec::with_capacity(lanes);
        while active.iter().any(|&a| a) {
            if t >= self.buffer.steps {
                return Err(PpoError::Shape(format!(
                    "episodes outgrew the rollout buffer of {} steps per lane",
                    self.buffer.steps
                )));
            }
            self.scratch_obs.clear();
            rows.clear();
            for (lane, &on) in active.iter().enumerate() {
                if on {
                    self.scratch_obs
                        .extend_from_slice(self.pool.observation(lane));
                    rows.push(lane);
                }
            }
            let (log_probs, values) = self.act(policy, rows.len())?;
            for (r, &lane) in rows.iter().enumerate() {
                let i = t * lanes + lane;
                let lp = &log_probs[r * a_n..(r + 1) * a_n];
                let s = self.record_step(i, lane, lp, values[r], rng.random::<f64>())?;
                if let Some(ep) = s.episode {
                    episodes.push(ep);
                    if started < quota {
                        let k = first_episode + started as u64;
                        self.pool
                            .reset(lane, Some(train_env_seed(self.progress.seed, k)))?;
                        started += 1;
                    } else {
                        active[lane] = false;
                    }
                }
            }
            t += 1;
        }
        self.buffer.used_steps = t;
        Ok(())
    }

    /// The auto-reset regime: all lanes step in lock-step, a lane resets as soon as its
    /// episode ends (the first reset of lane `i` in rollout `r` with
    /// `train_env_seed(seed, r * lanes + i)`, later ones with `None`, continuing the
    /// environment's generator), and the rollout stops after the first time step at which
    /// `min_episodes` episodes have ended in it; that step cuts every lane.
    fn collect_auto_reset(
        &mut self,
        policy: &M,
        min_episodes: usize,
        rng: &mut StdRng,
        episodes: &mut Vec<EpisodeStats>,
    ) -> Result<(), PpoError> {
        let lanes = self.buffer.lanes;
        let a_n = self.pool.num_actions();
        let first = (self.progress.iteration * lanes) as u64;
        for lane in 0..lanes {
            let lane_seed = train_env_seed(self.progress.seed, first + lane as u64);
            self.pool.reset(lane, Some(lane_seed))?;
        }
        self.buffer.clear();
        let mut t = 0;
        while episodes.len() < min_episodes {
            if t >= self.buffer.steps {
                return Err(PpoError::Shape(format!(
                    "the auto-reset rollout outgrew its buffer of {} steps per lane",
                    self.buffer.steps
                )));
            }
            self.scratch_obs.clear();
            self.scratch_obs.extend_from_slice(self.pool.observations());
            let (log_probs, values) = self.act(policy, lanes)?;
            for lane in 0..lanes {
                let i = t * lanes + lane;
                let lp = &log_probs[lane * a_n..(lane + 1) * a_n];
                let s = self.record_step(i, lane, lp, values[lane], rng.random::<f64>())?;
                if let Some(ep) = s.episode {
                    episodes.push(ep);
                    self.pool.reset(lane, None)?;
                }
            }
            t += 1;
        }
        // The last time step cuts the episodes still running (and is an end anyway for
        // the lanes that just finished one).
        for lane in 0..lanes {
            self.buffer.ends[(t - 1) * lanes + lane] = true;
        }
        self.buffer.used_steps = t;
        Ok(())
    }

    /// Fills `next_values`: `V(s_{t+1})` is `values` of the lane's next slot where the
    /// trajectory continues, a forward pass on the final observation where it was cut
    /// without terminating (truncation or rollout end), and 0 where it terminated (or was
    /// truncated, when `bootstrap_truncation` is off).
    fn bootstrap_values(&mut self, policy: &M) -> Result<(), PpoError> {
        let lanes = self.buffer.lanes;
        let d = self.buffer.obs_dim;
        let n = self.buffer.used_slots();
        let mut cut = Vec::new();
        self.scratch_obs.clear();
        for i in 0..n {
            if !self.buffer.valid[i] {
                continue;
            }
            if !self.buffer.ends[i] {
                self.buffer.next_values[i] = self.buffer.values[i + lanes];
            } else if self.buffer.terminated[i]
                || (!self.config.bootstrap_truncation && self.buffer.truncated[i])
            {
                self.buffer.next_values[i] = 0.0;
            } else {
                cut.push(i);
                self.scratch_obs
                    .extend_from_slice(&self.buffer.next_obs[i * d..(i + 1) * d]);
            }
        }
        if cut.is_empty() {
            return Ok(());
        }
        let device = self.device.clone().without_autodiff();
        let obs = Tensor::<2>::from_data(
            TensorData::new(self.scratch_obs.clone(), [cut.len(), d]),
            &device,
        ); // [cuts, obs_dim]
        let values = policy
            .forward(obs)
            .value
            .try_into_vec_as::<f32>()
            .map_err(PpoError::readback("the bootstrap values"))?;
        for (&i, v) in cut.iter().zip(values) {
            self.buffer.next_values[i] = v;
        }
        Ok(())
    }

    /// Writes the model (burnpack), the optimizer moments and the counters into `dir`.
    pub fn save_checkpoint(&self, dir: &Path) -> Result<(), PpoError> {
        std::fs::create_dir_all(dir).map_err(PpoError::checkpoint_file("creating", dir))?;
        let model_path = dir.join(CHECKPOINT_MODEL);
        self.model
            .clone()
            .save_file(&model_path)
            .map_err(PpoError::checkpoint_file("writing", &model_path))?;
        self.updater.optimizer().save(&dir.join(CHECKPOINT_OPTIM))?;
        let state_path = dir.join(CHECKPOINT_STATE);
        let text = serde_json::to_string_pretty(&self.progress)
            .map_err(PpoError::checkpoint_file("serialising", &state_path))?;
        std::fs::write(&state_path, text).map_err(PpoError::checkpoint_file("writing", &state_path))
    }

    /// Restores a checkpoint written by [`Learner::save_checkpoint`]: weights, optimizer
    /// moments and counters. Running episodes are not saved; the step regime starts fresh
    /// episodes (with fresh seeds) after a resume.
    pub fn load_checkpoint(&mut self, dir: &Path) -> Result<(), PpoError> {
        let state_path = dir.join(CHECKPOINT_STATE);
        let text = std::fs::read_to_string(&state_path)
            .map_err(PpoError::checkpoint_file("reading", &state_path))?;
        let progress: LearnerProgress = serde_json::from_str(&text)
            .map_err(PpoError::checkpoint_file("parsing", &state_path))?;
        if progress.seed != self.progress.seed {
            return Err(PpoError::Checkpoint {
                path: state_path.display().to_string(),
                message: format!(
                    "checkpoint of seed {} cannot resume a run of seed {}",
                    progress.seed, self.progress.seed
                ),
            });
        }
        let model_path = dir.join(CHECKPOINT_MODEL);
        let model = self
            .model
            .clone()
            .try_load_file(&model_path)
            .map_err(PpoError::checkpoint_file("loading", &model_path))?;
        let optim = Adam::load(&dir.join(CHECKPOINT_OPTIM), &self.device)?;
        self.model = model;
        self.updater.set_optimizer(optim);
        self.progress = progress;
        self.lanes_live = false;
        Ok(())
    }
}
