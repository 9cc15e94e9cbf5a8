//! The printed report of a response-surface analysis, behind `seedsim rsm`: factor coding,
//! the Design-Expert style ANOVA table as aligned text (numbers ≥ 1 with two decimals, smaller
//! ones with four decimals, p below 0.0001 as "< 0.0001"), fit statistics, coded
//! coefficients and the equation in natural units; or the same content as JSON.

use std::fmt::Write as _;

use serde::Serialize;

use super::error::DoeError;
use super::rsm::{
    Anova, AnovaRow, Coefficient, EliminatedTerm, FitStatistics, NaturalCoefficient, ResponseSurface, SumOfSquares,
};

/// A factor as it entered the analysis.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FactorInfo {
    /// Name used in the terms.
    pub name: String,
    /// The CSV column it came from.
    pub column: String,
    /// Natural value at coded −1.
    pub low: f64,
    /// Natural value at coded +1.
    pub high: f64,
    /// Natural value at coded 0.
    pub centre: f64,
    /// Natural units per coded unit.
    pub step: f64,
}

/// Everything `seedsim rsm` prints.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RsmReport {
    /// The data file.
    pub file: String,
    /// The response's name.
    pub response: String,
    /// The response's CSV column.
    pub response_column: String,
    /// The factors and their coding.
    pub factors: Vec<FactorInfo>,
    /// The model fitted.
    pub model: String,
    /// The ANOVA table.
    pub anova: Anova,
    /// Fit statistics.
    pub statistics: FitStatistics,
    /// Coefficients in coded units.
    pub coefficients: Vec<Coefficient>,
    /// Coefficients in natural units.
    pub natural_coefficients: Vec<NaturalCoefficient>,
    /// Terms dropped by backward elimination, in order.
    pub eliminated: Vec<EliminatedTerm>,
    /// Remarks (model chosen, terms that could not be estimated).
    pub notes: Vec<String>,
}

impl RsmReport {
    /// The report of a fitted surface.
    pub fn new(surface: &ResponseSurface, eliminated: Vec<EliminatedTerm>, notes: Vec<String>) -> Self {
        let data = surface.data();
        let factors = surface
            .factors()
            .iter()
            .enumerate()
            .map(|(i, f)| FactorInfo {
                name: f.name.clone(),
                column: data.factor_columns.get(i).cloned().unwrap_or_default(),
                low: f.low,
                high: f.high,
                centre: f.centre(),
                step: f.step(),
            })
            .collect();
        Self {
            file: data.source.clone(),
            response: surface.response().to_string(),
            response_column: data.response_column.clone(),
            factors,
            model: surface.model().to_string(),
            anova: surface.anova().clone(),
            statistics: surface.statistics().clone(),
            coefficients: surface.coefficients(),
            natural_coefficients: surface.natural_coefficients(),
            eliminated,
            notes,
        }
    }

    /// The report as pretty-printed JSON.
    pub fn to_json(&self) -> Result<String, DoeError> {
        Ok(serde_json::to_string_pretty(self)?)
    }

    /// The report as aligned text.
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        let col = |c: &str| if c.is_empty() || c == self.response { String::new() } else { format!(" ({c})") };
        let _ = writeln!(
            out,
            "Response surface: {}{}{}",
            self.response,
            col(&self.response_column),
            if self.file.is_empty() { String::new() } else { format!(" from {}", self.file) }
        );
        let ss = match self.anova.sum_of_squares_type {
            SumOfSquares::Partial => "partial (Type III)",
            SumOfSquares::Sequential => "sequential (Type I)",
        };
        let _ = writeln!(
            out,
            "Model: {}, {} runs, {} coefficients; {ss} sums of squares",
            self.model, self.statistics.runs, self.statistics.terms
        );
        let _ = writeln!(out, "Factors (coded x = (natural - centre)/step):");
        for f in &self.factors {
            let _ = writeln!(
                out,
                "  {}{}: centre {}, step {} (coded -1 = {}, +1 = {})",
                f.name,
                col(&f.column),
                g6(f.centre),
                g6(f.step),
                g6(f.low),
                g6(f.high)
            );
        }
        out.push_str("\nANOVA\n");
        let mut rows: Vec<[String; 7]> =
            vec![["Source", "Sum of Squares", "df", "Mean Square", "F-value", "p-value", ""].map(String::from)];
        let fmt_row = |r: &AnovaRow, indent: bool, remark: String| -> [String; 7] {
            [
                if indent { format!("  {}", r.source) } else { r.source.clone() },
                de(r.sum_of_squares),
                r.df.to_string(),
                r.mean_square.map(de).unwrap_or_default(),
                r.f_value.map(de).unwrap_or_default(),
                r.p_value.map(pv).unwrap_or_default(),
                remark,
            ]
        };
        let signif = |r: &AnovaRow, word: bool| match r.p_value {
            Some(p) if p < 0.05 => "significant".to_string(),
            Some(_) if word => "not significant".to_string(),
            _ => String::new(),
        };
        rows.push(fmt_row(&self.anova.model, false, signif(&self.anova.model, true)));
        for t in &self.anova.terms {
            rows.push(fmt_row(t, true, String::new()));
        }
        rows.push(fmt_row(&self.anova.residual, false, String::new()));
        if let Some(l) = &self.anova.lack_of_fit {
            rows.push(fmt_row(l, true, signif(l, true)));
        }
        if let Some(p) = &self.anova.pure_error {
            rows.push(fmt_row(p, true, String::new()));
        }
        rows.push(fmt_row(&self.anova.cor_total, false, String::new()));
        out.push_str(&align(&rows, &[false, true, true, true, true, true, false]));

