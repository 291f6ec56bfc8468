//! Shapes of the forward pass and the tree on CartPole and maze sizes, the constructors'
//! encoders (XLVIN's), the auxiliary loss and the configuration errors.

mod common;

use burn::prelude::*;
use common::{batch, max_abs_diff, obs, to_vec};
use xlvin_agent::{AgentSpec, Variant};
use xlvin_atreec::{AtreecConfig, AtreecError, CriticInput, TransitionForm};
use xlvin_ppo::ActorCritic;
use xlvin_transition::EncoderConfig;

#[test]
fn cartpole_forward_gives_logits_b_by_actions_and_values_b_at_every_depth() {
    let device = Device::flex();
    for depth in 1..=3 {
        let model = AtreecConfig::classic_control(4, 2, 64)
            .with_depth(depth)
            .init(&device)
            .unwrap();
        let o = obs(7, 4, 1, &device);
        let out = model.forward(o.clone());
        assert_eq!(out.logits.dims(), [7, 2]);
        assert_eq!(out.value.dims(), [7]);
        assert_eq!(to_vec(model.logits(o.clone())), to_vec(out.logits));
        let (_, z0) = model.encode(o);
        let tree = model.expand(z0);
        assert_eq!(tree.latents.len(), depth + 1);
        assert_eq!(tree.rewards.len(), depth);
        assert_eq!(tree.values.len(), depth);
        let levels = tree.latents.iter().zip(&tree.rewards).zip(&tree.values);
        for (l, ((z, r), v)) in levels.enumerate() {
            let n = 7 * 2usize.pow(l as u32);
            assert_eq!(z.dims(), [n, 50]);
            assert_eq!(r.dims(), [n, 2]);
            assert_eq!(v.dims(), [2 * n]);
        }
        assert_eq!(
            tree.latents[depth].dims(),
            [7 * 2usize.pow(depth as u32), 50]
        );
    }
}

#[test]
fn a_maze_model_takes_flat_3_n_n_observations_and_gives_8_logits() {
    let device = Device::flex();
    let model = AtreecConfig::for_env("Maze8x8-v0", 192, 8, 0)
        .unwrap()
        .init(&device)
        .unwrap();
    let out = model.forward(obs(3, 192, 2, &device));
    assert_eq!(out.logits.dims(), [3, 8]);
    assert_eq!(out.value.dims(), [3]);
}

#[test]
fn for_env_builds_the_encoder_that_xlvins_agent_spec_builds_on_each_environment() {
    let json = |e: &EncoderConfig| serde_json::to_string(e).unwrap();
    let spec = AgentSpec::default();
    for (env, obs_dim, actions) in [
        ("CartPole-v0", 4, 2),
        ("Acrobot-v1", 6, 3),
        ("MountainCar-v0", 2, 3),
        ("LunarLander-v3", 8, 4),
    ] {
        let ours = AtreecConfig::for_env(env, obs_dim, actions, 5).unwrap();
        let xlvin = spec
            .config(Variant::XlvinR, env, obs_dim, actions, 5)
            .unwrap();
        assert_eq!(json(&ours.encoder), json(&xlvin.model.encoder), "{env}");
        assert_eq!((ours.actions, ours.seed), (actions, 5));
    }
    let ours = AtreecConfig::for_env("Maze16x16-v0", 3 * 256, 8, 0).unwrap();
    let xlvin = spec
        .maze_config(Variant::XlvinR, "Maze16x16-v0", 16, 8, 0)
        .unwrap();
    assert_eq!(json(&ours.encoder), json(&xlvin.model.encoder));
    let atari = xlvin_envs::ATARI_OBS_LEN;
    let ours = AtreecConfig::for_env("FreewayNoFrameskip-v4", atari, 3, 0).unwrap();
    let xlvin = spec
        .config(Variant::XlvinR, "FreewayNoFrameskip-v4", atari, 3, 0)
        .unwrap();
    assert_eq!(json(&ours.encoder), json(&xlvin.model.encoder));
    assert_eq!(
        AtreecConfig::for_env("PongNoFrameskip-v4", 100, 6, 0)
            .unwrap_err()
            .to_string(),
        "invalid ATreeC configuration: PongNoFrameskip-v4: an Atari observation is 4 x 84 x 84 = 28224 values, got 100"
    );
}

