//! Storage in cell order: the particles stored again in the order of the cells of the neighbour
//! grid (`grid::cell_order`: cells by z, then y, then x), a clump's members together at its
//! centre of mass, the ids given out again in the new order (so storage order stays id order,
//! which the contact keys and the tracked lists rely on), and the contact history carried over to
//! the new ids. A contact pass then reads the particles of neighbouring cells close together in
//! memory: a poured and settled bed is in the order it was poured, which is only roughly spatial.
//! With `simulation.cell_order` the FMU does this once, after the bed has settled and before
//! straw is laid and the run's measurements pick their particles, so the ids a user sees are
//! those of the reordered world.

use crate::grid::cell_order;
use crate::history::ContactHistory;
use crate::particles::NO_CLUMP;
use crate::world::World;
use crate::Vec3;

impl World {
    /// Store the particles in cell order (see the module notes); returns whether it did. A world
    /// with bonds keeps its order (a bond names its particles by id), as does one with fewer than
    /// two particles. The results of the steps after it equal those without it up to the
    /// rounding of the sums, whose order follows the storage.
    pub fn store_in_cell_order(&mut self) -> bool {
        let n = self.particles.len();
        if !self.bonds.is_empty() || n < 2 {
            return false;
        }
        let p = &self.particles;
        // Units: a free sphere, or the contiguous members of one clump.
        let mut units: Vec<(usize, usize)> = Vec::new();
        let mut at: Vec<Vec3> = Vec::new();
        let mut i = 0;
        while i < n {
            let c = p.clump[i];
            let mut end = i + 1;
            if c != NO_CLUMP {
                while end < n && p.clump[end] == c {
                    end += 1;
                }
            }
            units.push((i, end));
            at.push(if c == NO_CLUMP { p.pos[i] } else { self.clumps.pos[c as usize] });
            i = end;
        }
        let nl = &self.neighbours;
        let r_max = p.radius.iter().copied().fold(0.0, f64::max);
        let units_order = cell_order(&at, 2.0 * r_max + nl.skin + nl.gap);
        if units_order.iter().enumerate().all(|(k, &u)| k == u) {
            return false;
        }
        let order: Vec<usize> = units_order.iter().flat_map(|&u| units[u].0..units[u].1).collect();
        let clump_order: Vec<usize> =
            units_order.iter().map(|&u| p.clump[units[u].0]).filter(|&c| c != NO_CLUMP).map(|c| c as usize).collect();

        // The same ids, given out in the new storage order; `new_id[old index]`.
        let ids = p.id.clone();
        let mut new_id = vec![0u32; n];
        for (k, &old) in order.iter().enumerate() {
            new_id[old] = ids[k];
        }
        let renumber = |id: u32| new_id[ids.binary_search(&id).expect("a history key names a stored particle")];
        rekey_pairs(&mut self.neighbours.pair_hist, renumber);
        self.neighbours.body_hist.rekey(|key| (((renumber((key >> 16) as u32) as u64) << 16) | (key & 0xffff), false));

        self.particles.permute(&order, ids);
        self.clumps.permute(&mut self.particles, &clump_order);
        self.clumps.index_members(&self.particles);
        self.neighbours.invalidate();
        true
    }
}

/// Pair history keys (id i, id j), i < j, to the new ids; a pair whose order turns is flipped.
fn rekey_pairs(h: &mut ContactHistory, renumber: impl Fn(u32) -> u32) {
    h.rekey(|key| {
        let (a, b) = (renumber((key >> 32) as u32), renumber(key as u32));
        if a < b {
            (crate::history::pair_key(a, b), false)
        } else {
            (crate::history::pair_key(b, a), true)
        }
    });
}

#[cfg(test)]
mod tests {
    use crate::clump::ClumpPlacement;
    use crate::history::pair_key;
    use crate::material::{InteractionPair, Material};
    use crate::particles::ParticleSpec;
    use crate::world::{TimeStep, World, WorldBuilder};
    use crate::Vec3;

