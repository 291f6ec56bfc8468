//! The authors' PPO phase: the auto-reset collection, Monte-Carlo returns with and without
//! truncation bootstrapping, advantages normalised once, `pi_old` fixed at collection,
//! `drop_last` minibatches and the per-update hook.

mod common;

use std::time::{Duration, Instant};

use burn::module::Module;
use burn::tensor::activation::log_softmax;
use burn::tensor::{Device, Tensor, TensorData};
use common::Corridor;
use xlvin_envs::{Action, Env};
use xlvin_ppo::{
    ActorCritic, AdvantageEstimator, AdvantageInputs, Learner, MlpActorCritic,
    MlpActorCriticConfig, PpoConfig, PpoError, Regime, UpdateStats, absorbing_mask,
    compute_advantages,
};

fn cartpoles(n: usize) -> Vec<Box<dyn Env + Send>> {
    (0..n)
        .map(|_| xlvin_envs::make("CartPole-v0").unwrap())
        .collect()
}

fn corridors(n: usize, length: usize, limit: usize) -> Vec<Box<dyn Env + Send>> {
    (0..n).map(|_| Corridor::boxed(length, limit)).collect()
}

fn mlp(obs_dim: usize, device: &Device, seed: u64) -> MlpActorCritic {
    MlpActorCriticConfig::new(obs_dim, 2)
        .with_hidden(vec![16])
        .with_seed(seed)
        .init(device)
}

/// Log-probabilities `[n * 2]` and values `[n]` of `policy` at the flat observations `obs`.
fn forward(
    policy: &MlpActorCritic,
    obs: &[f32],
    obs_dim: usize,
    device: &Device,
) -> (Vec<f32>, Vec<f32>) {
    let n = obs.len() / obs_dim;
    let x = Tensor::<2>::from_data(TensorData::new(obs.to_vec(), [n, obs_dim]), device);
    let out = policy.forward(x);
    let lp = log_softmax(out.logits, 1)
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    let v = out.value.into_data().try_to_vec::<f32>().unwrap();
    (lp, v)
}

/// The authors' CartPole-v0 phase, scaled down.
fn authors_config(
    num_envs: usize,
    rollouts: usize,
    min_episodes: usize,
    ppo_updates: usize,
) -> PpoConfig {
    PpoConfig {
        regime: Regime::AutoReset {
            num_envs,
            rollouts,
            min_episodes,
            ppo_updates,
        },
        learning_rate: 1e-3,
        anneal_lr: false,
        adam_eps: 1e-8,
        advantage: AdvantageEstimator::Discounted,
        update_epochs: 1,
        minibatch_size: Some(32),
        normalize_advantages: false,
        normalize_advantages_once: true,
        bootstrap_truncation: false,
        refresh_before_update: false,
        target_kl: None,
        ..PpoConfig::default()
    }
}

#[test]
fn monte_carlo_returns_bootstrap_rollout_cuts_always_and_truncations_only_when_asked() {
    // One lane: steps 0-1 an episode truncated at step 1 (critic says 10 after it), steps
    // 2-4 an episode cut by the rollout at step 4 (critic says 20 after it).
    let rewards = [1.0f32; 5];
    let values = [0.0f32; 5];
    let next_values = [0.0f32, 10.0, 0.0, 0.0, 20.0];
    let terminated = [false; 5];
    let truncated = [false, true, false, false, false];
    let ends = [false, true, false, false, true];
    let gamma = 0.5;
    let returns_with = |bootstrap_truncation: bool| {
        let absorbing = absorbing_mask(&terminated, &truncated, bootstrap_truncation);
        let inputs = AdvantageInputs {
            rewards: &rewards,
            values: &values,
            next_values: &next_values,
            terminated: &absorbing,
            ends: &ends,
            valid: None,
            lanes: 1,
        };
        let (mut adv, mut ret) = ([0.0f32; 5], [0.0f32; 5]);
        compute_advantages(
            AdvantageEstimator::Discounted,
            gamma,
            1.0,
            &inputs,
            &mut adv,
            &mut ret,
        )
        .unwrap();
        ret
    };
    // G4 = 1 + 0.5 * 20, G3 = 1 + 0.5 * G4, G2 = 1 + 0.5 * G3.
    // Bootstrapped truncation: G1 = 1 + 0.5 * 10, G0 = 1 + 0.5 * G1; else G1 = 1.
    assert_eq!(returns_with(true), [4.0, 6.0, 4.25, 6.5, 11.0]);
    assert_eq!(returns_with(false), [1.5, 1.0, 4.25, 6.5, 11.0]);
}

