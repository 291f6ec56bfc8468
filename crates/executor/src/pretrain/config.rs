//! What a pretraining run is: its settings ([`PretrainConfig`], the TOML files in
//! `configs/`), their validation, the learning-rate schedule, the built-in defaults of
//! each graph family, and the graphs a run draws.

use crate::ExecutorError;
use crate::model::ExecutorModelConfig;
use crate::processor::Aggregation;
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};
use xlvin_graph::{GraphFamily, GraphKind, Mdp, RandomDeterministic, ViConfig};

/// A held-out evaluation set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalSet {
    /// Name in the reports (e.g. `random-50`).
    pub name: String,
    /// Generator.
    pub graphs: GraphKind,
    /// Number of graphs.
    pub count: usize,
}

/// Everything a pretraining run needs (the TOML files in `configs/` are this struct).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PretrainConfig {
    /// Training graph generator.
    pub graphs: GraphKind,
    /// Number of training graphs.
    pub train_graphs: usize,
    /// Number of held-out graphs from the training generator (validation loss per epoch).
    pub val_graphs: usize,
    /// Discount of value iteration.
    pub gamma: f64,
    /// VI stopping tolerance on `max |v_{t+1} - v_t|`.
    pub vi_tol: f64,
    /// Cap on the number of VI steps.
    pub max_vi_steps: usize,
    /// Training epochs (passes over all supervised (graph, step) samples).
    pub epochs: usize,
    /// (graph, VI step) samples per minibatch.
    pub batch_size: usize,
    /// Adam learning rate (at the start).
    pub lr: f64,
    /// Learning rate at the end of training, reached by cosine decay over all minibatches
    /// (`None`: constant `lr`).
    pub lr_final: Option<f64>,
    /// Seed of graph generation, initial weights and shuffling (through
    /// `xlvin_seeds::executor_seed`).
    pub seed: u64,
    /// The model.
    pub model: ExecutorModelConfig,
    /// Extra evaluation sets (larger graphs) besides the held-out training-size set.
    pub eval: Vec<EvalSet>,
    /// Rollouts in evaluation run for `ceil(factor * T)` steps, `T` = the most exact VI
    /// steps of the set (longer horizons test stability past convergence).
    pub horizon_factor: f64,
    /// Executor steps chained per training sample (the authors' `gnn_steps`,
    /// `old_xlvin/gnn_executor/main.py`): 1 (default) is the teacher-forced one-step loss;
    /// `n > 1` runs [`ExecutorModel::forward_chained`](crate::ExecutorModel::forward_chained)
    /// from the exact `v_t` for `n` steps (latents chained, encoded inputs re-added before
    /// every step after the first) and sums the MSE of each step's decoded output against
    /// `v_{t+i+1} - v_{t+i}` over the steps the graph's VI trace has. Requires
    /// `model.processor_steps = 1`.
    pub chained_steps: usize,
}

impl Default for PretrainConfig {
    fn default() -> Self {
        let random = |n| {
            GraphKind::Random(RandomDeterministic {
                num_states: n,
                num_actions: 8,
            })
        };
        Self {
            graphs: random(20),
            train_graphs: 150,
            val_graphs: 50,
            gamma: 0.9,
            vi_tol: 1e-4,
            max_vi_steps: 500,
            epochs: 8,
            batch_size: 32,
            lr: 3e-3,
            lr_final: Some(1e-5),
            seed: 0,
            model: ExecutorModelConfig::default(),
            eval: vec![
                EvalSet {
                    name: "random-50".into(),
                    graphs: random(50),
                    count: 50,
                },
                EvalSet {
                    name: "random-100".into(),
                    graphs: random(100),
                    count: 50,
                },
            ],
            horizon_factor: 2.0,
            chained_steps: 1,
        }
    }
}

