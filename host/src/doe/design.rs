//! Experimental designs in coded and natural units: full factorial, single-factor, central
//! composite (rotatable α = (2^k)^{1/4} or face-centred α = 1), Box–Behnken (k = 3, 4) and a
//! seeded Latin hypercube, each with centre-point replicates. Coding is x = (z − centre)/step,
//! where the natural levels at x = ±1 are a factor's `low` and `high` (Montgomery, *Design and
//! Analysis of Experiments*, ch. 6 and 11; Box & Behnken 1960; McKay, Beckman & Conover 1979).

use serde::Serialize;

use super::error::DoeError;

/// A factor of an experiment: its name and the natural values at coded −1 (`low`) and +1
/// (`high`). Axial points of a central composite design may lie outside `[low, high]`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Factor {
    /// Name, used for term names (`H`, `H*V`, `H^2`).
    pub name: String,
    /// Natural value at coded −1.
    pub low: f64,
    /// Natural value at coded +1.
    pub high: f64,
}

impl Factor {
    /// A factor with natural values `low` at coded −1 and `high` at coded +1.
    pub fn new(name: impl Into<String>, low: f64, high: f64) -> Result<Self, DoeError> {
        let factor = Self { name: name.into(), low, high };
        factor.validate()?;
        Ok(factor)
    }

    /// A factor given as `centre ± step·x`.
    pub fn from_centre_step(name: impl Into<String>, centre: f64, step: f64) -> Result<Self, DoeError> {
        Self::new(name, centre - step, centre + step)
    }

    /// Checks that the name is not empty and that `low < high`, both finite.
    pub fn validate(&self) -> Result<(), DoeError> {
        let problem = if self.name.trim().is_empty() {
            Some("the name is empty".to_string())
        } else if !(self.low.is_finite() && self.high.is_finite()) {
            Some(format!("levels must be finite (low {}, high {})", self.low, self.high))
        } else if self.low >= self.high {
            Some(format!("low level {} is not below high level {}", self.low, self.high))
        } else {
            None
        };
        match problem {
            Some(problem) => Err(DoeError::InvalidFactor { factor: self.name.clone(), problem }),
            None => Ok(()),
        }
    }

    /// The natural value at coded 0.
    pub fn centre(&self) -> f64 {
        0.5 * (self.low + self.high)
    }

    /// The natural change per coded unit.
    pub fn step(&self) -> f64 {
        0.5 * (self.high - self.low)
    }

    /// Natural value of a coded level: `centre + step·coded`.
    pub fn decode(&self, coded: f64) -> f64 {
        self.centre() + self.step() * coded
    }

    /// Coded level of a natural value: `(natural − centre)/step`.
    pub fn encode(&self, natural: f64) -> f64 {
        (natural - self.centre()) / self.step()
    }
}

/// The axial distance of a central composite design.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Alpha {
    /// Rotatable: α = (2^k)^{1/4} (1.414 for k = 2, 1.682 for k = 3).
    Rotatable,
    /// Face-centred: α = 1.
    FaceCentred,
    /// A given α > 0.
    Value(f64),
}

impl Alpha {
    /// The axial distance for `k` factors.
    pub fn value(self, k: usize) -> f64 {
        match self {
            Alpha::Rotatable => rotatable_alpha(k),
            Alpha::FaceCentred => 1.0,
            Alpha::Value(a) => a,
        }
    }
}

/// The rotatable axial distance α = (2^k)^{1/4} = 2^{k/4} for a full 2^k factorial core.
pub fn rotatable_alpha(k: usize) -> f64 {
    2f64.powf(k as f64 / 4.0)
}

/// What kind of design a [`Design`] is.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub enum DesignKind {
    /// Full factorial with the given number of levels per factor.
    FullFactorial {
        /// Levels per factor, evenly spaced over coded [−1, 1].
        levels: Vec<usize>,
    },
    /// One factor varied over evenly spaced levels in [−1, 1], the others at their centre.
    SingleFactor {
        /// Index of the varied factor.
        varied: usize,
        /// Number of levels.
        levels: usize,
    },
    /// Central composite: 2^k factorial, 2k axial points at ±α, centre points.
    CentralComposite {
        /// The axial distance.
        alpha: f64,
    },
    /// Box–Behnken: ±1 on each pair of factors, the others at 0, plus centre points.
    BoxBehnken,
    /// Latin hypercube over coded [−1, 1], from a seeded generator.
    LatinHypercube {
        /// The seed.
        seed: u64,
    },
    /// Runs given by the caller.
    Custom,
}

/// A design: factors and runs in coded units (natural units through [`Design::runs`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Design {
    kind: DesignKind,
    factors: Vec<Factor>,
    coded: Vec<Vec<f64>>,
    centre_points: usize,
}

fn check_factors(design: &'static str, factors: &[Factor]) -> Result<(), DoeError> {
    if factors.is_empty() {
        return Err(DoeError::InvalidDesign { design, problem: "no factors".into() });
    }
    for (i, f) in factors.iter().enumerate() {
        f.validate()?;
        if factors[..i].iter().any(|g| g.name == f.name) {
            return Err(DoeError::InvalidFactor { factor: f.name.clone(), problem: "name used twice".into() });
        }
    }
    Ok(())
}

