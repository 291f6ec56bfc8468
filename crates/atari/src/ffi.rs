//! The one place that calls ALE's C API (`ale-sys` 0.1.2, ALE 0.6.0): a safe, owning
//! handle [`Ale`] around one `ALEInterface`.
//!
//! Safety model:
//! - An [`Ale`] owns its `ALEInterface*` (from `ALE_new`, never null, freed once by `Drop`),
//!   and every method takes `&mut self` or `&self` on that live pointer; the pointer never
//!   escapes.
//! - Buffers handed to ALE are Rust slices whose length is checked against what ALE writes
//!   (`getScreenWidth() * getScreenHeight()` bytes for a grayscale screen,
//!   `getMinimalActionSize()` ints for the action set) before the call.
//! - Strings handed to ALE are `CStr`s that outlive the call.
//! - ALE 0.6 writes process-global data while it builds an emulator and loads a cartridge
//!   (`Cartridge::myAboutString`, M6502's BCD table, the logger level), so creating,
//!   loading a ROM into and destroying an `ALEInterface` are serialised by one
//!   process-wide lock ([`GLOBAL`]). Emulating (`act`, screens, lives, ...) touches only the
//!   instance's own state (the TIA's static tables are built once under a
//!   `std::once_flag`), so distinct instances can step on distinct threads at once; that
//!   is why [`Ale`] is `Send` (but not `Sync`: one thread at a time per instance).
//! - C++ exceptions must not cross the C boundary; the calls used here do not throw for
//!   valid arguments (a loaded ROM, legal action ids, buffers of the right size), which
//!   the callers guarantee.

#![allow(unsafe_code)]

use std::ffi::CStr;
use std::os::raw::c_int;
use std::ptr::NonNull;
use std::sync::Mutex;

/// Serialises ALE's construction, ROM loading and destruction (module docs).
static GLOBAL: Mutex<()> = Mutex::new(());

/// Sets ALE's logger level once per process.
static LOGGER: std::sync::Once = std::sync::Once::new();

/// ALE's logger level `Error` (`ale::Logger::mode`): only errors are printed.
const LOGGER_ERROR: c_int = 2;

fn lock() -> std::sync::MutexGuard<'static, ()> {
    // A panic while holding the guard cannot leave ALE's globals half written in a way we
    // could repair, and the data behind the lock is `()`: carry on.
    GLOBAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// One emulator instance (an `ALEInterface`).
pub(crate) struct Ale {
    ptr: NonNull<ale_sys::ALEInterface>,
}

impl std::fmt::Debug for Ale {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ale").finish_non_exhaustive()
    }
}

// SAFETY: an `ALEInterface` owns all of its emulation state (module docs); the global
// state it touches on construction, ROM loading and destruction is guarded by `GLOBAL`.
// Moving it to another thread is therefore sound; `&mut self` on every mutating method
// keeps one thread at a time on it.
unsafe impl Send for Ale {}

impl Ale {
    /// A new emulator with ALE's logger set to errors only, or `None` if ALE returned null.
    pub(crate) fn new() -> Option<Self> {
        let _g = lock();
        // Once per process: other instances may be reading the level while they emulate.
        LOGGER.call_once(|| {
            // SAFETY: `setLoggerMode` writes ALE's static logger level; it runs once, before
            // any instance exists (every instance is made here, after this), under `GLOBAL`.
            unsafe { ale_sys::setLoggerMode(LOGGER_ERROR) }
        });
        // SAFETY: `ALE_new` has no preconditions; we hold `GLOBAL` for its globals.
        let ptr = unsafe { ale_sys::ALE_new() };
        NonNull::new(ptr).map(|ptr| Self { ptr })
    }

    #[inline]
    fn raw(&self) -> *mut ale_sys::ALEInterface {
        self.ptr.as_ptr()
    }

    /// `setInt(key, value)`: takes effect at the next [`load_rom`](Self::load_rom).
    pub(crate) fn set_int(&mut self, key: &CStr, value: i32) {
        // SAFETY: live instance (type invariant); `key` is a valid C string for the call.
        unsafe { ale_sys::setInt(self.raw(), key.as_ptr(), value) }
    }

    /// `setFloat(key, value)`: takes effect at the next [`load_rom`](Self::load_rom).
    pub(crate) fn set_float(&mut self, key: &CStr, value: f32) {
        // SAFETY: live instance; `key` is a valid C string for the call.
        unsafe { ale_sys::setFloat(self.raw(), key.as_ptr(), value) }
    }

    /// `getFloat(key)`.
    pub(crate) fn get_float(&self, key: &CStr) -> f32 {
        // SAFETY: live instance; `key` is a valid C string; the call only reads settings.
        unsafe { ale_sys::getFloat(self.raw(), key.as_ptr()) }
    }

    /// `loadROM(path)`: builds a new console from the ROM file (ALE identifies the game by
    /// the file's base name, e.g. `pong.bin`) and resets it. The caller guarantees that
    /// `path` names a readable ROM of a supported game: ALE 0.6 calls `exit(1)` otherwise.
    pub(crate) fn load_rom(&mut self, path: &CStr) {
        let _g = lock();
        // SAFETY: live instance; `path` is a valid C string naming an existing supported
        // ROM (caller); ALE's globals are guarded by `GLOBAL`.
        unsafe { ale_sys::loadROM(self.raw(), path.as_ptr()) }
    }

    /// `act(action)`: emulates one frame (ALE's `frame_skip` stays 1) and returns its reward.
    /// `action` must be a legal ALE action id (`0..18`).
    #[inline]
    pub(crate) fn act(&mut self, action: i32) -> i32 {
        debug_assert!((0..18).contains(&action));
        // SAFETY: live instance with a loaded ROM (callers load one before stepping); ALE
        // maps any id of `0..18` to a legal joystick event.
        unsafe { ale_sys::act(self.raw(), action) }
    }

