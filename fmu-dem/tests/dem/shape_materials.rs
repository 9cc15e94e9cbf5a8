//! Own materials for clump shapes (`[[materials]]`, `[[shapes]] material`): the mixed pair
//! table of a seed material against soil, itself, tools and walls (E* of both materials by hand,
//! friction of the configured pair), and an elastic head-on impact of a one-sphere seed clump on
//! a soil sphere whose maximum overlap is the Hertz value with the mixed seed/soil E*, R* and m*
//! (with the soil's own E* and density it would be 30 % off).

use fmu_dem::{Scenario, World};

use crate::common::{hertz_impact, rel, small_bed_toml};

const SEED: &str = r#"
[[materials]]
name = "seed"
density = 1180.0
youngs_modulus = 2.6e8
poisson = 0.25
with_soil = { restitution = 0.4, friction = 0.35, rolling_friction = 0.05 }
with_self = { restitution = 0.5, friction = 0.3 }
"#;

fn e_star(e1: f64, n1: f64, e2: f64, n2: f64) -> f64 {
    1.0 / ((1.0 - n1 * n1) / e1 + (1.0 - n2 * n2) / e2)
}

#[test]
fn seed_material_pairs_are_mixed_with_soil_tool_and_wall() {
    let toml = format!(
        "{}{SEED}{}",
        small_bed_toml(20).replace("settle_time = 1.5", "settle_time = 0.05"),
        r#"
[[shapes]]
name = "soy"
library = "soybean_5"
material = "seed"
[[factories]]
name = "seeds"
region = { kind = "box", min = [0.01, 0.01, 0.06], max = [0.09, 0.09, 0.1] }
shape = "soy"
size = { kind = "fixed", value = 1.0 }
count = 2
"#
    );
    let s = Scenario::from_toml_str(&toml).unwrap();
    let mut w = World::new(&s).unwrap();
    let t = w.materials();
    let (seed, soil, tool, wall) =
        (t.find("seed").unwrap(), t.find("soil").unwrap(), t.find("tool").unwrap(), t.find("wall").unwrap());
    let c = t.coeffs(seed.0, soil.0).unwrap();
    assert!(rel(c.e_star, e_star(2.6e8, 0.25, 5e6, 0.3)) < 1e-12, "{}", c.e_star);
    assert_eq!((c.friction, c.rolling_friction), (0.35, 0.05));
    let c = t.coeffs(seed.0, seed.0).unwrap();
    assert!(rel(c.e_star, e_star(2.6e8, 0.25, 2.6e8, 0.25)) < 1e-12);
    assert_eq!(c.friction, 0.3);
    let c = t.coeffs(seed.0, tool.0).unwrap();
    assert!(rel(c.e_star, e_star(2.6e8, 0.25, 2e11, 0.3)) < 1e-12);
    assert_eq!(c.friction, 0.4, "[soil_tool] by default");
    assert_eq!(t.coeffs(seed.0, wall.0).unwrap().friction, 0.3, "[soil_wall] by default");
    w.advance(0.001).unwrap();
    let seeds = w.particles().materials().iter().filter(|&&m| m == seed.0).count();
    assert_eq!(seeds, 2 * 5, "two five-sphere soybeans of the seed material");
    // An unknown material and a taken name are refused, naming the entry.
    let e = Scenario::from_toml_str(&toml.replace("material = \"seed\"", "material = \"pea\"")).unwrap_err();
    assert!(e.to_string().contains("shapes.soy.material"), "{e}");
    let e = Scenario::from_toml_str(&toml.replace("name = \"seed\"", "name = \"wall\"")).unwrap_err();
    assert!(e.to_string().contains("materials[0].name"), "{e}");
}

#[test]
fn seed_on_soil_impact_follows_hertz_with_the_mixed_pair() {
    let base = small_bed_toml(1).replace("max_speed = 20.0", "max_speed = 20.0\ndt = 1.0e-6\ngravity = 0.0");
    let base = base.replace("dt_fraction_of_rayleigh = 0.2\n", "");
    let base = &base[..base.find("[[tools]]").unwrap()];
    let elastic = SEED.replace(
        "{ restitution = 0.4, friction = 0.35, rolling_friction = 0.05 }",
        "{ restitution = 1.0, friction = 0.0 }",
    );
    // Where the single soil sphere sits (the lattice site is deterministic).
    let w0 = World::new(&Scenario::from_toml_str(base).unwrap()).unwrap();
    let (xs, rs) = (w0.particles().positions()[0], w0.particles().radii()[0]);
    let (r, v, gap) = (0.004, 0.5, 1e-4);
    let dir = if xs.x < 0.05 { 1.0 } else { -1.0 };
    let c = [xs.x + dir * (rs + r + gap), xs.y, xs.z];
    let h = r + 1e-7;
    let toml = format!(
        "{base}{elastic}
[[shapes]]
name = \"pea\"
spheres = [ {{ offset = [0.0, 0.0, 0.0], radius = {r} }} ]
material = \"seed\"
[[factories]]
name = \"one\"
region = {{ kind = \"box\", min = [{}, {}, {}], max = [{}, {}, {}] }}
shape = \"pea\"
size = {{ kind = \"fixed\", value = 1.0 }}
count = 1
orientation = [1.0, 0.0, 0.0, 0.0]
velocity = [{}, 0.0, 0.0]
",
        c[0] - h,
        c[1] - h,
        c[2] - h,
        c[0] + h,
        c[1] + h,
        c[2] + h,
        -dir * v
    );
    let mut w = World::new(&Scenario::from_toml_str(&toml).unwrap()).unwrap();
    let mut delta_max = 0.0f64;
    for _ in 0..3000 {
        w.advance(1e-6).unwrap();
        let p = w.particles();
        if p.len() == 2 {
            let d = rs + r - (p.positions()[0] - p.positions()[1]).norm();
            delta_max = delta_max.max(d);
        }
    }
    assert_eq!(w.factory_reports()[0].placed, 1);
    let (m_seed, m_soil) =
        (1180.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3), 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * rs.powi(3));
    let m_eff = m_seed * m_soil / (m_seed + m_soil);
    let r_eff = r * rs / (r + rs);
    let (want, _, _) = hertz_impact(m_eff, r_eff, e_star(2.6e8, 0.25, 5e6, 0.3), v);
    // Had the seed taken the soil's density and stiffness:
    let m_as_soil = 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let m_eff_soil = m_as_soil * m_soil / (m_as_soil + m_soil);
    let (soil_only, _, _) = hertz_impact(m_eff_soil, r_eff, e_star(5e6, 0.3, 5e6, 0.3), v);
    println!(
        "seed on soil: delta_max {delta_max:.4e} m, Hertz (mixed seed/soil) {want:.4e} m, soil-only {soil_only:.4e} m"
    );
    assert!(rel(soil_only, want) > 0.2, "the check must tell the materials apart");
    assert!(rel(delta_max, want) < 0.01, "{delta_max} vs {want}");
}
