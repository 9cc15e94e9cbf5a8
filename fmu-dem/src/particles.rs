//! The particle store as structure-of-arrays: id, position, velocity, angular velocity, radius,
//! mass, moment of inertia (solid sphere I = 2/5 m r²), material and the clump a sphere belongs
//! to (`NO_CLUMP` for a free sphere; see `clump.rs`), plus stable removal.

use serde::{Deserialize, Serialize};

use crate::domain::Aabb;
use crate::material::MaterialId;
use crate::Vec3;

/// Clump index of a free sphere.
pub(crate) const NO_CLUMP: u32 = u32::MAX;

/// Description of one particle to add.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleSpec {
    /// Centre position [m].
    pub pos: [f64; 3],
    /// Velocity [m/s].
    pub vel: [f64; 3],
    /// Angular velocity [rad/s].
    pub omega: [f64; 3],
    /// Radius [m].
    pub radius: f64,
    /// Material handle (its density sets the mass).
    pub material: MaterialId,
}

impl ParticleSpec {
    /// A particle at rest.
    #[must_use]
    pub fn at_rest(pos: [f64; 3], radius: f64, material: MaterialId) -> Self {
        Self { pos, vel: [0.0; 3], omega: [0.0; 3], radius, material }
    }
}

/// Re-store `v` in the order `order` (entry k becomes the old entry `order[k]`).
pub(crate) fn take<T: Copy>(v: &mut Vec<T>, order: &[usize]) {
    *v = order.iter().map(|&i| v[i]).collect();
}

/// Spherical particles, structure-of-arrays. Storage order is ascending id (removal is stable),
/// which keeps every id-keyed list sortable by index.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Particles {
    pub(crate) id: Vec<u32>,
    pub(crate) pos: Vec<Vec3>,
    pub(crate) vel: Vec<Vec3>,
    pub(crate) omega: Vec<Vec3>,
    pub(crate) radius: Vec<f64>,
    pub(crate) mass: Vec<f64>,
    pub(crate) inertia: Vec<f64>,
    pub(crate) material: Vec<u16>,
    /// Clump index of each sphere, [`NO_CLUMP`] for free spheres.
    #[serde(default)]
    pub(crate) clump: Vec<u32>,
}

impl Particles {
    /// Number of particles.
    #[must_use]
    pub fn len(&self) -> usize {
        self.id.len()
    }

    /// True if there are none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }

    /// Ids (ascending; permanent, except that [`World::store_in_cell_order`](crate::World::store_in_cell_order) gives them out again in its new order).
    #[must_use]
    pub fn ids(&self) -> &[u32] {
        &self.id
    }

    /// Centre positions [m].
    #[must_use]
    pub fn positions(&self) -> &[Vec3] {
        &self.pos
    }

    /// Velocities [m/s].
    #[must_use]
    pub fn velocities(&self) -> &[Vec3] {
        &self.vel
    }

    /// Angular velocities [rad/s].
    #[must_use]
    pub fn angular_velocities(&self) -> &[Vec3] {
        &self.omega
    }

    /// Radii [m].
    #[must_use]
    pub fn radii(&self) -> &[f64] {
        &self.radius
    }

    /// Masses [kg].
    #[must_use]
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    /// Moments of inertia about the centre [kg·m²].
    #[must_use]
    pub fn inertias(&self) -> &[f64] {
        &self.inertia
    }

    /// Material index of each particle.
    #[must_use]
    pub fn materials(&self) -> &[u16] {
        &self.material
    }

    pub(crate) fn push(&mut self, id: u32, s: &ParticleSpec, density: f64) {
        let m = density * 4.0 / 3.0 * std::f64::consts::PI * s.radius.powi(3);
        self.id.push(id);
        self.pos.push(Vec3::from(s.pos));
        self.vel.push(Vec3::from(s.vel));
        self.omega.push(Vec3::from(s.omega));
        self.radius.push(s.radius);
        self.mass.push(m);
        self.inertia.push(0.4 * m * s.radius * s.radius);
        self.material.push(s.material.0);
        self.clump.push(NO_CLUMP);
    }

    /// Clump index of each sphere (`u32::MAX` for free spheres).
    #[must_use]
    pub fn clumps(&self) -> &[u32] {
        &self.clump
    }

    /// Does any sphere belong to a clump?
    #[must_use]
    pub fn has_clumps(&self) -> bool {
        self.clump.iter().any(|&c| c != NO_CLUMP)
    }

    /// Append a clump member sphere (state set by the clump).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn push_member(
        &mut self,
        id: u32,
        pos: Vec3,
        vel: Vec3,
        omega: Vec3,
        radius: f64,
        mass: f64,
        inertia: f64,
        material: u16,
        clump: u32,
    ) {
        self.id.push(id);
        self.pos.push(pos);
        self.vel.push(vel);
        self.omega.push(omega);
        self.radius.push(radius);
        self.mass.push(mass);
        self.inertia.push(inertia);
        self.material.push(material);
        self.clump.push(clump);
    }

    /// Remove, keeping order, every particle whose centre is outside `domain`; returns how many.
    pub(crate) fn remove_outside(&mut self, domain: &Aabb) -> usize {
        let keep: Vec<bool> = self.pos.iter().map(|x| domain.contains(x)).collect();
        self.retain(&keep)
    }

    /// Store the particles in the order `order` (storage k gets the particle at `order[k]`, a
    /// permutation), with the ids `ids` (storage k gets `ids[k]`).
    pub(crate) fn permute(&mut self, order: &[usize], ids: Vec<u32>) {
        debug_assert!(order.len() == self.len() && ids.len() == self.len());
        self.id = ids;
        take(&mut self.pos, order);
        take(&mut self.vel, order);
        take(&mut self.omega, order);
        take(&mut self.radius, order);
        take(&mut self.mass, order);
        take(&mut self.inertia, order);
        take(&mut self.material, order);
        take(&mut self.clump, order);
    }

    /// Keep, in order, the particles with `keep[i]`; returns how many were removed.
    pub(crate) fn retain(&mut self, keep: &[bool]) -> usize {
        let n = self.len();
        let mut w = 0;
        for (r, &k) in keep.iter().enumerate().take(n) {
            if k {
                if w != r {
                    self.id[w] = self.id[r];
                    self.pos[w] = self.pos[r];
                    self.vel[w] = self.vel[r];
                    self.omega[w] = self.omega[r];
                    self.radius[w] = self.radius[r];
                    self.mass[w] = self.mass[r];
                    self.inertia[w] = self.inertia[r];
                    self.material[w] = self.material[r];
                    self.clump[w] = self.clump[r];
                }
                w += 1;
            }
        }
        self.id.truncate(w);
        self.pos.truncate(w);
        self.vel.truncate(w);
        self.omega.truncate(w);
        self.radius.truncate(w);
        self.mass.truncate(w);
        self.inertia.truncate(w);
        self.material.truncate(w);
        self.clump.truncate(w);
        n - w
    }
}
