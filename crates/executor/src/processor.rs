//! The message-passing processor: the part of the executor the XLVIN agent keeps.

use burn::config::Config;
use burn::module::Module;
use burn::nn::{LayerNorm, LayerNormConfig, Linear, LinearConfig};
use burn::tensor::activation::relu;
use burn::tensor::{Device, Tensor};
use xlvin_graph::TreeIndex;

/// Large finite value masked-out messages are lowered by before a max (finite rather than
/// `-inf` so that `0 * masked` never turns into NaN on any backend).
const MASK_FILL: f32 = 1e30;

/// How the messages arriving at a receiver are combined.
#[derive(Config, Debug, Copy, PartialEq, Eq)]
pub enum Aggregation {
    /// Element-wise maximum over the real senders (the default; aligns with the `max`
    /// of the Bellman update).
    Max,
    /// Sum over the real senders.
    Sum,
}

/// Configuration of the [`Processor`].
#[derive(Config, Debug)]
pub struct ProcessorConfig {
    /// Latent size `k` of every node embedding.
    #[config(default = 50)]
    pub latent: usize,
    /// Size of the edge features `e` (default 2: `(P(s'|s, a), gamma)`).
    #[config(default = 2)]
    pub edge_dim: usize,
    /// Aggregation of incoming messages.
    #[config(default = "Aggregation::Max")]
    pub aggregation: Aggregation,
    /// Whether messages pass through a ReLU.
    #[config(default = true)]
    pub message_relu: bool,
    /// Whether the update is `LayerNorm(x + aggregated)` (else `x + aggregated`).
    #[config(default = true)]
    pub layer_norm: bool,
}

impl Default for ProcessorConfig {
    fn default() -> Self {
        Self::new()
    }
}

impl PartialEq for ProcessorConfig {
    fn eq(&self, o: &Self) -> bool {
        (
            self.latent,
            self.edge_dim,
            self.aggregation,
            self.message_relu,
            self.layer_norm,
        ) == (
            o.latent,
            o.edge_dim,
            o.aggregation,
            o.message_relu,
            o.layer_norm,
        )
    }
}

impl ProcessorConfig {
    /// Initialises a processor on `device`.
    pub fn init(&self, device: &Device) -> Processor {
        let k = self.latent;
        Processor {
            sender: LinearConfig::new(k, k).init(device),
            receiver: LinearConfig::new(k, k).with_bias(false).init(device),
            edge: LinearConfig::new(self.edge_dim, k)
                .with_bias(false)
                .init(device),
            norm: self
                .layer_norm
                .then(|| LayerNormConfig::new(k).init(device)),
            aggregation: self.aggregation,
            message_relu: self.message_relu,
        }
    }
}

/// One message-passing layer, applied for a given number of steps.
///
/// Message from sender `j` to receiver `i` over an edge with features `e_ij`:
/// `m_ij = W [x_j ; x_i ; e_ij] + b` (then ReLU if configured). `W` is stored as three
/// blocks (`sender`, `receiver`, `edge`), which is the same linear map but lets the
/// receiver term be computed once per receiver instead of once per edge. Messages are
/// aggregated by max or sum over the real senders (0 if there is none), and the update is
/// `x_i <- LayerNorm(x_i + aggregated_i)` (LayerNorm optional).
#[derive(Module, Debug)]
pub struct Processor {
    /// Block of `W` applied to the sender embedding (with the bias `b`).
    pub sender: Linear,
    /// Block of `W` applied to the receiver embedding.
    pub receiver: Linear,
    /// Block of `W` applied to the edge features.
    pub edge: Linear,
    /// The LayerNorm of the update, if enabled.
    pub norm: Option<LayerNorm>,
    /// Aggregation of messages.
    #[module(skip)]
    aggregation: Aggregation,
    /// ReLU on messages.
    message_relu: bool,
}

