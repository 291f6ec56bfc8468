//! `Processor::run_tree` against an independent node-by-node reference built from
//! `Processor::step` and the `TreeIndex` of xlvin-graph, on Flex and NdArray.

use burn::tensor::{Device, Distribution, Tensor};
use xlvin_executor::{Aggregation, Processor, ProcessorConfig, TreeEdges};
use xlvin_graph::TreeIndex;

fn vals<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data().convert::<f32>().try_into_vec().unwrap()
}

/// Reference: for every tree and every node separately, gather its children via
/// `TreeIndex::children` and call `step` with a single receiver.
fn reference(
    p: &Processor,
    x: &Tensor<3>,
    tree: &TreeIndex,
    edges: &Tensor<3>,
    steps: usize,
) -> Vec<f32> {
    let [b, n, k] = x.dims();
    let e = edges.dims()[2];
    let mut cur = x.clone();
    for _ in 0..steps {
        let mut rows = Vec::with_capacity(b * n);
        for tb in 0..b {
            for node in 0..n {
                let recv = cur
                    .clone()
                    .slice([tb..tb + 1, node..node + 1, 0..k])
                    .reshape([1, k]);
                let kids = tree.children(node);
                let out = if kids.is_empty() {
                    p.update(recv.clone(), recv.zeros_like())
                } else {
                    let f = kids.len();
                    let senders = cur
                        .clone()
                        .slice([tb..tb + 1, kids.clone(), 0..k])
                        .reshape([1, f, k]);
                    // Edge into child c sits at position c - 1.
                    let eb = if edges.dims()[0] == 1 { 0 } else { tb };
                    let ed = edges
                        .clone()
                        .slice([eb..eb + 1, kids.start - 1..kids.end - 1, 0..e])
                        .reshape([1, f, e]);
                    p.step(recv, senders, ed, None)
                };
                rows.push(out);
            }
        }
        cur = Tensor::cat(rows, 0).reshape([b, n, k]);
    }
    vals(cur)
}

fn check(
    device: &Device,
    arity: usize,
    depth: usize,
    aggregation: Aggregation,
    layer_norm: bool,
    steps: usize,
) {
    let tree = TreeIndex::new(arity, depth).unwrap();
    let (b, k, n) = (3, 6, tree.num_nodes());
    device.seed(7);
    let cfg = ProcessorConfig {
        latent: k,
        edge_dim: 2,
        aggregation,
        message_relu: true,
        layer_norm,
    };
    let p = cfg.init(device);
    let x = Tensor::<3>::random([b, n, k], Distribution::Normal(0.0, 1.0), device);
    let edges = Tensor::<3>::random([b, n - 1, 2], Distribution::Uniform(0.0, 1.0), device);
    let got = vals(p.run_tree(x.clone(), arity, depth, edges.clone(), steps));
    let want = reference(&p, &x, &tree, &edges, steps);
    assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert!(
            (g - w).abs() < 1e-4,
            "arity {arity} depth {depth} {aggregation:?}: [{i}] {g} vs {w}"
        );
    }
    // The same edges as [b, I, A, e] give the same result.
    let e4 = edges.reshape([b, tree.num_internal(), arity, 2]);
    let got4 = vals(p.run_tree(x, arity, depth, e4, steps));
    assert_eq!(got, got4);
}

#[test]
fn run_tree_matches_node_by_node_reference_on_flex() {
    let d = Device::flex();
    check(&d, 2, 3, Aggregation::Max, true, 3);
    check(&d, 3, 2, Aggregation::Sum, false, 2);
    check(&d, 1, 4, Aggregation::Max, false, 5);
    check(&d, 4, 0, Aggregation::Max, true, 2);
}

#[test]
#[allow(deprecated)]
fn run_tree_matches_node_by_node_reference_on_ndarray() {
    check(&Device::ndarray(), 2, 2, Aggregation::Max, true, 2);
}