impl Design {
    /// Full factorial in standard order (the first factor changes fastest); `levels[i] ≥ 2`
    /// levels of factor `i`, evenly spaced over coded [−1, 1].
    pub fn full_factorial(factors: Vec<Factor>, levels: &[usize]) -> Result<Self, DoeError> {
        const NAME: &str = "full factorial";
        check_factors(NAME, &factors)?;
        if levels.len() != factors.len() {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("{} level counts for {} factors", levels.len(), factors.len()),
            });
        }
        if let Some((i, &l)) = levels.iter().enumerate().find(|(_, &l)| l < 2) {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("factor `{}` has {l} levels; at least 2 are needed", factors[i].name),
            });
        }
        let total: usize = levels.iter().product();
        let mut coded = Vec::with_capacity(total);
        for mut index in 0..total {
            let run = levels
                .iter()
                .map(|&l| {
                    let j = index % l;
                    index /= l;
                    even_level(j, l)
                })
                .collect();
            coded.push(run);
        }
        Ok(Self { kind: DesignKind::FullFactorial { levels: levels.to_vec() }, factors, coded, centre_points: 0 })
    }

    /// Two-level full factorial 2^k at coded ±1.
    pub fn two_level_factorial(factors: Vec<Factor>) -> Result<Self, DoeError> {
        let levels = vec![2; factors.len()];
        Self::full_factorial(factors, &levels)
    }

    /// Single-factor design: factor `varied` over `levels ≥ 2` evenly spaced coded levels in
    /// [−1, 1], every other factor at its centre.
    pub fn single_factor(factors: Vec<Factor>, varied: usize, levels: usize) -> Result<Self, DoeError> {
        const NAME: &str = "single-factor";
        check_factors(NAME, &factors)?;
        if varied >= factors.len() {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("factor index {varied} out of range for {} factors", factors.len()),
            });
        }
        if levels < 2 {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("{levels} levels; at least 2 are needed"),
            });
        }
        let k = factors.len();
        let coded = (0..levels)
            .map(|j| {
                let mut run = vec![0.0; k];
                run[varied] = even_level(j, levels);
                run
            })
            .collect();
        Ok(Self { kind: DesignKind::SingleFactor { varied, levels }, factors, coded, centre_points: 0 })
    }

    /// Central composite design: the 2^k factorial (standard order), then the axial points
    /// (−α, +α on each factor in turn), then `centre_points` centre runs.
    pub fn central_composite(factors: Vec<Factor>, alpha: Alpha, centre_points: usize) -> Result<Self, DoeError> {
        const NAME: &str = "central composite";
        check_factors(NAME, &factors)?;
        let k = factors.len();
        if k < 2 {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("{k} factor; at least 2 are needed"),
            });
        }
        let a = alpha.value(k);
        if !(a.is_finite() && a > 0.0) {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("axial distance {a} is not positive"),
            });
        }
        let mut design = Self::two_level_factorial(factors)?;
        for i in 0..k {
            for sign in [-1.0, 1.0] {
                let mut run = vec![0.0; k];
                run[i] = sign * a;
                design.coded.push(run);
            }
        }
        design.kind = DesignKind::CentralComposite { alpha: a };
        Ok(design.with_centre_points(centre_points))
    }

    /// Box–Behnken design for k = 3 or 4 factors: for each pair of factors (in order (1,2),
    /// (1,3), …) the four ±1 combinations with the other factors at 0, then `centre_points`
    /// centre runs. 12 edge runs for k = 3, 24 for k = 4.
    pub fn box_behnken(factors: Vec<Factor>, centre_points: usize) -> Result<Self, DoeError> {
        const NAME: &str = "Box–Behnken";
        check_factors(NAME, &factors)?;
        let k = factors.len();
        if !(3..=4).contains(&k) {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("{k} factors; this design is defined here for 3 or 4"),
            });
        }
        let mut coded = Vec::new();
        for i in 0..k {
            for j in i + 1..k {
                for (si, sj) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                    let mut run = vec![0.0; k];
                    run[i] = si;
                    run[j] = sj;
                    coded.push(run);
                }
            }
        }
        let design = Self { kind: DesignKind::BoxBehnken, factors, coded, centre_points: 0 };
        Ok(design.with_centre_points(centre_points))
    }

    /// Latin hypercube of `runs` points over coded [−1, 1): every factor's range is cut into
    /// `runs` equal strata and each stratum holds exactly one run, at a uniform position inside
    /// it. Deterministic for a given `seed` (SplitMix64 generator, Fisher–Yates permutations).
    pub fn latin_hypercube(factors: Vec<Factor>, runs: usize, seed: u64) -> Result<Self, DoeError> {
        const NAME: &str = "Latin hypercube";
        check_factors(NAME, &factors)?;
        if runs < 2 {
            return Err(DoeError::InvalidDesign {
                design: NAME,
                problem: format!("{runs} runs; at least 2 are needed"),
            });
        }
        let k = factors.len();
        let mut rng = SplitMix64::new(seed);
        let mut coded = vec![vec![0.0; k]; runs];
        for i in 0..k {
            let mut perm: Vec<usize> = (0..runs).collect();
            rng.shuffle(&mut perm);
            for (run, &stratum) in coded.iter_mut().zip(&perm) {
                let u = (stratum as f64 + rng.next_f64()) / runs as f64;
                run[i] = -1.0 + 2.0 * u;
            }
        }
        Ok(Self { kind: DesignKind::LatinHypercube { seed }, factors, coded, centre_points: 0 })
    }

    /// A design from runs given in coded units.
    pub fn from_coded(factors: Vec<Factor>, coded: Vec<Vec<f64>>) -> Result<Self, DoeError> {
        const NAME: &str = "custom";
        check_factors(NAME, &factors)?;
        for (r, run) in coded.iter().enumerate() {
            if run.len() != factors.len() {
                return Err(DoeError::DimensionMismatch {
                    context: format!("custom design run {}", r + 1),
                    expected: factors.len(),
                    got: run.len(),
                });
            }
            if run.iter().any(|v| !v.is_finite()) {
                return Err(DoeError::InvalidDesign {
                    design: NAME,
                    problem: format!("run {} has a non-finite level", r + 1),
                });
            }
        }
        Ok(Self { kind: DesignKind::Custom, factors, coded, centre_points: 0 })
    }

    /// Appends `n` centre-point replicates (all factors at coded 0).
    #[must_use]
    pub fn with_centre_points(mut self, n: usize) -> Self {
        let k = self.factors.len();
        for _ in 0..n {
            self.coded.push(vec![0.0; k]);
        }
        self.centre_points += n;
        self
    }

    /// What kind of design this is.
    pub fn kind(&self) -> &DesignKind {
        &self.kind
    }

    /// The factors.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// Number of appended centre-point replicates.
    pub fn centre_points(&self) -> usize {
        self.centre_points
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.coded.len()
    }

    /// Whether the design has no runs.
    pub fn is_empty(&self) -> bool {
        self.coded.is_empty()
    }

    /// The runs in coded units, one row per run, one column per factor.
    pub fn coded_runs(&self) -> &[Vec<f64>] {
        &self.coded
    }

    /// The runs in natural units (`centre + step·x` per factor).
    pub fn runs(&self) -> Vec<Vec<f64>> {
        self.coded.iter().map(|run| run.iter().zip(&self.factors).map(|(&x, f)| f.decode(x)).collect()).collect()
    }
}

