//! ATreeC (`xlvin-atreec`, Farquhar et al. 2018) as a trainer agent, the paper's
//! model-based baseline.
//!
//! Its `[model]` table holds the settings of [`AtreecConfig`] (`depth`, `gamma`, `lambda`,
//! `backup`, `temperature`, `transition`, `reward_hidden`, `reward_coef`, `critic_input`),
//! each defaulting to the crate's `xlvin_atreec::defaults`; the encoder, the action count
//! and the seed come from the environment (XLVIN's encoder there:
//! [`AtreecConfig::for_env`]) and the run seed, so the table may not set them.

use anyhow::Context;
use xlvin_atreec::AtreecConfig;

use crate::config::ExperimentConfig;
use crate::envs::EnvSource;
use crate::model_table::read_over;

/// The keys of [`AtreecConfig`] that the trainer fills in.
const FILLED: [&str; 3] = ["encoder", "actions", "seed"];

/// The ATreeC config of `cfg` on `env` for `seed`: the environment's default with the
/// `[model]` table's settings over it ([`crate::model_table`]).
pub fn config(
    cfg: &ExperimentConfig,
    env: &EnvSource,
    seed: u64,
    obs_dim: usize,
    num_actions: usize,
) -> anyhow::Result<AtreecConfig> {
    let context = format!("[model] of agent {}", cfg.agent);
    let base = AtreecConfig::for_env(env.id(), obs_dim, num_actions, seed)
        .with_context(|| context.clone())?;
    let config: AtreecConfig = read_over(
        &cfg.model,
        &base,
        &FILLED,
        "the environment and the run seed",
        &context,
    )?;
    config.validate().with_context(|| context.clone())?;
    Ok(config)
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
