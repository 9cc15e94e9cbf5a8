//! The FMI 2.0 call sequence, checked through the C ABI layer on a small unit with an analytic
//! answer: a mass accelerated by an input force (x'' = F/m, exact for piecewise-constant F).

use std::ffi::CString;
use std::path::Path;

use fmu_core::abi;
use fmu_core::types::*;
use fmu_core::{ModelDescription, Unit, UnitError, UnitInfo, Variable, VariableTable};

#[derive(serde::Serialize, serde::Deserialize, Clone)]
struct State {
    m: f64,
    f: f64,
    x: f64,
    v: f64,
}

struct PointMass {
    table: VariableTable,
    s: State,
}

impl Unit for PointMass {
    fn info() -> UnitInfo {
        UnitInfo {
            model_name: "point mass".into(),
            model_identifier: "point_mass".into(),
            description: "x'' = F/m".into(),
            can_handle_variable_step: true,
            can_interpolate_inputs: false,
            default_experiment: None,
        }
    }
    fn load(resources: &Path) -> Result<Self, UnitError> {
        if !resources.exists() {
            return Err(UnitError::Error(format!("{} does not exist", resources.display())));
        }
        let table = VariableTable::new(vec![
            Variable::parameter("m", 2.0, Some("kg"), "mass").range(1e-9, f64::INFINITY),
            Variable::input("F", 0.0, Some("N"), "force"),
            Variable::output("x", Some("m"), "position"),
            Variable::output("v", Some("m/s"), "velocity"),
        ])
        .map_err(UnitError::error)?;
        Ok(Self { table, s: State { m: 2.0, f: 0.0, x: 0.0, v: 0.0 } })
    }
    fn variables(&self) -> &VariableTable {
        &self.table
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), UnitError> {
        match vr {
            1 => self.s.m = value,
            2 => self.s.f = value,
            _ => unreachable!("fmu-core filters value references"),
        }
        Ok(())
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, UnitError> {
        Ok(match vr {
            1 => self.s.m,
            2 => self.s.f,
            3 => self.s.x,
            _ => self.s.v,
        })
    }
    fn initialize(&mut self) -> Result<(), UnitError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), UnitError> {
        if self.s.f == 13.0 {
            panic!("deliberate fault for the test");
        }
        if self.s.f == 7.0 {
            return Err(UnitError::Discard("force 7 N is refused for the test".into()));
        }
        let a = self.s.f / self.s.m;
        self.s.x += self.s.v * h + 0.5 * a * h * h;
        self.s.v += a * h;
        Ok(())
    }
    fn save_state(&self) -> Result<Vec<u8>, UnitError> {
        postcard::to_stdvec(&self.s).map_err(UnitError::error)
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), UnitError> {
        self.s = postcard::from_bytes(bytes).map_err(UnitError::error)?;
        Ok(())
    }
}

type U = PointMass;

struct Fmu {
    c: fmi2Component,
}

