//! The PPO loop on a deterministic corridor: bootstrapping at truncations, the episode
//! regime's quota, and checkpoint/resume.

mod common;

use burn::module::Module;
use burn::tensor::{Device, Tensor, TensorData};
use common::Corridor;
use xlvin_envs::Env;
use xlvin_ppo::{ActorCritic, Learner, MlpActorCritic, MlpActorCriticConfig, PpoConfig, Regime};

fn model(device: &Device, seed: u64) -> MlpActorCritic {
    MlpActorCriticConfig::new(2, 2)
        .with_hidden(vec![16])
        .with_seed(seed)
        .init(device)
}

fn corridors(n: usize, length: usize, limit: usize) -> Vec<Box<dyn Env + Send>> {
    (0..n).map(|_| Corridor::boxed(length, limit)).collect()
}

fn values_of(policy: &MlpActorCritic, obs: &[f32], device: &Device) -> Vec<f32> {
    let n = obs.len() / 2;
    let x = Tensor::<2>::from_data(TensorData::new(obs.to_vec(), [n, 2]), device);
    policy
        .forward(x)
        .value
        .into_data()
        .try_to_vec::<f32>()
        .unwrap()
}

#[test]
fn truncated_steps_bootstrap_from_the_final_observation_and_terminated_ones_do_not() {
    let device = Device::flex().autodiff();
    let cfg = PpoConfig {
        regime: Regime::Steps {
            num_envs: 2,
            num_steps: 16,
            total_steps: 64,
        },
        ..PpoConfig::default()
    };
    // Length 2 terminates after two forward moves; limit 3 truncates slow episodes.
    let mut learner = Learner::new(model(&device, 1), corridors(2, 2, 3), cfg, 7, &device).unwrap();
    let before = learner.model().valid();
    learner.iterate().unwrap();
    let b = learner.last_rollout();
    let inner = device.clone().without_autodiff();
    let (mut truncations, mut terminations) = (0, 0);
    for i in 0..b.used_slots() {
        assert!(b.valid[i]);
        let next = &b.next_obs[i * 2..i * 2 + 2];
        if b.truncated[i] {
            truncations += 1;
            // The final observation (step counter 3), not the next episode's reset state.
            assert_eq!(next[1], 3.0);
            let v = values_of(&before, next, &inner)[0];
            assert!((b.next_values[i] - v).abs() < 1e-5, "slot {i}");
            assert!(b.ends[i]);
        }
        if b.terminated[i] {
            terminations += 1;
            assert_eq!(next[0], 2.0);
            // A_t = r_t - V(s_t): no bootstrap, no continuation.
            let adv = b.rewards[i] - b.values[i];
            assert!((b.advantages[i] - adv).abs() < 1e-5, "slot {i}");
        }
        if b.ends[i] && i + 2 < b.used_slots() {
            // The next slot of the lane starts a fresh episode.
            assert_eq!(&b.obs[(i + 2) * 2..(i + 2) * 2 + 2], &[0.0, 0.0]);
        }
    }
    assert!(
        truncations > 0 && terminations > 0,
        "{truncations} {terminations}"
    );
    // The last step of each lane is a rollout cut that bootstraps.
    for lane in 0..2 {
        let i = 15 * 2 + lane;
        assert!(b.ends[i]);
    }
}

#[test]
fn episode_regime_sees_exactly_its_quota_of_whole_episodes() {
    let device = Device::flex().autodiff();
    let cfg = PpoConfig {
        regime: Regime::Episodes {
            num_envs: 2,
            rollouts: 2,
            episodes_per_rollout: 3,
            ppo_updates: 4,
        },
        num_minibatches: 2,
        ..PpoConfig::default()
    };
    let mut learner = Learner::new(model(&device, 2), corridors(2, 4, 6), cfg, 3, &device).unwrap();
    let mut steps = 0;
    for it in 0..2 {
        let r = learner.iterate().unwrap();
        assert_eq!(r.episodes.len(), 3);
        assert_eq!(r.updates.len(), 4);
        assert_eq!(r.updates[0].update, it * 4);
        let lengths: usize = r.episodes.iter().map(|e| e.length).sum();
        assert_eq!(r.rollout_steps, lengths);
        steps += lengths;
        assert_eq!(r.env_steps, steps as u64);
        let b = learner.last_rollout();
        let valid = b.valid[..b.used_slots()].iter().filter(|&&v| v).count();
        assert_eq!(valid, lengths);
        assert_eq!(b.ends[..b.used_slots()].iter().filter(|&&e| e).count(), 3);
        for u in &r.updates {
            assert!(u.policy_loss.is_finite() && u.value_loss.is_finite());
            assert!(u.entropy > 0.0 && u.entropy <= 2f64.ln() + 1e-6);
        }
    }
    assert!(learner.is_finished());
}

