//! `TimeLimit` truncation, as Gymnasium's wrapper.

use xlvin_envs::{Action, CartPole, Env, EnvError, MountainCar, TimeLimit};

#[test]
fn truncates_exactly_at_the_limit() {
    let mut env = TimeLimit::new(MountainCar::new(), 5);
    env.reset(Some(1)).unwrap();
    for t in 1..=5 {
        let s = env.step(Action::Discrete(1)).unwrap();
        assert!(!s.terminated);
        assert_eq!(s.truncated, t == 5, "t {t}");
        assert_eq!(env.elapsed_steps(), t);
    }
    assert_eq!(
        env.step(Action::Discrete(1)).unwrap_err(),
        EnvError::EpisodeOver
    );
}

#[test]
fn reset_and_set_state_restart_the_count() {
    let mut env = TimeLimit::new(MountainCar::new(), 3);
    env.reset(Some(1)).unwrap();
    env.step(Action::Discrete(1)).unwrap();
    env.step(Action::Discrete(1)).unwrap();
    env.reset(None).unwrap();
    assert_eq!(env.elapsed_steps(), 0);
    env.step(Action::Discrete(1)).unwrap();
    env.set_state(&[-0.5, 0.0]).unwrap();
    assert_eq!(env.elapsed_steps(), 0);
    let flags: Vec<bool> = (0..3)
        .map(|_| env.step(Action::Discrete(1)).unwrap().truncated)
        .collect();
    assert_eq!(flags, [false, false, true]);
}

#[test]
fn termination_on_the_last_step_sets_both_flags() {
    let mut env = TimeLimit::new(CartPole::v1(), 1);
    env.reset(Some(0)).unwrap();
    env.set_state(&[0.0, 0.0, 0.3, 0.0]).unwrap();
    let s = env.step(Action::Discrete(0)).unwrap();
    assert!(s.terminated && s.truncated);
    assert_eq!(s.reward, 1.0);
}

#[test]
fn invalid_action_does_not_count_or_end_the_episode() {
    let mut env = TimeLimit::new(CartPole::v0(), 2);
    env.reset(Some(0)).unwrap();
    assert!(env.step(Action::Discrete(2)).is_err());
    assert_eq!(env.elapsed_steps(), 0);
    assert!(!env.step(Action::Discrete(0)).unwrap().truncated);
    assert!(env.step(Action::Discrete(0)).unwrap().truncated);
    assert_eq!(env.max_episode_steps(), Some(2));
}
