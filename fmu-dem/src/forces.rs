//! Stage "contacts": per-contact Hertz–Mindlin forces for every candidate particle pair and
//! particle–body contact, in parallel (rayon), each written into its own slot of a per-contact
//! buffer (no shared accumulation here, hence thread-count independent). Contact-point velocities
//! include rotation: v_c = v + ω × (c − x).

use rayon::prelude::*;

use crate::contact::{contact_sphere_sphere, ContactKinematics, HertzMindlin};
use crate::material::MaterialTable;
use crate::particles::Particles;
use crate::tool::Tool;
use crate::wall::Wall;
use crate::Vec3;

/// Minimum contacts per rayon task.
const MIN_LEN: usize = 512;

/// Result of one particle–particle candidate.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct PairOut {
    /// Force on particle i [N] (j gets −force).
    pub force: Vec3,
    /// Torque on i about its centre [N·m].
    pub torque_i: Vec3,
    /// Torque on j about its centre [N·m].
    pub torque_j: Vec3,
    /// Whether the pair overlaps.
    pub touching: bool,
}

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
}

/// Evaluate all particle pairs.
pub(crate) fn pair_forces(ctx: &ContactCtx<'_>, pairs: &[[u32; 2]], spring: &mut [Vec3], out: &mut [PairOut]) {
    let p = ctx.particles;
    pairs
        .par_iter()
        .zip(spring.par_iter_mut())
        .zip(out.par_iter_mut())
        .with_min_len(MIN_LEN)
        .for_each(|((&[i, j], s), o)| {
            let (i, j) = (i as usize, j as usize);
            let (ri, rj) = (p.radius[i], p.radius[j]);
            let Some(g) = contact_sphere_sphere(&p.pos[i], ri, &p.pos[j], rj) else {
                *s = Vec3::zeros();
                o.touching = false;
                return;
            };
            let li = g.point - p.pos[i];
            let lj = g.point - p.pos[j];
            let vi = p.vel[i] + p.omega[i].cross(&li);
            let vj = p.vel[j] + p.omega[j].cross(&lj);
            let (mi, mj) = (p.mass[i], p.mass[j]);
            let k = ContactKinematics {
                normal: g.normal,
                overlap: g.overlap,
                rel_vel: vi - vj,
                r_eff: ri * rj / (ri + rj),
                m_eff: mi * mj / (mi + mj),
            };
            let c = ctx.materials.pair(p.material[i], p.material[j]);
            let f = ctx.model.force(&k, c, s, ctx.dt);
            let mut ti = li.cross(&f.force);
            let mut tj = lj.cross(&(-f.force));
            if c.rolling_friction > 0.0 {
                ti += ctx.model.rolling_torque(c, f.normal_force, li.norm(), &p.omega[i]);
                tj += ctx.model.rolling_torque(c, f.normal_force, lj.norm(), &p.omega[j]);
            }
            *o = PairOut { force: f.force, torque_i: ti, torque_j: tj, touching: true };
        });
}

/// Evaluate all particle–body candidates (walls are bodies 0..walls.len(), then tools).
pub(crate) fn body_forces(
    ctx: &ContactCtx<'_>,
    walls: &[Wall],
    tools: &[Tool],
    bodies: &[(u32, u16)],
    spring: &mut [Vec3],
    out: &mut [BodyOut],
) {
    let p = ctx.particles;
    let nw = walls.len();
    bodies
        .par_iter()
        .zip(spring.par_iter_mut())
        .zip(out.par_iter_mut())
        .with_min_len(MIN_LEN)
        .for_each(|((&(i, b), s), o)| {
            let i = i as usize;
            let b = b as usize;
            let (c, r) = (p.pos[i], p.radius[i]);
            let (geom, body_vel, ref_point, mat) = if b < nw {
                let w = &walls[b];
                (w.contact(&c, r), None, w.point, w.material)
            } else {
                let t = &tools[b - nw];
                (t.contact(&c, r), Some(t), t.pos_vec(), t.material)
            };
            let Some(g) = geom else {
                *s = Vec3::zeros();
                o.touching = false;
                return;
            };
            let li = g.point - c;
            let vi = p.vel[i] + p.omega[i].cross(&li);
            let vb = body_vel.map_or(Vec3::zeros(), |t| t.point_velocity(&g.point));
            let k = ContactKinematics { normal: g.normal, overlap: g.overlap, rel_vel: vi - vb, r_eff: r, m_eff: p.mass[i] };
            let co = ctx.materials.pair(p.material[i], mat.0);
            let f = ctx.model.force(&k, co, s, ctx.dt);
            let mut torque = li.cross(&f.force);
            if co.rolling_friction > 0.0 {
                // EDEM (since 2018) does not pass rolling-friction torque to geometry; nor do we.
                torque += ctx.model.rolling_torque(co, f.normal_force, li.norm(), &p.omega[i]);
            }
            *o = BodyOut {
                force: f.force,
                torque,
                body_torque: (g.point - ref_point).cross(&(-f.force)),
                touching: true,
            };
        });
}
