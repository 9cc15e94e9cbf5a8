//! Polynomial model terms (monomials in the factors) of response surfaces: linear,
//! two-factor-interaction and full quadratic models in Design-Expert order (intercept, mains,
//! interactions, squares); names such as `H`, `H*V`, `H^2`; parsing of `H`, `HV`, `H*V`, `H^2`,
//! `H²` and `H2`; and the expansion of coded-unit coefficients into natural units by
//! substituting x = (z − centre)/step (binomial expansion of each monomial).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::design::Factor;
use super::error::DoeError;

/// A monomial ∏ xᵢ^{pᵢ} in the factors; all powers zero is the intercept.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct Term {
    powers: Vec<u32>,
}

impl Term {
    /// A term from its powers, one per factor.
    pub fn from_powers(powers: Vec<u32>) -> Self {
        Self { powers }
    }

    /// The intercept for `k` factors.
    pub fn intercept(k: usize) -> Self {
        Self { powers: vec![0; k] }
    }

    /// The main effect of factor `i`.
    pub fn linear(k: usize, i: usize) -> Self {
        let mut powers = vec![0; k];
        powers[i] = 1;
        Self { powers }
    }

    /// The interaction of factors `i` and `j`.
    pub fn interaction(k: usize, i: usize, j: usize) -> Self {
        let mut powers = vec![0; k];
        powers[i] += 1;
        powers[j] += 1;
        Self { powers }
    }

    /// The square of factor `i`.
    pub fn square(k: usize, i: usize) -> Self {
        let mut powers = vec![0; k];
        powers[i] = 2;
        Self { powers }
    }

    /// The power of each factor.
    pub fn powers(&self) -> &[u32] {
        &self.powers
    }

    /// Total degree.
    pub fn degree(&self) -> u32 {
        self.powers.iter().sum()
    }

    /// Whether this is the intercept.
    pub fn is_intercept(&self) -> bool {
        self.degree() == 0
    }

    /// The monomial's value at `x`.
    pub fn eval(&self, x: &[f64]) -> f64 {
        self.powers.iter().zip(x).map(|(&p, &v)| v.powi(p as i32)).product()
    }

    /// Whether `other` divides this term (is a lower-order parent of it), `other ≠ self`.
    pub fn has_parent(&self, other: &Term) -> bool {
        self != other && other.powers.iter().zip(&self.powers).all(|(o, s)| o <= s)
    }

    /// The name: `Intercept`, `H`, `H*V`, `H^2`.
    pub fn name(&self, factors: &[String]) -> String {
        if self.is_intercept() {
            return "Intercept".to_string();
        }
        let parts: Vec<String> = self
            .powers
            .iter()
            .zip(factors)
            .filter(|(&p, _)| p > 0)
            .map(|(&p, n)| if p == 1 { n.clone() } else { format!("{n}^{p}") })
            .collect();
        parts.join("*")
    }

    /// Parses a term: `Intercept` or `1`; factors joined by `*` (`H*V`), each optionally raised
    /// by `^p`, `²`, `³` or a trailing digit (`H2`, as printed in ANOVA tables); or, when every
    /// factor name is a single character, the compact form `HV`.
    pub fn parse(text: &str, factors: &[String]) -> Result<Self, DoeError> {
        let bad = |problem: String| DoeError::InvalidTerm { term: text.to_string(), problem };
        let t = text.trim();
        let k = factors.len();
        if t.eq_ignore_ascii_case("intercept") || t == "1" {
            return Ok(Self::intercept(k));
        }
        let index = |name: &str| factors.iter().position(|f| f == name);
        let mut powers = vec![0u32; k];
        let single_char = factors.iter().all(|f| f.chars().count() == 1);
        for piece in t.split('*').map(str::trim) {
            if piece.is_empty() {
                return Err(bad("empty factor between `*`".into()));
            }
            if let Some(i) = index(piece) {
                powers[i] += 1;
                continue;
            }
            if let Some((base, p)) = split_power(piece) {
                if let Some(i) = index(base) {
                    powers[i] += p;
                    continue;
                }
            }
            if single_char {
                let mut ok = true;
                let mut local = vec![0u32; k];
                let chars: Vec<char> = piece.chars().collect();
                let mut c = 0;
                while c < chars.len() {
                    match index(&chars[c].to_string()) {
                        Some(i) => {
                            let mut p = 1;
                            if c + 1 < chars.len() {
                                if let Some(d) = power_char(chars[c + 1]) {
                                    p = d;
                                    c += 1;
                                }
                            }
                            local[i] += p;
                        }
                        None => {
                            ok = false;
                            break;
                        }
                    }
                    c += 1;
                }
                if ok {
                    for (a, b) in powers.iter_mut().zip(local) {
                        *a += b;
                    }
                    continue;
                }
            }
            return Err(bad(format!("`{piece}` is not one of the factors {}", factors.join(", "))));
        }
        Ok(Self { powers })
    }
}

fn power_char(c: char) -> Option<u32> {
    match c {
        '²' => Some(2),
        '³' => Some(3),
        d if d.is_ascii_digit() && d != '0' && d != '1' => d.to_digit(10),
        _ => None,
    }
}

