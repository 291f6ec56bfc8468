//! Learning-curve plots (plotters): training episode returns against environment steps,
//! and the greedy evaluations during training against PPO updates.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

/// One finished training episode: environment steps at the end of its rollout, return.
pub type CurvePoint = (f64, f64);

/// Mean of the last `window` returns at each point (CleanRL's 20-episode window).
pub fn moving_average(points: &[CurvePoint], window: usize) -> Vec<CurvePoint> {
    let w = window.max(1);
    let mut out = Vec::with_capacity(points.len());
    let mut sum = 0.0;
    for (i, &(x, y)) in points.iter().enumerate() {
        sum += y;
        if i >= w {
            sum -= points[i - w].1;
        }
        out.push((x, sum / (i + 1).min(w) as f64));
    }
    out
}

/// The x axis of learning curves.
pub const STEPS: &str = "environment steps";

/// A chart over (environment steps, return).
type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A chart with the learning-curve axes: `x_desc` (environment steps, updates) `0..x_max`
/// against returns in `y` (padded by 5%).
fn axes<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x_max, x_desc): (f64, &str),
    (y_min, y_max): (f64, f64),
    y_desc: &str,
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let pad = 0.05 * (y_max - y_min);
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..x_max * 1.02, (y_min - pad)..(y_max + pad))?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()?;
    Ok(chart)
}

/// The y range of `ys`: `(0, 1)` without finite values, widened by 1 each way when flat.
fn y_range(ys: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let y_min = ys.clone().fold(f64::INFINITY, f64::min);
    let y_max = ys.fold(f64::NEG_INFINITY, f64::max);
    if !y_min.is_finite() || !y_max.is_finite() {
        (0.0, 1.0)
    } else if y_max - y_min < 1e-9 {
        (y_min - 1.0, y_max + 1.0)
    } else {
        (y_min, y_max)
    }
}

/// A horizontal green line at `y` across the chart, with its legend entry.
fn level<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    y: f64,
    x_max: f64,
    label: String,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .draw_series(LineSeries::new(
            vec![(0.0, y), (x_max * 1.02, y)],
            GREEN.stroke_width(2),
        ))?
        .label(label)
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREEN.stroke_width(2)));
    Ok(())
}

/// Draws the legend (lower right) and writes the chart out.
fn legend_and_present<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    root: &DrawingArea<DB, Shift>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()
}

/// Several named curves on one chart (e.g. one per agent), as SVG, with the axes named
/// `(x_desc, y_desc)`.
pub fn plot_comparison(
    svg: &Path,
    title: &str,
    (x_desc, y_desc): (&str, &str),
    series: &[(String, Vec<CurvePoint>)],
) -> anyhow::Result<()> {
    let root = SVGBackend::new(svg, (900, 540)).into_drawing_area();
    let e = |err: DrawingAreaErrorKind<std::io::Error>| {
        anyhow::anyhow!("plotting {}: {err:?}", svg.display())
    };
    root.fill(&WHITE).map_err(e)?;
    let all = series.iter().flat_map(|s| s.1.iter());
    let x_max = all.clone().map(|p| p.0).fold(1.0, f64::max);
    let y_min = all.clone().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let y_max = all.map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let y = if y_min.is_finite() && y_max > y_min {
        (y_min, y_max)
    } else {
        (y_min.clamp(-1e9, 0.0) - 1.0, y_max.clamp(0.0, 1e9) + 1.0)
    };
    let mut chart = axes(&root, title, (x_max, x_desc), y, y_desc).map_err(e)?;
    let colors = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];
    for (i, (name, pts)) in series.iter().enumerate() {
        let c = colors[i % colors.len()];
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
            .map_err(e)?
            .label(name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    legend_and_present(&mut chart, &root).map_err(e)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    points: &[CurvePoint],
    eval_mean: Option<f64>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| format!("{err:?}");
    root.fill(&WHITE).map_err(e)?;
    let x_max = points.iter().map(|p| p.0).fold(1.0, f64::max);
    let (y_min, y_max) = y_range(points.iter().map(|p| p.1).chain(eval_mean));
    let mut chart = axes(
        &root,
        title,
        (x_max, STEPS),
        (y_min, y_max),
        "training episode return",
    )
    .map_err(e)?;
    chart
        .draw_series(
            points
                .iter()
                .map(|&(x, y)| Circle::new((x, y), 2, BLUE.mix(0.25).filled())),
        )
        .map_err(e)?
        .label("episode return")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, BLUE.mix(0.5).filled()));
    chart
        .draw_series(LineSeries::new(
            moving_average(points, 20),
            RED.stroke_width(2),
        ))
        .map_err(e)?
        .label("mean of last 20 episodes")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
    if let Some(m) = eval_mean {
        level(
            &mut chart,
            m,
            x_max,
            format!("greedy evaluation mean {m:.1}"),
        )
        .map_err(e)?;
    }
    legend_and_present(&mut chart, &root).map_err(e)
}

