//! [`VecEnv`]: N copies of an environment stepped together, with auto-reset.
//!
//! Design:
//! - Any environment works (`Box<dyn Env + Send>`), including mazes and LunarLander.
//! - All outputs live in flat buffers allocated once at construction:
//!   `observations` and `final_observations` (`[N * obs_dim]` f32, row `i` is copy `i`),
//!   `rewards` (`[N]` f32), `terminated`/`truncated` (`[N]` bool), and the return and length
//!   of the episodes that just ended. Stepping allocates nothing.
//! - Auto-reset in the same step (Gymnasium's `AutoresetMode.SAME_STEP`): when copy `i`'s
//!   episode ends, `final_observations` row `i` keeps the last observation of the ended
//!   episode and `observations` row `i` is already the first observation of the next
//!   episode. For copies that did not end, both rows are equal. So the value target of a
//!   transition is always `r + gamma * (1 - terminated) * V(final_observations)`, which
//!   bootstraps truncated episodes correctly.
//! - Seeding: `reset(Some(seed))` resets copy `i` with `seed + i` (as Gymnasium's vector
//!   environments do); auto-resets continue each copy's own random stream.
//! - Stepping runs on the calling thread by default; [`Stepping::Parallel`] spreads the
//!   copies over rayon's thread pool, worthwhile for many copies of an expensive
//!   environment (for CartPole the per-step work is ~20 ns, far below rayon's overhead).

use rayon::prelude::*;

use crate::core::{Action, Env, EnvError, Space};

/// Errors of [`VecEnv`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VecEnvError {
    /// No environments were given.
    #[error("a VecEnv needs at least one environment")]
    Empty,
    /// The copies do not share their spaces.
    #[error("environment {index} ({id}) does not match environment 0: {what}")]
    Mismatch {
        /// Index of the offending copy.
        index: usize,
        /// Its id.
        id: String,
        /// What differs.
        what: String,
    },
    /// The action slice has the wrong length.
    #[error("expected {expected} action values ({num_envs} environments), got {got}")]
    ActionCount {
        /// Expected length.
        expected: usize,
        /// Number of environments.
        num_envs: usize,
        /// Given length.
        got: usize,
    },
    /// `step` before `reset` (or after an error, which requires a new `reset`).
    #[error("VecEnv::step() called before reset() (or after an error)")]
    NotReset,
    /// One copy failed.
    #[error("environment {index}: {error}")]
    Env {
        /// Index of the copy.
        index: usize,
        /// Its error.
        error: EnvError,
    },
}

/// Where [`VecEnv::step`] runs the copies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stepping {
    /// On the calling thread (default; best for cheap environments).
    #[default]
    Serial,
    /// On rayon's global thread pool.
    Parallel,
    /// Parallel when there are at least this many copies, serial otherwise.
    ParallelFrom(usize),
}

/// N copies of an environment with auto-reset (see the [module docs](self)).
pub struct VecEnv {
    envs: Vec<Box<dyn Env + Send>>,
    obs_dim: usize,
    action_n: Option<usize>,
    action_dim: usize,
    observations: Vec<f32>,
    final_observations: Vec<f32>,
    rewards: Vec<f32>,
    terminated: Vec<bool>,
    truncated: Vec<bool>,
    episode_returns: Vec<f64>,
    episode_lengths: Vec<usize>,
    final_returns: Vec<f64>,
    final_lengths: Vec<usize>,
    stepping: Stepping,
    ready: bool,
}

impl std::fmt::Debug for VecEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VecEnv")
            .field("id", &self.envs[0].id())
            .field("num_envs", &self.envs.len())
            .field("obs_dim", &self.obs_dim)
            .field("stepping", &self.stepping)
            .field("ready", &self.ready)
            .finish_non_exhaustive()
    }
}

/// The actions of one vector step.
#[derive(Clone, Copy)]
enum Actions<'a> {
    Discrete(&'a [usize]),
    Continuous(&'a [f32], usize),
}

impl Actions<'_> {
    #[inline]
    fn get(&self, i: usize) -> Action<'_> {
        match *self {
            Actions::Discrete(a) => Action::Discrete(a[i]),
            Actions::Continuous(a, d) => Action::Continuous(&a[i * d..(i + 1) * d]),
        }
    }
}

/// One copy's slice of the buffers.
struct Lane<'a> {
    env: &'a mut Box<dyn Env + Send>,
    obs: &'a mut [f32],
    final_obs: &'a mut [f32],
    reward: &'a mut f32,
    terminated: &'a mut bool,
    truncated: &'a mut bool,
    episode_return: &'a mut f64,
    episode_length: &'a mut usize,
    final_return: &'a mut f64,
    final_length: &'a mut usize,
}

