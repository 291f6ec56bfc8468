//! A tiny experiment end to end: run directory contents, interruption and `--resume`,
//! refusal to clobber, and the aggregate over seeds.

use std::path::{Path, PathBuf};

use serde_json::Value;
use xlvin_trainer::experiment::markdown_table;
use xlvin_trainer::{ExperimentConfig, RunOptions, TrainerError, run_experiment};

const TINY: &str = r#"
agent = "ppo"
env = "CartPole-v0"
seeds = [0, 1]
[model]
hidden = [16]
[ppo]
learning_rate = 7e-4
num_minibatches = 2
update_epochs = 2
[ppo.regime]
kind = "episodes"
num_envs = 2
rollouts = 3
episodes_per_rollout = 3
ppo_updates = 2
[eval]
episodes = 6
lanes = 3
[run]
checkpoint_every = 1
"#;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("xlvin-trainer-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn lines(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn opts(out: &Path) -> RunOptions {
    RunOptions {
        out_dir: out.to_path_buf(),
        progress: false,
        ..RunOptions::default()
    }
}

#[test]
fn a_run_writes_its_directory_and_resumes_after_interruption() {
    let out = tmp("resume");
    let cfg = ExperimentConfig::from_toml_str(TINY, &[]).unwrap();

    // Uninterrupted reference for seed 0 in another root.
    let reference_root = tmp("reference");
    let reference_cfg =
        ExperimentConfig::from_toml_str(TINY, &["seeds=[0]".parse().unwrap()]).unwrap();
    let reference = run_experiment(&reference_cfg, &opts(&reference_root)).unwrap();

    // Interrupted after one iteration, then resumed.
    let stopped = run_experiment(
        &cfg,
        &RunOptions {
            stop_after: Some(1),
            ..opts(&out)
        },
    )
    .unwrap();
    assert!(
        stopped
            .runs
            .iter()
            .all(|r| !r.finished && r.iterations == 1)
    );
    let dir = out.join("ppo-cartpole-v0").join("seed-0");
    assert!(dir.join("config.json").exists() && dir.join("checkpoint/state.json").exists());
    assert!(!dir.join("eval.json").exists());

    // Without --resume the existing run is protected.
    let err = run_experiment(&cfg, &opts(&out)).unwrap_err();
    assert!(
        err.chain()
            .any(|e| e.downcast_ref::<TrainerError>().is_some()),
        "{err:#}"
    );

    let done = run_experiment(
        &cfg,
        &RunOptions {
            resume: true,
            ..opts(&out)
        },
    )
    .unwrap();
    assert!(
        done.runs
            .iter()
            .all(|r| r.finished && r.iterations == 3 && r.updates == 6)
    );
    for f in [
        "config.json",
        "metrics.jsonl",
        "episodes.jsonl",
        "model.bpk",
        "model.json",
        "eval.json",
        "learning_curve.svg",
        "learning_curve.png",
        "summary.json",
        "checkpoint/model.bpk",
        "checkpoint/optim.json",
    ] {
        assert!(dir.join(f).exists(), "missing {f}");
    }
    let config: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("config.json")).unwrap()).unwrap();
    assert_eq!(config["seed"], 0);
    assert_eq!(config["config"]["ppo"]["learning_rate"], 7e-4);

    // Metrics: one line per update, in order, nothing duplicated by the resume.
    let metrics = lines(&dir.join("metrics.jsonl"));
    let updates: Vec<u64> = metrics
        .iter()
        .map(|m| m["update"].as_u64().unwrap())
        .collect();
    assert_eq!(updates, vec![0, 1, 2, 3, 4, 5]);
    for key in [
        "policy_loss",
        "value_loss",
        "entropy",
        "approx_kl",
        "clip_fraction",
        "explained_variance",
        "steps_per_s",
    ] {
        assert!(metrics[0].get(key).is_some(), "metrics lack {key}");
    }
    assert_eq!(lines(&dir.join("episodes.jsonl")).len(), 9);

    // The episode regime resumes exactly: same evaluation as the uninterrupted run.
    let eval: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("eval.json")).unwrap()).unwrap();
    let ref_dir = reference_root.join("ppo-cartpole-v0").join("seed-0");
    let ref_eval: Value =
        serde_json::from_str(&std::fs::read_to_string(ref_dir.join("eval.json")).unwrap()).unwrap();
    assert_eq!(eval["greedy"]["returns"], ref_eval["greedy"]["returns"]);
    assert_eq!(reference.runs[0].env_steps, done.runs[0].env_steps);

    // The aggregate over both seeds.
    assert_eq!(done.seeds, vec![0, 1]);
    assert_eq!(done.eval_episodes, 12);
    assert!(done.eval_mean >= 8.0 && done.eval_mean <= 200.0);
    let md = std::fs::read_to_string(out.join("ppo-cartpole-v0").join("summary.md")).unwrap();
    assert_eq!(md, markdown_table(&done));
    let line = done.json_line();
    assert_eq!(line["eval_episodes"], 12);
    assert_eq!(line["seeds"], serde_json::json!([0, 1]));

    std::fs::remove_dir_all(&out).unwrap();
    std::fs::remove_dir_all(&reference_root).unwrap();
}

