//! The same PPO update on wgpu and on the CPU (Flex) agrees to ~1e-4.
//!
//! Runs on any wgpu adapter, including software Vulkan (lavapipe: `apt-get install -y
//! libvulkan1 mesa-vulkan-drivers`); the first run compiles shaders (about 90 s). Skips
//! with a printed notice only when no adapter exists at all.
#![cfg(feature = "wgpu")]

mod common;

use burn::tensor::{Device, Tensor, TensorData};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use xlvin_ppo::{ActorCritic, HostBatch, MlpActorCriticConfig, PpoConfig, PpoUpdater, UpdateStats};

/// A CartPole-sized batch (512 transitions, 4-dim observations, 2 actions).
fn batch(n: usize, seed: u64) -> HostBatch {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut g = || rng.sample::<f32, _>(StandardNormal);
    let obs: Vec<f32> = (0..n * 4).map(|_| 0.5 * g()).collect();
    let next_obs: Vec<f32> = (0..n * 4).map(|_| 0.5 * g()).collect();
    let advantages: Vec<f32> = (0..n).map(|_| g()).collect();
    let values: Vec<f32> = (0..n).map(|_| 2.0 * g()).collect();
    let returns: Vec<f32> = values.iter().map(|v| v + 0.3 * g() + 1.0).collect();
    let log_probs: Vec<f32> = (0..n).map(|_| 0.5f32.ln() + 0.05 * g()).collect();
    let mut rng = StdRng::seed_from_u64(seed + 1);
    let actions: Vec<i64> = (0..n).map(|_| rng.random_range(0..2)).collect();
    let terminated: Vec<f32> = (0..n)
        .map(|_| if rng.random_bool(0.05) { 1.0 } else { 0.0 })
        .collect();
    HostBatch {
        obs_dim: 4,
        obs,
        next_obs,
        actions,
        log_probs,
        values,
        advantages,
        returns,
        terminated,
        rewards: vec![1.0; n],
    }
}

fn update_on(device: &Device, host: &HostBatch) -> (Vec<Vec<f32>>, UpdateStats, Vec<f32>) {
    let model = MlpActorCriticConfig::new(4, 2)
        .with_seed(3)
        .init(&device.clone().autodiff());
    let mut updater = PpoUpdater::new(PpoConfig::default());
    let batch = host.upload(device);
    let (model, stats) = updater
        .update(model, &batch, 2.5e-4, 0, &mut StdRng::seed_from_u64(5))
        .unwrap();
    let probe = Tensor::<2>::from_data(
        TensorData::new(host.obs[..64].to_vec(), [16, 4]),
        &device.clone().autodiff(),
    );
    let logits = model
        .forward(probe)
        .logits
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    (common::parameters(&model), stats, logits)
}

#[test]
fn one_ppo_update_on_wgpu_matches_flex() {
    let Some(wgpu) = xlvin_testkit::wgpu_device("the PPO wgpu agreement test") else {
        return;
    };
    let host = batch(512, 21);
    let (p_cpu, s_cpu, l_cpu) = update_on(&Device::flex(), &host);
    let (p_gpu, s_gpu, l_gpu) = update_on(&wgpu, &host);
    assert_eq!(p_cpu.len(), p_gpu.len());
    let mut worst = 0.0f32;
    for (a, b) in p_cpu.iter().zip(&p_gpu) {
        for (x, y) in a.iter().zip(b) {
            worst = worst.max((x - y).abs());
        }
    }
    assert!(worst < 1e-4, "largest parameter difference {worst}");
    for (x, y) in l_cpu.iter().zip(&l_gpu) {
        assert!((x - y).abs() < 1e-4, "logits {x} vs {y}");
    }
    let close = |a: f64, b: f64, what: &str| {
        assert!((a - b).abs() < 1e-4 * (1.0 + a.abs()), "{what}: {a} vs {b}")
    };
    close(s_cpu.policy_loss, s_gpu.policy_loss, "policy loss");
    close(s_cpu.value_loss, s_gpu.value_loss, "value loss");
    close(s_cpu.entropy, s_gpu.entropy, "entropy");
    close(s_cpu.approx_kl, s_gpu.approx_kl, "approx kl");
    close(s_cpu.grad_norm, s_gpu.grad_norm, "grad norm");
    assert_eq!(s_cpu.minibatch_steps, 16);
    eprintln!("wgpu vs flex: largest parameter difference {worst:e}");
}

/// The Nature-DQN policy on small frames (36x36: the same three convolutions): logits,
/// values and the first convolution's gradient on `obs -> sum(value)`.
fn nature_cnn_on(device: &Device) -> (Vec<f32>, Vec<f32>, Vec<f32>) {
    let device = device.clone().autodiff();
    let cfg = xlvin_ppo::NatureCnnConfig::new(3)
        .with_size(36)
        .with_hidden(32)
        .with_seed(7);
    let net = cfg.init(&device);
    let mut rng = StdRng::seed_from_u64(8);
    let pixels: Vec<f32> = (0..4 * cfg.obs_dim())
        .map(|_| rng.random_range(0..256) as f32)
        .collect();
    let obs = Tensor::<2>::from_data(TensorData::new(pixels, [4, cfg.obs_dim()]), &device);
    let out = net.forward(obs);
    let read = |t: Tensor<2>| t.into_data().try_to_vec::<f32>().unwrap();
    let logits = read(out.logits);
    let grads = out.value.clone().sum().backward();
    let values = out.value.into_data().try_to_vec::<f32>().unwrap();
    let g = net.convs[0].weight.grad(&grads).unwrap();
    (logits, values, g.into_data().try_to_vec::<f32>().unwrap())
}

#[test]
fn the_nature_cnn_policy_on_wgpu_matches_flex_in_values_and_gradients() {
    let Some(wgpu) = xlvin_testkit::wgpu_device("the Nature CNN wgpu agreement test") else {
        return;
    };
    let (l_cpu, v_cpu, g_cpu) = nature_cnn_on(&Device::flex());
    let (l_gpu, v_gpu, g_gpu) = nature_cnn_on(&wgpu);
    for (what, a, b) in [
        ("logits", &l_cpu, &l_gpu),
        ("values", &v_cpu, &v_gpu),
        ("conv1 gradient", &g_cpu, &g_gpu),
    ] {
        assert_eq!(a.len(), b.len(), "{what}");
        let scale = a.iter().fold(0.0f32, |m, x| m.max(x.abs())).max(1e-3);
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 1e-4 * scale + 1e-6, "{what}: {x} vs {y}");
        }
    }
}
