//! The continual-maze protocol (seed appendix F), independent of any agent.
//!
//! Train on difficulty 1; once the success rate over the last `window` (1,000)
//! episodes of level `d` reaches `threshold` (95 %), advance to `d + 1`, never returning
//! to `d`; if a level is not passed within `max_trajectories_per_level` (1,000,000)
//! episodes, stop there (the agent may not progress). After each passed level, evaluate
//! the agent on held-out test mazes and record the success rate.
//!
//! [`Curriculum`] is the protocol's bookkeeping, for a trainer that runs its own (e.g.
//! vectorised) episode loop: call [`Curriculum::record`] with each finished episode's
//! outcome (success: the agent stands on the goal when it ends) and switch levels when it
//! says so. `xlvin-trainer`'s `continual` module drives it inside PPO's training loop, with
//! the held-out evaluation after each passed level.

use crate::dataset::{Dataset, Split};
use crate::env::MazeEnvConfig;
use crate::error::{MazeError, Result};
use serde::{Deserialize, Serialize};

/// Which held-out levels are evaluated after passing level `d`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EvalLevels {
    /// Only `d` (the paper's curve: success on held-out mazes of the passed level).
    #[default]
    Passed,
    /// Every level from the first one up to `d`.
    UpToPassed,
    /// Every level of the curriculum.
    All,
}

/// Parameters of the protocol.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CurriculumConfig {
    /// First level (default 1).
    pub first_level: u32,
    /// Last level; `None`: the highest difficulty among the dataset's train mazes.
    pub last_level: Option<u32>,
    /// Episodes in the success window (default 1,000).
    pub window: usize,
    /// Success rate over a full window needed to pass (default 0.95).
    pub threshold: f64,
    /// Training episodes after which a level is given up (default 1,000,000).
    pub max_trajectories_per_level: u64,
    /// Which held-out levels to evaluate after a pass.
    pub eval_levels: EvalLevels,
    /// At most this many held-out mazes per evaluated level (`None`: all of them).
    pub max_eval_mazes: Option<usize>,
    /// Seed of the draw of train mazes.
    pub seed: u64,
    /// Rewards and step limit of the environments.
    pub env: MazeEnvConfig,
}

impl Default for CurriculumConfig {
    fn default() -> Self {
        CurriculumConfig {
            first_level: 1,
            last_level: None,
            window: 1000,
            threshold: 0.95,
            max_trajectories_per_level: 1_000_000,
            eval_levels: EvalLevels::Passed,
            max_eval_mazes: None,
            seed: 0,
            env: MazeEnvConfig::default(),
        }
    }
}

/// Statistics of a level when it ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct LevelStats {
    /// The level.
    pub level: u32,
    /// Training episodes spent on it.
    pub episodes: u64,
    /// Of which reached the goal.
    pub successes: u64,
    /// Successes in the final window.
    pub window_successes: usize,
    /// Episodes in the final window (the window length, unless the cap is smaller).
    pub window_filled: usize,
}

impl LevelStats {
    /// Success rate over the final window.
    pub fn window_success_rate(&self) -> f64 {
        if self.window_filled == 0 {
            0.0
        } else {
            self.window_successes as f64 / self.window_filled as f64
        }
    }
}

/// What [`Curriculum::record`] says after an episode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Event {
    /// Keep training on the current level.
    Continue,
    /// The level was passed; the curriculum moved on to the next level with a fresh
    /// window (or finished, if it was the last).
    Passed(LevelStats),
    /// The level hit the trajectory cap; the curriculum is over.
    GaveUp(LevelStats),
}

/// Outcome of one level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LevelOutcome {
    /// Reached the threshold.
    Passed,
    /// Hit the trajectory cap.
    GaveUp,
}

/// Success of an evaluation on held-out mazes of one level.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EvalRecord {
    /// The evaluated level.
    pub level: u32,
    /// Held-out mazes played (one episode each).
    pub episodes: usize,
    /// Episodes that reached the goal.
    pub successes: usize,
    /// `successes / episodes`.
    pub success_rate: f64,
}

/// The protocol's bookkeeping: current level, success window, caps. Serialisable, so a
/// trainer can checkpoint it with its weights and resume the protocol exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curriculum {
    last_level: u32,
    window: usize,
    threshold: f64,
    cap: u64,
    level: Option<u32>,
    ring: Vec<bool>,
    pos: usize,
    filled: usize,
    window_successes: usize,
    episodes: u64,
    successes: u64,
}

impl Curriculum {
    /// Levels `first..=last`, window, threshold and cap as in [`CurriculumConfig`].
    pub fn new(first: u32, last: u32, window: usize, threshold: f64, cap: u64) -> Result<Self> {
        if first > last {
            return Err(MazeError::InvalidConfig(format!(
                "first level {first} > last level {last}"
            )));
        }
        if window == 0 || cap == 0 {
            return Err(MazeError::InvalidConfig(
                "window and trajectory cap must be at least 1".into(),
            ));
        }
        if !(0.0..=1.0).contains(&threshold) {
            return Err(MazeError::InvalidConfig(format!(
                "threshold must be in [0, 1], got {threshold}"
            )));
        }
        Ok(Curriculum {
            last_level: last,
            window,
            threshold,
            cap,
            level: Some(first),
            ring: vec![false; window],
            pos: 0,
            filled: 0,
            window_successes: 0,
            episodes: 0,
            successes: 0,
        })
    }