impl Processor {
    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        self.receiver.weight.dims()[0]
    }

    /// Edge feature size `e`.
    pub fn edge_dim(&self) -> usize {
        self.edge.weight.dims()[0]
    }

    /// One message-passing update of `n` receivers, each with a fixed fan-in `f`.
    ///
    /// - `receivers`: `[n, k]` embeddings of the receivers;
    /// - `senders`: `[n, f, k]`, `senders[i, j]` is the embedding of the `j`-th sender of
    ///   receiver `i`;
    /// - `edges`: `[n, f, e]` features of those edges;
    /// - `mask`: `[n, f]`, 1 for a real edge, 0 for padding (`None`: all real). Masked
    ///   senders are excluded from the max/sum; a receiver with no real sender aggregates 0.
    ///
    /// Returns the updated receivers, `[n, k]`.
    pub fn step(
        &self,
        receivers: Tensor<2>,
        senders: Tensor<3>,
        edges: Tensor<3>,
        mask: Option<Tensor<2>>,
    ) -> Tensor<2> {
        let [n, k] = receivers.dims();
        let [ns, f, ks] = senders.dims();
        let [ne, fe, _] = edges.dims();
        assert!(
            ns == n && ne == n && fe == f && ks == k,
            "step: shapes {:?} {:?} {:?}",
            receivers.dims(),
            senders.dims(),
            edges.dims()
        );
        self.message_step(receivers, senders, EdgeArg::Features(edges), mask)
    }

    /// [`Processor::step`] with the edge term of the messages already computed:
    /// `edge_term[i, j]` replaces `W_e e_ij` (e.g. a projection of other edge features that
    /// the caller owns; the processor's own `edge` block is not used).
    ///
    /// - `receivers`: `[n, k]`; `senders`: `[n, f, k]`; `edge_term`: `[n, f, k]`;
    /// - `mask`: `[n, f]` or `None`, as in [`Processor::step`].
    ///
    /// Returns the updated receivers, `[n, k]`.
    pub fn step_with_edge_term(
        &self,
        receivers: Tensor<2>,
        senders: Tensor<3>,
        edge_term: Tensor<3>,
        mask: Option<Tensor<2>>,
    ) -> Tensor<2> {
        let [n, k] = receivers.dims();
        let [ns, f, ks] = senders.dims();
        let [ne, fe, ke] = edge_term.dims();
        assert!(
            ns == n && ne == n && fe == f && ks == k && ke == k,
            "step_with_edge_term: shapes {:?} {:?} {:?}",
            receivers.dims(),
            senders.dims(),
            edge_term.dims()
        );
        self.message_step(receivers, senders, EdgeArg::Term(edge_term), mask)
    }

    /// The messages, their aggregation and the update, for shapes already checked. The
    /// operations are created in the order of the original `step` (sender, edge, receiver
    /// terms): the order of autodiff's gradient accumulation, hence the pinned bits of
    /// pretraining, depends on it.
    fn message_step(
        &self,
        receivers: Tensor<2>,
        senders: Tensor<3>,
        edges: EdgeArg,
        mask: Option<Tensor<2>>,
    ) -> Tensor<2> {
        let [n, k] = receivers.dims();
        let [_, f, _] = senders.dims();
        if f == 0 {
            let zeros = receivers.zeros_like();
            return self.update(receivers, zeros);
        }
        // [n, f, k] = W_s x_j + b + W_e e_ij, plus W_r x_i broadcast over the fan-in.
        let mut m = self.sender.forward(senders)
            + match edges {
                EdgeArg::Features(e) => self.edge.forward(e),
                EdgeArg::Term(t) => t,
            }
            + self
                .receiver
                .forward(receivers.clone())
                .unsqueeze_dim::<3>(1);
        if self.message_relu {
            m = relu(m);
        }
        let aggregated = match (self.aggregation, mask) {
            (Aggregation::Max, None) => m.max_dim(1),
            (Aggregation::Sum, None) => m.sum_dim(1),
            (Aggregation::Max, Some(mask)) => {
                let mask = mask.unsqueeze_dim::<3>(2); // [n, f, 1]
                let any = mask.clone().max_dim(1); // [n, 1, 1]
                // Real entries unchanged, padding lowered by MASK_FILL.
                let lowered = m * mask.clone() + (mask - 1.0) * MASK_FILL;
                lowered.max_dim(1) * any
            }
            (Aggregation::Sum, Some(mask)) => (m * mask.unsqueeze_dim::<3>(2)).sum_dim(1),
        };
        self.update(receivers, aggregated.reshape([n, k]))
    }

    /// The node update `LayerNorm(x + aggregated)` (or `x + aggregated`), any shape `[.., k]`.
    pub fn update<const D: usize>(&self, x: Tensor<D>, aggregated: Tensor<D>) -> Tensor<D> {
        let y = x + aggregated;
        match &self.norm {
            Some(norm) => norm.forward(y),
            None => y,
        }
    }

    /// Runs `steps` updates over `b` complete `arity`-ary trees of depth `depth` in BFS
    /// order (see [`TreeIndex`]): messages flow from each child (sender) to its parent
    /// (receiver); leaves receive nothing (aggregate 0, still updated).
    ///
    /// - `x`: `[b, N, k]` node embeddings, `N = (arity^(depth+1) - 1) / (arity - 1)`;
    /// - `edges`: features of the edge into every non-root node, either `[b, N - 1, e]`
    ///   (node `i` at position `i - 1`) or `[b, I, arity, e]` (`I` internal nodes); a batch
    ///   dimension of 1 is broadcast to all trees.
    ///
    /// Returns `[b, N, k]`. The tree is processed level by level
    /// ([`Processor::run_tree_levels`]); the edge block runs once, not once per step.
    pub fn run_tree<const D: usize>(
        &self,
        x: Tensor<3>,
        arity: usize,
        depth: usize,
        edges: Tensor<D>,
        steps: usize,
    ) -> Tensor<3> {
        let tree = TreeIndex::new(arity, depth).expect("run_tree: invalid tree shape");
        let (n, i) = (tree.num_nodes(), tree.num_internal());
        let [_, nx, _] = x.dims();
        assert_eq!(
            nx, n,
            "run_tree: x has {nx} nodes, a tree of arity {arity} and depth {depth} has {n}"
        );
        assert!(
            D == 3 || D == 4,
            "run_tree: edges must be [b, N-1, e] or [b, I, A, e]"
        );
        let ed = edges.dims();
        let (eb, e) = (ed[0], ed[D - 1]);
        assert_eq!(
            edges.shape().num_elements(),
            eb * i * arity * e,
            "run_tree: edges shape {ed:?}"
        );
        let edges: Tensor<3> = edges.reshape([eb, n - 1, e]);
        self.run_tree_with(x, arity, depth, TreeEdges::Features(edges), steps, false)
    }

    /// [`Processor::run_tree`] with a choice of edge input and of re-adding the inputs
    /// (the authors' XLVIN wiring, see `docs/executor.md`).
    ///
    /// - `x`: `[b, N, k]` node embeddings in BFS order ([`TreeIndex`]);
    /// - `edges`: [`TreeEdges::Features`] `[1 or b, N - 1, e]` through the processor's own
    ///   `edge` block (what [`Processor::run_tree`] does), or [`TreeEdges::Projected`]
    ///   `[1 or b, N - 1, k]`, an edge term computed by the caller that replaces `W_e e`;
    /// - `readd_inputs`: before every step after the first, `x <- x + x_input` (the input
    ///   embeddings re-added, as the authors' policy and pretraining do).
    ///
    /// Returns `[b, N, k]`. With `TreeEdges::Features` and `readd_inputs = false` it is
    /// exactly [`Processor::run_tree`].
    pub fn run_tree_with(
        &self,
        x: Tensor<3>,
        arity: usize,
        depth: usize,
        edges: TreeEdges,
        steps: usize,
        readd_inputs: bool,
    ) -> Tensor<3> {
        let tree = TreeIndex::new(arity, depth).expect("run_tree_with: invalid tree shape");
        let n = tree.num_nodes();
        let [b, nx, k] = x.dims();
        assert_eq!(
            nx, n,
            "run_tree_with: x has {nx} nodes, a tree of arity {arity} and depth {depth} has {n}"
        );
        let mut levels = Vec::with_capacity(depth + 1);
        let mut start = 0;
        for d in 0..=depth {
            let width = arity.pow(d as u32);
            levels.push(
                x.clone()
                    .slice([0..b, start..start + width, 0..k])
                    .reshape([b * width, k]),
            );
            start += width;
        }
        levels_to_tree(
            self.run_tree_levels(levels, arity, edges, steps, readd_inputs, depth + 1),
            b,
        )
    }

    /// The tree processor on trees stored level by level, computing only what the
    /// first `outputs` levels need.
    ///
    /// - `levels`: `depth + 1` tensors, level `d` `[b * arity^d, k]`, tree-major (row
    ///   `t * arity^d + j` is node `j` of level `d` of tree `t`), so that the children of
    ///   row `r` of level `d` are rows `r * arity .. (r + 1) * arity` of level `d + 1`;
    /// - `edges`: as in [`Processor::run_tree_with`], `[1 or b, N - 1, e or k]` in BFS
    ///   order; `readd_inputs` as there;
    /// - `outputs`: how many levels (from the root) are returned, `1..=depth + 1`.
    ///
    /// Returns levels `0..outputs` after `steps` steps, equal to those of
    /// [`Processor::run_tree_with`]. Level `d` after step `s` matters to them only if
    /// `d <= outputs - 1 + steps - s`, so step `s` updates only those levels: with
    /// `outputs = 1` and `steps = depth` the leaves are never updated and step `s` touches
    /// levels `0..=depth - s`, about `1 / (arity - 1)` of the messages of every step after
    /// the first instead of all of them.
    pub fn run_tree_levels(
        &self,
        levels: Vec<Tensor<2>>,
        arity: usize,
        edges: TreeEdges,
        steps: usize,
        readd_inputs: bool,
        outputs: usize,
    ) -> Vec<Tensor<2>> {
        let depth = levels.len().saturating_sub(1);
        let tree = TreeIndex::new(arity, depth).expect("run_tree_levels: invalid tree shape");
        let n = tree.num_nodes();
        let [b, k] = levels[0].dims();
        for (d, level) in levels.iter().enumerate() {
            assert_eq!(
                level.dims(),
                [b * arity.pow(d as u32), k],
                "run_tree_levels: level {d} of {b} trees of arity {arity}"
            );
        }
        assert!(
            (1..=depth + 1).contains(&outputs),
            "run_tree_levels: outputs {outputs} of a tree of depth {depth}"
        );
        let (projected, edges) = match edges {
            TreeEdges::Features(e) => (false, e),
            TreeEdges::Projected(e) => (true, e),
        };
        let [eb, ne, e] = edges.dims();
        assert!(
            ne == n - 1 && (eb == b || eb == 1) && (!projected || e == k),
            "run_tree_levels: edges {:?} for {b} trees of {n} nodes, latent {k}",
            edges.dims()
        );
        // The edge term W_e e of every edge, once: [eb, N - 1, k].
        let term = if projected {
            edges
        } else {
            self.edge.forward(edges)
        };
        // Per level d < depth: the term of the edges into level d + 1, [eb, A^d, A, k].
        let mut terms = Vec::with_capacity(depth);
        let mut start = 0;
        for d in 0..depth {
            let width = arity.pow(d as u32);
            let children = width * arity;
            terms.push(
                term.clone()
                    .slice([0..eb, start..start + children, 0..k])
                    .reshape([eb, width, arity, k]),
            );
            start += children;
        }
        let input = readd_inputs.then(|| levels.clone());
        let mut x = levels;
        for s in 1..=steps {
            // Deepest level whose state after this step is still needed.
            let needed = (outputs - 1 + steps - s).min(depth);
            if s > 1
                && let Some(input) = &input
            {
                // Re-add the inputs wherever this step reads a state.
                for d in 0..=(needed + 1).min(depth) {
                    x[d] = x[d].clone() + input[d].clone();
                }
            }
            let mut next = Vec::with_capacity(needed + 1);
            for d in 0..=needed {
                let level = x[d].clone();
                if d == depth {
                    next.push(self.update_leaves(level));
                    continue;
                }
                let width = arity.pow(d as u32);
                let senders = x[d + 1].clone().reshape([b, width, arity, k]);
                next.push(self.tree_message_step(level, senders, terms[d].clone()));
            }
            for (d, level) in next.into_iter().enumerate() {
                x[d] = level;
            }
        }
        x.truncate(outputs);
        x
    }

    /// The update of nodes without children: `LayerNorm(x)` (the aggregate is 0).
    fn update_leaves(&self, x: Tensor<2>) -> Tensor<2> {
        match &self.norm {
            Some(norm) => norm.forward(x),
            None => x,
        }
    }

    /// One update of `b * w` receivers `[b * w, k]` from their `A` children
    /// (`senders` `[b, w, A, k]`) with edge terms `[1 or b, w, A, k]`: the messages of
    /// [`Processor::step`] (sender, edge and receiver terms, in that order), aggregated over
    /// the children, and the node update.
    fn tree_message_step(
        &self,
        receivers: Tensor<2>,
        senders: Tensor<4>,
        edge_term: Tensor<4>,
    ) -> Tensor<2> {
        let [b, w, _, k] = senders.dims();
        let mut m = self.sender.forward(senders)
            + edge_term
            + self
                .receiver
                .forward(receivers.clone())
                .reshape([b, w, 1, k]);
        if self.message_relu {
            m = relu(m);
        }
        let aggregated = match self.aggregation {
            Aggregation::Max => m.max_dim(2),
            Aggregation::Sum => m.sum_dim(2),
        };
        self.update(receivers, aggregated.reshape([b * w, k]))
    }
}

