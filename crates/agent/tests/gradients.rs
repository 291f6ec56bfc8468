//! Gradients: they reach the encoder, the transition model and the heads, never a frozen
//! processor (which an optimizer step then leaves untouched); a fine-tuned processor
//! learns; autodiff agrees with finite differences through the frozen planner.

use burn::module::{Module, ModuleVisitor, Param};
use burn::optim::{AdamConfig, GradientsParams};
use burn::prelude::*;
use xlvin_agent::{XlvinConfig, XlvinPolicy};
use xlvin_ppo::ActorCritic;

mod common;
use common::{batch, forward_loss, grad_paths, obs, to_vec, values};

/// All parameter values, by path.
struct Snapshot {
    path: Vec<String>,
    values: Vec<(String, Vec<f32>)>,
}

impl ModuleVisitor for Snapshot {
    fn enter_module(&mut self, name: &str, _: &str) {
        self.path.push(name.to_string());
    }
    fn exit_module(&mut self, _: &str, _: &str) {
        self.path.pop();
    }
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        self.values.push((self.path.join("."), to_vec(param.val())));
    }
}

fn snapshot(policy: &XlvinPolicy) -> Vec<(String, Vec<f32>)> {
    let mut s = Snapshot {
        path: vec![],
        values: vec![],
    };
    policy.visit(&mut s);
    s.values
}

#[test]
fn frozen_processor_gets_no_gradient_but_passes_one_to_the_transition() {
    let device = Device::flex().autodiff();
    let policy = XlvinConfig::classic_control(4, 2, 16)
        .with_seed(2)
        .init(&device)
        .unwrap();
    // The forward pass alone: the transition model only influences it through the tree and
    // the frozen executor, so a gradient on it proves the gradient crosses the executor.
    let grads = forward_loss(&policy, obs(5, 4, 3, &device)).backward();
    let (with_grad, all) = grad_paths(&policy, &grads);
    assert!(all.iter().any(|p| p.starts_with("processor")));
    assert!(
        !with_grad.iter().any(|p| p.starts_with("processor")),
        "{with_grad:?}"
    );
    for prefix in ["model.encoder", "model.transition", "actor", "critic"] {
        assert!(
            with_grad.iter().any(|p| p.starts_with(prefix)),
            "no gradient for {prefix}: {with_grad:?}"
        );
    }
    // Every non-processor parameter gets one.
    let expected: Vec<&String> = all.iter().filter(|p| !p.starts_with("processor")).collect();
    assert_eq!(
        with_grad.len(),
        expected.len(),
        "{with_grad:?} vs {expected:?}"
    );
}

#[test]
fn optimizer_step_leaves_a_frozen_processor_unchanged() {
    let device = Device::flex().autodiff();
    let policy = XlvinConfig::classic_control(4, 2, 16)
        .with_seed(4)
        .init(&device)
        .unwrap();
    let before = snapshot(&policy);
    let mut optim = AdamConfig::new().init();
    let b = batch(&device);
    let loss = forward_loss(&policy, b.obs.clone()) + policy.auxiliary_loss(&b).unwrap();
    let grads = GradientsParams::from_grads(loss.backward(), &policy);
    let policy = optim.step(1e-2, policy, grads);
    let after = snapshot(&policy);
    assert_eq!(before.len(), after.len());
    let mut changed = Vec::new();
    for ((path, v0), (_, v1)) in before.iter().zip(&after) {
        if path.starts_with("processor") {
            assert_eq!(v0, v1, "frozen parameter {path} changed");
        } else if v0 != v1 {
            changed.push(path.clone());
        }
    }
    for prefix in ["model.encoder", "model.transition", "actor", "critic"] {
        assert!(
            changed.iter().any(|p| p.starts_with(prefix)),
            "{prefix} did not move: {changed:?}"
        );
    }
    // Still frozen after the step (train() does not undo no_grad either).
    let policy = policy.train();
    let grads = forward_loss(&policy, obs(3, 4, 9, &device)).backward();
    let (with_grad, _) = grad_paths(&policy, &grads);
    assert!(!with_grad.iter().any(|p| p.starts_with("processor")));
}

#[test]
fn fine_tuned_processor_learns() {
    let device = Device::flex().autodiff();
    let policy = XlvinConfig::classic_control(4, 2, 16)
        .with_fine_tune_executor(true)
        .with_seed(5)
        .init(&device)
        .unwrap();
    let before = snapshot(&policy);
    let grads = forward_loss(&policy, obs(5, 4, 3, &device)).backward();
    let (with_grad, _) = grad_paths(&policy, &grads);
    assert!(
        with_grad.iter().any(|p| p.starts_with("processor")),
        "{with_grad:?}"
    );
    let grads = GradientsParams::from_grads(grads, &policy);
    let policy = AdamConfig::new().init().step(1e-2, policy, grads);
    let after = snapshot(&policy);
    assert!(
        before
            .iter()
            .zip(&after)
            .any(|((p, v0), (_, v1))| p.starts_with("processor") && v0 != v1)
    );
}

#[test]
fn autodiff_matches_finite_differences_through_the_frozen_planner() {
    let device = Device::flex().autodiff();
    let policy = XlvinConfig::classic_control(3, 2, 8)
        .with_seed(6)
        .init(&device)
        .unwrap();
    let base = values(2 * 3, 21);
    let x = Tensor::<2>::from_data(TensorData::new(base.clone(), [2, 3]), &device).require_grad();
    let grads = forward_loss(&policy, x.clone()).backward();
    let analytic = to_vec(x.grad(&grads).unwrap());
    let plain = policy.valid();
    let eval = |v: &[f32]| -> f64 {
        let t = Tensor::<2>::from_data(TensorData::new(v.to_vec(), [2, 3]), &Device::flex());
        forward_loss(&plain, t).into_scalar::<f32>() as f64
    };
    let eps = 1e-3f32;
    for i in 0..base.len() {
        let (mut up, mut down) = (base.clone(), base.clone());
        up[i] += eps;
        down[i] -= eps;
        let numeric = (eval(&up) - eval(&down)) / (2.0 * eps as f64);
        let tol = 2e-2 * numeric.abs().max(1.0);
        assert!(
            (numeric - analytic[i] as f64).abs() < tol,
            "d/dx[{i}]: numeric {numeric}, autodiff {}",
            analytic[i]
        );
    }
}
