//! Seed 001 (double-press wheat seeder): the rear press roller's compaction force, and the press
//! grooving roller's simulation programme.
//!
//! Rear press roller (Section 2.2, Fig. 4, Eq. (2); CHECKS.md C1-1): the roller (139.7 kg, the
//! "total mass of the press component") hangs from the frame on its bearing housing, a link
//! pinned to the frame and to the roller axle at β to the horizontal, with a cushion spring
//! whose force the paper neglects. Model: the frame is towed at 1.25 m/s (4.5 km/h) along x by a
//! prismatic driver; the link (0.001 kg, 0.35 m; its weight adds 0.005 N to F2) is a
//! revolute to the frame at its front pin and a revolute to the roller at its rear end; the
//! cushion is a translational spring frame–link at its free length (16.7 N/mm, no force in
//! equilibrium); the soil is an inplane joint keeping the axle at its height (its vertical
//! reaction is the support F2, vertical as the paper assumes); the rolling resistance f G
//! (f = 0.125) is a constant force opposing the travel, applied at the axle (the resultant of
//! the soil's rolling resistance moved to the axle; a force at the contact point would spin the
//! freely turning roller instead). Then the link is a two-force member, F1 cos β = f G and
//! F2 = G − F1 sin β = G − f G tan β: 1279.37 N at 28°, 1263.41 N at 32° (seed: 1263–1279 N).
//!
//! Press grooving roller (Section 2.3.1): three joints (horizontal slide driven, vertical slide
//! free, revolute); free fall 0–0.6 s, uniform acceleration to 1250 mm/s over 0.6–0.7 s,
//! constant speed after, as a ramp velocity driver and, equivalently, a velocity table.

use fmu_mbd::{Model, System};

const G: f64 = 9.81;

fn rear_roller(beta_deg: f64) -> String {
    let (m, f, l) = (139.7, 0.125, 0.35);
    let b = beta_deg.to_radians();
    let z = 0.15; // axle height: the roller radius on a level soil surface [m]
    let pin = [0.0, 0.0, z + l * b.sin()];
    let axle = [-l * b.cos(), 0.0, z];
    let mid = [0.5 * (pin[0] + axle[0]), 0.0, 0.5 * (pin[2] + axle[2])];
    let (s, c) = (0.5 * b).sin_cos();
    let frame_z = pin[2] + 0.2;
    format!(
        r#"
gravity = [0.0, 0.0, -{G}]
[[body]]
name = "frame"
mass = 50.0
inertia = [2.0, 2.0, 2.0]
position = [0.0, 0.0, {frame_z}]
  [[body.marker]]
  name = "rail"
  z_axis = [1.0, 0.0, 0.0]
  [[body.marker]]
  name = "pin"
  position = [0.0, 0.0, -0.2]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "seat"
  position = [{sx}, 0.0, 0.0]
[[body]]
name = "housing"
mass = 0.001
inertia = [1e-7, 1e-5, 1e-5]
position = [{mx}, 0.0, {mz}]
quat = [{c}, 0.0, -{s}, 0.0]
  [[body.marker]]
  name = "pin"
  position = [{h}, 0.0, 0.0]
  z_axis = [0.0, 1.0, 0.0]
  [[body.marker]]
  name = "axle"
  position = [-{h}, 0.0, 0.0]
  z_axis = [0.0, 1.0, 0.0]
[[body]]
name = "roller"
mass = {m}
inertia = [1.2, 1.6, 1.2]
position = [{ax}, 0.0, {z}]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]
[[marker]]
name = "rail"
body = "ground"
position = [0.0, 0.0, {frame_z}]
z_axis = [1.0, 0.0, 0.0]
[[marker]]
name = "soil"
body = "ground"
position = [0.0, 0.0, {z}]
[[joint]]
name = "tow"
type = "prismatic"
i = "ground.rail"
j = "frame.rail"
driver = {{ speed = 1.25 }}
[[joint]]
name = "pin"
type = "revolute"
i = "frame.pin"
j = "housing.pin"
[[joint]]
name = "axle"
type = "revolute"
i = "housing.axle"
j = "roller.hub"
[[joint]]
name = "soil"
type = "inplane"
i = "ground.soil"
j = "roller"
[[spring_damper]]
name = "cushion"
i = "frame.seat"
j = "housing"
stiffness = 16700.0
[[force]]
name = "rolling_resistance"
at = "roller"
force = [{fr}, 0.0, 0.0]
"#,
        sx = mid[0],
        mx = mid[0],
        mz = mid[2],
        h = 0.5 * l,
        ax = axle[0],
        fr = -f * m * G,
    )
}

#[test]
fn rear_press_roller_compaction_force_matches_eq2() {
    let gw = 139.7 * G;
    for beta in [28.0, 29.0, 30.0, 31.0, 32.0] {
        let mut sys = System::new(Model::from_toml_str(&rear_roller(beta)).unwrap()).unwrap();
        assert_eq!(sys.dof().dof, 1, "{}", sys.dof());
        let expect = gw - 0.125 * gw * f64::tan(f64::to_radians(beta));
        let soil = sys.joint_index("soil").unwrap();
        let axle = sys.joint_index("axle").unwrap();
        sys.advance(0.5).unwrap();
        let (f2, _) = sys.joint_reaction(soil);
        let (f_axle, _) = sys.joint_reaction(axle);
        let f1 = (f_axle[0].powi(2) + f_axle[2].powi(2)).sqrt();
        let angle = f_axle[2].atan2(f_axle[0]).to_degrees();
        eprintln!(
            "seed 001 rear roller β = {beta}°: F2 = {:.3} N (Eq. (2): {expect:.3} N), F1 = {f1:.3} N at {angle:.3}° (f G / cos β = {:.3} N), cushion force {:.1e} N, frame at x = {:.3} m",
            f2[2],
            0.125 * gw / beta.to_radians().cos(),
            sys.spring_force(0),
            sys.body_pose(0).0[0]
        );
        assert!((f2[2] - expect).abs() < 0.05, "F2 {} vs {expect}", f2[2]);
        assert!((1263.0..=1279.5).contains(&f2[2]), "F2 {} outside the paper's 1263–1279 N", f2[2]);
        assert!((angle - beta).abs() < 0.05, "F1 along the housing");
    }
}

