//! [`SendLunarLander`]: a [`LunarLander`] that is `Send`, for `Box<dyn Env + Send>`.
//!
//! box2d-rs builds its world from `Rc<RefCell<..>>` nodes, so a [`LunarLander`] cannot
//! move between threads (and `unsafe` is forbidden in this workspace). This wrapper keeps
//! the environment on a dedicated thread of its own and talks to it over two rendezvous
//! channels of capacity one (no allocation per message): each call sends one request and
//! waits for its answer. Results are bit-identical to a [`LunarLander`] stepped directly;
//! each step costs two thread hand-offs on top of the physics.

use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use crate::core::{Action, Env, EnvError, Space, Step};

use super::consts::MAX_EPISODE_STEPS;
use super::{Bodies, Command, EpisodeSetup, LunarLander, LunarLanderConfig, Terrain, decode};

enum Request {
    Reset(Option<u64>),
    ResetWithSetup(Box<EpisodeSetup>),
    Step(Command),
    Bodies,
    State,
    Quit,
}

enum Response {
    Reset(Result<([f32; 8], Terrain), EnvError>),
    Step(Result<([f32; 8], f64, bool), EnvError>),
    Bodies(Option<Bodies>),
    State(Result<Vec<f64>, EnvError>),
}

fn serve(mut env: LunarLander, requests: Receiver<Request>, responses: SyncSender<Response>) {
    while let Ok(req) = requests.recv() {
        let resp = match req {
            Request::Reset(seed) => {
                let r = env.reset(seed).map(|_| ());
                Response::Reset(r.map(|()| (*env.observation(), *env.terrain())))
            }
            Request::ResetWithSetup(setup) => {
                let r = env.reset_with_setup(*setup).map(|_| ());
                Response::Reset(r.map(|()| (*env.observation(), *env.terrain())))
            }
            Request::Step(cmd) => Response::Step(
                env.step_command(cmd)
                    .map(|s| (*env_obs(s.observation), s.reward, s.terminated)),
            ),
            Request::Bodies => Response::Bodies(env.bodies()),
            Request::State => Response::State(env.state()),
            Request::Quit => return,
        };
        if responses.send(resp).is_err() {
            return;
        }
    }
}

fn env_obs(o: &[f32]) -> &[f32; 8] {
    o.try_into().unwrap_or(&[f32::NAN; 8])
}

/// `LunarLander-v3` on a thread of its own, so that it is `Send` (see the module docs).
pub struct SendLunarLander {
    id: String,
    continuous: bool,
    action_space: Space,
    observation_space: Space,
    requests: SyncSender<Request>,
    responses: Receiver<Response>,
    worker: Option<JoinHandle<()>>,
    obs: [f32; 8],
    terrain: Option<Terrain>,
}

impl std::fmt::Debug for SendLunarLander {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SendLunarLander")
            .field("id", &self.id)
            .field("continuous", &self.continuous)
            .field("obs", &self.obs)
            .finish_non_exhaustive()
    }
}

fn worker_gone() -> EnvError {
    EnvError::Unsupported("the LunarLander worker thread has stopped".into())
}

impl SendLunarLander {
    /// `LunarLander-v3` with `config`, on a new worker thread.
    pub fn new(config: LunarLanderConfig) -> Result<Self, EnvError> {
        Self::with_id("LunarLander-v3", config)
    }

    /// As [`LunarLander::with_id`] (`LunarLander-v3` or `LunarLander-v2`).
    pub fn with_id(id: &str, config: LunarLanderConfig) -> Result<Self, EnvError> {
        // Validate here (a LunarLander holds Rc's, so the worker builds its own).
        let probe = LunarLander::with_id(id, config)?;
        let action_space = probe.action_space().clone();
        let observation_space = probe.observation_space().clone();
        drop(probe);
        let owned_id = id.to_string();
        let (req_tx, req_rx) = sync_channel(1);
        let (resp_tx, resp_rx) = sync_channel(1);
        let worker = std::thread::Builder::new()
            .name(format!("{id}-worker"))
            .spawn(move || {
                if let Ok(env) = LunarLander::with_id(&owned_id, config) {
                    serve(env, req_rx, resp_tx);
                }
            })
            .map_err(|e| {
                EnvError::Unsupported(format!("cannot start the LunarLander worker thread: {e}"))
            })?;
        Ok(Self {
            id: id.to_string(),
            continuous: config.continuous,
            action_space,
            observation_space,
            requests: req_tx,
            responses: resp_rx,
            worker: Some(worker),
            obs: [0.0; 8],
            terrain: None,
        })
    }

    fn call(&self, req: Request) -> Result<Response, EnvError> {
        self.requests.send(req).map_err(|_| worker_gone())?;
        self.responses.recv().map_err(|_| worker_gone())
    }

    /// As [`LunarLander::reset_with_setup`].
    pub fn reset_with_setup(&mut self, setup: EpisodeSetup) -> Result<&[f32], EnvError> {
        self.finish_reset(Request::ResetWithSetup(Box::new(setup)))
    }

    fn finish_reset(&mut self, req: Request) -> Result<&[f32], EnvError> {
        match self.call(req)? {
            Response::Reset(Ok((obs, terrain))) => {
                self.obs = obs;
                self.terrain = Some(terrain);
                Ok(&self.obs)
            }
            Response::Reset(Err(e)) => Err(e),
            _ => Err(worker_gone()),
        }
    }

    /// As [`LunarLander::bodies`].
    pub fn bodies(&self) -> Option<Bodies> {
        match self.call(Request::Bodies) {
            Ok(Response::Bodies(b)) => b,
            _ => None,
        }
    }

    /// The current episode's terrain (`None` before the first reset).
    pub fn terrain(&self) -> Option<&Terrain> {
        self.terrain.as_ref()
    }
}

impl Drop for SendLunarLander {
    fn drop(&mut self) {
        let _ = self.requests.send(Request::Quit);
        if let Some(w) = self.worker.take() {
            let _ = w.join();
        }
    }
}

impl Env for SendLunarLander {
    fn id(&self) -> &str {
        &self.id
    }

    fn action_space(&self) -> &Space {
        &self.action_space
    }

    fn observation_space(&self) -> &Space {
        &self.observation_space
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        self.finish_reset(Request::Reset(seed))
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        let cmd = decode(self.continuous, action)?;
        match self.call(Request::Step(cmd))? {
            Response::Step(Ok((obs, reward, terminated))) => {
                self.obs = obs;
                Ok(Step {
                    observation: &self.obs,
                    reward,
                    terminated,
                    truncated: false,
                })
            }
            Response::Step(Err(e)) => Err(e),
            _ => Err(worker_gone()),
        }
    }

    fn state(&self) -> Result<Vec<f64>, EnvError> {
        match self.call(Request::State)? {
            Response::State(r) => r,
            _ => Err(worker_gone()),
        }
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(MAX_EPISODE_STEPS)
    }
}
