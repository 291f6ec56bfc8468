//! Maze datasets: mazes per difficulty level with disjoint train and held-out test
//! splits, saved to and loaded from JSON.
//!
//! # File format
//! ```json
//! {"size": 8, "moves": 8,
//!  "mazes": [{"walls": [[0, 1, ...], ...], "start": [row, col], "goal": [row, col],
//!             "difficulty": 3, "split": "train"}, ...],
//!  "config": {...}}
//! ```
//! `walls` is `size` rows of `size` 0/1 values (1 = wall), `moves` is 4 or 8 and
//! `difficulty` the BFS shortest-path length from start to goal. `config` (optional)
//! records how the file was generated. Loading checks everything, including that the
//! recorded difficulties are the BFS distances and that no maze is in both splits.
//!
//! # Disjoint splits
//! Generation keeps a set of keys of the mazes accepted so far and drops any repeat, so
//! no maze (walls + start + goal) occurs twice; with `distinct_layouts` (the default) the
//! key is the wall layout alone, so a test maze's layout never occurs in training either.
//!
//! # From command-line options
//! [`DatasetOptions`] is the flat set of knobs `cargo xtask mazes` exposes (the generator
//! chosen by [`GeneratorKind`], its parameters, the sampling, the split); it builds the
//! [`DatasetConfig`], with every default taken from [`DatasetConfig::new`] and
//! [`Generator::vin_default`]. [`default_dataset_path`], [`rendered_maze_path`] and
//! [`histogram_svg_path`] name the files the command writes, and [`DatasetSummary`] is
//! the JSON object it prints.

use crate::error::{MazeError, Result};
use crate::generate::{Generator, GeneratorKind, MazeGenerator};
use crate::grid::{Cell, Grid, Moves};
use crate::maze::Maze;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};

/// Which split a maze belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    /// Mazes the agent trains on.
    Train,
    /// Held-out mazes for evaluation.
    Test,
}

impl Split {
    /// `"train"` or `"test"`.
    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::Test => "test",
        }
    }
}

/// How start/goal pairs are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Sampling {
    /// `per_level` mazes of every difficulty in `min_difficulty..=max_difficulty` (the
    /// continual-maze dataset).
    PerLevel {
        /// Lowest difficulty, at least 1.
        min_difficulty: u32,
        /// Highest difficulty.
        max_difficulty: u32,
        /// Mazes per level, train and test together.
        per_level: usize,
    },
    /// `count` mazes with the goal uniform over the cells reachable from the start (the
    /// natural difficulty distribution of the generator).
    Natural {
        /// Number of mazes.
        count: usize,
    },
}

/// Everything that determines a generated dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DatasetConfig {
    /// Maze side length (the paper: 8 and 16).
    pub size: usize,
    /// Move set for difficulties (default 8-connected).
    pub moves: Moves,
    /// Layout generator (default GPPN style).
    pub generator: Generator,
    /// How start/goal pairs and difficulties are drawn.
    pub sampling: Sampling,
    /// Fraction of each level (or of all mazes, for natural sampling) held out as test,
    /// rounded to the nearest maze.
    pub test_fraction: f64,
    /// No wall layout occurs twice in the dataset (default true).
    pub distinct_layouts: bool,
    /// Seed of the generator.
    pub seed: u64,
    /// Attempt budget per wanted maze before generation gives up with
    /// [`MazeError::CannotFill`].
    pub attempts_per_maze: usize,
}

