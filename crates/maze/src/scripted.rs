//! Scripted agents for testing the curriculum driver and the environment: one that
//! always walks a shortest path, and one that succeeds with a given probability.

use crate::curriculum::{AgentError, ContinualAgent};
use crate::env::MazeEnv;
use crate::grid::{Bfs, UNREACHABLE};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use xlvin_envs::{Action, Env};

/// Walks a shortest path to the goal (BFS from the goal, then the lowest-index action
/// that decreases the distance). Succeeds on every maze within the step limit if the
/// limit is at least the difficulty.
#[derive(Debug, Clone, Default)]
pub struct ShortestPathAgent {
    bfs: Bfs,
    /// Training episodes played.
    pub train_episodes: u64,
    /// Evaluation episodes played.
    pub eval_episodes: u64,
    /// Difficulty of every training maze, in order (to check the protocol).
    pub train_difficulties: Vec<u32>,
}

impl ShortestPathAgent {
    /// A fresh agent.
    pub fn new() -> Self {
        Self::default()
    }

    /// The action that walks one step along a shortest path in `env`, given `dist`, the
    /// BFS distances to `env`'s goal; `None` if the goal is unreachable from the agent.
    pub fn best_action(dist: &[u32], env: &MazeEnv) -> Option<usize> {
        let s = env.size();
        let d = dist[env.agent().index(s)];
        if d == UNREACHABLE || d == 0 {
            return None;
        }
        (0..env.moves().n_actions()).find(|&a| {
            env.grid()
                .try_move(env.agent(), a)
                .is_some_and(|t| dist[t.index(s)] == d - 1)
        })
    }

    fn play(&mut self, env: &mut MazeEnv) -> Result<(), AgentError> {
        self.bfs.run(env.grid(), env.goal(), env.moves());
        while !env.is_over() {
            let a = Self::best_action(self.bfs.distances(), env).ok_or("goal unreachable")?;
            env.step(Action::Discrete(a))?;
        }
        Ok(())
    }
}

impl ContinualAgent for ShortestPathAgent {
    fn run_episode(&mut self, env: &mut MazeEnv) -> Result<(), AgentError> {
        self.train_episodes += 1;
        self.train_difficulties.push(env.difficulty());
        self.play(env)
    }

    fn run_eval_episode(&mut self, env: &mut MazeEnv) -> Result<(), AgentError> {
        self.eval_episodes += 1;
        self.play(env)
    }
}

/// Succeeds with probability `p` per episode: it draws the outcome first, then either
/// walks a shortest path or wanders with random moves that never enter the goal until
/// the episode is truncated.
#[derive(Debug, Clone)]
pub struct BernoulliAgent {
    p: f64,
    rng: StdRng,
    bfs: Bfs,
}

impl BernoulliAgent {
    /// An agent that succeeds with probability `p` (clamped to `[0, 1]`), seeded.
    pub fn new(p: f64, seed: u64) -> Self {
        BernoulliAgent {
            p: p.clamp(0.0, 1.0),
            rng: StdRng::seed_from_u64(seed),
            bfs: Bfs::new(),
        }
    }

    fn play(&mut self, env: &mut MazeEnv) -> Result<(), AgentError> {
        let succeed = self.rng.random_bool(self.p);
        self.bfs.run(env.grid(), env.goal(), env.moves());
        while !env.is_over() {
            let a = if succeed {
                ShortestPathAgent::best_action(self.bfs.distances(), env)
                    .ok_or("goal unreachable")?
            } else {
                // Any action whose target is not the goal (at most one action leads there).
                loop {
                    let a = self.rng.random_range(0..env.moves().n_actions());
                    if env.grid().try_move(env.agent(), a) != Some(env.goal()) {
                        break a;
                    }
                }
            };
            env.step(Action::Discrete(a))?;
        }
        Ok(())
    }
}

impl ContinualAgent for BernoulliAgent {
    fn run_episode(&mut self, env: &mut MazeEnv) -> Result<(), AgentError> {
        self.play(env)
    }

    fn run_eval_episode(&mut self, env: &mut MazeEnv) -> Result<(), AgentError> {
        self.play(env)
    }
}
