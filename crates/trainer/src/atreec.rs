//! ATreeC (`xlvin-atreec`, Farquhar et al. 2018) as a trainer agent, the paper's
//! model-based baseline.
//!
//! Its `[model]` table holds the settings of [`AtreecConfig`] (`depth`, `gamma`, `lambda`,
//! `backup`, `temperature`, `transition`, `reward_hidden`, `reward_coef`, `critic_input`),
//! each defaulting to the crate's `xlvin_atreec::defaults`; the encoder, the action count
//! and the seed come from the environment (XLVIN's encoder there:
//! [`AtreecConfig::for_env`]) and the run seed, so the table may not set them.

use anyhow::Context;
use burn::tensor::Device;
use xlvin_atreec::AtreecConfig;

use crate::agent::PolicyUse;
use crate::config::ExperimentConfig;
use crate::envs::EnvSource;

/// The keys of [`AtreecConfig`] that the trainer fills in.
const FILLED: [&str; 3] = ["encoder", "actions", "seed"];

/// The ATreeC config of `cfg` on `env` for `seed`: the environment's default with the
/// `[model]` table's settings over it.
fn config(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
) -> anyhow::Result<AtreecConfig> {
    let context = || format!("[model] of agent {}", cfg.agent);
    let base = AtreecConfig::for_env(env.id(), obs_dim, num_actions, seed).with_context(context)?;
    let mut value = serde_json::to_value(&base).context("serialising the ATreeC config")?;
    let fields = value
        .as_object_mut()
        .context("an ATreeC config serialises to an object")?;
    for (key, v) in &cfg.model {
        if FILLED.contains(&key.as_str()) {
            anyhow::bail!(
                "{}: `{key}` comes from the environment and the run seed; remove it",
                context()
            );
        }
        if !fields.contains_key(key) {
            let known: Vec<&str> = fields
                .keys()
                .map(String::as_str)
                .filter(|k| !FILLED.contains(k))
                .collect();
            anyhow::bail!(
                "{}: unknown key `{key}` (known: {})",
                context(),
                known.join(", ")
            );
        }
        fields.insert(key.clone(), serde_json::to_value(v)?);
    }
    let config: AtreecConfig = serde_json::from_value(value).with_context(context)?;
    config.validate().with_context(context)?;
    Ok(config)
}

/// Checks the `[model]` table of `atreec` before any run directory is written.
pub fn check(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
) -> anyhow::Result<()> {
    config(cfg, env, seed, obs_dim, num_actions).map(|_| ())
}

/// Builds the ATreeC agent of `cfg` for `seed` on `device` and hands it to `use_`.
pub fn build<U: PolicyUse>(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
    device: &Device,
    use_: U,
) -> anyhow::Result<U::Output> {
    let config = config(cfg, env, seed, obs_dim, num_actions)?;
    let model = config
        .init(device)
        .with_context(|| format!("building {}", cfg.agent))?;
    let info = crate::agent::model_info(cfg, "xlvin_atreec::Atreec", obs_dim, num_actions, &config);
    use_.apply(model, info)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ConfigDir;
    use xlvin_atreec::{Backup, defaults};

    fn parsed(model: &str) -> anyhow::Result<AtreecConfig> {
        let cfg = ExperimentConfig::from_toml_str(
            &format!("agent = \"atreec\"\nenv = \"Acrobot-v1\"\n[model]\n{model}"),
            &[],
        )?;
        let env = EnvSource::new(&cfg, &ConfigDir::workspace())?;
        config(&cfg, &env, 7, 6, 3)
    }

    #[test]
    fn an_empty_model_table_gives_the_crates_defaults_on_xlvins_encoder() {
        let c = parsed("").unwrap();
        let expected = AtreecConfig::for_env("Acrobot-v1", 6, 3, 7).unwrap();
        assert_eq!(
            serde_json::to_value(&c).unwrap(),
            serde_json::to_value(&expected).unwrap()
        );
        assert_eq!(c.depth, defaults::DEPTH);
        assert_eq!(c.seed, 7);
    }

    #[test]
    fn model_keys_override_the_defaults_one_by_one() {
        let c = parsed("depth = 3\nbackup = \"max\"\nlambda = 0.5").unwrap();
        assert_eq!((c.depth, c.backup, c.lambda), (3, Backup::Max, 0.5));
        assert_eq!(c.gamma, defaults::GAMMA);
    }

    #[test]
    fn keys_the_trainer_fills_and_unknown_keys_are_refused_by_name() {
        let e = format!("{:#}", parsed("actions = 4").unwrap_err());
        assert_eq!(
            e,
            "[model] of agent atreec: `actions` comes from the environment and the run seed; remove it"
        );
        let e = format!("{:#}", parsed("depht = 2").unwrap_err());
        assert!(
            e.starts_with("[model] of agent atreec: unknown key `depht` (known: "),
            "{e}"
        );
        assert!(e.contains("depth") && !e.contains("encoder"), "{e}");
        let e = format!("{:#}", parsed("depth = 0").unwrap_err());
        assert!(e.contains("depth"), "{e}");
    }
}
