//! Rendering: ASCII and PNG pictures of a maze, and an SVG bar chart of a difficulty
//! histogram.

use crate::dataset::LevelCount;
use crate::error::{MazeError, Result};
use crate::grid::Cell;
use crate::maze::Maze;
use std::fmt::Write as _;
use std::path::Path;

/// ASCII picture: `#` wall, `.` free, `S` start, `G` goal, `*` a cell of `path` (other
/// than start and goal); one line per row.
pub fn ascii(maze: &Maze, path: Option<&[Cell]>) -> String {
    let s = maze.size();
    let mut chars: Vec<char> = maze
        .grid()
        .walls()
        .iter()
        .map(|&w| if w { '#' } else { '.' })
        .collect();
    for c in path.unwrap_or(&[]) {
        if maze.grid().contains(*c) {
            chars[c.index(s)] = '*';
        }
    }
    chars[maze.start().index(s)] = 'S';
    chars[maze.goal().index(s)] = 'G';
    let mut out = String::with_capacity(s * (s + 1));
    for row in chars.chunks(s) {
        out.extend(row);
        out.push('\n');
    }
    out
}

/// Colours of [`rgb_image`] (RGB).
pub mod colors {
    /// Walls.
    pub const WALL: [u8; 3] = [30, 30, 30];
    /// Free cells.
    pub const FREE: [u8; 3] = [245, 245, 245];
    /// Path cells.
    pub const PATH: [u8; 3] = [120, 170, 240];
    /// The start.
    pub const START: [u8; 3] = [40, 170, 60];
    /// The goal.
    pub const GOAL: [u8; 3] = [220, 50, 40];
    /// Grid lines between cells.
    pub const LINE: [u8; 3] = [200, 200, 200];
}

/// An RGB picture (8 bits per channel, row-major) of `maze` with `scale` pixels per
/// cell side (at least 1) and thin grid lines; `path` cells are tinted. Returns
/// `(width, height, pixels)`.
pub fn rgb_image(maze: &Maze, path: Option<&[Cell]>, scale: usize) -> (usize, usize, Vec<u8>) {
    let s = maze.size();
    let scale = scale.max(1);
    let w = s * scale;
    let mut cell_color: Vec<[u8; 3]> = maze
        .grid()
        .walls()
        .iter()
        .map(|&x| if x { colors::WALL } else { colors::FREE })
        .collect();
    for c in path.unwrap_or(&[]) {
        if maze.grid().contains(*c) {
            cell_color[c.index(s)] = colors::PATH;
        }
    }
    cell_color[maze.start().index(s)] = colors::START;
    cell_color[maze.goal().index(s)] = colors::GOAL;
    let mut px = vec![0u8; w * w * 3];
    for y in 0..w {
        for x in 0..w {
            let line = scale >= 4 && (x % scale == 0 || y % scale == 0);
            let color = if line {
                colors::LINE
            } else {
                cell_color[(y / scale) * s + x / scale]
            };
            px[(y * w + x) * 3..(y * w + x) * 3 + 3].copy_from_slice(&color);
        }
    }
    (w, w, px)
}

/// PNG bytes of an RGB picture.
pub fn encode_png(width: usize, height: usize, rgb: &[u8]) -> Result<Vec<u8>> {
    if rgb.len() != width * height * 3 {
        return Err(MazeError::InvalidConfig(format!(
            "RGB buffer of {} bytes for a {width}x{height} picture",
            rgb.len()
        )));
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width as u32, height as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header()?;
        writer.write_image_data(rgb)?;
        writer.finish()?;
    }
    Ok(out)
}

/// Writes a PNG picture of `maze` (see [`rgb_image`]) to `file`.
pub fn write_png(
    maze: &Maze,
    path: Option<&[Cell]>,
    scale: usize,
    file: impl AsRef<Path>,
) -> Result<()> {
    let file = file.as_ref();
    let (w, h, px) = rgb_image(maze, path, scale);
    let bytes = encode_png(w, h, &px)?;
    write_file(file, bytes.as_slice())
}

fn write_file(file: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = file.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| MazeError::Io {
            action: "creating folder",
            path: dir.to_path_buf(),
            source,
        })?;
    }
    std::fs::write(file, bytes).map_err(|source| MazeError::Io {
        action: "writing",
        path: file.to_path_buf(),
        source,
    })
}

