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

pub(crate) fn integrate(
    ctx: &IntegrateCtx<'_>,
    p: &mut Particles,
    force: &[Vec3],
    torque: &[Vec3],
    ref_pos: &[Vec3],
) -> IntegrateOutcome {
    let dt = ctx.dt;
    let g = ctx.gravity;
    let vmax2 = ctx.max_speed * ctx.max_speed;
    (
        p.pos.par_iter_mut(),
        p.vel.par_iter_mut(),
        p.omega.par_iter_mut(),
        p.mass.par_iter(),
        p.inertia.par_iter(),
        force.par_iter(),
        torque.par_iter(),
        ref_pos.par_iter(),
    )
        .into_par_iter()
        .with_min_len(1024)
        .map(|(x, v, w, &m, &inertia, f, t, x0)| {
            *v += (f / m + g) * dt;
            *x += *v * dt;
            *w += t * (dt / inertia);
            let speed2 = v.norm_squared();
            let finite = x.iter().chain(v.iter()).chain(w.iter()).all(|c| c.is_finite());
            IntegrateOutcome {
                max_disp2: (*x - x0).norm_squared(),
                max_speed2: speed2,
                bad: !finite || speed2 > vmax2,
                outside: !ctx.domain.contains(x),
            }
        })
        .reduce(IntegrateOutcome::default, join)
}

/// As [`integrate`], skipping clump members (their bodies are integrated by `ClumpSet`).
pub(crate) fn integrate_free(
    ctx: &IntegrateCtx<'_>,
    p: &mut Particles,
    force: &[Vec3],
    torque: &[Vec3],
    ref_pos: &[Vec3],
) -> IntegrateOutcome {
    let dt = ctx.dt;
    let g = ctx.gravity;
    let vmax2 = ctx.max_speed * ctx.max_speed;
    (
        p.pos.par_iter_mut(),
        p.vel.par_iter_mut(),
        p.omega.par_iter_mut(),
        p.mass.par_iter(),
        p.inertia.par_iter(),
        force.par_iter(),
        torque.par_iter(),
        (ref_pos.par_iter(), p.clump.par_iter()),
    )
        .into_par_iter()
        .with_min_len(1024)
        .map(|(x, v, w, &m, &inertia, f, t, (x0, &c))| {
            if c != NO_CLUMP {
                return IntegrateOutcome::default();
            }
            *v += (f / m + g) * dt;
            *x += *v * dt;
            *w += t * (dt / inertia);
            let speed2 = v.norm_squared();
            let finite = x.iter().chain(v.iter()).chain(w.iter()).all(|c| c.is_finite());
            IntegrateOutcome {
                max_disp2: (*x - x0).norm_squared(),
                max_speed2: speed2,
                bad: !finite || speed2 > vmax2,
                outside: !ctx.domain.contains(x),
            }
        })
        .reduce(IntegrateOutcome::default, join)
}
