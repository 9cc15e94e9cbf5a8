//! The DEM FMU unit: variable table from scenario.toml, parameters, a coupled step with a tool
//! input, averaged outputs, save/restore through the `Unit` trait; and the checked-in generated
//! exports are fresh.

use fmu_core::{ModelDescription, Unit, UnitError};
use fmu_dem::fmu::DemUnit;

use crate::common::small_bed_toml;

fn vr(u: &DemUnit, name: &str) -> u32 {
    u.variables().by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

#[test]
fn exports_are_fresh() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/fmi2_exports.rs");
    fmu_core::exports::check_generated(&path, &fmu_core::exports::source("crate::fmu::DemUnit")).unwrap();
}

/// The checked-in C header (include/fmu_dem.h) is what cbindgen makes of the exports now.
#[test]
fn header_is_fresh() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut cfg = cbindgen::Config::from_file(dir.join("../cbindgen.toml")).unwrap();
    cfg.include_guard = Some("FMU_DEM_H".into());
    let mut text = Vec::new();
    cbindgen::generate_with_config(dir, cfg).unwrap().write(&mut text);
    fmu_core::exports::check_generated(&dir.join("include/fmu_dem.h"), std::str::from_utf8(&text).unwrap()).unwrap();
}

#[test]
fn unit_runs_a_step_and_restores_bit_identically() {
    let dir = tempfile::tempdir().unwrap();
    let err = DemUnit::load(dir.path()).err().expect("no scenario yet").to_string();
    assert!(err.contains("scenario.toml"), "{err}");
    std::fs::write(dir.path().join("scenario.toml"), small_bed_toml(150)).unwrap();
    let mut u = DemUnit::load(dir.path()).unwrap();
    for n in [
        "plate.pos.x",
        "plate.quat.w",
        "plate.vel.z",
        "plate.omega.y",
        "plate.force.z",
        "plate.torque.x",
        "plate.force_inst.z",
        "plate.torque_inst.y",
        "roller.force.z",
        "dem.kinetic_energy",
        "dem.particle_count",
        "dem.max_speed",
        "dem.removed_count",
        "bed.surface_z",
        "soil.youngs_modulus",
        "soil_soil.friction",
    ] {
        vr(&u, n);
    }
    let md = ModelDescription::generate(&DemUnit::info(), u.variables()).to_xml();
    assert!(md.contains("plate.force.z") && md.contains("soil.youngs_modulus"));
    // Parameter set before initialization; a bad one is refused with its name.
    u.set_real(vr(&u, "soil_soil.friction"), 0.6).unwrap();
    let e = u.set_real(vr(&u, "soil_soil.restitution"), 0.0).unwrap_err().to_string();
    assert!(e.contains("soil_soil.restitution"), "{e}");
    u.setup(0.0, None).unwrap();
    u.initialize().unwrap();
    assert_eq!(u.get_real(vr(&u, "dem.particle_count")).unwrap(), 150.0);
    assert!(matches!(u.set_real(vr(&u, "soil.density"), 2000.0), Err(UnitError::Error(_))));
    let surface = u.get_real(vr(&u, "bed.surface_z")).unwrap();
    assert!(surface > 0.0 && surface < 0.05, "{surface}");
    // Press the plate 2 mm into the bed and hold it.
    u.set_real(vr(&u, "plate.pos.z"), surface + 0.005 - 0.002).unwrap();
    u.do_step(0.0, 0.01).unwrap();
    let fz = u.get_real(vr(&u, "plate.force.z")).unwrap();
    assert!(fz > 0.0, "{fz}");
    let saved = u.save_state().unwrap();
    u.do_step(0.01, 0.01).unwrap();
    let after: Vec<f64> = (1..=u.variables().len() as u32).map(|v| u.get_real(v).unwrap()).collect();
    u.restore_state(&saved).unwrap();
    assert_eq!(u.get_real(vr(&u, "plate.force.z")).unwrap().to_bits(), fz.to_bits());
    u.do_step(0.01, 0.01).unwrap();
    let again: Vec<f64> = (1..=u.variables().len() as u32).map(|v| u.get_real(v).unwrap()).collect();
    assert!(after.iter().zip(&again).all(|(a, b)| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())));
    // A non-unit quaternion is refused at the step, naming the tool and the input.
    u.set_real(vr(&u, "plate.quat.x"), 0.5).unwrap();
    let e = u.do_step(0.02, 0.01).unwrap_err().to_string();
    assert!(e.contains("plate") && e.contains("quat"), "{e}");
}
