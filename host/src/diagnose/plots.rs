//! The PNG plots of a diagnosis report (plotters' bitmap backend, text from the 8×8 glyphs of
//! `crate::plot`): standardized errors against each condition factor, the candidate ranking,
//! and the held-out points before and after. Pure functions of the numbers: same report,
//! same bytes.

use std::path::Path;

use plotters::prelude::*;

use crate::plot::{draw_text, text_width, PlotError, Ticks, SIZE};

/// Colours of the series, in order.
const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// One series of points, drawn as dots, or as stems from y = 0 with `stems`.
pub struct Series {
    /// Legend text.
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
}

/// Writes a scatter plot with a legend; `bands` draws horizontal lines at ±value (e.g. ±k).
pub fn scatter(
    path: &Path,
    title: &str,
    xlabel: &str,
    series: &[Series],
    bands: &[f64],
    stems: bool,
) -> Result<(), PlotError> {
    draw(path, title, xlabel, series, bands, stems)
        .map_err(|message| PlotError::Draw { path: path.to_owned(), message })
}

fn draw(path: &Path, title: &str, xlabel: &str, series: &[Series], bands: &[f64], stems: bool) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    let all: Vec<(f64, f64)> =
        series.iter().flat_map(|s| s.points.iter().copied()).filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
    let fold = |f: fn(&(f64, f64)) -> f64| {
        all.iter().map(f).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
    };
    let (x0, x1) = fold(|p| p.0);
    let (mut y0, mut y1) = fold(|p| p.1);
    for &b in bands {
        y0 = y0.min(-b);
        y1 = y1.max(b);
    }
    if stems {
        y0 = y0.min(0.0);
        y1 = y1.max(0.0);
    }
    let span = (x1 - x0).abs().max(1e-9);
    let xt = Ticks::new(x0 - 0.05 * span, x1 + 0.05 * span, 8, false);
    let yt = Ticks::new(y0, y1, 6, true);
    let ylabels: Vec<String> = yt.values.iter().map(|&v| yt.label(v)).collect();
    let left = 16 + ylabels.iter().map(|l| text_width(l, 1)).max().unwrap_or(0) + 8;
    let (w, h) = (SIZE.0 as i32, SIZE.1 as i32);
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let black = RGBColor(0, 0, 0);
    let grid = RGBColor(225, 225, 225);
    draw_text(&root, title, ((w - text_width(title, 2)) / 2, 12), 2, &black)?;
    let mut chart = ChartBuilder::on(&root)
        .margin_top(40)
        .margin_left(left)
        .margin_right(150)
        .margin_bottom(48)
        .build_cartesian_2d(xt.lo..xt.hi, yt.lo..yt.hi)
        .map_err(e)?;
    for &v in &yt.values {
        chart.draw_series(std::iter::once(PathElement::new(vec![(xt.lo, v), (xt.hi, v)], grid))).map_err(e)?;
    }
    for &b in bands {
        for v in [b, -b] {
            chart
                .draw_series(std::iter::once(PathElement::new(vec![(xt.lo, v), (xt.hi, v)], RGBColor(120, 120, 120))))
                .map_err(e)?;
        }
    }
    for (k, s) in series.iter().enumerate() {
        let c = COLOURS[k % COLOURS.len()];
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
        if stems {
            for &(x, y) in &pts {
                chart
                    .draw_series(std::iter::once(PathElement::new(vec![(x, 0.0), (x, y)], c.stroke_width(3))))
                    .map_err(e)?;
            }
        }
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled()))).map_err(e)?;
    }
    let (ax0, ay1) = chart.backend_coord(&(xt.lo, yt.lo));
    let (ax1, ay0) = chart.backend_coord(&(xt.hi, yt.hi));
    root.draw(&Rectangle::new([(ax0, ay0), (ax1, ay1)], black)).map_err(e)?;
    for &v in &xt.values {
        let x = chart.backend_coord(&(v, yt.lo)).0;
        root.draw(&PathElement::new(vec![(x, ay1), (x, ay1 + 5)], black)).map_err(e)?;
        let l = xt.label(v);
        draw_text(&root, &l, (x - text_width(&l, 1) / 2, ay1 + 9), 1, &black)?;
    }
    for (&v, l) in yt.values.iter().zip(&ylabels) {
        let y = chart.backend_coord(&(xt.lo, v)).1;
        root.draw(&PathElement::new(vec![(ax0 - 5, y), (ax0, y)], black)).map_err(e)?;
        draw_text(&root, l, (ax0 - 8 - text_width(l, 1), y - 4), 1, &black)?;
    }
    draw_text(&root, xlabel, ((ax0 + ax1 - text_width(xlabel, 1)) / 2, h - 18), 1, &black)?;
    for (k, s) in series.iter().enumerate() {
        let c = COLOURS[k % COLOURS.len()];
        let y = ay0 + 8 + 16 * k as i32;
        root.draw(&Circle::new((ax1 + 14, y + 4), 4, c.filled())).map_err(e)?;
        let label: String = s.label.chars().take(16).collect();
        draw_text(&root, &label, (ax1 + 24, y), 1, &black)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
