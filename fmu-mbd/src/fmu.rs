//! The multibody unit behind the FMI 2.0 co-simulation interface of `fmu-core`: reads
//! `model.toml` from the FMU's `resources/` directory and maps the variable table onto the
//! [`System`].
//!
//! Variables, in value-reference order:
//! - parameters: every entry of [`Model::param_names`] (`NAME.stiffness`, `NAME.mass`,
//!   `NAME.speed`, `mbd.dt_max`, road `NAME.class` (1 = A … 8 = H), `NAME.seed`, `NAME.speed`
//!   [m/s], …); all tunable between steps except masses and a road's class, seed, speed and
//!   offset (fixed once initialized, see [`Model::is_tunable`]);
//! - inputs, per coupled body NAME: `NAME.force.x|y|z` [N] at the centre of mass and
//!   `NAME.torque.x|y|z` [N.m], world frame; held over a step, or extrapolated linearly when
//!   the master sets first-order input derivatives (valid for the next step only);
//! - outputs, per coupled body: `NAME.pos.x|y|z` [m] (centre of mass), `NAME.quat.w|x|y|z`,
//!   `NAME.vel.x|y|z` [m/s], `NAME.omega.x|y|z` [rad/s] (world frame); per spring-damper
//!   `NAME.length` [m] and `NAME.force` [N] (tension positive); per revolute or prismatic joint
//!   `NAME.q` [rad or m], and for a driven one `NAME.effort` [N.m or N]; per torsion spring
//!   `NAME.angle` [rad] and `NAME.torque` [N.m]; per bushing `NAME.force.x|y|z` [N] and
//!   `NAME.torque.x|y|z` [N.m] on the body of marker j (world); per coupler `NAME.effort`
//!   [N.m or N], its generalized force on the output joint; per road contact `NAME.height` [m]
//!   (road under the wheel), `NAME.force` [N] (vertical, on the wheel) and `NAME.distance` [m];
//!   `mbd.energy` [J], `mbd.drift` [m].
//!   (Models without torsion springs, bushings and couplers have the variables they had before.)
//!
//! A failed step (Newton not converging) leaves the state at t and reports fmi2Discard, so a
//! master may retry with a smaller step.

use std::path::Path;

use fmu_core::md::DefaultExperiment;
use fmu_core::{UnitError, UnitInfo, Variable, VariableTable};
use serde::{Deserialize, Serialize};

use crate::error::MbdError;
use crate::joint::JointType;
use crate::model::Model;
use crate::system::System;

/// Name of the model file in the FMU's resources directory.
pub const MODEL_FILE: &str = "model.toml";

/// What a value reference stands for.
#[derive(Clone, Debug, PartialEq)]
enum Port {
    Param(String),
    Input { slot: usize, k: usize },
    Pos { body: usize, k: usize },
    Quat { body: usize, k: usize },
    Vel { body: usize, k: usize },
    Omega { body: usize, k: usize },
    SpringLength(usize),
    SpringForce(usize),
    JointQ(usize),
    JointEffort(usize),
    TorsionAngle(usize),
    TorsionTorque(usize),
    BushingForce { i: usize, k: usize },
    BushingTorque { i: usize, k: usize },
    CouplerEffort(usize),
    RoadHeight(usize),
    RoadForce(usize),
    RoadDistance(usize),
    Energy,
    Drift,
}

#[derive(Serialize, Deserialize)]
struct UnitSnapshot {
    params: Vec<f64>,
    inputs: Vec<[f64; 6]>,
    derivs: Vec<Option<[f64; 6]>>,
    start_time: f64,
    system: Option<Vec<u8>>,
}

/// The multibody FMU.
pub struct MbdUnit {
    model: Model,
    vars: VariableTable,
    ports: Vec<Port>,
    start_time: f64,
    /// Input values per coupled body: force xyz, torque xyz.
    inputs: Vec<[f64; 6]>,
    /// First derivatives per coupled body set since the last step.
    derivs: Vec<Option<[f64; 6]>>,
    sys: Option<System>,
    /// An assembled system for outputs read during initialization, dropped when a parameter changes.
    provisional: Option<System>,
}

const XYZ: [&str; 3] = ["x", "y", "z"];

fn err(e: MbdError) -> UnitError {
    UnitError::Error(e.to_string())
}