impl DatasetConfig {
    /// Defaults for side `size`: GPPN style, 8 moves, levels `1..=size` with 100 mazes
    /// each, 20 % test, distinct layouts, seed 0.
    pub fn new(size: usize) -> Self {
        DatasetConfig {
            size,
            moves: Moves::Eight,
            generator: Generator::default(),
            sampling: Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: size as u32,
                per_level: 100,
            },
            test_fraction: 0.2,
            distinct_layouts: true,
            seed: 0,
            attempts_per_maze: 200,
        }
    }

    fn validate(&self) -> Result<()> {
        self.generator.validate(self.size)?;
        if !(0.0..=1.0).contains(&self.test_fraction) {
            return Err(MazeError::InvalidConfig(format!(
                "test_fraction must be in [0, 1], got {}",
                self.test_fraction
            )));
        }
        if let Sampling::PerLevel {
            min_difficulty: lo,
            max_difficulty: hi,
            ..
        } = self.sampling
            && (lo == 0 || lo > hi)
        {
            return Err(MazeError::InvalidConfig(format!(
                "difficulty range must satisfy 1 <= min <= max, got {lo}..={hi}"
            )));
        }
        let (name, wanted) = match self.sampling {
            Sampling::PerLevel { per_level, .. } => ("per_level", per_level),
            Sampling::Natural { count } => ("count", count),
        };
        for (name, value) in [
            (name, wanted),
            ("attempts_per_maze", self.attempts_per_maze),
        ] {
            if value == 0 {
                return Err(MazeError::InvalidConfig(format!(
                    "{name} = 0 must be at least 1"
                )));
            }
        }
        Ok(())
    }
}

/// The options of a generated dataset as a command line gives them: flat, with the
/// generator's parameters side by side and `None` for "the default for this size".
#[derive(Debug, Clone, PartialEq)]
pub struct DatasetOptions {
    /// Maze side length.
    pub size: usize,
    /// Mazes per difficulty level, train and test together (with `natural`: in all).
    pub count: usize,
    /// Seed of the generator.
    pub seed: u64,
    /// Layout generator.
    pub generator: GeneratorKind,
    /// GPPN: lower end of the per-maze decimation probability.
    pub decimation_min: f64,
    /// GPPN: upper end of the per-maze decimation probability.
    pub decimation_max: f64,
    /// VIN: largest number of rectangles (`None`: the default, `size`).
    pub max_obstacles: Option<usize>,
    /// VIN: largest rectangle side (`None`: the default, `ceil(size / 4)`).
    pub max_obstacle_size: Option<usize>,
    /// Move set.
    pub moves: Moves,
    /// Lowest difficulty level.
    pub min_difficulty: u32,
    /// Highest difficulty level (`None`: `size`).
    pub max_difficulty: Option<u32>,
    /// Goals uniform among reachable cells ([`Sampling::Natural`]) instead of per level.
    pub natural: bool,
    /// Fraction of each level held out as test.
    pub test_fraction: f64,
    /// No wall layout occurs twice.
    pub distinct_layouts: bool,
}

impl DatasetOptions {
    /// The options whose [`DatasetOptions::config`] is [`DatasetConfig::new`]`(size)`.
    pub fn new(size: usize) -> Self {
        DatasetOptions {
            size,
            count: 100,
            seed: 0,
            generator: GeneratorKind::Gppn,
            decimation_min: 0.0,
            decimation_max: 1.0,
            max_obstacles: None,
            max_obstacle_size: None,
            moves: Moves::Eight,
            min_difficulty: 1,
            max_difficulty: None,
            natural: false,
            test_fraction: 0.2,
            distinct_layouts: true,
        }
    }

    /// The chosen generator with its parameters.
    pub fn generator(&self) -> Generator {
        match self.generator {
            GeneratorKind::Gppn => Generator::gppn(self.decimation_min, self.decimation_max),
            GeneratorKind::Vin => {
                Generator::vin(self.size, self.max_obstacles, self.max_obstacle_size)
            }
        }
    }

    /// The dataset configuration (the attempt budget is [`DatasetConfig::new`]'s);
    /// [`Dataset::generate`] checks it.
    pub fn config(&self) -> DatasetConfig {
        let sampling = if self.natural {
            Sampling::Natural { count: self.count }
        } else {
            Sampling::PerLevel {
                min_difficulty: self.min_difficulty,
                max_difficulty: self.max_difficulty.unwrap_or(self.size as u32),
                per_level: self.count,
            }
        };
        DatasetConfig {
            size: self.size,
            moves: self.moves,
            generator: self.generator(),
            sampling,
            test_fraction: self.test_fraction,
            distinct_layouts: self.distinct_layouts,
            seed: self.seed,
            ..DatasetConfig::new(self.size)
        }
    }
}

