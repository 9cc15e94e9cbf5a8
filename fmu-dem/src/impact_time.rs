//! Hertz contact duration of each particle–particle and particle–body material pair at the run's
//! impact speeds, t_H = 2.868 (m*² / (R* E*² v))^(1/5) (Hertz impact of two elastic spheres,
//! Johnson 1985 §11.4), checked against dt after every step.
//!
//! The Rayleigh time bounds dt by the particle material alone and is independent of speed. A
//! fast impact is shorter: a seed hit by a tiller blade tip at 7 m/s, inside the Rayleigh limit,
//! was crossed in fewer than 4 steps and blew up. So each step bounds the relative speeds that
//! can occur now (the sum of the two materials' largest particle speeds between particles; a
//! material's largest particle speed plus a body's largest surface speed |v| + |ω| r_bound
//! against that body) and stops the run with the numbers when dt exceeds
//! [`MAX_DT_FRACTION_HERTZ`] of a pair's t_H at that speed (LIGGGHTS' `fix check/timestep/gran`
//! reports the same ratio). The per-step cost is a comparison: the largest speed of all
//! particles against precomputed critical speeds; the materials' own speeds are looked at only
//! when that bound is passed.
//!
//! Per particle material the lightest body (a free sphere or a whole clump) and the smallest
//! sphere, over the particles present and those the factories can create, give m* and R*: the
//! combination with the shortest t_H. Normal laws other than Hertz (EEPA, hysteretic) are
//! estimated with the Hertz time of the same E*.

use serde::{Deserialize, Serialize};

use crate::material::MaterialId;
use crate::particles::NO_CLUMP;
use crate::world::World;

/// Largest accepted dt as a fraction of the Hertz contact time at the current impact speed
/// (at least 4 steps per impact).
pub const MAX_DT_FRACTION_HERTZ: f64 = 0.25;

/// t_H = HERTZ_TIME · (m*² / (R* E*² v))^(1/5).
const HERTZ_TIME: f64 = 2.868;

/// One material pair and the impact speed above which dt is too large for it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct PairLimit {
    /// Particle material.
    pub a: u16,
    /// Particle material (particle pairs) or body index (walls, then tools).
    pub b: u16,
    /// C in t_H = C v^(−1/5) [s (m/s)^(1/5)].
    pub coeff: f64,
    /// Relative speed at which dt = MAX_DT_FRACTION_HERTZ · t_H [m/s].
    pub v_crit: f64,
}

/// The precomputed limits of a world (see the module doc).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct ImpactLimits {
    /// Per particle material: the smallest sphere radius [m] and the lightest body mass [kg]
    /// (infinite for a material no particle has or can get).
    pub r_min: Vec<f64>,
    pub m_min: Vec<f64>,
    /// Every particle material pair that can meet.
    pub particles: Vec<PairLimit>,
    /// Per body (walls, then tools): every particle material that can meet it.
    pub bodies: Vec<Vec<PairLimit>>,
    /// The lowest critical speed of `particles`, and per body of its list [m/s] (the fast path).
    pub particles_min: f64,
    pub bodies_min: Vec<f64>,
}

/// C = HERTZ_TIME (m*² / (R* E*²))^(1/5).
fn coeff(m_eff: f64, r_eff: f64, e_star: f64) -> f64 {
    HERTZ_TIME * (m_eff * m_eff / (r_eff * e_star * e_star)).powf(0.2)
}

fn lowest(l: &[PairLimit]) -> f64 {
    l.iter().map(|l| l.v_crit).fold(f64::INFINITY, f64::min)
}

impl World {
    /// Compute the impact limits from the particles present and the bodies the factories can
    /// create (when the world is built, or after bodies were added without
    /// [`World::note_impact_body`]).
    pub(crate) fn refresh_impact_limits(&mut self) {
        let nmat = self.materials.len();
        let (mut r_min, mut m_min) = (vec![f64::INFINITY; nmat], vec![f64::INFINITY; nmat]);
        let p = &self.particles;
        for i in 0..p.len() {
            let a = p.material[i] as usize;
            let m = if p.clump[i] == NO_CLUMP { p.mass[i] } else { self.clumps.mass_of(p.clump[i] as usize) };
            r_min[a] = r_min[a].min(p.radius[i]);
            m_min[a] = m_min[a].min(m);
        }
        for f in &self.factories {
            let (a, r, m) = f.lightest_body(&self.clumps, &self.materials);
            r_min[a as usize] = r_min[a as usize].min(r);
            m_min[a as usize] = m_min[a as usize].min(m);
        }
        self.impact.r_min = r_min;
        self.impact.m_min = m_min;
        self.update_pair_limits();
    }

    /// A body of material `a`, smallest sphere radius `r` [m] and mass `m` [kg] was inserted:
    /// the pair limits are recomputed only if it is smaller or lighter than that material's
    /// bodies so far (a factory's bodies never are: they were counted when the world was built).
    pub(crate) fn note_impact_body(&mut self, a: u16, r: f64, m: f64) {
        let a = a as usize;
        if a >= self.impact.r_min.len() {
            return self.refresh_impact_limits();
        }
        let imp = &mut self.impact;
        if r < imp.r_min[a] || m < imp.m_min[a] {
            imp.r_min[a] = imp.r_min[a].min(r);
            imp.m_min[a] = imp.m_min[a].min(m);
            self.update_pair_limits();
        }
    }