impl Fmu {
    fn new() -> Self {
        let dir = std::env::temp_dir();
        let guid =
            CString::new(ModelDescription::generate(&U::info(), U::load(&dir).unwrap().variables()).guid).unwrap();
        let uri = CString::new(fmu_core::resource::resource_uri(&dir)).unwrap();
        let name = c"pm";
        let c = unsafe {
            abi::instantiate::<U>(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Self { c }
    }
    fn last(&self) -> String {
        let inst = unsafe { &*(self.c as *const fmu_core::instance::Instance<U>) };
        inst.logger.last_problem.clone().unwrap_or_default()
    }
    fn set(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { abi::set_real::<U>(self.c, &vr, 1, &v) }
    }
    fn get(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { abi::get_real::<U>(self.c, &vr, 1, &mut v) }, fmi2Status::fmi2OK);
        v
    }
    fn init(&self) {
        unsafe {
            assert_eq!(abi::setup_experiment::<U>(self.c, 0, 0.0, 0.0, 1, 10.0), fmi2Status::fmi2OK);
            assert_eq!(abi::enter_initialization_mode::<U>(self.c), fmi2Status::fmi2OK);
            assert_eq!(abi::exit_initialization_mode::<U>(self.c), fmi2Status::fmi2OK);
        }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { abi::do_step::<U>(self.c, t, h, 0) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { abi::free_instance::<U>(self.c) };
    }
}

#[test]
fn a_normal_run_matches_the_analytic_solution() {
    let f = Fmu::new();
    assert_eq!(f.set(1, 4.0), fmi2Status::fmi2OK);
    f.init();
    assert_eq!(f.set(2, 8.0), fmi2Status::fmi2OK);
    for k in 0..10 {
        assert_eq!(f.step(k as f64 * 0.1, 0.1), fmi2Status::fmi2OK);
    }
    // a = 2 m/s², t = 1 s: x = 1 m, v = 2 m/s.
    assert!((f.get(3) - 1.0).abs() < 1e-12);
    assert!((f.get(4) - 2.0).abs() < 1e-12);
    assert_eq!(unsafe { abi::terminate::<U>(f.c) }, fmi2Status::fmi2OK);
}

#[test]
fn wrong_state_calls_are_refused_and_named() {
    let f = Fmu::new();
    assert_eq!(f.step(0.0, 0.1), fmi2Status::fmi2Error);
    assert!(f.last().contains("fmi2DoStep") && f.last().contains("instantiated"), "{}", f.last());
    let f = Fmu::new();
    unsafe { assert_eq!(abi::exit_initialization_mode::<U>(f.c), fmi2Status::fmi2Error) };
    assert!(f.last().contains("fmi2ExitInitializationMode"));
    let f = Fmu::new();
    f.init();
    assert_eq!(f.set(1, 3.0), fmi2Status::fmi2Error, "a fixed parameter cannot change after initialization");
    assert!(f.last().contains("'m'"), "{}", f.last());
    unsafe { assert_eq!(abi::setup_experiment::<U>(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2Error) };
}

#[test]
fn do_step_checks_time_step_and_stop() {
    let f = Fmu::new();
    f.init();
    assert_eq!(f.step(0.5, 0.1), fmi2Status::fmi2Error);
    assert!(f.last().contains("not the expected 0"), "{}", f.last());
    let f = Fmu::new();
    f.init();
    assert_eq!(f.step(0.0, 0.0), fmi2Status::fmi2Error);
    assert!(f.last().contains("> 0"));
    let f = Fmu::new();
    f.init();
    assert_eq!(f.step(0.0, f64::NAN), fmi2Status::fmi2Error);
    let f = Fmu::new();
    f.init();
    assert_eq!(f.step(0.0, 11.0), fmi2Status::fmi2Error);
    assert!(f.last().contains("stop time"), "{}", f.last());
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_before_reaching_the_state() {
    let f = Fmu::new();
    assert_eq!(f.set(1, -1.0), fmi2Status::fmi2Error);
    assert!(f.last().contains("'m'") && f.last().contains("minimum"), "{}", f.last());
    let f = Fmu::new();
    f.init();
    assert_eq!(f.set(2, f64::NAN), fmi2Status::fmi2Error);
    assert!(f.last().contains("'F'") && f.last().contains("not finite"));
    assert_eq!(f.get(2), 0.0, "the state kept its previous value");
    let f = Fmu::new();
    assert_eq!(f.set(99, 1.0), fmi2Status::fmi2Error);
    assert!(f.last().contains("99"));
    let f = Fmu::new();
    assert_eq!(f.set(3, 1.0), fmi2Status::fmi2Error, "outputs cannot be set");
}

#[test]
fn a_panic_becomes_fatal_with_its_message() {
    let f = Fmu::new();
    f.init();
    f.set(2, 13.0);
    assert_eq!(f.step(0.0, 0.1), fmi2Status::fmi2Fatal);
    assert!(f.last().contains("deliberate fault"), "{}", f.last());
    assert_eq!(f.step(0.0, 0.1), fmi2Status::fmi2Error, "nothing but free after fatal");
}

#[test]
fn discard_then_restore_and_retry() {
    let f = Fmu::new();
    f.init();
    f.set(2, 2.0);
    f.step(0.0, 0.5);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe { assert_eq!(abi::get_fmu_state::<U>(f.c, &mut s), fmi2Status::fmi2OK) };
    f.set(2, 7.0);
    assert_eq!(f.step(0.5, 0.5), fmi2Status::fmi2Discard);
    unsafe { assert_eq!(abi::set_fmu_state::<U>(f.c, s), fmi2Status::fmi2OK) };
    f.set(2, 2.0);
    assert_eq!(f.step(0.5, 0.5), fmi2Status::fmi2OK);
    unsafe { assert_eq!(abi::free_fmu_state::<U>(f.c, &mut s), fmi2Status::fmi2OK) };
    assert!(s.is_null());
}

#[test]
fn a_serialized_state_continues_bit_identically() {
    let a = Fmu::new();
    a.init();
    a.set(2, 3.0);
    for k in 0..3 {
        a.step(k as f64 * 0.1, 0.1);
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    let bytes = unsafe {
        abi::get_fmu_state::<U>(a.c, &mut s);
        assert_eq!(abi::serialized_fmu_state_size::<U>(a.c, s, &mut size), fmi2Status::fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(abi::serialize_fmu_state::<U>(a.c, s, buf.as_mut_ptr(), size), fmi2Status::fmi2OK);
        abi::free_fmu_state::<U>(a.c, &mut s);
        buf
    };
    for k in 3..6 {
        a.set(2, k as f64);
        a.step(k as f64 * 0.1, 0.1);
    }
    let b = Fmu::new();
    b.init();
    unsafe {
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(abi::deserialize_fmu_state::<U>(b.c, bytes.as_ptr(), bytes.len(), &mut t), fmi2Status::fmi2OK);
        assert_eq!(abi::set_fmu_state::<U>(b.c, t), fmi2Status::fmi2OK);
        abi::free_fmu_state::<U>(b.c, &mut t);
    }
    for k in 3..6 {
        b.set(2, k as f64);
        assert_eq!(b.step(k as f64 * 0.1, 0.1), fmi2Status::fmi2OK);
    }
    assert_eq!(a.get(3).to_bits(), b.get(3).to_bits());
    assert_eq!(a.get(4).to_bits(), b.get(4).to_bits());
    // Corrupt bytes are refused with a reason.
    let c = Fmu::new();
    let mut t: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            abi::deserialize_fmu_state::<U>(c.c, b"garbage".as_ptr() as *const fmi2Byte, 7, &mut t),
            fmi2Status::fmi2Error
        )
    };
    assert!(c.last().contains("bad header"));
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_location() {
    let dir = std::env::temp_dir();
    let uri = CString::new(fmu_core::resource::resource_uri(&dir)).unwrap();
    let good = CString::new(ModelDescription::generate(&U::info(), U::load(&dir).unwrap().variables()).guid).unwrap();
    unsafe {
        assert!(abi::instantiate::<U>(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            c"{bad}".as_ptr(),
            uri.as_ptr(),
            std::ptr::null(),
            0,
            0
        )
        .is_null());
        assert!(abi::instantiate::<U>(
            c"x".as_ptr(),
            FMI2_MODEL_EXCHANGE,
            good.as_ptr(),
            uri.as_ptr(),
            std::ptr::null(),
            0,
            0
        )
        .is_null());
        assert!(abi::instantiate::<U>(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            good.as_ptr(),
            c"file:///no/such/dir".as_ptr(),
            std::ptr::null(),
            0,
            0
        )
        .is_null());
        assert!(abi::instantiate::<U>(
            std::ptr::null(),
            FMI2_CO_SIMULATION,
            good.as_ptr(),
            uri.as_ptr(),
            std::ptr::null(),
            0,
            0
        )
        .is_null());
        // NULL component pointers are refused without a crash.
        assert_eq!(abi::do_step::<U>(std::ptr::null_mut(), 0.0, 0.1, 0), fmi2Status::fmi2Error);
    }
}

#[test]
fn reset_returns_to_instantiated_with_start_values() {
    let f = Fmu::new();
    f.set(1, 5.0);
    f.init();
    f.set(2, 1.0);
    f.step(0.0, 1.0);
    unsafe { assert_eq!(abi::reset::<U>(f.c), fmi2Status::fmi2OK) };
    f.init();
    assert_eq!(f.get(1), 2.0);
    assert_eq!(f.get(3), 0.0);
}
