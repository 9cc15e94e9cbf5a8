//! Materials and material-pair interactions, mixed into per-pair coefficient tables before the
//! time loop: 1/E* = (1−νi²)/Ei + (1−νj²)/Ej, 1/G* = 2(2−νi)(1+νi)/Ei + 2(2−νj)(1+νj)/Ej and
//! the damping ratio β = ln e / √(ln²e + π²) (EDEM "Hertz-Mindlin (no slip)", Tsuji et al. 1992);
//! and, per pair, the contact sub-model choice ([`ContactLaws`]) mixed into [`PairModel`]
//! coefficients (`contact/composed.rs`).

use serde::{Deserialize, Serialize};

use crate::contact::{ContactLaws, PairModel};
use crate::error::DemError;

/// Bulk elastic material of particles, walls or tools.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Density [kg/m³].
    pub density: f64,
    /// Young's modulus [Pa].
    pub youngs_modulus: f64,
    /// Poisson's ratio [1], 0 ≤ ν < 0.5.
    pub poisson: f64,
}

impl Material {
    /// Check ranges: ρ > 0, E > 0, 0 ≤ ν < 0.5. `prefix` names the material in errors
    /// (e.g. `soil` gives `soil.youngs_modulus`).
    pub fn validate(&self, prefix: &str) -> Result<(), DemError> {
        if !(self.density.is_finite() && self.density > 0.0) {
            return Err(DemError::param(format!("{prefix}.density"), self.density, "must be finite and > 0 kg/m3"));
        }
        if !(self.youngs_modulus.is_finite() && self.youngs_modulus > 0.0) {
            return Err(DemError::param(
                format!("{prefix}.youngs_modulus"),
                self.youngs_modulus,
                "must be finite and > 0 Pa",
            ));
        }
        if !(self.poisson >= 0.0 && self.poisson < 0.5) {
            return Err(DemError::param(format!("{prefix}.poisson"), self.poisson, "must be in [0, 0.5)"));
        }
        Ok(())
    }

    /// Shear modulus G = E / (2(1+ν)) [Pa].
    #[must_use]
    pub fn shear_modulus(&self) -> f64 {
        self.youngs_modulus / (2.0 * (1.0 + self.poisson))
    }

    /// Rayleigh time T_R = π R √(ρ/G) / (0.1631 ν + 0.8766) [s] of a sphere of radius `radius` [m]
    /// (EDEM "Estimate Simulation Time").
    #[must_use]
    pub fn rayleigh_time(&self, radius: f64) -> f64 {
        std::f64::consts::PI * radius * (self.density / self.shear_modulus()).sqrt() / (0.1631 * self.poisson + 0.8766)
    }
}

/// Contact properties of a pair of materials.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InteractionPair {
    /// Coefficient of restitution e [1], 0 < e ≤ 1 (sets the normal and tangential damping).
    pub restitution: f64,
    /// Static (Coulomb) friction coefficient μs [1], ≥ 0.
    pub friction: f64,
    /// Rolling friction coefficient μr [1] (EDEM standard / CDT, Type A), ≥ 0; 0 = off.
    #[serde(default)]
    pub rolling_friction: f64,
}

impl InteractionPair {
    /// Check ranges: 0 < e ≤ 1, μs ≥ 0, μr ≥ 0. `prefix` names the pair in errors.
    pub fn validate(&self, prefix: &str) -> Result<(), DemError> {
        if !(self.restitution > 0.0 && self.restitution <= 1.0) {
            return Err(DemError::param(format!("{prefix}.restitution"), self.restitution, "must be in (0, 1]"));
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(DemError::param(format!("{prefix}.friction"), self.friction, "must be finite and >= 0"));
        }
        if !(self.rolling_friction.is_finite() && self.rolling_friction >= 0.0) {
            return Err(DemError::param(
                format!("{prefix}.rolling_friction"),
                self.rolling_friction,
                "must be finite and >= 0",
            ));
        }
        Ok(())
    }
}

/// Damping ratio β = ln e / √(ln²e + π²) (≤ 0; 0 for e = 1).
#[must_use]
pub fn damping_ratio(restitution: f64) -> f64 {
    let l = restitution.ln();
    l / (l * l + std::f64::consts::PI * std::f64::consts::PI).sqrt()
}

/// Handle of a material in a [`MaterialTable`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct MaterialId(pub u16);

/// Pre-mixed coefficients of one material pair, used in the contact loop.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairCoeffs {
    /// Effective Young's modulus E* [Pa].
    pub e_star: f64,
    /// Effective shear modulus G* [Pa].
    pub g_star: f64,
    /// Damping factor −2√(5/6)·β ≥ 0 [1]; the dampers are γ = factor·√(S m*).
    pub damping: f64,
    /// Static friction μs [1].
    pub friction: f64,
    /// Rolling friction μr [1].
    pub rolling_friction: f64,
    /// √(St/Sn) = √(4 G*/E*) [1]: tangential damper γt = γn · this.
    pub tangential_damping_ratio: f64,
}