        let s = &self.statistics;
        let opt = |v: Option<f64>, f: fn(f64) -> String| v.map(f).unwrap_or_else(|| "n/a".into());
        let _ = writeln!(
            out,
            "\nStd. Dev. {}   Mean {}   C.V. % {}\nR² {:.4}   Adjusted R² {:.4}   Predicted R² {}   PRESS {}   Adeq Precision {}",
            g4(s.std_dev),
            g4(s.mean),
            opt(s.cv_percent, |v| format!("{v:.2}")),
            s.r_squared,
            s.adj_r_squared,
            opt(s.pred_r_squared, |v| format!("{v:.4}")),
            opt(s.press, g4),
            opt(s.adeq_precision, |v| format!("{v:.4}")),
        );

        out.push_str("\nCoefficients (coded units)\n");
        let mut crow: Vec<[String; 7]> =
            vec![["Term", "Estimate", "Std. Error", "95% CI Low", "95% CI High", "VIF", ""].map(String::from)];
        for c in &self.coefficients {
            crow.push([
                c.term.clone(),
                g6(c.estimate),
                g4(c.std_error),
                g6(c.ci_low),
                g6(c.ci_high),
                c.vif.map(|v| format!("{v:.2}")).unwrap_or_default(),
                String::new(),
            ]);
        }
        out.push_str(&align(&crow, &[false, true, true, true, true, true, false]));

        let _ = write!(out, "\nEquation in natural units:\n{} =", self.response);
        for (i, c) in self.natural_coefficients.iter().enumerate() {
            let value = if i == 0 {
                g6(c.value)
            } else {
                format!("{} {}", if c.value < 0.0 { '-' } else { '+' }, g6(c.value.abs()))
            };
            if c.term == "Intercept" {
                let _ = write!(out, " {value}");
            } else {
                let _ = write!(out, " {value}·{}", c.term);
            }
        }
        out.push('\n');
        if !self.eliminated.is_empty() {
            out.push_str("\nEliminated (backward, by p value):");
            for e in &self.eliminated {
                let _ = write!(out, " {} (p {})", e.term, pv(e.p_value));
            }
            out.push('\n');
        }
        for n in &self.notes {
            let _ = writeln!(out, "Note: {n}");
        }
        out
    }
}

fn align<const N: usize>(rows: &[[String; N]], right: &[bool; N]) -> String {
    let widths: Vec<usize> = (0..N).map(|c| rows.iter().map(|r| r[c].chars().count()).max().unwrap_or(0)).collect();
    let mut out = String::new();
    for r in rows {
        let mut line = String::new();
        for c in 0..N {
            let pad = widths[c] - r[c].chars().count();
            if c > 0 {
                line.push_str("  ");
            }
            if right[c] {
                line.push_str(&" ".repeat(pad));
                line.push_str(&r[c]);
            } else {
                line.push_str(&r[c]);
                line.push_str(&" ".repeat(pad));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Design-Expert style: two decimals at or above 1 in magnitude, four decimals down to 0.001,
/// scientific notation below.
pub fn de(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1.0 {
        format!("{x:.2}")
    } else if x.abs() >= 0.001 {
        format!("{x:.4}")
    } else {
        format!("{x:.2E}")
    }
}

fn pv(p: f64) -> String {
    if p < 0.0001 {
        "< 0.0001".into()
    } else {
        format!("{p:.4}")
    }
}

fn g4(x: f64) -> String {
    sig(x, 4)
}

fn g6(x: f64) -> String {
    sig(x, 6)
}

/// `x` with `digits` significant digits, trailing zeros trimmed.
fn sig(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let mag = x.abs().log10().floor() as i32;
    let decimals = (digits - 1 - mag).max(0) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_styles() {
        assert_eq!(de(62.757), "62.76");
        assert_eq!(de(0.69567), "0.6957");
        assert_eq!(de(0.029712), "0.0297");
        assert_eq!(de(0.000012345), "1.23E-5");
        assert_eq!(sig(-0.0035109, 6), "-0.0035109");
        assert_eq!(pv(0.00001), "< 0.0001");
    }
}
