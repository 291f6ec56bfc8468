//! Experiment configs: TOML files in `configs/`, overridable from the command line.
//!
//! Resolution order: built-in defaults (CleanRL's PPO, [`DEFAULT_AGENT`] on
//! [`DEFAULT_ENV`]), then the TOML file, then `key.path=value` overrides (values are TOML:
//! `ppo.learning_rate=1e-3`, `ppo.regime.kind="episodes"`, `seeds=[0,1,2]`; a bare word is
//! taken as a string). Unknown keys are errors, so a typo never passes silently.
//!
//! The `[model]` table belongs to the agent: the trainer passes it to the agent's builder,
//! which parses it with its own schema (for `ppo`, [`crate::agent::MlpModelConfig`]).

use std::fmt;
use std::path::Path;
use std::str::FromStr;

use serde::{Deserialize, Serialize};
use xlvin_ppo::PpoConfig;

use crate::backend::BackendChoice;
use crate::error::TrainerError;

/// The agents the trainer can train.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AgentKind {
    /// PPO with separate MLP actor and critic (CleanRL's baseline).
    Ppo,
    /// PPO with XLVIN's encoder and TransE loss but no planner: the paper's comparison,
    /// differing from XLVIN in the planner alone.
    PpoLatent,
    /// XLVIN with an executor pretrained on random deterministic graphs.
    XlvinR,
    /// XLVIN with an executor pretrained on CartPole-style binary trees.
    XlvinCp,
}

/// The agent trained when none is named: XLVIN-R, the paper's main agent.
pub const DEFAULT_AGENT: AgentKind = AgentKind::XlvinR;
/// The environment trained on when none is named.
pub const DEFAULT_ENV: &str = "CartPole-v0";

impl AgentKind {
    /// The name used in configs, run directories and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            AgentKind::Ppo => "ppo",
            AgentKind::PpoLatent => "ppo-latent",
            AgentKind::XlvinR => "xlvin-r",
            AgentKind::XlvinCp => "xlvin-cp",
        }
    }

    /// Every agent, for help messages.
    pub fn all() -> &'static [AgentKind] {
        &[
            AgentKind::Ppo,
            AgentKind::PpoLatent,
            AgentKind::XlvinR,
            AgentKind::XlvinCp,
        ]
    }
}

impl fmt::Display for AgentKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for AgentKind {
    type Err = TrainerError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        AgentKind::all()
            .iter()
            .copied()
            .find(|a| a.as_str().eq_ignore_ascii_case(s))
            .ok_or_else(|| {
                let known: Vec<&str> = AgentKind::all().iter().map(|a| a.as_str()).collect();
                TrainerError::Config(format!("unknown agent {s:?} (known: {})", known.join(", ")))
            })
    }
}

fn d_agent() -> AgentKind {
    DEFAULT_AGENT
}
fn d_env() -> String {
    DEFAULT_ENV.to_string()
}
fn d_seeds() -> Vec<u64> {
    vec![0]
}
fn d_episodes() -> usize {
    100
}
fn d_lanes() -> usize {
    16
}
fn d_true() -> bool {
    true
}
fn d_ckpt() -> usize {
    50
}

/// How trained policies are evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalConfig {
    /// Episodes per policy (greedy and sampled each).
    #[serde(default = "d_episodes")]
    pub episodes: usize,
    /// Environments stepped in parallel.
    #[serde(default = "d_lanes")]
    pub lanes: usize,
    /// Also evaluate the sampled (stochastic) policy.
    #[serde(default = "d_true")]
    pub sampled: bool,
}

impl Default for EvalConfig {
    fn default() -> Self {
        Self {
            episodes: d_episodes(),
            lanes: d_lanes(),
            sampled: true,
        }
    }
}

/// Run-directory settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// Write a checkpoint every this many iterations (and always at the end).
    #[serde(default = "d_ckpt")]
    pub checkpoint_every: usize,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            checkpoint_every: d_ckpt(),
        }
    }
}

