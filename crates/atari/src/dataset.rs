//! Frame datasets: a game played by a policy, one file per recording, with each step's
//! newest preprocessed frame, action, reward, episode flags and the console's RAM.
//!
//! [`record`] plays an [`AtariEnv`] for a number of agent steps with a [`Policy`]
//! ([`RandomPolicy`]: uniform actions from a seeded generator) and streams the records
//! through a [`DatasetWriter`]; [`FrameDataset::read`] loads a file back, checking it is a
//! finished recording of the game asked for.
//!
//! # What a record holds
//!
//! One record per observation the agent saw: a *reset* record for the first observation
//! of every episode ([`Record::action`] `None`) and a *step* record after every agent
//! step (the action taken, its reward, `terminated`, `truncated`). Each record keeps the
//! **newest 84x84 frame** of its observation ([`FRAME_LEN`] bytes, `0..=255`) and the
//! [`RAM_SIZE`] bytes of RAM after it ([`AtariEnv::ram`]).
//!
//! Only the newest frame is stored, not the 4-frame stack: the stack is a function of the
//! episode's frames (Gymnasium's `FrameStackObservation`, as [`AtariEnv`] builds it: the
//! reset fills every slot with the reset frame, every step pushes its frame), so
//! [`FrameDataset::stack_into`] rebuilds each observation exactly, and the file is 4x
//! smaller (7.2 kB per step instead of 28.4 kB: 100,000 steps are 720 MB). The
//! transitions `(s, a, s')` are the step records `i`: `s` the stack of record `i - 1`,
//! `a` and the reward those of record `i`, `s'` the stack of record `i`
//! ([`FrameDataset::transitions`]).
//!
//! # File format (version 1, little-endian)
//!
//! | field | bytes |
//! | --- | --- |
//! | magic [`MAGIC`] `XLVINFRM` | 8 |
//! | version [`VERSION`] | u32 |
//! | game id length `n` (1..=[`MAX_ID_LEN`]), then the id (UTF-8) | u16 + `n` |
//! | frame height, frame width, frames per observation, RAM bytes, actions | 5 x u32 |
//! | records | u64 |
//! | the records, each: flags (bit 0 reset, bit 1 terminated, bit 2 truncated), action, reward (f64), RAM, frame | 1 + 1 + 8 + 128 + 7,056 |
//!
//! The record count is written when the recording is finished
//! ([`DatasetWriter::finish`]); until then it is 0, so an interrupted recording reads as
//! [`DatasetError::TrailingData`]. Plain `std::io`, no format crate: the layout is fixed
//! size and the whole file is read at once.

use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use xlvin_envs::{Action, Env, EnvError, NumpyRng};

use crate::env::{AtariEnv, AtariError, FRAME_LEN, FRAME_SIZE, STACK};
use crate::games;
use crate::ram::RAM_SIZE;

/// The first bytes of every dataset file.
pub const MAGIC: [u8; 8] = *b"XLVINFRM";
/// The format version this crate writes and reads.
pub const VERSION: u32 = 1;
/// Longest game id a file may name, in bytes.
pub const MAX_ID_LEN: usize = 255;
/// Bytes of one record: flags, action, reward, RAM, frame.
pub const RECORD_LEN: usize = 1 + 1 + 8 + RAM_SIZE + FRAME_LEN;

const FLAG_RESET: u8 = 1;
const FLAG_TERMINATED: u8 = 2;
const FLAG_TRUNCATED: u8 = 4;

