//! The value probe (`xlvin_studies::probe`, `cargo xtask probe-maze`): least squares with
//! an intercept against hand values, held-out `R^2` of an unrelated feature, the error
//! cases, the probe's states and exact values on hand-written mazes, and whole probes of
//! a tiny XLVIN-R maze run (a random executor saved by hand, a few PPO steps) and of tiny
//! VIN, GVIN and GPPN runs, and the operator rows of hand-set GVIN and VIN weights.

use std::path::Path;
use std::sync::Arc;

use burn::tensor::{Device, Tensor, TensorData};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use xlvin_maze::solve::value_from_distance;
use xlvin_maze::{Cell, Dataset, Entry, Grid, Maze, MazeEnvConfig, Moves, Split, bfs_distance};
use xlvin_planners::{GvinConfig, Planner, VinConfig};
use xlvin_studies::probe::{
    LinearFit, ProbeError, ProbedNet, cell_rewards, held_out_r_squared, operator_rows, probe_maze,
    probe_policy, r_squared, value_states,
};
use xlvin_testkit::set;
use xlvin_trainer::{ConfigDir, ExperimentConfig, RunOptions, run_experiment};

use xlvin_testkit::scratch_dir as tmp;

/// `n` rows of `dim` features uniform in `[-2, 2)` (flat).
fn uniform(rng: &mut StdRng, n: usize, dim: usize) -> Vec<f64> {
    (0..n * dim).map(|_| rng.random_range(-2.0..2.0)).collect()
}

/// `2 + 3 x0 - 0.5 x1 + 0 x2 + 1.25 x3` per row of 4 features.
const INTERCEPT: f64 = 2.0;
const WEIGHTS: [f64; 4] = [3.0, -0.5, 0.0, 1.25];

fn linear(x: &[f64]) -> Vec<f64> {
    x.chunks_exact(4)
        .map(|r| INTERCEPT + r.iter().zip(WEIGHTS).map(|(x, w)| x * w).sum::<f64>())
        .collect()
}

#[test]
fn the_probe_recovers_an_exactly_linear_feature() {
    let mut rng = StdRng::seed_from_u64(1);
    let (train_x, test_x) = (uniform(&mut rng, 40, 4), uniform(&mut rng, 25, 4));
    let (train_y, test_y) = (linear(&train_x), linear(&test_x));
    // Plain least squares: the hand coefficients to rounding.
    let exact = LinearFit::fit_with_ridge(&train_x, 4, &train_y, 0.0).unwrap();
    assert!((exact.intercept - INTERCEPT).abs() < 1e-9, "{exact:?}");
    for (w, h) in exact.weights.iter().zip(WEIGHTS) {
        assert!((w - h).abs() < 1e-9, "{exact:?}");
    }
    let r2 = exact.r_squared(&test_x, &test_y).unwrap();
    assert!((r2 - 1.0).abs() < 1e-9, "{r2}");
    // The default tiny ridge changes nothing that matters.
    let fit = LinearFit::fit(&train_x, 4, &train_y).unwrap();
    assert!((fit.intercept - INTERCEPT).abs() < 1e-6, "{fit:?}");
    for (w, h) in fit.weights.iter().zip(WEIGHTS) {
        assert!((w - h).abs() < 1e-6, "{fit:?}");
    }
    let r2 = held_out_r_squared(&train_x, &train_y, &test_x, &test_y, 4).unwrap();
    assert!((r2 - 1.0).abs() < 1e-9, "{r2}");
    // Predictions are the map itself.
    let p = fit.predict(&[1.0, 1.0, 1.0, 1.0], 1).unwrap();
    assert!((p[0] - 5.75).abs() < 1e-6, "{p:?}");
}

