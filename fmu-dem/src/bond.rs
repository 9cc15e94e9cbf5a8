//! Bonded-particle model, EDEM "Bonding V2" (Potyondy & Cundall 2004 parallel bond, as
//! `/work/shared/FORCE_LAWS.md` documents it): a bond between two spheres (or a sphere and a
//! fixed anchor) carries a normal force, a tangential force, a twisting and a bending moment,
//! built up incrementally from zero at formation:
//!
//! δFn = −vn Sn A δt, δFt = −vt St A δt, δMn = −ωn St J δt, δMt = −ωt Sn (J/2) δt,
//!
//! with A = π R_B², J = ½ π R_B⁴, R_B = `radius_factor` × the smaller sphere radius, Sn, St the
//! normal and tangential stiffness per unit area [N/m³], v and ω the relative velocity at the
//! bond point and the relative angular velocity, split along and across the bond axis n. A bond
//! breaks, for good, in the first step in which
//!
//! σ = −Fn/A + 2|Mt| R_B/J > σc   or   τ = |Ft|/A + |Mn| R_B/J > τc
//!
//! (Fn < 0 is tension); a broken bond exerts nothing from that step on and is never re-formed.
//!
//! Geometry: n points from sphere a to sphere b, the bond point lies halfway between the two
//! surfaces along n. The stored tangential force and bending moment are turned with the bond
//! axis each step (projected on the new tangent plane, magnitude kept). A rigid motion of the
//! pair gives zero increments. No damping (EDEM's Bonding V2 has none).
//!
//! Contact between bonded spheres: while a bond is intact the contact law is not evaluated for
//! its two spheres (their contact output and tangential history are zeroed before accumulation);
//! the bond carries compression as well as tension, so overlapping spheres (say centres 3 mm
//! apart, diameter 5 mm) can be bonded at rest. Once a bond
//! is broken the pair is an ordinary contact: if the spheres then overlap, the normal contact
//! law acts on the whole overlap.
//!
//! Order: bond forces are evaluated in parallel into per-bond slots and added to the particle
//! sums after the contacts, in bond order (sorted by the two ids), so the sums do not depend on
//! the thread count.
//!
//! Bonds on clump members (the straw's rigid elements, `straw.rs`): the loads go to the member
//! sphere's slots like any sphere's, and the clump step (`clump.rs`) turns them into the clump's
//! force and its torque about the centre of mass, T = Σ (x_i − X) × f_i + t_i.
//!
//! Time step: each bond's highest frequency is that of the two rigid bodies it joins (free
//! sphere: m, 2/5 m r² I; clump member: its clump's mass and world inertia tensor about the
//! centre of mass; anchor: fixed), linearised about the bond's current geometry: with the bond
//! point c, the relative velocity at c is G q̇ and the relative spin H q̇ (q̇ = the bodies'
//! (v, ω); G = [−I, [c − X_a]×, I, −[c − X_b]×], H = [0, −I, 0, I]), the stiffness
//! K = Gᵀ (k_a n nᵀ + k_s (I − n nᵀ)) G + Hᵀ (k_t n nᵀ + k_b (I − n nᵀ)) H, and ω² the largest
//! eigenvalue of M⁻¹K (M = diag(m_a I, J_a, m_b I, J_b)), found as that of L⁻¹ K L⁻ᵀ with
//! M = L Lᵀ. A step is refused if dt·ω > 0.5 for the stiffest bond.

use nalgebra::{DMatrix, Matrix3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::clump::ClumpSet;
use crate::error::DemError;
use crate::particles::{Particles, NO_CLUMP};
use crate::Vec3;

/// Bonding V2 parameters of one bond.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BondParams {
    /// Normal stiffness per unit area Sn [N/m³].
    pub normal_stiffness: f64,
    /// Tangential stiffness per unit area St [N/m³].
    pub tangential_stiffness: f64,
    /// Critical normal (tensile) stress σc [Pa]; infinite = never breaks in tension.
    pub critical_normal_stress: f64,
    /// Critical shear stress τc [Pa]; infinite = never breaks in shear.
    pub critical_shear_stress: f64,
    /// Bond disc radius as a fraction of the smaller sphere radius [1].
    #[serde(default = "one")]
    pub radius_factor: f64,
}

fn one() -> f64 {
    1.0
}

