//! [`AtariEnv`]: `<Game>NoFrameskip-v4` through Gymnasium's `AtariPreprocessing` and
//! `FrameStackObservation(4)`, with the training-only wrappers as [`AtariOptions`].

use std::ffi::CString;
use std::sync::atomic::{AtomicU64, Ordering};
use xlvin_envs::{ATARI_OBS_LEN, ATARI_OBS_SHAPE};

use xlvin_envs::rng::SeedSequence;
use xlvin_envs::{Action, Env, EnvError, EpisodeStatus, NumpyRng, Space, Step};

use crate::ffi::{Ale, AleState};
use crate::games::{self, Game};
use crate::monitor::{GameMonitor, GameRecord};
use crate::preprocess::{AreaResize, FrameStack, max_pool_in_place};
use crate::ram::RAM_SIZE;

/// Height of ALE's screen (NTSC), in pixels.
pub const SCREEN_HEIGHT: usize = 210;
/// Width of ALE's screen, in pixels.
pub const SCREEN_WIDTH: usize = 160;
/// Side of the square frame the screen is resized to (`AtariPreprocessing(screen_size=84)`;
/// [`xlvin_envs::ATARI_OBS_SHAPE`], the one home of the observation's shape).
pub const FRAME_SIZE: usize = ATARI_OBS_SHAPE[1];
/// Pixels of one resized frame.
pub const FRAME_LEN: usize = FRAME_SIZE * FRAME_SIZE;
/// Frames in the stacked observation (`FrameStackObservation(4)`).
pub const STACK: usize = ATARI_OBS_SHAPE[0];
/// Length of the flat observation, `STACK * FRAME_SIZE * FRAME_SIZE` = 28,224
/// ([`xlvin_envs::ATARI_OBS_LEN`]).
pub const OBS_LEN: usize = ATARI_OBS_LEN;
/// ale-py 0.12.1 registers every `-v4` id with `max_num_frames_per_episode=108_000`
/// (30 minutes of play at 60 frames/s; `ale_py/registration.py`) and no `TimeLimit`.
pub const MAX_EPISODE_FRAMES: u32 = 108_000;

/// ALE 0.12.1's default `system_random_seed`, the fixed seed of its emulator's generator
/// (`ale_py.ALEInterface().getInt("system_random_seed")`), used here as ALE 0.6's
/// `random_seed` (see [`AtariEnv`]'s seeding in the crate docs).
pub const ALE_SYSTEM_RANDOM_SEED: i32 = 4_753_849;

/// How an [`AtariEnv`] preprocesses and which training-only wrappers it applies.
///
/// [`Default`] is the evaluation setting, exactly Gymnasium's
/// `AtariPreprocessing(noop_max=30, frame_skip=4, screen_size=84,
/// terminal_on_life_loss=False, grayscale_obs=True)` + `FrameStackObservation(4)` on
/// `<Game>NoFrameskip-v4`. [`AtariOptions::training`] adds the three wrappers that DQN,
/// OpenAI baselines' `wrap_deepmind` and PytorchRL train with.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AtariOptions {
    /// Up to this many no-op frames after a reset, their number drawn uniformly from
    /// `1..=noop_max` by the environment's seeded generator (0: none). Default 30.
    pub noop_max: u32,
    /// Frames per agent step (the action is repeated; the observation is the max of the
    /// last two frames). Default 4; at least 1.
    pub frame_skip: u32,
    /// The episode is truncated once ALE's episode frame number reaches this (0: never).
    /// Default [`MAX_EPISODE_FRAMES`].
    pub max_episode_frames: u32,
    /// Training only: a lost life ends the episode (`terminated`); the next `reset(None)`
    /// continues the same game with one no-op step instead of restarting it, unless the
    /// game itself is over (OpenAI baselines' `EpisodicLifeEnv`). Default off.
    pub episodic_life: bool,
    /// Training only: the reward of each step is its sign, -1, 0 or 1 (baselines'
    /// `ClipRewardEnv`). The game's unclipped score stays available (see
    /// [`GameMonitor`]). Default off.
    pub clip_rewards: bool,
    /// Training only: after every reset, step FIRE then action 2, for games whose action 1
    /// is FIRE (baselines' `FireResetEnv`; Breakout, for one, does not start until FIRE is
    /// pressed). Ignored for games without FIRE (Freeway). Default off.
    pub fire_reset: bool,
}

