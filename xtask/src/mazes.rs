//! `cargo xtask mazes --size N --count C --seed S --out FILE [--json]`: generates a maze
//! dataset (C mazes per difficulty level, train and held-out test splits), writes it as
//! JSON, prints its difficulty histogram and renders one maze as ASCII and PNG, plus an
//! SVG bar chart of the histogram.
//!
//! The JSON (readable by any tool) is
//! `{"size": N, "moves": 8, "mazes": [{"walls": [[0|1; N]; N], "start": [row, col],
//! "goal": [row, col], "difficulty": d, "split": "train"|"test"}, ...], "config": {...}}`;
//! see `xlvin_maze::dataset` and `docs/maze.md`. `--input FILE` loads a dataset instead
//! of generating one (to inspect or render it). With `--json` the last stdout line is one
//! summary object: counts, the histogram and the files written.
//!
//! The options, their defaults, the file names and the summary are `xlvin_maze::dataset`'s
//! ([`DatasetOptions`], [`DatasetSummary`]); this command parses the arguments, shows
//! progress and prints.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use clap::builder::{PossibleValuesParser, TypedValueParser};
use indicatif::{ProgressBar, ProgressStyle};
use xlvin_maze::dataset::{default_dataset_path, histogram_svg_path, rendered_maze_path};
use xlvin_maze::render::{ascii, write_histogram_svg, write_png};
use xlvin_maze::{
    Dataset, DatasetOptions, DatasetSummary, GeneratorKind, Moves, Split, shortest_path,
};

/// Arguments of `mazes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Maze side length (the paper: 8 and 16).
    #[arg(long, default_value_t = 8)]
    pub size: usize,
    /// Mazes per difficulty level, train and test together (with `--natural`: in all).
    #[arg(long, default_value_t = 100)]
    pub count: usize,
    /// Seed of the generator.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output JSON file; default `runs/mazes/mazes_<N>x<N>_seed<S>.json`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Load this dataset instead of generating one (the generation flags are ignored).
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// Layout generator: `gppn` (backtracker + decimation) or `vin` (random rectangles).
    #[arg(
        long,
        default_value = "gppn",
        value_parser = PossibleValuesParser::new(GeneratorKind::NAMES)
            .try_map(|name| name.parse::<GeneratorKind>()),
    )]
    pub generator: GeneratorKind,
    /// GPPN: lower end of the per-maze decimation probability.
    #[arg(long, default_value_t = 0.0)]
    pub decimation_min: f64,
    /// GPPN: upper end of the per-maze decimation probability.
    #[arg(long, default_value_t = 1.0)]
    pub decimation_max: f64,
    /// VIN: largest number of rectangles (default N).
    #[arg(long)]
    pub max_obstacles: Option<usize>,
    /// VIN: largest rectangle side (default ceil(N / 4)).
    #[arg(long)]
    pub max_obstacle_size: Option<usize>,
    /// Move set: 8 (with diagonals) or 4.
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u8).range(4..=8))]
    pub moves: u8,
    /// Lowest difficulty level.
    #[arg(long, default_value_t = 1)]
    pub min_difficulty: u32,
    /// Highest difficulty level (default N).
    #[arg(long)]
    pub max_difficulty: Option<u32>,
    /// Draw goals uniformly among reachable cells instead of per level (the generator's
    /// natural difficulty distribution); `--count` is then the total.
    #[arg(long)]
    pub natural: bool,
    /// Fraction of each level held out as test.
    #[arg(long, default_value_t = 0.2)]
    pub test_fraction: f64,
    /// Allow a wall layout to occur more than once (mazes themselves never repeat).
    #[arg(long)]
    pub allow_repeated_layouts: bool,
    /// Index of the maze to render (into the dataset's list); default: the first test
    /// maze of the highest difficulty.
    #[arg(long)]
    pub render: Option<usize>,
    /// PNG of the rendered maze; default: next to the JSON, `.png`.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Pixels per cell in the PNG.
    #[arg(long, default_value_t = 24)]
    pub scale: usize,
    /// Print one JSON summary object as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// The dataset options of the arguments.
