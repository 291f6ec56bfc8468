//! Experiment configs: TOML files in `configs/`, overridable from the command line.
//!
//! Resolution order: built-in defaults (CleanRL's PPO, [`DEFAULT_AGENT`] on
//! [`DEFAULT_ENV`]), then the TOML layers (each file over the files it `extends`, and each
//! layer over the previous one: [`ExperimentConfig::load_layers`]), then [`Override`]s
//! (`key.path=value`, values are TOML: `ppo.learning_rate=1e-3`,
//! `ppo.regime.kind="episodes"`, `seeds=[0,1,2]`; a bare word is taken as a string).
//! Unknown keys are errors, so a typo never passes silently.
//!
//! Layers keep every setting in one file: `configs/lowdata/<env>.toml` holds an
//! environment's data budget, PPO and evaluation settings (the paper's low-data regime;
//! `configs/lowdata/ppo.toml` the PPO block they share), `configs/standard/<env>.toml` the
//! usual PPO budget, `configs/agents/<agent>.toml` an agent's `[model]` table. Where they
//! are found is [`crate::ConfigDir`]'s business.
//!
//! The `[model]` table belongs to the agent: the trainer passes it to the agent's builder,
//! which parses it with its own schema (for `ppo`, [`crate::agent::MlpModelConfig`]).

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use serde::{Deserialize, Serialize};
use xlvin_agent::Variant;
use xlvin_graph::GraphFamily;
use xlvin_ppo::PpoConfig;

use xlvin_envs::EnvFamily;

use crate::atari::AtariSection;
use crate::backend::BackendChoice;
use crate::error::TrainerError;
use crate::maze_section::MazeSection;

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
    /// Value Iteration Network (Tamar et al. 2016; mazes only): a planner baseline.
    Vin,
    /// Generalized Value Iteration Network (Niu et al. 2018; mazes only): a planner
    /// baseline.
    Gvin,
    /// Gated Path Planning Network (Lee et al. 2018; mazes only): a planner baseline.
    Gppn,
    /// ATreeC (Farquhar et al. 2018): a policy over the Q-values of a learned latent
    /// look-ahead tree, the paper's model-based baseline (`xlvin-atreec`).
    Atreec,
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
            AgentKind::Vin => "vin",
            AgentKind::Gvin => "gvin",
            AgentKind::Gppn => "gppn",
            AgentKind::Atreec => "atreec",
        }
    }

    /// The `xlvin-agent` variant behind this agent (`None` for the MLP agent `ppo` and the
    /// grid planners `vin`, `gvin` and `gppn`).
    pub fn variant(self) -> Option<Variant> {
        match self {
            AgentKind::Ppo
            | AgentKind::Vin
            | AgentKind::Gvin
            | AgentKind::Gppn
            | AgentKind::Atreec => None,
            AgentKind::PpoLatent => Some(Variant::PpoLatent),
            AgentKind::XlvinR => Some(Variant::XlvinR),
            AgentKind::XlvinCp => Some(Variant::XlvinCp),
        }
    }

    /// Every agent, for help messages.
    pub fn all() -> &'static [AgentKind] {
        &[
            AgentKind::Ppo,
            AgentKind::PpoLatent,
            AgentKind::XlvinR,
            AgentKind::XlvinCp,
            AgentKind::Vin,
            AgentKind::Gvin,
            AgentKind::Gppn,
            AgentKind::Atreec,
        ]
    }

    /// Whether the agent runs only on maze environments (its planner is a grid
    /// convolution).
    pub fn mazes_only(self) -> bool {
        matches!(self, AgentKind::Vin | AgentKind::Gvin | AgentKind::Gppn)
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
                TrainerError::Value(format!("unknown agent {s:?} (known: {})", known.join(", ")))
            })
    }
}