#[test]
fn shared_edges_broadcast_over_the_batch() {
    let d = Device::flex();
    let p = ProcessorConfig {
        latent: 4,
        ..Default::default()
    }
    .init(&d);
    let x = Tensor::<3>::random([2, 7, 4], Distribution::Normal(0.0, 1.0), &d);
    let shared = Tensor::<3>::random([1, 6, 2], Distribution::Uniform(0.0, 1.0), &d);
    let a = vals(p.run_tree(x.clone(), 2, 2, shared.clone(), 2));
    let b = vals(p.run_tree(x, 2, 2, shared.expand([2, 6, 2]), 2));
    assert_eq!(a, b);
}

#[test]
fn root_only_sees_depth_within_step_count() {
    // After one step the root depends on its children only: changing a grandchild leaves
    // it unchanged, and after two steps it does not. (Sum aggregation of linear messages,
    // so that the change cannot hide behind a max or a ReLU.)
    let d = Device::flex();
    burn::tensor::Device::seed(&d, 7);
    let p = ProcessorConfig {
        latent: 4,
        aggregation: xlvin_executor::Aggregation::Sum,
        message_relu: false,
        ..Default::default()
    }
    .init(&d);
    let x = Tensor::<3>::random([1, 7, 4], Distribution::Normal(0.0, 1.0), &d);
    let bumped = x
        .clone()
        .slice_assign([0..1, 6..7, 0..4], Tensor::ones([1, 1, 4], &d) * 5.0);
    let e = Tensor::<3>::ones([1, 6, 2], &d);
    let root = |x: Tensor<3>, s| vals(p.run_tree(x, 2, 2, e.clone(), s).slice([0..1, 0..1, 0..4]));
    assert_eq!(root(x.clone(), 1), root(bumped.clone(), 1));
    assert_ne!(root(x, 2), root(bumped, 2));
}

/// Splits `[b, N, k]` trees into their levels `[b * arity^d, k]` (tree-major).
fn levels_of(x: &Tensor<3>, arity: usize, depth: usize) -> Vec<Tensor<2>> {
    let [b, _, k] = x.dims();
    let mut start = 0;
    (0..=depth)
        .map(|d| {
            let w = arity.pow(d as u32);
            let level = x
                .clone()
                .slice([0..b, start..start + w, 0..k])
                .reshape([b * w, k]);
            start += w;
            level
        })
        .collect()
}

#[test]
fn the_levels_the_outputs_need_equal_those_of_the_full_run() {
    // run_tree_levels updates only the nodes its outputs depend on; the levels it returns
    // equal the same levels of a full run_tree_with, for fewer, as many and more steps than
    // the depth, with and without re-added inputs, for both aggregations.
    let d = Device::flex();
    d.seed(11);
    for (arity, depth, steps, aggregation, readd) in [
        (2, 3, 3, Aggregation::Max, false),
        (3, 2, 4, Aggregation::Sum, true),
        (2, 4, 2, Aggregation::Max, true),
        (4, 1, 1, Aggregation::Sum, false),
    ] {
        let tree = TreeIndex::new(arity, depth).unwrap();
        let (b, k, n) = (2, 5, tree.num_nodes());
        let p = ProcessorConfig::new()
            .with_latent(k)
            .with_aggregation(aggregation)
            .init(&d);
        let x = Tensor::<3>::random([b, n, k], Distribution::Normal(0.0, 1.0), &d);
        let e = Tensor::<3>::random([1, n - 1, 2], Distribution::Uniform(0.0, 1.0), &d);
        let full = p.run_tree_with(
            x.clone(),
            arity,
            depth,
            TreeEdges::Features(e.clone()),
            steps,
            readd,
        );
        let full = levels_of(&full, arity, depth);
        for outputs in 1..=depth + 1 {
            let got = p.run_tree_levels(
                levels_of(&x, arity, depth),
                arity,
                TreeEdges::Features(e.clone()),
                steps,
                readd,
                outputs,
            );
            assert_eq!(got.len(), outputs);
            for (level, (g, w)) in got.into_iter().zip(&full).enumerate() {
                let (g, w) = (vals(g), vals(w.clone()));
                let diff = g
                    .iter()
                    .zip(&w)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f32::max);
                assert!(
                    diff < 1e-5,
                    "arity {arity} depth {depth} steps {steps} outputs {outputs}: level {level} off by {diff}"
                );
            }
        }
    }
}