/// Where `cargo xtask mazes` writes a generated dataset by default:
/// `runs/mazes/mazes_<N>x<N>_seed<S>.json` (relative to the working directory).
pub fn default_dataset_path(size: usize, seed: u64) -> PathBuf {
    PathBuf::from(format!("runs/mazes/mazes_{size}x{size}_seed{seed}.json"))
}

/// The PNG of maze `index` beside a dataset file: `<stem>_maze<index>.png`.
pub fn rendered_maze_path(dataset: &Path, index: usize) -> PathBuf {
    with_suffix(dataset, &format!("_maze{index}.png"))
}

/// The SVG of the difficulty histogram beside a dataset file: `<stem>_histogram.svg`.
pub fn histogram_svg_path(dataset: &Path) -> PathBuf {
    with_suffix(dataset, "_histogram.svg")
}

/// `path` with its extension replaced by `suffix` (appended to the file stem).
fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!("{stem}{suffix}"))
}

/// What `cargo xtask mazes --json` prints: the dataset's counts and histogram, the files
/// written and the maze rendered.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DatasetSummary {
    /// Maze side length.
    pub size: usize,
    /// Number of moves (4 or 8).
    pub moves: usize,
    /// Generator name, when the dataset records its configuration.
    pub generator: Option<String>,
    /// Generator seed, when the dataset records its configuration.
    pub seed: Option<u64>,
    /// Number of mazes.
    pub mazes: usize,
    /// Train mazes.
    pub train: usize,
    /// Test mazes.
    pub test: usize,
    /// Mazes per difficulty and split.
    pub histogram: Vec<LevelCount>,
    /// The dataset file.
    pub out: PathBuf,
    /// The PNG of the rendered maze.
    pub png: PathBuf,
    /// The SVG of the histogram.
    pub histogram_svg: PathBuf,
    /// Index of the rendered maze.
    pub rendered: usize,
    /// Its difficulty.
    pub rendered_difficulty: u32,
    /// Seconds the command took.
    pub seconds: f64,
}

impl DatasetSummary {
    /// The summary of `dataset` (in file `out`) whose maze `rendered` was drawn to `png`,
    /// with its histogram in `histogram_svg`; `None` if `rendered` is out of range.
    pub fn new(
        dataset: &Dataset,
        out: PathBuf,
        png: PathBuf,
        histogram_svg: PathBuf,
        rendered: usize,
        seconds: f64,
    ) -> Option<Self> {
        let entry = dataset.entries().get(rendered)?;
        Some(DatasetSummary {
            size: dataset.size(),
            moves: dataset.moves().n_actions(),
            generator: dataset.config().map(|c| c.generator.name().to_string()),
            seed: dataset.config().map(|c| c.seed),
            mazes: dataset.len(),
            train: dataset.count(Split::Train),
            test: dataset.count(Split::Test),
            histogram: dataset.histogram(),
            out,
            png,
            histogram_svg,
            rendered,
            rendered_difficulty: entry.maze.difficulty(),
            seconds,
        })
    }
}

/// One maze of a dataset with its split.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The maze.
    pub maze: Maze,
    /// Its split.
    pub split: Split,
}

/// Number of mazes of one difficulty per split.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct LevelCount {
    /// The difficulty.
    pub difficulty: u32,
    /// Train mazes of that difficulty.
    pub train: usize,
    /// Test mazes of that difficulty.
    pub test: usize,
}

/// A set of mazes of one size and move set, each in a split, indexed by
/// (split, difficulty).
#[derive(Debug, Clone)]
pub struct Dataset {
    size: usize,
    moves: Moves,
    entries: Vec<Entry>,
    config: Option<DatasetConfig>,
    index: BTreeMap<(Split, u32), Vec<usize>>,
}

#[derive(Serialize, Deserialize)]
struct MazeRecord {
    walls: Vec<Vec<u8>>,
    start: Cell,
    goal: Cell,
    difficulty: u32,
    split: Split,
}

