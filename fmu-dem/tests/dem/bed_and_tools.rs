//! Bed settling (kinetic energy decays, the walls carry the bed's weight), and tool loads: a box
//! plate resting on the settled bed and a cylinder pressed into it both get an upward force.

use std::sync::OnceLock;

use fmu_dem::{DemError, World};

use crate::common::{rel, small_bed};

const COUNT: u32 = 300;

struct Settled {
    state: Vec<u8>,
    surface: f64,
}

/// One settled bed for all tests of this file (settling once keeps the suite fast).
fn settled() -> &'static Settled {
    static S: OnceLock<Settled> = OnceLock::new();
    S.get_or_init(|| {
        let mut w = small_bed(COUNT);
        let mut peak: f64 = 0.0;
        for _ in 0..10 {
            w.advance(0.02).unwrap();
            peak = peak.max(w.kinetic_energy());
        }
        let rep = w.settle(1.5).unwrap();
        println!(
            "settled {} particles in {:.2} s ({} steps, dt {:.3e} s): converged {}, max speed {:.4} m/s, KE {:.3e} J (peak {:.3e}), surface {:.4} m, packing {:.3}",
            rep.particle_count, rep.time + 0.2, rep.steps, w.dt(), rep.converged, rep.max_speed, rep.kinetic_energy, peak,
            rep.surface_z.unwrap(), rep.packing_fraction.unwrap()
        );
        assert!(rep.converged, "bed did not settle: {rep:?}");
        assert!(rep.kinetic_energy < 1e-3 * peak, "KE {} vs peak {peak}", rep.kinetic_energy);
        assert_eq!(rep.particle_count, COUNT as usize);
        let pf = rep.packing_fraction.unwrap();
        assert!((0.45..0.66).contains(&pf), "packing fraction {pf}");
        Settled { state: w.save_state().unwrap(), surface: rep.surface_z.unwrap() }
    })
}

fn restore() -> World {
    World::restore_state(&settled().state).unwrap()
}

#[test]
fn settled_bed_weight_is_carried_by_the_walls() {
    let mut w = restore();
    w.advance(0.05).unwrap();
    let g = 9.81;
    let weight: f64 = w.particles().masses().iter().sum::<f64>() * g;
    let floor = w.wall_force(0).unwrap().force_avg[2];
    let all: f64 = (0..w.walls().len()).map(|k| w.wall_force(k).unwrap().force_avg[2]).sum();
    println!(
        "weight {weight:.5} N, wall z-force sum {all:.5} N (err {:.3} %), floor alone {floor:.5} N",
        100.0 * rel(-all, weight)
    );
    // Forces are on the walls: the bed pushes the floor down.
    assert!(rel(-all, weight) < 0.01);
    assert!(-floor > 0.8 * weight);
    assert!(matches!(w.wall_force(99), Err(DemError::UnknownWall { .. })));
}

#[test]
fn plate_resting_on_bed_gets_upward_force() {
    let mut w = restore();
    let s = settled().surface;
    let plate = w.tool_index("plate").unwrap();
    // Bottom face 2 mm below the measured surface, held still.
    let z = s + 0.005 - 0.002;
    w.set_tool_motion(plate, [0.05, 0.05, z], [1.0, 0.0, 0.0, 0.0], [0.0; 3], [0.0; 3]).unwrap();
    let rep = w.advance(0.02).unwrap();
    let l = w.tool_force(plate).unwrap();
    println!(
        "plate: force_avg {:?} N, torque_avg {:?} N.m, force_inst {:?} ({} substeps)",
        l.force_avg, l.torque_avg, l.force_inst, rep.substeps
    );
    assert!(l.force_avg.iter().chain(&l.torque_avg).chain(&l.force_inst).chain(&l.torque_inst).all(|v| v.is_finite()));
    assert!(l.force_avg[2] > 0.0);
    // The vertical force dominates.
    assert!(l.force_avg[2] > 3.0 * l.force_avg[0].abs().max(l.force_avg[1].abs()));
    // The pose is held.
    assert_eq!(w.tools()[plate].position(), [0.05, 0.05, z]);
}

#[test]
fn cylinder_pressed_into_bed_gets_growing_upward_force() {
    let mut w = restore();
    let s = settled().surface;
    let roller = w.tool_index("roller").unwrap();
    let (radius, v) = (0.02, 0.05);
    // Start with the lowest line 1 mm above the surface; press down at v for 120 ms (6 mm).
    w.set_tool_motion(roller, [0.05, 0.05, s + radius + 0.001], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -v], [0.0; 3])
        .unwrap();
    let mut fz = Vec::new();
    for _ in 0..12 {
        // As an MBD master would: feed back the pose reached.
        let t = &w.tools()[roller];
        let (p, q) = (t.position(), t.quaternion());
        w.set_tool_motion(roller, p, q, [0.0, 0.0, -v], [0.0; 3]).unwrap();
        w.advance(0.01).unwrap();
        fz.push(w.tool_force(roller).unwrap().force_avg[2]);
    }
    let depth = s - (w.tools()[roller].position()[2] - radius);
    println!("cylinder: depth {:.2} mm, force_avg z per 10 ms: {:?}", depth * 1e3, fz);
    assert!((depth - 0.005).abs() < 1e-9);
    assert!(fz[11] > 0.0);
    assert!(fz[11] > fz[5], "force should grow with depth: {fz:?}");
    assert!(fz.iter().all(|f| f.is_finite() && *f >= 0.0 || f.abs() < 1e-9));
}
