//! [`LatentModel`]: an encoder and a TransE transition trained together.

use std::path::Path;

use burn::prelude::*;
use xlvin_seeds::{component, derive};

use crate::encoder::{Encoder, EncoderConfig};
use crate::error::TransitionError;
use crate::loss::{Negatives, TransELossConfig};
use crate::transition::{Transition, TransitionConfig};

/// Configuration of a [`LatentModel`].
#[derive(Config, Debug)]
pub struct LatentModelConfig {
    /// The encoder `z`.
    pub encoder: EncoderConfig,
    /// Number of discrete actions `|A|`.
    pub actions: usize,
    /// Hidden width of the transition MLP.
    pub transition_hidden: usize,
    /// The TransE loss.
    #[config(default = "TransELossConfig::new()")]
    pub loss: TransELossConfig,
    /// Seed of the initial weights (the encoder and the transition get derived seeds).
    #[config(default = 0)]
    pub seed: u64,
}

impl LatentModelConfig {
    /// A vector-observation model: MLP encoder `obs_dim -> 2H -> H -> latent` and a
    /// transition of hidden width `H` (the paper's classic-control setting uses the same
    /// `H` for both).
    pub fn mlp(obs_dim: usize, actions: usize, hidden: usize, latent: usize) -> Self {
        let encoder = crate::encoder::MlpEncoderConfig::new(obs_dim, hidden).with_latent(latent);
        Self::new(EncoderConfig::Mlp(encoder), actions, hidden)
    }

    /// Builds the model on `device`.
    pub fn init(&self, device: &Device) -> LatentModel {
        let encoder = self
            .encoder
            .clone()
            .with_seed(derive(self.seed, component::ENCODER))
            .init(device);
        let transition =
            TransitionConfig::new(self.encoder.latent(), self.actions, self.transition_hidden)
                .with_seed(derive(self.seed, component::TRANSITION))
                .init(device);
        LatentModel {
            encoder,
            transition,
            hinge: self.loss.hinge,
            sigma: self.loss.sigma,
        }
    }
}

/// An encoder `z` and a TransE transition `T` over its latents.
#[derive(Module, Debug)]
pub struct LatentModel {
    /// The encoder `z`.
    pub encoder: Encoder,
    /// The transition model `T`.
    pub transition: Transition,
    hinge: f64,
    sigma: f64,
}

impl LatentModel {
    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        self.encoder.latent()
    }

    /// Number of actions.
    pub fn actions(&self) -> usize {
        self.transition.actions()
    }

    /// Flat observation dimension.
    pub fn input_dim(&self) -> usize {
        self.encoder.input_dim()
    }

    /// The loss hyper-parameters the model was built with.
    pub fn loss_config(&self) -> TransELossConfig {
        TransELossConfig::new()
            .with_hinge(self.hinge)
            .with_sigma(self.sigma)
    }

    /// Encodes observations: `[b, input]` -> `[b, k]`.
    pub fn encode(&self, obs: Tensor<2>) -> Tensor<2> {
        self.encoder.forward(obs)
    }

    /// The TransE loss of a batch of transitions (batch mean).
    ///
    /// `obs`, `next_obs`: `[b, input]`, `actions`: `[b]` -> `[1]`. The negatives are the
    /// encodings of other observations of `obs`, paired by `negatives`.
    pub fn transe_loss(
        &self,
        obs: Tensor<2>,
        actions: Tensor<1, Int>,
        next_obs: Tensor<2>,
        negatives: Negatives,
    ) -> Tensor<1> {
        let (z_s, z_next) = self.encode_pair(obs, next_obs);
        self.transe_loss_latent(z_s, actions, z_next, negatives)
    }

    /// `s` and `s'` encoded in one encoder pass: `[b, input]` twice -> `[b, k]` twice.
    pub fn encode_pair(&self, obs: Tensor<2>, next_obs: Tensor<2>) -> (Tensor<2>, Tensor<2>) {
        let [b, _] = obs.dims();
        let z = self.encode(Tensor::cat(vec![obs, next_obs], 0)); // [2b, k]
        let [_, k] = z.dims();
        (z.clone().slice([0..b, 0..k]), z.slice([b..2 * b, 0..k]))
    }

    /// The TransE loss from already encoded states `z_s`, `z_next`: `[b, k]` -> `[1]`.
    pub fn transe_loss_latent(
        &self,
        z_s: Tensor<2>,
        actions: Tensor<1, Int>,
        z_next: Tensor<2>,
        negatives: Negatives,
    ) -> Tensor<1> {
        let predicted = self.transition.forward(z_s.clone(), actions);
        let negative = negatives.select(z_s);
        self.loss_config().loss(predicted, z_next, negative)
    }

    /// Saves the weights to a burnpack file.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), TransitionError> {
        crate::record::save(self, path.as_ref())
    }

    /// Loads weights saved by [`LatentModel::save`] into a model built from `config`.
    pub fn load(
        config: &LatentModelConfig,
        path: impl AsRef<Path>,
        device: &Device,
    ) -> Result<Self, TransitionError> {
        crate::record::load_into(|| Ok(config.init(device)), path.as_ref())
    }
}