/// One experiment: an agent on an environment for some seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentConfig {
    /// Name of the run directory (default `<agent>-<env>`).
    #[serde(default)]
    pub name: Option<String>,
    /// The agent.
    #[serde(default = "d_agent")]
    pub agent: AgentKind,
    /// Gymnasium id of the environment.
    #[serde(default = "d_env")]
    pub env: String,
    /// Seeds to train, one run each.
    #[serde(default = "d_seeds")]
    pub seeds: Vec<u64>,
    /// Backend.
    #[serde(default)]
    pub backend: BackendChoice,
    /// The agent's model settings (parsed by the agent).
    #[serde(default)]
    pub model: toml::Table,
    /// PPO settings.
    #[serde(default)]
    pub ppo: PpoConfig,
    /// Evaluation settings.
    #[serde(default)]
    pub eval: EvalConfig,
    /// Run-directory settings.
    #[serde(default)]
    pub run: RunConfig,
}

impl Default for ExperimentConfig {
    fn default() -> Self {
        Self {
            name: None,
            agent: DEFAULT_AGENT,
            env: d_env(),
            seeds: d_seeds(),
            backend: BackendChoice::default(),
            model: toml::Table::new(),
            ppo: PpoConfig::default(),
            eval: EvalConfig::default(),
            run: RunConfig::default(),
        }
    }
}

impl ExperimentConfig {
    /// Parses TOML text, applying `overrides` (`key.path=value`) first.
    pub fn from_toml_str(text: &str, overrides: &[String]) -> Result<Self, TrainerError> {
        let mut table: toml::Table = text
            .parse()
            .map_err(|e| TrainerError::Config(format!("TOML: {e}")))?;
        apply_overrides(&mut table, overrides)?;
        let cfg: ExperimentConfig = toml::Value::Table(table)
            .try_into()
            .map_err(|e| TrainerError::Config(format!("{e}")))?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Reads a TOML file, applying `overrides`.
    pub fn load(path: &Path, overrides: &[String]) -> Result<Self, TrainerError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| TrainerError::Config(format!("reading {}: {e}", path.display())))?;
        Self::from_toml_str(&text, overrides)
            .map_err(|e| TrainerError::Config(format!("{}: {e}", path.display())))
    }

    /// The directory name of this experiment.
    pub fn run_name(&self) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| format!("{}-{}", self.agent, self.env.to_ascii_lowercase()))
    }

    /// Checks the settings that serde cannot.
    pub fn validate(&self) -> Result<(), TrainerError> {
        self.ppo
            .validate()
            .map_err(|e| TrainerError::Config(e.to_string()))?;
        if self.seeds.is_empty() {
            return Err(TrainerError::Config("seeds is empty".into()));
        }
        let mut sorted = self.seeds.clone();
        sorted.sort_unstable();
        sorted.dedup();
        if sorted.len() != self.seeds.len() {
            return Err(TrainerError::Config(format!(
                "seeds {:?} repeat",
                self.seeds
            )));
        }
        if let Some(s) = self
            .seeds
            .iter()
            .find(|&&s| s >= xlvin_ppo::learner::TRAIN_SEED_STRIDE)
        {
            return Err(TrainerError::Config(format!(
                "seed {s} is too large (seeds must be below {})",
                xlvin_ppo::learner::TRAIN_SEED_STRIDE
            )));
        }
        if self.eval.episodes == 0 || self.eval.lanes == 0 {
            return Err(TrainerError::Config(
                "eval.episodes and eval.lanes must be positive".into(),
            ));
        }
        if self.run.checkpoint_every == 0 {
            return Err(TrainerError::Config(
                "run.checkpoint_every must be positive".into(),
            ));
        }
        if let Some(name) = &self.name
            && (name.is_empty() || name.contains(['/', '\\']) || name == "." || name == "..")
        {
            return Err(TrainerError::Config(format!(
                "name {name:?} must be a plain directory name"
            )));
        }
        Ok(())
    }
}

/// Applies `key.path=value` overrides to a TOML table (creating tables on the way).
pub fn apply_overrides(table: &mut toml::Table, overrides: &[String]) -> Result<(), TrainerError> {
    for o in overrides {
        let (key, raw) = o.split_once('=').ok_or_else(|| {
            TrainerError::Config(format!("override {o:?} is not of the form key.path=value"))
        })?;
        let key = key.trim();
        let raw = raw.trim();
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(TrainerError::Config(format!(
                "override {o:?} has an empty key"
            )));
        }
        let value = parse_value(raw);
        let mut parts: Vec<&str> = key.split('.').collect();
        let last = parts.pop().expect("split yields at least one part");
        let mut cur = &mut *table;
        for p in parts {
            let entry = cur
                .entry(p.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            cur = entry.as_table_mut().ok_or_else(|| {
                TrainerError::Config(format!("override {o:?}: {p} is not a table"))
            })?;
        }
        cur.insert(last.to_string(), value);
    }
    Ok(())
}

