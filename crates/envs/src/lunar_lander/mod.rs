//! `LunarLander-v3` (and its alias `-v2`): Gymnasium's rocket-landing task, discrete or
//! continuous, on the pure-Rust Box2D port `box2d-rs`.
//!
//! A port of `gymnasium/envs/box2d/lunar_lander.py` (Gymnasium 1.x; the Gymnasium
//! reference recordings were made with gymnasium 1.4.0, numpy 2.4.6 and pybox2d 2.3.10,
//! and trimmed copies are in `crates/envs/tests/fixtures/`). All constants are in
//! [`consts`], named as in Gymnasium. Lengths in the world are metres:
//! pixels / [`SCALE`] (30 px/m), so the viewport is 20 m × 13.33 m.
//!
//! # The task
//!
//! **Action space.** `Discrete(4)` (the default): 0 do nothing, 1 fire the left
//! orientation engine, 2 fire the main engine, 3 fire the right orientation engine. With
//! [`LunarLanderConfig::continuous`]: `Box(-1, 1, (2,), float32)`, clipped to `[-1, 1]`
//! like `np.clip`; `main <= 0` is off, `main` in `(0, 1]` throttles the main engine from 50%
//! to 100% (`m_power = (clip(main, 0, 1) + 1) / 2`); `|lateral| <= 0.5` is off, otherwise
//! the left (`lateral < -0.5`) or right engine fires at `clip(|lateral|, 0.5, 1)`.
//! Anything else is an [`EnvError::InvalidAction`] (an index ≥ 4, a continuous action
//! for the discrete game or the reverse, a wrong length, NaN).
//!
//! **Observation space.** `Box(8,)`, float32, computed in float64 from the float32
//! Box2D state and then rounded, as Gymnasium does (W = 20 m, H = 13.33 m, FPS = 50):
//!
//! | i | value | formula | bounds |
//! |---|---|---|---|
//! | 0 | x | `(pos.x - W/2) / (W/2)` | ±2.5 |
//! | 1 | y | `(pos.y - (helipad_y + LEG_DOWN/SCALE)) / (H/2)` | ±2.5 |
//! | 2 | vx | `vel.x * (W/2) / FPS` | ±10 |
//! | 3 | vy | `vel.y * (H/2) / FPS` | ±10 |
//! | 4 | angle | `lander.angle` (rad) | ±2π |
//! | 5 | angular velocity | `20 * angularVelocity / FPS` | ±10 |
//! | 6, 7 | leg contact | 1.0 if `legs[i].ground_contact` else 0.0 | 0..1 |
//!
//! The pad is always at (0, 0); `legs[0]` is the leg on the +x side.
//!
//! **Rewards.** `shaping = -100 √(x² + y²) - 100 √(vx² + vy²) - 100 |angle| + 10 leg0 +
//! 10 leg1` (float64, from the unrounded state); each step pays `shaping - prev_shaping`
//! (nothing on the first), minus 0.3 × `m_power` and 0.03 × `s_power` for fuel. A crash
//! (the hull touches the ground: `game_over`) or `|x| >= 1` ends the episode with a
//! reward of exactly -100; the lander falling asleep (Box2D's `awake` flag cleared: all
//! three bodies below 0.01 m/s and 2°/s for 0.5 s) ends it with exactly +100.
//!
//! **Starting state.** The lander starts at the top centre (10 m, 13.33 m) with a random
//! force `uniform(-1000, 1000)` N per axis ([`INITIAL_RANDOM`])
//! applied to its centre during the first step; its legs hang at ±0.05 rad. The terrain
//! has 11 chunk boundaries 2 m apart with heights `uniform(0, H/2)`, the five around the
//! helipad (x 8..12 m) flattened to `H/4`, smoothed by `0.33 (h[i-1] + h[i] + h[i+1])`
//! (with Python's wrap-around `h[-1]`). `reset` then takes one no-op step, as Gymnasium
//! does, and returns its observation.
//!
//! **Episode end.** `terminated` on a crash, on leaving the view (`|x| >= 1`) or when the
//! lander sleeps. The environment itself never truncates; `LunarLander-v3` is registered
//! with `max_episode_steps = 1000` ([`Env::max_episode_steps`]) for a `TimeLimit`.
//! Stepping after the end is [`EnvError::EpisodeOver`], before any reset
//! [`EnvError::NotReset`].
//!
//! **Arguments** ([`LunarLanderConfig`]): `continuous`, `gravity` (m/s², in `(-12, 0)`,
//! default -10), `enable_wind` (default false), `wind_power` (N, default 15) and
//! `turbulence_power` (N·m, default 1.5). Wind applies `tanh(sin(0.02 k) + sin(0.01 π k))
//! × wind_power` to the centre and the same form × `turbulence_power` as a torque, with
//! `k` counting steps from a random offset, only while neither leg touches the ground.
//!
//! **Versions.** `LunarLander-v2` is accepted as an alias with the same dynamics
//! ([`LunarLander::with_id`]).
//!
//! # Randomness
//!
//! `reset(Some(seed))` seeds numpy's `Generator(PCG64(SeedSequence(seed)))`
//! ([`crate::rng::NumpyRng`]) and draws in Gymnasium's order: 12 terrain heights, the two
//! force components, with wind the two offsets `integers(-9999, 9999)`, and then *every*
//! step (the one inside `reset` included) two engine dispersions `uniform(-1, 1)`, whatever
//! the action. So a seeded episode has exactly Gymnasium's terrain, force and dispersion
//! draws (checked against the reference files). A first `reset(None)` seeds from the OS.
//! [`LunarLander::reset_with_setup`] starts from given draws instead ([`EpisodeSetup`]:
//! recorded terrain, force, wind offsets and, optionally, per-step dispersions).
//!
//! # Engine: why box2d-rs, and how it is used
//!
//! Gymnasium runs Box2D 2.3 (C++, float32, via pybox2d 2.3.10). `box2d-rs` 0.0.4 is a
//! line-by-line port of Box2D 2.4.1: the same sequential-impulse solver (180 velocity and
//! 60 position iterations here, warm starting, the two-point contact block solver), the
//! same polygon skin (`b2_polygonRadius` = 0.01 m), contact manifolds, broad-phase, time
//! of impact and sleeping rules. rapier2d 0.36 is a different engine (soft-constraint TGS
//! solver with substeps, its own contact model and sleep thresholds), so it cannot follow
//! Box2D's trajectories step for step; box2d-rs can.
//!
//! box2d-rs's own `B2world` keeps every body, fixture and contact in `Rc<RefCell<..>>`,
//! which makes an environment neither `Send` (the trainer holds `Box<dyn Env + Send>` and
//! `unsafe` is forbidden) nor allocation-free. So the world step is restated in the
//! private `engine` module on plain arrays, calling box2d-rs for shapes, the edge–polygon
//! manifold, the broad-phase tree and the GJK distance (time of impact is restated too,
//! since box2d-rs's copies both shapes' vertices on every call). In its box2d-rs mode a test
//! checks it against a `B2world` of the same scene **bit for bit** over hundreds of steps
//! (flight, contacts, crashes, wind forces). Its files follow Box2D's source files
//! (`world`, `island`, `contact_solver`, `contact_manager`, `contact`, `body`, `fixture`,
//! `time_of_impact`, `time_step`, and `revolute_joint_24` / `revolute_joint_23` for the two
//! versions of the revolute joint), so the restatement can be checked file by file.
//!
//! Two details decide the fidelity to Gymnasium (found by replaying its recordings):
//! - pybox2d's `revoluteJointDef(bodyA=..., bodyB=...)` sets `referenceAngle` to
//!   `bodyB.angle - bodyA.angle`, the legs' initial ±0.05 rad tilt, so the joint limits
//!   are relative to it;
//! - the leg joints use **Box2D 2.3's revolute joint** (the engine's default): its limit
//!   is active only when the joint is at or past it at the start of a step, the point and
//!   limit constraints are solved together (3×3 block solve with a 2×2 fallback), and
//!   the position correction follows 2.3's limit state. 2.4's joint (box2d-rs) has
//!   speculative limits solved one after the other; with it every replay left the 1e-3
//!   band by step 24 and landings slept 10–20 steps late. With 2.3's joint the recorded
//!   episodes are reproduced to ~1e-7 and end on Gymnasium's step.
//!
//! # Fidelity: the replay report
//!
//! [`reference::replay_file`] replays a reference file and returns a [`reference::Report`]
//! (JSON-serialisable): per episode whether `reset(seed)` drew Gymnasium's setup, the
//! per-step largest observation deviation and reward deviation, the number of leading
//! steps within 1e-3 of Gymnasium's observation, and whether the ending matched. On the
//! recorded files (seeds 0–2 random actions, seeds 0–1 heuristic landings):
//!
//! | file | episode | steps | within 1e-3 | ending |
//! |---|---|---|---|---|
//! | `LunarLander-v3` | random 0 | 61 | **61** | crash at 61, same |
//! | | random 1 | 96 | **96** | crash at 96, same |
//! | | random 2 | 118 | 117 | crash at 118, same |
//! | | heuristic 0 | 152 | **152** | asleep (+100) at 152, same |
//! | | heuristic 1 | 205 | **205** | asleep at 205, same |
//! | `-continuous` | random 0 | 68 | **68** | crash at 68, same |
//! | | random 1 | 110 | **110** | crash at 110, same |
//! | | random 2 | 108 | **108** | crash at 108, same |
//! | | heuristic 0 | 200 | **200** | asleep at 200, same |
//! | | heuristic 1 | 190 | **190** | asleep at 190, same |
//!
//! All 10 resets draw Gymnasium's terrain, force and dispersions exactly; the reset
//! observation is within 2e-7, the early steps within ~4e-7, and every return within
//! 0.03 of Gymnasium's. The one step outside 1e-3 (random seed 2, the crash step 118)
//! is float32 drift from the remaining 2.3/2.4 differences (most likely the rewritten
//! edge–polygon clipping of 2.4, and the polygon's inertia in its last bits) at a violent
//! impact.
//!
//! # The heuristic
//!
//! [`heuristic::heuristic`] is Gymnasium's controller (float32 arithmetic as numpy 2
//! does it). Seeds 0..99, `cargo xtask lunar-heuristic --episodes 100 [--continuous]`:
//!
//! | | mean | std | min | ≥ 200 | mean length |
//! |---|---|---|---|---|---|
//! | ours, discrete | 251.3 | 80.4 | -190.5 | 90% | 254.9 |
//! | Gymnasium, discrete | 252.8 | 78.5 | -190.5 | 91% | 253.4 |
//! | ours, continuous | 280.5 | 47.3 | -157.9 | 99% | 207.2 |
//! | Gymnasium, continuous | 280.3 | 48.4 | -168.8 | 99% | 207.2 |
//!
//! Per seed, 87 discrete and 99 continuous returns are within 1.0 of Gymnasium's (86 and
//! 98 episodes have exactly Gymnasium's length).
//!
//! # Speed and allocation
//!
//! Single thread, random actions with a reset on done (Gymnasium's `gym_throughput.json`
//! protocol, 28.8k steps per CPU-second for `env.unwrapped`): about 85k steps per
//! CPU-second here, 2.9× Gymnasium (`cargo bench -p xlvin-envs --bench lunar_lander`
//! prints the CPU-time figure before its criterion benches; see `docs/lunar_lander.md`).
//! That is short of 10×: Box2D's 180 sequential velocity iterations over the two leg
//! joints (which share the hull) form one long chain of dependent float operations per
//! step, and keeping Box2D's exact results forbids reordering them. Stepping allocates
//! nothing (`tests/lunar_lander_alloc.rs` checks it with dhat through landings and
//! crashes); `reset` allocates the new world.

