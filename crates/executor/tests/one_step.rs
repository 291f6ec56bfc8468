//! The pretraining model's wiring checked against exact value iteration: with weights set
//! by hand so that the network computes `max_a [R(s,a) + gamma v(T(s,a))] - v(s)` exactly,
//! its one-step output and its rollout must equal exact VI on tiny deterministic graphs.
//! This exercises the gather of senders, the message, the max over actions and the decoder.

use burn::module::Param;
use burn::tensor::{Device, Tensor, TensorData};
use rand::{SeedableRng, rngs::StdRng};
use xlvin_executor::{
    Aggregation, ExecutorModel, ExecutorModelConfig, GraphBatch, ProcessorConfig,
};
use xlvin_graph::{Mdp, RandomDeterministic, ViConfig, bellman_update, value_iteration};

const GAMMA: f64 = 0.9;
const OFFSET: f32 = 100.0; // keeps the Q-carrying message positive through the ReLU

fn mat(rows: usize, cols: usize, entries: &[(usize, usize, f32)], d: &Device) -> Param<Tensor<2>> {
    let mut v = vec![0.0f32; rows * cols];
    for &(r, c, x) in entries {
        v[r * cols + c] = x;
    }
    Param::from_tensor(Tensor::from_data(TensorData::new(v, [rows, cols]), d))
}

fn vec1(v: Vec<f32>, d: &Device) -> Param<Tensor<1>> {
    let n = v.len();
    Param::from_tensor(Tensor::from_data(TensorData::new(v, [n]), d))
}

/// k = 4: x = [v, R, 0, 0]; message dim 2 = 0.9 v(s') + R(s, a) + OFFSET; after the
/// update and max over actions dim 2 = max_a Q + OFFSET, dim 0 = v(s); the decoder
/// returns dim2 - dim0 - OFFSET. Row-vector convention: `y = x W + b`, `W` is `[in, out]`.
fn vi_model(d: &Device) -> ExecutorModel {
    let pc = ProcessorConfig {
        latent: 4,
        edge_dim: 2,
        aggregation: Aggregation::Max,
        message_relu: true,
        layer_norm: false,
    };
    let mut m = ExecutorModelConfig::new(pc).init(d);
    m.encoder.weight = mat(2, 4, &[(0, 0, 1.0), (1, 1, 1.0)], d);
    m.encoder.bias = Some(vec1(vec![0.0; 4], d));
    m.processor.sender.weight = mat(4, 4, &[(0, 2, GAMMA as f32)], d);
    m.processor.sender.bias = Some(vec1(vec![0.0, 0.0, OFFSET, 0.0], d));
    m.processor.receiver.weight = mat(4, 4, &[(1, 2, 1.0)], d);
    m.processor.edge.weight = mat(2, 4, &[], d);
    m.decoder.weight = mat(4, 1, &[(0, 0, -1.0), (2, 0, 1.0)], d);
    m.decoder.bias = Some(vec1(vec![-OFFSET], d));
    m
}

fn graphs() -> Vec<Mdp> {
    let mut rng = StdRng::seed_from_u64(3);
    let mut gs: Vec<Mdp> = (0..3)
        .map(|_| {
            RandomDeterministic {
                num_states: 5,
                num_actions: 3,
            }
            .generate(&mut rng)
            .unwrap()
        })
        .collect();
    // A hand-solved chain: 0 -a0,r=1-> 1 (absorbing, r=2); 0 -a1,r=0-> 0; a2 like a0 with r=-1.
    gs.push(
        Mdp::deterministic(
            2,
            3,
            &[1, 0, 1, 1, 1, 1],
            vec![1.0, 0.0, -1.0, 2.0, 2.0, 2.0],
        )
        .unwrap(),
    );
    gs
}

#[test]
fn hand_set_model_computes_one_exact_vi_step() {
    let d = Device::flex();
    let model = vi_model(&d);
    let gs = graphs();
    let refs: Vec<&Mdp> = gs.iter().collect();
    let gb = GraphBatch::new(&refs, GAMMA).unwrap();
    let bt = gb.to_tensors(&d);
    let traces: Vec<_> = gs
        .iter()
        .map(|g| value_iteration(g, &ViConfig::default()).unwrap())
        .collect();
    for t in [0, 1, 5] {
        let v: Vec<f32> = traces
            .iter()
            .flat_map(|tr| tr.iterate(t.min(tr.steps())).iter().map(|&x| x as f32))
            .collect();
        let n = v.len();
        let pred: Vec<f32> = model
            .forward(&bt, Tensor::from_data(TensorData::new(v.clone(), [n]), &d))
            .into_data()
            .convert::<f32>()
            .try_into_vec()
            .unwrap();
        let mut i = 0;
        for (g, tr) in gs.iter().zip(&traces) {
            let now: Vec<f64> = v[i..i + g.num_states()]
                .iter()
                .map(|&x| f64::from(x))
                .collect();
            let (mut q, mut next) = (
                vec![0.0; g.num_states() * g.num_actions()],
                vec![0.0; g.num_states()],
            );
            bellman_update(g, &now, GAMMA, &mut q, &mut next);
            for s in 0..g.num_states() {
                let want = next[s] - now[s];
                assert!(
                    (f64::from(pred[i + s]) - want).abs() < 1e-3,
                    "t {t} state {s}: {} vs {want}",
                    pred[i + s]
                );
            }
            i += g.num_states();
            assert!(t > tr.steps() || tr.iterate(t).len() == g.num_states());
        }
    }
}