/// Writes the learning curve as SVG (always) and PNG (`png` path, when given).
pub fn plot_learning_curve(
    svg: &Path,
    png: Option<&Path>,
    title: &str,
    points: &[CurvePoint],
    eval_mean: Option<f64>,
) -> anyhow::Result<()> {
    draw(
        SVGBackend::new(svg, (900, 540)).into_drawing_area(),
        title,
        points,
        eval_mean,
    )
    .map_err(|e| anyhow::anyhow!("plotting {}: {e}", svg.display()))?;
    if let Some(png) = png {
        draw(
            BitMapBackend::new(png, (900, 540)).into_drawing_area(),
            title,
            points,
            eval_mean,
        )
        .map_err(|e| anyhow::anyhow!("plotting {}: {e}", png.display()))?;
    }
    Ok(())
}

/// The per-update greedy evaluations `(update, mean)`, the best one marked and the
/// re-evaluation of its weights as a level.
fn draw_update_evals<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    points: &[CurvePoint],
    best: Option<CurvePoint>,
    reevaluated: Option<f64>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| format!("{err:?}");
    root.fill(&WHITE).map_err(e)?;
    let x_max = points.iter().map(|p| p.0).fold(1.0, f64::max);
    let (y_min, y_max) = y_range(points.iter().map(|p| p.1).chain(reevaluated));
    let mut chart = axes(
        &root,
        title,
        (x_max, "PPO updates"),
        (y_min, y_max),
        "greedy evaluation mean",
    )
    .map_err(e)?;
    chart
        .draw_series(LineSeries::new(
            points.iter().copied(),
            BLUE.stroke_width(2),
        ))
        .map_err(e)?
        .label("greedy mean after the update")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    if let Some((x, y)) = best {
        chart
            .draw_series(std::iter::once(Circle::new((x, y), 5, RED.filled())))
            .map_err(e)?
            .label(format!("best: {y:.1} after update {x:.0}"))
            .legend(|(x, y)| Circle::new((x + 10, y), 4, RED.filled()));
    }
    if let Some(m) = reevaluated {
        let label = format!("best update re-evaluated on fresh seeds {m:.1}");
        level(&mut chart, m, x_max, label).map_err(e)?;
    }
    legend_and_present(&mut chart, &root).map_err(e)
}

/// Writes the per-update evaluation chart as SVG (always) and PNG (when `png` is given):
/// `points` are `(update, greedy mean)` (updates counted from 1), `best` the best point,
/// `reevaluated` the best weights' mean on fresh seeds.
pub fn plot_update_evals(
    svg: &Path,
    png: Option<&Path>,
    title: &str,
    points: &[CurvePoint],
    best: Option<CurvePoint>,
    reevaluated: Option<f64>,
) -> anyhow::Result<()> {
    draw_update_evals(
        SVGBackend::new(svg, (900, 540)).into_drawing_area(),
        title,
        points,
        best,
        reevaluated,
    )
    .map_err(|e| anyhow::anyhow!("plotting {}: {e}", svg.display()))?;
    if let Some(png) = png {
        draw_update_evals(
            BitMapBackend::new(png, (900, 540)).into_drawing_area(),
            title,
            points,
            best,
            reevaluated,
        )
        .map_err(|e| anyhow::anyhow!("plotting {}: {e}", png.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_average_uses_a_trailing_window() {
        let pts: Vec<CurvePoint> = (0..5).map(|i| (i as f64, i as f64)).collect();
        let avg = moving_average(&pts, 2);
        let ys: Vec<f64> = avg.iter().map(|p| p.1).collect();
        assert_eq!(ys, vec![0.0, 0.5, 1.5, 2.5, 3.5]);
    }
}