#[test]
fn forward_with_auxiliary_equals_forward_and_the_weighted_reward_loss() {
    let device = Device::flex();
    let config = AtreecConfig::classic_control(4, 2, 16)
        .with_reward_coef(0.7)
        .with_critic_input(CriticInput::Raw)
        .with_seed(2);
    let model = config.init(&device).unwrap();
    let b = batch(&device);
    let (out, aux) = model.forward_with_auxiliary(&b);
    let plain = model.forward(b.obs.clone());
    assert!(max_abs_diff(&to_vec(out.logits), &to_vec(plain.logits)) < 1e-6);
    assert!(max_abs_diff(&to_vec(out.value), &to_vec(plain.value)) < 1e-6);
    let aux = to_vec(aux.unwrap());
    let separate = to_vec(model.auxiliary_loss(&b).unwrap());
    assert!(max_abs_diff(&aux, &separate) < 1e-6);

    // By hand: the root's reward of the action taken against the observed reward.
    let (_, z0) = model.encode(b.obs.clone());
    let r = to_vec(model.reward.forward(z0)); // [8, 2]
    let actions = [0usize, 1, 1, 0, 1, 0, 0, 1];
    let observed = to_vec(b.rewards.clone());
    let mse: f32 = (0..8)
        .map(|i| (r[i * 2 + actions[i]] - observed[i]).powi(2))
        .sum::<f32>()
        / 8.0;
    assert!(
        (aux[0] - 0.7 * mse).abs() < 1e-5,
        "{aux:?} vs {}",
        0.7 * mse
    );

    let off = config.with_reward_coef(0.0).init(&device).unwrap();
    assert!(off.auxiliary_loss(&b).is_none());
    assert!(off.forward_with_auxiliary(&b).1.is_none());
}

#[test]
fn the_paper_transition_has_an_action_bias_and_the_codes_has_none() {
    let device = Device::flex();
    let paper = AtreecConfig::classic_control(4, 2, 8)
        .init(&device)
        .unwrap();
    let code = AtreecConfig::classic_control(4, 2, 8)
        .with_transition(TransitionForm::AuthorsCode)
        .init(&device)
        .unwrap();
    assert!(paper.transition.action.bias.is_some());
    assert!(code.transition.action.bias.is_none());
    assert_eq!(paper.transition.action.weight.val().dims(), [50, 100]);
}

#[test]
fn the_same_seed_gives_the_same_model_and_another_seed_another() {
    let device = Device::flex();
    let o = obs(4, 4, 3, &device);
    let logits = |seed| {
        let m = AtreecConfig::classic_control(4, 2, 16)
            .with_seed(seed)
            .init(&device)
            .unwrap();
        let out = m.forward(o.clone());
        (to_vec(out.logits), to_vec(out.value))
    };
    assert_eq!(logits(1), logits(1));
    assert_ne!(logits(1), logits(2));
}

#[test]
fn invalid_settings_are_errors_that_name_the_setting() {
    let device = Device::flex();
    let base = AtreecConfig::classic_control(4, 2, 8);
    let message = |c: AtreecConfig| c.init(&device).unwrap_err().to_string();
    assert_eq!(
        message(base.clone().with_depth(0)),
        "invalid ATreeC configuration: atreec.depth = 0 must be in 1..=8"
    );
    assert_eq!(
        message(base.clone().with_temperature(0.0)),
        "invalid ATreeC configuration: atreec.temperature = 0 must be positive"
    );
    assert_eq!(
        message(base.clone().with_lambda(1.5)),
        "invalid ATreeC configuration: atreec.lambda = 1.5 must be in [0, 1]"
    );
    assert_eq!(
        message(base.clone().with_reward_coef(-1.0)),
        "invalid ATreeC configuration: atreec.reward_coef = -1 must be >= 0"
    );
    assert!(message(AtreecConfig::classic_control(4, 0, 8)).contains("atreec.actions = 0"));
    let e = AtreecConfig::for_env("Maze8x8-v0", 100, 8, 0).unwrap_err();
    assert!(matches!(e, AtreecError::Config(_)));
    assert_eq!(
        e.to_string(),
        "invalid ATreeC configuration: Maze8x8-v0: a maze observation has length 3 n^2, got 100"
    );
}

#[test]
#[should_panic(expected = "ATreeC takes observations [b, 4], got [2, 5]")]
fn a_wrong_observation_length_panics_with_both_shapes() {
    let device = Device::flex();
    let model = AtreecConfig::classic_control(4, 2, 8)
        .init(&device)
        .unwrap();
    let _ = model.forward(obs(2, 5, 1, &device));
}

#[test]
fn the_config_round_trips_through_json_with_its_defaults() {
    let config = AtreecConfig::classic_control(4, 2, 64);
    assert_eq!(config.depth, 2);
    assert_eq!(config.gamma, 0.99);
    assert_eq!(config.lambda, 0.8);
    assert_eq!(config.temperature, 1.0);
    assert_eq!(config.reward_hidden, 64);
    assert_eq!(config.reward_coef, 1.0);
    let text = serde_json::to_string(&config).unwrap();
    assert!(text.contains("\"backup\":\"softmax\""), "{text}");
    assert!(text.contains("\"transition\":\"paper\""), "{text}");
    assert!(text.contains("\"critic_input\":\"unit\""), "{text}");
    let back: AtreecConfig = serde_json::from_str(&text).unwrap();
    assert_eq!(serde_json::to_string(&back).unwrap(), text);
}