    /// The pair limits from the per-material minima (materials × (materials + bodies) pairs).
    fn update_pair_limits(&mut self) {
        let (r_min, m_min) = (&self.impact.r_min, &self.impact.m_min);
        let dt = self.config.dt;
        let limit = |a: usize, b: usize, c: f64| PairLimit {
            a: a as u16,
            b: b as u16,
            coeff: c,
            v_crit: (MAX_DT_FRACTION_HERTZ * c / dt).powi(5),
        };
        let present: Vec<usize> = (0..r_min.len()).filter(|&a| r_min[a].is_finite()).collect();
        let mut particles = Vec::new();
        for (k, &a) in present.iter().enumerate() {
            for &b in &present[k..] {
                if let Some(c) = self.materials.coeffs(a as u16, b as u16) {
                    let m_eff = m_min[a] * m_min[b] / (m_min[a] + m_min[b]);
                    let r_eff = r_min[a] * r_min[b] / (r_min[a] + r_min[b]);
                    particles.push(limit(a, b, coeff(m_eff, r_eff, c.e_star)));
                }
            }
        }
        let body_mats: Vec<MaterialId> =
            self.walls.iter().map(|w| w.material).chain(self.tools.iter().map(|t| t.material)).collect();
        let bodies: Vec<Vec<PairLimit>> = body_mats
            .iter()
            .enumerate()
            .map(|(k, mb)| {
                present
                    .iter()
                    .filter_map(|&a| {
                        let c = self.materials.coeffs(a as u16, mb.0)?;
                        Some(limit(a, k, coeff(m_min[a], r_min[a], c.e_star)))
                    })
                    .collect()
            })
            .collect();
        self.impact.particles_min = lowest(&particles);
        self.impact.bodies_min = bodies.iter().map(|l| lowest(l)).collect();
        self.impact.particles = particles;
        self.impact.bodies = bodies;
    }

    /// Largest surface speed of body `k` (walls, then tools) [m/s]: walls are at rest, a tool
    /// moves at most |v| + |ω| r_bound.
    fn body_speed(&self, k: usize) -> f64 {
        match k.checked_sub(self.walls.len()) {
            None => 0.0,
            Some(t) => {
                let t = &self.tools[t];
                let w = crate::Vec3::from(t.angular_velocity()).norm();
                let spin = if w > 0.0 { w * t.bounding_radius() } else { 0.0 };
                crate::Vec3::from(t.velocity()).norm() + spin
            }
        }
    }

    /// Largest speed of the particles of each material [m/s] (one pass over the particles).
    fn speed_by_material(&self) -> Vec<f64> {
        let mut v = vec![0.0f64; self.materials.len()];
        let p = &self.particles;
        for i in 0..p.len() {
            let a = p.material[i] as usize;
            v[a] = v[a].max(p.vel[i].norm());
        }
        v
    }

    /// The pair with the largest dt / t_H at the current speeds (each material's own largest
    /// speed): (fraction, relative speed [m/s], t_H [s], the pair's description). None while
    /// nothing moves.
    #[must_use]
    pub fn impact_time_fraction(&self) -> Option<(f64, f64, f64, String)> {
        let vm = self.speed_by_material();
        let mut worst: Option<(f64, f64, f64, String)> = None;
        let name = |m: u16| self.materials.name(MaterialId(m)).to_string();
        let mut consider = |l: &PairLimit, v: f64, what: &dyn Fn() -> String| {
            if v > 0.0 {
                let t_h = l.coeff * v.powf(-0.2);
                let f = self.config.dt / t_h;
                if worst.as_ref().is_none_or(|w| f > w.0) {
                    worst = Some((f, v, t_h, what()));
                }
            }
        };
        for l in &self.impact.particles {
            let v = vm[l.a as usize] + vm[l.b as usize];
            consider(l, v, &|| format!("{}–{} particles", name(l.a), name(l.b)));
        }
        for (k, list) in self.impact.bodies.iter().enumerate() {
            let body = || match k.checked_sub(self.walls.len()) {
                None => format!("wall `{}`", self.walls[k].name),
                Some(t) => format!("tool `{}`", self.tools[t].name),
            };
            let vb = self.body_speed(k);
            for l in list {
                consider(l, vm[l.a as usize] + vb, &|| format!("{} particle on {}", name(l.a), body()));
            }
        }
        worst
    }

    /// After a step: refuse a dt above [`MAX_DT_FRACTION_HERTZ`] of a pair's Hertz time at the
    /// current impact speeds (`dt`: the step just taken, for the time reported). The fast path
    /// bounds every pair by the largest particle speed of all materials against the
    /// precomputed critical speeds; only when that bound is passed are the materials' own
    /// speeds looked at.
    pub(crate) fn check_impact_time(&self, dt: f64) -> Result<(), crate::error::DemError> {
        let vp = self.last_max_speed;
        let imp = &self.impact;
        let maybe = 2.0 * vp > imp.particles_min
            || imp.bodies_min.iter().enumerate().any(|(k, &v)| vp + self.body_speed(k) > v);
        if !maybe {
            return Ok(());
        }
        match self.impact_time_fraction() {
            Some((fraction, speed, hertz_time, pair)) if fraction > MAX_DT_FRACTION_HERTZ => {
                Err(crate::error::DemError::ImpactTimeStep {
                    step: self.steps,
                    time: self.time + dt,
                    pair,
                    speed,
                    hertz_time,
                    dt: self.config.dt,
                    fraction,
                    limit: MAX_DT_FRACTION_HERTZ,
                })
            }
            _ => Ok(()),
        }
    }
}