#[test]
fn collinear_and_constant_features_still_fit_with_the_ridge() {
    let mut rng = StdRng::seed_from_u64(2);
    let base = uniform(&mut rng, 30, 4);
    let y = linear(&base);
    // Each row: the 4 features, a copy of x0, and a constant 7.
    let widen = |x: &[f64]| -> Vec<f64> {
        x.chunks_exact(4)
            .flat_map(|r| [r[0], r[1], r[2], r[3], r[0], 7.0])
            .collect()
    };
    let wide = widen(&base);
    let fit = LinearFit::fit(&wide, 6, &y).unwrap();
    // The copies share x0's weight; the constant gets none.
    assert!(
        (fit.weights[0] + fit.weights[4] - 3.0).abs() < 1e-6,
        "{fit:?}"
    );
    assert_eq!(fit.weights[5], 0.0);
    let test = uniform(&mut rng, 20, 4);
    let r2 = fit.r_squared(&widen(&test), &linear(&test)).unwrap();
    assert!((r2 - 1.0).abs() < 1e-9, "{r2}");
    // Without a ridge the duplicated column is singular.
    assert_eq!(
        LinearFit::fit_with_ridge(&wide, 6, &y, 0.0),
        Err(ProbeError::Singular)
    );
    // No features at all: the intercept alone predicts the train mean (R^2 <= 0 held out).
    let mean_only = LinearFit::fit(&[], 0, &y).unwrap();
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    assert!((mean_only.intercept - mean).abs() < 1e-12);
    assert!(mean_only.r_squared(&[], &linear(&test)).unwrap() <= 0.0);
}

#[test]
fn a_feature_independent_of_the_target_explains_nothing_on_held_out_data() {
    let mut rng = StdRng::seed_from_u64(3);
    let (train_x, test_x) = (uniform(&mut rng, 300, 2), uniform(&mut rng, 300, 2));
    let (train_y, test_y) = (uniform(&mut rng, 300, 1), uniform(&mut rng, 300, 1));
    let r2 = held_out_r_squared(&train_x, &train_y, &test_x, &test_y, 2).unwrap();
    assert!(r2 <= 0.01, "{r2}");
    assert!(r2 > -0.1, "{r2}");
}

#[test]
fn bad_probe_input_is_an_error_not_a_panic() {
    let x = [1.0, 2.0, 3.0, 4.0];
    let y = [1.0, 2.0];
    assert_eq!(
        LinearFit::fit(&[], 2, &[]),
        Err(ProbeError::NoSamples("fit"))
    );
    assert!(matches!(
        LinearFit::fit(&x[..3], 2, &y),
        Err(ProbeError::FeatureLength {
            got: 3,
            samples: 2,
            dim: 2,
            ..
        })
    ));
    assert_eq!(
        LinearFit::fit(&[1.0, f64::NAN, 3.0, 4.0], 2, &y),
        Err(ProbeError::NonFinite("feature"))
    );
    let fit = LinearFit::fit(&x, 2, &y).unwrap();
    assert!(matches!(
        fit.r_squared(&x[..2], &y),
        Err(ProbeError::FeatureLength { .. })
    ));
    assert_eq!(fit.r_squared(&[], &[]), Err(ProbeError::NoSamples("score")));
    // Held-out targets that all equal one value: R^2 is undefined.
    assert_eq!(
        held_out_r_squared(&x, &y, &x, &[5.0, 5.0], 2),
        Err(ProbeError::ZeroVariance(2))
    );
    assert_eq!(
        r_squared(&[1.0], &[1.0, 2.0]),
        Err(ProbeError::LengthMismatch {
            predicted: 1,
            targets: 2
        })
    );
    assert_eq!(r_squared(&[], &[]), Err(ProbeError::NoSamples("score")));
}

/// An 8x8 grid with walls at `walls`.
fn grid(walls: &[(usize, usize)]) -> Grid {
    let mut g = Grid::open(8);
    for &(r, c) in walls {
        g.set_wall(Cell::new(r, c), true);
    }
    g
}

fn entry(
    walls: &[(usize, usize)],
    start: (usize, usize),
    goal: (usize, usize),
    split: Split,
) -> Entry {
    let maze = Maze::new(
        grid(walls),
        Cell::new(start.0, start.1),
        Cell::new(goal.0, goal.1),
        Moves::Eight,
    )
    .unwrap();
    Entry { maze, split }
}

/// Six hand-written mazes, three per split; the third train maze has a free cell, (7, 7),
/// from which the goal cannot be reached.
fn hand_mazes() -> Dataset {
    let column: Vec<(usize, usize)> = (0..=5).map(|r| (r, 4)).collect();
    let row: Vec<(usize, usize)> = (1..=7).map(|c| (3, c)).collect();
    let low_column: Vec<(usize, usize)> = (2..=7).map(|r| (r, 2)).collect();
    let entries = vec![
        entry(&[], (7, 7), (0, 0), Split::Train),
        entry(&column, (0, 0), (0, 7), Split::Train),
        entry(&[(6, 6), (6, 7), (7, 6)], (0, 0), (5, 5), Split::Train),
        entry(&[], (0, 7), (3, 3), Split::Test),
        entry(&row, (0, 0), (7, 7), Split::Test),
        entry(&low_column, (7, 0), (0, 5), Split::Test),
    ];
    Dataset::from_entries(8, Moves::Eight, entries).unwrap()
}

