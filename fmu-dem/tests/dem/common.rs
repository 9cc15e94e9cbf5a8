//! Shared helpers: a small bed scenario and analytic Hertz impact values.

use fmu_dem::{Scenario, World};

/// Analytic Hertz impact (Johnson 1985): δ_max, F_max, t_c for effective mass m* [kg], radius R*
/// [m], modulus E* [Pa] and approach speed v [m/s].
pub fn hertz_impact(m_eff: f64, r_eff: f64, e_star: f64, v: f64) -> (f64, f64, f64) {
    let d = (15.0 * m_eff * v * v / (16.0 * e_star * r_eff.sqrt())).powf(0.4);
    let f = 4.0 / 3.0 * e_star * r_eff.sqrt() * d.powf(1.5);
    let t = 2.87 * (m_eff * m_eff / (r_eff * e_star * e_star * v)).powf(0.2);
    (d, f, t)
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The materials and pair laws of the compact test scenarios (straw, factories): soil
/// (E = 5 MPa), steel tools and walls, restitution 0.5, friction 0.5 / 0.4 / 0.3 (soil, tool,
/// wall); the values of [`small_bed_toml`], whose blank-line layout the error tests edit.
pub const MATERIALS: &str = r#"
[soil]
density = 2500.0
youngs_modulus = 5.0e6
poisson = 0.3
[tool]
density = 7850.0
youngs_modulus = 2.0e11
poisson = 0.3
[wall]
density = 7850.0
youngs_modulus = 2.0e11
poisson = 0.3
[soil_soil]
restitution = 0.5
friction = 0.5
[soil_tool]
restitution = 0.5
friction = 0.4
[soil_wall]
restitution = 0.5
friction = 0.3
"#;

/// A small soil bin: 0.1 m x 0.1 m, r = 5 mm, E = 5 MPa, `count` particles, a plate tool and a
/// cylinder tool parked well above the bed.
pub fn small_bed_toml(count: u32) -> String {
    format!(
        r#"
[soil]
density = 2500.0
youngs_modulus = 5.0e6
poisson = 0.3

[tool]
density = 7850.0
youngs_modulus = 2.0e11
poisson = 0.3

[wall]
density = 7850.0
youngs_modulus = 2.0e11
poisson = 0.3

[soil_soil]
restitution = 0.5
friction = 0.5

[soil_tool]
restitution = 0.5
friction = 0.4

[soil_wall]
restitution = 0.5
friction = 0.3

[container]
size = [0.1, 0.1, 0.2]

[bed]
radius = 0.005
count = {count}
seed = 42
settle_time = 1.5
settle_speed = 0.01
spread = {{ kind = "uniform", half_width = 0.1 }}

[simulation]
dt_fraction_of_rayleigh = 0.2
max_speed = 20.0

[[tools]]
name = "plate"
shape = {{ type = "box", half_extents = [0.03, 0.03, 0.005] }}
position = [0.05, 0.05, 0.17]

[[tools]]
name = "roller"
shape = {{ type = "cylinder", radius = 0.02, half_length = 0.03 }}
position = [0.05, 0.05, 0.12]
"#
    )
}

pub fn small_bed(count: u32) -> World {
    let s = Scenario::from_toml_str(&small_bed_toml(count)).expect("scenario");
    World::new(&s).expect("world")
}

/// Bitwise fingerprint of the particle state.
pub fn state_bits(w: &World) -> Vec<u64> {
    let p = w.particles();
    let mut v = Vec::new();
    for i in 0..p.len() {
        for c in p.positions()[i].iter().chain(p.velocities()[i].iter()).chain(p.angular_velocities()[i].iter()) {
            v.push(c.to_bits());
        }
    }
    v
}
