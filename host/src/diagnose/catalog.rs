//! The effect catalog of a machine, `examples/NAME/effects.toml`: its condition factors and how
//! each sets model parameters, its baseline calibrated parameters, its responses, and every
//! unmodelled effect as a named switch with a strength (zero = off) mapped onto real parameters
//! of the units, a physical prior range and the conditions it acts through.
//!
//! ```toml
//! system = "system.toml"                 # beside the catalog (default)
//! set = { "dem.simulation.dt" = 2e-4 }   # optional: values every run gets (not calibrated)
//! [numerical]                            # optional: u_num of a run by refinement
//! parameter = "mbd.mbd.dt_max"           #   the step parameter, multiplied by `factor`
//! factor = 0.5
//! [stop]                                 # optional: each run's stop time [s], by travel:
//! condition = "speed"                    #   time + distance / (gain · speed), so a slow run
//! gain = 1.0                             #   travels as far as a fast one (gain: to m/s)
//! time = 0.2
//! distance = 1.35
//! [[condition]]
//! name = "speed"                         # the CSV column of the measurements
//! unit = "m/s"
//! range = [0.8, 2.0]                     # the range the surrogates cover
//! uncertainty = 0.01                     # std of the measured condition (u_input), default 0
//! map = [{ parameter = "mbd.travel.speed", form = "equal" }]
//! [[baseline]]                           # calibrated parameters, applied to every run
//! parameter = "mbd.soil.stiffness"
//! value = 150000.0
//! step = 7500.0                          # the change of its sensitivity signature
//! [[response]]
//! name = "force"
//! expression = "mean(mbd.soil.force, 0.4, 0.7)"   # a sweep response, FUNC(SIGNAL[, T0, T1])
//! unit = "N"
//! [[effect]]
//! name = "roughness"
//! prior = [0.0, 0.5]                     # physical range of the strength; must hold 0 (off)
//! through = ["speed"]                    # optional: default the `per` factors of `acts`
//! acts = [{ parameter = "mbd.soil.scale", form = "absolute" }]
//! levels = 5                             # optional: strength levels in the surrogates' design
//! ```
//!
//! A parameter's value at conditions c and strengths s: its base (the model description's
//! start value, the system file's value, `set`, the `[[baseline]]` value, in that order of
//! precedence upwards) is replaced by `gain·c` for `form = "equal"`, multiplied by `1 + gain·x` for each
//! `relative` entry and increased by `gain·x` for each `absolute` entry, where x is
//! `c − reference` for a condition and `s` (or `s·(c_per − reference)` with `per`) for an
//! effect. At s = 0 every effect term vanishes: off is the baseline.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::error::{io, DiagnoseError};
use crate::sweep::Response;

/// The catalog's file name inside a machine folder.
pub const CATALOG_FILE: &str = "effects.toml";

/// How a term sets a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Form {
    /// The parameter is `gain·c` (conditions only).
    Equal,
    /// The parameter is multiplied by `1 + gain·x`.
    Relative,
    /// `gain·x` is added to the parameter.
    Absolute,
}

/// One term mapping a condition or an effect onto a parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Term {
    /// `component.parameter`.
    pub parameter: String,
    /// How it acts.
    pub form: Form,
    /// The gain (default 1).
    #[serde(default = "one")]
    pub gain: f64,
    /// The condition an effect's term is proportional to (effects only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub per: Option<String>,
    /// The reference value of the condition (default 0).
    #[serde(default)]
    pub reference: f64,
}

fn one() -> f64 {
    1.0
}

/// A condition factor (operating or soil condition) of the machine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// Name, the CSV column.
    pub name: String,
    /// Unit (text).
    #[serde(default)]
    pub unit: String,
    /// The range the surrogates are built over, [low, high].
    pub range: [f64; 2],
    /// Standard uncertainty of the measured condition, in its unit (u_input).
    #[serde(default)]
    pub uncertainty: f64,
    /// How it sets parameters.
    pub map: Vec<Term>,
    /// Levels of the benchmark's synthetic campaigns over the range (default 3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub levels: Option<usize>,
}

/// A calibrated parameter of the baseline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Baseline {
    /// `component.parameter`.
    pub parameter: String,
    /// Its calibrated value.
    pub value: f64,
    /// The change used for its sensitivity signature (same unit).
    pub step: f64,
}

