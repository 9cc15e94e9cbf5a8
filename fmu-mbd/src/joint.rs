//! Joints as holonomic algebraic constraints Φ(q, t) = 0 between a marker i (base) and a marker
//! j (follower), with their analytic Jacobian in the integrator's tangent coordinates
//! (translation of the centre of mass in the world frame, rotation increment in body axes), the
//! joint coordinates (revolute angle, prismatic translation) with their Jacobians, and the
//! driver row s_joint(q) − s(t) = 0 of a driven joint (see `driver`).
//!
//! Conventions (as in Adams): the joint axis is the z axis of marker i; d = p_j − p_i.
//! - revolute: origins coincide and z_j ∥ z_i (5 rows); coordinate: angle of x_j from x_i about z_i [rad];
//! - prismatic: same orientation, translation along z_i (5 rows); coordinate: d·z_i [m];
//! - cylindrical: z axes on one line, free rotation about and translation along it (4 rows);
//! - fixed: same origin and orientation (6 rows); spherical: same origin (3 rows);
//! - universal (Hooke): same origin and z_i ⊥ z_j, the cross-pin axes fixed in each yoke (4 rows);
//! - planar: p_j in the xy plane of i and z_j ∥ z_i, rotation about z_i (3 rows);
//! - inplane (Adams JPRIM): p_j in the xy plane of i (1 row: d·z_i = 0);
//! - inline (Adams JPRIM): p_j on the z axis of i (2 rows: d·x_i = d·y_i = 0).
//!
//! Orientation rows are dot products of unit axes: u·w = 0 for perpendicular axes.

use nalgebra::Vector3;

use crate::body::Frame;
pub use crate::driver::{step, step5, Driver, MotionFn, Prescribed, Shape};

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
    /// Common origin with the z axes kept perpendicular (4 constraints).
    Universal,
    /// Motion in the xy plane of marker i with rotation about z_i (3 constraints).
    Planar,
    /// The origin of j stays in the xy plane of i (1 constraint).
    Inplane,
    /// The origin of j stays on the z axis of i (2 constraints).
    Inline,
}

impl JointType {
    /// Every kind with its name in the model file.
    pub const ALL: [(JointType, &'static str); 9] = [
        (Self::Revolute, "revolute"),
        (Self::Prismatic, "prismatic"),
        (Self::Fixed, "fixed"),
        (Self::Spherical, "spherical"),
        (Self::Cylindrical, "cylindrical"),
        (Self::Universal, "universal"),
        (Self::Planar, "planar"),
        (Self::Inplane, "inplane"),
        (Self::Inline, "inline"),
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
            Self::Universal => &["point x", "point y", "point z", "z_i.z_j"],
            Self::Planar => &["z_i.d", "z_i.x_j", "z_i.y_j"],
            Self::Inplane => &["z_i.d"],
            Self::Inline => &["x_i.d", "y_i.d"],
        }
    }

    /// Whether the joint has a scalar coordinate (and so may carry a driver or a coupler).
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

/// One scalar constraint row: value, partials with respect to the tangent coordinates (3
/// translations world, 3 rotations body axes) of up to four bodies, in the slots given by the
/// row's layout (joints: slot 0 = body of marker i, slot 1 = body of marker j; couplers: slots
/// 0, 1 = the input joint's, 2, 3 = the output joint's), and ∂Φ/∂t.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Row {
    pub phi: f64,
    pub d: [[f64; 6]; 4],
    pub dt: f64,
}

fn pack(t: Vector3<f64>, r: Vector3<f64>) -> [f64; 6] {
    [t.x, t.y, t.z, r.x, r.y, r.z]
}

/// A row over the two bodies of a joint (slots 0 and 1), the compact form used inside this
/// file; `put` copies it into a [`Row`] (whose slots 2 and 3 joints never write: they stay zero).
#[derive(Clone, Copy, Debug, Default)]
struct Row2 {
    phi: f64,
    d: [[f64; 6]; 2],
    dt: f64,
}

fn row2(phi: f64, di: [f64; 6], dj: [f64; 6]) -> Row2 {
    Row2 { phi, d: [di, dj], dt: 0.0 }
}

#[inline]
fn put(out: &mut Row, r: Row2) {
    out.phi = r.phi;
    out.d[0] = r.d[0];
    out.d[1] = r.d[1];
    out.dt = r.dt;
}

