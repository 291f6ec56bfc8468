//! The VAE and its transition model: the loss against its parts computed in plain Rust,
//! training on a fixed batch, where the gradients go, saving and loading, and the
//! backends agreeing.

use burn::optim::{AdamConfig, GradientsParams};
use burn::prelude::*;
use rand::SeedableRng;
use rand::rngs::StdRng;
use xlvin_testkit::{assert_close, grad_paths, max_abs_diff, to_vec};
use xlvin_transition::vae::standard_normal;
use xlvin_transition::{
    CnnEncoderConfig, ConvLayerConfig, Reconstruction, VaeConfig, VaeWorldModel,
    VaeWorldModelConfig,
};

/// `2 x 12 x 12` observations in `0..=255` (a stride-2 convolution that drops a row and a
/// column, then a stride-1 one), 16 hidden features.
fn small(latent: usize) -> VaeConfig {
    let layers = vec![
        ConvLayerConfig::new(4, 3).with_stride(2),
        ConvLayerConfig::new(4, 3),
    ];
    VaeConfig::new(
        CnnEncoderConfig::new(2, 12, 12, layers, latent)
            .with_hidden(Some(16))
            .with_scale(1.0 / 255.0),
    )
}

const OBS: usize = 2 * 12 * 12;

/// `b` observations: a bright square at a place that depends on the row, on a dim
/// background, in integer pixel values as the Atari environments give them.
fn frames(b: usize) -> Vec<f32> {
    let mut v = vec![20.0f32; b * OBS];
    for i in 0..b {
        let (r, c) = (2 + 3 * (i % 3), 1 + 4 * (i % 2));
        for ch in 0..2 {
            for y in r..r + 3 {
                for x in c..c + 4 {
                    v[i * OBS + ch * 144 + y * 12 + x] = 230.0;
                }
            }
        }
    }
    v
}

fn tensor(values: Vec<f32>, shape: [usize; 2], device: &Device) -> Tensor<2> {
    Tensor::from_data(TensorData::new(values, shape), device)
}

#[test]
fn the_loss_is_its_reconstruction_plus_beta_times_its_kl_computed_by_hand() {
    let device = Device::flex();
    for reconstruction in [Reconstruction::Gaussian, Reconstruction::Bernoulli] {
        let vae = small(3)
            .with_beta(0.3)
            .with_reconstruction(reconstruction)
            .with_seed(2)
            .init(&device)
            .unwrap();
        let b = 4;
        let obs = tensor(frames(b), [b, OBS], &device);
        let noise = standard_normal([b, 3], &mut StdRng::seed_from_u64(1), &device);
        let loss = vae.loss(obs.clone(), noise.clone());
        // By hand from the model's mean, log-variance and decoder.
        let (mean, log_var) = vae.encode(obs);
        let (m, lv, eps) = (to_vec(mean.clone()), to_vec(log_var.clone()), to_vec(noise));
        let z: Vec<f32> = (0..b * 3)
            .map(|i| m[i] + (lv[i] / 2.0).exp() * eps[i])
            .collect();
        let logits = to_vec(vae.decode_logits(tensor(z, [b, 3], &device)));
        let x: Vec<f64> = frames(b).iter().map(|&p| f64::from(p) / 255.0).collect();
        let rec: f64 = logits
            .iter()
            .zip(&x)
            .map(|(&l, &x)| {
                let p = 1.0 / (1.0 + (-f64::from(l)).exp());
                match reconstruction {
                    Reconstruction::Gaussian => (x - p).powi(2),
                    Reconstruction::Bernoulli => -x * p.ln() - (1.0 - x) * (1.0 - p).ln(),
                }
            })
            .sum::<f64>()
            / b as f64;
        let kl: f64 = m
            .iter()
            .zip(&lv)
            .map(|(&m, &lv)| {
                0.5 * (f64::from(m).powi(2) + f64::from(lv).exp() - 1.0 - f64::from(lv))
            })
            .sum::<f64>()
            / b as f64;
        let got = [
            loss.reconstruction.into_scalar(),
            loss.kl.into_scalar(),
            loss.total.into_scalar(),
        ];
        let want = [rec as f32, kl as f32, (rec + 0.3 * kl) as f32];
        assert_close(&got, &want, 1e-5, &format!("{reconstruction:?}"));
        assert_eq!((vae.beta(), vae.reconstruction()), (0.3, reconstruction));
    }
}

/// Losses of 30 Adam steps on one fixed batch (noise from a generator seeded with 9),
/// and the loss with noise 0 before and after.
fn train(config: &VaeConfig) -> (Vec<f32>, f32, f32) {
    let device = Device::flex().autodiff();
    let mut vae = config.init(&device).unwrap();
    let b = 6;
    let obs = tensor(frames(b), [b, OBS], &device);
    let still = |vae: &xlvin_transition::Vae| -> f32 {
        vae.loss(obs.clone(), Tensor::zeros([b, 3], &device))
            .total
            .into_scalar()
    };
    let before = still(&vae);
    let mut optim = AdamConfig::new().init();
    let mut rng = StdRng::seed_from_u64(9);
    let mut losses = Vec::new();
    for _ in 0..30 {
        let loss = vae.loss_sampled(obs.clone(), &mut rng).total;
        losses.push(loss.clone().into_scalar());
        let grads = GradientsParams::from_grads(loss.backward(), &vae);
        vae = optim.step(1e-2, vae, grads);
    }
    let after = still(&vae);
    (losses, before, after)
}

