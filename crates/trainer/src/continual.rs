//! The continual-maze protocol (seed appendix F) inside PPO's training loop.
//!
//! "The agent is, initially, trained to solve only mazes of difficulty level 1. Once the
//! agent reaches 95% success rate on the last 1,000 sampled episodes of level d, it
//! advances to level d + 1 (without observing level d again). If the agent fails to reach
//! 95% within 1,000,000 trajectories, it is not allowed to progress. After each passed
//! difficulty, the agent is evaluated by computing its success rate on held-out test
//! mazes."
//!
//! How it is wired:
//! - Every training lane is a [`LaneEnv`]: a maze env that, on each reset, draws a train
//!   maze of the curriculum's *current* level, and, when an episode ends, records its
//!   outcome (success = reaching the goal = `terminated`) in the one shared
//!   [`xlvin_maze::Curriculum`]. The switch to level d + 1 therefore happens at the episode
//!   that completes the window, inside a rollout: every later reset is on level d + 1, and
//!   episodes of level d still running in other lanes are not counted for level d + 1.
//!   Lanes step in order, so the bookkeeping is deterministic.
//! - After each iteration, [`Continual`] evaluates the policy (greedy, after that
//!   iteration's updates) on the held-out test mazes of the levels passed during it
//!   (`eval_levels`: every level up to the passed one by default), one episode per maze,
//!   and appends one [`LevelLine`] per ended level to `curriculum.jsonl`.
//! - The run ends when the last level is passed, a level is given up, or PPO's step budget
//!   runs out (the level then stays unfinished). The curriculum's state is saved in every
//!   checkpoint (`checkpoint/curriculum.json`), so `--resume` continues the protocol
//!   exactly where the checkpoint left it.

use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};

use anyhow::Context;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};
use xlvin_envs::{Action, Env, EnvError, Space, Step};
use xlvin_maze::{Curriculum, EvalLevels, EvalRecord, Event, LevelOutcome, MazeEnv, Split};
use xlvin_ppo::{ActorCritic, EvalMode, LearnerProgress, evaluate};

use crate::envs::MazeSource;
use crate::protocol::Protocol;
use crate::records::{ContinualSummary, LevelLine};
use crate::run_dir;

/// File of the per-level records in a run directory.
pub const CURRICULUM_LOG: &str = "curriculum.jsonl";
/// File of the protocol's state inside a checkpoint.
pub const CURRICULUM_STATE: &str = "curriculum.json";

/// What the lanes share: the bookkeeping and the levels that ended since the last look.
#[derive(Debug)]
struct Shared {
    curriculum: Curriculum,
    ended: Vec<Event>,
}

fn lock(shared: &Mutex<Shared>) -> MutexGuard<'_, Shared> {
    // A lane panicking while holding the lock cannot leave the counters half-written (each
    // update is one call), so a poisoned lock is still consistent.
    shared.lock().unwrap_or_else(|p| p.into_inner())
}

/// One training lane of the continual protocol (module docs).
#[derive(Debug)]
pub struct LaneEnv {
    env: MazeEnv,
    shared: Arc<Mutex<Shared>>,
    last_level: u32,
    /// The level of the running episode.
    episode_level: Option<u32>,
}

impl Env for LaneEnv {
    fn id(&self) -> &str {
        self.env.id()
    }

    fn action_space(&self) -> &Space {
        self.env.action_space()
    }

    fn observation_space(&self) -> &Space {
        self.env.observation_space()
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        // Once the curriculum is over the run stops after this iteration; until then the
        // lanes keep playing the last level.
        let level = lock(&self.shared)
            .curriculum
            .level()
            .unwrap_or(self.last_level);
        if self.env.level() != Some(level) {
            self.env
                .set_level(level)
                .map_err(|e| EnvError::Unsupported(format!("curriculum level {level}: {e}")))?;
        }
        self.episode_level = Some(level);
        self.env.reset(seed)
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        let step = self.env.step(action)?;
        if step.terminated || step.truncated {
            let mut shared = lock(&self.shared);
            let current = shared.curriculum.level();
            if current.is_some() && current == self.episode_level {
                match shared.curriculum.record(step.terminated) {
                    Event::Continue => {}
                    ended => shared.ended.push(ended),
                }
            }
            self.episode_level = None;
        }
        Ok(step)
    }

    fn state(&self) -> Result<Vec<f64>, EnvError> {
        self.env.state()
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), EnvError> {
        self.env.set_state(state)
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(self.env.step_limit())
    }
}

/// A maze env that plays a fixed list of dataset entries: `reset(Some(i))` resets onto
/// entry `i` of the list (the held-out evaluation hands out indices as "seeds").
#[derive(Debug)]
struct ListEnv {
    env: MazeEnv,
    entries: Vec<usize>,
}

