//! Initial assembly: projection of approximate poses onto the constraint manifold Φ(q, t0) = 0
//! (drivers included) by damped least squares (Levenberg–Marquardt in its minimum-norm form,
//! δ = −Bᵀ (B Bᵀ + μ I)⁻¹ Φ, μ adapted), which moves the given poses as little as possible and
//! tolerates redundant rows; then projection of the given velocities onto the constraint tangent
//! (minimum kinetic-energy-norm change with B v = −Φ_t), and consistent initial accelerations
//! and multipliers from the index-1 system [M Gᵀ; B 0] [v̇; λ] = [Q; −c] (G the force Jacobian,
//! B except on lossy couplers), with c = d²Φ/dt² at v̇ = 0 taken by central differences of Φ
//! along q ∘ exp(τ v), t + τ (for velocity-level rows g = G v + g_t: c = dg/dτ at fixed v).
//! Velocity rows have Φ = 0, so the position projection keeps G δ = 0 along them. (One-off
//! dense solves: these run once per assembly.)

use nalgebra::{DMatrix, DVector};

use crate::body::Pose;
use crate::constraint::{Constraints, DriveState};
use crate::error::MbdError;
use crate::force::{applied_forces, ExternalLoad};
use crate::integrator::{mass_matrix, retract_into, saddle_solve};
use crate::joint::Row;
use crate::model::Model;

fn phi_norms(rows: &[Row]) -> (f64, f64) {
    rows.iter().fold((0.0, 0.0), |(s, m), r| (s + r.phi * r.phi, f64::max(m, r.phi.abs())))
}

/// Moves `poses` onto Φ(q, t) = 0; returns the iterations used. `angles` are the joint angles
/// near which revolute coordinates are unwrapped (for couplers) [rad].
pub(crate) fn assemble_positions(
    model: &Model,
    cons: &Constraints,
    poses: &mut Vec<Pose>,
    t: f64,
    drives: &[DriveState],
    angles: &[f64],
) -> Result<usize, MbdError> {
    let nb = model.bodies.len();
    let all: Vec<usize> = (0..cons.len()).collect();
    let tol = model.solver.assembly_tol;
    let mut rows = Vec::new();
    cons.eval(model, poses, t, drives, angles, &mut rows);
    let (mut ss, mut mx) = phi_norms(&rows);
    let mut mu = 1e-6;
    let max_it = 200;
    let mut trial = Vec::new();
    let mut trial_rows = Vec::new();
    for it in 0..max_it {
        if mx <= tol {
            return Ok(it);
        }
        let b = cons.jacobian(model, &rows, &all, nb, None);
        let bbt = &b * b.transpose();
        let scale = bbt.diagonal().max().max(1e-12);
        let phi = DVector::from_iterator(rows.len(), rows.iter().map(|r| r.phi));
        let mut accepted = false;
        for _ in 0..30 {
            let s = &bbt + DMatrix::identity(rows.len(), rows.len()) * (mu * scale);
            let Some(y) = s.cholesky().map(|c| c.solve(&phi)) else {
                mu *= 10.0;
                continue;
            };
            let delta: Vec<f64> = (-(b.transpose() * y)).iter().copied().collect();
            retract_into(poses, &delta, &mut trial);
            cons.eval(model, &trial, t, drives, angles, &mut trial_rows);
            let (ss2, mx2) = phi_norms(&trial_rows);
            if ss2 < ss && ss2.is_finite() {
                std::mem::swap(poses, &mut trial);
                std::mem::swap(&mut rows, &mut trial_rows);
                ss = ss2;
                mx = mx2;
                mu = (mu * 0.1).max(1e-15);
                accepted = true;
                break;
            }
            mu *= 10.0;
        }
        if !accepted {
            break;
        }
    }
    if mx <= tol {
        return Ok(max_it);
    }
    let (worst, r) =
        rows.iter().enumerate().max_by(|a, b| a.1.phi.abs().total_cmp(&b.1.phi.abs())).expect("a violated row exists");
    Err(MbdError::NotAssemblable { row: cons.info[worst].label.clone(), residual: r.phi.abs(), iterations: max_it })
}

