//! Fault injection: the process kills itself with SIGKILL at a named point of a run, so
//! that a test can check what a resume makes of a run killed exactly there.
//!
//! Off unless the environment variable `XLVIN_FAULT` is `POINT:N` (N ≥ 1): then the N-th
//! time this process passes `POINT` it sends itself SIGKILL (no destructor runs, no buffer
//! is flushed, as when a cluster's scheduler kills a job). The points, in a run's order:
//!
//! | point | where |
//! |---|---|
//! | `rollout` | an iteration starts collecting its rollout |
//! | `update` | a PPO update has changed the weights, before its metrics are logged |
//! | `evaluation` | a per-update evaluation's line is written, before the iteration ends |
//! | `checkpoint` | a new checkpoint is written and the old one moved aside, before the swap |
//!
//! The variable is read once per process; a point not named costs one comparison.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The environment variable that arms a point.
pub const VAR: &str = "XLVIN_FAULT";

static ARMED: OnceLock<Option<(String, usize)>> = OnceLock::new();
static HITS: AtomicUsize = AtomicUsize::new(0);

/// Passes the point `name`: kills this process there when `XLVIN_FAULT` says so.
pub(crate) fn point(name: &str) {
    let armed = ARMED.get_or_init(|| {
        let value = std::env::var(VAR).ok()?;
        let (point, n) = value.split_once(':')?;
        Some((point.to_string(), n.parse().ok().filter(|&n| n > 0)?))
    });
    let Some((point, n)) = armed else { return };
    if point == name && HITS.fetch_add(1, Ordering::SeqCst) + 1 == *n {
        eprintln!("{VAR}: killing this process at `{name}` (pass {n})");
        kill_self();
    }
}

fn kill_self() -> ! {
    // SIGKILL without `unsafe`: the `kill` utility on this process's pid.
    let _ = std::process::Command::new("kill")
        .args(["-KILL", &std::process::id().to_string()])
        .status();
    // The signal is on its way; where `kill` is missing, end as abruptly as Rust allows.
    std::thread::sleep(std::time::Duration::from_secs(5));
    std::process::abort()
}
