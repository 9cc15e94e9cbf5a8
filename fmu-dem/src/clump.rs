//! Rigid multi-sphere clumps: mass, centre of mass and inertia tensor of the UNION of possibly
//! overlapping spheres (each point counted once), principal axes, and the rigid-body step.
//!
//! Mass properties: the union is partitioned, every point belonging to the first sphere (in list
//! order) that contains it. For sphere i and a direction u from its centre c, the ray
//! c + s u, 0 ≤ s ≤ R_i, loses the intervals inside earlier spheres j (roots of
//! |c + s u − c_j|² = R_j²); over the kept intervals [a, b] the radial integrals are exact:
//! volume ∫s² ds = (b³ − a³)/3, first moment c (b³ − a³)/3 + u (b⁴ − a⁴)/4, second moment
//! c cᵀ(b³ − a³)/3 + (c uᵀ + u cᵀ)(b⁴ − a⁴)/4 + u uᵀ (b⁵ − a⁵)/5. Only the solid angle is
//! integrated numerically (Gauss–Legendre in cos θ × uniform φ), so a single sphere and
//! non-overlapping spheres are exact to round-off and overlaps converge fast; the result is
//! deterministic. The inertia tensor about the centre of mass is J = ρ (tr S I − S), S the
//! second moment about the centroid; its eigenvectors are the principal axes (right-handed).
//!
//! Rigid-body step (first order, kick–drift like the sphere integrator): F = Σ f_i,
//! T = Σ (x_i − X) × f_i + t_i; v ← v + (F/m + g) dt, X ← X + v dt; world angular momentum
//! L ← L + T dt; then the torque-free rotation over dt by the symplectic splitting of
//! Dullweber, Leimkuhler & McLachlan (1997, J. Chem. Phys. 107:5840): exact rotations about the
//! body axes 1, 2, 3, 2, 1 for dt/2, dt/2, dt, dt/2, dt/2, each q ← q·exp(θ e_k/2),
//! π ← R_k(θ)ᵀ π with θ = h π_k / I_k (π the body-frame angular momentum). |L| is kept exactly,
//! the kinetic energy to O(dt²) without drift. Members: x_i = X + q b_i, v_i = v + ω × (q b_i),
//! ω_i = ω = q (π ./ I). Members of one clump never contact each other (`neighbour.rs`).
//!
//! Member spheres are ordinary entries of the particle store (contacts unchanged), marked with
//! their clump; their `mass` is the clump mass (the body a contact accelerates, as the damping's
//! effective mass needs) and their `inertia` 2/5 m r² (rolling laws only). Energies and mass
//! totals of clumps come from [`ClumpSet`], not from the member entries.

use nalgebra::{Matrix3, SymmetricEigen, Unit, UnitQuaternion};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::domain::Aabb;
use crate::error::DemError;
use crate::particles::{Particles, NO_CLUMP};
use crate::Vec3;

/// One sphere of a clump shape, in the shape's own frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeSphere {
    /// Centre in the shape frame [m].
    pub offset: [f64; 3],
    /// Radius [m].
    pub radius: f64,
}

/// Mass properties of a union of spheres at unit density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Volume of the union [m³].
    pub volume: f64,
    /// Centroid in the shape frame [m].
    pub centroid: Vec3,
    /// Inertia tensor about the centroid, shape frame, per unit density [m⁵].
    pub inertia: Matrix3<f64>,
    /// Principal moments, ascending, per unit density [m⁵].
    pub principal: Vec3,
    /// Principal axes as columns (shape frame), right-handed.
    pub axes: Matrix3<f64>,
}

