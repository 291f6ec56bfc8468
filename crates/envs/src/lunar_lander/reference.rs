//! Replaying Gymnasium's recorded LunarLander episodes and measuring how far ours drift.
//!
//! The reference files (the Gymnasium reference recordings `trajectories/LunarLander-v3*.json`,
//! made with gymnasium 1.4.0, numpy 2.4.6 and pybox2d 2.3.10; trimmed copies in
//! `crates/envs/tests/fixtures/`) hold, per episode, the seed, the random draws
//! of `reset` (`reset_info`: raw terrain heights, initial force, the dispersion pair of
//! the step inside `reset`), the actions, and after every step the observation, reward,
//! flags and Box2D body states. [`replay_file`] rebuilds each episode's world, checks that
//! `reset(seed)` draws exactly the recorded terrain and force (our numpy PCG64 port),
//! replays the actions, and reports per step how far our observation is from
//! Gymnasium's. Box2D 2.3 (C++, float32) and box2d-rs (a port of 2.4.1) differ in their
//! solvers, so the trajectories drift apart; the report says when, it does not hide it.
//!
//! [`Report::line`] condenses a file's report into the one line
//! `cargo xtask replay-reference` prints ([`LunarReport`]): drift is reported, not failed;
//! a recorded episode setup (terrain, initial force) that we do not redraw exactly fails.

use std::path::Path;

use serde::Deserialize;

use crate::core::{Action, Env, EnvError};

use super::consts::CHUNKS;
use super::{EpisodeSetup, LunarLander, LunarLanderConfig};

