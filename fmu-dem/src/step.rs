//! The step pipeline, one stage after the other: (1) neighbours: rebuild the Verlet list if
//! needed (`neighbour.rs`); (2) contacts: per-contact forces in parallel (`forces.rs`; the pair
//! and the particle–body passes side by side in one rayon join), the
//! plain Hertz–Mindlin kernel if every material pair uses the plain laws, else the composed
//! kernel (one choice per pass); the pair pass runs over blocks of particles and sums each
//! particle's own pairs (k, j), j ascending, as it goes, keeping the partner's load per pair
//! (`gather.rs`); (3) accumulate: each particle adds the partner loads of its pairs (i, k), i
//! ascending (parallel over particles), then bond loads in bond order, then particle–body
//! contacts in list order (ascending by (particle, body)), sequentially, with the body loads.
//! Every particle's sum thus has one fixed order, independent of the thread count and of when
//! the list was rebuilt. (4) integrate (`integrate.rs`; with clumps, free spheres there and
//! rigid clumps in `clump.rs`) with blow-up detection; (5) remove particles (whole clumps)
//! outside the domain. Bonds (`bond.rs`): scheduled bonds form before (1); the candidate pairs
//! an intact bond joins are masked before (2) (history cleared, not evaluated); bond loads are
//! added in (3) after the pair contacts. Scratch buffers are reused, so no allocation after
//! warm-up except when the neighbour list grows.

use std::time::Instant;

use crate::error::DemError;
use crate::forces::{body_forces, body_forces_composed, pair_forces, pair_forces_composed, BodyOut, ContactCtx};
use crate::gather::{PairGather, PartnerLoad};
use crate::integrate::{integrate, integrate_free, join, IntegrateCtx};
use crate::timers::StageTimers;
use crate::world::World;
use crate::Vec3;

/// Reused per-step buffers (not part of the saved state).
#[derive(Clone, Debug, Default)]
pub(crate) struct StepBuffers {
    pub force: Vec<Vec3>,
    pub torque: Vec<Vec3>,
    /// Load on the partner j of each candidate pair (i, j), for (3).
    pub partner: Vec<PartnerLoad>,
    pub body_out: Vec<BodyOut>,
    /// Per-particle index of the pair list, for the parallel sums of (2) and (3).
    pub gather: PairGather,
    /// Candidate pairs joined by an intact bond (empty when there are none).
    pub bonded: Vec<bool>,
    /// Touching particle pairs of the last step.
    pub touching_pairs: usize,
}

