//! Scenario keys of the contact laws and the moisture table: parsing (string and table forms),
//! errors naming the field, incompatible combinations refused, law parameters and
//! `soil.moisture` in `param_names` (and as an FMI parameter), moisture interpolation reaching the
//! world's materials, TOML round trip, and the plain path kept for scenarios without new keys.

use fmu_core::Unit;
use fmu_dem::fmu::DemUnit;
use fmu_dem::{CohesionLaw, DemError, NormalLaw, RollingLaw, Scenario, World};

use crate::common::small_bed_toml;

fn with_soil_soil(extra: &str) -> String {
    small_bed_toml(60).replace(
        "[soil_soil]\nrestitution = 0.5\nfriction = 0.5",
        &format!("[soil_soil]\nrestitution = 0.5\nfriction = 0.5\n{extra}"),
    )
}

fn err(toml: &str) -> String {
    Scenario::from_toml_str(toml).unwrap_err().to_string()
}

#[test]
fn law_keys_parse_and_default_to_plain_hertz_mindlin() {
    let s = Scenario::from_toml_str(&small_bed_toml(60)).unwrap();
    assert_eq!(s.soil_soil.normal, NormalLaw::Hertz);
    assert!(World::new(&s).unwrap().materials().all_plain());
    let s =
        Scenario::from_toml_str(&with_soil_soil("normal = \"hertz\"\ncohesion = \"none\"\nrolling = \"cdt\"")).unwrap();
    assert!(World::new(&s).unwrap().materials().all_plain());
    let s = Scenario::from_toml_str(&with_soil_soil(
        "rolling_friction = 0.1\nnormal = { kind = \"hysteretic\", yield_strength = 2e6 }\ncohesion = { kind = \"linear\", energy_density = 3e4 }\nrolling = { kind = \"epsd\", damping = 0.3 }",
    ))
    .unwrap();
    assert_eq!(s.soil_soil.cohesion, CohesionLaw::Linear { energy_density: 3e4 });
    assert_eq!(s.soil_soil.rolling, RollingLaw::Epsd { damping: 0.3 });
    let w = World::new(&s).unwrap();
    assert!(!w.materials().all_plain());
    assert_eq!(w.neighbours().gap(), 0.0);
    // Round trip through TOML keeps the laws.
    assert_eq!(Scenario::from_toml_str(&s.to_toml_string().unwrap()).unwrap(), s);
    // JKR on the walls: the contact search reaches across the gap.
    let t = small_bed_toml(60).replace(
        "[soil_wall]\nrestitution = 0.5",
        "[soil_wall]\nrestitution = 0.5\ncohesion = { kind = \"jkr\", surface_energy = 0.55 }",
    );
    let w = World::new(&Scenario::from_toml_str(&t).unwrap()).unwrap();
    assert!(w.neighbours().gap() > 0.0);
    // A tool's own interaction may choose laws too.
    let t = small_bed_toml(60).replace(
        "position = [0.05, 0.05, 0.12]",
        "position = [0.05, 0.05, 0.12]\ninteraction = { restitution = 0.3, friction = 0.6, cohesion = { kind = \"linear\", energy_density = 1e4 } }",
    );
    let s = Scenario::from_toml_str(&t).unwrap();
    assert!(s.param_names().iter().any(|p| p.name == "roller.interaction.cohesion.energy_density"));
    assert!(!World::new(&s).unwrap().materials().all_plain());
}