#[test]
fn hand_set_model_rollout_reproduces_value_iteration() {
    let d = Device::flex();
    let model = vi_model(&d);
    let gs = graphs();
    let refs: Vec<&Mdp> = gs.iter().collect();
    let gb = GraphBatch::new(&refs, GAMMA).unwrap();
    let roll = model.rollout(&gb.to_tensors(&d), 30);
    let mut i = 0;
    for g in &gs {
        let tr = value_iteration(
            g,
            &ViConfig {
                gamma: GAMMA,
                tol: 0.0,
                max_steps: 30,
            },
        )
        .unwrap();
        for t in [1, 10, 30] {
            for s in 0..g.num_states() {
                let (got, want) = (f64::from(roll[t - 1][i + s]), tr.iterate(t)[s]);
                assert!((got - want).abs() < 1e-3, "t {t}: {got} vs {want}");
            }
        }
        i += g.num_states();
    }
    // The chain's fixed point by hand: v(1) = 2 / 0.1 = 20, v(0) = 1 + 0.9 * 20 = 19.
    let last = &roll[29];
    assert!((f64::from(last[i - 1]) - 20.0 * (1.0 - 0.9f64.powi(30))).abs() < 1e-2);
}

#[test]
fn graphs_written_by_hand_in_the_file_format_run_like_value_iteration() {
    // The eval-executor path: a JSON file in the documented format (not produced by any
    // generator; irregular sizes, self-loops), read with `GraphFile`, executed with
    // `rollout_values`, compared with exact VI.
    let json = r#"{"gamma": 0.9, "graphs": [
        {"num_states": 3, "num_actions": 2,
         "transitions": [[0,0,1,1.0],[0,1,2,1.0],[1,0,0,1.0],[1,1,1,1.0],[2,0,2,1.0],[2,1,0,1.0]],
         "rewards": [[0.0, 1.0], [0.5, -1.0], [0.2, 0.0]]},
        {"num_states": 1, "num_actions": 2,
         "transitions": [[0,0,0,1.0],[0,1,0,1.0]],
         "rewards": [[-0.5, 0.25]]}]}"#;
    let dir = std::env::temp_dir().join(format!("xlvin-graphfile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("graphs.json");
    std::fs::write(&path, json).unwrap();
    let (gamma, graphs) = xlvin_graph::GraphFile::read(&path).unwrap();
    assert_eq!(graphs.len(), 2);
    let d = Device::flex();
    let values =
        xlvin_executor::pretrain::rollout_values(&vi_model(&d), &graphs, gamma, 25).unwrap();
    for (g, v) in graphs.iter().zip(&values) {
        let exact = value_iteration(
            g,
            &ViConfig {
                gamma,
                tol: 0.0,
                max_steps: 25,
            },
        )
        .unwrap();
        for (got, want) in v[24].iter().zip(exact.iterate(25)) {
            assert!((got - want).abs() < 1e-3, "{got} vs {want}");
        }
    }
    // The single state's fixed point by hand: v = 0.25 / (1 - 0.9) = 2.5 (after 25 steps,
    // 2.5 (1 - 0.9^25)).
    assert!((values[1][24][0] - 2.5 * (1.0 - 0.9f64.powi(25))).abs() < 1e-3);

    // The whole `eval-executor` report of the same file.
    let model = vi_model(&d);
    let report = xlvin_executor::evaluate_graph_file(&model, gamma, &graphs, 25).unwrap();
    assert_eq!(
        (
            report.num_graphs,
            report.num_states,
            report.steps,
            report.gamma
        ),
        (2, 4, 25, 0.9)
    );
    for (got, want) in report.values.iter().zip(&values) {
        assert_eq!(got, &want[24], "values are the rollout's v_T");
    }
    // The executor computes exact VI: its v_T is exact VI's v_T and so is its greedy policy.
    assert!(report.mse < 1e-6, "{report:?}");
    assert_eq!(report.greedy_agreement, 1.0);
    // Against the converged values: the chain 0 -> 2 -> 0 by hand (s0 takes a1, r = 1; s2
    // takes a1, r = 0; s1 goes to s0 with r = 0.5): v*(0) = 1 / (1 - 0.81), v*(2) = 0.9 v*(0),
    // v*(1) = 0.5 + 0.9 v*(0); the single state v* = 2.5.
    let v0 = 1.0 / (1.0 - 0.81);
    let v_star = [vec![v0, 0.5 + 0.9 * v0, 0.9 * v0], vec![2.5]];
    let mut se = 0.0;
    let mut agree = 0.0;
    for ((g, star), v) in graphs.iter().zip(&v_star).zip(&values) {
        let exact_t = value_iteration(
            g,
            &ViConfig {
                gamma,
                tol: 0.0,
                max_steps: 25,
            },
        )
        .unwrap();
        let v_t = exact_t.iterate(25);
        se += v_t
            .iter()
            .zip(star)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>();
        agree += xlvin_executor::pretrain::greedy_agreement(g, &v[24], star, gamma)
            * g.num_states() as f64;
    }
    // VI to 1e-4 stops within ~1e-3 of v*.
    assert!(
        (report.mse_vs_converged - se / 4.0).abs() < 5e-3,
        "{} vs {}",
        report.mse_vs_converged,
        se / 4.0
    );
    assert!(report.mse_vs_converged > 0.01, "25 steps are not converged");
    assert_eq!(report.greedy_agreement_vs_optimal, agree / 4.0);
    assert!(
        report
            .to_string()
            .starts_with("2 graphs, 4 states, T = 25: value MSE ")
    );

    // Nothing to run is an error, not a panic.
    assert!(matches!(
        xlvin_executor::evaluate_graph_file(&model, gamma, &graphs, 0),
        Err(xlvin_executor::ExecutorError::NoSteps)
    ));
    assert!(matches!(
        xlvin_executor::evaluate_graph_file(&model, gamma, &[], 3),
        Err(xlvin_executor::ExecutorError::EmptyBatch)
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}
