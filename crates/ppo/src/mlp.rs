//! The PPO baseline's policy: separate actor and critic MLPs (CleanRL's `Agent`).
//!
//! Both networks are `obs_dim -> hidden... -> out` with the same activation after every
//! hidden layer; weights are orthogonal with gain `sqrt(2)`, except the actor's output
//! (gain 0.01, so the initial policy is nearly uniform) and the critic's output (gain 1);
//! biases are zero. Weights come from a seeded host generator ([`crate::init`]), so a seed
//! gives the same network on every backend.

use burn::config::Config;
use burn::module::Module;
use burn::nn::Linear;
use burn::tensor::activation;
use burn::tensor::{Device, Tensor};
use rand::SeedableRng;
use rand::rngs::StdRng;

use crate::init::orthogonal_linear;
use crate::policy::{ActorCritic, PolicyOutput};

/// The nonlinearity after each hidden layer.
#[derive(Config, Debug, Copy, PartialEq, Eq)]
pub enum Activation {
    /// `tanh` (CleanRL's choice for classic control).
    Tanh,
    /// `max(0, x)`.
    Relu,
}

impl Activation {
    fn apply<const D: usize>(self, x: Tensor<D>) -> Tensor<D> {
        match self {
            Activation::Tanh => activation::tanh(x),
            Activation::Relu => activation::relu(x),
        }
    }
}

/// Configuration of [`MlpActorCritic`].
#[derive(Config, Debug)]
pub struct MlpActorCriticConfig {
    /// Length of a flat observation.
    pub obs_dim: usize,
    /// Number of discrete actions.
    pub num_actions: usize,
    /// Hidden layer widths, shared by actor and critic.
    #[config(default = "vec![64, 64]")]
    pub hidden: Vec<usize>,
    /// Nonlinearity after each hidden layer.
    #[config(default = "Activation::Tanh")]
    pub activation: Activation,
    /// Seed of the host generator that draws the initial weights.
    #[config(default = 0)]
    pub seed: u64,
}

impl MlpActorCriticConfig {
    /// Builds the networks on `device` (use an autodiff device to train them).
    pub fn init(&self, device: &Device) -> MlpActorCritic {
        let mut rng = StdRng::seed_from_u64(self.seed);
        let gain = std::f64::consts::SQRT_2;
        let build = |out: usize, out_gain: f64, rng: &mut StdRng| {
            let mut layers = Vec::with_capacity(self.hidden.len() + 1);
            let mut d_in = self.obs_dim;
            for &h in &self.hidden {
                layers.push(orthogonal_linear(d_in, h, gain, 0.0, rng, device));
                d_in = h;
            }
            layers.push(orthogonal_linear(d_in, out, out_gain, 0.0, rng, device));
            layers
        };
        // Critic first, as CleanRL's Agent builds it.
        let critic = build(1, 1.0, &mut rng);
        let actor = build(self.num_actions, 0.01, &mut rng);
        MlpActorCritic {
            actor,
            critic,
            activation: self.activation,
        }
    }
}

/// Separate actor and critic MLPs.
#[derive(Module, Debug)]
pub struct MlpActorCritic {
    /// Actor layers; the last one outputs the logits.
    pub actor: Vec<Linear>,
    /// Critic layers; the last one outputs the value.
    pub critic: Vec<Linear>,
    /// Nonlinearity after each hidden layer.
    #[module(skip)]
    pub activation: Activation,
}

impl MlpActorCritic {
    fn run(&self, layers: &[Linear], obs: Tensor<2>) -> Tensor<2> {
        let last = layers.len() - 1;
        let mut x = obs; // [b, obs_dim]
        for (i, layer) in layers.iter().enumerate() {
            x = layer.forward(x); // [b, width_i]
            if i < last {
                x = self.activation.apply(x);
            }
        }
        x
    }
}

impl ActorCritic for MlpActorCritic {
    /// `obs` `[b, obs_dim]` -> logits `[b, actions]`, value `[b]`.
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        let [b, _] = obs.dims();
        let logits = self.run(&self.actor, obs.clone()); // [b, actions]
        let value = self.run(&self.critic, obs).reshape([b]); // [b]
        PolicyOutput { logits, value }
    }

    /// The actor alone (the critic is a separate network).
    fn logits(&self, obs: Tensor<2>) -> Tensor<2> {
        self.run(&self.actor, obs) // [b, actions]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::TensorData;

    #[test]
    fn forward_shapes_and_near_uniform_initial_policy() {
        let device = Device::flex();
        let net = MlpActorCriticConfig::new(4, 3).with_seed(1).init(&device);
        let obs = Tensor::<2>::from_data(
            TensorData::new(vec![0.1f32, -0.2, 0.03, 0.5, 1.0, 0.0, -1.0, 0.2], [2, 4]),
            &device,
        );
        let out = net.forward(obs);
        assert_eq!(out.logits.dims(), [2, 3]);
        assert_eq!(out.value.dims(), [2]);
        let logits = out.logits.into_data().try_to_vec::<f32>().unwrap();
        // Output gain 0.01 keeps logits tiny, so the policy starts close to uniform.
        assert!(logits.iter().all(|l| l.abs() < 0.05), "{logits:?}");
    }

    #[test]
    fn the_actor_alone_gives_the_logits_of_the_whole_forward_bit_for_bit() {
        let device = Device::flex();
        let net = MlpActorCriticConfig::new(3, 2).with_seed(2).init(&device);
        let obs = Tensor::<2>::from_data(
            TensorData::new(vec![0.3f32, -1.2, 0.7, 2.0, 0.0, -0.4], [2, 3]),
            &device,
        );
        let whole = net.forward(obs.clone()).logits.into_data();
        assert_eq!(net.logits(obs).into_data(), whole);
    }

    #[test]
    fn relu_and_tanh_networks_differ_on_the_same_seed() {
        let device = Device::flex();
        let tanh = MlpActorCriticConfig::new(2, 2).with_seed(5).init(&device);
        let relu = MlpActorCriticConfig::new(2, 2)
            .with_seed(5)
            .with_activation(Activation::Relu)
            .init(&device);
        let obs = Tensor::<2>::from_data(TensorData::new(vec![1.5f32, -2.0], [1, 2]), &device);
        let a = tanh
            .forward(obs.clone())
            .value
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        let b = relu
            .forward(obs)
            .value
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        assert_ne!(a, b);
    }
}
