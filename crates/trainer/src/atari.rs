//! Atari games in the trainer: `--env FreewayNoFrameskip-v4` and the other ids of
//! `xlvin-atari`, behind this crate's `atari` feature (xlvin-atari links the Arcade
//! Learning Environment and is GPL-2.0-only; README, "Licence").
//!
//! The training lanes step the games with the training wrappers
//! (`xlvin_atari::AtariOptions::training`: a lost life ends the episode, rewards clipped to
//! their sign, FIRE on reset), as PytorchRL's `make_vec_envs` does for the paper's PPO; the
//! evaluation plays whole games with Gymnasium's defaults (unclipped, all lives). So
//! `episodes.jsonl` holds what PPO learns from (one line per life, clipped returns), and
//! [`GameScores`], the run's protocol, writes every finished training game's **unclipped
//! score** to `games.jsonl` (`{"iteration", "env_steps", "lane", "score", "steps",
//! "frames", "truncated"}`) and its summary to `summary.json` (`games`): the numbers the
//! paper's Atari curves plot.
//!
//! Resuming cuts `games.jsonl` back to the checkpoint; a game that was running when the
//! run was interrupted restarts (its partial score is not recorded).

use std::path::Path;

use serde::{Deserialize, Serialize};
use xlvin_envs::Env;

use crate::error::TrainerError;
use crate::records::GamesSummary;

/// The `[atari]` table: the environment's settings, each defaulting to xlvin-atari's
/// (`AtariOptions::training()` for the training lanes, `AtariOptions::default()`, i.e.
/// Gymnasium's, for evaluation). The three training wrappers apply to the training lanes
/// only; evaluation always plays whole, unclipped games.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AtariSection {
    /// Up to this many no-op frames after a reset (default 30).
    pub noop_max: Option<u32>,
    /// Frames per agent step (default 4).
    pub frame_skip: Option<u32>,
    /// Episode frames after which a game is truncated (default 108,000).
    pub max_episode_frames: Option<u32>,
    /// Training lanes: a lost life ends the episode (default true).
    pub episodic_life: Option<bool>,
    /// Training lanes: rewards clipped to their sign (default true).
    pub clip_rewards: Option<bool>,
    /// Training lanes: FIRE on reset for games that need it (default true).
    pub fire_reset: Option<bool>,
}

/// An Atari experiment's environment: the game and its `[atari]` table.
#[derive(Debug, Clone, PartialEq)]
pub struct AtariSource {
    /// The id, `<Game>NoFrameskip-v4`.
    pub id: String,
    /// The `[atari]` table.
    pub section: AtariSection,
}

/// File of the finished training games (one JSON line each).
pub const GAMES_FILE: &str = "games.jsonl";

/// Games a [`GamesSummary`] averages over at the end of a run.
pub const LAST_GAMES: usize = 100;

#[cfg(feature = "atari")]
mod enabled {
    use super::*;
    use anyhow::Context;
    use std::fs::{self, File, OpenOptions};
    use std::io::{BufRead, BufReader, BufWriter, Write};
    use std::path::PathBuf;
    use xlvin_atari::{AtariOptions, GameMonitor, GameRecord};
    use xlvin_ppo::{ActorCritic, LearnerProgress};

    /// One line of [`GAMES_FILE`].
    #[derive(Debug, Clone, Serialize, Deserialize)]
    struct GameLine {
        iteration: usize,
        env_steps: u64,
        lane: usize,
        score: f64,
        steps: u64,
        frames: u64,
        truncated: bool,
    }

    /// What a checkpoint keeps of [`GameScores`] (one line per game, so also the games).
    #[derive(Debug, Serialize, Deserialize)]
    struct GamesState {
        /// Lines of [`GAMES_FILE`] written when the checkpoint was saved.
        lines: usize,
    }

    const STATE_FILE: &str = "games.json";