#[test]
fn the_step_regime_runs_and_overwrite_starts_over() {
    let out = tmp("steps");
    let cfg = ExperimentConfig::from_toml_str(
        "agent = \"ppo\"\nenv = \"CartPole-v1\"\n[model]\nhidden = [8]\n[ppo.regime]\nkind = \"steps\"\nnum_envs = 2\nnum_steps = 32\ntotal_steps = 128\n[eval]\nepisodes = 4\nsampled = false\n",
        &[],
    )
    .unwrap();
    let first = run_experiment(&cfg, &opts(&out)).unwrap();
    assert_eq!(first.env_steps, 128);
    assert!(first.sampled_mean.is_none());
    let again = run_experiment(
        &cfg,
        &RunOptions {
            overwrite: true,
            ..opts(&out)
        },
    )
    .unwrap();
    assert_eq!(
        first.eval_mean, again.eval_mean,
        "a run is a function of its seed"
    );
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_bad_environment_or_model_table_is_a_clear_error() {
    let out = tmp("bad");
    // An unknown environment is caught with the config, before any run starts.
    let err = ExperimentConfig::from_toml_str("env = \"CartPole-v9\"", &[])
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with(
            "invalid configuration: unknown environment id \"CartPole-v9\" (known: CartPole-v0,"
        ),
        "{err}"
    );
    // A bad model table, before any run directory is written.
    let cfg = ExperimentConfig::from_toml_str("[model]\nwidth = 3", &[]).unwrap();
    let err = format!("{:#}", run_experiment(&cfg, &opts(&out)).unwrap_err());
    assert!(err.contains("width"), "{err}");
    assert!(!out.exists(), "nothing written for a bad config");
    let _ = std::fs::remove_dir_all(&out);
}

/// A processor saved the way `pretrain-executor` saves one (untrained: the agent's wiring,
/// not the executor's quality, is under test).
fn saved_processor(dir: &Path) {
    let device = burn::tensor::Device::flex();
    let cfg = xlvin_executor::ExecutorModelConfig::new(xlvin_executor::ProcessorConfig {
        latent: 8,
        ..Default::default()
    });
    let model = cfg.init(&device);
    xlvin_executor::save_model(dir, &model, &cfg).unwrap();
}

#[test]
fn xlvin_r_and_its_baseline_train_from_a_saved_executor_and_resume() {
    let out = tmp("xlvin");
    let exec = out.join("executor");
    saved_processor(&exec);
    let tiny = format!(
        "agent = \"xlvin-r\"\nenv = \"CartPole-v0\"\nseeds = [3]\n[model]\nhidden = 8\nlatent = 8\ndepth = 2\nexecutor_dir = {:?}\n[ppo]\nnum_minibatches = 2\nupdate_epochs = 1\nrefresh_before_update = true\n[ppo.regime]\nkind = \"episodes\"\nnum_envs = 2\nrollouts = 2\nepisodes_per_rollout = 2\nppo_updates = 2\n[eval]\nepisodes = 4\nlanes = 2\n[run]\ncheckpoint_every = 1\n",
        exec.display().to_string()
    );
    let cfg = ExperimentConfig::from_toml_str(&tiny, &[]).unwrap();
    // Interrupted after one of two rollouts, then resumed: same result as in one go.
    let part = run_experiment(
        &cfg,
        &RunOptions {
            stop_after: Some(1),
            ..opts(&out)
        },
    )
    .unwrap();
    assert!(!part.runs[0].finished);
    let resumed = run_experiment(
        &cfg,
        &RunOptions {
            resume: true,
            ..opts(&out)
        },
    )
    .unwrap();
    assert!(resumed.runs[0].finished);
    assert_eq!(resumed.runs[0].updates, 4);
    let model: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("xlvin-r-cartpole-v0/seed-3/model.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(model["module"], "xlvin_agent::XlvinPolicy");
    let metrics = lines(&out.join("xlvin-r-cartpole-v0/seed-3/metrics.jsonl"));
    assert_eq!(metrics.len(), 4);
    assert!(
        metrics.iter().all(|m| m["aux_loss"].as_f64().is_some()),
        "TransE is the auxiliary loss"
    );
    let straight = run_experiment(
        &cfg,
        &RunOptions {
            overwrite: true,
            ..opts(&out)
        },
    )
    .unwrap();
    assert_eq!(
        straight.eval_mean, resumed.eval_mean,
        "resuming changes nothing"
    );
    // The same-encoder baseline needs no executor.
    let base = ExperimentConfig::from_toml_str(
        &tiny.replace("agent = \"xlvin-r\"", "agent = \"ppo-latent\""),
        &[],
    )
    .unwrap();
    let b = run_experiment(&base, &opts(&out)).unwrap();
    assert!(b.runs[0].finished);
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_missing_executor_directory_is_a_clear_error() {
    let out = tmp("noexec");
    std::fs::create_dir_all(out.join("empty")).unwrap();
    let cfg = ExperimentConfig::from_toml_str(
        &format!(
            "agent = \"xlvin-r\"\n[model]\nexecutor_dir = {:?}\n",
            out.join("empty").display().to_string()
        ),
        &[],
    )
    .unwrap();
    let err = format!("{:#}", run_experiment(&cfg, &opts(&out)).unwrap_err());
    assert!(err.contains("holds no pretrained processor"), "{err}");
    std::fs::remove_dir_all(&out).unwrap();
}