pub mod consts;
mod engine;
pub mod heuristic;
// The same scene on `box2d_rs::B2world`: the reference the engine is tested against.
#[cfg_attr(not(test), allow(dead_code))]
mod physics;
pub mod reference;
pub mod render;

use crate::rng::NumpyRng;

use crate::core::{Action, Env, EnvError, Space, Step};
use consts::*;
use engine::Engine;
use physics::Body;

pub use physics::BodyState;

/// Gymnasium's `LunarLander` keyword arguments.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LunarLanderConfig {
    /// Continuous actions `Box(-1, 1, (2,))` instead of `Discrete(4)`.
    pub continuous: bool,
    /// Gravity, m/s², in `(-12, 0)`; default -10.
    pub gravity: f64,
    /// Apply wind and turbulence while no leg touches the ground.
    pub enable_wind: bool,
    /// Maximum linear wind force, N (recommended 0..20; default 15).
    pub wind_power: f64,
    /// Maximum turbulence torque, N·m (recommended 0..2; default 1.5).
    pub turbulence_power: f64,
}

impl Default for LunarLanderConfig {
    fn default() -> Self {
        Self {
            continuous: false,
            gravity: -10.0,
            enable_wind: false,
            wind_power: 15.0,
            turbulence_power: 1.5,
        }
    }
}