/// What can go wrong writing or reading a dataset file.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    /// Reading, writing or creating the file failed.
    #[error("{operation} {path} failed")]
    Io {
        /// `"creating"`, `"writing"` or `"reading"`.
        operation: &'static str,
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The file does not start with [`MAGIC`].
    #[error("{path} is not a frame dataset (its first bytes are {found:?}, not {MAGIC:?})")]
    BadMagic {
        /// The file.
        path: PathBuf,
        /// Its first bytes (at most 8).
        found: Vec<u8>,
    },
    /// The file is of another format version.
    #[error("{path} is a version {found} frame dataset; this build reads version {VERSION}")]
    Version {
        /// The file.
        path: PathBuf,
        /// The file's version.
        found: u32,
    },
    /// The file records another game than the one asked for.
    #[error("{path} records {found}, not {expected}")]
    WrongGame {
        /// The file.
        path: PathBuf,
        /// The game asked for.
        expected: String,
        /// The game in the file.
        found: String,
    },
    /// The header's shapes are not this crate's (frame size, stack, RAM size, actions).
    #[error("{path}: {what}")]
    Shape {
        /// The file.
        path: PathBuf,
        /// What differs.
        what: String,
    },
    /// The file ends before its header or its records do.
    #[error("{path} is truncated: {what} needs {expected} bytes, the file has {found}")]
    Truncated {
        /// The file.
        path: PathBuf,
        /// The header, or the header's number of records.
        what: String,
        /// Bytes the file should have (at least).
        expected: u64,
        /// Bytes it has.
        found: u64,
    },
    /// The file is longer than its header's records.
    #[error(
        "{path} has {found} bytes, its header's {records} records need {expected} (an unfinished recording?)"
    )]
    TrailingData {
        /// The file.
        path: PathBuf,
        /// Records in the header.
        records: u64,
        /// Bytes those need.
        expected: u64,
        /// Bytes the file has.
        found: u64,
    },
    /// A record breaks the format's rules (in a file being read, or handed to a writer).
    #[error("record {index}: {what}")]
    InvalidRecord {
        /// Its index in the file.
        index: u64,
        /// The rule it breaks.
        what: String,
    },
    /// The game id is not one of this crate's.
    #[error(transparent)]
    Atari(#[from] AtariError),
    /// The environment failed while recording.
    #[error("the environment failed while recording")]
    Env(#[from] EnvError),
}

/// A dataset file's header.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DatasetHeader {
    /// Format version ([`VERSION`]).
    pub version: u32,
    /// The game's id (one of [`games::GAMES`]).
    pub id: String,
    /// Frame height, pixels ([`FRAME_SIZE`]).
    pub frame_height: u32,
    /// Frame width, pixels ([`FRAME_SIZE`]).
    pub frame_width: u32,
    /// Frames per observation ([`STACK`]).
    pub stack: u32,
    /// RAM bytes per record ([`RAM_SIZE`]).
    pub ram_size: u32,
    /// Size of the game's action set: every step's action is below it.
    pub actions: u32,
    /// Records in the file.
    pub records: u64,
}

impl DatasetHeader {
    /// The header of a recording of `id` by this crate, with `records` records.
    fn new(id: &str, records: u64) -> Result<Self, DatasetError> {
        let game = games::game(id).ok_or_else(|| AtariError::UnknownEnv {
            id: id.to_string(),
            known: games::ids().collect::<Vec<_>>().join(", "),
        })?;
        Ok(Self {
            version: VERSION,
            id: game.id.to_string(),
            frame_height: FRAME_SIZE as u32,
            frame_width: FRAME_SIZE as u32,
            stack: STACK as u32,
            ram_size: RAM_SIZE as u32,
            actions: game.action_set.len() as u32,
            records,
        })
    }

    /// Bytes of the header on disk; the records follow.
    pub fn byte_len(&self) -> usize {
        8 + 4 + 2 + self.id.len() + 5 * 4 + 8
    }