/// The press grooving roller: carriage on a driven horizontal slide, slider on a free vertical
/// slide, roller on a revolute; `drive` is the horizontal slide's driver.
fn grooving_roller(drive: &str) -> String {
    format!(
        r#"
gravity = [0.0, 0.0, -{G}]
[[body]]
name = "carriage"
mass = 30.0
inertia = [1.0, 1.0, 1.0]
position = [0.0, 0.0, 0.8]
  [[body.marker]]
  name = "x"
  z_axis = [1.0, 0.0, 0.0]
[[body]]
name = "slider"
mass = 5.0
inertia = [0.1, 0.1, 0.1]
position = [0.0, 0.0, 0.5]
  [[body.marker]]
  name = "axle"
  z_axis = [0.0, 1.0, 0.0]
[[body]]
name = "roller"
mass = 40.0
inertia = [0.6, 0.9, 0.6]
position = [0.0, 0.0, 0.5]
  [[body.marker]]
  name = "hub"
  z_axis = [0.0, 1.0, 0.0]
[[marker]]
name = "x"
body = "ground"
position = [0.0, 0.0, 0.8]
z_axis = [1.0, 0.0, 0.0]
[[joint]]
name = "horizontal"
type = "prismatic"
i = "ground.x"
j = "carriage.x"
driver = {drive}
[[joint]]
name = "vertical"
type = "prismatic"
i = "carriage"
j = "slider"
[[joint]]
name = "spin"
type = "revolute"
i = "slider.axle"
j = "roller.hub"
"#
    )
}

#[test]
fn grooving_roller_programme_free_fall_then_ramp_then_constant_speed() {
    let drives = [
        "{ type = \"ramp\", of = \"velocity\", t = [0.6, 0.7], value = [0.0, 1.25] }",
        "{ type = \"table\", of = \"velocity\", points = [[0.0, 0.0], [0.6, 0.0], [0.7, 1.25]] }",
    ];
    let mut runs = Vec::new();
    for d in drives {
        let mut sys = System::new(Model::from_toml_str(&grooving_roller(d)).unwrap()).unwrap();
        assert_eq!(sys.dof().dof, 2, "{}", sys.dof());
        let roller = sys.body_index("roller").unwrap();
        let mut trace = Vec::new();
        let mut worst_v = [0.0f64; 2];
        for k in 1..=100 {
            sys.advance(0.01).unwrap();
            let t = k as f64 * 0.01;
            let (p, _) = sys.body_pose(roller);
            let (v, _) = sys.body_velocity(roller);
            // Forward motion: x = 0 until 0.6 s, a = 12.5 m/s² to 0.7 s, then 1.25 m/s.
            let (x, vx) = if t <= 0.6 {
                (0.0, 0.0)
            } else if t <= 0.7 {
                (0.5 * 12.5 * (t - 0.6).powi(2), 12.5 * (t - 0.6))
            } else {
                (0.0625 + 1.25 * (t - 0.7), 1.25)
            };
            assert!((p[0] - x).abs() < 1e-9, "t {t}: x {} vs {x}", p[0]);
            // Index-3 velocities carry an O(h) error for a few steps after the acceleration
            // jumps at 0.6 s and 0.7 s; the position constraint itself holds exactly.
            let near_kink = (0.6..0.64).contains(&t) || (0.7..0.74).contains(&t);
            worst_v[usize::from(near_kink)] = worst_v[usize::from(near_kink)].max((v[0] - vx).abs());
            // Vertical: free fall (no soil in this test) from 0.5 m, independent of the travel.
            let z = 0.5 - 0.5 * G * t * t;
            assert!((p[2] - z).abs() < 1e-6, "t {t}: z {} vs {z}", p[2]);
            trace.push(p[0].to_bits());
        }
        eprintln!(
            "seed 001 grooving roller ({d}): x(1 s) = {:.6} m (0.4375), vx = {:.6} m/s, z(1 s) = {:.6} m; |vx error| {:.1e} m/s, {:.1e} m/s within 40 ms after the kinks",
            sys.body_pose(roller).0[0],
            sys.body_velocity(roller).0[0],
            sys.body_pose(roller).0[2],
            worst_v[0],
            worst_v[1]
        );
        assert!(worst_v[0] < 1e-6 && worst_v[1] < 5e-4, "{worst_v:?}");
        runs.push(trace);
    }
    // The ramp and the equivalent table integrate to the same motion.
    let diff =
        runs[0].iter().zip(&runs[1]).map(|(a, b)| (f64::from_bits(*a) - f64::from_bits(*b)).abs()).fold(0.0, f64::max);
    assert!(diff < 1e-12, "ramp and table drivers differ by {diff} m");
}
