//! Replaying Gymnasium reference recordings, to prove fidelity.
//!
//! The recordings (`trajectories/<EnvId>.json`, made with Gymnasium 1.4.0; format in
//! `crates/envs/tests/fixtures/README.md`) hold episodes with their seed, the initial
//! internal state, the actions taken, and every step's observation, reward, flags and
//! state. [`replay`] runs each episode through our environment:
//!
//! 1. `reset(Some(seed))`, comparing the observation and `state()` with the recording
//!    (this checks the numpy RNG port: [`ReplayStats::max_reset_obs_dev`]);
//! 2. `set_state(initial_state)` (when recorded), so the physics check does not depend on
//!    the RNG;
//! 3. every recorded action, comparing observation, state and reward (largest absolute
//!    deviations) and the `terminated`/`truncated` flags (count of mismatching steps).
//!
//! Any number of episodes and seeds is accepted, from both `episodes` and
//! `policy_episodes`. Environments come from a factory (by default [`crate::make`]), so
//! an id that is not registered gives an error naming it.
//!
//! The recordings themselves are the Gymnasium reference recordings (gymnasium 1.4.0,
//! numpy 2.4.6, pybox2d 2.3.10), of which trimmed copies are in
//! `crates/envs/tests/fixtures/`.
//!
//! # A set of files
//!
//! [`replay_files`] replays any mix of recordings, as `cargo xtask replay-reference`
//! does: it reads each file's env id ([`env_id_of`]), replays LunarLander files with
//! [`crate::lunar_lander::reference`] (one [`LunarReport`] line per file) and every other
//! file here, merging the statistics per env id into one [`EnvReport`] line each, judged
//! against the env's [`tolerance`]. The [`ReplayReport`] says which lines failed and
//! serialises to one JSON object keyed by env id.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::core::{Action, Env, EnvError};
use crate::lunar_lander::reference::{self as lunar_reference, LunarReport};

/// Errors of reading or replaying a recording.
#[derive(Debug, thiserror::Error)]
pub enum ReferenceError {
    /// The file could not be read.
    #[error("cannot read reference file {path}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The file is not a recording in the expected format.
    #[error("cannot parse reference file {path}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: serde_json::Error,
    },
    /// The recording is inconsistent (e.g. more steps than actions).
    #[error("malformed recording of {env_id}: {what}")]
    Malformed {
        /// The recording's env id.
        env_id: String,
        /// What is wrong.
        what: String,
    },
    /// The environment could not be made or used.
    #[error("cannot replay {env_id}: {error}")]
    Env {
        /// The recording's env id.
        env_id: String,
        /// The cause.
        error: EnvError,
    },
}

/// A recording file (fields this module does not use are ignored).
#[derive(Debug, Clone, Deserialize)]
pub struct ReferenceFile {
    /// Gymnasium id of the recorded environment.
    pub env_id: String,
    /// Episodes driven by seeded random actions.
    #[serde(default)]
    pub episodes: Vec<Episode>,
    /// Episodes driven by a feedback policy.
    #[serde(default)]
    pub policy_episodes: Vec<Episode>,
}

/// One recorded action.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum RecordedAction {
    /// A discrete action index.
    Discrete(usize),
    /// A continuous action vector.
    Continuous(Vec<f32>),
}

impl RecordedAction {
    /// As an [`Action`].
    pub fn as_action(&self) -> Action<'_> {
        match self {
            RecordedAction::Discrete(a) => Action::Discrete(*a),
            RecordedAction::Continuous(v) => Action::Continuous(v),
        }
    }
}

/// One recorded episode.
#[derive(Debug, Clone, Deserialize)]
pub struct Episode {
    /// The seed given to `reset`.
    #[serde(default)]
    pub seed: Option<u64>,
    /// The observation `reset` returned.
    #[serde(default)]
    pub initial_observation: Option<Vec<f64>>,
    /// `env.unwrapped.state` after `reset` (classic-control environments).
    #[serde(default)]
    pub initial_state: Option<Vec<f64>>,
    /// The actions, one per step.
    pub actions: Vec<RecordedAction>,
    /// What each step returned.
    pub steps: Vec<RecordedStep>,
}

/// What one recorded step returned.
#[derive(Debug, Clone, Deserialize)]
pub struct RecordedStep {
    /// The observation (float32 values, widened exactly to float64).
    pub obs: Vec<f64>,
    /// The reward.
    pub reward: f64,
    /// The `terminated` flag.
    pub terminated: bool,
    /// The `truncated` flag.
    pub truncated: bool,
    /// `env.unwrapped.state` after the step (classic-control environments).
    #[serde(default)]
    pub state: Option<Vec<f64>>,
}