/// Decision states of `split` counted directly: free, not the goal, the goal reachable.
fn count_states(dataset: &Dataset, split: Split) -> usize {
    dataset
        .entries()
        .iter()
        .filter(|e| e.split == split)
        .map(|e| {
            let m = &e.maze;
            (0..64)
                .map(|i| Cell::from_index(i, 8))
                .filter(|&c| m.grid().is_free(c) && c != m.goal())
                .filter(|&c| bfs_distance(m.grid(), c, m.goal(), m.moves()).is_some())
                .count()
        })
        .sum()
}

#[test]
fn the_probe_states_are_every_decision_cell_with_its_observation_and_exact_value() {
    let dataset = Arc::new(hand_mazes());
    let env = MazeEnvConfig::default();
    let gamma = 0.99;
    for split in [Split::Train, Split::Test] {
        let states = value_states(&dataset, split, env, gamma).unwrap();
        assert_eq!(states.mazes, 3);
        assert_eq!(states.len(), count_states(&dataset, split));
        assert_eq!(states.unreachable, usize::from(split == Split::Train));
        assert_eq!(states.obs.len(), states.len() * 192);
        let mazes: Vec<&Maze> = dataset
            .entries()
            .iter()
            .filter(|e| e.split == split)
            .map(|e| &e.maze)
            .collect();
        let mut seen = 0;
        for (obs, &v) in states.obs.chunks_exact(192).zip(&states.values) {
            // Which maze: the walls and goal channels; where: the agent channel.
            let walls: Vec<bool> = obs[..64].iter().map(|&w| w == 1.0).collect();
            let goal = obs[128..].iter().position(|&g| g == 1.0).unwrap();
            let maze = mazes
                .iter()
                .find(|m| m.grid().walls() == walls && m.goal().index(8) == goal)
                .expect("the observation of one of the split's mazes");
            let agents: Vec<usize> = (0..64).filter(|&i| obs[64 + i] == 1.0).collect();
            assert_eq!(agents.len(), 1, "one agent");
            let cell = Cell::from_index(agents[0], 8);
            let d = bfs_distance(maze.grid(), cell, maze.goal(), maze.moves()).unwrap();
            let exact = value_from_distance(d, gamma, env.rewards);
            assert!((v - exact).abs() < 1e-8, "{cell:?}: {v} vs {exact}");
            seen += 1;
        }
        assert_eq!(seen, states.len());
    }
}

/// A tiny finished run of `agent` on 8x8 mazes in `out` (32 PPO steps); returns its
/// `seed-0` directory.
fn tiny_run(out: &Path, agent: &str, model: &str) -> std::path::PathBuf {
    let cfg = ExperimentConfig::from_toml_str(
        &format!(
            "env = \"Maze8x8-v0\"\nagent = \"{agent}\"\nseeds = [0]\nbackend = \"cpu\"\n\
             [maze]\nper_level = 5\nmax_difficulty = 2\n\
             [model]\n{model}\n\
             [ppo.regime]\nkind = \"steps\"\nnum_envs = 2\nnum_steps = 16\ntotal_steps = 32\n\
             [eval]\nepisodes = 2\nlanes = 2\nsampled = false\n"
        ),
        &[],
    )
    .unwrap();
    let opts = RunOptions {
        out_dir: out.to_path_buf(),
        progress: false,
        ..RunOptions::default()
    };
    let summary = run_experiment(&cfg, &opts).unwrap();
    summary.runs[0].run_dir.clone().into()
}

