//! Random-policy collection and TransE pretraining on a small deterministic environment
//! defined here (so the test does not depend on any other crate's dynamics).

use burn::prelude::*;
use xlvin_envs::{Action, Env, EnvError, Space, Step};
use xlvin_transition::{
    LatentModelConfig, Negatives, PretrainConfig, TransitionError, collect_random_transitions,
    pretrain, pretrain_random_policy,
};

/// A ring of `N` cells, observation one-hot, actions 0 = left, 1 = right; truncated after
/// `LIMIT` steps.
struct Ring {
    pos: usize,
    steps: usize,
    obs: [f32; N],
    running: bool,
    action_space: Space,
    observation_space: Space,
}

const N: usize = 6;
const LIMIT: usize = 15;

impl Ring {
    fn new() -> Self {
        Ring {
            pos: 0,
            steps: 0,
            obs: [0.0; N],
            running: false,
            action_space: Space::Discrete { n: 2 },
            observation_space: Space::Box {
                low: vec![0.0; N],
                high: vec![1.0; N],
                shape: vec![N],
            },
        }
    }
}

impl Env for Ring {
    fn id(&self) -> &str {
        "Ring-v0"
    }
    fn action_space(&self) -> &Space {
        &self.action_space
    }
    fn observation_space(&self) -> &Space {
        &self.observation_space
    }
    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        self.pos = seed.map_or(self.pos, |s| s as usize % N);
        self.steps = 0;
        self.running = true;
        self.obs = [0.0; N];
        self.obs[self.pos] = 1.0;
        Ok(&self.obs)
    }
    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        if !self.running {
            return Err(EnvError::EpisodeOver);
        }
        match action {
            Action::Discrete(0) => self.pos = (self.pos + N - 1) % N,
            Action::Discrete(1) => self.pos = (self.pos + 1) % N,
            other => return Err(EnvError::InvalidAction(format!("{other:?}"))),
        }
        self.steps += 1;
        self.obs = [0.0; N];
        self.obs[self.pos] = 1.0;
        let truncated = self.steps >= LIMIT;
        self.running = !truncated;
        Ok(Step {
            observation: &self.obs,
            reward: 0.0,
            terminated: false,
            truncated,
        })
    }
}

#[test]
fn collection_records_consistent_transitions() {
    let mut env = Ring::new();
    let data = collect_random_transitions(&mut env, 4, None, 3).unwrap();
    assert_eq!(data.len(), 4 * LIMIT);
    assert_eq!((data.obs_dim, data.num_actions, data.episodes), (N, 2, 4));
    for i in 0..data.len() {
        let s = data.obs[i * N..(i + 1) * N]
            .iter()
            .position(|&x| x == 1.0)
            .unwrap();
        let s2 = data.next_obs[i * N..(i + 1) * N]
            .iter()
            .position(|&x| x == 1.0)
            .unwrap();
        let expected = if data.actions[i] == 0 {
            (s + N - 1) % N
        } else {
            (s + 1) % N
        };
        assert_eq!(s2, expected, "transition {i}");
        // Within an episode, s of step i+1 is s' of step i.
        if (i + 1) % LIMIT != 0 {
            assert_eq!(
                data.next_obs[i * N..(i + 1) * N],
                data.obs[(i + 1) * N..(i + 2) * N]
            );
        }
    }
    // Same seed, same data.
    assert_eq!(
        data,
        collect_random_transitions(&mut Ring::new(), 4, None, 3).unwrap()
    );
    let capped = collect_random_transitions(&mut Ring::new(), 3, Some(5), 3).unwrap();
    assert_eq!(capped.len(), 15);
}

#[test]
fn pretraining_lowers_the_transe_loss_and_counts_transitions() {
    let device = Device::flex().autodiff();
    let model = LatentModelConfig::mlp(N, 2, 16, 4)
        .with_seed(1)
        .init(&device);
    let config = PretrainConfig::new()
        .with_episodes(8)
        .with_epochs(30)
        .with_batch_size(32)
        .with_learning_rate(3e-3)
        .with_progress(false);
    let mut env = Ring::new();
    let data = collect_random_transitions(&mut env, 8, None, config.seed).unwrap();
    // Evaluate in a scrambled order: in collection order the rolled negative of sample i is
    // sample i + 1, whose state *is* s'_i, and the hinge could never be satisfied.
    // 7 is coprime to the 120 transitions, so this visits each one once.
    let order: Vec<usize> = (0..data.len()).map(|i| (7 * i) % data.len()).collect();
    let (obs, actions, next) = data.batch(&order, &device);
    let before: f32 = model
        .transe_loss(
            obs.clone(),
            actions.clone(),
            next.clone(),
            Negatives::Roll(1),
        )
        .into_scalar();
    let (trained, report) =
        pretrain_random_policy(model, &mut Ring::new(), &config, &device).unwrap();
    let after: f32 = trained
        .transe_loss(obs, actions, next, Negatives::Roll(1))
        .into_scalar();
    assert_eq!(report.transitions, 8 * LIMIT);
    assert_eq!(report.episodes, 8);
    assert_eq!(report.epoch_losses.len(), 30);
    assert_eq!(report.updates, 30 * (8 * LIMIT).div_ceil(32));
    assert!(after < 0.5 * before, "before {before}, after {after}");
}

#[test]
fn bad_inputs_are_errors() {
    let autodiff = Device::flex().autodiff();
    let config = PretrainConfig::new().with_progress(false);
    let data = collect_random_transitions(&mut Ring::new(), 1, None, 0).unwrap();
    let wrong_obs = LatentModelConfig::mlp(N + 1, 2, 8, 4).init(&autodiff);
    assert!(matches!(
        pretrain(wrong_obs, &data, &config, &autodiff),
        Err(TransitionError::Shape(_))
    ));
    let wrong_actions = LatentModelConfig::mlp(N, 3, 8, 4).init(&autodiff);
    assert!(matches!(
        pretrain(wrong_actions, &data, &config, &autodiff),
        Err(TransitionError::Shape(_))
    ));
    let plain = Device::flex();
    let model = LatentModelConfig::mlp(N, 2, 8, 4).init(&plain);
    assert!(matches!(
        pretrain(model, &data, &config, &plain),
        Err(TransitionError::NotAutodiff(_))
    ));
    let model = LatentModelConfig::mlp(N, 2, 8, 4).init(&autodiff);
    let empty = collect_random_transitions(&mut Ring::new(), 0, None, 0).unwrap();
    assert!(matches!(
        pretrain(model.clone(), &empty, &config, &autodiff),
        Err(TransitionError::Empty)
    ));
    let tiny_batch = config.clone().with_batch_size(1);
    assert!(matches!(
        pretrain(model, &data, &tiny_batch, &autodiff),
        Err(TransitionError::Config(_))
    ));
}