/// Deviations found by replaying recordings of one environment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplayStats {
    /// Episodes replayed.
    pub episodes: usize,
    /// Steps compared.
    pub steps: usize,
    /// Largest absolute deviation of an observation element.
    pub max_obs_dev: f64,
    /// Largest absolute deviation of a state element (0 if no state was recorded).
    pub max_state_dev: f64,
    /// Largest absolute deviation of a reward.
    pub max_reward_dev: f64,
    /// Steps whose `terminated` or `truncated` flag differs (or where our environment
    /// refused to continue an episode the recording continued).
    pub flag_mismatches: usize,
    /// Largest deviation of `reset(Some(seed))`'s observation from the recorded one.
    pub max_reset_obs_dev: f64,
    /// Largest deviation of the state after `reset(Some(seed))` from the recorded one.
    pub max_reset_state_dev: f64,
    /// The first few mismatches, described.
    pub notes: Vec<String>,
}

/// Notes kept per [`ReplayStats`].
const MAX_NOTES: usize = 8;

impl Default for ReplayStats {
    fn default() -> Self {
        Self {
            episodes: 0,
            steps: 0,
            max_obs_dev: 0.0,
            max_state_dev: 0.0,
            max_reward_dev: 0.0,
            flag_mismatches: 0,
            max_reset_obs_dev: 0.0,
            max_reset_state_dev: 0.0,
            notes: Vec::new(),
        }
    }
}

impl ReplayStats {
    /// Combines the statistics of two replays of the same environment.
    pub fn merge(&mut self, other: &ReplayStats) {
        self.episodes += other.episodes;
        self.steps += other.steps;
        self.max_obs_dev = self.max_obs_dev.max(other.max_obs_dev);
        self.max_state_dev = self.max_state_dev.max(other.max_state_dev);
        self.max_reward_dev = self.max_reward_dev.max(other.max_reward_dev);
        self.flag_mismatches += other.flag_mismatches;
        self.max_reset_obs_dev = self.max_reset_obs_dev.max(other.max_reset_obs_dev);
        self.max_reset_state_dev = self.max_reset_state_dev.max(other.max_reset_state_dev);
        for n in &other.notes {
            self.note(n.clone());
        }
    }

    /// Largest of all deviations (NaN counts as infinite).
    pub fn max_dev(&self) -> f64 {
        [
            self.max_obs_dev,
            self.max_state_dev,
            self.max_reward_dev,
            self.max_reset_obs_dev,
            self.max_reset_state_dev,
        ]
        .into_iter()
        .fold(
            0.0,
            |m, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
        )
    }

    /// No flag mismatch and every deviation within `tolerance`.
    pub fn passes(&self, tolerance: f64) -> bool {
        self.flag_mismatches == 0 && self.max_dev() <= tolerance
    }

    fn note(&mut self, s: String) {
        if self.notes.len() < MAX_NOTES {
            self.notes.push(s);
        }
    }
}

/// The deviation tolerance for an environment's replay: 1e-9 for classic control (which
/// in fact replays exactly), `None` for ids this module has no tolerance for.
pub fn tolerance(env_id: &str) -> Option<f64> {
    match env_id {
        "CartPole-v0" | "CartPole-v1" | "Acrobot-v1" | "MountainCar-v0" => Some(1e-9),
        _ => None,
    }
}

/// Reads a recording.
pub fn load(path: impl AsRef<Path>) -> Result<ReferenceFile, ReferenceError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|source| ReferenceError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|source| ReferenceError::Parse {
        path: path.to_path_buf(),
        source,
    })
}

/// Largest absolute elementwise deviation; infinite on a length mismatch or where exactly
/// one side is non-finite (equal infinities count as 0).
fn max_abs_dev(ours: impl ExactSizeIterator<Item = f64>, theirs: &[f64]) -> f64 {
    if ours.len() != theirs.len() {
        return f64::INFINITY;
    }
    ours.zip(theirs)
        .map(|(a, &b)| {
            if a == b {
                0.0
            } else {
                let d = (a - b).abs();
                if d.is_nan() { f64::INFINITY } else { d }
            }
        })
        .fold(0.0, f64::max)
}

