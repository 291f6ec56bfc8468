//! [`XlvinPolicy`]: the batched XLVIN forward pass.

use std::path::Path;

use burn::nn::Linear;
use burn::prelude::*;
use xlvin_executor::Processor;
use xlvin_graph::TreeIndex;
use xlvin_ppo::{ActorCritic, PolicyOutput, TransitionBatch};
use xlvin_transition::{LatentModel, Negatives};

use crate::config::XlvinConfig;
use crate::error::AgentError;

/// The intermediate results of one forward pass (for inspection and tests).
#[derive(Debug, Clone)]
pub struct PlanOutput {
    /// State embeddings `h_s = z(s)`, `[b, k]`.
    pub h: Tensor<2>,
    /// The expanded trees in BFS order (root 0, children of node `i` are
    /// `A*i+1 ..= A*i+A`), `[b, N, k]`; `None` without a planner.
    pub tree: Option<Tensor<3>>,
    /// The executor's output at every node after its steps, `[b, N, k_exec]`.
    pub executed: Option<Tensor<3>>,
    /// `chi_s`, the root's executor output, `[b, k_exec]`.
    pub chi: Option<Tensor<2>>,
}

/// The XLVIN actor-critic (or, without a planner, the same-encoder PPO baseline).
///
/// Forward pass for a batch of `b` observations (Algorithm 1 of the paper):
/// 1. `h_s = z(s)`, `[b, k]`;
/// 2. `K` expansions: level `l + 1` is [`Transition::expand_all`](xlvin_transition::Transition::expand_all)
///    of all level-`l` nodes of all trees at once, reshaped to `[b, A^(l+1), k]`; the
///    levels concatenated give `[b, N, k]` in BFS order;
/// 3. (optional adapter `k -> k_exec`), then the processor's `steps` message-passing
///    steps over the trees, children to parent, edges `(P = 1, gamma)`
///    ([`Processor::run_tree`]);
/// 4. `chi_s` = the roots' outputs; actor and critic are linear maps of
///    `concat(h_s, chi_s)` (of `h_s` alone without a planner).
#[derive(Module, Debug)]
pub struct XlvinPolicy {
    /// Encoder `z` and transition `T`.
    pub model: LatentModel,
    /// Linear map from the encoder latent to the processor latent, if configured.
    pub adapter: Option<Linear>,
    /// The executor's processor (`None` without a planner).
    pub processor: Option<Processor>,
    /// Actor head: logits of the categorical policy.
    pub actor: Linear,
    /// Critic head: the state value.
    pub critic: Linear,
    depth: usize,
    steps: usize,
    gamma: f64,
    transe_coef: f64,
    #[module(skip)]
    negatives: Negatives,
}

impl XlvinPolicy {
    pub(crate) fn from_parts(
        model: LatentModel,
        adapter: Option<Linear>,
        processor: Option<Processor>,
        actor: Linear,
        critic: Linear,
        config: &XlvinConfig,
    ) -> Self {
        Self {
            model,
            adapter,
            processor,
            actor,
            critic,
            depth: config.depth,
            steps: config.steps(),
            gamma: config.gamma,
            transe_coef: config.transe_coef,
            negatives: config.negatives,
        }
    }

    /// Number of actions `|A|`.
    pub fn actions(&self) -> usize {
        self.model.actions()
    }

    /// Executor depth `K`.
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// Executor steps per forward pass.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Whether the planner runs.
    pub fn has_planner(&self) -> bool {
        self.processor.is_some()
    }

    /// Nodes per tree, `N = (A^(K+1) - 1) / (A - 1)`.
    pub fn tree_nodes(&self) -> usize {
        TreeIndex::new(self.actions(), self.depth)
            .map(|t| t.num_nodes())
            .unwrap_or(0)
    }

    /// Expands complete trees of depth `K` from the state embeddings, level by level, every
    /// level with one [`expand_all`](xlvin_transition::Transition::expand_all).
    ///
    /// `h`: `[b, k]` -> `[b, N, k]` in BFS order.
    pub fn expand_tree(&self, h: Tensor<2>) -> Tensor<3> {
        let [b, k] = h.dims();
        let a = self.actions();
        let mut levels: Vec<Tensor<3>> = Vec::with_capacity(self.depth + 1);
        levels.push(h.clone().unsqueeze_dim(1)); // [b, 1, k]
        let mut level = h; // [b * A^l, k], tree-major
        let mut width = 1;
        for _ in 0..self.depth {
            let children = self.model.transition.expand_all(level); // [b * A^l, A, k]
            width *= a;
            let children: Tensor<3> = children.reshape([b, width, k]); // node j, action c -> j*A + c
            level = children.clone().reshape([b * width, k]);
            levels.push(children);
        }
        Tensor::cat(levels, 1)
    }

