//! Output shapes on 8x8 and 16x16 mazes, the read-out at the agent's cell, shape and
//! config errors, seeding and the serde (TOML) form of the configs.

mod common;

use burn::prelude::*;
use common::{Lcg, max_abs_diff, observation, random_maze, random_obs, to_vec};
use xlvin_planners::{
    Gppn, GppnConfig, Gvin, GvinConfig, Planner, PlannerConfig, PlannerError, Vin, VinConfig,
};
use xlvin_ppo::ActorCritic;

fn check_shapes<M: ActorCritic>(model: &M, n: usize, actions: usize, device: &Device) {
    let b = 3;
    let obs = random_obs(n, b, n as u64, device);
    let out = model.forward(obs.clone());
    assert_eq!(out.logits.dims(), [b, actions]);
    assert_eq!(out.value.dims(), [b]);
    let logits = to_vec(out.logits.clone());
    assert!(
        logits
            .iter()
            .chain(&to_vec(out.value))
            .all(|x| x.is_finite())
    );
    // The policy alone gives the forward's logits bit for bit.
    assert_eq!(model.logits(obs).into_data(), out.logits.into_data());
}

#[test]
fn vin_with_default_settings_gives_logits_b_by_8_and_values_b_on_8x8_and_16x16() {
    let device = Device::flex();
    for n in [8, 16] {
        let vin = VinConfig::new(n, 8).init(&device);
        assert_eq!((vin.size(), vin.iterations(), vin.actions()), (n, 20, 8));
        check_shapes(&vin, n, 8, &device);
    }
}

#[test]
fn gppn_with_default_settings_gives_logits_b_by_8_and_values_b_on_8x8_and_16x16() {
    let device = Device::flex();
    for n in [8, 16] {
        let gppn = GppnConfig::new(n, 8).init(&device);
        assert_eq!((gppn.size(), gppn.iterations(), gppn.actions()), (n, 20, 8));
        check_shapes(&gppn, n, 8, &device);
    }
}

#[test]
fn gvin_with_default_settings_gives_logits_b_by_8_and_values_b_on_8x8_and_16x16() {
    let device = Device::flex();
    for n in [8, 16] {
        let gvin = GvinConfig::new(n, 8).init(&device);
        assert_eq!((gvin.size(), gvin.iterations(), gvin.actions()), (n, 20, 8));
        check_shapes(&gvin, n, 8, &device);
        let maps = gvin.maps(random_obs(n, 2, 1, &device));
        assert_eq!(maps.edges.dims(), [2, 8, n, n]);
        assert_eq!(maps.operator.dims(), [10, 8]);
        assert_eq!(maps.q.dims(), [2, 10, n, n]);
        assert_eq!(maps.value.dims(), [2, n, n]);
    }
}

#[test]
fn four_connected_planners_give_four_logits() {
    let device = Device::flex();
    check_shapes(&VinConfig::new(8, 4).with_k(3).init(&device), 8, 4, &device);
    check_shapes(
        &GvinConfig::new(8, 4).with_k(3).init(&device),
        8,
        4,
        &device,
    );
    let gppn = GppnConfig::new(8, 4).with_k(3).with_hidden_channels(8);
    check_shapes(&gppn.init(&device), 8, 4, &device);
}

#[test]
fn the_planner_enum_forwards_to_either_planner() {
    let device = Device::flex();
    let vin = VinConfig::new(8, 8).with_k(4).with_seed(3);
    let gppn = GppnConfig::new(8, 8)
        .with_k(4)
        .with_hidden_channels(8)
        .with_seed(3);
    let obs = random_obs(8, 2, 1, &device);
    let direct = to_vec(vin.init(&device).forward(obs.clone()).logits);
    let planner = PlannerConfig::Vin(vin).init(&device);
    assert!(matches!(planner, Planner::Vin(_)));
    assert_eq!(to_vec(planner.forward(obs.clone()).logits), direct);
    let direct = to_vec(gppn.init(&device).forward(obs.clone()).logits);
    let planner = PlannerConfig::Gppn(gppn).init(&device);
    assert_eq!(to_vec(planner.logits(obs.clone())), direct);
    let gvin = GvinConfig::new(8, 8).with_k(4).with_seed(3);
    let direct = to_vec(gvin.init(&device).forward(obs.clone()).value);
    let planner = PlannerConfig::Gvin(gvin).init(&device);
    assert!(matches!(planner, Planner::Gvin(_)));
    assert_eq!(to_vec(planner.forward(obs).value), direct);
}