impl LunarLanderConfig {
    /// The continuous variant with Gymnasium's other defaults.
    pub fn continuous() -> Self {
        Self {
            continuous: true,
            ..Self::default()
        }
    }

    /// Checks the arguments as Gymnasium's constructor does (gravity strictly inside
    /// `(-12, 0)`; wind and turbulence powers finite).
    pub fn validate(&self) -> Result<(), EnvError> {
        if !(self.gravity > -12.0 && self.gravity < 0.0) {
            return Err(EnvError::InvalidState(format!(
                "gravity (current value: {}) must be between -12 and 0",
                self.gravity
            )));
        }
        if !self.wind_power.is_finite() || !self.turbulence_power.is_finite() {
            return Err(EnvError::InvalidState(format!(
                "wind_power ({}) and turbulence_power ({}) must be finite",
                self.wind_power, self.turbulence_power
            )));
        }
        Ok(())
    }
}

/// Everything `reset` draws at random: with these, an episode's world is fixed. Gymnasium
/// draws them in this order from `np_random`: 12 terrain heights `uniform(0, H/2)`, the
/// force `uniform(-1000, 1000)` twice, and, with wind, `integers(-9999, 9999)` twice.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EpisodeSetup {
    /// The 12 raw terrain heights, metres, before the helipad is flattened.
    pub terrain_heights_raw: [f64; CHUNKS + 1],
    /// The initial force applied to the lander's centre of mass during the first step, N.
    pub initial_force: [f64; 2],
    /// Wind and turbulence phase offsets (`wind_idx`, `torque_idx`), with wind only.
    pub wind_torque_idx: Option<[i64; 2]>,
    /// Engine dispersion draws `uniform(-1, 1)` (before the division by `SCALE`) to use
    /// instead of the RNG's, one pair per step, the first for the step inside `reset`;
    /// when exhausted (or empty) the RNG supplies them.
    pub dispersions: Vec<[f64; 2]>,
}