#[test]
fn adam_lowers_the_loss_on_a_fixed_batch_and_repeats_itself_per_seed() {
    let config = small(3).with_seed(5);
    let (losses, before, after) = train(&config);
    assert!(
        after < 0.6 * before,
        "before {before}, after {after}: {losses:?}"
    );
    let (again, ..) = train(&config);
    assert_eq!(losses, again);
}

#[test]
fn the_elbo_trains_every_vae_parameter_and_the_transition_loss_only_the_transition() {
    let device = Device::flex().autodiff();
    let model = VaeWorldModelConfig::new(small(3), 3, 8)
        .with_seed(4)
        .init(&device)
        .unwrap();
    let b = 4;
    let obs = tensor(frames(b), [b, OBS], &device);
    let noise = standard_normal([b, 3], &mut StdRng::seed_from_u64(2), &device);
    let grads = model.vae.loss(obs.clone(), noise).total.backward();
    let (with_grad, all) = grad_paths(&model.vae, &grads);
    assert_eq!(with_grad, all);
    assert!(
        all.iter().any(|p| p.starts_with("decoder.deconvs")),
        "{all:?}"
    );

    let actions = Tensor::<1, Int>::from_data(TensorData::new(vec![0i64, 1, 2, 1], [b]), &device);
    let mut next = frames(b);
    next.rotate_left(OBS); // each row's next observation is the following row
    let next = tensor(next, [b, OBS], &device);
    let loss = model.transition_loss(obs.clone(), actions.clone(), next.clone());
    let grads = loss.clone().backward();
    assert!(grad_paths(&model.vae, &grads).0.is_empty());
    let (with_grad, all) = grad_paths(&model.transition, &grads);
    assert_eq!(with_grad, all);
    // By hand: || mu(s) + T(mu(s), a) - mu(s') ||^2, batch mean.
    let predicted = to_vec(model.transition.forward(model.encode(obs), actions));
    let target = to_vec(model.encode(next));
    let want: f32 = predicted
        .iter()
        .zip(&target)
        .map(|(p, t)| (p - t).powi(2))
        .sum::<f32>()
        / b as f32;
    assert_close(&[loss.into_scalar()], &[want], 1e-5, "transition loss");
    assert_eq!(
        model
            .transition
            .expand_all(model.encode(tensor(frames(2), [2, OBS], &device)))
            .dims(),
        [2, 3, 3]
    );
}

fn temp_path(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("xlvin-vae-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn a_saved_world_model_loads_into_another_seed_s_model() {
    let device = Device::flex();
    let config = VaeWorldModelConfig::new(small(3), 3, 8).with_seed(1);
    let model = config.init(&device).unwrap();
    let path = temp_path("vae.bpk");
    model.save(&path).unwrap();
    let other = config.clone().with_seed(2);
    let obs = tensor(frames(3), [3, OBS], &device);
    let before = to_vec(other.init(&device).unwrap().encode(obs.clone()));
    let loaded = VaeWorldModel::load(&other, &path, &device).unwrap();
    let z = model.vae.mean(obs.clone());
    let want = to_vec(model.vae.decode(z.clone()));
    let got = to_vec(loaded.vae.decode(loaded.encode(obs.clone())));
    assert!(max_abs_diff(&before, &to_vec(z)) > 1e-3);
    assert!(max_abs_diff(&got, &want) < 1e-7);
    assert!(VaeWorldModel::load(&other, temp_path("none.bpk"), &device).is_err());
    std::fs::remove_file(&path).ok();
}

/// The mean, log-variance, logits and loss parts of a fixed batch with fixed noise.
fn outputs_on(device: &Device) -> Vec<Vec<f32>> {
    let vae = small(3).with_seed(3).init(device).unwrap();
    let b = 3;
    let obs = tensor(frames(b), [b, OBS], device);
    let noise = standard_normal([b, 3], &mut StdRng::seed_from_u64(6), device);
    let (mean, log_var) = vae.encode(obs.clone());
    let loss = vae.loss(obs, noise);
    vec![
        to_vec(mean.clone()),
        to_vec(log_var),
        to_vec(vae.decode_logits(mean)),
        vec![loss.reconstruction.into_scalar(), loss.kl.into_scalar()],
    ]
}

fn agree(a: &[Vec<f32>], b: &[Vec<f32>], tol: f32, what: &str) {
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert_close(x, y, tol, &format!("{what}, output {i}"));
    }
}

#[test]
#[allow(deprecated)] // NdArray is deprecated in burn 0.22 but kept selectable here
fn flex_and_ndarray_agree() {
    agree(
        &outputs_on(&Device::flex()),
        &outputs_on(&Device::ndarray()),
        1e-5,
        "ndarray",
    );
}

#[test]
fn wgpu_agrees_with_flex() {
    let Some(device) = xlvin_testkit::wgpu_device("the VAE wgpu agreement test") else {
        return;
    };
    agree(
        &outputs_on(&Device::flex()),
        &outputs_on(&device),
        1e-4,
        "wgpu",
    );
}