/// Default tolerance on the observation, per element (absolute).
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// Why a reference file could not be replayed.
#[derive(Debug, thiserror::Error)]
pub enum ReferenceError {
    /// The file could not be read.
    #[error("cannot read reference file {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is not JSON of the expected shape.
    #[error("reference file {path} is not a LunarLander trajectory file: {source}")]
    Json {
        /// The file.
        path: String,
        /// The cause.
        source: serde_json::Error,
    },
    /// The file parses but its content is inconsistent.
    #[error("reference file {path}: {message}")]
    Format {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The environment refused a recorded action or state.
    #[error("replaying {path}, episode with seed {seed}: {source}")]
    Env {
        /// The file.
        path: String,
        /// The episode's seed.
        seed: u64,
        /// The environment's error.
        source: EnvError,
    },
}

/// The part of a reference file that replaying needs.
#[derive(Debug, Clone, Deserialize)]
pub struct ReferenceFile {
    /// `LunarLander-v3`.
    pub env_id: String,
    /// Keyword arguments of `gym.make` (`continuous`, ...).
    #[serde(default)]
    pub make_kwargs: serde_json::Map<String, serde_json::Value>,
    /// Episodes of random actions.
    #[serde(default)]
    pub episodes: Vec<ReferenceEpisode>,
    /// Episodes of a feedback policy (landings).
    #[serde(default)]
    pub policy_episodes: Vec<ReferenceEpisode>,
}

/// One recorded episode.
#[derive(Debug, Clone, Deserialize)]
pub struct ReferenceEpisode {
    /// The seed of `reset(seed=...)`.
    pub seed: u64,
    /// The observation `reset` returned.
    pub initial_observation: Vec<f64>,
    /// The random draws of `reset`.
    pub reset_info: ResetInfo,
    /// The actions taken (an integer, or `[main, lateral]`).
    pub actions: Vec<serde_json::Value>,
    /// What every step returned.
    pub steps: Vec<ReferenceStep>,
    /// Recorded episode length (may exceed `steps.len()` in a trimmed fixture).
    pub length: usize,
    /// Recorded return.
    #[serde(rename = "return")]
    pub episode_return: f64,
    /// `terminated`, `truncated` or `step_cap`.
    pub ended_by: String,
}

/// `reset_info` of an episode.
#[derive(Debug, Clone, Deserialize)]
pub struct ResetInfo {
    /// The 12 raw heights `uniform(0, H/2, size=12)`.
    pub terrain_heights_raw: Vec<f64>,
    /// `smooth_y` as Gymnasium computed it.
    #[serde(default)]
    pub smooth_y: Vec<f64>,
    /// The initial force.
    pub initial_force: Vec<f64>,
    /// The dispersion pair `uniform(-1, 1)` of the step inside `reset`.
    #[serde(default)]
    pub dispersion_of_reset_step: Vec<f64>,
}

/// One recorded step.
#[derive(Debug, Clone, Deserialize)]
pub struct ReferenceStep {
    /// Observation after the step (float32 values, widened).
    pub obs: Vec<f64>,
    /// Reward of the step.
    pub reward: f64,
    /// `terminated` flag.
    pub terminated: bool,
    /// `truncated` flag.
    #[serde(default)]
    pub truncated: bool,
}

/// How one replayed episode compares with Gymnasium's.
#[derive(Debug, Clone, serde::Serialize)]
pub struct EpisodeReport {
    /// `random` (from `episodes`) or `policy` (from `policy_episodes`).
    pub kind: String,
    /// The episode's seed.
    pub seed: u64,
    /// Whether `reset(seed)` drew exactly the recorded terrain heights, initial force and
    /// reset-step dispersion (bit for bit).
    pub setup_matches: bool,
    /// Largest absolute difference of the observation returned by `reset`.
    pub initial_obs_max_abs_dev: f64,
    /// Steps recorded in the file (replayed at most).
    pub recorded_steps: usize,
    /// Steps replayed (fewer when our episode ended first).
    pub replayed_steps: usize,
    /// Number of leading steps whose observation is within the tolerance of Gymnasium's,
    /// element by element (the reset observation excluded).
    pub steps_within_tolerance: usize,
    /// First step (1-based) whose observation deviates by more than the tolerance.
    pub first_divergent_step: Option<usize>,
    /// Per step, the largest absolute difference over the 8 observation elements.
    pub obs_max_abs_dev: Vec<f64>,
    /// Per step, the absolute reward difference.
    pub reward_abs_dev: Vec<f64>,
    /// Gymnasium's return over the replayed steps.
    pub recorded_return: f64,
    /// Our return over the replayed steps.
    pub replayed_return: f64,
    /// Whether our episode ended exactly when and how Gymnasium's did (for trimmed files:
    /// neither ended within the recorded steps, or both did on the same step).
    pub ending_matches: bool,
    /// How Gymnasium's episode ended (`terminated`, `truncated`, `step_cap`).
    pub recorded_ended_by: String,
    /// Our ending: `terminated` at a step, or `running` after the last recorded step.
    pub replayed_ended_by: String,
}

/// Summary over all episodes of a file.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ReportSummary {
    /// Episodes replayed.
    pub episodes: usize,
    /// Episodes whose `reset(seed)` drew the recorded setup exactly.
    pub setups_matching: usize,
    /// Smallest `steps_within_tolerance` over the episodes.
    pub min_steps_within_tolerance: usize,
    /// Mean `steps_within_tolerance`.
    pub mean_steps_within_tolerance: f64,
    /// Largest initial-observation deviation.
    pub max_initial_obs_dev: f64,
    /// Episodes whose ending matched.
    pub endings_matching: usize,
}

/// The replay report of one reference file; serialises to JSON.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Report {
    /// The file replayed.
    pub file: String,
    /// Its environment id.
    pub env_id: String,
    /// Whether the continuous variant was replayed.
    pub continuous: bool,
    /// The tolerance used (absolute, per observation element).
    pub tolerance: f64,
    /// Per episode.
    pub episodes: Vec<EpisodeReport>,
    /// Over all episodes.
    pub summary: ReportSummary,
}

/// A file's line of `cargo xtask replay-reference` (and its JSON object there).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LunarReport {
    /// Episodes replayed.
    pub episodes: usize,
    /// Steps replayed over all episodes.
    pub steps: usize,
    /// Largest observation deviation of any replayed step.
    pub max_obs_dev: f64,
    /// Largest reward deviation of any replayed step.
    pub max_reward_dev: f64,
    /// The tolerance used.
    pub tolerance: f64,
    /// Smallest number of leading steps within the tolerance, over the episodes.
    pub min_steps_within_tolerance: usize,
    /// Mean number of leading steps within the tolerance.
    pub mean_steps_within_tolerance: f64,
    /// Episodes whose `reset(seed)` drew the recorded setup exactly.
    pub setups_matching: usize,
    /// Episodes whose ending matched.
    pub endings_matching: usize,
    /// Whether every episode's setup matched (drift alone does not fail).
    pub passed: bool,
}