/// Polar (cos θ) and azimuthal quadrature points of the mass-property integration.
pub(crate) const QUAD_POLAR: usize = 256;
/// Azimuthal points.
pub(crate) const QUAD_AZIMUTH: usize = 512;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n, Golub-free classic recurrence).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let mut x = (std::f64::consts::PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for m in 2..=n {
                let p2 = ((2 * m - 1) as f64 * x * p1 - (m - 1) as f64 * p0) / m as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-15 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// Mass properties of the union of `spheres` (see the module documentation); errors name
/// `field` and the sphere at fault.
pub fn mass_properties(spheres: &[ShapeSphere], field: &str) -> Result<MassProperties, DemError> {
    if spheres.is_empty() {
        return Err(DemError::config(format!("{field}.spheres"), "needs at least one sphere"));
    }
    for (k, s) in spheres.iter().enumerate() {
        if !(s.radius.is_finite() && s.radius > 0.0) {
            return Err(DemError::param(format!("{field}.spheres[{k}].radius"), s.radius, "must be finite and > 0 m"));
        }
        if !s.offset.iter().all(|v| v.is_finite()) {
            return Err(DemError::config(format!("{field}.spheres[{k}].offset"), "must be finite"));
        }
        if spheres[..k].iter().any(|o| {
            let d = (Vec3::from(o.offset) - Vec3::from(s.offset)).norm();
            d + s.radius <= o.radius
        }) {
            return Err(DemError::config(
                format!("{field}.spheres[{k}]"),
                "lies entirely inside an earlier sphere (it would never touch anything)",
            ));
        }
    }
    let gl = gauss_legendre(QUAD_POLAR);
    let dphi = 2.0 * std::f64::consts::PI / QUAD_AZIMUTH as f64;
    let mut vol = 0.0;
    let mut first = Vec3::zeros();
    let mut second = Matrix3::zeros();
    let mut cut: Vec<(f64, f64)> = Vec::new();
    for (i, si) in spheres.iter().enumerate() {
        let c = Vec3::from(si.offset);
        let r = si.radius;
        // Accumulate Σ w (b³−a³)/3, Σ w u (b⁴−a⁴)/4, Σ w u uᵀ (b⁵−a⁵)/5 over directions.
        let mut m0 = 0.0;
        let mut m1 = Vec3::zeros();
        let mut m2 = Matrix3::zeros();
        for &(mu, wmu) in &gl {
            let st = (1.0 - mu * mu).max(0.0).sqrt();
            for k in 0..QUAD_AZIMUTH {
                let phi = (k as f64 + 0.5) * dphi;
                let u = Vec3::new(st * phi.cos(), st * phi.sin(), mu);
                let w = wmu * dphi;
                cut.clear();
                for sj in &spheres[..i] {
                    let d = c - Vec3::from(sj.offset);
                    let b = u.dot(&d);
                    let disc = b * b - (d.norm_squared() - sj.radius * sj.radius);
                    if disc > 0.0 {
                        let q = disc.sqrt();
                        let (lo, hi) = ((-b - q).max(0.0), (-b + q).min(r));
                        if hi > lo {
                            cut.push((lo, hi));
                        }
                    }
                }
                cut.sort_by(|a, b| a.0.total_cmp(&b.0));
                let mut s0 = 0.0;
                let (mut e3, mut e4, mut e5) = (0.0, 0.0, 0.0);
                let mut add = |a: f64, b: f64| {
                    e3 += (b.powi(3) - a.powi(3)) / 3.0;
                    e4 += (b.powi(4) - a.powi(4)) / 4.0;
                    e5 += (b.powi(5) - a.powi(5)) / 5.0;
                };
                for &(lo, hi) in &cut {
                    if lo > s0 {
                        add(s0, lo);
                    }
                    s0 = s0.max(hi);
                }
                if r > s0 {
                    add(s0, r);
                }
                m0 += w * e3;
                m1 += u * (w * e4);
                m2 += u * u.transpose() * (w * e5);
            }
        }
        vol += m0;
        first += c * m0 + m1;
        second += c * c.transpose() * m0 + (c * m1.transpose() + m1 * c.transpose()) + m2;
    }
    let centroid = first / vol;
    let s_c = second - centroid * centroid.transpose() * vol;
    let inertia = Matrix3::identity() * s_c.trace() - s_c;
    let inertia = 0.5 * (inertia + inertia.transpose());
    let eig = SymmetricEigen::new(inertia);
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let principal = Vec3::new(eig.eigenvalues[idx[0]], eig.eigenvalues[idx[1]], eig.eigenvalues[idx[2]]);
    let mut axes = Matrix3::from_columns(&[
        eig.eigenvectors.column(idx[0]).into_owned(),
        eig.eigenvectors.column(idx[1]).into_owned(),
        eig.eigenvectors.column(idx[2]).into_owned(),
    ]);
    if axes.determinant() < 0.0 {
        let c2 = -axes.column(2).into_owned();
        axes.set_column(2, &c2);
    }
    Ok(MassProperties { volume: vol, centroid, inertia, principal, axes })
}

/// A clump shape ready for use: spheres in the principal frame, mass properties for its material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClumpShape {
    /// Name (scenario `[[shapes]] name`).
    pub name: String,
    /// The spheres as given (shape frame).
    pub spheres: Vec<ShapeSphere>,
    /// Member centres in the principal frame, relative to the centre of mass [m].
    pub(crate) body_offsets: Vec<Vec3>,
    /// Density [kg/m³].
    pub density: f64,
    /// Volume of the union [m³].
    pub volume: f64,
    /// Centre of mass in the shape frame [m].
    pub centroid: Vec3,
    /// Principal moments of inertia [kg·m²].
    pub principal: Vec3,
    /// Rotation from the principal frame to the shape frame.
    pub(crate) frame: UnitQuaternion<f64>,
    /// Material index of the members.
    pub material: u16,
}

impl ClumpShape {
    /// Compute the shape's mass properties at `density` [kg/m³].
    pub fn new(name: &str, spheres: &[ShapeSphere], density: f64, material: u16) -> Result<Self, DemError> {
        let mp = mass_properties(spheres, &format!("shapes.{name}"))?;
        let rot = nalgebra::Rotation3::from_matrix_unchecked(mp.axes);
        let frame = UnitQuaternion::from_rotation_matrix(&rot);
        let inv = frame.inverse();
        let body_offsets = spheres.iter().map(|s| inv * (Vec3::from(s.offset) - mp.centroid)).collect();
        Ok(Self {
            name: name.to_string(),
            spheres: spheres.to_vec(),
            body_offsets,
            density,
            volume: mp.volume,
            centroid: mp.centroid,
            principal: mp.principal * density,
            frame,
            material,
        })
    }

    /// Mass [kg].
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.density * self.volume
    }

    /// Radius of the sphere about the centre of mass that holds every member [m].
    #[must_use]
    pub fn bounding_radius(&self) -> f64 {
        self.body_offsets.iter().zip(&self.spheres).map(|(b, s)| b.norm() + s.radius).fold(0.0, f64::max)
    }

    /// Smallest member radius [m].
    #[must_use]
    pub fn min_radius(&self) -> f64 {
        self.spheres.iter().map(|s| s.radius).fold(f64::INFINITY, f64::min)
    }
}