/// Replays every episode of `file` in an environment made by `make_env(file.env_id)`.
pub fn replay_with<F>(file: &ReferenceFile, mut make_env: F) -> Result<ReplayStats, ReferenceError>
where
    F: FnMut(&str) -> Result<Box<dyn Env + Send>, EnvError>,
{
    let env_id = file.env_id.as_str();
    let env_err = |error| ReferenceError::Env {
        env_id: env_id.to_string(),
        error,
    };
    let mut env = make_env(env_id).map_err(env_err)?;
    let mut stats = ReplayStats::default();
    let all = file
        .episodes
        .iter()
        .map(|e| ("episodes", e))
        .chain(file.policy_episodes.iter().map(|e| ("policy_episodes", e)));
    for (idx, (group, ep)) in all.enumerate() {
        let label = format!("{group} seed {:?} (#{idx})", ep.seed);
        if ep.actions.len() != ep.steps.len() {
            return Err(ReferenceError::Malformed {
                env_id: env_id.to_string(),
                what: format!(
                    "{label}: {} actions but {} steps",
                    ep.actions.len(),
                    ep.steps.len()
                ),
            });
        }
        stats.episodes += 1;

        let obs = env.reset(ep.seed).map_err(env_err)?;
        if ep.seed.is_some() {
            if let Some(init_obs) = &ep.initial_observation {
                let d = max_abs_dev(obs.iter().map(|&v| f64::from(v)), init_obs);
                if d > 0.0 {
                    stats.note(format!("{label}: reset observation deviates by {d:e}"));
                }
                stats.max_reset_obs_dev = stats.max_reset_obs_dev.max(d);
            }
            if let (Some(init_state), Ok(state)) = (&ep.initial_state, env.state()) {
                let d = max_abs_dev(state.into_iter(), init_state);
                stats.max_reset_state_dev = stats.max_reset_state_dev.max(d);
            }
        }
        if let Some(init_state) = &ep.initial_state {
            env.set_state(init_state).map_err(env_err)?;
        }

        for (t, (action, rec)) in ep.actions.iter().zip(&ep.steps).enumerate() {
            let step = match env.step(action.as_action()) {
                Ok(step) => step,
                Err(e) => {
                    stats.flag_mismatches += 1;
                    stats.note(format!("{label} step {t}: our env refused the step: {e}"));
                    break;
                }
            };
            stats.steps += 1;
            let d = max_abs_dev(step.observation.iter().map(|&v| f64::from(v)), &rec.obs);
            stats.max_obs_dev = stats.max_obs_dev.max(d);
            let rd = max_abs_dev(std::iter::once(step.reward), &[rec.reward]);
            stats.max_reward_dev = stats.max_reward_dev.max(rd);
            let flags_differ = step.terminated != rec.terminated || step.truncated != rec.truncated;
            if flags_differ {
                stats.flag_mismatches += 1;
                stats.note(format!(
                    "{label} step {t}: (terminated, truncated) = ({}, {}), recorded ({}, {})",
                    step.terminated, step.truncated, rec.terminated, rec.truncated
                ));
            }
            if let Some(rec_state) = &rec.state {
                let state = env.state().map_err(env_err)?;
                let sd = max_abs_dev(state.into_iter(), rec_state);
                stats.max_state_dev = stats.max_state_dev.max(sd);
            }
        }
    }
    Ok(stats)
}

/// Replays `file` with the registered environments ([`crate::make`]).
pub fn replay(file: &ReferenceFile) -> Result<ReplayStats, ReferenceError> {
    replay_with(file, crate::make)
}

/// Reads and replays a recording with the registered environments; returns its env id
/// and the statistics.
pub fn replay_file(path: impl AsRef<Path>) -> Result<(String, ReplayStats), ReferenceError> {
    let file = load(path)?;
    let stats = replay(&file)?;
    Ok((file.env_id, stats))
}

/// One env's line of `cargo xtask replay-reference` (and its JSON object there): the
/// merged [`ReplayStats`] of its files, the tolerance and the verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvReport {
    /// The merged statistics (serialised inline: `episodes`, `steps`, `max_obs_dev`, ...).
    #[serde(flatten)]
    pub stats: ReplayStats,
    /// The tolerance judged against.
    pub tolerance: f64,
    /// [`ReplayStats::passes`] at `tolerance`.
    pub passed: bool,
}

impl EnvReport {
    /// The line of `stats`, judged against `tolerance`.
    pub fn new(stats: &ReplayStats, tolerance: f64) -> Self {
        Self {
            stats: stats.clone(),
            tolerance,
            passed: stats.passes(tolerance),
        }
    }
}

