//! VIN's recurrence is value iteration: with hand-set weights, one VIN iteration is one
//! Bellman backup of a deterministic grid MDP, checked against a plain-loop value
//! iteration.
//!
//! The MDP: states are the cells of an `N x N` grid; action `a` moves by
//! `MOVE_DELTAS[a]` (`xlvin-maze`'s order) whatever the walls; the reward of acting in `s`
//! is `r(s) = WALL * wall(s) + GOAL * goal(s) + STEP`; a move off the grid reaches an
//! absorbing state of value 0 (the VIN's zero padding). Value iteration from `v_0 = 0`:
//! `v_{t+1}(s) = max_a r(s) + gamma v_t(s + d_a)`.
//!
//! The weights that make the VIN compute it: `h` copies walls and goal to two channels and
//! puts a constant 1 (its bias) in a third; `r` is `[WALL, GOAL, STEP]`; `W_r` (`q`) is the
//! centre tap for every action channel; `W_v` (`w`) of channel `a` is `gamma` at the
//! kernel position of `d_a` (convolutions are cross-correlations: tap `(1 + dr, 1 + dc)`
//! reads the cell `(row + dr, col + dc)`).
//!
//! Those kernels have L1 norm `gamma < 1`, so a VIN with `bounded_operator` computes the
//! same value iteration; with kernels past the bound it scales each one and caps the
//! values' growth (`a_bounded_w_v_...` tests).

mod common;

use burn::prelude::*;
use common::{
    Lcg, assert_bounded_values, assert_matches_loops, max_abs, one_observation, random_maze, set,
    to_vec,
};
use xlvin_maze::grid::MOVE_DELTAS;
use xlvin_planners::VinMaps;
use xlvin_planners::{Vin, VinConfig};
use xlvin_ppo::ActorCritic;

const N: usize = 6;
const GAMMA: f32 = 0.9;
const WALL: f32 = -2.0;
const GOAL: f32 = 1.0;
const STEP: f32 = -0.1;

/// Index of `[o, i, kr, kc]` in a `[_, c_in, 3, 3]` kernel.
fn tap(o: usize, i: usize, c_in: usize, kr: usize, kc: usize) -> usize {
    ((o * c_in + i) * 3 + kr) * 3 + kc
}

/// A VIN whose iterations are Bellman backups of the grid MDP with `actions` moves (with
/// its `W_v` kernels bounded to norm 1 when `bounded`).
fn value_iteration_vin(k: usize, actions: usize, bounded: bool) -> Vin {
    let device = Device::flex();
    let mut vin = VinConfig::new(N, actions)
        .with_k(k)
        .with_hidden_channels(3)
        .with_q_channels(actions)
        .with_bounded_operator(bounded)
        .with_seed(1)
        .init(&device);
    let mut h = vec![0.0; 3 * 2 * 9];
    h[tap(0, 0, 2, 1, 1)] = 1.0; // channel 0 = walls
    h[tap(1, 1, 2, 1, 1)] = 1.0; // channel 1 = goal
    vin.h.weight = set(vin.h.weight, h);
    vin.h.bias = vin.h.bias.map(|b| set(b, vec![0.0, 0.0, 1.0])); // channel 2 = 1
    vin.r.weight = set(vin.r.weight, vec![WALL, GOAL, STEP]);
    let mut w_r = vec![0.0; actions * 9];
    let mut w_v = vec![0.0; actions * 9];
    for (a, &(dr, dc)) in MOVE_DELTAS.iter().take(actions).enumerate() {
        w_r[tap(a, 0, 1, 1, 1)] = 1.0;
        w_v[tap(a, 0, 1, (1 + dr) as usize, (1 + dc) as usize)] = GAMMA;
    }
    vin.q.weight = set(vin.q.weight, w_r);
    vin.w.weight = set(vin.w.weight, w_v);
    vin
}

/// `v_t(s + d_a)`, 0 off the grid.
fn next_value(v: &[f64], s: usize, (dr, dc): (isize, isize)) -> f64 {
    let (r, c) = ((s / N) as isize + dr, (s % N) as isize + dc);
    if r < 0 || c < 0 || r >= N as isize || c >= N as isize {
        0.0
    } else {
        v[r as usize * N + c as usize]
    }
}

/// Rewards, `v_K` and `Q_{K+1}(a, s)` of plain value iteration.
fn hand_value_iteration(
    walls: &[bool],
    goal: usize,
    k: usize,
    actions: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let gamma = GAMMA as f64;
    let reward: Vec<f64> = (0..N * N)
        .map(|s| {
            let wall = if walls[s] { 1.0 } else { 0.0 };
            let at_goal = if s == goal { 1.0 } else { 0.0 };
            WALL as f64 * wall + GOAL as f64 * at_goal + STEP as f64
        })
        .collect();
    let moves = &MOVE_DELTAS[..actions];
    let mut v = vec![0.0f64; N * N];
    for _ in 0..k {
        v = (0..N * N)
            .map(|s| {
                moves
                    .iter()
                    .map(|&d| reward[s] + gamma * next_value(&v, s, d))
                    .fold(f64::NEG_INFINITY, f64::max)
            })
            .collect();
    }
    let mut q = vec![0.0f64; actions * N * N];
    for (a, &d) in moves.iter().enumerate() {
        for s in 0..N * N {
            q[a * N * N + s] = reward[s] + gamma * next_value(&v, s, d);
        }
    }
    (reward, v, q)
}

fn assert_close(what: &str, got: &[f32], want: &[f64]) {
    assert_matches_loops("VIN", what, got, want);
}

fn check(k: usize, actions: usize, seed: u64) {
    check_vin(k, actions, seed, false);
}