    /// The protocol of `config` on `dataset`: levels `first_level..=last_level` (the
    /// highest train difficulty if unset); fails unless every level has train and test
    /// mazes.
    pub fn from_config(config: &CurriculumConfig, dataset: &Dataset) -> Result<Self> {
        let last = match config.last_level {
            Some(l) => l,
            None => *dataset
                .levels(Split::Train)
                .last()
                .ok_or(MazeError::EmptyLevel {
                    split: "train",
                    difficulty: config.first_level,
                })?,
        };
        let curriculum = Curriculum::new(
            config.first_level,
            last,
            config.window,
            config.threshold,
            config.max_trajectories_per_level,
        )?;
        for d in config.first_level..=last {
            for split in [Split::Train, Split::Test] {
                if dataset.indices(split, d).is_empty() {
                    return Err(MazeError::EmptyLevel {
                        split: split.name(),
                        difficulty: d,
                    });
                }
            }
        }
        Ok(curriculum)
    }

    /// The last level.
    pub fn last_level(&self) -> u32 {
        self.last_level
    }

    /// The level to train on, or `None` once the curriculum is over.
    pub fn level(&self) -> Option<u32> {
        self.level
    }

    /// Training episodes on the current level so far.
    pub fn episodes_on_level(&self) -> u64 {
        self.episodes
    }

    /// Successful training episodes on the current level so far.
    pub fn successes_on_level(&self) -> u64 {
        self.successes
    }

    /// Success rate over the (possibly not yet full) window; 0 before any episode.
    pub fn window_success_rate(&self) -> f64 {
        if self.filled == 0 {
            0.0
        } else {
            self.window_successes as f64 / self.filled as f64
        }
    }

    /// Records one finished training episode of the current level. Does nothing (returns
    /// `Continue`) once the curriculum is over.
    pub fn record(&mut self, success: bool) -> Event {
        let Some(level) = self.level else {
            return Event::Continue;
        };
        if self.filled == self.window {
            if self.ring[self.pos] {
                self.window_successes -= 1;
            }
        } else {
            self.filled += 1;
        }
        self.ring[self.pos] = success;
        self.pos = (self.pos + 1) % self.window;
        self.window_successes += success as usize;
        self.episodes += 1;
        self.successes += success as u64;
        let rate = self.window_successes as f64 / self.window as f64;
        let stats = LevelStats {
            level,
            episodes: self.episodes,
            successes: self.successes,
            window_successes: self.window_successes,
            window_filled: self.filled,
        };
        if self.filled == self.window && rate >= self.threshold {
            self.level = (level < self.last_level).then_some(level + 1);
            self.start_level();
            Event::Passed(stats)
        } else if self.episodes >= self.cap {
            self.level = None;
            Event::GaveUp(stats)
        } else {
            Event::Continue
        }
    }

    /// Clears the window and counters for a new level.
    fn start_level(&mut self) {
        self.ring.fill(false);
        self.pos = 0;
        self.filled = 0;
        self.window_successes = 0;
        self.episodes = 0;
        self.successes = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_exactly_when_a_full_window_reaches_the_threshold() {
        let mut c = Curriculum::new(1, 2, 20, 0.95, 1000).unwrap();
        // 19 successes then one failure: 19/20 = 0.95 on the 20th episode.
        for _ in 0..19 {
            assert_eq!(c.record(true), Event::Continue);
        }
        let stats = LevelStats {
            level: 1,
            episodes: 20,
            successes: 19,
            window_successes: 19,
            window_filled: 20,
        };
        assert_eq!(c.record(false), Event::Passed(stats));
        assert_eq!(c.level(), Some(2));
        assert_eq!((c.episodes_on_level(), c.window_success_rate()), (0, 0.0));
    }

    #[test]
    fn window_forgets_old_episodes() {
        let mut c = Curriculum::new(1, 1, 10, 1.0, 1000).unwrap();
        for _ in 0..10 {
            assert_eq!(c.record(false), Event::Continue);
        }
        for i in 0..10 {
            let e = c.record(true);
            if i < 9 {
                assert_eq!(e, Event::Continue);
            } else {
                let stats = LevelStats {
                    level: 1,
                    episodes: 20,
                    successes: 10,
                    window_successes: 10,
                    window_filled: 10,
                };
                assert_eq!(e, Event::Passed(stats));
            }
        }
        assert_eq!(c.level(), None);
    }

    #[test]
    fn gives_up_at_the_cap_and_stops() {
        let mut c = Curriculum::new(1, 5, 10, 0.95, 30).unwrap();
        for _ in 0..29 {
            assert_eq!(c.record(false), Event::Continue);
        }
        let stats = LevelStats {
            level: 1,
            episodes: 30,
            successes: 0,
            window_successes: 0,
            window_filled: 10,
        };
        assert_eq!(c.record(false), Event::GaveUp(stats));
        assert_eq!(c.level(), None);
        assert_eq!(c.record(true), Event::Continue);
    }

    #[test]
    fn bad_parameters_are_rejected() {
        assert!(Curriculum::new(3, 2, 10, 0.9, 10).is_err());
        assert!(Curriculum::new(1, 2, 0, 0.9, 10).is_err());
        assert!(Curriculum::new(1, 2, 10, 1.5, 10).is_err());
    }
}
