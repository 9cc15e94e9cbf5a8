//! `seedsim plot --csv`: a chart of any columns of a CSV file (a header row, then rows), one
//! series per y column and, with group columns, per distinct group value, in the order they
//! first appear. Axis labels come from the column headers, whose units are written in
//! brackets (`depth_ours [mm]`). An empty cell (or `nan`) is a missing value: that point is
//! left out; any other cell of an x or y column must be a number.

use std::path::{Path, PathBuf};

use super::chart::{write_png, Chart, ChartKind, Series};
use super::PlotError;

/// What to draw from a CSV.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvChart {
    /// The x column.
    pub x: String,
    /// The y columns (one series each, per group).
    pub y: Vec<String>,
    /// Columns whose values split the rows into groups (none: one group).
    pub group: Vec<String>,
    /// Lines (with markers) or markers only.
    pub kind: ChartKind,
    /// Title (default: the CSV file's name without extension).
    pub title: Option<String>,
    /// x-axis label (default: the x column's header).
    pub x_label: Option<String>,
    /// y-axis label (default: from the y headers, see [`y_label`]).
    pub y_label: Option<String>,
}

/// An error of reading a CSV into a chart.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CsvChartError {
    /// The file could not be read as CSV.
    #[error("{path}: {source}")]
    Csv {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: csv::Error,
    },
    /// No header row, or no data rows.
    #[error("{path}: {what}")]
    Empty {
        /// The file.
        path: PathBuf,
        /// "no header row" or "no data rows".
        what: &'static str,
    },
    /// A column asked for is not in the header.
    #[error("{path}: no column '{column}' (given to {option}){hint}; columns: {columns}")]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The option naming it (--x, --y, --group).
        option: &'static str,
        /// The column asked for.
        column: String,
        /// Close names, as text.
        hint: String,
        /// The header's columns.
        columns: String,
    },
    /// A cell of an x or y column is not a number.
    #[error("{path}: line {line}, column '{column}': '{value}' is not a number")]
    NotNumeric {
        /// The file.
        path: PathBuf,
        /// The line of the file (the header is line 1).
        line: u64,
        /// The column.
        column: String,
        /// The cell.
        value: String,
    },
    /// Every y cell (or every x cell) is missing.
    #[error("{path}: no point to draw: every row misses {columns}")]
    NoPoints {
        /// The file.
        path: PathBuf,
        /// The columns, as text.
        columns: String,
    },
    /// --y named no column.
    #[error("--y: name at least one column")]
    NoY,
    /// Drawing or writing failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

/// The unit of a header, the text in its last `[...]` (`depth_ours [mm]` → `mm`).
pub fn unit_of(header: &str) -> Option<&str> {
    let h = header.trim_end();
    let open = h.rfind('[')?;
    h.ends_with(']').then(|| h[open + 1..h.len() - 1].trim())
}

/// A header without its unit (`depth_ours [mm]` → `depth_ours`).
pub fn stem_of(header: &str) -> &str {
    match unit_of(header) {
        Some(_) => header[..header.rfind('[').expect("unit_of found it")].trim_end(),
        None => header.trim(),
    }
}

/// The default y-axis label of `columns`: their stems joined by ", ", then their units in
/// brackets (distinct units joined by ", "), e.g. `depth_ours, depth_paper [mm]`.
pub fn y_label(columns: &[String]) -> String {
    let mut stems: Vec<&str> = Vec::new();
    let mut units: Vec<&str> = Vec::new();
    for c in columns {
        let s = stem_of(c);
        if !stems.contains(&s) {
            stems.push(s);
        }
        if let Some(u) = unit_of(c) {
            if !units.contains(&u) {
                units.push(u);
            }
        }
    }
    let stems = stems.join(", ");
    if units.is_empty() {
        stems
    } else {
        format!("{stems} [{}]", units.join(", "))
    }
}

/// A cell as a number: `Ok(None)` for a missing value (empty, `nan`, `NaN`).
fn number(cell: &str) -> Result<Option<f64>, ()> {
    let c = cell.trim();
    if c.is_empty() || c.eq_ignore_ascii_case("nan") {
        return Ok(None);
    }
    c.parse::<f64>().map(Some).map_err(|_| ())
}