impl MbdUnit {
    /// Builds the unit from a model (what [`fmu_core::Unit::load`] does after reading the file).
    pub fn from_model(model: Model) -> Result<Self, UnitError> {
        let mut vars = Vec::new();
        let mut ports = Vec::new();
        for p in model.param_names() {
            let mut v = Variable::parameter(&p.name, p.value, p.unit, &p.description).range(p.min, p.max);
            if model.is_tunable(&p.name) {
                v = v.tunable();
            }
            vars.push(v);
            ports.push(Port::Param(p.name));
        }
        for (slot, &b) in model.coupled.iter().enumerate() {
            let name = &model.bodies[b].name;
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::input(
                    format!("{name}.force.{a}"),
                    0.0,
                    Some("N"),
                    format!("external force on {name} at its centre of mass, world {a}"),
                ));
                ports.push(Port::Input { slot, k });
            }
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::input(
                    format!("{name}.torque.{a}"),
                    0.0,
                    Some("N.m"),
                    format!("external torque on {name}, world {a}"),
                ));
                ports.push(Port::Input { slot, k: 3 + k });
            }
        }
        for &b in &model.coupled {
            let name = &model.bodies[b].name;
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::output(
                    format!("{name}.pos.{a}"),
                    Some("m"),
                    format!("position of the centre of mass of {name}, world {a}"),
                ));
                ports.push(Port::Pos { body: b, k });
            }
            for (k, a) in ["w", "x", "y", "z"].iter().enumerate() {
                vars.push(Variable::output(
                    format!("{name}.quat.{a}"),
                    None,
                    format!("orientation quaternion of {name} (body to world), {a}"),
                ));
                ports.push(Port::Quat { body: b, k });
            }
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::output(
                    format!("{name}.vel.{a}"),
                    Some("m/s"),
                    format!("velocity of the centre of mass of {name}, world {a}"),
                ));
                ports.push(Port::Vel { body: b, k });
            }
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::output(
                    format!("{name}.omega.{a}"),
                    Some("rad/s"),
                    format!("angular velocity of {name}, world {a}"),
                ));
                ports.push(Port::Omega { body: b, k });
            }
        }
        for (i, s) in model.springs.iter().enumerate() {
            vars.push(Variable::output(
                format!("{}.length", s.name),
                Some("m"),
                format!("length of spring-damper {}", s.name),
            ));
            ports.push(Port::SpringLength(i));
            vars.push(Variable::output(
                format!("{}.force", s.name),
                Some("N"),
                format!("force of spring-damper {} (tension positive)", s.name),
            ));
            ports.push(Port::SpringForce(i));
        }
        for (i, j) in model.joints.iter().enumerate() {
            if j.kind.has_coordinate() {
                let (u, _) = j.kind.coordinate_units();
                vars.push(Variable::output(
                    format!("{}.q", j.name),
                    Some(u),
                    format!("coordinate of {} joint {}", j.kind.as_str(), j.name),
                ));
                ports.push(Port::JointQ(i));
                if j.driver.is_some() {
                    let u = if j.kind == JointType::Revolute { "N.m" } else { "N" };
                    vars.push(Variable::output(
                        format!("{}.effort", j.name),
                        Some(u),
                        format!("force or torque the driver of {} applies along its axis", j.name),
                    ));
                    ports.push(Port::JointEffort(i));
                }
            }
        }
        for (i, s) in model.torsion_springs.iter().enumerate() {
            vars.push(Variable::output(
                format!("{}.angle", s.name),
                Some("rad"),
                format!("angle of the joint of torsion spring {}", s.name),
            ));
            ports.push(Port::TorsionAngle(i));
            vars.push(Variable::output(
                format!("{}.torque", s.name),
                Some("N.m"),
                format!("torque of torsion spring {} on the body of marker j", s.name),
            ));
            ports.push(Port::TorsionTorque(i));
        }
        for (i, b) in model.bushings.iter().enumerate() {
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::output(
                    format!("{}.force.{a}", b.name),
                    Some("N"),
                    format!("force of bushing {} on the body of marker j, world {a}", b.name),
                ));
                ports.push(Port::BushingForce { i, k });
            }
            for (k, a) in XYZ.iter().enumerate() {
                vars.push(Variable::output(
                    format!("{}.torque.{a}", b.name),
                    Some("N.m"),
                    format!("torque of bushing {} on the body of marker j, world {a}", b.name),
                ));
                ports.push(Port::BushingTorque { i, k });
            }
        }
        for (i, c) in model.couplers.iter().enumerate() {
            let u = if model.joints[c.output].kind == JointType::Revolute { "N.m" } else { "N" };
            vars.push(Variable::output(
                format!("{}.effort", c.name),
                Some(u),
                format!("generalized force of coupler {} on its output joint", c.name),
            ));
            ports.push(Port::CouplerEffort(i));
        }
        for (i, r) in model.roads.iter().enumerate() {
            let n = &r.name;
            vars.push(Variable::output(
                format!("{n}.height"),
                Some("m"),
                format!("height of road {n} under the wheel"),
            ));
            ports.push(Port::RoadHeight(i));
            vars.push(Variable::output(
                format!("{n}.force"),
                Some("N"),
                format!("vertical contact force of road {n} on the wheel (up positive)"),
            ));
            ports.push(Port::RoadForce(i));
            vars.push(Variable::output(format!("{n}.distance"), Some("m"), format!("travel distance on road {n}")));
            ports.push(Port::RoadDistance(i));
        }
        vars.push(Variable::output("mbd.energy", Some("J"), "mechanical energy: kinetic + gravitational + spring"));
        ports.push(Port::Energy);
        vars.push(Variable::output("mbd.drift", Some("m"), "largest constraint violation |Φ| (m or rad)"));
        ports.push(Port::Drift);
        let vars = VariableTable::new(vars).map_err(UnitError::error)?;
        let n = model.coupled.len();
        Ok(Self {
            model,
            vars,
            ports,
            start_time: 0.0,
            inputs: vec![[0.0; 6]; n],
            derivs: vec![None; n],
            sys: None,
            provisional: None,
        })
    }

    /// The running system, once initialized.
    pub fn system(&self) -> Option<&System> {
        self.sys.as_ref()
    }

    fn port(&self, vr: u32) -> Result<&Port, UnitError> {
        (vr as usize)
            .checked_sub(1)
            .and_then(|k| self.ports.get(k))
            .ok_or_else(|| UnitError::Error(format!("no variable has value reference {vr}")))
    }

    /// Hands the inputs to the system: values held from now on, derivatives for this step.
    fn apply_inputs(&mut self) -> Result<(), UnitError> {
        let Some(sys) = self.sys.as_mut() else { return Ok(()) };
        for (slot, &b) in self.model.coupled.iter().enumerate() {
            let u = self.inputs[slot];
            sys.set_external_load(b, [u[0], u[1], u[2]], [u[3], u[4], u[5]]).map_err(err)?;
            if let Some(d) = self.derivs[slot] {
                sys.set_external_derivative(b, [d[0], d[1], d[2]], [d[3], d[4], d[5]]).map_err(err)?;
            }
        }
        Ok(())
    }

    fn output(sys: &System, port: &Port) -> f64 {
        match *port {
            Port::Pos { body, k } => sys.body_pose(body).0[k],
            Port::Quat { body, k } => sys.body_pose(body).1[k],
            Port::Vel { body, k } => sys.body_velocity(body).0[k],
            Port::Omega { body, k } => sys.body_velocity(body).1[k],
            Port::SpringLength(i) => sys.spring_length(i),
            Port::SpringForce(i) => sys.spring_force(i),
            Port::JointQ(i) => sys.joint_coordinate(i),
            Port::JointEffort(i) => sys.driver_effort(i).unwrap_or(0.0),
            Port::TorsionAngle(i) => {
                let s = &sys.model().torsion_springs[i];
                sys.joint_coordinate(s.joint)
            }
            Port::TorsionTorque(i) => sys.torsion_torque(i),
            Port::BushingForce { i, k } => sys.bushing_load(i).0[k],
            Port::BushingTorque { i, k } => sys.bushing_load(i).1[k],
            Port::CouplerEffort(i) => sys.coupler_efforts(i).1,
            Port::RoadHeight(i) => sys.road_height(i),
            Port::RoadForce(i) => sys.road_force(i),
            Port::RoadDistance(i) => sys.road_distance(i),
            Port::Energy => sys.energy(),
            Port::Drift => sys.constraint_drift(),
            Port::Param(_) | Port::Input { .. } => f64::NAN,
        }
    }
}