impl EpisodeSetup {
    /// Draws a setup from numpy's generator exactly as Gymnasium's `reset` does.
    fn draw(rng: &mut NumpyRng, enable_wind: bool) -> Self {
        let h = VIEWPORT_H / SCALE;
        let mut heights = [0.0; CHUNKS + 1];
        for v in heights.iter_mut() {
            *v = rng.uniform(0.0, h / 2.0);
        }
        let fx = rng.uniform(-INITIAL_RANDOM, INITIAL_RANDOM);
        let fy = rng.uniform(-INITIAL_RANDOM, INITIAL_RANDOM);
        let wind_torque_idx = if enable_wind {
            let a = rng.integers(19_998).unwrap_or(0) as i64 - 9_999;
            let b = rng.integers(19_998).unwrap_or(0) as i64 - 9_999;
            Some([a, b])
        } else {
            None
        };
        Self {
            terrain_heights_raw: heights,
            initial_force: [fx, fy],
            wind_torque_idx,
            dispersions: Vec::new(),
        }
    }
}

/// The terrain of an episode, as Gymnasium computes it (float64).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Terrain {
    /// x of the 11 chunk boundaries, metres (0, 2, ..., 20).
    pub chunk_x: [f64; CHUNKS],
    /// Smoothed heights `0.33 * (h[i-1] + h[i] + h[i+1])` (with Python's `h[-1]`).
    pub smooth_y: [f64; CHUNKS],
    /// Left and right x of the helipad, metres (8 and 12).
    pub helipad_x: [f64; 2],
    /// Helipad height `H / 4`, metres.
    pub helipad_y: f64,
}

impl Terrain {
    fn from_heights(raw: &[f64; CHUNKS + 1]) -> Self {
        let w = VIEWPORT_W / SCALE;
        let h = VIEWPORT_H / SCALE;
        let mut height = *raw;
        let mut chunk_x = [0.0; CHUNKS];
        for (i, x) in chunk_x.iter_mut().enumerate() {
            *x = w / (CHUNKS as f64 - 1.0) * i as f64;
        }
        let helipad_y = h / 4.0;
        for v in &mut height[CHUNKS / 2 - 2..=CHUNKS / 2 + 2] {
            *v = helipad_y;
        }
        let mut smooth_y = [0.0; CHUNKS];
        for (i, y) in smooth_y.iter_mut().enumerate() {
            let prev = if i == 0 {
                height[CHUNKS]
            } else {
                height[i - 1]
            };
            *y = 0.33 * (prev + height[i] + height[i + 1]);
        }
        Terrain {
            chunk_x,
            smooth_y,
            helipad_x: [chunk_x[CHUNKS / 2 - 1], chunk_x[CHUNKS / 2 + 1]],
            helipad_y,
        }
    }
}

/// A leg: its body and joint state and ground contact.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LegState {
    /// The leg's body.
    pub body: BodyState,
    /// The revolute joint angle (leg angle minus lander angle), radians.
    pub joint_angle: f32,
    /// Gymnasium's `leg.ground_contact`.
    pub ground_contact: bool,
}

/// The bodies after a step, in the shape of the reference file's `bodies`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bodies {
    /// The lander's body.
    pub lander: BodyState,
    /// `legs[0]` (right of the origin, `i = -1`) and `legs[1]`.
    pub legs: [LegState; 2],
    /// Gymnasium's `game_over` (the hull touched the ground).
    pub game_over: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Status {
    NotReset,
    Running,
    Over,
}

