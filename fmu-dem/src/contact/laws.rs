//! Per-material-pair choice of the contact sub-models (LIGGGHTS `GranStyle<Normal, Tangential,
//! Cohesion, Rolling>` habit): a normal law (Hertz, EEPA, hysteretic spring), a cohesion law
//! (none, JKR, linear cohesion V2) and a rolling law (CDT = EDEM standard / Type A, EPSD = Ai et
//! al. 2011 Type C), with their parameters, range checks naming the dotted field, the
//! compatibility rules checked at initialization, and the TOML forms of the scenario
//! (`normal = "hertz"` or `normal = { kind = "eepa", … }`, `cohesion = { kind = "jkr", … }`,
//! `rolling = { kind = "epsd", … }`). Equations: `/work/shared/FORCE_LAWS.md`; the per-model
//! files (`normal_eepa.rs`, `normal_hysteretic.rs`, `cohesion_jkr.rs`, `cohesion_linear.rs`,
//! `rolling_epsd.rs`) cite them. The tangential model is Mindlin for every law.
//!
//! The default of every field is today's behaviour: Hertz normal, no cohesion, CDT rolling.

use serde::{Deserialize, Serialize};

use crate::error::DemError;

/// The three sub-model choices of one material pair.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactLaws {
    /// Normal force law (elastic part and damping).
    pub normal: NormalLaw,
    /// Cohesion added to the normal force.
    pub cohesion: CohesionLaw,
    /// Rolling resistance law (its coefficient μr is `InteractionPair::rolling_friction`).
    pub rolling: RollingLaw,
}

/// Normal force law of a pair.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum NormalLaw {
    /// Hertz spring (4/3)E*√R*δ^{3/2} + Tsuji dashpot (EDEM Hertz–Mindlin no slip).
    #[default]
    Hertz,
    /// Edinburgh Elasto-Plastic Adhesion (Thakur et al. 2014).
    Eepa(EepaParams),
    /// Hysteretic linear spring (Walton & Braun 1986).
    Hysteretic(HystereticParams),
}

/// EEPA parameters (EDEM names in brackets).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EepaParams {
    /// Contact plasticity ratio λp = 1 − k1/k2 [1], 0 ≤ λp < 1.
    pub plasticity_ratio: f64,
    /// Slope exponent n [1]: 1.5 (k1 = (4/3)E*√R*) or 1 (k1 = 2E*R*).
    #[serde(default = "default_slope_exponent")]
    pub slope_exponent: f64,
    /// Tensile exponent X of the adhesive branch f0 − k_adh δ^X [1], ≥ 1.
    pub tensile_exponent: f64,
    /// Surface energy Δγ [J/m²], ≥ 0: the adhesive force reaches 1.5πΔγa.
    pub surface_energy: f64,
    /// Constant pull-off force f0 [N], ≤ 0 (added to every branch; negative = attractive).
    #[serde(default)]
    pub pull_off_force: f64,
    /// Tangential stiffness multiplier ξ [1], > 0: k_t = ξ·8G*√(R*δ).
    #[serde(default = "one")]
    pub tangential_stiffness_multiplier: f64,
}

fn default_slope_exponent() -> f64 {
    1.5
}
fn one() -> f64 {
    1.0
}

/// Hysteretic spring parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HystereticParams {
    /// Yield strength Y [Pa] of the pair, min(Y1, Y2) in EDEM; the loading stiffness is
    /// K1 = 5 R* Y [N/m] and the unloading stiffness K2 = K1/e².
    pub yield_strength: f64,
}

/// Cohesion law of a pair.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum CohesionLaw {
    /// No cohesion (costs nothing).
    #[default]
    None,
    /// JKR (EDEM "Hertz-Mindlin with JKR"); needs the Hertz normal law.
    Jkr {
        /// Surface energy γ [J/m²], > 0; pull-off force (3/2)πγR*.
        surface_energy: f64,
    },
    /// EDEM "Linear Cohesion V2": F = −k π R* δ.
    Linear {
        /// Cohesion energy density k [J/m³], ≥ 0.
        energy_density: f64,
    },
}