impl fmu_core::Unit for MbdUnit {
    fn info() -> UnitInfo {
        UnitInfo {
            model_name: "fmu-mbd multibody dynamics".into(),
            model_identifier: "fmu_mbd".into(),
            description: "Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads".into(),
            can_handle_variable_step: true,
            can_interpolate_inputs: true,
            default_experiment: Some(DefaultExperiment { start_time: Some(0.0), stop_time: None, tolerance: None, step_size: Some(1e-3) }),
        }
    }

    fn load(resources: &Path) -> Result<Self, UnitError> {
        Self::from_model(Model::from_file(resources.join(MODEL_FILE)).map_err(err)?)
    }

    fn variables(&self) -> &VariableTable {
        &self.vars
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), UnitError> {
        match self.port(vr)?.clone() {
            Port::Param(name) => {
                self.model.set_param(&name, value).map_err(err)?;
                self.provisional = None;
                if let Some(sys) = self.sys.as_mut() {
                    sys.set_param(&name, value).map_err(err)?;
                }
                Ok(())
            }
            Port::Input { slot, k } => {
                self.inputs[slot][k] = value;
                Ok(())
            }
            _ => Err(UnitError::Error(format!("variable vr {vr} is an output"))),
        }
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, UnitError> {
        let port = self.port(vr)?.clone();
        match &port {
            Port::Param(name) => self.model.param(name).map_err(err),
            Port::Input { slot, k } => Ok(self.inputs[*slot][*k]),
            _ => {
                if let Some(sys) = &self.sys {
                    return Ok(Self::output(sys, &port));
                }
                if self.provisional.is_none() {
                    self.provisional = Some(System::new_at(self.model.clone(), self.start_time).map_err(err)?);
                }
                Ok(Self::output(self.provisional.as_ref().expect("just built"), &port))
            }
        }
    }

    fn set_real_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), UnitError> {
        let Port::Input { slot, k } = *self.port(vr)? else {
            return Err(UnitError::Error(format!("variable vr {vr} is not an input")));
        };
        // Only first derivatives are used (linear extrapolation); higher orders are ignored.
        if order == 1 {
            self.derivs[slot].get_or_insert([0.0; 6])[k] = value;
        }
        Ok(())
    }