impl PretrainConfig {
    /// The built-in pretraining settings of `family`, used when no config file is found
    /// (the files in `configs/` are the tuned recipes):
    ///
    /// - `random`: [`PretrainConfig::default`];
    /// - `cartpole`: the default with [`GraphFamily::default_kind`] (CartPole trees of
    ///   depth 10), minibatches of 16 samples (trees have up to `2^11 - 1` states) and no
    ///   extra evaluation sets;
    /// - `erdos-renyi`: the default with [`GraphFamily::default_kind`], sum aggregation
    ///   (an expectation over successors is a sum of `P`-weighted messages) and no extra
    ///   evaluation sets;
    /// - `maze`: the default with [`GraphFamily::default_kind`] (8x8 maze MDPs of
    ///   difficulty 1..=8) and no extra evaluation sets (the maze agent's recipe is
    ///   `configs/executor/maze-mdp.toml`).
    pub fn for_family(family: GraphFamily) -> Self {
        let default = Self::default();
        match family {
            GraphFamily::Random => default,
            GraphFamily::Cartpole => Self {
                graphs: family.default_kind(),
                batch_size: 16,
                eval: Vec::new(),
                ..default
            },
            GraphFamily::Maze => Self {
                graphs: family.default_kind(),
                eval: Vec::new(),
                ..default
            },
            GraphFamily::ErdosRenyi => {
                let mut cfg = Self {
                    graphs: family.default_kind(),
                    eval: Vec::new(),
                    ..default
                };
                cfg.model.processor.aggregation = Aggregation::Sum;
                cfg
            }
        }
    }

    /// The learning rate of minibatch `step` of `total`: cosine decay from `lr` to
    /// `lr_final` (constant without `lr_final`).
    pub fn lr_at(&self, step: usize, total: usize) -> f64 {
        match self.lr_final {
            None => self.lr,
            Some(end) => {
                let frac = step as f64 / total.saturating_sub(1).max(1) as f64;
                end + 0.5 * (self.lr - end) * (1.0 + (std::f64::consts::PI * frac.min(1.0)).cos())
            }
        }
    }

    /// VI settings of this config.
    pub fn vi(&self) -> ViConfig {
        ViConfig {
            gamma: self.gamma,
            tol: self.vi_tol,
            max_steps: self.max_vi_steps,
        }
    }

