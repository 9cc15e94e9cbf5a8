//! Joints: the seed 000 seeding unit (Table 2: translation front beam–ground, revolutes
//! front beam–beam, beam–connecting part, connecting part–discs, beam–roller) assembles with 5
//! degrees of freedom and runs; a Cardan (universal) joint between two shafts at 30° gives the
//! Hooke law tan θ2 = cos α tan θ1; a planar joint leaves 3 in-plane freedoms and an inline
//! joint 4.

use fmu_mbd::{Model, System};

pub const SEED000_UNIT: &str = include_str!("../data/seed000_unit.toml");

#[test]
fn seed000_unit_assembles_with_five_dof_and_runs() {
    let mut sys = System::new(Model::from_toml_str(SEED000_UNIT).unwrap()).unwrap();
    let d = sys.dof().clone();
    eprintln!("seed 000 unit: {d}");
    // 6 bodies, the driven translation (5 + 1 rows) and five revolutes (5 rows each): the 5
    // freedoms of Table 2's chain are the beam swing, the connecting-part swing, the two disc
    // spins and the roller spin.
    assert_eq!((d.bodies, d.constraint_rows, d.rank, d.dof, d.grubler), (6, 31, 31, 5, 5));
    assert!(d.redundant.is_empty());
    let beam = sys.body_index("beam").unwrap();
    let z0 = sys.body_pose(beam).0[2];
    sys.advance(0.5).unwrap();
    // The front beam follows its driver (STEP5 ramp to 1.11 m/s over 0.2 s): 1.11 (0.5 − 0.1).
    let x = sys.body_pose(0).0[0];
    assert!((x - 1.11 * 0.4).abs() < 1e-9, "front beam at {x}");
    assert!(sys.constraint_drift() < 1e-9);
    eprintln!("seed 000 unit after 0.5 s: front beam x {x:.4} m, beam centre z {z0:.4} -> {:.4} m (no soil: the unit swings down)", sys.body_pose(beam).0[2]);
}

#[test]
fn cardan_joint_follows_the_hooke_law() {
    let alpha = 30f64.to_radians();
    let (ca, sa) = (alpha.cos(), alpha.sin());
    let text = format!(
        r#"
gravity = [0.0, 0.0, 0.0]
[[body]]
name = "shaft1"
mass = 1.0
inertia = [0.002, 0.01, 0.01]
position = [-0.2, 0.0, 0.0]
  [[body.marker]]
  name = "bearing"
  z_axis = [1.0, 0.0, 0.0]
  [[body.marker]]
  name = "yoke"
  position = [0.2, 0.0, 0.0]
  z_axis = [0.0, 0.0, 1.0]
[[body]]
name = "shaft2"
mass = 1.0
inertia = [0.002, 0.01, 0.01]
position = [{p2x}, {p2y}, 0.0]
  [[body.marker]]
  name = "bearing"
  z_axis = [{ca}, {sa}, 0.0]
  [[body.marker]]
  name = "yoke"
  position = [{m2x}, {m2y}, 0.0]
  z_axis = [{bx}, {ca}, 0.0]
[[marker]]
name = "b1"
body = "ground"
position = [-0.2, 0.0, 0.0]
z_axis = [1.0, 0.0, 0.0]
[[marker]]
name = "b2"
body = "ground"
position = [{p2x}, {p2y}, 0.0]
z_axis = [{ca}, {sa}, 0.0]
[[joint]]
name = "in"
type = "revolute"
i = "ground.b1"
j = "shaft1.bearing"
driver = {{ speed = 6.283185307179586 }}
[[joint]]
name = "out"
type = "revolute"
i = "ground.b2"
j = "shaft2.bearing"
[[joint]]
name = "cross"
type = "universal"
i = "shaft1.yoke"
j = "shaft2.yoke"
"#,
        p2x = 0.2 * ca,
        p2y = 0.2 * sa,
        m2x = -0.2 * ca,
        m2y = -0.2 * sa,
        bx = -sa,
    );
    let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
    let d = sys.dof().clone();
    assert_eq!((d.constraint_rows, d.rank, d.dof), (15, 12, 0), "{d}");
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        sys.advance(0.01).unwrap();
        let (t1, t2) = (sys.joint_coordinate(0), sys.joint_coordinate(1));
        let expect = (ca * t1.sin()).atan2(t1.cos());
        let e = (t2 - expect + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        worst = worst.max(e.abs());
    }
    eprintln!(
        "Cardan joint at 30°, 2 turns: |θ2 − atan(cos α tan θ1)| ≤ {worst:.1e} rad; output turned {:.6} rad",
        sys.joint_coordinate(1)
    );
    assert!(worst < 1e-9);
    assert!((sys.joint_coordinate(1) - 2.0 * std::f64::consts::TAU).abs() < 1e-6);
}

#[test]
fn planar_and_inline_joints_leave_their_freedoms() {
    let base = "gravity = [0.0, -9.81, 0.0]\n[[body]]\nname = \"puck\"\nmass = 2.0\ninertia = [0.01, 0.01, 0.02]\nvelocity = [1.0, 0.0, 0.5]\nomega = [0.3, 0.0, 2.0]\n";
    for (kind, dof) in [("planar", 3), ("inline", 4)] {
        let text = format!("{base}[[joint]]\nname = \"j\"\ntype = \"{kind}\"\ni = \"ground\"\nj = \"puck\"\n");
        let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
        assert_eq!(sys.dof().dof, dof, "{kind}: {}", sys.dof());
        sys.advance(1.0).unwrap();
        let (p, _) = sys.body_pose(0);
        let (v, w) = sys.body_velocity(0);
        match kind {
            // In the xy plane: z and its velocity removed, rotation about z only.
            "planar" => {
                assert!(p[2].abs() < 1e-12 && v[2].abs() < 1e-9 && w[0].abs() < 1e-9 && w[1].abs() < 1e-9);
                assert!((p[0] - 1.0).abs() < 1e-9 && (p[1] + 0.5 * 9.81).abs() < 1e-6, "{p:?}");
                assert!((w[2] - 2.0).abs() < 1e-9);
            }
            // On the z axis: x and y held (gravity along −y is carried), free along z, any rotation.
            _ => {
                assert!(p[0].abs() < 1e-12 && p[1].abs() < 1e-12);
                assert!((p[2] - 0.5).abs() < 1e-9, "{p:?}");
            }
        }
    }
}
