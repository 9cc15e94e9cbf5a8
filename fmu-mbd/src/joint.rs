//! Joints as holonomic algebraic constraints Φ(q, t) = 0 between a marker i (base) and a marker
//! j (follower), with their analytic Jacobian in the integrator's tangent coordinates
//! (translation of the centre of mass in the world frame, rotation increment in body axes), and
//! joint drivers: a prescribed joint coordinate s(t) at constant speed with an optional ramp-up
//! of the speed by Adams' STEP5 polynomial, as an extra rheonomic constraint.
//!
//! Conventions (as in Adams): the joint axis is the z axis of marker i. Revolute: origins
//! coincide and z_j ∥ z_i; its coordinate is the angle of x_j from x_i about z_i [rad].
//! Prismatic: i and j have the same orientation, translation along z_i; its coordinate is
//! (p_j − p_i)·z_i [m]. Fixed: same origin and orientation. Spherical: same origin.
//! Cylindrical: z axes on one line, free rotation and translation along it.
//! Orientation rows are dot products of unit axes: u·w = 0 for perpendicular axes.

use nalgebra::Vector3;

use crate::body::Frame;

/// The kind of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    /// One rotation about the common z axis (5 constraints).
    Revolute,
    /// One translation along z_i (5 constraints).
    Prismatic,
    /// No relative motion (6 constraints).
    Fixed,
    /// Three rotations about the common origin (3 constraints).
    Spherical,
    /// Rotation about and translation along the common z axis (4 constraints).
    Cylindrical,
}

impl JointType {
    /// Every kind with its name in the model file.
    pub const ALL: [(JointType, &'static str); 5] = [
        (Self::Revolute, "revolute"),
        (Self::Prismatic, "prismatic"),
        (Self::Fixed, "fixed"),
        (Self::Spherical, "spherical"),
        (Self::Cylindrical, "cylindrical"),
    ];

    /// The name in the model file.
    pub fn as_str(self) -> &'static str {
        Self::ALL.iter().find(|(k, _)| *k == self).map(|(_, n)| *n).unwrap_or("?")
    }

    /// Parses a model-file name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.iter().find(|(_, n)| *n == s).map(|(k, _)| *k)
    }

    /// Labels of the constraint rows (without a driver).
    pub fn row_labels(self) -> &'static [&'static str] {
        const P: [&str; 3] = ["point x", "point y", "point z"];
        match self {
            Self::Spherical => &P,
            Self::Revolute => &["point x", "point y", "point z", "z_i.x_j", "z_i.y_j"],
            Self::Cylindrical => &["x_i.d", "y_i.d", "z_i.x_j", "z_i.y_j"],
            Self::Prismatic => &["x_i.d", "y_i.d", "z_i.x_j", "z_i.y_j", "x_i.y_j"],
            Self::Fixed => &["point x", "point y", "point z", "z_i.x_j", "z_i.y_j", "x_i.y_j"],
        }
    }

    /// Whether the joint has a scalar coordinate (and so may carry a driver).
    pub fn has_coordinate(self) -> bool {
        matches!(self, Self::Revolute | Self::Prismatic)
    }

    /// Unit of the joint coordinate and of its driver speed.
    pub fn coordinate_units(self) -> (&'static str, &'static str) {
        match self {
            Self::Revolute => ("rad", "rad/s"),
            _ => ("m", "m/s"),
        }
    }
}

/// Prescribed motion of a joint coordinate: ṡ(t) = speed · STEP5(t, t0, 0, t1, 1) with a ramp,
/// ṡ = speed without one.
#[derive(Clone, Debug, PartialEq)]
pub struct Driver {
    /// Speed after the ramp [m/s for prismatic, rad/s for revolute].
    pub speed: f64,
    /// Ramp-up of the speed from 0 at t0 to `speed` at t1 [s], smoothed by STEP5.
    pub ramp: Option<(f64, f64)>,
    /// Joint coordinate at the start time [m or rad]; `None`: as measured at the given initial poses.
    pub initial: Option<f64>,
}

/// Adams STEP5(x, x0, h0, x1, h1) = h0 + (h1 − h0) Δ³ (10 − 15Δ + 6Δ²), Δ = (x − x0)/(x1 − x0)
/// clamped to [0, 1].
pub fn step5(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    if x <= x0 {
        return h0;
    }
    if x >= x1 {
        return h1;
    }
    let d = (x - x0) / (x1 - x0);
    h0 + (h1 - h0) * d * d * d * (10.0 + d * (-15.0 + 6.0 * d))
}

impl Driver {
    /// The speed profile's integral G(t) = ∫₀ᵗ r(τ) dτ [s], r(t) [-] and ṙ(t) [1/s], where the
    /// driver speed is `speed · r(t)`.
    pub fn profile(&self, t: f64) -> (f64, f64, f64) {
        match self.ramp {
            None => (t, 1.0, 0.0),
            Some((t0, t1)) => {
                if t <= t0 {
                    (0.0, 0.0, 0.0)
                } else if t >= t1 {
                    (0.5 * (t1 - t0) + (t - t1), 1.0, 0.0)
                } else {
                    let w = t1 - t0;
                    let d = (t - t0) / w;
                    let d2 = d * d;
                    let g = w * d2 * d2 * (2.5 + d * (-3.0 + d));
                    let r = d2 * d * (10.0 + d * (-15.0 + 6.0 * d));
                    let rd = 30.0 * d2 * (1.0 - d) * (1.0 - d) / w;
                    (g, r, rd)
                }
            }
        }
    }
}

