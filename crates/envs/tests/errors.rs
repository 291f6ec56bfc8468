//! Misuse returns typed errors, never panics: invalid actions, `step` before `reset` or
//! after the end, and non-finite states, for every registered environment.

use xlvin_envs::registry::SPECS;
use xlvin_envs::{Action, Env, EnvError, make, make_unwrapped};

/// A state whose next step overflows to NaN/inf, per environment.
fn exploding_state(id: &str) -> Vec<f64> {
    match id {
        "CartPole-v0" | "CartPole-v1" => vec![0.0, 0.0, 0.0, 1e300],
        "Acrobot-v1" => vec![0.0, 0.0, 1e300, 1e300],
        "MountainCar-v0" => vec![1e308, 0.0],
        other => panic!("no exploding state for {other}"),
    }
}

#[test]
fn step_before_reset_is_not_reset() {
    for s in SPECS {
        for mut env in [make(s.id).unwrap(), make_unwrapped(s.id).unwrap()] {
            assert_eq!(
                env.step(Action::Discrete(0)).unwrap_err(),
                EnvError::NotReset,
                "{}",
                s.id
            );
        }
    }
}

#[test]
fn out_of_range_and_continuous_actions_are_invalid_and_harmless() {
    for s in SPECS {
        let mut env = make(s.id).unwrap();
        let obs0 = env.reset(Some(3)).unwrap().to_vec();
        let n = env.action_space().discrete_n().unwrap();
        assert!(matches!(
            env.step(Action::Discrete(n)),
            Err(EnvError::InvalidAction(_))
        ));
        assert!(matches!(
            env.step(Action::Continuous(&[0.5])),
            Err(EnvError::InvalidAction(_))
        ));
        // The episode goes on from the same state.
        assert_eq!(env.state().unwrap().len(), env.state().unwrap().len());
        let mut fresh = make(s.id).unwrap();
        assert_eq!(fresh.reset(Some(3)).unwrap(), obs0.as_slice());
        let a = env.step(Action::Discrete(0)).unwrap().observation.to_vec();
        let b = fresh
            .step(Action::Discrete(0))
            .unwrap()
            .observation
            .to_vec();
        assert_eq!(a, b, "{}", s.id);
    }
}

#[test]
fn step_after_termination_is_episode_over_until_reset() {
    for s in SPECS {
        let mut env = make(s.id).unwrap();
        env.reset(Some(0)).unwrap();
        let mut steps = 0;
        loop {
            let st = env.step(Action::Discrete(steps % 2)).unwrap();
            steps += 1;
            if st.done() {
                break;
            }
        }
        assert!(steps <= s.max_episode_steps);
        assert_eq!(
            env.step(Action::Discrete(0)).unwrap_err(),
            EnvError::EpisodeOver,
            "{}",
            s.id
        );
        env.reset(None).unwrap();
        assert!(env.step(Action::Discrete(0)).is_ok());
    }
}

#[test]
fn unwrapped_step_after_termination_is_episode_over() {
    let mut env = make_unwrapped("CartPole-v1").unwrap();
    env.set_state(&[0.0, 0.0, 0.3, 0.0]).unwrap();
    assert!(env.step(Action::Discrete(1)).unwrap().terminated);
    assert_eq!(
        env.step(Action::Discrete(1)).unwrap_err(),
        EnvError::EpisodeOver
    );
}

#[test]
fn non_finite_or_misshapen_set_state_is_invalid_state() {
    for s in SPECS {
        let mut env = make(s.id).unwrap();
        let n = env.reset(Some(0)).unwrap().len();
        let dim = env.state().unwrap().len();
        assert!(n >= dim);
        let mut bad = vec![0.0; dim];
        bad[0] = f64::NAN;
        assert!(
            matches!(env.set_state(&bad), Err(EnvError::InvalidState(_))),
            "{}",
            s.id
        );
        bad[0] = f64::INFINITY;
        assert!(matches!(
            env.set_state(&bad),
            Err(EnvError::InvalidState(_))
        ));
        assert!(matches!(
            env.set_state(&vec![0.0; dim + 1]),
            Err(EnvError::InvalidState(_))
        ));
    }
}

#[test]
fn state_overflowing_to_nan_is_non_finite_state_and_ends_the_episode() {
    for s in SPECS {
        let mut env = make(s.id).unwrap();
        env.reset(Some(0)).unwrap();
        env.set_state(&exploding_state(s.id)).unwrap();
        assert!(
            matches!(
                env.step(Action::Discrete(1)),
                Err(EnvError::NonFiniteState(_))
            ),
            "{}",
            s.id
        );
        assert_eq!(
            env.step(Action::Discrete(1)).unwrap_err(),
            EnvError::EpisodeOver
        );
        assert!(env.reset(None).is_ok());
    }
}

#[test]
fn errors_display_their_cause() {
    let mut env = make("Acrobot-v1").unwrap();
    env.reset(Some(0)).unwrap();
    let msg = env.step(Action::Discrete(7)).unwrap_err().to_string();
    assert!(msg.contains('7') && msg.contains("Discrete(3)"), "{msg}");
}