/// Trees stored level by level (level `d` `[b * arity^d, k]`, tree-major, as
/// [`Processor::run_tree_levels`] takes them) concatenated into `[b, N, k]` in BFS order.
pub fn levels_to_tree(levels: Vec<Tensor<2>>, trees: usize) -> Tensor<3> {
    let levels: Vec<Tensor<3>> = levels
        .into_iter()
        .map(|level| {
            let [rows, k] = level.dims();
            level.reshape([trees, rows / trees, k])
        })
        .collect();
    Tensor::cat(levels, 1)
}

/// The edge input of [`Processor::run_tree_with`], one entry per non-root node `i` at
/// position `i - 1` (the edge from node `i` to its parent); a batch dimension of 1 is
/// broadcast to all trees.
#[derive(Debug, Clone)]
pub enum TreeEdges {
    /// Raw edge features `[1 or b, N - 1, e]`, mapped by the processor's `edge` block.
    Features(Tensor<3>),
    /// An edge term `[1 or b, N - 1, k]` already in the latent space, used in place of
    /// `W_e e` (e.g. the XLVIN policy's trainable projection of `[onehot(a); gamma]`).
    Projected(Tensor<3>),
}

/// The edge input of one message step: raw features `[n, f, e]` or a term `[n, f, k]`.
enum EdgeArg {
    Features(Tensor<3>),
    Term(Tensor<3>),
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::module::Param;
    use burn::tensor::TensorData;