/// `LunarLander-v3`.
///
/// Holds the Box2D world of the current episode (rebuilt by every reset, as Gymnasium
/// 1.x rebuilds its `b2World`). See the [module docs](self) for the task.
#[derive(Debug)]
pub struct LunarLander {
    id: String,
    config: LunarLanderConfig,
    action_space: Space,
    observation_space: Space,
    rng: NumpyRng,
    seeded: bool,
    setup: EpisodeSetup,
    terrain: Terrain,
    physics: Option<Engine>,
    wind_idx: i64,
    torque_idx: i64,
    steps_in_episode: usize,
    prev_shaping: Option<f64>,
    obs: [f32; 8],
    status: Status,
    last_powers: [f64; 2],
    last_draws: [f64; 2],
    reset_draws: [f64; 2],
}

/// Observation bounds of Gymnasium 1.x.
const OBS_LOW: [f32; 8] = [
    -2.5,
    -2.5,
    -10.0,
    -10.0,
    -2.0 * std::f32::consts::PI,
    -10.0,
    -0.0,
    -0.0,
];
const OBS_HIGH: [f32; 8] = [
    2.5,
    2.5,
    10.0,
    10.0,
    2.0 * std::f32::consts::PI,
    10.0,
    1.0,
    1.0,
];

/// An engine command, decoded from either action kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Command {
    Discrete(usize),
    Continuous([f64; 2]),
}

/// Checks an action against the action space and decodes it (continuous actions are
/// clipped to `[-1, 1]` as Gymnasium's `np.clip`).
pub(crate) fn decode(continuous: bool, action: Action<'_>) -> Result<Command, EnvError> {
    if continuous {
        match action {
            Action::Continuous(v) if v.len() == 2 => {
                if v.iter().any(|x| x.is_nan()) {
                    return Err(EnvError::InvalidAction(format!(
                        "continuous action {v:?} contains NaN"
                    )));
                }
                // np.clip(action, -1, +1).astype(np.float64)
                Ok(Command::Continuous([
                    f64::from(v[0].clamp(-1.0, 1.0)),
                    f64::from(v[1].clamp(-1.0, 1.0)),
                ]))
            }
            Action::Continuous(v) => Err(EnvError::InvalidAction(format!(
                "continuous action of length {} given to Box(-1, 1, (2,))",
                v.len()
            ))),
            Action::Discrete(a) => Err(EnvError::InvalidAction(format!(
                "discrete action {a} given to the continuous Box(-1, 1, (2,)) action space"
            ))),
        }
    } else {
        match action {
            Action::Discrete(a) if a < 4 => Ok(Command::Discrete(a)),
            Action::Discrete(a) => Err(EnvError::InvalidAction(format!(
                "discrete action {a} is not in Discrete(4)"
            ))),
            Action::Continuous(v) => Err(EnvError::InvalidAction(format!(
                "continuous action of length {} given to a Discrete(4) action space",
                v.len()
            ))),
        }
    }
}

impl LunarLander {
    /// Builds the environment with Gymnasium's id `LunarLander-v3`.
    pub fn new(config: LunarLanderConfig) -> Result<Self, EnvError> {
        Self::with_id("LunarLander-v3", config)
    }

    /// Builds the environment under `id` (`LunarLander-v3` or the alias
    /// `LunarLander-v2`, same dynamics); other ids are [`EnvError::UnknownEnv`].
    pub fn with_id(id: &str, config: LunarLanderConfig) -> Result<Self, EnvError> {
        if id != "LunarLander-v3" && id != "LunarLander-v2" {
            return Err(EnvError::UnknownEnv(id.to_string()));
        }
        config.validate()?;
        let action_space = if config.continuous {
            Space::Box {
                low: vec![-1.0; 2],
                high: vec![1.0; 2],
                shape: vec![2],
            }
        } else {
            Space::Discrete { n: 4 }
        };
        let observation_space = Space::Box {
            low: OBS_LOW.to_vec(),
            high: OBS_HIGH.to_vec(),
            shape: vec![8],
        };
        let setup = EpisodeSetup {
            terrain_heights_raw: [VIEWPORT_H / SCALE / 4.0; CHUNKS + 1],
            initial_force: [0.0; 2],
            wind_torque_idx: None,
            dispersions: Vec::new(),
        };
        let terrain = Terrain::from_heights(&setup.terrain_heights_raw);
        Ok(Self {
            id: id.to_string(),
            config,
            action_space,
            observation_space,
            rng: NumpyRng::from_seed(0),
            seeded: false,
            setup,
            terrain,
            physics: None,
            wind_idx: 0,
            torque_idx: 0,
            steps_in_episode: 0,
            prev_shaping: None,
            obs: [0.0; 8],
            status: Status::NotReset,
            last_powers: [0.0; 2],
            last_draws: [0.0; 2],
            reset_draws: [0.0; 2],
        })
    }

    /// The options this environment was built with.
    pub fn config(&self) -> &LunarLanderConfig {
        &self.config
    }