    /// The header's bytes.
    fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.byte_len());
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&self.version.to_le_bytes());
        out.extend_from_slice(&(self.id.len() as u16).to_le_bytes());
        out.extend_from_slice(self.id.as_bytes());
        for v in [
            self.frame_height,
            self.frame_width,
            self.stack,
            self.ram_size,
            self.actions,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.records.to_le_bytes());
        out
    }

    /// Parses a header from the first bytes of a file of `file_len` bytes at `path`.
    fn parse(bytes: &[u8], file_len: u64, path: &Path) -> Result<Self, DatasetError> {
        let magic = &bytes[..bytes.len().min(8)];
        if magic != &MAGIC[..magic.len()] {
            return Err(DatasetError::BadMagic {
                path: path.to_path_buf(),
                found: magic.to_vec(),
            });
        }
        let truncated = |expected: usize| DatasetError::Truncated {
            path: path.to_path_buf(),
            what: "the header".to_string(),
            expected: expected as u64,
            found: file_len,
        };
        let fixed = 8 + 4 + 2;
        if bytes.len() < fixed {
            return Err(truncated(fixed));
        }
        let u32_at = |at: usize| {
            u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]])
        };
        let version = u32_at(8);
        if version != VERSION {
            return Err(DatasetError::Version {
                path: path.to_path_buf(),
                found: version,
            });
        }
        let id_len = usize::from(u16::from_le_bytes([bytes[12], bytes[13]]));
        if id_len == 0 || id_len > MAX_ID_LEN {
            return Err(DatasetError::Shape {
                path: path.to_path_buf(),
                what: format!("the game id is {id_len} bytes long (1..={MAX_ID_LEN})"),
            });
        }
        let total = fixed + id_len + 5 * 4 + 8;
        if bytes.len() < total {
            return Err(truncated(total));
        }
        let id = std::str::from_utf8(&bytes[fixed..fixed + id_len])
            .map_err(|_| DatasetError::Shape {
                path: path.to_path_buf(),
                what: "the game id is not UTF-8".to_string(),
            })?
            .to_string();
        let at = fixed + id_len;
        let mut records = [0u8; 8];
        records.copy_from_slice(&bytes[at + 20..at + 28]);
        Ok(Self {
            version,
            id,
            frame_height: u32_at(at),
            frame_width: u32_at(at + 4),
            stack: u32_at(at + 8),
            ram_size: u32_at(at + 12),
            actions: u32_at(at + 16),
            records: u64::from_le_bytes(records),
        })
    }

    /// The first shape of the header that is not this crate's, if any.
    fn shape_mismatch(&self) -> Option<String> {
        let want = Self::new(&self.id, self.records).ok()?;
        let checks = [
            ("frame height", self.frame_height, want.frame_height),
            ("frame width", self.frame_width, want.frame_width),
            ("frames per observation", self.stack, want.stack),
            ("RAM bytes", self.ram_size, want.ram_size),
            ("actions", self.actions, want.actions),
        ];
        checks
            .iter()
            .find(|(_, got, want)| got != want)
            .map(|(what, got, want)| format!("{what} is {got}, {} has {want}", self.id))
    }
}

/// One record's agent step, without its frame and RAM.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    /// The action of the step into this observation; `None` for an episode's first
    /// observation (after a reset).
    pub action: Option<usize>,
    /// The step's reward (0 after a reset).
    pub reward: f64,
    /// The step ended the episode: the game is over.
    pub terminated: bool,
    /// The step ended the episode: the frame limit.
    pub truncated: bool,
}

impl Record {
    /// The record of an episode's first observation.
    pub fn reset() -> Self {
        Self {
            action: None,
            reward: 0.0,
            terminated: false,
            truncated: false,
        }
    }

    /// The record of a step.
    pub fn step(action: usize, reward: f64, terminated: bool, truncated: bool) -> Self {
        Self {
            action: Some(action),
            reward,
            terminated,
            truncated,
        }
    }

    /// Whether the step ended its episode.
    pub fn done(&self) -> bool {
        self.terminated || self.truncated
    }

    /// Why this record may not follow `previous` (`None`: the file's first) in a recording
    /// of a game with `actions` actions, if it may not.
    fn rule_broken(&self, previous: Option<&Record>, actions: usize) -> Option<String> {
        match self.action {
            None if self.reward != 0.0 || self.done() => {
                Some("a reset record with a reward or an episode end".to_string())
            }
            None => None,
            Some(_) if previous.is_none() => {
                Some("the first record is a step, not a reset".to_string())
            }
            Some(_) if previous.is_some_and(Record::done) => {
                Some("a step after the end of an episode, without a reset".to_string())
            }
            Some(a) if a >= actions => Some(format!("action {a} of a game with {actions}")),
            Some(_) if !self.reward.is_finite() => Some(format!("reward {}", self.reward)),
            Some(_) => None,
        }
    }

    fn flags(&self) -> u8 {
        let mut f = 0;
        if self.action.is_none() {
            f |= FLAG_RESET;
        }
        if self.terminated {
            f |= FLAG_TERMINATED;
        }
        if self.truncated {
            f |= FLAG_TRUNCATED;
        }
        f
    }
}

/// Writes a dataset file record by record (no allocation per record).
#[derive(Debug)]
pub struct DatasetWriter {
    file: BufWriter<File>,
    path: PathBuf,
    header: DatasetHeader,
    last: Option<Record>,
}

