//! The clipped PPO loss and its gradient against values computed by hand.
//!
//! Two samples, two actions, clip 0.2:
//! - sample 0: logits (0, 0) so pi = (0.5, 0.5); action 0 with old probability 0.4, so
//!   ratio 1.25; advantage +1: the clipped branch (-1.2) is the max, no policy gradient.
//! - sample 1: logits (ln 3, 0) so pi = (0.75, 0.25); action 1 with old probability 0.2,
//!   ratio 1.25; advantage -1: the unclipped branch (1.25) is the max; its gradient is
//!   `0.5 * 1.25 * (onehot(1) - pi) = (-0.46875, 0.46875)` (0.5 from the mean).
//! - values (1.0, 0.0), old values (0.5, 0.5), returns (2.0, 0.4): sample 0's clipped value
//!   0.7 gives the larger error 1.69 (no gradient), sample 1's unclipped error 0.16 wins
//!   (gradient `0.5 * (0 - 0.4) = -0.2` of `0.5 * mean`).
//! - entropy: ln 2 and 0.562335; its gradient `-pi_j (ln pi_j + H) / 2` is (0, 0) for
//!   sample 0 and (-0.102995, 0.102995) for sample 1.

use burn::tensor::{Device, Int, Tensor, TensorData};
use xlvin_ppo::{LossSettings, ppo_loss};

fn settings(clip_value_loss: bool, normalize_advantages: bool) -> LossSettings {
    LossSettings {
        clip_coef: 0.2,
        clip_value_loss,
        value_coef: 0.5,
        entropy_coef: 0.01,
        normalize_advantages,
    }
}

fn scalar(t: Tensor<1>) -> f64 {
    t.into_data().try_to_vec::<f32>().unwrap()[0] as f64
}

fn vec2(t: Tensor<2>) -> Vec<f32> {
    t.into_data().try_to_vec::<f32>().unwrap()
}

struct Leaves {
    logits: Tensor<2>,
    values: Tensor<1>,
}

fn case(device: &Device, s: &LossSettings) -> (Leaves, xlvin_ppo::PpoLoss) {
    let logits = Tensor::<2>::from_data(
        TensorData::new(vec![0.0f32, 0.0, 3f32.ln(), 0.0], [2, 2]),
        device,
    )
    .require_grad();
    let values =
        Tensor::<1>::from_data(TensorData::new(vec![1.0f32, 0.0], [2]), device).require_grad();
    let f1 = |v: Vec<f32>| Tensor::<1>::from_data(TensorData::new(v, [2]), device);
    let loss = ppo_loss(
        logits.clone(),
        values.clone(),
        Tensor::<1, Int>::from_data(TensorData::new(vec![0i64, 1], [2]), device),
        f1(vec![0.4f32.ln(), 0.2f32.ln()]),
        f1(vec![1.0, -1.0]),
        f1(vec![2.0, 0.4]),
        f1(vec![0.5, 0.5]),
        s,
    );
    (Leaves { logits, values }, loss)
}

#[test]
fn clipped_loss_parts_match_hand_values() {
    let device = Device::flex().autodiff();
    let (_, loss) = case(&device, &settings(true, false));
    let tol = 1e-5;
    assert!((scalar(loss.policy.clone()) - 0.025).abs() < tol);
    assert!((scalar(loss.value.clone()) - 0.4625).abs() < tol);
    let h = (2f64.ln() + 0.562_335_144_618_808_6) / 2.0;
    assert!((scalar(loss.entropy.clone()) - h).abs() < tol);
    let kl = 0.25 - 1.25f64.ln();
    assert!((scalar(loss.approx_kl.clone()) - kl).abs() < tol);
    assert!((scalar(loss.clip_fraction.clone()) - 1.0).abs() < tol);
    let total = 0.025 - 0.01 * h + 0.5 * 0.4625;
    assert!((scalar(loss.total.clone()) - total).abs() < tol);
}

#[test]
fn gradient_flows_only_through_the_unclipped_branches() {
    let device = Device::flex().autodiff();
    let (leaves, loss) = case(&device, &settings(true, false));
    let grads = loss.total.backward();
    let g_logits = vec2(leaves.logits.grad(&grads).unwrap());
    let g_values = leaves
        .values
        .grad(&grads)
        .unwrap()
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    let d_ent = 0.102_995_f32 * 0.01;
    let want = [0.0, 0.0, -0.46875 + d_ent, 0.46875 - d_ent];
    for (g, w) in g_logits.iter().zip(want) {
        assert!((g - w).abs() < 1e-5, "{g_logits:?} vs {want:?}");
    }
    // 0.5 (value coefficient) * (0, -0.2).
    assert!(
        g_values[0].abs() < 1e-6 && (g_values[1] + 0.1).abs() < 1e-6,
        "{g_values:?}"
    );
}

#[test]
fn unclipped_value_loss_and_normalised_advantages() {
    let device = Device::flex().autodiff();
    let (leaves, loss) = case(&device, &settings(false, true));
    // Value loss 0.5 * mean((1 - 2)^2, (0 - 0.4)^2) = 0.5 * 0.58 = 0.29.
    assert!((scalar(loss.value.clone()) - 0.29).abs() < 1e-5);
    // Advantages (1, -1) normalise to (1, -1) / sqrt(2) (Bessel's std): the policy loss
    // becomes (-1.2 + 1.25) / (2 sqrt 2).
    let want = 0.05 / (2.0 * 2f64.sqrt());
    assert!((scalar(loss.policy.clone()) - want).abs() < 1e-5);
    let grads = loss.total.backward();
    let g_values = leaves
        .values
        .grad(&grads)
        .unwrap()
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    // d/dv of 0.5 * 0.5 * mean((v - R)^2) = 0.5 * (v - R) / 2 per sample.
    assert!(
        (g_values[0] + 0.25).abs() < 1e-6 && (g_values[1] + 0.1).abs() < 1e-6,
        "{g_values:?}"
    );
}