impl Env for ListEnv {
    fn id(&self) -> &str {
        self.env.id()
    }

    fn action_space(&self) -> &Space {
        self.env.action_space()
    }

    fn observation_space(&self) -> &Space {
        self.env.observation_space()
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        let i = seed.unwrap_or(0) as usize;
        let entry = *self.entries.get(i).ok_or_else(|| {
            EnvError::InvalidState(format!("maze {i} of a list of {}", self.entries.len()))
        })?;
        self.env
            .reset_to_entry(entry)
            .map_err(|e| EnvError::InvalidState(e.to_string()))
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        self.env.step(action)
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(self.env.step_limit())
    }
}

/// Greedy success of `policy` (non-autodiff) on the dataset entries `entries` of `source`,
/// one episode each on up to `lanes` lanes.
pub fn maze_success<M: ActorCritic>(
    policy: &M,
    source: &MazeSource,
    entries: &[usize],
    lanes: usize,
    device: &Device,
) -> anyhow::Result<xlvin_ppo::EvalReport> {
    // Any selection serves: every reset picks its entry directly.
    let split = entries
        .first()
        .map_or(Split::Test, |&i| source.dataset.entries()[i].split);
    let envs = (0..lanes.min(entries.len()).max(1))
        .map(|_| {
            Ok(Box::new(ListEnv {
                env: source.env(split, None)?,
                entries: entries.to_vec(),
            }) as Box<dyn Env + Send>)
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let seeds: Vec<u64> = (0..entries.len() as u64).collect();
    Ok(evaluate(policy, envs, &seeds, EvalMode::Greedy, 0, device)?)
}

/// Held-out success of `policy` on the test mazes of `level` (at most `max_mazes`, in
/// dataset order).
pub fn held_out_success<M: ActorCritic>(
    policy: &M,
    source: &MazeSource,
    level: u32,
    max_mazes: Option<usize>,
    lanes: usize,
    device: &Device,
) -> anyhow::Result<EvalRecord> {
    let all = source.dataset.indices(Split::Test, level);
    let n = max_mazes.map_or(all.len(), |m| m.min(all.len()));
    if n == 0 {
        anyhow::bail!(
            "{} has no held-out test mazes of difficulty {level}",
            source.origin
        );
    }
    let report = maze_success(policy, source, &all[..n], lanes, device)?;
    let successes = report.terminated.iter().filter(|&&t| t).count();
    Ok(EvalRecord {
        level,
        episodes: n,
        successes,
        success_rate: successes as f64 / n as f64,
    })
}

/// The protocol's state saved with every checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct SavedState {
    curriculum: Curriculum,
    level_start_steps: u64,
    level_start_s: f64,
    lines: Vec<LevelLine>,
}

fn read_state(checkpoint: &Path) -> anyhow::Result<SavedState> {
    let path = checkpoint.join(CURRICULUM_STATE);
    serde_json::from_str(
        &fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?,
    )
    .with_context(|| format!("parsing {}", path.display()))
}

/// The curriculum as the last checkpoint of the run directory `dir` left it (the run
/// checkpoints at its end, so for a finished run: the level it stopped on, with that
/// level's episodes and success window).
pub fn read_final_curriculum(dir: &Path) -> anyhow::Result<Curriculum> {
    Ok(read_state(&dir.join(run_dir::CHECKPOINT))?.curriculum)
}

/// The continual-maze protocol of one run (module docs).
#[derive(Debug)]
pub struct Continual {
    source: Arc<MazeSource>,
    shared: Arc<Mutex<Shared>>,
    first_level: u32,
    last_level: u32,
    eval_lanes: usize,
    log: PathBuf,
    lines: Vec<LevelLine>,
    level_start_steps: u64,
    level_start_s: f64,
}

impl Continual {
    /// The protocol of `source` for a run in `dir`, evaluating on `eval_lanes` lanes.
    pub fn new(source: Arc<MazeSource>, dir: &Path, eval_lanes: usize) -> anyhow::Result<Self> {
        let config = source.section.curriculum();
        let curriculum = Curriculum::from_config(&config, &source.dataset)
            .with_context(|| format!("[maze] protocol on the dataset {}", source.origin))?;
        Ok(Self {
            first_level: config.first_level,
            last_level: curriculum.last_level(),
            shared: Arc::new(Mutex::new(Shared {
                curriculum,
                ended: Vec::new(),
            })),
            source,
            eval_lanes,
            log: dir.join(CURRICULUM_LOG),
            lines: Vec::new(),
            level_start_steps: 0,
            level_start_s: 0.0,
        })
    }

    /// `lanes` training environments bound to this protocol.
    pub fn lane_envs(&self, lanes: usize) -> anyhow::Result<Vec<Box<dyn Env + Send>>> {
        let first = lock(&self.shared)
            .curriculum
            .level()
            .unwrap_or(self.last_level);
        (0..lanes)
            .map(|_| {
                Ok(Box::new(LaneEnv {
                    env: self.source.env(Split::Train, Some(first))?,
                    shared: self.shared.clone(),
                    last_level: self.last_level,
                    episode_level: None,
                }) as Box<dyn Env + Send>)
            })
            .collect()
    }

    /// The level being trained (`None` once the curriculum is over).
    pub fn level(&self) -> Option<u32> {
        lock(&self.shared).curriculum.level()
    }

    /// The levels to evaluate after passing `level`.
    fn eval_levels(&self, level: u32) -> std::ops::RangeInclusive<u32> {
        match self.source.section.eval_levels {
            EvalLevels::Passed => level..=level,
            EvalLevels::UpToPassed => self.first_level..=level,
            EvalLevels::All => self.first_level..=self.last_level,
        }
    }

    /// The summary of the run so far.
    pub fn summary(&self) -> ContinualSummary {
        let highest_passed = self
            .lines
            .iter()
            .filter(|l| l.outcome == LevelOutcome::Passed)
            .map(|l| l.level)
            .max();
        ContinualSummary {
            levels: self.lines.clone(),
            highest_passed,
            completed: highest_passed == Some(self.last_level),
            unfinished_level: lock(&self.shared).curriculum.level(),
        }
    }

    fn append(&self, line: &LevelLine) -> anyhow::Result<()> {
        let file = OpenOptions::new()
            .append(true)
            .create(true)
            .open(&self.log)
            .with_context(|| format!("opening {}", self.log.display()))?;
        let mut w = BufWriter::new(file);
        writeln!(w, "{}", serde_json::to_string(line)?)?;
        w.flush()?;
        Ok(())
    }
}

impl<M: ActorCritic> Protocol<M> for Continual {
    fn is_over(&self) -> bool {
        lock(&self.shared).curriculum.level().is_none()
    }

    fn start(&mut self, checkpoint: Option<&Path>) -> anyhow::Result<()> {
        let Some(checkpoint) = checkpoint else {
            File::create(&self.log).with_context(|| format!("creating {}", self.log.display()))?;
            return Ok(());
        };
        let saved = read_state(checkpoint)?;
        {
            let mut shared = lock(&self.shared);
            shared.curriculum = saved.curriculum;
            shared.ended.clear();
        }
        self.level_start_steps = saved.level_start_steps;
        self.level_start_s = saved.level_start_s;
        self.lines = saved.lines;
        // The log as the checkpoint knew it (lines written after it are replayed).
        crate::run_dir::write_jsonl(&self.log, &self.lines)
    }

    fn after_iteration(
        &mut self,
        model: &M,
        progress: &LearnerProgress,
        device: &Device,
    ) -> anyhow::Result<()> {
        let ended = std::mem::take(&mut lock(&self.shared).ended);
        if ended.is_empty() {
            return Ok(());
        }
        let policy = model.valid();
        for event in ended {
            let (stats, outcome) = match event {
                Event::Passed(s) => (s, LevelOutcome::Passed),
                Event::GaveUp(s) => (s, LevelOutcome::GaveUp),
                Event::Continue => continue,
            };
            let t0 = std::time::Instant::now();
            let mut eval = Vec::new();
            if outcome == LevelOutcome::Passed {
                for level in self.eval_levels(stats.level) {
                    eval.push(held_out_success(
                        &policy,
                        &self.source,
                        level,
                        self.source.section.max_eval_mazes,
                        self.eval_lanes,
                        device,
                    )?);
                }
            }
            let line = LevelLine {
                level: stats.level,
                outcome,
                train_episodes: stats.episodes,
                train_successes: stats.successes,
                window_success_rate: stats.window_success_rate(),
                env_steps: progress.env_steps - self.level_start_steps,
                train_s: progress.elapsed_s - self.level_start_s,
                iteration: progress.iteration,
                total_env_steps: progress.env_steps,
                eval,
                eval_s: t0.elapsed().as_secs_f64(),
            };
            self.level_start_steps = progress.env_steps;
            self.level_start_s = progress.elapsed_s;
            self.append(&line)?;
            self.lines.push(line);
        }
        Ok(())
    }

    fn save(&self, checkpoint: &Path) -> anyhow::Result<()> {
        let state = SavedState {
            curriculum: lock(&self.shared).curriculum.clone(),
            level_start_steps: self.level_start_steps,
            level_start_s: self.level_start_s,
            lines: self.lines.clone(),
        };
        let path = checkpoint.join(CURRICULUM_STATE);
        fs::write(&path, serde_json::to_string_pretty(&state)? + "\n")
            .with_context(|| format!("writing {}", path.display()))
    }

    fn summary(&self) -> Option<ContinualSummary> {
        Some(Continual::summary(self))
    }
}