/// The same maze with the agent on each of `cells`, as one batch.
fn agent_on(n: usize, walls: &[bool], goal: usize, cells: &[usize], device: &Device) -> Tensor<2> {
    let flat: Vec<f32> = cells
        .iter()
        .flat_map(|&a| observation(n, walls, a, goal))
        .collect();
    Tensor::from_data(TensorData::new(flat, [cells.len(), 3 * n * n]), device)
}

/// `psi W` for a row-major `[d, actions]` weight: the logits from the features at a cell.
fn linear(psi: &[f32], w: &[f32], actions: usize) -> Vec<f32> {
    (0..actions)
        .map(|j| {
            psi.iter()
                .enumerate()
                .map(|(i, p)| p * w[i * actions + j])
                .sum()
        })
        .collect()
}

/// Features `[C]` of a `[1, C, N, N]` map (flattened) at `cell`.
fn at_cell(map: &[f32], channels: usize, n: usize, cell: usize) -> Vec<f32> {
    (0..channels).map(|ch| map[ch * n * n + cell]).collect()
}

/// Puts the agent on two cells of one random maze (`maze_seed`) and checks that `model`'s
/// logits are `policy` (row-major `[C, 8]`) applied to the `C`-channel planning map
/// (`map`, `[2, C, N, N]`) at each agent's cell, that the map does not depend on where the
/// agent is, and that the two cells' logits differ.
fn assert_logits_read_the_map_at_the_agents_cell<M: ActorCritic>(
    model: &M,
    n: usize,
    maze_seed: u64,
    map: impl Fn(Tensor<2>) -> Tensor<4>,
    policy: &[f32],
) {
    let device = Device::flex();
    let (walls, agent, goal) = random_maze(n, &mut Lcg::new(maze_seed));
    let other = (0..n * n)
        .find(|&c| !walls[c] && c != agent && c != goal)
        .unwrap();
    let obs = agent_on(n, &walls, goal, &[agent, other], &device);
    let map = map(obs.clone());
    let channels = map.dims()[1];
    let map = to_vec(map);
    let per_row = channels * n * n;
    assert_eq!(map[..per_row], map[per_row..]);
    let logits = to_vec(model.forward(obs).logits);
    for (row, cell) in [agent, other].into_iter().enumerate() {
        let want = linear(&at_cell(&map[..per_row], channels, n, cell), policy, 8);
        let got = &logits[row * 8..(row + 1) * 8];
        assert!(
            max_abs_diff(got, &want) < 1e-5,
            "row {row}: {got:?} vs {want:?}"
        );
    }
    assert!(max_abs_diff(&logits[..8], &logits[8..]) > 1e-6);
}

#[test]
fn vin_logits_are_the_policy_of_the_q_vector_at_the_agents_cell() {
    let vin: Vin = VinConfig::new(8, 8)
        .with_k(6)
        .with_seed(4)
        .init(&Device::flex());
    let fc = to_vec(vin.fc.weight.val());
    assert_logits_read_the_map_at_the_agents_cell(&vin, 8, 8, |obs| vin.maps(obs).q, &fc);
}

#[test]
fn gppn_logits_are_the_policy_of_the_hidden_state_at_the_agents_cell() {
    let gppn: Gppn = GppnConfig::new(8, 8)
        .with_k(5)
        .with_hidden_channels(12)
        .with_kernel(3)
        .with_seed(5)
        .init(&Device::flex());
    let w = to_vec(gppn.policy.weight.val());
    assert_logits_read_the_map_at_the_agents_cell(&gppn, 8, 9, |obs| gppn.maps(obs).h, &w);
}

#[test]
fn gvin_logits_are_the_policy_of_the_q_vector_at_the_agents_node() {
    let gvin: Gvin = GvinConfig::new(8, 8)
        .with_k(6)
        .with_seed(4)
        .init(&Device::flex());
    let fc = to_vec(gvin.fc.weight.val());
    assert_logits_read_the_map_at_the_agents_cell(&gvin, 8, 10, |obs| gvin.maps(obs).q, &fc);
}