    fn weights(
        p: &mut Processor,
        ws: [f32; 4],
        wr: [f32; 4],
        we: [f32; 4],
        b: [f32; 2],
        device: &Device,
    ) {
        let t = |v: [f32; 4]| Tensor::<2>::from_data(TensorData::new(v.to_vec(), [2, 2]), device);
        p.sender.weight = Param::from_tensor(t(ws));
        p.receiver.weight = Param::from_tensor(t(wr));
        p.edge.weight = Param::from_tensor(t(we));
        p.sender.bias = Some(Param::from_tensor(Tensor::<1>::from_data(
            TensorData::new(b.to_vec(), [2]),
            device,
        )));
    }

    fn vec2(t: Tensor<2>) -> Vec<f32> {
        t.into_data().convert::<f32>().try_into_vec().unwrap()
    }

    /// Hand-computed messages on k = 2, e = 2, identity-like weights.
    fn hand_case(aggregation: Aggregation, mask: bool) -> Vec<f32> {
        let device = Device::flex();
        let cfg = ProcessorConfig {
            latent: 2,
            edge_dim: 2,
            aggregation,
            message_relu: true,
            layer_norm: false,
        };
        let mut p = cfg.init(&device);
        // m = x_j + 2 x_i + [e0, -e1] + [0.5, -0.5], row-vector convention (x W).
        weights(
            &mut p,
            [1., 0., 0., 1.],
            [2., 0., 0., 2.],
            [1., 0., 0., -1.],
            [0.5, -0.5],
            &device,
        );
        let receivers = Tensor::<2>::from_data(
            TensorData::new(vec![1.0f32, -1.0, 0.0, 0.0], [2, 2]),
            &device,
        );
        let senders = Tensor::<3>::from_data(
            TensorData::new(vec![1.0f32, 2.0, -3.0, 4.0, 0.5, 0.5, 9.0, 9.0], [2, 2, 2]),
            &device,
        );
        let edges = Tensor::<3>::from_data(
            TensorData::new(vec![1.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0], [2, 2, 2]),
            &device,
        );
        let m = mask.then(|| {
            Tensor::<2>::from_data(
                TensorData::new(vec![1.0f32, 1.0, 1.0, 0.0], [2, 2]),
                &device,
            )
        });
        vec2(p.step(receivers, senders, edges, m))
    }