/// Where and how one clump starts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClumpPlacement {
    /// Shape index in the world's shape list.
    pub shape: u32,
    /// Size factor (offsets and radii scaled by it) [1].
    pub scale: f64,
    /// Centre of mass [m].
    pub pos: [f64; 3],
    /// Orientation of the shape frame, unit quaternion (w, x, y, z).
    pub quat: [f64; 4],
    /// Velocity of the centre of mass [m/s].
    pub vel: [f64; 3],
    /// Angular velocity [rad/s], world frame.
    pub omega: [f64; 3],
}

/// Every clump of the world, structure-of-arrays, in member-storage order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ClumpSet {
    /// Shapes.
    pub(crate) shapes: Vec<ClumpShape>,
    pub(crate) shape: Vec<u32>,
    pub(crate) scale: Vec<f64>,
    /// Storage index of the first member (members are contiguous).
    pub(crate) first: Vec<u32>,
    pub(crate) pos: Vec<Vec3>,
    pub(crate) vel: Vec<Vec3>,
    /// Principal frame → world.
    pub(crate) quat: Vec<UnitQuaternion<f64>>,
    /// Angular momentum about the centre of mass, world frame [kg·m²/s].
    pub(crate) ang_mom: Vec<Vec3>,
}

/// State of one clump, read-only view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClumpState {
    /// Shape index.
    pub shape: u32,
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass [m].
    pub pos: Vec3,
    /// Velocity [m/s].
    pub vel: Vec3,
    /// Principal frame → world.
    pub quat: UnitQuaternion<f64>,
    /// Angular momentum about the centre of mass, world frame [kg·m²/s].
    pub ang_mom: Vec3,
    /// Angular velocity, world frame [rad/s].
    pub omega: Vec3,
    /// Principal moments of inertia [kg·m²].
    pub principal: Vec3,
}

fn rotate_about(q: &mut UnitQuaternion<f64>, pi: &mut Vec3, k: usize, theta: f64) {
    let axis = Unit::new_unchecked(match k {
        0 => Vec3::x(),
        1 => Vec3::y(),
        _ => Vec3::z(),
    });
    let r = UnitQuaternion::from_axis_angle(&axis, theta);
    *q *= r;
    *pi = r.inverse() * *pi;
}

