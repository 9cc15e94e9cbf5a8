//! The DEM as an FMI 2.0 co-simulation unit (`fmu_core::Unit`): reads `scenario.toml` from the
//! FMU's `resources/`, exposes the scenario's numeric parameters (`Scenario::param_names`), per
//! tool the pose and velocity inputs and the contact-load outputs, and bed measurements. Within
//! `fmi2DoStep(t, h)` every tool moves rigidly from its input pose with its input velocities held
//! constant, and the force/torque outputs are averaged over the step (impulse / h), the DESIGN.md
//! DEM ↔ MBD contract; `*_inst` outputs give the last sub-step's values.
//!
//! Variable table, in value-reference order: parameters; for each tool `NAME`, inputs
//! `NAME.pos.x|y|z` [m], `NAME.quat.w|x|y|z`, `NAME.vel.x|y|z` [m/s], `NAME.omega.x|y|z`
//! [rad/s]; outputs `NAME.force.x|y|z` [N], `NAME.torque.x|y|z` [N.m] (about the reference
//! point, world frame), `NAME.force_inst.*`, `NAME.torque_inst.*`; then `dem.kinetic_energy`
//! [J], `dem.particle_count`, `dem.max_speed` [m/s], `dem.removed_count`, `bed.surface_z` [m];
//! then the `[measure]` outputs (`measure::recorder::output_names`): `dem.max_speed_peak`,
//! `zone.NAME.mass|count`, `zones.mass_mean|mass_cv`, `tracked.NAME.x|y|z|dx|dy|dz|depth`,
//! `penetrometer.mean_resistance|cvsc`, `TOOL.force_peak|force_mean`. With
//! `measure.results_dir` the CSV files are written when a step reaches the stop time (or when
//! the instance is dropped); with `measure.snapshot_every` (steps) or `measure.snapshot_interval`
//! (s) VTK snapshots and a ParaView `.pvd` collection are written during the run
//! (`measure/snapshots.rs`).
//!
//! At fmi2ExitInitializationMode the world is built from the scenario with the parameters set
//! so far, the bed is settled (limit `bed.settle_time`) with the tools at their scenario poses,
//! stored in cell order if `simulation.cell_order` (`reorder.rs`), and the clock is set to the
//! experiment's start time.

use std::path::{Path, PathBuf};

use fmu_core::md::DefaultExperiment;
use fmu_core::units::{unit_def, UnitName};
use fmu_core::{Unit, UnitError, UnitInfo, Variable, VariableTable};
use serde::{Deserialize, Serialize};

use crate::error::DemError;
use crate::measure::recorder::output_names;
use crate::measure::Recorder;
use crate::scenario::Scenario;
use crate::world::World;

/// File in `resources/` holding the scenario.
pub const SCENARIO_FILE: &str = "scenario.toml";

const INPUT_NAMES: [&str; 13] = [
    "pos.x", "pos.y", "pos.z", "quat.w", "quat.x", "quat.y", "quat.z", "vel.x", "vel.y", "vel.z", "omega.x", "omega.y",
    "omega.z",
];
const OUTPUT_NAMES: [&str; 12] = [
    "force.x",
    "force.y",
    "force.z",
    "torque.x",
    "torque.y",
    "torque.z",
    "force_inst.x",
    "force_inst.y",
    "force_inst.z",
    "torque_inst.x",
    "torque_inst.y",
    "torque_inst.z",
];

#[derive(Clone, Copy, Debug, PartialEq)]
enum Slot {
    Param(usize),
    Input { tool: usize, k: usize },
    Output { tool: usize, k: usize },
    Measure(usize),
    Recorded(usize),
}

/// Measurement outputs: name, unit, description.
const MEASURES: [(&str, Option<UnitName>, &str); 5] = [
    ("dem.kinetic_energy", Some("J"), "Kinetic energy of the particles, translational + rotational"),
    ("dem.particle_count", None, "Number of particles in the domain"),
    ("dem.max_speed", Some("m/s"), "Largest particle speed"),
    ("dem.removed_count", None, "Particles removed for leaving the domain"),
    (
        "bed.surface_z",
        Some("m"),
        "Bed surface height over the container (mean of column tops; the floor height without particles)",
    ),
];