    /// The random draws of the current episode.
    pub fn setup(&self) -> &EpisodeSetup {
        &self.setup
    }

    /// The current episode's terrain.
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// The current observation (after the last reset or step).
    pub fn observation(&self) -> &[f32; 8] {
        &self.obs
    }

    /// Steps taken since the last reset (not counting the step inside `reset`).
    pub fn elapsed_steps(&self) -> usize {
        self.steps_in_episode
    }

    /// Main and side engine powers of the last step (`m_power`, `s_power`, in `0..=1`).
    pub fn last_engine_powers(&self) -> [f64; 2] {
        self.last_powers
    }

    /// The dispersion draws `uniform(-1, 1)` (before the division by `SCALE`) of the
    /// step inside the last `reset`.
    pub fn reset_dispersion(&self) -> [f64; 2] {
        self.reset_draws
    }

    /// The dispersion draws of the last step.
    pub fn last_dispersion(&self) -> [f64; 2] {
        self.last_draws
    }

    /// The bodies' state, `None` before the first reset.
    pub fn bodies(&self) -> Option<Bodies> {
        let p = self.physics.as_ref()?;
        let c = p.contacts();
        let leg = |i: usize| LegState {
            body: p.body_state(Body::Leg(i)),
            joint_angle: p.joint_angle(i),
            ground_contact: c.leg_contact[i],
        };
        Some(Bodies {
            lander: p.body_state(Body::Lander),
            legs: [leg(0), leg(1)],
            game_over: c.game_over,
        })
    }

    /// Lander mass (kg), lander inertia (kg·m²), leg mass and leg inertia, `None` before
    /// the first reset.
    pub fn masses(&self) -> Option<[f32; 4]> {
        self.physics.as_ref().map(Engine::masses)
    }

    /// Starts an episode from given random draws instead of the RNG's (a recorded
    /// Gymnasium episode's terrain, force and dispersions), then takes the no-op step
    /// that Gymnasium's `reset` takes. Returns the first observation.
    pub fn reset_with_setup(&mut self, setup: EpisodeSetup) -> Result<&[f32], EnvError> {
        if let Some(i) = setup
            .terrain_heights_raw
            .iter()
            .chain(setup.initial_force.iter())
            .chain(setup.dispersions.iter().flatten())
            .position(|v| !v.is_finite())
        {
            return Err(EnvError::InvalidState(format!(
                "episode setup value {i} is not finite"
            )));
        }
        if self.config.enable_wind && setup.wind_torque_idx.is_none() {
            return Err(EnvError::InvalidState(
                "wind is enabled but the episode setup has no wind_torque_idx".into(),
            ));
        }
        if !self.seeded {
            self.rng = NumpyRng::from_entropy();
            self.seeded = true;
        }
        self.start(setup)
    }

    fn start(&mut self, setup: EpisodeSetup) -> Result<&[f32], EnvError> {
        self.terrain = Terrain::from_heights(&setup.terrain_heights_raw);
        self.physics = None; // drop the old world first
        self.physics = Some(Engine::new(
            self.config.gravity,
            &self.terrain.chunk_x,
            &self.terrain.smooth_y,
            setup.initial_force,
        ));
        if let Some([w, t]) = setup.wind_torque_idx {
            self.wind_idx = w;
            self.torque_idx = t;
        }
        self.setup = setup;
        self.prev_shaping = None;
        self.steps_in_episode = 0;
        self.status = Status::Running;
        let noop = if self.config.continuous {
            Command::Continuous([0.0, 0.0])
        } else {
            Command::Discrete(0)
        };
        let (_, terminated) = self.advance(noop, 0)?;
        // Gymnasium ignores the flags of the reset step; an episode that ends in it ends at
        // the first real step.
        let _ = terminated;
        self.reset_draws = self.last_draws;
        Ok(&self.obs)
    }

