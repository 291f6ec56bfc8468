//! `VecEnv`: auto-reset, final observations, per-copy seeding, serial == parallel.

use xlvin_envs::vec_env::{Stepping, VecEnv, VecEnvError};
use xlvin_envs::{Action, Env, MountainCar, TimeLimit, make};

/// Deterministic actions from a simple LCG, so tests need no RNG crate.
fn actions(t: usize, n: usize, k: usize) -> Vec<usize> {
    (0..n)
        .map(|i| ((t * 2_654_435_761 + i * 40_503) >> 7) % k)
        .collect()
}

#[test]
fn copies_match_single_envs_seeded_seed_plus_i_including_auto_reset() {
    let (n, seed) = (4, 10);
    let mut venv = VecEnv::make("CartPole-v1", n).unwrap();
    let mut singles: Vec<_> = (0..n).map(|_| make("CartPole-v1").unwrap()).collect();
    let obs = venv.reset(Some(seed)).unwrap().to_vec();
    for (i, e) in singles.iter_mut().enumerate() {
        assert_eq!(
            e.reset(Some(seed + i as u64)).unwrap(),
            &obs[i * 4..(i + 1) * 4]
        );
    }
    let mut resets = 0;
    for t in 0..300 {
        let a = actions(t, n, 2);
        venv.step(&a).unwrap();
        for (i, e) in singles.iter_mut().enumerate() {
            let s = e.step(Action::Discrete(a[i])).unwrap();
            let (obs, rew, term, trunc) =
                (s.observation.to_vec(), s.reward, s.terminated, s.truncated);
            assert_eq!(
                &venv.final_observations()[i * 4..(i + 1) * 4],
                obs.as_slice()
            );
            assert_eq!(venv.rewards()[i], rew as f32);
            assert_eq!((venv.terminated()[i], venv.truncated()[i]), (term, trunc));
            if term || trunc {
                resets += 1;
                assert_eq!(venv.final_observation(i), Some(obs.as_slice()));
                let next = e.reset(None).unwrap();
                assert_eq!(venv.observation(i).unwrap(), next);
            } else {
                assert_eq!(venv.final_observation(i), None);
                assert_eq!(venv.observation(i).unwrap(), obs.as_slice());
            }
        }
    }
    assert!(
        resets > 10,
        "random play ends CartPole episodes often ({resets})"
    );
}

#[test]
fn truncated_episode_keeps_its_final_observation_and_statistics() {
    let envs: Vec<Box<dyn Env + Send>> = (0..2)
        .map(|_| Box::new(TimeLimit::new(MountainCar::new(), 3)) as Box<dyn Env + Send>)
        .collect();
    let mut venv = VecEnv::new(envs).unwrap();
    venv.reset(Some(0)).unwrap();
    venv.step(&[1, 1]).unwrap();
    venv.step(&[1, 1]).unwrap();
    assert_eq!(venv.episode_lengths(), &[2, 2]);
    let before = venv.observations().to_vec();
    venv.step(&[2, 0]).unwrap();
    assert_eq!(venv.truncated(), &[true, true]);
    assert_eq!(venv.terminated(), &[false, false]);
    let finished: Vec<_> = venv.finished_episodes().collect();
    assert_eq!(finished, vec![(0, -3.0, 3), (1, -3.0, 3)]);
    assert_eq!(venv.episode_lengths(), &[0, 0]);
    // The final observation follows from the previous one; the new one is a reset.
    let f = venv.final_observations();
    assert_ne!(&f[0..2], &before[0..2]);
    for i in 0..2 {
        let o = venv.observation(i).unwrap();
        assert_eq!(o[1], 0.0, "reset velocity is 0");
        assert!((-0.6..-0.4).contains(&o[0]));
    }
}

#[test]
fn parallel_stepping_gives_the_same_results_as_serial() {
    let n = 64;
    let mut serial = VecEnv::make("Acrobot-v1", n).unwrap();
    let mut parallel = VecEnv::make("Acrobot-v1", n)
        .unwrap()
        .with_stepping(Stepping::ParallelFrom(8));
    assert_eq!(
        serial.reset(Some(5)).unwrap(),
        parallel.reset(Some(5)).unwrap()
    );
    for t in 0..600 {
        let a = actions(t, n, 3);
        serial.step(&a).unwrap();
        parallel.step(&a).unwrap();
        assert_eq!(serial.observations(), parallel.observations());
        assert_eq!(serial.final_observations(), parallel.final_observations());
        assert_eq!(serial.rewards(), parallel.rewards());
        assert_eq!(serial.terminated(), parallel.terminated());
        assert_eq!(serial.truncated(), parallel.truncated());
    }
}

#[test]
fn misuse_is_reported() {
    assert_eq!(VecEnv::new(Vec::new()).unwrap_err(), VecEnvError::Empty);
    let mixed = vec![make("CartPole-v1").unwrap(), make("Acrobot-v1").unwrap()];
    assert!(matches!(
        VecEnv::new(mixed),
        Err(VecEnvError::Mismatch { index: 1, .. })
    ));
    assert!(matches!(
        VecEnv::make("Nope-v0", 2),
        Err(VecEnvError::Env { .. })
    ));

    let mut venv = VecEnv::make("MountainCar-v0", 3).unwrap();
    assert_eq!(venv.step(&[0, 0, 0]).unwrap_err(), VecEnvError::NotReset);
    venv.reset(Some(1)).unwrap();
    assert!(matches!(
        venv.step(&[0, 0]),
        Err(VecEnvError::ActionCount { got: 2, .. })
    ));
    assert!(matches!(
        venv.step(&[0, 3, 0]),
        Err(VecEnvError::Env { index: 1, .. })
    ));
    assert!(matches!(
        venv.step_continuous(&[0.0; 3]),
        Err(VecEnvError::ActionCount { .. })
    ));
    // Rejected actions left every copy untouched: stepping still works.
    venv.step(&[0, 1, 2]).unwrap();
    assert_eq!(venv.episode_lengths(), &[1, 1, 1]);
}
