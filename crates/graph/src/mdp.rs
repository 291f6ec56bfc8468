//! The MDP graph: successors with probabilities and a reward for every (state, action),
//! stored as compact arrays (CSR layout), and disjoint unions of many graphs.

use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::path::Path;

/// Tolerance on `sum_{s'} P(s' | s, a) = 1` accepted by [`Mdp::new`].
pub const PROB_SUM_TOL: f64 = 1e-6;

/// Everything that can be wrong with an MDP given to this crate.
#[derive(Debug, thiserror::Error)]
pub enum MdpError {
    /// The MDP has no state or no action.
    #[error(
        "an MDP needs at least one state and one action (got {states} states, {actions} actions)"
    )]
    Empty {
        /// Number of states given.
        states: usize,
        /// Number of actions given.
        actions: usize,
    },
    /// An array has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Length {
        /// Which array.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// A state or action index is out of range.
    #[error("{what} index {index} out of range (must be < {bound})")]
    Index {
        /// Which index (state, action, successor).
        what: &'static str,
        /// The index found.
        index: usize,
        /// The exclusive upper bound.
        bound: usize,
    },
    /// A probability is negative or not finite.
    #[error("P({next} | {state}, {action}) = {prob} is not a probability")]
    BadProbability {
        /// State.
        state: usize,
        /// Action.
        action: usize,
        /// Successor.
        next: usize,
        /// The offending value.
        prob: f64,
    },
    /// The successor probabilities of a (state, action) do not sum to 1.
    #[error("probabilities of (state {state}, action {action}) sum to {sum}, not 1")]
    ProbabilitySum {
        /// State.
        state: usize,
        /// Action.
        action: usize,
        /// The sum found.
        sum: f64,
    },
    /// A reward is NaN or infinite.
    #[error("R({state}, {action}) = {reward} is not finite")]
    BadReward {
        /// State.
        state: usize,
        /// Action.
        action: usize,
        /// The offending value.
        reward: f64,
    },
    /// Graphs joined into one batch have different action counts.
    #[error("graphs in one batch must share the action count ({expected} vs {got})")]
    ActionMismatch {
        /// Action count of the first graph.
        expected: usize,
        /// Action count of the offending graph.
        got: usize,
    },
    /// The discount is outside `[0, 1)`.
    #[error("gamma must lie in [0, 1), got {0}")]
    BadGamma(f64),
    /// A graph file could not be read or written.
    #[error("cannot {action} graph file {path}")]
    Io {
        /// `read` or `write`.
        action: &'static str,
        /// The file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A graph file is not valid JSON of the expected shape.
    #[error("{path} is not a graph file")]
    Json {
        /// The file.
        path: String,
        /// The underlying error.
        source: serde_json::Error,
    },
    /// Graph number `index` of a file is invalid.
    #[error("graph {index} of the file is invalid")]
    InGraph {
        /// Position of the graph in the file.
        index: usize,
        /// What is wrong with it.
        source: Box<MdpError>,
    },
    /// A generator setting is out of range (boxed, as the next one, to keep the error
    /// small for the crates that embed it).
    #[error(transparent)]
    Setting(Box<crate::maze::InvalidSetting>),
    /// The maze crate refused to build a maze or its MDP.
    #[error("cannot build a maze graph")]
    Maze(#[source] Box<xlvin_maze::MazeError>),
    /// No maze of the wanted difficulty came out of the generator.
    #[error(
        "no {size}x{size} maze of difficulty {min_difficulty}..={max_difficulty} in {attempts} \
         attempts; lower max_difficulty or raise the size"
    )]
    NoMaze {
        /// Side length.
        size: usize,
        /// Lowest wanted difficulty.
        min_difficulty: u32,
        /// Highest wanted difficulty.
        max_difficulty: u32,
        /// Mazes drawn.
        attempts: usize,
    },
}

impl From<crate::maze::InvalidSetting> for MdpError {
    fn from(e: crate::maze::InvalidSetting) -> Self {
        Self::Setting(Box::new(e))
    }
}

impl From<xlvin_maze::MazeError> for MdpError {
    fn from(e: xlvin_maze::MazeError) -> Self {
        Self::Maze(Box::new(e))
    }
}

/// A finite MDP with `S` states and `A` actions.
///
/// Pair `(s, a)` has the flat index `sa = s * A + a`; its successors are
/// `successors[offsets[sa]..offsets[sa + 1]]` with probabilities at the same positions,
/// sorted by successor, without duplicates, each with probability > 0 (zero-probability
/// entries are dropped on construction). `rewards[sa] = R(s, a)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mdp {
    num_states: usize,
    num_actions: usize,
    offsets: Vec<usize>,
    successors: Vec<usize>,
    probs: Vec<f64>,
    rewards: Vec<f64>,
}

