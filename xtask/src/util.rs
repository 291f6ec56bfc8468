//! Helpers shared by the commands.

use serde::Serialize;

/// Prints `value` as one line of JSON on stdout: the last line a `--json` command prints.
pub fn print_json_line<T: Serialize>(value: &T) -> anyhow::Result<()> {
    println!("{}", serde_json::to_string(value)?);
    Ok(())
}