impl Lane<'_> {
    #[inline]
    fn step(self, action: Action<'_>) -> Result<(), EnvError> {
        let step = self.env.step(action)?;
        self.final_obs.copy_from_slice(step.observation);
        let done = step.terminated || step.truncated;
        *self.reward = step.reward as f32;
        *self.terminated = step.terminated;
        *self.truncated = step.truncated;
        *self.episode_return += step.reward;
        *self.episode_length += 1;
        if done {
            *self.final_return = *self.episode_return;
            *self.final_length = *self.episode_length;
            *self.episode_return = 0.0;
            *self.episode_length = 0;
            let obs = self.env.reset(None)?;
            self.obs.copy_from_slice(obs);
        } else {
            self.obs.copy_from_slice(self.final_obs);
        }
        Ok(())
    }
}

impl VecEnv {
    /// Wraps the given copies (at least one; all with the same spaces).
    pub fn new(envs: Vec<Box<dyn Env + Send>>) -> Result<Self, VecEnvError> {
        let first = envs.first().ok_or(VecEnvError::Empty)?;
        let obs_space = first.observation_space().clone();
        let act_space = first.action_space().clone();
        for (index, e) in envs.iter().enumerate().skip(1) {
            let what = if e.observation_space() != &obs_space {
                "observation space"
            } else if e.action_space() != &act_space {
                "action space"
            } else {
                continue;
            };
            return Err(VecEnvError::Mismatch {
                index,
                id: e.id().to_string(),
                what: what.to_string(),
            });
        }
        let n = envs.len();
        let obs_dim = obs_space.flat_dim();
        let (action_n, action_dim) = match &act_space {
            Space::Discrete { n } => (Some(*n), 1),
            Space::Box { low, .. } => (None, low.len()),
        };
        Ok(Self {
            envs,
            obs_dim,
            action_n,
            action_dim,
            observations: vec![0.0; n * obs_dim],
            final_observations: vec![0.0; n * obs_dim],
            rewards: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            episode_returns: vec![0.0; n],
            episode_lengths: vec![0; n],
            final_returns: vec![0.0; n],
            final_lengths: vec![0; n],
            stepping: Stepping::Serial,
            ready: false,
        })
    }

