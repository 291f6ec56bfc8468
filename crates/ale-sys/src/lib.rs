//! Raw bindings to the C API of the Arcade Learning Environment 0.6.0
//! (`ale_py/ale_c_wrapper.h`): ale-sys 0.1.2's API and bindings (unchanged but for rustfmt), over ALE built
//! by `build.rs` with the `cc` crate instead of cmake. The root `Cargo.toml` patches
//! crates.io's `ale-sys` with this crate, so the `ale` crate (whose ROMs `xlvin-atari`
//! uses) and `xlvin-atari` link this build.

#![allow(clippy::all, missing_docs, missing_debug_implementations)]

mod bindings;

pub use bindings::root::{
    act,
    ale::{ALEInterface, ALEState},
    cloneState, cloneSystemState, decodeState, deleteState, encodeState, encodeStateLen, game_over,
    getAvailableDifficulties, getAvailableDifficultiesSize, getAvailableModes,
    getAvailableModesSize, getBool, getEpisodeFrameNumber, getFloat, getFrameNumber, getInt,
    getLegalActionSet, getLegalActionSize, getMinimalActionSet, getMinimalActionSize, getRAM,
    getRAMSize, getScreen, getScreenGrayscale, getScreenHeight, getScreenRGB, getScreenWidth,
    getString, lives, loadROM, loadState, reset_game, restoreState, restoreSystemState,
    saveScreenPNG, saveState, setBool, setDifficulty, setFloat, setInt, setLoggerMode, setMode,
    setString, ALE_del, ALE_new,
};
