//! The model: bodies, markers, joints, drivers, force elements, gravity, the coupled bodies and
//! the solver settings, read from a TOML file (serde, unknown fields refused) and validated, with
//! every mistake reported as an error naming the entry and the field. Also the list of numeric
//! parameters a user may sweep, with units and ranges, and their overrides.
//!
//! ```toml
//! gravity = [0.0, 0.0, -9.81]        # [m/s2], default as shown
//! coupled = ["roller"]               # bodies whose pose is output and load is input
//! [solver]                           # all optional
//! dt_max = 1e-3                      # largest internal step [s]
//! rho_inf = 0.8                      # spectral radius at infinity of generalized-α, [0, 1]
//! energy_consistent = false          # scale v after each step to close the energy balance
//!                                    # (monotone decay of damped models; no drivers; see `energy`)
//! [[body]]
//! name = "arm"
//! mass = 2.0                         # [kg]
//! inertia = [0.1, 0.2, 0.2]          # Ixx, Iyy, Izz about the centre of mass, body axes [kg m2]
//! products = [0.0, 0.0, 0.0]         # optional tensor entries Ixy, Ixz, Iyz [kg m2]
//! position = [0.5, 0.0, 0.0]         # centre of mass, world [m]
//! quat = [1.0, 0.0, 0.0, 0.0]        # optional orientation (w, x, y, z)
//! velocity = [0.0, 0.0, 0.0]         # optional, world [m/s]
//! omega = [0.0, 0.0, 0.0]            # optional, world [rad/s]
//! [[body.marker]]
//! name = "pivot"
//! position = [-0.5, 0.0, 0.0]        # body coordinates from the centre of mass [m]
//! z_axis = [0.0, 1.0, 0.0]           # optional: quat = [...] or z_axis (+ x_axis) in body axes
//! [[marker]]                         # markers may also be given apart, with `body`
//! name = "pin"
//! body = "ground"                    # ground markers are in world coordinates
//! z_axis = [0.0, 1.0, 0.0]
//! [[joint]]
//! name = "hinge"
//! type = "revolute"                  # revolute, prismatic, fixed, spherical, cylindrical,
//!                                    # universal, planar, inplane, inline (see `joint`)
//! i = "ground.pin"                   # "body.marker", or "body" for the body's own frame
//! j = "arm.pivot"
//! driver = { speed = 1.0, ramp = [0.0, 0.5] }   # optional: constant speed [m/s or rad/s]
//!                                    # reached by STEP5 over `ramp` [s]; initial = … [m or rad]
//! # other drivers (revolute and prismatic), `of` = "position" [m, rad] or "velocity" [m/s, rad/s]:
//! # driver = { type = "constant", of = "velocity", value = 1.25 }
//! # driver = { type = "ramp", of = "velocity", t = [0.6, 0.7], value = [0.0, 1.25] }  # linear, held outside
//! # driver = { type = "step", of = "position", t = [0.0, 1.0], value = [0.0, 0.5] }   # Adams STEP (cubic)
//! # driver = { type = "step5", of = "position", t = [0.0, 1.0], value = [0.0, 0.5] }  # Adams STEP5
//! # driver = { type = "table", of = "velocity", points = [[0.0, 0.0], [0.6, 0.0], [0.7, 1.25]],
//! #            interpolation = "linear", extrapolation = "hold" }   # or "cubic"; or "linear"
//! # driver = { type = "road", of = "position", speed = 5.0, offset = 0.0,
//! #            profile = { type = "harmonic", amplitude = 0.01, wavelength = 0.6 } }  # h(offset + speed t)
//! #            (a shaker-rig base motion on a prismatic; profiles as for [[road]])
//! # velocity drivers take `initial` too; their FMU parameter is NAME.scale (multiplier, 1)
//! [[spring_damper]]
//! name = "spring"
//! i = "ground.pin"
//! j = "arm"
//! stiffness = 100.0                  # [N/m]
//! damping = 1.0                      # [N s/m], default 0
//! free_length = 0.4                  # [m], default: the distance at the given initial poses
//! preload = 0.0                      # [N], positive = tension, default 0
//! # instead of stiffness: force_table = [[-0.01, -120.0], [0.0, 0.0], [0.02, 400.0]]
//! #   (deflection L − L0 [m], elastic force [N] tension positive), interpolation = "linear" | "cubic";
//! #   continued along the end tangents beyond the table
//! [[torsion_spring]]
//! name = "return"
//! joint = "hinge"                    # a revolute: torque about z_i on the body of marker j
//! stiffness = 5.0                    # [N m/rad]
//! damping = 0.0                      # [N m s/rad], default 0
//! free_angle = 0.0                   # [rad], default: the joint angle at the given poses
//! preload = 0.0                      # [N m] at the free angle, default 0
//! [[bushing]]
//! name = "mount"
//! i = "ground.pin"
//! j = "arm.pivot"
//! stiffness = [1e5, 1e5, 1e5]        # [N/m] along the marker-i axes
//! damping = [10.0, 10.0, 10.0]       # [N s/m], default 0
//! torsional_stiffness = [1e3, 1e3, 1e3]   # [N m/rad]
//! torsional_damping = [1.0, 1.0, 1.0]     # [N m s/rad], default 0
//! preload = [0.0, 0.0, 0.0]          # force on j [N], marker-i axes, default 0
//! torque_preload = [0.0, 0.0, 0.0]   # [N m], default 0
//! [[coupler]]
//! name = "mesh"
//! type = "gear"                      # gear, chain, rack_pinion, ratio, noncircular
//! input = "hinge"                    # joint names (revolute; the rack of rack_pinion: prismatic)
//! output = "wheel"
//! pitch_diameters = [0.18, 0.22]     # gear: ratio −D_in/D_out ("external", default) or +
//! mesh = "external"                  #   ("internal"); chain: sprocket_diameters (ratio +D_in/D_out);
//! # rack_pinion: pitch_radius [m] (s = r θ); all but noncircular: ratio = … (d output / d
//! #   input) instead of the geometry (type "ratio": any two revolute or prismatic joints)
//! # noncircular: table = [[θ_in, θ_out], …] over one input period [rad] (θ_out advancing by its
//! #   turn), phase = table abscissa of the input at the start (default: the first); the output
//! #   angle is a periodic cubic spline law of the input (see `coupler`)
//! efficiency = 1.0                   # (0, 1], applied on the driven side
//! # offsets: the joint coordinates at the given initial poses (override: offset_in, offset_out)
//! # velocity form (Adams GEAR), gear and rack_pinion only: form = "velocity" and
//! #   cv = "ground.pitch": the common-velocity marker on the carrier (the body of marker i of
//! #   both joints) at the pitch point, z along the common velocity; the ratio follows from its
//! #   position (no ratio, pitch_diameters, mesh, pitch_radius, offsets); see `coupler`
//! [[road]]                           # ground excitation: vertical contact under a wheel
//! name = "terrain"
//! at = "arm.pivot"                   # the wheel marker (centre or contact point), moving body
//! stiffness = 2e5                    # [N/m] vertical contact (tyre, soil) stiffness
//! damping = 500.0                    # [N s/m], default 0
//! free_height = 0.3                  # [m] height of `at` above the road at zero force (e.g. the
//!                                    #   wheel radius); default: touching at the given poses
//! lift_off = true                    # default: no tension, F = max(0, k δ + c δ̇)
//! travel = "arm"                     # distance s = offset + displacement of this marker along
//!                                    #   `direction`; or speed = 1.5 [m/s]: s = offset + speed t
//! direction = [1.0, 0.0, 0.0]        # horizontal unit travel direction, default x
//! offset = 0.0                       # [m] distance at the start
//! profile = { type = "iso8608", class = "C", seed = 1, band = [0.011, 2.83], length = 1000.0 }
//! # profile = { type = "table", points = [[0.0, 0.0], [0.5, 0.01], [1.0, 0.0]] }  # [m] → [m], cubic
//! # profile = { type = "harmonic", amplitude = 0.01, wavelength = 2.0, phase = 0.0 }  # [m], [m], [rad]
//! # (band [cycles/m] and length [m], the period, are optional; see `road`)
//! # FMU parameters NAME.scale (profile height multiplier, 1), NAME.grain (particle diameter of
//! #   the surface [m], 0: a continuum; see `force::grain_height`) and NAME.wheel_radius [m]
//! #   (default free_height) are set after reading, not in the file
//! [[force]]
//! name = "push"
//! at = "arm"                         # marker where the force acts (on a moving body)
//! force = [0.0, 0.0, 10.0]           # world [N]
//! torque = [0.0, 0.0, 0.0]           # world [N m]
//! ```

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::Deserialize;

use crate::body::{validate_inertia, Body, BodyId, Frame, Marker, Pose, GROUND};
use crate::coupler::{Coupler, CouplerLaw, CouplerType};
use crate::curve::{Curve, Extrapolation, Interpolation};
use crate::driver::{MotionFn, Prescribed, Shape};
use crate::error::MbdError;
use crate::force::{Bushing, ConstantLoad, Element, RoadContact, SpringDamper, TorsionSpring, Travel};
use crate::joint::{Driver, Joint, JointType};
use crate::road::{iso8608_class, IsoSpec, Profile, ProfileKind};

