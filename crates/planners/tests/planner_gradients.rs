//! The gradient of a loss on logits and values reaches every parameter of every planner.

mod common;

use burn::module::Module;
use burn::prelude::*;
use common::{grad_paths, random_obs, values};
use xlvin_planners::{GppnConfig, GvinConfig, VinConfig};
use xlvin_ppo::ActorCritic;

/// A scalar that depends on every logit and every value.
fn loss<M: ActorCritic>(model: &M, obs: Tensor<2>) -> Tensor<1> {
    let out = model.forward(obs);
    let [b, a] = out.logits.dims();
    let w = Tensor::<2>::from_data(
        TensorData::new(values(b * a, 77), [b, a]),
        &out.logits.device(),
    );
    (out.logits * w).sum() + out.value.sum().mul_scalar(0.5)
}

fn assert_every_parameter_learns<M: ActorCritic>(model: &M, n: usize, device: &Device) {
    let grads = loss(model, random_obs(n, 4, 3, device)).backward();
    let (with_grad, all) = grad_paths(model, &grads);
    assert!(!all.is_empty());
    let missing: Vec<&String> = all.iter().filter(|p| !with_grad.contains(p)).collect();
    assert!(
        missing.is_empty(),
        "no gradient for {missing:?} (of {all:?})"
    );
    assert_eq!(all.len(), model.num_params_tensors());
}

/// Parameter tensors of a module.
trait ParamTensors {
    fn num_params_tensors(&self) -> usize;
}

impl<M: Module> ParamTensors for M {
    fn num_params_tensors(&self) -> usize {
        let mut n = 0;
        struct Count<'a>(&'a mut usize);
        impl burn::module::ModuleVisitor for Count<'_> {
            fn visit_float<const D: usize>(&mut self, _: &burn::module::Param<Tensor<D>>) {
                *self.0 += 1;
            }
        }
        self.visit(&mut Count(&mut n));
        n
    }
}

/// A small VIN for 8x8 mazes: K = 4, 16 hidden channels.
fn small_vin(seed: u64) -> VinConfig {
    VinConfig::new(8, 8)
        .with_k(4)
        .with_hidden_channels(16)
        .with_seed(seed)
}

#[test]
fn every_vin_parameter_gets_a_gradient_including_the_zero_initialised_value_weights() {
    let device = Device::flex().autodiff();
    let vin = small_vin(1).init(&device);
    // h (weight, bias), r, q, w, fc, critic (weight, bias).
    assert_eq!(vin.num_params_tensors(), 8);
    assert_every_parameter_learns(&vin, 8, &device);
}

#[test]
fn every_gppn_parameter_gets_a_gradient() {
    let device = Device::flex().autodiff();
    let gppn = GppnConfig::new(8, 8)
        .with_k(3)
        .with_hidden_channels(6)
        .with_kernel(3)
        .with_seed(2)
        .init(&device);
    // hid, h0, c0, lstm.conv, lstm.ih, lstm.hh (weight, bias each), policy, critic (2).
    assert_eq!(gppn.num_params_tensors(), 15);
    assert_every_parameter_learns(&gppn, 8, &device);
}

#[test]
fn every_gvin_parameter_gets_a_gradient() {
    let device = Device::flex().autodiff();
    let gvin = GvinConfig::new(8, 8).with_k(4).with_seed(2).init(&device);
    // reward (weight, bias), w, fc, critic (weight, bias).
    assert_eq!(gvin.num_params_tensors(), 6);
    assert_every_parameter_learns(&gvin, 8, &device);
}

#[test]
fn default_planners_on_16x16_mazes_pass_gradients_to_every_parameter() {
    let device = Device::flex().autodiff();
    assert_every_parameter_learns(
        &VinConfig::new(16, 8).with_seed(3).init(&device),
        16,
        &device,
    );
    let gppn = GppnConfig::new(16, 8).with_hidden_channels(32).with_seed(4);
    assert_every_parameter_learns(&gppn.init(&device), 16, &device);
    let gvin = GvinConfig::new(16, 8).with_seed(5);
    assert_every_parameter_learns(&gvin.init(&device), 16, &device);
}

