//! Responses of a sweep: named reductions of one recorded signal to one number per run, written
//! `NAME=FUNC(SIGNAL[, T0, T1])`, e.g. `B=mean(mbd.roller.pos.z, 0.3, 0.4)`,
//! `peak=max(dem.roller.force.z)`, `final=last(g.x)`.
//!
//! The window `[T0, T1]` (seconds, both ends included) selects the recorded samples the function
//! sees; without it every sample counts. The functions, over the selected samples `v_i` at times
//! `t_i`:
//!
//! | function   | value                                                    |
//! |------------|----------------------------------------------------------|
//! | `mean`     | arithmetic mean of the samples, Σ v_i / n                |
//! | `min`, `max` | smallest, largest sample                               |
//! | `absmax`   | largest |v_i|                                            |
//! | `first`, `last` | first, last sample                                  |
//! | `rms`      | √(Σ v_i² / n)                                            |
//! | `std`      | sample standard deviation (n − 1 in the denominator)     |
//! | `range`    | max − min                                                |
//! | `integral` | trapezoidal ∫ v dt over the samples (signal unit · s)    |
//!
//! Parsing checks the form; [`Response::check_window`] checks the window against the experiment
//! and the sweep checks the signal against the components' model descriptions before any run.
//! Every error names the expression as written.

use std::fmt;
use std::str::FromStr;

use serde::Serialize;

use crate::system::VarRef;

/// The reductions a response can use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Reduction {
    /// Arithmetic mean of the samples.
    Mean,
    /// Smallest sample.
    Min,
    /// Largest sample.
    Max,
    /// Largest absolute value.
    AbsMax,
    /// First sample.
    First,
    /// Last sample.
    Last,
    /// Root mean square.
    Rms,
    /// Sample standard deviation (n − 1).
    Std,
    /// Largest minus smallest sample.
    Range,
    /// Trapezoidal time integral.
    Integral,
}

impl Reduction {
    /// Every reduction with its name, in the order of the documentation.
    pub const ALL: [(&'static str, Reduction); 10] = [
        ("mean", Reduction::Mean),
        ("min", Reduction::Min),
        ("max", Reduction::Max),
        ("absmax", Reduction::AbsMax),
        ("first", Reduction::First),
        ("last", Reduction::Last),
        ("rms", Reduction::Rms),
        ("std", Reduction::Std),
        ("range", Reduction::Range),
        ("integral", Reduction::Integral),
    ];

    /// The name as written in an expression.
    pub fn name(self) -> &'static str {
        Self::ALL.iter().find(|(_, r)| *r == self).map(|(n, _)| *n).expect("every reduction is listed")
    }

    /// The reduction of samples `v` at times `t` (same length, at least one sample; `Std`
    /// needs two).
    fn apply(self, t: &[f64], v: &[f64]) -> Result<f64, String> {
        let n = v.len();
        let fold = |init: f64, f: fn(f64, f64) -> f64| v.iter().copied().fold(init, f);
        let value = match self {
            Self::Mean => v.iter().sum::<f64>() / n as f64,
            Self::Min => fold(f64::INFINITY, f64::min),
            Self::Max => fold(f64::NEG_INFINITY, f64::max),
            Self::AbsMax => v.iter().fold(0.0, |a: f64, x| a.max(x.abs())),
            Self::First => v[0],
            Self::Last => v[n - 1],
            Self::Rms => (v.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt(),
            Self::Std => {
                if n < 2 {
                    return Err(format!("std needs at least 2 samples, the window holds {n}"));
                }
                let m = v.iter().sum::<f64>() / n as f64;
                (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1) as f64).sqrt()
            }
            Self::Range => fold(f64::NEG_INFINITY, f64::max) - fold(f64::INFINITY, f64::min),
            Self::Integral => t.windows(2).zip(v.windows(2)).map(|(t, v)| 0.5 * (v[0] + v[1]) * (t[1] - t[0])).sum(),
        };
        Ok(value)
    }
}

/// One response: `NAME=FUNC(SIGNAL[, T0, T1])`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Response {
    /// The name: the column of `results.csv` and the response of the analysis.
    pub name: String,
    /// The reduction.
    pub function: Reduction,
    /// The signal, `component.variable`.
    pub signal: String,
    /// The time window \[s\], both ends included.
    pub window: Option<(f64, f64)>,
    /// The expression as written.
    pub text: String,
}