/// Replaces `vel` by the closest (kinetic-energy norm) velocity with B v + Φ_t = 0 on the `active` rows.
#[allow(clippy::too_many_arguments)]
pub(crate) fn project_velocities(
    model: &Model,
    cons: &Constraints,
    active: &[usize],
    poses: &[Pose],
    vel: &mut [f64],
    t: f64,
    drives: &[DriveState],
    angles: &[f64],
) -> Result<(), MbdError> {
    if active.is_empty() {
        return Ok(());
    }
    let mut rows = Vec::new();
    cons.eval(model, poses, t, drives, angles, &mut rows);
    let b = cons.jacobian(model, &rows, active, model.bodies.len(), None);
    let m = mass_matrix(model);
    let f = &m * DVector::from_column_slice(vel);
    let g = DVector::from_iterator(active.len(), active.iter().map(|&k| -rows[k].dt));
    let x = saddle_solve(&m, &b, None, &f, &g, "velocity projection", t)?;
    vel.copy_from_slice(&x.as_slice()[..vel.len()]);
    Ok(())
}

/// Consistent accelerations v̇ and multipliers λ (one per row, zero on rows not `active`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn initial_accelerations(
    model: &Model,
    cons: &Constraints,
    active: &[usize],
    poses: &[Pose],
    vel: &[f64],
    t: f64,
    drives: &[DriveState],
    ext: &[ExternalLoad],
    angles: &[f64],
    flow: &[bool],
) -> Result<(Vec<f64>, Vec<f64>), MbdError> {
    let nv = vel.len();
    let mut q = vec![0.0; nv];
    applied_forces(model, poses, vel, t, ext, angles, &mut q);
    let m = mass_matrix(model);
    let mut lambda = vec![0.0; cons.len()];
    let qv = DVector::from_column_slice(&q);
    if active.is_empty() {
        let acc = crate::linalg::solve(m, &qv, "mass matrix", t)?;
        return Ok((acc.iter().copied().collect(), lambda));
    }
    let mut rows = Vec::new();
    cons.eval(model, poses, t, drives, angles, &mut rows);
    let b = cons.jacobian(model, &rows, active, model.bodies.len(), None);
    let g_force = cons.jacobian(model, &rows, active, model.bodies.len(), Some(flow));
    // c = d²/dτ² Φ(q ∘ exp(τ v), t + τ) at τ = 0, by central differences.
    let vmax = vel.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let eps = if vmax > 0.0 { (1e-4 / vmax).min(1e-2) } else { 1e-2 };
    let path = |tau: f64| {
        let incr: Vec<f64> = vel.iter().map(|v| v * tau).collect();
        let mut p = Vec::new();
        retract_into(poses, &incr, &mut p);
        let mut r = Vec::new();
        cons.eval(model, &p, t + tau, drives, angles, &mut r);
        r
    };
    let (hi, lo) = (path(eps), path(-eps));
    // Velocity rows (g = G v + g_t): ġ = G v̇ + d/dτ g(q ∘ exp(τ v), v, t + τ).
    let g = DVector::from_iterator(
        active.len(),
        active.iter().map(|&k| {
            if cons.info[k].velocity {
                -(cons.rate(k, &hi[k], vel) - cons.rate(k, &lo[k], vel)) / (2.0 * eps)
            } else {
                -(hi[k].phi - 2.0 * rows[k].phi + lo[k].phi) / (eps * eps)
            }
        }),
    );
    let x = saddle_solve(&m, &g_force, Some(&b), &qv, &g, "initial acceleration system", t)?;
    for (a, &k) in active.iter().enumerate() {
        lambda[k] = x[nv + a];
    }
    Ok((x.as_slice()[..nv].to_vec(), lambda))
}
