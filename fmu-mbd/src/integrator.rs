//! Time integration in absolute coordinates on the Lie group (R³ × SO(3))ᴺ: per body the
//! position of the centre of mass (world) and the orientation (unit quaternion), velocities
//! v = [ṙ (world); ω (body axes)]. The index-3 DAE
//!
//! ```text
//!   M v̇ − Q(q, v, t) + G(q)ᵀ λ = 0,   Φ(q, t) = 0,   M = diag(m I, J)
//! ```
//!
//! (G = B = ∂Φ/∂q except on lossy couplers, see `coupler`) is solved by the Lie-group
//! generalized-α method (Arnold & Brüls, Multibody Syst. Dyn. 18 (2007) 185–202; Brüls, Cardona
//! & Arnold, Mech. Mach. Theory 48 (2012) 121–137) with the Chung–Hulbert parameters from the
//! spectral radius ρ∞: α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ − α_m + α_f,
//! β = ¼ (γ + ½)²:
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
//!   [ M + γ' C + β' K T    Gᵀ ]      K = −∂(Q − Gᵀλ)/∂q,  C = −∂Q/∂v
//!   [ B T                   0 ]      T = tangent operator of exp at h Δ
//! ```
//!
//! (γ' = h γ (1 − α_f)/(1 − α_m)) stays well conditioned for small h. K and C are assembled
//! element by element: each force element and each joint's or coupler's constraint force is
//! differentiated by forward differences over the coordinates of its own bodies only (12 to 24
//! evaluations of that element), the gyroscopic and external-torque terms analytically; the
//! matrix is stored and factored block-sparse (see `sparse`), with a dense LU (then SVD)
//! fallback when a pivot block is singular. Modified Newton: the matrix is kept from step to
//! step of the same size and rebuilt when the iteration contracts slowly (θ > 0.25) or needs
//! more than four corrections; it is part of the saved state, so a restored run makes the same
//! choices and continues bit-identically. The predictor extrapolates v̇ and λ linearly from the
//! two last steps. Redundant rows are left out (see `dof`). Numerical dissipation acts on the
//! high frequencies only (ρ∞ < 1 also damps the spurious oscillation of the index-3
//! multipliers; ρ∞ = 1 can let them grow and is not recommended).
//!
//! Velocity-level rows (velocity-form couplers, g = G v + g_t = 0) are imposed on v_{n+1}:
//! their residual is scaled by 1/γ' instead of 1/β' and their matrix row is G (without T).
//!
//! With `[solver] energy_consistent`, each step ends with the velocity scaling of `energy`
//! that closes the discrete energy balance (monotone energy decay of dissipative models).
//!
//! Before each communication step, `reconcile` shifts v̇_n, a_n and λ_n to the inputs just
//! set, so a load held constant over the step gives its full impulse.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Matrix3, Vector3, SVD};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::body::{Kin, Pose, PoseSource};
use crate::constraint::{Constraints, DriveState, Owner};
use crate::energy;
use crate::error::MbdError;
use crate::force::{applied_forces, Contrib, ExternalLoad};
use crate::joint::Row;
use crate::linalg::DenseLu;
use crate::math::{exp_so3, skew, tangent_so3};
use crate::model::Model;
use crate::sparse::{BlockLu, GroupSpec, Layout};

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
    /// Power flow of each coupler (true: forward, input to output), for its efficiency.
    pub flow: Vec<bool>,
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
    /// The saddle-point matrix [M Gᵀ; B 0] last factored by `reconcile` (block storage); its
    /// factor is reused with iterative refinement while it converges (part of the state for
    /// the same reason).
    #[serde(serialize_with = "ser_arc_opt", deserialize_with = "de_arc_opt")]
    pub reconcile: Option<Arc<Vec<f64>>>,
}

fn ser_arc<S: Serializer>(v: &Arc<Vec<f64>>, s: S) -> Result<S::Ok, S::Error> {
    v.as_slice().serialize(s)
}

fn de_arc<'de, D: Deserializer<'de>>(d: D) -> Result<Arc<Vec<f64>>, D::Error> {
    Vec::<f64>::deserialize(d).map(Arc::new)
}

fn ser_arc_opt<S: Serializer>(v: &Option<Arc<Vec<f64>>>, s: S) -> Result<S::Ok, S::Error> {
    v.as_ref().map(|a| a.as_slice()).serialize(s)
}

fn de_arc_opt<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Arc<Vec<f64>>>, D::Error> {
    Option::<Vec<f64>>::deserialize(d).map(|o| o.map(Arc::new))
}

/// A Newton iteration matrix kept between steps.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NewtonMatrix {
    /// Step size it was built for [s].
    pub h: f64,
    /// The matrix entries in the block storage of the system's layout (shared, so that
    /// copying the state does not copy it).
    #[serde(serialize_with = "ser_arc", deserialize_with = "de_arc")]
    pub values: Arc<Vec<f64>>,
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