impl Default for AtariOptions {
    fn default() -> Self {
        Self {
            noop_max: 30,
            frame_skip: 4,
            max_episode_frames: MAX_EPISODE_FRAMES,
            episodic_life: false,
            clip_rewards: false,
            fire_reset: false,
        }
    }
}

impl AtariOptions {
    /// The defaults plus the training-only wrappers: end of life as episode end, rewards
    /// clipped to their sign, FIRE on reset (`wrap_deepmind(episode_life=True,
    /// clip_rewards=True)` with `FireResetEnv`, as PytorchRL's `make_vec_envs`).
    pub fn training() -> Self {
        Self {
            episodic_life: true,
            clip_rewards: true,
            fire_reset: true,
            ..Self::default()
        }
    }
}

/// Why an [`AtariEnv`] could not be made.
#[derive(Debug, thiserror::Error)]
pub enum AtariError {
    /// No game is registered under this id.
    #[error("unknown Atari environment id {id:?} (known: {known})")]
    UnknownEnv {
        /// The id asked for.
        id: String,
        /// The registered ids, comma-separated.
        known: String,
    },
    /// The options are out of range.
    #[error("invalid Atari options: {0}")]
    InvalidOptions(String),
    /// The ROM file that ALE loads could not be written.
    #[error("could not write the ROM file for ALE: {0}")]
    Rom(#[from] std::io::Error),
    /// ALE failed or reported something other than expected.
    #[error("ALE: {0}")]
    Ale(String),
    /// The game has no RAM annotation ([`crate::ram`]).
    #[error("{id} has no RAM annotation (annotated: {annotated})")]
    NoRamAnnotation {
        /// The id asked for.
        id: String,
        /// The ids with an annotation, comma-separated.
        annotated: String,
    },
}

/// Unique names for the ROM directories of one process.
static ROM_DIRS: AtomicU64 = AtomicU64::new(0);

/// An Atari 2600 game on ALE with Gymnasium's DQN preprocessing (see the
/// [crate docs](crate) for the spaces, rewards, start and episode end).
pub struct AtariEnv {
    game: &'static Game,
    options: AtariOptions,
    ale: Ale,
    /// The emulator right after a seeded load (it does not depend on the seed).
    loaded: Option<AleState>,
    action_set: Vec<i32>,
    action_space: Space,
    observation_space: Space,
    /// ale-py's `env.unwrapped.np_random` (draws the no-op count).
    np_rng: NumpyRng,
    /// `AtariPreprocessing.obs_buffer`: the last and second-to-last raw frames.
    buf0: Vec<u8>,
    buf1: Vec<u8>,
    resize: AreaResize,
    /// The newest 84x84 frame.
    frame: Vec<u8>,
    stack: FrameStack,
    status: EpisodeStatus,
    /// No-ops drawn at the last reset that restarted the game.
    noops: u32,
    /// `EpisodicLifeEnv.lives` and `.was_real_done`.
    life_lives: i32,
    was_real_done: bool,
    /// The game in progress: unclipped score and agent steps.
    game_score: f64,
    game_steps: u64,
    last_game: Option<GameRecord>,
    monitor: GameMonitor,
}

impl std::fmt::Debug for AtariEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AtariEnv")
            .field("id", &self.game.id)
            .field("options", &self.options)
            .field("status", &self.status)
            .finish_non_exhaustive()
    }
}

/// An environment registered under `id` with `options`, boxed for a
/// [`VecEnv`](xlvin_envs::VecEnv) or the trainer. The error of an unknown id lists the
/// known ones.
pub fn make(id: &str, options: AtariOptions) -> Result<Box<dyn Env + Send>, AtariError> {
    Ok(Box::new(AtariEnv::new(id, options)?))
}