/// How trained policies are evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EvalConfig {
    /// Episodes per policy (greedy and sampled each).
    pub episodes: usize,
    /// Environments stepped in parallel.
    pub lanes: usize,
    /// Also evaluate the sampled (stochastic) policy.
    pub sampled: bool,
    /// Evaluate the greedy policy on the same `episodes` seeds after every `every`-th PPO
    /// update as well, keep the best update's weights and re-evaluate them on fresh seeds
    /// at the end (0: only the final policy is evaluated). The authors' protocol: 1.
    pub every: usize,
}

impl Default for EvalConfig {
    fn default() -> Self {
        Self {
            episodes: 100,
            lanes: 16,
            sampled: true,
            every: 0,
        }
    }
}

/// Run-directory settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunConfig {
    /// Write a checkpoint every this many iterations (and always at the end).
    pub checkpoint_every: usize,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            checkpoint_every: 50,
        }
    }
}

/// One experiment: an agent on an environment for some seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExperimentConfig {
    /// Name of the run directory (default `<agent>-<env>`).
    pub name: Option<String>,
    /// The agent.
    pub agent: AgentKind,
    /// Gymnasium id of the environment, or a maze `Maze{N}x{N}-v0`.
    pub env: String,
    /// Seeds to train, one run each.
    pub seeds: Vec<u64>,
    /// Backend.
    pub backend: BackendChoice,
    /// The agent's model settings (parsed by the agent).
    pub model: toml::Table,
    /// PPO settings.
    pub ppo: PpoConfig,
    /// Evaluation settings.
    pub eval: EvalConfig,
    /// Run-directory settings.
    pub run: RunConfig,
    /// A maze experiment's dataset, environment and continual protocol (only with a maze
    /// `env`; a maze without it takes [`MazeSection::default`]).
    pub maze: Option<MazeSection>,
    /// An Atari experiment's environment settings (only with an Atari `env`; missing keys
    /// take xlvin-atari's defaults, [`crate::atari::AtariSection`]).
    pub atari: Option<AtariSection>,
}

impl Default for ExperimentConfig {
    fn default() -> Self {
        Self {
            name: None,
            agent: DEFAULT_AGENT,
            env: DEFAULT_ENV.to_string(),
            seeds: vec![0],
            backend: BackendChoice::default(),
            model: toml::Table::new(),
            ppo: PpoConfig::default(),
            eval: EvalConfig::default(),
            run: RunConfig::default(),
            maze: None,
            atari: None,
        }
    }
}

/// The key of a config file that names the files it builds on.
pub const EXTENDS_KEY: &str = "extends";

/// Files may extend each other at most this deep (a longer chain is taken for a cycle).
const MAX_EXTENDS_DEPTH: usize = 8;

impl ExperimentConfig {
    /// Parses TOML text (without `extends`), applying `overrides` first.
    pub fn from_toml_str(text: &str, overrides: &[Override]) -> Result<Self, TrainerError> {
        let table: toml::Table = text
            .parse()
            .map_err(|e| TrainerError::Config(format!("TOML: {e}")))?;
        if table.contains_key(EXTENDS_KEY) {
            return Err(TrainerError::Config(format!(
                "`{EXTENDS_KEY}` is resolved relative to a file: load the config with ExperimentConfig::load"
            )));
        }
        Self::from_table(table, overrides)
    }

    /// Reads a TOML file and the files it `extends`, applying `overrides`.
    pub fn load(path: &Path, overrides: &[Override]) -> Result<Self, TrainerError> {
        Self::load_layers(&[path.to_path_buf()], overrides)
    }

    /// Reads config files as layers, each over the previous one (and each over the files
    /// it `extends`), then applies `overrides`. Tables merge key by key; a table with a
    /// `kind` key (a tagged choice such as `[ppo.regime]`) and every other value replace
    /// what the layers below set.
    pub fn load_layers(layers: &[PathBuf], overrides: &[Override]) -> Result<Self, TrainerError> {
        let mut table = toml::Table::new();
        for layer in layers {
            merge(&mut table, read_layer(layer, 0)?);
        }
        Self::from_table(table, overrides)
    }

