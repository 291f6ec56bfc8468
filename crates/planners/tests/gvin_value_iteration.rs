//! GVIN's recurrence is value iteration on the maze's move graph: its directional kernel
//! against values by hand, its edges against the maze crate's move rule, and, with
//! hand-set weights, its `K` iterations against a plain-loop value iteration.
//!
//! The MDP: the nodes are the cells of an `N x N` maze; action `a` moves by
//! `MOVE_DELTAS[a]` where `xlvin_maze::grid::Grid::try_move` allows it from a free cell,
//! and earns the reward of the node it enters, `r(j) = GOAL goal(j) + STEP`; a move that is
//! not an edge of the graph contributes 0 (GVIN's `P_ij = 0` off the edges). Value
//! iteration from `v_0 = 0`: `v_t(i) = max_a q_t(a, i)`, `q_t(a, i) = r(i + d_a) + gamma
//! v_{t-1}(i + d_a)` on an edge, else 0.
//!
//! The weights that make the GVIN compute it: `f_R` is `[0, GOAL]` with bias `STEP`, one Q
//! channel per move, `L` = the number of moves and `w = K^-1` (solved here in f64), so
//! that `P = w K` is the identity: channel `a` reads the neighbour along move `a`.

mod common;

use burn::prelude::*;
use common::{
    Lcg, assert_bounded_values, assert_matches_loops, max_abs, one_observation, random_maze, set,
    to_vec,
};
use xlvin_maze::grid::{Cell, Grid, MOVE_DELTAS};
use xlvin_planners::gvin::{directional_kernel, move_angle};
use xlvin_planners::{Gvin, GvinConfig};
use xlvin_ppo::ActorCritic;

const N: usize = 6;
const GAMMA: f32 = 0.9;
const GOAL: f32 = 1.0;
const STEP: f32 = -0.1;