    /// The tree's edge features `[1, N - 1, 2]`: `(P = 1, gamma)` on every edge.
    fn edge_features(&self, nodes: usize, device: &Device) -> Tensor<3> {
        let edges = nodes.saturating_sub(1);
        let values: Vec<f32> = (0..edges)
            .flat_map(|_| [1.0f32, self.gamma as f32])
            .collect();
        Tensor::from_data(TensorData::new(values, [1, edges, 2]), device)
    }

    /// Runs the planner on state embeddings: returns `(tree, executed, chi)` with shapes
    /// `[b, N, k]`, `[b, N, k_exec]`, `[b, k_exec]`; `None` without a planner.
    pub fn plan(&self, h: Tensor<2>) -> Option<(Tensor<3>, Tensor<3>, Tensor<2>)> {
        let processor = self.processor.as_ref()?;
        let [b, _] = h.dims();
        let tree = self.expand_tree(h); // [b, N, k]
        let [_, nodes, _] = tree.dims();
        let x = match &self.adapter {
            Some(adapter) => adapter.forward(tree.clone()), // [b, N, k_exec]
            None => tree.clone(),
        };
        let [_, _, ke] = x.dims();
        let edges = self.edge_features(nodes, &x.device());
        let executed = processor.run_tree(x, self.actions(), self.depth, edges, self.steps);
        let chi = executed.clone().slice([0..b, 0..1, 0..ke]).reshape([b, ke]);
        Some((tree, executed, chi))
    }

    /// The forward pass with its intermediate results.
    ///
    /// `obs`: `[b, obs_dim]`.
    pub fn plan_parts(&self, obs: Tensor<2>) -> PlanOutput {
        let h = self.model.encode(obs);
        match self.plan(h.clone()) {
            Some((tree, executed, chi)) => PlanOutput {
                h,
                tree: Some(tree),
                executed: Some(executed),
                chi: Some(chi),
            },
            None => PlanOutput {
                h,
                tree: None,
                executed: None,
                chi: None,
            },
        }
    }

    /// The heads' input: `concat(h_s, chi_s)` (or `h_s`), `[b, k (+ k_exec)]`.
    pub fn features(&self, obs: Tensor<2>) -> Tensor<2> {
        let parts = self.plan_parts(obs);
        match parts.chi {
            Some(chi) => Tensor::cat(vec![parts.h, chi], 1),
            None => parts.h,
        }
    }

    /// Logits and values from the heads' input features `[b, f]`.
    pub fn heads(&self, features: Tensor<2>) -> PolicyOutput {
        let [b, _] = features.dims();
        let logits = self.actor.forward(features.clone()); // [b, A]
        let value = self.critic.forward(features).reshape([b]); // [b]
        PolicyOutput { logits, value }
    }

    /// The TransE loss of the batch's transitions, unweighted (`[1]`).
    pub fn transe_loss(&self, batch: &TransitionBatch) -> Tensor<1> {
        self.model.transe_loss(
            batch.obs.clone(),
            batch.actions.clone(),
            batch.next_obs.clone(),
            self.negatives,
        )
    }

    /// Saves all weights (processor included) to a burnpack file.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), AgentError> {
        let path = path.as_ref();
        self.clone()
            .save_file(path)
            .map_err(|source| AgentError::Record {
                action: "saving",
                path: path.to_path_buf(),
                source,
            })
    }

    /// Loads weights saved by [`XlvinPolicy::save`] into a policy built from `config` with
    /// an untrained processor of `config.processor` (the saved processor weights replace
    /// it; a frozen processor stays frozen).
    pub fn load(
        config: &XlvinConfig,
        path: impl AsRef<Path>,
        device: &Device,
    ) -> Result<Self, AgentError> {
        let path = path.as_ref();
        if !path.exists() {
            return Err(AgentError::MissingFile(path.to_path_buf()));
        }
        config
            .init(device)?
            .try_load_file(path)
            .map_err(|source| AgentError::Record {
                action: "loading",
                path: path.to_path_buf(),
                source,
            })
    }
}

impl ActorCritic for XlvinPolicy {
    /// `obs`: `[b, obs_dim]` -> logits `[b, A]`, values `[b]`.
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        self.heads(self.features(obs))
    }

    /// `c_T * TransE` on the minibatch's transitions (`None` when `c_T = 0`).
    fn auxiliary_loss(&self, batch: &TransitionBatch) -> Option<Tensor<1>> {
        (self.transe_coef > 0.0).then(|| self.transe_loss(batch).mul_scalar(self.transe_coef))
    }
}
