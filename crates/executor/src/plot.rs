//! Loss-curve plot of a pretraining run (SVG, plotters).

use crate::ExecutorError;
use crate::pretrain::EpochMetrics;
use plotters::drawing::DrawingAreaErrorKind;
use plotters::prelude::*;
use std::path::Path;

/// Draws train and held-out loss per epoch (log scale) into an SVG file.
pub fn plot_losses(path: &Path, epochs: &[EpochMetrics], title: &str) -> Result<(), ExecutorError> {
    let err = |e: DrawingAreaErrorKind<std::io::Error>| ExecutorError::Plot {
        path: path.display().to_string(),
        source: Box::new(e),
    };
    let pts = |f: fn(&EpochMetrics) -> f64| -> Vec<(f64, f64)> {
        epochs
            .iter()
            .map(|m| (m.epoch as f64, f(m).max(1e-12).log10()))
            .filter(|p| p.1.is_finite())
            .collect()
    };
    let (train, val) = (pts(|m| m.train_loss), pts(|m| m.val_loss));
    let ys = train.iter().chain(&val).map(|p| p.1);
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
        (a.min(y), b.max(y))
    });
    let (lo, hi) = if lo.is_finite() {
        (lo - 0.1, hi + 0.1)
    } else {
        (-1.0, 1.0)
    };
    let x_max = (epochs.len().max(2)) as f64;
    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(1.0..x_max, lo..hi)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("epoch")
        .y_desc("log10 MSE of v_{t+1} - v_t")
        .draw()
        .map_err(err)?;
    for (data, color, label) in [
        (train, BLUE, "train"),
        (val, RED, "held-out (teacher forced)"),
    ] {
        chart
            .draw_series(LineSeries::new(data, color.stroke_width(2)))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}