/// Saved state of the unit.
#[derive(Serialize, Deserialize)]
struct DemState {
    scenario_toml: String,
    inputs: Vec<[f64; 13]>,
    world: Option<Vec<u8>>,
    start_time: f64,
    recorder: Option<Recorder>,
}

/// The DEM unit.
pub struct DemUnit {
    resources: PathBuf,
    scenario: Scenario,
    param_names: Vec<String>,
    table: VariableTable,
    slots: Vec<Slot>,
    inputs: Vec<[f64; 13]>,
    world: Option<World>,
    measures: [f64; 5],
    start_time: f64,
    stop_time: Option<f64>,
    recorder: Option<Recorder>,
    recorded: Vec<f64>,
}

fn unit_err(e: DemError) -> UnitError {
    match e {
        DemError::SpeedLimit { .. } | DemError::NonFinite { .. } => UnitError::Discard(e.to_string()),
        other => UnitError::Error(other.to_string()),
    }
}

fn initial_inputs(s: &Scenario) -> Vec<[f64; 13]> {
    s.tools
        .iter()
        .map(|t| {
            let mut v = [0.0; 13];
            v[..3].copy_from_slice(&t.position);
            v[3..7].copy_from_slice(&t.quaternion);
            v
        })
        .collect()
}

impl DemUnit {
    /// Build the unit from a scenario (what [`Unit::load`] does after reading the file).
    pub fn from_scenario(resources: &Path, mut scenario: Scenario) -> Result<Self, UnitError> {
        // Mesh files live in resources/.
        scenario.base_dir.get_or_insert_with(|| resources.to_path_buf());
        let mut vars = Vec::new();
        let mut slots = Vec::new();
        let params = scenario.param_names();
        for (k, p) in params.iter().enumerate() {
            let unit = unit_def(&p.unit).map(|d| d.name);
            // FMI 2.0 bounds are inclusive; an exclusive bound (E > 0, ν < 0.5) is declared as
            // the bound itself and `Scenario::set_param` refuses the bound value, naming it.
            vars.push(
                Variable::parameter(p.name.clone(), p.value, unit, format!("{} [{}]", p.description, p.unit))
                    .range(p.min, p.max),
            );
            slots.push(Slot::Param(k));
        }
        for (ti, t) in scenario.tools.iter().enumerate() {
            let start = initial_inputs(&scenario)[ti];
            for (k, n) in INPUT_NAMES.iter().enumerate() {
                let unit = match k {
                    0..=2 => Some("m"),
                    3..=6 => None,
                    7..=9 => Some("m/s"),
                    _ => Some("rad/s"),
                };
                let what = match k {
                    0..=2 => "Reference-point position, world frame",
                    3..=6 => "Orientation, unit quaternion (w, x, y, z)",
                    7..=9 => "Linear velocity, world frame, held over the step",
                    _ => "Angular velocity, world frame, held over the step",
                };
                vars.push(Variable::input(
                    format!("{}.{n}", t.name),
                    start[k],
                    unit,
                    format!("Tool {}: {what}", t.name),
                ));
                slots.push(Slot::Input { tool: ti, k });
            }
        }
        for (ti, t) in scenario.tools.iter().enumerate() {
            for (k, n) in OUTPUT_NAMES.iter().enumerate() {
                let unit = if (k / 3) % 2 == 0 { Some("N") } else { Some("N.m") };
                let what = match k / 3 {
                    0 => "Contact force on the tool, averaged over the step (impulse / h)",
                    1 => "Contact torque about the reference point, averaged over the step",
                    2 => "Contact force on the tool at the last sub-step",
                    _ => "Contact torque about the reference point at the last sub-step",
                };
                vars.push(Variable::output(format!("{}.{n}", t.name), unit, format!("Tool {}: {what}", t.name)));
                slots.push(Slot::Output { tool: ti, k });
            }
        }
        for (k, (n, unit, d)) in MEASURES.iter().enumerate() {
            vars.push(Variable::output(*n, *unit, *d));
            slots.push(Slot::Measure(k));
        }
        let tool_names: Vec<String> = scenario.tools.iter().map(|t| t.name.clone()).collect();
        let rec_names = output_names(&scenario.measure, &tool_names);
        for (k, (n, unit, d)) in rec_names.iter().enumerate() {
            vars.push(Variable::output(n.clone(), *unit, d.clone()));
            slots.push(Slot::Recorded(k));
        }
        let table = VariableTable::new(vars).map_err(UnitError::error)?;
        Ok(Self {
            resources: resources.to_path_buf(),
            param_names: params.into_iter().map(|p| p.name).collect(),
            inputs: initial_inputs(&scenario),
            scenario,
            table,
            slots,
            world: None,
            measures: [0.0; 5],
            start_time: 0.0,
            stop_time: None,
            recorder: None,
            recorded: vec![0.0; rec_names.len()],
        })
    }