#[derive(Serialize, Deserialize)]
struct DatasetFile {
    size: usize,
    moves: Moves,
    mazes: Vec<MazeRecord>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    config: Option<DatasetConfig>,
}

fn maze_key(maze: &Maze, distinct_layouts: bool) -> Vec<u64> {
    let mut key = maze.grid().layout_key();
    if !distinct_layouts {
        let s = maze.size();
        key.push(maze.start().index(s) as u64);
        key.push(maze.goal().index(s) as u64);
    }
    key
}

impl Dataset {
    /// Generates a dataset (see [`DatasetConfig`]); deterministic from `config.seed`.
    pub fn generate(config: &DatasetConfig) -> Result<Self> {
        Self::generate_with_progress(config, &mut |_, _| {})
    }

    /// As [`Dataset::generate`], calling `progress(done, total)` after every accepted maze.
    pub fn generate_with_progress(
        config: &DatasetConfig,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Self> {
        config.validate()?;
        let mut generator =
            MazeGenerator::new(config.size, config.generator, config.moves, config.seed)?;
        let mut seen: HashSet<Vec<u64>> = HashSet::new();
        let mut entries = Vec::new();
        match config.sampling {
            Sampling::Natural { count } => {
                let budget = count.saturating_mul(config.attempts_per_maze).max(1);
                let mut attempts = 0;
                let mut mazes = Vec::with_capacity(count);
                while mazes.len() < count {
                    attempts += 1;
                    if attempts > budget {
                        return Err(MazeError::CannotFill {
                            difficulty: 0,
                            found: mazes.len(),
                            wanted: count,
                            attempts: budget,
                            size: config.size,
                        });
                    }
                    let maze = generator.random_maze()?;
                    if seen.insert(maze_key(&maze, config.distinct_layouts)) {
                        mazes.push(maze);
                        progress(mazes.len(), count);
                    }
                }
                let n_test = (count as f64 * config.test_fraction).round() as usize;
                let n_train = count - n_test;
                entries.extend(mazes.into_iter().enumerate().map(|(i, maze)| Entry {
                    maze,
                    split: if i < n_train {
                        Split::Train
                    } else {
                        Split::Test
                    },
                }));
            }
            Sampling::PerLevel {
                min_difficulty,
                max_difficulty,
                per_level,
            } => {
                let n_levels = (max_difficulty - min_difficulty + 1) as usize;
                let total = n_levels * per_level;
                let budget = total.saturating_mul(config.attempts_per_maze).max(1);
                let mut buckets: Vec<Vec<Maze>> = vec![Vec::new(); n_levels];
                let mut done = 0;
                let mut attempts = 0;
                while done < total {
                    attempts += 1;
                    if attempts > budget {
                        let (i, b) = buckets
                            .iter()
                            .enumerate()
                            .find(|(_, b)| b.len() < per_level)
                            .expect("a level is unfilled");
                        return Err(MazeError::CannotFill {
                            difficulty: min_difficulty + i as u32,
                            found: b.len(),
                            wanted: per_level,
                            attempts: budget,
                            size: config.size,
                        });
                    }
                    let found = generator.maze_with_any_difficulty(|d| {
                        d >= min_difficulty
                            && d <= max_difficulty
                            && buckets[(d - min_difficulty) as usize].len() < per_level
                    })?;
                    let Some(maze) = found else { continue };
                    if seen.insert(maze_key(&maze, config.distinct_layouts)) {
                        buckets[(maze.difficulty() - min_difficulty) as usize].push(maze);
                        done += 1;
                        progress(done, total);
                    }
                }
                let n_test = (per_level as f64 * config.test_fraction).round() as usize;
                let n_train = per_level - n_test;
                for bucket in buckets {
                    entries.extend(bucket.into_iter().enumerate().map(|(i, maze)| Entry {
                        maze,
                        split: if i < n_train {
                            Split::Train
                        } else {
                            Split::Test
                        },
                    }));
                }
            }
        }
        let mut ds = Self::from_entries(config.size, config.moves, entries)?;
        ds.config = Some(config.clone());
        Ok(ds)
    }

    /// A dataset from entries; checks sizes and that no maze is in both splits.
    pub fn from_entries(size: usize, moves: Moves, entries: Vec<Entry>) -> Result<Self> {
        let mut index: BTreeMap<(Split, u32), Vec<usize>> = BTreeMap::new();
        let mut train_keys = HashSet::new();
        for (i, e) in entries.iter().enumerate() {
            if e.maze.size() != size {
                return Err(MazeError::InvalidDataset(format!(
                    "maze {i} has size {}, the dataset {size}",
                    e.maze.size()
                )));
            }
            if e.maze.moves() != moves {
                return Err(MazeError::InvalidDataset(format!(
                    "maze {i} has {} moves, the dataset {}",
                    e.maze.moves().n_actions(),
                    moves.n_actions()
                )));
            }
            if e.split == Split::Train {
                train_keys.insert(maze_key(&e.maze, false));
            }
            index
                .entry((e.split, e.maze.difficulty()))
                .or_default()
                .push(i);
        }
        for (i, e) in entries.iter().enumerate() {
            if e.split == Split::Test && train_keys.contains(&maze_key(&e.maze, false)) {
                return Err(MazeError::InvalidDataset(format!(
                    "maze {i} (test) also occurs in the train split"
                )));
            }
        }
        Ok(Dataset {
            size,
            moves,
            entries,
            config: None,
            index,
        })
    }

    /// Maze side length.
    pub fn size(&self) -> usize {
        self.size
    }

    /// The move set of the difficulties.
    pub fn moves(&self) -> Moves {
        self.moves
    }

    /// How the dataset was generated, if known.
    pub fn config(&self) -> Option<&DatasetConfig> {
        self.config.as_ref()
    }

    /// All entries.
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// Number of mazes.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether there are no mazes.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Indices into [`Dataset::entries`] of the mazes of one split and difficulty (empty
    /// if none).
    pub fn indices(&self, split: Split, difficulty: u32) -> &[usize] {
        self.index
            .get(&(split, difficulty))
            .map_or(&[], |v| v.as_slice())
    }

    /// The difficulties present in `split`, ascending.
    pub fn levels(&self, split: Split) -> Vec<u32> {
        self.index
            .keys()
            .filter(|(s, _)| *s == split)
            .map(|(_, d)| *d)
            .collect()
    }

    /// The maze to show by default: the first test maze of the highest test difficulty
    /// (index 0 when there is no test maze).
    pub fn default_render_index(&self) -> usize {
        self.levels(Split::Test)
            .last()
            .and_then(|&d| self.indices(Split::Test, d).first().copied())
            .unwrap_or(0)
    }

    /// Number of mazes of one split.
    pub fn count(&self, split: Split) -> usize {
        self.entries.iter().filter(|e| e.split == split).count()
    }

    /// Mazes per difficulty and split, ascending in difficulty.
    pub fn histogram(&self) -> Vec<LevelCount> {
        let mut h: BTreeMap<u32, LevelCount> = BTreeMap::new();
        for e in &self.entries {
            let d = e.maze.difficulty();
            let c = h.entry(d).or_insert(LevelCount {
                difficulty: d,
                train: 0,
                test: 0,
            });
            match e.split {
                Split::Train => c.train += 1,
                Split::Test => c.test += 1,
            }
        }
        h.into_values().collect()
    }

    /// The dataset as JSON (the format of the module docs).
    pub fn to_json(&self) -> Result<String> {
        let file = DatasetFile {
            size: self.size,
            moves: self.moves,
            mazes: self
                .entries
                .iter()
                .map(|e| MazeRecord {
                    walls: e.maze.wall_rows(),
                    start: e.maze.start(),
                    goal: e.maze.goal(),
                    difficulty: e.maze.difficulty(),
                    split: e.split,
                })
                .collect(),
            config: self.config.clone(),
        };
        serde_json::to_string(&file).map_err(|source| MazeError::Json {
            what: "dataset".into(),
            source,
        })
    }

    /// Parses and checks a dataset from JSON.
    pub fn from_json(json: &str) -> Result<Self> {
        let file: DatasetFile = serde_json::from_str(json).map_err(|source| MazeError::Json {
            what: "dataset".into(),
            source,
        })?;
        let size = file.size;
        if size == 0 {
            return Err(MazeError::InvalidDataset("size must be at least 1".into()));
        }
        let mut entries = Vec::with_capacity(file.mazes.len());
        for (i, rec) in file.mazes.into_iter().enumerate() {
            if rec.walls.len() != size || rec.walls.iter().any(|r| r.len() != size) {
                return Err(MazeError::InvalidDataset(format!(
                    "maze {i}: walls must be {size} rows of {size} values"
                )));
            }
            if rec.walls.iter().flatten().any(|&w| w > 1) {
                return Err(MazeError::InvalidDataset(format!(
                    "maze {i}: walls must be 0 (free) or 1 (wall)"
                )));
            }
            let walls = rec.walls.iter().flatten().map(|&w| w == 1).collect();
            let grid = Grid::from_walls(size, walls).expect("shape checked above");
            let maze = Maze::new(grid, rec.start, rec.goal, file.moves)
                .map_err(|e| MazeError::InvalidDataset(format!("maze {i}: {e}")))?;
            if maze.difficulty() != rec.difficulty {
                return Err(MazeError::InvalidDataset(format!(
                    "maze {i}: recorded difficulty {} but the shortest path has length {}",
                    rec.difficulty,
                    maze.difficulty()
                )));
            }
            entries.push(Entry {
                maze,
                split: rec.split,
            });
        }
        let mut ds = Self::from_entries(size, file.moves, entries)?;
        ds.config = file.config;
        Ok(ds)
    }

    /// Writes the dataset as JSON to `path` (creating parent folders).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let json = self.to_json()?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|source| MazeError::Io {
                action: "creating folder",
                path: dir.to_path_buf(),
                source,
            })?;
        }
        std::fs::write(path, json).map_err(|source| MazeError::Io {
            action: "writing",
            path: path.to_path_buf(),
            source,
        })
    }

    /// Reads and checks a dataset from a JSON file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let json = std::fs::read_to_string(path).map_err(|source| MazeError::Io {
            action: "reading",
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json(&json).map_err(|e| match e {
            MazeError::Json { source, .. } => MazeError::Json {
                what: path.display().to_string(),
                source,
            },
            MazeError::InvalidDataset(m) => {
                MazeError::InvalidDataset(format!("{}: {m}", path.display()))
            }
            other => other,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small(seed: u64) -> DatasetConfig {
        DatasetConfig {
            sampling: Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: 5,
                per_level: 10,
            },
            seed,
            ..DatasetConfig::new(8)
        }
    }

    #[test]
    fn per_level_dataset_has_the_wanted_counts_and_split_sizes() {
        let ds = Dataset::generate(&small(1)).unwrap();
        let h = ds.histogram();
        assert_eq!(h.len(), 5);
        for (d, c) in (1..=5).zip(&h) {
            assert_eq!(
                *c,
                LevelCount {
                    difficulty: d,
                    train: 8,
                    test: 2
                }
            );
            assert_eq!(ds.indices(Split::Train, d).len(), 8);
        }
        assert_eq!(ds.levels(Split::Test), vec![1, 2, 3, 4, 5]);
    }

    #[test]
    fn json_round_trip_keeps_every_maze() {
        let ds = Dataset::generate(&small(2)).unwrap();
        let back = Dataset::from_json(&ds.to_json().unwrap()).unwrap();
        assert_eq!(back.entries(), ds.entries());
        assert_eq!(back.config(), ds.config());
    }

    #[test]
    fn loading_rejects_a_wrong_difficulty_and_bad_walls() {
        let ds = Dataset::generate(&small(3)).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&ds.to_json().unwrap()).unwrap();
        let d = v["mazes"][0]["difficulty"].as_u64().unwrap();
        v["mazes"][0]["difficulty"] = (d + 1).into();
        let err = Dataset::from_json(&v.to_string()).unwrap_err();
        assert!(err.to_string().contains("recorded difficulty"), "{err}");
        v["mazes"][0]["difficulty"] = d.into();
        v["mazes"][0]["walls"][0][0] = 7.into();
        assert!(Dataset::from_json(&v.to_string()).is_err());
        v["mazes"][0]["walls"][0] = serde_json::json!([0, 1]);
        assert!(Dataset::from_json(&v.to_string()).is_err());
    }

    #[test]
    fn a_maze_in_both_splits_is_rejected() {
        let ds = Dataset::generate(&small(4)).unwrap();
        let m = ds.entries()[0].maze.clone();
        let entries = vec![
            Entry {
                maze: m.clone(),
                split: Split::Train,
            },
            Entry {
                maze: m,
                split: Split::Test,
            },
        ];
        assert!(Dataset::from_entries(8, Moves::Eight, entries).is_err());
    }

    #[test]
    fn impossible_level_fails_with_cannot_fill() {
        let cfg = DatasetConfig {
            sampling: Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: 30,
                per_level: 1,
            },
            attempts_per_maze: 3,
            ..DatasetConfig::new(4)
        };
        match Dataset::generate(&cfg) {
            Err(MazeError::CannotFill { .. }) => {}
            other => panic!("expected CannotFill, got {other:?}"),
        }
    }

    #[test]
    fn missing_file_is_a_clear_error() {
        let err = Dataset::load("/nonexistent/mazes.json").unwrap_err();
        assert!(err.to_string().contains("/nonexistent/mazes.json"), "{err}");
    }

    #[test]
    fn default_options_build_the_default_config() {
        for size in [8, 16] {
            assert_eq!(DatasetOptions::new(size).config(), DatasetConfig::new(size));
        }
    }

    #[test]
    fn vin_options_left_unset_take_the_generators_own_defaults() {
        let options = DatasetOptions {
            generator: GeneratorKind::Vin,
            ..DatasetOptions::new(16)
        };
        assert_eq!(options.config().generator, Generator::vin_default(16));
        let options = DatasetOptions {
            max_obstacle_size: Some(2),
            ..options
        };
        assert_eq!(options.generator(), Generator::vin(16, None, Some(2)));
    }

    #[test]
    fn natural_options_sample_count_mazes_in_all() {
        let options = DatasetOptions {
            natural: true,
            count: 7,
            max_difficulty: Some(3),
            ..DatasetOptions::new(8)
        };
        assert_eq!(options.config().sampling, Sampling::Natural { count: 7 });
        let options = DatasetOptions {
            natural: false,
            ..options
        };
        assert_eq!(
            options.config().sampling,
            Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: 3,
                per_level: 7
            }
        );
    }

    #[test]
    fn the_files_are_named_after_the_size_the_seed_and_the_dataset_file() {
        let out = default_dataset_path(16, 3);
        assert_eq!(out, Path::new("runs/mazes/mazes_16x16_seed3.json"));
        assert_eq!(
            rendered_maze_path(&out, 12),
            Path::new("runs/mazes/mazes_16x16_seed3_maze12.png")
        );
        assert_eq!(
            histogram_svg_path(Path::new("d.json")),
            Path::new("d_histogram.svg")
        );
    }

    #[test]
    fn the_default_rendered_maze_is_the_first_test_maze_of_the_hardest_test_level() {
        let ds = Dataset::generate(&small(1)).unwrap();
        let i = ds.default_render_index();
        let top = *ds.levels(Split::Test).last().unwrap();
        assert_eq!(i, ds.indices(Split::Test, top)[0]);
        let summary =
            DatasetSummary::new(&ds, "d.json".into(), "p.png".into(), "h.svg".into(), i, 0.5)
                .unwrap();
        assert_eq!(summary.rendered_difficulty, top);
        assert_eq!(
            (summary.mazes, summary.train + summary.test),
            (ds.len(), ds.len())
        );
        assert_eq!(summary.generator.as_deref(), Some("gppn"));
        assert!(
            DatasetSummary::new(&ds, "d".into(), "p".into(), "h".into(), ds.len(), 0.0).is_none()
        );
    }
}
