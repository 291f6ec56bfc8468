//! GAE and discounted returns against hand-computed values and a brute-force sum.
#![allow(clippy::needless_range_loop)]

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use xlvin_ppo::{AdvantageEstimator, AdvantageInputs, compute_advantages};

/// Five steps of one lane: a truncation after step 1 (bootstrap from the final
/// observation's value 0.7), a termination at step 3 (never bootstrap; its next value 9.0
/// must be ignored), and a rollout cut after step 4 (bootstrap from 0.5).
struct Example {
    rewards: [f32; 5],
    values: [f32; 5],
    next_values: [f32; 5],
    terminated: [bool; 5],
    ends: [bool; 5],
}

const EX: Example = Example {
    rewards: [1.0, 1.0, 0.0, 2.0, 1.0],
    values: [0.5, 0.6, 0.2, 0.3, 0.4],
    next_values: [0.6, 0.7, 0.3, 9.0, 0.5],
    terminated: [false, false, false, true, false],
    ends: [false, true, false, true, true],
};

fn run(est: AdvantageEstimator, gamma: f64, lambda: f64) -> ([f32; 5], [f32; 5]) {
    let inputs = AdvantageInputs {
        rewards: &EX.rewards,
        values: &EX.values,
        next_values: &EX.next_values,
        terminated: &EX.terminated,
        ends: &EX.ends,
        valid: None,
        lanes: 1,
    };
    let (mut adv, mut ret) = ([0.0; 5], [0.0; 5]);
    compute_advantages(est, gamma, lambda, &inputs, &mut adv, &mut ret).unwrap();
    (adv, ret)
}

fn close(a: &[f32], b: &[f64]) {
    for (x, y) in a.iter().zip(b) {
        assert!((*x as f64 - y).abs() < 1e-5, "{a:?} vs {b:?}");
    }
}

#[test]
fn gae_matches_hand_computation_with_truncation_and_termination() {
    // gamma 0.9, lambda 0.8 (gamma * lambda = 0.72), by hand:
    // t4: delta = 1 + 0.9*0.5 - 0.4 = 1.05                       A = 1.05
    // t3: delta = 2 + 0 - 0.3 = 1.7 (terminated)                   A = 1.7
    // t2: delta = 0 + 0.9*0.3 - 0.2 = 0.07, A = 0.07 + 0.72*1.7  = 1.294
    // t1: delta = 1 + 0.9*0.7 - 0.6 = 1.03 (truncated, cut)        A = 1.03
    // t0: delta = 1 + 0.9*0.6 - 0.5 = 1.04, A = 1.04 + 0.72*1.03 = 1.7816
    let (adv, ret) = run(AdvantageEstimator::Gae, 0.9, 0.8);
    close(&adv, &[1.7816, 1.03, 1.294, 1.7, 1.05]);
    close(&ret, &[2.2816, 1.63, 1.494, 2.0, 1.45]);
}

#[test]
fn discounted_returns_match_hand_computation_and_gae_with_lambda_one() {
    // G4 = 1 + 0.9*0.5 = 1.45; G3 = 2; G2 = 0 + 0.9*2 = 1.8; G1 = 1 + 0.9*0.7 = 1.63;
    // G0 = 1 + 0.9*1.63 = 2.467.
    let (adv, ret) = run(AdvantageEstimator::Discounted, 0.9, 0.0);
    close(&ret, &[2.467, 1.63, 1.8, 2.0, 1.45]);
    close(&adv, &[1.967, 1.03, 1.6, 1.7, 1.05]);
    let (gae_adv, gae_ret) = run(AdvantageEstimator::Gae, 0.9, 1.0);
    close(&gae_adv, &adv.map(f64::from));
    close(&gae_ret, &ret.map(f64::from));
}

#[test]
fn lambda_zero_gives_one_step_td_errors() {
    let (adv, _) = run(AdvantageEstimator::Gae, 0.9, 0.0);
    close(&adv, &[1.04, 1.03, 0.07, 1.7, 1.05]);
}