    /// The scenario with the parameters set so far.
    #[must_use]
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The world, once initialized.
    #[must_use]
    pub fn world(&self) -> Option<&World> {
        self.world.as_ref()
    }

    /// The resources directory the unit was loaded from.
    #[must_use]
    pub fn resources(&self) -> &Path {
        &self.resources
    }

    fn slot(&self, vr: u32) -> Result<Slot, UnitError> {
        (vr as usize)
            .checked_sub(1)
            .and_then(|k| self.slots.get(k).copied())
            .ok_or_else(|| UnitError::Error(format!("no variable has value reference {vr}")))
    }

    fn update_measures(&mut self) {
        if let Some(w) = &self.world {
            self.measures = [
                w.kinetic_energy(),
                w.particle_count() as f64,
                w.max_speed(),
                w.removed_count() as f64,
                w.bed_surface_z().unwrap_or_else(|| w.container().map_or(0.0, |c| c.min[2])),
            ];
            if let Some(r) = &self.recorder {
                self.recorded = r.values(w);
            }
        }
    }
}

impl Drop for DemUnit {
    /// Runs without a stop time write their CSV files when the instance goes away.
    fn drop(&mut self) {
        if let (Some(r), Some(w)) = (&mut self.recorder, &self.world) {
            if !r.written() {
                let _ = r.write_csv(w, Path::new("."));
            }
        }
    }
}