/// Checks [`Planner::at_agent`] on a batch of two mazes: its heads' output is the
/// forward's, its read-out through the policy weight (`[d, 8]`, row-major) gives the
/// forward's logits, and its value is `value_map`
/// (`[b, N, N]`, flattened) at each maze's agent cell, or absent when `value_map` is.
fn assert_at_agent_reads_what_the_heads_read(
    planner: &Planner,
    policy: &[f32],
    value_map: Option<Vec<f32>>,
    obs: Tensor<2>,
    agents: &[usize],
) {
    let n2 = obs.dims()[1] / 3;
    let cell = planner.at_agent(obs.clone());
    let d = cell.readout.dims()[1];
    assert_eq!(cell.readout.dims(), [agents.len(), d]);
    let readout = to_vec(cell.readout);
    let forward = planner.forward(obs);
    // The heads' output it carries is the forward pass's, bit for bit.
    assert_eq!(
        cell.output.logits.into_data(),
        forward.logits.clone().into_data()
    );
    assert_eq!(cell.output.value.into_data(), forward.value.into_data());
    let logits = to_vec(forward.logits);
    for (row, psi) in readout.chunks(d).enumerate() {
        let want = linear(psi, policy, 8);
        let got = &logits[row * 8..(row + 1) * 8];
        assert!(
            max_abs_diff(got, &want) < 1e-5,
            "row {row}: {got:?} vs {want:?}"
        );
    }
    match (cell.value, value_map) {
        (Some(value), Some(map)) => {
            assert_eq!(value.dims(), [agents.len(), 1]);
            let want: Vec<f32> = agents
                .iter()
                .enumerate()
                .map(|(row, &a)| map[row * n2 + a])
                .collect();
            assert_eq!(to_vec(value), want);
        }
        (None, None) => {}
        (got, want) => panic!("value {:?}, map {:?}", got.is_some(), want.is_some()),
    }
}

#[test]
fn at_agent_gives_the_heads_read_out_and_the_value_map_at_the_agents_cell() {
    let device = Device::flex();
    let mut g = Lcg::new(21);
    let (mut flat, mut agents) = (Vec::new(), Vec::new());
    for _ in 0..2 {
        let (walls, agent, goal) = random_maze(8, &mut g);
        flat.extend(observation(8, &walls, agent, goal));
        agents.push(agent);
    }
    let obs = Tensor::<2>::from_data(TensorData::new(flat, [2, 192]), &device);
    let vin = VinConfig::new(8, 8).with_k(5).with_seed(6).init(&device);
    let gvin = GvinConfig::new(8, 8).with_k(5).with_seed(6).init(&device);
    let gppn = GppnConfig::new(8, 8)
        .with_k(4)
        .with_hidden_channels(6)
        .with_seed(6)
        .init(&device);
    // (its policy weight, its value map, the planner)
    let cases = [
        (
            to_vec(vin.fc.weight.val()),
            Some(to_vec(vin.maps(obs.clone()).value)),
            Planner::Vin(vin),
        ),
        (
            to_vec(gvin.fc.weight.val()),
            Some(to_vec(gvin.maps(obs.clone()).value)),
            Planner::Gvin(gvin),
        ),
        (to_vec(gppn.policy.weight.val()), None, Planner::Gppn(gppn)),
    ];
    for (policy, map, planner) in cases {
        assert_at_agent_reads_what_the_heads_read(&planner, &policy, map, obs.clone(), &agents);
    }
}

#[test]
#[should_panic(
    expected = "VIN for 8x8 mazes takes observations [b, 192] (3 x 8 x 8: walls, agent, goal, channel-major), got [2, 100]"
)]
fn a_vin_given_observations_of_the_wrong_length_panics_naming_both_shapes() {
    let device = Device::flex();
    let vin = VinConfig::new(8, 8).with_k(2).init(&device);
    vin.forward(Tensor::zeros([2, 100], &device));
}

#[test]
#[should_panic(expected = "GPPN for 16x16 mazes takes observations [b, 768]")]
fn a_gppn_given_an_8x8_observation_for_a_16x16_maze_panics() {
    let device = Device::flex();
    let gppn = GppnConfig::new(16, 8)
        .with_k(2)
        .with_hidden_channels(4)
        .init(&device);
    gppn.forward(Tensor::zeros([1, 192], &device));
}

