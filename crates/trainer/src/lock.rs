//! One process at a time in a run directory or a shared pretraining directory.
//!
//! A cluster launches the same command twice as a matter of course (a requeued array task,
//! a plan started again while the first is alive), and two processes appending to one
//! run's logs leave a run that looks whole and is not. Every process that writes a run
//! directory therefore holds an exclusive advisory lock ([`std::fs::File::try_lock`],
//! `flock(2)` on Linux, which Linux maps onto the NFS lock manager on NFS mounts) on a
//! file inside it, [`LOCK`], for as long as it writes there.
//!
//! - The lock belongs to the open file, so the kernel releases it when its process dies,
//!   however it dies (SIGKILL included): a dead owner never blocks the next one.
//! - The file holds its owner (`host`, `pid`, start time) while it is held and is emptied on
//!   a clean release; a process that takes a lock whose file still names an owner knows that
//!   owner ended without releasing it (killed, or its machine lost) and says so.
//! - The file itself is never removed: removing a locked file lets a third process lock a
//!   new file of the same name while the second still holds the old one.
//!
//! A run directory is [`try_own`]ed: a second process fails at once with an error naming
//! the directory and its owner ([`LockError::Held`]). A pretraining directory that several
//! runs build "on first use" is [`wait_for`]: the second waits for the first to finish and
//! then finds the pretraining built.

use std::fs::{self, File, OpenOptions, TryLockError};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// The lock file inside a run directory.
pub const LOCK: &str = "run.lock";

/// Errors of taking a lock.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    /// Another process holds the directory.
    #[error(
        "{} is in use by another process ({owner}): wait for it to finish, or stop it first",
        dir.display()
    )]
    Held {
        /// The directory.
        dir: PathBuf,
        /// Who holds it, as its lock file says (`host pid N`, or `unknown owner`).
        owner: String,
    },
    /// The lock file could not be created, read or locked.
    #[error("locking {}: {source}", path.display())]
    Io {
        /// The lock file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

/// An exclusive lock on a directory, released (and its owner line cleared) when dropped.
#[derive(Debug)]
pub struct DirLock {
    file: File,
    path: PathBuf,
}

impl DirLock {
    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for DirLock {
    fn drop(&mut self) {
        // Empty the owner line first: a file left naming an owner means "killed". The lock
        // itself goes with the file handle.
        let _ = self.file.set_len(0);
        let _ = self.file.unlock();
    }
}

/// Takes the lock of `dir` (creating `dir`) or fails at once with [`LockError::Held`]
/// naming the owner. A lock left by a process that ended without releasing it is taken
/// over with a message on stderr.
pub fn try_own(dir: &Path) -> Result<DirLock, LockError> {
    let path = dir.join(LOCK);
    let mut file = open(dir, &path)?;
    match file.try_lock() {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            let owner = read_owner(&mut file, &path)?;
            return Err(LockError::Held {
                dir: dir.to_path_buf(),
                owner: if owner.is_empty() {
                    "unknown owner".to_string()
                } else {
                    owner
                },
            });
        }
        Err(TryLockError::Error(source)) => return Err(LockError::Io { path, source }),
    }
    claim(file, path)
}

/// Takes the lock of a shared directory `dir` that is built on first use, waiting for
/// another process that holds it to finish; `waiting` is printed once when it has to wait.
/// The lock file sits beside `dir` (`executor-random.lock` beside `executor-random/`), so
/// that taking it neither creates `dir` nor is removed with it.
pub fn wait_for(dir: &Path, waiting: &str) -> Result<DirLock, LockError> {
    let path = beside(dir);
    let parent = path.parent().unwrap_or(Path::new("."));
    let mut file = open(parent, &path)?;
    match file.try_lock() {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            let owner = read_owner(&mut file, &path)?;
            eprintln!("{waiting} ({} is in use by {owner})", dir.display());
            file.lock().map_err(|source| LockError::Io {
                path: path.clone(),
                source,
            })?;
        }
        Err(TryLockError::Error(source)) => return Err(LockError::Io { path, source }),
    }
    claim(file, path)
}