#[test]
fn law_errors_name_the_field_and_refuse_incompatible_combinations() {
    let e = err(&with_soil_soil("normal = \"eepa\""));
    assert!(e.contains("needs parameters") && e.contains("kind = \"eepa\""), "{e}");
    let e = err(&with_soil_soil("normal = \"plastic\""));
    assert!(e.contains("plastic") && e.contains("hertz"), "{e}");
    let e = err(&with_soil_soil("cohesion = { kind = \"jkr\", surface_energy = -1.0 }"));
    assert!(e.contains("soil_soil.cohesion.surface_energy"), "{e}");
    let e = err(&with_soil_soil("cohesion = { kind = \"jkr\", surface_energy = 0.5, colour = 1 }"));
    assert!(e.contains("colour"), "{e}");
    let e = err(&with_soil_soil("normal = { kind = \"hysteretic\", yield_strength = 0.0 }"));
    assert!(e.contains("soil_soil.normal.yield_strength"), "{e}");
    let e = err(&with_soil_soil(
        "normal = { kind = \"eepa\", plasticity_ratio = 1.2, tensile_exponent = 2.0, surface_energy = 1.0 }",
    ));
    assert!(e.contains("soil_soil.normal.plasticity_ratio"), "{e}");
    let e = err(&with_soil_soil(
        "normal = { kind = \"eepa\", plasticity_ratio = 0.3, tensile_exponent = 2.0, surface_energy = 1.0 }\ncohesion = { kind = \"linear\", energy_density = 1e4 }",
    ));
    assert!(e.contains("soil_soil.cohesion") && e.contains("EEPA has its own adhesive branch"), "{e}");
    let e = err(&with_soil_soil(
        "normal = { kind = \"hysteretic\", yield_strength = 1e6 }\ncohesion = { kind = \"jkr\", surface_energy = 0.5 }",
    ));
    assert!(e.contains("soil_soil.cohesion") && e.contains("JKR"), "{e}");
    let e = err(&with_soil_soil("rolling = { kind = \"epsd\" }"));
    assert!(e.contains("damping"), "{e}");
}

#[test]
fn law_parameters_are_listed_and_settable() {
    let mut s = Scenario::from_toml_str(&with_soil_soil(
        "normal = { kind = \"eepa\", plasticity_ratio = 0.3, tensile_exponent = 2.69, surface_energy = 76.0, tangential_stiffness_multiplier = 0.59 }\nrolling = { kind = \"epsd\", damping = 0.3 }",
    ))
    .unwrap();
    let names: Vec<String> = s.param_names().into_iter().map(|p| p.name).collect();
    for n in [
        "soil_soil.normal.plasticity_ratio",
        "soil_soil.normal.tensile_exponent",
        "soil_soil.normal.surface_energy",
        "soil_soil.normal.pull_off_force",
        "soil_soil.normal.tangential_stiffness_multiplier",
        "soil_soil.rolling.damping",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing");
    }
    assert!(!names.iter().any(|x| x == "soil_wall.rolling.damping"));
    s.set_param("soil_soil.normal.plasticity_ratio", 0.5).unwrap();
    assert_eq!(s.param("soil_soil.normal.plasticity_ratio").unwrap(), 0.5);
    let e = s.set_param("soil_soil.normal.plasticity_ratio", 1.0).unwrap_err().to_string();
    assert!(e.contains("soil_soil.normal.plasticity_ratio"), "{e}");
    let e = s.set_param("soil_soil.normal.pull_off_force", 0.1).unwrap_err().to_string();
    assert!(e.contains("pull_off_force"), "{e}");
    s.set_param("soil_soil.normal.pull_off_force", -1e-3).unwrap();
    let info = s.param_names().into_iter().find(|p| p.name == "soil_soil.normal.surface_energy").unwrap();
    assert_eq!(info.unit, "J/m2");
}

/// Seed 004 Table 1, sandy soil at 0/25/50 % moisture, G in Pa.
const SANDY_004: &str = r#"
[soil_moisture]
moisture = 25.0
table = [
  { moisture = 0.0,  density = 2670.0, poisson = 0.25, shear_modulus = 30.0e6, restitution = 0.80, friction = 0.92, rolling_friction = 0.06 },
  { moisture = 25.0, density = 2799.0, poisson = 0.26, shear_modulus = 33.0e6, restitution = 0.69, friction = 1.17, rolling_friction = 0.12 },
  { moisture = 50.0, density = 2928.0, poisson = 0.28, shear_modulus = 33.0e6, restitution = 0.55, friction = 1.42, rolling_friction = 0.21 },
]
"#;

