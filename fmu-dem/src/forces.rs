//! Stage "contacts": per-contact forces for every candidate particle pair and particle–body
//! contact, in parallel (rayon). Pairs run through `gather.rs`'s block pass (each particle's own
//! pairs summed in order, the partner's load kept in the pair's own slot); particle–body
//! contacts are each written into their own slot of a per-contact buffer. No shared
//! accumulation, hence thread-count independent. Contact-point velocities include rotation:
//! v_c = v + ω × (c − x).
//!
//! Two kernels per pass, chosen once per pass by the step: the plain Hertz–Mindlin kernel
//! (`pair_forces` on lanes of 4 pairs, `contact/hertz_mindlin_lanes.rs`; `body_forces`) when
//! every material pair uses the plain laws, and the composed
//! kernel (`pair_forces_composed`, `body_forces_composed`, `contact/composed.rs`) otherwise,
//! which also carries the normal-law and EPSD history and detects JKR contacts across their gap
//! (geometry with radii grown by the gap, overlap reduced by it).

use rayon::prelude::*;

use crate::contact::composed::RollingCoeffs;
use crate::contact::hertz_mindlin_lanes::{hertz_mindlin_lanes, PairSource};
use crate::contact::rolling_cdt::rolling_torque_cdt;
use crate::contact::rolling_epsd::{rolling_torque_epsd, EpsdInput};
use crate::contact::{composed_force, contact_sphere_sphere, ContactGeometry, ContactKinematics, HertzMindlin};
use crate::gather::{Block, LaneKernel, LoadLanes, PairGather, PairLoad, PartnerLoad};
use crate::history::ContactHistory;
use crate::lanes::{F, LANES, M, V};
use crate::material::{MaterialId, MaterialTable, PairCoeffs};
use crate::neighbour::split_body;
use crate::particles::Particles;
use crate::tool::Tool;
use crate::wall::Wall;
use crate::Vec3;

/// Minimum contacts per rayon task.
const MIN_LEN: usize = 512;

/// Result of one particle–body candidate.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BodyOut {
    /// Force on the particle [N] (the body gets −force).
    pub force: Vec3,
    /// Torque on the particle about its centre [N·m].
    pub torque: Vec3,
    /// Torque on the body about its reference point [N·m].
    pub body_torque: Vec3,
    /// Whether they overlap.
    pub touching: bool,
}

pub(crate) struct ContactCtx<'a> {
    pub particles: &'a Particles,
    pub materials: &'a MaterialTable,
    pub model: HertzMindlin,
    pub dt: f64,
    /// Detection reach of gap-acting (JKR) pairs [m].
    pub gap: f64,
}

/// Evaluate all particle pairs and sum each particle's own pairs (`gather.rs`): `force`,
/// `torque` get the own-pair sums, `partner` the partner loads; returns the touching count.
#[allow(clippy::too_many_arguments)]
pub(crate) fn pair_forces(
    ctx: &ContactCtx<'_>,
    pairs: &[[u32; 2]],
    gather: &PairGather,
    skip: &[bool],
    spring: &mut [Vec3],
    partner: &mut [PartnerLoad],
    force: &mut [Vec3],
    torque: &mut [Vec3],
) -> usize {
    let kernel = HertzLanes { ctx, pairs };
    gather.evaluate_lanes(pairs, skip, spring, partner, force, torque, &kernel)
}

/// The plain Hertz–Mindlin pair kernel on lanes (`contact/hertz_mindlin_lanes.rs`): gathers
/// [`LANES`] pairs' particle data and coefficients, evaluates them together, writes their
/// tangential history back.
struct HertzLanes<'a> {
    ctx: &'a ContactCtx<'a>,
    pairs: &'a [[u32; 2]],
}