impl Unit for DemUnit {
    fn info() -> UnitInfo {
        UnitInfo {
            model_name: "fmu-dem soil DEM".into(),
            model_identifier: "fmu_dem".into(),
            description:
                "Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step".into(),
            can_handle_variable_step: true,
            can_interpolate_inputs: false,
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(1.0),
                tolerance: None,
                step_size: Some(1e-3),
            }),
        }
    }

    fn load(resources: &Path) -> Result<Self, UnitError> {
        let file = resources.join(SCENARIO_FILE);
        let scenario = Scenario::from_file(&file).map_err(UnitError::error)?;
        Self::from_scenario(resources, scenario)
    }

    fn variables(&self) -> &VariableTable {
        &self.table
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), UnitError> {
        match self.slot(vr)? {
            Slot::Param(k) => {
                if self.world.is_some() {
                    return Err(UnitError::Error(format!(
                        "parameter `{}` is fixed after initialization",
                        self.param_names[k]
                    )));
                }
                self.scenario.set_param(&self.param_names[k], value).map_err(UnitError::error)
            }
            Slot::Input { tool, k } => {
                self.inputs[tool][k] = value;
                Ok(())
            }
            Slot::Output { .. } | Slot::Measure(_) | Slot::Recorded(_) => {
                Err(UnitError::Error(format!("value reference {vr} is an output")))
            }
        }
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, UnitError> {
        Ok(match self.slot(vr)? {
            Slot::Param(k) => self.scenario.param(&self.param_names[k]).map_err(UnitError::error)?,
            Slot::Input { tool, k } => self.inputs[tool][k],
            Slot::Output { tool, k } => match &self.world {
                None => 0.0,
                Some(w) => {
                    let l = w.tool_force(tool).map_err(UnitError::error)?;
                    let v = match k / 3 {
                        0 => l.force_avg,
                        1 => l.torque_avg,
                        2 => l.force_inst,
                        _ => l.torque_inst,
                    };
                    v[k % 3]
                }
            },
            Slot::Measure(k) => self.measures[k],
            Slot::Recorded(k) => self.recorded[k],
        })
    }

    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<(), UnitError> {
        self.start_time = start_time;
        self.stop_time = stop_time;
        Ok(())
    }

    fn initialize(&mut self) -> Result<(), UnitError> {
        let mut w = World::new(&self.scenario).map_err(unit_err)?;
        match self.scenario.bed.packing_friction {
            Some(f) => w.settle_dense(self.scenario.bed.settle_time, f),
            None => w.settle(self.scenario.bed.settle_time),
        }
        .map_err(unit_err)?;
        // The settled bed in cell order if asked (`reorder.rs`), before straw bonds name
        // particles and the measurements pick theirs.
        if self.scenario.simulation.cell_order {
            w.store_in_cell_order();
        }
        w.lay_scenario_straw(&self.scenario).map_err(unit_err)?;
        w.begin_run(self.start_time).map_err(unit_err)?;
        let mut rec = Recorder::new(&self.scenario.measure, &w).map_err(unit_err)?;
        rec.start_snapshots(&w, Path::new(".")).map_err(unit_err)?;
        self.recorder = Some(rec);
        self.world = Some(w);
        self.update_measures();
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), UnitError> {
        let w = self.world.as_mut().ok_or_else(|| UnitError::Error("do_step before initialization".into()))?;
        for (k, i) in self.inputs.iter().enumerate() {
            w.set_tool_motion(
                k,
                [i[0], i[1], i[2]],
                [i[3], i[4], i[5], i[6]],
                [i[7], i[8], i[9]],
                [i[10], i[11], i[12]],
            )
            .map_err(unit_err)?;
        }
        w.advance(h).map_err(unit_err)?;
        if let Some(r) = &mut self.recorder {
            r.sample(w).map_err(unit_err)?;
            // CSV files at the stop time (else when the instance is dropped).
            if self.stop_time.is_some_and(|s| w.time() >= s - 1e-9 * s.abs().max(1.0)) {
                r.write_csv(w, Path::new(".")).map_err(unit_err)?;
            }
        }
        self.update_measures();
        Ok(())
    }

    fn save_state(&self) -> Result<Vec<u8>, UnitError> {
        let s = DemState {
            scenario_toml: self.scenario.to_toml_string().map_err(UnitError::error)?,
            inputs: self.inputs.clone(),
            world: self.world.as_ref().map(World::save_state).transpose().map_err(UnitError::error)?,
            start_time: self.start_time,
            recorder: self.recorder.clone(),
        };
        postcard::to_stdvec(&s).map_err(UnitError::error)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), UnitError> {
        let s: DemState =
            postcard::from_bytes(bytes).map_err(|e| UnitError::Error(format!("DEM state is corrupt: {e}")))?;
        let scenario = Scenario::from_toml_str(&s.scenario_toml).map_err(UnitError::error)?;
        if s.inputs.len() != scenario.tools.len() || scenario.tools.len() != self.scenario.tools.len() {
            return Err(UnitError::Error("DEM state has a different tool list than this instance".into()));
        }
        self.world = s.world.as_deref().map(World::restore_state).transpose().map_err(UnitError::error)?;
        self.scenario = scenario;
        self.inputs = s.inputs;
        self.start_time = s.start_time;
        self.recorder = s.recorder;
        self.update_measures();
        Ok(())
    }
}
