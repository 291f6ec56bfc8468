//! Atari 2600 environments for xlvin-rs: the Arcade Learning Environment (ALE) with the DQN
//! preprocessing of Mnih et al. (2015), exactly as Gymnasium 1.4.0 + ale-py 0.12.1 apply
//! it, behind the [`Env`](xlvin_envs::Env) trait of `xlvin-envs`.
//!
//! **Licence: GPL-2.0-only.** This crate links ALE (GPL-2.0) statically; the rest of the
//! workspace is MIT OR Apache-2.0 and depends on it only through `xtask`'s `atari` feature.
//!
//! # Environments
//!
//! [`make`]`(id, options)` or [`AtariEnv::new`] with one of
//! `FreewayNoFrameskip-v4`, `AlienNoFrameskip-v4`, `EnduroNoFrameskip-v4`,
//! `HeroNoFrameskip-v4`, `PongNoFrameskip-v4`, `BreakoutNoFrameskip-v4` ([`games::GAMES`]).
//! An unknown id is an [`AtariError::UnknownEnv`] that lists these.
//!
//! With the default [`AtariOptions`] an environment is
//! `FrameStackObservation(AtariPreprocessing(gym.make("<Game>NoFrameskip-v4"),
//! noop_max=30, frame_skip=4, screen_size=84, terminal_on_life_loss=False,
//! grayscale_obs=True), 4)`:
//!
//! | | |
//! | --- | --- |
//! | action space | `Discrete(n)`: the game's minimal action set ([`Game::action_set`], ALE ids; Pong 6, Freeway 3, Alien 18, Enduro 9, H.E.R.O. 18, Breakout 4) |
//! | observation space | `Box(0, 255, [4, 84, 84])`, `f32`: the last 4 frames, oldest first, each the 84x84 grayscale image **in 0..=255** (integer values; not scaled: divide by 255 in the model, as PytorchRL's `CNNBase` does). Flattened row-major, `[4 * 84 * 84]` = 28,224, as the trainer's CNN reads it |
//! | reward | the sum of ALE's rewards over the 4 frames of the step (the game's score change), unclipped unless `clip_rewards` |
//! | start | `reset(seed)`: ale-py's seeding (below), `reset_game()`, then 1..=30 no-op frames (their number drawn from the seeded generator); the stack holds 4 copies of the first frame |
//! | episode end | `terminated` when the game is over (ALE's `game_over()`; with `episodic_life` also at a lost life); `truncated` when ALE's episode frame number reaches 108,000 (ale-py's `max_num_frames_per_episode` for `-v4`; there is no `TimeLimit`) |
//!
//! One agent step repeats the action for 4 frames (ALE's own frame skip stays 1, sticky
//! actions off: `repeat_action_probability = 0`, where ALE 0.6 defaults to 0.25) and keeps
//! the grayscale screens of the last two; the new frame is their pixel-wise max
//! (Atari sprites flicker), resized to 84x84 by area averaging exactly as OpenCV's
//! `INTER_AREA` ([`preprocess::AreaResize`]).
//!
//! # Seeding, as ale-py and Gymnasium do it
//!
//! `reset(Some(seed))` runs ale-py 0.12.1's `AtariEnv.seed_game(seed)`:
//! `np.random.SeedSequence(seed).generate_state(n_words=2)` gives `(np_seed, ale_seed)`;
//! the environment's generator becomes `Generator(PCG64(SeedSequence(np_seed)))`
//! ([`NumpyRng`](xlvin_envs::NumpyRng), bit-exact with numpy); then the ROM is reloaded
//! (`load_game()`, which rebuilds the console; here: the loaded emulator is restored from a
//! snapshot, below) and `reset_game()` runs. Gymnasium's
//! `AtariPreprocessing.reset` then draws the number of no-ops as
//! `env.unwrapped.np_random.integers(1, noop_max + 1)` from that generator (seed 0 gives
//! 22 no-ops, seed 1 gives 5, seed 2 gives 19). `reset(None)` neither reseeds nor
//! reloads: it continues the generator's stream.
//!
//! ale-py hands `ale_seed` to ALE as `random_seed`, which in ALE 0.12 drives sticky actions
//! only (off here); the emulator's own randomness (the console's power-on RAM and the RIOT
//! timer at each reset) comes from a generator seeded with the fixed
//! `system_random_seed` = [`ALE_SYSTEM_RANDOM_SEED`], so with sticky actions off ale-py's
//! emulation does not depend on the seed at all (checked: identical screens for seeds 0-5
//! in all six games). ALE 0.6 has a single generator for both, seeded with `random_seed`,
//! so this crate seeds it with ALE 0.12's system seed and loads the ROM twice (ALE 0.6
//! fills the RAM *before* reseeding), which makes every seeded reset start from the same
//! emulator state, ale-py's (all 15 reference recordings match; with ale-py's `ale_seed`
//! instead, Freeway seeds 1 and 2 diverge after 61 and 346 steps). One difference remains:
//! ALE 0.6 also draws its sticky-action checks from that generator, two per frame, so the
//! RIOT timer drawn at a later `reset(None)` differs from ALE 0.12's, and a game that
//! depends on it (Freeway) can start that later episode differently from ale-py.
//!
//! # Training-only wrappers ([`AtariOptions::training`])
//!
//! - `episodic_life`: a lost life ends the episode; the next `reset(None)` takes one no-op
//!   step and continues the same game (OpenAI baselines' `EpisodicLifeEnv`); a reset
//!   after the real game over, or any seeded reset, restarts the game.
//! - `clip_rewards`: rewards are their sign (baselines' `ClipRewardEnv`).
//! - `fire_reset`: after each reset, FIRE then action 2 (baselines' `FireResetEnv`), for
//!   the games whose action 1 is FIRE (all here but Freeway).
//!
//! The stack is refilled with copies of the frame after every reset, life resets
//! included (Gymnasium's `FrameStackObservation` semantics; PytorchRL's
//! `VecPyTorchFrameStack` zeroes the older slots instead).
//!
//! **Returns are the games' unclipped scores, whatever the options.** Every environment
//! records each finished game (its unclipped score over all its agent steps, its length)
//! in a [`GameMonitor`]: take a handle with [`AtariEnv::monitor`] before boxing the
//! environment into a [`VecEnv`](xlvin_envs::VecEnv) and drain it after each step
//! (or read [`AtariEnv::last_game`] / [`AtariEnv::game_score`] on an unboxed one). This is
//! where baselines' `Monitor` sits in PytorchRL's stack: below the episodic-life and
//! clipping wrappers, above the no-op reset.
//!
//! # RAM and frame datasets
//!
//! [`AtariEnv::ram`] copies the console's 128 bytes of RAM; [`ram`](mod@ram) names some of
//! them as the AtariARI benchmark annotates them ([`FREEWAY`], [`FreewayRam`]).
//! [`dataset`] records a game played by a [`Policy`] ([`RandomPolicy`], seeded) into one
//! file, each step's newest frame, action, reward, episode flags and RAM, and reads it
//! back ([`FrameDataset`]), for world models and RAM probes.
//!
//! # Design choices
//!
//! - **The binding.** `ale-sys` 0.1.2 vendors ALE 0.6.0's C++ source (this workspace builds
//!   it with the `cc` crate, `crates/ale-sys`, in place of crates.io's cmake build); the `ale` crate 0.1.3 bundles the ROMs (the six used here have the md5 of
//!   ale-py 0.12.1's, checked by a test). Newer ALE has no maintained Rust binding on
//!   crates.io. ALE 0.6 gives raw screens, rewards, lives and frame numbers identical to
//!   ale-py 0.12.1's on every recorded step of the reference set (docs/atari.md). The
//!   `ale` crate's safe wrapper exposes no settings, so the crate's private `ffi` module calls
//!   `ale-sys`'s C API directly; this module is the only one with `unsafe` (the crate denies it
//!   elsewhere), each block small and with its safety argument.
//! - **Threads.** ALE 0.6 writes process-global data while it builds a console and loads a
//!   cartridge, so creating, loading and dropping emulators is serialised by one lock;
//!   emulation itself is per instance, so an `AtariEnv` is `Send` and a `VecEnv` with
//!   `Stepping::Parallel` steps its copies on all cores.
//! - **ROM files.** ALE 0.6 loads ROMs from files and recognises the game by the file's
//!   name: each load writes the bundled ROM to a fresh directory under the temporary
//!   directory, loads it and removes the directory; this happens at construction only.
//! - **No allocation per step.** The raw screens, the resize tables and buffers, the frame
//!   and the stack are allocated at construction; stepping and unseeded resets allocate
//!   nothing (a dhat test). The first seeded reset loads the ROM; later ones restore a
//!   snapshot of the loaded emulator (loading takes about a second in ALE 0.6).
//! - **Fidelity is measured**, not assumed: [`reference`](mod@reference) replays the recordings and
//!   `cargo xtask replay-reference` reports them.
//!
//! # Example
//! ```
//! use xlvin_atari::{AtariOptions, OBS_LEN, make};
//! use xlvin_envs::{Action, Env};
//!
//! let mut env = make("FreewayNoFrameskip-v4", AtariOptions::default())?;
//! assert_eq!(env.reset(Some(0))?.len(), OBS_LEN); // [4, 84, 84] stacked frames
//! let step = env.step(Action::Discrete(1))?; // UP, repeated for 4 frames
//! assert!(!step.done());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! `examples/play_freeway.rs` plays whole games (`cargo run --example
//! play_freeway`).
#![deny(missing_docs)]

pub mod dataset;
mod env;
mod ffi;
pub mod games;
pub mod monitor;
pub mod preprocess;
pub mod ram;
pub mod reference;

pub use crate::dataset::{
    DatasetError, DatasetHeader, DatasetWriter, FrameDataset, Policy, RandomPolicy, Record, record,
};
pub use crate::env::{
    ALE_SYSTEM_RANDOM_SEED, AtariEnv, AtariError, AtariOptions, FRAME_LEN, FRAME_SIZE,
    MAX_EPISODE_FRAMES, OBS_LEN, SCREEN_HEIGHT, SCREEN_WIDTH, STACK, make,
};
pub use crate::games::{GAMES, Game, game, ids};
pub use crate::monitor::{GameMonitor, GameRecord};
pub use crate::ram::{FREEWAY, FreewayRam, RAM_SIZE, RamAnnotation, RamVariable, ram_annotation};