impl Mdp {
    /// Builds an MDP from transitions `(s, a, s', p)` (any order; duplicates are summed;
    /// zero probabilities dropped) and rewards `rewards[s * A + a]`, and validates it:
    /// indices in range, probabilities finite and non-negative, summing to 1 within
    /// [`PROB_SUM_TOL`] for every (s, a), rewards finite.
    pub fn new(
        num_states: usize,
        num_actions: usize,
        transitions: &[(usize, usize, usize, f64)],
        rewards: Vec<f64>,
    ) -> Result<Self, MdpError> {
        if num_states == 0 || num_actions == 0 {
            return Err(MdpError::Empty {
                states: num_states,
                actions: num_actions,
            });
        }
        let n_sa = num_states * num_actions;
        if rewards.len() != n_sa {
            return Err(MdpError::Length {
                what: "rewards",
                expected: n_sa,
                got: rewards.len(),
            });
        }
        let mut sorted: Vec<(usize, usize, f64)> = Vec::with_capacity(transitions.len());
        for &(s, a, s2, p) in transitions {
            for (what, index, bound) in [
                ("state", s, num_states),
                ("action", a, num_actions),
                ("successor", s2, num_states),
            ] {
                if index >= bound {
                    return Err(MdpError::Index { what, index, bound });
                }
            }
            if !p.is_finite() || p < 0.0 {
                return Err(MdpError::BadProbability {
                    state: s,
                    action: a,
                    next: s2,
                    prob: p,
                });
            }
            if p > 0.0 {
                sorted.push((s * num_actions + a, s2, p));
            }
        }
        sorted.sort_by_key(|x| (x.0, x.1));
        let mut offsets = Vec::with_capacity(n_sa + 1);
        let mut successors = Vec::with_capacity(sorted.len());
        let mut probs = Vec::with_capacity(sorted.len());
        offsets.push(0);
        let mut it = sorted.into_iter().peekable();
        for sa in 0..n_sa {
            while let Some(&(k, s2, p)) = it.peek() {
                if k != sa {
                    break;
                }
                it.next();
                if successors.len() > *offsets.last().unwrap_or(&0)
                    && successors.last() == Some(&s2)
                {
                    *probs.last_mut().expect("parallel arrays") += p;
                } else {
                    successors.push(s2);
                    probs.push(p);
                }
            }
            offsets.push(successors.len());
        }
        let mdp = Self {
            num_states,
            num_actions,
            offsets,
            successors,
            probs,
            rewards,
        };
        mdp.validate()?;
        Ok(mdp)
    }

    /// Builds a deterministic MDP: `next[s * A + a]` is the successor of (s, a).
    pub fn deterministic(
        num_states: usize,
        num_actions: usize,
        next: &[usize],
        rewards: Vec<f64>,
    ) -> Result<Self, MdpError> {
        let n_sa = num_states * num_actions;
        if next.len() != n_sa {
            return Err(MdpError::Length {
                what: "next",
                expected: n_sa,
                got: next.len(),
            });
        }
        let transitions: Vec<_> = next
            .iter()
            .enumerate()
            .map(|(sa, &s2)| (sa / num_actions.max(1), sa % num_actions.max(1), s2, 1.0))
            .collect();
        Self::new(num_states, num_actions, &transitions, rewards)
    }

    fn validate(&self) -> Result<(), MdpError> {
        for sa in 0..self.num_states * self.num_actions {
            let (s, a) = (sa / self.num_actions, sa % self.num_actions);
            let sum: f64 = self.probs[self.offsets[sa]..self.offsets[sa + 1]]
                .iter()
                .sum();
            if (sum - 1.0).abs() > PROB_SUM_TOL {
                return Err(MdpError::ProbabilitySum {
                    state: s,
                    action: a,
                    sum,
                });
            }
            if !self.rewards[sa].is_finite() {
                return Err(MdpError::BadReward {
                    state: s,
                    action: a,
                    reward: self.rewards[sa],
                });
            }
        }
        Ok(())
    }

    /// Number of states `S`.
    pub fn num_states(&self) -> usize {
        self.num_states
    }

    /// Number of actions `A`.
    pub fn num_actions(&self) -> usize {
        self.num_actions
    }

    /// `R(s, a)`.
    pub fn reward(&self, s: usize, a: usize) -> f64 {
        self.rewards[s * self.num_actions + a]
    }