impl World {
    /// One time step of length `dt` [s] at the current tool poses.
    pub(crate) fn step(&mut self, dt: f64) -> Result<(), DemError> {
        let mut clock = Instant::now();

        // (0) Bonds scheduled for this time.
        self.bonds.form_due(&self.particles, &self.clumps, self.time, dt)?;

        // (1) Neighbours.
        let plain = self.materials.all_plain();
        if !plain && !self.neighbours.extended() {
            // Laws changed after the build: carry the extra history from now on.
            let gap = self.neighbours.gap();
            self.neighbours.configure(gap, true);
        }
        if self.neighbours.needs_rebuild(&self.particles, &self.tools) {
            self.neighbours.rebuild(&self.particles, &self.walls, &self.tools, self.steps);
        }
        StageTimers::lap(&mut clock, &mut self.timers.neighbours);

        // (2) Contacts; each particle's own pairs are summed here (gather.rs).
        let n = self.particles.len();
        let buf = &mut self.buffers;
        let nl = &mut self.neighbours;
        buf.gather.update(&nl.pairs, n, nl.rebuilds);
        buf.partner.resize(nl.pairs.len(), PartnerLoad::NONE);
        buf.body_out.resize(nl.bodies.len(), BodyOut::default());
        buf.force.resize(n, Vec3::zeros());
        buf.torque.resize(n, Vec3::zeros());
        // Bonded pairs: no contact law while the bond holds (bond.rs); their history is cleared
        // and they are not evaluated.
        buf.bonded.clear();
        let (hist, bonded) = (&mut nl.pair_hist, &mut buf.bonded);
        self.bonds.mask_contacts(&self.particles, &nl.pairs, |k| {
            bonded.resize(nl.pairs.len(), false);
            bonded[k] = true;
            hist.clear_entry(k);
        });
        let ctx = ContactCtx {
            particles: &self.particles,
            materials: &self.materials,
            model: self.config.model,
            dt,
            gap: nl.gap,
        };
        let (g, skip) = (&buf.gather, &buf.bonded[..]);
        let (walls, tools, bodies) = (&self.walls, &self.tools, &nl.bodies);
        // The pair and the body contacts write disjoint buffers: one parallel call for both.
        let (touching, missed) = if plain {
            let (spring, body_spring) = (&mut nl.pair_hist.spring, &mut nl.body_hist.spring);
            rayon::join(
                || pair_forces(&ctx, &nl.pairs, g, skip, spring, &mut buf.partner, &mut buf.force, &mut buf.torque),
                || body_forces(&ctx, walls, tools, bodies, body_spring, &mut buf.body_out, None),
            )
        } else {
            let body_hist = &mut nl.body_hist;
            rayon::join(
                || {
                    pair_forces_composed(
                        &ctx,
                        &nl.pairs,
                        g,
                        skip,
                        hist,
                        &mut buf.partner,
                        &mut buf.force,
                        &mut buf.torque,
                    )
                },
                || body_forces_composed(&ctx, walls, tools, bodies, body_hist, &mut buf.body_out, None),
            )
        };
        buf.touching_pairs = touching;
        if missed {
            // A sphere has more mesh contacts than listed slots (neighbour.rs): list the bodies
            // again and evaluate the new candidates in this step.
            let previous = nl.relist_bodies_now(&self.particles, walls, tools);
            let old = std::mem::take(&mut buf.body_out);
            buf.body_out = previous.iter().map(|o| o.map_or(BodyOut::default(), |o| old[o])).collect();
            let fresh: Vec<bool> = previous.iter().map(Option::is_none).collect();
            let (bodies, out) = (&nl.bodies, &mut buf.body_out);
            let again = if plain {
                body_forces(&ctx, walls, tools, bodies, &mut nl.body_hist.spring, out, Some(&fresh))
            } else {
                body_forces_composed(&ctx, walls, tools, bodies, &mut nl.body_hist, out, Some(&fresh))
            };
            debug_assert!(!again, "the relisted slots cover the contacts now");
        }
        StageTimers::lap(&mut clock, &mut self.timers.contacts);

        // (3) Accumulate in a fixed order: the partner sides of the pairs.
        buf.gather.add_partners(&buf.partner, &mut buf.force, &mut buf.torque);
        // Bond loads after the contacts, in bond order.
        self.bonds.apply(&self.particles, dt, self.time + dt, &mut buf.force, &mut buf.torque);
        for w in &mut self.walls {
            w.loads.zero_step();
        }
        for t in &mut self.tools {
            t.loads.zero_step();
        }
        let nw = self.walls.len();
        for (&(i, b), o) in nl.bodies.iter().zip(&buf.body_out) {
            if o.touching {
                let i = i as usize;
                buf.force[i] += o.force;
                buf.torque[i] += o.torque;
                let (b, _) = crate::neighbour::split_body(b);
                let acc = if b < nw { &mut self.walls[b].loads } else { &mut self.tools[b - nw].loads };
                acc.step_f -= o.force;
                acc.step_t += o.body_torque;
            }
        }
        for w in &mut self.walls {
            w.loads.end_step(dt);
        }
        for t in &mut self.tools {
            t.loads.end_step(dt);
        }
        StageTimers::lap(&mut clock, &mut self.timers.accumulate);

        // (4) Integrate.
        let ictx = IntegrateCtx {
            gravity: self.config.gravity,
            dt,
            max_speed: self.config.max_speed,
            domain: &self.config.domain,
        };
        let out = if self.clumps.is_empty() {
            integrate(&ictx, &mut self.particles, &buf.force, &buf.torque, &nl.ref_pos)
        } else {
            let free = integrate_free(&ictx, &mut self.particles, &buf.force, &buf.torque, &nl.ref_pos);
            join(free, self.clumps.integrate(&ictx, &mut self.particles, &buf.force, &buf.torque, &nl.ref_pos))
        };
        nl.max_disp = nl.max_disp.max(out.max_disp2.sqrt());
        self.steps += 1;
        self.last_max_speed = out.max_speed2.sqrt();
        StageTimers::lap(&mut clock, &mut self.timers.integrate);
        self.timers.steps += 1;
        if out.bad {
            return Err(self.blow_up_error(dt));
        }
        self.check_impact_time(dt)?;

        // (5) Removal.
        if out.outside {
            let gone = if self.clumps.is_empty() {
                self.particles.remove_outside(&self.config.domain)
            } else {
                self.clumps.remove_outside(&mut self.particles, &self.config.domain)
            };
            self.removed += gone as u64;
            self.neighbours.invalidate();
        }
        Ok(())
    }

