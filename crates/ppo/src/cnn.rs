//! The PPO baseline's policy on pixels: the Nature-DQN network of Mnih et al. (2015) with a
//! shared trunk and two linear heads, as PytorchRL's `CNNBase` (ikostrikov's
//! pytorch-a2c-ppo-acktr-gail, which the paper's code adapts) and CleanRL's `ppo_atari.py`
//! build it.
//!
//! `obs / 255` `[b, 4, 84, 84]` -> conv 32@8x8 stride 4 -> ReLU -> conv 64@4x4 stride 2 ->
//! ReLU -> conv 64@3x3 stride 1 -> ReLU -> flatten (3136) -> linear 512 -> ReLU, then the
//! actor `512 -> A` and the critic `512 -> 1`. Weights are orthogonal, biases zero: gain
//! `sqrt(2)` in the trunk, 0.01 for the actor (a near-uniform initial policy), 1 for the
//! critic; drawn from a seeded host generator ([`crate::init`]) in that order.

use burn::config::Config;
use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::tensor::activation::relu;
use burn::tensor::{Device, Tensor};
use rand::SeedableRng;
use rand::rngs::StdRng;

use crate::init::{orthogonal_linear, orthogonal_module};
use crate::policy::{ActorCritic, PolicyOutput};

/// Configuration of [`NatureCnnActorCritic`].
#[derive(Config, Debug)]
pub struct NatureCnnConfig {
    /// Number of discrete actions.
    pub num_actions: usize,
    /// Stacked frames (input channels).
    #[config(default = 4)]
    pub frames: usize,
    /// Side of the square frames.
    #[config(default = 84)]
    pub size: usize,
    /// Width of the fully connected layer the heads read.
    #[config(default = 512)]
    pub hidden: usize,
    /// Every observation entry is multiplied by this first (frames hold 0..=255).
    #[config(default = "1.0 / 255.0")]
    pub scale: f64,
    /// Seed of the host generator that draws the initial weights.
    #[config(default = 0)]
    pub seed: u64,
}

/// The three convolutions: (channels, kernel, stride).
const CONVS: [(usize, usize, usize); 3] = [(32, 8, 4), (64, 4, 2), (64, 3, 1)];

impl NatureCnnConfig {
    /// Length of a flat observation, `frames * size * size`.
    pub fn obs_dim(&self) -> usize {
        self.frames * self.size * self.size
    }

    /// Channels and side of the last feature map (`64 x 7 x 7` on 84x84 frames), or `None`
    /// when the frames are too small for the kernels.
    pub fn feature_map(&self) -> Option<(usize, usize)> {
        let mut side = self.size;
        for (_, kernel, stride) in CONVS {
            side = side.checked_sub(kernel)? / stride + 1;
        }
        Some((CONVS[2].0, side))
    }

    /// Builds the network on `device` (use an autodiff device to train it).
    ///
    /// # Panics
    /// If the frames are smaller than the kernels ([`NatureCnnConfig::feature_map`]).
    pub fn init(&self, device: &Device) -> NatureCnnActorCritic {
        let (channels, side) = self.feature_map().unwrap_or_else(|| {
            panic!(
                "{}x{} frames are too small for the Nature CNN",
                self.size, self.size
            )
        });
        let mut rng = StdRng::seed_from_u64(self.seed);
        let mut convs = Vec::with_capacity(CONVS.len());
        let mut c_in = self.frames;
        for (c_out, kernel, stride) in CONVS {
            convs.push(
                Conv2dConfig::new([c_in, c_out], [kernel, kernel])
                    .with_stride([stride, stride])
                    .with_padding(PaddingConfig2d::Valid)
                    .init(device),
            );
            c_in = c_out;
        }
        let gain = std::f64::consts::SQRT_2;
        let convs = orthogonal_module(convs, gain, &mut rng);
        let fc = orthogonal_module(
            LinearConfig::new(channels * side * side, self.hidden).init(device),
            gain,
            &mut rng,
        );
        let actor = orthogonal_linear(self.hidden, self.num_actions, 0.01, 0.0, &mut rng, device);
        let critic = orthogonal_linear(self.hidden, 1, 1.0, 0.0, &mut rng, device);
        NatureCnnActorCritic {
            convs,
            fc,
            actor,
            critic,
            frames: self.frames,
            size: self.size,
            scale: self.scale as f32,
        }
    }
}

/// The Nature-DQN trunk with an actor and a critic head; see the module docs.
#[derive(Module, Debug)]
pub struct NatureCnnActorCritic {
    /// The three convolutions.
    pub convs: Vec<Conv2d>,
    /// The fully connected layer (3136 -> 512 on 84x84 frames).
    pub fc: Linear,
    /// The actor head (512 -> A).
    pub actor: Linear,
    /// The critic head (512 -> 1).
    pub critic: Linear,
    frames: usize,
    size: usize,
    scale: f32,
}