impl AtariEnv {
    /// The game registered under `id` (one of [`games::GAMES`]), with `options`. Its
    /// generators are seeded from the operating system's entropy until the first
    /// `reset(Some(seed))`, as a fresh Gymnasium environment.
    pub fn new(id: &str, options: AtariOptions) -> Result<Self, AtariError> {
        let game = games::game(id).ok_or_else(|| AtariError::UnknownEnv {
            id: id.to_string(),
            known: games::ids().collect::<Vec<_>>().join(", "),
        })?;
        if options.frame_skip == 0 {
            return Err(AtariError::InvalidOptions(
                "frame_skip must be at least 1".to_string(),
            ));
        }
        let ale = Ale::new().ok_or_else(|| AtariError::Ale("ALE_new returned null".into()))?;
        let resize = AreaResize::new(SCREEN_HEIGHT, SCREEN_WIDTH, FRAME_SIZE, FRAME_SIZE)
            .map_err(|e| AtariError::Ale(e.to_string()))?;
        let mut env = Self {
            game,
            options,
            ale,
            loaded: None,
            action_set: game.action_set.to_vec(),
            action_space: Space::Discrete {
                n: game.action_set.len(),
            },
            observation_space: Space::Box {
                low: vec![0.0; OBS_LEN],
                high: vec![255.0; OBS_LEN],
                shape: vec![STACK, FRAME_SIZE, FRAME_SIZE],
            },
            np_rng: NumpyRng::from_seed(0),
            buf0: vec![0; SCREEN_HEIGHT * SCREEN_WIDTH],
            buf1: vec![0; SCREEN_HEIGHT * SCREEN_WIDTH],
            resize,
            frame: vec![0; FRAME_LEN],
            stack: FrameStack::new(STACK, FRAME_LEN),
            status: EpisodeStatus::NotReset,
            noops: 0,
            life_lives: 0,
            was_real_done: true,
            game_score: 0.0,
            game_steps: 0,
            last_game: None,
            monitor: GameMonitor::new(),
        };
        // Sticky actions off (v4); ALE 0.6 defaults to 0.25. Takes effect at the load below.
        env.ale.set_float(c"repeat_action_probability", 0.0);
        // ale-py's constructor: `seed_game()` (fresh entropy), then `load_game()`.
        env.seed_and_load(NumpyRng::from_entropy().next_u64())?;
        let dims = env.ale.screen_dims();
        if dims != (SCREEN_HEIGHT, SCREEN_WIDTH) {
            return Err(AtariError::Ale(format!(
                "{}: screen is {}x{}, expected {SCREEN_HEIGHT}x{SCREEN_WIDTH}",
                game.id, dims.0, dims.1
            )));
        }
        let minimal = env.ale.minimal_action_set();
        if minimal != game.action_set {
            return Err(AtariError::Ale(format!(
                "{}: ALE's minimal action set is {minimal:?}, expected ale-py's {:?}",
                game.id, game.action_set
            )));
        }
        if !env.ale.ram(&mut [0; RAM_SIZE]) {
            return Err(AtariError::Ale(format!(
                "{}: ALE's RAM is not {RAM_SIZE} bytes",
                game.id
            )));
        }
        let repeat = env.ale.get_float(c"repeat_action_probability");
        if repeat != 0.0 {
            return Err(AtariError::Ale(format!(
                "repeat_action_probability is {repeat} after setting 0"
            )));
        }
        Ok(env)
    }