    /// Reads a TOML config file (missing keys take the defaults of
    /// [`PretrainConfig::default`]; unknown keys are an error).
    pub fn from_toml_file(path: &std::path::Path) -> Result<Self, ExecutorError> {
        let text = std::fs::read_to_string(path).map_err(crate::io_err("read", path))?;
        let cfg: Self = toml::from_str(&text).map_err(|source| ExecutorError::Toml {
            path: path.display().to_string(),
            source: Box::new(source),
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Checks the settings make sense.
    pub fn validate(&self) -> Result<(), ExecutorError> {
        let bad = |m: &str| Err(ExecutorError::Config(m.to_string()));
        if !(0.0..1.0).contains(&self.gamma) {
            return bad(&format!("gamma = {} must lie in [0, 1)", self.gamma));
        }
        for (name, value) in [
            ("train_graphs", self.train_graphs),
            ("batch_size", self.batch_size),
            ("max_vi_steps", self.max_vi_steps),
            ("chained_steps", self.chained_steps),
            ("model.processor.latent", self.model.processor.latent),
            ("model.processor_steps", self.model.processor_steps),
        ] {
            if value == 0 {
                return bad(&format!("{name} = 0 must be at least 1"));
            }
        }
        let positive = |x: f64| x > 0.0 && x.is_finite();
        for (name, value) in [
            ("lr", Some(self.lr)),
            ("vi_tol", Some(self.vi_tol)),
            ("lr_final", self.lr_final),
        ] {
            if let Some(v) = value
                && !positive(v)
            {
                return bad(&format!("{name} = {v} must be positive"));
            }
        }
        if self.horizon_factor.is_nan() || self.horizon_factor < 1.0 {
            return bad(&format!(
                "horizon_factor = {} must be >= 1",
                self.horizon_factor
            ));
        }
        if self.chained_steps > 1 && self.model.processor_steps != 1 {
            return bad(
                "chained_steps > 1 chains single processor steps: model.processor_steps must be 1",
            );
        }
        if self.model.processor.edge_dim != 2 {
            return bad(
                "the pretraining model uses edge features (P, gamma): processor.edge_dim must be 2",
            );
        }
        let generators = std::iter::once(("graphs".to_string(), &self.graphs)).chain(
            self.eval
                .iter()
                .enumerate()
                .map(|(i, set)| (format!("eval[{i}].graphs"), &set.graphs)),
        );
        for (path, kind) in generators {
            if let Err(e) = kind.validate() {
                return bad(&e.within(&path).to_string());
            }
        }
        Ok(())
    }

    /// The held-out graphs [`pretrain`](crate::pretrain()) validates on each epoch and
    /// reports first: the same generator, drawn by the same seeded generator right after
    /// the training graphs (what `cargo xtask pretrain-executor --dump` writes).
    pub fn held_out_graphs(&self) -> Result<Vec<Mdp>, ExecutorError> {
        self.validate()?;
        let (_train, held_out) = self.draw_graphs(&mut self.data_rng())?;
        Ok(held_out)
    }

    /// The private generator of the run's data (graphs, shuffling).
    pub(crate) fn data_rng(&self) -> StdRng {
        StdRng::seed_from_u64(xlvin_seeds::executor_seed(self.seed))
    }

    /// Draws the training graphs, then the held-out graphs, from `rng`.
    pub(crate) fn draw_graphs(
        &self,
        rng: &mut StdRng,
    ) -> Result<(Vec<Mdp>, Vec<Mdp>), ExecutorError> {
        let train = self.graphs.generate_many(self.train_graphs, rng)?;
        let held_out = self.graphs.generate_many(self.val_graphs, rng)?;
        Ok((train, held_out))
    }
}

/// Changes to a [`PretrainConfig`] as the command line writes them: every `Some` replaces
/// the file's value ([`PretrainConfig::apply`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PretrainOverrides {
    /// States per training graph (random, Erdős–Rényi).
    pub num_states: Option<usize>,
    /// Actions per training graph (random, Erdős–Rényi).
    pub num_actions: Option<usize>,
    /// Tree depth (CartPole trees).
    pub depth: Option<usize>,
    /// Edge probability (Erdős–Rényi).
    pub edge_prob: Option<f64>,
    /// Training graphs.
    pub train_graphs: Option<usize>,
    /// Held-out graphs of the training kind.
    pub val_graphs: Option<usize>,
    /// Epochs.
    pub epochs: Option<usize>,
    /// (graph, VI step) samples per minibatch.
    pub batch_size: Option<usize>,
    /// Adam learning rate.
    pub lr: Option<f64>,
    /// Final learning rate of the cosine decay.
    pub lr_final: Option<f64>,
    /// Cap on VI steps per graph.
    pub max_vi_steps: Option<usize>,
    /// Seed.
    pub seed: Option<u64>,
    /// Latent size `k` of the processor.
    pub latent: Option<usize>,
    /// Drop the extra evaluation sets (the held-out set stays).
    pub no_extra_eval: bool,
}

impl PretrainConfig {
    /// Applies `o`, then validates. A size that does not fit the graph family (a depth for
    /// random graphs, a state or action count for CartPole trees) is an error.
    pub fn apply(&mut self, o: &PretrainOverrides) -> Result<(), ExecutorError> {
        let family = self.graphs.family();
        if o.depth.is_some() && family != GraphFamily::Cartpole {
            return Err(ExecutorError::Config(format!(
                "a tree depth applies to cartpole graphs only, these are {family} graphs"
            )));
        }
        if family == GraphFamily::Cartpole && (o.num_states.is_some() || o.num_actions.is_some()) {
            return Err(ExecutorError::Config(
                "cartpole trees have 2 actions and a size set by their depth".into(),
            ));
        }
        if family == GraphFamily::Maze && (o.num_states.is_some() || o.num_actions.is_some()) {
            return Err(ExecutorError::Config(
                "maze graphs have their free cells as states and one action per move: set graphs.size and graphs.moves in the config".into(),
            ));
        }
        if o.edge_prob.is_some() && family != GraphFamily::ErdosRenyi {
            return Err(ExecutorError::Config(format!(
                "an edge probability applies to erdos-renyi graphs only, these are {family} graphs"
            )));
        }
        match &mut self.graphs {
            GraphKind::Random(g) => {
                g.num_states = o.num_states.unwrap_or(g.num_states);
                g.num_actions = o.num_actions.unwrap_or(g.num_actions);
            }
            GraphKind::ErdosRenyi(g) => {
                g.num_states = o.num_states.unwrap_or(g.num_states);
                g.num_actions = o.num_actions.unwrap_or(g.num_actions);
                g.edge_prob = o.edge_prob.unwrap_or(g.edge_prob);
            }
            GraphKind::Cartpole(g) => g.depth = o.depth.unwrap_or(g.depth),
            GraphKind::Maze(_) => {}
        }
        self.train_graphs = o.train_graphs.unwrap_or(self.train_graphs);
        self.val_graphs = o.val_graphs.unwrap_or(self.val_graphs);
        self.epochs = o.epochs.unwrap_or(self.epochs);
        self.batch_size = o.batch_size.unwrap_or(self.batch_size);
        self.lr = o.lr.unwrap_or(self.lr);
        if o.lr_final.is_some() {
            self.lr_final = o.lr_final;
        }
        self.max_vi_steps = o.max_vi_steps.unwrap_or(self.max_vi_steps);
        self.seed = o.seed.unwrap_or(self.seed);
        if let Some(k) = o.latent {
            self.model.processor.latent = k;
        }
        if o.no_extra_eval {
            self.eval.clear();
        }
        self.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use xlvin_graph::MazeGraphs;
    use xlvin_graph::maze::{Generator, Moves};

    #[test]
    fn cosine_schedule_runs_from_lr_to_lr_final() {
        let cfg = PretrainConfig {
            lr: 1e-2,
            lr_final: Some(1e-4),
            ..Default::default()
        };
        assert!((cfg.lr_at(0, 11) - 1e-2).abs() < 1e-12);
        assert!((cfg.lr_at(5, 11) - 0.5 * (1e-2 + 1e-4)).abs() < 1e-12);
        assert!((cfg.lr_at(10, 11) - 1e-4).abs() < 1e-12);
        let constant = PretrainConfig {
            lr_final: None,
            ..Default::default()
        };
        assert_eq!(constant.lr_at(7, 11), constant.lr);
    }

    #[test]
    fn invalid_config_is_rejected() {
        let cfg = PretrainConfig {
            gamma: 1.5,
            ..Default::default()
        };
        assert!(matches!(cfg.validate(), Err(ExecutorError::Config(_))));
    }

    #[test]
    fn family_defaults_train_on_their_family() {
        for family in GraphFamily::ALL {
            let cfg = PretrainConfig::for_family(family);
            assert_eq!(cfg.graphs.family(), family);
            cfg.validate().unwrap();
        }
        // The trainer's built-in cartpole recipe.
        let cp = PretrainConfig::for_family(GraphFamily::Cartpole);
        assert_eq!(cp.graphs, GraphKind::Cartpole(Default::default()));
        assert_eq!(cp.batch_size, 16);
        assert!(cp.eval.is_empty());
        let random = PretrainConfig::for_family(GraphFamily::Random);
        let default = PretrainConfig::default();
        assert_eq!(random.graphs, default.graphs);
        assert_eq!(random.eval, default.eval);
        assert_eq!(random.batch_size, default.batch_size);
        let er = PretrainConfig::for_family(GraphFamily::ErdosRenyi);
        assert_eq!(er.model.processor.aggregation, Aggregation::Sum);
    }

    #[test]
    fn maze_graphs_parse_from_toml_and_bad_settings_name_their_field() {
        let cfg: PretrainConfig = toml::from_str(
            r#"
            graphs = { kind = "maze", size = 8, min_difficulty = 2, max_difficulty = 6 }
            [[eval]]
            name = "maze-16x16"
            count = 3
            graphs = { kind = "maze", size = 16, moves = 4, generator = { kind = "vin", max_obstacles = 5, max_obstacle_size = 2 } }
            "#,
        )
        .unwrap();
        cfg.validate().unwrap();
        assert_eq!(
            cfg.graphs,
            GraphKind::Maze(MazeGraphs {
                min_difficulty: 2,
                max_difficulty: 6,
                ..Default::default()
            })
        );
        let GraphKind::Maze(big) = cfg.eval[0].graphs else {
            panic!("{:?}", cfg.eval[0].graphs)
        };
        assert_eq!((big.size, big.moves), (16, Moves::Four));
        assert_eq!(big.generator, Generator::vin(16, Some(5), Some(2)));
        let error = |text: &str| {
            toml::from_str::<PretrainConfig>(text)
                .unwrap()
                .validate()
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            error(r#"graphs = { kind = "maze", size = 0 }"#),
            "invalid pretraining config: graphs.size = 0 must be at least 2"
        );
        assert_eq!(
            error(
                r#"
                [[eval]]
                name = "long"
                count = 1
                graphs = { kind = "maze", size = 4, max_difficulty = 20 }
                "#
            ),
            "invalid pretraining config: eval[0].graphs.max_difficulty = 20 must lie in 1..=15 \
             (min_difficulty..=size * size - 1)"
        );
        assert_eq!(
            error(r#"graphs = { kind = "maze", min_difficulty = 5, max_difficulty = 3 }"#),
            "invalid pretraining config: graphs.max_difficulty = 3 must lie in 5..=63 \
             (min_difficulty..=size * size - 1)"
        );
        // A misspelt key is refused by the parser, naming it.
        let typo = toml::from_str::<PretrainConfig>(r#"graphs = { kind = "maze", sise = 8 }"#)
            .unwrap_err()
            .to_string();
        assert!(typo.contains("sise"), "{typo}");
        // Size overrides of the command line do not apply to mazes.
        let mut maze = PretrainConfig::for_family(GraphFamily::Maze);
        let e = maze
            .apply(&PretrainOverrides {
                num_states: Some(30),
                ..Default::default()
            })
            .unwrap_err();
        assert!(e.to_string().contains("graphs.size"), "{e}");
    }

    #[test]
    fn held_out_graphs_follow_the_training_graphs_of_the_seeded_generator() {
        let cfg = PretrainConfig {
            graphs: GraphKind::Random(RandomDeterministic {
                num_states: 4,
                num_actions: 2,
            }),
            train_graphs: 3,
            val_graphs: 2,
            seed: 7,
            ..Default::default()
        };
        let mut rng = StdRng::seed_from_u64(7);
        let all = cfg.graphs.generate_many(5, &mut rng).unwrap();
        assert_eq!(cfg.held_out_graphs().unwrap(), all[3..]);
    }

    #[test]
    fn overrides_replace_what_they_name_and_reject_what_does_not_fit_the_family() {
        let mut cfg = PretrainConfig::default();
        cfg.apply(&PretrainOverrides {
            num_states: Some(7),
            epochs: Some(2),
            latent: Some(16),
            no_extra_eval: true,
            ..Default::default()
        })
        .unwrap();
        assert!(matches!(cfg.graphs, GraphKind::Random(g) if g.num_states == 7));
        assert_eq!((cfg.epochs, cfg.model.processor.latent), (2, 16));
        assert!(cfg.eval.is_empty());
        let e = PretrainConfig::default()
            .apply(&PretrainOverrides {
                depth: Some(3),
                ..Default::default()
            })
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid pretraining config: a tree depth applies to cartpole graphs only, these are random graphs"
        );
        let mut tree = PretrainConfig::for_family(GraphFamily::Cartpole);
        assert!(
            tree.apply(&PretrainOverrides {
                num_actions: Some(4),
                ..Default::default()
            })
            .is_err()
        );
    }
}