    fn from_table(mut table: toml::Table, overrides: &[Override]) -> Result<Self, TrainerError> {
        for o in overrides {
            o.apply(&mut table)?;
        }
        let cfg: ExperimentConfig = toml::Value::Table(table)
            .try_into()
            .map_err(|e| TrainerError::Config(format!("{e}")))?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The directory name of this experiment.
    pub fn run_name(&self) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| format!("{}-{}", self.agent, self.env.to_ascii_lowercase()))
    }

    /// Checks the settings that serde cannot.
    pub fn validate(&self) -> Result<(), TrainerError> {
        self.ppo.validate().map_err(|e| match e {
            // PPO's messages name the field inside `[ppo]`.
            xlvin_ppo::PpoError::Config(m) => TrainerError::Config(format!("ppo.{m}")),
            other => TrainerError::Config(other.to_string()),
        })?;
        // Before any run directory exists (the error names the id and the known ones).
        check_env_id(&self.env)?;
        if self.agent.mazes_only() && !EnvFamily::of(&self.env).is_maze() {
            return Err(TrainerError::Config(needs_maze(self.agent, &self.env)));
        }
        if self.maze.is_some() && !EnvFamily::of(&self.env).is_maze() {
            return Err(TrainerError::Config(format!(
                "[maze] configures maze environments, and env = {:?} is not one",
                self.env
            )));
        }
        if self.atari.is_some() && !EnvFamily::of(&self.env).is_atari() {
            return Err(TrainerError::Config(format!(
                "[atari] configures Atari games, and env = {:?} is not one",
                self.env
            )));
        }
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
        if let Some(s) = self.seeds.iter().find(|&&s| s >= xlvin_seeds::MAX_RUN_SEED) {
            return Err(TrainerError::Config(format!(
                "seed {s} is too large (seeds must be below {})",
                xlvin_seeds::MAX_RUN_SEED
            )));
        }
        for (name, value) in [
            ("eval.episodes", self.eval.episodes),
            ("eval.lanes", self.eval.lanes),
            ("run.checkpoint_every", self.run.checkpoint_every),
        ] {
            if value == 0 {
                return Err(TrainerError::Config(format!(
                    "{name} = 0 must be at least 1"
                )));
            }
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

/// One config file as a table, the files it `extends` (relative to it) merged below it.
fn read_layer(path: &Path, depth: usize) -> Result<toml::Table, TrainerError> {
    if depth > MAX_EXTENDS_DEPTH {
        return Err(TrainerError::Config(format!(
            "{}: `{EXTENDS_KEY}` chains more than {MAX_EXTENDS_DEPTH} files deep (a cycle?)",
            path.display()
        )));
    }
    let text = std::fs::read_to_string(path).map_err(|source| TrainerError::ReadConfig {
        path: path.to_path_buf(),
        source,
    })?;
    let in_file = |msg: String| TrainerError::Config(format!("{}: {msg}", path.display()));
    let mut table: toml::Table = text.parse().map_err(|e| in_file(format!("TOML: {e}")))?;
    let mut merged = toml::Table::new();
    if let Some(extends) = table.remove(EXTENDS_KEY) {
        let files = extends
            .as_array()
            .and_then(|a| {
                a.iter()
                    .map(toml::Value::as_str)
                    .collect::<Option<Vec<_>>>()
            })
            .ok_or_else(|| in_file(format!("`{EXTENDS_KEY}` must be an array of file names")))?;
        let base = path.parent().unwrap_or(Path::new("."));
        for f in files {
            merge(&mut merged, read_layer(&base.join(f), depth + 1)?);
        }
    }
    merge(&mut merged, table);
    Ok(merged)
}

/// Merges `top` into `base`: tables key by key, except tables with a `kind` key (tagged
/// choices), which replace, like every other value.
fn merge(base: &mut toml::Table, top: toml::Table) {
    for (key, value) in top {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(below)), toml::Value::Table(above))
                if !above.contains_key("kind") =>
            {
                merge(below, above)
            }
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// A `key.path=value` override of a config value (the value is TOML: `ppo.learning_rate=1e-3`,
/// `ppo.regime.kind="episodes"`, `seeds=[0,1,2]`; a bare word is taken as a string).
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// The table path and key (`["ppo", "learning_rate"]`).
    pub key: Vec<String>,
    /// The value set there.
    pub value: toml::Value,
}

impl Override {
    /// Sets `key` to `value` (e.g. a typed command-line flag).
    pub fn new(key: &str, value: impl Into<toml::Value>) -> Self {
        Self {
            key: key.split('.').map(str::to_string).collect(),
            value: value.into(),
        }
    }

    /// Applies the override to a config table (creating tables on the way).
    pub fn apply(&self, table: &mut toml::Table) -> Result<(), TrainerError> {
        let (last, parents) = self
            .key
            .split_last()
            .ok_or_else(|| TrainerError::Config("an override has an empty key".into()))?;
        let mut cur = table;
        for p in parents {
            let entry = cur
                .entry(p.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            cur = entry.as_table_mut().ok_or_else(|| {
                TrainerError::Config(format!(
                    "override of {}: {p} is not a table",
                    self.key.join(".")
                ))
            })?;
        }
        cur.insert(last.clone(), self.value.clone());
        Ok(())
    }
}

impl FromStr for Override {
    type Err = TrainerError;

    fn from_str(o: &str) -> Result<Self, Self::Err> {
        let (key, raw) = o.split_once('=').ok_or_else(|| {
            TrainerError::Value(format!("override {o:?} is not of the form key.path=value"))
        })?;
        let (key, raw) = (key.trim(), raw.trim());
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(TrainerError::Value(format!(
                "override {o:?} has an empty key"
            )));
        }
        Ok(Self::new(key, parse_value(raw)))
    }
}

impl fmt::Display for Override {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}", self.key.join("."), self.value)
    }
}