/// Why a set of recordings could not be replayed ([`replay_files`]).
#[derive(Debug, thiserror::Error)]
pub enum ReplayFilesError {
    /// A file could not be read.
    #[error("reading {}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A file has no `env_id`, so it is no recording.
    #[error("{} is not a reference recording (no env_id)", path.display())]
    NotARecording {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: serde_json::Error,
    },
    /// A classic-control recording could not be loaded.
    #[error(transparent)]
    Load(ReferenceError),
    /// A classic-control recording could not be replayed.
    #[error("replaying {}", path.display())]
    Replay {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: ReferenceError,
    },
    /// A LunarLander recording could not be replayed.
    #[error("replaying {}", path.display())]
    Lunar {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: lunar_reference::ReferenceError,
    },
    /// No tolerance is known for an env id and none was given.
    #[error("no replay tolerance known for env id {env_id:?}; pass --tolerance")]
    NoTolerance {
        /// The env id.
        env_id: String,
    },
}

/// Just the env id of a recording, to pick the replayer.
#[derive(Debug, Deserialize)]
struct Probe {
    env_id: String,
}

/// The env id of the recording in `path` (the rest of the file is not interpreted).
pub fn env_id_of(path: &Path) -> Result<String, ReplayFilesError> {
    let text = std::fs::read_to_string(path).map_err(|source| ReplayFilesError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    let probe: Probe =
        serde_json::from_str(&text).map_err(|source| ReplayFilesError::NotARecording {
            path: path.to_path_buf(),
            source,
        })?;
    Ok(probe.env_id)
}

/// Where [`replay_files`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileProgress<'a> {
    /// About to replay this file.
    Started(&'a Path),
    /// Done with this file.
    Finished(&'a Path),
}

/// The replay of a set of recordings: one line per classic-control env id and one per
/// LunarLander file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReplayReport {
    /// Classic-control lines, by env id.
    pub classic: BTreeMap<String, EnvReport>,
    /// LunarLander lines, by [`lunar_reference::Report::label`].
    pub lunar: BTreeMap<String, LunarReport>,
}

impl ReplayReport {
    /// The ids of the lines that failed, classic control first, each group in id order.
    pub fn failed(&self) -> Vec<String> {
        let classic = self.classic.iter().filter(|(_, r)| !r.passed);
        let lunar = self.lunar.iter().filter(|(_, r)| !r.passed);
        classic
            .map(|(id, _)| id.clone())
            .chain(lunar.map(|(id, _)| id.clone()))
            .collect()
    }

    /// The report as one JSON object keyed by id (a LunarLander line replaces a classic
    /// line of the same id), each line as a [`serde_json::Value`]: what
    /// `cargo xtask replay-reference --json` prints.
    pub fn to_json(&self) -> serde_json::Result<BTreeMap<String, serde_json::Value>> {
        let mut report = BTreeMap::new();
        for (id, line) in &self.classic {
            report.insert(id.clone(), serde_json::to_value(line)?);
        }
        for (id, line) in &self.lunar {
            report.insert(id.clone(), serde_json::to_value(line)?);
        }
        Ok(report)
    }
}

impl Serialize for ReplayReport {
    /// As [`ReplayReport::to_json`].
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.to_json()
            .map_err(serde::ser::Error::custom)?
            .serialize(serializer)
    }
}