/// Reads `path` and builds the chart `spec` asks for.
pub fn read_chart(path: &Path, spec: &CsvChart) -> Result<Chart, CsvChartError> {
    if spec.y.is_empty() {
        return Err(CsvChartError::NoY);
    }
    let csv_err = |source| CsvChartError::Csv { path: path.to_owned(), source };
    let mut reader = csv::ReaderBuilder::new().has_headers(true).from_path(path).map_err(csv_err)?;
    let header: Vec<String> = reader.headers().map_err(csv_err)?.iter().map(|h| h.trim().to_owned()).collect();
    if header.iter().all(|h| h.is_empty()) {
        return Err(CsvChartError::Empty { path: path.to_owned(), what: "no header row" });
    }
    let find = |option: &'static str, column: &str| {
        header.iter().position(|h| h == column.trim()).ok_or_else(|| {
            let close = crate::suggest::close_names(column, header.iter().map(String::as_str), 3);
            CsvChartError::MissingColumn {
                path: path.to_owned(),
                option,
                column: column.to_owned(),
                hint: if close.is_empty() { String::new() } else { format!("; close names: {}", close.join(", ")) },
                columns: header.join(", "),
            }
        })
    };
    let xi = find("--x", &spec.x)?;
    let yi: Vec<usize> = spec.y.iter().map(|c| find("--y", c)).collect::<Result<_, _>>()?;
    let gi: Vec<usize> = spec.group.iter().map(|c| find("--group", c)).collect::<Result<_, _>>()?;

    // Per group value (in the order of first appearance): per y column, its points.
    let mut groups: Vec<(Vec<String>, Vec<Vec<(f64, f64)>>)> = Vec::new();
    let mut rows = 0usize;
    for record in reader.records() {
        let record = record.map_err(csv_err)?;
        rows += 1;
        let line = record.position().map_or(rows as u64 + 1, |p| p.line());
        let cell = |i: usize| record.get(i).unwrap_or("");
        let num = |i: usize| {
            number(cell(i)).map_err(|()| CsvChartError::NotNumeric {
                path: path.to_owned(),
                line,
                column: header[i].clone(),
                value: cell(i).to_owned(),
            })
        };
        let x = num(xi)?;
        let ys: Vec<Option<f64>> = yi.iter().map(|&i| num(i)).collect::<Result<_, _>>()?;
        let key: Vec<String> = gi.iter().map(|&i| cell(i).trim().to_owned()).collect();
        let k = match groups.iter().position(|(g, _)| *g == key) {
            Some(k) => k,
            None => {
                groups.push((key, vec![Vec::new(); yi.len()]));
                groups.len() - 1
            }
        };
        if let Some(x) = x {
            for (j, y) in ys.into_iter().enumerate() {
                if let Some(y) = y {
                    groups[k].1[j].push((x, y));
                }
            }
        }
    }
    if rows == 0 {
        return Err(CsvChartError::Empty { path: path.to_owned(), what: "no data rows" });
    }
    if groups.iter().all(|(_, per_y)| per_y.iter().all(Vec::is_empty)) {
        let mut cols = vec![format!("'{}'", header[xi])];
        cols.extend(yi.iter().map(|&i| format!("'{}'", header[i])));
        return Err(CsvChartError::NoPoints {
            path: path.to_owned(),
            columns: format!("{} or all of {}", cols[0], cols[1..].join(", ")),
        });
    }

    let mut series = Vec::new();
    for (g, (key, per_y)) in groups.into_iter().enumerate() {
        // "soil = sandy", "speed = 1 km/h": a group column's stem, its value and its unit.
        let group_text: Vec<String> = gi
            .iter()
            .zip(&key)
            .map(|(&i, v)| match unit_of(&header[i]) {
                Some(u) => format!("{} = {v} {u}", stem_of(&header[i])),
                None => format!("{} = {v}", header[i]),
            })
            .collect();
        for (j, mut points) in per_y.into_iter().enumerate() {
            if spec.kind == ChartKind::Line {
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
            // The y column's name without its unit (the y axis shows the units).
            let mut label =
                if yi.len() > 1 || gi.is_empty() { vec![stem_of(&header[yi[j]]).to_owned()] } else { Vec::new() };
            label.extend(group_text.iter().cloned());
            // Colour per group and style per y column (ours solid, the paper's dashed); without
            // groups, a colour per y column too.
            let color = if gi.is_empty() { j } else { g };
            series.push(Series { label: label.join(", "), points, color, style: j });
        }
    }
    let ys: Vec<String> = yi.iter().map(|&i| header[i].clone()).collect();
    Ok(Chart {
        title: spec
            .title
            .clone()
            .unwrap_or_else(|| path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()),
        x_label: spec.x_label.clone().unwrap_or_else(|| header[xi].clone()),
        y_label: spec.y_label.clone().unwrap_or_else(|| y_label(&ys)),
        series,
        kind: spec.kind,
        markers: true,
    })
}