fn options(args: &Args) -> anyhow::Result<DatasetOptions> {
    let moves = Moves::from_n(args.moves as usize).context("--moves must be 4 or 8")?;
    Ok(DatasetOptions {
        size: args.size,
        count: args.count,
        seed: args.seed,
        generator: args.generator,
        decimation_min: args.decimation_min,
        decimation_max: args.decimation_max,
        max_obstacles: args.max_obstacles,
        max_obstacle_size: args.max_obstacle_size,
        moves,
        min_difficulty: args.min_difficulty,
        max_difficulty: args.max_difficulty,
        natural: args.natural,
        test_fraction: args.test_fraction,
        distinct_layouts: !args.allow_repeated_layouts,
    })
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let t0 = Instant::now();
    let (dataset, out) = match &args.input {
        Some(input) => {
            let ds = Dataset::load(input)?;
            (ds, input.clone())
        }
        None => {
            let cfg = options(&args)?.config();
            let out = args
                .out
                .clone()
                .unwrap_or_else(|| default_dataset_path(args.size, args.seed));
            let bar = ProgressBar::new(0);
            bar.set_style(
                ProgressStyle::with_template(
                    "{msg} [{bar:40}] {pos}/{len} mazes ({per_sec}, eta {eta})",
                )
                .context("progress style")?
                .progress_chars("=> "),
            );
            bar.set_message(format!("generating {0}x{0} mazes", args.size));
            let ds = Dataset::generate_with_progress(&cfg, &mut |done, total| {
                if bar.length() != Some(total as u64) {
                    bar.set_length(total as u64);
                }
                if done % 64 == 0 || done == total {
                    bar.set_position(done as u64);
                }
            })
            .context("generating the dataset")?;
            bar.finish_and_clear();
            ds.save(&out)
                .with_context(|| format!("writing {}", out.display()))?;
            (ds, out)
        }
    };
    let histogram = dataset.histogram();
    println!(
        "{} mazes of {}x{} ({} moves): {} train, {} test",
        dataset.len(),
        dataset.size(),
        dataset.size(),
        dataset.moves().n_actions(),
        dataset.count(Split::Train),
        dataset.count(Split::Test)
    );
    println!("difficulty  train  test");
    for c in &histogram {
        println!("{:>10}  {:>5}  {:>4}", c.difficulty, c.train, c.test);
    }
    let render = args
        .render
        .unwrap_or_else(|| dataset.default_render_index());
    let entry = dataset.entries().get(render).with_context(|| {
        format!(
            "--render {render} is out of range: the dataset has {} mazes",
            dataset.len()
        )
    })?;
    let maze = &entry.maze;
    let path = shortest_path(maze.grid(), maze.start(), maze.goal(), maze.moves())
        .context("rendered maze has no path (dataset is inconsistent)")?;
    println!(
        "\nmaze {} ({}, difficulty {}), S start, G goal, * shortest path:",
        render,
        entry.split.name(),
        maze.difficulty()
    );
    print!("{}", ascii(maze, Some(&path)));
    let png = args
        .png
        .clone()
        .unwrap_or_else(|| rendered_maze_path(&out, render));
    write_png(maze, Some(&path), args.scale, &png)
        .with_context(|| format!("writing {}", png.display()))?;
    let svg = histogram_svg_path(&out);
    let title = format!(
        "{0}x{0} maze difficulties ({1})",
        dataset.size(),
        out.display()
    );
    write_histogram_svg(&histogram, &title, &svg)
        .with_context(|| format!("writing {}", svg.display()))?;
    println!(
        "\nwrote {} (dataset), {} (maze), {} (histogram)",
        out.display(),
        png.display(),
        svg.display()
    );
    if args.json {
        let summary =
            DatasetSummary::new(&dataset, out, png, svg, render, t0.elapsed().as_secs_f64())
                .context("rendered maze out of range")?;
        crate::util::print_json_line(&summary)?;
    }
    Ok(())
}