#[test]
fn a_tiny_xlvin_maze_run_is_probed_on_every_decision_state_of_a_maze_file() {
    let out = tmp("probe-xlvin");
    // A random processor of the maze executor's shape stands in for the pretrained one.
    let exec = out.join("executor");
    let pc = xlvin_executor::ProcessorConfig::new().with_latent(10);
    let device = Device::flex();
    xlvin_executor::save_processor(&exec, &pc.init(&device), &pc).unwrap();
    let run = tiny_run(
        &out,
        "xlvin-r",
        &format!(
            "latent = 10\ndepth = 1\nexecutor_dir = {:?}",
            exec.display().to_string()
        ),
    );
    let file = out.join("hand.json");
    let dataset = hand_mazes();
    dataset.save(&file).unwrap();
    let probe = probe_maze(&run, &file, &ConfigDir::workspace(), 7, &device).unwrap();
    assert_eq!(probe.agent, "xlvin-r");
    assert_eq!((probe.train_mazes, probe.test_mazes), (3, 3));
    assert_eq!(probe.train_states, count_states(&dataset, Split::Train));
    assert_eq!(probe.test_states, count_states(&dataset, Split::Test));
    assert_eq!(probe.unreachable_states, 1);
    assert_eq!((probe.latent_dim, probe.executor_dim), (10, Some(10)));
    assert_eq!(probe.gamma, 0.99);
    assert_eq!(probe.random_seed, 7);
    for s in [probe.trained, probe.random] {
        let e = s.executor.expect("an executor probe");
        for r2 in [s.latent, e] {
            assert!(r2.is_finite() && r2 <= 1.0 + 1e-12, "{probe:?}");
        }
        // In sample, least squares with an intercept does at least as well as the mean.
        let f = s.executor_fit.expect("an executor fit");
        for r2 in [s.latent_fit, f] {
            assert!((-1e-9..=1.0 + 1e-12).contains(&r2), "{probe:?}");
        }
    }
    assert_ne!(probe.trained, probe.random, "another network");
    assert!(!probe.planner);
    // The critic's value, mapped by a one-feature fit.
    for s in [probe.trained, probe.random] {
        assert!(s.critic.is_finite() && s.critic <= 1.0 + 1e-12, "{probe:?}");
        assert!((-1e-9..=1.0 + 1e-12).contains(&s.critic_fit), "{probe:?}");
    }
    // The JSON line of `cargo xtask probe-maze --json`.
    let json = serde_json::to_value(&probe).unwrap();
    assert!(json["trained"]["executor"].is_f64() && json["random"]["latent"].is_f64());
    assert!(json["trained"]["critic"].is_f64() && json["planner"] == false);
}

#[test]
fn tiny_grid_planner_runs_are_probed_on_their_read_out_value_map_and_critic() {
    let out = tmp("probe-planners");
    let file = out.join("hand.json");
    let dataset = hand_mazes();
    dataset.save(&file).unwrap();
    let device = Device::flex();
    // (agent, model table, read-out width, value map width)
    let cases = [
        ("vin", "k = 2", 10, Some(1)),
        ("gvin", "k = 2", 10, Some(1)),
        ("gppn", "k = 2\nhidden_channels = 4\nkernel = 3", 4, None),
    ];
    for (agent, model, readout, value) in cases {
        let run = tiny_run(&out.join(agent), agent, model);
        let probe = probe_maze(&run, &file, &ConfigDir::workspace(), 3, &device).unwrap();
        assert_eq!(probe.agent, agent);
        assert!(probe.planner);
        assert_eq!(probe.train_states, count_states(&dataset, Split::Train));
        assert_eq!((probe.latent_dim, probe.executor_dim), (readout, value));
        for s in [probe.trained, probe.random] {
            assert_eq!(s.executor.is_some(), value.is_some(), "{agent}: {probe:?}");
            for r2 in [Some(s.latent), s.executor, Some(s.critic)]
                .into_iter()
                .flatten()
            {
                assert!(r2.is_finite() && r2 <= 1.0 + 1e-12, "{agent}: {probe:?}");
            }
            for r2 in [Some(s.latent_fit), s.executor_fit, Some(s.critic_fit)]
                .into_iter()
                .flatten()
            {
                assert!((-1e-9..=1.0 + 1e-12).contains(&r2), "{agent}: {probe:?}");
            }
        }
        for s in [probe.trained, probe.random] {
            assert!(
                (0.0..=8f64.ln() + 1e-9).contains(&s.entropy),
                "{agent}: {probe:?}"
            );
            assert!(
                s.latent_max_abs.is_finite() && s.latent_max_abs > 0.0,
                "{probe:?}"
            );
            assert_eq!(s.executor_max_abs.is_some(), value.is_some(), "{probe:?}");
        }
        for s in [&probe.trained, &probe.random] {
            assert_eq!(
                s.cell_rewards.is_some(),
                agent == "gvin",
                "{agent}: {probe:?}"
            );
        }
        let rows = probe.operator_rows.as_ref();
        let widths = rows.map(|r| (r.norms.len(), r.sums.len(), r.peaks.len()));
        assert_eq!(
            widths,
            matches!(agent, "gvin" | "vin").then_some((10, 10, 10)),
            "{agent}: {probe:?}"
        );
        // A row's entries: GVIN's 8 moves, VIN's 9 taps of W_v.
        let entries = if agent == "vin" { 9.0 } else { 8.0 };
        for peak in rows.iter().flat_map(|r| &r.peaks) {
            assert!(
                (1.0 / entries - 1e-9..=1.0 + 1e-9).contains(peak),
                "{agent}: a peak share outside [1 / entries, 1]: {probe:?}"
            );
        }
        for (norm, sum) in rows.iter().flat_map(|r| r.norms.iter().zip(&r.sums)) {
            assert!(
                sum.abs() <= norm + 1e-9,
                "|sum| {sum} above the norm {norm}"
            );
        }
        assert_ne!(probe.trained, probe.random, "{agent}: another network");
    }
}

