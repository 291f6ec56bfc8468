//! Value iteration against independent solutions: exhaustive policy evaluation (solving
//! the linear Bellman equations of every deterministic policy) and the Bellman
//! optimality residual, on all three generators.

use proptest::prelude::*;
use rand::{SeedableRng, rngs::StdRng};
use xlvin_graph::{
    CartPoleTree, ErdosRenyi, GraphKind, Mdp, RandomDeterministic, ViConfig, value_iteration,
};

/// Solves `(I - gamma P_pi) v = r_pi` by Gaussian elimination with partial pivoting.
#[allow(clippy::needless_range_loop)]
fn evaluate_policy(m: &Mdp, policy: &[usize], gamma: f64) -> Vec<f64> {
    let n = m.num_states();
    let mut a = vec![vec![0.0; n + 1]; n];
    for s in 0..n {
        a[s][s] += 1.0;
        let (succ, probs) = m.successors(s, policy[s]);
        for (&s2, &p) in succ.iter().zip(probs) {
            a[s][s2] -= gamma * p;
        }
        a[s][n] = m.reward(s, policy[s]);
    }
    for c in 0..n {
        let piv = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, piv);
        for r in 0..n {
            if r != c {
                let f = a[r][c] / a[c][c];
                for k in c..=n {
                    a[r][k] -= f * a[c][k];
                }
            }
        }
    }
    (0..n).map(|s| a[s][n] / a[s][s]).collect()
}

/// `v*` by enumerating every deterministic policy (`A^S` of them).
fn brute_force_optimum(m: &Mdp, gamma: f64) -> Vec<f64> {
    let (s, a) = (m.num_states(), m.num_actions());
    let mut best = vec![f64::NEG_INFINITY; s];
    let mut policy = vec![0; s];
    for code in 0..a.pow(s as u32) {
        let mut c = code;
        for p in policy.iter_mut() {
            *p = c % a;
            c /= a;
        }
        let v = evaluate_policy(m, &policy, gamma);
        // The optimal policy dominates every other one state-wise.
        for (b, x) in best.iter_mut().zip(v) {
            *b = b.max(x);
        }
    }
    best
}

fn tight() -> ViConfig {
    ViConfig {
        gamma: 0.9,
        tol: 1e-11,
        max_steps: 2000,
    }
}

#[test]
fn vi_matches_exhaustive_policy_search_on_small_random_graphs() {
    let mut rng = StdRng::seed_from_u64(11);
    for kind in [
        GraphKind::Random(RandomDeterministic {
            num_states: 5,
            num_actions: 3,
        }),
        GraphKind::ErdosRenyi(ErdosRenyi {
            num_states: 5,
            num_actions: 3,
            edge_prob: 0.5,
            ..Default::default()
        }),
    ] {
        for _ in 0..5 {
            let m = kind.generate(&mut rng).unwrap();
            let tr = value_iteration(&m, &tight()).unwrap();
            let bf = brute_force_optimum(&m, 0.9);
            for (x, y) in tr.last().iter().zip(&bf) {
                assert!((x - y).abs() < 1e-8, "VI {x} vs exhaustive {y}");
            }
            // The greedy policy of v* is optimal: evaluating it gives v*.
            let pi = m.greedy_policy(tr.last(), 0.9);
            let v_pi = evaluate_policy(&m, &pi, 0.9);
            assert!(v_pi.iter().zip(&bf).all(|(x, y)| (x - y).abs() < 1e-8));
        }
    }
}

#[test]
fn cartpole_tree_values_count_surviving_steps() {
    // In a tree the optimal value is the best discounted count of surviving transitions,
    // computed here by a bottom-up recursion independent of VI.
    let t = CartPoleTree {
        depth: 8,
        ..Default::default()
    };
    let m = t.generate(&mut StdRng::seed_from_u64(2)).unwrap();
    let mut v = vec![0.0; m.num_states()];
    for s in (0..m.num_states()).rev() {
        let kids: Vec<usize> = (0..2).map(|a| m.successors(s, a).0[0]).collect();
        if kids[0] != s {
            v[s] = (0..2)
                .map(|a| m.reward(s, a) + 0.9 * v[kids[a]])
                .fold(f64::NEG_INFINITY, f64::max);
        }
    }
    let tr = value_iteration(&m, &tight()).unwrap();
    assert!(tr.converged);
    assert!(tr.last().iter().zip(&v).all(|(x, y)| (x - y).abs() < 1e-9));
    // A tree of depth D converges exactly in at most D + 1 updates.
    assert!(tr.steps() <= t.depth + 2);
}

#[test]
fn default_settings_converge_within_tolerance() {
    let m = RandomDeterministic::default()
        .generate(&mut StdRng::seed_from_u64(0))
        .unwrap();
    let tr = value_iteration(&m, &ViConfig::default()).unwrap();
    assert!(tr.converged);
    let (a, b) = (tr.iterate(tr.steps() - 1), tr.last());
    assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-4));
    // gamma-contraction: the distance to the fixed point shrinks by >= gamma each step.
    let mut prev = f64::INFINITY;
    for t in 0..tr.steps() {
        let d = tr
            .iterate(t)
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(d <= prev * 0.9 + 1e-12);
        prev = d;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// The last iterate satisfies Bellman optimality and the union of graphs is solved
    /// graph by graph.
    #[test]
    fn bellman_optimality_holds_and_union_solves_each_graph(seed in 0u64..1000, s in 1usize..30, a in 1usize..6) {
        let mut rng = StdRng::seed_from_u64(seed);
        let g1 = ErdosRenyi { num_states: s, num_actions: a, edge_prob: 0.3, ..Default::default() }.generate(&mut rng).unwrap();
        let g2 = RandomDeterministic { num_states: s + 3, num_actions: a }.generate(&mut rng).unwrap();
        let t1 = value_iteration(&g1, &tight()).unwrap();
        let q = g1.q_values(t1.last(), 0.9);
        for st in 0..s {
            let best = q[st * a..(st + 1) * a].iter().copied().fold(f64::NEG_INFINITY, f64::max);
            prop_assert!((best - t1.last()[st]).abs() < 1e-9);
        }
        let t2 = value_iteration(&g2, &tight()).unwrap();
        let u = Mdp::union(&[g1, g2]).unwrap();
        let tu = value_iteration(&u.mdp, &tight()).unwrap();
        let (r1, r2) = (u.graph_states(0), u.graph_states(1));
        prop_assert!(tu.last()[r1].iter().zip(t1.last()).all(|(x, y)| (x - y).abs() < 1e-8));
        prop_assert!(tu.last()[r2].iter().zip(t2.last()).all(|(x, y)| (x - y).abs() < 1e-8));
    }
}