/// An SVG bar chart of mazes per difficulty, train and test stacked, with axes, tick
/// labels and a legend.
pub fn histogram_svg(histogram: &[LevelCount], title: &str) -> String {
    // One slot per difficulty from the lowest to the highest present, empty ones included.
    let lo = histogram.iter().map(|c| c.difficulty).min().unwrap_or(0);
    let hi = histogram.iter().map(|c| c.difficulty).max().unwrap_or(0);
    let dense: Vec<LevelCount> = (lo..=hi)
        .map(|d| {
            histogram
                .iter()
                .find(|c| c.difficulty == d)
                .copied()
                .unwrap_or(LevelCount {
                    difficulty: d,
                    train: 0,
                    test: 0,
                })
        })
        .collect();
    let histogram = if histogram.is_empty() {
        &[][..]
    } else {
        &dense[..]
    };
    let (width, height) = (720.0, 420.0);
    let (left, right, top, bottom) = (70.0, 20.0, 40.0, 60.0);
    let plot_w = width - left - right;
    let plot_h = height - top - bottom;
    let tallest = histogram
        .iter()
        .map(|c| c.train + c.test)
        .max()
        .unwrap_or(0)
        .max(1) as f64;
    let tick = nice_step(tallest / 5.0);
    let n_ticks = (tallest / tick).ceil().max(1.0) as usize;
    let max_count = tick * n_ticks as f64;
    let n = histogram.len().max(1) as f64;
    let slot = plot_w / n;
    let bar = slot * 0.8;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="24" text-anchor="middle" font-size="15">{}</text>"#,
        width / 2.0,
        escape(title)
    );
    // Y axis with ticks at multiples of a round step.
    for k in 0..=n_ticks {
        let v = tick * k as f64;
        let y = top + plot_h - plot_h * v / max_count;
        let _ = writeln!(
            svg,
            r##"<line x1="{left}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">{:.0}</text>"##,
            left + plot_w,
            left - 6.0,
            y + 4.0,
            v
        );
    }
    for (i, c) in histogram.iter().enumerate() {
        let x = left + slot * i as f64 + (slot - bar) / 2.0;
        let h_train = plot_h * c.train as f64 / max_count;
        let h_test = plot_h * c.test as f64 / max_count;
        let y_train = top + plot_h - h_train;
        let y_test = y_train - h_test;
        let _ = writeln!(
            svg,
            r##"<rect x="{x:.1}" y="{y_train:.1}" width="{bar:.1}" height="{h_train:.1}" fill="#4a7fd4"><title>difficulty {d}: {tr} train</title></rect>"##,
            d = c.difficulty,
            tr = c.train
        );
        let _ = writeln!(
            svg,
            r##"<rect x="{x:.1}" y="{y_test:.1}" width="{bar:.1}" height="{h_test:.1}" fill="#e39b3b"><title>difficulty {d}: {te} test</title></rect>"##,
            d = c.difficulty,
            te = c.test
        );
        if histogram.len() <= 40 || i % (histogram.len() / 20).max(1) == 0 {
            let _ = writeln!(
                svg,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                x + bar / 2.0,
                top + plot_h + 16.0,
                c.difficulty
            );
        }
    }
    let _ = writeln!(
        svg,
        r##"<line x1="{left}" y1="{0:.1}" x2="{1:.1}" y2="{0:.1}" stroke="black"/><line x1="{left}" y1="{top}" x2="{left}" y2="{0:.1}" stroke="black"/>"##,
        top + plot_h,
        left + plot_w
    );
    let _ = writeln!(
        svg,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">difficulty (shortest-path length)</text>"#,
        left + plot_w / 2.0,
        height - 18.0
    );
    let _ = writeln!(
        svg,
        r#"<text x="18" y="{:.1}" text-anchor="middle" transform="rotate(-90 18 {:.1})">mazes</text>"#,
        top + plot_h / 2.0,
        top + plot_h / 2.0
    );
    let lx = left + plot_w - 120.0;
    let _ = writeln!(
        svg,
        r##"<rect x="{lx}" y="{top}" width="12" height="12" fill="#4a7fd4"/><text x="{:.1}" y="{:.1}">train</text><rect x="{lx}" y="{:.1}" width="12" height="12" fill="#e39b3b"/><text x="{:.1}" y="{:.1}">test</text>"##,
        lx + 18.0,
        top + 11.0,
        top + 18.0,
        lx + 18.0,
        top + 29.0
    );
    svg.push_str("</svg>\n");
    svg
}

/// Writes [`histogram_svg`] to `file`.
pub fn write_histogram_svg(
    histogram: &[LevelCount],
    title: &str,
    file: impl AsRef<Path>,
) -> Result<()> {
    write_file(file.as_ref(), histogram_svg(histogram, title).as_bytes())
}

/// The smallest of 1, 2, 5 times a power of ten that is at least `x` (and at least 1).
fn nice_step(x: f64) -> f64 {
    if x <= 1.0 {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|&s| s >= x)
        .unwrap_or(10.0 * p)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{Grid, Moves};

    fn maze() -> Maze {
        let mut g = Grid::open(3);
        g.set_wall(Cell::new(1, 1), true);
        Maze::new(g, Cell::new(0, 0), Cell::new(2, 2), Moves::Four).unwrap()
    }

    #[test]
    fn ascii_marks_walls_start_goal_and_path() {
        let m = maze();
        let path = [
            Cell::new(0, 0),
            Cell::new(0, 1),
            Cell::new(0, 2),
            Cell::new(1, 2),
            Cell::new(2, 2),
        ];
        assert_eq!(ascii(&m, Some(&path)), "S**\n.#*\n..G\n");
    }

    #[test]
    fn png_decodes_back_to_the_same_pixels() {
        let m = maze();
        let (w, h, px) = rgb_image(&m, None, 5);
        let bytes = encode_png(w, h, &px).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (15, 15));
        assert_eq!(&buf[..info.buffer_size()], &px[..]);
        // The centre pixel of cell (1, 1) is a wall; of (0, 0) the start.
        assert_eq!(&px[(7 * 15 + 7) * 3..(7 * 15 + 7) * 3 + 3], &colors::WALL);
        assert_eq!(&px[(2 * 15 + 2) * 3..(2 * 15 + 2) * 3 + 3], &colors::START);
    }

    #[test]
    fn axis_steps_are_round() {
        assert_eq!(nice_step(0.3), 1.0);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(34.4), 50.0);
        assert_eq!(nice_step(20.0), 20.0);
        assert_eq!(nice_step(101.0), 200.0);
    }

    #[test]
    fn histogram_svg_has_one_bar_pair_per_level() {
        let h = [
            LevelCount {
                difficulty: 1,
                train: 8,
                test: 2,
            },
            LevelCount {
                difficulty: 2,
                train: 4,
                test: 1,
            },
        ];
        let svg = histogram_svg(&h, "a <b>");
        assert_eq!(svg.matches("<title>difficulty").count(), 4);
        assert!(svg.contains("a &lt;b&gt;"));
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
    }
}