#[test]
fn invalid_configs_are_reported_naming_the_setting() {
    let err = |r: Result<(), PlannerError>| r.unwrap_err().to_string();
    assert_eq!(
        err(VinConfig::new(8, 8).with_k(0).validate()),
        "vin.k = 0 must be at least 1"
    );
    assert_eq!(
        err(VinConfig::new(8, 0).validate()),
        "vin.actions = 0 must be at least 1"
    );
    assert_eq!(
        err(VinConfig::new(8, 8).with_q_channels(0).validate()),
        "vin.q_channels = 0 must be at least 1"
    );
    assert_eq!(
        err(GppnConfig::new(0, 8).validate()),
        "gppn.size = 0 must be at least 1"
    );
    assert!(
        err(GppnConfig::new(8, 8).with_kernel(4).validate())
            .starts_with("gppn.kernel = 4 must be odd")
    );
    assert!(
        PlannerConfig::Gppn(GppnConfig::new(8, 8).with_hidden_channels(0))
            .validate()
            .is_err()
    );
    assert_eq!(
        err(GvinConfig::new(8, 6).validate()),
        "gvin.actions = 6 must be 4 or 8 (the move sets of the mazes, whose graph the GVIN \
         plans on)"
    );
    assert_eq!(
        err(GvinConfig::new(8, 8).with_gamma(1.5).validate()),
        "gvin.gamma = 1.5 must be in (0, 1]"
    );
    assert_eq!(
        err(GvinConfig::new(8, 8).with_directions(0).validate()),
        "gvin.directions = 0 must be at least 1"
    );
    assert_eq!(
        err(GvinConfig::new(8, 8).with_operator_bound(0.0).validate()),
        "gvin.operator_bound = 0 must be a positive number (the largest L1 norm of a \
         bounded operator row)"
    );
    assert_eq!(
        err(VinConfig::new(8, 8)
            .with_operator_bound(f32::NAN)
            .validate()),
        "vin.operator_bound = NaN must be a positive number (the largest L1 norm of a \
         bounded W_v kernel)"
    );
    assert!(VinConfig::new(16, 4).validate().is_ok());
    assert_eq!(VinConfig::new(16, 4).obs_dim(), 768);
}

#[test]
#[should_panic(expected = "invalid GPPN configuration: gppn.kernel = 2 must be odd")]
fn building_an_invalid_config_panics_with_the_validation_message() {
    GppnConfig::new(8, 8).with_kernel(2).init(&Device::flex());
}

#[test]
fn the_same_seed_gives_the_same_planner_and_another_seed_another() {
    let device = Device::flex();
    let obs = random_obs(8, 2, 7, &device);
    let vin = |seed| {
        let m = VinConfig::new(8, 8).with_k(3).with_seed(seed).init(&device);
        to_vec(m.forward(obs.clone()).logits)
    };
    assert_eq!(vin(1), vin(1));
    assert_ne!(vin(1), vin(2));
    let gppn = |seed| {
        let m = GppnConfig::new(8, 8)
            .with_k(3)
            .with_hidden_channels(8)
            .with_seed(seed);
        to_vec(m.init(&device).forward(obs.clone()).value)
    };
    assert_eq!(gppn(1), gppn(1));
    assert_ne!(gppn(1), gppn(2));
    let gvin = |seed| {
        let m = GvinConfig::new(8, 8).with_k(3).with_seed(seed);
        to_vec(m.init(&device).forward(obs.clone()).logits)
    };
    assert_eq!(gvin(1), gvin(1));
    assert_ne!(gvin(1), gvin(2));
}

#[test]
fn a_fresh_gvins_operator_rows_sum_to_one_in_absolute_value_and_its_values_stay_bounded() {
    // Each Q channel of P = w K starts with sum_m |P[a, m]| = 1, so that
    // |v_t| <= max |r| / (1 - gamma) however many iterations (GvinConfig::init).
    let device = Device::flex();
    for (n, seed) in [(8, 1), (16, 2)] {
        let gvin = GvinConfig::new(n, 8).with_seed(seed).init(&device); // K = 20
        let maps = gvin.maps(random_obs(n, 3, seed, &device));
        for row in to_vec(maps.operator).chunks(8) {
            let l1: f32 = row.iter().map(|p| p.abs()).sum();
            assert!((l1 - 1.0).abs() < 1e-5, "{row:?}");
        }
        let r_max = to_vec(maps.reward)
            .iter()
            .fold(0.0f32, |m, r| m.max(r.abs()));
        let bound = r_max / (1.0 - GvinConfig::DEFAULT_GAMMA);
        let v_max = to_vec(maps.value)
            .iter()
            .fold(0.0f32, |m, v| m.max(v.abs()));
        assert!(v_max <= bound * (1.0 + 1e-4), "max |v_K| {v_max} > {bound}");
    }
}