/// A GVIN (`k` iterations, 8 Q channels, one per move) whose every node has reward `c`,
/// whose operator is `s I` (`w = s I` against a kernel of sharpness 400, whose off-diagonal
/// entries, at most `((1 + cos 45 deg) / 2)^400 < 1e-27`, vanish beside 1) and whose
/// policy weights are zero.
fn uniform_gvin(k: usize, c: f32, s: f32, bounded: bool) -> ProbedNet {
    let config = GvinConfig::new(8, 8)
        .with_k(k)
        .with_q_channels(8)
        .with_sharpness(400)
        .with_bounded_operator(bounded);
    let mut gvin = config.init(&Device::flex());
    gvin.reward.weight = set(gvin.reward.weight, vec![0.0, 0.0]);
    gvin.reward.bias = gvin.reward.bias.map(|b| set(b, vec![c]));
    let w = (0..64)
        .map(|i| if i / 8 == i % 8 { s } else { 0.0 })
        .collect();
    gvin.w = set(gvin.w, w);
    gvin.fc.weight = set(gvin.fc.weight, vec![0.0; 64]);
    ProbedNet::Planner(Planner::Gvin(gvin))
}

#[test]
fn the_probe_reports_a_gvin_value_map_grown_past_its_rewards_and_the_bound_that_stops_it() {
    // On an open maze every cell has a legal move and, from v_0 = 0, every value is the
    // same: v_t = s (c + gamma v_{t-1}), so v_K = s c sum_{j < K} (s gamma)^j. The Q vector
    // at the agent holds v_K on its legal moves and 0 on the others; the zero policy
    // weights make the policy uniform, entropy ln 8.
    let dataset = Arc::new(
        Dataset::from_entries(
            8,
            Moves::Eight,
            vec![
                entry(&[], (7, 7), (0, 0), Split::Train),
                entry(&[], (0, 7), (3, 3), Split::Test),
            ],
        )
        .unwrap(),
    );
    let env = MazeEnvConfig::default();
    let train = value_states(&dataset, Split::Train, env, 0.99).unwrap();
    let test = value_states(&dataset, Split::Test, env, 0.99).unwrap();
    let device = Device::flex();
    let (k, c, s, gamma) = (10, 0.1f64, 1.5f64, f64::from(GvinConfig::DEFAULT_GAMMA));
    let v_k = |s: f64| s * c * (0..k).map(|j| (s * gamma).powi(j)).sum::<f64>();
    // Bounded, row a of s I is divided by its norm s: the operator is I.
    for (bounded, norm, v) in [(false, s, v_k(s)), (true, 1.0, v_k(1.0))] {
        let net = uniform_gvin(k as usize, c as f32, s as f32, bounded);
        let (scores, _) = probe_policy(&net, &train, &test, &device).unwrap();
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-5 * want.max(1.0);
        assert!(
            close(scores.latent_max_abs, v),
            "bounded {bounded}: {scores:?}, v_K {v}"
        );
        let value = scores.executor_max_abs.unwrap();
        assert!(close(value, v), "bounded {bounded}: {scores:?}, v_K {v}");
        assert!(close(scores.entropy, 8f64.ln()), "{scores:?}");
        // P = norm I: each row's sum is its norm, all of it on one entry.
        let rows = operator_rows(&net).unwrap().unwrap();
        assert_eq!((rows.norms.len(), rows.sums.len()), (8, 8));
        for x in rows.norms.iter().chain(&rows.sums) {
            assert!(close(*x, norm), "{rows:?}, want {norm}");
        }
        assert_eq!(rows.peaks.len(), 8);
        for x in &rows.peaks {
            assert!(close(*x, 1.0), "{rows:?}, want peak shares of 1");
        }
    }
    // The two cases differ by more than a rounding: 15.8 against 0.956.
    assert!(
        v_k(s) > 10.0 * v_k(1.0),
        "weak test: {} against {}",
        v_k(s),
        v_k(1.0)
    );
}