impl Row2 {
    fn full(self) -> Row {
        let mut r = Row::default();
        put(&mut r, self);
        r
    }
}

/// Row k of p_j − p_i.
fn point_row(fi: &Frame, fj: &Frame, k: usize) -> Row2 {
    let e = Vector3::ith(k, 1.0);
    row2(
        fj.p[k] - fi.p[k],
        pack(-e, -fi.s.cross(&(fi.rot.transpose() * e))),
        pack(e, fj.s.cross(&(fj.rot.transpose() * e))),
    )
}

/// Row u·w, u = axis `a` of marker i, w = axis `b` of marker j.
fn axis_axis_row(fi: &Frame, a: usize, fj: &Frame, b: usize) -> Row2 {
    let u = fi.axes_w.column(a).into_owned();
    let w = fj.axes_w.column(b).into_owned();
    let ab = fi.axes_b.column(a).into_owned();
    let bb = fj.axes_b.column(b).into_owned();
    row2(
        u.dot(&w),
        pack(Vector3::zeros(), ab.cross(&(fi.rot.transpose() * w))),
        pack(Vector3::zeros(), bb.cross(&(fj.rot.transpose() * u))),
    )
}

/// Row d·u, d = p_j − p_i, u = axis `a` of marker i.
fn sep_axis_row(fi: &Frame, a: usize, fj: &Frame) -> Row2 {
    let u = fi.axes_w.column(a).into_owned();
    let ab = fi.axes_b.column(a).into_owned();
    let d = fj.p - fi.p;
    row2(
        d.dot(&u),
        pack(-u, ab.cross(&(fi.s + fi.rot.transpose() * d))),
        pack(u, fj.s.cross(&(fj.rot.transpose() * u))),
    )
}

