//! A tiny deterministic environment for testing the rollout logic.
#![allow(dead_code)] // each test binary uses a part of this module

use xlvin_envs::{Action, Env, EnvError, Space, Step};

/// A corridor: action 1 moves forward (+1 reward), action 0 stays (0 reward). Reaching
/// cell `length` terminates; `limit` steps truncate. Observation `[cell, step]`.
#[derive(Debug)]
pub struct Corridor {
    length: usize,
    limit: usize,
    cell: usize,
    t: usize,
    obs: [f32; 2],
    running: bool,
    actions: Space,
    observations: Space,
}

impl Corridor {
    pub fn new(length: usize, limit: usize) -> Self {
        Self {
            length,
            limit,
            cell: 0,
            t: 0,
            obs: [0.0; 2],
            running: false,
            actions: Space::Discrete { n: 2 },
            observations: Space::Box {
                low: vec![0.0, 0.0],
                high: vec![length as f32, limit as f32],
                shape: vec![2],
            },
        }
    }

    pub fn boxed(length: usize, limit: usize) -> Box<dyn Env + Send> {
        Box::new(Self::new(length, limit))
    }
}

impl Env for Corridor {
    fn id(&self) -> &str {
        "Corridor"
    }
    fn action_space(&self) -> &Space {
        &self.actions
    }
    fn observation_space(&self) -> &Space {
        &self.observations
    }
    fn reset(&mut self, _seed: Option<u64>) -> Result<&[f32], EnvError> {
        self.cell = 0;
        self.t = 0;
        self.running = true;
        self.obs = [0.0, 0.0];
        Ok(&self.obs)
    }
    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        if !self.running {
            return Err(EnvError::EpisodeOver);
        }
        let a = match action {
            Action::Discrete(a) if a < 2 => a,
            _ => return Err(EnvError::InvalidAction(format!("{action:?}"))),
        };
        self.cell += a;
        self.t += 1;
        let terminated = self.cell >= self.length;
        let truncated = !terminated && self.t >= self.limit;
        self.running = !(terminated || truncated);
        self.obs = [self.cell as f32, self.t as f32];
        Ok(Step {
            observation: &self.obs,
            reward: a as f64,
            terminated,
            truncated,
        })
    }
    fn max_episode_steps(&self) -> Option<usize> {
        Some(self.limit)
    }
}

use burn::module::{Module, ModuleVisitor, Param};
use burn::tensor::Tensor;

struct Collect(Vec<Vec<f32>>);

impl ModuleVisitor for Collect {
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        self.0
            .push(param.val().into_data().try_to_vec::<f32>().unwrap());
    }
}

/// Every float parameter of a module, in visiting order.
#[allow(dead_code)]
pub fn parameters<M: Module>(m: &M) -> Vec<Vec<f32>> {
    let mut c = Collect(Vec::new());
    m.visit(&mut c);
    c.0
}
