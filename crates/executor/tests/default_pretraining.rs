//! The default pretraining run of `configs/executor/random.toml`, checked against the
//! targets (one-step MSE >= 100x below the trivial predictor, greedy agreement >= 95%
//! after the executor's own rollout). Takes minutes: `#[ignore]`d, run with
//! `cargo test --workspace --test default_pretraining -- --ignored --nocapture`.

use burn::tensor::Device;
use xlvin_executor::{PretrainConfig, Progress, pretrain};

#[test]
#[ignore = "minutes of training; run explicitly"]
fn default_random_pretraining_meets_targets() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/executor/random.toml");
    let mut cfg = PretrainConfig::from_toml_file(&path).unwrap();
    if let Ok(e) = std::env::var("XLVIN_EPOCHS") {
        cfg.epochs = e.parse().unwrap();
    }
    let (_, m) = pretrain(&cfg, &Device::flex(), |p| {
        if let Progress::Epoch(e) = p {
            eprintln!("{e:?}");
        }
    })
    .unwrap();
    for r in &m.eval {
        eprintln!(
            "{}: one-step {:.3e} trivial {:.3e} x{:.0}; rollout@T={} mse {:.3e} greedy {:.3}; @{} greedy {:.3}",
            r.name,
            r.one_step_mse,
            r.trivial_mse,
            r.improvement_over_trivial,
            r.exact_steps,
            r.at_exact_steps.mse,
            r.at_exact_steps.greedy_agreement,
            r.at_horizon.t,
            r.at_horizon.greedy_agreement
        );
    }
    eprintln!("train seconds {:.1}", m.train_seconds);
    let held_out = &m.eval[0];
    assert!(held_out.improvement_over_trivial >= 100.0);
    assert!(held_out.at_exact_steps.greedy_agreement >= 0.95);
}
