//! The one drawing routine of the host's line and point charts: series of (x, y) points on
//! shared axes, with a title, axis labels, and a legend right of the plot area when there is
//! more than one series. `plot_signal` (a run's signal against time) and `seedsim plot --csv`
//! (any columns of a CSV) both draw through [`draw`]. Text is the 8×8 glyphs of
//! [`super::draw_text`]; the picture is a pure function of the chart (same chart, same bytes).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{draw_text, text_width, PlotError, Ticks, SIZE};

/// How the points of a series are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ChartKind {
    /// Points joined by lines in the order of x (a non-finite point breaks the line).
    Line,
    /// Markers only.
    Points,
}

/// One series of a chart.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The legend text.
    pub label: String,
    /// The points, drawn in this order (a non-finite coordinate breaks a line).
    pub points: Vec<(f64, f64)>,
    /// Index into the colour cycle.
    pub color: usize,
    /// Index into the line-style and marker cycle (solid/filled circle, dashed/open square,
    /// dotted/triangle, dash-dot/cross).
    pub style: usize,
}

/// A chart: series on shared axes.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// Title above the plot area.
    pub title: String,
    /// Label under the x axis (with its unit, e.g. `speed [m/s]`).
    pub x_label: String,
    /// Label left of the y axis, drawn upwards; empty for none.
    pub y_label: String,
    /// The series, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Lines or markers.
    pub kind: ChartKind,
    /// With [`ChartKind::Line`], also a marker at each point.
    pub markers: bool,
}

/// Colours of the series (a colour-blind-safe cycle).
const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];
/// Styles in the cycle of [`Series::style`].
const STYLES: usize = 4;
/// Width of the legend's line sample [px].
const SAMPLE: i32 = 28;

fn color(k: usize) -> RGBColor {
    COLORS[k % COLORS.len()]
}

/// Writes the PNG of `chart` to `path`.
pub fn write_png(path: &Path, chart: &Chart) -> Result<(), PlotError> {
    draw(path, chart).map_err(|message| PlotError::Draw { path: path.to_owned(), message })
}

/// The range of the finite values of `v` (`(+inf, -inf)` when none).
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.filter(|x| x.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
}

/// A straight piece between two pixels in the line style `style` (0 solid, 1 dashed, 2
/// dotted, 3 dash-dot), as the solid pieces to draw.
fn styled_pieces(style: usize, a: (i32, i32), b: (i32, i32)) -> Vec<[(i32, i32); 2]> {
    let pattern: &[(f64, f64)] = match style % STYLES {
        0 => return vec![[a, b]],
        1 => &[(8.0, 5.0)],
        2 => &[(2.0, 4.0)],
        _ => &[(8.0, 4.0), (2.0, 4.0)],
    };
    let (dx, dy) = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
    let len = dx.hypot(dy);
    if len < 1.0 {
        return vec![[a, b]];
    }
    let at = |s: f64| ((a.0 as f64 + dx * s / len).round() as i32, (a.1 as f64 + dy * s / len).round() as i32);
    let mut out = Vec::new();
    let mut s = 0.0;
    'outer: loop {
        for &(on, off) in pattern {
            if s >= len {
                break 'outer;
            }
            out.push([at(s), at((s + on).min(len))]);
            s += on + off;
        }
    }
    out
}

/// Draws the marker of `style` centred at pixel `p`.
fn marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    style: usize,
    p: (i32, i32),
    c: RGBColor,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    let (x, y) = p;
    match style % STYLES {
        0 => area.draw(&Circle::new(p, 4, c.filled())).map_err(e),
        1 => area.draw(&Rectangle::new([(x - 4, y - 4), (x + 4, y + 4)], c.stroke_width(2))).map_err(e),
        2 => area.draw(&Polygon::new(vec![(x, y - 5), (x + 5, y + 4), (x - 5, y + 4)], c.filled())).map_err(e),
        _ => {
            area.draw(&PathElement::new(vec![(x - 4, y - 4), (x + 4, y + 4)], c.stroke_width(2))).map_err(e)?;
            area.draw(&PathElement::new(vec![(x - 4, y + 4), (x + 4, y - 4)], c.stroke_width(2))).map_err(e)
        }
    }
}

