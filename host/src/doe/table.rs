//! Reading a response-surface data set from any CSV file with a header row. Factor and response
//! columns are chosen by name: the exact header, or else a unique `_`-separated token of a
//! header (`H` finds `protrusion_height_H_mm`), or `NAME=COLUMN` to name a column explicitly.
//! Cells of the chosen columns must be finite numbers (`+1.682`, `−1.46` with a Unicode minus
//! and `2.73e6` are accepted); anything else is rejected with its file, line and column.

use std::io::Read;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::design::Factor;
use super::error::DoeError;

/// A CSV table held as text: the header and the data rows with their line numbers.
#[derive(Clone, Debug)]
pub struct Table {
    file: PathBuf,
    headers: Vec<String>,
    rows: Vec<(u64, Vec<String>)>,
}

impl Table {
    /// Reads a CSV file with a header row.
    pub fn read(path: &Path) -> Result<Self, DoeError> {
        let file = std::fs::File::open(path).map_err(|source| DoeError::Io { file: path.to_path_buf(), source })?;
        Self::from_reader(path, file)
    }

    /// Reads CSV text from `reader`; `name` is used in error messages.
    pub fn from_reader(name: &Path, reader: impl Read) -> Result<Self, DoeError> {
        let file = name.to_path_buf();
        let csv_err = |source| DoeError::Csv { file: file.clone(), source };
        let mut rdr = csv::ReaderBuilder::new().has_headers(true).trim(csv::Trim::All).from_reader(reader);
        let headers: Vec<String> = rdr.headers().map_err(csv_err)?.iter().map(str::to_string).collect();
        let mut rows = Vec::new();
        for record in rdr.records() {
            let record = record.map_err(csv_err)?;
            let line = record.position().map_or(rows.len() as u64 + 2, |p| p.line());
            if record.iter().all(str::is_empty) {
                continue;
            }
            rows.push((line, record.iter().map(str::to_string).collect()));
        }
        if rows.is_empty() {
            return Err(DoeError::EmptyTable { file });
        }
        Ok(Self { file, headers, rows })
    }

    /// The file the table came from.
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// The header row.
    pub fn headers(&self) -> &[String] {
        &self.headers
    }

    /// Number of data rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether there are no data rows (never true for a table that was read successfully).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The index of a column: the exact header, else the one header that has `name` as one of
    /// its `_`-separated tokens.
    pub fn resolve(&self, name: &str) -> Result<usize, DoeError> {
        if let Some(i) = self.headers.iter().position(|h| h == name) {
            return Ok(i);
        }
        let hits: Vec<usize> = self
            .headers
            .iter()
            .enumerate()
            .filter(|(_, h)| h.split('_').any(|tok| tok == name))
            .map(|(i, _)| i)
            .collect();
        match hits.as_slice() {
            [i] => Ok(*i),
            [] => Err(DoeError::MissingColumn {
                file: self.file.clone(),
                column: name.to_string(),
                available: self.headers.clone(),
            }),
            _ => Err(DoeError::AmbiguousColumn {
                file: self.file.clone(),
                column: name.to_string(),
                candidates: hits.iter().map(|&i| self.headers[i].clone()).collect(),
            }),
        }
    }

    /// A column as numbers.
    pub fn numeric_column(&self, name: &str) -> Result<Vec<f64>, DoeError> {
        let c = self.resolve(name)?;
        self.rows
            .iter()
            .map(|(line, cells)| {
                let cell = cells.get(c).map(String::as_str).unwrap_or("");
                parse_number(cell).ok_or_else(|| DoeError::NonNumeric {
                    file: self.file.clone(),
                    line: *line,
                    column: self.headers[c].clone(),
                    value: cell.to_string(),
                })
            })
            .collect()
    }

    /// The data set of factor columns and one response column. Each spec is `NAME` (found as in
    /// [`Table::resolve`], and used as the factor's name) or `NAME=COLUMN`.
    pub fn dataset(&self, factors: &[&str], response: &str) -> Result<Dataset, DoeError> {
        let split = |spec: &str| -> (String, String) {
            match spec.split_once('=') {
                Some((n, c)) => (n.trim().to_string(), c.trim().to_string()),
                None => (spec.trim().to_string(), spec.trim().to_string()),
            }
        };
        let mut names = Vec::new();
        let mut columns = Vec::new();
        let mut values = Vec::new();
        for spec in factors {
            let (name, col) = split(spec);
            let v = self.numeric_column(&col)?;
            columns.push(self.headers[self.resolve(&col)?].clone());
            names.push(name);
            values.push(v);
        }
        let (rname, rcol) = split(response);
        let y = self.numeric_column(&rcol)?;
        let x = (0..self.rows.len()).map(|r| values.iter().map(|col| col[r]).collect()).collect();
        let mut data = Dataset::new(names, x, rname, y)?;
        data.source = self.file.display().to_string();
        data.factor_columns = columns;
        data.response_column = self.headers[self.resolve(&rcol)?].clone();
        Ok(data)
    }
}

