//! Moisture as one number: a table of soil properties at several moisture contents (e.g. seed
//! 003 Tables 1–2 at 1/6/12/18 %, seed 004 Table 1 at 0/25/50 %) and the moisture content
//! `soil.moisture` [%] at which the scenario runs; every column is interpolated linearly between
//! the two rows that bracket it, v = (1 − t) v_k + t v_{k+1}, t = (m − m_k)/(m_{k+1} − m_k), so
//! a row's moisture reproduces the row exactly. Outside the table range is an error naming the
//! value and the range.
//!
//! Columns (each optional, but a column given in one row must be given in every row): material
//! columns set `[soil]`: `density` [kg/m³], `poisson` [1], `shear_modulus` [Pa] (sets
//! youngs_modulus = 2G(1 + ν) with the interpolated ν, as the seeds tabulate G) or
//! `youngs_modulus` [Pa]; interaction columns set each pair named in `pairs` (default
//! `["soil_soil"]`): `restitution` [1], `friction` [1], `rolling_friction` [1],
//! `surface_energy` [J/m²] (the pair's JKR γ or EEPA Δγ) and `cohesion_energy_density` [J/m³]
//! (the pair's linear cohesion k), `yield_strength` [Pa] (the pair's hysteretic-spring Y, seed 003
//! Table 1).

use serde::{Deserialize, Serialize};

use crate::error::DemError;

/// The `[soil_moisture]` section.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoistureSpec {
    /// Moisture content [%] (the FMI parameter `soil.moisture`), within the table range.
    pub moisture: f64,
    /// Pairs whose interaction columns the table sets: `soil_soil`, `soil_tool`, `soil_wall`.
    #[serde(default = "default_pairs")]
    pub pairs: Vec<String>,
    /// Rows in strictly ascending moisture.
    pub table: Vec<MoistureRow>,
}

fn default_pairs() -> Vec<String> {
    vec!["soil_soil".to_string()]
}

/// One row of the moisture table (units as in the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoistureRow {
    /// Moisture content [%].
    pub moisture: f64,
    /// Soil particle density [kg/m³].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Poisson's ratio [1].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson: Option<f64>,
    /// Shear modulus G [Pa].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_modulus: Option<f64>,
    /// Young's modulus [Pa] (instead of `shear_modulus`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus: Option<f64>,
    /// Coefficient of restitution [1].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub restitution: Option<f64>,
    /// Static friction coefficient [1].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<f64>,
    /// Rolling friction coefficient [1].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rolling_friction: Option<f64>,
    /// Surface energy (JKR γ or EEPA Δγ) [J/m²].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surface_energy: Option<f64>,
    /// Linear cohesion energy density k [J/m³].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cohesion_energy_density: Option<f64>,
    /// Hysteretic-spring yield strength Y [Pa].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yield_strength: Option<f64>,
}

/// Column names in [`MoistureRow::values`] order.
pub const COLUMNS: [&str; 10] = [
    "density",
    "poisson",
    "shear_modulus",
    "youngs_modulus",
    "restitution",
    "friction",
    "rolling_friction",
    "surface_energy",
    "cohesion_energy_density",
    "yield_strength",
];

/// Pair sections the interaction columns may set.
pub const PAIRS: [&str; 3] = ["soil_soil", "soil_tool", "soil_wall"];

impl MoistureRow {
    /// The optional columns in [`COLUMNS`] order.
    #[must_use]
    pub fn values(&self) -> [Option<f64>; 10] {
        [
            self.density,
            self.poisson,
            self.shear_modulus,
            self.youngs_modulus,
            self.restitution,
            self.friction,
            self.rolling_friction,
            self.surface_energy,
            self.cohesion_energy_density,
            self.yield_strength,
        ]
    }

    fn from_values(moisture: f64, v: [Option<f64>; 10]) -> Self {
        Self {
            moisture,
            density: v[0],
            poisson: v[1],
            shear_modulus: v[2],
            youngs_modulus: v[3],
            restitution: v[4],
            friction: v[5],
            rolling_friction: v[6],
            surface_energy: v[7],
            cohesion_energy_density: v[8],
            yield_strength: v[9],
        }
    }
}

