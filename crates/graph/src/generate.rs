//! Seeded generators of synthetic MDPs for executor pretraining (seed appendix E).

use crate::maze::{InvalidSetting, MazeGraphs};
use crate::mdp::{Mdp, MdpError};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// Random deterministic graphs (seed eqs. 8-10): every (s, a) goes to
/// `T(s, a) ~ Uniform(S)` with probability 1 and `R(s, a) ~ N(0, 1)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RandomDeterministic {
    /// Number of states, default 20.
    pub num_states: usize,
    /// Number of actions, default 8.
    pub num_actions: usize,
}

impl Default for RandomDeterministic {
    fn default() -> Self {
        Self {
            num_states: 20,
            num_actions: 8,
        }
    }
}

impl RandomDeterministic {
    /// Draws one graph.
    pub fn generate<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<Mdp, MdpError> {
        let (s, a) = (self.num_states, self.num_actions);
        if s == 0 || a == 0 {
            return Err(MdpError::Empty {
                states: s,
                actions: a,
            });
        }
        let next: Vec<usize> = (0..s * a).map(|_| rng.random_range(0..s)).collect();
        let rewards: Vec<f64> = (0..s * a).map(|_| StandardNormal.sample(rng)).collect();
        Mdp::deterministic(s, a, &next, rewards)
    }
}

/// Erdős–Rényi stochastic graphs: every state `s'` is a successor of (s, a) with
/// probability `edge_prob` (one uniformly drawn successor is added if none was), the
/// transition weights are `Uniform(0, 1]` normalised per (s, a), and
/// `R(s, a) ~ Uniform(reward_low, reward_high)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ErdosRenyi {
    /// Number of states, default 20.
    pub num_states: usize,
    /// Number of actions, default 8.
    pub num_actions: usize,
    /// Edge probability, default 0.2.
    pub edge_prob: f64,
    /// Lower reward bound, default -1.
    pub reward_low: f64,
    /// Upper reward bound, default 1.
    pub reward_high: f64,
}

impl Default for ErdosRenyi {
    fn default() -> Self {
        Self {
            num_states: 20,
            num_actions: 8,
            edge_prob: 0.2,
            reward_low: -1.0,
            reward_high: 1.0,
        }
    }
}

impl ErdosRenyi {
    /// Draws one graph.
    pub fn generate<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<Mdp, MdpError> {
        let (s, a) = (self.num_states, self.num_actions);
        if s == 0 || a == 0 {
            return Err(MdpError::Empty {
                states: s,
                actions: a,
            });
        }
        let p = self.edge_prob.clamp(0.0, 1.0);
        let (lo, hi) = (
            self.reward_low.min(self.reward_high),
            self.reward_low.max(self.reward_high),
        );
        let mut transitions = Vec::new();
        let mut rewards = Vec::with_capacity(s * a);
        let mut weights = Vec::with_capacity(s);
        for st in 0..s {
            for ac in 0..a {
                weights.clear();
                for s2 in 0..s {
                    if rng.random_bool(p) {
                        // 1 - U[0, 1) lies in (0, 1]: never a zero weight.
                        weights.push((s2, 1.0 - rng.random::<f64>()));
                    }
                }
                if weights.is_empty() {
                    weights.push((rng.random_range(0..s), 1.0));
                }
                let total: f64 = weights.iter().map(|w| w.1).sum();
                transitions.extend(weights.iter().map(|&(s2, w)| (st, ac, s2, w / total)));
                rewards.push(if hi > lo {
                    rng.random_range(lo..hi)
                } else {
                    lo
                });
            }
        }
        Mdp::new(s, a, &transitions, rewards)
    }
}