impl DatasetWriter {
    /// Creates (or replaces) the file at `path` for a recording of the game `id`.
    ///
    /// # Errors
    /// [`DatasetError::Atari`] for an id that is not a game of this crate,
    /// [`DatasetError::Io`] when the file cannot be created.
    pub fn create(path: impl AsRef<Path>, id: &str) -> Result<Self, DatasetError> {
        let path = path.as_ref().to_path_buf();
        let header = DatasetHeader::new(id, 0)?;
        let file = File::create(&path).map_err(|source| DatasetError::Io {
            operation: "creating",
            path: path.clone(),
            source,
        })?;
        let mut writer = Self {
            file: BufWriter::with_capacity(1 << 20, file),
            path,
            header,
            last: None,
        };
        let bytes = writer.header.to_bytes();
        writer.write(&bytes)?;
        Ok(writer)
    }

    /// The header so far (its record count is the records pushed).
    pub fn header(&self) -> &DatasetHeader {
        &self.header
    }

    fn write(&mut self, bytes: &[u8]) -> Result<(), DatasetError> {
        self.file
            .write_all(bytes)
            .map_err(|source| DatasetError::Io {
                operation: "writing",
                path: self.path.clone(),
                source,
            })
    }

    /// Appends a record: its step, the RAM after it and its newest frame
    /// ([`FRAME_LEN`] bytes).
    ///
    /// # Errors
    /// [`DatasetError::InvalidRecord`] (nothing written) for a frame of another length, a
    /// first record that is not a reset, a step after an episode's end without a reset,
    /// an action outside the game's action set, a reset record with a reward or an
    /// episode end, or a reward that is not finite; [`DatasetError::Io`] when writing
    /// fails.
    pub fn push(
        &mut self,
        record: &Record,
        ram: &[u8; RAM_SIZE],
        frame: &[u8],
    ) -> Result<(), DatasetError> {
        let index = self.header.records;
        let invalid = |what: String| DatasetError::InvalidRecord { index, what };
        if frame.len() != FRAME_LEN {
            return Err(invalid(format!(
                "a frame of {} bytes, not {FRAME_LEN}",
                frame.len()
            )));
        }
        if let Some(what) = record.rule_broken(self.last.as_ref(), self.header.actions as usize) {
            return Err(invalid(what));
        }
        let action = record.action.unwrap_or(0) as u8;
        self.write(&[record.flags(), action])?;
        self.write(&record.reward.to_le_bytes())?;
        self.write(ram)?;
        self.write(frame)?;
        self.header.records += 1;
        self.last = Some(*record);
        Ok(())
    }

    /// Writes the record count into the header and flushes the file to disk.
    ///
    /// # Errors
    /// [`DatasetError::Io`] when writing fails.
    pub fn finish(self) -> Result<DatasetHeader, DatasetError> {
        let Self {
            file, path, header, ..
        } = self;
        let io = |source| DatasetError::Io {
            operation: "writing",
            path: path.clone(),
            source,
        };
        let mut file = file.into_inner().map_err(|e| io(e.into_error()))?;
        let count_at = (header.byte_len() - 8) as u64;
        file.seek(SeekFrom::Start(count_at)).map_err(io)?;
        file.write_all(&header.records.to_le_bytes()).map_err(io)?;
        file.sync_all().map_err(io)?;
        Ok(header)
    }
}

/// Chooses the action of each agent step from the observation ([`AtariEnv`]'s flat
/// `[4, 84, 84]` stack in `0..=255`). Closures `FnMut(&[f32]) -> usize` are policies.
pub trait Policy {
    /// The action (an index into the game's action set) for `observation`.
    fn act(&mut self, observation: &[f32]) -> usize;
}

impl<F: FnMut(&[f32]) -> usize> Policy for F {
    fn act(&mut self, observation: &[f32]) -> usize {
        self(observation)
    }
}

/// Uniformly random actions from a seeded generator: `numpy.random.default_rng(seed)`'s
/// `integers(actions)`, draw for draw ([`NumpyRng`]).
#[derive(Debug, Clone)]
pub struct RandomPolicy {
    rng: NumpyRng,
    actions: u64,
}