    /// A step with an already decoded command (status checked here).
    pub(crate) fn step_command(&mut self, cmd: Command) -> Result<Step<'_>, EnvError> {
        match self.status {
            Status::NotReset => return Err(EnvError::NotReset),
            Status::Over => return Err(EnvError::EpisodeOver),
            Status::Running => {}
        }
        self.steps_in_episode += 1;
        let (reward, terminated) = self.advance(cmd, self.steps_in_episode)?;
        if terminated {
            self.status = Status::Over;
        }
        Ok(Step {
            observation: &self.obs,
            reward,
            terminated,
            truncated: false,
        })
    }

    /// One Gymnasium `step` (wind, engines, world step, observation, reward); `k` is the
    /// index of this step's dispersion pair (0 for the step inside `reset`).
    fn advance(&mut self, cmd: Command, k: usize) -> Result<(f64, bool), EnvError> {
        let physics = self.physics.as_mut().ok_or(EnvError::NotReset)?;
        let contacts = physics.contacts();

        // Wind, only while no leg touches the ground.
        if self.config.enable_wind && !(contacts.leg_contact[0] || contacts.leg_contact[1]) {
            let wind = |idx: i64| {
                let x = idx as f64;
                ((0.02 * x).sin() + (std::f64::consts::PI * 0.01 * x).sin()).tanh()
            };
            let wind_mag = wind(self.wind_idx) * self.config.wind_power;
            self.wind_idx += 1;
            physics.apply_force([wind_mag, 0.0]);
            let torque_mag = wind(self.torque_idx) * self.config.turbulence_power;
            self.torque_idx += 1;
            physics.apply_torque(torque_mag);
        }

        let lander = physics.body_state(Body::Lander);
        let angle = f64::from(lander.angle);
        let tip = (angle.sin(), angle.cos());
        let side = (-tip.1, tip.0);
        // Two draws every step, whatever the action.
        let draws = match self.setup.dispersions.get(k) {
            Some(&d) => d,
            None => [self.rng.uniform(-1.0, 1.0), self.rng.uniform(-1.0, 1.0)],
        };
        self.last_draws = draws;
        let dispersion = [draws[0] / SCALE, draws[1] / SCALE];
        let pos = (f64::from(lander.pos[0]), f64::from(lander.pos[1]));

        let mut m_power = 0.0;
        let fire_main = match cmd {
            Command::Continuous(a) => a[0] > 0.0,
            Command::Discrete(a) => a == 2,
        };
        if fire_main {
            m_power = match cmd {
                Command::Continuous(a) => (a[0].clamp(0.0, 1.0) + 1.0) * 0.5,
                Command::Discrete(_) => 1.0,
            };
            let ox = tip.0 * (MAIN_ENGINE_Y_LOCATION / SCALE + 2.0 * dispersion[0])
                + side.0 * dispersion[1];
            let oy = -tip.1 * (MAIN_ENGINE_Y_LOCATION / SCALE + 2.0 * dispersion[0])
                - side.1 * dispersion[1];
            let impulse_pos = [pos.0 + ox, pos.1 + oy];
            physics.apply_impulse(
                [
                    -ox * MAIN_ENGINE_POWER * m_power,
                    -oy * MAIN_ENGINE_POWER * m_power,
                ],
                impulse_pos,
            );
        }

        let mut s_power = 0.0;
        let side_dir = match cmd {
            Command::Continuous(a) if a[1].abs() > 0.5 => {
                Some((a[1].signum(), a[1].abs().clamp(0.5, 1.0)))
            }
            Command::Discrete(a) if a == 1 || a == 3 => Some((a as f64 - 2.0, 1.0)),
            _ => None,
        };
        if let Some((direction, power)) = side_dir {
            s_power = power;
            let ox = tip.0 * dispersion[0]
                + side.0 * (3.0 * dispersion[1] + direction * SIDE_ENGINE_AWAY / SCALE);
            let oy = -tip.1 * dispersion[0]
                - side.1 * (3.0 * dispersion[1] + direction * SIDE_ENGINE_AWAY / SCALE);
            // Gymnasium's thrust point: 17 px along `tip` horizontally, SIDE_ENGINE_HEIGHT
            // vertically (an orientation-dependent lever arm, kept for fidelity).
            let impulse_pos = [
                pos.0 + ox - tip.0 * 17.0 / SCALE,
                pos.1 + oy + tip.1 * SIDE_ENGINE_HEIGHT / SCALE,
            ];
            physics.apply_impulse(
                [
                    -ox * SIDE_ENGINE_POWER * s_power,
                    -oy * SIDE_ENGINE_POWER * s_power,
                ],
                impulse_pos,
            );
        }

        physics.step();

        let lander = physics.body_state(Body::Lander);
        let contacts = physics.contacts();
        let (px, py) = (f64::from(lander.pos[0]), f64::from(lander.pos[1]));
        let (vx, vy) = (f64::from(lander.linvel[0]), f64::from(lander.linvel[1]));
        let state = [
            (px - VIEWPORT_W / SCALE / 2.0) / (VIEWPORT_W / SCALE / 2.0),
            (py - (self.terrain.helipad_y + LEG_DOWN / SCALE)) / (VIEWPORT_H / SCALE / 2.0),
            vx * (VIEWPORT_W / SCALE / 2.0) / FPS,
            vy * (VIEWPORT_H / SCALE / 2.0) / FPS,
            f64::from(lander.angle),
            20.0 * f64::from(lander.angvel) / FPS,
            if contacts.leg_contact[0] { 1.0 } else { 0.0 },
            if contacts.leg_contact[1] { 1.0 } else { 0.0 },
        ];
        for (o, s) in self.obs.iter_mut().zip(state) {
            *o = s as f32;
        }
        if let Some(i) = state.iter().position(|v| !v.is_finite()) {
            self.status = Status::Over;
            return Err(EnvError::NonFiniteState(format!(
                "observation element {i} is {}",
                state[i]
            )));
        }

        let shaping = -100.0 * (state[0] * state[0] + state[1] * state[1]).sqrt()
            - 100.0 * (state[2] * state[2] + state[3] * state[3]).sqrt()
            - 100.0 * state[4].abs()
            + 10.0 * state[6]
            + 10.0 * state[7];
        let mut reward = match self.prev_shaping {
            Some(prev) => shaping - prev,
            None => 0.0,
        };
        self.prev_shaping = Some(shaping);
        reward -= m_power * 0.30;
        reward -= s_power * 0.03;
        self.last_powers = [m_power, s_power];

        let mut terminated = false;
        if contacts.game_over || state[0].abs() >= 1.0 {
            terminated = true;
            reward = -100.0;
        }
        if !lander.awake {
            terminated = true;
            reward = 100.0;
        }
        Ok((reward, terminated))
    }
}

