//! The environments of an experiment: a Gymnasium id from `xlvin-envs`' registry
//! (`CartPole-v0`, ...) or a grid maze of `xlvin-maze` (`Maze8x8-v0`, `Maze16x16-v0`)
//! with its dataset and the continual-maze protocol ([`crate::maze_section::MazeSection`], the `[maze]` table).
//!
//! [`EnvSource`] is built once per experiment and hands out environments: for evaluation
//! ([`EnvSource::make`]; a maze draws a held-out test maze of any level on every reset) and,
//! for mazes, the training lanes of the curriculum ([`crate::continual`]).

use std::path::Path;
use std::sync::Arc;

use anyhow::Context;
use xlvin_envs::Env;
use xlvin_maze::{Dataset, MazeEnv, Split};

use xlvin_envs::EnvFamily;

use crate::maze_section::MazeSection;

use crate::atari::AtariSource;
use crate::config::{ConfigDir, ExperimentConfig};

/// A maze experiment's environment: side, dataset and protocol.
#[derive(Debug, Clone)]
pub struct MazeSource {
    /// The id, `Maze{n}x{n}-v0`.
    pub id: String,
    /// The side `n`.
    pub size: usize,
    /// The mazes (train and test splits).
    pub dataset: Arc<Dataset>,
    /// The `[maze]` table.
    pub section: MazeSection,
    /// Where the dataset came from (a file, or "generated"), for the records.
    pub origin: String,
}

impl MazeSource {
    /// A maze env drawing from `split` (and `level`, if given) on every reset.
    pub fn env(&self, split: Split, level: Option<u32>) -> anyhow::Result<MazeEnv> {
        MazeEnv::from_dataset(
            self.dataset.clone(),
            split,
            level,
            self.section.env_config(),
        )
        .with_context(|| format!("{} from {}", self.id, self.origin))
    }
}

/// Where an experiment's environments come from.
#[derive(Debug, Clone)]
pub enum EnvSource {
    /// A registered environment (`xlvin_envs::make`), with its time limit.
    Registry(String),
    /// An Atari game (`xlvin-atari`, feature `atari`; [`crate::atari`]).
    Atari(AtariSource),
    /// A grid maze with its dataset.
    Maze(Arc<MazeSource>),
}

impl EnvSource {
    /// The environments of `cfg`: its `env` id, and for a maze the `[maze]` table (a
    /// dataset file is resolved through `configs`).
    pub fn new(cfg: &ExperimentConfig, configs: &ConfigDir) -> anyhow::Result<Self> {
        // The env id, `[maze]` only on a maze, grid planners only on a maze.
        cfg.validate()?;
        if EnvFamily::of(&cfg.env).is_atari() {
            return Ok(Self::Atari(AtariSource {
                id: cfg.env.clone(),
                section: cfg.atari.clone().unwrap_or_default(),
            }));
        }
        let Some(n) = EnvFamily::of(&cfg.env).maze_size() else {
            return Ok(Self::Registry(cfg.env.clone()));
        };
        let section = cfg.maze.clone().unwrap_or_default();
        let (dataset, origin) = match &section.dataset {
            Some(file) => {
                let path = configs.resolve(file);
                (load_dataset(&path)?, path.display().to_string())
            }
            None => {
                let dc = section.dataset_config(n);
                let d = Dataset::generate(&dc).context("[maze] generating the dataset")?;
                (d, format!("generated ({n}x{n}, seed {})", dc.seed))
            }
        };
        if dataset.size() != n {
            anyhow::bail!(
                "[maze] dataset {origin} holds {m}x{m} mazes, and env = {:?} is {n}x{n}",
                cfg.env,
                m = dataset.size()
            );
        }
        let source = MazeSource {
            id: cfg.env.clone(),
            size: n,
            dataset: Arc::new(dataset),
            section,
            origin,
        };
        // The protocol's levels must have train and test mazes (the error names the level).
        xlvin_maze::Curriculum::from_config(&source.section.curriculum(), &source.dataset)
            .with_context(|| format!("[maze] protocol on the dataset {}", source.origin))?;
        Ok(Self::Maze(Arc::new(source)))
    }

    /// The id.
    pub fn id(&self) -> &str {
        match self {
            Self::Registry(id) => id,
            Self::Atari(a) => &a.id,
            Self::Maze(m) => &m.id,
        }
    }

    /// The maze, when it is one.
    pub fn maze(&self) -> Option<&Arc<MazeSource>> {
        match self {
            Self::Maze(m) => Some(m),
            Self::Registry(_) | Self::Atari(_) => None,
        }
    }

    /// An environment for evaluation: the registered one, a maze env that draws a
    /// held-out test maze of any level on every reset, or an Atari game played whole
    /// (unclipped, all lives).
    pub fn make(&self) -> anyhow::Result<Box<dyn Env + Send>> {
        match self {
            // The environment's error names the id.
            Self::Registry(id) => Ok(xlvin_envs::make(id)?),
            Self::Atari(a) => crate::atari::make_eval(a),
            Self::Maze(m) => Ok(Box::new(m.env(Split::Test, None)?)),
        }
    }

    /// Observation length and action count.
    pub fn dims(&self) -> anyhow::Result<(usize, usize)> {
        let env = self.make()?;
        let n = env.action_space().discrete_n().ok_or_else(|| {
            anyhow::anyhow!(
                "{} has a continuous action space; the agents need discrete actions",
                self.id()
            )
        })?;
        Ok((env.observation_space().flat_dim(), n))
    }
}

/// Reads a dataset file of `cargo xtask mazes` (the error names the file).
pub fn load_dataset(path: &Path) -> anyhow::Result<Dataset> {
    Dataset::load(path).with_context(|| format!("[maze] dataset {}", path.display()))
}