/// CartPole-style binary trees (seed Figure 8, right).
///
/// Actions: 0 = push left, 1 = push right. The root (depth 0) is balanced. A child at
/// depth `d` reached with imbalance `i = #right - #left` along its path *fails* with
/// probability `p_fail(d, i) = clamp(depth_weight * d / D + imbalance_weight * |i| / D, 0, 1)`
/// (`D` = `depth`), so deeper and more one-sided nodes fail more often, as a pole falls
/// after repeated pushes to one side. The transition into a surviving child has reward 1,
/// into a failing one reward 0. Failed nodes and the surviving nodes at depth `D` (the
/// time-out) are absorbing: both actions loop back with reward 0. Children of failed
/// nodes are not created, so the number of states varies (at most `2^(D+1) - 1`).
/// States are numbered in BFS order, root 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CartPoleTree {
    /// Tree depth `D`, default 10 (authors' code).
    pub depth: usize,
    /// Weight of the depth in the failure probability, default 0.3.
    pub depth_weight: f64,
    /// Weight of the left/right imbalance in the failure probability, default 0.7.
    pub imbalance_weight: f64,
}

impl Default for CartPoleTree {
    fn default() -> Self {
        Self {
            depth: 10,
            depth_weight: 0.3,
            imbalance_weight: 0.7,
        }
    }
}

impl CartPoleTree {
    /// Number of actions of these graphs.
    pub const NUM_ACTIONS: usize = 2;

    /// Failure probability of a node at depth `d` with imbalance `i`.
    pub fn fail_prob(&self, d: usize, i: i64) -> f64 {
        let dd = self.depth.max(1) as f64;
        (self.depth_weight * d as f64 / dd + self.imbalance_weight * i.unsigned_abs() as f64 / dd)
            .clamp(0.0, 1.0)
    }

    /// Draws one tree.
    pub fn generate<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<Mdp, MdpError> {
        // BFS queue of (depth, imbalance, failed); index = state number.
        let mut nodes: Vec<(usize, i64, bool)> = vec![(0, 0, false)];
        let mut next = Vec::new();
        let mut rewards = Vec::new();
        let mut head = 0;
        while head < nodes.len() {
            let (d, imb, failed) = nodes[head];
            if failed || d == self.depth {
                next.extend([head, head]);
                rewards.extend([0.0, 0.0]);
            } else {
                for a in 0..Self::NUM_ACTIONS {
                    let ci = imb + if a == 1 { 1 } else { -1 };
                    let fails = rng.random_bool(self.fail_prob(d + 1, ci));
                    next.push(nodes.len());
                    rewards.push(if fails { 0.0 } else { 1.0 });
                    nodes.push((d + 1, ci, fails));
                }
            }
            head += 1;
        }
        Mdp::deterministic(nodes.len(), Self::NUM_ACTIONS, &next, rewards)
    }
}

/// The graph families executors are pretrained on, by name: the one spelling used by
/// configs, the command line and run directories (`random`, `cartpole`, `erdos-renyi`,
/// `maze`).
/// [`GraphKind`] is a family with its generator's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GraphFamily {
    /// Random deterministic graphs ([`RandomDeterministic`]; XLVIN-R).
    Random,
    /// CartPole-style binary trees ([`CartPoleTree`]; XLVIN-CP).
    Cartpole,
    /// Erdős–Rényi stochastic graphs ([`ErdosRenyi`]).
    ErdosRenyi,
    /// The MDPs of generated grid mazes ([`MazeGraphs`]; the maze XLVIN's own graphs).
    Maze,
}

impl GraphFamily {
    /// Every family, in a fixed order.
    pub const ALL: [GraphFamily; 4] = [Self::Random, Self::Cartpole, Self::ErdosRenyi, Self::Maze];

    /// The family's name (`random`, `cartpole`, `erdos-renyi`, `maze`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Random => "random",
            Self::Cartpole => "cartpole",
            Self::ErdosRenyi => "erdos-renyi",
            Self::Maze => "maze",
        }
    }

    /// The family with its generator's default settings.
    pub fn default_kind(self) -> GraphKind {
        match self {
            Self::Random => GraphKind::Random(RandomDeterministic::default()),
            Self::Cartpole => GraphKind::Cartpole(CartPoleTree::default()),
            Self::ErdosRenyi => GraphKind::ErdosRenyi(ErdosRenyi::default()),
            Self::Maze => GraphKind::Maze(MazeGraphs::default()),
        }
    }
}