impl RandomPolicy {
    /// Actions in `0..actions`, drawn from a generator seeded with `seed`.
    ///
    /// # Errors
    /// [`AtariError::InvalidOptions`] for `actions` 0 or above 2^32.
    pub fn new(actions: usize, seed: u64) -> Result<Self, AtariError> {
        if actions == 0 || actions as u64 > 1 << 32 {
            return Err(AtariError::InvalidOptions(format!(
                "a random policy needs 1..=2^32 actions, got {actions}"
            )));
        }
        Ok(Self {
            rng: NumpyRng::from_seed(seed),
            actions: actions as u64,
        })
    }
}

impl Policy for RandomPolicy {
    fn act(&mut self, _observation: &[f32]) -> usize {
        // `integers` is `Some` for the action counts `new` accepts.
        self.rng.integers(self.actions).unwrap_or(0) as usize
    }
}

/// Plays `env` for `steps` agent steps with `policy` and writes every observation's
/// record to a new dataset file at `path` (module docs).
///
/// The first episode starts with `reset(Some(seed))`, later ones with `reset(None)` (the
/// seeded stream continues, as Gymnasium's); an episode that ends on the last step is not
/// followed by a reset record. The environment's options (frame skip, frame limit,
/// training wrappers) are the caller's. Recording allocates nothing per step.
///
/// # Errors
/// [`DatasetError::InvalidRecord`] for an action outside the action set (the file is
/// left unfinished), [`DatasetError::Env`] when the environment fails,
/// [`DatasetError::Io`] when writing fails.
pub fn record(
    env: &mut AtariEnv,
    policy: &mut impl Policy,
    steps: usize,
    seed: u64,
    path: impl AsRef<Path>,
) -> Result<DatasetHeader, DatasetError> {
    let mut writer = DatasetWriter::create(path, env.game().id)?;
    env.reset(Some(seed))?;
    writer.push(&Record::reset(), &env.ram(), env.latest_frame())?;
    let actions = env.action_set().len();
    for t in 0..steps {
        let action = policy.act(env.observation());
        if action >= actions {
            return Err(DatasetError::InvalidRecord {
                index: writer.header().records,
                what: format!("the policy chose action {action} of a game with {actions}"),
            });
        }
        let step = env.step(Action::Discrete(action))?;
        let record = Record::step(action, step.reward, step.terminated, step.truncated);
        writer.push(&record, &env.ram(), env.latest_frame())?;
        if record.done() && t + 1 < steps {
            env.reset(None)?;
            writer.push(&Record::reset(), &env.ram(), env.latest_frame())?;
        }
    }
    writer.finish()
}

/// A dataset file in memory (see the module docs).
#[derive(Debug, Clone)]
pub struct FrameDataset {
    header: DatasetHeader,
    records: Vec<Record>,
    ram: Vec<[u8; RAM_SIZE]>,
    /// The newest frames, record after record: `[records, 84, 84]`.
    frames: Vec<u8>,
}

impl FrameDataset {
    /// Reads the header of the file at `path`, checking only that it is one.
    ///
    /// # Errors
    /// [`DatasetError::Io`], [`DatasetError::BadMagic`], [`DatasetError::Version`],
    /// [`DatasetError::Shape`] (an invalid game id) or [`DatasetError::Truncated`] (the
    /// file ends within the header).
    pub fn read_header(path: impl AsRef<Path>) -> Result<DatasetHeader, DatasetError> {
        let path = path.as_ref();
        let mut reader = Self::open(path)?;
        Self::header_of(&mut reader, path).map(|(header, _)| header)
    }

