//! Time integration in absolute coordinates on the Lie group (R³ × SO(3))ᴺ: per body the
//! position of the centre of mass (world) and the orientation (unit quaternion), velocities
//! v = [ṙ (world); ω (body axes)]. The index-3 DAE
//!
//! ```text
//!   M v̇ − Q(q, v, t) + B(q)ᵀ λ = 0,   Φ(q, t) = 0,   M = diag(m I, J)
//! ```
//!
//! is solved by the Lie-group generalized-α method (Arnold & Brüls, Multibody Syst. Dyn. 18
//! (2007) 185–202; Brüls, Cardona & Arnold, Mech. Mach. Theory 48 (2012) 121–137) with the
//! Chung–Hulbert parameters from the spectral radius ρ∞:
//! α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ − α_m + α_f, β = ¼ (γ + ½)²:
//!
//! ```text
//!   q_{n+1} = q_n ∘ exp(h Δ),  Δ = v_n + h (½ − β) a_n + h β a_{n+1}
//!   v_{n+1} = v_n + h (1 − γ) a_n + h γ a_{n+1}
//!   (1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) v̇_{n+1} + α_f v̇_n
//! ```
//!
//! where ∘ exp adds the translation and right-multiplies the quaternion by the exponential of
//! the body-axes rotation vector (then renormalizes). Newton iterates on (v̇_{n+1}, λ_{n+1}) with
//! the constraint rows scaled by 1/β', β' = h² β (1 − α_f)/(1 − α_m), so the iteration matrix
//!
//! ```text
//!   [ M + γ' C + β' K T    Bᵀ ]      K = −∂(Q − Bᵀλ)/∂q,  C = −∂Q/∂v  (finite differences)
//!   [ B T                   0 ]      T = tangent operator of exp at h Δ
//! ```
//!
//! (γ' = h γ (1 − α_f)/(1 − α_m)) stays well conditioned for small h. Modified Newton: the
//! matrix is kept from step to step of the same size and rebuilt when the iteration contracts
//! slowly (θ > 0.25) or needs more than four corrections; it is part of the saved state, so a
//! restored run makes the same choices and continues bit-identically. The predictor
//! extrapolates v̇ and λ linearly from the two last steps. Redundant rows are left out (see
//! `dof`); a singular matrix falls back to an SVD least-squares solve. Numerical dissipation
//! acts on the high frequencies only (ρ∞ < 1 also damps the spurious oscillation of the
//! index-3 multipliers; ρ∞ = 1 can let them grow and is not recommended).
//!
//! Before each communication step, `reconcile` shifts v̇_n, a_n and λ_n to the inputs just
//! set, so a load held constant over the step gives its full impulse.

use nalgebra::{DMatrix, DVector, Vector3, SVD};
use serde::{Deserialize, Serialize};

use crate::body::Pose;
use crate::constraint::{Constraints, DriveState};
use crate::error::MbdError;
use crate::force::{applied_forces, ExternalLoad};
use crate::joint::Row;
use crate::linalg::DenseLu;
use crate::math::{exp_so3, tangent_so3};
use crate::model::Model;

/// The complete integrator state; serializable so a saved state continues bit-identically.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Time [s].
    pub time: f64,
    /// Pose of every body.
    pub poses: Vec<Pose>,
    /// Velocities per body: ṙ world [m/s], ω body axes [rad/s].
    pub vel: Vec<f64>,
    /// Accelerations v̇ per body [m/s2, rad/s2].
    pub acc: Vec<f64>,
    /// Algorithmic accelerations a of generalized-α.
    pub alg: Vec<f64>,
    /// Lagrange multipliers, one per constraint row (0 for redundant rows).
    pub lambda: Vec<f64>,
    /// Accelerations and multipliers of the step before, with its size [s], for the
    /// linear-extrapolation predictor of the Newton iteration.
    pub previous: Option<(f64, Vec<f64>, Vec<f64>)>,
    /// External loads per body.
    pub ext: Vec<ExternalLoad>,
    /// Driver reference points per joint.
    pub drives: Vec<DriveState>,
    /// Unwrapped revolute angles per joint [rad] (0 for other joints).
    pub angles: Vec<f64>,
    /// Internal steps taken.
    pub steps: u64,
    /// Newton iterations taken.
    pub iterations: u64,
    /// Newton iteration matrices built.
    pub matrix_builds: u64,
    /// The last Newton iteration matrix and the step size it was built for; reused by the next
    /// step of the same size while the iteration contracts well (part of the state so that a
    /// restored run makes the same choices).
    pub newton: Option<NewtonMatrix>,
}

