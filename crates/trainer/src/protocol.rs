//! [`Protocol`]: what an experiment's protocol adds to the generic training loop.

use std::path::Path;

use burn::tensor::Device;
use xlvin_ppo::{ActorCritic, LearnerProgress};

use crate::records::{ContinualSummary, GamesSummary};

/// What an experiment's protocol adds to the generic training loop: the continual-maze
/// curriculum ([`crate::continual::Continual`]) and the Atari games' scores
/// ([`crate::atari::GameScores`]); `()` adds nothing.
pub trait Protocol<M: ActorCritic> {
    /// Whether the protocol has ended the run (checked before every iteration).
    fn is_over(&self) -> bool {
        false
    }

    /// Called once before training: restores the protocol's state from `checkpoint` when
    /// resuming, else starts its logs.
    fn start(&mut self, checkpoint: Option<&Path>) -> anyhow::Result<()> {
        let _ = checkpoint;
        Ok(())
    }

    /// Called after every iteration with the policy after its updates.
    fn after_iteration(
        &mut self,
        model: &M,
        progress: &LearnerProgress,
        device: &Device,
    ) -> anyhow::Result<()> {
        let _ = (model, progress, device);
        Ok(())
    }

    /// Writes the protocol's state into a checkpoint directory being written.
    fn save(&self, checkpoint: &Path) -> anyhow::Result<()> {
        let _ = checkpoint;
        Ok(())
    }

    /// What the protocol adds to `summary.json`.
    fn summary(&self) -> Option<ContinualSummary> {
        None
    }

    /// The unclipped scores of the training games (Atari, [`crate::atari::GameScores`]).
    fn games(&self) -> Option<GamesSummary> {
        None
    }
}

impl<M: ActorCritic> Protocol<M> for () {}
