//! Stage "integrate": semi-implicit (symplectic) Euler, EDEM's default first-order scheme:
//! v ← v + (F/m + g) dt, x ← x + v dt, ω ← ω + (T/I) dt (spheres: orientation is not tracked).
//! Runs in parallel per particle; the reductions (largest displacement since the neighbour
//! build, largest speed, blow-up and out-of-domain flags) are max/or, hence order independent.
//! With clumps, [`integrate_free`] skips clump members (moved by `clump.rs` as rigid bodies);
//! the plain [`integrate`] is the sphere-only fast path.

use rayon::prelude::*;

use crate::domain::Aabb;
use crate::particles::{Particles, NO_CLUMP};
use crate::Vec3;

/// Reduction of one integration pass.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct IntegrateOutcome {
    /// Largest squared displacement from the neighbour-list reference positions [m²].
    pub max_disp2: f64,
    /// Largest squared speed [m²/s²].
    pub max_speed2: f64,
    /// Some particle is non-finite or faster than the bound.
    pub bad: bool,
    /// Some particle left the domain.
    pub outside: bool,
}

pub(crate) fn join(a: IntegrateOutcome, b: IntegrateOutcome) -> IntegrateOutcome {
    IntegrateOutcome {
        max_disp2: a.max_disp2.max(b.max_disp2),
        max_speed2: a.max_speed2.max(b.max_speed2),
        bad: a.bad || b.bad,
        outside: a.outside || b.outside,
    }
}

pub(crate) struct IntegrateCtx<'a> {
    pub gravity: Vec3,
    pub dt: f64,
    pub max_speed: f64,
    pub domain: &'a Aabb,
}

/// Particles per parallel task.
const CHUNK: usize = 2048;

/// Integrate every particle (no clumps).
pub(crate) fn integrate(
    ctx: &IntegrateCtx<'_>,
    p: &mut Particles,
    force: &[Vec3],
    torque: &[Vec3],
    ref_pos: &[Vec3],
) -> IntegrateOutcome {
    integrate_where(ctx, p, force, torque, ref_pos, false)
}

/// As [`integrate`], skipping clump members (their bodies are integrated by `ClumpSet`).
pub(crate) fn integrate_free(
    ctx: &IntegrateCtx<'_>,
    p: &mut Particles,
    force: &[Vec3],
    torque: &[Vec3],
    ref_pos: &[Vec3],
) -> IntegrateOutcome {
    integrate_where(ctx, p, force, torque, ref_pos, true)
}

/// The pass over fixed chunks of particles (plain loops, so the compiler can keep them tight);
/// `skip_clumped` leaves clump members alone.
fn integrate_where(
    ctx: &IntegrateCtx<'_>,
    p: &mut Particles,
    force: &[Vec3],
    torque: &[Vec3],
    ref_pos: &[Vec3],
    skip_clumped: bool,
) -> IntegrateOutcome {
    let n = p.pos.len();
    let (mass, inertia, clump) = (&p.mass[..n], &p.inertia[..n], &p.clump[..]);
    let (force, torque, ref_pos) = (&force[..n], &torque[..n], &ref_pos[..n]);
    p.pos
        .par_chunks_mut(CHUNK)
        .zip(p.vel.par_chunks_mut(CHUNK))
        .zip(p.omega.par_chunks_mut(CHUNK))
        .enumerate()
        .map(|(c, ((xs, vs), ws))| {
            let mut out = IntegrateOutcome::default();
            for (k, ((x, v), w)) in xs.iter_mut().zip(vs.iter_mut()).zip(ws.iter_mut()).enumerate() {
                let i = c * CHUNK + k;
                if skip_clumped && clump[i] != NO_CLUMP {
                    continue;
                }
                let o = advance(ctx, x, v, w, mass[i], inertia[i], &force[i], &torque[i], &ref_pos[i]);
                out = join(out, o);
            }
            out
        })
        .reduce(IntegrateOutcome::default, join)
}

/// One particle's update and its contribution to the reductions.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn advance(
    ctx: &IntegrateCtx<'_>,
    x: &mut Vec3,
    v: &mut Vec3,
    w: &mut Vec3,
    m: f64,
    inertia: f64,
    f: &Vec3,
    t: &Vec3,
    x0: &Vec3,
) -> IntegrateOutcome {
    let dt = ctx.dt;
    *v += (f / m + ctx.gravity) * dt;
    *x += *v * dt;
    *w += t * (dt / inertia);
    let speed2 = v.norm_squared();
    let finite = |a: &Vec3| a.x.is_finite() & a.y.is_finite() & a.z.is_finite();
    let ok = finite(x) & finite(v) & finite(w);
    IntegrateOutcome {
        max_disp2: (*x - x0).norm_squared(),
        max_speed2: speed2,
        bad: !ok || speed2 > ctx.max_speed * ctx.max_speed,
        outside: !ctx.domain.contains(x),
    }
}