impl Report {
    /// The id this file is listed under: its env id, with `-continuous` appended for the
    /// continuous variant.
    pub fn label(&self) -> String {
        if self.continuous {
            format!("{}-continuous", self.env_id)
        } else {
            self.env_id.clone()
        }
    }

    /// The report condensed into one line; it passes when every episode's `reset(seed)`
    /// drew Gymnasium's setup.
    pub fn line(&self) -> LunarReport {
        let steps = self.episodes.iter().map(|e| e.replayed_steps).sum();
        let max_of = |f: fn(&EpisodeReport) -> &Vec<f64>| {
            self.episodes
                .iter()
                .flat_map(|e| f(e).iter().copied())
                .fold(0.0_f64, f64::max)
        };
        LunarReport {
            episodes: self.summary.episodes,
            steps,
            max_obs_dev: max_of(|e| &e.obs_max_abs_dev),
            max_reward_dev: max_of(|e| &e.reward_abs_dev),
            tolerance: self.tolerance,
            min_steps_within_tolerance: self.summary.min_steps_within_tolerance,
            mean_steps_within_tolerance: self.summary.mean_steps_within_tolerance,
            setups_matching: self.summary.setups_matching,
            endings_matching: self.summary.endings_matching,
            passed: self.summary.setups_matching == self.summary.episodes,
        }
    }
}

/// Replays every episode of a reference file with [`DEFAULT_TOLERANCE`].
pub fn replay_file(path: impl AsRef<Path>) -> Result<Report, ReferenceError> {
    replay_file_with_tolerance(path, DEFAULT_TOLERANCE)
}

/// Replays every episode of a reference file; `tolerance` bounds each observation
/// element's absolute deviation.
pub fn replay_file_with_tolerance(
    path: impl AsRef<Path>,
    tolerance: f64,
) -> Result<Report, ReferenceError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| ReferenceError::Io {
        path: name.clone(),
        source,
    })?;
    let file: ReferenceFile =
        serde_json::from_str(&text).map_err(|source| ReferenceError::Json {
            path: name.clone(),
            source,
        })?;
    replay(&file, &name, tolerance)
}

/// Replays a parsed reference file (`name` labels errors and the report).
pub fn replay(file: &ReferenceFile, name: &str, tolerance: f64) -> Result<Report, ReferenceError> {
    let format_err = |message: String| ReferenceError::Format {
        path: name.to_string(),
        message,
    };
    if !file.env_id.starts_with("LunarLander-") {
        return Err(format_err(format!(
            "env_id is {:?}, not LunarLander",
            file.env_id
        )));
    }
    let continuous = file
        .make_kwargs
        .get("continuous")
        .and_then(|v| v.as_bool())
        .unwrap_or(false);
    let config = LunarLanderConfig {
        continuous,
        ..LunarLanderConfig::default()
    };
    let mut env =
        LunarLander::with_id(&file.env_id, config).map_err(|e| format_err(e.to_string()))?;

    let mut episodes = Vec::new();
    let tagged = file
        .episodes
        .iter()
        .map(|e| ("random", e))
        .chain(file.policy_episodes.iter().map(|e| ("policy", e)));
    for (kind, ep) in tagged {
        let rep = replay_episode(&mut env, ep, kind, tolerance).map_err(|e| match e {
            EpisodeFailure::Format(m) => format_err(format!("episode with seed {}: {m}", ep.seed)),
            EpisodeFailure::Env(source) => ReferenceError::Env {
                path: name.to_string(),
                seed: ep.seed,
                source,
            },
        })?;
        episodes.push(rep);
    }
    if episodes.is_empty() {
        return Err(format_err("no episodes".into()));
    }
    let n = episodes.len();
    let summary = ReportSummary {
        episodes: n,
        setups_matching: episodes.iter().filter(|e| e.setup_matches).count(),
        min_steps_within_tolerance: episodes
            .iter()
            .map(|e| e.steps_within_tolerance)
            .min()
            .unwrap_or(0),
        mean_steps_within_tolerance: episodes
            .iter()
            .map(|e| e.steps_within_tolerance as f64)
            .sum::<f64>()
            / n as f64,
        max_initial_obs_dev: episodes
            .iter()
            .map(|e| e.initial_obs_max_abs_dev)
            .fold(0.0, f64::max),
        endings_matching: episodes.iter().filter(|e| e.ending_matches).count(),
    };
    Ok(Report {
        file: name.to_string(),
        env_id: file.env_id.clone(),
        continuous,
        tolerance,
        episodes,
        summary,
    })
}

