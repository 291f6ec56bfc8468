//! Environments stepped in lock-step, and the preallocated rollout storage.
//!
//! [`EnvPool`] holds one environment per lane and the current observation of each; it
//! never resets on its own: the collector decides whether a finished lane continues
//! (the step regime resets it at once, the episode regime starts another episode only while
//! the episode quota lasts). [`RolloutBuffer`] is allocated once, `steps x lanes` slots
//! time-major, and keeps `terminated` and `truncated` apart; `next_obs` is the true next
//! observation of each step (the final observation when an episode ended).

use burn::tensor::{Device, Int, Tensor, TensorData};
use serde::{Deserialize, Serialize};
use xlvin_envs::{Action, Env};

use crate::error::PpoError;

/// Return and length of one finished episode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpisodeStats {
    /// Undiscounted sum of rewards.
    pub r#return: f64,
    /// Number of steps.
    pub length: usize,
    /// Whether it ended by termination (else truncation).
    pub terminated: bool,
}

/// What one lane's step produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneStep {
    /// The reward.
    pub reward: f64,
    /// Reached an absorbing state.
    pub terminated: bool,
    /// Cut short (time limit).
    pub truncated: bool,
    /// The finished episode, when the step ended one.
    pub episode: Option<EpisodeStats>,
}

/// Environments of identical spaces, one per lane, with their current observations.
pub struct EnvPool {
    envs: Vec<Box<dyn Env + Send>>,
    obs_dim: usize,
    num_actions: usize,
    obs: Vec<f32>,
    ep_return: Vec<f64>,
    ep_len: Vec<usize>,
}

impl std::fmt::Debug for EnvPool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EnvPool")
            .field("env", &self.envs.first().map(|e| e.id().to_string()))
            .field("lanes", &self.envs.len())
            .field("obs_dim", &self.obs_dim)
            .field("num_actions", &self.num_actions)
            .finish()
    }
}

impl EnvPool {
    /// Takes the environments; they must share a discrete action space and an observation
    /// space.
    pub fn new(envs: Vec<Box<dyn Env + Send>>) -> Result<Self, PpoError> {
        let first = envs.first().ok_or_else(|| {
            PpoError::Config("an environment pool needs at least one environment".into())
        })?;
        let num_actions = first.action_space().discrete_n().ok_or_else(|| {
            PpoError::Unsupported(format!(
                "{} has a continuous action space; PPO here handles discrete actions only",
                first.id()
            ))
        })?;
        let obs_dim = first.observation_space().flat_dim();
        for e in &envs {
            if e.action_space() != first.action_space()
                || e.observation_space() != first.observation_space()
            {
                return Err(PpoError::Config(format!(
                    "environments {} and {} have different spaces",
                    first.id(),
                    e.id()
                )));
            }
        }
        let n = envs.len();
        Ok(Self {
            envs,
            obs_dim,
            num_actions,
            obs: vec![0.0; n * obs_dim],
            ep_return: vec![0.0; n],
            ep_len: vec![0; n],
        })
    }

    /// Number of lanes.
    pub fn lanes(&self) -> usize {
        self.envs.len()
    }

    /// Length of a flat observation.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// Number of discrete actions.
    pub fn num_actions(&self) -> usize {
        self.num_actions
    }

    /// The environments' step limit (the first environment's).
    pub fn max_episode_steps(&self) -> Option<usize> {
        self.envs[0].max_episode_steps()
    }

    /// The id of the environments.
    pub fn env_id(&self) -> &str {
        self.envs[0].id()
    }

    /// Current observations, `[lanes * obs_dim]`.
    pub fn observations(&self) -> &[f32] {
        &self.obs
    }

    /// The current observation of `lane`.
    pub fn observation(&self, lane: usize) -> &[f32] {
        &self.obs[lane * self.obs_dim..(lane + 1) * self.obs_dim]
    }

    /// Starts a new episode in `lane` (`seed` as in Gymnasium's `reset(seed=...)`).
    pub fn reset(&mut self, lane: usize, seed: Option<u64>) -> Result<(), PpoError> {
        let d = self.obs_dim;
        let o = self.envs[lane].reset(seed)?;
        if o.len() != d {
            let got = o.len();
            return Err(PpoError::Shape(format!(
                "reset returned {got} observation values, expected {d}"
            )));
        }
        self.obs[lane * d..(lane + 1) * d].copy_from_slice(o);
        self.ep_return[lane] = 0.0;
        self.ep_len[lane] = 0;
        Ok(())
    }