impl BondParams {
    /// Check ranges; `prefix` names the table in errors.
    pub fn validate(&self, prefix: &str) -> Result<(), DemError> {
        let pos = |k: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(DemError::param(format!("{prefix}.{k}"), v, "must be finite and > 0"))
            }
        };
        pos("normal_stiffness", self.normal_stiffness)?;
        pos("tangential_stiffness", self.tangential_stiffness)?;
        pos("radius_factor", self.radius_factor)?;
        for (k, v) in [
            ("critical_normal_stress", self.critical_normal_stress),
            ("critical_shear_stress", self.critical_shear_stress),
        ] {
            if v.is_nan() || v <= 0.0 {
                return Err(DemError::param(format!("{prefix}.{k}"), v, "must be > 0 Pa"));
            }
        }
        Ok(())
    }

    /// Bond disc radius R_B [m] for spheres of radii `ra`, `rb`.
    #[must_use]
    pub fn bond_radius(&self, ra: f64, rb: f64) -> f64 {
        self.radius_factor * ra.min(rb)
    }

    /// Axial stiffness Sn·A [N/m], shear stiffness St·A [N/m], twisting stiffness St·J
    /// [N·m/rad] and bending stiffness Sn·J/2 [N·m/rad] of a bond of disc radius `rb` [m].
    #[must_use]
    pub fn stiffnesses(&self, rb: f64) -> [f64; 4] {
        let (a, j) = disc(rb);
        [
            self.normal_stiffness * a,
            self.tangential_stiffness * a,
            self.tangential_stiffness * j,
            self.normal_stiffness * 0.5 * j,
        ]
    }
}

/// Area A = π R² [m²] and polar moment J = ½ π R⁴ [m⁴] of a bond disc.
#[must_use]
pub fn disc(r: f64) -> (f64, f64) {
    let a = std::f64::consts::PI * r * r;
    (a, 0.5 * a * r * r)
}

/// The rigid body a bond end moves with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndBody {
    /// Mass [kg].
    pub mass: f64,
    /// Inertia tensor about the centre of mass, world frame [kg·m²].
    pub inertia: Matrix3<f64>,
    /// Centre of mass [m].
    pub centre: Vec3,
}

impl EndBody {
    /// The body of the sphere at storage index `i`: itself, or its clump.
    pub(crate) fn of(p: &Particles, clumps: &ClumpSet, i: usize) -> Self {
        match p.clump[i] {
            NO_CLUMP => Self { mass: p.mass[i], inertia: Matrix3::identity() * p.inertia[i], centre: p.pos[i] },
            c => {
                let c = c as usize;
                Self { mass: clumps.mass_of(c), inertia: clumps.inertia_world(c), centre: clumps.pos[c] }
            }
        }
    }
}