#[test]
fn the_learner_zeroes_values_after_truncations_only_without_truncation_bootstrapping() {
    let device = Device::flex().autodiff();
    let inner = device.clone().without_autodiff();
    let gamma = 0.9f32;
    for bootstrap_truncation in [true, false] {
        let cfg = PpoConfig {
            regime: Regime::Steps {
                num_envs: 1,
                num_steps: 7,
                total_steps: 7,
            },
            gamma: gamma as f64,
            advantage: AdvantageEstimator::Discounted,
            bootstrap_truncation,
            ..PpoConfig::default()
        };
        // Length 100 never terminates; limit 3 truncates at steps 2 and 5, step 6 is cut.
        let mut learner =
            Learner::new(mlp(2, &device, 5), corridors(1, 100, 3), cfg, 11, &device).unwrap();
        let before = learner.model().valid();
        learner.iterate().unwrap();
        let b = learner.last_rollout();
        assert_eq!(
            b.truncated[..7],
            [false, false, true, false, false, true, false]
        );
        assert!(b.ends[6] && !b.terminated[6] && !b.truncated[6]);
        let v_after = |i: usize| forward(&before, &b.next_obs[i * 2..i * 2 + 2], 2, &inner).1[0];
        let r = |i: usize| b.rewards[i];
        // Hand recursion from the rewards and the collecting critic.
        let tail = if bootstrap_truncation { 1.0 } else { 0.0 };
        let g6 = r(6) + gamma * v_after(6);
        let g5 = r(5) + tail * gamma * v_after(5);
        let g4 = r(4) + gamma * g5;
        let g3 = r(3) + gamma * g4;
        let g2 = r(2) + tail * gamma * v_after(2);
        let g1 = r(1) + gamma * g2;
        let g0 = r(0) + gamma * g1;
        let want = [g0, g1, g2, g3, g4, g5, g6];
        for (i, w) in want.iter().enumerate() {
            assert!(
                (b.returns[i] - w).abs() < 1e-5,
                "slot {i}: {} vs {w}",
                b.returns[i]
            );
        }
        if !bootstrap_truncation {
            assert_eq!((b.next_values[2], b.next_values[5]), (0.0, 0.0));
        }
    }
}

#[test]
fn the_auto_reset_collector_stops_at_the_first_step_with_enough_episodes_and_cuts_the_rest() {
    let device = Device::flex().autodiff();
    let inner = device.clone().without_autodiff();
    let (num_envs, min_episodes, seed) = (4usize, 6usize, 3u64);
    let cfg = authors_config(num_envs, 2, min_episodes, 1);
    let mut learner =
        Learner::new(mlp(4, &device, 1), cartpoles(num_envs), cfg, seed, &device).unwrap();
    for rollout in 0..2 {
        let collector = learner.model().valid();
        let report = learner.iterate().unwrap();
        let b = learner.last_rollout();
        let t_used = b.used_steps;
        assert!(t_used > 0);
        // All lanes step at every time step.
        assert_eq!(report.rollout_steps, num_envs * t_used);
        assert!(b.valid[..b.used_slots()].iter().all(|&v| v));
        // Episodes ended per time step: the quota is met at the last one, not before.
        let ended_at = |t: usize| {
            (0..num_envs)
                .filter(|&l| b.terminated[t * num_envs + l] || b.truncated[t * num_envs + l])
                .count()
        };
        let before_last: usize = (0..t_used - 1).map(ended_at).sum();
        let total = before_last + ended_at(t_used - 1);
        assert!(
            before_last < min_episodes && total >= min_episodes,
            "{before_last} {total}"
        );
        assert_eq!(report.episodes.len(), total);
        // The last step cuts the running episodes: an end, not a termination, bootstrapped
        // from the collecting critic on the true next observation.
        let last = (t_used - 1) * num_envs;
        let mut cut = 0;
        for lane in 0..num_envs {
            let i = last + lane;
            assert!(b.ends[i]);
            if !b.terminated[i] && !b.truncated[i] {
                cut += 1;
                let v = forward(&collector, &b.next_obs[i * 4..i * 4 + 4], 4, &inner).1[0];
                assert!((b.next_values[i] - v).abs() < 1e-5, "lane {lane}");
                assert!((b.returns[i] - (b.rewards[i] + 0.99 * v)).abs() < 1e-4);
            }
        }
        assert!(cut > 0, "some episode is still running at the cut");
        // Node-by-node reference of every lane: a fresh CartPole-v0 seeded as the spec
        // says, replaying the stored actions, auto-reset with `None`.
        for lane in 0..num_envs {
            let mut env = xlvin_envs::make("CartPole-v0").unwrap();
            let lane_seed = xlvin_seeds::train_env_seed(seed, (rollout * num_envs + lane) as u64);
            let mut obs = env.reset(Some(lane_seed)).unwrap().to_vec();
            for t in 0..t_used {
                let i = t * num_envs + lane;
                assert_eq!(
                    &b.obs[i * 4..i * 4 + 4],
                    &obs[..],
                    "rollout {rollout} lane {lane} t {t}"
                );
                let s = env.step(Action::Discrete(b.actions[i])).unwrap();
                assert_eq!(&b.next_obs[i * 4..i * 4 + 4], s.observation);
                assert_eq!(
                    (b.terminated[i], b.truncated[i]),
                    (s.terminated, s.truncated)
                );
                assert_eq!(b.rewards[i], s.reward as f32);
                let done = s.terminated || s.truncated;
                obs = s.observation.to_vec();
                if done {
                    obs = env.reset(None).unwrap().to_vec();
                } else if t + 1 < t_used {
                    assert!(!b.ends[i]);
                }
            }
        }
    }
}