    /// Steps `lane` with `action`, writes the resulting observation into `next_obs` (and into
    /// the lane's current observation) and reports the reward and flags.
    pub fn step(
        &mut self,
        lane: usize,
        action: usize,
        next_obs: &mut [f32],
    ) -> Result<LaneStep, PpoError> {
        let d = self.obs_dim;
        step_lane(
            LaneState {
                env: &mut self.envs[lane],
                obs: &mut self.obs[lane * d..(lane + 1) * d],
                ep_return: &mut self.ep_return[lane],
                ep_len: &mut self.ep_len[lane],
            },
            action,
            next_obs,
        )
    }

    /// Steps every lane with its action (`actions[lane]`), the lanes in parallel on
    /// `xlvin_kernels`' worker threads, lane `l`'s resulting observation into
    /// `next_obs[l * obs_dim..]`; the same as [`EnvPool::step`] lane after lane (the lanes'
    /// environments are independent), only faster where a step costs more than handing it
    /// to a thread (an emulator, not CartPole).
    pub fn step_all(
        &mut self,
        actions: &[usize],
        next_obs: &mut [f32],
    ) -> Result<Vec<LaneStep>, PpoError> {
        let (d, n) = (self.obs_dim, self.envs.len());
        if actions.len() != n || next_obs.len() != n * d {
            return Err(PpoError::Shape(format!(
                "step_all: {} actions and {} observation values for {n} lanes of {d}",
                actions.len(),
                next_obs.len()
            )));
        }
        let lanes: Vec<_> = self
            .envs
            .iter_mut()
            .zip(self.obs.chunks_exact_mut(d))
            .zip(self.ep_return.iter_mut().zip(self.ep_len.iter_mut()))
            .zip(actions.iter().zip(next_obs.chunks_exact_mut(d)))
            .map(|(((env, obs), (ep_return, ep_len)), (&a, next))| {
                (
                    LaneState {
                        env,
                        obs,
                        ep_return,
                        ep_len,
                    },
                    a,
                    next,
                )
            })
            .collect();
        xlvin_kernels::threads::map(lanes, |(lane, a, next)| step_lane(lane, a, next))
            .into_iter()
            .collect()
    }
}

/// One lane's environment and running episode.
struct LaneState<'a> {
    env: &'a mut Box<dyn Env + Send>,
    obs: &'a mut [f32],
    ep_return: &'a mut f64,
    ep_len: &'a mut usize,
}

/// [`EnvPool::step`] on one lane's state.
fn step_lane(lane: LaneState, action: usize, next_obs: &mut [f32]) -> Result<LaneStep, PpoError> {
    let d = lane.obs.len();
    let s = lane.env.step(Action::Discrete(action))?;
    if s.observation.len() != d || next_obs.len() != d {
        return Err(PpoError::Shape(format!(
            "step observation of {} values, expected {d}",
            s.observation.len()
        )));
    }
    next_obs.copy_from_slice(s.observation);
    lane.obs.copy_from_slice(s.observation);
    *lane.ep_return += s.reward;
    *lane.ep_len += 1;
    let episode = (s.terminated || s.truncated).then_some(EpisodeStats {
        r#return: *lane.ep_return,
        length: *lane.ep_len,
        terminated: s.terminated,
    });
    Ok(LaneStep {
        reward: s.reward,
        terminated: s.terminated,
        truncated: s.truncated,
        episode,
    })
}