impl std::fmt::Display for GraphFamily {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A graph family name that is none of [`GraphFamily::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown graph family {0:?} (expected random, cartpole, erdos-renyi or maze)")]
pub struct UnknownGraphFamily(pub String);

impl std::str::FromStr for GraphFamily {
    type Err = UnknownGraphFamily;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| UnknownGraphFamily(s.to_string()))
    }
}

/// Which generator, with its settings (serde-tagged by `kind` for config files).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum GraphKind {
    /// [`RandomDeterministic`].
    Random(RandomDeterministic),
    /// [`ErdosRenyi`].
    ErdosRenyi(ErdosRenyi),
    /// [`CartPoleTree`].
    Cartpole(CartPoleTree),
    /// [`MazeGraphs`].
    Maze(MazeGraphs),
}

impl GraphKind {
    /// The family of this generator.
    pub fn family(&self) -> GraphFamily {
        match self {
            Self::Random(_) => GraphFamily::Random,
            Self::ErdosRenyi(_) => GraphFamily::ErdosRenyi,
            Self::Cartpole(_) => GraphFamily::Cartpole,
            Self::Maze(_) => GraphFamily::Maze,
        }
    }

    /// Checks the generator's settings before anything is drawn, naming a bad field
    /// relative to the generator (`size`, `num_states`; [`InvalidSetting::within`] adds
    /// where it sits in a config): state and action counts of random and Erdős–Rényi
    /// graphs at least 1, the maze settings of [`MazeGraphs::validate`].
    pub fn validate(&self) -> Result<(), InvalidSetting> {
        let counts = |s: usize, a: usize| {
            for (field, value) in [("num_states", s), ("num_actions", a)] {
                if value == 0 {
                    return Err(InvalidSetting::new(field, value, "must be at least 1"));
                }
            }
            Ok(())
        };
        match self {
            Self::Random(g) => counts(g.num_states, g.num_actions),
            Self::ErdosRenyi(g) => counts(g.num_states, g.num_actions),
            Self::Cartpole(_) => Ok(()),
            Self::Maze(g) => g.validate(),
        }
    }

    /// Draws one graph.
    pub fn generate<R: Rng + ?Sized>(&self, rng: &mut R) -> Result<Mdp, MdpError> {
        match self {
            Self::Random(g) => g.generate(rng),
            Self::ErdosRenyi(g) => g.generate(rng),
            Self::Cartpole(g) => g.generate(rng),
            Self::Maze(g) => g.generate(rng),
        }
    }

    /// Draws `n` graphs.
    pub fn generate_many<R: Rng + ?Sized>(
        &self,
        n: usize,
        rng: &mut R,
    ) -> Result<Vec<Mdp>, MdpError> {
        (0..n).map(|_| self.generate(rng)).collect()
    }

    /// The same kind of graph with `num_states` states (the depth grows for trees so
    /// that the full tree has at least that many nodes; for mazes the side grows to the
    /// smallest `N` with `N^2 >= num_states` cells, walls included).
    pub fn with_size(&self, num_states: usize) -> Self {
        match *self {
            Self::Random(g) => Self::Random(RandomDeterministic { num_states, ..g }),
            Self::ErdosRenyi(g) => Self::ErdosRenyi(ErdosRenyi { num_states, ..g }),
            Self::Cartpole(g) => {
                let mut depth = 0;
                while (1usize << (depth + 1)) - 1 < num_states {
                    depth += 1;
                }
                Self::Cartpole(CartPoleTree { depth, ..g })
            }
            Self::Maze(g) => {
                let mut size = 1;
                while size * size < num_states {
                    size += 1;
                }
                Self::Maze(MazeGraphs { size, ..g })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{SeedableRng, rngs::StdRng};

    #[test]
    fn random_graphs_are_deterministic_with_standard_normal_rewards() {
        let mut rng = StdRng::seed_from_u64(1);
        let gs = GraphKind::Random(RandomDeterministic::default())
            .generate_many(200, &mut rng)
            .unwrap();
        let r: Vec<f64> = gs
            .iter()
            .flat_map(|g| g.rewards().iter().copied())
            .collect();
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        let var = r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / r.len() as f64;
        assert!(
            mean.abs() < 0.05 && (var - 1.0).abs() < 0.05,
            "mean {mean} var {var}"
        );
        assert!(
            gs.iter()
                .all(|g| g.is_deterministic() && g.num_states() == 20 && g.num_actions() == 8)
        );
        // Successors uniform: each of the 20 states gets ~1/20 of the edges.
        let mut counts = [0usize; 20];
        gs.iter()
            .flat_map(|g| g.all_successors().iter())
            .for_each(|&s| counts[s] += 1);
        let n = (200 * 160) as f64 / 20.0;
        assert!(
            counts.iter().all(|&c| (c as f64 - n).abs() < 0.1 * n),
            "{counts:?}"
        );
    }

    #[test]
    fn family_names_round_trip_and_match_the_serde_tags() {
        for f in GraphFamily::ALL {
            assert_eq!(f.name().parse::<GraphFamily>().unwrap(), f);
            assert_eq!(f.default_kind().family(), f);
            let tag = serde_json::to_value(f.default_kind()).unwrap()["kind"].clone();
            assert_eq!(tag, serde_json::Value::String(f.name().into()));
        }
        let e = "grid".parse::<GraphFamily>().unwrap_err().to_string();
        assert_eq!(
            e,
            "unknown graph family \"grid\" (expected random, cartpole, erdos-renyi or maze)"
        );
    }

    #[test]
    fn same_seed_same_graph() {
        let k = GraphKind::ErdosRenyi(ErdosRenyi::default());
        let a = k.generate(&mut StdRng::seed_from_u64(7)).unwrap();
        let b = k.generate(&mut StdRng::seed_from_u64(7)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn erdos_renyi_edge_density_matches_edge_prob() {
        let g = ErdosRenyi {
            num_states: 50,
            edge_prob: 0.3,
            ..Default::default()
        };
        let m = g.generate(&mut StdRng::seed_from_u64(3)).unwrap();
        let density = m.all_successors().len() as f64 / (50.0 * 8.0 * 50.0);
        assert!((density - 0.3).abs() < 0.02, "{density}");
        assert!(m.rewards().iter().all(|r| (-1.0..1.0).contains(r)));
    }

    #[test]
    fn cartpole_tree_structure() {
        let t = CartPoleTree {
            depth: 6,
            ..Default::default()
        };
        let m = t.generate(&mut StdRng::seed_from_u64(5)).unwrap();
        assert_eq!(m.num_actions(), 2);
        assert!(m.num_states() <= 127 && m.num_states() >= 3);
        for s in 0..m.num_states() {
            let kids: Vec<usize> = (0..2).map(|a| m.successors(s, a).0[0]).collect();
            if kids[0] == s {
                // Absorbing: both actions loop with reward 0.
                assert_eq!(kids[1], s);
                assert_eq!((m.reward(s, 0), m.reward(s, 1)), (0.0, 0.0));
            } else {
                assert!(kids[0] > s && kids[1] == kids[0] + 1, "BFS numbering");
                for (a, &c) in kids.iter().enumerate() {
                    // A child reached with reward 0 has failed and is absorbing.
                    if m.reward(s, a) == 0.0 {
                        assert_eq!(m.successors(c, 0).0[0], c);
                    }
                }
            }
        }
    }

    #[test]
    fn graph_kind_parses_with_defaults_and_rejects_typos() {
        let k: GraphKind = serde_json::from_str(r#"{"kind": "random", "num_states": 50}"#).unwrap();
        assert_eq!(
            k,
            GraphKind::Random(RandomDeterministic {
                num_states: 50,
                num_actions: 8
            })
        );
        let k: GraphKind = serde_json::from_str(r#"{"kind": "cartpole"}"#).unwrap();
        assert_eq!(k, GraphKind::Cartpole(CartPoleTree::default()));
        assert!(
            serde_json::from_str::<GraphKind>(r#"{"kind": "erdos-renyi", "edge_prb": 0.1}"#)
                .is_err()
        );
    }

    #[test]
    fn cartpole_deeper_nodes_fail_more() {
        let t = CartPoleTree::default();
        assert!(t.fail_prob(2, 0) < t.fail_prob(8, 0));
        assert!(t.fail_prob(4, 0) < t.fail_prob(4, 4));
        assert_eq!(t.fail_prob(10, 10), 1.0);
        assert_eq!(
            GraphKind::Cartpole(t).with_size(100),
            GraphKind::Cartpole(CartPoleTree { depth: 6, ..t })
        );
    }
}
