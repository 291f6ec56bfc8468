//! A corridor of `LEN` cells with the goal at one end, defined outside the environments
//! crate through the `Env` trait: the shape an environment of your own takes. Shared by
//! the PPO example here and the XLVIN example of `xlvin-agent`, with the training budget
//! and the greedy evaluation both use ([`ppo_config`], [`greedy_return`]).
//!
//! | | |
//! | --- | --- |
//! | actions | `Discrete(2)`: 0 left, 1 right |
//! | observation | `Box(0, 1, [LEN + 1])`: the one-hot of the agent's cell, then 1 if the goal is the right end (0: the left end) |
//! | reward | +1 on reaching the goal, -0.01 for every other step |
//! | start | the goal's end and a cell of `2..LEN - 2`, drawn uniformly (`reset(Some(seed))` reseeds) |
//! | episode end | `terminated` at the goal; `truncated` after `4 * LEN` steps |
//!
//! The optimal return is 0.95 to 0.99 (2 to 6 steps); a policy that ignores the goal's
//! side (always right, say) reaches it in half the episodes only.

use burn::tensor::Device;
use rand::{Rng, SeedableRng, rngs::SmallRng};
use xlvin_envs::{Action, Env, EnvError, Space, Step};
use xlvin_ppo::{ActorCritic, EvalMode, PpoConfig, PpoError, Regime, evaluate};

/// Cells of the corridor.
pub const LEN: usize = 8;
/// Observation width: the cell's one-hot and the goal's side.
pub const OBS: usize = LEN + 1;

/// The corridor environment.
#[derive(Debug)]
pub struct Corridor {
    cell: usize,
    goal: usize,
    steps: usize,
    started: bool,
    running: bool,
    obs: [f32; OBS],
    rng: SmallRng,
    actions: Space,
    observations: Space,
}

impl Corridor {
    /// A corridor whose first unseeded reset draws from `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            cell: 0,
            goal: LEN - 1,
            steps: 0,
            started: false,
            running: false,
            obs: [0.0; OBS],
            rng: SmallRng::seed_from_u64(seed),
            actions: Space::Discrete { n: 2 },
            observations: Space::uniform_box(0.0, 1.0, OBS),
        }
    }

    fn observe(&mut self) -> &[f32] {
        self.obs = [0.0; OBS];
        self.obs[self.cell] = 1.0;
        self.obs[LEN] = if self.goal == 0 { 0.0 } else { 1.0 };
        &self.obs
    }
}

impl Env for Corridor {
    fn id(&self) -> &str {
        "Corridor-v0"
    }

    fn action_space(&self) -> &Space {
        &self.actions
    }

    fn observation_space(&self) -> &Space {
        &self.observations
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        if let Some(seed) = seed {
            self.rng = SmallRng::seed_from_u64(seed);
        }
        self.goal = if self.rng.random_bool(0.5) {
            LEN - 1
        } else {
            0
        };
        self.cell = self.rng.random_range(2..LEN - 2);
        self.steps = 0;
        self.started = true;
        self.running = true;
        Ok(self.observe())
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        if !self.started {
            return Err(EnvError::NotReset);
        }
        if !self.running {
            return Err(EnvError::EpisodeOver);
        }
        match action.discrete_in(2)? {
            0 => self.cell = self.cell.saturating_sub(1),
            _ => self.cell = (self.cell + 1).min(LEN - 1),
        }
        self.steps += 1;
        let terminated = self.cell == self.goal;
        let truncated = !terminated && self.steps >= 4 * LEN;
        self.running = !(terminated || truncated);
        Ok(Step {
            reward: if terminated { 1.0 } else { -0.01 },
            terminated,
            truncated,
            observation: self.observe(),
        })
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(4 * LEN)
    }
}

/// `n` corridors, the `i`-th first drawing from `first_seed + i`.
pub fn corridors(n: usize, first_seed: u64) -> Vec<Box<dyn Env + Send>> {
    (0..n)
        .map(|i| Box::new(Corridor::new(first_seed + i as u64)) as Box<dyn Env + Send>)
        .collect()
}

/// CleanRL's PPO defaults except the budget and the learning rate: 8 lanes x 64 steps per
/// rollout, 24 rollouts, Adam at 1e-3.
pub fn ppo_config() -> PpoConfig {
    PpoConfig {
        regime: Regime::Steps {
            num_envs: 8,
            num_steps: 64,
            total_steps: 24 * 8 * 64,
        },
        learning_rate: 1e-3,
        ..PpoConfig::default()
    }
}

/// The mean greedy return of `policy` (a module without autodiff, e.g. `model.valid()`)
/// over 20 episodes on evaluation seeds of run `seed`, which no training lane resets with.
pub fn greedy_return<M: ActorCritic>(
    policy: &M,
    seed: u64,
    device: &Device,
) -> Result<f64, PpoError> {
    let seeds: Vec<u64> = (0..20)
        .map(|i| xlvin_seeds::eval_env_seed(seed, i))
        .collect();
    evaluate(
        policy,
        corridors(4, 1000),
        &seeds,
        EvalMode::Greedy,
        seed,
        device,
    )
    .map(|r| r.mean)
}
