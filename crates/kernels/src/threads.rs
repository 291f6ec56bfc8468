//! The worker threads of the fused kernels.
//!
//! The kernels split a batch into chunks whose sizes depend on the batch and the layer
//! alone, compute each chunk on its own, and combine chunk results in chunk order. Which
//! thread computes a chunk therefore changes no bit of any result: a run gives the same
//! numbers on 1, 2 or 16 threads, and [`set_threads`] changes only its speed.
//!
//! The threads are one rayon pool, process-wide, replaced by [`set_threads`]; with one
//! thread (the default) the chunks run on the calling thread and no pool exists.
//! [`map`] runs other work (the environments of parallel lanes) on the same threads.

use std::sync::{Arc, RwLock};

use rayon::prelude::*;

/// The pool, `None` for one thread.
static POOL: RwLock<Option<Arc<rayon::ThreadPool>>> = RwLock::new(None);

/// A thread count that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ThreadsError {
    /// Zero threads.
    #[error("the thread count must be at least 1 (got 0)")]
    Zero,
    /// The operating system refused the threads.
    #[error("could not start {threads} worker threads: {reason}")]
    Spawn {
        /// Threads asked for.
        threads: usize,
        /// What rayon reported.
        reason: String,
    },
}

/// Uses `threads` worker threads from now on (1: the calling thread alone).
///
/// # Errors
/// [`ThreadsError::Zero`] for 0, [`ThreadsError::Spawn`] if the threads cannot be started.
pub fn set_threads(threads: usize) -> Result<(), ThreadsError> {
    let pool = match threads {
        0 => return Err(ThreadsError::Zero),
        1 => None,
        n => Some(Arc::new(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .thread_name(|i| format!("xlvin-kernels-{i}"))
                .build()
                .map_err(|e| ThreadsError::Spawn {
                    threads: n,
                    reason: e.to_string(),
                })?,
        )),
    };
    *POOL.write().unwrap_or_else(|e| e.into_inner()) = pool;
    Ok(())
}

/// The number of worker threads in use.
pub fn threads() -> usize {
    pool().map_or(1, |p| p.current_num_threads())
}

/// The cores this machine offers (1 if it cannot tell).
pub fn available() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

fn pool() -> Option<Arc<rayon::ThreadPool>> {
    POOL.read().unwrap_or_else(|e| e.into_inner()).clone()
}

/// `f` of every item, in the items' order, computed on the pool's threads (on the calling
/// thread alone with one thread, never on rayon's global pool).
pub fn map<I: Send, R: Send>(items: Vec<I>, f: impl Fn(I) -> R + Sync + Send) -> Vec<R> {
    match pool() {
        Some(pool) if items.len() > 1 => {
            pool.install(|| items.into_par_iter().with_min_len(1).map(f).collect())
        }
        _ => items.into_iter().map(f).collect(),
    }
}

/// Calls `f(item, scratch)` for every item, on the pool's threads, each thread with
/// scratch buffers made by `init` (once per thread's run of items, not per item). Items
/// carry their own output slices, so the order in which they run does not matter.
pub(crate) fn for_each<I: Send, S>(
    items: Vec<I>,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(I, &mut S) + Sync + Send,
) {
    match pool() {
        Some(pool) if items.len() > 1 => pool.install(|| {
            items
                .into_par_iter()
                .with_min_len(1)
                .for_each_init(&init, |s, item| f(item, s))
        }),
        _ => {
            let mut scratch = init();
            for item in items {
                f(item, &mut scratch);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_keeps_the_items_order_on_any_thread_count() {
        let squares: Vec<usize> = (0..100).map(|i| i * i).collect();
        set_threads(3).unwrap();
        let three = map((0..100).collect(), |i: usize| i * i);
        set_threads(1).unwrap();
        assert_eq!(three, squares);
        assert_eq!(map((0..100).collect(), |i: usize| i * i), squares);
    }

    #[test]
    fn zero_threads_are_refused_with_a_message_naming_the_count() {
        let err = set_threads(0).unwrap_err();
        assert!(err.to_string().contains("at least 1"), "{err}");
    }
}
