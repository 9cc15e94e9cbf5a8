//! Save/restore: a state saved with postcard and restored into a fresh system continues
//! bit-identically (parameters, external loads and their derivatives included); sub-stepping
//! ends exactly at t + h; input derivatives extrapolate the load.

use fmu_mbd::{Model, System};

fn run(sys: &mut System, n: usize) -> Vec<u8> {
    for k in 0..n {
        let f = 1490.5 + 10.0 * (k as f64 * 0.3).sin();
        sys.set_external_load(2, [0.0, 0.0, f], [0.0, 1.0, 0.0]).unwrap();
        sys.set_external_derivative(2, [0.0, 0.0, 50.0], [0.0; 3]).unwrap();
        sys.advance(7e-3).unwrap();
    }
    sys.save_state().unwrap()
}

#[test]
fn restored_state_continues_bit_identically() {
    let model = Model::from_toml_str(crate::press_roller::PRESS_ROLLER).unwrap();
    let mut a = System::new(model.clone()).unwrap();
    a.set_param("downforce.stiffness", 5500.0).unwrap();
    let saved = run(&mut a, 40);
    let end_a = run(&mut a, 40);

    let mut b = System::new(model).unwrap();
    b.restore_state(&saved).unwrap();
    assert_eq!(b.model().param("downforce.stiffness").unwrap(), 5500.0);
    let end_b = run(&mut b, 40);
    assert_eq!(end_a, end_b, "continuation differs");
    assert_eq!(a.body_pose(2), b.body_pose(2));
    assert_eq!(a.energy().to_bits(), b.energy().to_bits());

    // A state of another model is refused with a message.
    let mut c = System::new(Model::from_toml_str(crate::a01_pendulum::A01).unwrap()).unwrap();
    let e = c.restore_state(&saved).unwrap_err().to_string();
    assert!(e.contains("another model"), "{e}");
}

#[test]
fn advance_ends_exactly_at_t_plus_h() {
    let mut s = System::new(Model::from_toml_str(crate::a01_pendulum::A01).unwrap()).unwrap();
    s.advance(0.0105).unwrap();
    assert_eq!(s.time(), 0.0105);
    assert_eq!(s.state().steps, 11);
    s.advance(0.001).unwrap();
    assert_eq!(s.state().steps, 12);
    assert!(s.advance(0.0).is_err() && s.advance(f64::NAN).is_err());
}

#[test]
fn input_derivatives_extrapolate_the_load() {
    // A free 2 kg body, no gravity: F(t) = F0 + Ḟ t gives v = (F0 t + Ḟ t²/2)/m.
    let text = "gravity = [0.0, 0.0, 0.0]\n[[body]]\nname = \"b\"\nmass = 2.0\ninertia = [1.0, 1.0, 1.0]\n";
    let mut s = System::new(Model::from_toml_str(text).unwrap()).unwrap();
    s.set_external_load(0, [4.0, 0.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
    s.set_external_derivative(0, [6.0, 0.0, 0.0], [0.0, 0.0, 0.5]).unwrap();
    s.advance(0.5).unwrap();
    let t: f64 = 0.5;
    let (v, w) = s.body_velocity(0);
    assert!((v[0] - (4.0 * t + 3.0 * t * t) / 2.0).abs() < 1e-6, "{v:?}");
    assert!((w[2] - (t + 0.25 * t * t)).abs() < 1e-6, "{w:?}");
    assert!(s.set_external_load(0, [f64::NAN, 0.0, 0.0], [0.0; 3]).unwrap_err().to_string().contains("body 'b'"));
    assert!(s.set_external_load(5, [0.0; 3], [0.0; 3]).is_err());
}

/// The new state (coupler power-flow directions, the stored load-change matrix) survives a
/// save/restore: a lossy gear train with a torsion spring and a bushing, its load reversing so
/// the power flow flips, continues bit-identically in a fresh system.
#[test]
fn couplers_and_new_elements_restore_bit_identically() {
    let text = include_str!("../data/lossy_gear_bushing.toml");
    let run = |sys: &mut System, k0: usize, n: usize| -> Vec<u64> {
        let mut out = Vec::new();
        for k in k0..k0 + n {
            let t = (k as f64 * 0.37).sin();
            sys.set_external_load(1, [0.0, 0.0, 5.0 * t], [0.0, 0.0, 2.0 * t]).unwrap();
            sys.advance(0.01).unwrap();
            out.extend(sys.body_pose(1).1.map(f64::to_bits));
            out.push(sys.driver_effort(0).unwrap().to_bits());
            out.push(sys.coupler_efforts(0).1.to_bits());
        }
        out
    };
    let model = Model::from_toml_str(text).unwrap();
    let mut a = System::new(model.clone()).unwrap();
    run(&mut a, 0, 40);
    let saved = a.save_state().unwrap();
    let flow_before = a.state().flow.clone();
    let end_a = run(&mut a, 40, 60);
    let mut b = System::new(model).unwrap();
    b.restore_state(&saved).unwrap();
    assert_eq!(b.state().flow, flow_before);
    assert_eq!(run(&mut b, 40, 60), end_a, "continuation differs");
    assert!(a.state().reconcile.is_some());
}