    fn setup(&mut self, start_time: f64, _stop_time: Option<f64>) -> Result<(), UnitError> {
        self.start_time = start_time;
        self.provisional = None;
        Ok(())
    }

    fn initialize(&mut self) -> Result<(), UnitError> {
        let sys = match self.provisional.take() {
            Some(s) if s.time() == self.start_time => s,
            _ => System::new_at(self.model.clone(), self.start_time).map_err(err)?,
        };
        self.sys = Some(sys);
        self.apply_inputs()
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), UnitError> {
        self.apply_inputs()?;
        let sys = self.sys.as_mut().ok_or_else(|| UnitError::Error("fmi2DoStep before initialization".into()))?;
        let r = sys.advance(h);
        self.derivs.iter_mut().for_each(|d| *d = None);
        match r {
            Ok(()) => Ok(()),
            Err(e @ (MbdError::NewtonFailed { .. } | MbdError::Singular { .. })) => {
                Err(UnitError::Discard(e.to_string()))
            }
            Err(e) => Err(err(e)),
        }
    }

    fn save_state(&self) -> Result<Vec<u8>, UnitError> {
        let snap = UnitSnapshot {
            params: self.model.param_names().iter().map(|p| p.value).collect(),
            inputs: self.inputs.clone(),
            derivs: self.derivs.clone(),
            start_time: self.start_time,
            system: self.sys.as_ref().map(|s| s.save_state()).transpose().map_err(err)?,
        };
        postcard::to_allocvec(&snap).map_err(UnitError::error)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), UnitError> {
        let snap: UnitSnapshot =
            postcard::from_bytes(bytes).map_err(|e| UnitError::Error(format!("corrupt state: {e}")))?;
        let names = self.model.param_names();
        if snap.params.len() != names.len()
            || snap.inputs.len() != self.inputs.len()
            || snap.derivs.len() != self.derivs.len()
        {
            return Err(UnitError::Error("the state belongs to another model".into()));
        }
        for (p, v) in names.iter().zip(&snap.params) {
            self.model.set_param(&p.name, *v).map_err(err)?;
        }
        self.inputs = snap.inputs;
        self.derivs = snap.derivs;
        self.start_time = snap.start_time;
        self.provisional = None;
        match snap.system {
            None => self.sys = None,
            Some(bytes) => {
                if self.sys.is_none() {
                    self.sys = Some(System::new_at(self.model.clone(), self.start_time).map_err(err)?);
                }
                self.sys.as_mut().expect("just built").restore_state(&bytes).map_err(err)?;
            }
        }
        Ok(())
    }
}
