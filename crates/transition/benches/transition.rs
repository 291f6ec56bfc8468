//! Throughput of the transition model: `expand_all` on the node counts of a depth-K tree
//! level (batch 64, |A| = 2) and a TransE loss forward + backward at batch 64 (Flex).

use burn::prelude::*;
use criterion::{Criterion, criterion_group, criterion_main};
use xlvin_transition::{LatentModelConfig, Negatives, TransitionConfig};

fn bench_expand_all(c: &mut Criterion) {
    let device = Device::flex();
    let t = TransitionConfig::new(50, 2, 64).init(&device);
    let mut group = c.benchmark_group("expand_all_flex_k50_h64_a2");
    for nodes in [64usize, 256, 1024] {
        let h = Tensor::<2>::zeros([nodes, 50], &device);
        group.bench_function(format!("nodes_{nodes}"), |b| {
            b.iter(|| {
                let out = t.expand_all(h.clone());
                out.into_data()
            })
        });
    }
    group.finish();
}

fn bench_transe_step(c: &mut Criterion) {
    let device = Device::flex().autodiff();
    let model = LatentModelConfig::mlp(4, 2, 64, 50).init(&device);
    let obs = Tensor::<2>::ones([64, 4], &device);
    let next = Tensor::<2>::zeros([64, 4], &device);
    let actions = Tensor::<1, Int>::zeros([64], &device);
    c.bench_function("transe_loss_backward_flex_b64", |b| {
        b.iter(|| {
            let loss = model.transe_loss(
                obs.clone(),
                actions.clone(),
                next.clone(),
                Negatives::Roll(1),
            );
            loss.backward()
        })
    });
}

criterion_group!(benches, bench_expand_all, bench_transe_step);
criterion_main!(benches);