/// A constraint group: the independent rows of one joint or coupler.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Group {
    pub owner: Owner,
    /// Its independent rows (indices into the row list).
    pub rows: Vec<usize>,
    /// Position of its first row in the list of independent rows.
    pub first: usize,
    /// Its distinct moving bodies.
    pub bodies: Vec<usize>,
}

/// The block structure of a system's Newton matrix: constraint groups and the sparse layout.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Structure {
    pub groups: Vec<Group>,
    pub layout: Layout,
    /// For every force element: its distinct moving bodies.
    pub element_bodies: Vec<Vec<usize>>,
}

fn distinct(bodies: impl IntoIterator<Item = Option<usize>>) -> Vec<usize> {
    let mut v: Vec<usize> = Vec::new();
    for b in bodies.into_iter().flatten() {
        if !v.contains(&b) {
            v.push(b);
        }
    }
    v
}

impl Structure {
    pub fn new(model: &Model, cons: &Constraints, active: &[usize]) -> Self {
        let mut groups: Vec<Group> = Vec::new();
        for (a, &r) in active.iter().enumerate() {
            let owner = cons.info[r].owner;
            match groups.last_mut() {
                Some(g) if g.owner == owner => g.rows.push(r),
                _ => groups.push(Group { owner, rows: vec![r], first: a, bodies: distinct(cons.info[r].bodies) }),
            }
        }
        let element_bodies: Vec<Vec<usize>> = model
            .elements
            .iter()
            .map(|e| {
                let (i, j) = e.markers(model);
                distinct([model.markers[i].body.index(), model.markers[j].body.index()])
            })
            .collect();
        let mut pairs = Vec::new();
        for eb in &element_bodies {
            for &a in eb {
                for &b in eb {
                    if a < b {
                        pairs.push((a, b));
                    }
                }
            }
        }
        let specs: Vec<GroupSpec> =
            groups.iter().map(|g| GroupSpec { start: g.first, len: g.rows.len(), bodies: g.bodies.clone() }).collect();
        let layout = Layout::new(model.bodies.len(), &specs, &pairs);
        Self { groups, layout, element_bodies }
    }
}

/// The model with its row layout, independent rows and block structure: what a step needs
/// besides the state.
pub(crate) struct Ctx<'a> {
    pub model: &'a Model,
    pub cons: &'a Constraints,
    pub active: &'a [usize],
    pub structure: &'a Structure,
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

/// Solves the saddle-point system [A Bᵀ; Bc 0] [x; y] = [f; g] (Bc = B when `bc` is None), dense.
pub(crate) fn saddle_solve(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    bc: Option<&DMatrix<f64>>,
    f: &DVector<f64>,
    g: &DVector<f64>,
    what: &str,
    time: f64,
) -> Result<DVector<f64>, MbdError> {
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

/// A factorization of a Newton or saddle-point matrix: block-sparse LU, else dense LU, else
/// SVD (least squares, for singular matrices); derived from the stored values, so recomputing
/// it after a restore gives the same bits.
pub(crate) enum Factor {
    Block(BlockLu),
    Lu(DenseLu),
    Svd(SVD<f64, nalgebra::Dyn, nalgebra::Dyn>),
}

impl std::fmt::Debug for Factor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Factor::Block(_) => "Factor::Block",
            Factor::Lu(_) => "Factor::Lu",
            Factor::Svd(_) => "Factor::Svd",
        })
    }
}

impl Factor {
    pub(crate) fn new(layout: &Layout, values: &[f64]) -> Self {
        if let Some(b) = BlockLu::new(layout, values) {
            return Factor::Block(b);
        }
        let k = layout.to_dense(values);
        match DenseLu::new(&k) {
            Some(lu) => Factor::Lu(lu),
            None => Factor::Svd(k.svd(true, true)),
        }
    }

    /// Solves in place; false when the solution is not finite.
    pub(crate) fn solve(&self, layout: &Layout, r: &mut [f64]) -> bool {
        match self {
            Factor::Block(b) => b.solve(layout, r),
            Factor::Lu(lu) => {
                let x = lu.solve(&DVector::from_column_slice(r));
                r.copy_from_slice(x.as_slice());
            }
            Factor::Svd(s) => {
                match s.solve(&DVector::from_column_slice(r), 1e-12 * s.singular_values.max().max(f64::MIN_POSITIVE)) {
                    Ok(x) => r.copy_from_slice(x.as_slice()),
                    Err(_) => return false,
                }
            }
        }
        r.iter().all(|v| v.is_finite())
    }
}

/// A pose source equal to `base` except for body `b`.
struct Perturbed<'a> {
    base: &'a Kin,
    b: usize,
    pose: Pose,
    rot: Matrix3<f64>,
}

impl PoseSource for Perturbed<'_> {
    fn pose(&self, b: usize) -> &Pose {
        if b == self.b {
            &self.pose
        } else {
            &self.base.poses[b]
        }
    }
    fn rot(&self, b: usize) -> Matrix3<f64> {
        if b == self.b {
            self.rot
        } else {
            self.base.rots[b]
        }
    }
}