/// The definition, summed directly: `A_t = sum_k (gamma lambda)^k delta_{t+k}` up to the
/// end of the trajectory.
fn brute_force(lane: &[(f32, f32, f32, bool, bool)], gamma: f64, lambda: f64) -> Vec<f64> {
    let delta: Vec<f64> = lane
        .iter()
        .map(|&(r, v, nv, term, _)| {
            r as f64 + if term { 0.0 } else { gamma * nv as f64 } - v as f64
        })
        .collect();
    (0..lane.len())
        .map(|t| {
            let mut sum = 0.0;
            let mut w = 1.0;
            for k in t..lane.len() {
                sum += w * delta[k];
                if lane[k].4 {
                    break;
                }
                w *= gamma * lambda;
            }
            sum
        })
        .collect()
}

#[test]
fn interleaved_lanes_match_the_definition_on_random_rollouts() {
    let mut rng = StdRng::seed_from_u64(11);
    let (steps, lanes) = (40, 3);
    let mut lane_data = vec![Vec::new(); lanes];
    for (l, data) in lane_data.iter_mut().enumerate() {
        let values: Vec<f32> = (0..=steps).map(|_| rng.random_range(-1.0..1.0)).collect();
        for t in 0..steps {
            let term = rng.random_bool(0.08);
            let trunc = !term && rng.random_bool(0.05);
            let end = term || trunc || t + 1 == steps;
            // Continuing steps bootstrap from the next slot's value; cuts from an
            // independent "final observation" value.
            let nv = if end {
                rng.random_range(-1.0..1.0)
            } else {
                values[t + 1]
            };
            data.push((
                rng.random_range(0.0..2.0) + l as f32,
                values[t],
                nv,
                term,
                end,
            ));
        }
    }
    let n = steps * lanes;
    let f = |k: usize| -> Vec<_> {
        (0..n)
            .map(|i| lane_data[i % lanes][i / lanes])
            .map(|x| [x.0, x.1, x.2][k])
            .collect()
    };
    let (rewards, values, next_values) = (f(0), f(1), f(2));
    let terminated: Vec<bool> = (0..n).map(|i| lane_data[i % lanes][i / lanes].3).collect();
    let ends: Vec<bool> = (0..n).map(|i| lane_data[i % lanes][i / lanes].4).collect();
    let inputs = AdvantageInputs {
        rewards: &rewards,
        values: &values,
        next_values: &next_values,
        terminated: &terminated,
        ends: &ends,
        valid: None,
        lanes,
    };
    let (mut adv, mut ret) = (vec![0.0; n], vec![0.0; n]);
    compute_advantages(
        AdvantageEstimator::Gae,
        0.97,
        0.9,
        &inputs,
        &mut adv,
        &mut ret,
    )
    .unwrap();
    for (l, data) in lane_data.iter().enumerate() {
        let want = brute_force(data, 0.97, 0.9);
        for t in 0..steps {
            let got = adv[t * lanes + l] as f64;
            assert!(
                (got - want[t]).abs() < 1e-4,
                "lane {l} step {t}: {got} vs {}",
                want[t]
            );
            assert!((ret[t * lanes + l] as f64 - want[t] - data[t].1 as f64).abs() < 1e-4);
        }
    }
}

#[test]
fn invalid_slots_are_skipped() {
    // Lane 1 stops after its first (ended) step; its later slots are never filled.
    let rewards = [1.0, 5.0, 1.0, 0.0];
    let values = [0.0; 4];
    let next_values = [0.0; 4];
    let terminated = [false, true, true, false];
    let ends = [false, true, true, false];
    let valid = [true, true, true, false];
    let inputs = AdvantageInputs {
        rewards: &rewards,
        values: &values,
        next_values: &next_values,
        terminated: &terminated,
        ends: &ends,
        valid: Some(&valid),
        lanes: 2,
    };
    let (mut adv, mut ret) = ([0.0f32; 4], [7.0f32; 4]);
    compute_advantages(
        AdvantageEstimator::Gae,
        0.5,
        1.0,
        &inputs,
        &mut adv,
        &mut ret,
    )
    .unwrap();
    assert_eq!(adv[..3], [1.5, 5.0, 1.0]);
    assert_eq!(ret[3], 7.0, "an invalid slot is left untouched");
}
