//! Building each agent's policy and handing it to the generic run.
//!
//! The trainer is generic over the policy ([`crate::run::run_seed`] takes any
//! [`xlvin_ppo::ActorCritic`]); this module is the only place that knows the concrete
//! agents. Adding one (e.g. XLVIN-R from `xlvin-agent`) is one [`AgentKind`] variant and one
//! match arm in [`train_agent`] that parses the `[model]` table and builds the module.

use std::path::{Path, PathBuf};

use anyhow::Context;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};
use serde_json::json;
use xlvin_agent::{Variant, XlvinConfig};
use xlvin_executor::PretrainConfig;
use xlvin_graph::{CartPoleTree, GraphKind};
use xlvin_ppo::{Activation, MlpActorCriticConfig};

use crate::config::{AgentKind, ExperimentConfig};
use crate::eval::make_env;
use crate::run::{RunOptions, SeedSummary, run_seed};

/// Hidden-layer nonlinearity, as written in configs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ActivationName {
    /// `tanh`.
    Tanh,
    /// `relu`.
    Relu,
}

fn d_hidden() -> Vec<usize> {
    vec![64, 64]
}
fn d_act() -> ActivationName {
    ActivationName::Tanh
}

/// The `[model]` table of the `ppo` agent: separate actor and critic MLPs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MlpModelConfig {
    /// Hidden widths (CleanRL: 64, 64).
    #[serde(default = "d_hidden")]
    pub hidden: Vec<usize>,
    /// Nonlinearity (CleanRL: tanh).
    #[serde(default = "d_act")]
    pub activation: ActivationName,
}

impl MlpModelConfig {
    /// Parses the `[model]` table.
    pub fn from_table(table: &toml::Table) -> anyhow::Result<Self> {
        let cfg: Self = toml::Value::Table(table.clone())
            .try_into()
            .context("[model] of agent ppo")?;
        if cfg.hidden.is_empty() || cfg.hidden.contains(&0) {
            anyhow::bail!(
                "[model] hidden = {:?}: need at least one positive width",
                cfg.hidden
            );
        }
        Ok(cfg)
    }
}

fn d_latent() -> usize {
    50
}
fn d_depth() -> usize {
    2
}
fn d_gamma() -> f64 {
    0.9
}
fn d_transe() -> f64 {
    0.001
}

/// The `[model]` table of the `xlvin-r`, `xlvin-cp` and `ppo-latent` agents
/// (`xlvin_agent::XlvinConfig`; defaults from the method page, see `docs/agent.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XlvinModelConfig {
    /// Hidden width `H` of the encoder (`in -> 2H -> H -> latent`) and of the transition
    /// MLP. Default per environment: 64 CartPole, 32 Acrobot, 16 MountainCar, else 64.
    #[serde(default)]
    pub hidden: Option<usize>,
    /// Latent size `k` of the encoder (the executor's latent unless `adapter`).
    #[serde(default = "d_latent")]
    pub latent: usize,
    /// Executor depth `K` (tree levels `0..=K`).
    #[serde(default = "d_depth")]
    pub depth: usize,
    /// Executor steps over the tree (default `K`).
    #[serde(default)]
    pub executor_steps: Option<usize>,
    /// Discount written on the tree's edges.
    #[serde(default = "d_gamma")]
    pub gamma: f64,
    /// Train the pretrained processor too (default: frozen).
    #[serde(default)]
    pub fine_tune_executor: bool,
    /// Linear map between the encoder's and the executor's latents.
    #[serde(default)]
    pub adapter: bool,
    /// Coefficient `c_T` of the TransE auxiliary loss.
    #[serde(default = "d_transe")]
    pub transe_coef: f64,
    /// The pretrained executor: a `pretrain-executor` output directory. Default
    /// `<out>/executor-random` (XLVIN-R) or `<out>/executor-cartpole` (XLVIN-CP); when it
    /// holds no processor, the executor is pretrained there first.
    #[serde(default)]
    pub executor_dir: Option<PathBuf>,
    /// Pretraining config used when the executor is missing. Default
    /// `configs/executor-<graphs>.toml` if it exists, else the built-in defaults.
    #[serde(default)]
    pub executor_config: Option<PathBuf>,
    /// Random-policy episodes to pretrain the encoder and transition model on with the
    /// TransE loss before PPO (0: none). They count as environment data.
    #[serde(default)]
    pub transe_pretrain_episodes: usize,
    /// Epochs of that pretraining.
    #[serde(default = "d_transe_epochs")]
    pub transe_pretrain_epochs: usize,
}