    /// `num_envs` copies of the registered environment `id` (see [`make`](crate::make)).
    pub fn make(id: &str, num_envs: usize) -> Result<Self, VecEnvError> {
        let envs = (0..num_envs)
            .map(|_| crate::make(id))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|error| VecEnvError::Env { index: 0, error })?;
        Self::new(envs)
    }

    /// Chooses where `step` runs the copies.
    pub fn with_stepping(mut self, stepping: Stepping) -> Self {
        self.stepping = stepping;
        self
    }

    /// Number of copies.
    pub fn num_envs(&self) -> usize {
        self.envs.len()
    }

    /// Flat observation dimension of one copy.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// The id of the copies.
    pub fn id(&self) -> &str {
        self.envs[0].id()
    }

    /// The action space of one copy.
    pub fn action_space(&self) -> &Space {
        self.envs[0].action_space()
    }

    /// The observation space of one copy.
    pub fn observation_space(&self) -> &Space {
        self.envs[0].observation_space()
    }

    /// The copies.
    pub fn envs(&self) -> &[Box<dyn Env + Send>] {
        &self.envs
    }

    /// Resets every copy (copy `i` with `seed + i` when a seed is given) and returns the
    /// observations, `[N * obs_dim]`.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], VecEnvError> {
        self.ready = false;
        let d = self.obs_dim;
        for (i, (env, obs)) in self
            .envs
            .iter_mut()
            .zip(self.observations.chunks_exact_mut(d))
            .enumerate()
        {
            let o = env
                .reset(seed.map(|s| s.wrapping_add(i as u64)))
                .map_err(|error| VecEnvError::Env { index: i, error })?;
            obs.copy_from_slice(o);
        }
        self.final_observations.copy_from_slice(&self.observations);
        self.rewards.fill(0.0);
        self.terminated.fill(false);
        self.truncated.fill(false);
        self.episode_returns.fill(0.0);
        self.episode_lengths.fill(0);
        self.final_returns.fill(0.0);
        self.final_lengths.fill(0);
        self.ready = true;
        Ok(&self.observations)
    }

    /// Steps every copy with its discrete action (`actions.len() == N`), resetting the
    /// copies whose episode ended. Read the results with the accessors.
    pub fn step(&mut self, actions: &[usize]) -> Result<(), VecEnvError> {
        let n = self.envs.len();
        if actions.len() != n {
            return Err(VecEnvError::ActionCount {
                expected: n,
                num_envs: n,
                got: actions.len(),
            });
        }
        if let Some(k) = self.action_n
            && let Some(index) = actions.iter().position(|&a| a >= k)
        {
            return Err(VecEnvError::Env {
                index,
                error: EnvError::InvalidAction(format!(
                    "discrete action {} is not in Discrete({k})",
                    actions[index]
                )),
            });
        }
        self.step_actions(Actions::Discrete(actions))
    }

    /// Steps every copy with a continuous action; `actions` is `[N * action_dim]`.
    pub fn step_continuous(&mut self, actions: &[f32]) -> Result<(), VecEnvError> {
        let n = self.envs.len();
        let expected = n * self.action_dim;
        if self.action_n.is_some() || actions.len() != expected {
            return Err(VecEnvError::ActionCount {
                expected,
                num_envs: n,
                got: actions.len(),
            });
        }
        self.step_actions(Actions::Continuous(actions, self.action_dim))
    }

    fn step_actions(&mut self, actions: Actions<'_>) -> Result<(), VecEnvError> {
        if !self.ready {
            return Err(VecEnvError::NotReset);
        }
        let n = self.envs.len();
        let parallel = match self.stepping {
            Stepping::Serial => false,
            Stepping::Parallel => true,
            Stepping::ParallelFrom(k) => n >= k,
        };
        let d = self.obs_dim;
        let result = if parallel {
            (
                self.envs.par_iter_mut(),
                self.observations.par_chunks_exact_mut(d),
                self.final_observations.par_chunks_exact_mut(d),
                self.rewards.par_iter_mut(),
                self.terminated.par_iter_mut(),
                self.truncated.par_iter_mut(),
                self.episode_returns.par_iter_mut(),
                self.episode_lengths.par_iter_mut(),
                self.final_returns.par_iter_mut(),
                self.final_lengths.par_iter_mut(),
            )
                .into_par_iter()
                .enumerate()
                .try_for_each(|(i, (env, obs, fobs, r, te, tr, er, el, fr, fl))| {
                    let lane = Lane {
                        env,
                        obs,
                        final_obs: fobs,
                        reward: r,
                        terminated: te,
                        truncated: tr,
                        episode_return: er,
                        episode_length: el,
                        final_return: fr,
                        final_length: fl,
                    };
                    lane.step(actions.get(i))
                        .map_err(|error| VecEnvError::Env { index: i, error })
                })
        } else {
            let mut result = Ok(());
            let iter = self
                .envs
                .iter_mut()
                .zip(self.observations.chunks_exact_mut(d))
                .zip(self.final_observations.chunks_exact_mut(d))
                .zip(self.rewards.iter_mut())
                .zip(self.terminated.iter_mut())
                .zip(self.truncated.iter_mut())
                .zip(self.episode_returns.iter_mut())
                .zip(self.episode_lengths.iter_mut())
                .zip(self.final_returns.iter_mut())
                .zip(self.final_lengths.iter_mut())
                .enumerate();
            for (i, (((((((((env, obs), fobs), r), te), tr), er), el), fr), fl)) in iter {
                let lane = Lane {
                    env,
                    obs,
                    final_obs: fobs,
                    reward: r,
                    terminated: te,
                    truncated: tr,
                    episode_return: er,
                    episode_length: el,
                    final_return: fr,
                    final_length: fl,
                };
                if let Err(error) = lane.step(actions.get(i)) {
                    result = Err(VecEnvError::Env { index: i, error });
                    break;
                }
            }
            result
        };
        if result.is_err() {
            self.ready = false;
        }
        result
    }

    /// Observations to act on next, `[N * obs_dim]` (for copies whose episode just
    /// ended: the first observation of the new episode).
    pub fn observations(&self) -> &[f32] {
        &self.observations
    }

    /// The observation that followed the last action, `[N * obs_dim]`: for copies whose
    /// episode just ended, its final observation (bootstrap truncated episodes from it);
    /// for the others, equal to [`observations`](Self::observations).
    pub fn final_observations(&self) -> &[f32] {
        &self.final_observations
    }

    /// Copy `i`'s final observation if its episode ended at the last step.
    pub fn final_observation(&self, i: usize) -> Option<&[f32]> {
        let done = *self.terminated.get(i)? || self.truncated[i];
        done.then(|| &self.final_observations[i * self.obs_dim..(i + 1) * self.obs_dim])
    }

    /// Copy `i`'s current observation.
    pub fn observation(&self, i: usize) -> Option<&[f32]> {
        self.observations
            .get(i * self.obs_dim..(i + 1) * self.obs_dim)
    }

    /// Rewards of the last step, `[N]`.
    pub fn rewards(&self) -> &[f32] {
        &self.rewards
    }

    /// Whether each copy's episode terminated at the last step, `[N]`.
    pub fn terminated(&self) -> &[bool] {
        &self.terminated
    }

    /// Whether each copy's episode was truncated at the last step, `[N]`.
    pub fn truncated(&self) -> &[bool] {
        &self.truncated
    }

    /// Whether copy `i`'s episode ended at the last step.
    pub fn done(&self, i: usize) -> bool {
        self.terminated.get(i).copied().unwrap_or(false)
            || self.truncated.get(i).copied().unwrap_or(false)
    }

    /// The `(copy, return, length)` of each episode that ended at the last step.
    pub fn finished_episodes(&self) -> impl Iterator<Item = (usize, f64, usize)> + '_ {
        (0..self.envs.len())
            .filter(|&i| self.done(i))
            .map(|i| (i, self.final_returns[i], self.final_lengths[i]))
    }

    /// Running (undiscounted) return of each copy's current episode, `[N]`.
    pub fn episode_returns(&self) -> &[f64] {
        &self.episode_returns
    }

    /// Steps taken in each copy's current episode, `[N]`.
    pub fn episode_lengths(&self) -> &[usize] {
        &self.episode_lengths
    }
}
