//! Executor forward + backward (+ Adam step) on a batch of graphs, on the CPU backends
//! (Flex and NdArray), and the agent's tree pass (`Processor::run_tree`).
//!
//! `cargo bench -p xlvin-executor --bench executor`

use burn::optim::{AdamConfig, GradientsParams};
use burn::tensor::{Device, Tensor, TensorData};
use criterion::{Criterion, criterion_group, criterion_main};
use rand::{SeedableRng, rngs::StdRng};
use std::hint::black_box;
use xlvin_executor::{ExecutorModelConfig, ProcessorConfig, ViDataset};
use xlvin_graph::{GraphKind, RandomDeterministic, ViConfig};

fn devices() -> Vec<(&'static str, Device)> {
    #[allow(deprecated)]
    let nd = Device::ndarray();
    vec![("flex", Device::flex()), ("ndarray", nd)]
}

fn bench_train_step(c: &mut Criterion) {
    let mut rng = StdRng::seed_from_u64(0);
    let kind = GraphKind::Random(RandomDeterministic::default());
    let data = ViDataset::generate(&kind, 32, &ViConfig::default(), &mut rng).expect("graphs");
    // 32 (graph, step) samples of 20-state, 8-action graphs: 5120 (s, a) nodes.
    let samples: Vec<(usize, usize)> = (0..32).map(|g| (g, g % 10)).collect();
    let (gb, v, target) = data.batch(&samples).expect("batch");
    let mut group = c.benchmark_group("executor_fwd_bwd_adam_32x20x8");
    for (name, device) in devices() {
        let ad = device.autodiff();
        let mut model = ExecutorModelConfig::default().init(&ad);
        let mut optim = AdamConfig::new().init();
        let bt = gb.to_tensors(&ad);
        let n = gb.num_states;
        group.bench_function(name, |b| {
            b.iter(|| {
                let vt = Tensor::<1>::from_data(TensorData::new(v.clone(), [n]), &ad);
                let tt = Tensor::<1>::from_data(TensorData::new(target.clone(), [n]), &ad);
                let loss = (model.forward(&bt, vt) - tt).powi_scalar(2).mean();
                let grads = GradientsParams::from_grads(loss.backward(), &model);
                model = optim.step(1e-3, model.clone(), grads);
                black_box(loss.into_scalar::<f32>())
            })
        });
    }
    group.finish();
}

fn bench_run_tree(c: &mut Criterion) {
    // The agent's use: batch 64 trees, 2 actions, depth 4 (31 nodes), 4 steps, k = 50.
    let mut group = c.benchmark_group("processor_run_tree_b64_a2_k4");
    for (name, device) in devices() {
        let p = ProcessorConfig::default().init(&device);
        let x = Tensor::<3>::ones([64, 31, 50], &device);
        let e = Tensor::<3>::ones([1, 30, 2], &device);
        group.bench_function(name, |b| {
            b.iter(|| black_box(p.run_tree(x.clone(), 2, 4, e.clone(), 4).into_data()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_train_step, bench_run_tree);
criterion_main!(benches);
