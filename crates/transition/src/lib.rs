//! Encoders and the TransE latent transition model of XLVIN.
//!
//! XLVIN plans in a learned latent space: an encoder `z: S -> R^k` embeds the state, and
//! a TransE-style transition model predicts the latent after an action as a translation,
//! `h' = h + T(h, a)`. The agent (crate `xlvin-agent`) expands a tree of imagined latents
//! with [`Transition::expand_all`] and runs the pretrained executor over it.
//!
//! # Contents
//! - [`encoder`]: [`MlpEncoder`] (`in -> 2H -> H -> k`, ReLU) for vector observations and
//!   [`CnnEncoder`] for flat `C x H x W` observations (presets: [`CnnEncoderConfig::maze`],
//!   three 3x3 convolutions; [`CnnEncoderConfig::atari`], the DQN network), unified by
//!   [`Encoder`] / [`EncoderConfig`].
//! - [`transition`]: [`Transition`], `T` = `Linear -> ReLU -> Linear -> LayerNorm -> ReLU ->
//!   Linear(k)` on `[h ; onehot(a)]`, with a batched [`Transition::expand_all`]
//!   (`[n, k] -> [n, |A|, k]`).
//! - [`loss`]: the TransE loss with hinge negatives, `d(z(s) + T(z(s), a), z(s')) +
//!   max(0, xi - d(z(s~), z(s')))`, `d(x, y) = ||x - y||^2 / (2 sigma^2)`, xi = 1,
//!   sigma = 0.5; negatives are other rows of the batch ([`Negatives`]).
//! - [`model`]: [`LatentModel`], encoder + transition with the loss, save/load (burnpack).
//! - [`pretrain`](mod@pretrain): random-policy data collection from any [`xlvin_envs::Env`] and Adam
//!   pretraining; the report gives the number of environment transitions used.
//! - [`shared`]: the authors' shared pretraining, one model per environment for all seeds
//!   ([`pretrain_shared`]: random-policy episodes without their episode-ending steps,
//!   batch 128, Adam 1e-3; [`default_pretrain_episodes`]).
//! - [`vae`]: the pixel-reconstruction alternative (World Models' VAE, the XLVIN paper's
//!   appendix G): [`Vae`], a Gaussian-latent autoencoder on the Atari encoder's trunk with
//!   a mirrored transposed-convolution decoder and the `beta`-weighted ELBO, and
//!   [`VaeWorldModel`], the VAE with a transition model on its mean latents.
//! - [`init`]: seeded weight initialisation, independent of burn's process-global generator.
//!
//! # Design choices
//! - Models hold no backend type: they run on whatever [`Device`](burn::prelude::Device)
//!   they were built on (Flex, NdArray, wgpu), with or without autodiff.
//! - Every constructor is deterministic given its config's `seed` (see [`init`]; the seeds
//!   of sub-modules are derived in the `xlvin-seeds` crate, [`xlvin_seeds::derive()`]), so
//!   tests and experiments reproduce regardless of thread scheduling.
//! - Errors caused by another error ([`TransitionError::Env`], [`TransitionError::Record`])
//!   keep it as their `source` instead of repeating it in their message.
//! - Forward passes are batched tensor programs; `expand_all` shares the state half of the
//!   first layer across actions instead of materialising `[n*|A|, k+|A|]` inputs. On Flex
//!   it is one fused operation with a hand-written backward (`fused`'s module docs), the
//!   planner's cost at depth 3-4; other backends compose burn ops.
//! - Forward passes panic on mis-shaped tensors (a programming error, as in burn itself);
//!   the fallible entry points (data collection, pretraining, loading) return
//!   [`TransitionError`].
//!
//! # Example
//! ```
//! use burn::tensor::{Device, Tensor};
//! use xlvin_transition::LatentModelConfig;
//!
//! // CartPole-sized: 4 inputs, 2 actions, hidden width 64, latent k = 50.
//! let device = Device::flex();
//! let model = LatentModelConfig::mlp(4, 2, 64, 50).with_seed(0).init(&device);
//! let h = model.encode(Tensor::zeros([3, 4], &device)); // [3, 50]
//! let next = model.transition.expand_all(h); // [3, 2, 50]: h + T(h, a) for each action
//! assert_eq!(next.dims(), [3, 2, 50]);
//! ```
#![deny(missing_docs)]

pub mod encoder;
mod error;
mod fused;
pub mod init;
pub mod loss;
pub mod model;
pub mod pretrain;
mod record;
pub mod shared;
pub mod transition;
pub mod vae;

pub use encoder::{
    CnnEncoder, CnnEncoderConfig, CnnReadout, ConvLayerConfig, Encoder, EncoderConfig, MlpEncoder,
    MlpEncoderConfig,
};
pub use error::TransitionError;
pub use loss::{Negatives, TransELossConfig};
pub use model::{LatentModel, LatentModelConfig};
pub use pretrain::{
    PretrainConfig, PretrainReport, Transitions, collect_random_transitions, pretrain,
    pretrain_random_policy,
};
pub use shared::{
    SharedPretrainConfig, SharedPretrainReport, collect_random_transitions_skipping_done,
    default_pretrain_episodes, pretrain_shared,
};
pub use transition::{EXPAND_CHUNK_ROWS, Transition, TransitionConfig};
pub use vae::{
    Reconstruction, Vae, VaeConfig, VaeDecoder, VaeLoss, VaeWorldModel, VaeWorldModelConfig,
};
