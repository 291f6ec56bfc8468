//! Behaviour of the encoders, the transition model and the TransE loss, checked against
//! plain-Rust reference computations, analytic gradients and other backends.

use burn::module::{Module, ModuleVisitor, Param};
use burn::prelude::*;
use burn::tensor::{Distribution, Gradients};
use xlvin_transition::{
    CnnEncoderConfig, EncoderConfig, LatentModel, LatentModelConfig, Negatives, TransELossConfig,
    TransitionConfig,
};

use xlvin_testkit::{max_abs_diff, to_vec};

fn ids(v: &[i64], device: &Device) -> Tensor<1, Int> {
    Tensor::from_data(TensorData::new(v.to_vec(), [v.len()]), device)
}

fn random(shape: [usize; 2], seed: u64, device: &Device) -> Tensor<2> {
    // Plain seeded values (burn's generator is process-global).
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let n = shape[0] * shape[1];
    let values: Vec<f32> = (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
        })
        .collect();
    Tensor::from_data(TensorData::new(values, shape), device)
}

#[test]
fn expand_all_equals_one_action_at_a_time() {
    let device = Device::flex();
    let t = TransitionConfig::new(7, 5, 16).with_seed(3).init(&device);
    let h = random([4, 7], 1, &device);
    let all = to_vec(t.expand_all(h.clone())); // [4, 5, 7]
    for a in 0..5 {
        let next = to_vec(t.forward(h.clone(), ids(&[a; 4], &device))); // [4, 7]
        for i in 0..4 {
            let got = &all[(i * 5 + a as usize) * 7..(i * 5 + a as usize + 1) * 7];
            let want = &next[i * 7..(i + 1) * 7];
            assert!(max_abs_diff(got, want) < 1e-5, "node {i} action {a}");
        }
    }
}

#[test]
fn transe_loss_matches_hand_computation() {
    let device = Device::flex();
    let cfg = TransELossConfig::new(); // xi = 1, sigma = 0.5 -> d = ||x - y||^2 * 2
    let predicted = Tensor::<2>::from_data([[0.0, 0.0], [1.0, 1.0]], &device);
    let next = Tensor::<2>::from_data([[0.5, 0.0], [1.0, 0.0]], &device);
    let negative = Tensor::<2>::from_data([[0.0, 0.5], [1.0, 0.0]], &device);
    let loss: f32 = cfg.loss(predicted, next, negative).into_scalar();
    // Row 0: d(pos) = 0.25 * 2 = 0.5; d(neg) = (0.25 + 0.25) * 2 = 1.0 -> hinge 0.
    // Row 1: d(pos) = 1 * 2 = 2.0;    d(neg) = 0 -> hinge 1.
    // Mean: (0.5 + 0 + 2.0 + 1.0) / 2 = 1.75.
    assert!((loss - 1.75).abs() < 1e-6, "{loss}");
}

#[test]
fn model_loss_uses_the_rolled_batch_as_negatives() {
    let device = Device::flex();
    let model = LatentModelConfig::mlp(3, 2, 8, 4)
        .with_seed(5)
        .init(&device);
    let obs = random([5, 3], 11, &device);
    let next = random([5, 3], 12, &device);
    let actions = [0i64, 1, 1, 0, 1];
    let got: f32 = model
        .transe_loss(
            obs.clone(),
            ids(&actions, &device),
            next.clone(),
            Negatives::Roll(2),
        )
        .into_scalar();

    // Reference: latents from the model, loss assembled in plain Rust.
    let z = to_vec(model.encode(obs.clone()));
    let zn = to_vec(model.encode(next));
    let pred = to_vec(
        model
            .transition
            .forward(model.encode(obs), ids(&actions, &device)),
    );
    let d = |x: &[f32], y: &[f32]| -> f64 {
        x.iter()
            .zip(y)
            .map(|(a, b)| ((a - b) as f64).powi(2))
            .sum::<f64>()
            / (2.0 * 0.25)
    };
    let row = |v: &[f32], i: usize| v[i * 4..(i + 1) * 4].to_vec();
    let mut want = 0.0;
    for i in 0..5 {
        let j = (i + 2) % 5;
        want += d(&row(&pred, i), &row(&zn, i)) + (1.0 - d(&row(&z, j), &row(&zn, i))).max(0.0);
    }
    want /= 5.0;
    assert!(
        (got as f64 - want).abs() < 1e-5 * want.max(1.0),
        "{got} vs {want}"
    );
}

#[test]
fn energy_gradient_is_analytic() {
    // d/dx [ ||x - y||^2 / (2 sigma^2) ] = (x - y) / sigma^2.
    let device = Device::flex().autodiff();
    let cfg = TransELossConfig::new().with_sigma(0.7);
    let x = random([3, 4], 1, &device).require_grad();
    let y = random([3, 4], 2, &device);
    let grads = cfg.energy(x.clone(), y.clone()).sum().backward();
    let got = to_vec(x.grad(&grads).unwrap());
    let want: Vec<f32> = to_vec(x.inner())
        .iter()
        .zip(to_vec(y.inner()))
        .map(|(a, b)| (a - b) / 0.49)
        .collect();
    assert!(max_abs_diff(&got, &want) < 1e-5);
}

/// Counts parameters with a non-zero gradient, and all parameters.
struct GradCounter<'a> {
    grads: &'a Gradients,
    with_grad: Vec<String>,
    total: usize,
    path: Vec<String>,
}