    /// ale-py's `AtariEnv.seed_game(seed)` + `load_game()`: `SeedSequence(seed)` gives two
    /// 32-bit words; the first seeds `np_random` (`seeding.np_random(int(np_seed))`). The
    /// second is ale-py's ALE `random_seed`, which in ALE 0.12 drives only sticky actions
    /// (off in v4): the emulator's own randomness (power-on RAM, the RIOT timer at every
    /// reset) comes from a second generator seeded with the fixed `system_random_seed`
    /// [`ALE_SYSTEM_RANDOM_SEED`]. ALE 0.6 has one generator for both, seeded with
    /// `random_seed`, so we seed it with ALE 0.12's system seed: with ale-py's word
    /// instead, Freeway's traffic differs from ale-py's for some seeds (docs/atari.md).
    /// Then the ROM is loaded, twice: ALE 0.6 fills the console's RAM from its generator
    /// *before* reseeding it at the end of `loadROM`, so only the second load starts from
    /// the generator just seeded, and the state after a seeded reset depends on nothing
    /// else (not on the clock, which seeds the generator of a new `ALEInterface`).
    fn seed_and_load(&mut self, seed: u64) -> Result<(), AtariError> {
        let [np_seed, _ale_seed] = SeedSequence::new(seed).generate_state_u32::<2>();
        self.np_rng = NumpyRng::from_seed(u64::from(np_seed));
        // Loading rebuilds ALE 0.6's colour-averaging palette and takes about a second on
        // a loaded 2-core machine; the loaded state does not depend on the seed, so it is
        // loaded once and restored (with its generator) on later seeded resets.
        if let Some(state) = &self.loaded {
            self.ale.restore_system_state(state);
            return Ok(());
        }
        self.ale.set_int(c"random_seed", ALE_SYSTEM_RANDOM_SEED);
        self.load_rom()?;
        self.load_rom()?;
        self.loaded = self.ale.clone_system_state();
        Ok(())
    }

    /// Writes the bundled ROM to a fresh directory under the system's temporary directory
    /// as `<rom>.bin` (ALE 0.6 loads ROMs from files and recognises the game by the file's
    /// name), loads it, and removes the directory again.
    fn load_rom(&mut self) -> Result<(), AtariError> {
        let n = ROM_DIRS.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("xlvin-atari-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&dir)?;
        let path = dir.join(format!("{}.bin", self.game.rom));
        let written = std::fs::write(&path, self.game.rom_bytes());
        let result = match written {
            Ok(()) => match CString::new(path.to_string_lossy().into_owned()) {
                Ok(c) => {
                    self.ale.load_rom(&c);
                    Ok(())
                }
                Err(_) => Err(AtariError::Ale(format!(
                    "the ROM path {} contains a NUL byte",
                    path.display()
                ))),
            },
            Err(e) => Err(e.into()),
        };
        let _ = std::fs::remove_dir_all(&dir);
        result
    }

    // --- ale-py's AtariEnv (frameskip 1, no sticky actions) ---

    /// `AtariEnv.reset(seed)`: reseeds and reloads (restores the loaded snapshot) when
    /// seeded, then `reset_game()`.
    fn base_reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        if let Some(s) = seed {
            self.seed_and_load(s).map_err(|e| {
                EnvError::Unsupported(format!("{}: seeded reset failed: {e}", self.game.id))
            })?;
        }
        self.ale.reset_game();
        Ok(())
    }

    /// `AtariEnv.step(index)` with frameskip 1: one frame; `(reward, terminated,
    /// truncated)` with ale-py 0.12's `game_over(with_truncation=False)` and
    /// `game_truncated()` (episode frame number >= the frame limit).
    #[inline]
    fn base_step(&mut self, ale_action: i32) -> (f64, bool, bool) {
        let reward = f64::from(self.ale.act(ale_action));
        let terminated = self.ale.game_over();
        let limit = self.options.max_episode_frames;
        let truncated = limit > 0 && i64::from(self.ale.episode_frame_number()) >= i64::from(limit);
        (reward, terminated, truncated)
    }

    // --- Gymnasium's AtariPreprocessing (grayscale, 84x84, no terminal_on_life_loss) ---

    fn grab(&mut self, second_to_last: bool) {
        let dims = (SCREEN_HEIGHT, SCREEN_WIDTH);
        let buf = if second_to_last {
            &mut self.buf1
        } else {
            &mut self.buf0
        };
        let ok = self.ale.screen_grayscale(buf, dims);
        debug_assert!(ok, "screen buffer has the screen's size");
    }

