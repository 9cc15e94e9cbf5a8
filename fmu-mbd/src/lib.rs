//! Multibody dynamics of the toolkit: rigid bodies in absolute coordinates, joints, drivers and
//! couplers (gears, rack and pinion, chains, non-circular gears) as algebraic constraints,
//! Adams' velocity-form gear, spring-dampers (linear or tabulated), torsion springs, bushings,
//! road contacts with table, harmonic and ISO 8608 profiles (`road`) and loads, initial assembly,
//! rank analysis and a Lie-group generalized-α index-3 integrator with block-sparse Newton
//! matrices; the [`fmu`] module maps it onto the FMI 2.0 co-simulation interface of `fmu-core`.
//!
//! ```no_run
//! use fmu_mbd::{Model, System};
//! let model = Model::from_file("model.toml")?;
//! let mut sys = System::new(model)?;
//! let roller = sys.body_index("roller").unwrap();
//! sys.set_external_load(roller, [0.0, 0.0, 150.0], [0.0; 3])?;
//! sys.advance(1e-2)?;
//! let (pos, quat) = sys.body_pose(roller);
//! # Ok::<(), fmu_mbd::MbdError>(())
//! ```
//!
//! Frames and units follow the toolkit: x forward, y left, z up, SI, quaternions (w, x, y, z),
//! angular velocities in the world frame at the interface.

#![warn(missing_docs)]
// Index loops mirror the component equations of the physics.
#![allow(clippy::needless_range_loop)]
// Units are written in brackets, `[N/m]`, as the project style asks; they are not links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod assembly;
pub mod body;
mod constraint;
pub mod coupler;
pub mod curve;
pub mod dof;
pub mod driver;
mod energy;
pub mod error;
#[rustfmt::skip]
mod fmi2_exports;
pub mod fmu;
pub mod force;
pub mod integrator;
pub mod joint;
mod linalg;
mod math;
pub mod model;
pub mod road;
mod sparse;
pub mod system;

pub use body::{Body, BodyId, Marker, Pose};
pub use constraint::DriveState;
pub use coupler::{Coupler, CouplerLaw, CouplerType};
pub use curve::{Curve, Extrapolation, Interpolation};
pub use dof::DofReport;
pub use driver::{MotionFn, Prescribed, Shape};
pub use error::MbdError;
pub use fmu::MbdUnit;
pub use force::{Bushing, ConstantLoad, ExternalLoad, SpringDamper, TorsionSpring};
pub use integrator::{GenAlpha, State};
pub use joint::{Driver, Joint, JointType};
pub use model::{Model, ParamInfo, SolverSettings};
pub use system::{Energy, System};