#[test]
fn the_auto_reset_regime_needs_a_step_limit_and_positive_settings() {
    let device = Device::flex().autodiff();
    let cfg = authors_config(2, 1, 3, 1);
    // CartPole-v0 without its TimeLimit wrapper has no step limit.
    let unlimited: Vec<Box<dyn Env + Send>> = (0..2)
        .map(|_| Box::new(xlvin_envs::CartPole::v0()) as Box<dyn Env + Send>)
        .collect();
    let err = Learner::new(mlp(4, &device, 0), unlimited, cfg, 0, &device).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("auto-reset regime needs a step limit"),
        "{msg}"
    );
    let bad = authors_config(2, 1, 0, 1);
    let msg = bad.validate().unwrap_err().to_string();
    assert!(msg.contains("min_episodes"), "{msg}");
}

#[test]
fn with_refresh_off_pi_old_values_and_advantages_stay_as_collected_for_every_update() {
    let device = Device::flex().autodiff();
    let inner = device.clone().without_autodiff();
    let run = |ppo_updates: usize, refresh: bool| {
        let cfg = PpoConfig {
            refresh_before_update: refresh,
            ..authors_config(3, 1, 4, ppo_updates)
        };
        let mut learner = Learner::new(mlp(4, &device, 2), cartpoles(3), cfg, 8, &device).unwrap();
        let collector = learner.model().valid();
        learner.iterate().unwrap();
        let b = learner.last_rollout().clone();
        (collector, b, learner.model().valid())
    };
    let (collector, one, _) = run(1, false);
    let (_, many, trained) = run(6, false);
    let n = one.used_slots();
    assert_eq!(many.used_slots(), n);
    // Identical after 1 and after 6 updates: nothing recomputed them between updates.
    assert_eq!(one.log_probs[..n], many.log_probs[..n]);
    assert_eq!(one.values[..n], many.values[..n]);
    assert_eq!(one.next_values[..n], many.next_values[..n]);
    assert_eq!(one.advantages[..n], many.advantages[..n]);
    assert_eq!(one.returns[..n], many.returns[..n]);
    // ... and they are the collecting policy's.
    let (lp, v) = forward(&collector, &many.obs[..n * 4], 4, &inner);
    for i in 0..n {
        assert!(
            (many.log_probs[i] - lp[i * 2 + many.actions[i]]).abs() < 1e-5,
            "slot {i}"
        );
        assert!((many.values[i] - v[i]).abs() < 1e-5, "slot {i}");
    }
    // Advantages: the returns minus V_old, normalised once with the sample std and 1e-5.
    let raw: Vec<f64> = (0..n)
        .map(|i| (many.returns[i] - many.values[i]) as f64)
        .collect();
    let mean = raw.iter().sum::<f64>() / n as f64;
    let std = (raw.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
    for (i, a) in raw.iter().enumerate() {
        let want = (a - mean) / (std + 1e-5);
        assert!((many.advantages[i] as f64 - want).abs() < 1e-4, "slot {i}");
    }
    // The updates did change the policy, so a refresh would have changed pi_old.
    let (lp_trained, _) = forward(&trained, &many.obs[..n * 4], 4, &inner);
    assert!((0..n).any(|i| (lp_trained[i * 2 + many.actions[i]] - many.log_probs[i]).abs() > 1e-4));
    let (_, refreshed, _) = run(6, true);
    assert_ne!(refreshed.log_probs[..n], many.log_probs[..n]);
}

#[test]
fn a_minibatch_size_takes_floor_n_over_size_steps_and_one_step_for_small_batches() {
    let device = Device::flex().autodiff();
    for (num_envs, num_steps, epochs, want) in [
        (2usize, 150usize, 1usize, 2usize), // n = 300
        (2, 64, 1, 1),                      // n = 128
        (2, 40, 1, 1),                      // n = 80 < 128: the whole batch
        (2, 150, 2, 4),
    ] {
        let n = num_envs * num_steps;
        let cfg = PpoConfig {
            regime: Regime::Steps {
                num_envs,
                num_steps,
                total_steps: n as u64,
            },
            update_epochs: epochs,
            minibatch_size: Some(128),
            ..PpoConfig::default()
        };
        let mut learner =
            Learner::new(mlp(4, &device, 0), cartpoles(num_envs), cfg, 1, &device).unwrap();
        let report = learner.iterate().unwrap();
        let stats = &report.updates[0];
        assert_eq!(stats.batch_size, n);
        assert_eq!(stats.minibatch_steps, want, "n = {n}, epochs = {epochs}");
        let per_epoch = if n >= 128 { n / 128 } else { 1 };
        assert_eq!(stats.minibatch_steps, epochs * per_epoch);
    }
}

#[test]
fn iterate_with_calls_the_hook_after_every_update_without_changing_or_timing_the_run() {
    let device = Device::flex().autodiff();
    let inner = device.clone().without_autodiff();
    let cfg = authors_config(3, 2, 4, 3);
    let mut hooked =
        Learner::new(mlp(4, &device, 6), cartpoles(3), cfg.clone(), 4, &device).unwrap();
    let mut plain = Learner::new(mlp(4, &device, 6), cartpoles(3), cfg, 4, &device).unwrap();
    let probe = [0.01f32, -0.02, 0.03, 0.04];
    let nap = Duration::from_millis(30);
    let mut seen: Vec<UpdateStats> = Vec::new();
    let mut last_values = Vec::new();
    for iteration in 0..2 {
        let t0 = Instant::now();
        let report = hooked
            .iterate_with(|model: &MlpActorCritic, stats: &UpdateStats| {
                seen.push(stats.clone());
                last_values = forward(&model.valid(), &probe, 4, &inner).1;
                std::thread::sleep(nap);
                Ok::<(), PpoError>(())
            })
            .unwrap();
        let wall = t0.elapsed().as_secs_f64();
        let reference = plain.iterate().unwrap();
        // Three calls per iteration, with increasing global indices, the report's stats.
        assert_eq!(seen.len(), 3 * (iteration + 1));
        let this = &seen[3 * iteration..];
        let indices: Vec<usize> = this.iter().map(|s| s.update).collect();
        assert_eq!(
            indices,
            (3 * iteration..3 * iteration + 3).collect::<Vec<_>>()
        );
        assert!(this.iter().all(|s| s.iteration == iteration));
        assert_eq!(this, &report.updates[..]);
        // The hook neither changes the run nor counts in its time.
        assert_eq!(report.episodes, reference.episodes);
        assert_eq!(report.updates, reference.updates);
        assert!(
            report.collect_s + report.update_s <= wall - 3.0 * nap.as_secs_f64() + 1e-3,
            "{} + {} vs {wall}",
            report.collect_s,
            report.update_s
        );
        // The hook saw the just-updated model: after the last update, the learner's.
        let now = forward(&hooked.model().valid(), &probe, 4, &inner).1;
        assert_eq!(last_values, now);
    }
    assert!(hooked.is_finished());
}

#[test]
fn an_error_from_the_hook_ends_the_iteration_and_is_returned() {
    let device = Device::flex().autodiff();
    let cfg = authors_config(2, 1, 2, 5);
    let mut learner = Learner::new(mlp(4, &device, 0), cartpoles(2), cfg, 0, &device).unwrap();
    let mut calls = 0;
    let err = learner
        .iterate_with(|_, stats| {
            calls += 1;
            if stats.update == 1 {
                Err(PpoError::Config("evaluation failed".into()))
            } else {
                Ok(())
            }
        })
        .unwrap_err();
    assert_eq!(calls, 2);
    assert!(err.to_string().contains("evaluation failed"), "{err}");
    assert_eq!(learner.progress().updates, 2);
    assert_eq!(learner.progress().iteration, 0);
}