impl<'s> LaneKernel<&'s mut [Vec3]> for HertzLanes<'_> {
    #[inline(always)]
    fn touches(&self, q: usize) -> bool {
        let p = self.ctx.particles;
        let [i, j] = self.pairs[q];
        let (i, j) = (i as usize, j as usize);
        let d2 = (p.pos[j] - p.pos[i]).norm_squared();
        let rs = p.radius[i] + p.radius[j];
        // contact_sphere_sphere's test (a NaN distance goes on to the kernel, as there).
        !(d2 >= rs * rs || d2 == 0.0)
    }

    #[inline(always)]
    fn keep_or_reset(&self, b: &mut Block<&'s mut [Vec3]>, q: usize, keep: bool) {
        let s = &mut b.state[q - b.offset];
        // All bits kept, or +0.0 (the scalar kernel's reset), by a mask rather than a branch.
        let mask = u64::from(keep).wrapping_neg();
        *s = s.map(|c| f64::from_bits(c.to_bits() & mask));
    }

    #[inline(always)]
    fn eval(&self, b: &mut Block<&'s mut [Vec3]>, q: &[usize; LANES], n: usize, active: M) -> LoadLanes {
        let p = self.ctx.particles;
        let np = p.len();
        let mut l = PairSource::new(np, &p.pos, &p.vel, &p.omega, &p.radius, &p.mass);
        l.i = std::array::from_fn(|k| self.pairs[q[k]][0] as usize);
        l.j = std::array::from_fn(|k| self.pairs[q[k]][1] as usize);
        let material = &p.material[..np];
        let mat: [(u16, u16); LANES] = std::array::from_fn(|k| (material[l.i[k]], material[l.j[k]]));
        let coeffs: [&PairCoeffs; LANES] = if mat.iter().all(|&m| m == mat[0]) {
            [self.ctx.materials.pair(mat[0].0, mat[0].1); LANES]
        } else {
            std::array::from_fn(|k| self.ctx.materials.pair(mat[k].0, mat[k].1))
        };
        l.e_star = F(std::array::from_fn(|k| coeffs[k].e_star));
        l.g_star = F(std::array::from_fn(|k| coeffs[k].g_star));
        l.damping = F(std::array::from_fn(|k| coeffs[k].damping));
        l.tangential_damping_ratio = F(std::array::from_fn(|k| coeffs[k].tangential_damping_ratio));
        l.friction = F(std::array::from_fn(|k| coeffs[k].friction));
        l.rolling_friction = F(std::array::from_fn(|k| coeffs[k].rolling_friction));
        l.active = active;
        let state = &b.state[..];
        let mut spring = V::gather(state, &std::array::from_fn(|k| q[k] - b.offset));
        let out = hertz_mindlin_lanes(&l, &mut spring, self.ctx.model.allow_tension, self.ctx.dt);
        for (k, &p) in q.iter().enumerate().take(n) {
            b.state[p - b.offset] = spring.get(k);
        }
        out
    }
}

/// Material, reference point [m] (of the body torque) and, for a tool, the tool of body `b`
/// (walls first, then tools).
fn body_of<'t>(walls: &[Wall], tools: &'t [Tool], b: usize) -> (MaterialId, Vec3, Option<&'t Tool>) {
    match b.checked_sub(walls.len()) {
        None => (walls[b].material, walls[b].point, None),
        Some(k) => (tools[k].material, tools[k].pos_vec(), Some(&tools[k])),
    }
}

/// Contact of body candidate `q` (`bodies[q]`, walls first, then tools) with its sphere, at
/// centre `c` and radius `r` [m], and whether the sphere has more contacts with that tool now
/// than slots listed: true only at the candidate of its last listed slot (`neighbour.rs`: the
/// list is then extended within the step).
fn candidate_contact(
    walls: &[Wall],
    tools: &[Tool],
    bodies: &[(u32, u16)],
    q: usize,
    c: &Vec3,
    r: f64,
) -> (Option<ContactGeometry>, bool) {
    let (i, raw) = bodies[q];
    let (b, slot) = split_body(raw);
    if b < walls.len() {
        return (walls[b].contact(c, r), false);
    }
    let (g, n) = tools[b - walls.len()].contact_slot_counted(c, r, slot);
    let more_listed = bodies.get(q + 1).is_some_and(|&(j, next)| j == i && split_body(next) == (b, slot + 1));
    (g, n > slot + 1 && !more_listed)
}