#[test]
fn moisture_table_interpolates_into_the_scenario_and_the_world() {
    let t = format!("{}{SANDY_004}", small_bed_toml(60));
    let mut s = Scenario::from_toml_str(&t).unwrap();
    // At a row: the row (E = 2G(1 + ν)).
    assert_eq!(s.soil.density, 2799.0);
    assert_eq!(s.soil_soil.friction, 1.17);
    assert_eq!(s.soil.youngs_modulus, 2.0 * 33.0e6 * 1.26);
    // The parameter, its unit and range; overridden parameters are hidden.
    let info = s.param_names().into_iter().find(|p| p.name == "soil.moisture").unwrap();
    assert_eq!((info.unit.as_str(), info.min, info.max, info.value), ("%", 0.0, 50.0, 25.0));
    let names: Vec<String> = s.param_names().into_iter().map(|p| p.name).collect();
    for hidden in [
        "soil.density",
        "soil.poisson",
        "soil.youngs_modulus",
        "soil_soil.friction",
        "soil_soil.restitution",
        "soil_soil.rolling_friction",
    ] {
        assert!(!names.iter().any(|x| x == hidden), "{hidden} should be set by the table");
    }
    assert!(names.iter().any(|x| x == "soil_wall.friction"));
    let e = s.set_param("soil_soil.friction", 0.5).unwrap_err().to_string();
    assert!(e.contains("soil_soil.friction") && e.contains("soil.moisture"), "{e}");
    // Between rows: linear.
    s.set_param("soil.moisture", 12.5).unwrap();
    assert!((s.soil.density - 2734.5).abs() < 1e-9);
    assert!((s.soil_soil.restitution - 0.745).abs() < 1e-12);
    assert!((s.soil_soil.rolling_friction - 0.09).abs() < 1e-12);
    assert!((s.soil.youngs_modulus - 2.0 * 31.5e6 * 1.255).abs() < 1e-3);
    let w = World::new(&s).unwrap();
    let soil = w.materials().find("soil").unwrap();
    assert!((w.materials().material(soil).density - 2734.5).abs() < 1e-9);
    assert!((w.materials().coeffs(soil.0, soil.0).unwrap().friction - 1.045).abs() < 1e-12);
    // Round trip with the table.
    assert_eq!(Scenario::from_toml_str(&s.to_toml_string().unwrap()).unwrap(), s);
    // Outside the range: refused naming the value and the range, scenario unchanged.
    let e = s.set_param("soil.moisture", 60.0).unwrap_err().to_string();
    assert!(e.contains("soil.moisture") && e.contains("60"), "{e}");
    assert_eq!(s.param("soil.moisture").unwrap(), 12.5);
    let e = err(&t.replace("moisture = 25.0\ntable", "moisture = 55.0\ntable"));
    assert!(e.contains("soil.moisture") && e.contains("55") && e.contains("[0, 50]"), "{e}");
}