/// A response, as in the measurements.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResponseEntry {
    /// Name, the CSV column.
    pub name: String,
    /// `FUNC(SIGNAL[, T0, T1])` as a sweep response.
    pub expression: String,
    /// Unit (text).
    #[serde(default)]
    pub unit: String,
    /// Standard deviation of the benchmark's synthetic measurement noise (default: none, the
    /// response is left out of the campaigns).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<f64>,
}

/// An unmodelled effect.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Effect {
    /// Name.
    pub name: String,
    /// What it stands for.
    #[serde(default)]
    pub description: String,
    /// Unit of the strength (text).
    #[serde(default)]
    pub unit: String,
    /// The physical prior range of the strength, [low, high], holding 0.
    pub prior: [f64; 2],
    /// The conditions it acts through (default: the `per` conditions of its terms).
    #[serde(default)]
    pub through: Vec<String>,
    /// The parameters it changes.
    pub acts: Vec<Term>,
    /// Strength levels of the surrogates' design over the prior, zero among them when it is
    /// an end or the middle (default [`DEFAULT_STRENGTH_LEVELS`]; at least 3, so the change
    /// can bend with the strength).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub levels: Option<usize>,
}

/// Strength levels of an effect in the surrogates' design when its `levels` is not given.
pub const DEFAULT_STRENGTH_LEVELS: usize = 5;

impl Effect {
    /// The strength levels of the surrogates' design: `levels` evenly over the prior, zero
    /// left out (the baseline runs hold it).
    pub fn design_levels(&self) -> Vec<f64> {
        let n = self.levels.unwrap_or(DEFAULT_STRENGTH_LEVELS);
        let [lo, hi] = self.prior;
        (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).filter(|v| v.abs() > 1e-12 * (hi - lo)).collect()
    }
}

/// Each run's stop time from the distance travelled: `time + distance / (gain · c)` [s] for
/// the condition c (a forward speed; `gain` converts its unit to m/s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stop {
    /// The speed condition.
    pub condition: String,
    /// Its unit in m/s (default 1).
    #[serde(default = "one")]
    pub gain: f64,
    /// Time before and after the travel (ramp, settling) [s].
    pub time: f64,
    /// Distance the run must travel [m].
    pub distance: f64,
}

/// The refinement giving the numerical uncertainty of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Numerical {
    /// The step parameter, `component.parameter`.
    pub parameter: String,
    /// Its multiplier in the refined run (default 0.5).
    #[serde(default = "half")]
    pub factor: f64,
}

fn half() -> f64 {
    0.5
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    #[serde(default)]
    system: Option<PathBuf>,
    #[serde(default)]
    set: BTreeMap<String, f64>,
    #[serde(default)]
    numerical: Option<Numerical>,
    #[serde(default)]
    stop: Option<Stop>,
    #[serde(default)]
    condition: Vec<Condition>,
    #[serde(default)]
    baseline: Vec<Baseline>,
    #[serde(default)]
    response: Vec<ResponseEntry>,
    #[serde(default)]
    effect: Vec<Effect>,
}

/// A validated catalog.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Catalog {
    /// The catalog file.
    pub path: PathBuf,
    /// The system file (absolute, or relative to the working folder).
    pub system: PathBuf,
    /// Parameter values every run gets, `component.parameter` → value (not calibrated).
    pub set: BTreeMap<String, f64>,
    /// The refinement for u_num.
    pub numerical: Option<Numerical>,
    /// The stop time by travel (else the system file's).
    pub stop: Option<Stop>,
    /// The condition factors.
    pub conditions: Vec<Condition>,
    /// The calibrated baseline parameters.
    pub baseline: Vec<Baseline>,
    /// The responses.
    pub responses: Vec<ResponseEntry>,
    /// The effects.
    pub effects: Vec<Effect>,
}

/// A point of the simulator: conditions, effect strengths and baseline changes.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// One value per condition, catalog order.
    pub conditions: Vec<f64>,
    /// One strength per effect, catalog order (0 = off).
    pub strengths: Vec<f64>,
    /// One change per baseline parameter, catalog order (0 = calibrated value).
    pub baseline: Vec<f64>,
    /// Whether the run is the refined one (`[numerical]`).
    pub refined: bool,
}

