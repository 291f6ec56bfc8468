//! Gymnasium-faithful environments in pure Rust: CartPole-v0/v1, Acrobot-v1,
//! MountainCar-v0 (and LunarLander, in [`lunar_lander`]).
//!
//! Purpose: XLVIN's classic-control experiments need environments that behave exactly as
//! the Gymnasium ones the paper used, and that are fast enough that the agent, not the
//! environment, dominates training time.
//!
//! Design choices:
//! - **One small trait, Gymnasium's shape.** [`Env`] has `reset(seed)` and `step(action)`
//!   returning a [`Step`] with separate `terminated` and `truncated` flags, the action and
//!   observation [`Space`]s, and `state`/`set_state` for replaying reference data. It is
//!   object safe; the trainer picks environments at run time with [`make`].
//! - **Misuse is an error, never a panic.** Invalid actions, `step` before `reset` or after
//!   the episode ended, and non-finite states return an [`EnvError`].
//! - **Bit-exact physics.** Each environment evaluates Gymnasium's float64 expressions in
//!   the same order, integrates with the same scheme (Euler for CartPole, one RK4 step for
//!   Acrobot), and casts observations to float32 as Gymnasium does. The
//!   [`reference`](mod@reference) module replays Gymnasium 1.4.0 recordings and measures
//!   the deviation: CartPole and MountainCar replay bit for bit; Acrobot's observations,
//!   rewards and flags match exactly and its float64 state within 2.6e-13 (2 of 1686 steps
//!   differ in the last bits, apparently from single-ulp differences of `sin`/`cos`
//!   between numpy and the platform's libm).
//! - **Bit-exact seeding.** [`rng::NumpyRng`] ports numpy's `SeedSequence` + `PCG64` +
//!   `Generator.random/uniform/integers`, so `reset(Some(seed))` draws Gymnasium's initial
//!   state for that seed.
//! - **Time limits are a wrapper.** [`TimeLimit`] sets `truncated`, like Gymnasium's
//!   wrapper; [`make`] adds the registered limit.
//! - **No allocation per step.** Observations are borrowed from a buffer inside the
//!   environment; [`VecEnv`] steps N copies into flat preallocated buffers, auto-resets
//!   finished copies, and keeps each finished episode's final observation for
//!   bootstrapping; it can step on rayon's thread pool.
//! - **Measured speed, Gymnasium's protocol.** [`throughput`] times random-action stepping
//!   (one environment or a [`VecEnv`]) by wall clock and by the measuring thread's CPU
//!   time, the figures `cargo xtask env-throughput` prints.
//!
//! # Example
//! ```
//! use xlvin_envs::{Action, Env, Space};
//!
//! let mut env = xlvin_envs::make("CartPole-v1")?; // with its 500-step TimeLimit
//! assert_eq!(env.action_space(), &Space::Discrete { n: 2 });
//! let obs = env.reset(Some(0))?; // Gymnasium's initial state for seed 0
//! assert_eq!(obs.len(), 4);
//! let step = env.step(Action::Discrete(1))?; // push right
//! assert_eq!(step.reward, 1.0);
//! assert!(!step.terminated && !step.truncated);
//! # Ok::<(), xlvin_envs::EnvError>(())
//! ```
//!
//! `examples/step_envs.rs` plays CartPole and LunarLander episodes
//! (`cargo run --example step_envs`).
#![deny(missing_docs)]

pub mod acrobot;
pub mod cartpole;
pub mod core;
pub mod family;
pub mod lunar_lander;
pub mod mountain_car;
pub mod reference;
pub mod registry;
pub mod rng;
pub mod throughput;
pub mod time_limit;
pub mod vec_env;

pub use crate::acrobot::Acrobot;
pub use crate::cartpole::CartPole;
pub use crate::core::{Action, Env, EnvError, EpisodeStatus, Space, Step};
pub use crate::family::{ATARI_OBS_LEN, ATARI_OBS_SHAPE, EnvFamily};
pub use crate::mountain_car::MountainCar;
pub use crate::registry::{EnvSpec, make, make_unwrapped, spec};
pub use crate::rng::NumpyRng;
pub use crate::time_limit::TimeLimit;
pub use crate::vec_env::{Stepping, VecEnv, VecEnvError};