/// A joint between marker i (base) and marker j (follower).
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Unique name.
    pub name: String,
    /// Kind.
    pub kind: JointType,
    /// Index of marker i in [`crate::Model::markers`].
    pub i: usize,
    /// Index of marker j.
    pub j: usize,
    /// Optional driver of the joint coordinate.
    pub driver: Option<Driver>,
}

/// One scalar constraint row: value, partials with respect to the tangent coordinates of the
/// body of marker i and of marker j (3 translations world, 3 rotations body), and ∂Φ/∂t.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Row {
    pub phi: f64,
    pub di: [f64; 6],
    pub dj: [f64; 6],
    pub dt: f64,
}

fn pack(t: Vector3<f64>, r: Vector3<f64>) -> [f64; 6] {
    [t.x, t.y, t.z, r.x, r.y, r.z]
}

/// Row k of p_j − p_i.
fn point_row(fi: &Frame, fj: &Frame, k: usize) -> Row {
    let e = Vector3::ith(k, 1.0);
    Row {
        phi: fj.p[k] - fi.p[k],
        di: pack(-e, -fi.s.cross(&(fi.rot.transpose() * e))),
        dj: pack(e, fj.s.cross(&(fj.rot.transpose() * e))),
        dt: 0.0,
    }
}

/// Row u·w, u = axis `a` of marker i, w = axis `b` of marker j.
fn axis_axis_row(fi: &Frame, a: usize, fj: &Frame, b: usize) -> Row {
    let u = fi.axes_w.column(a).into_owned();
    let w = fj.axes_w.column(b).into_owned();
    let ab = fi.axes_b.column(a).into_owned();
    let bb = fj.axes_b.column(b).into_owned();
    Row {
        phi: u.dot(&w),
        di: pack(Vector3::zeros(), ab.cross(&(fi.rot.transpose() * w))),
        dj: pack(Vector3::zeros(), bb.cross(&(fj.rot.transpose() * u))),
        dt: 0.0,
    }
}

/// Row d·u, d = p_j − p_i, u = axis `a` of marker i.
fn sep_axis_row(fi: &Frame, a: usize, fj: &Frame) -> Row {
    let u = fi.axes_w.column(a).into_owned();
    let ab = fi.axes_b.column(a).into_owned();
    let d = fj.p - fi.p;
    Row {
        phi: d.dot(&u),
        di: pack(-u, ab.cross(&(fi.s + fi.rot.transpose() * d))),
        dj: pack(u, fj.s.cross(&(fj.rot.transpose() * u))),
        dt: 0.0,
    }
}

fn combine(ca: f64, a: &Row, cb: f64, b: &Row) -> Row {
    let mut r = Row { phi: ca * a.phi + cb * b.phi, dt: ca * a.dt + cb * b.dt, ..Row::default() };
    for k in 0..6 {
        r.di[k] = ca * a.di[k] + cb * b.di[k];
        r.dj[k] = ca * a.dj[k] + cb * b.dj[k];
    }
    r
}

impl Joint {
    /// Number of constraint rows, driver included.
    pub fn n_rows(&self) -> usize {
        self.kind.row_labels().len() + usize::from(self.driver.is_some())
    }

    /// Evaluates the rows into `out` (length [`Joint::n_rows`]); `target` is the driver's
    /// (s, ṡ) at the evaluation time, required when the joint has a driver.
    pub(crate) fn eval(&self, fi: &Frame, fj: &Frame, target: Option<(f64, f64)>, out: &mut [Row]) {
        let (x, y, z) = (0, 1, 2);
        match self.kind {
            JointType::Spherical => {
                for k in 0..3 {
                    out[k] = point_row(fi, fj, k);
                }
            }
            JointType::Revolute => {
                for k in 0..3 {
                    out[k] = point_row(fi, fj, k);
                }
                out[3] = axis_axis_row(fi, z, fj, x);
                out[4] = axis_axis_row(fi, z, fj, y);
            }
            JointType::Cylindrical | JointType::Prismatic => {
                out[0] = sep_axis_row(fi, x, fj);
                out[1] = sep_axis_row(fi, y, fj);
                out[2] = axis_axis_row(fi, z, fj, x);
                out[3] = axis_axis_row(fi, z, fj, y);
                if self.kind == JointType::Prismatic {
                    out[4] = axis_axis_row(fi, x, fj, y);
                }
            }
            JointType::Fixed => {
                for k in 0..3 {
                    out[k] = point_row(fi, fj, k);
                }
                out[3] = axis_axis_row(fi, z, fj, x);
                out[4] = axis_axis_row(fi, z, fj, y);
                out[5] = axis_axis_row(fi, x, fj, y);
            }
        }
        if self.driver.is_some() {
            let (s, sd) = target.expect("driver target given for a driven joint");
            let n = self.kind.row_labels().len();
            out[n] = match self.kind {
                JointType::Prismatic => {
                    let mut r = sep_axis_row(fi, z, fj);
                    r.phi -= s;
                    r.dt = -sd;
                    r
                }
                JointType::Revolute => {
                    // sin(θ − s) with cos θ = x_i·x_j, sin θ = y_i·x_j.
                    let c = axis_axis_row(fi, x, fj, x);
                    let sn = axis_axis_row(fi, y, fj, x);
                    let (ss, cs) = s.sin_cos();
                    let mut r = combine(cs, &sn, -ss, &c);
                    r.dt = -sd * (cs * c.phi + ss * sn.phi);
                    r
                }
                _ => unreachable!("drivers are refused on joints without a coordinate"),
            };
        }
    }

