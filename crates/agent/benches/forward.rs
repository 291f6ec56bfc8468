//! XLVIN forward pass at batch 64 for executor depths K = 1..4 (CartPole sizes: 4
//! observations, 2 actions, H = 64, latent 50), inference and forward + backward, on Flex
//! and, when an adapter exists, on wgpu. The same-encoder PPO baseline is the K = 0 row.

use burn::prelude::*;
use criterion::{Criterion, criterion_group, criterion_main};
use xlvin_agent::{Variant, XlvinConfig};
use xlvin_ppo::ActorCritic;

fn bench_device(c: &mut Criterion, name: &str, device: Device) {
    let mut group = c.benchmark_group(format!("xlvin_forward_b64_{name}"));
    let obs = Tensor::<2>::ones([64, 4], &device);
    let baseline = XlvinConfig::classic_control(4, 2, 64)
        .for_variant(Variant::PpoLatent)
        .init(&device)
        .expect("valid config");
    group.bench_function("ppo_same_encoder", |b| {
        b.iter(|| baseline.forward(obs.clone()).logits.into_data())
    });
    for depth in 1..=4 {
        let policy = XlvinConfig::classic_control(4, 2, 64)
            .with_depth(depth)
            .init(&device)
            .expect("valid config");
        group.bench_function(format!("K{depth}"), |b| {
            b.iter(|| policy.forward(obs.clone()).logits.into_data())
        });
    }
    group.finish();

    let ad = device.autodiff();
    let obs = Tensor::<2>::ones([64, 4], &ad);
    let mut group = c.benchmark_group(format!("xlvin_forward_backward_b64_{name}"));
    for depth in 1..=4 {
        let policy = XlvinConfig::classic_control(4, 2, 64)
            .with_depth(depth)
            .init(&ad)
            .expect("valid config");
        group.bench_function(format!("K{depth}"), |b| {
            b.iter(|| {
                let out = policy.forward(obs.clone());
                (out.logits.sum() + out.value.sum()).backward()
            })
        });
    }
    group.finish();
}

fn benches(c: &mut Criterion) {
    bench_device(c, "flex", Device::flex());
    if std::env::var_os("XLVIN_BENCH_WGPU").is_some()
        && let Some(device) = xlvin_testkit::wgpu_device("the wgpu forward benches")
    {
        bench_device(c, "wgpu", device);
    }
}

criterion_group!(forward, benches);
criterion_main!(forward);
