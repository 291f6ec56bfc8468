//! The same planners (same seed) on wgpu and on the CPU (Flex) agree to 1e-4.
//!
//! Runs on any wgpu adapter, including software Vulkan (lavapipe: `apt-get install -y
//! libvulkan1 mesa-vulkan-drivers`); skips with a printed notice only when no adapter
//! exists at all (and fails instead where `XLVIN_REQUIRE_WGPU` is set).
#![cfg(feature = "wgpu")]

mod common;

use burn::prelude::*;
use common::{random_obs, set, to_vec, values};
use xlvin_planners::{GppnConfig, GvinConfig, Planner, PlannerConfig, VinConfig};
use xlvin_ppo::ActorCritic;

/// Logits and values of the planner `config` on `device`; a VIN's zero-initialised `W_v`
/// is set to small seeded values first, so that its `K` iterations matter.
fn outputs(config: &PlannerConfig, n: usize, device: &Device) -> (Vec<f32>, Vec<f32>) {
    let model = match config.init(device) {
        Planner::Vin(mut vin) => {
            let len = vin.w.weight.lazy_shape().num_elements();
            let w = values(len, 12).into_iter().map(|x| 0.1 * x).collect();
            vin.w.weight = set(vin.w.weight, w);
            Planner::Vin(vin)
        }
        gppn => gppn,
    };
    let out = model.forward(random_obs(n, 4, 11, device));
    (to_vec(out.logits), to_vec(out.value))
}

/// Checks `|cpu - gpu| <= 1e-4 (1 + |cpu|)` everywhere; returns the largest difference.
fn assert_agree(what: &str, cpu: &[f32], gpu: &[f32]) -> f32 {
    assert_eq!(cpu.len(), gpu.len());
    let mut worst = 0.0f32;
    for (i, (x, y)) in cpu.iter().zip(gpu).enumerate() {
        assert!(
            (x - y).abs() <= 1e-4 * (1.0 + x.abs()),
            "{what}[{i}]: flex {x}, wgpu {y}"
        );
        worst = worst.max((x - y).abs());
    }
    worst
}

#[test]
fn vin_gvin_and_gppn_forward_passes_on_wgpu_match_flex() {
    let Some(wgpu) = xlvin_testkit::wgpu_device("the planners' wgpu agreement test") else {
        return;
    };
    for n in [8, 16] {
        let configs = [
            PlannerConfig::Vin(VinConfig::new(n, 8).with_seed(5)),
            // Kernels of norm up to 0.9 here: a bound of 0.2 scales most of them.
            PlannerConfig::Vin(
                VinConfig::new(n, 8)
                    .with_seed(5)
                    .with_bounded_operator(true)
                    .with_operator_bound(0.2),
            ),
            PlannerConfig::Gppn(GppnConfig::new(n, 8).with_seed(6)),
            PlannerConfig::Gvin(GvinConfig::new(n, 8).with_seed(7)),
        ];
        for config in &configs {
            let (l_cpu, v_cpu) = outputs(config, n, &Device::flex());
            let (l_gpu, v_gpu) = outputs(config, n, &wgpu);
            let name = format!("{config:?}");
            let worst = assert_agree(&format!("{name} logits"), &l_cpu, &l_gpu).max(assert_agree(
                &format!("{name} values"),
                &v_cpu,
                &v_gpu,
            ));
            eprintln!("wgpu vs flex, {name}: largest difference {worst:e}");
        }
    }
}
