//! Fidelity against Gymnasium 1.4.0: replays the recorded episodes kept in
//! `tests/fixtures/` (trimmed copies of the Gymnasium reference recordings
//! `trajectories/*.json`: gymnasium 1.4.0, numpy 2.4.6, pybox2d 2.3.10).

use std::path::PathBuf;

use xlvin_envs::reference::{self, RecordedAction, ReferenceFile};
use xlvin_envs::{Action, Env, EnvError, NumpyRng, make};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

fn load(name: &str) -> ReferenceFile {
    reference::load(fixture(name)).expect("fixture loads")
}

/// Replays a fixture and checks that it matches within the classic-control tolerance,
/// with every reset, step and flag compared.
fn assert_replays(name: &str, expected_env: &str) {
    let file = load(name);
    assert_eq!(file.env_id, expected_env);
    let stats = reference::replay(&file).expect("replay runs");
    let n_steps: usize = file
        .episodes
        .iter()
        .chain(&file.policy_episodes)
        .map(|e| e.steps.len())
        .sum();
    assert_eq!(
        stats.episodes,
        file.episodes.len() + file.policy_episodes.len()
    );
    assert_eq!(
        stats.steps, n_steps,
        "every recorded step replayed: {stats:?}"
    );
    let tol = reference::tolerance(expected_env).unwrap();
    assert!(stats.passes(tol), "{expected_env} deviates: {stats:#?}");
}

#[test]
fn cartpole_v1_replays_gymnasium() {
    assert_replays("CartPole-v1.json", "CartPole-v1");
}

#[test]
fn acrobot_v1_replays_gymnasium() {
    assert_replays("Acrobot-v1.json", "Acrobot-v1");
}

#[test]
fn mountain_car_v0_replays_gymnasium() {
    assert_replays("MountainCar-v0.json", "MountainCar-v0");
}

#[test]
fn fixtures_cover_termination_and_truncation() {
    // The fixtures were picked to exercise both episode ends of every env; guard that.
    for (name, want_term, want_trunc) in [
        ("CartPole-v1.json", true, true),
        ("Acrobot-v1.json", true, false),
        ("MountainCar-v0.json", true, true),
    ] {
        let f = load(name);
        let last: Vec<_> = f
            .episodes
            .iter()
            .chain(&f.policy_episodes)
            .filter_map(|e| e.steps.last())
            .collect();
        assert_eq!(last.iter().any(|s| s.terminated), want_term, "{name}");
        assert_eq!(last.iter().any(|s| s.truncated), want_trunc, "{name}");
    }
}

#[test]
fn seeded_reset_draws_gymnasiums_initial_state_exactly() {
    for name in ["CartPole-v1.json", "Acrobot-v1.json", "MountainCar-v0.json"] {
        let f = load(name);
        let mut env = make(&f.env_id).unwrap();
        for ep in f.episodes.iter().chain(&f.policy_episodes) {
            let obs: Vec<f64> = env
                .reset(ep.seed)
                .unwrap()
                .iter()
                .map(|&v| f64::from(v))
                .collect();
            assert_eq!(
                Some(&obs),
                ep.initial_observation.as_ref(),
                "{name} {:?}",
                ep.seed
            );
            assert_eq!(
                Some(env.state().unwrap()),
                ep.initial_state,
                "{name} {:?}",
                ep.seed
            );
        }
    }
}

#[test]
fn recorded_random_actions_are_numpy_integers_of_seed_plus_1000() {
    // The protocol: rng = default_rng(1000 + seed); a = rng.integers(n) per step.
    for name in ["CartPole-v1.json", "Acrobot-v1.json", "MountainCar-v0.json"] {
        let f = load(name);
        let n = make(&f.env_id)
            .unwrap()
            .action_space()
            .discrete_n()
            .unwrap() as u64;
        for ep in &f.episodes {
            let mut rng = NumpyRng::from_seed(1000 + ep.seed.unwrap());
            for (t, a) in ep.actions.iter().enumerate() {
                let ours = rng.integers(n).unwrap() as usize;
                assert_eq!(
                    &RecordedAction::Discrete(ours),
                    a,
                    "{name} seed {:?} t {t}",
                    ep.seed
                );
            }
        }
    }
}

#[test]
fn cartpole_v0_truncates_the_v1_recording_at_200_steps() {
    let f = load("CartPole-v1.json");
    let ep = f
        .policy_episodes
        .iter()
        .find(|e| e.steps.len() == 500)
        .expect("a 500-step policy episode");
    let mut env = make("CartPole-v0").unwrap();
    env.reset(Some(0)).unwrap();
    env.set_state(ep.initial_state.as_ref().unwrap()).unwrap();
    for (t, (a, rec)) in ep.actions.iter().zip(&ep.steps).take(200).enumerate() {
        let s = env.step(a.as_action()).unwrap();
        let obs: Vec<f64> = s.observation.iter().map(|&v| f64::from(v)).collect();
        assert_eq!(obs, rec.obs, "t {t}");
        assert!(!s.terminated);
        assert_eq!(s.truncated, t == 199, "t {t}");
    }
    assert_eq!(
        env.step(Action::Discrete(0)).unwrap_err(),
        EnvError::EpisodeOver
    );
}
