//! Contact detection by shape pair (one file per pair, named `contact_<a>_<b>`) and the contact
//! force models composed of sub-models (one file each): normal laws (Hertz spring + dashpot,
//! EEPA, hysteretic spring), Mindlin tangential spring + dashpot with Coulomb cap, cohesion (JKR,
//! linear V2) and rolling resistance (CDT, EPSD). `laws` holds the per-pair choice;
//! `hertz_mindlin` composes the plain Hertz–Mindlin model, `composed` every other combination,
//! each summing in a documented order.

pub mod cohesion_jkr;
pub mod cohesion_linear;
pub mod composed;
pub mod hertz_mindlin;
pub(crate) mod hertz_mindlin_lanes;
pub mod laws;
pub mod normal_eepa;
pub mod normal_hertz;
pub mod normal_hysteretic;
pub mod rolling_cdt;
pub mod rolling_epsd;
pub mod sphere_box;
pub mod sphere_cylinder;
pub mod sphere_mesh;
pub mod sphere_plane;
pub mod sphere_sphere;
pub mod tangential_mindlin;

pub use composed::{composed_force, ComposedForce, PairModel};
pub use hertz_mindlin::{ContactForce, ContactKinematics, HertzMindlin};
pub use laws::{CohesionLaw, ContactLaws, EepaParams, HystereticParams, NormalLaw, RollingLaw};
pub use sphere_box::contact_sphere_box;
pub use sphere_cylinder::contact_sphere_cylinder;
pub use sphere_plane::contact_sphere_plane;
pub use sphere_sphere::contact_sphere_sphere;

use crate::Vec3;

/// Result of a contact query between a sphere and another shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactGeometry {
    /// Unit contact normal pointing from the sphere's centre towards the other body; the
    /// repulsive normal force on the sphere is along −`normal`.
    pub normal: Vec3,
    /// Normal overlap δ > 0 [m].
    pub overlap: f64,
    /// Contact point in the world frame [m]: for sphere–sphere the middle of the overlap zone,
    /// for sphere–body the closest point on the body's surface.
    pub point: Vec3,
}