impl Catalog {
    /// Reads a catalog: a folder means its `effects.toml`.
    pub fn load(path: &Path) -> Result<Self, DiagnoseError> {
        let path = if path.is_dir() { path.join(CATALOG_FILE) } else { path.to_owned() };
        let text = std::fs::read_to_string(&path).map_err(io(&path))?;
        Self::from_toml(&text, &path)
    }

    /// Parses and checks a catalog's text read from `path`.
    pub fn from_toml(text: &str, path: &Path) -> Result<Self, DiagnoseError> {
        let bad = |message: String| DiagnoseError::Catalog { path: path.to_owned(), message };
        let raw: Raw = toml::from_str(text).map_err(|e| bad(e.to_string().trim_end().to_owned()))?;
        let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let system = dir.join(raw.system.unwrap_or_else(|| PathBuf::from("system.toml")));
        let c = Self {
            path: path.to_owned(),
            system,
            set: raw.set,
            numerical: raw.numerical,
            stop: raw.stop,
            conditions: raw.condition,
            baseline: raw.baseline,
            responses: raw.response,
            effects: raw.effect,
        };
        c.validate().map_err(bad)?;
        Ok(c)
    }

    fn validate(&self) -> Result<(), String> {
        let finite = |v: f64, what: &str| if v.is_finite() { Ok(()) } else { Err(format!("{what} is {v}")) };
        let param = |p: &str, what: &str| match p.split_once('.') {
            Some((a, b)) if !a.is_empty() && !b.is_empty() => Ok(()),
            _ => Err(format!("{what}: parameter '{p}' is not component.parameter")),
        };
        let mut names = BTreeSet::new();
        if self.conditions.is_empty() {
            return Err("no [[condition]]: a diagnosis needs at least one condition factor".into());
        }
        if self.responses.is_empty() {
            return Err("no [[response]]".into());
        }
        for (i, c) in self.conditions.iter().enumerate() {
            let what = format!("[[condition]] #{} ('{}')", i + 1, c.name);
            ident(&c.name).map_err(|e| format!("{what}: {e}"))?;
            if !names.insert(c.name.clone()) {
                return Err(format!("{what}: the name is used twice"));
            }
            finite(c.range[0], &format!("{what}: range low"))?;
            finite(c.range[1], &format!("{what}: range high"))?;
            if c.range[0] >= c.range[1] {
                return Err(format!("{what}: range [{}, {}] is not increasing", c.range[0], c.range[1]));
            }
            if !(c.uncertainty >= 0.0 && c.uncertainty.is_finite()) {
                return Err(format!("{what}: uncertainty {} is not a finite number >= 0", c.uncertainty));
            }
            if c.levels.is_some_and(|l| l < 2) {
                return Err(format!("{what}: levels must be at least 2"));
            }
            if c.map.is_empty() {
                return Err(format!("{what}: `map` is empty: a condition must set at least one parameter"));
            }
            for t in &c.map {
                param(&t.parameter, &what)?;
                finite(t.gain, &format!("{what}: gain"))?;
                finite(t.reference, &format!("{what}: reference"))?;
                if t.per.is_some() {
                    return Err(format!("{what}: `per` applies to effects only"));
                }
                if t.form == Form::Absolute && t.gain == 0.0 {
                    return Err(format!("{what}: gain 0 does nothing"));
                }
            }
        }
        for (i, r) in self.responses.iter().enumerate() {
            let what = format!("[[response]] #{} ('{}')", i + 1, r.name);
            ident(&r.name).map_err(|e| format!("{what}: {e}"))?;
            if !names.insert(r.name.clone()) {
                return Err(format!("{what}: the name is used by a condition or another response"));
            }
            r.response().map_err(|e| format!("{what}: {e}"))?;
            if let Some(n) = r.noise {
                if !(n > 0.0 && n.is_finite()) {
                    return Err(format!("{what}: noise {n} must be a finite number > 0"));
                }
            }
        }
        for (i, b) in self.baseline.iter().enumerate() {
            let what = format!("[[baseline]] #{} ('{}')", i + 1, b.parameter);
            param(&b.parameter, &what)?;
            finite(b.value, &format!("{what}: value"))?;
            if !(b.step.is_finite() && b.step != 0.0) {
                return Err(format!("{what}: step {} must be a finite non-zero change", b.step));
            }
            if self.baseline[..i].iter().any(|o| o.parameter == b.parameter) {
                return Err(format!("{what}: listed twice"));
            }
        }
        let mut effects = BTreeSet::new();
        for (i, e) in self.effects.iter().enumerate() {
            let what = format!("[[effect]] #{} ('{}')", i + 1, e.name);
            ident(&e.name).map_err(|x| format!("{what}: {x}"))?;
            if !effects.insert(e.name.clone()) || e.name == "none" || e.name == "baseline" {
                return Err(format!("{what}: the name is used twice or reserved (none, baseline)"));
            }
            let [lo, hi] = e.prior;
            finite(lo, &format!("{what}: prior low"))?;
            finite(hi, &format!("{what}: prior high"))?;
            if !(lo < hi && lo <= 0.0 && hi >= 0.0) {
                return Err(format!("{what}: prior [{lo}, {hi}] must be increasing and hold 0 (the effect off)"));
            }
            if e.acts.is_empty() {
                return Err(format!("{what}: `acts` is empty: an effect must change at least one parameter"));
            }
            for t in &e.acts {
                param(&t.parameter, &what)?;
                finite(t.gain, &format!("{what}: gain"))?;
                if t.form == Form::Equal {
                    return Err(format!("{what}: form \"equal\" applies to conditions only"));
                }
                if let Some(p) = &t.per {
                    if !self.conditions.iter().any(|c| &c.name == p) {
                        return Err(format!(
                            "{what}: per = '{p}' is not a condition ({})",
                            self.condition_names().join(", ")
                        ));
                    }
                }
            }
            if e.levels.is_some_and(|l| l < 3) {
                return Err(format!("{what}: levels must be at least 3 (zero and two strengths, for a curved change)"));
            }
            for t in &e.through {
                if !self.conditions.iter().any(|c| &c.name == t) {
                    return Err(format!(
                        "{what}: through '{t}' is not a condition ({})",
                        self.condition_names().join(", ")
                    ));
                }
            }
        }
        for (p, v) in &self.set {
            param(p, "set")?;
            finite(*v, &format!("set: '{p}'"))?;
            if self.baseline.iter().any(|b| &b.parameter == p) {
                return Err(format!("set: '{p}' is also a [[baseline]] parameter; give its value there"));
            }
        }
        if let Some(n) = &self.numerical {
            param(&n.parameter, "[numerical]")?;
            if !(n.factor > 0.0 && n.factor < 1.0) {
                return Err(format!("[numerical]: factor {} must be in (0, 1)", n.factor));
            }
        }
        if let Some(st) = &self.stop {
            let Some(c) = self.conditions.iter().find(|c| c.name == st.condition) else {
                return Err(format!(
                    "[stop]: condition '{}' is not a condition ({})",
                    st.condition,
                    self.condition_names().join(", ")
                ));
            };
            finite(st.gain, "[stop]: gain")?;
            if !(st.time >= 0.0 && st.time.is_finite()) {
                return Err(format!("[stop]: time {} must be a finite number >= 0 [s]", st.time));
            }
            if !(st.distance > 0.0 && st.distance.is_finite()) {
                return Err(format!("[stop]: distance {} must be a finite number > 0 [m]", st.distance));
            }
            if !(st.gain * c.range[0] > 0.0 && st.gain * c.range[1] > 0.0) {
                return Err(format!(
                    "[stop]: the speed gain x {} must be > 0 over its range [{}, {}]",
                    c.name, c.range[0], c.range[1]
                ));
            }
        }
        Ok(())
    }