/// Evaluate the particle–body candidates (walls are bodies 0..walls.len(), then tools): all of
/// them, or those with `only[q]`. Returns whether a sphere had more mesh contacts than listed
/// slots ([`candidate_contact`]).
pub(crate) fn body_forces(
    ctx: &ContactCtx<'_>,
    walls: &[Wall],
    tools: &[Tool],
    bodies: &[(u32, u16)],
    spring: &mut [Vec3],
    out: &mut [BodyOut],
    only: Option<&[bool]>,
) -> bool {
    let p = ctx.particles;
    let eval = |q: usize, s: &mut Vec3, o: &mut BodyOut| -> bool {
        if only.is_some_and(|m| !m[q]) {
            return false;
        }
        let (i, b) = bodies[q];
        let i = i as usize;
        let (b, _) = split_body(b);
        let (c, r) = (p.pos[i], p.radius[i]);
        let (geom, missed) = candidate_contact(walls, tools, bodies, q, &c, r);
        let (mat, ref_point, body_vel) = body_of(walls, tools, b);
        let Some(g) = geom else {
            *s = Vec3::zeros();
            o.touching = false;
            return missed;
        };
        let li = g.point - c;
        let vi = p.vel[i] + p.omega[i].cross(&li);
        let vb = body_vel.map_or(Vec3::zeros(), |t| t.point_velocity(&g.point));
        let k =
            ContactKinematics { normal: g.normal, overlap: g.overlap, rel_vel: vi - vb, r_eff: r, m_eff: p.mass[i] };
        let co = ctx.materials.pair(p.material[i], mat.0);
        let f = ctx.model.force(&k, co, s, ctx.dt);
        let mut torque = li.cross(&f.force);
        if co.rolling_friction > 0.0 {
            // EDEM (since 2018) does not pass rolling-friction torque to geometry; nor do we.
            torque += ctx.model.rolling_torque(co, f.normal_force, li.norm(), &p.omega[i]);
        }
        *o = BodyOut { force: f.force, torque, body_torque: (g.point - ref_point).cross(&(-f.force)), touching: true };
        missed
    };
    (0..bodies.len())
        .into_par_iter()
        .zip(spring.par_iter_mut())
        .zip(out.par_iter_mut())
        .with_min_len(MIN_LEN)
        .map(|((q, s), o)| eval(q, s, o))
        .reduce(|| false, |a, b| a | b)
}

/// Composed kernel for all particle pairs (any contact laws); uses the extended history.
/// Outputs as [`pair_forces`].
#[allow(clippy::too_many_arguments)]
pub(crate) fn pair_forces_composed(
    ctx: &ContactCtx<'_>,
    pairs: &[[u32; 2]],
    gather: &PairGather,
    skip: &[bool],
    hist: &mut ContactHistory,
    partner: &mut [PartnerLoad],
    force: &mut [Vec3],
    torque: &mut [Vec3],
) -> usize {
    let p = ctx.particles;
    let allow_tension = ctx.model.allow_tension;
    debug_assert!(hist.normal.len() == pairs.len() && hist.rolling.len() == pairs.len());
    type State<'s> = ((&'s mut [Vec3], &'s mut [f64]), &'s mut [Vec3]);
    let eval = |b: &mut Block<State<'_>>, q: usize, i: usize, j: usize| {
        let e = q - b.offset;
        let ((spring, normal), rolling) = &mut b.state;
        let (s, hn, hr) = (&mut spring[e], &mut normal[e], &mut rolling[e]);
        let (ri, rj) = (p.radius[i], p.radius[j]);
        let (mat_i, mat_j) = (p.material[i], p.material[j]);
        let model = ctx.materials.model(mat_i, mat_j);
        let geom = if model.has_gap() {
            let g = ctx.gap;
            contact_sphere_sphere(&p.pos[i], ri + 0.5 * g, &p.pos[j], rj + 0.5 * g).map(|mut c| {
                c.overlap -= g;
                c
            })
        } else {
            contact_sphere_sphere(&p.pos[i], ri, &p.pos[j], rj)
        };
        let reset = |s: &mut Vec3, hn: &mut f64, hr: &mut Vec3| {
            *s = Vec3::zeros();
            *hn = 0.0;
            *hr = Vec3::zeros();
            None
        };
        let Some(g) = geom else { return reset(s, hn, hr) };
        let li = g.point - p.pos[i];
        let lj = g.point - p.pos[j];
        let vi = p.vel[i] + p.omega[i].cross(&li);
        let vj = p.vel[j] + p.omega[j].cross(&lj);
        let (mi, mj) = (p.mass[i], p.mass[j]);
        let r_eff = ri * rj / (ri + rj);
        let k = ContactKinematics {
            normal: g.normal,
            overlap: g.overlap,
            rel_vel: vi - vj,
            r_eff,
            m_eff: mi * mj / (mi + mj),
        };
        let c = &model.coeffs;
        let Some(f) = composed_force(model, allow_tension, &k, s, hn, ctx.dt) else { return reset(s, hn, hr) };
        let mut ti = li.cross(&f.force);
        let mut tj = lj.cross(&(-f.force));
        match model.rolling {
            RollingCoeffs::Cdt => {
                if c.rolling_friction > 0.0 {
                    ti += rolling_torque_cdt(c.rolling_friction, f.support, li.norm(), &p.omega[i]);
                    tj += rolling_torque_cdt(c.rolling_friction, f.support, lj.norm(), &p.omega[j]);
                }
            }
            RollingCoeffs::Epsd(damping) => {
                let ii = p.inertia[i] + mi * ri * ri;
                let ij = p.inertia[j] + mj * rj * rj;
                let input = EpsdInput {
                    normal: g.normal,
                    omega_rel: p.omega[i] - p.omega[j],
                    kn: f.kn,
                    mu_r: c.rolling_friction,
                    r_roll: r_eff,
                    inertia: ii * ij / (ii + ij),
                    damping,
                    normal_force: f.support,
                    dt: ctx.dt,
                };
                let t = rolling_torque_epsd(hr, &input);
                ti += t;
                tj -= t;
            }
        }
        Some(PairLoad { force: f.force, torque_i: ti, torque_j: tj })
    };
    let state = ((&mut hist.spring[..], &mut hist.normal[..]), &mut hist.rolling[..]);
    gather.evaluate(pairs, skip, state, partner, force, torque, &eval)
}