/// A Newton iteration matrix kept between steps.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NewtonMatrix {
    /// Step size it was built for [s].
    pub h: f64,
    /// The matrix.
    pub matrix: DMatrix<f64>,
}

/// Generalized-α coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenAlpha {
    /// α_m.
    pub am: f64,
    /// α_f.
    pub af: f64,
    /// β.
    pub beta: f64,
    /// γ.
    pub gamma: f64,
}

impl GenAlpha {
    /// Chung–Hulbert coefficients for spectral radius ρ∞ ∈ [0, 1].
    pub fn new(rho_inf: f64) -> Self {
        let am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let af = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 - am + af;
        Self { am, af, beta: 0.25 * (gamma + 0.5) * (gamma + 0.5), gamma }
    }
}

/// The model with its row layout and independent rows: what a step needs besides the state.
pub(crate) struct Ctx<'a> {
    pub model: &'a Model,
    pub cons: &'a Constraints,
    pub active: &'a [usize],
}

/// q ∘ exp(incr) for every body.
pub(crate) fn retract_into(base: &[Pose], incr: &[f64], out: &mut Vec<Pose>) {
    out.clear();
    for (b, p) in base.iter().enumerate() {
        let d = &incr[6 * b..6 * b + 6];
        let mut q = p.q * exp_so3(&Vector3::new(d[3], d[4], d[5]));
        q.renormalize();
        out.push(Pose { r: p.r + Vector3::new(d[0], d[1], d[2]), q });
    }
}

/// out = M x.
pub(crate) fn mass_times(model: &Model, x: &[f64], out: &mut [f64]) {
    for (b, body) in model.bodies.iter().enumerate() {
        let w = body.inertia * Vector3::new(x[6 * b + 3], x[6 * b + 4], x[6 * b + 5]);
        for k in 0..3 {
            out[6 * b + k] = body.mass * x[6 * b + k];
            out[6 * b + 3 + k] = w[k];
        }
    }
}

/// The block-diagonal mass matrix.
pub(crate) fn mass_matrix(model: &Model) -> DMatrix<f64> {
    let nv = 6 * model.bodies.len();
    let mut m = DMatrix::zeros(nv, nv);
    for (b, body) in model.bodies.iter().enumerate() {
        for k in 0..3 {
            m[(6 * b + k, 6 * b + k)] = body.mass;
            for l in 0..3 {
                m[(6 * b + 3 + k, 6 * b + 3 + l)] = body.inertia[(k, l)];
            }
        }
    }
    m
}

/// Solves the saddle-point system [A Bᵀ; Bc 0] [x; y] = [f; g] (Bc = B when `bc` is None).
pub(crate) fn saddle_solve(a: &DMatrix<f64>, b: &DMatrix<f64>, bc: Option<&DMatrix<f64>>, f: &DVector<f64>, g: &DVector<f64>, what: &str, time: f64) -> Result<DVector<f64>, MbdError> {
    let (n, m) = (a.nrows(), b.nrows());
    let mut k = DMatrix::zeros(n + m, n + m);
    k.view_mut((0, 0), (n, n)).copy_from(a);
    k.view_mut((0, n), (n, m)).copy_from(&b.transpose());
    k.view_mut((n, 0), (m, n)).copy_from(bc.unwrap_or(b));
    let mut rhs = DVector::zeros(n + m);
    rhs.rows_mut(0, n).copy_from(f);
    rhs.rows_mut(n, m).copy_from(g);
    crate::linalg::solve(k, &rhs, what, time)
}

/// A factorization of the Newton matrix (LU, or SVD when singular); derived from
/// [`State::newton`], so recomputing it after a restore gives the same bits.
pub(crate) enum Factor {
    Lu(DenseLu),
    Svd(SVD<f64, nalgebra::Dyn, nalgebra::Dyn>),
}

impl std::fmt::Debug for Factor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Factor::Lu(_) => "Factor::Lu",
            Factor::Svd(_) => "Factor::Svd",
        })
    }
}

impl Factor {
    fn new(k: DMatrix<f64>) -> Self {
        match DenseLu::new(&k) {
            Some(lu) => Factor::Lu(lu),
            None => Factor::Svd(k.svd(true, true)),
        }
    }

