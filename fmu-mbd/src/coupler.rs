//! Couplers: algebraic constraints between the coordinates of two joints (Adams COUPLER in its
//! displacement form), c_out − off_out = f(c_in − off_in), one row
//!
//! ```text
//!   Φ = (c_out − off_out) − f(c_in − off_in),   ∂Φ = ∂c_out − f'(c_in − off_in) ∂c_in
//! ```
//!
//! with c a revolute angle [rad] (unwrapped) or a prismatic translation [m]. Constant-ratio laws
//! f(x) = r x: gear pair (r = ∓D_in/D_out for an external/internal mesh), chain or belt between
//! sprockets (r = +D_in/D_out), rack and pinion (revolute in, prismatic out: r = pitch radius
//! [m/rad]) and a plain ratio. Non-circular gears: f(x) = y_0 + (Δ/P)(x − x_0) + p(x), where the
//! table (x_k, y_k) covers one input period P = x_n − x_0 with output advance Δ = y_n − y_0 and p
//! is the periodic cubic spline through the residuals y_k − y_0 − (Δ/P)(x_k − x_0): the output
//! angle repeats every input turn, with a smooth ratio f'.
//!
//! The multiplier λ acts on both joints: generalized force +λ f' on the input coordinate and −λ
//! on the output one (so T_in ċ_in + T_out ċ_out = 0: the ideal coupler is workless and the
//! torque ratio T_in/T_out = −f'). Loss as an efficiency η ∈ (0, 1]: when power flows forward
//! (the output receives power, −λ ċ_out > 0) the force on the driven (output) side is scaled by
//! η; when it flows backward the input side's is. The kinematics stay exact (the row itself is
//! unchanged); only the force Jacobian Gᵀ differs from Bᵀ. The flow direction is decided from λ
//! and the velocities at the end of each step and held over the next (a lagged switch keeps the
//! Newton iteration smooth); it starts forward.
//!
//! Velocity form (Adams GEAR): instead of the displacement law, the velocities of the
//! common-velocity (CV) point P (origin of the `cv` marker, fixed on the carrier, the body that
//! holds marker i of both joints) taken as a point of each gear are equal along the CV marker's
//! z axis u:
//!
//! ```text
//!   g = (v_P|j_out − v_P|i_out)·u − (v_P|j_in − v_P|i_in)·u = a_out ċ_out − a_in ċ_in = 0
//! ```
//!
//! with v_P|b = v_b + ω_b × (P − r_b) the velocity of P moving with body b, and the levers
//! a = (z_i × (P − p_i))·u for a revolute (axis z_i through p_i), a = z_i·u for a prismatic.
//! The ratio ċ_out/ċ_in = a_in/a_out follows from where the CV marker is (at the pitch point of
//! gears of pitch radii r_in, r_out with u along the common tangent it is ∓r_in/r_out), as in
//! Adams. The row is linear in the velocities, its Jacobian ∂g/∂v is the row's `d` (with Φ = 0:
//! it has no position form), and the integrator imposes it on v_{n+1} (see `integrator`), so
//! the velocity ratio holds to the Newton tolerance at every step; the angles follow it to
//! the integration error without a position constraint to hold them (no drift builds up:
//! the algorithmic accelerations' constraint residual decays geometrically). Generalized
//! forces: +λ a_in on the input coordinate, −λ a_out on the output one; efficiency as above.

use nalgebra::Vector3;

use crate::body::Frame;
use crate::curve::Curve;
use crate::joint::{Joint, JointType, Row};

/// The kind of a coupler.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CouplerType {
    /// Two revolutes, constant ratio (gear pair).
    Gear,
    /// Two revolutes, constant positive ratio (chain or belt between sprockets).
    Chain,
    /// Revolute in (pinion), prismatic out (rack): s = r θ.
    RackPinion,
    /// Any two coordinate joints, constant ratio.
    Ratio,
    /// Two revolutes, output angle a periodic spline law of the input angle.
    NonCircular,
}

impl CouplerType {
    /// Every kind with its name in the model file.
    pub const ALL: [(CouplerType, &'static str); 5] = [
        (Self::Gear, "gear"),
        (Self::Chain, "chain"),
        (Self::RackPinion, "rack_pinion"),
        (Self::Ratio, "ratio"),
        (Self::NonCircular, "noncircular"),
    ];

    /// The name in the model file.
    pub fn as_str(self) -> &'static str {
        Self::ALL.iter().find(|(k, _)| *k == self).map(|(_, n)| *n).unwrap_or("?")
    }

    /// Parses a model-file name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.iter().find(|(_, n)| *n == s).map(|(k, _)| *k)
    }
}

/// The law c_out = f(c_in) of a coupler (relative to the offsets).
#[derive(Clone, Debug, PartialEq)]
pub enum CouplerLaw {
    /// f(x) = ratio · x [output unit per input unit].
    Linear(f64),
    /// f(x) = y0 + slope (x − x0) + p(x), p a periodic spline.
    Periodic {
        /// First table abscissa [rad].
        x0: f64,
        /// First table value [rad].
        y0: f64,
        /// Mean ratio Δ/P.
        slope: f64,
        /// The periodic residual p(x).
        residual: Curve,
    },
}

