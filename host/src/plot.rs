//! PNG plots of recorded signals against time, behind `seedsim plot` and `seedsim run`: one
//! file per signal, `RUN_DIR/plots/<signal>.png`, drawn with plotters' bitmap backend.
//!
//! Plotters draws text only through system fonts (`ttf`) or a registered font file
//! (`ab_glyph`); neither is assumed here. Titles, tick labels and the axis label are drawn
//! instead from the 8×8 public-domain glyphs of the `font8x8` crate, pixel by pixel, so a
//! machine without any font renders the same picture. The output is a pure function of the
//! data: the same samples give byte-identical PNGs.
//!
//! Every chart is drawn by [`chart::draw`]; [`csv_chart`] makes one from any CSV's columns
//! (`seedsim plot --csv`, used by the examples' sweep scripts for their comparison tables).

pub mod chart;
pub mod csv_chart;

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use self::chart::{Chart, ChartKind, Series};
use crate::results::{read_csv, ResultsError, RUN_JSON, SIGNALS_CSV, SIGNALS_PARTIAL_CSV};

/// The folder under a run folder that plots go to.
pub const PLOTS_DIR: &str = "plots";
/// Picture size \[px\].
pub const SIZE: (u32, u32) = (800, 480);

/// An error of plotting.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// The run folder has no signals CSV.
    #[error("{dir}: no {SIGNALS_CSV} or {SIGNALS_PARTIAL_CSV} (not a run folder?)")]
    NoSignals {
        /// The folder.
        dir: PathBuf,
    },
    /// The signals CSV could not be read.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// A signal asked for was not recorded.
    #[error("--signals: '{name}' was not recorded{hint} (recorded: {recorded})")]
    UnknownSignal {
        /// The name asked for.
        name: String,
        /// Close names, as text.
        hint: String,
        /// The recorded signals.
        recorded: String,
    },
    /// A file could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Drawing failed.
    #[error("{path}: cannot draw the plot: {message}")]
    Draw {
        /// The file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
}

/// The signals CSV of a run folder: `signals.csv`, else `signals.partial.csv`.
pub fn signals_file(dir: &Path) -> Option<PathBuf> {
    [SIGNALS_CSV, SIGNALS_PARTIAL_CSV].iter().map(|n| dir.join(n)).find(|p| p.is_file())
}

/// The file name of a signal's plot: the signal name with anything but letters, digits, '.',
/// '-' and '_' replaced by '_', then `.png`.
pub fn file_name(signal: &str) -> String {
    let s: String = signal
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') { c } else { '_' })
        .collect();
    format!("{s}.png")
}

/// The signals a run's plots show by default: the `[output] signals` of the system that
/// produced it (from its run.json), when it can be read and lists any; else every recorded one.
pub fn main_signals(dir: &Path, recorded: &[String]) -> Vec<String> {
    let listed = std::fs::read_to_string(dir.join(RUN_JSON))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|j| j["system_file"].as_str().map(PathBuf::from))
        .and_then(|p| crate::system::System::load(p).ok())
        .map(|s| s.output.signals)
        .unwrap_or_default();
    let listed: Vec<String> = listed.into_iter().filter(|s| recorded.contains(s)).collect();
    if listed.is_empty() {
        recorded.to_vec()
    } else {
        listed
    }
}

/// Writes `DIR/plots/<signal>.png` for each of `signals` (default: [`main_signals`]) from the
/// run's signals CSV (other files in `DIR/plots/` are left alone). Returns the files written,
/// in the order of `signals`.
pub fn plot_run_dir(dir: &Path, signals: Option<&[String]>) -> Result<Vec<PathBuf>, PlotError> {
    let csv = signals_file(dir).ok_or_else(|| PlotError::NoSignals { dir: dir.to_owned() })?;
    let (header, rows) = read_csv(&csv)?;
    let recorded: Vec<String> = header.iter().skip(1).cloned().collect();
    let chosen = match signals {
        Some(list) => {
            for name in list {
                if !recorded.contains(name) {
                    let close = crate::suggest::close_names(name, recorded.iter().map(String::as_str), 3);
                    return Err(PlotError::UnknownSignal {
                        name: name.clone(),
                        hint: if close.is_empty() {
                            String::new()
                        } else {
                            format!("; close names: {}", close.join(", "))
                        },
                        recorded: recorded.join(", "),
                    });
                }
            }
            list.to_vec()
        }
        None => main_signals(dir, &recorded),
    };
    let out = dir.join(PLOTS_DIR);
    std::fs::create_dir_all(&out).map_err(|source| PlotError::Io { path: out.clone(), source })?;
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let mut written = Vec::new();
    for name in &chosen {
        let k = header.iter().position(|h| h == name).expect("checked above");
        let values: Vec<f64> = rows.iter().map(|r| r[k]).collect();
        let path = out.join(file_name(name));
        plot_signal(&path, name, &times, &values)?;
        written.push(path);
    }
    Ok(written)
}

/// Ticks of an axis: the range shown and the tick values (multiples of 1, 2 or 5 × 10^n).
#[derive(Clone, Debug, PartialEq)]
pub struct Ticks {
    /// Lower end of the axis.
    pub lo: f64,
    /// Upper end of the axis.
    pub hi: f64,
    /// Spacing of the ticks.
    pub step: f64,
    /// The tick values.
    pub values: Vec<f64>,
}

