//! A shared transition model end to end: pretrained once into a directory, then named by
//! every seed of a tiny `ppo-latent` experiment through `[model] transition_weights`.

use std::path::PathBuf;

use burn::tensor::Device;
use serde_json::Value;
use xlvin_trainer::transition::{
    SUMMARY_FILE, TransitionPretrainOptions, pretrain_transition_to_dir,
};
use xlvin_trainer::{ExperimentConfig, RunOptions, run_experiment};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "xlvin-trainer-transition-{name}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn config(weights: &str, extra: &str) -> String {
    format!(
        r#"
agent = "ppo-latent"
env = "CartPole-v0"
seeds = [0, 1]
[model]
hidden = 8
latent = 6
transition_weights = {weights:?}
{extra}
[ppo]
num_minibatches = 2
update_epochs = 1
[ppo.regime]
kind = "episodes"
num_envs = 2
rollouts = 1
episodes_per_rollout = 2
ppo_updates = 1
[eval]
episodes = 2
lanes = 2
"#
    )
}

#[test]
fn every_seed_loads_the_same_pretrained_directory_and_records_its_env_steps() {
    let out = tmp("shared");
    let weights = out.join("transition-cartpole-v0");
    let opts = TransitionPretrainOptions {
        episodes: Some(5),
        hidden: Some(8),
        latent: Some(6),
        progress: false,
        ..TransitionPretrainOptions::default()
    };
    let (_, summary) =
        pretrain_transition_to_dir("CartPole-v0", &opts, &weights, &Device::flex()).unwrap();
    let before = std::fs::read_to_string(weights.join(SUMMARY_FILE)).unwrap();

    let cfg =
        ExperimentConfig::from_toml_str(&config(&weights.display().to_string(), ""), &[]).unwrap();
    let run_opts = RunOptions {
        out_dir: out.clone(),
        progress: false,
        ..RunOptions::default()
    };
    let done = run_experiment(&cfg, &run_opts).unwrap();
    assert!(done.runs.iter().all(|r| r.finished));
    for seed in [0, 1] {
        let path = out.join(format!("ppo-latent-cartpole-v0/seed-{seed}/model.json"));
        let info: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        assert_eq!(
            info["transition_pretrain_env_steps"],
            summary.report.env_steps as u64
        );
        assert_eq!(info["transition_weights"], weights.display().to_string());
        assert_eq!(
            info["transe_pretrain_env_steps"], 0,
            "no per-seed pretraining"
        );
    }
    assert_eq!(
        std::fs::read_to_string(weights.join(SUMMARY_FILE)).unwrap(),
        before,
        "the finished directory is reused, not pretrained again"
    );

    // Mismatched shapes are refused with the field named.
    let wide = ExperimentConfig::from_toml_str(
        &config(&weights.display().to_string(), "").replace("hidden = 8", "hidden = 12"),
        &[],
    )
    .unwrap();
    let err = format!(
        "{:#}",
        run_experiment(
            &wide,
            &RunOptions {
                overwrite: true,
                ..run_opts.clone()
            }
        )
        .unwrap_err()
    );
    assert!(
        err.contains("pretrained with hidden = 8, the agent has hidden = 12"),
        "{err}"
    );
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn transition_weights_and_per_seed_pretraining_together_are_refused() {
    let cfg =
        ExperimentConfig::from_toml_str(&config("runs/none", "transe_pretrain_episodes = 3"), &[]);
    let out = tmp("both");
    let err = match cfg {
        Err(e) => e.to_string(),
        Ok(cfg) => format!(
            "{:#}",
            run_experiment(
                &cfg,
                &RunOptions {
                    out_dir: out.clone(),
                    progress: false,
                    ..RunOptions::default()
                }
            )
            .unwrap_err()
        ),
    };
    assert!(
        err.contains("transition_weights") && err.contains("transe_pretrain_episodes"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&out);
}