    /// All rewards, `[S * A]`, index `s * A + a`.
    pub fn rewards(&self) -> &[f64] {
        &self.rewards
    }

    /// The CSR offsets, `[S * A + 1]`.
    pub fn offsets(&self) -> &[usize] {
        &self.offsets
    }

    /// All successors, in CSR order.
    pub fn all_successors(&self) -> &[usize] {
        &self.successors
    }

    /// All probabilities, in CSR order.
    pub fn all_probs(&self) -> &[f64] {
        &self.probs
    }

    /// Positions of the successors of (s, a) in [`Mdp::all_successors`].
    pub fn range(&self, s: usize, a: usize) -> Range<usize> {
        let sa = s * self.num_actions + a;
        self.offsets[sa]..self.offsets[sa + 1]
    }

    /// Successors of (s, a) and their probabilities.
    pub fn successors(&self, s: usize, a: usize) -> (&[usize], &[f64]) {
        let r = self.range(s, a);
        (&self.successors[r.clone()], &self.probs[r])
    }

    /// Largest number of successors of any (s, a): the fan-in a dense executor needs.
    pub fn max_fan_in(&self) -> usize {
        self.offsets
            .windows(2)
            .map(|w| w[1] - w[0])
            .max()
            .unwrap_or(0)
    }

    /// Whether every (s, a) has exactly one successor.
    pub fn is_deterministic(&self) -> bool {
        self.offsets.windows(2).all(|w| w[1] - w[0] == 1)
    }

    /// The transitions as `(s, a, s', p)` in CSR order.
    pub fn transitions(&self) -> Vec<(usize, usize, usize, f64)> {
        let mut out = Vec::with_capacity(self.successors.len());
        for sa in 0..self.num_states * self.num_actions {
            for i in self.offsets[sa]..self.offsets[sa + 1] {
                out.push((
                    sa / self.num_actions,
                    sa % self.num_actions,
                    self.successors[i],
                    self.probs[i],
                ));
            }
        }
        out
    }

    /// `Q(s, a) = R(s, a) + gamma * sum_{s'} P(s' | s, a) v(s')` for all pairs, written
    /// into `q` (`[S * A]`). Allocation-free.
    pub fn q_values_into(&self, v: &[f64], gamma: f64, q: &mut [f64]) {
        assert_eq!(v.len(), self.num_states, "value vector length");
        assert_eq!(
            q.len(),
            self.num_states * self.num_actions,
            "Q buffer length"
        );
        for (sa, qv) in q.iter_mut().enumerate() {
            let r = self.offsets[sa]..self.offsets[sa + 1];
            let ev: f64 = self.successors[r.clone()]
                .iter()
                .zip(&self.probs[r])
                .map(|(&s2, &p)| p * v[s2])
                .sum();
            *qv = self.rewards[sa] + gamma * ev;
        }
    }

    /// `Q(s, a)` for all pairs, `[S * A]`.
    pub fn q_values(&self, v: &[f64], gamma: f64) -> Vec<f64> {
        let mut q = vec![0.0; self.num_states * self.num_actions];
        self.q_values_into(v, gamma, &mut q);
        q
    }

    /// The greedy policy w.r.t. `v`: `argmax_a Q(s, a)` (lowest action on ties).
    pub fn greedy_policy(&self, v: &[f64], gamma: f64) -> Vec<usize> {
        let q = self.q_values(v, gamma);
        q.chunks(self.num_actions).map(argmax).collect()
    }

    /// Fraction of states where `policy[s]` is optimal w.r.t. the values `v_star`, i.e.
    /// `Q*(s, policy[s]) >= max_a Q*(s, a) - tol` (ties count as agreement).
    pub fn policy_agreement(&self, policy: &[usize], v_star: &[f64], gamma: f64, tol: f64) -> f64 {
        let q = self.q_values(v_star, gamma);
        let good = q
            .chunks(self.num_actions)
            .zip(policy)
            .filter(|&(qs, &a)| {
                let best = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                qs[a] >= best - tol
            })
            .count();
        good as f64 / self.num_states as f64
    }

