//! Helpers shared by the commands.

use std::path::{Path, PathBuf};

use serde::Serialize;

/// Prints `value` as one line of JSON on stdout: the last line a `--json` command prints.
pub fn print_json_line<T: Serialize>(value: &T) -> anyhow::Result<()> {
    println!("{}", serde_json::to_string(value)?);
    Ok(())
}

/// The workspace root: configs are looked up there, so commands work from any directory.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}