enum EpisodeFailure {
    Format(String),
    Env(EnvError),
}

impl From<EnvError> for EpisodeFailure {
    fn from(e: EnvError) -> Self {
        EpisodeFailure::Env(e)
    }
}

fn max_abs_dev(ours: &[f32], theirs: &[f64]) -> f64 {
    ours.iter()
        .zip(theirs)
        .map(|(a, b)| (f64::from(*a) - b).abs())
        .fold(0.0, f64::max)
}

fn replay_episode(
    env: &mut LunarLander,
    ep: &ReferenceEpisode,
    kind: &str,
    tolerance: f64,
) -> Result<EpisodeReport, EpisodeFailure> {
    let info = &ep.reset_info;
    if info.terrain_heights_raw.len() != CHUNKS + 1 || info.initial_force.len() != 2 {
        return Err(EpisodeFailure::Format(format!(
            "reset_info needs {} terrain heights and a 2-vector force",
            CHUNKS + 1
        )));
    }
    if ep.initial_observation.len() != 8 || ep.steps.iter().any(|s| s.obs.len() != 8) {
        return Err(EpisodeFailure::Format(
            "observations must have 8 elements".into(),
        ));
    }
    if ep.actions.len() < ep.steps.len() {
        return Err(EpisodeFailure::Format(format!(
            "{} actions for {} steps",
            ep.actions.len(),
            ep.steps.len()
        )));
    }

    // Seed as Gymnasium did; the drawn setup must be the recorded one.
    env.reset(Some(ep.seed))?;
    let drawn = env.setup().clone();
    let mut heights = [0.0; CHUNKS + 1];
    heights.copy_from_slice(&info.terrain_heights_raw);
    let recorded_disp = info.dispersion_of_reset_step.as_slice();
    // serde_json's float parser may be off by an ulp; compare to 1e-12 relative.
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0);
    let d = env.reset_dispersion();
    let disp_matches = recorded_disp.is_empty()
        || (recorded_disp.len() == 2
            && same(d[0], recorded_disp[0])
            && same(d[1], recorded_disp[1]));
    let setup_matches = drawn
        .terrain_heights_raw
        .iter()
        .zip(&heights)
        .all(|(a, b)| same(*a, *b))
        && same(drawn.initial_force[0], info.initial_force[0])
        && same(drawn.initial_force[1], info.initial_force[1])
        && disp_matches;
    if !setup_matches {
        // Fall back to the recorded draws (later dispersions then come from our stream).
        let mut dispersions = Vec::new();
        if recorded_disp.len() == 2 {
            dispersions.push([recorded_disp[0], recorded_disp[1]]);
        }
        env.reset_with_setup(EpisodeSetup {
            terrain_heights_raw: heights,
            initial_force: [info.initial_force[0], info.initial_force[1]],
            wind_torque_idx: None,
            dispersions,
        })?;
    }
    let initial_obs_max_abs_dev = max_abs_dev(env.observation(), &ep.initial_observation);

    let mut obs_dev = Vec::with_capacity(ep.steps.len());
    let mut reward_dev = Vec::with_capacity(ep.steps.len());
    let mut first_divergent_step = None;
    let (mut recorded_return, mut replayed_return) = (0.0, 0.0);
    let mut ours_terminated_at = None;
    for (t, (rec, act)) in ep.steps.iter().zip(&ep.actions).enumerate() {
        let step = match act {
            serde_json::Value::Number(n) => {
                let a = n
                    .as_u64()
                    .ok_or_else(|| EpisodeFailure::Format(format!("action {n} is not an index")))?;
                env.step(Action::Discrete(a as usize))?
            }
            serde_json::Value::Array(v) => {
                let mut a = [0.0f32; 2];
                if v.len() != 2 {
                    return Err(EpisodeFailure::Format(format!(
                        "continuous action {act} is not a pair"
                    )));
                }
                for (slot, x) in a.iter_mut().zip(v) {
                    *slot = x.as_f64().ok_or_else(|| {
                        EpisodeFailure::Format(format!("action {act} is not numeric"))
                    })? as f32;
                }
                env.step(Action::Continuous(&a))?
            }
            other => {
                return Err(EpisodeFailure::Format(format!(
                    "action {other} is neither an index nor a pair"
                )));
            }
        };
        let dev = max_abs_dev(step.observation, &rec.obs);
        obs_dev.push(dev);
        reward_dev.push((step.reward - rec.reward).abs());
        recorded_return += rec.reward;
        replayed_return += step.reward;
        if first_divergent_step.is_none() && (dev > tolerance || dev.is_nan()) {
            first_divergent_step = Some(t + 1);
        }
        if step.terminated {
            ours_terminated_at = Some(t + 1);
            break;
        }
    }
    let replayed_steps = obs_dev.len();
    let steps_within_tolerance = first_divergent_step.map_or(replayed_steps, |s| s - 1);
    let recorded_terminated_at = ep.steps.iter().position(|s| s.terminated).map(|i| i + 1);
    let ending_matches = ours_terminated_at == recorded_terminated_at;
    let replayed_ended_by = match ours_terminated_at {
        Some(t) => format!("terminated at step {t}"),
        None => format!("running after step {replayed_steps}"),
    };
    Ok(EpisodeReport {
        kind: kind.to_string(),
        seed: ep.seed,
        setup_matches,
        initial_obs_max_abs_dev,
        recorded_steps: ep.steps.len(),
        replayed_steps,
        steps_within_tolerance,
        first_divergent_step,
        obs_max_abs_dev: obs_dev,
        reward_abs_dev: reward_dev,
        recorded_return,
        replayed_return,
        ending_matches,
        recorded_ended_by: ep.ended_by.clone(),
        replayed_ended_by,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixture(name: &str) -> String {
        format!("{}/tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"))
    }

    #[test]
    fn a_line_sums_the_replayed_steps_and_takes_the_largest_deviations() {
        let r = replay_file(fixture("lunar_lander_v3.json")).expect("replay");
        let line = r.line();
        assert_eq!(r.label(), "LunarLander-v3");
        assert_eq!(line.episodes, r.episodes.len());
        let steps: usize = r.episodes.iter().map(|e| e.replayed_steps).sum();
        assert_eq!(line.steps, steps);
        let max_obs = r
            .episodes
            .iter()
            .flat_map(|e| e.obs_max_abs_dev.iter().copied())
            .fold(0.0, f64::max);
        assert_eq!(line.max_obs_dev, max_obs);
        assert_eq!(line.tolerance, DEFAULT_TOLERANCE);
        assert!(line.passed);
    }

    #[test]
    fn the_continuous_variant_is_listed_under_its_own_label() {
        let r = replay_file(fixture("lunar_lander_v3_continuous.json")).expect("replay");
        assert_eq!(r.label(), "LunarLander-v3-continuous");
    }

    #[test]
    fn a_setup_we_do_not_redraw_fails_the_line_but_drift_does_not() {
        let mut r = replay_file_with_tolerance(fixture("lunar_lander_v3.json"), 0.0).unwrap();
        assert!(
            r.line().passed,
            "drift beyond a zero tolerance is reported, not failed"
        );
        r.summary.setups_matching -= 1;
        assert!(!r.line().passed);
    }
}