/// Why a response expression is not usable; the message names the expression.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("--response '{text}': {problem}")]
pub struct ResponseError {
    /// The expression as written.
    pub text: String,
    /// What is wrong.
    pub problem: String,
}

const FORM: &str = "expected NAME=FUNC(SIGNAL[, T0, T1]), e.g. B=mean(mbd.roller.pos.z, 0.3, 0.4)";

impl FromStr for Response {
    type Err = ResponseError;

    fn from_str(s: &str) -> Result<Self, ResponseError> {
        let bad = |problem: String| ResponseError { text: s.to_owned(), problem };
        let (name, expr) = s.split_once('=').ok_or_else(|| bad(format!("no '=' found; {FORM}")))?;
        let name = name.trim();
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(bad(format!(
                "the name '{name}' must be non-empty and hold only letters, digits and '_' (it becomes a CSV column)"
            )));
        }
        let expr = expr.trim();
        let (func, rest) = expr.split_once('(').ok_or_else(|| bad(format!("no '(' found; {FORM}")))?;
        let args = rest.strip_suffix(')').ok_or_else(|| bad(format!("the expression must end with ')'; {FORM}")))?;
        let func = func.trim();
        let function = Reduction::ALL.iter().find(|(n, _)| *n == func).map(|(_, r)| *r).ok_or_else(|| {
            let names: Vec<&str> = Reduction::ALL.iter().map(|(n, _)| *n).collect();
            let close = crate::suggest::close_names(func, names.iter().copied(), 3);
            let hint = if close.is_empty() { String::new() } else { format!("did you mean {}? ", close.join(", ")) };
            bad(format!("unknown function '{func}'; {hint}known: {}", names.join(", ")))
        })?;
        let parts: Vec<&str> = args.split(',').map(str::trim).collect();
        let signal = parts[0];
        if VarRef::parse(signal).is_none() || signal.contains(char::is_whitespace) {
            return Err(bad(format!("'{signal}' is not a signal of the form component.variable")));
        }
        let time = |t: &str, which: &str| -> Result<f64, ResponseError> {
            t.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(format!("the window {which} '{t}' is not a finite number of seconds")))
        };
        let window = match parts.len() {
            1 => None,
            3 => {
                let (t0, t1) = (time(parts[1], "start")?, time(parts[2], "end")?);
                if t0 > t1 {
                    return Err(bad(format!("the window start {t0} s is after its end {t1} s")));
                }
                Some((t0, t1))
            }
            n => {
                return Err(bad(format!(
                    "{func} takes a signal and optionally a window start and end (1 or 3 arguments), not {n}"
                )))
            }
        };
        Ok(Self { name: name.to_owned(), function, signal: signal.to_owned(), window, text: s.to_owned() })
    }
}

impl fmt::Display for Response {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}({}", self.name, self.function.name(), self.signal)?;
        if let Some((t0, t1)) = self.window {
            write!(f, ", {t0}, {t1}")?;
        }
        write!(f, ")")
    }
}

impl Response {
    fn error(&self, problem: String) -> ResponseError {
        ResponseError { text: self.text.clone(), problem }
    }

    /// Checks that the window lies inside the experiment's `[start, stop]` \[s\].
    pub fn check_window(&self, start: f64, stop: f64) -> Result<(), ResponseError> {
        match self.window {
            Some((t0, t1)) if t0 < start - 1e-12 * start.abs().max(1.0) || t1 > stop + 1e-12 * stop.abs().max(1.0) => {
                Err(self.error(format!("the window [{t0}, {t1}] s is not inside the experiment's [{start}, {stop}] s")))
            }
            _ => Ok(()),
        }
    }