    /// The stop time of a run at `point` [s], when the catalog sets it by travel. A condition
    /// outside the range gives the stop of its nearest end at most (a measured speed below the
    /// range would otherwise ask for a longer run than the system file allows for).
    pub fn stop_time(&self, point: &Point) -> Option<f64> {
        let st = self.stop.as_ref()?;
        let k = self.conditions.iter().position(|c| c.name == st.condition)?;
        let [lo, _] = self.conditions[k].range;
        let c = point.conditions[k].max(lo);
        Some(crate::sweep::travel_stop(st.time, st.distance, st.gain * c))
    }

    /// The condition names, in order.
    pub fn condition_names(&self) -> Vec<String> {
        self.conditions.iter().map(|c| c.name.clone()).collect()
    }

    /// The response names, in order.
    pub fn response_names(&self) -> Vec<String> {
        self.responses.iter().map(|r| r.name.clone()).collect()
    }

    /// The index of an effect by name.
    pub fn effect_index(&self, name: &str) -> Option<usize> {
        self.effects.iter().position(|e| e.name == name)
    }

    /// The conditions an effect acts through: `through`, else the `per` of its terms.
    pub fn through(&self, effect: &Effect) -> Vec<String> {
        if !effect.through.is_empty() {
            return effect.through.clone();
        }
        let mut v: Vec<String> = Vec::new();
        for t in &effect.acts {
            if let Some(p) = &t.per {
                if !v.contains(p) {
                    v.push(p.clone());
                }
            }
        }
        v
    }