fn check_vin(k: usize, actions: usize, seed: u64, bounded: bool) {
    let vin = value_iteration_vin(k, actions, bounded);
    let mut g = Lcg::new(seed);
    let (walls, agent, goal) = random_maze(N, &mut g);
    let obs = one_observation(N, &walls, agent, goal);
    let maps = vin.maps(obs.clone());
    let (reward, v, q) = hand_value_iteration(&walls, goal, k, actions);
    assert_close("reward", &to_vec(maps.reward), &reward);
    assert_close("v_K", &to_vec(maps.value), &v);
    assert_close("Q_{K+1}", &to_vec(maps.q.clone()), &q);
    // The policy reads Q_{K+1} at the agent's cell.
    let fc = to_vec(vin.fc.weight.val()); // [l_q, actions], row-major
    let psi: Vec<f64> = (0..actions).map(|a| q[a * N * N + agent]).collect();
    let logits: Vec<f64> = (0..actions)
        .map(|j| {
            (0..actions)
                .map(|i| psi[i] * fc[i * actions + j] as f64)
                .sum()
        })
        .collect();
    assert_close("logits", &to_vec(vin.forward(obs).logits), &logits);
}

#[test]
fn one_vin_iteration_is_one_bellman_backup_of_the_grid_mdp() {
    check(1, 8, 3);
}

#[test]
fn k_vin_iterations_equal_k_steps_of_value_iteration_on_eight_moves() {
    for (k, seed) in [(2, 4), (5, 5), (12, 6)] {
        check(k, 8, seed);
    }
}

#[test]
fn k_vin_iterations_equal_k_steps_of_value_iteration_on_four_moves() {
    check(7, 4, 7);
}

#[test]
fn a_bounded_w_v_leaves_value_iteration_exact() {
    for (k, actions, seed) in [(1, 8, 3), (12, 8, 6), (7, 4, 7)] {
        check_vin(k, actions, seed, true);
    }
}

/// Two VINs of the same weights, `W_v` drawn from `U(-3, 3)` (most kernels' L1 norm far
/// above `b`), one with its kernels bounded to `b`; their maps on one random maze, the
/// raw and the bounded `W_v`, and `max_a sum |W_r[a]|`.
fn bounded_and_raw(b: f32, k: usize) -> (VinMaps, VinMaps, Vec<f32>, Vec<f32>, f64) {
    let device = Device::flex();
    let config = VinConfig::new(N, 8).with_k(k).with_seed(3);
    let mut g = Lcg::new(11);
    let l_q = config.q_channels;
    let w_v: Vec<f32> = (0..l_q * 9).map(|_| 3.0 * g.signed()).collect();
    let mut raw = config.clone().init(&device);
    raw.w.weight = set(raw.w.weight, w_v.clone());
    let mut bounded = config
        .with_bounded_operator(true)
        .with_operator_bound(b)
        .init(&device);
    bounded.w.weight = set(bounded.w.weight, w_v);
    let (walls, agent, goal) = random_maze(N, &mut g);
    let obs = one_observation(N, &walls, agent, goal);
    let w_r = to_vec(bounded.q.weight.val()); // [l_q, 1, 3, 3]
    let w_r_norm = w_r
        .chunks(9)
        .map(|kernel| kernel.iter().map(|x| f64::from(x.abs())).sum::<f64>())
        .fold(0.0, f64::max);
    (
        raw.maps(obs.clone()),
        bounded.maps(obs),
        to_vec(raw.operator()),
        to_vec(bounded.operator()),
        w_r_norm,
    )
}

#[test]
fn a_bounded_w_v_scales_kernels_past_the_bound_and_caps_the_values_growth() {
    let k = 12;
    for b in [1.0f32, 1.5] {
        let (raw_maps, maps, w_raw, w, w_r_norm) = bounded_and_raw(b, k);
        // Kernel a of the bounded W_v is the raw kernel over max(1, its L1 norm / b).
        let b = f64::from(b);
        let mut scaled = 0;
        for (a, (kernel, got)) in w_raw.chunks(9).zip(w.chunks(9)).enumerate() {
            let norm: f64 = kernel.iter().map(|x| f64::from(x.abs())).sum();
            let want: Vec<f64> = kernel
                .iter()
                .map(|&x| f64::from(x) / (norm / b).max(1.0))
                .collect();
            assert_close(&format!("bounded W_v kernel {a} (b = {b})"), got, &want);
            scaled += usize::from(norm > b);
        }
        let l_q = w_raw.len() / 9;
        assert!(
            scaled >= l_q / 2,
            "only {scaled} of {l_q} kernels exceed norm {b}: weak test"
        );

        // |v_1| <= max |W_r * r| <= max_a sum |W_r[a]| max |r| =: c and |v_t| <= c + b
        // |v_{t-1}|, so |v_K| <= c sum_{j < K} b^j; the unbounded VIN of the same weights
        // is past it.
        let r_max = max_abs(&to_vec(maps.reward));
        let bound = w_r_norm * r_max * (0..k).map(|j| b.powi(j as i32)).sum::<f64>();
        assert_bounded_values(&to_vec(raw_maps.value), &to_vec(maps.value), bound, b);
    }
}

#[test]
fn an_unbounded_vin_applies_its_w_v_as_trained() {
    let (_, _, w_raw, _, _) = bounded_and_raw(1.0, 2);
    let device = Device::flex();
    let mut vin = VinConfig::new(N, 8).with_seed(3).init(&device);
    vin.w.weight = set(vin.w.weight, w_raw.clone());
    assert_eq!(to_vec(vin.operator()), w_raw);
}