/// Torque-free rotation over `h` [s]: DLM splitting 1, 2, 3, 2, 1.
pub(crate) fn free_rotation(q: &mut UnitQuaternion<f64>, l_world: &Vec3, inertia: &Vec3, h: f64) {
    let mut pi = q.inverse() * l_world;
    for (k, f) in [(0, 0.5), (1, 0.5), (2, 1.0), (1, 0.5), (0, 0.5)] {
        let theta = f * h * pi[k] / inertia[k];
        rotate_about(q, &mut pi, k, theta);
    }
    *q = UnitQuaternion::new_normalize(q.into_inner());
}

impl ClumpSet {
    /// Number of clumps.
    #[must_use]
    pub fn len(&self) -> usize {
        self.shape.len()
    }

    /// No clumps?
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.shape.is_empty()
    }

    /// Shapes.
    #[must_use]
    pub fn shapes(&self) -> &[ClumpShape] {
        &self.shapes
    }

    /// Index of shape `name`.
    #[must_use]
    pub fn shape_index(&self, name: &str) -> Option<usize> {
        self.shapes.iter().position(|s| s.name == name)
    }

    pub(crate) fn add_shape(&mut self, s: ClumpShape) -> Result<u32, DemError> {
        if self.shape_index(&s.name).is_some() {
            return Err(DemError::config(format!("shapes.{}", s.name), "duplicate shape name"));
        }
        self.shapes.push(s);
        Ok(self.shapes.len() as u32 - 1)
    }

    /// Mass of clump `c` [kg].
    pub(crate) fn mass_of(&self, c: usize) -> f64 {
        self.shapes[self.shape[c] as usize].mass() * self.scale[c].powi(3)
    }

    fn inertia_of(&self, c: usize) -> Vec3 {
        self.shapes[self.shape[c] as usize].principal * self.scale[c].powi(5)
    }

    /// Inertia tensor of clump `c` about its centre of mass, world frame, R diag(I) Rᵀ [kg·m²].
    pub(crate) fn inertia_world(&self, c: usize) -> Matrix3<f64> {
        let r = self.quat[c].to_rotation_matrix().into_inner();
        r * Matrix3::from_diagonal(&self.inertia_of(c)) * r.transpose()
    }

    /// State of clump `c`.
    #[must_use]
    pub fn state(&self, c: usize) -> ClumpState {
        let inertia = self.inertia_of(c);
        let q = self.quat[c];
        let pi = q.inverse() * self.ang_mom[c];
        ClumpState {
            shape: self.shape[c],
            mass: self.mass_of(c),
            pos: self.pos[c],
            vel: self.vel[c],
            quat: q,
            ang_mom: self.ang_mom[c],
            omega: q * pi.component_div(&inertia),
            principal: inertia,
        }
    }

    /// Kinetic energy of all clumps (translational, rotational) [J], in clump order.
    #[must_use]
    pub fn kinetic_energy(&self) -> (f64, f64) {
        let (mut t, mut r) = (0.0, 0.0);
        for c in 0..self.len() {
            let s = self.state(c);
            t += 0.5 * s.mass * s.vel.norm_squared();
            r += 0.5 * s.ang_mom.dot(&s.omega);
        }
        (t, r)
    }

    /// Gravitational potential energy −Σ m g·X [J].
    #[must_use]
    pub fn potential_energy(&self, gravity: &Vec3) -> f64 {
        (0..self.len()).map(|c| -self.mass_of(c) * gravity.dot(&self.pos[c])).sum()
    }

    /// Total mass [kg].
    #[must_use]
    pub fn total_mass(&self) -> f64 {
        (0..self.len()).map(|c| self.mass_of(c)).sum()
    }

    /// Total linear momentum [kg·m/s].
    #[must_use]
    pub fn momentum(&self) -> Vec3 {
        (0..self.len()).fold(Vec3::zeros(), |a, c| a + self.vel[c] * self.mass_of(c))
    }

    /// Append clump `pl` (validated) with member ids from `next_id`; returns the members added.
    pub(crate) fn push(
        &mut self,
        p: &mut Particles,
        pl: &ClumpPlacement,
        next_id: &mut u32,
    ) -> Result<usize, DemError> {
        let sh = self
            .shapes
            .get(pl.shape as usize)
            .ok_or_else(|| DemError::config("clump.shape", format!("unknown shape index {}", pl.shape)))?;
        if !(pl.scale.is_finite() && pl.scale > 0.0) {
            return Err(DemError::param("clump.scale", pl.scale, "must be finite and > 0"));
        }
        if !pl.pos.iter().chain(&pl.vel).chain(&pl.omega).all(|v| v.is_finite()) {
            return Err(DemError::config("clump.pos/vel/omega", "must be finite"));
        }
        let qv = nalgebra::Quaternion::new(pl.quat[0], pl.quat[1], pl.quat[2], pl.quat[3]);
        let qn = qv.norm();
        if !(qn.is_finite() && (qn - 1.0).abs() < 1e-6) {
            return Err(DemError::param("clump.quat", qn, "must be a unit quaternion (w, x, y, z)"));
        }
        let q = UnitQuaternion::new_normalize(qv) * sh.frame;
        let c = self.len();
        let m = sh.mass() * pl.scale.powi(3);
        let inertia = sh.principal * pl.scale.powi(5);
        let omega = Vec3::from(pl.omega);
        let pi = (q.inverse() * omega).component_mul(&inertia);
        let l = q * pi;
        let x = Vec3::from(pl.pos);
        let v = Vec3::from(pl.vel);
        self.shape.push(pl.shape);
        self.scale.push(pl.scale);
        self.first.push(p.len() as u32);
        self.pos.push(x);
        self.vel.push(v);
        self.quat.push(q);
        self.ang_mom.push(l);
        for (b, s) in sh.body_offsets.iter().zip(&sh.spheres) {
            let r = q * (b * pl.scale);
            let rad = s.radius * pl.scale;
            p.push_member(
                *next_id,
                x + r,
                v + omega.cross(&r),
                omega,
                rad,
                m,
                0.4 * m * rad * rad,
                sh.material,
                c as u32,
            );
            *next_id += 1;
        }
        Ok(sh.spheres.len())
    }

    /// Rigid-body step of every clump (see the module documentation); members follow. The
    /// outcome folds in the members' displacement and speed, and the centres' domain test.
    pub(crate) fn integrate(
        &mut self,
        ctx: &crate::integrate::IntegrateCtx<'_>,
        p: &mut Particles,
        force: &[Vec3],
        torque: &[Vec3],
        ref_pos: &[Vec3],
    ) -> crate::integrate::IntegrateOutcome {
        let dt = ctx.dt;
        let g = ctx.gravity;
        let vmax2 = ctx.max_speed * ctx.max_speed;
        let n = self.len();
        // Body update in parallel (each clump reads only its members), members written after.
        let shapes = &self.shapes;
        let ends: Vec<usize> =
            (0..n).map(|c| self.first[c] as usize + shapes[self.shape[c] as usize].spheres.len()).collect();
        let first = &self.first;
        let shape = &self.shape;
        let scale = &self.scale;
        let (pos, vel, quat, ang_mom) = (&mut self.pos, &mut self.vel, &mut self.quat, &mut self.ang_mom);
        let pp = &*p;
        (pos.par_iter_mut(), vel.par_iter_mut(), quat.par_iter_mut(), ang_mom.par_iter_mut())
            .into_par_iter()
            .enumerate()
            .with_min_len(256)
            .for_each(|(c, (x, v, q, l))| {
                let sh = &shapes[shape[c] as usize];
                let s = scale[c];
                let m = sh.mass() * s.powi(3);
                let inertia = sh.principal * s.powi(5);
                let mut f = Vec3::zeros();
                let mut t = Vec3::zeros();
                for i in first[c] as usize..ends[c] {
                    f += force[i];
                    t += (pp.pos[i] - *x).cross(&force[i]) + torque[i];
                }
                *v += (f / m + g) * dt;
                *x += *v * dt;
                *l += t * dt;
                free_rotation(q, l, &inertia, dt);
            });
        let mut out = crate::integrate::IntegrateOutcome::default();
        for (c, &end) in ends.iter().enumerate() {
            let sh = &self.shapes[self.shape[c] as usize];
            let s = self.scale[c];
            let inertia = sh.principal * s.powi(5);
            let q = self.quat[c];
            let omega = q * (q.inverse() * self.ang_mom[c]).component_div(&inertia);
            let (x, v) = (self.pos[c], self.vel[c]);
            for (k, i) in (self.first[c] as usize..end).enumerate() {
                let r = q * (sh.body_offsets[k] * s);
                p.pos[i] = x + r;
                p.vel[i] = v + omega.cross(&r);
                p.omega[i] = omega;
                out.max_disp2 = out.max_disp2.max((p.pos[i] - ref_pos[i]).norm_squared());
                let s2 = p.vel[i].norm_squared();
                out.max_speed2 = out.max_speed2.max(s2);
                let finite = p.pos[i].iter().chain(p.vel[i].iter()).chain(omega.iter()).all(|c| c.is_finite());
                out.bad |= !finite || s2 > vmax2;
            }
            out.outside |= !ctx.domain.contains(&x);
        }
        out
    }

    /// Remove free particles whose centre is outside `domain` and clumps whose centre of mass
    /// is (with all their members); returns the number of particle entries removed.
    pub(crate) fn remove_outside(&mut self, p: &mut Particles, domain: &Aabb) -> usize {
        let keep_clump: Vec<bool> = self.pos.iter().map(|x| domain.contains(x)).collect();
        let keep: Vec<bool> = (0..p.len())
            .map(|i| match p.clump[i] {
                NO_CLUMP => domain.contains(&p.pos[i]),
                c => keep_clump[c as usize],
            })
            .collect();
        self.retain(p, &keep_clump, &keep)
    }

    /// Store the clumps in the order `order` (clump k is the old clump `order[k]`) and renumber
    /// the members' clump indices; `first` must then be set by [`Self::index_members`].
    pub(crate) fn permute(&mut self, p: &mut Particles, order: &[usize]) {
        use crate::particles::take;
        take(&mut self.shape, order);
        take(&mut self.scale, order);
        take(&mut self.pos, order);
        take(&mut self.vel, order);
        take(&mut self.quat, order);
        take(&mut self.ang_mom, order);
        let mut new_index = vec![NO_CLUMP; order.len()];
        for (k, &c) in order.iter().enumerate() {
            new_index[c] = k as u32;
        }
        for c in p.clump.iter_mut() {
            if *c != NO_CLUMP {
                *c = new_index[*c as usize];
            }
        }
    }

    /// Set each clump's first member index from the particles' clump indices.
    pub(crate) fn index_members(&mut self, p: &Particles) {
        self.first = vec![0; self.len()];
        let mut seen = vec![false; self.len()];
        for (i, &c) in p.clump.iter().enumerate() {
            if c != NO_CLUMP && !seen[c as usize] {
                seen[c as usize] = true;
                self.first[c as usize] = i as u32;
            }
        }
    }

    /// Keep the particles with `keep[i]` and the clumps with `keep_clump[c]` (a clump's members
    /// must share its flag); renumbers clumps and members' first indices.
    pub(crate) fn retain(&mut self, p: &mut Particles, keep_clump: &[bool], keep: &[bool]) -> usize {
        let mut new_index = vec![NO_CLUMP; self.len()];
        let mut w = 0;
        for c in 0..self.len() {
            if keep_clump[c] {
                new_index[c] = w as u32;
                self.shape[w] = self.shape[c];
                self.scale[w] = self.scale[c];
                self.pos[w] = self.pos[c];
                self.vel[w] = self.vel[c];
                self.quat[w] = self.quat[c];
                self.ang_mom[w] = self.ang_mom[c];
                w += 1;
            }
        }
        self.shape.truncate(w);
        self.scale.truncate(w);
        self.pos.truncate(w);
        self.vel.truncate(w);
        self.quat.truncate(w);
        self.ang_mom.truncate(w);
        let gone = p.retain(keep);
        for c in p.clump.iter_mut() {
            if *c != NO_CLUMP {
                *c = new_index[*c as usize];
            }
        }
        self.index_members(p);
        gone
    }
}