    /// The options of the training lanes (`training`) or of evaluation.
    fn options(section: &AtariSection, training: bool) -> AtariOptions {
        let base = if training {
            AtariOptions::training()
        } else {
            AtariOptions::default()
        };
        let wrapper = |set: Option<bool>, default: bool| training && set.unwrap_or(default);
        AtariOptions {
            noop_max: section.noop_max.unwrap_or(base.noop_max),
            frame_skip: section.frame_skip.unwrap_or(base.frame_skip),
            max_episode_frames: section
                .max_episode_frames
                .unwrap_or(base.max_episode_frames),
            episodic_life: wrapper(section.episodic_life, base.episodic_life),
            clip_rewards: wrapper(section.clip_rewards, base.clip_rewards),
            fire_reset: wrapper(section.fire_reset, base.fire_reset),
        }
    }

    /// Checks that `id` is one of xlvin-atari's games (the error lists them).
    pub fn check_id(id: &str) -> Result<(), TrainerError> {
        match xlvin_atari::game(id) {
            Some(_) => Ok(()),
            None => Err(TrainerError::Config(format!(
                "unknown Atari environment id {id:?} (known: {})",
                xlvin_atari::ids().collect::<Vec<_>>().join(", ")
            ))),
        }
    }

    /// An evaluation environment: whole games, unclipped (Gymnasium's defaults unless
    /// `[atari]` changes the no-ops, the frame skip or the frame limit).
    pub fn make_eval(source: &AtariSource) -> anyhow::Result<Box<dyn Env + Send>> {
        xlvin_atari::make(&source.id, options(&source.section, false))
            .map_err(|e| anyhow::anyhow!("{}: {e}", source.id))
    }

    /// `lanes` training environments (the training wrappers) and the protocol that records
    /// their games into `dir`.
    pub fn training_lanes(
        source: &AtariSource,
        lanes: usize,
        dir: &Path,
    ) -> anyhow::Result<(Vec<Box<dyn Env + Send>>, GameScores)> {
        let mut envs: Vec<Box<dyn Env + Send>> = Vec::with_capacity(lanes);
        let mut monitors = Vec::with_capacity(lanes);
        let opts = options(&source.section, true);
        for _ in 0..lanes {
            let env = xlvin_atari::AtariEnv::new(&source.id, opts.clone())
                .map_err(|e| anyhow::anyhow!("{}: {e}", source.id))?;
            monitors.push(env.monitor());
            envs.push(Box::new(env));
        }
        Ok((
            envs,
            GameScores {
                monitors,
                path: dir.join(GAMES_FILE),
                lines: 0,
                games: 0,
                last: Vec::with_capacity(LAST_GAMES),
                best: None,
                drained: Vec::new(),
            },
        ))
    }

    /// The protocol of an Atari run: records the unclipped score of every finished
    /// training game (see the [module docs](super)).
    #[derive(Debug)]
    pub struct GameScores {
        monitors: Vec<GameMonitor>,
        path: PathBuf,
        lines: usize,
        games: u64,
        /// The scores of the last [`LAST_GAMES`] games, oldest first.
        last: Vec<f64>,
        best: Option<f64>,
        drained: Vec<GameRecord>,
    }

    impl GameScores {
        fn note(&mut self, score: f64) {
            self.games += 1;
            if self.last.len() == LAST_GAMES {
                self.last.remove(0);
            }
            self.last.push(score);
            self.best = Some(self.best.map_or(score, |b| b.max(score)));
        }
    }