/// Range check of one column value; `None` if fine, else the allowed range.
fn column_range(col: usize, v: f64) -> Option<&'static str> {
    let ok = v.is_finite()
        && match col {
            0 | 2 | 3 | 9 => v > 0.0,
            1 => (0.0..0.5).contains(&v),
            4 => v > 0.0 && v <= 1.0,
            _ => v >= 0.0,
        };
    if ok {
        None
    } else {
        Some(match col {
            0 | 2 | 3 | 9 => "must be finite and > 0",
            1 => "must be in [0, 0.5)",
            4 => "must be in (0, 1]",
            _ => "must be finite and >= 0",
        })
    }
}

impl MoistureSpec {
    /// Smallest and largest tabulated moisture [%].
    #[must_use]
    pub fn range(&self) -> (f64, f64) {
        match (self.table.first(), self.table.last()) {
            (Some(a), Some(b)) => (a.moisture, b.moisture),
            _ => (f64::NAN, f64::NAN),
        }
    }

    /// Is column `name` (one of [`COLUMNS`]) given?
    #[must_use]
    pub fn has(&self, name: &str) -> bool {
        let k = COLUMNS.iter().position(|c| *c == name);
        match (k, self.table.first()) {
            (Some(k), Some(r)) => r.values()[k].is_some(),
            _ => false,
        }
    }

    /// Check the table (not the moisture value): at least one row, strictly ascending finite
    /// moisture, the same columns in every row, every value in range, no `shear_modulus`
    /// together with `youngs_modulus`, known pair names. Errors name
    /// `soil_moisture.table[k].column`.
    pub fn validate_table(&self) -> Result<(), DemError> {
        let Some(first) = self.table.first() else {
            return Err(DemError::config("soil_moisture.table", "needs at least one row"));
        };
        let cols = first.values().map(|v| v.is_some());
        if cols[2] && cols[3] {
            return Err(DemError::config("soil_moisture.table", "give shear_modulus or youngs_modulus, not both"));
        }
        for (k, row) in self.table.iter().enumerate() {
            let f = |c: &str| format!("soil_moisture.table[{k}].{c}");
            if !row.moisture.is_finite() {
                return Err(DemError::param(f("moisture"), row.moisture, "must be finite (%)"));
            }
            if k > 0 && row.moisture <= self.table[k - 1].moisture {
                return Err(DemError::param(
                    f("moisture"),
                    row.moisture,
                    "rows must be in strictly ascending moisture",
                ));
            }
            for (c, v) in row.values().iter().enumerate() {
                match (cols[c], v) {
                    (true, None) => {
                        return Err(DemError::config(f(COLUMNS[c]), "missing (the first row gives this column)"))
                    }
                    (false, Some(_)) => {
                        return Err(DemError::config(
                            f(COLUMNS[c]),
                            "not in the first row (every row needs the same columns)",
                        ))
                    }
                    (true, Some(v)) => {
                        if let Some(why) = column_range(c, *v) {
                            return Err(DemError::param(f(COLUMNS[c]), *v, why));
                        }
                    }
                    (false, None) => {}
                }
            }
        }
        for (k, p) in self.pairs.iter().enumerate() {
            if !PAIRS.contains(&p.as_str()) {
                return Err(DemError::config(
                    format!("soil_moisture.pairs[{k}]"),
                    format!("`{p}` is not one of {PAIRS:?}"),
                ));
            }
        }
        Ok(())
    }