/// The pose of body `b` moved by `eps` along tangent coordinate `c` (translation world,
/// rotation body axes).
fn perturb<'a>(base: &'a Kin, b: usize, c: usize, eps: f64) -> Perturbed<'a> {
    let mut pose = base.poses[b];
    if c < 3 {
        pose.r[c] += eps;
    } else {
        let mut d = Vector3::zeros();
        d[c - 3] = eps;
        pose.q = base.poses[b].q * exp_so3(&d);
    }
    Perturbed { base, b, rot: pose.q.to_rotation_matrix().into_inner(), pose }
}

fn fd_step(pose: &Pose, c: usize) -> f64 {
    if c < 3 {
        1e-7 * pose.r[c].abs().max(1.0)
    } else {
        1e-7
    }
}

/// What a step's iterate is: configuration, velocities, time [s], multipliers, the constraint
/// rows evaluated there and the increment h Δ of the retraction.
struct Iterate<'a> {
    kin: &'a Kin,
    vel: &'a [f64],
    t: f64,
    lambda: &'a [f64],
    rows: &'a [Row],
    incr: &'a [f64],
}

/// Adds `f` times the 6×6 row-major `m` to the body block (r, c).
fn add_body_block(layout: &Layout, values: &mut [f64], r: usize, c: usize, f: f64, m: &[[f64; 6]; 6]) {
    let (o, _) = layout.block(r, c).expect("coupled bodies have a block");
    for i in 0..6 {
        for j in 0..6 {
            values[o + 6 * i + j] += f * m[i][j];
        }
    }
}

/// Right-multiplies the rotation columns of the 6×6 `m` by T.
fn times_t(m: &mut [[f64; 6]; 6], t: &Matrix3<f64>) {
    for row in m.iter_mut() {
        let (a, b, c) = (row[3], row[4], row[5]);
        for k in 0..3 {
            row[3 + k] = a * t[(0, k)] + b * t[(1, k)] + c * t[(2, k)];
        }
    }
}

/// The constraint force −Gᵀλ of group `g` on its slots.
fn group_force<P: PoseSource + ?Sized>(
    ctx: &Ctx,
    st: &State,
    g: usize,
    poses: &P,
    t: f64,
    lambda: &[f64],
    buf: &mut Vec<Row>,
) -> Contrib {
    let grp = &ctx.structure.groups[g];
    let model = ctx.model;
    let mut c = Contrib::default();
    let first = grp.rows[0];
    c.body = ctx.cons.info[first].bodies;
    match grp.owner {
        Owner::Joint(k) => {
            let n = model.joints[k].n_rows();
            buf.resize(n, Row::default());
            Constraints::eval_joint(model, k, poses, t, &st.drives, buf);
            let o = ctx.cons.offsets[k];
            for &r in &grp.rows {
                let l = lambda[r];
                for s in 0..2 {
                    for d in 0..6 {
                        c.q[s][d] -= buf[r - o].d[s][d] * l;
                    }
                }
            }
        }
        Owner::Coupler(k) => {
            let row = Constraints::eval_coupler(model, k, poses, &st.angles);
            let r = ctx.cons.coupler_rows[k];
            let sc = model.couplers[k].scales(st.flow[k]);
            for s in 0..4 {
                for d in 0..6 {
                    c.q[s][d] -= row.d[s][d] * sc[s] * lambda[r];
                }
            }
        }
    }
    c
}

/// Adds −(∂f/∂q_b) T_b × `f_scale` for the element or group force `eval` over each of `bodies`
/// (forward differences), and −(∂f/∂v_b) × `v_scale` when `damped`.
#[allow(clippy::too_many_arguments)]
fn add_local_jacobians(
    layout: &Layout,
    values: &mut [f64],
    kin: &Kin,
    vel: &[f64],
    bodies: &[usize],
    ts: &[Matrix3<f64>],
    f_scale: f64,
    v_scale: Option<f64>,
    eval: &mut dyn FnMut(&dyn PoseSource, &[f64]) -> Contrib,
) {
    let base = eval(kin, vel);
    let mut cols = vec![[[0.0f64; 6]; 6]; 4];
    for &b in bodies {
        for s in cols.iter_mut() {
            *s = [[0.0; 6]; 6];
        }
        for c in 0..6 {
            let eps = fd_step(&kin.poses[b], c);
            let p = perturb(kin, b, c, eps);
            let f = eval(&p, vel);
            for s in 0..4 {
                if base.body[s].is_some() {
                    for i in 0..6 {
                        cols[s][i][c] = -(f.q[s][i] - base.q[s][i]) / eps;
                    }
                }
            }
        }
        for s in 0..4 {
            if let Some(r) = base.body[s] {
                times_t(&mut cols[s], &ts[b]);
                add_body_block(layout, values, r, b, f_scale, &cols[s]);
            }
        }
        if let Some(vs) = v_scale {
            let mut v2 = vel.to_vec();
            for s in cols.iter_mut() {
                *s = [[0.0; 6]; 6];
            }
            for c in 0..6 {
                let k = 6 * b + c;
                let eps = 1e-7 * vel[k].abs().max(1.0);
                v2[k] = vel[k] + eps;
                let f = eval(kin, &v2);
                v2[k] = vel[k];
                for s in 0..4 {
                    if base.body[s].is_some() {
                        for i in 0..6 {
                            cols[s][i][c] = -(f.q[s][i] - base.q[s][i]) / eps;
                        }
                    }
                }
            }
            for s in 0..4 {
                if let Some(r) = base.body[s] {
                    add_body_block(layout, values, r, b, vs, &cols[s]);
                }
            }
        }
    }
}