fn combine(ca: f64, a: &Row2, cb: f64, b: &Row2) -> Row2 {
    let mut r = Row2 { phi: ca * a.phi + cb * b.phi, dt: ca * a.dt + cb * b.dt, ..Row2::default() };
    for s in 0..2 {
        for k in 0..6 {
            r.d[s][k] = ca * a.d[s][k] + cb * b.d[s][k];
        }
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
                    put(&mut out[k], point_row(fi, fj, k));
                }
            }
            JointType::Revolute => {
                for k in 0..3 {
                    put(&mut out[k], point_row(fi, fj, k));
                }
                put(&mut out[3], axis_axis_row(fi, z, fj, x));
                put(&mut out[4], axis_axis_row(fi, z, fj, y));
            }
            JointType::Cylindrical | JointType::Prismatic => {
                put(&mut out[0], sep_axis_row(fi, x, fj));
                put(&mut out[1], sep_axis_row(fi, y, fj));
                put(&mut out[2], axis_axis_row(fi, z, fj, x));
                put(&mut out[3], axis_axis_row(fi, z, fj, y));
                if self.kind == JointType::Prismatic {
                    put(&mut out[4], axis_axis_row(fi, x, fj, y));
                }
            }
            JointType::Fixed => {
                for k in 0..3 {
                    put(&mut out[k], point_row(fi, fj, k));
                }
                put(&mut out[3], axis_axis_row(fi, z, fj, x));
                put(&mut out[4], axis_axis_row(fi, z, fj, y));
                put(&mut out[5], axis_axis_row(fi, x, fj, y));
            }
            JointType::Universal => {
                for k in 0..3 {
                    put(&mut out[k], point_row(fi, fj, k));
                }
                put(&mut out[3], axis_axis_row(fi, z, fj, z));
            }
            JointType::Planar => {
                put(&mut out[0], sep_axis_row(fi, z, fj));
                put(&mut out[1], axis_axis_row(fi, z, fj, x));
                put(&mut out[2], axis_axis_row(fi, z, fj, y));
            }
            JointType::Inplane => put(&mut out[0], sep_axis_row(fi, z, fj)),
            JointType::Inline => {
                put(&mut out[0], sep_axis_row(fi, x, fj));
                put(&mut out[1], sep_axis_row(fi, y, fj));
            }
        }
        if self.driver.is_some() {
            let (s, sd) = target.expect("driver target given for a driven joint");
            let n = self.kind.row_labels().len();
            let r = match self.kind {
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
            put(&mut out[n], r);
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

    /// The joint coordinate as a row (value and Jacobian in slots 0 and 1): d·z_i for a
    /// prismatic; for a revolute θ = atan2(y_i·x_j, x_i·x_j), unwrapped next to `reference`
    /// [rad], with dθ = (c ds − s dc)/(c² + s²).
    pub(crate) fn coordinate_row(&self, fi: &Frame, fj: &Frame, reference: f64) -> Row {
        match self.kind {
            JointType::Prismatic => sep_axis_row(fi, 2, fj).full(),
            JointType::Revolute => {
                let c = axis_axis_row(fi, 0, fj, 0);
                let s = axis_axis_row(fi, 1, fj, 0);
                let n2 = c.phi * c.phi + s.phi * s.phi;
                let mut r = combine(c.phi / n2, &s, -s.phi / n2, &c).full();
                let raw = s.phi.atan2(c.phi);
                r.phi = reference + crate::math::wrap_angle(raw - reference);
                r
            }
            _ => Row::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{BodyId, Marker, Pose};
    use crate::math::exp_so3;
    use nalgebra::UnitQuaternion;

    fn marker(body: usize, s: [f64; 3], rot: [f64; 3]) -> Marker {
        Marker {
            name: "m".into(),
            body: BodyId::Body(body),
            position: Vector3::from(s),
            axes: exp_so3(&Vector3::from(rot)).to_rotation_matrix().into_inner(),
        }
    }

    fn perturbed(poses: &[Pose], b: usize, k: usize, e: f64) -> Vec<Pose> {
        let mut p = poses.to_vec();
        if k < 3 {
            p[b].r[k] += e;
        } else {
            let mut d = Vector3::zeros();
            d[k - 3] = e;
            p[b].q *= exp_so3(&d);
        }
        p
    }

    fn poses() -> Vec<Pose> {
        vec![
            Pose { r: Vector3::new(0.1, 0.2, -0.3), q: UnitQuaternion::from_euler_angles(0.3, -0.2, 0.9) },
            Pose { r: Vector3::new(-0.4, 0.5, 0.6), q: UnitQuaternion::from_euler_angles(-0.7, 0.4, 0.1) },
        ]
    }

    /// The analytic Jacobian of every joint kind equals central finite differences of Φ.
    #[test]
    fn jacobians_match_finite_differences() {
        let poses = poses();
        let mi = marker(0, [0.3, -0.1, 0.2], [0.2, 0.1, -0.4]);
        let mj = marker(1, [-0.2, 0.25, 0.1], [-0.3, 0.5, 0.2]);
        let drivers = [None, Some(Driver::constant_speed(1.0, None, None))];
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
                        let (hi, lo) = (eval(&perturbed(&poses, b, k, 1e-6)), eval(&perturbed(&poses, b, k, -1e-6)));
                        for r in 0..n {
                            let fd = (hi[r].phi - lo[r].phi) / 2e-6;
                            let an = base[r].d[b][k];
                            assert!((fd - an).abs() < 1e-7, "{kind:?} row {r} body {b} dof {k}: fd {fd} analytic {an}");
                        }
                    }
                }
            }
        }
    }

    /// The coordinate rows' Jacobians equal finite differences of the coordinates.
    #[test]
    fn coordinate_jacobians_match_finite_differences() {
        let poses = poses();
        let mi = marker(0, [0.3, -0.1, 0.2], [0.2, 0.1, -0.4]);
        let mj = marker(1, [-0.2, 0.25, 0.1], [-0.3, 0.5, 0.2]);
        for kind in [JointType::Revolute, JointType::Prismatic] {
            let jt = Joint { name: "j".into(), kind, i: 0, j: 1, driver: None };
            let coord = |p: &[Pose]| jt.coordinate_row(&Frame::of(&mi, p), &Frame::of(&mj, p), 10.0).phi;
            let base = jt.coordinate_row(&Frame::of(&mi, &poses), &Frame::of(&mj, &poses), 10.0);
            if kind == JointType::Revolute {
                assert!((base.phi - 10.0).abs() <= std::f64::consts::PI);
            }
            for b in 0..2 {
                for k in 0..6 {
                    let fd = (coord(&perturbed(&poses, b, k, 1e-6)) - coord(&perturbed(&poses, b, k, -1e-6))) / 2e-6;
                    assert!(
                        (fd - base.d[b][k]).abs() < 1e-7,
                        "{kind:?} body {b} dof {k}: fd {fd} analytic {}",
                        base.d[b][k]
                    );
                }
            }
        }
    }
}