/// The lock file of a shared directory: `<dir>.lock`.
fn beside(dir: &Path) -> PathBuf {
    let mut name = dir.as_os_str().to_os_string();
    name.push(".lock");
    PathBuf::from(name)
}

/// Who holds the lock of `dir` now, if anyone (`None` also where `dir` has no lock file).
pub fn owner(dir: &Path) -> Option<String> {
    let path = dir.join(LOCK);
    let mut file = OpenOptions::new().read(true).write(true).open(&path).ok()?;
    match file.try_lock() {
        Ok(()) => {
            let _ = file.unlock();
            None
        }
        Err(_) => read_owner(&mut file, &path).ok(),
    }
}

fn open(dir: &Path, path: &Path) -> Result<File, LockError> {
    let io = |source| LockError::Io {
        path: path.to_path_buf(),
        source,
    };
    fs::create_dir_all(dir).map_err(io)?;
    OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
        .map_err(io)
}

fn read_owner(file: &mut File, path: &Path) -> Result<String, LockError> {
    let mut owner = String::new();
    file.seek(SeekFrom::Start(0))
        .and_then(|_| file.read_to_string(&mut owner))
        .map_err(|source| LockError::Io {
            path: path.to_path_buf(),
            source,
        })?;
    Ok(owner.trim().to_string())
}

/// The lock is ours: report an owner that died holding it, then write ourselves in.
fn claim(mut file: File, path: PathBuf) -> Result<DirLock, LockError> {
    let io = |source| LockError::Io {
        path: path.clone(),
        source,
    };
    let previous = read_owner(&mut file, &path)?;
    if !previous.is_empty() {
        eprintln!(
            "{}: taking over the lock of {previous}, which ended without releasing it",
            path.display()
        );
    }
    file.set_len(0).map_err(io)?;
    file.seek(SeekFrom::Start(0)).map_err(io)?;
    writeln!(file, "{}", this_process()).map_err(io)?;
    file.sync_data().map_err(io)?;
    Ok(DirLock { file, path })
}

/// `host H pid P`, this process as a lock file names it.
fn this_process() -> String {
    let host = fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| fs::read_to_string("/etc/hostname"))
        .ok()
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_else(|| "unknown-host".to_string());
    format!("host {host} pid {}", std::process::id())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "xlvin-lock-{name}-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let _ = fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn a_second_owner_is_refused_with_the_first_ones_name_and_admitted_after_it_releases() {
        let dir = scratch("second");
        let first = try_own(&dir).unwrap();
        let err = try_own(&dir).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains(&dir.display().to_string()), "{msg}");
        assert!(
            msg.contains(&format!("pid {}", std::process::id())),
            "{msg}"
        );
        assert_eq!(owner(&dir), Some(this_process()));
        drop(first);
        assert_eq!(owner(&dir), None);
        assert_eq!(fs::read_to_string(dir.join(LOCK)).unwrap(), "");
        let again = try_own(&dir).unwrap();
        drop(again);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_lock_file_left_naming_a_dead_owner_is_taken_over() {
        let dir = scratch("stale");
        fs::create_dir_all(&dir).unwrap();
        fs::write(dir.join(LOCK), "host elsewhere pid 1\n").unwrap();
        let lock = try_own(&dir).unwrap();
        assert_eq!(
            fs::read_to_string(lock.path()).unwrap().trim(),
            this_process()
        );
        drop(lock);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_waiter_gets_the_lock_once_its_holder_releases_it() {
        let dir = scratch("wait");
        let first = wait_for(&dir, "first").unwrap();
        assert!(!dir.exists(), "the shared directory's lock sits beside it");
        let d = dir.clone();
        let waiter = std::thread::spawn(move || {
            let lock = wait_for(&d, "waiting").unwrap();
            fs::read_to_string(lock.path()).unwrap()
        });
        std::thread::sleep(std::time::Duration::from_millis(100));
        drop(first);
        assert_eq!(waiter.join().unwrap().trim(), this_process());
        fs::remove_file(beside(&dir)).unwrap();
    }
}