    /// Loads the recording of the game `id` at `path`, checking the whole file.
    ///
    /// # Errors
    /// Those of [`FrameDataset::read_header`]; [`DatasetError::WrongGame`] when the file
    /// records another game; [`DatasetError::Shape`] when its frame size, frames per
    /// observation, RAM size or action count are not this crate's;
    /// [`DatasetError::Truncated`] or [`DatasetError::TrailingData`] when the file is
    /// shorter or longer than its records; [`DatasetError::InvalidRecord`] for a record
    /// that breaks the format's rules ([`DatasetWriter::push`]).
    pub fn read(path: impl AsRef<Path>, id: &str) -> Result<Self, DatasetError> {
        let path = path.as_ref();
        let mut reader = Self::open(path)?;
        let (header, file_len) = Self::header_of(&mut reader, path)?;
        if header.id != id {
            return Err(DatasetError::WrongGame {
                path: path.to_path_buf(),
                expected: id.to_string(),
                found: header.id,
            });
        }
        if games::game(&header.id).is_none() {
            return Err(DatasetError::Shape {
                path: path.to_path_buf(),
                what: format!("{} is not a game of this crate", header.id),
            });
        }
        if let Some(what) = header.shape_mismatch() {
            return Err(DatasetError::Shape {
                path: path.to_path_buf(),
                what,
            });
        }
        let expected = (header.records)
            .checked_mul(RECORD_LEN as u64)
            .and_then(|b| b.checked_add(header.byte_len() as u64))
            .unwrap_or(u64::MAX);
        if file_len < expected {
            return Err(DatasetError::Truncated {
                path: path.to_path_buf(),
                what: format!("{} records", header.records),
                expected,
                found: file_len,
            });
        }
        if file_len > expected {
            return Err(DatasetError::TrailingData {
                path: path.to_path_buf(),
                records: header.records,
                expected,
                found: file_len,
            });
        }
        let n = header.records as usize;
        let mut records = Vec::with_capacity(n);
        let mut ram = Vec::with_capacity(n);
        let mut frames = vec![0u8; n * FRAME_LEN];
        let mut buf = [0u8; 2 + 8 + RAM_SIZE];
        let actions = header.actions as usize;
        for (index, frame) in frames.chunks_exact_mut(FRAME_LEN).enumerate() {
            reader
                .read_exact(&mut buf)
                .and_then(|()| reader.read_exact(frame))
                .map_err(|source| DatasetError::Io {
                    operation: "reading",
                    path: path.to_path_buf(),
                    source,
                })?;
            let (flags, action) = (buf[0], buf[1]);
            let invalid = |what: String| DatasetError::InvalidRecord {
                index: index as u64,
                what: format!("{what} (in {})", path.display()),
            };
            if flags & !(FLAG_RESET | FLAG_TERMINATED | FLAG_TRUNCATED) != 0 {
                return Err(invalid(format!("unknown flags {flags:#04x}")));
            }
            let mut reward = [0u8; 8];
            reward.copy_from_slice(&buf[2..10]);
            let reset = flags & FLAG_RESET != 0;
            if reset && action != 0 {
                return Err(invalid(format!("a reset record with action {action}")));
            }
            let record = Record {
                action: (!reset).then_some(usize::from(action)),
                reward: f64::from_le_bytes(reward),
                terminated: flags & FLAG_TERMINATED != 0,
                truncated: flags & FLAG_TRUNCATED != 0,
            };
            if let Some(what) = record.rule_broken(records.last(), actions) {
                return Err(invalid(what));
            }
            let mut bytes = [0u8; RAM_SIZE];
            bytes.copy_from_slice(&buf[10..]);
            ram.push(bytes);
            records.push(record);
        }
        Ok(Self {
            header,
            records,
            ram,
            frames,
        })
    }

    fn open(path: &Path) -> Result<BufReader<File>, DatasetError> {
        File::open(path)
            .map(|f| BufReader::with_capacity(1 << 20, f))
            .map_err(|source| DatasetError::Io {
                operation: "reading",
                path: path.to_path_buf(),
                source,
            })
    }

    /// The header and the file's length; leaves `reader` at the first record.
    fn header_of(
        reader: &mut BufReader<File>,
        path: &Path,
    ) -> Result<(DatasetHeader, u64), DatasetError> {
        let io = |source| DatasetError::Io {
            operation: "reading",
            path: path.to_path_buf(),
            source,
        };
        let file_len = reader.get_ref().metadata().map_err(io)?.len();
        let longest = 8 + 4 + 2 + MAX_ID_LEN + 5 * 4 + 8;
        let mut bytes = Vec::with_capacity(longest);
        reader
            .by_ref()
            .take(longest as u64)
            .read_to_end(&mut bytes)
            .map_err(io)?;
        let header = DatasetHeader::parse(&bytes, file_len, path)?;
        reader
            .seek(SeekFrom::Start(header.byte_len() as u64))
            .map_err(io)?;
        Ok((header, file_len))
    }

    /// The file's header.
    pub fn header(&self) -> &DatasetHeader {
        &self.header
    }

    /// Number of records.
    pub fn len(&self) -> usize {
        self.records.len()
    }

    /// Whether there are no records.
    pub fn is_empty(&self) -> bool {
        self.records.is_empty()
    }