/// A TOML value, or a string when `raw` is not valid TOML.
fn parse_value(raw: &str) -> toml::Value {
    format!("v = {raw}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()))
}

/// Parses `--seeds` syntax: `0..5` (end exclusive), `0..=4`, or `0,1,2`.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>, TrainerError> {
    let bad = || TrainerError::Config(format!("seeds {s:?}: expected a..b, a..=b or a,b,c"));
    let num = |x: &str| x.trim().parse::<u64>().map_err(|_| bad());
    let seeds: Vec<u64> = if let Some((a, b)) = s.split_once("..=") {
        (num(a)?..=num(b)?).collect()
    } else if let Some((a, b)) = s.split_once("..") {
        (num(a)?..num(b)?).collect()
    } else {
        s.split(',').map(num).collect::<Result<_, _>>()?
    };
    if seeds.is_empty() {
        return Err(bad());
    }
    Ok(seeds)
}

#[cfg(test)]
mod tests {
    use super::*;
    use xlvin_ppo::Regime;

    #[test]
    fn empty_config_is_cleanrl_ppo_on_the_default_env() {
        let cfg = ExperimentConfig::from_toml_str("", &[]).unwrap();
        assert_eq!(cfg, ExperimentConfig::default());
        assert_eq!(cfg.agent, DEFAULT_AGENT);
        assert_eq!(cfg.env, DEFAULT_ENV);
        assert_eq!(cfg.ppo.learning_rate, 2.5e-4);
    }

    #[test]
    fn overrides_replace_nested_values_and_switch_regimes() {
        let text = "env = \"CartPole-v1\"\n[ppo]\nlearning_rate = 1e-3\n";
        let cfg = ExperimentConfig::from_toml_str(
            text,
            &[
                "ppo.learning_rate=7e-4".into(),
                "seeds=[1, 2]".into(),
                "env=Acrobot-v1".into(),
                "ppo.regime={kind=\"episodes\", num_envs=1, rollouts=20, episodes_per_rollout=5, ppo_updates=10}".into(),
            ],
        )
        .unwrap();
        assert_eq!(cfg.ppo.learning_rate, 7e-4);
        assert_eq!(cfg.seeds, vec![1, 2]);
        assert_eq!(cfg.env, "Acrobot-v1");
        assert!(matches!(
            cfg.ppo.regime,
            Regime::Episodes { rollouts: 20, .. }
        ));
    }

    #[test]
    fn unknown_keys_and_bad_values_are_errors() {
        let e = ExperimentConfig::from_toml_str("[ppo]\nlearnin_rate = 1.0\n", &[]).unwrap_err();
        assert!(e.to_string().contains("learnin_rate"), "{e}");
        let e = ExperimentConfig::from_toml_str("", &["ppo.gamma=2.0".into()]).unwrap_err();
        assert!(e.to_string().contains("gamma"), "{e}");
        assert!(ExperimentConfig::from_toml_str("", &["noequals".into()]).is_err());
        assert!(ExperimentConfig::from_toml_str("", &["seeds=[]".into()]).is_err());
        assert!(ExperimentConfig::from_toml_str("agent = \"dqn\"", &[]).is_err());
    }

    #[test]
    fn seeds_syntax() {
        assert_eq!(parse_seeds("0..5").unwrap(), vec![0, 1, 2, 3, 4]);
        assert_eq!(parse_seeds("2..=3").unwrap(), vec![2, 3]);
        assert_eq!(parse_seeds("7, 3").unwrap(), vec![7, 3]);
        assert!(parse_seeds("5..5").is_err());
        assert!(parse_seeds("a").is_err());
    }

    #[test]
    fn run_name_defaults_to_agent_and_env() {
        let cfg = ExperimentConfig {
            env: "CartPole-v1".into(),
            ..ExperimentConfig::default()
        };
        assert_eq!(cfg.run_name(), "xlvin-r-cartpole-v1");
    }
}