#[test]
fn saturated_lstm_gates_give_finite_gradients() {
    let device = Device::flex().autodiff();
    let mut gppn = GppnConfig::new(8, 8)
        .with_k(3)
        .with_hidden_channels(4)
        .with_kernel(3)
        .with_seed(5)
        .init(&device);
    // Gate pre-activations of several hundred: tanh and sigmoid saturate.
    gppn.lstm.hh.weight = gppn.lstm.hh.weight.map(|w| w.mul_scalar(1000.0));
    gppn.c0.bias = gppn.c0.bias.map(|b| b.map(|b| b.add_scalar(100.0)));
    let grads = loss(&gppn, random_obs(8, 2, 6, &device)).backward();
    let (_, all) = grad_paths(&gppn, &grads);
    assert_eq!(all.len(), 15);
    struct Finite<'a>(&'a burn::tensor::Gradients, Vec<String>);
    impl burn::module::ModuleVisitor for Finite<'_> {
        fn visit_float<const D: usize>(&mut self, p: &burn::module::Param<Tensor<D>>) {
            if let Some(g) = p.val().grad(self.0) {
                let v: Vec<f32> = g.into_data().try_to_vec().unwrap();
                if v.iter().any(|x| !x.is_finite()) {
                    self.1.push(format!("{:?}", p.id));
                }
            }
        }
    }
    let mut finite = Finite(&grads, vec![]);
    gppn.visit(&mut finite);
    assert!(
        finite.1.is_empty(),
        "non-finite gradients in {:?}",
        finite.1
    );
}

/// With the critic detached, `detached` computes the same numbers as `shared`, the value
/// reaches the critic's two parameters alone, and the policy reaches every other one.
fn assert_a_detached_critic_trains_only_the_critic_on_the_value_loss<M: ActorCritic>(
    shared: &M,
    detached: &M,
    obs: Tensor<2>,
) {
    // The same numbers either way: only the gradient's path differs.
    let (a, b) = (shared.forward(obs.clone()), detached.forward(obs.clone()));
    assert_eq!(a.value.into_data(), b.value.into_data());
    assert_eq!(a.logits.into_data(), b.logits.into_data());
    let value_paths = |model: &M| {
        let grads = model.forward(obs.clone()).value.sum().backward();
        let (mut with_grad, _) = grad_paths(model, &grads);
        with_grad.sort();
        with_grad
    };
    let critic = ["critic.bias".to_string(), "critic.weight".to_string()];
    assert_eq!(value_paths(detached), critic);
    let shared_paths = value_paths(shared);
    assert!(
        shared_paths.len() > 2 && critic.iter().all(|p| shared_paths.contains(p)),
        "{shared_paths:?}"
    );
    // The policy loss still reaches every parameter but the critic's.
    let out = detached.forward(obs);
    let grads = out.logits.sum_dim(1).powf_scalar(2.0).sum().backward();
    let (with_grad, all) = grad_paths(detached, &grads);
    let planner: Vec<&String> = all.iter().filter(|p| !p.starts_with("critic")).collect();
    assert!(
        planner.iter().all(|p| with_grad.contains(p)),
        "{with_grad:?} of {all:?}"
    );
}

#[test]
fn a_gvin_with_a_detached_critic_trains_only_the_critic_on_the_value_loss() {
    let device = Device::flex().autodiff();
    let config = GvinConfig::new(8, 8).with_k(4).with_seed(2);
    assert_a_detached_critic_trains_only_the_critic_on_the_value_loss(
        &config.clone().init(&device),
        &config.with_detach_critic(true).init(&device),
        random_obs(8, 4, 3, &device),
    );
}

#[test]
fn a_vin_with_a_detached_critic_trains_only_the_critic_on_the_value_loss() {
    let device = Device::flex().autodiff();
    let config = small_vin(3);
    assert_a_detached_critic_trains_only_the_critic_on_the_value_loss(
        &config.clone().init(&device),
        &config.with_detach_critic(true).init(&device),
        random_obs(8, 4, 3, &device),
    );
}