/// Adds the constraint blocks Gᵀ (upper right) and B T (lower left, T = identity when `ts`
/// is None) of the independent rows.
fn add_constraint_blocks(ctx: &Ctx, flow: &[bool], rows: &[Row], ts: Option<&[Matrix3<f64>]>, values: &mut [f64]) {
    let layout = &ctx.structure.layout;
    for (g, grp) in ctx.structure.groups.iter().enumerate() {
        let node = layout.group_node(g);
        let ng = grp.rows.len();
        for (a, &r) in grp.rows.iter().enumerate() {
            let sc = ctx.cons.scale(ctx.model, flow, r);
            for s in 0..4 {
                let Some(b) = ctx.cons.info[r].bodies[s] else { continue };
                let d = &rows[r].d[s];
                let (ou, _) = layout.block(b, node).expect("group block");
                for k in 0..6 {
                    values[ou + k * ng + a] += d[k] * sc[s];
                }
                let mut bt = *d;
                // Velocity rows: ∂(g/hg)/∂v̇ = ∂g/∂v (their small position dependence, of
                // relative size h β/γ, is left to the Newton iteration).
                if let (Some(ts), false) = (ts, ctx.cons.info[r].velocity) {
                    let t = &ts[b];
                    for k in 0..3 {
                        bt[3 + k] = d[3] * t[(0, k)] + d[4] * t[(1, k)] + d[5] * t[(2, k)];
                    }
                }
                let (ol, _) = layout.block(node, b).expect("group block");
                for k in 0..6 {
                    values[ol + a * 6 + k] += bt[k];
                }
            }
        }
    }
}

/// Adds the mass matrix to the body diagonal blocks.
fn add_mass(model: &Model, layout: &Layout, values: &mut [f64]) {
    for (b, body) in model.bodies.iter().enumerate() {
        let mut m = [[0.0; 6]; 6];
        for k in 0..3 {
            m[k][k] = body.mass;
            for l in 0..3 {
                m[3 + k][3 + l] = body.inertia[(k, l)];
            }
        }
        add_body_block(layout, values, b, b, 1.0, &m);
    }
}

/// The Newton iteration matrix at an iterate, with β' = `hb` and γ' = `hg`, into `values`.
fn newton_matrix(ctx: &Ctx, st: &State, at: &Iterate, hb: f64, hg: f64, values: &mut Vec<f64>) {
    let model = ctx.model;
    let layout = &ctx.structure.layout;
    values.clear();
    values.resize(layout.nvalues(), 0.0);
    let nb = model.bodies.len();
    let ts: Vec<Matrix3<f64>> = (0..nb)
        .map(|b| tangent_so3(&Vector3::new(at.incr[6 * b + 3], at.incr[6 * b + 4], at.incr[6 * b + 5])))
        .collect();
    add_mass(model, layout, values);
    // Gyroscopic damping ∂(ω × Jω)/∂ω = ω̃J − (Jω)~ and the stiffness −(Rᵀτ)~ of a world torque.
    for (b, body) in model.bodies.iter().enumerate() {
        let w = Vector3::new(at.vel[6 * b + 3], at.vel[6 * b + 4], at.vel[6 * b + 5]);
        let cg = skew(&w) * body.inertia - skew(&(body.inertia * w));
        let (_, te) = st.ext[b].at(at.t);
        let kt = -skew(&(at.kin.rots[b].transpose() * te)) * ts[b];
        let mut m = [[0.0; 6]; 6];
        for k in 0..3 {
            for l in 0..3 {
                m[3 + k][3 + l] = hg * cg[(k, l)] + hb * kt[(k, l)];
            }
        }
        add_body_block(layout, values, b, b, 1.0, &m);
    }
    for (e, bodies) in model.elements.iter().zip(&ctx.structure.element_bodies) {
        let damped = e.damped(model).then_some(hg);
        add_local_jacobians(layout, values, at.kin, at.vel, bodies, &ts, hb, damped, &mut |p, v| {
            e.eval(model, p, v, at.t, &st.angles)
        });
    }
    let mut buf = Vec::new();
    for g in 0..ctx.structure.groups.len() {
        let bodies = ctx.structure.groups[g].bodies.clone();
        add_local_jacobians(layout, values, at.kin, at.vel, &bodies, &ts, hb, None, &mut |p, _| {
            group_force(ctx, st, g, p, at.t, at.lambda, &mut buf)
        });
    }
    add_constraint_blocks(ctx, &st.flow, at.rows, Some(&ts), values);
}

