//! The FMI 2.0 co-simulation standard, written once for every unit of the toolkit and for the
//! host: the C types ([`types`]), the variable table ([`variable`]) from which the
//! modelDescription.xml schema ([`md`]) is generated, the instance state machine ([`state`]),
//! the checks of every call ([`instance`]), the panic-safe C ABI ([`abi`]) and the generator
//! of each unit's exported symbols ([`exports`]). It knows no physics.

#![warn(missing_docs)]

pub mod abi;
pub mod exports;
pub mod instance;
pub mod md;
pub mod resource;
pub mod state;
pub mod types;
pub mod unit;
pub mod units;
pub mod variable;

pub use md::{ModelDescription, UnitInfo};
pub use unit::{Unit, UnitError};
pub use variable::{Causality, Initial, Variability, Variable, VariableTable};