    /// The value of this response for a run: `header` and `rows` as read from its signals CSV
    /// (`time` first, see [`crate::results::read_csv`]).
    pub fn evaluate(&self, header: &[String], rows: &[Vec<f64>]) -> Result<f64, ResponseError> {
        let k = header.iter().position(|h| *h == self.signal).ok_or_else(|| {
            let close = crate::suggest::close_names(&self.signal, header.iter().skip(1).map(String::as_str), 3);
            let hint = if close.is_empty() { String::new() } else { format!("; close names: {}", close.join(", ")) };
            self.error(format!("signal '{}' was not recorded{hint}", self.signal))
        })?;
        let (mut t, mut v) = (Vec::new(), Vec::new());
        for row in rows {
            let (ti, vi) = (row[0], row[k]);
            if !matches!(self.window, Some((t0, t1)) if ti < t0 || ti > t1) {
                t.push(ti);
                v.push(vi);
            }
        }
        if v.is_empty() {
            let span = match (rows.first(), rows.last()) {
                (Some(a), Some(b)) => format!("the run recorded t = {} … {} s", a[0], b[0]),
                _ => "the run recorded no samples".into(),
            };
            return Err(self.error(format!("no recorded sample in the window; {span}")));
        }
        let value = self.function.apply(&t, &v).map_err(|p| self.error(p))?;
        if !value.is_finite() {
            return Err(self.error(format!("the value is {value}")));
        }
        Ok(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(s: &str) -> Response {
        s.parse().unwrap_or_else(|e| panic!("{e}"))
    }

    fn err(s: &str) -> String {
        s.parse::<Response>().unwrap_err().to_string()
    }

    #[test]
    fn parses_the_forms_of_the_issue() {
        let b = r("B=mean(mbd.roller.pos.z, 0.3, 0.4)");
        assert_eq!(
            (b.name.as_str(), b.function, b.signal.as_str(), b.window),
            ("B", Reduction::Mean, "mbd.roller.pos.z", Some((0.3, 0.4)))
        );
        let p = r("peak=max(dem.roller.force.z)");
        assert_eq!((p.function, p.window), (Reduction::Max, None));
        assert_eq!(r("final = last( x.y )").to_string(), "final=last(x.y)");
        assert_eq!(b.to_string(), "B=mean(mbd.roller.pos.z, 0.3, 0.4)");
    }

    #[test]
    fn errors_name_the_expression() {
        for (text, expect) in [
            ("B", "no '=' found"),
            ("B=avg(g.y)", "unknown function 'avg'"),
            ("B=maxx(g.y)", "did you mean max"),
            ("B=mean(gy)", "'gy' is not a signal"),
            ("B=mean(g.y, 0.3)", "1 or 3 arguments"),
            ("B=mean(g.y, 0.4, 0.3)", "after its end"),
            ("B=mean(g.y, a, 0.3)", "window start 'a'"),
            ("B x=mean(g.y)", "letters, digits and '_'"),
            ("B=mean(g.y", "must end with ')'"),
        ] {
            let e = err(text);
            assert!(e.contains(&format!("'{text}'")) && e.contains(expect), "{text}: {e}");
        }
    }

    #[test]
    fn reductions_over_a_window() {
        let header: Vec<String> = ["time", "a.y"].iter().map(|s| s.to_string()).collect();
        let rows: Vec<Vec<f64>> = (0..=4).map(|k| vec![k as f64 * 0.25, (k * k) as f64]).collect();
        let v = |s: &str| r(s).evaluate(&header, &rows).unwrap();
        assert_eq!(v("m=mean(a.y)"), 6.0);
        assert_eq!(v("m=mean(a.y, 0.25, 0.75)"), (1.0 + 4.0 + 9.0) / 3.0);
        assert_eq!(v("m=last(a.y, 0, 0.5)"), 4.0);
        assert_eq!((v("m=first(a.y)"), v("m=max(a.y)"), v("m=min(a.y)"), v("m=range(a.y)")), (0.0, 16.0, 0.0, 16.0));
        assert_eq!(v("m=integral(a.y, 0, 0.5)"), 0.25 * (0.5 + 2.5));
        assert!((v("m=rms(a.y)") - (354.0f64 / 5.0).sqrt()).abs() < 1e-12);
        assert!((v("m=std(a.y)") - (((0.0f64 - 6.0).powi(2) + 25.0 + 4.0 + 9.0 + 100.0) / 4.0).sqrt()).abs() < 1e-12);
        let e = r("m=mean(a.y, 2, 3)").evaluate(&header, &rows).unwrap_err().to_string();
        assert!(e.contains("no recorded sample") && e.contains("t = 0 … 1 s"), "{e}");
        let e = r("m=mean(a.z)").evaluate(&header, &rows).unwrap_err().to_string();
        assert!(e.contains("'a.z' was not recorded") && e.contains("close names: a.y"), "{e}");
        assert!(r("m=mean(a.y, 0, 2)").check_window(0.0, 1.0).unwrap_err().to_string().contains("not inside"));
        assert!(r("m=mean(a.y, 0, 1)").check_window(0.0, 1.0).is_ok());
    }
}