    /// What storage index `i` touched, in words: the bodies it had contacts with in the step's
    /// contact pass (walls, then tools, by name, with the number of contacts where more than
    /// one), then the number of particles it overlaps at its new position.
    fn contacts_of(&self, i: usize) -> String {
        let nl = &self.neighbours;
        let mut bodies: Vec<(usize, usize)> = Vec::new();
        for (k, &(pi, b)) in nl.bodies.iter().enumerate() {
            if pi as usize == i && self.buffers.body_out.get(k).is_some_and(|o| o.touching) {
                let (b, _) = crate::neighbour::split_body(b);
                match bodies.iter_mut().find(|e| e.0 == b) {
                    Some(e) => e.1 += 1,
                    None => bodies.push((b, 1)),
                }
            }
        }
        let nw = self.walls.len();
        let mut words: Vec<String> = bodies
            .iter()
            .map(|&(b, n)| {
                let name = if b < nw {
                    format!("wall {}", self.walls[b].name)
                } else {
                    format!("tool {}", self.tools[b - nw].name)
                };
                if n > 1 {
                    format!("{name} ({n} contacts)")
                } else {
                    name
                }
            })
            .collect();
        let p = &self.particles;
        let near = nl
            .pairs
            .iter()
            .filter(|&&[a, b]| a as usize == i || b as usize == i)
            .filter(|&&[a, b]| {
                let (a, b) = (a as usize, b as usize);
                crate::contact::contact_sphere_sphere(&p.pos[a], p.radius[a], &p.pos[b], p.radius[b]).is_some()
            })
            .count();
        words.push(if near == 1 { "1 particle".into() } else { format!("{near} particles") });
        words.join(", ")
    }

    /// The error for the first (lowest id) particle that is non-finite or too fast.
    fn blow_up_error(&self, dt: f64) -> DemError {
        let p = &self.particles;
        let vmax = self.config.max_speed;
        let time = self.time + dt;
        for i in 0..p.len() {
            let (x, v, w) = (p.pos[i], p.vel[i], p.omega[i]);
            if !x.iter().chain(v.iter()).chain(w.iter()).all(|c| c.is_finite()) {
                return DemError::NonFinite { step: self.steps, time, particle: p.id[i], pos: x.into(), vel: v.into() };
            }
            let s = v.norm();
            if s > vmax {
                return DemError::SpeedLimit {
                    step: self.steps,
                    time,
                    particle: p.id[i],
                    speed: s,
                    limit: vmax,
                    pos: x.into(),
                    radius: p.radius[i],
                    touching: self.contacts_of(i),
                };
            }
        }
        DemError::NonFinite { step: self.steps, time, particle: u32::MAX, pos: [f64::NAN; 3], vel: [f64::NAN; 3] }
    }
}