    #[test]
    fn max_aggregation_matches_hand_computation() {
        // Receiver 0 = (1, -1): sender (1, 2), e (1, 0): m = (1+2+1+.5, 2-2-0-.5) = (4.5, -0.5) -> relu (4.5, 0)
        //                       sender (-3, 4), e (0, 1): m = (-3+2+0+.5, 4-2-1-.5) = (-0.5, 0.5) -> (0, 0.5)
        //   max = (4.5, 0.5); x + max = (5.5, -0.5).
        // Receiver 1 = (0, 0): sender (.5, .5), e 0: m = (1, 0); sender (9, 9), e (1, 1): m = (10.5, 7.5)
        //   max = (10.5, 7.5).
        assert_eq!(
            hand_case(Aggregation::Max, false),
            vec![5.5, -0.5, 10.5, 7.5]
        );
        // Masking the (9, 9) sender of receiver 1 leaves (1, 0).
        assert_eq!(hand_case(Aggregation::Max, true), vec![5.5, -0.5, 1.0, 0.0]);
    }

    #[test]
    fn sum_aggregation_matches_hand_computation() {
        assert_eq!(
            hand_case(Aggregation::Sum, false),
            vec![5.5, -0.5, 11.5, 7.5]
        );
        assert_eq!(hand_case(Aggregation::Sum, true), vec![5.5, -0.5, 1.0, 0.0]);
    }