/// A TOML value, or a string when `raw` is not valid TOML.
fn parse_value(raw: &str) -> toml::Value {
    format!("v = {raw}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()))
}

/// The folder the config files are found in (`<workspace>/configs`), whatever the working
/// directory: every lookup of a config by name goes through it, and relative paths written
/// inside configs are taken relative to its parent (the workspace root).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConfigDir {
    dir: PathBuf,
}

impl Default for ConfigDir {
    /// [`ConfigDir::workspace`].
    fn default() -> Self {
        Self::workspace()
    }
}

impl ConfigDir {
    /// Configs in `dir`.
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self { dir: dir.into() }
    }

    /// The `configs/` folder of the workspace this crate was built in.
    pub fn workspace() -> Self {
        let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
        let root = crate_dir
            .parent()
            .and_then(Path::parent)
            .unwrap_or(crate_dir);
        Self::new(root.join("configs"))
    }

    /// The folder itself.
    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// `path` as written in a config: absolute paths as they are, relative ones from the
    /// folder's parent (the workspace root).
    pub fn resolve(&self, path: &Path) -> PathBuf {
        if path.is_absolute() {
            path.to_path_buf()
        } else {
            self.dir.parent().unwrap_or(&self.dir).join(path)
        }
    }

    /// The low-data layer of `env` (`lowdata/<env>.toml`), if there is one.
    pub fn lowdata(&self, env: &str) -> Option<PathBuf> {
        self.existing(format!("lowdata/{}.toml", env.to_ascii_lowercase()))
    }

    /// The usual-budget layer of `env` (`standard/<env>.toml`), if there is one.
    pub fn standard(&self, env: &str) -> Option<PathBuf> {
        self.existing(format!("standard/{}.toml", env.to_ascii_lowercase()))
    }

    /// The `[model]` layer of `agent` (`agents/<agent>.toml`), if there is one.
    pub fn agent(&self, agent: AgentKind) -> Option<PathBuf> {
        self.existing(format!("agents/{agent}.toml"))
    }

    /// The layers `cargo xtask train --agent A --env E` uses without `--config`: the
    /// environment's low-data layer (else its usual-budget layer), then the agent's layer;
    /// those that exist (none: the built-in defaults).
    pub fn default_layers(&self, agent: AgentKind, env: &str) -> Vec<PathBuf> {
        self.lowdata(env)
            .or_else(|| self.standard(env))
            .into_iter()
            .chain(self.agent(agent))
            .collect()
    }

    /// The executor pretraining config of `graphs` (`executor/<graphs>.toml`), if present.
    pub fn executor(&self, graphs: GraphFamily) -> Option<PathBuf> {
        self.existing(format!("executor/{graphs}.toml"))
    }

    fn existing(&self, rel: String) -> Option<PathBuf> {
        let p = self.dir.join(rel);
        p.is_file().then_some(p)
    }
}