impl NatureCnnActorCritic {
    /// The trunk's features: `obs` `[b, frames * size * size]` -> `[b, hidden]`.
    ///
    /// On Flex every layer with its ReLU is one fused operation spread over the worker
    /// threads (`xlvin_kernels::conv`, the `1 / 255` scale folded into the first); on
    /// other backends burn's `Conv2d` and `Linear`. The two agree to float rounding.
    pub fn features(&self, obs: Tensor<2>) -> Tensor<2> {
        let [b, _] = obs.dims();
        let frames: Tensor<4> = obs.reshape([b, self.frames, self.size, self.size]);
        if let Some(x) = self.fused_features(&frames) {
            return x;
        }
        let mut x = frames * self.scale;
        for conv in &self.convs {
            x = relu(conv.forward(x)); // [b, c_l, side_l, side_l]
        }
        relu(self.fc.forward(x.flatten(1, 3))) // [b, hidden]
    }

    /// [`NatureCnnActorCritic::features`] as fused layers, or `None` off Flex.
    fn fused_features(&self, frames: &Tensor<4>) -> Option<Tensor<2>> {
        let x = xlvin_kernels::conv::conv_stack_relu(&self.convs, frames, self.scale)?; // [b, c, side, side]
        xlvin_kernels::conv::linear_relu(&self.fc, &x.flatten(1, 3)) // [b, hidden]
    }
}

impl ActorCritic for NatureCnnActorCritic {
    /// `obs` `[b, frames * size * size]` -> logits `[b, actions]`, value `[b]`.
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        let [b, _] = obs.dims();
        let f = self.features(obs); // [b, hidden]
        let logits = self.actor.forward(f.clone()); // [b, actions]
        let value = self.critic.forward(f).reshape([b]); // [b]
        PolicyOutput { logits, value }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::TensorData;

    #[test]
    fn the_feature_map_of_84x84_frames_is_64_by_7_by_7() {
        let c = NatureCnnConfig::new(6);
        assert_eq!(c.feature_map(), Some((64, 7)));
        assert_eq!(c.obs_dim(), 28_224);
        assert_eq!(NatureCnnConfig::new(6).with_size(10).feature_map(), None);
    }

    #[test]
    fn forward_shapes_near_uniform_policy_and_the_features_a_hand_forward_gives() {
        let device = Device::flex();
        // 36x36 frames: 36 -> 8 -> 3 -> 1, the same layers on a small input.
        let cfg = NatureCnnConfig::new(3)
            .with_size(36)
            .with_hidden(16)
            .with_seed(4);
        assert_eq!(cfg.feature_map(), Some((64, 1)));
        let net = cfg.init(&device);
        let pixels: Vec<f32> = (0..2 * cfg.obs_dim())
            .map(|i| (i * 31 % 256) as f32)
            .collect();
        let obs =
            Tensor::<2>::from_data(TensorData::new(pixels.clone(), [2, cfg.obs_dim()]), &device);
        let out = net.forward(obs);
        assert_eq!(out.logits.dims(), [2, 3]);
        assert_eq!(out.value.dims(), [2]);
        let logits: Vec<f32> = out.logits.into_data().try_to_vec().unwrap();
        assert!(logits.iter().all(|l| l.abs() < 0.1), "{logits:?}");
        // The value by hand from the critic's weights and the features of pixels / 255.
        let scaled: Vec<f32> = pixels.iter().map(|p| p / 255.0).collect();
        let unscaled = NatureCnnConfig::new(3)
            .with_size(36)
            .with_hidden(16)
            .with_seed(4)
            .with_scale(1.0)
            .init(&device);
        let f: Vec<f32> = unscaled
            .features(Tensor::from_data(
                TensorData::new(scaled, [2, cfg.obs_dim()]),
                &device,
            ))
            .into_data()
            .try_to_vec()
            .unwrap();
        let w: Vec<f32> = net.critic.weight.val().into_data().try_to_vec().unwrap(); // [16, 1]
        let v: Vec<f32> = out.value.into_data().try_to_vec().unwrap();
        for s in 0..2 {
            let by_hand: f32 = (0..16).map(|j| f[s * 16 + j] * w[j]).sum();
            assert!((by_hand - v[s]).abs() < 1e-4, "{by_hand} vs {}", v[s]);
            assert!(f[s * 16..(s + 1) * 16].iter().all(|x| *x >= 0.0));
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_network_and_another_seed_another() {
        let device = Device::flex();
        let w = |seed| -> Vec<f32> {
            NatureCnnConfig::new(2)
                .with_size(36)
                .with_seed(seed)
                .init(&device)
                .convs[0]
                .weight
                .val()
                .into_data()
                .try_to_vec()
                .unwrap()
        };
        assert_eq!(w(1), w(1));
        assert_ne!(w(1), w(2));
    }
}
