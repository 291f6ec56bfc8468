//! Helpers shared by the commands.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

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

/// A whole number of at least 1: `zero` is the message for 0, `what` names the number in
/// the message for text that is not one.
fn parse_at_least_one(
    text: &str,
    what: &str,
    zero: impl FnOnce() -> String,
) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err(zero()),
        Ok(n) => Ok(n),
        Err(_) => Err(format!(
            "{text:?} is not {what} (a whole number of at least 1)"
        )),
    }
}

/// Parses a `--threads` value: a whole number of at least 1.
pub fn parse_threads(text: &str) -> Result<usize, String> {
    parse_at_least_one(text, "a thread count", || {
        xlvin_kernels::threads::ThreadsError::Zero.to_string()
    })
}

/// Parses a `--jobs` value (runs at once): a whole number of at least 1.
pub fn parse_jobs(text: &str) -> Result<usize, String> {
    parse_at_least_one(text, "a number of runs at once", || {
        "--jobs must be at least 1 (got 0): the number of runs at once".into()
    })
}

/// Runs the PyTorch reference script `xtask/reference/<script>` with `python` and
/// `--threads threads`: the numbers of the JSON object on its last stdout line by key, and
/// its `torch` version string.
pub fn run_reference_script(
    python: &str,
    script: &str,
    threads: usize,
) -> anyhow::Result<(BTreeMap<String, f64>, Option<String>)> {
    let script = workspace_root().join("xtask/reference").join(script);
    eprintln!("running {} with {python}", script.display());
    let output = Command::new(python)
        .arg(&script)
        .args(["--threads", &threads.to_string()])
        .output()
        .with_context(|| format!("running {python} {}", script.display()))?;
    if !output.status.success() {
        bail!(
            "{python} {} failed ({}): {}",
            script.display(),
            output.status,
            String::from_utf8_lossy(&output.stderr).trim()
        );
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    let line = stdout.lines().last().unwrap_or_default();
    let value: serde_json::Value = serde_json::from_str(line)
        .with_context(|| format!("the reference script printed no JSON line: {line:?}"))?;
    let numbers = value
        .as_object()
        .map(|o| {
            o.iter()
                .filter_map(|(k, v)| v.as_f64().map(|v| (k.clone(), v)))
                .collect()
        })
        .unwrap_or_default();
    let torch = value["torch"].as_str().map(str::to_string);
    Ok((numbers, torch))
}