impl Env for LunarLander {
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
        match seed {
            Some(s) => {
                self.rng = NumpyRng::from_seed(s);
                self.seeded = true;
            }
            None if !self.seeded => {
                self.rng = NumpyRng::from_entropy();
                self.seeded = true;
            }
            None => {}
        }
        let setup = EpisodeSetup::draw(&mut self.rng, self.config.enable_wind);
        self.start(setup)
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        match self.status {
            Status::NotReset => return Err(EnvError::NotReset),
            Status::Over => return Err(EnvError::EpisodeOver),
            Status::Running => {}
        }
        let cmd = decode(self.config.continuous, action)?;
        self.step_command(cmd)
    }

    /// The three bodies' `[x, y, angle, vx, vy, angular velocity]` (lander, `legs[0]`,
    /// `legs[1]`), float32 values widened; read-only (Box2D's state cannot be set).
    fn state(&self) -> Result<Vec<f64>, EnvError> {
        let b = self.bodies().ok_or(EnvError::NotReset)?;
        let mut out = Vec::with_capacity(18);
        for s in [b.lander, b.legs[0].body, b.legs[1].body] {
            out.extend(
                [
                    s.pos[0],
                    s.pos[1],
                    s.angle,
                    s.linvel[0],
                    s.linvel[1],
                    s.angvel,
                ]
                .map(f64::from),
            );
        }
        Ok(out)
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(MAX_EPISODE_STEPS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terrain_smoothing_wraps_like_python_and_flattens_the_helipad() {
        let mut raw = [0.0; CHUNKS + 1];
        for (i, h) in raw.iter_mut().enumerate() {
            *h = i as f64 * 0.5;
        }
        let t = Terrain::from_heights(&raw);
        let pad = VIEWPORT_H / SCALE / 4.0;
        // i = 0 uses height[-1], Python's last element (index 11).
        assert_eq!(t.smooth_y[0], 0.33 * (raw[11] + raw[0] + raw[1]));
        assert_eq!(t.smooth_y[5], 0.33 * (pad + pad + pad));
        assert_eq!(t.smooth_y[10], 0.33 * (raw[9] + raw[10] + raw[11]));
        assert_eq!(t.helipad_x, [8.0, 12.0]);
        assert_eq!(t.chunk_x[10], 20.0);
    }

    #[test]
    fn config_validation_follows_gymnasium() {
        assert!(LunarLanderConfig::default().validate().is_ok());
        let g = |gravity| LunarLanderConfig {
            gravity,
            ..LunarLanderConfig::default()
        };
        assert!(g(-11.99).validate().is_ok());
        assert!(g(-12.0).validate().is_err());
        assert!(g(0.0).validate().is_err());
        let w = LunarLanderConfig {
            wind_power: f64::NAN,
            ..LunarLanderConfig::default()
        };
        assert!(w.validate().is_err());
    }

    #[test]
    fn bodies_have_gymnasiums_masses() {
        // Recorded by Gymnasium (pybox2d 2.3.10) for seed 0: lander mass 4.8166666,
        // inertia 0.8333149; leg mass 0.0711111, inertia 0.0017909470.
        let mut env = LunarLander::new(LunarLanderConfig::default()).expect("env");
        env.reset(Some(0)).expect("reset");
        let [m, i, lm, li] = env.masses().expect("reset done");
        assert!((m - 4.816_666_6).abs() < 1e-6);
        assert!((i - 0.833_314_9).abs() < 1e-6);
        assert!((lm - 0.071_111_12).abs() < 1e-7);
        assert!((li - 0.001_790_947).abs() < 1e-8);
    }
}
