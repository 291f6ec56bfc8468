//! Pictures of a LunarLander state: an SVG in Gymnasium's colours and layout (600×400
//! px, black sky above a white moon, purple lander and legs, the helipad's two yellow
//! flags), and a plain-text grid for terminals and logs.
//!
//! Both read only the episode's terrain and the bodies' positions and angles, so they can
//! be drawn after any step without touching the simulation.

use std::fmt::Write as _;

use crate::core::EnvError;

use super::consts::*;
use super::{Bodies, BodyState, LunarLander, Terrain};

/// World-frame corners of the lander hull (metres).
fn hull(b: &BodyState) -> [(f64, f64); 6] {
    LANDER_POLY.map(|(x, y)| to_world(b, x / SCALE, y / SCALE))
}

/// World-frame corners of a leg box (metres).
fn leg_box(b: &BodyState) -> [(f64, f64); 4] {
    let (w, h) = (LEG_W / SCALE, LEG_H / SCALE);
    [(-w, -h), (w, -h), (w, h), (-w, h)].map(|(x, y)| to_world(b, x, y))
}

fn to_world(b: &BodyState, x: f64, y: f64) -> (f64, f64) {
    let (s, c) = f64::from(b.angle).sin_cos();
    (
        f64::from(b.pos[0]) + c * x - s * y,
        f64::from(b.pos[1]) + s * x + c * y,
    )
}

fn snapshot(env: &LunarLander) -> Result<(Terrain, Bodies), EnvError> {
    let bodies = env.bodies().ok_or(EnvError::NotReset)?;
    Ok((*env.terrain(), bodies))
}

/// An SVG image (600×400 px, Gymnasium's viewport) of the current state.
///
/// Errors with [`EnvError::NotReset`] before the first reset.
pub fn render_svg(env: &LunarLander) -> Result<String, EnvError> {
    let (terrain, bodies) = snapshot(env)?;
    Ok(svg(&terrain, &bodies))
}

/// The SVG of a terrain and bodies (see [`render_svg`]).
pub fn svg(terrain: &Terrain, bodies: &Bodies) -> String {
    let (w, h) = (VIEWPORT_W, VIEWPORT_H);
    // Screen coordinates: x right, y down; world y up.
    let px = |(x, y): (f64, f64)| (x * SCALE, h - y * SCALE);
    let points = |pts: &[(f64, f64)]| {
        let mut s = String::new();
        for &p in pts {
            let (x, y) = px(p);
            let _ = write!(s, "{x:.2},{y:.2} ");
        }
        s.trim_end().to_string()
    };
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(
        out,
        r#"<rect width="{w}" height="{h}" fill="rgb(255,255,255)"/>"#
    );
    // Sky: above each terrain edge, up to the top of the viewport.
    let top = h / SCALE;
    for i in 0..CHUNKS - 1 {
        let p1 = (terrain.chunk_x[i], terrain.smooth_y[i]);
        let p2 = (terrain.chunk_x[i + 1], terrain.smooth_y[i + 1]);
        let _ = writeln!(
            out,
            r#"<polygon points="{}" fill="rgb(0,0,0)"/>"#,
            points(&[p1, p2, (p2.0, top), (p1.0, top)])
        );
    }
    let fill = "rgb(128,102,230)";
    let stroke = "rgb(77,77,128)";
    for leg in &bodies.legs {
        let _ = writeln!(
            out,
            r#"<polygon points="{}" fill="{fill}" stroke="{stroke}"/>"#,
            points(&leg_box(&leg.body))
        );
    }
    let _ = writeln!(
        out,
        r#"<polygon points="{}" fill="{fill}" stroke="{stroke}"/>"#,
        points(&hull(&bodies.lander))
    );
    // Flags: a 50 px white pole and a yellow pennant at each end of the helipad.
    for x in terrain.helipad_x {
        let (sx, sy1) = px((x, terrain.helipad_y));
        let sy2 = sy1 - 50.0;
        let _ = writeln!(
            out,
            r#"<line x1="{sx:.2}" y1="{sy1:.2}" x2="{sx:.2}" y2="{sy2:.2}" stroke="rgb(255,255,255)" stroke-width="1"/>"#
        );
        let _ = writeln!(
            out,
            r#"<polygon points="{sx:.2},{sy2:.2} {sx:.2},{:.2} {:.2},{:.2}" fill="rgb(204,204,0)"/>"#,
            sy2 + 10.0,
            sx + 25.0,
            sy2 + 5.0
        );
    }
    out.push_str("</svg>\n");
    out
}

