//! Save/load round trips (burnpack) give identical outputs; missing or broken files give
//! clear errors.

use burn::tensor::{Device, Distribution, Tensor, TensorData};
use rand::{SeedableRng, rngs::StdRng};
use xlvin_executor::{
    Aggregation, ExecutorError, ExecutorModelConfig, GraphBatch, ProcessorConfig, load_model,
    load_processor, save_model, save_processor,
};
use xlvin_graph::{ErdosRenyi, Mdp};

fn vals<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data().convert::<f32>().try_into_vec().unwrap()
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("xlvin-exec-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn model_and_processor_round_trip_bit_identically() {
    let d = Device::flex();
    let cfg = ExecutorModelConfig::new(ProcessorConfig {
        latent: 8,
        aggregation: Aggregation::Sum,
        ..Default::default()
    })
    .with_decoder_hidden(5);
    let model = cfg.init(&d);
    let dir = tmp("roundtrip");
    save_model(&dir, &model, &cfg).unwrap();

    // Whole model on a stochastic (masked) batch.
    let mut rng = StdRng::seed_from_u64(1);
    let gs: Vec<Mdp> = (0..2)
        .map(|_| {
            ErdosRenyi {
                num_states: 6,
                num_actions: 3,
                ..Default::default()
            }
            .generate(&mut rng)
            .unwrap()
        })
        .collect();
    let refs: Vec<&Mdp> = gs.iter().collect();
    let bt = GraphBatch::new(&refs, 0.9).unwrap().to_tensors(&d);
    let v = Tensor::<1>::from_data(
        TensorData::new((0..12).map(|i| i as f32 * 0.1).collect::<Vec<_>>(), [12]),
        &d,
    );
    let (loaded, loaded_cfg) = load_model(&dir, &d).unwrap();
    assert_eq!(loaded_cfg.processor, cfg.processor);
    assert_eq!(
        vals(model.forward(&bt, v.clone())),
        vals(loaded.forward(&bt, v))
    );

    // The processor alone, from the run directory and from its own directory.
    let x = Tensor::<3>::random([2, 7, 8], Distribution::Normal(0.0, 1.0), &d);
    let e = Tensor::<3>::ones([2, 6, 2], &d);
    let want = vals(model.processor.run_tree(x.clone(), 2, 2, e.clone(), 2));
    for p in [dir.clone(), dir.join("processor")] {
        let (proc_loaded, pcfg) = load_processor(&p, &d).unwrap();
        assert_eq!(pcfg, cfg.processor);
        assert_eq!(
            vals(proc_loaded.run_tree(x.clone(), 2, 2, e.clone(), 2)),
            want
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn processor_saved_alone_loads_with_its_config() {
    let d = Device::flex();
    let cfg = ProcessorConfig {
        latent: 6,
        layer_norm: false,
        message_relu: false,
        ..Default::default()
    };
    let p = cfg.init(&d);
    let dir = tmp("proc-alone");
    save_processor(&dir, &p, &cfg).unwrap();
    let (q, qcfg) = load_processor(&dir, &d).unwrap();
    assert_eq!(qcfg, cfg);
    let r = Tensor::<2>::random([4, 6], Distribution::Normal(0.0, 1.0), &d);
    let s = Tensor::<3>::random([4, 3, 6], Distribution::Normal(0.0, 1.0), &d);
    let e = Tensor::<3>::random([4, 3, 2], Distribution::Normal(0.0, 1.0), &d);
    assert_eq!(
        vals(p.step(r.clone(), s.clone(), e.clone(), None)),
        vals(q.step(r, s, e, None))
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn missing_and_mismatched_files_are_clear_errors() {
    let d = Device::flex();
    let dir = tmp("missing");
    let err = load_processor(&dir, &d).unwrap_err();
    assert!(matches!(err, ExecutorError::Missing { .. }), "{err}");
    assert!(err.to_string().contains("processor.bpk"), "{err}");
    // Weights of k = 6 under a config saying k = 9.
    let cfg = ProcessorConfig {
        latent: 6,
        ..Default::default()
    };
    save_processor(&dir, &cfg.init(&d), &cfg).unwrap();
    let mut wrong = cfg.clone();
    wrong.latent = 9;
    std::fs::write(
        dir.join("config.json"),
        serde_json::to_string(&wrong).unwrap(),
    )
    .unwrap();
    let err = load_processor(&dir, &d).unwrap_err();
    assert!(matches!(err, ExecutorError::Record { .. }), "{err}");
    std::fs::write(dir.join("config.json"), "{ not json").unwrap();
    assert!(matches!(
        load_processor(&dir, &d).unwrap_err(),
        ExecutorError::Json { .. }
    ));
    std::fs::remove_dir_all(&dir).ok();
}