#[test]
fn the_directional_kernel_equals_its_formula_at_hand_picked_angles() {
    // Moves: N (pi/2), E (0), S (3 pi/2), W (pi), NE (pi/4), ...
    assert!((move_angle((-1, 0)) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert!(move_angle((0, 1)).abs() < 1e-12);
    assert!((move_angle((-1, 1)) - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    let k = directional_kernel(8, 8, 4); // [L = 8, moves = 8]
    let at = |l: usize, m: usize| k[l * 8 + m];
    // Reference direction l = 2 is north (pi/2): N gives 1, E and W ((1 + 0) / 2)^4 =
    // 1/16, S 0, NE ((1 + cos(pi/4)) / 2)^4.
    assert!((at(2, 0) - 1.0).abs() < 1e-7);
    assert!((at(2, 1) - 0.0625).abs() < 1e-7);
    assert!((at(2, 3) - 0.0625).abs() < 1e-7);
    assert!(at(2, 2).abs() < 1e-7);
    let ne = ((1.0 + std::f64::consts::FRAC_1_SQRT_2) / 2.0).powi(4) as f32;
    assert!((at(2, 4) - ne).abs() < 1e-7);
    // t = 1 on 4 directions: (1 + cos) / 2.
    let k1 = directional_kernel(4, 4, 1); // theta_l = 0, pi/2, pi, 3 pi/2
    assert!((k1[0] - 0.5).abs() < 1e-7); // l = east, move N
    assert!((k1[1] - 1.0).abs() < 1e-7); // l = east, move E
    assert!(k1[3].abs() < 1e-7); // l = east, move W
}

/// `a^-1` of a square row-major matrix, by Gauss-Jordan elimination with partial pivoting.
fn inverse(a: &[f64], n: usize) -> Vec<f64> {
    let mut m: Vec<f64> = a.to_vec();
    let mut inv: Vec<f64> = (0..n * n)
        .map(|i| if i / n == i % n { 1.0 } else { 0.0 })
        .collect();
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&x, &y| m[x * n + col].abs().total_cmp(&m[y * n + col].abs()))
            .unwrap();
        assert!(m[pivot * n + col].abs() > 1e-9, "singular kernel");
        for j in 0..n {
            m.swap(col * n + j, pivot * n + j);
            inv.swap(col * n + j, pivot * n + j);
        }
        let p = m[col * n + col];
        for j in 0..n {
            m[col * n + j] /= p;
            inv[col * n + j] /= p;
        }
        for row in (0..n).filter(|&r| r != col) {
            let f = m[row * n + col];
            for j in 0..n {
                m[row * n + j] -= f * m[col * n + j];
                inv[row * n + j] -= f * inv[col * n + j];
            }
        }
    }
    inv
}

/// A GVIN whose iterations are Bellman backups of the maze's move graph.
/// `bounded` selects [`GvinConfig::bounded_operator`], which leaves this GVIN as it is: the
/// identity's rows have norm 1.
fn value_iteration_gvin(k: usize, moves: usize, bounded: bool) -> Gvin {
    let device = Device::flex();
    let mut gvin = GvinConfig::new(N, moves)
        .with_k(k)
        .with_q_channels(moves)
        .with_directions(moves)
        .with_gamma(GAMMA)
        .with_bounded_operator(bounded)
        .with_seed(1)
        .init(&device);
    gvin.reward.weight = set(gvin.reward.weight, vec![0.0, GOAL]);
    gvin.reward.bias = gvin.reward.bias.map(|b| set(b, vec![STEP]));
    // w K = I: w = K^-1, K being [L, moves] = [moves, moves].
    let kernel: Vec<f64> = directional_kernel(moves, moves, GvinConfig::DEFAULT_SHARPNESS)
        .into_iter()
        .map(f64::from)
        .collect();
    let w = inverse(&kernel, moves)
        .into_iter()
        .map(|x| x as f32)
        .collect();
    gvin.w = set(gvin.w, w);
    gvin
}

/// The legal moves of the maze, by the maze crate's rule: `legal[a * N^2 + s]`.
fn legal_moves(walls: &[bool], moves: usize) -> Vec<bool> {
    let grid = Grid::from_walls(N, walls.to_vec()).unwrap();
    let mut legal = vec![false; moves * N * N];
    for a in 0..moves {
        for s in 0..N * N {
            legal[a * N * N + s] = !walls[s] && grid.try_move(Cell::from_index(s, N), a).is_some();
        }
    }
    legal
}

/// Rewards, `v_K` and `Q_K(a, s)` of plain value iteration on the move graph.
fn hand_value_iteration(
    walls: &[bool],
    goal: usize,
    k: usize,
    moves: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let gamma = GAMMA as f64;
    let reward: Vec<f64> = (0..N * N)
        .map(|s| if s == goal { GOAL as f64 } else { 0.0 } + STEP as f64)
        .collect();
    let legal = legal_moves(walls, moves);
    let target = |s: usize, a: usize| {
        let (dr, dc) = MOVE_DELTAS[a];
        ((s / N) as isize + dr) as usize * N + ((s % N) as isize + dc) as usize
    };
    let mut v = vec![0.0f64; N * N];
    let mut q = vec![0.0f64; moves * N * N];
    for _ in 0..k {
        for a in 0..moves {
            for s in 0..N * N {
                q[a * N * N + s] = if legal[a * N * N + s] {
                    let j = target(s, a);
                    reward[j] + gamma * v[j]
                } else {
                    0.0
                };
            }
        }
        v = (0..N * N)
            .map(|s| {
                (0..moves)
                    .map(|a| q[a * N * N + s])
                    .fold(f64::NEG_INFINITY, f64::max)
            })
            .collect();
    }
    (reward, v, q)
}

fn assert_close(what: &str, got: &[f32], want: &[f64]) {
    assert_matches_loops("GVIN", what, got, want);
}

fn check(k: usize, moves: usize, seed: u64, bounded: bool) {
    let gvin = value_iteration_gvin(k, moves, bounded);
    let mut g = Lcg::new(seed);
    let (walls, agent, goal) = random_maze(N, &mut g);
    let obs = one_observation(N, &walls, agent, goal);
    let maps = gvin.maps(obs.clone());
    let legal: Vec<f64> = legal_moves(&walls, moves)
        .into_iter()
        .map(|l| if l { 1.0 } else { 0.0 })
        .collect();
    assert_close("edges", &to_vec(maps.edges), &legal);
    let identity: Vec<f64> = (0..moves * moves)
        .map(|i| if i / moves == i % moves { 1.0 } else { 0.0 })
        .collect();
    assert_close("P = w K", &to_vec(maps.operator), &identity);
    let (reward, v, q) = hand_value_iteration(&walls, goal, k, moves);
    assert_close("reward", &to_vec(maps.reward), &reward);
    assert_close("v_K", &to_vec(maps.value), &v);
    assert_close("Q_K", &to_vec(maps.q), &q);
    // The policy reads Q_K at the agent's node.
    let fc = to_vec(gvin.fc.weight.val()); // [l_q, actions], row-major
    let psi: Vec<f64> = (0..moves).map(|a| q[a * N * N + agent]).collect();
    let logits: Vec<f64> = (0..moves)
        .map(|j| (0..moves).map(|i| psi[i] * fc[i * moves + j] as f64).sum())
        .collect();
    assert_close("logits", &to_vec(gvin.forward(obs).logits), &logits);
}

#[test]
fn one_gvin_iteration_is_one_bellman_backup_over_the_legal_moves() {
    check(1, 8, 3, false);
}

#[test]
fn k_gvin_iterations_equal_k_steps_of_value_iteration_on_eight_moves() {
    for (k, seed) in [(2, 4), (5, 5), (12, 6)] {
        check(k, 8, seed, false);
    }
}

#[test]
fn a_bounded_operator_leaves_value_iteration_exact() {
    check(12, 8, 6, true);
    check(7, 4, 7, true);
}

#[test]
fn k_gvin_iterations_equal_k_steps_of_value_iteration_on_four_moves() {
    check(7, 4, 7, false);
}

#[test]
fn a_bounded_operator_scales_rows_past_norm_one_and_keeps_the_values_within_the_contraction_bound()
{
    check_bounded_rows(1.0);
}

#[test]
fn a_bound_above_one_scales_rows_past_it_and_caps_the_values_growth() {
    check_bounded_rows(1.5);
}

/// A GVIN with [`GvinConfig::operator_bound`] `b` against the unbounded GVIN of the same
/// weights: each bounded row is the raw row over `max(1, norm / b)`, and
/// `max |v_K| <= b max |r| sum_{j < K} (b gamma)^j` (the contraction bound
/// `max |r| (1 - gamma^K) / (1 - gamma)` at `b = 1`), which the unbounded GVIN exceeds
/// more than tenfold.
fn check_bounded_rows(b: f32) {
    // The same weights in both networks: kernel weights drawn from U(-3, 3), so that most
    // rows of P = w K have L1 norm above b and the unbounded iterations grow.
    let (n, k, moves) = (6, 20, 8);
    let device = Device::flex();
    let config = GvinConfig::new(n, moves).with_k(k).with_seed(3);
    let mut g = Lcg::new(11);
    let [l_q, l] = [config.q_channels, config.directions];
    let w: Vec<f32> = (0..l_q * l).map(|_| 3.0 * g.signed()).collect();
    let mut raw = config.clone().init(&device);
    raw.w = set(raw.w, w.clone());
    let mut bounded = config
        .clone()
        .with_bounded_operator(true)
        .with_operator_bound(b)
        .init(&device);
    bounded.w = set(bounded.w, w);
    let (walls, agent, goal) = random_maze(n, &mut g);
    let obs = one_observation(n, &walls, agent, goal);
    let (raw_maps, maps) = (raw.maps(obs.clone()), bounded.maps(obs));

    // Row a of the bounded operator is row a of w K divided by max(1, its L1 norm / b).
    let b = f64::from(b);
    let (p_raw, p) = (to_vec(raw_maps.operator), to_vec(maps.operator));
    let mut scaled = 0;
    for a in 0..l_q {
        let row = &p_raw[a * moves..(a + 1) * moves];
        let norm: f64 = row.iter().map(|x| f64::from(x.abs())).sum();
        let want: Vec<f64> = row
            .iter()
            .map(|&x| f64::from(x) / (norm / b).max(1.0))
            .collect();
        assert_close(
            &format!("bounded row {a} (b = {b})"),
            &p[a * moves..(a + 1) * moves],
            &want,
        );
        scaled += usize::from(norm > b);
    }
    assert!(
        scaled >= l_q / 2,
        "only {scaled} of {l_q} rows exceed norm {b}: weak test"
    );

    // |v_t| <= b max |r| sum_{j < t} (b gamma)^j (induction: |q_t| <= sum_m |P[a, m]|
    // (|r| + gamma |v_{t-1}|) <= b (|r| + gamma |v_{t-1}|)), and the unbounded GVIN of the
    // same weights is past it.
    let gamma = f64::from(config.gamma);
    let r_max = max_abs(&to_vec(maps.reward));
    let bound = b * r_max * (0..k).map(|j| (b * gamma).powi(j as i32)).sum::<f64>();
    assert_bounded_values(&to_vec(raw_maps.value), &to_vec(maps.value), bound, b);
}

#[test]
fn gvin_edges_follow_the_corner_rule_on_a_hand_made_maze() {
    // . # .
    // . . #
    // . . .
    // From the centre (1, 1): NE (0, 2) is free, but N (0, 1) and E (1, 2) are both walls:
    // squeezing between them is illegal. From (2, 1), NE (1, 2) is a wall.
    let n = 3;
    let mut walls = vec![false; 9];
    walls[1] = true; // (0, 1)
    walls[5] = true; // (1, 2)
    let gvin = GvinConfig::new(n, 8).init(&Device::flex());
    let edges = to_vec(gvin.maps(one_observation(n, &walls, 0, 8)).edges); // [1, 8, 3, 3]
    let edge = |m: usize, r: usize, c: usize| edges[m * 9 + r * n + c];
    let (north, east, ne, nw, se) = (0, 1, 4, 7, 5);
    assert_eq!(edge(north, 1, 1), 0.0, "N into a wall");
    assert_eq!(edge(east, 1, 1), 0.0, "E into a wall");
    assert_eq!(edge(ne, 1, 1), 0.0, "NE between two walls");
    assert_eq!(edge(nw, 1, 1), 1.0, "NW past one wall's corner");
    assert_eq!(edge(se, 1, 1), 1.0, "SE into the open");
    assert_eq!(edge(ne, 2, 1), 0.0, "NE into a wall");
    assert_eq!(edge(north, 0, 0), 0.0, "N off the grid");
    assert_eq!(edge(east, 0, 1), 0.0, "nothing leaves a wall");
}

#[test]
fn the_positive_goal_init_starts_the_reward_at_zero_on_free_cells_and_above_zero_on_the_goal() {
    let mut g = Lcg::new(11);
    let (walls, agent, goal) = random_maze(N, &mut g);
    let wall = walls.iter().position(|&w| w).expect("a wall in the maze");
    let free = (0..N * N)
        .find(|&i| !walls[i] && i != goal)
        .expect("a free cell");
    let obs = one_observation(N, &walls, agent, goal);
    let mut drawn_below_zero = 0;
    for seed in 0..16 {
        let drawn = GvinConfig::new(N, 8).with_seed(seed).init(&Device::flex());
        let started = GvinConfig::new(N, 8)
            .with_seed(seed)
            .with_positive_goal_init(true)
            .init(&Device::flex());
        let [w_walls, w_goal] = to_vec(drawn.reward.weight.val())[..] else {
            panic!("f_R has two weights")
        };
        let bias = to_vec(drawn.reward.bias.as_ref().unwrap().val())[0];
        assert_eq!(
            to_vec(started.reward.weight.val()),
            vec![w_walls, w_goal.abs()],
            "seed {seed}: the walls' weight as drawn, the goal's made non-negative"
        );
        assert_eq!(
            to_vec(started.reward.bias.as_ref().unwrap().val()),
            vec![0.0]
        );
        // Everything else is the drawn network's.
        assert_eq!(
            to_vec(started.w.val()),
            to_vec(drawn.w.val()),
            "seed {seed}"
        );
        assert_eq!(
            to_vec(started.fc.weight.val()),
            to_vec(drawn.fc.weight.val())
        );
        assert_eq!(
            to_vec(started.critic.weight.val()),
            to_vec(drawn.critic.weight.val())
        );
        // On the maze: 0 on a free cell, |w_goal| > 0 on the goal, w_walls on a wall.
        let r = to_vec(started.maps(obs.clone()).reward); // [1, N, N]
        assert_eq!((r[free], r[goal], r[wall]), (0.0, w_goal.abs(), w_walls));
        assert!(r[goal] > 0.0, "seed {seed}");
        let r_drawn = to_vec(drawn.maps(obs.clone()).reward);
        assert!((r_drawn[goal] - (bias + w_goal)).abs() < 1e-6);
        drawn_below_zero += usize::from(r_drawn[goal] < 0.0);
    }
    assert!(
        drawn_below_zero > 0,
        "weak test: no seed drew a goal reward below 0"
    );
    // The edited parameters still train.
    let device = Device::flex().autodiff();
    let started = GvinConfig::new(N, 8)
        .with_positive_goal_init(true)
        .init(&device);
    assert!(started.reward.weight.val().is_require_grad());
    assert!(
        started
            .reward
            .bias
            .as_ref()
            .unwrap()
            .val()
            .is_require_grad()
    );
}