#[test]
fn the_probe_reads_a_vins_w_v_kernels_as_operator_rows_bounded_or_not() {
    // Channel a's kernel: 2 on tap a (of the 9), -1 on tap (a + 1) mod 9, 0 elsewhere:
    // norm 3, sum 1, peak share 2 / 3. Bounded to 1, each kernel is divided by 3.
    let taps = |a: usize| {
        (0..9).map(move |t| match t {
            t if t == a % 9 => 2.0f32,
            t if t == (a + 1) % 9 => -1.0,
            _ => 0.0,
        })
    };
    for (bounded, scale) in [(false, 1.0), (true, 3.0)] {
        let mut vin = VinConfig::new(8, 8)
            .with_bounded_operator(bounded)
            .init(&Device::flex());
        vin.w.weight = set(vin.w.weight, (0..10).flat_map(taps).collect());
        let rows = operator_rows(&ProbedNet::Planner(Planner::Vin(vin)))
            .unwrap()
            .unwrap();
        assert_eq!(rows.norms.len(), 10);
        let close = |got: &[f64], want: f64| got.iter().all(|x| (x - want).abs() < 1e-6);
        assert!(
            close(&rows.norms, 3.0 / scale),
            "bounded {bounded}: {rows:?}"
        );
        assert!(
            close(&rows.sums, 1.0 / scale),
            "bounded {bounded}: {rows:?}"
        );
        assert!(close(&rows.peaks, 2.0 / 3.0), "bounded {bounded}: {rows:?}");
    }
}

#[test]
fn agents_without_an_encoder_latent_are_refused_by_name() {
    let out = tmp("probe-ppo");
    let run = tiny_run(&out, "ppo", "");
    let file = out.join("hand.json");
    hand_mazes().save(&file).unwrap();
    let err = probe_maze(&run, &file, &ConfigDir::workspace(), 0, &Device::flex()).unwrap_err();
    let msg = format!("{err:#}");
    assert!(msg.contains("agent ppo") && msg.contains("latent"), "{msg}");
}

#[test]
fn the_probe_reads_a_gvins_reward_signal_on_free_goal_and_wall_cells_from_its_weights() {
    // f_R = [walls, goal] . [-0.5, 2.0] + 0.25: a free cell earns the bias alone.
    let mut gvin = GvinConfig::new(8, 8).init(&Device::flex());
    gvin.reward.weight = set(gvin.reward.weight, vec![-0.5, 2.0]);
    gvin.reward.bias = gvin.reward.bias.map(|b| set(b, vec![0.25]));
    let net = ProbedNet::Planner(Planner::Gvin(gvin));
    let r = cell_rewards(&net).unwrap().unwrap();
    assert_eq!((r.free, r.goal, r.wall), (0.25, 2.25, -0.25));
    // The same numbers as the planner's own reward map on a maze with a wall and a goal.
    let ProbedNet::Planner(Planner::Gvin(gvin)) = &net else {
        unreachable!()
    };
    let mut obs = vec![0.0f32; 3 * 64];
    obs[5] = 1.0; // a wall at cell 5
    obs[64] = 1.0; // the agent at cell 0
    obs[128 + 63] = 1.0; // the goal at cell 63
    let maps = gvin.maps(Tensor::from_data(
        TensorData::new(obs, [1, 192]),
        &Device::flex(),
    ));
    let map: Vec<f32> = maps.reward.into_data().try_to_vec().unwrap(); // [1, 8, 8]
    assert_eq!(
        (map[0] as f64, map[63] as f64, map[5] as f64),
        (r.free, r.goal, r.wall)
    );
    // Any other network has none.
    let vin = ProbedNet::Planner(Planner::Vin(VinConfig::new(8, 8).init(&Device::flex())));
    assert!(cell_rewards(&vin).unwrap().is_none());
}