/// Preallocated rollout storage, `steps x lanes` slots, time-major (`t * lanes + lane`).
#[derive(Debug, Clone)]
pub struct RolloutBuffer {
    /// Capacity in time steps.
    pub steps: usize,
    /// Parallel environments.
    pub lanes: usize,
    /// Observation length.
    pub obs_dim: usize,
    /// Time steps filled by the last collection.
    pub used_steps: usize,
    /// `s_t`, `[steps * lanes * obs_dim]`.
    pub obs: Vec<f32>,
    /// The true `s_{t+1}` (final observation at an episode's end).
    pub next_obs: Vec<f32>,
    /// `a_t`.
    pub actions: Vec<usize>,
    /// `log pi_old(a_t | s_t)`.
    pub log_probs: Vec<f32>,
    /// `V_old(s_t)`.
    pub values: Vec<f32>,
    /// `V_old(s_{t+1})` (filled before advantage estimation).
    pub next_values: Vec<f32>,
    /// `r_t`.
    pub rewards: Vec<f32>,
    /// The step reached an absorbing state.
    pub terminated: Vec<bool>,
    /// The step hit a time limit.
    pub truncated: Vec<bool>,
    /// The trajectory does not continue at the next time step of the lane.
    pub ends: Vec<bool>,
    /// The slot holds a transition.
    pub valid: Vec<bool>,
    /// Advantages (after estimation).
    pub advantages: Vec<f32>,
    /// Value targets (after estimation).
    pub returns: Vec<f32>,
}

impl RolloutBuffer {
    /// Allocates storage for `steps x lanes` transitions of `obs_dim` observations.
    pub fn new(steps: usize, lanes: usize, obs_dim: usize) -> Self {
        let n = steps * lanes;
        Self {
            steps,
            lanes,
            obs_dim,
            used_steps: 0,
            obs: vec![0.0; n * obs_dim],
            next_obs: vec![0.0; n * obs_dim],
            actions: vec![0; n],
            log_probs: vec![0.0; n],
            values: vec![0.0; n],
            next_values: vec![0.0; n],
            rewards: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            ends: vec![false; n],
            valid: vec![false; n],
            advantages: vec![0.0; n],
            returns: vec![0.0; n],
        }
    }

    /// Number of slots in use (`used_steps * lanes`).
    pub fn used_slots(&self) -> usize {
        self.used_steps * self.lanes
    }

    /// Marks every slot empty.
    pub fn clear(&mut self) {
        self.used_steps = 0;
        self.valid.fill(false);
        self.ends.fill(false);
        self.terminated.fill(false);
        self.truncated.fill(false);
    }
}

/// The valid transitions of a rollout gathered contiguously on the host, ready to upload.
#[derive(Debug, Clone, Default)]
pub struct HostBatch {
    /// Observation length.
    pub obs_dim: usize,
    /// `[n * obs_dim]`.
    pub obs: Vec<f32>,
    /// `[n * obs_dim]`.
    pub next_obs: Vec<f32>,
    /// `[n]`.
    pub actions: Vec<i64>,
    /// `[n]`.
    pub log_probs: Vec<f32>,
    /// `[n]`.
    pub values: Vec<f32>,
    /// `[n]`.
    pub advantages: Vec<f32>,
    /// `[n]`.
    pub returns: Vec<f32>,
    /// `[n]`, 1.0 where terminated.
    pub terminated: Vec<f32>,
    /// `[n]`, the reward `r_t` of each transition.
    pub rewards: Vec<f32>,
}

impl HostBatch {
    /// Number of transitions.
    pub fn len(&self) -> usize {
        self.actions.len()
    }

    /// No transitions.
    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }

    /// Refills from the valid slots of `buffer` (keeps the allocations).
    pub fn fill_from(&mut self, buffer: &RolloutBuffer) {
        let d = buffer.obs_dim;
        self.obs_dim = d;
        self.obs.clear();
        self.next_obs.clear();
        self.actions.clear();
        self.log_probs.clear();
        self.values.clear();
        self.advantages.clear();
        self.returns.clear();
        self.terminated.clear();
        self.rewards.clear();
        for i in 0..buffer.used_slots() {
            if !buffer.valid[i] {
                continue;
            }
            self.obs.extend_from_slice(&buffer.obs[i * d..(i + 1) * d]);
            self.next_obs
                .extend_from_slice(&buffer.next_obs[i * d..(i + 1) * d]);
            self.actions.push(buffer.actions[i] as i64);
            self.log_probs.push(buffer.log_probs[i]);
            self.values.push(buffer.values[i]);
            self.advantages.push(buffer.advantages[i]);
            self.returns.push(buffer.returns[i]);
            self.terminated
                .push(if buffer.terminated[i] { 1.0 } else { 0.0 });
            self.rewards.push(buffer.rewards[i]);
        }
    }

    /// Uploads to `device` (one transfer per field; reused by every epoch and update).
    pub fn upload(&self, device: &Device) -> DeviceBatch {
        let n = self.len();
        let d = self.obs_dim;
        let f1 = |v: &[f32]| Tensor::<1>::from_data(TensorData::new(v.to_vec(), [n]), device);
        DeviceBatch {
            len: n,
            obs: Tensor::<2>::from_data(TensorData::new(self.obs.clone(), [n, d]), device),
            next_obs: Tensor::<2>::from_data(
                TensorData::new(self.next_obs.clone(), [n, d]),
                device,
            ),
            actions: Tensor::<1, Int>::from_data(
                TensorData::new(self.actions.clone(), [n]),
                device,
            ),
            log_probs: f1(&self.log_probs),
            values: f1(&self.values),
            advantages: f1(&self.advantages),
            returns: f1(&self.returns),
            terminated: f1(&self.terminated),
            rewards: f1(&self.rewards),
        }
    }
}

