//! [`MazeSection`], the `[maze]` table of a config: a maze experiment's dataset, its
//! environment's rewards and step limit, and the continual-maze protocol's settings, in
//! `xlvin-maze`'s terms.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};
use xlvin_maze::{CurriculumConfig, DatasetConfig, EvalLevels, MazeEnvConfig, Rewards, Sampling};

/// The `[maze]` table: the dataset of a maze experiment, the environment's rewards and step
/// limit, and the continual-maze protocol (seed appendix F). Missing keys take the defaults
/// of `xlvin_maze` (`DatasetConfig::new(n)`, `CurriculumConfig::default()`), except
/// `eval_levels`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MazeSection {
    /// A dataset file written by `cargo xtask mazes` (relative paths from the workspace
    /// root); `None`: the dataset is generated from the keys below.
    pub dataset: Option<PathBuf>,
    /// Generated dataset: mazes per difficulty level, train and test together (`None`:
    /// `DatasetConfig::new(n)`'s 100).
    pub per_level: Option<usize>,
    /// Generated dataset: the highest difficulty (`None`: `n`).
    pub max_difficulty: Option<u32>,
    /// Generated dataset: the fraction of each level held out as test mazes (`None`:
    /// `DatasetConfig::new(n)`'s 0.2).
    pub test_fraction: Option<f64>,
    /// Generated dataset: the generator's seed (the same dataset for every run seed).
    pub dataset_seed: u64,
    /// First level of the curriculum.
    pub first_level: u32,
    /// Last level (`None`: the highest train difficulty of the dataset).
    pub last_level: Option<u32>,
    /// Episodes of the success window.
    pub window: usize,
    /// Success rate over a full window that passes a level.
    pub threshold: f64,
    /// Training episodes after which a level is given up and the run ends.
    pub max_episodes_per_level: u64,
    /// Held-out levels evaluated after each pass (default `up_to_passed`: every level up
    /// to the passed one, the continual protocol's reading; the paper's Figure 9 reads the
    /// passed level's own entry).
    pub eval_levels: EvalLevels,
    /// At most this many held-out mazes per evaluated level (`None`: all).
    pub max_eval_mazes: Option<usize>,
    /// Steps after which an episode is truncated (`None`: 4 N).
    pub step_limit: Option<usize>,
    /// The rewards (goal, bump, step).
    pub rewards: Rewards,
}

impl Default for MazeSection {
    fn default() -> Self {
        let c = CurriculumConfig::default();
        Self {
            dataset: None,
            per_level: None,
            max_difficulty: None,
            test_fraction: None,
            dataset_seed: 0,
            first_level: c.first_level,
            last_level: c.last_level,
            window: c.window,
            threshold: c.threshold,
            max_episodes_per_level: c.max_trajectories_per_level,
            eval_levels: EvalLevels::UpToPassed,
            max_eval_mazes: c.max_eval_mazes,
            step_limit: c.env.step_limit,
            rewards: c.env.rewards,
        }
    }
}

impl MazeSection {
    /// The environment settings.
    pub fn env_config(&self) -> MazeEnvConfig {
        MazeEnvConfig {
            rewards: self.rewards,
            step_limit: self.step_limit,
        }
    }

    /// The protocol as `xlvin_maze` writes it.
    pub fn curriculum(&self) -> CurriculumConfig {
        CurriculumConfig {
            first_level: self.first_level,
            last_level: self.last_level,
            window: self.window,
            threshold: self.threshold,
            max_trajectories_per_level: self.max_episodes_per_level,
            eval_levels: self.eval_levels,
            max_eval_mazes: self.max_eval_mazes,
            seed: 0,
            env: self.env_config(),
        }
    }

    /// The generated dataset's config for side `n`.
    pub fn dataset_config(&self, n: usize) -> DatasetConfig {
        let mut c = DatasetConfig::new(n);
        if let Sampling::PerLevel {
            max_difficulty,
            per_level,
            ..
        } = &mut c.sampling
        {
            if let Some(p) = self.per_level {
                *per_level = p;
            }
            if let Some(d) = self.max_difficulty {
                *max_difficulty = d;
            }
        }
        if let Some(f) = self.test_fraction {
            c.test_fraction = f;
        }
        c.seed = self.dataset_seed;
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_section_keeps_the_maze_crates_protocol_defaults() {
        let s = MazeSection::default();
        let c = CurriculumConfig::default();
        let back = s.curriculum();
        assert_eq!(
            (back.window, back.threshold, back.max_trajectories_per_level),
            (c.window, c.threshold, c.max_trajectories_per_level)
        );
        assert_eq!(s.dataset_config(8), DatasetConfig::new(8));
    }
}