#[test]
fn moisture_table_sets_cohesion_and_is_checked_against_the_laws() {
    // Seed 003 Table 2 (sandy soil: Hertz–Mindlin + linear cohesion, cohesion strength in Pa).
    let table = r#"
[soil_moisture]
moisture = 6.0
table = [
  { moisture = 1.0,  friction = 0.10, rolling_friction = 0.72, restitution = 0.6, cohesion_energy_density = 11040.0 },
  { moisture = 6.0,  friction = 0.07, rolling_friction = 0.68, restitution = 0.6, cohesion_energy_density = 8090.0 },
  { moisture = 12.0, friction = 0.02, rolling_friction = 0.66, restitution = 0.6, cohesion_energy_density = 3260.0 },
  { moisture = 18.0, friction = 0.02, rolling_friction = 0.59, restitution = 0.6, cohesion_energy_density = 3140.0 },
]
"#;
    let base = with_soil_soil("cohesion = { kind = \"linear\", energy_density = 1.0 }");
    let mut s = Scenario::from_toml_str(&format!("{base}{table}")).unwrap();
    assert_eq!(s.soil_soil.cohesion, CohesionLaw::Linear { energy_density: 8090.0 });
    s.set_param("soil.moisture", 15.0).unwrap();
    assert_eq!(s.soil_soil.cohesion, CohesionLaw::Linear { energy_density: 0.5 * 3260.0 + 0.5 * 3140.0 });
    assert!(!s.param_names().iter().any(|p| p.name == "soil_soil.cohesion.energy_density"));
    // Without a linear cohesion law the column has nowhere to go.
    let e = err(&format!("{}{table}", small_bed_toml(60)));
    assert!(e.contains("cohesion_energy_density") && e.contains("soil_soil"), "{e}");
    // A missing cell names the row and column.
    let e = err(&format!(
        "{base}{}",
        table.replace("restitution = 0.6, cohesion_energy_density = 3260.0", "cohesion_energy_density = 3260.0")
    ));
    assert!(e.contains("soil_moisture.table[2].restitution"), "{e}");
}

#[test]
fn moisture_table_sets_the_hysteretic_yield_strength() {
    // Seed 003 Table 1 (sandy loam: hysteretic spring + linear cohesion), Y read as Pa.
    let table = r#"
[soil_moisture]
moisture = 9.0
table = [
  { moisture = 1.0,  friction = 0.06, cohesion_energy_density = 7040.0, yield_strength = 10.38e6 },
  { moisture = 6.0,  friction = 0.05, cohesion_energy_density = 6130.0, yield_strength = 9.55e6 },
  { moisture = 12.0, friction = 0.05, cohesion_energy_density = 6140.0, yield_strength = 8.89e6 },
  { moisture = 18.0, friction = 0.03, cohesion_energy_density = 3640.0, yield_strength = 8.78e6 },
]
"#;
    let base = with_soil_soil(
        "normal = { kind = \"hysteretic\", yield_strength = 1.0e6 }\ncohesion = { kind = \"linear\", energy_density = 1.0 }",
    );
    let mut s = Scenario::from_toml_str(&format!("{base}{table}")).unwrap();
    let y = |s: &Scenario| match s.soil_soil.normal {
        NormalLaw::Hysteretic(h) => h.yield_strength,
        ref other => panic!("{other:?}"),
    };
    // 9 % is half way between the 6 and 12 % rows.
    assert!((y(&s) - 9.22e6).abs() < 1e-6, "{}", y(&s));
    s.set_param("soil.moisture", 18.0).unwrap();
    assert_eq!(y(&s), 8.78e6);
    assert!(!s.param_names().iter().any(|p| p.name == "soil_soil.normal.yield_strength"));
    // Without a hysteretic spring the column has nowhere to go.
    let e = err(&format!("{}{table}", with_soil_soil("cohesion = { kind = \"linear\", energy_density = 1.0 }")));
    assert!(e.contains("yield_strength") && e.contains("hysteretic"), "{e}");
}

#[test]
fn moisture_is_an_fmi_parameter() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scenario.toml"), format!("{}{SANDY_004}", small_bed_toml(60))).unwrap();
    let mut u = DemUnit::load(dir.path()).unwrap();
    let v = u.variables().by_name("soil.moisture").expect("soil.moisture variable");
    let vr = v.vr;
    u.set_real(vr, 40.0).unwrap();
    assert_eq!(u.get_real(vr).unwrap(), 40.0);
    assert!((u.scenario().soil_soil.friction - (0.4 * 1.17 + 0.6 * 1.42)).abs() < 1e-12);
    assert!(u.set_real(vr, 51.0).is_err());
    assert!(matches!(
        Scenario::from_toml_str(&small_bed_toml(60)).unwrap().set_param("soil.moisture", 1.0),
        Err(DemError::UnknownParameter(_))
    ));
}