#[test]
fn resuming_an_episode_regime_run_reproduces_the_uninterrupted_run() {
    let device = Device::flex().autodiff();
    let cfg = PpoConfig {
        regime: Regime::Episodes {
            num_envs: 1,
            rollouts: 3,
            episodes_per_rollout: 2,
            ppo_updates: 3,
        },
        ..PpoConfig::default()
    };
    let mut straight = Learner::new(
        model(&device, 4),
        corridors(1, 5, 8),
        cfg.clone(),
        9,
        &device,
    )
    .unwrap();
    let mut reports = Vec::new();
    while !straight.is_finished() {
        reports.push(straight.iterate().unwrap());
    }

    let dir = std::env::temp_dir().join(format!("xlvin-ppo-resume-{}", std::process::id()));
    let mut first = Learner::new(
        model(&device, 4),
        corridors(1, 5, 8),
        cfg.clone(),
        9,
        &device,
    )
    .unwrap();
    first.iterate().unwrap();
    first.save_checkpoint(&dir).unwrap();
    drop(first);
    // A fresh process would build the model from another seed's weights: loading must
    // replace them.
    let mut resumed =
        Learner::new(model(&device, 99), corridors(1, 5, 8), cfg, 9, &device).unwrap();
    resumed.load_checkpoint(&dir).unwrap();
    assert_eq!(resumed.progress().iteration, 1);
    let mut later = Vec::new();
    while !resumed.is_finished() {
        later.push(resumed.iterate().unwrap());
    }
    std::fs::remove_dir_all(&dir).unwrap();
    for (a, b) in reports[1..].iter().zip(&later) {
        assert_eq!(a.episodes, b.episodes);
        assert_eq!(a.updates, b.updates);
    }
    let wa = straight.model().actor[0]
        .weight
        .val()
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    let wb = resumed.model().actor[0]
        .weight
        .val()
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    assert_eq!(wa, wb);
}

#[test]
fn configuration_errors_are_reported_not_panicked() {
    let device = Device::flex().autodiff();
    let cfg = PpoConfig::default(); // 4 environments
    let err = Learner::new(
        model(&device, 0),
        corridors(2, 3, 5),
        cfg.clone(),
        0,
        &device,
    )
    .unwrap_err();
    assert!(err.to_string().contains("4 environments"), "{err}");
    let err = Learner::new(
        model(&device, 0),
        corridors(4, 3, 5),
        cfg,
        0,
        &Device::flex(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("autodiff"), "{err}");
}

#[test]
fn a_missing_checkpoint_names_its_file_once_and_keeps_the_io_error_as_source() {
    use std::error::Error;

    let device = Device::flex().autodiff();
    let mut learner = Learner::new(
        model(&device, 0),
        corridors(4, 3, 5),
        PpoConfig::default(),
        0,
        &device,
    )
    .unwrap();
    let dir = std::env::temp_dir().join(format!("xlvin-ppo-no-checkpoint-{}", std::process::id()));
    let err = learner.load_checkpoint(&dir).unwrap_err();
    let state = dir.join("state.json");
    assert_eq!(
        err.to_string(),
        format!("reading checkpoint {} failed", state.display())
    );
    let source = err.source().expect("the io error is the source");
    let io = source
        .downcast_ref::<std::io::Error>()
        .expect("an io error");
    assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
}