fn d_transe_epochs() -> usize {
    20
}

impl XlvinModelConfig {
    /// Parses the `[model]` table of `agent`.
    pub fn from_table(table: &toml::Table, agent: AgentKind) -> anyhow::Result<Self> {
        let cfg: Self = toml::Value::Table(table.clone())
            .try_into()
            .with_context(|| format!("[model] of agent {agent}"))?;
        if cfg.hidden == Some(0) || cfg.latent == 0 {
            anyhow::bail!("[model] hidden and latent must be positive");
        }
        Ok(cfg)
    }

    /// The hidden width for `env_id`.
    pub fn hidden_for(&self, env_id: &str) -> usize {
        self.hidden.unwrap_or_else(|| {
            if env_id.starts_with("Acrobot") {
                32
            } else if env_id.starts_with("MountainCar") {
                16
            } else {
                64
            }
        })
    }
}

/// Where the executor of `variant` lives for runs under `out`, and the pretraining
/// config to create it with.
fn executor_location(
    m: &XlvinModelConfig,
    graphs: &str,
    out: &Path,
) -> anyhow::Result<(PathBuf, PretrainConfig, String)> {
    let dir = m
        .executor_dir
        .clone()
        .unwrap_or_else(|| out.join(format!("executor-{graphs}")));
    let default_file = PathBuf::from(format!("configs/executor-{graphs}.toml"));
    let (cfg, source) = match &m.executor_config {
        Some(p) => (PretrainConfig::from_toml_file(p)?, p.display().to_string()),
        None if default_file.exists() => (
            PretrainConfig::from_toml_file(&default_file)?,
            default_file.display().to_string(),
        ),
        None => {
            let mut cfg = PretrainConfig::default();
            if graphs == "cartpole" {
                cfg.graphs = GraphKind::Cartpole(CartPoleTree::default());
                cfg.batch_size = 16;
                cfg.eval.clear();
            }
            (cfg, "built-in defaults".to_string())
        }
    };
    Ok((dir, cfg, source))
}

/// The pretrained executor of `graphs` for runs under `out`: its directory, pretrained
/// there first (on the CPU) when it holds no processor.
pub fn ensure_executor(
    m: &XlvinModelConfig,
    graphs: &str,
    out: &Path,
    progress: bool,
) -> anyhow::Result<PathBuf> {
    let (dir, cfg, source) = executor_location(m, graphs, out)?;
    if xlvin_executor::io::has_processor(&dir) {
        return Ok(dir);
    }
    if m.executor_dir.is_some() && dir.exists() {
        anyhow::bail!(
            "{} holds no pretrained processor (processor/processor.bpk); run `cargo xtask pretrain-executor --graphs {graphs} --out {}` or remove the directory",
            dir.display(),
            dir.display()
        );
    }
    eprintln!(
        "no pretrained executor in {}: pretraining one on {graphs} graphs ({source})",
        dir.display()
    );
    let description = json!({
        "command": "train (executor missing)",
        "graphs": graphs,
        "backend": "cpu",
        "config_source": source,
    });
    let (_, metrics) = xlvin_executor::pretrain_to_dir(
        &cfg,
        description,
        &Device::flex(),
        &dir,
        &format!("executor pretraining on {graphs} graphs"),
        progress,
    )
    .with_context(|| format!("pretraining the executor into {}", dir.display()))?;
    if let Some(r) = metrics.eval.first() {
        eprintln!(
            "executor: {:.0} s, held-out one-step MSE {:.2e} ({:.0}x below trivial), greedy agreement {:.1}%",
            metrics.train_seconds,
            r.one_step_mse,
            r.improvement_over_trivial,
            100.0 * r.at_exact_steps.greedy_agreement
        );
    }
    Ok(dir)
}