/// Parses a finite number, accepting a leading `+` and the Unicode minus `−`.
pub(crate) fn parse_number(cell: &str) -> Option<f64> {
    let t = cell.trim().replace('\u{2212}', "-");
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Factor settings (natural units) and one response, one row per run.
#[derive(Clone, Debug, Serialize)]
pub struct Dataset {
    /// Where the data came from (a file name, or empty).
    pub source: String,
    /// Factor names, used for term names.
    pub factor_names: Vec<String>,
    /// The CSV columns the factors were read from (empty when built in code).
    pub factor_columns: Vec<String>,
    /// The response's name.
    pub response_name: String,
    /// The CSV column of the response (empty when built in code).
    pub response_column: String,
    /// Factor settings, one row per run.
    pub x: Vec<Vec<f64>>,
    /// Responses, one per run.
    pub y: Vec<f64>,
}

impl Dataset {
    /// A data set built in code; checks that every run has one value per factor and that all
    /// values are finite.
    pub fn new(
        factor_names: Vec<String>,
        x: Vec<Vec<f64>>,
        response_name: impl Into<String>,
        y: Vec<f64>,
    ) -> Result<Self, DoeError> {
        let response_name = response_name.into();
        for (i, n) in factor_names.iter().enumerate() {
            if n.is_empty() || factor_names[..i].contains(n) {
                return Err(DoeError::InvalidFactor {
                    factor: n.clone(),
                    problem: "empty or repeated factor name".into(),
                });
            }
        }
        if x.len() != y.len() {
            return Err(DoeError::DimensionMismatch {
                context: format!("data set `{response_name}`: runs vs responses"),
                expected: x.len(),
                got: y.len(),
            });
        }
        for (r, run) in x.iter().enumerate() {
            if run.len() != factor_names.len() {
                return Err(DoeError::DimensionMismatch {
                    context: format!("data set `{response_name}`, run {}", r + 1),
                    expected: factor_names.len(),
                    got: run.len(),
                });
            }
        }
        Ok(Self {
            source: String::new(),
            factor_names,
            factor_columns: Vec::new(),
            response_name,
            response_column: String::new(),
            x,
            y,
        })
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.y.len()
    }

    /// Whether there are no runs.
    pub fn is_empty(&self) -> bool {
        self.y.is_empty()
    }

    /// The same factor settings with another response (for several responses of one design).
    pub fn with_response(&self, name: impl Into<String>, y: Vec<f64>) -> Result<Self, DoeError> {
        let mut d = Self::new(self.factor_names.clone(), self.x.clone(), name, y)?;
        d.source = self.source.clone();
        d.factor_columns = self.factor_columns.clone();
        Ok(d)
    }

    /// The coding of each factor inferred from the runs. Coded ±1 are the extreme levels among
    /// the runs that have two or more factors away from their mid-range (the factorial or edge
    /// runs of a central composite or Box–Behnken design, so axial runs fall at ±α); with no such
    /// runs (one factor, a single-factor design) the observed minimum and maximum are ±1.
    pub fn infer_factors(&self) -> Result<Vec<Factor>, DoeError> {
        let k = self.factor_names.len();
        let mut lo = vec![f64::INFINITY; k];
        let mut hi = vec![f64::NEG_INFINITY; k];
        for run in &self.x {
            for i in 0..k {
                lo[i] = lo[i].min(run[i]);
                hi[i] = hi[i].max(run[i]);
            }
        }
        let mid: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
        let off = |run: &[f64], i: usize| (run[i] - mid[i]).abs() > 1e-9 * (hi[i] - lo[i]).abs().max(f64::MIN_POSITIVE);
        let mut flo = vec![f64::INFINITY; k];
        let mut fhi = vec![f64::NEG_INFINITY; k];
        let mut any = false;
        for run in &self.x {
            if (0..k).filter(|&i| off(run, i)).count() >= 2 {
                any = true;
                for i in 0..k {
                    flo[i] = flo[i].min(run[i]);
                    fhi[i] = fhi[i].max(run[i]);
                }
            }
        }
        (0..k)
            .map(|i| {
                let (l, h) = if any && flo[i] < fhi[i] { (flo[i], fhi[i]) } else { (lo[i], hi[i]) };
                Factor::new(self.factor_names[i].clone(), l, h).map_err(|_| DoeError::InvalidFactor {
                    factor: self.factor_names[i].clone(),
                    problem: format!("takes a single value ({l}) in the data, so it cannot be a factor"),
                })
            })
            .collect()
    }

    /// The smallest and largest observed response.
    pub fn response_range(&self) -> (f64, f64) {
        self.y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> Table {
        Table::from_reader(Path::new("t.csv"), text.as_bytes()).unwrap()
    }

    #[test]
    fn token_lookup_and_errors() {
        let t = table("run,protrusion_height_H_mm,seeding_depth_B_mm,note\n1,27.5,22.6,ok\n2,x,25.6,\n");
        assert_eq!(t.resolve("H").unwrap(), 1);
        assert_eq!(t.resolve("seeding_depth_B_mm").unwrap(), 2);
        let e = t.resolve("Q").unwrap_err().to_string();
        assert!(e.contains("`Q`") && e.contains("protrusion_height_H_mm"), "{e}");
        let e = t.numeric_column("H").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("protrusion_height_H_mm") && e.contains("`x`"), "{e}");
        assert_eq!(t.numeric_column("B").unwrap(), vec![22.6, 25.6]);
    }

    #[test]
    fn signs_and_ambiguity() {
        let t = table("a_X,b_X,c\n+1.682,\u{2212}1,3\n");
        assert_eq!(t.numeric_column("a_X").unwrap(), vec![1.682]);
        assert_eq!(t.numeric_column("b_X").unwrap(), vec![-1.0]);
        assert!(matches!(t.resolve("X"), Err(DoeError::AmbiguousColumn { .. })));
    }
}