/// Replays every file in `paths` (module docs, "A set of files"); `tolerance` replaces
/// every env's own (for LunarLander: [`lunar_reference::DEFAULT_TOLERANCE`]).
/// `progress` is told when each file starts and finishes.
pub fn replay_files<P: AsRef<Path>>(
    paths: &[P],
    tolerance: Option<f64>,
    mut progress: impl FnMut(FileProgress<'_>),
) -> Result<ReplayReport, ReplayFilesError> {
    let mut per_env: BTreeMap<String, ReplayStats> = BTreeMap::new();
    let mut report = ReplayReport::default();
    for path in paths {
        let path = path.as_ref();
        progress(FileProgress::Started(path));
        if env_id_of(path)?.starts_with("LunarLander") {
            let tolerance = tolerance.unwrap_or(lunar_reference::DEFAULT_TOLERANCE);
            let r =
                lunar_reference::replay_file_with_tolerance(path, tolerance).map_err(|source| {
                    ReplayFilesError::Lunar {
                        path: path.to_path_buf(),
                        source,
                    }
                })?;
            report.lunar.insert(r.label(), r.line());
            progress(FileProgress::Finished(path));
            continue;
        }
        let file = load(path).map_err(ReplayFilesError::Load)?;
        let stats = replay(&file).map_err(|source| ReplayFilesError::Replay {
            path: path.to_path_buf(),
            source,
        })?;
        per_env.entry(file.env_id).or_default().merge(&stats);
        progress(FileProgress::Finished(path));
    }
    for (id, stats) in per_env {
        let Some(tolerance) = tolerance.or_else(|| self::tolerance(&id)) else {
            return Err(ReplayFilesError::NoTolerance { env_id: id });
        };
        let line = EnvReport::new(&stats, tolerance);
        report.classic.insert(id, line);
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deviation_treats_equal_infinities_as_zero_and_nan_as_infinite() {
        assert_eq!(
            max_abs_dev([f64::INFINITY].into_iter(), &[f64::INFINITY]),
            0.0
        );
        assert_eq!(max_abs_dev([f64::NAN].into_iter(), &[1.0]), f64::INFINITY);
        assert_eq!(max_abs_dev([1.0, 2.0].into_iter(), &[1.0]), f64::INFINITY);
        assert_eq!(max_abs_dev([1.0, 2.5].into_iter(), &[1.0, 2.0]), 0.5);
    }

    #[test]
    fn unknown_env_id_is_an_error_naming_it() {
        let file: ReferenceFile =
            serde_json::from_str(r#"{"env_id": "Nope-v9", "episodes": []}"#).unwrap();
        let err = replay(&file).unwrap_err().to_string();
        assert!(
            err.contains("Nope-v9") && err.contains("unknown environment"),
            "{err}"
        );
    }

    #[test]
    fn mismatched_action_and_step_counts_are_malformed() {
        let file: ReferenceFile = serde_json::from_str(
            r#"{"env_id": "CartPole-v1", "episodes": [{"seed": 0, "actions": [0, 1], "steps": []}]}"#,
        )
        .unwrap();
        assert!(matches!(
            replay(&file),
            Err(ReferenceError::Malformed { .. })
        ));
    }

    fn fixture(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures")
            .join(name)
    }

    #[test]
    fn a_set_of_files_gets_one_line_per_classic_env_and_one_per_lunar_file() {
        let paths = [
            fixture("CartPole-v1.json"),
            fixture("CartPole-v1.json"),
            fixture("lunar_lander_v3.json"),
        ];
        let mut events = Vec::new();
        let report = replay_files(&paths, None, |e| {
            events.push(matches!(e, FileProgress::Started(_)));
        })
        .unwrap();
        assert_eq!(events, [true, false, true, false, true, false]);
        let (_, single) = replay_file(&paths[0]).unwrap();
        let cartpole = &report.classic["CartPole-v1"];
        assert_eq!(cartpole.stats.episodes, 2 * single.episodes);
        assert_eq!((cartpole.tolerance, cartpole.passed), (1e-9, true));
        assert!(report.lunar["LunarLander-v3"].passed);
        assert!(report.failed().is_empty());
    }

    #[test]
    fn a_line_fails_when_a_deviation_exceeds_the_given_tolerance() {
        // Acrobot's float64 state deviates by ~1e-13 (docs/envs.md).
        let report = replay_files(&[fixture("Acrobot-v1.json")], Some(0.0), |_| {}).unwrap();
        assert_eq!(report.failed(), ["Acrobot-v1"]);
        assert_eq!(report.classic["Acrobot-v1"].tolerance, 0.0);
    }

    #[test]
    fn the_json_is_one_object_keyed_by_id() {
        let paths = [
            fixture("MountainCar-v0.json"),
            fixture("lunar_lander_v3.json"),
        ];
        let report = replay_files(&paths, None, |_| {}).unwrap();
        let json = serde_json::to_value(&report).unwrap();
        let object = json.as_object().unwrap();
        let ids: Vec<&str> = object.keys().map(String::as_str).collect();
        assert_eq!(ids, ["LunarLander-v3", "MountainCar-v0"]);
        assert_eq!(object["MountainCar-v0"]["passed"], true);
        assert_eq!(object["LunarLander-v3"]["setups_matching"], 3);
    }

    #[test]
    fn a_file_without_env_id_is_no_recording_and_a_missing_file_is_a_read_error() {
        let dir = std::env::temp_dir().join(format!("xlvin-envs-probe-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("not_a_recording.json");
        std::fs::write(&path, r#"{"episodes": []}"#).unwrap();
        let err = env_id_of(&path).unwrap_err();
        assert!(
            matches!(err, ReplayFilesError::NotARecording { .. }),
            "{err}"
        );
        assert!(
            err.to_string()
                .ends_with("is not a reference recording (no env_id)")
        );
        std::fs::remove_dir_all(&dir).unwrap();
        let err = replay_files(&[dir.join("missing.json")], None, |_| {}).unwrap_err();
        assert!(matches!(err, ReplayFilesError::Read { .. }), "{err}");
    }
}