/// Names of the built-in shapes (see [`library`]).
pub const LIBRARY: &[&str] = &[
    "soil_1",
    "soil_3_line",
    "soil_3_triangle",
    "soybean_5",
    "wheat_5",
    "maize_horse_tooth",
    "maize_spherical_cone",
    "maize_spherical",
];

fn sph(x: f64, y: f64, z: f64, r: f64) -> ShapeSphere {
    // Library values are written in millimetres.
    ShapeSphere { offset: [x * 1e-3, y * 1e-3, z * 1e-3], radius: r * 1e-3 }
}

/// Built-in clump shapes of the papers, spheres in the shape frame [m].
///
/// Sources: the papers give the sphere COUNTS and, for the soil, the radius; they give the
/// layouts only as figures, so the offsets and the seed radii below are ASSUMED from typical
/// kernel dimensions and should be calibrated before quantitative use.
/// - `soil_1`, `soil_3_line`, `soil_3_triangle`: seed 000 §2.2.2 / Figure 12 (1-sphere and two
///   3-sphere soil particles; "the soil particle radius was magnified to 10 mm"): spheres of
///   r = 10 mm (paper); 3-sphere centre spacing 8 mm in a line / a 10 mm triangle (assumed).
/// - `soybean_5`: seed 000 §2.2.2 / Figure 10 (5-sphere soybean): five spheres along x,
///   r = 2.3, 2.9, 3.1, 2.9, 2.3 mm at x = −1.6, −0.8, 0, 0.8, 1.6 mm, about 7.8 × 6.2 × 6.2 mm
///   (assumed, typical soybean 7–8 × 6–7 × 5–6 mm).
/// - `wheat_5`: seed 001 §2.3.1 / Figure 5d (wheat seed "based on its actual dimensions"; the
///   sphere count is not stated): five spheres along x, r = 1.2, 1.6, 1.7, 1.6, 1.2 mm at
///   x = −2, −1, 0, 1, 2 mm, about 6.4 × 3.4 × 3.4 mm (assumed, typical kernel 6–7 × 3–3.5 mm).
/// - `maize_horse_tooth`: seed 003 §2.3 / Figure 4a ("nine unequal spherical particles"): three
///   rows of three in the x–y plane, radii 2.6/2.8/2.6, 2.4/2.6/2.4, 1.8/2.0/1.8 mm, about
///   9 × 11 × 5.6 mm (assumed, dent maize 8–10 × 10–12 × 4–6 mm).
/// - `maize_spherical_cone`: seed 003 Figure 4b ("three unequal radius spherical particles"):
///   r = 4.0, 3.0, 2.0 mm at y = 0, 3.5, 6.0 mm (assumed).
/// - `maize_spherical`: seed 003 Figure 4c (one sphere): r = 4.5 mm (assumed).
#[must_use]
pub fn library(name: &str) -> Option<Vec<ShapeSphere>> {
    Some(match name {
        "soil_1" => vec![sph(0.0, 0.0, 0.0, 10.0)],
        "soil_3_line" => vec![sph(-8.0, 0.0, 0.0, 10.0), sph(0.0, 0.0, 0.0, 10.0), sph(8.0, 0.0, 0.0, 10.0)],
        "soil_3_triangle" => {
            let h = 10.0 * 3f64.sqrt() / 2.0;
            vec![sph(-5.0, -h / 3.0, 0.0, 10.0), sph(5.0, -h / 3.0, 0.0, 10.0), sph(0.0, 2.0 * h / 3.0, 0.0, 10.0)]
        }
        "soybean_5" => vec![
            sph(-1.6, 0.0, 0.0, 2.3),
            sph(-0.8, 0.0, 0.0, 2.9),
            sph(0.0, 0.0, 0.0, 3.1),
            sph(0.8, 0.0, 0.0, 2.9),
            sph(1.6, 0.0, 0.0, 2.3),
        ],
        "wheat_5" => vec![
            sph(-2.0, 0.0, 0.0, 1.2),
            sph(-1.0, 0.0, 0.0, 1.6),
            sph(0.0, 0.0, 0.0, 1.7),
            sph(1.0, 0.0, 0.0, 1.6),
            sph(2.0, 0.0, 0.0, 1.2),
        ],
        "maize_horse_tooth" => vec![
            sph(-2.2, 3.0, 0.0, 2.6),
            sph(0.0, 3.0, 0.0, 2.8),
            sph(2.2, 3.0, 0.0, 2.6),
            sph(-2.0, 0.0, 0.0, 2.4),
            sph(0.0, 0.0, 0.0, 2.6),
            sph(2.0, 0.0, 0.0, 2.4),
            sph(-1.4, -3.0, 0.0, 1.8),
            sph(0.0, -3.0, 0.0, 2.0),
            sph(1.4, -3.0, 0.0, 1.8),
        ],
        "maize_spherical_cone" => vec![sph(0.0, 0.0, 0.0, 4.0), sph(0.0, 3.5, 0.0, 3.0), sph(0.0, 6.0, 0.0, 2.0)],
        "maize_spherical" => vec![sph(0.0, 0.0, 0.0, 4.5)],
        _ => return None,
    })
}