    /// The records' steps, in file order.
    pub fn records(&self) -> &[Record] {
        &self.records
    }

    /// The RAM after record `i`.
    ///
    /// # Panics
    /// If `i >= len()`.
    pub fn ram(&self, i: usize) -> &[u8; RAM_SIZE] {
        &self.ram[i]
    }

    /// The newest 84x84 frame of record `i` (row-major, `0..=255`).
    ///
    /// # Panics
    /// If `i >= len()`.
    pub fn frame(&self, i: usize) -> &[u8] {
        &self.frames[i * FRAME_LEN..(i + 1) * FRAME_LEN]
    }

    /// Every record's newest frame, record after record: `[len, 84, 84]`.
    pub fn frames(&self) -> &[u8] {
        &self.frames
    }

    /// The index of the reset record that starts record `i`'s episode, looked up at most
    /// `STACK - 1` records back (as far as a stack reaches).
    fn reach(&self, i: usize) -> usize {
        let mut start = i;
        while start > 0 && i - start < STACK - 1 && self.records[start].action.is_some() {
            start -= 1;
        }
        start
    }

    /// Writes the observation of record `i` into `out` (`[4, 84, 84]`, oldest frame first,
    /// as [`AtariEnv`]'s observation: the episode's frames up to `i`, the reset frame
    /// repeated in the slots before it), converting each pixel with `T::from`.
    ///
    /// # Errors
    /// [`DatasetError::InvalidRecord`] when `i` is not a record or `out` is not
    /// [`OBS_LEN`](crate::OBS_LEN) long.
    pub fn stack_into<T: From<u8>>(&self, i: usize, out: &mut [T]) -> Result<(), DatasetError> {
        if i >= self.len() || out.len() != STACK * FRAME_LEN {
            return Err(DatasetError::InvalidRecord {
                index: i as u64,
                what: format!(
                    "a stack of record {i} of {} into {} values ({} needed)",
                    self.len(),
                    out.len(),
                    STACK * FRAME_LEN
                ),
            });
        }
        let start = self.reach(i);
        for (slot, dst) in out.chunks_exact_mut(FRAME_LEN).enumerate() {
            let j = (i + slot + 1).saturating_sub(STACK).max(start);
            for (d, &p) in dst.iter_mut().zip(self.frame(j)) {
                *d = T::from(p);
            }
        }
        Ok(())
    }

    /// The step records: each `i` is the transition from the observation of record
    /// `i - 1`, by [`Record::action`] of `i`, to the observation of record `i`.
    pub fn transitions(&self) -> impl Iterator<Item = usize> + '_ {
        self.records
            .iter()
            .enumerate()
            .filter(|(_, r)| r.action.is_some())
            .map(|(i, _)| i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_round_trips_and_its_count_is_its_last_eight_bytes() {
        let header = DatasetHeader::new("FreewayNoFrameskip-v4", 7).unwrap();
        let bytes = header.to_bytes();
        assert_eq!(bytes.len(), header.byte_len());
        assert_eq!(&bytes[..8], b"XLVINFRM");
        assert_eq!(bytes[bytes.len() - 8..], 7u64.to_le_bytes());
        let back = DatasetHeader::parse(&bytes, bytes.len() as u64, Path::new("x")).unwrap();
        assert_eq!(back, header);
        assert_eq!((back.actions, back.frame_height, back.stack), (3, 84, 4));
    }

    #[test]
    fn records_break_the_rules_in_the_order_a_reader_needs() {
        let reset = Record::reset();
        let step = Record::step(1, 1.0, false, false);
        let end = Record::step(0, 0.0, false, true);
        assert_eq!(reset.rule_broken(None, 3), None);
        assert_eq!(step.rule_broken(Some(&reset), 3), None);
        assert!(step.rule_broken(None, 3).unwrap().contains("first record"));
        assert!(
            step.rule_broken(Some(&end), 3)
                .unwrap()
                .contains("without a reset")
        );
        assert!(
            Record::step(3, 0.0, false, false)
                .rule_broken(Some(&reset), 3)
                .unwrap()
                .contains("action 3")
        );
        let odd_reset = Record {
            reward: 1.0,
            ..Record::reset()
        };
        assert!(odd_reset.rule_broken(Some(&step), 3).is_some());
    }
}