    /// `game_over()` (the game's own terminal state: this crate leaves ALE's
    /// `max_num_frames_per_episode` at 0 and truncates by itself).
    #[inline]
    pub(crate) fn game_over(&mut self) -> bool {
        // SAFETY: live instance with a loaded ROM.
        unsafe { ale_sys::game_over(self.raw()) }
    }

    /// `reset_game()`.
    pub(crate) fn reset_game(&mut self) {
        // SAFETY: live instance with a loaded ROM.
        unsafe { ale_sys::reset_game(self.raw()) }
    }

    /// `lives()`.
    #[inline]
    pub(crate) fn lives(&mut self) -> i32 {
        // SAFETY: live instance with a loaded ROM.
        unsafe { ale_sys::lives(self.raw()) }
    }

    /// `getEpisodeFrameNumber()`.
    #[inline]
    pub(crate) fn episode_frame_number(&mut self) -> i32 {
        // SAFETY: live instance with a loaded ROM.
        unsafe { ale_sys::getEpisodeFrameNumber(self.raw()) }
    }

    /// `(getScreenHeight(), getScreenWidth())`.
    pub(crate) fn screen_dims(&mut self) -> (usize, usize) {
        // SAFETY: live instance with a loaded ROM; both calls only read.
        let (h, w) = unsafe {
            (
                ale_sys::getScreenHeight(self.raw()),
                ale_sys::getScreenWidth(self.raw()),
            )
        };
        (
            usize::try_from(h).unwrap_or(0),
            usize::try_from(w).unwrap_or(0),
        )
    }

    /// `getScreenGrayscale(out)`; `out.len()` must be height x width of
    /// [`screen_dims`](Self::screen_dims) (checked: a wrong length writes nothing and
    /// returns `false`).
    #[inline]
    pub(crate) fn screen_grayscale(&mut self, out: &mut [u8], dims: (usize, usize)) -> bool {
        if out.len() != dims.0 * dims.1 {
            return false;
        }
        // SAFETY: live instance with a loaded ROM whose screen is `dims` (the caller read
        // them after loading; ALE's screen size is fixed per console), so ALE writes
        // exactly `out.len()` bytes into `out`.
        unsafe { ale_sys::getScreenGrayscale(self.raw(), out.as_mut_ptr()) };
        true
    }

    /// `getRAM(out)`: the console's 128 bytes of RAM (addresses `0x80..=0xFF`), or `false`
    /// (nothing written) if ALE reports another RAM size (`getRAMSize()`).
    #[inline]
    pub(crate) fn ram(&self, out: &mut [u8; crate::ram::RAM_SIZE]) -> bool {
        // SAFETY: live instance with a loaded ROM; reads a size.
        let size = unsafe { ale_sys::getRAMSize(self.raw()) };
        if usize::try_from(size) != Ok(out.len()) {
            return false;
        }
        // SAFETY: ALE copies exactly `getRAMSize()` bytes, checked above to be `out.len()`,
        // into `out`; the call only reads the emulator's state.
        unsafe { ale_sys::getRAM(self.raw(), out.as_mut_ptr()) };
        true
    }

    /// `getMinimalActionSet()`: the game's minimal set of ALE action ids.
    pub(crate) fn minimal_action_set(&mut self) -> Vec<i32> {
        // SAFETY: live instance with a loaded ROM; reads a size.
        let n = unsafe { ale_sys::getMinimalActionSize(self.raw()) };
        let mut out = vec![0 as c_int; usize::try_from(n).unwrap_or(0)];
        if !out.is_empty() {
            // SAFETY: ALE writes exactly `getMinimalActionSize()` ints into `out`, which has
            // that length.
            unsafe { ale_sys::getMinimalActionSet(self.raw(), out.as_mut_ptr()) };
        }
        out
    }
}

/// A snapshot of an emulator's whole state, its generator included (`cloneSystemState`).
pub(crate) struct AleState {
    ptr: NonNull<ale_sys::ALEState>,
}

// SAFETY: an `ALEState` is a self-contained serialised snapshot (a string and a few
// numbers) that no `ALEInterface` refers to; it is only read by `restoreSystemState`.
unsafe impl Send for AleState {}

impl Drop for AleState {
    fn drop(&mut self) {
        // SAFETY: the pointer came from `cloneSystemState` (a `new ALEState`), is freed
        // exactly once, here, and never used afterwards.
        unsafe { ale_sys::deleteState(self.ptr.as_ptr()) }
    }
}

impl Ale {
    /// `cloneSystemState()`: the emulator's state with its generator, or `None` if ALE
    /// returned null.
    pub(crate) fn clone_system_state(&mut self) -> Option<AleState> {
        // SAFETY: live instance with a loaded ROM; ALE returns a new heap object we own.
        let ptr = unsafe { ale_sys::cloneSystemState(self.raw()) };
        NonNull::new(ptr).map(|ptr| AleState { ptr })
    }

    /// `restoreSystemState(state)`: back to a snapshot taken from this instance with the
    /// same ROM loaded.
    pub(crate) fn restore_system_state(&mut self, state: &AleState) {
        // SAFETY: live instance; `state` is a live snapshot of this instance's console
        // (the caller keeps it beside the instance it came from); ALE only reads it.
        unsafe { ale_sys::restoreSystemState(self.raw(), state.ptr.as_ptr()) }
    }
}

impl Drop for Ale {
    fn drop(&mut self) {
        let _g = lock();
        // SAFETY: the pointer came from `ALE_new`, is freed exactly once (here), and is
        // never used afterwards; ALE's globals are guarded by `GLOBAL`.
        unsafe { ale_sys::ALE_del(self.raw()) }
    }
}
