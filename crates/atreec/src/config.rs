//! [`AtreecConfig`], its options ([`Backup`], [`TransitionForm`], [`CriticInput`]) and the
//! one home of their defaults ([`defaults`]).

use burn::config::Config;
use burn::module::Param;
use burn::nn::{Linear, LinearConfig};
use burn::prelude::*;
use rand::SeedableRng;
use rand::rngs::StdRng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};
use xlvin_envs::EnvFamily;
use xlvin_seeds::{component, derive};
use xlvin_transition::init::seeded;
use xlvin_transition::{CnnEncoderConfig, EncoderConfig, MlpEncoderConfig};

use crate::error::AtreecError;
use crate::model::{Atreec, RewardHead, TreeTransition};

/// Largest tree depth accepted (a tree has `|A|^d` leaves per state).
pub const MAX_DEPTH: usize = 8;

/// The defaults of [`AtreecConfig`], each with its source. "Code" is the authors'
/// oxwhirl/treeqn (`conf/default.yaml`, `treeqn/models/models.py`,
/// `treeqn/models/transitions.py`); "paper" is Farquhar et al., ICLR 2018.
pub mod defaults {
    use super::{Backup, CriticInput, TransitionForm};

    /// Tree depth `d` (code: `tree_depth: 2`; the paper's Atari runs use depths 1 and 2,
    /// 2 usually best).
    pub const DEPTH: usize = 2;
    /// Discount `gamma` of the tree backup (code: `gamma: 0.99`, also the RL discount).
    pub const GAMMA: f64 = 0.99;
    /// `lambda` of the backup's value mixing (code: `td_lambda: 0.8`; paper: lambda = 0.8).
    pub const LAMBDA: f64 = 0.8;
    /// The backup's aggregation over actions (code: `value_aggregation: softmax`, the
    /// paper's softmax-weighted "soft" backup `b(x) = sum_i x_i softmax(x)_i`).
    pub const BACKUP: Backup = Backup::Softmax;
    /// Temperature `tau` of the policy `softmax(Q / tau)` (code: `F.softmax(Q, dim=-1)`,
    /// i.e. `tau = 1`; the paper writes a temperature without a value of its own).
    pub const TEMPERATURE: f64 = 1.0;
    /// The transition's equations (the paper's; `authors-code` is the code's
    /// `two_layer` transition).
    pub const TRANSITION: TransitionForm = TransitionForm::Paper;
    /// Hidden width of the reward MLP (code: `MLPRewardFn`, `nn.Linear(embed_dim, 64)`).
    pub const REWARD_HIDDEN: usize = 64;
    /// Coefficient of the reward-grounding loss (code: `rew_loss_coef: 1.0`).
    pub const REWARD_COEF: f64 = 1.0;
    /// What the critic reads (code: `ac_value_fn(st)` on the unit-length embedding).
    pub const CRITIC_INPUT: CriticInput = CriticInput::Unit;
}

/// The aggregation `b` over a node's actions in the backup
/// `V_lambda(z_l) = (1 - lambda) V(z_l) + lambda b(Q_l(z_l, .))`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Backup {
    /// `max_a Q(z, a)`: the hard maximum of the paper's equations (code: `max`).
    Max,
    /// `sum_a Q(z, a) softmax(Q(z, .))_a`, the softmax-weighted mean at temperature 1
    /// (code: `softmax`, its default).
    #[default]
    Softmax,
    /// `log sum_a exp Q(z, a)` (code: `logsumexp`).
    Logsumexp,
}

/// Which equations the latent transition follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TransitionForm {
    /// The paper's: `z_env = z + tanh(W_env z + b_env)`,
    /// `z_a = z_env + tanh(W_a z_env + b_a)`, then `z_a / ||z_a||`.
    #[default]
    Paper,
    /// The authors' `two_layer` transition (`tree_transitioning`): the action layer reads
    /// `z`, not `z_env`, and has no bias: `z_a = z + tanh(W_env z + b_env) + tanh(W_a z)`,
    /// then `z_a / ||z_a||`.
    AuthorsCode,
}

/// What the critic (PPO's value head) reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CriticInput {
    /// The unit-length embedding `z_0` the tree starts from (code: `ac_value_fn(st)`).
    #[default]
    Unit,
    /// The encoder's output before normalisation: a linear critic on a unit vector can only
    /// reach `|V| <= ||w||`, which returns of order 100 (CartPole, `gamma` = 0.99) take
    /// thousands of Adam steps to grow into.
    Raw,
}