/// Rolling resistance law of a pair (μr = `rolling_friction`; μr = 0 switches any law off).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum RollingLaw {
    /// Constant directional torque τ = −μr Fn Ri ω̂i (EDEM standard, Type A).
    #[default]
    Cdt,
    /// Elastic–plastic spring–dashpot (Ai et al. 2011 Type C, LIGGGHTS `epsd`).
    Epsd {
        /// Viscous damping ratio ηr [1], ≥ 0 (Ai et al. use 0.3).
        damping: f64,
    },
}

fn positive(field: String, v: f64, unit: &str) -> Result<(), DemError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(DemError::param(field, v, format!("must be finite and > 0{unit}")))
    }
}

fn non_negative(field: String, v: f64, unit: &str) -> Result<(), DemError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(DemError::param(field, v, format!("must be finite and >= 0{unit}")))
    }
}

impl ContactLaws {
    /// True for Hertz + no cohesion + CDT, the laws of the plain Hertz–Mindlin kernel.
    #[must_use]
    pub fn is_plain(&self) -> bool {
        matches!((self.normal, self.cohesion, self.rolling), (NormalLaw::Hertz, CohesionLaw::None, RollingLaw::Cdt))
    }

    /// Check ranges and combinations; `prefix` names the pair (`soil_soil` gives
    /// `soil_soil.cohesion.surface_energy`).
    pub fn validate(&self, prefix: &str) -> Result<(), DemError> {
        match self.normal {
            NormalLaw::Hertz => {}
            NormalLaw::Eepa(p) => {
                let f = |k: &str| format!("{prefix}.normal.{k}");
                if !(p.plasticity_ratio >= 0.0 && p.plasticity_ratio < 1.0) {
                    return Err(DemError::param(f("plasticity_ratio"), p.plasticity_ratio, "must be in [0, 1)"));
                }
                if !(p.slope_exponent == 1.0 || p.slope_exponent == 1.5) {
                    return Err(DemError::param(
                        f("slope_exponent"),
                        p.slope_exponent,
                        "must be 1.5 (k1 = (4/3) E* sqrt(R*)) or 1 (k1 = 2 E* R*)",
                    ));
                }
                if !(p.tensile_exponent.is_finite() && p.tensile_exponent >= 1.0) {
                    return Err(DemError::param(f("tensile_exponent"), p.tensile_exponent, "must be finite and >= 1"));
                }
                non_negative(f("surface_energy"), p.surface_energy, " J/m2")?;
                if !(p.pull_off_force.is_finite() && p.pull_off_force <= 0.0) {
                    return Err(DemError::param(
                        f("pull_off_force"),
                        p.pull_off_force,
                        "must be finite and <= 0 N (f0 is added to the force; negative = attractive)",
                    ));
                }
                positive(f("tangential_stiffness_multiplier"), p.tangential_stiffness_multiplier, "")?;
            }
            NormalLaw::Hysteretic(p) => positive(format!("{prefix}.normal.yield_strength"), p.yield_strength, " Pa")?,
        }
        match self.cohesion {
            CohesionLaw::None => {}
            CohesionLaw::Jkr { surface_energy } => {
                positive(format!("{prefix}.cohesion.surface_energy"), surface_energy, " J/m2")?;
            }
            CohesionLaw::Linear { energy_density } => {
                non_negative(format!("{prefix}.cohesion.energy_density"), energy_density, " J/m3")?;
            }
        }
        if let RollingLaw::Epsd { damping } = self.rolling {
            non_negative(format!("{prefix}.rolling.damping"), damping, "")?;
        }
        match (self.normal, self.cohesion) {
            (NormalLaw::Eepa(_), CohesionLaw::Jkr { .. } | CohesionLaw::Linear { .. }) => Err(DemError::config(
                format!("{prefix}.cohesion"),
                "EEPA has its own adhesive branch (normal.surface_energy, normal.pull_off_force); cohesion must be none",
            )),
            (NormalLaw::Hysteretic(_), CohesionLaw::Jkr { .. }) => Err(DemError::config(
                format!("{prefix}.cohesion"),
                "JKR replaces the Hertz force-overlap curve (EDEM Hertz-Mindlin with JKR); it needs normal = \"hertz\"",
            )),
            _ => Ok(()),
        }
    }
}

