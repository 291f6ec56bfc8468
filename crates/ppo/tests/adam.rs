//! Adam with global gradient-norm clipping against a scalar re-implementation of
//! `torch.optim.Adam` + `torch.nn.utils.clip_grad_norm_` on the host.
#![allow(clippy::needless_range_loop)]

use burn::module::Param;
use burn::nn::Linear;
use burn::optim::GradientsParams;
use burn::tensor::{Device, Tensor, TensorData};
use xlvin_ppo::{Adam, AdamSettings};

fn layer(device: &Device, w: [f32; 2], b: f32) -> Linear {
    Linear {
        weight: Param::from_tensor(Tensor::<2>::from_data(
            TensorData::new(w.to_vec(), [2, 1]),
            device,
        )),
        bias: Some(Param::from_tensor(Tensor::<1>::from_data(
            TensorData::new(vec![b], [1]),
            device,
        ))),
    }
}

fn params(l: &Linear) -> Vec<f64> {
    let mut p: Vec<f64> = l
        .weight
        .val()
        .into_data()
        .try_to_vec::<f32>()
        .unwrap()
        .iter()
        .map(|&x| x as f64)
        .collect();
    p.push(
        l.bias
            .as_ref()
            .unwrap()
            .val()
            .into_data()
            .try_to_vec::<f32>()
            .unwrap()[0] as f64,
    );
    p
}

/// Loss `(w . x + b - 3)^2` for input `x`; its gradient by hand.
fn grad_by_hand(p: &[f64], x: [f64; 2]) -> Vec<f64> {
    let y = p[0] * x[0] + p[1] * x[1] + p[2] - 3.0;
    vec![2.0 * y * x[0], 2.0 * y * x[1], 2.0 * y]
}

struct TorchAdam {
    m: Vec<f64>,
    v: Vec<f64>,
    t: i32,
}

impl TorchAdam {
    fn step(&mut self, p: &mut [f64], mut g: Vec<f64>, lr: f64, max_norm: f64, s: AdamSettings) {
        let norm = g.iter().map(|x| x * x).sum::<f64>().sqrt();
        let coef = (max_norm / (norm + 1e-6)).min(1.0);
        g.iter_mut().for_each(|x| *x *= coef);
        self.t += 1;
        for i in 0..p.len() {
            self.m[i] = s.beta1 * self.m[i] + (1.0 - s.beta1) * g[i];
            self.v[i] = s.beta2 * self.v[i] + (1.0 - s.beta2) * g[i] * g[i];
            let mh = self.m[i] / (1.0 - s.beta1.powi(self.t));
            let vh = self.v[i] / (1.0 - s.beta2.powi(self.t));
            p[i] -= lr * mh / (vh.sqrt() + s.eps);
        }
    }
}

#[test]
fn adam_with_global_norm_clipping_matches_torch_semantics() {
    let device = Device::flex().autodiff();
    let settings = AdamSettings {
        eps: 1e-5,
        ..AdamSettings::default()
    };
    let mut model = layer(&device, [0.5, -0.25], 0.1);
    let mut adam = Adam::new(settings);
    let mut reference = TorchAdam {
        m: vec![0.0; 3],
        v: vec![0.0; 3],
        t: 0,
    };
    let mut p = params(&model);
    let inputs = [[2.0, 1.0], [-1.0, 0.5], [0.3, 3.0], [1.0, 1.0]];
    for (k, x) in inputs.iter().enumerate() {
        let xt = Tensor::<2>::from_data(
            TensorData::new(vec![x[0] as f32, x[1] as f32], [1, 2]),
            &device,
        );
        let loss = (model.forward(xt).reshape([1]).sub_scalar(3.0)).square();
        let grads = GradientsParams::from_grads(loss.backward(), &model);
        let lr = 0.05 / (k + 1) as f64;
        let (next, norm) = adam.step(lr, model, grads, Some(0.5));
        model = next;
        let g = grad_by_hand(&p, *x);
        let want_norm = g.iter().map(|x| x * x).sum::<f64>().sqrt();
        let got_norm = norm.unwrap().into_data().try_to_vec::<f32>().unwrap()[0] as f64;
        assert!(
            (got_norm - want_norm).abs() < 1e-4 * want_norm.max(1.0),
            "step {k}: norm {got_norm} vs {want_norm}"
        );
        reference.step(&mut p, g, lr, 0.5, settings);
        let got = params(&model);
        for (a, b) in got.iter().zip(&p) {
            assert!((a - b).abs() < 1e-5, "step {k}: {got:?} vs {p:?}");
        }
    }
}

#[test]
fn saved_moments_resume_identically() {
    let device = Device::flex().autodiff();
    let settings = AdamSettings::default();
    let step = |adam: &mut Adam, m: Linear, x: f32| {
        let xt = Tensor::<2>::from_data(TensorData::new(vec![x, 1.0], [1, 2]), &device);
        let loss = m.forward(xt).reshape([1]).square();
        let grads = GradientsParams::from_grads(loss.backward(), &m);
        adam.step(0.01, m, grads, None).0
    };
    let mut adam = Adam::new(settings);
    let mut model = layer(&device, [0.3, 0.2], -0.1);
    model = step(&mut adam, model, 1.0);
    model = step(&mut adam, model, -2.0);
    let dir = std::env::temp_dir().join(format!("xlvin-ppo-adam-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("optim.json");
    adam.save(&path).unwrap();
    let mut loaded = Adam::load(&path, &device).unwrap();
    let a = params(&step(&mut adam, model.clone(), 0.5));
    let b = params(&step(&mut loaded, model, 0.5));
    assert_eq!(a, b);
    std::fs::remove_dir_all(&dir).unwrap();
    let missing = Adam::load(&dir.join("nope.json"), &device)
        .unwrap_err()
        .to_string();
    assert!(missing.contains("nope.json"), "{missing}");
}