    /// The row at moisture `m` [%], interpolated linearly; an error naming `soil.moisture`, the
    /// value and the table range if `m` is outside it.
    pub fn interpolate(&self, m: f64) -> Result<MoistureRow, DemError> {
        let (lo, hi) = self.range();
        if !(m >= lo && m <= hi) {
            return Err(DemError::param(
                "soil.moisture",
                m,
                format!("outside the [soil_moisture] table range [{lo}, {hi}] %"),
            ));
        }
        let k = self.table.iter().rposition(|r| r.moisture <= m).unwrap_or(0);
        let a = &self.table[k];
        if a.moisture == m || k + 1 == self.table.len() {
            return Ok(MoistureRow { moisture: m, ..*a });
        }
        let b = &self.table[k + 1];
        let t = (m - a.moisture) / (b.moisture - a.moisture);
        let (va, vb) = (a.values(), b.values());
        let mut v = [None; 10];
        for c in 0..10 {
            v[c] = match (va[c], vb[c]) {
                (Some(x), Some(y)) => Some((1.0 - t) * x + t * y),
                _ => None,
            };
        }
        Ok(MoistureRow::from_values(m, v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seed 004 Table 1, sandy soil (0/25/50 %), G in Pa.
    fn sandy() -> MoistureSpec {
        let row = |m, rho, nu, g, e, mu, mur| MoistureRow {
            moisture: m,
            density: Some(rho),
            poisson: Some(nu),
            shear_modulus: Some(g),
            restitution: Some(e),
            friction: Some(mu),
            rolling_friction: Some(mur),
            ..Default::default()
        };
        MoistureSpec {
            moisture: 25.0,
            pairs: default_pairs(),
            table: vec![
                row(0.0, 2670.0, 0.25, 30e6, 0.80, 0.92, 0.06),
                row(25.0, 2799.0, 0.26, 33e6, 0.69, 1.17, 0.12),
                row(50.0, 2928.0, 0.28, 33e6, 0.55, 1.42, 0.21),
            ],
        }
    }

    #[test]
    fn rows_are_reproduced_and_between_is_linear() {
        let s = sandy();
        s.validate_table().unwrap();
        for r in &s.table {
            assert_eq!(s.interpolate(r.moisture).unwrap(), *r);
        }
        let r = s.interpolate(12.5).unwrap();
        println!("004 sandy at 12.5 %: {r:?}");
        assert!((r.density.unwrap() - 2734.5).abs() < 1e-9);
        assert!((r.poisson.unwrap() - 0.255).abs() < 1e-12);
        assert!((r.shear_modulus.unwrap() - 31.5e6).abs() < 1e-6);
        assert!((r.restitution.unwrap() - 0.745).abs() < 1e-12);
        assert!((r.friction.unwrap() - 1.045).abs() < 1e-12);
        assert!((r.rolling_friction.unwrap() - 0.09).abs() < 1e-12);
        // 40 %: 0.6 of the way from 25 to 50.
        let r = s.interpolate(40.0).unwrap();
        assert!((r.friction.unwrap() - (0.4 * 1.17 + 0.6 * 1.42)).abs() < 1e-12);
        assert_eq!(r.shear_modulus, Some(33e6));
    }

    #[test]
    fn yield_strength_column_of_seed_003_table_1() {
        // Sandy loam, Table 1: Y 10.38 / 9.55 / 8.89 / 8.78 (x 1e6, read as Pa) at 1/6/12/18 %.
        let row = |m, y| MoistureRow { moisture: m, yield_strength: Some(y), ..Default::default() };
        let mut s = MoistureSpec {
            moisture: 9.0,
            pairs: default_pairs(),
            table: vec![row(1.0, 10.38e6), row(6.0, 9.55e6), row(12.0, 8.89e6), row(18.0, 8.78e6)],
        };
        s.validate_table().unwrap();
        // 9 % is half way from 6 to 12 %.
        assert!((s.interpolate(9.0).unwrap().yield_strength.unwrap() - 9.22e6).abs() < 1e-6);
        assert_eq!(s.interpolate(18.0).unwrap().yield_strength, Some(8.78e6));
        s.table[2].yield_strength = Some(0.0);
        assert!(s.validate_table().unwrap_err().to_string().contains("soil_moisture.table[2].yield_strength"));
    }

    #[test]
    fn outside_the_range_names_value_and_range() {
        let s = sandy();
        let e = s.interpolate(60.0).unwrap_err().to_string();
        assert!(e.contains("soil.moisture") && e.contains("60") && e.contains("[0, 50]"), "{e}");
        assert!(s.interpolate(-1.0).is_err());
        assert!(s.interpolate(f64::NAN).is_err());
    }

    #[test]
    fn table_errors_name_the_cell() {
        let mut s = sandy();
        s.table[1].friction = None;
        assert!(s.validate_table().unwrap_err().to_string().contains("soil_moisture.table[1].friction"));
        let mut s = sandy();
        s.table[2].moisture = 10.0;
        assert!(s.validate_table().unwrap_err().to_string().contains("soil_moisture.table[2].moisture"));
        let mut s = sandy();
        s.table[0].restitution = Some(1.5);
        assert!(s.validate_table().unwrap_err().to_string().contains("soil_moisture.table[0].restitution"));
        let mut s = sandy();
        s.pairs = vec!["soil_air".into()];
        assert!(s.validate_table().unwrap_err().to_string().contains("soil_moisture.pairs[0]"));
    }
}
