//! A press-roller-like mechanism: a carriage driven along x by a prismatic driver on ground
//! (speed 2 m/s reached by a STEP5 ramp over 0.5 s), a slide on a vertical prismatic joint on
//! the carriage, a roller on a revolute joint (axis y) on the slide, and a compressed spring
//! between carriage and slide pushing the slide down. An external upward force on the roller
//! equal to the spring push plus the weight of slide and roller holds the slide in place; the
//! joint reactions and the driver force then follow from Newton's law for each body.

use fmu_mbd::{Model, System};

pub const PRESS_ROLLER: &str = include_str!("../data/press_roller.toml");

const G: f64 = 9.81;
const SPRING_PUSH: f64 = 1000.0; // 5000 N/m × 0.2 m compression

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

#[test]
fn held_slide_stays_and_reactions_balance() {
    let mut sys = System::new(Model::from_toml_str(PRESS_ROLLER).unwrap()).unwrap();
    assert_eq!(sys.dof().dof, 2, "{}", sys.dof());
    let roller = sys.body_index("roller").unwrap();
    let (carriage, slide) = (sys.body_index("carriage").unwrap(), sys.body_index("slide").unwrap());
    let (travel, lift, axle) =
        (sys.joint_index("travel").unwrap(), sys.joint_index("lift").unwrap(), sys.joint_index("axle").unwrap());
    close(sys.spring_force(0), -SPRING_PUSH, 1e-9, "initial spring force");
    let hold = SPRING_PUSH + (20.0 + 30.0) * G;
    sys.set_external_load(roller, [0.0, 0.0, hold], [0.0; 3]).unwrap();
    let mut worst_z: f64 = 0.0;
    for k in 1..=100 {
        sys.advance(0.01).unwrap();
        let t = sys.time();
        worst_z = worst_z.max((sys.body_pose(slide).0[2] - 0.6).abs()).max((sys.body_pose(roller).0[2] - 0.4).abs());
        // Driven motion: s = 2 G(t), acceleration 2 ṙ(t).
        let d = fmu_mbd::Driver::constant_speed(2.0, Some((0.0, 0.5)), None);
        let (s, v) = d.target(t, 0.0, 0.0);
        let acc = d.acceleration(t);
        close(sys.body_pose(carriage).0[0], s, 1e-9, "carriage x");
        close(sys.body_velocity(roller).0[0], v, 1e-5, "roller vx");
        if k % 10 == 0 {
            // The driver pulls all 150 kg.
            close(sys.driver_effort(travel).unwrap(), 150.0 * acc, 5e-2, "driver force");
            // The carriage pushes slide and roller (50 kg) forward; no axial reaction.
            let (f, _) = sys.joint_reaction(lift);
            close(f[0], 50.0 * acc, 5e-2, "lift reaction x");
            close(f[2], 0.0, 1e-6, "lift reaction z");
            // The slide pulls the roller forward and holds it down.
            let (f, _) = sys.joint_reaction(axle);
            close(f[0], 30.0 * acc, 5e-2, "axle reaction x");
            close(f[2], 30.0 * G - hold, 1e-6, "axle reaction z");
            // Ground carries the carriage's weight less the spring push.
            let (f, _) = sys.joint_reaction(travel);
            close(f[2], 100.0 * G - SPRING_PUSH, 1e-6, "travel reaction z");
            close(f[1], 0.0, 1e-6, "travel reaction y");
        }
    }
    eprintln!("press roller: slide/roller height error {worst_z:.2e} m, drift {:.2e}", sys.constraint_drift());
    assert!(worst_z < 1e-9);
    assert!(sys.body_velocity(roller).1.iter().all(|w| w.abs() < 1e-9));
    close(sys.joint_coordinate(travel), 2.0 * (1.0 - 0.25), 1e-9, "travel coordinate");
    // Zero up to the Newton tolerance: the force residual is held below 1e-10 of the largest
    // force term (about 1.5 kN), and the multipliers wander at a few 1e-7 N (up to 2e-6 N).
    close(sys.driver_effort(travel).unwrap(), 0.0, 5e-6, "driver force at constant speed");
    assert!(sys.constraint_drift() < 1e-9);
}

#[test]
fn without_the_hold_the_slide_drops_onto_the_spring() {
    let mut sys = System::new(Model::from_toml_str(PRESS_ROLLER).unwrap()).unwrap();
    sys.advance(0.2).unwrap();
    assert!(sys.body_pose(1).0[2] < 0.59);
}