impl CouplerLaw {
    /// A non-circular law from a table over one input period.
    pub fn periodic(x: Vec<f64>, y: Vec<f64>) -> Result<Self, String> {
        if x.len() != y.len() || x.len() < 4 {
            return Err(format!("needs at least 4 points (x, y), has {}", x.len().min(y.len())));
        }
        let n = x.len() - 1;
        let (x0, y0) = (x[0], y[0]);
        let p = x[n] - x0;
        if p.is_nan() || p <= 0.0 {
            return Err("the input abscissas must increase over one period".into());
        }
        let slope = (y[n] - y0) / p;
        let res: Vec<f64> = x.iter().zip(&y).map(|(&a, &b)| b - y0 - slope * (a - x0)).collect();
        let residual = Curve::periodic(x, res)?;
        Ok(Self::Periodic { x0, y0, slope, residual })
    }

    /// f(x) and f'(x).
    pub fn eval(&self, x: f64) -> (f64, f64) {
        match self {
            Self::Linear(r) => (r * x, *r),
            Self::Periodic { x0, y0, slope, residual } => {
                let (p, dp, _) = residual.eval(x);
                (y0 + slope * (x - x0) + p, slope + dp)
            }
        }
    }
}

/// A coupler between the coordinates of two joints.
#[derive(Clone, Debug, PartialEq)]
pub struct Coupler {
    /// Unique name.
    pub name: String,
    /// Kind.
    pub kind: CouplerType,
    /// Index of the input joint in [`crate::Model::joints`].
    pub input: usize,
    /// Index of the output joint.
    pub output: usize,
    /// The law.
    pub law: CouplerLaw,
    /// Input coordinate at which the law's argument is 0 [m or rad].
    pub offset_in: f64,
    /// Output coordinate at which the law's value is 0 [m or rad].
    pub offset_out: f64,
    /// Efficiency η ∈ (0, 1].
    pub efficiency: f64,
    /// Velocity form (Adams GEAR): index of the common-velocity marker in
    /// [`crate::Model::markers`] (on the carrier); `None` for the displacement form. In the
    /// velocity form `law` holds the ratio at the assembled pose (for reports only) and the
    /// offsets are unused.
    pub cv: Option<usize>,
}

/// Adds sign · (velocity of the point P moving with the body of each frame)·u to the row's
/// slot given with it: per body [u; Rᵀ((P − r_b) × u)] (ω in body axes).
fn add_point_velocity(out: &mut Row, slots: [(usize, &Frame, f64); 2], p: &Vector3<f64>, u: &Vector3<f64>) {
    for (s, f, sign) in slots {
        if f.body.is_some() {
            let com = f.p - f.rot * f.s;
            let w = f.rot.transpose() * (p - com).cross(u);
            for k in 0..3 {
                out.d[s][k] += sign * u[k];
                out.d[s][3 + k] += sign * w[k];
            }
        }
    }
}

/// Lever a of a joint coordinate at the CV point P along u: the rate of (v_P|j − v_P|i)·u per
/// unit joint rate [m/rad for a revolute, 1 for a prismatic].
fn lever(joint: &Joint, fi: &Frame, p: &Vector3<f64>, u: &Vector3<f64>) -> f64 {
    let z = fi.axes_w.column(2).into_owned();
    match joint.kind {
        JointType::Prismatic => z.dot(u),
        _ => z.cross(&(p - fi.p)).dot(u),
    }
}

impl Coupler {
    /// The row at the joints' frames (input i, j; output i, j), the revolute angles unwrapped
    /// next to `refs` (input, output) [rad].
    pub(crate) fn eval(&self, joints: &[Joint], f: [&Frame; 4], refs: (f64, f64)) -> Row {
        let cin = joints[self.input].coordinate_row(f[0], f[1], refs.0);
        let cout = joints[self.output].coordinate_row(f[2], f[3], refs.1);
        let (fv, fd) = self.law.eval(cin.phi - self.offset_in);
        let mut r = Row { phi: cout.phi - self.offset_out - fv, ..Row::default() };
        for k in 0..6 {
            r.d[0][k] = -fd * cin.d[0][k];
            r.d[1][k] = -fd * cin.d[1][k];
            r.d[2][k] = cout.d[0][k];
            r.d[3][k] = cout.d[1][k];
        }
        r
    }

    /// The row g = ∂g/∂v · v of the velocity form (Φ = 0, `d` = ∂g/∂v) at the joints' frames
    /// (input i, j; output i, j) and the CV marker's frame.
    pub(crate) fn eval_velocity(&self, f: [&Frame; 4], cv: &Frame) -> Row {
        let p = cv.p;
        let u = cv.axes_w.column(2).into_owned();
        let mut r = Row::default();
        add_point_velocity(&mut r, [(0, f[0], 1.0), (1, f[1], -1.0)], &p, &u);
        add_point_velocity(&mut r, [(2, f[2], -1.0), (3, f[3], 1.0)], &p, &u);
        r
    }

    /// The levers (a_in, a_out) of the velocity form at the input's and output's marker-i
    /// frames and the CV frame; ċ_out/ċ_in = a_in/a_out.
    pub(crate) fn levers(&self, joints: &[Joint], fi_in: &Frame, fi_out: &Frame, cv: &Frame) -> (f64, f64) {
        let u = cv.axes_w.column(2).into_owned();
        (lever(&joints[self.input], fi_in, &cv.p, &u), lever(&joints[self.output], fi_out, &cv.p, &u))
    }

    /// The ratio f' at input coordinate `c_in`.
    pub fn ratio_at(&self, c_in: f64) -> f64 {
        self.law.eval(c_in - self.offset_in).1
    }

    /// Force scales of the four slots for power flow `forward` (see the module header).
    pub(crate) fn scales(&self, forward: bool) -> [f64; 4] {
        let e = self.efficiency;
        if forward {
            [1.0, 1.0, e, e]
        } else {
            [e, e, 1.0, 1.0]
        }
    }
}