    #[test]
    fn receiver_without_real_sender_aggregates_zero() {
        let device = Device::flex();
        for aggregation in [Aggregation::Max, Aggregation::Sum] {
            let cfg = ProcessorConfig {
                latent: 3,
                aggregation,
                layer_norm: false,
                ..Default::default()
            };
            let p = cfg.init(&device);
            let x =
                Tensor::<2>::from_data(TensorData::new(vec![0.3f32, -0.2, 0.1], [1, 3]), &device);
            let s = Tensor::<3>::ones([1, 4, 3], &device) * 7.0;
            let e = Tensor::<3>::ones([1, 4, 2], &device);
            let out = p.step(x.clone(), s, e, Some(Tensor::zeros([1, 4], &device)));
            assert_eq!(vec2(out), vec2(x));
        }
    }

    /// Seeded values in [-1, 1) from a small LCG.
    fn lcg(n: usize, seed: u64) -> Vec<f32> {
        let mut s = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
            })
            .collect()
    }

    #[test]
    fn run_tree_with_raw_features_and_no_readd_is_run_tree() {
        let device = Device::flex();
        let p = lcg_processor(ProcessorConfig::new().with_latent(3), &device);
        let x = Tensor::<3>::from_data(TensorData::new(lcg(2 * 7 * 3, 1), [2, 7, 3]), &device);
        let e = Tensor::<3>::from_data(TensorData::new(lcg(6 * 2, 2), [1, 6, 2]), &device);
        let a = p.run_tree(x.clone(), 2, 2, e.clone(), 3);
        let b = p.run_tree_with(x, 2, 2, TreeEdges::Features(e), 3, false);
        assert_eq!(
            a.into_data().try_to_vec::<f32>().unwrap(),
            b.into_data().try_to_vec::<f32>().unwrap()
        );
    }

    #[test]
    fn a_projected_edge_term_replaces_the_edge_block_and_readd_adds_the_inputs() {
        // Projecting the features with the processor's own edge block gives run_tree; the
        // re-added inputs equal running one step at a time on x + x_input.
        let device = Device::flex();
        let p = lcg_processor(
            ProcessorConfig::new()
                .with_latent(4)
                .with_aggregation(Aggregation::Sum)
                .with_layer_norm(false),
            &device,
        );
        let x = Tensor::<3>::from_data(TensorData::new(lcg(2 * 13 * 4, 3), [2, 13, 4]), &device);
        let e = Tensor::<3>::from_data(TensorData::new(lcg(12 * 2, 4), [1, 12, 2]), &device);
        let term = p.edge.forward(e.clone());
        let raw = vec2(p.run_tree(x.clone(), 3, 2, e.clone(), 2).reshape([26, 4]));
        let projected = vec2(
            p.run_tree_with(
                x.clone(),
                3,
                2,
                TreeEdges::Projected(term.clone()),
                2,
                false,
            )
            .reshape([26, 4]),
        );
        let diff = raw
            .iter()
            .zip(&projected)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max);
        assert!(diff < 1e-6, "{diff}");
        let readd = vec2(
            p.run_tree_with(x.clone(), 3, 2, TreeEdges::Projected(term), 2, true)
                .reshape([26, 4]),
        );
        let first = p.run_tree(x.clone(), 3, 2, e.clone(), 1);
        let want = vec2(p.run_tree(first + x, 3, 2, e, 1).reshape([26, 4]));
        let diff = readd
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max);
        assert!(diff < 1e-5, "{diff}");
    }

    /// A processor with deterministic weights (the LCG, not burn's global generator).
    fn lcg_processor(cfg: ProcessorConfig, device: &Device) -> Processor {
        let mut p = cfg.init(device);
        let k = cfg.latent;
        let t = |rows: usize, seed: u64| {
            Param::from_tensor(Tensor::<2>::from_data(
                TensorData::new(lcg(rows * k, seed), [rows, k]),
                device,
            ))
        };
        p.sender.weight = t(k, 10);
        p.receiver.weight = t(k, 11);
        p.edge.weight = t(cfg.edge_dim, 12);
        p.sender.bias = Some(Param::from_tensor(Tensor::<1>::from_data(
            TensorData::new(lcg(k, 13), [k]),
            device,
        )));
        p
    }

    #[test]
    fn layer_norm_update_normalises() {
        let device = Device::flex();
        let p = ProcessorConfig {
            latent: 4,
            ..Default::default()
        }
        .init(&device);
        let x = Tensor::<2>::from_data(
            TensorData::new(vec![1.0f32, 2.0, 3.0, 10.0], [1, 4]),
            &device,
        );
        let y = vec2(p.update(x.clone(), x.zeros_like()));
        let mean = y.iter().sum::<f32>() / 4.0;
        let var = y.iter().map(|v| (v - mean).powi(2)).sum::<f32>() / 4.0;
        assert!(mean.abs() < 1e-5 && (var - 1.0).abs() < 1e-3, "{y:?}");
    }
}