    /// Every parameter a point can set.
    pub fn parameters(&self) -> BTreeSet<String> {
        let mut s: BTreeSet<String> =
            self.conditions.iter().flat_map(|c| c.map.iter().map(|t| t.parameter.clone())).collect();
        s.extend(self.effects.iter().flat_map(|e| e.acts.iter().map(|t| t.parameter.clone())));
        s.extend(self.baseline.iter().map(|b| b.parameter.clone()));
        s.extend(self.numerical.iter().map(|n| n.parameter.clone()));
        s.extend(self.set.keys().cloned());
        s
    }

    /// The parameter values of a point; `base` gives the value of a parameter before the
    /// catalog's terms (model description start values and system file values).
    pub fn values(&self, point: &Point, base: &BTreeMap<String, f64>) -> Result<BTreeMap<String, f64>, String> {
        let mut out: BTreeMap<String, f64> = BTreeMap::new();
        for p in self.parameters() {
            let mut v = match self.baseline.iter().position(|b| b.parameter == p) {
                Some(k) => self.baseline[k].value + point.baseline.get(k).copied().unwrap_or(0.0),
                None => match self.set.get(&p) {
                    Some(v) => *v,
                    None => *base.get(&p).ok_or_else(|| format!("parameter '{p}' has no value in the model"))?,
                },
            };
            let cond = |name: &str| -> f64 {
                self.conditions.iter().position(|c| c.name == name).map(|k| point.conditions[k]).unwrap_or(0.0)
            };
            for (k, c) in self.conditions.iter().enumerate() {
                for t in c.map.iter().filter(|t| t.parameter == p && t.form == Form::Equal) {
                    v = t.gain * point.conditions[k];
                }
            }
            let mut effect_terms = Vec::new();
            for (k, e) in self.effects.iter().enumerate() {
                for t in e.acts.iter().filter(|t| t.parameter == p) {
                    let x = match &t.per {
                        Some(c) => point.strengths[k] * (cond(c) - t.reference),
                        None => point.strengths[k],
                    };
                    effect_terms.push((t.form, t.gain * x));
                }
            }
            let mut terms: Vec<(Form, f64)> = Vec::new();
            for (k, c) in self.conditions.iter().enumerate() {
                for t in c.map.iter().filter(|t| t.parameter == p && t.form != Form::Equal) {
                    terms.push((t.form, t.gain * (point.conditions[k] - t.reference)));
                }
            }
            terms.extend(effect_terms);
            for &(f, gx) in &terms {
                if f == Form::Relative {
                    v *= 1.0 + gx;
                }
            }
            for &(f, gx) in &terms {
                if f == Form::Absolute {
                    v += gx;
                }
            }
            if let Some(n) = self.numerical.as_ref().filter(|n| n.parameter == p) {
                if point.refined {
                    v *= n.factor;
                }
            }
            if !v.is_finite() {
                return Err(format!("parameter '{p}' is {v}"));
            }
            out.insert(p, v);
        }
        Ok(out)
    }

    /// The sweep responses of the catalog's responses.
    pub fn sweep_responses(&self) -> Vec<Response> {
        self.responses.iter().map(|r| r.response().expect("checked when the catalog was read")).collect()
    }

    /// The baseline point (every effect off) at the given conditions.
    pub fn point(&self, conditions: Vec<f64>) -> Point {
        Point {
            conditions,
            strengths: vec![0.0; self.effects.len()],
            baseline: vec![0.0; self.baseline.len()],
            refined: false,
        }
    }
}

impl ResponseEntry {
    /// The sweep response `NAME=EXPRESSION`.
    pub fn response(&self) -> Result<Response, String> {
        format!("{}={}", self.name, self.expression).parse::<Response>().map_err(|e| e.to_string())
    }
}

fn ident(name: &str) -> Result<(), String> {
    if !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        Ok(())
    } else {
        Err(format!("the name '{name}' must be non-empty and hold only letters, digits and '_'"))
    }
}