/// Configuration of an [`Atreec`] model (see the crate docs for the equations).
#[derive(Config, Debug)]
pub struct AtreecConfig {
    /// The encoder `z: S -> R^k` (XLVIN's: [`AtreecConfig::classic_control`],
    /// [`AtreecConfig::maze`]).
    pub encoder: EncoderConfig,
    /// Number of discrete actions `|A|` (the tree's arity).
    pub actions: usize,
    /// Tree depth `d` (levels `0..=d`; default [`defaults::DEPTH`]).
    #[config(default = "defaults::DEPTH")]
    pub depth: usize,
    /// Discount `gamma` of the backup (default [`defaults::GAMMA`]).
    #[config(default = "defaults::GAMMA")]
    pub gamma: f64,
    /// `lambda` of the backup (default [`defaults::LAMBDA`]); 0 uses the children's values
    /// alone, 1 only the leaves' values.
    #[config(default = "defaults::LAMBDA")]
    pub lambda: f64,
    /// Aggregation over actions inside the backup (default [`defaults::BACKUP`]).
    #[config(default = "defaults::BACKUP")]
    pub backup: Backup,
    /// Temperature `tau` of the policy `softmax(Q_root / tau)` (default
    /// [`defaults::TEMPERATURE`]).
    #[config(default = "defaults::TEMPERATURE")]
    pub temperature: f64,
    /// The transition's equations (default [`defaults::TRANSITION`]).
    #[config(default = "defaults::TRANSITION")]
    pub transition: TransitionForm,
    /// Hidden width of the reward MLP (default [`defaults::REWARD_HIDDEN`]).
    #[config(default = "defaults::REWARD_HIDDEN")]
    pub reward_hidden: usize,
    /// Coefficient of the reward-grounding loss (default [`defaults::REWARD_COEF`]; 0
    /// disables it).
    #[config(default = "defaults::REWARD_COEF")]
    pub reward_coef: f64,
    /// What the critic reads (default [`defaults::CRITIC_INPUT`]).
    #[config(default = "defaults::CRITIC_INPUT")]
    pub critic_input: CriticInput,
    /// Seed of all initial weights.
    #[config(default = 0)]
    pub seed: u64,
}

impl AtreecConfig {
    /// A vector-observation model with XLVIN's MLP encoder `obs_dim -> 2H -> H -> k`
    /// (`hidden` = `H`; [`xlvin_agent::hidden_for`] gives XLVIN's per environment) and the
    /// latent `k` of XLVIN ([`xlvin_agent::spec::defaults::LATENT`]).
    pub fn classic_control(obs_dim: usize, actions: usize, hidden: usize) -> Self {
        let encoder =
            MlpEncoderConfig::new(obs_dim, hidden).with_latent(xlvin_agent::spec::defaults::LATENT);
        Self::new(EncoderConfig::Mlp(encoder), actions)
    }

    /// An `n x n` maze model (observation `3 x n x n`) with XLVIN's maze CNN encoder
    /// ([`CnnEncoderConfig::maze`], latent [`xlvin_agent::spec::defaults::LATENT`]).
    pub fn maze(n: usize, actions: usize) -> Self {
        let encoder = CnnEncoderConfig::maze(n, xlvin_agent::spec::defaults::LATENT);
        Self::new(EncoderConfig::Cnn(encoder), actions)
    }

    /// An Atari model (observation 4 stacked 84x84 frames) with XLVIN's Nature-DQN encoder
    /// ([`CnnEncoderConfig::atari`], latent [`xlvin_agent::spec::defaults::LATENT`]).
    pub fn atari(actions: usize) -> Self {
        let encoder = CnnEncoderConfig::atari(xlvin_agent::spec::defaults::LATENT);
        Self::new(EncoderConfig::Cnn(encoder), actions)
    }

    /// The model for environment `env_id` with flat observations of length `obs_dim` and
    /// `actions` actions, seeded `seed`, with the encoder [`xlvin_agent::AgentSpec`] gives
    /// XLVIN there by default: the maze CNN on `Maze{n}x{n}-v0` (`obs_dim = 3 n^2`), the
    /// Nature-DQN encoder on an Atari game ([`xlvin_envs::EnvFamily::Atari`]), else the MLP of
    /// width [`xlvin_agent::hidden_for`]`(env_id)`.
    pub fn for_env(
        env_id: &str,
        obs_dim: usize,
        actions: usize,
        seed: u64,
    ) -> Result<Self, AtreecError> {
        let config = if EnvFamily::of(env_id).is_maze() {
            let n = (1..=obs_dim)
                .find(|n| 3 * n * n >= obs_dim)
                .filter(|n| 3 * n * n == obs_dim)
                .ok_or_else(|| {
                    AtreecError::Config(format!(
                        "{env_id}: a maze observation has length 3 n^2, got {obs_dim}"
                    ))
                })?;
            Self::maze(n, actions)
        } else if EnvFamily::of(env_id).is_atari() {
            if obs_dim != xlvin_envs::ATARI_OBS_LEN {
                return Err(AtreecError::Config(format!(
                    "{env_id}: an Atari observation is 4 x 84 x 84 = {} values, got {obs_dim}",
                    xlvin_envs::ATARI_OBS_LEN
                )));
            }
            Self::atari(actions)
        } else {
            Self::classic_control(obs_dim, actions, xlvin_agent::hidden_for(env_id))
        };
        let config = config.with_seed(seed);
        config.validate()?;
        Ok(config)
    }

    /// Nodes per tree, `sum_{l=0..=d} |A|^l`.
    pub fn tree_nodes(&self) -> usize {
        (0..=self.depth).map(|l| self.actions.pow(l as u32)).sum()
    }