/// Draws `text` upwards (rotated a quarter turn anticlockwise), its first glyph's bottom-left
/// corner at `(x, y)`.
fn draw_text_up<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    (x, y): (i32, i32),
    color: &RGBColor,
) -> Result<(), String> {
    for (i, c) in text.chars().enumerate() {
        let code = if c.is_ascii() { c as usize } else { '?' as usize };
        let glyph = font8x8::legacy::BASIC_LEGACY[code];
        let gy = y - i as i32 * 8;
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8 {
                if bits >> col & 1 == 1 {
                    area.draw_pixel((x + row as i32, gy - col), color).map_err(|e| e.to_string())?;
                }
            }
        }
    }
    Ok(())
}

/// `text` cut to `max` characters (ending in "...").
fn clip(text: &str, max: usize) -> String {
    if text.chars().count() > max {
        format!("{}...", text.chars().take(max.saturating_sub(3)).collect::<String>())
    } else {
        text.to_owned()
    }
}

/// Draws `chart` into the PNG file `path`.
pub(crate) fn draw(path: &Path, chart: &Chart) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<_>| e.to_string();
    let legend: Vec<String> =
        if chart.series.len() > 1 { chart.series.iter().map(|s| clip(&s.label, 56)).collect() } else { Vec::new() };
    let legend_w = legend.iter().map(|l| text_width(l, 1)).max().map_or(0, |w| w + SAMPLE + 24);
    let (w, h) = (SIZE.0 as i32 + legend_w, SIZE.1 as i32);
    let (x0, x1) = range(chart.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (y0, y1) = range(chart.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    // Markers keep off the frame: 4 % of the range added at each end before rounding to ticks.
    let pad = |a: f64, b: f64| {
        let d = if chart.kind == ChartKind::Points || chart.markers { 0.04 * (b - a) } else { 0.0 };
        (a - d, b + d)
    };
    let ((x0, x1), (y0, y1)) = (pad(x0, x1), pad(y0, y1));
    let xt = Ticks::new(x0, x1, 8, false);
    // Too few ticks inside the data's range (or a few points): widen to whole ticks, with the
    // outermost points then off the frame's edge where they are markers.
    let xt = if xt.values.len() < 2 || chart.kind == ChartKind::Points || chart.markers {
        Ticks::new(x0, x1, 8, true)
    } else {
        xt
    };
    let yt = Ticks::new(y0, y1, 6, true);
    let ylabels: Vec<String> = yt.values.iter().map(|&v| yt.label(v)).collect();
    let ylabel_w = if chart.y_label.is_empty() { 0 } else { 16 };
    let left = 16 + ylabel_w + ylabels.iter().map(|l| text_width(l, 1)).max().unwrap_or(0) + 8;
    let (top, right, bottom) = (40, 24 + legend_w, 48);

    let root = BitMapBackend::new(path, (w as u32, h as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let black = RGBColor(0, 0, 0);
    let grid = RGBColor(225, 225, 225);
    let title = clip(&chart.title, ((w - 16) / 16) as usize);
    draw_text(&root, &title, ((w - text_width(&title, 2)) / 2, 12), 2, &black)?;

    let plot = ChartBuilder::on(&root)
        .margin_top(top)
        .margin_left(left)
        .margin_right(right)
        .margin_bottom(bottom)
        .build_cartesian_2d(xt.lo..xt.hi, yt.lo..yt.hi)
        .map_err(e)?;
    let (ax0, ay1) = plot.backend_coord(&(xt.lo, yt.lo));
    let (ax1, ay0) = plot.backend_coord(&(xt.hi, yt.hi));
    let xpx: Vec<i32> = xt.values.iter().map(|&v| plot.backend_coord(&(v, yt.lo)).0).collect();
    let ypx: Vec<i32> = yt.values.iter().map(|&v| plot.backend_coord(&(xt.lo, v)).1).collect();
    for &x in &xpx {
        root.draw(&PathElement::new(vec![(x, ay0), (x, ay1)], grid)).map_err(e)?;
    }
    for &y in &ypx {
        root.draw(&PathElement::new(vec![(ax0, y), (ax1, y)], grid)).map_err(e)?;
    }
    // Series (the axes' ranges hold every finite point, so nothing needs clipping).
    let area = &root;
    let px = |p: &(f64, f64)| plot.backend_coord(p);
    for s in &chart.series {
        let c = color(s.color);
        if chart.kind == ChartKind::Line {
            let mut prev: Option<(i32, i32)> = None;
            let mut lone = Vec::new();
            for (k, p) in s.points.iter().enumerate() {
                if !(p.0.is_finite() && p.1.is_finite()) {
                    prev = None;
                    continue;
                }
                let q = px(p);
                match prev {
                    Some(a) => {
                        for piece in styled_pieces(s.style, a, q) {
                            area.draw(&PathElement::new(piece.to_vec(), c.stroke_width(2))).map_err(e)?;
                        }
                    }
                    None => {
                        let next_finite = s.points.get(k + 1).is_some_and(|n| n.0.is_finite() && n.1.is_finite());
                        if !next_finite {
                            lone.push(q);
                        }
                    }
                }
                prev = Some(q);
            }
            if !chart.markers {
                for q in lone {
                    area.draw(&Circle::new(q, 2, c.filled())).map_err(e)?;
                }
            }
        }
        if chart.kind == ChartKind::Points || chart.markers {
            for p in s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                marker(area, s.style, px(p), c)?;
            }
        }
    }
    root.draw(&Rectangle::new([(ax0, ay0), (ax1, ay1)], black)).map_err(e)?;
    for (&v, &x) in xt.values.iter().zip(&xpx) {
        root.draw(&PathElement::new(vec![(x, ay1), (x, ay1 + 5)], black)).map_err(e)?;
        let l = xt.label(v);
        draw_text(&root, &l, (x - text_width(&l, 1) / 2, ay1 + 9), 1, &black)?;
    }
    for (&y, l) in ypx.iter().zip(&ylabels) {
        root.draw(&PathElement::new(vec![(ax0 - 5, y), (ax0, y)], black)).map_err(e)?;
        draw_text(&root, l, (ax0 - 8 - text_width(l, 1), y - 4), 1, &black)?;
    }
    let xl = clip(&chart.x_label, ((ax1 - ax0) / 8) as usize);
    draw_text(&root, &xl, ((ax0 + ax1 - text_width(&xl, 1)) / 2, h - 18), 1, &black)?;
    if !chart.y_label.is_empty() {
        let yl = clip(&chart.y_label, ((ay1 - ay0) / 8) as usize);
        draw_text_up(&root, &yl, (8, (ay0 + ay1 + text_width(&yl, 1)) / 2), &black)?;
    }
    // Legend: one row per series, right of the plot area.
    let lx = ax1 + 16;
    for (k, (s, l)) in chart.series.iter().zip(&legend).enumerate() {
        let y = ay0 + 8 + 16 * k as i32;
        let c = color(s.color);
        if chart.kind == ChartKind::Line {
            for piece in styled_pieces(s.style, (lx, y), (lx + SAMPLE, y)) {
                root.draw(&PathElement::new(piece.to_vec(), c.stroke_width(2))).map_err(e)?;
            }
        }
        if chart.kind == ChartKind::Points || chart.markers {
            marker(&root, s.style, (lx + SAMPLE / 2, y), c)?;
        }
        draw_text(&root, l, (lx + SAMPLE + 8, y - 4), 1, &black)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_cover_the_piece_in_order() {
        let p = styled_pieces(1, (0, 0), (26, 0));
        assert_eq!(p, vec![[(0, 0), (8, 0)], [(13, 0), (21, 0)]]);
        let p = styled_pieces(1, (0, 0), (0, 30));
        assert_eq!(p, vec![[(0, 0), (0, 8)], [(0, 13), (0, 21)], [(0, 26), (0, 30)]]);
        assert_eq!(styled_pieces(0, (0, 0), (3, 4)), vec![[(0, 0), (3, 4)]]);
    }

    #[test]
    fn clip_keeps_short_text() {
        assert_eq!(clip("depth [mm]", 20), "depth [mm]");
        assert_eq!(clip("abcdefghij", 6), "abc...");
    }
}