fn skew(v: &Vec3) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Highest natural frequency ω [rad/s] of one bond of `params` between sphere `a` (centre
/// `pa`, radius `ra`, on body `body_a`) and sphere `b` on `body_b` (`None`: a fixed anchor of
/// radius `ra` centred at `pb`); see the module documentation.
#[must_use]
pub fn bond_omega(
    params: &BondParams,
    pa: Vec3,
    ra: f64,
    body_a: &EndBody,
    pb: Vec3,
    rb: f64,
    body_b: Option<&EndBody>,
) -> f64 {
    let d = pb - pa;
    let dist = d.norm();
    let n = if dist > 0.0 { d / dist } else { Vec3::x() };
    let c = pa + n * (ra + 0.5 * (dist - ra - rb));
    let [ka, ks, kt, kb] = params.stiffnesses(params.bond_radius(ra, rb));
    let nn = n * n.transpose();
    let lin = nn * ka + (Matrix3::identity() - nn) * ks;
    let rot = nn * kt + (Matrix3::identity() - nn) * kb;
    let bodies: Vec<(&EndBody, f64)> = std::iter::once((body_a, -1.0)).chain(body_b.map(|b| (b, 1.0))).collect();
    let dof = 6 * bodies.len();
    let mut g = DMatrix::<f64>::zeros(3, dof);
    let mut h = DMatrix::<f64>::zeros(3, dof);
    let mut m = DMatrix::<f64>::zeros(dof, dof);
    for (k, (body, sign)) in bodies.iter().enumerate() {
        let o = 6 * k;
        let arm = -skew(&(c - body.centre));
        for r in 0..3 {
            g[(r, o + r)] = *sign;
            h[(r, o + 3 + r)] = *sign;
            m[(o + r, o + r)] = body.mass;
            for q in 0..3 {
                g[(r, o + 3 + q)] = sign * arm[(r, q)];
                m[(o + 3 + r, o + 3 + q)] = body.inertia[(r, q)];
            }
        }
    }
    let lin = DMatrix::from_iterator(3, 3, lin.iter().copied());
    let rot = DMatrix::from_iterator(3, 3, rot.iter().copied());
    let k = g.transpose() * lin * &g + h.transpose() * rot * &h;
    let Some(chol) = m.cholesky() else { return f64::INFINITY };
    let l = chol.l();
    let x = l.solve_lower_triangular(&k).unwrap_or_else(|| DMatrix::from_element(dof, dof, f64::INFINITY));
    let a = l.solve_lower_triangular(&x.transpose()).unwrap_or_else(|| DMatrix::from_element(dof, dof, f64::INFINITY));
    let a = (&a + a.transpose()) * 0.5;
    if !a.iter().all(|v| v.is_finite()) {
        return f64::INFINITY;
    }
    let w2 = a.symmetric_eigenvalues().iter().copied().fold(0.0, f64::max);
    w2.sqrt()
}

/// The second end of a bond.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum BondEnd {
    /// Another particle, by id.
    Particle(u32),
    /// A fixed virtual sphere (same radius as the first) centred at this point [m]: a clamp.
    Anchor([f64; 3]),
}

/// One bond and its state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Bond {
    /// First particle id (the smaller one for particle–particle bonds).
    pub a: u32,
    /// Second end.
    pub b: BondEnd,
    /// Parameters.
    pub params: BondParams,
    /// Normal force on b along n [N] (negative = tension).
    pub normal_force: f64,
    /// Tangential force on b [N].
    pub tangential_force: [f64; 3],
    /// Twisting moment on b about n [N·m].
    pub twisting_moment: f64,
    /// Bending moment on b [N·m].
    pub bending_moment: [f64; 3],
    /// Bond axis of the last step (a → b).
    axis: [f64; 3],
    /// Largest normal stress σ and shear stress τ of the last evaluation [Pa].
    pub stress: [f64; 2],
    /// Time of breakage [s], if broken.
    pub broken_at: Option<f64>,
}

impl Bond {
    /// An unloaded bond; `axis` is the initial a → b direction.
    fn new(a: u32, b: BondEnd, params: BondParams, axis: Vec3) -> Self {
        Self {
            a,
            b,
            params,
            normal_force: 0.0,
            tangential_force: [0.0; 3],
            twisting_moment: 0.0,
            bending_moment: [0.0; 3],
            axis: axis.into(),
            stress: [0.0; 2],
            broken_at: None,
        }
    }

    /// Whether the bond still holds.
    #[must_use]
    pub fn intact(&self) -> bool {
        self.broken_at.is_none()
    }

    fn key(&self) -> (u32, u32) {
        match self.b {
            BondEnd::Particle(b) => (self.a, b),
            BondEnd::Anchor(_) => (self.a, u32::MAX),
        }
    }
}

/// Kinematic state of one bond end.
#[derive(Clone, Copy, Debug)]
pub struct EndState {
    /// Centre [m].
    pub pos: Vec3,
    /// Velocity [m/s].
    pub vel: Vec3,
    /// Angular velocity [rad/s].
    pub omega: Vec3,
    /// Radius [m].
    pub radius: f64,
}

/// Loads of one bond evaluation: force on b (a gets the opposite) and torques about each centre.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BondLoads {
    /// Force on b [N].
    pub force_b: Vec3,
    /// Torque on a about its centre [N·m].
    pub torque_a: Vec3,
    /// Torque on b about its centre [N·m].
    pub torque_b: Vec3,
    /// The bond broke in this evaluation.
    pub broke: bool,
}

fn turn(v: [f64; 3], n: &Vec3) -> Vec3 {
    let v = Vec3::from(v);
    let mag = v.norm();
    let p = v - n * n.dot(&v);
    let pm = p.norm();
    if pm > 0.0 {
        p * (mag / pm)
    } else {
        Vec3::zeros()
    }
}

