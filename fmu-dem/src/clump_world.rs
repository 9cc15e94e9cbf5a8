//! World-level bookkeeping with clumps: kinetic and potential energy and linear momentum with
//! free spheres as spheres and clumps as rigid bodies (their member entries skipped), and
//! inserting particles or clumps into a running world (ids ascending, list rebuilt).

use crate::clump::ClumpPlacement;
use crate::error::DemError;
use crate::particles::{ParticleSpec, NO_CLUMP};
use crate::world::World;
use crate::Vec3;

/// Kinetic energy (translational, rotational) [J]: free spheres, then clumps.
pub(crate) fn kinetic_energy(w: &World) -> (f64, f64) {
    let p = &w.particles;
    let (mut t, mut r) = (0.0, 0.0);
    for i in (0..p.len()).filter(|&i| p.clump[i] == NO_CLUMP) {
        t += 0.5 * p.mass[i] * p.vel[i].norm_squared();
        r += 0.5 * p.inertia[i] * p.omega[i].norm_squared();
    }
    let (ct, cr) = w.clumps.kinetic_energy();
    (t + ct, r + cr)
}

/// Gravitational potential energy [J]: free spheres, then clumps at their centre of mass.
pub(crate) fn potential_energy(w: &World) -> f64 {
    let p = &w.particles;
    let g = &w.config.gravity;
    let free: f64 = (0..p.len()).filter(|&i| p.clump[i] == NO_CLUMP).map(|i| -p.mass[i] * g.dot(&p.pos[i])).sum();
    free + w.clumps.potential_energy(g)
}

impl World {
    /// Total linear momentum [kg·m/s] (free spheres, then clumps).
    #[must_use]
    pub fn momentum(&self) -> [f64; 3] {
        let p = &self.particles;
        let mut m = Vec3::zeros();
        for i in (0..p.len()).filter(|&i| p.clump[i] == NO_CLUMP) {
            m += p.vel[i] * p.mass[i];
        }
        (m + self.clumps.momentum()).into()
    }

    /// Total particle mass [kg] (free spheres and clumps).
    #[must_use]
    pub fn total_mass(&self) -> f64 {
        let p = &self.particles;
        let free: f64 = (0..p.len()).filter(|&i| p.clump[i] == NO_CLUMP).map(|i| p.mass[i]).sum();
        free + self.clumps.total_mass()
    }

    /// Number of bodies: free spheres plus clumps.
    #[must_use]
    pub fn body_count(&self) -> usize {
        let p = &self.particles;
        p.clump.iter().filter(|&&c| c == NO_CLUMP).count() + self.clumps.len()
    }

    fn check_new_radius(&self, r: f64, material: u16, what: &str) -> Result<(), DemError> {
        let tr = self.materials.material(crate::material::MaterialId(material)).rayleigh_time(r);
        let lim = crate::world::MAX_DT_FRACTION;
        if self.config.dt > lim * tr {
            return Err(DemError::config(
                what,
                format!(
                    "radius {r} m has the Rayleigh time {tr:.4e} s; the world's dt = {:.4e} s is {:.3} of it, above the limit {lim}",
                    self.config.dt,
                    self.config.dt / tr
                ),
            ));
        }
        Ok(())
    }

    /// Insert a free sphere into the running world (next id); refused if its Rayleigh time
    /// makes the world's dt too large.
    pub fn insert_particle(&mut self, s: &ParticleSpec) -> Result<u32, DemError> {
        if !(s.radius.is_finite() && s.radius > 0.0) {
            return Err(DemError::param("particle.radius", s.radius, "must be finite and > 0 m"));
        }
        if !s.pos.iter().chain(&s.vel).chain(&s.omega).all(|v| v.is_finite()) {
            return Err(DemError::config("particle.pos/vel/omega", "must be finite"));
        }
        if s.material.0 as usize >= self.materials.len() {
            return Err(DemError::config("particle.material", format!("unknown material id {}", s.material.0)));
        }
        self.check_new_radius(s.radius, s.material.0, "particle.radius")?;
        let id = self.next_id;
        let density = self.materials.material(s.material).density;
        self.particles.push(id, s, density);
        self.next_id += 1;
        self.neighbours.invalidate();
        let m = self.particles.mass[self.particles.len() - 1];
        self.note_impact_body(s.material.0, s.radius, m);
        Ok(id)
    }

    /// Insert a clump into the running world (member ids from the next id).
    pub fn insert_clump(&mut self, c: &ClumpPlacement) -> Result<(), DemError> {
        let sh = self
            .clumps
            .shapes()
            .get(c.shape as usize)
            .ok_or_else(|| DemError::config("clump.shape", format!("unknown shape index {}", c.shape)))?;
        let (material, r) = (sh.material, sh.min_radius() * c.scale);
        self.check_new_radius(r, material, "clump.scale")?;
        self.clumps.push(&mut self.particles, c, &mut self.next_id)?;
        self.neighbours.invalidate();
        let m = self.clumps.mass_of(self.clumps.len() - 1);
        self.note_impact_body(material, r, m);
        Ok(())
    }
}