/// A [`HostBatch`] on a device.
#[derive(Debug, Clone)]
pub struct DeviceBatch {
    /// Number of transitions `n`.
    pub len: usize,
    /// `[n, obs_dim]`.
    pub obs: Tensor<2>,
    /// `[n, obs_dim]`.
    pub next_obs: Tensor<2>,
    /// `[n]`.
    pub actions: Tensor<1, Int>,
    /// `[n]`.
    pub log_probs: Tensor<1>,
    /// `[n]`.
    pub values: Tensor<1>,
    /// `[n]`.
    pub advantages: Tensor<1>,
    /// `[n]`.
    pub returns: Tensor<1>,
    /// `[n]`.
    pub terminated: Tensor<1>,
    /// `[n]`, the reward of each transition.
    pub rewards: Tensor<1>,
}

/// Samples an index from a categorical distribution given its log-probabilities, by
/// inverting the cumulative distribution at `u` in `[0, 1)`.
pub fn sample_categorical(log_probs: &[f32], u: f64) -> usize {
    let mut acc = 0.0f64;
    for (i, &lp) in log_probs.iter().enumerate() {
        acc += (lp as f64).exp();
        if u < acc {
            return i;
        }
    }
    // Rounding left the total a hair below 1: take the last action with mass.
    log_probs
        .iter()
        .rposition(|lp| lp.is_finite())
        .unwrap_or(log_probs.len().saturating_sub(1))
}

/// The index of the largest value (the first on ties).
pub fn argmax(values: &[f32]) -> usize {
    let mut best = 0;
    for (i, &v) in values.iter().enumerate() {
        if v > values[best] {
            best = i;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categorical_sampling_inverts_the_cdf() {
        let lp = [0.25f32.ln(), 0.5f32.ln(), 0.25f32.ln()];
        assert_eq!(sample_categorical(&lp, 0.0), 0);
        assert_eq!(sample_categorical(&lp, 0.2499), 0);
        assert_eq!(sample_categorical(&lp, 0.2501), 1);
        assert_eq!(sample_categorical(&lp, 0.7499), 1);
        assert_eq!(sample_categorical(&lp, 0.7501), 2);
        assert_eq!(sample_categorical(&lp, 0.999_999_99), 2);
    }

    #[test]
    fn argmax_takes_first_maximum() {
        assert_eq!(argmax(&[0.1, 0.7, 0.7, -1.0]), 1);
        assert_eq!(argmax(&[3.0]), 0);
    }

    #[test]
    fn host_batch_keeps_only_valid_slots_in_order() {
        let mut b = RolloutBuffer::new(2, 2, 1);
        b.used_steps = 2;
        for i in 0..4 {
            b.obs[i] = i as f32;
            b.actions[i] = i;
            b.valid[i] = i != 1;
            b.terminated[i] = i == 2;
            b.rewards[i] = 10.0 + i as f32;
        }
        let mut h = HostBatch::default();
        h.fill_from(&b);
        assert_eq!(h.obs, vec![0.0, 2.0, 3.0]);
        assert_eq!(h.actions, vec![0, 2, 3]);
        assert_eq!(h.terminated, vec![0.0, 1.0, 0.0]);
        assert_eq!(h.rewards, vec![10.0, 12.0, 13.0]);
    }
}
