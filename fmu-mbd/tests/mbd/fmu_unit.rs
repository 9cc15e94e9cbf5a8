//! The FMI unit: the generated exports and C header are fresh; the variable table follows the model; a run
//! through the `Unit` trait (load from resources, parameters, inputs with derivatives, steps of
//! varying size, save/restore) gives the same numbers as the system API.

use fmu_core::Unit;
use fmu_mbd::{MbdUnit, Model, System};

#[test]
fn exports_are_fresh() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/fmi2_exports.rs");
    fmu_core::exports::check_generated(&path, &fmu_core::exports::source("crate::fmu::MbdUnit")).unwrap();
}

/// The checked-in C header (include/fmu_mbd.h) is what cbindgen makes of the exports now.
#[test]
fn header_is_fresh() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut cfg = cbindgen::Config::from_file(dir.join("../cbindgen.toml")).unwrap();
    cfg.include_guard = Some("FMU_MBD_H".into());
    let mut text = Vec::new();
    cbindgen::generate_with_config(dir, cfg).unwrap().write(&mut text);
    fmu_core::exports::check_generated(&dir.join("include/fmu_mbd.h"), std::str::from_utf8(&text).unwrap()).unwrap();
}

fn resources() -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("fmu-mbd-unit-{}-{:?}", std::process::id(), std::thread::current().id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.toml"), crate::press_roller::PRESS_ROLLER).unwrap();
    dir
}