/// Settings of the integrator and of the initial assembly.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverSettings {
    /// Largest internal step [s]; a communication step h is cut into ceil(h/dt_max) equal steps.
    pub dt_max: f64,
    /// Spectral radius at infinite frequency of generalized-α, in [0, 1]; 1 is undamped.
    pub rho_inf: f64,
    /// Newton tolerance on the position correction [m or rad].
    pub newton_tol: f64,
    /// Newton tolerance on the dynamic residual, relative to its largest force term [-].
    pub newton_rtol: f64,
    /// Largest number of Newton iterations in a step.
    pub max_iterations: usize,
    /// Tolerance of the initial assembly on |Φ| [m or rad].
    pub assembly_tol: f64,
    /// Close the discrete energy balance after each step by scaling the velocities (see
    /// `energy`); needs a model without drivers.
    pub energy_consistent: bool,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            dt_max: 1e-3,
            rho_inf: 0.8,
            newton_tol: 1e-10,
            newton_rtol: 1e-10,
            max_iterations: 25,
            assembly_tol: 1e-11,
            energy_consistent: false,
        }
    }
}

/// A numeric parameter a user may sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamInfo {
    /// Structured name, e.g. `spring.stiffness`.
    pub name: String,
    /// SI unit (names as in `fmu_core::units`), `None` for dimensionless.
    pub unit: Option<&'static str>,
    /// One-line description.
    pub description: String,
    /// Current value.
    pub value: f64,
    /// Smallest allowed value (may be −∞).
    pub min: f64,
    /// Largest allowed value (may be +∞).
    pub max: f64,
}

/// A validated multibody model.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Gravitational acceleration, world [m/s2].
    pub gravity: Vector3<f64>,
    /// The moving bodies.
    pub bodies: Vec<Body>,
    /// All markers: first the frame of ground, then each body's own frame, then named markers.
    pub markers: Vec<Marker>,
    /// Joints.
    pub joints: Vec<Joint>,
    /// Spring-dampers.
    pub springs: Vec<SpringDamper>,
    /// Constant loads.
    pub loads: Vec<ConstantLoad>,
    /// Torsional spring-dampers.
    pub torsion_springs: Vec<TorsionSpring>,
    /// Bushings.
    pub bushings: Vec<Bushing>,
    /// Couplers between joint coordinates.
    pub couplers: Vec<Coupler>,
    /// Road contacts (ground excitation under wheels).
    pub roads: Vec<RoadContact>,
    /// The force elements in summation order (derived).
    pub(crate) elements: Vec<Element>,
    /// Indices of the coupled bodies, in the order of `coupled`.
    pub coupled: Vec<usize>,
    /// Solver settings.
    pub solver: SolverSettings,
}