/// A `cols`×`rows` text picture of the current state: `#` moon, ` ` sky, `|` flag
/// poles, `L` the hull, `l` the legs (drawn last, so they show over the ground).
///
/// Errors with [`EnvError::NotReset`] before the first reset and with
/// [`EnvError::InvalidState`] for a grid smaller than 2×2.
pub fn render_text(env: &LunarLander, cols: usize, rows: usize) -> Result<String, EnvError> {
    if cols < 2 || rows < 2 {
        return Err(EnvError::InvalidState(format!(
            "text grid {cols}x{rows} is smaller than 2x2"
        )));
    }
    let (terrain, bodies) = snapshot(env)?;
    let (w, h) = (VIEWPORT_W / SCALE, VIEWPORT_H / SCALE);
    let cell_w = w / cols as f64;
    let cell_h = h / rows as f64;
    let mut grid = vec![vec![' '; cols]; rows];
    let centre = |c: usize, r: usize| ((c as f64 + 0.5) * cell_w, h - (r as f64 + 0.5) * cell_h);
    for (r, line) in grid.iter_mut().enumerate() {
        for (c, cell) in line.iter_mut().enumerate() {
            let (x, y) = centre(c, r);
            if y <= ground_height(&terrain, x) {
                *cell = '#';
            }
        }
    }
    for x in terrain.helipad_x {
        let c = ((x / cell_w) as usize).min(cols - 1);
        for (r, line) in grid.iter_mut().enumerate() {
            let (_, y) = centre(c, r);
            if y > terrain.helipad_y && y <= terrain.helipad_y + 50.0 / SCALE {
                line[c] = '|';
            }
        }
    }
    let mut paint = |poly: &[(f64, f64)], ch: char| {
        for (r, line) in grid.iter_mut().enumerate() {
            for (c, cell) in line.iter_mut().enumerate() {
                if inside(poly, centre(c, r)) {
                    *cell = ch;
                }
            }
        }
        // Always mark the cell holding the polygon's first corner, so small parts show.
        let (x, y) = poly[0];
        if (0.0..w).contains(&x) && (0.0..h).contains(&y) {
            let c = ((x / cell_w) as usize).min(cols - 1);
            let r = (((h - y) / cell_h) as usize).min(rows - 1);
            grid[r][c] = ch;
        }
    };
    paint(&hull(&bodies.lander), 'L');
    for leg in &bodies.legs {
        paint(&leg_box(&leg.body), 'l');
    }
    let mut out = String::with_capacity(rows * (cols + 1));
    for line in grid {
        out.extend(line);
        out.push('\n');
    }
    Ok(out)
}

/// Height of the terrain at `x` (linear between chunk boundaries).
fn ground_height(t: &Terrain, x: f64) -> f64 {
    for i in 0..CHUNKS - 1 {
        let (x0, x1) = (t.chunk_x[i], t.chunk_x[i + 1]);
        if x >= x0 && x <= x1 {
            let f = (x - x0) / (x1 - x0);
            return t.smooth_y[i] + f * (t.smooth_y[i + 1] - t.smooth_y[i]);
        }
    }
    0.0
}

/// Even-odd point-in-polygon test.
fn inside(poly: &[(f64, f64)], (x, y): (f64, f64)) -> bool {
    let mut inside = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (xi, yi) = poly[i];
        let (xj, yj) = poly[j];
        if (yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi {
            inside = !inside;
        }
        j = i;
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_in_polygon_on_a_unit_square() {
        let sq = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        assert!(inside(&sq, (0.5, 0.5)));
        assert!(!inside(&sq, (1.5, 0.5)));
        assert!(!inside(&sq, (0.5, -0.1)));
    }

    #[test]
    fn ground_height_interpolates_between_chunks() {
        let mut t = Terrain {
            chunk_x: [0.0; CHUNKS],
            smooth_y: [0.0; CHUNKS],
            helipad_x: [8.0, 12.0],
            helipad_y: 10.0 / 3.0,
        };
        for i in 0..CHUNKS {
            t.chunk_x[i] = 2.0 * i as f64;
            t.smooth_y[i] = i as f64;
        }
        assert!((ground_height(&t, 3.0) - 1.5).abs() < 1e-12);
        assert!((ground_height(&t, 20.0) - 10.0).abs() < 1e-12);
    }

    #[test]
    fn hull_of_a_level_lander_is_the_scaled_polygon() {
        let b = BodyState {
            pos: [10.0, 5.0],
            angle: 0.0,
            ..Default::default()
        };
        let h = hull(&b);
        assert!((h[0].0 - (10.0 - 14.0 / SCALE)).abs() < 1e-6);
        assert!((h[0].1 - (5.0 + 17.0 / SCALE)).abs() < 1e-6);
    }
}