    fn solve(&self, r: &DVector<f64>) -> Option<DVector<f64>> {
        let x = match self {
            Factor::Lu(lu) => lu.solve(r),
            Factor::Svd(s) => s.solve(r, 1e-12 * s.singular_values.max().max(f64::MIN_POSITIVE)).ok()?,
        };
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

/// A Newton iterate of a step: configuration, velocities, time [s], multipliers, the
/// constraint rows evaluated there and the increment h Δ of the retraction.
struct Iterate<'a> {
    poses: &'a [Pose],
    vel: &'a [f64],
    t: f64,
    lambda: &'a [f64],
    rows: &'a [Row],
    incr: &'a [f64],
}

/// The generalized forces Q − Bᵀλ at `poses` with the velocities, time and multipliers of `at`.
fn net_force(ctx: &Ctx, st: &State, at: &Iterate, poses: &[Pose], rows: &mut Vec<Row>, out: &mut [f64]) {
    applied_forces(ctx.model, poses, at.vel, at.t, &st.ext, out);
    ctx.cons.eval(ctx.model, poses, at.t, &st.drives, rows);
    let mut bl = vec![0.0; out.len()];
    ctx.cons.add_bt_lambda(rows, at.lambda, &mut bl);
    for (o, b) in out.iter_mut().zip(&bl) {
        *o -= b;
    }
}

/// The Newton iteration matrix at an iterate, with β' = `hb` and γ' = `hg`.
fn newton_matrix(ctx: &Ctx, st: &State, at: &Iterate, hb: f64, hg: f64) -> DMatrix<f64> {
    let (poses, vel, t, rows, incr) = (at.poses, at.vel, at.t, at.rows, at.incr);
    let model = ctx.model;
    let nb = model.bodies.len();
    let nv = 6 * nb;
    let na = ctx.active.len();
    let mut rows2 = Vec::new();
    let mut base = vec![0.0; nv];
    net_force(ctx, st, at, poses, &mut rows2, &mut base);
    let mut k = DMatrix::zeros(nv, nv);
    let mut pert = poses.to_vec();
    let mut f2 = vec![0.0; nv];
    for b in 0..nb {
        for c in 0..6 {
            let eps = if c < 3 { 1e-7 * poses[b].r[c].abs().max(1.0) } else { 1e-7 };
            pert[b] = poses[b];
            if c < 3 {
                pert[b].r[c] += eps;
            } else {
                let mut d = Vector3::zeros();
                d[c - 3] = eps;
                pert[b].q = poses[b].q * exp_so3(&d);
            }
            net_force(ctx, st, at, &pert, &mut rows2, &mut f2);
            for r in 0..nv {
                k[(r, 6 * b + c)] = -(f2[r] - base[r]) / eps;
            }
            pert[b] = poses[b];
        }
    }
    // Damping: only the applied forces depend on v.
    let mut q0 = vec![0.0; nv];
    applied_forces(model, poses, vel, t, &st.ext, &mut q0);
    let mut cmat = DMatrix::zeros(nv, nv);
    let mut v2 = vel.to_vec();
    for c in 0..nv {
        let eps = 1e-7 * vel[c].abs().max(1.0);
        v2[c] = vel[c] + eps;
        applied_forces(model, poses, &v2, t, &st.ext, &mut f2);
        for r in 0..nv {
            cmat[(r, c)] = -(f2[r] - q0[r]) / eps;
        }
        v2[c] = vel[c];
    }
    let mut bmat = ctx.cons.jacobian(rows, ctx.active, nb);
    let bt = bmat.transpose();
    // Right-multiply the rotation columns of K and B by the tangent operator.
    for b in 0..nb {
        let tb = tangent_so3(&Vector3::new(incr[6 * b + 3], incr[6 * b + 4], incr[6 * b + 5]));
        let kc = k.columns(6 * b + 3, 3) * tb;
        k.columns_mut(6 * b + 3, 3).copy_from(&kc);
        if na > 0 {
            let bc = bmat.columns(6 * b + 3, 3) * tb;
            bmat.columns_mut(6 * b + 3, 3).copy_from(&bc);
        }
    }
    let a = mass_matrix(model) + cmat * hg + k * hb;
    let mut m = DMatrix::zeros(nv + na, nv + na);
    m.view_mut((0, 0), (nv, nv)).copy_from(&a);
    if na > 0 {
        m.view_mut((0, nv), (nv, na)).copy_from(&bt);
        m.view_mut((nv, 0), (na, nv)).copy_from(&bmat);
    }
    m
}

/// One generalized-α step of size `h` [s]; `factor` caches the factorization of `st.newton`.
pub(crate) fn step(ctx: &Ctx, st: &mut State, factor: &mut Option<Factor>, h: f64) -> Result<(), MbdError> {
    let model = ctx.model;
    let nb = model.bodies.len();
    let nv = 6 * nb;
    let na = ctx.active.len();
    let ga = GenAlpha::new(model.solver.rho_inf);
    let t1 = st.time + h;
    let ka = (1.0 - ga.af) / (1.0 - ga.am);
    let hb = h * h * ga.beta * ka;
    let hg = h * ga.gamma * ka;
    // a_{n+1} = a0 + ka v̇_{n+1}; incr = i0 + h² β a_{n+1}; v = v0 + h γ a_{n+1}.
    let a0: Vec<f64> = (0..nv).map(|k| (ga.af * st.acc[k] - ga.am * st.alg[k]) / (1.0 - ga.am)).collect();
    let i0: Vec<f64> = (0..nv).map(|k| h * st.vel[k] + h * h * (0.5 - ga.beta) * st.alg[k]).collect();
    let w0: Vec<f64> = (0..nv).map(|k| st.vel[k] + h * (1.0 - ga.gamma) * st.alg[k]).collect();

    // Predictor: linear extrapolation of v̇ and λ from the two last steps when they had this
    // size, else the last values.
    let (mut vd, mut lambda) = match &st.previous {
        Some((hp, ap, lp)) if hp.to_bits() == h.to_bits() => (
            st.acc.iter().zip(ap).map(|(a, p)| 2.0 * a - p).collect::<Vec<f64>>(),
            st.lambda.iter().zip(lp).map(|(a, p)| 2.0 * a - p).collect::<Vec<f64>>(),
        ),
        _ => (st.acc.clone(), st.lambda.clone()),
    };
    let mut incr = vec![0.0; nv];
    let mut vel = vec![0.0; nv];
    let mut poses = Vec::with_capacity(nb);
    let kin = |vd: &[f64], incr: &mut [f64], vel: &mut [f64], poses: &mut Vec<Pose>| {
        for k in 0..nv {
            let a = a0[k] + ka * vd[k];
            incr[k] = i0[k] + h * h * ga.beta * a;
            vel[k] = w0[k] + h * ga.gamma * a;
        }
        retract_into(&st.poses, incr, poses);
    };
    let mut rows = Vec::new();
    let mut q = vec![0.0; nv];
    let mut mv = vec![0.0; nv];
    let reusable = st.newton.as_ref().is_some_and(|n| n.h.to_bits() == h.to_bits() && n.matrix.nrows() == nv + na);
    if !reusable {
        st.newton = None;
        *factor = None;
    }
    let mut rebuild = !reusable;
    let mut rebuilt = false;
    let mut err_prev = f64::INFINITY;
    let mut err_last = f64::INFINITY;
    let mut left = 1.0;
    let mut residual;
    let mut converged = false;
    let mut it = 0;
    let mut r = DVector::zeros(nv + na);
    let mut bl = vec![0.0; nv];
    // Force scale for the residual test when the terms cancel (a body at rest): the largest
    // weight, with |g| taken as at least 1 m/s².
    let weight_scale = model.bodies.iter().fold(1e-300f64, |m, b| m.max(b.mass * model.gravity.norm().max(1.0)));
    loop {
        kin(&vd, &mut incr, &mut vel, &mut poses);
        applied_forces(model, &poses, &vel, t1, &st.ext, &mut q);
        ctx.cons.eval(model, &poses, t1, &st.drives, &mut rows);
        mass_times(model, &vd, &mut mv);
        bl.fill(0.0);
        ctx.cons.add_bt_lambda(&rows, &lambda, &mut bl);
        let mut fscale: f64 = weight_scale;
        for k in 0..nv {
            r[k] = -(mv[k] - q[k] + bl[k]);
            fscale = fscale.max(mv[k].abs()).max(q[k].abs()).max(bl[k].abs());
        }
        let mut phimax: f64 = 0.0;
        for (a, &k) in ctx.active.iter().enumerate() {
            r[nv + a] = -rows[k].phi / hb;
            phimax = phimax.max(rows[k].phi.abs());
        }
        let rmax = r.rows(0, nv).amax();
        residual = rmax.max(phimax);
        if !residual.is_finite() {
            break;
        }
        // Converged when the estimated position error left is below newton_tol and the
        // dynamic residual below newton_rtol of the largest force term. The error left after a
        // correction is estimated from the contraction θ of the last two as θ/(1 − θ) |Δ|
        // (Hairer & Wanner, Solving ODEs II, §IV.8). Testing the force residual rather than the
        // acceleration correction keeps the rounding of Φ/β' (noise in the constrained
        // directions only) out of the test, and keeps modified Newton from leaving a bias
        // along the free motion that would accumulate into a phase error.
        if it >= 1 && left * err_last <= model.solver.newton_tol && rmax <= model.solver.newton_rtol * fscale {
            converged = true;
            break;
        }
        if it >= model.solver.max_iterations {
            break;
        }
        it += 1;
        if rebuild {
            let at = Iterate { poses: &poses, vel: &vel, t: t1, lambda: &lambda, rows: &rows, incr: &incr };
            let matrix = newton_matrix(ctx, st, &at, hb, hg);
            *factor = Some(Factor::new(matrix.clone()));
            st.newton = Some(NewtonMatrix { h, matrix });
            st.matrix_builds += 1;
            rebuild = false;
            rebuilt = true;
        } else if factor.is_none() {
            *factor = st.newton.as_ref().map(|n| Factor::new(n.matrix.clone()));
        }
        let Some(dx) = factor.as_ref().and_then(|f| f.solve(&r)) else {
            return Err(MbdError::Singular { what: "Newton matrix".into(), time: t1 });
        };
        let mut dmax: f64 = 0.0;
        for k in 0..nv {
            vd[k] += dx[k];
            dmax = dmax.max(dx[k].abs());
        }
        for (a, &k) in ctx.active.iter().enumerate() {
            lambda[k] += dx[nv + a];
        }
        err_last = hb * dmax;
        if !err_last.is_finite() {
            break;
        }
        let theta = err_last / err_prev;
        left = if it >= 2 && theta < 0.9 { theta / (1.0 - theta) } else { 1.0 };
        // A stale matrix that contracts slowly is rebuilt once per step.
        if !rebuilt && (theta > 0.25 || it >= 4) {
            rebuild = true;
        }
        err_prev = err_last;
    }
    if !converged {
        return Err(MbdError::NewtonFailed { time: t1, residual, iterations: it });
    }
    for k in 0..nv {
        st.alg[k] = a0[k] + ka * vd[k];
    }
    st.poses = poses;
    st.vel = vel;
    st.previous = Some((h, std::mem::take(&mut st.acc), std::mem::take(&mut st.lambda)));
    st.acc = vd;
    st.lambda = lambda;
    st.time = t1;
    st.steps += 1;
    st.iterations += it as u64;
    Ok(())
}

/// Makes the stored accelerations and multipliers consistent with changed inputs (a new
/// external load, a parameter override) before a communication step: with the residual
/// r = Q(q_n, v_n, t_n) − M v̇_n − Bᵀλ_n of the new inputs, solves [M Bᵀ; B 0] [δv̇; δλ] = [r; 0]
/// and shifts v̇_n, the algorithmic a_n and λ_n by it. A load held constant over the step then
/// acts with its full impulse from t_n on; without this, generalized-α would blend the old and
/// new accelerations and give the body a velocity error of order h·ΔF/m at every jump.
pub(crate) fn reconcile(ctx: &Ctx, st: &mut State) -> Result<(), MbdError> {
    let model = ctx.model;
    let nb = model.bodies.len();
    let nv = 6 * nb;
    let mut q = vec![0.0; nv];
    applied_forces(model, &st.poses, &st.vel, st.time, &st.ext, &mut q);
    let mut rows = Vec::new();
    ctx.cons.eval(model, &st.poses, st.time, &st.drives, &mut rows);
    let mut mv = vec![0.0; nv];
    mass_times(model, &st.acc, &mut mv);
    let mut bl = vec![0.0; nv];
    ctx.cons.add_bt_lambda(&rows, &st.lambda, &mut bl);
    let r = DVector::from_iterator(nv, (0..nv).map(|k| q[k] - mv[k] - bl[k]));
    let scale = q.iter().chain(&mv).fold(1e-300f64, |m, x| m.max(x.abs()));
    if r.amax() <= 1e-9 * scale {
        return Ok(());
    }
    let m = mass_matrix(model);
    let b = ctx.cons.jacobian(&rows, ctx.active, nb);
    let x = saddle_solve(&m, &b, None, &r, &DVector::zeros(ctx.active.len()), "load-change correction", st.time)?;
    for k in 0..nv {
        st.acc[k] += x[k];
        st.alg[k] += x[k];
    }
    for (a, &k) in ctx.active.iter().enumerate() {
        st.lambda[k] += x[nv + a];
    }
    // The predictor extrapolates the smooth part only: shift the previous step's values too.
    if let Some((_, ap, lp)) = &mut st.previous {
        for k in 0..nv {
            ap[k] += x[k];
        }
        for (a, &k) in ctx.active.iter().enumerate() {
            lp[k] += x[nv + a];
        }
    }
    Ok(())
}