    /// The joint coordinate, wrapped into (−π, π] for a revolute [m or rad]; 0 for joints without one.
    pub(crate) fn coordinate(&self, fi: &Frame, fj: &Frame) -> f64 {
        match self.kind {
            JointType::Prismatic => (fj.p - fi.p).dot(&fi.axes_w.column(2)),
            JointType::Revolute => {
                let xj = fj.axes_w.column(0);
                xj.dot(&fi.axes_w.column(1)).atan2(xj.dot(&fi.axes_w.column(0)))
            }
            _ => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{BodyId, Marker, Pose};
    use crate::math::exp_so3;
    use nalgebra::{Matrix3, UnitQuaternion};

    fn marker(body: usize, s: [f64; 3], rot: [f64; 3]) -> Marker {
        Marker {
            name: "m".into(),
            body: BodyId::Body(body),
            position: Vector3::from(s),
            axes: exp_so3(&Vector3::from(rot)).to_rotation_matrix().into_inner(),
        }
    }

    /// The analytic Jacobian of every joint kind equals central finite differences of Φ.
    #[test]
    fn jacobians_match_finite_differences() {
        let poses = vec![
            Pose { r: Vector3::new(0.1, 0.2, -0.3), q: UnitQuaternion::from_euler_angles(0.3, -0.2, 0.9) },
            Pose { r: Vector3::new(-0.4, 0.5, 0.6), q: UnitQuaternion::from_euler_angles(-0.7, 0.4, 0.1) },
        ];
        let mi = marker(0, [0.3, -0.1, 0.2], [0.2, 0.1, -0.4]);
        let mj = marker(1, [-0.2, 0.25, 0.1], [-0.3, 0.5, 0.2]);
        let drivers = [None, Some(Driver { speed: 1.0, ramp: None, initial: None })];
        for (kind, _) in JointType::ALL {
            for drv in drivers.iter() {
                if drv.is_some() && !kind.has_coordinate() {
                    continue;
                }
                let jt = Joint { name: "j".into(), kind, i: 0, j: 1, driver: drv.clone() };
                let n = jt.n_rows();
                let eval = |p: &[Pose]| {
                    let mut out = vec![Row::default(); n];
                    jt.eval(&Frame::of(&mi, p), &Frame::of(&mj, p), Some((0.3, 0.7)), &mut out);
                    out
                };
                let base = eval(&poses);
                for b in 0..2 {
                    for k in 0..6 {
                        let pert = |e: f64| {
                            let mut p = poses.clone();
                            if k < 3 {
                                p[b].r[k] += e;
                            } else {
                                let mut d = Vector3::zeros();
                                d[k - 3] = e;
                                p[b].q *= exp_so3(&d);
                            }
                            eval(&p)
                        };
                        let (hi, lo) = (pert(1e-6), pert(-1e-6));
                        for r in 0..n {
                            let fd = (hi[r].phi - lo[r].phi) / 2e-6;
                            let an = if b == 0 { base[r].di[k] } else { base[r].dj[k] };
                            assert!((fd - an).abs() < 1e-7, "{kind:?} row {r} body {b} dof {k}: fd {fd} analytic {an}");
                        }
                    }
                }
            }
        }
        let _ = Matrix3::<f64>::identity();
    }

    #[test]
    fn step5_and_its_integral() {
        assert_eq!(step5(0.5, 0.0, 0.0, 1.0, 2.0), 1.0);
        let d = Driver { speed: 1.0, ramp: Some((1.0, 3.0)), initial: None };
        // Midpoint-rule integral of r over [0, 4] equals G(4) = 1 + 1 = 2.
        let n = 40_000;
        let h = 4.0 / n as f64;
        let integral: f64 = (0..n).map(|k| d.profile((k as f64 + 0.5) * h).1 * h).sum();
        assert!((integral - d.profile(4.0).0).abs() < 1e-8);
        assert!((d.profile(4.0).0 - 2.0).abs() < 1e-14);
        let (_, r1, _) = d.profile(2.0 + 1e-6);
        let (_, r0, rd) = d.profile(2.0 - 1e-6);
        assert!(((r1 - r0) / 2e-6 - rd).abs() < 1e-6);
    }
}
