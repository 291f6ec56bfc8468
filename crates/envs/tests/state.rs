//! `state`/`set_state` capture everything that determines the next step: a fresh copy
//! given another's state continues identically (the property the reference replay relies
//! on), for every registered environment and many random states along random episodes.

use xlvin_envs::registry::SPECS;
use xlvin_envs::rng::NumpyRng;
use xlvin_envs::{Action, Env, make_unwrapped};

#[test]
fn a_copy_set_to_the_state_continues_identically() {
    let mut rng = NumpyRng::from_seed(77);
    for spec in SPECS {
        let mut a = make_unwrapped(spec.id).unwrap();
        let mut b = make_unwrapped(spec.id).unwrap();
        let k = a.action_space().discrete_n().unwrap() as u64;
        a.reset(Some(5)).unwrap();
        b.reset(Some(6)).unwrap();
        let mut compared = 0;
        for _ in 0..3_000 {
            b.set_state(&a.state().unwrap()).unwrap();
            let act = rng.integers(k).unwrap() as usize;
            let sa = a.step(Action::Discrete(act)).unwrap();
            let (obs_a, ra, ta) = (sa.observation.to_vec(), sa.reward, sa.terminated);
            let sb = b.step(Action::Discrete(act)).unwrap();
            assert_eq!(sb.observation, obs_a.as_slice(), "{}", spec.id);
            assert_eq!((sb.reward, sb.terminated), (ra, ta), "{}", spec.id);
            assert_eq!(a.state().unwrap(), b.state().unwrap(), "{}", spec.id);
            compared += 1;
            // Unwrapped envs have no time limit: restart MountainCar/Acrobot now and then.
            if ta || compared % 300 == 0 {
                a.reset(None).unwrap();
            }
        }
        assert_eq!(compared, 3_000);
    }
}

#[test]
fn set_state_observation_is_the_float32_cast_of_the_state() {
    // CartPole and MountainCar observe their state directly.
    for (id, state) in [
        ("CartPole-v1", vec![0.1, -0.2, 0.03, 0.4]),
        ("MountainCar-v0", vec![-0.5, 0.01]),
    ] {
        let mut env = make_unwrapped(id).unwrap();
        env.reset(Some(0)).unwrap();
        env.set_state(&state).unwrap();
        assert_eq!(env.state().unwrap(), state);
        // The observation after a no-op-ish step is the cast of the new state.
        let obs = env.step(Action::Discrete(1)).unwrap().observation.to_vec();
        let cast: Vec<f32> = env.state().unwrap().iter().map(|&v| v as f32).collect();
        assert_eq!(obs, cast, "{id}");
    }
}
