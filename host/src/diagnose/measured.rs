//! The measurements: a CSV with, per trial, the conditions (one column per catalog condition),
//! the measured responses (one column per catalog response measured), their standard
//! uncertainty (`NAME_std`, or replicate rows: the pooled within-condition standard deviation),
//! an optional `group` label (site, day, campaign) and an optional `trial` label.
//!
//! ```text
//! trial,group,speed,moisture,force,force_std,arm,arm_std
//! 1,siteA,0.8,10,-301.2,2.0,0.000268,0.0001
//! ```
//!
//! Every problem names the file, the line and the column.

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::catalog::Catalog;
use super::error::{io, DiagnoseError};

/// One trial.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Trial {
    /// Its line in the file (1 = the header).
    pub line: usize,
    /// Its label (`trial` column, else the line).
    pub label: String,
    /// Its group (`group` column, else "").
    pub group: String,
    /// The conditions, catalog order.
    pub conditions: Vec<f64>,
    /// The measured values, one per measured response.
    pub values: Vec<f64>,
    /// Their standard uncertainties.
    pub std: Vec<f64>,
}

/// The measurements of one file.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Measured {
    /// The file.
    pub path: PathBuf,
    /// The measured responses, catalog order.
    pub responses: Vec<String>,
    /// Their index in the catalog's responses.
    pub response_index: Vec<usize>,
    /// The trials, file order.
    pub trials: Vec<Trial>,
}

impl Measured {
    /// Reads the measurements of `path` against the catalog.
    pub fn read(path: &Path, catalog: &Catalog) -> Result<Self, DiagnoseError> {
        let text = std::fs::read_to_string(path).map_err(io(path))?;
        Self::parse(&text, path, catalog)
    }