fn vr(u: &MbdUnit, name: &str) -> u32 {
    u.variables().by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

#[test]
fn unit_runs_like_the_system() {
    let dir = resources();
    let mut u = MbdUnit::load(&dir).unwrap();
    let names: Vec<&str> = u.variables().iter().map(|v| v.name.as_str()).collect();
    for n in [
        "roller.force.z",
        "roller.torque.y",
        "roller.pos.z",
        "roller.quat.w",
        "roller.vel.x",
        "roller.omega.y",
        "downforce.length",
        "downforce.force",
        "travel.q",
        "travel.effort",
        "axle.q",
        "mbd.energy",
        "mbd.drift",
        "downforce.stiffness",
        "travel.speed",
        "carriage.mass",
    ] {
        assert!(names.contains(&n), "{n} missing");
    }
    assert!(!names.contains(&"carriage.pos.x"), "only coupled bodies have pose outputs");
    let v = u.variables().by_name("downforce.stiffness").unwrap();
    assert_eq!((v.unit, v.start), (Some("N/m"), Some(5000.0)));

    u.set_real(vr(&u, "downforce.stiffness"), 5200.0).unwrap();
    u.setup(0.0, None).unwrap();
    assert!((u.get_real(vr(&u, "roller.pos.z")).unwrap() - 0.4).abs() < 1e-12);
    u.initialize().unwrap();

    let mut model = Model::from_toml_str(crate::press_roller::PRESS_ROLLER).unwrap();
    model.set_param("downforce.stiffness", 5200.0).unwrap();
    let mut sys = System::new(model).unwrap();
    let roller = sys.body_index("roller").unwrap();

    let mut t = 0.0;
    for k in 0..30 {
        let h = if k % 3 == 0 { 0.004 } else { 0.0025 };
        let f = 1500.0 + 20.0 * k as f64;
        u.set_real(vr(&u, "roller.force.z"), f).unwrap();
        u.set_real_input_derivative(vr(&u, "roller.force.z"), 1, 100.0).unwrap();
        u.do_step(t, h).unwrap();
        sys.set_external_load(roller, [0.0, 0.0, f], [0.0; 3]).unwrap();
        sys.set_external_derivative(roller, [0.0, 0.0, 100.0], [0.0; 3]).unwrap();
        sys.advance(h).unwrap();
        t += h;
        assert_eq!(u.get_real(vr(&u, "roller.pos.z")).unwrap(), sys.body_pose(roller).0[2]);
        assert_eq!(u.get_real(vr(&u, "roller.vel.x")).unwrap(), sys.body_velocity(roller).0[0]);
    }
    assert_eq!(u.get_real(vr(&u, "downforce.force")).unwrap(), sys.spring_force(0));
    assert!(u.get_real(vr(&u, "mbd.drift")).unwrap() < 1e-9);

    // Save, run on, restore, run again: the same bits.
    let saved = u.save_state().unwrap();
    let run = |u: &mut MbdUnit| {
        let mut t = t;
        let mut out = Vec::new();
        for _ in 0..10 {
            u.set_real(vr(u, "roller.force.x"), -30.0).unwrap();
            u.do_step(t, 0.003).unwrap();
            t += 0.003;
            out.push(u.get_real(vr(u, "roller.pos.z")).unwrap().to_bits());
            out.push(u.get_real(vr(u, "travel.effort")).unwrap().to_bits());
        }
        out
    };
    let a = run(&mut u);
    u.restore_state(&saved).unwrap();
    let b = run(&mut u);
    assert_eq!(a, b);
    let mut fresh = MbdUnit::load(&dir).unwrap();
    fresh.restore_state(&saved).unwrap();
    assert_eq!(run(&mut fresh), a);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn model_description_is_valid() {
    let dir = resources();
    let u = MbdUnit::load(&dir).unwrap();
    let md = fmu_core::ModelDescription::generate(&MbdUnit::info(), u.variables());
    md.check().unwrap();
    let xml = md.to_xml();
    assert!(xml.contains("roller.force.z") && xml.contains("canInterpolateInputs=\"true\""), "{xml}");
    let back = fmu_core::ModelDescription::from_xml(&xml).unwrap();
    assert_eq!(back.guid, md.guid);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn load_error_names_the_file() {
    let dir = std::env::temp_dir().join(format!("fmu-mbd-unit-missing-{}", std::process::id()));
    let e = MbdUnit::load(&dir).err().unwrap().to_string();
    assert!(e.contains("model.toml"), "{e}");
}

/// The press-roller example's model still loads unchanged and gives exactly the checked-in
/// modelDescription (same variables, value references, units, GUID).
#[test]
fn press_roller_example_model_description_is_unchanged() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let resources = root.join("examples/press-roller/mbd");
    let checked_in = root.join("modelDescription/press-roller/mbd.xml");
    if !resources.join("model.toml").exists() || !checked_in.exists() {
        eprintln!("press-roller example not present; skipped");
        return;
    }
    let u = MbdUnit::load(&resources).unwrap();
    let xml = fmu_core::ModelDescription::generate(&MbdUnit::info(), u.variables()).to_xml();
    assert_eq!(xml, std::fs::read_to_string(checked_in).unwrap());
}

/// New elements add their variables; a model without them has the variables it had before.
#[test]
fn new_elements_have_their_variables() {
    let text = format!(
        "{}\n[[torsion_spring]]\nname = \"coil\"\njoint = \"axle\"\nstiffness = 3.0\n[[bushing]]\nname = \"mount\"\ni = \"carriage\"\nj = \"slide\"\nstiffness = [1e4, 1e4, 1e4]\n",
        crate::press_roller::PRESS_ROLLER
    );
    let u = MbdUnit::from_model(Model::from_toml_str(&text).unwrap()).unwrap();
    let names: Vec<&str> = u.variables().iter().map(|v| v.name.as_str()).collect();
    for n in [
        "coil.stiffness",
        "coil.damping",
        "coil.free_angle",
        "coil.preload",
        "coil.angle",
        "coil.torque",
        "mount.force.z",
        "mount.torque.x",
    ] {
        assert!(names.contains(&n), "{n} missing");
    }
    let base = MbdUnit::from_model(Model::from_toml_str(crate::press_roller::PRESS_ROLLER).unwrap()).unwrap();
    let old: Vec<&str> = base.variables().iter().map(|v| v.name.as_str()).collect();
    // The old variables all remain, in their order (new parameters join the parameters, new
    // outputs come before mbd.energy and mbd.drift).
    let mut it = names.iter();
    assert!(old.iter().all(|o| it.any(|n| n == o)), "{old:?} not a subsequence of {names:?}");
    assert_eq!(names.len(), old.len() + 4 + 2 + 6);
}