impl PairCoeffs {
    /// Mix two materials with their interaction.
    #[must_use]
    pub fn mix(a: &Material, b: &Material, pair: &InteractionPair) -> Self {
        let inv_e = (1.0 - a.poisson * a.poisson) / a.youngs_modulus + (1.0 - b.poisson * b.poisson) / b.youngs_modulus;
        let inv_g = 2.0 * (2.0 - a.poisson) * (1.0 + a.poisson) / a.youngs_modulus
            + 2.0 * (2.0 - b.poisson) * (1.0 + b.poisson) / b.youngs_modulus;
        Self {
            tangential_damping_ratio: (4.0 * inv_e / inv_g).sqrt(),
            e_star: 1.0 / inv_e,
            g_star: 1.0 / inv_g,
            damping: -2.0 * (5.0f64 / 6.0).sqrt() * damping_ratio(pair.restitution),
            friction: pair.friction,
            rolling_friction: pair.rolling_friction,
        }
    }
}

/// Materials and the mixed coefficient table of every pair that has an interaction.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MaterialTable {
    names: Vec<String>,
    materials: Vec<Material>,
    interactions: Vec<Option<InteractionPair>>,
    coeffs: Vec<Option<PairCoeffs>>,
    /// Sub-model choice per pair (default: plain Hertz–Mindlin).
    laws: Vec<ContactLaws>,
    /// Mixed sub-model coefficients of every pair with an interaction.
    models: Vec<Option<PairModel>>,
    /// Some pair with an interaction uses other than the plain Hertz–Mindlin laws.
    composed: bool,
}