    /// Parses measurements read from `path`.
    pub fn parse(text: &str, path: &Path, catalog: &Catalog) -> Result<Self, DiagnoseError> {
        let err = |line: Option<usize>, column: Option<&str>, message: String| DiagnoseError::Measured {
            path: path.to_owned(),
            line,
            column: column.map(str::to_owned),
            message,
        };
        let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).flexible(false).from_reader(text.as_bytes());
        let header: Vec<String> =
            reader.headers().map_err(|e| err(Some(1), None, e.to_string()))?.iter().map(str::to_owned).collect();
        let find = |name: &str| header.iter().position(|h| h == name);
        for (k, h) in header.iter().enumerate() {
            if header[..k].contains(h) {
                return Err(err(Some(1), Some(h), "the column appears twice".into()));
            }
            let known = h == "group"
                || h == "trial"
                || catalog.conditions.iter().any(|c| &c.name == h)
                || catalog.responses.iter().any(|r| &r.name == h || format!("{}_std", r.name) == *h);
            if !known {
                let mut names: Vec<String> = vec!["trial".into(), "group".into()];
                names.extend(catalog.condition_names());
                for r in &catalog.responses {
                    names.push(r.name.clone());
                    names.push(format!("{}_std", r.name));
                }
                let close = crate::suggest::close_names(h, names.iter().map(String::as_str), 3);
                let hint =
                    if close.is_empty() { String::new() } else { format!(" (did you mean {}?)", close.join(", ")) };
                return Err(err(
                    Some(1),
                    Some(h),
                    format!(
                        "not a condition, response, NAME_std, group or trial of the catalog {}{hint}",
                        catalog.path.display()
                    ),
                ));
            }
        }
        let mut cond_cols = Vec::new();
        for c in &catalog.conditions {
            cond_cols.push(find(&c.name).ok_or_else(|| {
                err(
                    Some(1),
                    None,
                    format!(
                        "no column '{}' (a condition of the catalog; the header has {})",
                        c.name,
                        header.join(", ")
                    ),
                )
            })?);
        }
        let (mut responses, mut response_index, mut value_cols, mut std_cols) = (vec![], vec![], vec![], vec![]);
        for (i, r) in catalog.responses.iter().enumerate() {
            if let Some(k) = find(&r.name) {
                responses.push(r.name.clone());
                response_index.push(i);
                value_cols.push(k);
                std_cols.push(find(&format!("{}_std", r.name)));
            } else if find(&format!("{}_std", r.name)).is_some() {
                return Err(err(
                    Some(1),
                    Some(&format!("{}_std", r.name)),
                    format!("an uncertainty without the column '{}'", r.name),
                ));
            }
        }
        if responses.is_empty() {
            return Err(err(
                Some(1),
                None,
                format!("no response column (the catalog's: {})", catalog.response_names().join(", ")),
            ));
        }
        let (group_col, trial_col) = (find("group"), find("trial"));
        let mut trials = Vec::new();
        for (n, record) in reader.records().enumerate() {
            let line = n + 2;
            let record = record.map_err(|e| err(Some(line), None, e.to_string()))?;
            let number = |k: usize| -> Result<f64, DiagnoseError> {
                let cell = record.get(k).unwrap_or("");
                cell.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| err(Some(line), Some(&header[k]), format!("'{cell}' is not a finite number")))
            };
            let conditions = cond_cols.iter().map(|&k| number(k)).collect::<Result<Vec<_>, _>>()?;
            let values = value_cols.iter().map(|&k| number(k)).collect::<Result<Vec<_>, _>>()?;
            let mut std = Vec::new();
            for s in &std_cols {
                match s {
                    Some(k) => {
                        let v = number(*k)?;
                        if v <= 0.0 {
                            return Err(err(Some(line), Some(&header[*k]), format!("the uncertainty {v} must be > 0")));
                        }
                        std.push(v);
                    }
                    None => std.push(f64::NAN),
                }
            }
            let label = trial_col.and_then(|k| record.get(k)).map(str::to_owned).unwrap_or_else(|| line.to_string());
            let group = group_col.and_then(|k| record.get(k)).unwrap_or("").to_owned();
            trials.push(Trial { line, label, group, conditions, values, std });
        }
        if trials.is_empty() {
            return Err(err(None, None, "no trials (only a header)".into()));
        }
        // Responses without a std column: the pooled within-condition standard deviation of
        // replicate rows.
        for (j, s) in std_cols.iter().enumerate() {
            if s.is_some() {
                continue;
            }
            let groups = condition_groups(&trials);
            let (mut ss, mut df) = (0.0, 0usize);
            for g in &groups {
                if g.len() > 1 {
                    let m = g.iter().map(|&i| trials[i].values[j]).sum::<f64>() / g.len() as f64;
                    ss += g.iter().map(|&i| (trials[i].values[j] - m).powi(2)).sum::<f64>();
                    df += g.len() - 1;
                }
            }
            if df == 0 || ss <= 0.0 {
                return Err(err(
                    None,
                    Some(&responses[j]),
                    format!(
                        "no uncertainty: give a column '{}_std' or replicate rows (same conditions) that differ",
                        responses[j]
                    ),
                ));
            }
            let pooled = (ss / df as f64).sqrt();
            for t in &mut trials {
                t.std[j] = pooled;
            }
        }
        Ok(Self { path: path.to_owned(), responses, response_index, trials })
    }

    /// The distinct groups, in order of appearance.
    pub fn groups(&self) -> Vec<String> {
        let mut g: Vec<String> = Vec::new();
        for t in &self.trials {
            if !g.contains(&t.group) {
                g.push(t.group.clone());
            }
        }
        g
    }
}

/// The trials grouped by identical conditions, each group in file order, groups in order of
/// first appearance.
pub fn condition_groups(trials: &[Trial]) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, t) in trials.iter().enumerate() {
        match groups.iter_mut().find(|g| trials[g[0]].conditions == t.conditions) {
            Some(g) => g.push(i),
            None => groups.push(vec![i]),
        }
    }
    groups
}