impl Ticks {
    /// About `target` ticks over `[lo, hi]`; `widen` moves the ends out to whole ticks. A
    /// range of zero width is widened to ±10% of the value (±1 around 0); non-finite ends give
    /// `[0, 1]`.
    pub fn new(lo: f64, hi: f64, target: usize, widen: bool) -> Self {
        let (mut lo, mut hi) = if lo.is_finite() && hi.is_finite() && lo <= hi { (lo, hi) } else { (0.0, 1.0) };
        if hi - lo <= 1e-12 * lo.abs().max(hi.abs()) {
            let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
            lo -= d;
            hi += d;
        }
        let raw = (hi - lo) / target.max(1) as f64;
        let mag = 10f64.powf(raw.log10().floor());
        let norm = raw / mag;
        let step = mag
            * if norm < 1.5 {
                1.0
            } else if norm < 3.0 {
                2.0
            } else if norm < 7.0 {
                5.0
            } else {
                10.0
            };
        let (k0, k1) = if widen {
            let (k0, k1) = ((lo / step).floor(), (hi / step).ceil());
            lo = k0 * step;
            hi = k1 * step;
            (k0, k1)
        } else {
            ((lo / step - 1e-9).ceil(), (hi / step + 1e-9).floor())
        };
        let values = (k0 as i64..=k1 as i64).map(|k| k as f64 * step).collect();
        Self { lo, hi, step, values }
    }

    /// The label of a tick value: as many decimals as the step needs, or scientific notation
    /// for very large or small numbers; never "-0".
    pub fn label(&self, v: f64) -> String {
        let big = self.values.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let s = if big >= 1e6 || (big > 0.0 && big < 1e-3) {
            let digits = ((big.log10().floor() - self.step.log10().floor()).max(0.0) as usize).min(6);
            format!("{v:.digits$e}")
        } else {
            let decimals = (-self.step.log10().floor()).max(0.0) as usize;
            format!("{v:.decimals$}")
        };
        if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.' || c == 'e') && s.starts_with('-') {
            s[1..].to_owned()
        } else {
            s
        }
    }
}

/// Width of a text in pixels at `scale`.
pub(crate) fn text_width(text: &str, scale: i32) -> i32 {
    text.chars().count() as i32 * 8 * scale
}

/// Draws `text` with its top-left corner at `(x, y)`, each glyph pixel a `scale`×`scale`
/// square (characters outside ASCII are drawn as '?').
pub(crate) fn draw_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    (x, y): (i32, i32),
    scale: i32,
    color: &RGBColor,
) -> Result<(), String> {
    for (i, c) in text.chars().enumerate() {
        let code = if c.is_ascii() { c as usize } else { '?' as usize };
        let glyph = font8x8::legacy::BASIC_LEGACY[code];
        let gx = x + i as i32 * 8 * scale;
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8 {
                if bits >> col & 1 == 1 {
                    let (px, py) = (gx + col * scale, y + row as i32 * scale);
                    for dy in 0..scale {
                        for dx in 0..scale {
                            area.draw_pixel((px + dx, py + dy), color).map_err(|e| e.to_string())?;
                        }
                    }
                }
            }
        }
    }
    Ok(())
}

/// Writes the PNG of one signal `values` against `times` \[s\] to `path`. Non-finite values
/// break the line.
pub fn plot_signal(path: &Path, name: &str, times: &[f64], values: &[f64]) -> Result<(), PlotError> {
    let chart = Chart {
        title: name.to_owned(),
        x_label: "time [s]".to_owned(),
        y_label: String::new(),
        series: vec![Series {
            label: name.to_owned(),
            points: times.iter().copied().zip(values.iter().copied()).collect(),
            color: 0,
            style: 0,
        }],
        kind: ChartKind::Line,
        markers: false,
    };
    chart::write_png(path, &chart)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_numbers() {
        let t = Ticks::new(0.0, 0.4, 8, false);
        assert_eq!(t.step, 0.05);
        assert_eq!(t.values.len(), 9);
        assert_eq!(t.label(t.values[3]), "0.15");
        let t = Ticks::new(-0.013, 0.021, 6, true);
        assert_eq!((t.lo, t.hi, t.step), (-0.015, 0.025, 0.005));
        assert_eq!(t.label(-0.0), "0.000");
        let t = Ticks::new(16700.0, 16700.0, 6, true);
        assert!(t.lo < 16700.0 && t.hi > 16700.0);
        let t = Ticks::new(1e7, 3e7, 6, true);
        assert_eq!(t.label(2e7), "2.0e7");
        let t = Ticks::new(f64::NAN, 1.0, 6, true);
        assert_eq!((t.lo, t.hi), (0.0, 1.0));
    }

    #[test]
    fn a_plot_is_byte_identical_for_the_same_data() {
        let dir = tempfile::tempdir().unwrap();
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.01).collect();
        let v: Vec<f64> = t.iter().map(|t| (6.0 * t).sin() * 1e-3).collect();
        let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
        plot_signal(&a, "mbd.roller.pos.z", &t, &v).unwrap();
        plot_signal(&b, "mbd.roller.pos.z", &t, &v).unwrap();
        let bytes = std::fs::read(&a).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(bytes, std::fs::read(&b).unwrap());
        plot_signal(&b, "constant", &[0.0], &[f64::NAN]).unwrap();
        assert_eq!(file_name("dem.roller force/z"), "dem.roller_force_z.png");
    }
}