/// Reusable buffers of a step.
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    kin: Kin,
    rows: Vec<Row>,
    q: Vec<f64>,
    mv: Vec<f64>,
    bl: Vec<f64>,
    r: Vec<f64>,
    poses: Vec<Pose>,
}

/// One generalized-α step of size `h` [s]; `factor` caches the factorization of `st.newton`.
pub(crate) fn step(
    ctx: &Ctx,
    st: &mut State,
    factor: &mut Option<Factor>,
    sc: &mut Scratch,
    h: f64,
) -> Result<(), MbdError> {
    let model = ctx.model;
    let nb = model.bodies.len();
    let nv = 6 * nb;
    let na = ctx.active.len();
    let layout = &ctx.structure.layout;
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
    sc.q.resize(nv, 0.0);
    sc.mv.resize(nv, 0.0);
    sc.bl.resize(nv, 0.0);
    sc.r.resize(nv + na, 0.0);
    let reusable =
        st.newton.as_ref().is_some_and(|n| n.h.to_bits() == h.to_bits() && n.values.len() == layout.nvalues());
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
    // Force scale for the residual test when the terms cancel (a body at rest): the largest
    // weight, with |g| taken as at least 1 m/s².
    let weight_scale = model.bodies.iter().fold(1e-300f64, |m, b| m.max(b.mass * model.gravity.norm().max(1.0)));
    // Energy-consistent option: the energy and non-conservative power at t_n (see `energy`).
    let energy_start = model.solver.energy_consistent.then(|| {
        let kin0 = Kin::new(&st.poses);
        let mut rows0 = Vec::new();
        ctx.cons.eval(model, &kin0, st.time, &st.drives, &st.angles, &mut rows0);
        let e0 = energy::mechanical(model, &kin0, &st.vel, st.time, &st.angles).total();
        let p0 = energy::applied_power(model, &kin0, &st.vel, st.time, &st.ext, &st.angles)
            + energy::coupler_loss(ctx.cons, model, &st.flow, &rows0, &st.lambda, &st.vel);
        (e0, p0)
    });
    loop {
        for k in 0..nv {
            let a = a0[k] + ka * vd[k];
            incr[k] = i0[k] + h * h * ga.beta * a;
            vel[k] = w0[k] + h * ga.gamma * a;
        }
        retract_into(&st.poses, &incr, &mut sc.poses);
        sc.kin.set_all(&sc.poses);
        applied_forces(model, &sc.kin, &vel, t1, &st.ext, &st.angles, &mut sc.q);
        ctx.cons.eval(model, &sc.kin, t1, &st.drives, &st.angles, &mut sc.rows);
        mass_times(model, &vd, &mut sc.mv);
        sc.bl.fill(0.0);
        ctx.cons.add_gt_lambda(model, &st.flow, &sc.rows, &lambda, &mut sc.bl);
        let mut fscale: f64 = weight_scale;
        for k in 0..nv {
            sc.r[k] = -(sc.mv[k] - sc.q[k] + sc.bl[k]);
            fscale = fscale.max(sc.mv[k].abs()).max(sc.q[k].abs()).max(sc.bl[k].abs());
        }
        let mut phimax: f64 = 0.0;
        for (a, &k) in ctx.active.iter().enumerate() {
            if ctx.cons.info[k].velocity {
                // Velocity row: g(q, v) = 0 at t_{n+1}, ∂g/∂v̇ = hg ∂g/∂v.
                let g = ctx.cons.rate(k, &sc.rows[k], &vel);
                sc.r[nv + a] = -g / hg;
                phimax = phimax.max((g * h).abs());
            } else {
                sc.r[nv + a] = -sc.rows[k].phi / hb;
                phimax = phimax.max(sc.rows[k].phi.abs());
            }
        }
        let rmax = sc.r[..nv].iter().fold(0.0f64, |m, x| m.max(x.abs()));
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
            let at = Iterate { kin: &sc.kin, vel: &vel, t: t1, lambda: &lambda, rows: &sc.rows, incr: &incr };
            let mut values = st
                .newton
                .take()
                .map(|n| Arc::try_unwrap(n.values).unwrap_or_else(|a| (*a).clone()))
                .unwrap_or_default();
            newton_matrix(ctx, st, &at, hb, hg, &mut values);
            *factor = Some(Factor::new(layout, &values));
            st.newton = Some(NewtonMatrix { h, values: Arc::new(values) });
            st.matrix_builds += 1;
            rebuild = false;
            rebuilt = true;
        } else if factor.is_none() {
            *factor = st.newton.as_ref().map(|n| Factor::new(layout, &n.values));
        }
        let ok = factor.as_ref().is_some_and(|f| f.solve(layout, &mut sc.r));
        if !ok {
            return Err(MbdError::Singular { what: "Newton matrix".into(), time: t1 });
        }
        let dx = &sc.r;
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
    if let Some((e0, p0)) = energy_start {
        let power = |v: &[f64]| {
            energy::applied_power(model, &sc.kin, v, t1, &st.ext, &st.angles)
                + energy::coupler_loss(ctx.cons, model, &st.flow, &sc.rows, &lambda, v)
        };
        energy::balance(model, &sc.kin, &mut vel, t1, &st.angles, e0, p0, h, &power);
    }
    for k in 0..nv {
        st.alg[k] = a0[k] + ka * vd[k];
    }
    std::mem::swap(&mut st.poses, &mut sc.poses);
    st.vel = vel;
    if !model.couplers.is_empty() {
        ctx.cons.update_flow(&sc.rows, &lambda, &st.vel, &mut st.flow);
    }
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
/// r = Q(q_n, v_n, t_n) − M v̇_n − Gᵀλ_n of the new inputs, solves [M Gᵀ; B 0] [δv̇; δλ] = [r; 0]
/// (block-sparse) and shifts v̇_n, the algorithmic a_n and λ_n by it. A load held constant over
/// the step then acts with its full impulse from t_n on; without this, generalized-α would
/// blend the old and new accelerations and give the body a velocity error of order h·ΔF/m at
/// every jump. The factor of the matrix of an earlier call (`State::reconcile`, cached in
/// `factor`) is reused by iterative refinement against the current matrix while that
/// converges to 1e-8 of the load change in four corrections; otherwise the current matrix is
/// factored. (The correction only shifts the accelerations the step starts from; the step's
/// Newton iteration enforces the equations of motion at t + h to its own tolerance, so an
/// error of 1e-8 of the load change perturbs the motion by 1e-8 of that load's effect over one
/// step.)
pub(crate) fn reconcile(ctx: &Ctx, st: &mut State, factor: &mut Option<Factor>) -> Result<(), MbdError> {
    let model = ctx.model;
    let nb = model.bodies.len();
    let nv = 6 * nb;
    let kin = Kin::new(&st.poses);
    let mut q = vec![0.0; nv];
    applied_forces(model, &kin, &st.vel, st.time, &st.ext, &st.angles, &mut q);
    let mut rows = Vec::new();
    ctx.cons.eval(model, &kin, st.time, &st.drives, &st.angles, &mut rows);
    let mut mv = vec![0.0; nv];
    mass_times(model, &st.acc, &mut mv);
    let mut bl = vec![0.0; nv];
    ctx.cons.add_gt_lambda(model, &st.flow, &rows, &st.lambda, &mut bl);
    let scale = q.iter().chain(&mv).fold(1e-300f64, |m, x| m.max(x.abs()));
    let mut x: Vec<f64> = (0..nv).map(|k| q[k] - mv[k] - bl[k]).collect();
    if x.iter().fold(0.0f64, |m, v| m.max(v.abs())) <= 1e-9 * scale {
        return Ok(());
    }
    let layout = &ctx.structure.layout;
    x.resize(layout.dim(), 0.0);
    let rhs = x.clone();
    if factor.is_none() {
        *factor = st.reconcile.as_ref().map(|v| Factor::new(layout, v));
    }
    let rmax = rhs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut refined = false;
    if let Some(f) = factor.as_ref() {
        let mut sol = rhs.clone();
        let mut res = vec![0.0; rhs.len()];
        let mut corr = vec![0.0; rhs.len()];
        let mut lam = vec![0.0; ctx.cons.len()];
        if f.solve(layout, &mut sol) {
            for _ in 0..4 {
                // res = rhs − [M x_v + Gᵀ x_λ; B x_v].
                mass_times(model, &sol[..nv], &mut corr[..nv]);
                for (a, &k) in ctx.active.iter().enumerate() {
                    lam[k] = sol[nv + a];
                }
                ctx.cons.add_gt_lambda(model, &st.flow, &rows, &lam, &mut corr[..nv]);
                for (a, &k) in ctx.active.iter().enumerate() {
                    let mut bx = 0.0;
                    for sl in 0..4 {
                        if let Some(b) = ctx.cons.info[k].bodies[sl] {
                            for c in 0..6 {
                                bx += rows[k].d[sl][c] * sol[6 * b + c];
                            }
                        }
                    }
                    corr[nv + a] = bx;
                }
                for k in 0..res.len() {
                    res[k] = rhs[k] - corr[k];
                }
                if res.iter().fold(0.0f64, |m, v| m.max(v.abs())) <= 1e-8 * rmax {
                    refined = true;
                    break;
                }
                corr.copy_from_slice(&res);
                if !f.solve(layout, &mut corr) {
                    break;
                }
                for k in 0..sol.len() {
                    sol[k] += corr[k];
                }
            }
        }
        if refined {
            x = sol;
        }
    }
    if !refined {
        let mut values = vec![0.0; layout.nvalues()];
        add_mass(model, layout, &mut values);
        add_constraint_blocks(ctx, &st.flow, &rows, None, &mut values);
        let f = Factor::new(layout, &values);
        if !f.solve(layout, &mut x) {
            return Err(MbdError::Singular { what: "load-change correction".into(), time: st.time });
        }
        *factor = Some(f);
        st.reconcile = Some(Arc::new(values));
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::System;

    /// A planar four-bar (closed loop, 3 redundant rows) in the xy plane.
    const FOUR_BAR: &str = r#"
gravity = [0.0, -9.81, 0.0]
[[body]]
name = "crank"
mass = 0.5
inertia = [1e-6, 4e-4, 4e-4]
position = [0.0, 0.05, 0.0]
quat = [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]
omega = [0.0, 0.0, 5.0]
  [[body.marker]]
  name = "o"
  position = [-0.05, 0.0, 0.0]
  [[body.marker]]
  name = "a"
  position = [0.05, 0.0, 0.0]
[[body]]
name = "coupler"
mass = 1.0
inertia = [1e-6, 1e-2, 1e-2]
position = [0.2, 0.1, 0.0]
  [[body.marker]]
  name = "a"
  position = [-0.2, 0.0, 0.0]
  [[body.marker]]
  name = "b"
  position = [0.2, 0.0, 0.0]
[[body]]
name = "rocker"
mass = 0.8
inertia = [1e-6, 4e-3, 4e-3]
position = [0.4, 0.05, 0.0]
quat = [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]
  [[body.marker]]
  name = "o"
  position = [-0.05, 0.0, 0.0]
  [[body.marker]]
  name = "b"
  position = [0.05, 0.0, 0.0]
[[marker]]
name = "o4"
body = "ground"
position = [0.4, 0.0, 0.0]
[[joint]]
name = "p2"
type = "revolute"
i = "ground"
j = "crank.o"
[[joint]]
name = "pa"
type = "revolute"
i = "crank.a"
j = "coupler.a"
[[joint]]
name = "pb"
type = "revolute"
i = "coupler.b"
j = "rocker.b"
[[joint]]
name = "p4"
type = "revolute"
i = "ground.o4"
j = "rocker.o"
"#;

    /// The block factorization of real Newton matrices (tree, closed loop with redundant rows,
    /// couplers and force elements) solves like a dense LU, without falling back to it.
    #[test]
    fn block_factor_matches_dense_on_newton_matrices() {
        for text in [
            FOUR_BAR,
            include_str!("../tests/data/seed000_unit.toml"),
            MIXED,
            include_str!("../tests/data/lossy_gear_bushing.toml"),
        ] {
            let mut sys = System::new(crate::Model::from_toml_str(text).unwrap()).unwrap();
            sys.advance(0.02).unwrap();
            let (model, cons, active, structure, st) = sys.parts();
            let ctx = Ctx { model, cons, active, structure };
            let nv = 6 * model.bodies.len();
            let kin = Kin::new(&st.poses);
            let mut rows = Vec::new();
            cons.eval(model, &kin, st.time, &st.drives, &st.angles, &mut rows);
            let incr: Vec<f64> = st.vel.iter().map(|v| v * 1e-3).collect();
            let at = Iterate { kin: &kin, vel: &st.vel, t: st.time, lambda: &st.lambda, rows: &rows, incr: &incr };
            let ga = GenAlpha::new(0.8);
            let (h, ka) = (1e-3, (1.0 - ga.af) / (1.0 - ga.am));
            let mut values = Vec::new();
            newton_matrix(&ctx, st, &at, h * h * ga.beta * ka, h * ga.gamma * ka, &mut values);
            let layout = &structure.layout;
            let f = Factor::new(layout, &values);
            assert!(matches!(f, Factor::Block(_)), "fell back to {f:?}");
            let dense = layout.to_dense(&values);
            let b: Vec<f64> = (0..layout.dim()).map(|k| ((k * 7919) % 13) as f64 - 6.0).collect();
            let mut x = b.clone();
            assert!(f.solve(layout, &mut x));
            let y = DenseLu::new(&dense).unwrap().solve(&DVector::from_column_slice(&b));
            let err = (DVector::from_vec(x) - &y).amax() / y.amax();
            assert!(err < 1e-10, "block vs dense: relative difference {err} ({} unknowns)", nv + active.len());
        }
    }

    /// The element-by-element block Newton matrix equals a global finite-difference build of
    /// the same matrix (dense), for a model with every kind of element and a coupler.
    const MIXED: &str = r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "a"
mass = 2.0
inertia = [0.1, 0.2, 0.3]
position = [0.3, 0.0, 0.0]
omega = [0.0, 0.0, 1.0]
  [[body.marker]]
  name = "hub"
  position = [-0.3, 0.0, 0.0]
[[body]]
name = "b"
mass = 1.0
inertia = [0.05, 0.05, 0.08]
position = [1.0, 0.0, 0.0]
  [[body.marker]]
  name = "hub"
[[marker]]
name = "o"
body = "ground"
[[marker]]
name = "p"
body = "ground"
position = [1.0, 0.0, 0.0]
[[joint]]
name = "ja"
type = "revolute"
i = "ground.o"
j = "a.hub"
[[joint]]
name = "jb"
type = "revolute"
i = "ground.p"
j = "b.hub"
[[coupler]]
name = "g"
type = "gear"
input = "ja"
output = "jb"
pitch_diameters = [0.1, 0.2]
efficiency = 0.9
[[spring_damper]]
name = "s"
i = "a"
j = "b"
stiffness = 300.0
damping = 4.0
[[torsion_spring]]
name = "t"
joint = "ja"
stiffness = 2.0
damping = 0.1
free_angle = 0.2
[[bushing]]
name = "bu"
i = "a"
j = "b"
stiffness = [10.0, 20.0, 30.0]
damping = [1.0, 2.0, 3.0]
torsional_stiffness = [1.0, 2.0, 3.0]
torsional_damping = [0.1, 0.2, 0.3]
[[force]]
name = "f"
at = "a.hub"
force = [0.0, 1.0, 2.0]
torque = [0.3, 0.0, 0.1]
"#;

    #[test]
    fn block_matrix_matches_global_finite_differences() {
        let mut sys = System::new(crate::Model::from_toml_str(MIXED).unwrap()).unwrap();
        sys.advance(0.05).unwrap();
        let (model, cons, active, structure, st) = sys.parts();
        let ctx = Ctx { model, cons, active, structure };
        let nv = 6 * model.bodies.len();
        let kin = Kin::new(&st.poses);
        let mut rows = Vec::new();
        cons.eval(model, &kin, st.time, &st.drives, &st.angles, &mut rows);
        let incr: Vec<f64> = (0..nv).map(|k| 1e-3 * (k as f64 * 0.7).sin()).collect();
        let lambda: Vec<f64> =
            (0..cons.len()).map(|k| if active.contains(&k) { (k as f64).cos() } else { 0.0 }).collect();
        let at = Iterate { kin: &kin, vel: &st.vel, t: st.time, lambda: &lambda, rows: &rows, incr: &incr };
        let (hb, hg) = (0.7, 0.3);
        let mut values = Vec::new();
        newton_matrix(&ctx, st, &at, hb, hg, &mut values);
        let blocks = structure.layout.to_dense(&values);
        // Global reference: K and C by forward differences of the whole net force.
        let net = |poses: &[Pose], vel: &[f64]| {
            let k = Kin::new(poses);
            let mut q = vec![0.0; nv];
            applied_forces(model, &k, vel, st.time, &st.ext, &st.angles, &mut q);
            let mut r = Vec::new();
            cons.eval(model, &k, st.time, &st.drives, &st.angles, &mut r);
            let mut bl = vec![0.0; nv];
            cons.add_gt_lambda(model, &st.flow, &r, &lambda, &mut bl);
            (0..nv).map(|i| q[i] - bl[i]).collect::<Vec<f64>>()
        };
        let base = net(&st.poses, &st.vel);
        let mut kmat = DMatrix::zeros(nv, nv);
        let mut cmat = DMatrix::zeros(nv, nv);
        for c in 0..nv {
            let (b, k) = (c / 6, c % 6);
            let eps = fd_step(&st.poses[b], k);
            let p = perturb(&kin, b, k, eps);
            let f = net(
                &p.base.poses.iter().enumerate().map(|(i, x)| if i == b { p.pose } else { *x }).collect::<Vec<_>>(),
                &st.vel,
            );
            let mut v2 = st.vel.clone();
            let ev = 1e-7 * v2[c].abs().max(1.0);
            v2[c] += ev;
            let fv = net(&st.poses, &v2);
            for r in 0..nv {
                kmat[(r, c)] = -(f[r] - base[r]) / eps;
                cmat[(r, c)] = -(fv[r] - base[r]) / ev;
            }
        }
        for b in 0..model.bodies.len() {
            let t = tangent_so3(&Vector3::new(incr[6 * b + 3], incr[6 * b + 4], incr[6 * b + 5]));
            let kc = kmat.columns(6 * b + 3, 3) * t;
            kmat.columns_mut(6 * b + 3, 3).copy_from(&kc);
        }
        let a = mass_matrix(model) + cmat * hg + kmat * hb;
        let err = (blocks.view((0, 0), (nv, nv)) - &a).amax();
        assert!(err < 1e-5 * a.amax(), "A block differs by {err}");
        let g = cons.jacobian(model, &rows, active, model.bodies.len(), Some(&st.flow));
        let err = (blocks.view((0, nv), (nv, active.len())) - g.transpose()).amax();
        assert!(err < 1e-12, "G block differs by {err}");
    }
}
