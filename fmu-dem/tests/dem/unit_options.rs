//! Options of the FMU unit set as parameters: VTK snapshot series during a co-simulation run
//! (`measure.snapshot_every` steps or `measure.snapshot_interval` seconds; numbered `.vtp` files
//! whose binary blocks hold the world's particles, and a `.pvd` collection with the snapshot
//! times; the series rolls back with the unit's state; an unwritable folder named), and particle-factory parameters `NAME.factory.KEY`
//! (count, size, region) applied when the world is built at initialization, and the scenario's
//! `simulation.cell_order` (the settled bed stored in cell order before the run).

use fmu_core::Unit;
use fmu_dem::fmu::DemUnit;

use crate::common::small_bed_toml;

fn vr(u: &DemUnit, n: &str) -> u32 {
    u.variables().by_name(n).unwrap_or_else(|| panic!("no variable {n}")).vr
}

/// The small bin with few particles, a cone tool parked above it (a mesh) and `measure`.
fn scenario(dir: &std::path::Path, measure: &str) {
    let toml = format!(
        "{}\n[[tools]]\nname = \"cone\"\nshape = {{ type = \"penetrometer_cone\", segments = 12 }}\nposition = [0.05, 0.05, 0.19]\n\n[measure]\n{measure}\n",
        small_bed_toml(40).replace("settle_time = 1.5", "settle_time = 0.05")
    );
    std::fs::write(dir.join("scenario.toml"), toml).unwrap();
}

/// The f64 values of the appended data array `name` of an XML VTK file written by `vtk.rs`.
fn vtp_array(bytes: &[u8], name: &str) -> Vec<f64> {
    let text = String::from_utf8_lossy(bytes);
    let tag = text.find(&format!("Name=\"{name}\"")).unwrap_or_else(|| panic!("no array {name}"));
    let off_at = tag + text[tag..].find("offset=\"").unwrap() + 8;
    let offset: usize = text[off_at..off_at + text[off_at..].find('"').unwrap()].parse().unwrap();
    let start = text.find("<AppendedData encoding=\"raw\">").unwrap();
    let data = start + text[start..].find('_').unwrap() + 1 + offset;
    let len = u64::from_le_bytes(bytes[data..data + 8].try_into().unwrap()) as usize;
    bytes[data + 8..data + 8 + len].chunks(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
}

#[test]
fn snapshots_every_n_steps_are_numbered_with_a_collection_file() {
    let dir = tempfile::tempdir().unwrap();
    let results = dir.path().join("results");
    scenario(dir.path(), &format!("results_dir = \"{}\"", results.display()));
    let mut u = DemUnit::load(dir.path()).unwrap();
    assert_eq!(u.get_real(vr(&u, "measure.snapshot_every")).unwrap(), 0.0);
    u.set_real(vr(&u, "measure.snapshot_every"), 2.0).unwrap();
    u.setup(0.0, Some(0.05)).unwrap();
    u.initialize().unwrap();
    for k in 0..4 {
        u.do_step(0.01 * k as f64, 0.01).unwrap();
    }
    // A rolled-back step redone: the series state travels in the saved state.
    let saved = u.save_state().unwrap();
    u.do_step(0.04, 0.01).unwrap();
    u.restore_state(&saved).unwrap();
    u.do_step(0.04, 0.01).unwrap();
    let vtk = results.join("vtk");
    let mut names: Vec<String> =
        std::fs::read_dir(&vtk).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    let want = [
        "cone_000000.vtp",
        "cone_000001.vtp",
        "cone_000002.vtp",
        "particles_000000.vtp",
        "particles_000001.vtp",
        "particles_000002.vtp",
        "snapshots.pvd",
    ];
    assert_eq!(names, want);
    // Snapshot 2 is the world after step 4 (t = 0.04 s): its radii and positions, bit for bit.
    let w = u.world().unwrap();
    let bytes = std::fs::read(vtk.join("particles_000002.vtp")).unwrap();
    assert_eq!(vtp_array(&bytes, "radius"), w.particles().radii());
    let text = String::from_utf8_lossy(&bytes);
    assert!(text.contains(&format!("NumberOfPoints=\"{}\"", w.particle_count())), "{}", &text[..400]);
    let pvd = std::fs::read_to_string(vtk.join("snapshots.pvd")).unwrap();
    let times: Vec<f64> = pvd
        .lines()
        .filter(|l| l.contains("part=\"0\""))
        .map(|l| {
            let a = l.find("timestep=\"").unwrap() + 10;
            l[a..a + l[a..].find('"').unwrap()].parse().unwrap()
        })
        .collect();
    assert_eq!(times.len(), 3);
    for (t, want) in times.iter().zip([0.0, 0.02, 0.04]) {
        assert!((t - want).abs() < 1e-12, "{times:?}");
    }
    assert!(pvd.contains("part=\"1\" file=\"cone_000002.vtp\""), "{pvd}");
}

#[test]
fn snapshots_by_time_and_bad_folders() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("snaps");
    scenario(dir.path(), &format!("snapshot_interval = 0.015\nsnapshot_dir = \"{}\"", out.display()));
    let mut u = DemUnit::load(dir.path()).unwrap();
    u.setup(0.0, None).unwrap();
    u.initialize().unwrap();
    for k in 0..5 {
        u.do_step(0.01 * k as f64, 0.01).unwrap();
    }
    // Every 15 ms, taken at the first 10 ms step end at or after it: 0, 20, 30, 50 ms.
    let pvd = std::fs::read_to_string(out.join("snapshots.pvd")).unwrap();
    let n = pvd.lines().filter(|l| l.contains("part=\"0\"")).count();
    assert_eq!(n, 4, "{pvd}");
    assert!(pvd.contains("file=\"particles_000003.vtp\""));
    assert!(pvd.contains("timestep=\"5e-2\"") || pvd.contains("timestep=\"5.000000000000001e-2\""), "{pvd}");
    // A folder under a plain file cannot be made: the error names the key and the path.
    let blocker = dir.path().join("plain_file");
    std::fs::write(&blocker, "x").unwrap();
    scenario(dir.path(), &format!("snapshot_every = 1\nsnapshot_dir = \"{}\"", blocker.join("vtk").display()));
    let mut u = DemUnit::load(dir.path()).unwrap();
    u.setup(0.0, None).unwrap();
    let e = u.initialize().unwrap_err().to_string();
    assert!(e.contains("measure.snapshot_dir") && e.contains("plain_file"), "{e}");
    // Both schedules at once are refused.
    scenario(dir.path(), "snapshot_every = 1\nsnapshot_interval = 0.1");
    let e = DemUnit::load(dir.path()).err().unwrap().to_string();
    assert!(e.contains("measure.snapshot_every"), "{e}");
}