    impl<M: ActorCritic> crate::protocol::Protocol<M> for GameScores {
        fn start(&mut self, checkpoint: Option<&Path>) -> anyhow::Result<()> {
            let Some(ckpt) = checkpoint else {
                if self.path.exists() {
                    fs::remove_file(&self.path)
                        .with_context(|| format!("removing {}", self.path.display()))?;
                }
                return Ok(());
            };
            let state_path = ckpt.join(STATE_FILE);
            let state: GamesState = serde_json::from_str(
                &fs::read_to_string(&state_path)
                    .with_context(|| format!("reading {}", state_path.display()))?,
            )
            .with_context(|| format!("parsing {}", state_path.display()))?;
            // Keep the lines the checkpoint had seen, and rebuild the running summary.
            let mut kept = Vec::with_capacity(state.lines);
            if self.path.exists() {
                let file = File::open(&self.path)
                    .with_context(|| format!("reading {}", self.path.display()))?;
                for line in BufReader::new(file).lines().take(state.lines) {
                    kept.push(line?);
                }
            }
            if kept.len() != state.lines {
                anyhow::bail!(
                    "{} holds {} games, the checkpoint recorded {}",
                    self.path.display(),
                    kept.len(),
                    state.lines
                );
            }
            for line in &kept {
                let g: GameLine = serde_json::from_str(line)
                    .with_context(|| format!("a line of {}", self.path.display()))?;
                self.note(g.score);
            }
            let mut text = kept.join("\n");
            if !text.is_empty() {
                text.push('\n');
            }
            fs::write(&self.path, text)
                .with_context(|| format!("rewriting {}", self.path.display()))?;
            self.lines = state.lines;
            Ok(())
        }

        fn after_iteration(
            &mut self,
            _model: &M,
            progress: &LearnerProgress,
            _device: &burn::tensor::Device,
        ) -> anyhow::Result<()> {
            let file = OpenOptions::new()
                .create(true)
                .append(true)
                .open(&self.path)
                .with_context(|| format!("opening {}", self.path.display()))?;
            let mut out = BufWriter::new(file);
            // The buffer is taken out for the loop, which records into `self`.
            let mut drained = std::mem::take(&mut self.drained);
            for lane in 0..self.monitors.len() {
                drained.clear();
                self.monitors[lane].drain_into(&mut drained);
                for r in &drained {
                    let line = GameLine {
                        iteration: progress.iteration,
                        env_steps: progress.env_steps,
                        lane,
                        score: r.score,
                        steps: r.steps,
                        frames: r.frames,
                        truncated: r.truncated,
                    };
                    writeln!(out, "{}", serde_json::to_string(&line)?)?;
                    self.lines += 1;
                    self.note(r.score);
                }
            }
            self.drained = drained;
            out.flush()?;
            Ok(())
        }

        fn save(&self, checkpoint: &Path) -> anyhow::Result<()> {
            let state = GamesState { lines: self.lines };
            let path = checkpoint.join(STATE_FILE);
            fs::write(&path, serde_json::to_string(&state)?)
                .with_context(|| format!("writing {}", path.display()))
        }

        fn games(&self) -> Option<GamesSummary> {
            let n = self.last.len();
            Some(GamesSummary {
                games: self.games,
                last_mean_score: (n > 0).then(|| self.last.iter().sum::<f64>() / n as f64),
                last_games: n,
                best_score: self.best,
            })
        }
    }
}

#[cfg(not(feature = "atari"))]
mod enabled {
    use super::*;

    fn disabled(id: &str) -> String {
        format!(
            "{id} is an Atari game: this build of the trainer has no Atari environments (build with the `atari` feature, on in `cargo xtask` by default)"
        )
    }

    /// Refuses every Atari id: the feature is off.
    pub fn check_id(id: &str) -> Result<(), TrainerError> {
        Err(TrainerError::Config(disabled(id)))
    }

    /// Refuses: the feature is off.
    pub fn make_eval(source: &AtariSource) -> anyhow::Result<Box<dyn Env + Send>> {
        anyhow::bail!(disabled(&source.id))
    }

    /// Refuses: the feature is off.
    pub fn training_lanes(
        source: &AtariSource,
        _lanes: usize,
        _dir: &Path,
    ) -> anyhow::Result<(Vec<Box<dyn Env + Send>>, GameScores)> {
        anyhow::bail!(disabled(&source.id))
    }

    /// Without the feature no Atari run starts; the type exists for the run loop's match.
    #[derive(Debug)]
    pub struct GameScores;

    impl<M: xlvin_ppo::ActorCritic> crate::protocol::Protocol<M> for GameScores {}
}

pub use enabled::{GameScores, check_id, make_eval, training_lanes};