impl MaterialTable {
    /// Empty table.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a material (validated; errors name `name.field`).
    pub fn add(&mut self, name: &str, m: Material) -> Result<MaterialId, DemError> {
        m.validate(name)?;
        if self.materials.len() >= u16::MAX as usize {
            return Err(DemError::config(name, "too many materials"));
        }
        let id = MaterialId(self.materials.len() as u16);
        self.names.push(name.to_string());
        self.materials.push(m);
        let n = self.materials.len();
        // Grow the n×n tables, keeping existing entries.
        let mut inter = vec![None; n * n];
        let mut co = vec![None; n * n];
        let mut laws = vec![ContactLaws::default(); n * n];
        let mut models = vec![None; n * n];
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                inter[i * n + j] = self.interactions[i * (n - 1) + j];
                co[i * n + j] = self.coeffs[i * (n - 1) + j];
                laws[i * n + j] = self.laws[i * (n - 1) + j];
                models[i * n + j] = self.models[i * (n - 1) + j];
            }
        }
        self.interactions = inter;
        self.coeffs = co;
        self.laws = laws;
        self.models = models;
        self.update_plain();
        Ok(id)
    }

    /// Set the interaction of a pair (symmetric; validated, errors name `a_b.field`).
    pub fn set_interaction(&mut self, a: MaterialId, b: MaterialId, p: InteractionPair) -> Result<(), DemError> {
        let n = self.materials.len();
        let (ia, ib) = (a.0 as usize, b.0 as usize);
        if ia >= n || ib >= n {
            return Err(DemError::config("interaction", format!("unknown material id {ia} or {ib}")));
        }
        p.validate(&format!("{}_{}", self.names[ia], self.names[ib]))?;
        let c = PairCoeffs::mix(&self.materials[ia], &self.materials[ib], &p);
        let model = PairModel::mix(&self.laws[ia * n + ib], &c, p.restitution);
        for (x, y) in [(ia, ib), (ib, ia)] {
            self.interactions[x * n + y] = Some(p);
            self.coeffs[x * n + y] = Some(c);
            self.models[x * n + y] = Some(model);
        }
        self.update_plain();
        Ok(())
    }

    /// Choose the contact sub-models of a pair (symmetric; validated, errors name
    /// `a_b.field`). Kept when the interaction is set or replaced later.
    pub fn set_laws(&mut self, a: MaterialId, b: MaterialId, laws: ContactLaws) -> Result<(), DemError> {
        let n = self.materials.len();
        let (ia, ib) = (a.0 as usize, b.0 as usize);
        if ia >= n || ib >= n {
            return Err(DemError::config("contact laws", format!("unknown material id {ia} or {ib}")));
        }
        laws.validate(&format!("{}_{}", self.names[ia], self.names[ib]))?;
        for (x, y) in [(ia, ib), (ib, ia)] {
            self.laws[x * n + y] = laws;
        }
        self.remix();
        Ok(())
    }

    /// The sub-model choice of a pair.
    #[must_use]
    pub fn laws(&self, a: MaterialId, b: MaterialId) -> ContactLaws {
        self.laws[a.0 as usize * self.materials.len() + b.0 as usize]
    }

    /// True if every pair with an interaction uses plain Hertz–Mindlin (Hertz, no cohesion,
    /// CDT): the step then runs the plain kernel.
    #[inline]
    #[must_use]
    pub fn all_plain(&self) -> bool {
        !self.composed
    }

    /// Largest JKR gap −δc [m] of any pair for effective radii up to `r_eff` [m] (0 without JKR).
    #[must_use]
    pub fn max_gap(&self, r_eff: f64) -> f64 {
        self.models.iter().flatten().map(|m| m.gap(r_eff)).fold(0.0, f64::max)
    }

    fn update_plain(&mut self) {
        self.composed = !self.models.iter().flatten().all(PairModel::is_plain);
    }

    /// A copy with every pair's sliding friction capped at `friction` and rolling friction
    /// off: the "lubricated" contacts used while a bed settles into a dense random packing.
    pub fn with_friction_capped(&self, friction: f64) -> Result<Self, DemError> {
        let n = self.materials.len();
        let mut t = self.clone();
        for a in 0..n {
            for b in a..n {
                if let Some(p) = self.interactions[a * n + b] {
                    let q = InteractionPair { friction: p.friction.min(friction), rolling_friction: 0.0, ..p };
                    t.set_interaction(MaterialId(a as u16), MaterialId(b as u16), q)?;
                }
            }
        }
        Ok(t)
    }

    /// Replace a material's properties and re-mix every pair it takes part in.
    pub fn set_material(&mut self, id: MaterialId, m: Material) -> Result<(), DemError> {
        let i = id.0 as usize;
        let name = self.names.get(i).cloned().ok_or_else(|| DemError::config("material", "unknown id"))?;
        m.validate(&name)?;
        self.materials[i] = m;
        self.remix();
        Ok(())
    }

    fn remix(&mut self) {
        let n = self.materials.len();
        for x in 0..n {
            for y in 0..n {
                self.coeffs[x * n + y] =
                    self.interactions[x * n + y].map(|p| PairCoeffs::mix(&self.materials[x], &self.materials[y], &p));
                self.models[x * n + y] = match (self.interactions[x * n + y], self.coeffs[x * n + y]) {
                    (Some(p), Some(c)) => Some(PairModel::mix(&self.laws[x * n + y], &c, p.restitution)),
                    _ => None,
                };
            }
        }
        self.update_plain();
    }

    /// Number of materials.
    #[must_use]
    pub fn len(&self) -> usize {
        self.materials.len()
    }

    /// True if there is no material.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.materials.is_empty()
    }

    /// The material with handle `id`.
    #[must_use]
    pub fn material(&self, id: MaterialId) -> &Material {
        &self.materials[id.0 as usize]
    }

    /// The name a material was added with.
    #[must_use]
    pub fn name(&self, id: MaterialId) -> &str {
        &self.names[id.0 as usize]
    }

    /// Handle of the material called `name`.
    #[must_use]
    pub fn find(&self, name: &str) -> Option<MaterialId> {
        self.names.iter().position(|n| n == name).map(|i| MaterialId(i as u16))
    }

    /// Mixed coefficients of a pair, if an interaction was set.
    #[inline]
    #[must_use]
    pub fn coeffs(&self, a: u16, b: u16) -> Option<&PairCoeffs> {
        self.coeffs[a as usize * self.materials.len() + b as usize].as_ref()
    }

    /// Mixed coefficients of a pair; panics if the pair has no interaction (the world checks
    /// every pair that can meet when it is built).
    #[inline]
    #[must_use]
    pub(crate) fn pair(&self, a: u16, b: u16) -> &PairCoeffs {
        self.coeffs[a as usize * self.materials.len() + b as usize]
            .as_ref()
            .expect("material pair without interaction (checked at build)")
    }

    /// Mixed sub-model coefficients of a pair; panics like [`pair`](Self::pair).
    #[inline]
    #[must_use]
    pub(crate) fn model(&self, a: u16, b: u16) -> &PairModel {
        self.models[a as usize * self.materials.len() + b as usize]
            .as_ref()
            .expect("material pair without interaction (checked at build)")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beta_limits_and_mixing() {
        assert_eq!(damping_ratio(1.0), 0.0);
        let b = damping_ratio(0.5);
        assert!((b - (0.5f64.ln() / (0.5f64.ln().powi(2) + std::f64::consts::PI.powi(2)).sqrt())).abs() < 1e-15);
        let glass = Material { density: 2800.0, youngs_modulus: 48e9, poisson: 0.2 };
        let c = PairCoeffs::mix(
            &glass,
            &glass,
            &InteractionPair { restitution: 1.0, friction: 0.35, rolling_friction: 0.0 },
        );
        assert!((c.e_star - 25e9).abs() / 25e9 < 1e-12);
        let g = glass.shear_modulus();
        assert!((c.g_star - g / (2.0 * (2.0 - 0.2))).abs() / c.g_star < 1e-12);
    }

    #[test]
    fn validation_names_fields() {
        let m = Material { density: 1.0, youngs_modulus: -1.0, poisson: 0.3 };
        let e = m.validate("soil").unwrap_err().to_string();
        assert!(e.contains("soil.youngs_modulus"), "{e}");
        let p = InteractionPair { restitution: 1.5, friction: 0.3, rolling_friction: 0.0 };
        assert!(p.validate("soil_soil").unwrap_err().to_string().contains("soil_soil.restitution"));
        let m = Material { density: 1.0, youngs_modulus: 1.0, poisson: 0.5 };
        assert!(m.validate("tool").unwrap_err().to_string().contains("tool.poisson"));
    }
}