/// A list of run seeds, as `--seeds` writes it (see [`parse_seeds`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SeedList(pub Vec<u64>);

impl FromStr for SeedList {
    type Err = TrainerError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        parse_seeds(s).map(SeedList)
    }
}

/// Parses `--seeds` syntax: `0..5` (end exclusive), `0..=4`, or `0,1,2`.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>, TrainerError> {
    let bad = || TrainerError::Value(format!("seeds {s:?}: expected a..b, a..=b or a,b,c"));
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

/// Checks that `id` names an environment: a registered one, a maze id or an Atari game
/// (the error lists them).
pub fn check_env_id(id: &str) -> Result<(), TrainerError> {
    match EnvFamily::of(id) {
        EnvFamily::Maze { .. } => return Ok(()),
        EnvFamily::Atari => return crate::atari::check_id(id),
        EnvFamily::Gymnasium => {}
    }
    xlvin_envs::spec(id).map(|_| ()).map_err(|e| match e {
        xlvin_envs::EnvError::UnknownEnv(id) => {
            let known: Vec<&str> = xlvin_envs::registry::ids().collect();
            TrainerError::Config(format!(
                "unknown environment id {id:?} (known: {}, the mazes Maze{{N}}x{{N}}-v0: Maze8x8-v0, Maze16x16-v0, and the Atari games <Game>NoFrameskip-v4)",
                known.join(", ")
            ))
        }
        other => TrainerError::Config(other.to_string()),
    })
}

