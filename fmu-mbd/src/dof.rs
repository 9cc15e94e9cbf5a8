//! Degrees of freedom and constraint rank at a configuration: the singular values of the
//! constraint Jacobian B give its rank (DOF = 6·bodies − rank; Grübler's count is
//! 6·bodies − rows), and a greedy Gram–Schmidt pass over the rows in model order flags each row
//! that is a linear combination of earlier ones as redundant. The integrator leaves redundant
//! rows out of its Newton matrix (their multipliers are zero, as Adams does), so a redundant
//! model runs; their violation is still reported in the constraint drift.

use nalgebra::DVector;

use crate::constraint::Constraints;
use crate::joint::Row;

/// Relative tolerance on singular values and Gram–Schmidt residuals.
const RANK_TOL: f64 = 1e-8;

/// Degrees of freedom and constraint rank.
#[derive(Clone, Debug, PartialEq)]
pub struct DofReport {
    /// Moving bodies.
    pub bodies: usize,
    /// Constraint rows (joints and drivers).
    pub constraint_rows: usize,
    /// Rank of the constraint Jacobian.
    pub rank: usize,
    /// Degrees of freedom, 6·bodies − rank.
    pub dof: usize,
    /// Grübler–Kutzbach count, 6·bodies − rows (negative when over-constrained).
    pub grubler: i64,
    /// Labels of the rows found redundant (left out of the Newton matrix).
    pub redundant: Vec<String>,
    /// Singular values of the Jacobian, largest first.
    pub singular_values: Vec<f64>,
}

impl std::fmt::Display for DofReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} bodies, {} constraint rows of rank {}: {} degrees of freedom",
            self.bodies, self.constraint_rows, self.rank, self.dof
        )?;
        if !self.redundant.is_empty() {
            write!(f, "; redundant: {}", self.redundant.join(", "))?;
        }
        Ok(())
    }
}

/// Analyses the rows evaluated at a configuration; returns the report and the indices of the
/// independent rows.
pub(crate) fn analyse(
    model: &crate::Model,
    cons: &Constraints,
    rows: &[Row],
    nbodies: usize,
) -> (DofReport, Vec<usize>) {
    let all: Vec<usize> = (0..cons.len()).collect();
    let b = cons.jacobian(model, rows, &all, nbodies, None);
    let nv = 6 * nbodies;
    let mut singular_values: Vec<f64> = if b.nrows() > 0 && nv > 0 {
        b.clone().svd(false, false).singular_values.iter().copied().collect()
    } else {
        Vec::new()
    };
    singular_values.sort_by(|a, b| b.total_cmp(a));
    let smax = singular_values.first().copied().unwrap_or(0.0);
    let rank = singular_values.iter().filter(|&&s| s > RANK_TOL * smax.max(1.0)).count();

    let mut basis: Vec<DVector<f64>> = Vec::new();
    let mut active = Vec::new();
    let mut redundant = Vec::new();
    for k in 0..cons.len() {
        let r: DVector<f64> = b.row(k).transpose();
        let norm = r.norm();
        let mut v = r.clone();
        for _ in 0..2 {
            for q in &basis {
                let c = q.dot(&v);
                v.axpy(-c, q, 1.0);
            }
        }
        let res = v.norm();
        if norm == 0.0 || res <= RANK_TOL * norm.max(1e-300) {
            redundant.push(cons.info[k].label.clone());
        } else {
            basis.push(v / res);
            active.push(k);
        }
    }
    let report = DofReport {
        bodies: nbodies,
        constraint_rows: cons.len(),
        rank,
        dof: nv - rank.min(nv),
        grubler: nv as i64 - cons.len() as i64,
        redundant,
        singular_values,
    };
    (report, active)
}