fn split_power(piece: &str) -> Option<(&str, u32)> {
    if let Some((base, p)) = piece.split_once('^') {
        return p.trim().parse().ok().filter(|&p: &u32| p >= 1).map(|p| (base.trim(), p));
    }
    let last = piece.chars().last()?;
    let p = power_char(last)?;
    Some((&piece[..piece.len() - last.len_utf8()], p))
}

/// The standard polynomial models.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelOrder {
    /// Intercept and main effects.
    Linear,
    /// Linear plus all two-factor interactions ("2FI").
    TwoFactorInteraction,
    /// 2FI plus all squares.
    Quadratic,
}

impl ModelOrder {
    /// The model's terms for `k` factors, in Design-Expert order: intercept, A, B, …, AB, AC,
    /// …, BC, …, A², B², ….
    pub fn terms(self, k: usize) -> Vec<Term> {
        let mut terms = vec![Term::intercept(k)];
        terms.extend((0..k).map(|i| Term::linear(k, i)));
        if self != ModelOrder::Linear {
            for i in 0..k {
                for j in i + 1..k {
                    terms.push(Term::interaction(k, i, j));
                }
            }
        }
        if self == ModelOrder::Quadratic {
            terms.extend((0..k).map(|i| Term::square(k, i)));
        }
        terms
    }

    /// A short label: "linear", "2FI", "quadratic".
    pub fn label(self) -> &'static str {
        match self {
            ModelOrder::Linear => "linear",
            ModelOrder::TwoFactorInteraction => "2FI",
            ModelOrder::Quadratic => "quadratic",
        }
    }
}

/// Expands coded-unit coefficients into natural units: each coded term ∏ ((zᵢ − cᵢ)/sᵢ)^{pᵢ} is
/// multiplied out. The result lists the model's terms first (in model order), then any natural
/// terms a non-hierarchical model produces that are not among them.
pub(crate) fn coded_to_natural(terms: &[Term], coef: &[f64], factors: &[Factor]) -> Vec<(Term, f64)> {
    let mut acc: BTreeMap<Term, f64> = BTreeMap::new();
    for (term, &b) in terms.iter().zip(coef) {
        let mut partial: Vec<(Vec<u32>, f64)> = vec![(Vec::new(), b)];
        for (&p, f) in term.powers.iter().zip(factors) {
            let (c, s) = (f.centre(), f.step());
            let mut next = Vec::new();
            for (powers, value) in &partial {
                for m in 0..=p {
                    let factor = binomial(p, m) * (-c).powi((p - m) as i32) / s.powi(p as i32);
                    let mut pw = powers.clone();
                    pw.push(m);
                    next.push((pw, value * factor));
                }
            }
            partial = next;
        }
        for (powers, value) in partial {
            *acc.entry(Term::from_powers(powers)).or_insert(0.0) += value;
        }
    }
    let mut out: Vec<(Term, f64)> = terms.iter().map(|t| (t.clone(), acc.remove(t).unwrap_or(0.0))).collect();
    out.extend(acc.into_iter().filter(|(_, v)| *v != 0.0));
    out
}

fn binomial(n: u32, k: u32) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn quadratic_order_and_names() {
        let n = names(&["H", "V"]);
        let t: Vec<String> = ModelOrder::Quadratic.terms(2).iter().map(|t| t.name(&n)).collect();
        assert_eq!(t, ["Intercept", "H", "V", "H*V", "H^2", "V^2"]);
        assert_eq!(ModelOrder::Quadratic.terms(3).len(), 10);
    }

    #[test]
    fn parse_forms() {
        let n = names(&["H", "V"]);
        let hv = Term::interaction(2, 0, 1);
        assert_eq!(Term::parse("HV", &n).unwrap(), hv);
        assert_eq!(Term::parse("H*V", &n).unwrap(), hv);
        assert_eq!(Term::parse("H^2", &n).unwrap(), Term::square(2, 0));
        assert_eq!(Term::parse("H2", &n).unwrap(), Term::square(2, 0));
        assert_eq!(Term::parse("V²", &n).unwrap(), Term::square(2, 1));
        assert!(Term::parse("X", &n).is_err());
        let long = names(&["depth", "speed"]);
        assert_eq!(Term::parse("depth*speed", &long).unwrap(), hv);
        assert_eq!(Term::parse("speed^2", &long).unwrap(), Term::square(2, 1));
    }

    #[test]
    fn natural_expansion_matches_direct_evaluation() {
        let f = vec![Factor::new("A", 10.0, 20.0).unwrap(), Factor::new("B", 0.0, 4.0).unwrap()];
        let terms = ModelOrder::Quadratic.terms(2);
        let coef = [1.0, 2.0, -3.0, 0.5, 0.25, -1.5];
        let nat = coded_to_natural(&terms, &coef, &f);
        let z = [13.0, 3.3];
        let x: Vec<f64> = z.iter().zip(&f).map(|(&z, f)| f.encode(z)).collect();
        let coded: f64 = terms.iter().zip(coef).map(|(t, b)| b * t.eval(&x)).sum();
        let natural: f64 = nat.iter().map(|(t, b)| b * t.eval(&z)).sum();
        assert!((coded - natural).abs() < 1e-12);
        assert_eq!(nat.len(), 6);
    }
}