    /// Disjoint union of graphs sharing the action count: state `s` of graph `g` becomes
    /// state `state_offsets[g] + s`.
    pub fn union(graphs: &[Mdp]) -> Result<MdpBatch, MdpError> {
        let first = graphs.first().ok_or(MdpError::Empty {
            states: 0,
            actions: 0,
        })?;
        let num_actions = first.num_actions;
        let mut state_offsets = Vec::with_capacity(graphs.len() + 1);
        let mut offsets = vec![0];
        let (mut successors, mut probs, mut rewards) = (Vec::new(), Vec::new(), Vec::new());
        let mut base = 0;
        for g in graphs {
            if g.num_actions != num_actions {
                return Err(MdpError::ActionMismatch {
                    expected: num_actions,
                    got: g.num_actions,
                });
            }
            state_offsets.push(base);
            let edge_base = successors.len();
            offsets.extend(g.offsets[1..].iter().map(|o| o + edge_base));
            successors.extend(g.successors.iter().map(|s| s + base));
            probs.extend_from_slice(&g.probs);
            rewards.extend_from_slice(&g.rewards);
            base += g.num_states;
        }
        state_offsets.push(base);
        let mdp = Mdp {
            num_states: base,
            num_actions,
            offsets,
            successors,
            probs,
            rewards,
        };
        Ok(MdpBatch { mdp, state_offsets })
    }
}

/// Index of the largest value (first one on ties; NaN never wins).
pub fn argmax(xs: &[f64]) -> usize {
    let mut best = 0;
    for (i, &x) in xs.iter().enumerate() {
        if x > xs[best] {
            best = i;
        }
    }
    best
}

/// Many graphs joined into one MDP (a disjoint union), with the state offsets of each.
#[derive(Debug, Clone, PartialEq)]
pub struct MdpBatch {
    /// The union.
    pub mdp: Mdp,
    /// `state_offsets[g]..state_offsets[g + 1]` are the states of graph `g`
    /// (length: number of graphs + 1).
    pub state_offsets: Vec<usize>,
}

impl MdpBatch {
    /// Number of graphs.
    pub fn num_graphs(&self) -> usize {
        self.state_offsets.len() - 1
    }

    /// The global state range of graph `g`.
    pub fn graph_states(&self, g: usize) -> Range<usize> {
        self.state_offsets[g]..self.state_offsets[g + 1]
    }
}

/// One graph of the JSON graph-file format.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GraphRecord {
    /// Number of states.
    pub num_states: usize,
    /// Number of actions.
    pub num_actions: usize,
    /// `[s, a, s', P(s' | s, a)]` rows.
    pub transitions: Vec<(usize, usize, usize, f64)>,
    /// `rewards[s][a] = R(s, a)`.
    pub rewards: Vec<Vec<f64>>,
}

/// The JSON graph file:
/// `{"gamma": 0.9, "graphs": [{"num_states": S, "num_actions": A,
/// "transitions": [[s, a, s2, p], ...], "rewards": [[R(s,0), ..., R(s,A-1)], ...]}]}`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GraphFile {
    /// Discount factor of the value iteration to run on these graphs.
    pub gamma: f64,
    /// The graphs.
    pub graphs: Vec<GraphRecord>,
}

impl From<&Mdp> for GraphRecord {
    fn from(m: &Mdp) -> Self {
        Self {
            num_states: m.num_states,
            num_actions: m.num_actions,
            transitions: m.transitions(),
            rewards: m
                .rewards
                .chunks(m.num_actions)
                .map(<[f64]>::to_vec)
                .collect(),
        }
    }
}

impl GraphRecord {
    /// Validates the record and builds the MDP.
    pub fn to_mdp(&self) -> Result<Mdp, MdpError> {
        if self.rewards.len() != self.num_states {
            return Err(MdpError::Length {
                what: "rewards (rows, one per state)",
                expected: self.num_states,
                got: self.rewards.len(),
            });
        }
        let mut flat = Vec::with_capacity(self.num_states * self.num_actions);
        for row in &self.rewards {
            if row.len() != self.num_actions {
                return Err(MdpError::Length {
                    what: "rewards row (one entry per action)",
                    expected: self.num_actions,
                    got: row.len(),
                });
            }
            flat.extend_from_slice(row);
        }
        Mdp::new(self.num_states, self.num_actions, &self.transitions, flat)
    }
}

impl GraphFile {
    /// A file holding `graphs` with discount `gamma`.
    pub fn from_mdps(gamma: f64, graphs: &[Mdp]) -> Self {
        Self {
            gamma,
            graphs: graphs.iter().map(GraphRecord::from).collect(),
        }
    }

    /// Validates every graph (and gamma in `[0, 1)`) and builds the MDPs.
    pub fn to_mdps(&self) -> Result<Vec<Mdp>, MdpError> {
        check_gamma(self.gamma)?;
        self.graphs
            .iter()
            .enumerate()
            .map(|(index, g)| {
                g.to_mdp().map_err(|e| MdpError::InGraph {
                    index,
                    source: Box::new(e),
                })
            })
            .collect()
    }