/// Observation length and action count of an environment id.
pub fn env_dims(env_id: &str) -> anyhow::Result<(usize, usize)> {
    let env = make_env(env_id)?;
    let n = env.action_space().discrete_n().ok_or_else(|| {
        anyhow::anyhow!("{env_id} has a continuous action space; the agents need discrete actions")
    })?;
    Ok((env.observation_space().flat_dim(), n))
}

/// Builds the policy of `cfg.agent` for `seed` on the autodiff `device` and runs it in
/// `dir`.
pub fn train_agent(
    cfg: &ExperimentConfig,
    seed: u64,
    dir: &Path,
    device: &Device,
    opts: &RunOptions,
) -> anyhow::Result<SeedSummary> {
    let (obs_dim, num_actions) = env_dims(&cfg.env)?;
    match cfg.agent {
        AgentKind::Ppo => {
            let m = MlpModelConfig::from_table(&cfg.model)?;
            let activation = match m.activation {
                ActivationName::Tanh => Activation::Tanh,
                ActivationName::Relu => Activation::Relu,
            };
            let model = MlpActorCriticConfig::new(obs_dim, num_actions)
                .with_hidden(m.hidden.clone())
                .with_activation(activation)
                .with_seed(seed)
                .init(device);
            let info = json!({
                "agent": "ppo",
                "module": "xlvin_ppo::MlpActorCritic",
                "obs_dim": obs_dim,
                "num_actions": num_actions,
                "model": m,
            });
            run_seed(model, info, cfg, seed, dir, device, opts)
        }
        AgentKind::XlvinR | AgentKind::XlvinCp | AgentKind::PpoLatent => {
            let variant = match cfg.agent {
                AgentKind::XlvinR => Variant::XlvinR,
                AgentKind::XlvinCp => Variant::XlvinCp,
                _ => Variant::Ppo,
            };
            let m = XlvinModelConfig::from_table(&cfg.model, cfg.agent)?;
            let hidden = m.hidden_for(&cfg.env);
            let mut xc = XlvinConfig::classic_control(obs_dim, num_actions, hidden)
                .for_variant(variant)
                .with_depth(m.depth)
                .with_executor_steps(m.executor_steps)
                .with_gamma(m.gamma)
                .with_fine_tune_executor(m.fine_tune_executor)
                .with_adapter(m.adapter)
                .with_transe_coef(m.transe_coef)
                .with_seed(seed);
            xc.model =
                xlvin_transition::LatentModelConfig::mlp(obs_dim, num_actions, hidden, m.latent);
            let (mut policy, executor) = match variant.executor_graphs() {
                Some(graphs) => {
                    let exec_dir = ensure_executor(&m, graphs, &opts.out_dir, opts.progress)?;
                    let p = xc.init_pretrained(&exec_dir, device).with_context(|| {
                        format!("building {} around {}", cfg.agent, exec_dir.display())
                    })?;
                    (p, Some(exec_dir.display().to_string()))
                }
                None => (xc.init(device)?, None),
            };
            let mut pretrain_steps = 0usize;
            if m.transe_pretrain_episodes > 0 && !(opts.resume && dir.join("checkpoint").exists()) {
                let mut env = make_env(&cfg.env)?;
                let tc = xlvin_transition::PretrainConfig::new()
                    .with_episodes(m.transe_pretrain_episodes)
                    .with_epochs(m.transe_pretrain_epochs)
                    .with_seed(xlvin_ppo::train_env_seed(seed, 1 << 20))
                    .with_progress(opts.progress);
                let (latent, report) = xlvin_transition::pretrain_random_policy(
                    policy.model.clone(),
                    env.as_mut(),
                    &tc,
                    device,
                )
                .context("TransE pretraining")?;
                policy.model = latent;
                pretrain_steps = report.transitions;
            }
            let info = json!({
                "agent": cfg.agent.as_str(),
                "module": "xlvin_agent::XlvinPolicy",
                "obs_dim": obs_dim,
                "num_actions": num_actions,
                "model": m,
                "hidden": hidden,
                "executor_dir": executor,
                "transe_pretrain_env_steps": pretrain_steps,
            });
            run_seed(policy, info, cfg, seed, dir, device, opts)
        }
    }
}