/// Advance one intact bond by `dt` [s] at time `time` [s] (the end of the step, recorded on
/// breakage): update its forces and moments, check breakage, return the loads.
pub fn update_bond(bond: &mut Bond, a: &EndState, b: &EndState, dt: f64, time: f64) -> BondLoads {
    if !bond.intact() {
        return BondLoads::default();
    }
    let d = b.pos - a.pos;
    let dist = d.norm();
    let n = if dist > 0.0 { d / dist } else { Vec3::from(bond.axis) };
    let c = a.pos + n * (a.radius + 0.5 * (dist - a.radius - b.radius));
    let va = a.vel + a.omega.cross(&(c - a.pos));
    let vb = b.vel + b.omega.cross(&(c - b.pos));
    let v = vb - va;
    let vn = v.dot(&n);
    let vt = v - n * vn;
    let w = b.omega - a.omega;
    let wn = w.dot(&n);
    let wt = w - n * wn;
    let p = &bond.params;
    let rb = p.bond_radius(a.radius, b.radius);
    let (area, j) = disc(rb);
    let mut fnorm = bond.normal_force;
    let mut ft = turn(bond.tangential_force, &n);
    let mut mn = bond.twisting_moment;
    let mut mt = turn(bond.bending_moment, &n);
    fnorm -= vn * p.normal_stiffness * area * dt;
    ft -= vt * (p.tangential_stiffness * area * dt);
    mn -= wn * p.tangential_stiffness * j * dt;
    mt -= wt * (p.normal_stiffness * 0.5 * j * dt);
    let sigma = -fnorm / area + 2.0 * mt.norm() * rb / j;
    let tau = ft.norm() / area + mn.abs() * rb / j;
    bond.normal_force = fnorm;
    bond.tangential_force = ft.into();
    bond.twisting_moment = mn;
    bond.bending_moment = mt.into();
    bond.axis = n.into();
    bond.stress = [sigma, tau];
    if sigma > p.critical_normal_stress || tau > p.critical_shear_stress {
        bond.broken_at = Some(time);
        return BondLoads { broke: true, ..BondLoads::default() };
    }
    let f = n * fnorm + ft;
    let m = n * mn + mt;
    BondLoads { force_b: f, torque_a: (c - a.pos).cross(&(-f)) - m, torque_b: (c - b.pos).cross(&f) + m, broke: false }
}

/// All bonds of a world, sorted by (a, b) id (anchors last for a given a). Equality compares
/// the bonds, counters and scheduled pairs, not the caches.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct BondSet {
    bonds: Vec<Bond>,
    /// Bonds broken so far.
    broken: u64,
    /// Bonds dropped because a particle left the domain.
    dropped: u64,
    /// Listed pairs waiting for their formation time: (time [s], a id, b id, params).
    pending: Vec<(f64, u32, u32, BondParams)>,
    /// Highest bond frequency so far [rad/s] (see `check_time_step`).
    #[serde(default)]
    max_omega: f64,
    #[serde(skip)]
    scratch: Vec<(usize, usize, BondLoads)>,
    /// Storage indices of the bond ends (cache, see `resolve`).
    #[serde(skip)]
    idx: Vec<(usize, usize)>,
    /// Sorted bonded index pairs (cache) and the (bond count, broken count) it was built for.
    #[serde(skip)]
    masked: Vec<[u32; 2]>,
    #[serde(skip)]
    masked_for: Option<(usize, u64)>,
}

impl PartialEq for BondSet {
    fn eq(&self, o: &Self) -> bool {
        self.bonds == o.bonds && self.broken == o.broken && self.dropped == o.dropped && self.pending == o.pending
    }
}

impl BondSet {
    /// The bonds, sorted by id pair.
    #[must_use]
    pub fn bonds(&self) -> &[Bond] {
        &self.bonds
    }

    /// Number of bonds (intact or broken).
    #[must_use]
    pub fn len(&self) -> usize {
        self.bonds.len()
    }