#[test]
fn vins_value_weights_start_at_zero_as_in_the_reference() {
    let vin = VinConfig::new(8, 8).with_seed(3).init(&Device::flex());
    assert!(to_vec(vin.w.weight.val()).iter().all(|&x| x == 0.0));
    assert!(to_vec(vin.q.weight.val()).iter().any(|&x| x != 0.0));
}

#[test]
fn toml_tables_need_only_size_and_actions_and_reject_unknown_keys() {
    let vin: VinConfig = toml::from_str("size = 8\nactions = 8").unwrap();
    assert_eq!(vin, VinConfig::new(8, 8));
    let vin: VinConfig = toml::from_str("size = 16\nactions = 4\nk = 10\nseed = 3").unwrap();
    assert_eq!(vin, VinConfig::new(16, 4).with_k(10).with_seed(3));
    let gppn: GppnConfig = toml::from_str("size = 8\nactions = 8\nkernel = 5").unwrap();
    assert_eq!(gppn, GppnConfig::new(8, 8).with_kernel(5));
    assert_eq!((gppn.k, gppn.hidden_channels), (20, 150));
    let bad = toml::from_str::<VinConfig>("size = 8\nactions = 8\nkernel = 3").unwrap_err();
    assert!(bad.to_string().contains("unknown field `kernel`"), "{bad}");
    let planner: PlannerConfig =
        toml::from_str("kind = \"gppn\"\nsize = 8\nactions = 8\nk = 12").unwrap();
    assert_eq!(
        planner,
        PlannerConfig::Gppn(GppnConfig::new(8, 8).with_k(12))
    );
    let gvin: PlannerConfig =
        toml::from_str("kind = \"gvin\"\nsize = 8\nactions = 8\nk = 10\ngamma = 0.9").unwrap();
    assert_eq!(
        gvin,
        PlannerConfig::Gvin(GvinConfig::new(8, 8).with_k(10).with_gamma(0.9))
    );
    let gvin: GvinConfig = toml::from_str("size = 8\nactions = 8\ndetach_critic = true").unwrap();
    assert_eq!(gvin, GvinConfig::new(8, 8).with_detach_critic(true));
    assert!(!GvinConfig::new(8, 8).detach_critic);
    let vin: VinConfig = toml::from_str("size = 8\nactions = 8\ndetach_critic = true").unwrap();
    assert_eq!(vin, VinConfig::new(8, 8).with_detach_critic(true));
    assert!(!VinConfig::new(8, 8).detach_critic);
    let planner: PlannerConfig = toml::from_str("kind = \"vin\"\nsize = 8\nactions = 8").unwrap();
    assert_eq!(planner, PlannerConfig::Vin(VinConfig::new(8, 8)));
    assert!(
        toml::from_str::<PlannerConfig>("kind = \"vin\"\nsize = 8\nactions = 8\nkernel = 3")
            .is_err()
    );
    // Round trip through the serde form.
    let text = toml::to_string(&planner).unwrap();
    assert_eq!(toml::from_str::<PlannerConfig>(&text).unwrap(), planner);
}

#[test]
fn parameter_counts_are_the_reference_codes_plus_the_critic() {
    let device = Device::flex();
    // kentsommer's VIN (l_i = 2, l_h = 150, l_q = 10, 8 actions): h 2*150*9 + 150, r 150,
    // q 90, w 90, fc 80 = 3260; the critic adds 10 + 1.
    assert_eq!(VinConfig::new(8, 8).init(&device).num_params(), 3260 + 11);
    // The GPPN authors' Planner (l_h = 150, F = 7, 8 actions): hid 2850, h0 and c0
    // 202650 each, conv 7351, LSTMCell(1, 150) 91800, policy 1200 = 508501; the critic
    // adds 150 + 1.
    assert_eq!(
        GppnConfig::new(8, 8).init(&device).num_params(),
        508_501 + 151
    );
}