/// The TOML forms used by the scenario: a tagged table `{ kind = "…", … }`, and for parameterless
/// choices also the bare string (`normal = "hertz"`, `cohesion = "none"`, `rolling = "cdt"`).
pub(crate) mod toml_form {
    use serde::de::{self, MapAccess, Visitor};
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::{CohesionLaw, EepaParams, HystereticParams, NormalLaw, RollingLaw};

    #[derive(Serialize, Deserialize)]
    #[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
    enum NormalTagged {
        Hertz,
        Eepa(EepaParams),
        Hysteretic(HystereticParams),
    }

    #[derive(Serialize, Deserialize)]
    #[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
    enum CohesionTagged {
        None,
        Jkr { surface_energy: f64 },
        Linear { energy_density: f64 },
    }

    #[derive(Serialize, Deserialize)]
    #[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
    enum RollingTagged {
        Cdt,
        Epsd { damping: f64 },
    }

    /// Deserialize a bare string (only the parameterless kinds) or a tagged table.
    fn visit<'de, D, T, Tagged>(
        d: D,
        what: &'static str,
        kinds: &'static [&'static str],
        bare: fn(&str) -> Option<T>,
        from: fn(Tagged) -> T,
    ) -> Result<T, D::Error>
    where
        D: Deserializer<'de>,
        Tagged: Deserialize<'de>,
    {
        struct V<T, Tagged> {
            what: &'static str,
            kinds: &'static [&'static str],
            bare: fn(&str) -> Option<T>,
            from: fn(Tagged) -> T,
        }
        impl<'de, T, Tagged: Deserialize<'de>> Visitor<'de> for V<T, Tagged> {
            type Value = T;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "{} as a string or a table {{ kind = ... }} with kind one of {:?}", self.what, self.kinds)
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<T, E> {
                match (self.bare)(s) {
                    Some(v) => Ok(v),
                    None if self.kinds.contains(&s) => Err(E::custom(format!(
                        "{} `{s}` needs parameters: write {} = {{ kind = \"{s}\", ... }}",
                        self.what, self.what
                    ))),
                    None => Err(E::unknown_variant(s, self.kinds)),
                }
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<T, A::Error> {
                Tagged::deserialize(de::value::MapAccessDeserializer::new(map)).map(self.from)
            }
        }
        d.deserialize_any(V { what, kinds, bare, from })
    }

    pub mod normal {
        use super::*;

        pub fn serialize<S: Serializer>(v: &NormalLaw, s: S) -> Result<S::Ok, S::Error> {
            match *v {
                NormalLaw::Hertz => s.serialize_str("hertz"),
                NormalLaw::Eepa(p) => NormalTagged::Eepa(p).serialize(s),
                NormalLaw::Hysteretic(p) => NormalTagged::Hysteretic(p).serialize(s),
            }
        }

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<NormalLaw, D::Error> {
            visit(
                d,
                "normal",
                &["hertz", "eepa", "hysteretic"],
                |s| (s == "hertz").then_some(NormalLaw::Hertz),
                |t: NormalTagged| match t {
                    NormalTagged::Hertz => NormalLaw::Hertz,
                    NormalTagged::Eepa(p) => NormalLaw::Eepa(p),
                    NormalTagged::Hysteretic(p) => NormalLaw::Hysteretic(p),
                },
            )
        }
    }

    pub mod cohesion {
        use super::*;

        pub fn serialize<S: Serializer>(v: &CohesionLaw, s: S) -> Result<S::Ok, S::Error> {
            match *v {
                CohesionLaw::None => s.serialize_str("none"),
                CohesionLaw::Jkr { surface_energy } => CohesionTagged::Jkr { surface_energy }.serialize(s),
                CohesionLaw::Linear { energy_density } => CohesionTagged::Linear { energy_density }.serialize(s),
            }
        }

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<CohesionLaw, D::Error> {
            visit(
                d,
                "cohesion",
                &["none", "jkr", "linear"],
                |s| (s == "none").then_some(CohesionLaw::None),
                |t: CohesionTagged| match t {
                    CohesionTagged::None => CohesionLaw::None,
                    CohesionTagged::Jkr { surface_energy } => CohesionLaw::Jkr { surface_energy },
                    CohesionTagged::Linear { energy_density } => CohesionLaw::Linear { energy_density },
                },
            )
        }
    }

    pub mod rolling {
        use super::*;

        pub fn serialize<S: Serializer>(v: &RollingLaw, s: S) -> Result<S::Ok, S::Error> {
            match *v {
                RollingLaw::Cdt => s.serialize_str("cdt"),
                RollingLaw::Epsd { damping } => RollingTagged::Epsd { damping }.serialize(s),
            }
        }

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<RollingLaw, D::Error> {
            visit(
                d,
                "rolling",
                &["cdt", "epsd"],
                |s| (s == "cdt").then_some(RollingLaw::Cdt),
                |t: RollingTagged| match t {
                    RollingTagged::Cdt => RollingLaw::Cdt,
                    RollingTagged::Epsd { damping } => RollingLaw::Epsd { damping },
                },
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incompatible_combinations_are_named() {
        let eepa = EepaParams {
            plasticity_ratio: 0.3,
            slope_exponent: 1.5,
            tensile_exponent: 2.69,
            surface_energy: 76.0,
            pull_off_force: 0.0,
            tangential_stiffness_multiplier: 0.59,
        };
        let l = ContactLaws {
            normal: NormalLaw::Eepa(eepa),
            cohesion: CohesionLaw::Jkr { surface_energy: 0.1 },
            ..Default::default()
        };
        let e = l.validate("soil_soil").unwrap_err().to_string();
        assert!(e.contains("soil_soil.cohesion") && e.contains("EEPA"), "{e}");
        let l = ContactLaws {
            normal: NormalLaw::Hysteretic(HystereticParams { yield_strength: 1e6 }),
            cohesion: CohesionLaw::Jkr { surface_energy: 0.1 },
            ..Default::default()
        };
        assert!(l.validate("soil_wall").unwrap_err().to_string().contains("soil_wall.cohesion"));
        let l =
            ContactLaws { normal: NormalLaw::Eepa(EepaParams { slope_exponent: 1.2, ..eepa }), ..Default::default() };
        assert!(l.validate("p").unwrap_err().to_string().contains("p.normal.slope_exponent"));
        let l =
            ContactLaws { normal: NormalLaw::Eepa(EepaParams { pull_off_force: 0.1, ..eepa }), ..Default::default() };
        assert!(l.validate("p").unwrap_err().to_string().contains("p.normal.pull_off_force"));
        let l = ContactLaws { rolling: RollingLaw::Epsd { damping: -1.0 }, ..Default::default() };
        assert!(l.validate("p").unwrap_err().to_string().contains("p.rolling.damping"));
        assert!(ContactLaws::default().is_plain());
        let ok = ContactLaws {
            normal: NormalLaw::Hysteretic(HystereticParams { yield_strength: 1e6 }),
            cohesion: CohesionLaw::Linear { energy_density: 3e4 },
            rolling: RollingLaw::Epsd { damping: 0.3 },
        };
        ok.validate("p").unwrap();
        assert!(!ok.is_plain());
    }
}