    /// Checks every setting; the message names the first bad one.
    pub fn validate(&self) -> Result<(), AtreecError> {
        let bad = |what: String| Err(AtreecError::Config(what));
        if self.actions == 0 {
            return bad("atreec.actions = 0 must be at least 1".into());
        }
        if self.depth == 0 || self.depth > MAX_DEPTH {
            return bad(format!(
                "atreec.depth = {} must be in 1..={MAX_DEPTH}",
                self.depth
            ));
        }
        if self
            .actions
            .checked_pow(self.depth as u32)
            .is_none_or(|leaves| leaves > 1 << 24)
        {
            return bad(format!(
                "atreec: {} actions at depth {} give more than 2^24 leaves per state",
                self.actions, self.depth
            ));
        }
        for (name, value) in [("gamma", self.gamma), ("lambda", self.lambda)] {
            if !(value.is_finite() && (0.0..=1.0).contains(&value)) {
                return bad(format!("atreec.{name} = {value} must be in [0, 1]"));
            }
        }
        if !(self.temperature.is_finite() && self.temperature > 0.0) {
            return bad(format!(
                "atreec.temperature = {} must be positive",
                self.temperature
            ));
        }
        if !(self.reward_coef.is_finite() && self.reward_coef >= 0.0) {
            return bad(format!(
                "atreec.reward_coef = {} must be >= 0",
                self.reward_coef
            ));
        }
        if self.reward_hidden == 0 {
            return bad("atreec.reward_hidden = 0 must be at least 1".into());
        }
        if self.encoder.latent() == 0 || self.encoder.input_dim() == 0 {
            return bad(format!(
                "atreec.encoder: input {} and latent {} must be positive",
                self.encoder.input_dim(),
                self.encoder.latent()
            ));
        }
        if let EncoderConfig::Cnn(cnn) = &self.encoder
            && cnn.readout_features().is_none()
        {
            return bad(format!(
                "atreec.encoder: the CNN layers or read-out do not fit a {}x{}x{} input",
                cnn.in_channels, cnn.height, cnn.width
            ));
        }
        Ok(())
    }

    /// Builds the model on `device` (an autodiff device to train it).
    ///
    /// Initialisation (each part from its own seeded stream, `derive(seed, ATREEC_*)` of
    /// [`xlvin_seeds::component`], so a seed gives the same weights on every backend):
    /// - the encoder: XLVIN's ([`xlvin_transition::init::seeded`], PyTorch's default
    ///   `U(-1/sqrt(fan_in), 1/sqrt(fan_in))`);
    /// - `W_env`, `b_env`: PyTorch's `nn.Linear` default (the code's `transition_fun1`);
    /// - `W_a`: Xavier normal of the code's `[k, k, |A|]` tensor, `std = sqrt(2 / (fan_in +
    ///   fan_out)) = 1 / sqrt(k |A|)` (`nn.init.xavier_normal`); `b_a` (paper form) zero;
    /// - reward MLP: orthogonal, gains `sqrt(2)` and 0.01, zero biases (the code's
    ///   `nn_init`); value head: orthogonal gain 0.01; critic: orthogonal gain 1, zero biases.
    pub fn init(&self, device: &Device) -> Result<Atreec, AtreecError> {
        self.validate()?;
        let (k, a, h) = (self.encoder.latent(), self.actions, self.reward_hidden);
        let encoder = self
            .encoder
            .clone()
            .with_seed(derive(self.seed, component::ATREEC_ENCODER))
            .init(device);

        let transition_seed = derive(self.seed, component::ATREEC_TRANSITION);
        let env = seeded(LinearConfig::new(k, k).init(device), transition_seed);
        let std = 1.0 / ((k * a) as f64).sqrt();
        let normal = Normal::new(0.0, std).expect("a positive standard deviation");
        let mut rng = StdRng::seed_from_u64(derive(transition_seed, 1));
        let w: Vec<f32> = (0..k * a * k)
            .map(|_| normal.sample(&mut rng) as f32)
            .collect();
        let action = Linear {
            weight: Param::from_tensor(Tensor::from_data(TensorData::new(w, [k, a * k]), device)),
            bias: (self.transition == TransitionForm::Paper)
                .then(|| Param::from_tensor(Tensor::zeros([a * k], device))),
        };
        let transition = TreeTransition::new(env, action, a, self.transition);

        let mut rng = StdRng::seed_from_u64(derive(self.seed, component::ATREEC_REWARD));
        let ortho = xlvin_ppo::init::orthogonal_linear;
        let reward = RewardHead::new(
            ortho(k, h, 2f64.sqrt(), 0.0, &mut rng, device),
            ortho(h, a, 0.01, 0.0, &mut rng, device),
        );
        let mut rng = StdRng::seed_from_u64(derive(self.seed, component::ATREEC_HEADS));
        let value = ortho(k, 1, 0.01, 0.0, &mut rng, device);
        let critic = ortho(k, 1, 1.0, 0.0, &mut rng, device);
        Ok(Atreec::from_parts(
            encoder, transition, reward, value, critic, self,
        ))
    }
}