impl ModuleVisitor for GradCounter<'_> {
    fn enter_module(&mut self, name: &str, _: &str) {
        self.path.push(name.to_string());
    }
    fn exit_module(&mut self, _: &str, _: &str) {
        self.path.pop();
    }
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        self.total += 1;
        if let Some(g) = param.val().grad(self.grads) {
            let norm: f32 = g.abs().sum().into_scalar();
            if norm > 0.0 {
                self.with_grad.push(self.path.join("."));
            }
        }
    }
}

#[test]
fn gradients_reach_every_encoder_and_transition_parameter() {
    let device = Device::flex().autodiff();
    let model = LatentModelConfig::mlp(3, 2, 8, 4)
        .with_seed(9)
        .init(&device);
    let loss = model.transe_loss(
        random([6, 3], 3, &device),
        ids(&[0, 1, 0, 1, 1, 0], &device),
        random([6, 3], 4, &device),
        Negatives::Roll(1),
    );
    let grads = loss.backward();
    let mut counter = GradCounter {
        grads: &grads,
        with_grad: vec![],
        total: 0,
        path: vec![],
    };
    model.visit(&mut counter);
    assert_eq!(
        counter.with_grad.len(),
        counter.total,
        "{:?}",
        counter.with_grad
    );
    assert!(counter.with_grad.iter().any(|p| p.starts_with("encoder")));
    assert!(
        counter
            .with_grad
            .iter()
            .any(|p| p.starts_with("transition"))
    );
}

fn temp_path(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("xlvin-transition-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn save_load_round_trip_restores_outputs() {
    let device = Device::flex();
    let config = LatentModelConfig::mlp(4, 3, 8, 5).with_seed(1);
    let model = config.init(&device);
    let path = temp_path("latent.bpk");
    model.save(&path).unwrap();
    // A differently seeded model differs before loading and matches after.
    let other_config = config.clone().with_seed(2);
    let obs = random([3, 4], 7, &device);
    let before = to_vec(other_config.init(&device).encode(obs.clone()));
    let loaded = LatentModel::load(&other_config, &path, &device).unwrap();
    let want = to_vec(model.transition.expand_all(model.encode(obs.clone())));
    let got = to_vec(loaded.transition.expand_all(loaded.encode(obs.clone())));
    assert!(max_abs_diff(&before, &to_vec(model.encode(obs))) > 1e-3);
    assert!(max_abs_diff(&got, &want) < 1e-7);
    std::fs::remove_file(&path).ok();
}

#[test]
fn loading_a_missing_or_mismatched_file_is_an_error() {
    let device = Device::flex();
    let config = LatentModelConfig::mlp(4, 3, 8, 5);
    assert!(LatentModel::load(&config, temp_path("does-not-exist.bpk"), &device).is_err());
    let path = temp_path("small.bpk");
    config.init(&device).save(&path).unwrap();
    let bigger = LatentModelConfig::mlp(6, 3, 8, 5);
    let err = LatentModel::load(&bigger, &path, &device).unwrap_err();
    assert!(err.to_string().contains("record"), "{err}");
    std::fs::remove_file(&path).ok();
}

fn outputs_on(device: &Device) -> (Vec<f32>, Vec<f32>) {
    let model = LatentModelConfig::mlp(4, 3, 16, 6)
        .with_seed(4)
        .init(device);
    let obs = random([5, 4], 8, device);
    let tree = to_vec(model.transition.expand_all(model.encode(obs)));
    let cnn = EncoderConfig::Cnn(CnnEncoderConfig::maze(4, 8)).init(device);
    let mut maze = to_vec(cnn.forward(random([2, 48], 9, device)));
    // The agent-goal read-out (its marker channels weight the cells, so random values
    // exercise the same products as one-hot ones).
    let cnn = EncoderConfig::Cnn(CnnEncoderConfig::maze_agent_goal(4, 8)).init(device);
    maze.extend(to_vec(cnn.forward(random([2, 48], 10, device))));
    (tree, maze)
}

#[test]
#[allow(deprecated)] // NdArray is deprecated in burn 0.22 but kept selectable here
fn flex_and_ndarray_agree() {
    let (tree_flex, maze_flex) = outputs_on(&Device::flex());
    let (tree_nd, maze_nd) = outputs_on(&Device::ndarray());
    assert!(max_abs_diff(&tree_flex, &tree_nd) < 1e-5);
    assert!(max_abs_diff(&maze_flex, &maze_nd) < 1e-5);
}

#[test]
fn wgpu_agrees_with_flex() {
    let Some(device) = xlvin_testkit::wgpu_device("the transition wgpu agreement test") else {
        return;
    };
    let (tree_flex, maze_flex) = outputs_on(&Device::flex());
    let (tree_gpu, maze_gpu) = outputs_on(&device);
    assert!(max_abs_diff(&tree_flex, &tree_gpu) < 1e-4);
    assert!(max_abs_diff(&maze_flex, &maze_gpu) < 1e-4);
}

#[test]
fn random_tensors_are_not_used_for_weights() {
    // Seeding burn's global generator differently must not change a seeded model.
    let device = Device::flex();
    device.seed(1);
    let _ = Tensor::<2>::random([3, 3], Distribution::Default, &device);
    let a = outputs_on(&device);
    device.seed(2);
    let b = outputs_on(&device);
    assert_eq!(a, b);
}
