//! A small pretraining run learns: the held-out loss falls well below the trivial
//! predictor's, and the metrics are consistent. Kept to a few seconds.

use burn::tensor::Device;
use xlvin_executor::{
    EvalSet, ExecutorModelConfig, PretrainConfig, ProcessorConfig, Progress, pretrain,
};
use xlvin_graph::{GraphKind, RandomDeterministic};

fn small(kind: GraphKind) -> PretrainConfig {
    PretrainConfig {
        graphs: kind,
        train_graphs: 24,
        val_graphs: 6,
        epochs: 6,
        batch_size: 16,
        lr: 3e-3,
        lr_final: None,
        max_vi_steps: 40,
        model: ExecutorModelConfig::new(ProcessorConfig {
            latent: 16,
            layer_norm: false,
            ..Default::default()
        }),
        eval: vec![EvalSet {
            name: "bigger".into(),
            graphs: GraphKind::Random(RandomDeterministic {
                num_states: 15,
                num_actions: 3,
            }),
            count: 3,
        }],
        ..Default::default()
    }
}

#[test]
fn short_pretraining_beats_the_trivial_predictor() {
    let cfg = small(GraphKind::Random(RandomDeterministic {
        num_states: 8,
        num_actions: 3,
    }));
    let mut batches = 0;
    let mut total = None;
    let (_, m) = pretrain(&cfg, &Device::flex(), |p| match p {
        Progress::Start { total_batches } => total = Some(total_batches),
        Progress::Batch { .. } => batches += 1,
        _ => {}
    })
    .unwrap();
    assert_eq!(Some(batches), total);
    assert_eq!(m.epochs.len(), 6);
    let held_out = &m.eval[0];
    // Trivial MSE is independent of the model: recompute its definition's ordering.
    assert!(held_out.trivial_mse > 0.0);
    assert!(
        m.epochs[5].val_loss < m.epochs[0].val_loss,
        "{:?}",
        m.epochs
    );
    assert!(held_out.improvement_over_trivial > 2.0, "{held_out:?}");
    assert_eq!(m.eval.len(), 2);
    assert_eq!(
        held_out.per_step.len(),
        (held_out.exact_steps as f64 * cfg.horizon_factor).ceil() as usize
    );
    for s in &held_out.per_step {
        assert!((0.0..=1.0).contains(&s.greedy_agreement) && s.rollout_mse.is_finite());
    }
}

#[test]
fn cartpole_and_stochastic_graphs_train_without_error() {
    use xlvin_graph::{CartPoleTree, ErdosRenyi};
    for kind in [
        GraphKind::Cartpole(CartPoleTree {
            depth: 4,
            ..Default::default()
        }),
        GraphKind::ErdosRenyi(ErdosRenyi {
            num_states: 6,
            num_actions: 2,
            edge_prob: 0.4,
            ..Default::default()
        }),
    ] {
        let mut cfg = small(kind);
        cfg.epochs = 1;
        cfg.eval.clear();
        let (_, m) = pretrain(&cfg, &Device::flex(), |_| {}).unwrap();
        assert!(m.epochs[0].train_loss.is_finite() && m.eval[0].one_step_mse.is_finite());
    }
}

#[test]
fn a_tiny_pretraining_on_maze_mdps_runs_and_reports_finite_metrics() {
    use xlvin_graph::MazeGraphs;
    let maze = |size, max_difficulty| {
        GraphKind::Maze(MazeGraphs {
            size,
            max_difficulty,
            ..Default::default()
        })
    };
    let mut cfg = small(maze(5, 4));
    (cfg.train_graphs, cfg.val_graphs, cfg.epochs) = (6, 2, 1);
    cfg.eval = vec![EvalSet {
        name: "maze-6x6".into(),
        graphs: maze(6, 6),
        count: 2,
    }];
    let (_, m) = pretrain(&cfg, &Device::flex(), |_| {}).unwrap();
    assert!(m.epochs[0].train_loss.is_finite() && m.epochs[0].val_loss.is_finite());
    assert_eq!(m.eval.len(), 2);
    for r in &m.eval {
        assert!(r.one_step_mse.is_finite() && r.trivial_mse > 0.0, "{r:?}");
        assert!(
            (0.0..=1.0).contains(&r.at_exact_steps.greedy_agreement),
            "{r:?}"
        );
    }
}

#[test]
fn config_files_in_the_repository_parse() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs");
    for name in [
        "executor/random.toml",
        "executor/cartpole.toml",
        "executor/erdos-renyi.toml",
        "executor/maze-random.toml",
        "executor/maze-mdp.toml",
    ] {
        let cfg = PretrainConfig::from_toml_file(&root.join(name))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(cfg.train_graphs > 0 && !cfg.eval.is_empty(), "{name}");
    }
    let bad = std::env::temp_dir().join(format!("xlvin-exec-bad-{}.toml", std::process::id()));
    std::fs::write(&bad, "epocs = 3\n").unwrap();
    let err = PretrainConfig::from_toml_file(&bad).unwrap_err();
    assert!(
        matches!(err, xlvin_executor::ExecutorError::Toml { .. }),
        "{err}"
    );
    // The message names the file, its source the offending key, each once.
    let (top, cause) = (
        err.to_string(),
        std::error::Error::source(&err).unwrap().to_string(),
    );
    assert!(top.contains(&bad.display().to_string()), "{top}");
    assert!(
        !top.contains("epocs") && cause.contains("epocs"),
        "{top}: {cause}"
    );
    std::fs::remove_file(&bad).ok();
}