    /// `_get_obs`: `np.maximum(buf0, buf1, out=buf0)` (when frame_skip > 1), then the
    /// INTER_AREA resize of `buf0`.
    fn make_frame(&mut self) {
        if self.options.frame_skip > 1 {
            max_pool_in_place(&mut self.buf0, &self.buf1);
        }
        self.resize.apply(&self.buf0, &mut self.frame);
    }

    /// `AtariPreprocessing.reset(seed)`: the base reset, 1..=noop_max no-op frames (a game
    /// that ends during them is reset again with the same seed), the screen into `buf0`
    /// and zeros into `buf1`.
    fn pre_reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        self.base_reset(seed)?;
        let noops = if self.options.noop_max > 0 {
            // `np_random.integers(1, noop_max + 1)` = 1 + a uniform draw from 0..noop_max.
            let draw = self
                .np_rng
                .integers(u64::from(self.options.noop_max))
                .unwrap_or(0);
            1 + draw as u32
        } else {
            0
        };
        self.noops = noops;
        let noop = self.action_set[0];
        for _ in 0..noops {
            let (_, terminated, truncated) = self.base_step(noop);
            if terminated || truncated {
                self.base_reset(seed)?;
            }
        }
        self.grab(false);
        self.buf1.fill(0);
        self.make_frame();
        Ok(())
    }

    /// `AtariPreprocessing.step(a)`: `frame_skip` frames of the same action, the
    /// second-to-last screen into `buf1` and the last into `buf0`; a frame skip cut short
    /// by the end of the game keeps the buffers of the previous step (so, as in Gymnasium,
    /// the observation then repeats or half-repeats the previous one).
    #[inline]
    fn pre_step(&mut self, a: usize) -> (f64, bool, bool) {
        let id = self.action_set[a];
        let skip = self.options.frame_skip as usize;
        let (mut total, mut terminated, mut truncated) = (0.0, false, false);
        for t in 0..skip {
            let (r, te, tr) = self.base_step(id);
            total += r;
            terminated = te;
            truncated = tr;
            if terminated || truncated {
                break;
            }
            if t + 2 == skip {
                self.grab(true);
            } else if t + 1 == skip {
                self.grab(false);
            }
        }
        self.make_frame();
        (total, terminated, truncated)
    }

    // --- the game monitor (baselines' `Monitor`, below the training wrappers) ---

    fn mon_reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        self.game_score = 0.0;
        self.game_steps = 0;
        self.pre_reset(seed)
    }

    #[inline]
    fn mon_step(&mut self, a: usize) -> (f64, bool, bool) {
        let (r, terminated, truncated) = self.pre_step(a);
        self.game_score += r;
        self.game_steps += 1;
        if terminated || truncated {
            let record = GameRecord {
                score: self.game_score,
                steps: self.game_steps,
                frames: u64::try_from(self.ale.episode_frame_number()).unwrap_or(0),
                truncated: truncated && !terminated,
            };
            self.last_game = Some(record);
            self.monitor.record(record);
            self.game_score = 0.0;
            self.game_steps = 0;
        }
        (r, terminated, truncated)
    }

    // --- EpisodicLifeEnv (option) ---

    fn life_reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        // A seeded reset always restarts the game (baselines would ignore the seed).
        if !self.options.episodic_life || self.was_real_done || seed.is_some() {
            self.mon_reset(seed)?;
        } else {
            let (_, terminated, truncated) = self.mon_step(0);
            if terminated || truncated {
                self.mon_reset(seed)?;
            }
        }
        self.life_lives = self.ale.lives();
        Ok(())
    }

    #[inline]
    fn life_step(&mut self, a: usize) -> (f64, bool, bool) {
        let (r, mut terminated, truncated) = self.mon_step(a);
        if self.options.episodic_life {
            self.was_real_done = terminated || truncated;
            let lives = self.ale.lives();
            if 0 < lives && lives < self.life_lives {
                terminated = true;
            }
            self.life_lives = lives;
        }
        (r, terminated, truncated)
    }

    // --- FireResetEnv (option) ---

    fn fire_reset(&mut self, seed: Option<u64>) -> Result<(), EnvError> {
        self.life_reset(seed)?;
        if self.options.fire_reset && self.game.has_fire_reset() {
            for a in [1, 2] {
                let (_, terminated, truncated) = self.life_step(a);
                if terminated || truncated {
                    self.life_reset(seed)?;
                }
            }
        }
        Ok(())
    }

    // --- accessors ---

    /// The game.
    pub fn game(&self) -> &'static Game {
        self.game
    }

    /// The options.
    pub fn options(&self) -> &AtariOptions {
        &self.options
    }

    /// The minimal action set: action `i` presses ALE action `action_set()[i]`.
    pub fn action_set(&self) -> &[i32] {
        &self.action_set
    }

    /// The current observation, as the last `reset` or `step` returned it (`[4, 84, 84]`
    /// flat, oldest frame first, `0..=255`).
    pub fn observation(&self) -> &[f32] {
        self.stack.as_slice()
    }

    /// The newest 84x84 frame (`u8`, row-major), the last slot of the observation.
    pub fn latest_frame(&self) -> &[u8] {
        &self.frame
    }

    /// Writes ALE's current raw grayscale screen (210x160, row-major) into `out`
    /// (`getScreenGrayscale()`); `false` (nothing written) if `out` has another length.
    pub fn screen_grayscale(&mut self, out: &mut [u8]) -> bool {
        self.ale
            .screen_grayscale(out, (SCREEN_HEIGHT, SCREEN_WIDTH))
    }

    /// The console's RAM now (`getRAM()`, as ale-py's `ale.getRAM()`; index `i` is address
    /// `0x80 + i`), as the last frame emulated left it (after a step: the step's last
    /// frame). Copied onto the stack, no allocation. [`crate::ram`] names some of its
    /// bytes.
    pub fn ram(&self) -> [u8; RAM_SIZE] {
        let mut out = [0; RAM_SIZE];
        let ok = self.ale.ram(&mut out);
        debug_assert!(ok, "the RAM size was checked at construction");
        out
    }

    /// ALE's lives counter.
    pub fn lives(&mut self) -> i32 {
        self.ale.lives()
    }

    /// ALE's frame number within the current game (`getEpisodeFrameNumber()`).
    pub fn episode_frame_number(&mut self) -> i32 {
        self.ale.episode_frame_number()
    }

    /// No-op frames of the last reset that restarted the game.
    pub fn noops(&self) -> u32 {
        self.noops
    }

    /// Unclipped score of the game in progress, over its agent steps so far.
    pub fn game_score(&self) -> f64 {
        self.game_score
    }

    /// The last finished game, if any.
    pub fn last_game(&self) -> Option<GameRecord> {
        self.last_game
    }

    /// A handle on this environment's finished games, to keep before boxing it.
    pub fn monitor(&self) -> GameMonitor {
        self.monitor.clone()
    }
}

impl Env for AtariEnv {
    fn id(&self) -> &str {
        self.game.id
    }

    fn action_space(&self) -> &Space {
        &self.action_space
    }

    fn observation_space(&self) -> &Space {
        &self.observation_space
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f32], EnvError> {
        if self.status == EpisodeStatus::NotReset {
            self.was_real_done = true;
        }
        self.status = EpisodeStatus::NotReset;
        self.fire_reset(seed)?;
        self.stack.fill(&self.frame);
        self.status = EpisodeStatus::Running;
        Ok(self.stack.as_slice())
    }

    fn step(&mut self, action: Action<'_>) -> Result<Step<'_>, EnvError> {
        self.status.check_running()?;
        let a = action.discrete_in(self.action_set.len())?;
        let (r, terminated, truncated) = self.life_step(a);
        self.stack.push(&self.frame);
        if terminated || truncated {
            self.status = EpisodeStatus::Over;
        }
        let reward = if self.options.clip_rewards {
            if r > 0.0 {
                1.0
            } else if r < 0.0 {
                -1.0
            } else {
                0.0
            }
        } else {
            r
        };
        Ok(Step {
            observation: self.stack.as_slice(),
            reward,
            terminated,
            truncated,
        })
    }
}