    /// Spheres and two-sphere clumps poured in reverse height order into a box, settled a
    /// little (so contacts carry history).
    fn world() -> World {
        let mut b = WorldBuilder::new();
        let m = b.add_material("m", Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 }).unwrap();
        b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
        b.add_container([0.0; 3], [0.06, 0.06, 0.2], m).unwrap();
        let pair = [
            crate::clump::ShapeSphere { offset: [-0.002, 0.0, 0.0], radius: 0.003 },
            crate::clump::ShapeSphere { offset: [0.002, 0.0, 0.0], radius: 0.003 },
        ];
        let shape = b.add_shape("pair", &pair, m).unwrap();
        let mut k = 0;
        for z in (0..8).rev() {
            for y in 0..5 {
                for x in 0..5 {
                    let pos = [0.006 + 0.012 * x as f64, 0.006 + 0.012 * y as f64, 0.006 + 0.012 * z as f64];
                    if k % 4 == 1 {
                        let quat = [1.0, 0.0, 0.0, 0.0];
                        b.add_clump(ClumpPlacement { shape, scale: 1.0, pos, quat, vel: [0.0; 3], omega: [0.0; 3] });
                    } else {
                        b.add_particle(ParticleSpec::at_rest(pos, 0.0045, m));
                    }
                    k += 1;
                }
            }
        }
        b.time_step(TimeStep::FractionOfRayleigh(0.2));
        let mut w = b.build().unwrap();
        w.advance(0.08).unwrap();
        w
    }

    #[test]
    fn reordering_keeps_every_particle_its_state_and_its_contacts_history() {
        let mut a = world();
        let mut b = a.clone();
        assert!(b.store_in_cell_order());
        assert!(!b.clone().store_in_cell_order(), "a second time changes nothing");
        let (pa, pb) = (a.particles(), b.particles());
        assert_eq!(pa.len(), pb.len());
        assert_eq!(pa.ids(), pb.ids(), "the same ids, ascending");
        // The particle now at storage k, by position, in the original.
        let find = |x: &Vec3| pa.positions().iter().position(|y| y == x).unwrap();
        let old: Vec<usize> = pb.positions().iter().map(find).collect();
        assert!(old.iter().enumerate().any(|(k, &o)| k != o), "nothing moved");
        for (k, &o) in old.iter().enumerate() {
            assert_eq!(pb.velocities()[k], pa.velocities()[o]);
            assert_eq!(pb.radii()[k], pa.radii()[o]);
            assert_eq!(pb.clumps()[k] == u32::MAX, pa.clumps()[o] == u32::MAX);
        }
        // Clump members stay together and each clump's first member is its first in storage.
        for c in 0..b.clumps().len() {
            let first = b.clumps().first[c] as usize;
            assert_eq!(pb.clumps()[first], c as u32);
            assert!(first == 0 || pb.clumps()[first - 1] != c as u32);
            assert_eq!(pb.clumps()[first + 1], c as u32);
            let oc = pa.clumps()[old[first]] as usize;
            assert_eq!(b.clumps().state(c).pos, a.clumps().state(oc).pos);
        }
        // Every pair history entry under the new ids, negated where the pair's order turned.
        let (ha, hb) = (a.neighbours.pair_hist.clone(), b.neighbours.pair_hist.clone());
        assert!(ha.active() > 20, "too few contacts: {}", ha.active());
        assert_eq!(ha.len(), hb.len());
        let id_b = |old_index: usize| pb.ids()[old.iter().position(|&o| o == old_index).unwrap()];
        let mut flipped = 0;
        for (k, &key) in ha.keys.iter().enumerate() {
            let (i, j) = ((key >> 32) as u32, key as u32);
            let (bi, bj) = (id_b(pa.ids().binary_search(&i).unwrap()), id_b(pa.ids().binary_search(&j).unwrap()));
            let (nk, sign) = if bi < bj { (pair_key(bi, bj), 1.0) } else { (pair_key(bj, bi), -1.0) };
            flipped += usize::from(sign < 0.0 && ha.spring[k] != Vec3::zeros());
            assert_eq!(hb.get(nk).unwrap_or_default(), ha.spring[k] * sign);
        }
        assert!(flipped > 0, "no pair turned");
        assert_eq!(a.neighbours.body_hist.active(), b.neighbours.body_hist.active());

        // The same motion, up to the rounding of the sums in another order.
        a.advance(0.02).unwrap();
        b.advance(0.02).unwrap();
        let (pa, pb) = (a.particles(), b.particles());
        let worst =
            old.iter().enumerate().map(|(k, &o)| (pb.positions()[k] - pa.positions()[o]).norm()).fold(0.0, f64::max);
        assert!(worst < 1e-9, "positions differ by {worst} m");
    }

    #[test]
    fn a_world_with_bonds_keeps_its_order() {
        let mut b = WorldBuilder::new();
        let m = b.add_material("m", Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 }).unwrap();
        b.set_interaction(m, m, InteractionPair { restitution: 0.5, friction: 0.5, rolling_friction: 0.0 }).unwrap();
        b.add_particle(ParticleSpec::at_rest([0.0, 0.0, 0.01], 0.005, m));
        b.add_particle(ParticleSpec::at_rest([0.0, 0.0, 0.0], 0.005, m));
        let params = crate::bond::BondParams {
            normal_stiffness: 1e6,
            tangential_stiffness: 1e6,
            critical_normal_stress: 1e9,
            critical_shear_stress: 1e9,
            radius_factor: 1.0,
        };
        b.add_bond(0, 1, params);
        let mut w = b.build().unwrap();
        let before = w.particles().positions().to_vec();
        assert!(!w.store_in_cell_order());
        assert_eq!(w.particles().positions(), &before[..]);
    }
}