// ---------------------------------------------------------------------------------------------
// Raw TOML schema.

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTop {
    gravity: Option<[f64; 3]>,
    #[serde(default)]
    coupled: Vec<String>,
    solver: Option<toml::Table>,
    #[serde(default)]
    body: Vec<toml::Table>,
    #[serde(default)]
    marker: Vec<toml::Table>,
    #[serde(default)]
    joint: Vec<toml::Table>,
    #[serde(default)]
    spring_damper: Vec<toml::Table>,
    #[serde(default)]
    force: Vec<toml::Table>,
    #[serde(default)]
    torsion_spring: Vec<toml::Table>,
    #[serde(default)]
    bushing: Vec<toml::Table>,
    #[serde(default)]
    coupler: Vec<toml::Table>,
    #[serde(default)]
    road: Vec<toml::Table>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSolver {
    dt_max: Option<f64>,
    rho_inf: Option<f64>,
    newton_tol: Option<f64>,
    newton_rtol: Option<f64>,
    max_iterations: Option<usize>,
    assembly_tol: Option<f64>,
    energy_consistent: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBody {
    name: String,
    mass: f64,
    inertia: [f64; 3],
    products: Option<[f64; 3]>,
    #[serde(default)]
    position: [f64; 3],
    quat: Option<[f64; 4]>,
    velocity: Option<[f64; 3]>,
    omega: Option<[f64; 3]>,
    #[serde(default)]
    marker: Vec<toml::Table>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMarker {
    name: String,
    body: Option<String>,
    #[serde(default)]
    position: [f64; 3],
    quat: Option<[f64; 4]>,
    z_axis: Option<[f64; 3]>,
    x_axis: Option<[f64; 3]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDriver {
    speed: f64,
    ramp: Option<[f64; 2]>,
    initial: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMotionDriver {
    #[serde(rename = "type")]
    kind: String,
    of: String,
    value: Option<toml::Value>,
    t: Option<[f64; 2]>,
    points: Option<Vec<[f64; 2]>>,
    interpolation: Option<String>,
    extrapolation: Option<String>,
    initial: Option<f64>,
    speed: Option<f64>,
    offset: Option<f64>,
    profile: Option<toml::Table>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTorsion {
    name: String,
    joint: String,
    stiffness: f64,
    #[serde(default)]
    damping: f64,
    free_angle: Option<f64>,
    #[serde(default)]
    preload: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBushing {
    name: String,
    i: String,
    j: String,
    #[serde(default)]
    stiffness: [f64; 3],
    #[serde(default)]
    damping: [f64; 3],
    #[serde(default)]
    torsional_stiffness: [f64; 3],
    #[serde(default)]
    torsional_damping: [f64; 3],
    #[serde(default)]
    preload: [f64; 3],
    #[serde(default)]
    torque_preload: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCoupler {
    name: String,
    #[serde(rename = "type")]
    kind: String,
    input: String,
    output: String,
    ratio: Option<f64>,
    pitch_diameters: Option<[f64; 2]>,
    mesh: Option<String>,
    sprocket_diameters: Option<[f64; 2]>,
    pitch_radius: Option<f64>,
    table: Option<Vec<[f64; 2]>>,
    phase: Option<f64>,
    efficiency: Option<f64>,
    offset_in: Option<f64>,
    offset_out: Option<f64>,
    form: Option<String>,
    cv: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRoad {
    name: String,
    at: String,
    stiffness: f64,
    #[serde(default)]
    damping: f64,
    free_height: Option<f64>,
    lift_off: Option<bool>,
    travel: Option<String>,
    speed: Option<f64>,
    direction: Option<[f64; 3]>,
    #[serde(default)]
    offset: f64,
    profile: toml::Table,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawProfile {
    #[serde(rename = "type")]
    kind: String,
    points: Option<Vec<[f64; 2]>>,
    amplitude: Option<f64>,
    wavelength: Option<f64>,
    phase: Option<f64>,
    class: Option<String>,
    seed: Option<u64>,
    band: Option<[f64; 2]>,
    length: Option<f64>,
}

/// Default band of ISO 8608 profiles [cycles/m] (the standard's range of spatial frequencies).
pub(crate) const ISO_BAND: [f64; 2] = [0.011, 2.83];
/// Default length (period) of ISO 8608 profiles [m].
pub(crate) const ISO_LENGTH: f64 = 1000.0;

fn parse_profile(entry: &str, t: &toml::Table) -> Result<Profile, MbdError> {
    let entry = format!("{entry} profile");
    let rp: RawProfile = parse_entry(&entry, t)?;
    let only = |field: &str, given: bool, kind: &str| -> Result<(), MbdError> {
        if given {
            Err(MbdError::entry(&entry, field, format!("does not apply to a {kind} profile")))
        } else {
            Ok(())
        }
    };
    let bad = |field: &str, e: String| MbdError::entry(&entry, field, e);
    let table_keys = rp.points.is_some();
    let harmonic_keys = rp.amplitude.is_some() || rp.wavelength.is_some() || rp.phase.is_some();
    let iso_keys = rp.class.is_some() || rp.seed.is_some() || rp.band.is_some() || rp.length.is_some();
    match rp.kind.as_str() {
        "table" => {
            only("amplitude", harmonic_keys, "table")?;
            only("class", iso_keys, "table")?;
            let pts = rp.points.ok_or_else(|| bad("points", "missing: [[distance, height], …] [m]".into()))?;
            Profile::table(&pts).map_err(|e| bad("points", e))
        }
        "harmonic" => {
            only("points", table_keys, "harmonic")?;
            only("class", iso_keys, "harmonic")?;
            let a = rp.amplitude.ok_or_else(|| bad("amplitude", "missing [m]".into()))?;
            let l = rp.wavelength.ok_or_else(|| bad("wavelength", "missing [m]".into()))?;
            Profile::harmonic(a, l, rp.phase.unwrap_or(0.0)).map_err(|e| bad("wavelength", e))
        }
        "iso8608" => {
            only("points", table_keys, "iso8608")?;
            only("amplitude", harmonic_keys, "iso8608")?;
            let c = rp.class.ok_or_else(|| bad("class", "missing: one of A … H".into()))?;
            let class =
                iso8608_class(&c).ok_or_else(|| bad("class", format!("'{c}' is not an ISO 8608 class A … H")))?;
            let band = rp.band.unwrap_or(ISO_BAND);
            let spec = IsoSpec {
                class,
                seed: rp.seed.unwrap_or(0),
                band: (band[0], band[1]),
                length: rp.length.unwrap_or(ISO_LENGTH),
            };
            let field = if rp.length.is_some() { "length" } else { "band" };
            Profile::iso8608(spec).map_err(|e| bad(field, e))
        }
        o => Err(bad("type", format!("unknown profile type '{o}'; expected table, harmonic or iso8608"))),
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawJoint {
    name: String,
    #[serde(rename = "type")]
    kind: String,
    i: String,
    j: String,
    driver: Option<toml::Table>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpring {
    name: String,
    i: String,
    j: String,
    stiffness: Option<f64>,
    force_table: Option<Vec<[f64; 2]>>,
    interpolation: Option<String>,
    #[serde(default)]
    damping: f64,
    free_length: Option<f64>,
    #[serde(default)]
    preload: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawForce {
    name: String,
    at: String,
    #[serde(default)]
    force: [f64; 3],
    #[serde(default)]
    torque: [f64; 3],
}

fn label(kind: &str, t: &toml::Table, k: usize) -> String {
    match t.get("name").and_then(|v| v.as_str()) {
        Some(n) => format!("{kind} '{n}'"),
        None => format!("{kind} #{}", k + 1),
    }
}

/// Deserializes one entry. The table is written back to TOML text and read from it, so that a
/// type error carries a position, from which the offending key is named.
fn parse_entry<T: for<'de> Deserialize<'de>>(entry: &str, t: &toml::Table) -> Result<T, MbdError> {
    let text = toml::to_string(t).map_err(|e| MbdError::Schema { entry: entry.to_owned(), problem: e.to_string() })?;
    toml::from_str(&text).map_err(|e: toml::de::Error| {
        let key = e.span().and_then(|sp| {
            let start = text[..sp.start.min(text.len())].rfind('\n').map_or(0, |k| k + 1);
            let line = text[start..].lines().next()?;
            let (key, _) = line.split_once('=')?;
            (start + key.len() <= sp.start).then(|| key.trim().trim_matches('"').to_owned())
        });
        match key {
            Some(field) => MbdError::Entry { entry: entry.to_owned(), field, problem: e.message().to_owned() },
            None => MbdError::Schema { entry: entry.to_owned(), problem: e.message().to_owned() },
        }
    })
}

fn check_name(entry: &str, name: &str) -> Result<(), MbdError> {
    let ok = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ok {
        return Err(MbdError::entry(
            entry,
            "name",
            format!("'{name}' must start with a letter or '_' and hold only letters, digits and '_'"),
        ));
    }
    if name == GROUND || name == "mbd" {
        return Err(MbdError::entry(entry, "name", format!("'{name}' is reserved")));
    }
    Ok(())
}

fn finite_vec(entry: &str, field: &str, a: [f64; 3]) -> Result<Vector3<f64>, MbdError> {
    if a.iter().all(|x| x.is_finite()) {
        Ok(Vector3::from(a))
    } else {
        Err(MbdError::entry(entry, field, format!("{a:?} has a non-finite component")))
    }
}

fn finite(entry: &str, field: &str, x: f64) -> Result<f64, MbdError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(MbdError::entry(entry, field, format!("{x} is not finite")))
    }
}

fn nonneg(entry: &str, field: &str, x: f64) -> Result<f64, MbdError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(MbdError::entry(entry, field, format!("{x} must be finite and ≥ 0")))
    }
}

/// Relative tolerance on the norm of given unit vectors and quaternions.
const UNIT_TOL: f64 = 1e-4;

fn unit_quat(entry: &str, field: &str, q: [f64; 4]) -> Result<UnitQuaternion<f64>, MbdError> {
    let v = Quaternion::new(q[0], q[1], q[2], q[3]);
    if !q.iter().all(|x| x.is_finite()) || (v.norm() - 1.0).abs() > UNIT_TOL {
        return Err(MbdError::entry(
            entry,
            field,
            format!("{q:?} is not a unit quaternion (w, x, y, z) (norm {:.6})", v.norm()),
        ));
    }
    Ok(UnitQuaternion::new_normalize(v))
}

fn unit_axis(entry: &str, field: &str, a: [f64; 3]) -> Result<Vector3<f64>, MbdError> {
    let v = finite_vec(entry, field, a)?;
    if (v.norm() - 1.0).abs() > UNIT_TOL {
        return Err(MbdError::entry(entry, field, format!("{a:?} is not a unit vector (norm {:.6})", v.norm())));
    }
    Ok(v.normalize())
}

/// Marker axes from a quaternion, or a z axis and optional x axis.
fn marker_axes(entry: &str, m: &RawMarker) -> Result<Matrix3<f64>, MbdError> {
    match (m.quat, m.z_axis, m.x_axis) {
        (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
            Err(MbdError::entry(entry, "quat", "give either quat or z_axis/x_axis, not both"))
        }
        (Some(q), None, None) => Ok(unit_quat(entry, "quat", q)?.to_rotation_matrix().into_inner()),
        (None, None, Some(_)) => Err(MbdError::entry(entry, "x_axis", "needs z_axis too")),
        (None, None, None) => Ok(Matrix3::identity()),
        (None, Some(z), x) => {
            let z = unit_axis(entry, "z_axis", z)?;
            let x = match x {
                Some(x) => {
                    let x = unit_axis(entry, "x_axis", x)?;
                    if x.dot(&z).abs() > UNIT_TOL {
                        return Err(MbdError::entry(
                            entry,
                            "x_axis",
                            format!("is not perpendicular to z_axis (x·z = {:.3e})", x.dot(&z)),
                        ));
                    }
                    (x - z * x.dot(&z)).normalize()
                }
                None => {
                    // The world axis least aligned with z, made perpendicular.
                    let k = (0..3).min_by(|&a, &b| z[a].abs().total_cmp(&z[b].abs())).unwrap_or(0);
                    let e = Vector3::ith(k, 1.0);
                    (e - z * e.dot(&z)).normalize()
                }
            };
            let y = z.cross(&x);
            Ok(Matrix3::from_columns(&[x, y, z]))
        }
    }
}

fn interpolation(entry: &str, field: &str, s: Option<&str>) -> Result<Interpolation, MbdError> {
    match s.unwrap_or("linear") {
        "linear" => Ok(Interpolation::Linear),
        "cubic" => Ok(Interpolation::Cubic),
        o => Err(MbdError::entry(entry, field, format!("unknown interpolation '{o}'; expected linear or cubic"))),
    }
}

fn extrapolation(entry: &str, field: &str, s: Option<&str>) -> Result<Extrapolation, MbdError> {
    match s.unwrap_or("hold") {
        "hold" => Ok(Extrapolation::Hold),
        "linear" => Ok(Extrapolation::Linear),
        o => Err(MbdError::entry(entry, field, format!("unknown extrapolation '{o}'; expected hold or linear"))),
    }
}

/// A driver written with `type` (see the header of this file).
fn parse_motion_driver(de: &str, t: &toml::Table) -> Result<Driver, MbdError> {
    let rd: RawMotionDriver = parse_entry(de, t)?;
    let of = match rd.of.as_str() {
        "position" => Prescribed::Position,
        "velocity" => Prescribed::Velocity,
        o => return Err(MbdError::entry(de, "of", format!("'{o}': expected position or velocity"))),
    };
    let refuse = |field: &str, given: bool| -> Result<(), MbdError> {
        if given {
            Err(MbdError::entry(de, field, format!("does not apply to a '{}' driver", rd.kind)))
        } else {
            Ok(())
        }
    };
    let pair = |v: &toml::Value| -> Option<(f64, f64)> {
        let a = v.as_array()?;
        let num = |x: &toml::Value| x.as_float().or_else(|| x.as_integer().map(|i| i as f64));
        (a.len() == 2).then_some((num(&a[0])?, num(&a[1])?))
    };
    let motion = match rd.kind.as_str() {
        "constant" => {
            refuse("t", rd.t.is_some())?;
            refuse("points", rd.points.is_some())?;
            let v = rd.value.as_ref().and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)));
            MotionFn::Constant(finite(
                de,
                "value",
                v.ok_or_else(|| MbdError::entry(de, "value", "missing or not a number"))?,
            )?)
        }
        k @ ("ramp" | "step" | "step5") => {
            refuse("points", rd.points.is_some())?;
            let shape = match k {
                "ramp" => Shape::Linear,
                "step" => Shape::Step,
                _ => Shape::Step5,
            };
            let [t0, t1] = rd.t.ok_or_else(|| MbdError::entry(de, "t", "missing: [start, end] [s]"))?;
            if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
                return Err(MbdError::entry(de, "t", format!("[{t0}, {t1}] must be finite with end > start [s]")));
            }
            let (h0, h1) = rd
                .value
                .as_ref()
                .and_then(pair)
                .ok_or_else(|| MbdError::entry(de, "value", "missing or not [before, after]"))?;
            MotionFn::Transition { shape, t: (t0, t1), h: (finite(de, "value", h0)?, finite(de, "value", h1)?) }
        }
        "table" => {
            refuse("t", rd.t.is_some())?;
            refuse("value", rd.value.is_some())?;
            let pts = rd.points.ok_or_else(|| MbdError::entry(de, "points", "missing: [[t, value], …]"))?;
            let (x, y) = pts.iter().map(|p| (p[0], p[1])).unzip();
            let c = Curve::new(
                x,
                y,
                interpolation(de, "interpolation", rd.interpolation.as_deref())?,
                extrapolation(de, "extrapolation", rd.extrapolation.as_deref())?,
            )
            .map_err(|e| MbdError::entry(de, "points", e))?;
            MotionFn::Table(c)
        }
        "road" => {
            refuse("t", rd.t.is_some())?;
            refuse("value", rd.value.is_some())?;
            refuse("points", rd.points.is_some())?;
            if of != Prescribed::Position {
                return Err(MbdError::entry(de, "of", "a road driver prescribes the position"));
            }
            let speed = finite(de, "speed", rd.speed.ok_or_else(|| MbdError::entry(de, "speed", "missing [m/s]"))?)?;
            let offset = finite(de, "offset", rd.offset.unwrap_or(0.0))?;
            let profile =
                parse_profile(de, rd.profile.as_ref().ok_or_else(|| MbdError::entry(de, "profile", "missing"))?)?;
            MotionFn::Road { profile, speed, offset }
        }
        o => {
            return Err(MbdError::entry(
                de,
                "type",
                format!("unknown driver type '{o}'; expected constant, ramp, step, step5, table or road"),
            ))
        }
    };
    if rd.kind != "road" {
        refuse("speed", rd.speed.is_some())?;
        refuse("offset", rd.offset.is_some())?;
        refuse("profile", rd.profile.is_some())?;
    }
    if rd.kind != "table" {
        refuse("interpolation", rd.interpolation.is_some())?;
        refuse("extrapolation", rd.extrapolation.is_some())?;
    }
    if of == Prescribed::Position && rd.initial.is_some() {
        return Err(MbdError::entry(de, "initial", "a position driver prescribes the coordinate itself"));
    }
    Ok(Driver {
        motion,
        of,
        scale: 1.0,
        initial: rd.initial.map(|v| finite(de, "initial", v)).transpose()?,
        legacy: false,
    })
}

/// The parameters of road contact `r`, handed to `p` (name, unit, description, value, min, max).
fn road_params(r: &RoadContact, p: &mut dyn FnMut(String, Option<&'static str>, String, f64, f64, f64)) {
    let (n, inf) = (&r.name, f64::INFINITY);
    p(format!("{n}.stiffness"), Some("N/m"), format!("vertical contact stiffness of road {n}"), r.stiffness, 0.0, inf);
    p(format!("{n}.damping"), Some("N.s/m"), format!("vertical contact damping of road {n}"), r.damping, 0.0, inf);
    p(
        format!("{n}.free_height"),
        Some("m"),
        format!("height of the wheel marker above road {n} at zero contact force"),
        r.free_height,
        -inf,
        inf,
    );
    p(format!("{n}.offset"), Some("m"), format!("travel distance on road {n} at the start"), r.offset, -inf, inf);
    p(
        format!("{n}.scale"),
        None,
        format!("multiplier of the profile heights of road {n} (1: as given, 0: flat)"),
        r.scale,
        -inf,
        inf,
    );
    p(
        format!("{n}.grain"),
        Some("m"),
        format!("diameter of the particles of road {n}'s surface (0: a continuum)"),
        r.grain,
        0.0,
        inf,
    );
    p(
        format!("{n}.wheel_radius"),
        Some("m"),
        format!("radius of the wheel rolling over the particles of road {n}"),
        r.wheel_radius,
        0.0,
        inf,
    );
    if let Travel::Speed(v) = r.travel {
        p(
            format!("{n}.speed"),
            Some("m/s"),
            format!("travel speed over road {n} (distance = offset + speed t)"),
            v,
            -inf,
            inf,
        );
    }
    match &r.profile.kind {
        ProfileKind::Table(_) => {}
        ProfileKind::Harmonic { amplitude, wavelength, .. } => {
            p(
                format!("{n}.amplitude"),
                Some("m"),
                format!("amplitude of the harmonic road {n}"),
                *amplitude,
                -inf,
                inf,
            );
            p(
                format!("{n}.wavelength"),
                Some("m"),
                format!("wavelength of the harmonic road {n}"),
                *wavelength,
                0.0,
                inf,
            );
        }
        ProfileKind::Iso { spec, .. } => {
            p(
                format!("{n}.class"),
                None,
                format!("ISO 8608 class of road {n}: 1 = A (G_d(n0) = 16e-6 m3) ... 8 = H, x4 per class"),
                (spec.class + 1) as f64,
                1.0,
                8.0,
            );
            p(
                format!("{n}.seed"),
                None,
                format!("seed of the random phases of road {n} (whole number)"),
                spec.seed as f64,
                0.0,
                9007199254740992.0,
            );
        }
    }
}

/// Sets parameter `field` of road contact `r` (regenerating an ISO 8608 profile).
fn set_road_param(r: &mut RoadContact, field: &str, value: f64) -> Result<(), String> {
    match (field, &mut r.profile.kind, &mut r.travel) {
        ("stiffness", _, _) => r.stiffness = value,
        ("damping", _, _) => r.damping = value,
        ("free_height", _, _) => r.free_height = value,
        ("offset", _, _) => r.offset = value,
        ("scale", _, _) => r.scale = value,
        ("grain", _, _) => r.grain = value,
        ("wheel_radius", _, _) => r.wheel_radius = value,
        ("speed", _, Travel::Speed(v)) => *v = value,
        ("amplitude", ProfileKind::Harmonic { amplitude, .. }, _) => *amplitude = value,
        ("wavelength", ProfileKind::Harmonic { wavelength, .. }, _) => *wavelength = value,
        ("class" | "seed", ProfileKind::Iso { spec, .. }, _) => {
            let mut spec = spec.clone();
            if field == "class" {
                spec.class = value as usize - 1;
            } else {
                spec.seed = value as u64;
            }
            r.profile = Profile::iso8608(spec)?;
        }
        _ => unreachable!("road parameters are listed by road_params"),
    }
    Ok(())
}

/// Finds the common-velocity marker of a coupler: its index and frame at the given poses.
type CvLookup<'a> = dyn Fn(&str) -> Result<(usize, Frame), MbdError> + 'a;

#[allow(clippy::too_many_arguments)]
fn parse_coupler(
    entry: &str,
    rc: RawCoupler,
    joints: &[Joint],
    find_joint: &dyn Fn(&str, &str, &str) -> Result<usize, MbdError>,
    coordinate_at_start: &dyn Fn(usize) -> f64,
    cv_marker: &CvLookup,
    frame_at_start: &dyn Fn(usize) -> Frame,
    markers: &[Marker],
) -> Result<Coupler, MbdError> {
    let kind = CouplerType::parse(&rc.kind).ok_or_else(|| {
        let names: Vec<_> = CouplerType::ALL.iter().map(|(_, n)| *n).collect();
        MbdError::entry(
            entry,
            "type",
            format!("unknown coupler type '{}'; expected one of {}", rc.kind, names.join(", ")),
        )
    })?;
    let input = find_joint(entry, "input", &rc.input)?;
    let output = find_joint(entry, "output", &rc.output)?;
    if input == output {
        return Err(MbdError::entry(entry, "output", "is the input joint"));
    }
    let (ki, ko) = (joints[input].kind, joints[output].kind);
    let need = |field: &str, name: &str, k: JointType, want: JointType| -> Result<(), MbdError> {
        if k == want {
            Ok(())
        } else {
            Err(MbdError::entry(
                entry,
                field,
                format!("'{name}' is a {} joint; a {} coupler needs a {}", k.as_str(), kind.as_str(), want.as_str()),
            ))
        }
    };
    match kind {
        CouplerType::RackPinion => {
            need("input", &rc.input, ki, JointType::Revolute)?;
            need("output", &rc.output, ko, JointType::Prismatic)?;
        }
        CouplerType::Ratio => {
            for (f, n, k) in [("input", &rc.input, ki), ("output", &rc.output, ko)] {
                if !k.has_coordinate() {
                    return Err(MbdError::entry(
                        entry,
                        f,
                        format!("'{n}' is a {} joint, which has no coordinate", k.as_str()),
                    ));
                }
            }
        }
        _ => {
            need("input", &rc.input, ki, JointType::Revolute)?;
            need("output", &rc.output, ko, JointType::Revolute)?;
        }
    }
    let velocity_form = match rc.form.as_deref().unwrap_or("position") {
        "position" => false,
        "velocity" => true,
        o => return Err(MbdError::entry(entry, "form", format!("'{o}': expected position or velocity"))),
    };
    if velocity_form {
        return velocity_coupler(entry, rc, kind, joints, input, output, cv_marker, frame_at_start, markers);
    }
    if rc.cv.is_some() {
        return Err(MbdError::entry(entry, "cv", "applies to the velocity form (form = \"velocity\") only"));
    }
    let pos = |field: &str, v: f64| -> Result<f64, MbdError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(MbdError::entry(entry, field, format!("{v} must be finite and > 0 [m]")))
        }
    };
    let only = |field: &str, given: bool, kinds: &str| -> Result<(), MbdError> {
        if given {
            Err(MbdError::entry(entry, field, format!("applies to {kinds} couplers only")))
        } else {
            Ok(())
        }
    };
    if kind != CouplerType::Gear {
        only("pitch_diameters", rc.pitch_diameters.is_some(), "gear")?;
        only("mesh", rc.mesh.is_some(), "gear")?;
    }
    if kind != CouplerType::Chain {
        only("sprocket_diameters", rc.sprocket_diameters.is_some(), "chain")?;
    }
    if kind != CouplerType::RackPinion {
        only("pitch_radius", rc.pitch_radius.is_some(), "rack_pinion")?;
    }
    if kind != CouplerType::NonCircular {
        only("table", rc.table.is_some(), "noncircular")?;
        only("phase", rc.phase.is_some(), "noncircular")?;
    }
    let geometric = rc.pitch_diameters.is_some() || rc.sprocket_diameters.is_some() || rc.pitch_radius.is_some();
    if rc.ratio.is_some() && geometric {
        return Err(MbdError::entry(entry, "ratio", "give either ratio or the gear geometry, not both"));
    }
    let law = if kind == CouplerType::NonCircular {
        if rc.ratio.is_some() {
            return Err(MbdError::entry(entry, "ratio", "a noncircular coupler takes a table"));
        }
        let pts = rc.table.as_ref().ok_or_else(|| {
            MbdError::entry(entry, "table", "missing: [[input angle, output angle], …] over one input period [rad]")
        })?;
        let (x, y) = pts.iter().map(|p| (p[0], p[1])).unzip();
        CouplerLaw::periodic(x, y).map_err(|e| MbdError::entry(entry, "table", e))?
    } else {
        let r = match (rc.ratio, kind) {
            (Some(r), _) => r,
            (None, CouplerType::Gear) => {
                let [a, b] = rc.pitch_diameters.ok_or_else(|| {
                    MbdError::entry(entry, "pitch_diameters", "missing: [D_in, D_out] [m] (or ratio)")
                })?;
                let r = pos("pitch_diameters", a)? / pos("pitch_diameters", b)?;
                match rc.mesh.as_deref().unwrap_or("external") {
                    "external" => -r,
                    "internal" => r,
                    o => return Err(MbdError::entry(entry, "mesh", format!("'{o}': expected external or internal"))),
                }
            }
            (None, CouplerType::Chain) => {
                let [a, b] = rc.sprocket_diameters.ok_or_else(|| {
                    MbdError::entry(entry, "sprocket_diameters", "missing: [D_in, D_out] [m] (or ratio)")
                })?;
                pos("sprocket_diameters", a)? / pos("sprocket_diameters", b)?
            }
            (None, CouplerType::RackPinion) => pos(
                "pitch_radius",
                rc.pitch_radius.ok_or_else(|| MbdError::entry(entry, "pitch_radius", "missing [m] (or ratio)"))?,
            )?,
            (None, _) => return Err(MbdError::entry(entry, "ratio", "missing")),
        };
        if !(r.is_finite() && r != 0.0) {
            return Err(MbdError::entry(entry, "ratio", format!("{r} must be finite and non-zero")));
        }
        CouplerLaw::Linear(r)
    };
    let efficiency = rc.efficiency.unwrap_or(1.0);
    if !(efficiency > 0.0 && efficiency <= 1.0) {
        return Err(MbdError::entry(entry, "efficiency", format!("{efficiency} must lie in (0, 1]")));
    }
    let phase = match (&law, rc.phase) {
        (CouplerLaw::Periodic { x0, .. }, None) => *x0,
        (_, Some(p)) => finite(entry, "phase", p)?,
        (_, None) => 0.0,
    };
    let offset_in = match rc.offset_in {
        Some(v) => finite(entry, "offset_in", v)?,
        None => coordinate_at_start(input) - phase,
    };
    let offset_out = match rc.offset_out {
        Some(v) => finite(entry, "offset_out", v)?,
        None => coordinate_at_start(output) - law.eval(phase).0,
    };
    Ok(Coupler { name: rc.name, kind, input, output, law, offset_in, offset_out, efficiency, cv: None })
}

/// A velocity-form coupler (Adams GEAR): the ratio comes from the CV marker's position.
#[allow(clippy::too_many_arguments)]
fn velocity_coupler(
    entry: &str,
    rc: RawCoupler,
    kind: CouplerType,
    joints: &[Joint],
    input: usize,
    output: usize,
    cv_marker: &CvLookup,
    frame_at_start: &dyn Fn(usize) -> Frame,
    markers: &[Marker],
) -> Result<Coupler, MbdError> {
    if !matches!(kind, CouplerType::Gear | CouplerType::RackPinion) {
        return Err(MbdError::entry(
            entry,
            "form",
            format!("the velocity form applies to gear and rack_pinion couplers, not {}", kind.as_str()),
        ));
    }
    for (field, given) in [
        ("ratio", rc.ratio.is_some()),
        ("pitch_diameters", rc.pitch_diameters.is_some()),
        ("mesh", rc.mesh.is_some()),
        ("pitch_radius", rc.pitch_radius.is_some()),
        ("offset_in", rc.offset_in.is_some()),
        ("offset_out", rc.offset_out.is_some()),
    ] {
        if given {
            return Err(MbdError::entry(
                entry,
                field,
                "the velocity form takes its ratio from the position of the cv marker; leave this out",
            ));
        }
    }
    let name = rc.cv.as_deref().ok_or_else(|| {
        MbdError::entry(
            entry,
            "cv",
            "missing: the common-velocity marker (on the carrier, z along the common velocity)",
        )
    })?;
    let (cv, fcv) = cv_marker(name)?;
    let (ji, jo) = (&joints[input], &joints[output]);
    let carrier = markers[cv].body;
    if markers[ji.i].body != carrier || markers[jo.i].body != carrier {
        return Err(MbdError::entry(
            entry,
            "cv",
            format!(
                "'{name}' must be on the carrier: the body of marker i of both joints ('{}', '{}')",
                markers[ji.i].name, markers[jo.i].name
            ),
        ));
    }
    let efficiency = rc.efficiency.unwrap_or(1.0);
    if !(efficiency > 0.0 && efficiency <= 1.0) {
        return Err(MbdError::entry(entry, "efficiency", format!("{efficiency} must lie in (0, 1]")));
    }
    let mut c = Coupler {
        name: rc.name,
        kind,
        input,
        output,
        law: CouplerLaw::Linear(1.0),
        offset_in: 0.0,
        offset_out: 0.0,
        efficiency,
        cv: Some(cv),
    };
    let (a_in, a_out) = c.levers(joints, &frame_at_start(ji.i), &frame_at_start(jo.i), &fcv);
    let scale = (fcv.p - frame_at_start(ji.i).p).norm().max((fcv.p - frame_at_start(jo.i).p).norm()).max(1e-3);
    for (field, a, joint) in [("input", a_in, &rc.input), ("output", a_out, &rc.output)] {
        if a.is_nan() || a.abs() <= 1e-9 * scale {
            return Err(MbdError::entry(
                entry,
                "cv",
                format!(
                    "'{name}': its z axis sees no velocity from the {field} joint '{joint}' (the marker must be off the axis, z along the common tangent)"
                ),
            ));
        }
    }
    c.law = CouplerLaw::Linear(a_in / a_out);
    Ok(c)
}

impl Model {
    /// Reads a model from TOML text; errors name the entry and field.
    pub fn from_toml_str(text: &str) -> Result<Self, MbdError> {
        let top: RawTop = toml::from_str(text).map_err(|e| MbdError::Toml(e.to_string()))?;
        let mut names: BTreeMap<String, String> = BTreeMap::new();
        let mut claim = |entry: &str, name: &str| -> Result<(), MbdError> {
            check_name(entry, name)?;
            if let Some(prev) = names.get(name) {
                return Err(MbdError::entry(entry, "name", format!("'{name}' is already used by {prev}")));
            }
            names.insert(name.to_owned(), entry.to_owned());
            Ok(())
        };

        let mut solver = SolverSettings::default();
        if let Some(t) = &top.solver {
            let s: RawSolver = parse_entry("[solver]", t)?;
            let e = "[solver]";
            if let Some(v) = s.dt_max {
                if !(v.is_finite() && v > 0.0) {
                    return Err(MbdError::entry(e, "dt_max", format!("{v} must be > 0 [s]")));
                }
                solver.dt_max = v;
            }
            if let Some(v) = s.rho_inf {
                if !(0.0..=1.0).contains(&v) {
                    return Err(MbdError::entry(e, "rho_inf", format!("{v} must lie in [0, 1]")));
                }
                solver.rho_inf = v;
            }
            if let Some(v) = s.newton_tol {
                if !(v.is_finite() && v > 0.0) {
                    return Err(MbdError::entry(e, "newton_tol", format!("{v} must be > 0")));
                }
                solver.newton_tol = v;
            }
            if let Some(v) = s.newton_rtol {
                if !(v.is_finite() && v > 0.0) {
                    return Err(MbdError::entry(e, "newton_rtol", format!("{v} must be > 0")));
                }
                solver.newton_rtol = v;
            }
            solver.energy_consistent = s.energy_consistent.unwrap_or(false);
            if let Some(v) = s.max_iterations {
                if v == 0 {
                    return Err(MbdError::entry(e, "max_iterations", "must be ≥ 1"));
                }
                solver.max_iterations = v;
            }
            if let Some(v) = s.assembly_tol {
                if !(v.is_finite() && v > 0.0) {
                    return Err(MbdError::entry(e, "assembly_tol", format!("{v} must be > 0")));
                }
                solver.assembly_tol = v;
            }
        }
        let gravity = finite_vec("top level", "gravity", top.gravity.unwrap_or([0.0, 0.0, -9.81]))?;

        // Bodies and their own frames.
        let mut bodies = Vec::new();
        let mut inline_markers: Vec<(String, String, toml::Table)> = Vec::new();
        for (k, t) in top.body.iter().enumerate() {
            let entry = label("body", t, k);
            let rb: RawBody = parse_entry(&entry, t)?;
            claim(&entry, &rb.name)?;
            if !(rb.mass.is_finite() && rb.mass > 0.0) {
                return Err(MbdError::entry(&entry, "mass", format!("{} must be finite and > 0 [kg]", rb.mass)));
            }
            let d = finite_vec(&entry, "inertia", rb.inertia)?;
            let p = finite_vec(&entry, "products", rb.products.unwrap_or([0.0; 3]))?;
            let inertia = Matrix3::new(d.x, p.x, p.y, p.x, d.y, p.z, p.y, p.z, d.z);
            validate_inertia(&entry, &inertia)?;
            let orientation = match rb.quat {
                Some(q) => unit_quat(&entry, "quat", q)?,
                None => UnitQuaternion::identity(),
            };
            bodies.push(Body {
                name: rb.name.clone(),
                mass: rb.mass,
                inertia,
                position: finite_vec(&entry, "position", rb.position)?,
                orientation,
                velocity: finite_vec(&entry, "velocity", rb.velocity.unwrap_or([0.0; 3]))?,
                omega: finite_vec(&entry, "omega", rb.omega.unwrap_or([0.0; 3]))?,
            });
            for (m, mt) in rb.marker.iter().enumerate() {
                inline_markers.push((rb.name.clone(), label(&format!("body '{}' marker", rb.name), mt, m), mt.clone()));
            }
        }
        let body_index = |n: &str| -> Option<BodyId> {
            if n == GROUND {
                Some(BodyId::Ground)
            } else {
                bodies.iter().position(|b| b.name == n).map(BodyId::Body)
            }
        };

        let mut markers = vec![Marker {
            name: GROUND.into(),
            body: BodyId::Ground,
            position: Vector3::zeros(),
            axes: Matrix3::identity(),
        }];
        for (k, b) in bodies.iter().enumerate() {
            markers.push(Marker {
                name: b.name.clone(),
                body: BodyId::Body(k),
                position: Vector3::zeros(),
                axes: Matrix3::identity(),
            });
        }
        let mut all_markers: Vec<(Option<String>, String, toml::Table)> =
            inline_markers.into_iter().map(|(b, e, t)| (Some(b), e, t)).collect();
        for (k, t) in top.marker.iter().enumerate() {
            all_markers.push((None, label("marker", t, k), t.clone()));
        }
        for (owner, entry, t) in &all_markers {
            let rm: RawMarker = parse_entry(entry, t)?;
            let body_name = match (owner, &rm.body) {
                (Some(o), None) => o.clone(),
                (Some(o), Some(b)) if b == o => o.clone(),
                (Some(o), Some(b)) => {
                    return Err(MbdError::entry(entry, "body", format!("'{b}' differs from the enclosing body '{o}'")))
                }
                (None, Some(b)) => b.clone(),
                (None, None) => {
                    return Err(MbdError::entry(
                        entry,
                        "body",
                        "missing: name the body the marker is on (or \"ground\")",
                    ))
                }
            };
            let body = body_index(&body_name)
                .ok_or_else(|| MbdError::entry(entry, "body", format!("no body named '{body_name}'")))?;
            let ok = rm.name.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && rm.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if !ok {
                return Err(MbdError::entry(
                    entry,
                    "name",
                    format!("'{}' must start with a letter or '_' and hold only letters, digits and '_'", rm.name),
                ));
            }
            let qualified = format!("{body_name}.{}", rm.name);
            if markers.iter().any(|m| m.name == qualified) {
                return Err(MbdError::entry(entry, "name", format!("marker '{qualified}' is defined twice")));
            }
            let axes = marker_axes(entry, &rm)?;
            markers.push(Marker { name: qualified, body, position: finite_vec(entry, "position", rm.position)?, axes });
        }
        let find_marker = |entry: &str, field: &str, r: &str| -> Result<usize, MbdError> {
            if let Some(k) = markers.iter().position(|m| m.name == r) {
                return Ok(k);
            }
            let body = r.split('.').next().unwrap_or(r);
            if body_index(body).is_none() {
                Err(MbdError::entry(entry, field, format!("'{r}': no body named '{body}'")))
            } else {
                Err(MbdError::entry(entry, field, format!("'{r}': no marker of that name on body '{body}'")))
            }
        };

        let poses: Vec<Pose> = bodies.iter().map(|b| Pose { r: b.position, q: b.orientation }).collect();

        let mut joints = Vec::new();
        for (k, t) in top.joint.iter().enumerate() {
            let entry = label("joint", t, k);
            let rj: RawJoint = parse_entry(&entry, t)?;
            claim(&entry, &rj.name)?;
            let kind = JointType::parse(&rj.kind).ok_or_else(|| {
                let names: Vec<_> = JointType::ALL.iter().map(|(_, n)| *n).collect();
                MbdError::entry(
                    &entry,
                    "type",
                    format!("unknown joint type '{}'; expected one of {}", rj.kind, names.join(", ")),
                )
            })?;
            let i = find_marker(&entry, "i", &rj.i)?;
            let j = find_marker(&entry, "j", &rj.j)?;
            if markers[i].body == markers[j].body {
                return Err(MbdError::entry(&entry, "j", format!("'{}' is on the same body as i ('{}')", rj.j, rj.i)));
            }
            let driver = match &rj.driver {
                None => None,
                Some(dt) => {
                    let de = format!("{entry} driver");
                    if !kind.has_coordinate() {
                        return Err(MbdError::entry(
                            &entry,
                            "driver",
                            format!(
                                "a {} joint has no coordinate to drive (only revolute and prismatic)",
                                kind.as_str()
                            ),
                        ));
                    }
                    if dt.contains_key("type") {
                        Some(parse_motion_driver(&de, dt)?)
                    } else {
                        let rd: RawDriver = parse_entry(&de, dt)?;
                        let ramp = match rd.ramp {
                            None => None,
                            Some([t0, t1]) => {
                                if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
                                    return Err(MbdError::entry(
                                        &de,
                                        "ramp",
                                        format!("[{t0}, {t1}] must be finite with end > start [s]"),
                                    ));
                                }
                                Some((t0, t1))
                            }
                        };
                        Some(Driver::constant_speed(
                            finite(&de, "speed", rd.speed)?,
                            ramp,
                            rd.initial.map(|v| finite(&de, "initial", v)).transpose()?,
                        ))
                    }
                }
            };
            joints.push(Joint { name: rj.name, kind, i, j, driver });
        }

        let mut springs = Vec::new();
        for (k, t) in top.spring_damper.iter().enumerate() {
            let entry = label("spring_damper", t, k);
            let rs: RawSpring = parse_entry(&entry, t)?;
            claim(&entry, &rs.name)?;
            let i = find_marker(&entry, "i", &rs.i)?;
            let j = find_marker(&entry, "j", &rs.j)?;
            if markers[i].body == markers[j].body {
                return Err(MbdError::entry(&entry, "j", format!("'{}' is on the same body as i ('{}')", rs.j, rs.i)));
            }
            let free_length = match rs.free_length {
                Some(l) => nonneg(&entry, "free_length", l)?,
                None => (Frame::of(&markers[j], &poses).p - Frame::of(&markers[i], &poses).p).norm(),
            };
            let (stiffness, table) = match (rs.stiffness, rs.force_table) {
                (Some(_), Some(_)) => {
                    return Err(MbdError::entry(
                        &entry,
                        "force_table",
                        "give either stiffness or force_table, not both",
                    ))
                }
                (None, None) => {
                    return Err(MbdError::entry(&entry, "stiffness", "missing: give stiffness [N/m] or force_table"))
                }
                (Some(k), None) => {
                    if rs.interpolation.is_some() {
                        return Err(MbdError::entry(&entry, "interpolation", "applies to force_table only"));
                    }
                    (nonneg(&entry, "stiffness", k)?, None)
                }
                (None, Some(pts)) => {
                    let interp = interpolation(&entry, "interpolation", rs.interpolation.as_deref())?;
                    let (x, y) = pts.iter().map(|p| (p[0], p[1])).unzip();
                    let c = Curve::new(x, y, interp, Extrapolation::Linear)
                        .map_err(|e| MbdError::entry(&entry, "force_table", e))?;
                    (0.0, Some(c))
                }
            };
            springs.push(SpringDamper {
                name: rs.name,
                i,
                j,
                stiffness,
                damping: nonneg(&entry, "damping", rs.damping)?,
                free_length,
                preload: finite(&entry, "preload", rs.preload)?,
                table,
            });
        }

        let mut loads = Vec::new();
        for (k, t) in top.force.iter().enumerate() {
            let entry = label("force", t, k);
            let rf: RawForce = parse_entry(&entry, t)?;
            claim(&entry, &rf.name)?;
            let marker = find_marker(&entry, "at", &rf.at)?;
            if markers[marker].body == BodyId::Ground {
                return Err(MbdError::entry(
                    &entry,
                    "at",
                    format!("'{}' is on ground; a load must act on a moving body", rf.at),
                ));
            }
            loads.push(ConstantLoad {
                name: rf.name,
                marker,
                force: finite_vec(&entry, "force", rf.force)?,
                torque: finite_vec(&entry, "torque", rf.torque)?,
            });
        }

        let find_joint = |entry: &str, field: &str, name: &str| -> Result<usize, MbdError> {
            joints
                .iter()
                .position(|j| j.name == name)
                .ok_or_else(|| MbdError::entry(entry, field, format!("no joint named '{name}'")))
        };
        let coordinate_at_start = |k: usize| -> f64 {
            let j = &joints[k];
            j.coordinate(&Frame::of(&markers[j.i], &poses), &Frame::of(&markers[j.j], &poses))
        };

        let mut torsion_springs = Vec::new();
        for (k, t) in top.torsion_spring.iter().enumerate() {
            let entry = label("torsion_spring", t, k);
            let rt: RawTorsion = parse_entry(&entry, t)?;
            claim(&entry, &rt.name)?;
            let joint = find_joint(&entry, "joint", &rt.joint)?;
            if joints[joint].kind != JointType::Revolute {
                return Err(MbdError::entry(
                    &entry,
                    "joint",
                    format!(
                        "'{}' is a {} joint; a torsion spring acts about a revolute's axis",
                        rt.joint,
                        joints[joint].kind.as_str()
                    ),
                ));
            }
            torsion_springs.push(TorsionSpring {
                name: rt.name,
                joint,
                stiffness: nonneg(&entry, "stiffness", rt.stiffness)?,
                damping: nonneg(&entry, "damping", rt.damping)?,
                free_angle: match rt.free_angle {
                    Some(a) => finite(&entry, "free_angle", a)?,
                    None => coordinate_at_start(joint),
                },
                preload: finite(&entry, "preload", rt.preload)?,
            });
        }

        let mut bushings = Vec::new();
        for (k, t) in top.bushing.iter().enumerate() {
            let entry = label("bushing", t, k);
            let rb: RawBushing = parse_entry(&entry, t)?;
            claim(&entry, &rb.name)?;
            let i = find_marker(&entry, "i", &rb.i)?;
            let j = find_marker(&entry, "j", &rb.j)?;
            if markers[i].body == markers[j].body {
                return Err(MbdError::entry(&entry, "j", format!("'{}' is on the same body as i ('{}')", rb.j, rb.i)));
            }
            let nonneg3 = |field: &str, a: [f64; 3]| -> Result<Vector3<f64>, MbdError> {
                if a.iter().all(|x| x.is_finite() && *x >= 0.0) {
                    Ok(Vector3::from(a))
                } else {
                    Err(MbdError::entry(&entry, field, format!("{a:?} must be finite and ≥ 0")))
                }
            };
            bushings.push(Bushing {
                stiffness: nonneg3("stiffness", rb.stiffness)?,
                damping: nonneg3("damping", rb.damping)?,
                torsional_stiffness: nonneg3("torsional_stiffness", rb.torsional_stiffness)?,
                torsional_damping: nonneg3("torsional_damping", rb.torsional_damping)?,
                preload: finite_vec(&entry, "preload", rb.preload)?,
                torque_preload: finite_vec(&entry, "torque_preload", rb.torque_preload)?,
                name: rb.name,
                i,
                j,
            });
        }

        let mut couplers = Vec::new();
        for (k, t) in top.coupler.iter().enumerate() {
            let entry = label("coupler", t, k);
            let rc: RawCoupler = parse_entry(&entry, t)?;
            claim(&entry, &rc.name)?;
            let cv_marker = |name: &str| -> Result<(usize, Frame), MbdError> {
                let k = find_marker(&entry, "cv", name)?;
                Ok((k, Frame::of(&markers[k], &poses)))
            };
            let frame_at_start = |k: usize| Frame::of(&markers[k], &poses);
            couplers.push(parse_coupler(
                &entry,
                rc,
                &joints,
                &find_joint,
                &coordinate_at_start,
                &cv_marker,
                &frame_at_start,
                &markers,
            )?);
        }

        if solver.energy_consistent {
            if let Some(j) = joints.iter().find(|j| j.driver.is_some()) {
                return Err(MbdError::entry(
                    "[solver]",
                    "energy_consistent",
                    format!(
                        "scales the velocities, which needs constraints without drivers; joint '{}' has one",
                        j.name
                    ),
                ));
            }
        }

        let mut roads = Vec::new();
        for (k, t) in top.road.iter().enumerate() {
            let entry = label("road", t, k);
            let rr: RawRoad = parse_entry(&entry, t)?;
            claim(&entry, &rr.name)?;
            let marker = find_marker(&entry, "at", &rr.at)?;
            if markers[marker].body == BodyId::Ground {
                return Err(MbdError::entry(&entry, "at", format!("'{}' is on ground; the wheel must move", rr.at)));
            }
            let travel = match (&rr.travel, rr.speed) {
                (Some(_), Some(_)) => {
                    return Err(MbdError::entry(&entry, "speed", "give either travel (a marker) or speed, not both"))
                }
                (None, None) => {
                    return Err(MbdError::entry(
                        &entry,
                        "travel",
                        "missing: the marker whose displacement is the travel distance, or speed = … [m/s]",
                    ))
                }
                (None, Some(v)) => Travel::Speed(finite(&entry, "speed", v)?),
                (Some(name), None) => {
                    let m = find_marker(&entry, "travel", name)?;
                    if markers[m].body == BodyId::Ground {
                        return Err(MbdError::entry(
                            &entry,
                            "travel",
                            format!("'{name}' is on ground; it never travels"),
                        ));
                    }
                    Travel::Marker { marker: m, start: Frame::of(&markers[m], &poses).p }
                }
            };
            let direction = unit_axis(&entry, "direction", rr.direction.unwrap_or([1.0, 0.0, 0.0]))?;
            if direction.z.abs() > UNIT_TOL {
                return Err(MbdError::entry(&entry, "direction", "must be horizontal (z component 0)"));
            }
            let profile = parse_profile(&entry, &rr.profile)?;
            let offset = finite(&entry, "offset", rr.offset)?;
            let free_height = match rr.free_height {
                Some(v) => finite(&entry, "free_height", v)?,
                None => Frame::of(&markers[marker], &poses).p.z - profile.eval(offset).0,
            };
            roads.push(RoadContact {
                name: rr.name,
                marker,
                stiffness: nonneg(&entry, "stiffness", rr.stiffness)?,
                damping: nonneg(&entry, "damping", rr.damping)?,
                free_height,
                lift_off: rr.lift_off.unwrap_or(true),
                travel,
                direction,
                offset,
                profile,
                scale: 1.0,
                grain: 0.0,
                wheel_radius: free_height.max(0.0),
            });
        }

        let mut coupled = Vec::new();
        let mut seen = BTreeSet::new();
        for c in &top.coupled {
            let k = bodies
                .iter()
                .position(|b| &b.name == c)
                .ok_or_else(|| MbdError::entry("top level", "coupled", format!("no body named '{c}'")))?;
            if !seen.insert(k) {
                return Err(MbdError::entry("top level", "coupled", format!("'{c}' is listed twice")));
            }
            coupled.push(k);
        }
        let mut model = Self {
            gravity,
            bodies,
            markers,
            joints,
            springs,
            loads,
            torsion_springs,
            bushings,
            couplers,
            roads,
            elements: Vec::new(),
            coupled,
            solver,
        };
        model.elements = Element::all(&model);
        Ok(model)
    }

    /// Reads a model file; errors name the file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, MbdError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| MbdError::Io { path: path.to_owned(), source })?;
        Self::from_toml_str(&text).map_err(|e| MbdError::File { path: path.to_owned(), source: Box::new(e) })
    }

    /// Index of the body named `name` (ground has none).
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Index of the spring-damper named `name`.
    pub fn spring_index(&self, name: &str) -> Option<usize> {
        self.springs.iter().position(|s| s.name == name)
    }

    /// Index of the coupler named `name`.
    pub fn coupler_index(&self, name: &str) -> Option<usize> {
        self.couplers.iter().position(|c| c.name == name)
    }

    /// Index of the torsion spring named `name`.
    pub fn torsion_index(&self, name: &str) -> Option<usize> {
        self.torsion_springs.iter().position(|s| s.name == name)
    }

    /// Index of the road contact named `name`.
    pub fn road_index(&self, name: &str) -> Option<usize> {
        self.roads.iter().position(|r| r.name == name)
    }

    /// Index of the bushing named `name`.
    pub fn bushing_index(&self, name: &str) -> Option<usize> {
        self.bushings.iter().position(|b| b.name == name)
    }

    /// Every numeric parameter a user may sweep, with unit, description, current value and range.
    pub fn param_names(&self) -> Vec<ParamInfo> {
        let inf = f64::INFINITY;
        let mut v = Vec::new();
        let mut p = |name: String, unit: Option<&'static str>, description: String, value: f64, min: f64, max: f64| {
            v.push(ParamInfo { name, unit, description, value, min, max });
        };
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            p(
                format!("mbd.gravity.{axis}"),
                Some("m/s2"),
                format!("gravitational acceleration, world {axis}"),
                self.gravity[k],
                -inf,
                inf,
            );
        }
        p("mbd.dt_max".into(), Some("s"), "largest internal integration step".into(), self.solver.dt_max, 0.0, inf);
        p(
            "mbd.rho_inf".into(),
            None,
            "spectral radius at infinity of generalized-alpha (1 = no numerical damping)".into(),
            self.solver.rho_inf,
            0.0,
            1.0,
        );
        for b in &self.bodies {
            p(format!("{}.mass", b.name), Some("kg"), format!("mass of body {}", b.name), b.mass, 0.0, inf);
        }
        for j in &self.joints {
            if let Some(d) = &j.driver {
                let (_, u) = j.kind.coordinate_units();
                if d.legacy {
                    p(
                        format!("{}.speed", j.name),
                        Some(u),
                        format!("driven speed of joint {} after its ramp", j.name),
                        d.scale,
                        -inf,
                        inf,
                    );
                } else if d.of == Prescribed::Velocity {
                    p(
                        format!("{}.scale", j.name),
                        None,
                        format!("multiplier of the prescribed velocity of joint {}", j.name),
                        d.scale,
                        -inf,
                        inf,
                    );
                }
            }
        }
        for s in &self.springs {
            if s.table.is_none() {
                p(
                    format!("{}.stiffness", s.name),
                    Some("N/m"),
                    format!("stiffness of spring-damper {}", s.name),
                    s.stiffness,
                    0.0,
                    inf,
                );
            }
            p(
                format!("{}.damping", s.name),
                Some("N.s/m"),
                format!("damping of spring-damper {}", s.name),
                s.damping,
                0.0,
                inf,
            );
            p(
                format!("{}.free_length", s.name),
                Some("m"),
                format!("free length of spring-damper {}", s.name),
                s.free_length,
                0.0,
                inf,
            );
            p(
                format!("{}.preload", s.name),
                Some("N"),
                format!("preload of spring-damper {} (positive = tension)", s.name),
                s.preload,
                -inf,
                inf,
            );
        }
        for l in &self.loads {
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                p(
                    format!("{}.force.{axis}", l.name),
                    Some("N"),
                    format!("constant force {}, world {axis}", l.name),
                    l.force[k],
                    -inf,
                    inf,
                );
            }
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                p(
                    format!("{}.torque.{axis}", l.name),
                    Some("N.m"),
                    format!("constant torque {}, world {axis}", l.name),
                    l.torque[k],
                    -inf,
                    inf,
                );
            }
        }
        for s in &self.torsion_springs {
            p(
                format!("{}.stiffness", s.name),
                Some("N.m/rad"),
                format!("stiffness of torsion spring {}", s.name),
                s.stiffness,
                0.0,
                inf,
            );
            p(
                format!("{}.damping", s.name),
                Some("N.m.s/rad"),
                format!("damping of torsion spring {}", s.name),
                s.damping,
                0.0,
                inf,
            );
            p(
                format!("{}.free_angle", s.name),
                Some("rad"),
                format!("free angle of torsion spring {}", s.name),
                s.free_angle,
                -inf,
                inf,
            );
            p(
                format!("{}.preload", s.name),
                Some("N.m"),
                format!("preload torque of torsion spring {}", s.name),
                s.preload,
                -inf,
                inf,
            );
        }
        for r in &self.roads {
            road_params(r, &mut p);
        }
        for c in &self.couplers {
            p(
                format!("{}.efficiency", c.name),
                None,
                format!("efficiency of coupler {} (driven side)", c.name),
                c.efficiency,
                0.0,
                1.0,
            );
        }
        v
    }

    /// The current value of a parameter.
    pub fn param(&self, name: &str) -> Result<f64, MbdError> {
        self.param_names()
            .into_iter()
            .find(|p| p.name == name)
            .map(|p| p.value)
            .ok_or_else(|| MbdError::UnknownParam(name.to_owned()))
    }

    /// Overrides a parameter listed by [`Model::param_names`]; refuses non-finite or out-of-range
    /// values (mass and dt_max must be > 0).
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), MbdError> {
        let info = self
            .param_names()
            .into_iter()
            .find(|p| p.name == name)
            .ok_or_else(|| MbdError::UnknownParam(name.to_owned()))?;
        let road =
            self.roads.iter().position(|r| name.strip_prefix(r.name.as_str()).is_some_and(|f| f.starts_with('.')));
        let strict = name.ends_with(".mass")
            || name == "mbd.dt_max"
            || name.ends_with(".efficiency")
            || (road.is_some() && name.ends_with(".wavelength"));
        let integer = road.is_some() && (name.ends_with(".class") || name.ends_with(".seed"));
        if integer && value.fract() != 0.0 {
            return Err(MbdError::input(format!("parameter `{name}`"), format!("{value} must be a whole number")));
        }
        if !value.is_finite() || value < info.min || value > info.max || (strict && value <= 0.0) {
            let lo = if strict { "(0" } else { "[" };
            return Err(MbdError::input(
                format!("parameter `{name}`"),
                format!("{value} is outside its range {lo}{}, {}]", info.min, info.max),
            ));
        }
        let (entity, field) = name.split_once('.').expect("parameter names are qualified");
        let axis = |f: &str| match f {
            "x" => 0,
            "y" => 1,
            _ => 2,
        };
        if entity == "mbd" {
            match field {
                "dt_max" => self.solver.dt_max = value,
                "rho_inf" => self.solver.rho_inf = value,
                f => self.gravity[axis(f.trim_start_matches("gravity."))] = value,
            }
        } else if let Some(b) = self.bodies.iter_mut().find(|b| b.name == entity) {
            b.mass = value;
        } else if let Some(j) = self.joints.iter_mut().find(|j| j.name == entity) {
            if let Some(d) = &mut j.driver {
                d.scale = value;
            }
        } else if let Some(s) = self.springs.iter_mut().find(|s| s.name == entity) {
            match field {
                "stiffness" => s.stiffness = value,
                "damping" => s.damping = value,
                "free_length" => s.free_length = value,
                _ => s.preload = value,
            }
        } else if let Some(l) = self.loads.iter_mut().find(|l| l.name == entity) {
            match field.split_once('.') {
                Some(("force", a)) => l.force[axis(a)] = value,
                Some((_, a)) => l.torque[axis(a)] = value,
                None => unreachable!("load parameters have an axis"),
            }
        } else if let Some(s) = self.torsion_springs.iter_mut().find(|s| s.name == entity) {
            match field {
                "stiffness" => s.stiffness = value,
                "damping" => s.damping = value,
                "free_angle" => s.free_angle = value,
                _ => s.preload = value,
            }
        } else if let Some(c) = self.couplers.iter_mut().find(|c| c.name == entity) {
            c.efficiency = value;
        } else if let Some(r) = self.roads.iter_mut().find(|r| r.name == entity) {
            set_road_param(r, field, value).map_err(|e| MbdError::input(format!("parameter `{name}`"), e))?;
        }
        Ok(())
    }

    /// Whether a parameter may change during a run (masses, and a road's class, seed, speed
    /// and offset, which would make the profile under the wheel jump, may not).
    pub fn is_tunable(&self, name: &str) -> bool {
        if name.ends_with(".mass") {
            return false;
        }
        let road = self.roads.iter().any(|r| name.strip_prefix(r.name.as_str()).is_some_and(|f| f.starts_with('.')));
        !(road && [".class", ".seed", ".speed", ".offset"].iter().any(|f| name.ends_with(f)))
    }
}