/// Composed kernel for the particle–body candidates (walls first, then tools): all, or those
/// with `only[q]`. Returns as [`body_forces`].
pub(crate) fn body_forces_composed(
    ctx: &ContactCtx<'_>,
    walls: &[Wall],
    tools: &[Tool],
    bodies: &[(u32, u16)],
    hist: &mut ContactHistory,
    out: &mut [BodyOut],
    only: Option<&[bool]>,
) -> bool {
    let p = ctx.particles;
    let allow_tension = ctx.model.allow_tension;
    debug_assert!(hist.normal.len() == bodies.len() && hist.rolling.len() == bodies.len());
    let eval = |q: usize, s: &mut Vec3, hn: &mut f64, hr: &mut Vec3, o: &mut BodyOut| -> bool {
        if only.is_some_and(|m| !m[q]) {
            return false;
        }
        let i = bodies[q].0 as usize;
        let (b, _) = split_body(bodies[q].1);
        let (c, r) = (p.pos[i], p.radius[i]);
        let (mat, ref_point, tool) = body_of(walls, tools, b);
        let model = ctx.materials.model(p.material[i], mat.0);
        let g = if model.has_gap() { ctx.gap } else { 0.0 };
        let (geom, missed) = candidate_contact(walls, tools, bodies, q, &c, r + g);
        let geom = geom.map(|mut gc| {
            gc.overlap -= g;
            gc
        });
        let reset = |s: &mut Vec3, hn: &mut f64, hr: &mut Vec3, o: &mut BodyOut| {
            *s = Vec3::zeros();
            *hn = 0.0;
            *hr = Vec3::zeros();
            o.touching = false;
            missed
        };
        let Some(gc) = geom else { return reset(s, hn, hr, o) };
        let li = gc.point - c;
        let vi = p.vel[i] + p.omega[i].cross(&li);
        let vb = tool.map_or(Vec3::zeros(), |t| t.point_velocity(&gc.point));
        let k =
            ContactKinematics { normal: gc.normal, overlap: gc.overlap, rel_vel: vi - vb, r_eff: r, m_eff: p.mass[i] };
        let co = &model.coeffs;
        let Some(f) = composed_force(model, allow_tension, &k, s, hn, ctx.dt) else {
            return reset(s, hn, hr, o);
        };
        let mut torque = li.cross(&f.force);
        // EDEM (since 2018) does not pass rolling-friction torque to geometry; nor do we.
        match model.rolling {
            RollingCoeffs::Cdt => {
                if co.rolling_friction > 0.0 {
                    torque += rolling_torque_cdt(co.rolling_friction, f.support, li.norm(), &p.omega[i]);
                }
            }
            RollingCoeffs::Epsd(damping) => {
                let omega_b = tool.map_or(Vec3::zeros(), |t| Vec3::from(t.angular_velocity()));
                let input = EpsdInput {
                    normal: gc.normal,
                    omega_rel: p.omega[i] - omega_b,
                    kn: f.kn,
                    mu_r: co.rolling_friction,
                    r_roll: r,
                    inertia: p.inertia[i] + p.mass[i] * r * r,
                    damping,
                    normal_force: f.support,
                    dt: ctx.dt,
                };
                torque += rolling_torque_epsd(hr, &input);
            }
        }
        *o = BodyOut { force: f.force, torque, body_torque: (gc.point - ref_point).cross(&(-f.force)), touching: true };
        missed
    };
    (0..bodies.len())
        .into_par_iter()
        .zip(hist.spring.par_iter_mut())
        .zip(hist.normal.par_iter_mut())
        .zip(hist.rolling.par_iter_mut())
        .zip(out.par_iter_mut())
        .with_min_len(MIN_LEN)
        .map(|((((q, s), hn), hr), o)| eval(q, s, hn, hr, o))
        .reduce(|| false, |a, b| a | b)
}
