//! Redundant constraints: a pendulum held by two coincident revolute joints has 10 rows of
//! rank 5; the rank analysis flags the second joint's rows, and the motion equals that of the
//! single-joint pendulum.

use fmu_mbd::{Model, System};

#[test]
fn two_coincident_revolutes_run_like_one() {
    let single = crate::a01_pendulum::A01;
    let double =
        format!("{single}\n[[joint]]\nname = \"pivot2\"\ntype = \"revolute\"\ni = \"ground\"\nj = \"bob.rod_end\"\n");
    let mut a = System::new(Model::from_toml_str(single).unwrap()).unwrap();
    let mut b = System::new(Model::from_toml_str(&double).unwrap()).unwrap();
    let d = b.dof();
    eprintln!("redundant pendulum: {d}");
    assert_eq!((d.constraint_rows, d.rank, d.dof, d.grubler), (10, 5, 1, -4));
    assert_eq!(d.redundant.len(), 5);
    assert!(d.redundant.iter().all(|r| r.contains("pivot2")));
    for _ in 0..20 {
        a.advance(0.1).unwrap();
        b.advance(0.1).unwrap();
        let (pa, pb) = (a.body_pose(0).0, b.body_pose(0).0);
        assert!((0..3).all(|k| (pa[k] - pb[k]).abs() < 1e-12), "{pa:?} vs {pb:?}");
    }
    assert!(b.constraint_drift() < 1e-9);
    // The redundant joint carries no load; the first carries all of it.
    let (fa, _) = a.joint_reaction(0);
    let (fb, _) = b.joint_reaction(0);
    assert!((0..3).all(|k| (fa[k] - fb[k]).abs() < 1e-6));
    assert_eq!(b.joint_reaction(1).0, [0.0; 3]);
}

#[test]
fn redundant_rows_inside_one_assembly_do_not_crash() {
    // A body fixed to ground and also on a revolute to ground: 11 rows, rank 6, no motion.
    let text = r#"
[[body]]
name = "block"
mass = 1.0
inertia = [0.1, 0.1, 0.1]
[[joint]]
name = "weld"
type = "fixed"
i = "ground"
j = "block"
[[joint]]
name = "hinge"
type = "revolute"
i = "ground"
j = "block"
"#;
    let mut s = System::new(Model::from_toml_str(text).unwrap()).unwrap();
    assert_eq!((s.dof().rank, s.dof().dof), (6, 0));
    s.advance(0.5).unwrap();
    assert!(s.body_pose(0).0.iter().all(|x| x.abs() < 1e-12));
    let (f, _) = s.joint_reaction(0);
    assert!((f[2] - 9.81).abs() < 1e-9, "{f:?}");
}
