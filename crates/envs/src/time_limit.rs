//! [`TimeLimit`]: Gymnasium's `TimeLimit` wrapper, which sets `truncated` after a fixed
//! number of steps.

use crate::core::{Action, Env, EnvError, EpisodeStatus, Space, Step};

/// Truncates episodes after `max_episode_steps` steps, like Gymnasium's
/// `gymnasium.wrappers.TimeLimit` (which `gym.make` adds from the spec's
/// `max_episode_steps`).
///
/// The step counter is reset by [`reset`](Env::reset) and by
/// [`set_state`](Env::set_state) (which starts an episode from the given state). On the
/// step that reaches the limit, `truncated` is `true`, even if the inner environment also
/// reports `terminated` on that step (Gymnasium does the same: both flags may be set).
/// Stepping after the episode ended, by either flag, is [`EnvError::EpisodeOver`].
#[derive(Debug, Clone)]
pub struct TimeLimit<E> {
    inner: E,
    max_episode_steps: usize,
    elapsed_steps: usize,
    status: EpisodeStatus,
}

impl<E: Env> TimeLimit<E> {
    /// Wraps `inner`, truncating after `max_episode_steps` steps (at least 1).
    pub fn new(inner: E, max_episode_steps: usize) -> Self {
        Self {
            inner,
            max_episode_steps: max_episode_steps.max(1),
            elapsed_steps: 0,
            status: EpisodeStatus::NotReset,
        }
    }

    /// Steps taken in the current episode.
    pub fn elapsed_steps(&self) -> usize {
        self.elapsed_steps
    }

    /// The wrapped environment.
    pub fn inner(&self) -> &E {
        &self.inner
    }

    /// The wrapped environment, mutably (changing its state bypasses the step counter).
    pub fn inner_mut(&mut self) -> &mut E {
        &mut self.inner
    }

    /// Unwraps the environment.
    pub fn into_inner(self) -> E {
        self.inner
    }
}

impl<E: Env> Env for TimeLimit<E> {
    fn id(&self) -> &str {
        self.inner.id()
    }

    fn action_space(&self) -> &Space {
        self.inner.action_space()
    }

    fn observation_space(&self) -> &Space {
        self.inner.observation_space()
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        self.elapsed_steps = 0;
        self.status = EpisodeStatus::NotReset;
        let obs = self.inner.reset(seed)?;
        self.status = EpisodeStatus::Running;
        Ok(obs)
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        self.status.check_running()?;
        let step = match self.inner.step(action) {
            Ok(step) => step,
            Err(e) => {
                // A non-finite state ends the episode; an invalid action does not.
                if !matches!(e, EnvError::InvalidAction(_)) {
                    self.status = EpisodeStatus::Over;
                }
                return Err(e);
            }
        };
        self.elapsed_steps += 1;
        let truncated = step.truncated || self.elapsed_steps >= self.max_episode_steps;
        if step.terminated || truncated {
            self.status = EpisodeStatus::Over;
        }
        Ok(Step { truncated, ..step })
    }

    fn state(&self) -> Result<Vec<f64>, EnvError> {
        self.inner.state()
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        self.inner.set_state(state)?;
        self.elapsed_steps = 0;
        self.status = EpisodeStatus::Running;
        Ok(())
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(self.max_episode_steps)
    }
}
