//! Integration tests of the DEM crate, one binary: contact laws against analytic Hertz values
//! (Chung & Ooi 2011 tests 1 and 2), restitution, sliding friction, rolling friction, bed
//! settling and wall loads, tool loads, determinism and save/restore, scenario validation;
//! the per-pair contact laws (JKR, linear cohesion, hysteretic spring, EEPA, EPSD) and the
//! moisture table; the straw of rigid elements.

mod bed_and_tools;
mod bonds;
mod bulk;
mod chung_ooi;
mod chung_ooi_oblique;
mod clumps;
mod common;
mod contact_laws;
mod determinism;
mod factories;
mod fmu_unit;
mod friction;
mod measurements;
mod mesh_tools;
mod penetrometer_cone;
mod restitution;
mod scenario_errors;
mod scenario_laws;
mod shape_materials;
mod straw;
mod unit_options;