    /// Reads and validates a graph file.
    pub fn read(path: &Path) -> Result<(f64, Vec<Mdp>), MdpError> {
        let p = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| MdpError::Io {
            action: "read",
            path: p.clone(),
            source,
        })?;
        let file: GraphFile =
            serde_json::from_str(&text).map_err(|source| MdpError::Json { path: p, source })?;
        Ok((file.gamma, file.to_mdps()?))
    }

    /// Writes the file as JSON.
    pub fn write(&self, path: &Path) -> Result<(), MdpError> {
        let p = path.display().to_string();
        let text = serde_json::to_string(self).map_err(|source| MdpError::Json {
            path: p.clone(),
            source,
        })?;
        std::fs::write(path, text).map_err(|source| MdpError::Io {
            action: "write",
            path: p,
            source,
        })
    }
}

/// Checks `gamma` lies in `[0, 1)`.
pub fn check_gamma(gamma: f64) -> Result<(), MdpError> {
    if (0.0..1.0).contains(&gamma) {
        Ok(())
    } else {
        Err(MdpError::BadGamma(gamma))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicates_are_summed_and_sorted() {
        let m = Mdp::new(
            2,
            1,
            &[
                (0, 0, 1, 0.25),
                (0, 0, 0, 0.5),
                (0, 0, 1, 0.25),
                (1, 0, 1, 1.0),
            ],
            vec![0.0, 1.0],
        )
        .unwrap();
        assert_eq!(m.successors(0, 0), (&[0usize, 1][..], &[0.5, 0.5][..]));
        assert_eq!(m.max_fan_in(), 2);
        assert!(!m.is_deterministic());
    }

    #[test]
    fn bad_probability_sum_is_rejected() {
        let err = Mdp::new(2, 1, &[(0, 0, 1, 0.7), (1, 0, 1, 1.0)], vec![0.0, 0.0]).unwrap_err();
        assert!(
            matches!(
                err,
                MdpError::ProbabilitySum {
                    state: 0,
                    action: 0,
                    ..
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn out_of_range_successor_is_rejected() {
        let err = Mdp::deterministic(2, 1, &[1, 2], vec![0.0, 0.0]).unwrap_err();
        assert!(
            matches!(
                err,
                MdpError::Index {
                    what: "successor",
                    index: 2,
                    bound: 2
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn missing_transitions_are_rejected() {
        let err = Mdp::new(2, 1, &[(0, 0, 1, 1.0)], vec![0.0, 0.0]).unwrap_err();
        assert!(
            matches!(err, MdpError::ProbabilitySum { state: 1, .. }),
            "{err}"
        );
    }

    #[test]
    fn union_shifts_state_indices() {
        let a = Mdp::deterministic(2, 1, &[1, 0], vec![1.0, 2.0]).unwrap();
        let b = Mdp::deterministic(1, 1, &[0], vec![3.0]).unwrap();
        let u = Mdp::union(&[a, b]).unwrap();
        assert_eq!(u.state_offsets, vec![0, 2, 3]);
        assert_eq!(u.mdp.successors(2, 0).0, &[2]);
        assert_eq!(u.mdp.rewards(), &[1.0, 2.0, 3.0]);
    }

    #[test]
    fn graph_file_round_trips() {
        let m = Mdp::new(
            2,
            2,
            &[
                (0, 0, 1, 1.0),
                (0, 1, 0, 0.5),
                (0, 1, 1, 0.5),
                (1, 0, 1, 1.0),
                (1, 1, 0, 1.0),
            ],
            vec![0.5, -1.0, 2.0, 0.0],
        )
        .unwrap();
        let f = GraphFile::from_mdps(0.9, std::slice::from_ref(&m));
        let text = serde_json::to_string(&f).unwrap();
        let back: GraphFile = serde_json::from_str(&text).unwrap();
        assert_eq!(back.to_mdps().unwrap(), vec![m]);
    }

    #[test]
    fn reward_row_of_wrong_length_names_the_graph() {
        let f = GraphFile {
            gamma: 0.9,
            graphs: vec![GraphRecord {
                num_states: 1,
                num_actions: 2,
                transitions: vec![(0, 0, 0, 1.0), (0, 1, 0, 1.0)],
                rewards: vec![vec![1.0]],
            }],
        };
        let err = f.to_mdps().unwrap_err();
        // The message names the graph once; what is wrong with it is the source.
        assert_eq!(err.to_string(), "graph 0 of the file is invalid");
        let cause = std::error::Error::source(&err).unwrap().to_string();
        assert!(cause.contains("rewards row"), "{cause}");
    }
}