/// Level `j` of `l` evenly spaced levels over [−1, 1].
fn even_level(j: usize, l: usize) -> f64 {
    -1.0 + 2.0 * j as f64 / (l - 1) as f64
}

/// SplitMix64 (Steele, Lea & Flood 2014): a small, fast, deterministic generator, good enough
/// for stratified sampling and multi-start points.
#[derive(Clone, Debug)]
pub(crate) struct SplitMix64(u64);

impl SplitMix64 {
    pub(crate) fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub(crate) fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform integer in [0, n), n ≥ 1 (Lemire's multiply-shift; the tiny bias is irrelevant
    /// here).
    pub(crate) fn below(&mut self, n: usize) -> usize {
        ((self.next_u64() as u128 * n as u128) >> 64) as usize
    }

    pub(crate) fn shuffle<T>(&mut self, items: &mut [T]) {
        for i in (1..items.len()).rev() {
            let j = self.below(i + 1);
            items.swap(i, j);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(name: &str) -> Factor {
        Factor::new(name, -1.0, 1.0).unwrap()
    }

    #[test]
    fn rotatable_alpha_values() {
        assert!((rotatable_alpha(2) - std::f64::consts::SQRT_2).abs() < 1e-12);
        assert!((rotatable_alpha(3) - 1.681_792_83).abs() < 1e-8);
    }

    #[test]
    fn factorial_standard_order() {
        let d = Design::full_factorial(vec![f("A"), f("B")], &[2, 3]).unwrap();
        assert_eq!(d.len(), 6);
        assert_eq!(d.coded_runs()[0], vec![-1.0, -1.0]);
        assert_eq!(d.coded_runs()[1], vec![1.0, -1.0]);
        assert_eq!(d.coded_runs()[2], vec![-1.0, 0.0]);
    }

    #[test]
    fn single_factor_others_at_centre() {
        let d = Design::single_factor(vec![f("A"), f("B"), f("C")], 1, 5).unwrap();
        assert_eq!(d.len(), 5);
        for run in d.coded_runs() {
            assert_eq!(run[0], 0.0);
            assert_eq!(run[2], 0.0);
        }
        assert_eq!(d.coded_runs()[4][1], 1.0);
    }

    #[test]
    fn bbd_rejects_two_factors() {
        assert!(matches!(Design::box_behnken(vec![f("A"), f("B")], 3), Err(DoeError::InvalidDesign { .. })));
    }

    #[test]
    fn bad_factor_named() {
        let e = Factor::new("H", 3.0, 1.0).unwrap_err().to_string();
        assert!(e.contains("`H`") && e.contains('3'), "{e}");
    }
}