/// The error of a grid planner (`vin`, `gvin`, `gppn`) asked to run on `env`, which is no maze.
pub fn needs_maze(agent: impl std::fmt::Display, env: &str) -> String {
    format!(
        "agent {agent} plans on a grid: it needs a maze env (Maze8x8-v0, Maze16x16-v0), not {env:?}"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maze_ids_pass_the_env_check_and_malformed_ones_list_the_known_ids() {
        assert!(check_env_id("Maze16x16-v0").is_ok());
        let err = check_env_id("Maze8x9-v0").unwrap_err().to_string();
        assert!(
            err.contains("Maze8x8-v0") && err.contains("CartPole-v1"),
            "{err}"
        );
    }

    use xlvin_ppo::Regime;

    fn ov(s: &str) -> Override {
        s.parse().unwrap()
    }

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
                ov("ppo.learning_rate=7e-4"),
                ov("seeds=[1, 2]"),
                ov("env=Acrobot-v1"),
                ov(
                    "ppo.regime={kind=\"episodes\", num_envs=1, rollouts=20, episodes_per_rollout=5, ppo_updates=10}",
                ),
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
        let e = ExperimentConfig::from_toml_str("", &[ov("ppo.gamma=2.0")]).unwrap_err();
        assert!(e.to_string().contains("gamma"), "{e}");
        assert_eq!(
            "noequals".parse::<Override>().unwrap_err().to_string(),
            "override \"noequals\" is not of the form key.path=value"
        );
        assert!(ExperimentConfig::from_toml_str("", &[ov("seeds=[]")]).is_err());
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

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, text).unwrap();
        p
    }

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("xlvin-config-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn layers_merge_tables_key_by_key_and_tagged_tables_replace() {
        let d = tmp("layers");
        write(
            &d,
            "base/ppo.toml",
            "[ppo]\nlearning_rate = 1e-3\nupdate_epochs = 3\n",
        );
        let env = write(
            &d,
            "env.toml",
            "extends = [\"base/ppo.toml\"]\nenv = \"Acrobot-v1\"\n[ppo]\nupdate_epochs = 2\n\
             [ppo.regime]\nkind = \"episodes\"\nnum_envs = 5\nrollouts = 20\n\
             episodes_per_rollout = 5\nppo_updates = 5\n",
        );
        let agent = write(
            &d,
            "agent.toml",
            "agent = \"ppo\"\n[model]\nhidden = [8]\n[ppo.regime]\nkind = \"steps\"\n\
             num_envs = 2\nnum_steps = 8\ntotal_steps = 64\n",
        );
        let cfg = ExperimentConfig::load_layers(&[env, agent], &[ov("seeds=[3]")]).unwrap();
        assert_eq!(cfg.env, "Acrobot-v1");
        assert_eq!(cfg.agent, AgentKind::Ppo);
        assert_eq!(cfg.ppo.learning_rate, 1e-3);
        assert_eq!(cfg.ppo.update_epochs, 2);
        assert_eq!(cfg.seeds, vec![3]);
        // The agent layer's regime replaced the episode regime instead of merging into it.
        assert!(matches!(
            cfg.ppo.regime,
            Regime::Steps {
                total_steps: 64,
                ..
            }
        ));
        assert_eq!(
            cfg.model.get("hidden"),
            Some(&toml::Value::Array(vec![8.into()]))
        );
    }

    #[test]
    fn a_missing_layer_or_an_extends_cycle_is_a_clear_error() {
        let d = tmp("cycle");
        let a = write(&d, "a.toml", "extends = [\"b.toml\"]\n");
        write(&d, "b.toml", "extends = [\"a.toml\"]\n");
        let e = ExperimentConfig::load(&a, &[]).unwrap_err().to_string();
        assert!(e.contains("chains more than 8 files deep"), "{e}");
        let missing = d.join("none.toml");
        let e = ExperimentConfig::load(&missing, &[]).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("cannot read config file {}", missing.display())
        );
        assert!(std::error::Error::source(&e).is_some());
    }

    #[test]
    fn the_workspace_configs_are_found_from_any_directory() {
        let configs = ConfigDir::workspace();
        assert!(configs.path().is_absolute());
        let layers = configs.default_layers(AgentKind::XlvinR, "CartPole-v0");
        assert_eq!(
            layers,
            vec![
                configs.path().join("lowdata/cartpole-v0.toml"),
                configs.path().join("agents/xlvin-r.toml")
            ]
        );
        assert!(configs.executor(GraphFamily::Random).is_some());
        assert_eq!(
            configs.resolve(Path::new("runs/x")),
            configs.path().parent().unwrap().join("runs/x")
        );
    }

    #[test]
    fn every_shipped_layer_combination_loads() {
        let configs = ConfigDir::workspace();
        for env in ["CartPole-v0", "Acrobot-v1", "MountainCar-v0", "CartPole-v1"] {
            for &agent in AgentKind::all().iter().filter(|a| !a.mazes_only()) {
                let layers = configs.default_layers(agent, env);
                assert!(!layers.is_empty(), "{agent} on {env}");
                let cfg = ExperimentConfig::load_layers(&layers, &[])
                    .unwrap_or_else(|e| panic!("{agent} on {env}: {e}"));
                assert_eq!((cfg.agent, cfg.env.as_str()), (agent, env));
            }
        }
    }
}