/// Reads `csv` and writes its chart to `out` (a PNG).
pub fn plot_csv(csv: &Path, spec: &CsvChart, out: &Path) -> Result<(), CsvChartError> {
    let chart = read_chart(csv, spec)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io { path: dir.to_owned(), source })?;
    }
    Ok(write_png(out, &chart)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_and_stems_come_from_the_header() {
        assert_eq!(unit_of("depth_ours [mm]"), Some("mm"));
        assert_eq!(stem_of("depth_ours [mm]"), "depth_ours");
        assert_eq!(unit_of("soil"), None);
        assert_eq!(stem_of(" soil "), "soil");
        let cols = ["depth_ours [mm]".to_owned(), "depth_paper [mm]".to_owned()];
        assert_eq!(y_label(&cols), "depth_ours, depth_paper [mm]");
        assert_eq!(y_label(&["M [g]".to_owned(), "CV [%]".to_owned()]), "M, CV [g, %]");
    }

    #[test]
    fn series_per_y_column_and_group_in_order_of_appearance() {
        let dir = tempfile::tempdir().unwrap();
        let csv = dir.path().join("t.csv");
        std::fs::write(&csv, "soil,v [km/h],F_ours [N],F_paper [N]\nsand,3,30,\nclay,1,5,6\nsand,1,10,12\nclay,3,,8\n")
            .unwrap();
        let spec = CsvChart {
            x: "v [km/h]".into(),
            y: vec!["F_ours [N]".into(), "F_paper [N]".into()],
            group: vec!["soil".into()],
            kind: ChartKind::Line,
            title: None,
            x_label: None,
            y_label: None,
        };
        let c = read_chart(&csv, &spec).unwrap();
        let labels: Vec<&str> = c.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(
            labels,
            ["F_ours, soil = sand", "F_paper, soil = sand", "F_ours, soil = clay", "F_paper, soil = clay"]
        );
        // Sorted by x for lines; missing cells left out.
        assert_eq!(c.series[0].points, [(1.0, 10.0), (3.0, 30.0)]);
        assert_eq!(c.series[1].points, [(1.0, 12.0)]);
        assert_eq!(c.series[2].points, [(1.0, 5.0)]);
        assert_eq!(c.series[3].points, [(1.0, 6.0), (3.0, 8.0)]);
        // A colour per group, a style per y column.
        let cs: Vec<(usize, usize)> = c.series.iter().map(|s| (s.color, s.style)).collect();
        assert_eq!(cs, [(0, 0), (0, 1), (1, 0), (1, 1)]);
        assert_eq!(
            (c.title.as_str(), c.x_label.as_str(), c.y_label.as_str()),
            ("t", "v [km/h]", "F_ours, F_paper [N]")
        );
        // Points keep the file's order.
        let c = read_chart(&csv, &CsvChart { kind: ChartKind::Points, group: vec![], ..spec }).unwrap();
        assert_eq!(c.series[0].points, [(3.0, 30.0), (1.0, 5.0), (1.0, 10.0)]);
        assert_eq!(c.series[0].label, "F_ours");
    }

    #[test]
    fn cells_missing_or_numbers() {
        assert_eq!(number(" 1.5e3 "), Ok(Some(1500.0)));
        assert_eq!(number(""), Ok(None));
        assert_eq!(number("NaN"), Ok(None));
        assert_eq!(number("-"), Err(()));
    }
}