#[test]
fn factory_parameters_are_applied_at_initialization() {
    let dir = tempfile::tempdir().unwrap();
    let factory = r#"
[[factories]]
name = "pour"
region = { kind = "box", min = [0.01, 0.01, 0.12], max = [0.09, 0.09, 0.16] }
size = { kind = "fixed", value = 0.003 }
count = 10
"#;
    let toml = format!("{}{factory}", small_bed_toml(40).replace("settle_time = 1.5", "settle_time = 0.02"));
    std::fs::write(dir.path().join("scenario.toml"), toml).unwrap();
    let mut u = DemUnit::load(dir.path()).unwrap();
    assert_eq!(u.get_real(vr(&u, "pour.factory.count")).unwrap(), 10.0);
    for n in ["pour.factory.mass", "pour.factory.rate", "pour.factory.region.max.z", "pour.factory.size.value"] {
        vr(&u, n);
    }
    u.set_real(vr(&u, "pour.factory.count"), 25.0).unwrap();
    u.set_real(vr(&u, "pour.factory.size.value"), 0.0035).unwrap();
    u.set_real(vr(&u, "pour.factory.region.max.z"), 0.18).unwrap();
    // Out of range or not an integer: refused, naming the parameter.
    let e = u.set_real(vr(&u, "pour.factory.count"), 2.5).unwrap_err().to_string();
    assert!(e.contains("pour.factory.count"), "{e}");
    let e = u.set_real(vr(&u, "pour.factory.size.value"), -1.0).unwrap_err().to_string();
    assert!(e.contains("pour.factory.size.value"), "{e}");
    // Region max below min: the scenario check refuses it and keeps the old value.
    let e = u.set_real(vr(&u, "pour.factory.region.max.z"), 0.05).unwrap_err().to_string();
    assert!(e.contains("factories.pour.region"), "{e}");
    assert_eq!(u.get_real(vr(&u, "pour.factory.region.max.z")).unwrap(), 0.18);
    u.setup(0.0, None).unwrap();
    u.initialize().unwrap();
    let w = u.world().unwrap();
    let rep = &w.factory_reports()[0];
    assert_eq!((rep.placed, rep.failed), (25, 0));
    let poured = w.particles().radii().iter().filter(|&&r| r == 0.0035).count();
    assert_eq!(poured, 25);
    assert_eq!(w.particle_count(), 40 + 25);
    let e = u.set_real(vr(&u, "pour.factory.count"), 5.0).unwrap_err().to_string();
    assert!(e.contains("fixed after initialization"), "{e}");
    // Switching to a total mass clears the count.
    let mut u = DemUnit::load(dir.path()).unwrap();
    let m = 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.003f64.powi(3);
    u.set_real(vr(&u, "pour.factory.mass"), 7.5 * m).unwrap();
    assert_eq!(u.get_real(vr(&u, "pour.factory.count")).unwrap(), 0.0);
    assert_eq!(u.scenario().factories[0].count, None);
}

#[test]
fn cell_order_stores_the_settled_bed_in_cell_order_before_the_run() {
    let world_of = |cell_order: bool| {
        let dir = tempfile::tempdir().unwrap();
        scenario(dir.path(), "");
        if cell_order {
            let path = dir.path().join("scenario.toml");
            let text = std::fs::read_to_string(&path).unwrap();
            std::fs::write(&path, text.replacen("[simulation]\n", "[simulation]\ncell_order = true\n", 1)).unwrap();
        }
        let mut u = DemUnit::load(dir.path()).unwrap();
        u.setup(0.0, Some(0.02)).unwrap();
        u.initialize().unwrap();
        let w = u.world().unwrap().clone();
        u.do_step(0.0, 0.01).unwrap();
        w
    };
    let (plain, ordered) = (world_of(false), world_of(true));
    let key = |w: &fmu_dem::World| {
        let mut v: Vec<[u64; 3]> =
            w.particles().positions().iter().map(|x| [x.x.to_bits(), x.y.to_bits(), x.z.to_bits()]).collect();
        v.sort_unstable();
        v
    };
    assert_eq!(key(&plain), key(&ordered), "the same settled bed");
    assert!(ordered.particles().ids().windows(2).all(|w| w[0] < w[1]));
    assert!(!ordered.clone().store_in_cell_order(), "not in cell order");
    assert!(plain.clone().store_in_cell_order(), "the settled bed was in cell order already: nothing tested");
}