    /// True without bonds.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.bonds.is_empty() && self.pending.is_empty()
    }

    /// Number of intact bonds.
    #[must_use]
    pub fn intact_count(&self) -> usize {
        self.bonds.iter().filter(|b| b.intact()).count()
    }

    /// Bonds broken so far.
    #[must_use]
    pub fn broken_count(&self) -> u64 {
        self.broken
    }

    /// Bonds dropped because one of their particles was removed from the domain.
    #[must_use]
    pub fn dropped_count(&self) -> u64 {
        self.dropped
    }

    /// Add a bond between particles `a` ≠ `b` (ids) at the current state `p` (clump members
    /// move with their clump in `clumps`); errors name the pair. A second bond on the same pair
    /// is refused.
    pub fn add(
        &mut self,
        p: &Particles,
        clumps: &ClumpSet,
        a: u32,
        b: u32,
        params: BondParams,
    ) -> Result<(), DemError> {
        let field = || format!("bonds.pair [{a}, {b}]");
        params.validate(&field())?;
        if a == b {
            return Err(DemError::config(field(), "a particle cannot be bonded to itself"));
        }
        let (a, b) = (a.min(b), a.max(b));
        let ia = p.id.binary_search(&a).map_err(|_| DemError::config(field(), format!("no particle with id {a}")))?;
        let ib = p.id.binary_search(&b).map_err(|_| DemError::config(field(), format!("no particle with id {b}")))?;
        let axis = (p.pos[ib] - p.pos[ia]).try_normalize(0.0).unwrap_or(Vec3::x());
        if p.clump[ia] != NO_CLUMP && p.clump[ia] == p.clump[ib] {
            return Err(DemError::config(field(), "both spheres belong to one rigid clump"));
        }
        self.insert(Bond::new(a, BondEnd::Particle(b), params, axis), field)?;
        let (body_a, body_b) = (EndBody::of(p, clumps, ia), EndBody::of(p, clumps, ib));
        let w = bond_omega(&params, p.pos[ia], p.radius[ia], &body_a, p.pos[ib], p.radius[ib], Some(&body_b));
        self.max_omega = self.max_omega.max(w);
        Ok(())
    }

    /// Clamp particle `a` (id) to a fixed virtual sphere of its radius centred at `anchor` [m].
    pub fn add_anchor(
        &mut self,
        p: &Particles,
        clumps: &ClumpSet,
        a: u32,
        anchor: [f64; 3],
        params: BondParams,
    ) -> Result<(), DemError> {
        let field = || format!("bonds.anchor {a}");
        params.validate(&field())?;
        if !anchor.iter().all(|v| v.is_finite()) {
            return Err(DemError::config(field(), "anchor point must be finite"));
        }
        let ia = p.id.binary_search(&a).map_err(|_| DemError::config(field(), format!("no particle with id {a}")))?;
        let axis = (Vec3::from(anchor) - p.pos[ia]).try_normalize(0.0).unwrap_or(Vec3::x());
        self.insert(Bond::new(a, BondEnd::Anchor(anchor), params, axis), field)?;
        let body = EndBody::of(p, clumps, ia);
        let w = bond_omega(&params, p.pos[ia], p.radius[ia], &body, Vec3::from(anchor), p.radius[ia], None);
        self.max_omega = self.max_omega.max(w);
        Ok(())
    }

    /// Highest bond frequency so far [rad/s] (0 without bonds).
    #[must_use]
    pub fn max_omega(&self) -> f64 {
        self.max_omega
    }

    /// Largest time step the bonds accept, 0.5/ω of the stiffest [s] (infinite without bonds).
    #[must_use]
    pub fn max_dt(&self) -> f64 {
        if self.max_omega > 0.0 {
            0.5 / self.max_omega
        } else {
            f64::INFINITY
        }
    }

    /// Refuse a time step `dt` [s] with dt·ω > 0.5 for the stiffest bond (about 12 steps per
    /// period; semi-implicit Euler turns unstable at dt·ω = 2).
    pub fn check_time_step(&self, dt: f64) -> Result<(), DemError> {
        if dt * self.max_omega > 0.5 {
            return Err(DemError::config(
                "bonds",
                format!(
                    "time step dt = {dt:.4e} s is too large for the stiffest bond (ω = {:.4e} rad/s): \
                     dt must be <= 0.5/ω = {:.4e} s (lower the bond stiffness or dt)",
                    self.max_omega,
                    0.5 / self.max_omega
                ),
            ));
        }
        Ok(())
    }

    fn insert(&mut self, bond: Bond, field: impl Fn() -> String) -> Result<(), DemError> {
        match self.bonds.binary_search_by_key(&bond.key(), Bond::key) {
            Ok(_) => Err(DemError::config(field(), "this pair is already bonded")),
            Err(k) => {
                self.bonds.insert(k, bond);
                Ok(())
            }
        }
    }

    /// Schedule a bond between particles `a` and `b` (ids) to form at `time` [s].
    pub fn schedule(&mut self, time: f64, a: u32, b: u32, params: BondParams) -> Result<(), DemError> {
        params.validate(&format!("bonds.pair [{a}, {b}]"))?;
        if !time.is_finite() {
            return Err(DemError::param("bonds.formation_time", time, "must be finite"));
        }
        self.pending.push((time, a, b, params));
        Ok(())
    }

    /// Form every scheduled bond due at `time` [s] (called before each step).
    pub(crate) fn form_due(&mut self, p: &Particles, clumps: &ClumpSet, time: f64, dt: f64) -> Result<(), DemError> {
        if self.pending.iter().all(|x| x.0 > time) {
            return Ok(());
        }
        let (due, later): (Vec<_>, Vec<_>) = self.pending.drain(..).partition(|x| x.0 <= time);
        self.pending = later;
        for (_, a, b, params) in due {
            self.add(p, clumps, a, b, params)?;
        }
        self.check_time_step(dt)
    }

    /// Storage index of each bond's ends (`usize::MAX` for an anchor), cached in `idx` and
    /// checked against the ids each step (storage indices only change when particles are added
    /// or removed); bonds whose particle is gone are dropped.
    fn resolve(&mut self, p: &Particles) {
        let valid = self.idx.len() == self.bonds.len()
            && self.bonds.iter().zip(&self.idx).all(|(b, &(ia, ib))| {
                p.id.get(ia) == Some(&b.a)
                    && match b.b {
                        BondEnd::Particle(id) => p.id.get(ib) == Some(&id),
                        BondEnd::Anchor(_) => ib == usize::MAX,
                    }
            });
        if valid {
            return;
        }
        let mut idx = Vec::with_capacity(self.bonds.len());
        let before = self.bonds.len();
        self.bonds.retain(|b| {
            let ia = p.id.binary_search(&b.a).ok();
            let ib = match b.b {
                BondEnd::Particle(id) => p.id.binary_search(&id).ok(),
                BondEnd::Anchor(_) => Some(usize::MAX),
            };
            match (ia, ib) {
                (Some(ia), Some(ib)) => {
                    idx.push((ia, ib));
                    true
                }
                _ => false,
            }
        });
        self.dropped += (before - self.bonds.len()) as u64;
        self.idx = idx;
        self.masked_for = None;
    }

    /// Zero the contact output and tangential history of every candidate pair (storage indices,
    /// ascending) that an intact bond joins; `mask(k)` is called for each such candidate `k`.
    pub(crate) fn mask_contacts(&mut self, p: &Particles, pairs: &[[u32; 2]], mut mask: impl FnMut(usize)) {
        if self.bonds.is_empty() {
            return;
        }
        self.resolve(p);
        // The sorted list of bonded index pairs changes only with the indices or a breakage.
        let key = (self.bonds.len(), self.broken);
        if self.masked_for != Some(key) {
            self.masked = self
                .bonds
                .iter()
                .zip(&self.idx)
                .filter(|(b, &(_, ib))| b.intact() && ib != usize::MAX)
                .map(|(_, &(ia, ib))| [ia as u32, ib as u32])
                .collect();
            self.masked.sort_unstable();
            self.masked_for = Some(key);
        }
        let mut k = 0;
        for pair in &self.masked {
            while k < pairs.len() && pairs[k] < *pair {
                k += 1;
            }
            if k < pairs.len() && pairs[k] == *pair {
                mask(k);
            }
        }
    }

    /// Evaluate every intact bond (parallel, one slot each) and add the loads to `force`,
    /// `torque` in bond order. `time` is the end of the step [s].
    pub(crate) fn apply(&mut self, p: &Particles, dt: f64, time: f64, force: &mut [Vec3], torque: &mut [Vec3]) {
        if self.bonds.is_empty() {
            return;
        }
        self.resolve(p);
        let idx = &self.idx;
        let end = |i: usize| EndState { pos: p.pos[i], vel: p.vel[i], omega: p.omega[i], radius: p.radius[i] };
        let mut scratch = std::mem::take(&mut self.scratch);
        scratch.clear();
        scratch.resize(self.bonds.len(), (0, usize::MAX, BondLoads::default()));
        self.bonds.par_iter_mut().zip(idx).zip(scratch.par_iter_mut()).with_min_len(256).for_each(
            |((bond, &(ia, ib)), slot)| {
                let a = end(ia);
                let b = match bond.b {
                    BondEnd::Particle(_) => end(ib),
                    BondEnd::Anchor(x) => {
                        EndState { pos: Vec3::from(x), vel: Vec3::zeros(), omega: Vec3::zeros(), radius: a.radius }
                    }
                };
                *slot = (ia, ib, update_bond(bond, &a, &b, dt, time));
            },
        );
        for &(ia, ib, l) in &scratch {
            if l.broke {
                self.broken += 1;
                continue;
            }
            force[ia] -= l.force_b;
            torque[ia] += l.torque_a;
            if ib != usize::MAX {
                force[ib] += l.force_b;
                torque[ib] += l.torque_b;
            }
        }
        self.scratch = scratch;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> BondParams {
        BondParams {
            normal_stiffness: 1.2e7,
            tangential_stiffness: 1.0e7,
            critical_normal_stress: 4.3e5,
            critical_shear_stress: 1.26e5,
            radius_factor: 1.0,
        }
    }

    fn end(x: f64, vx: f64) -> EndState {
        EndState { pos: Vec3::new(x, 0.0, 0.0), vel: Vec3::new(vx, 0.0, 0.0), omega: Vec3::zeros(), radius: 0.0025 }
    }

    /// Prescribed stretch at constant speed: Fn = −Sn A v t exactly; the bond breaks in the
    /// first step whose stress Sn v t exceeds σc, and stays broken.
    #[test]
    fn tension_breaks_exactly_when_crossing_and_stays_broken() {
        let p = params();
        let (v, dt) = (1.0, 1e-5);
        let mut bond = Bond::new(0, BondEnd::Particle(1), p, Vec3::x());
        let area = std::f64::consts::PI * 0.0025f64.powi(2);
        let mut x = 0.005;
        let mut last_intact = 0usize;
        for k in 1..100_000usize {
            x += v * dt;
            let l = update_bond(&mut bond, &end(0.0, 0.0), &end(x, v), dt, k as f64 * dt);
            if l.broke {
                // σ of this step exceeds σc, σ of the step before did not.
                let s_now = p.normal_stiffness * v * dt * k as f64;
                let s_prev = p.normal_stiffness * v * dt * (k - 1) as f64;
                assert!(s_now > p.critical_normal_stress && s_prev <= p.critical_normal_stress);
                assert_eq!(l.force_b, Vec3::zeros());
                break;
            }
            last_intact = k;
            let expect = -p.normal_stiffness * area * v * dt * k as f64;
            assert!((bond.normal_force - expect).abs() <= 1e-9 * expect.abs());
            assert!((l.force_b.x - expect).abs() <= 1e-9 * expect.abs());
        }
        let k_break = (p.critical_normal_stress / (p.normal_stiffness * v * dt)).floor() as usize;
        assert!(last_intact.abs_diff(k_break) <= 1, "{last_intact} vs {k_break}");
        assert!(!bond.intact());
        // Pushed back together: nothing.
        let l = update_bond(&mut bond, &end(0.0, 0.0), &end(0.004, -1.0), dt, 1.0);
        assert_eq!(l.force_b, Vec3::zeros());
        assert!(!bond.intact());
    }

    /// Rigid translation and rotation of a bonded pair load nothing.
    #[test]
    fn rigid_motion_loads_nothing() {
        let mut bond = Bond::new(0, BondEnd::Particle(1), params(), Vec3::x());
        let w = Vec3::new(0.3, -2.0, 5.0);
        let v0 = Vec3::new(0.1, 0.2, -0.3);
        let xa = Vec3::new(0.01, 0.02, 0.0);
        let xb = xa + Vec3::new(0.005, 0.0, 0.0);
        let a = EndState { pos: xa, vel: v0, omega: w, radius: 0.0025 };
        let b = EndState { pos: xb, vel: v0 + w.cross(&(xb - xa)), omega: w, radius: 0.0025 };
        let l = update_bond(&mut bond, &a, &b, 1e-5, 0.0);
        assert!(l.force_b.norm() < 1e-15 && l.torque_a.norm() < 1e-18 && l.torque_b.norm() < 1e-18);
    }

    /// Twist at constant relative spin: Mn = −St J ω t; shear stress |Mn| R/J decides breakage.
    #[test]
    fn twisting_moment_and_shear_breakage() {
        let p = params();
        let mut bond = Bond::new(0, BondEnd::Particle(1), p, Vec3::x());
        let (w, dt) = (2.0, 1e-5);
        let rb = 0.0025;
        let (_, j) = disc(rb);
        let a = end(0.0, 0.0);
        let mut b = end(0.005, 0.0);
        b.omega = Vec3::new(w, 0.0, 0.0);
        let mut k = 0usize;
        loop {
            k += 1;
            let l = update_bond(&mut bond, &a, &b, dt, 0.0);
            if l.broke {
                break;
            }
            let mn = -p.tangential_stiffness * j * w * dt * k as f64;
            assert!((bond.twisting_moment - mn).abs() <= 1e-9 * mn.abs());
            assert!((l.torque_b.x - mn).abs() <= 1e-9 * mn.abs());
        }
        // τ = St ω t R crosses τc at step ceil(τc / (St ω dt R)).
        let expect = (p.critical_shear_stress / (p.tangential_stiffness * w * dt * rb)).ceil() as usize;
        assert!(k.abs_diff(expect) <= 1, "{k} vs {expect}");
    }

    /// A sphere (mass m, inertia I = 2/5 m r²) clamped to an anchor: the axial mode k_a/m and
    /// the twisting mode k_t/I stand alone; sideways, the shear spring at the bond point (lever
    /// r from the centre) couples translation y and rotation about z, and the bending spring
    /// acts on the rotation: K = [[k_s, k_s r], [k_s r, k_s r² + k_b]], M = diag(m, I); the
    /// largest eigenvalue of M⁻¹K is the largest root of
    /// λ² − (k_s/m + (k_s r² + k_b)/I) λ + k_s k_b/(m I) = 0. Between two equal free spheres the
    /// modes split by symmetry:
    /// opposite translation with equal spin loads only the shear spring (ω² = 2 k_s (1/m + r²/I)),
    /// opposite spin only the bending spring (2 k_b/I), besides 2 k_a/m and 2 k_t/I.
    #[test]
    fn bond_frequency_of_an_anchored_and_a_free_pair_by_hand() {
        let p = params();
        let r: f64 = 0.0025;
        let m = 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        let i = 0.4 * m * r * r;
        let body = |x: f64| EndBody { mass: m, inertia: Matrix3::identity() * i, centre: Vec3::new(x, 0.0, 0.0) };
        let [ka, ks, kt, kb] = p.stiffnesses(r);
        let tr = ks / m + (ks * r * r + kb) / i;
        let det = ks * kb / (m * i);
        let side = 0.5 * (tr + (tr * tr - 4.0 * det).sqrt());
        let expect = (ka / m).max(kt / i).max(side).sqrt();
        let anchored = bond_omega(&p, Vec3::zeros(), r, &body(0.0), Vec3::new(2.0 * r, 0.0, 0.0), r, None);
        assert!((anchored - expect).abs() <= 1e-9 * expect, "{anchored} vs {expect}");
        let pair = bond_omega(&p, Vec3::zeros(), r, &body(0.0), Vec3::new(2.0 * r, 0.0, 0.0), r, Some(&body(2.0 * r)));
        let expect2 = (2.0 * ka / m).max(2.0 * kt / i).max(2.0 * ks * (1.0 / m + r * r / i)).max(2.0 * kb / i).sqrt();
        assert!((pair - expect2).abs() <= 1e-9 * expect2, "{pair} vs {expect2}");
    }

    #[test]
    fn bad_parameters_are_named() {
        let e = BondParams { normal_stiffness: f64::NAN, ..params() }.validate("bonds").unwrap_err().to_string();
        assert!(e.contains("bonds.normal_stiffness"), "{e}");
        let e = BondParams { critical_shear_stress: -1.0, ..params() }.validate("bonds").unwrap_err().to_string();
        assert!(e.contains("bonds.critical_shear_stress"), "{e}");
    }
}
