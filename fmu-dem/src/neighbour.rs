//! Verlet neighbour list with a skin: candidate particle pairs closer than ri + rj + skin
//! (found on the cell grid) and candidate particle–body contacts within skin of a wall or tool.
//! The list is rebuilt when it may have become incomplete: 2·(largest particle displacement
//! since the build) ≥ skin, or (largest particle displacement + bound on a tool's surface
//! displacement) ≥ skin, or particles were removed. Contacts are evaluated every step on the
//! candidates only. Because non-touching candidates contribute nothing and accumulation follows
//! key order, results do not depend on when the list is rebuilt (tested).
//!
//! When only a tool has moved enough (2·(largest particle displacement) + bound on the tool's
//! surface displacement since the particle–body candidates were listed ≥ skin, while
//! 2·(largest particle displacement) < skin), only the particle–body candidates are listed
//! again, not the grid and the pairs: a particle has moved at most 2·(largest displacement)
//! since that listing, so the same completeness argument holds; a tool moving through a large
//! bed then costs O(N) cheap checks per listing instead of a full rebuild.
//! Pairs of spheres of the same clump are dropped from the candidates (rigid body).
//!
//! A mesh tool may touch one particle in several places (a concave corner); each of those
//! contacts is its own candidate with its own history, told apart by a slot number in the top
//! `SLOT_BITS` (2) bits of the body index ([`split_body`]), so keys stay (particle, body·slot).
//!
//! The skin adapts between its configured value and `skin_max` (default
//! [`ADAPTIVE_SKIN_FACTOR`] times it): a full rebuild forced by displacement fewer than
//! [`GROW_BELOW_STEPS`] steps after the previous one widens it by 1.5 (a tiller flinging soil
//! otherwise rebuilds every step), one more than [`SHRINK_ABOVE_STEPS`] steps after narrows it by
//! 1/1.25. The rule depends on step counts only, so runs stay deterministic. With particles,
//! walls and analytic tools the results do not depend on the skin (by the argument above). With
//! mesh tools they can: the number of contact slots a sphere gets is counted at radius
//! r + skin at the listing, and a sphere moving over a concave place can gain a contact between
//! listings: a face whose closest point lay on an edge shared with a nearer face (not a local
//! minimum of the distance, so not a contact) gets its own interior minimum once the sphere has
//! moved past the edge's plane, already overlapping. The evaluation then finds more contacts
//! than listed slots at the sphere's last slot, and the step lists the particle–body candidates
//! again at once ([`NeighbourList::relist_bodies_now`]; the count is monotone in the radius, so
//! the count at r + skin now covers the contacts at r) and evaluates the new candidates in the
//! same step: no contact is missed. The slots of a sphere are numbered by its contacts'
//! normals, so a new contact can take the slot (and history) an existing one had; a list rebuilt
//! every step does the same, so the results still do not depend on the schedule (tested).
//!
//! Contact laws that act across a gap (JKR, down to δc < 0) set `gap` [m]: candidates are then
//! pairs closer than ri + rj + gap + skin and bodies within r + gap + skin, and the cells grow by
//! the gap; the rebuild rule is unchanged, so no contact within the gap is missed.

use nalgebra::UnitQuaternion;
use serde::{Deserialize, Serialize};

use crate::grid::CellGrid;
use crate::history::{body_key, pair_key, ContactHistory, RemapScratch};
use crate::particles::{Particles, NO_CLUMP};
use crate::tool::Tool;
use crate::wall::Wall;
use crate::Vec3;

/// Bits of a candidate's body index that hold its contact slot (mesh tools).
pub(crate) const SLOT_BITS: u32 = 2;
/// Largest number of walls + tools.
pub(crate) const MAX_BODIES: usize = (1 << (16 - SLOT_BITS)) - 1;

/// Default largest adaptive skin as a multiple of the configured skin.
pub const ADAPTIVE_SKIN_FACTOR: f64 = 4.0;
/// A displacement-forced rebuild sooner than this many steps after the previous one widens the
/// skin.
pub const GROW_BELOW_STEPS: u64 = 8;
/// A displacement-forced rebuild later than this many steps after the previous one narrows it.
pub const SHRINK_ABOVE_STEPS: u64 = 64;

/// (body index, contact slot) of a candidate's body field.
#[inline]
#[must_use]
pub fn split_body(raw: u16) -> (usize, usize) {
    let shift = 16 - SLOT_BITS;
    ((raw & ((1 << shift) - 1)) as usize, (raw >> shift) as usize)
}

/// Candidate contacts and their tangential history.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct NeighbourList {
    /// Candidate particle pairs (storage indices, i < j), ascending.
    pub(crate) pairs: Vec<[u32; 2]>,
    /// Tangential history of `pairs`, aligned.
    pub(crate) pair_hist: ContactHistory,
    /// Candidate particle–body contacts (particle index, body index: walls then tools), ascending.
    pub(crate) bodies: Vec<(u32, u16)>,
    /// Tangential history of `bodies`, aligned.
    pub(crate) body_hist: ContactHistory,
    /// Particle positions at the last build [m].
    pub(crate) ref_pos: Vec<Vec3>,
    /// Tool poses when the particle–body candidates were last listed.
    ref_tool: Vec<(Vec3, UnitQuaternion<f64>)>,
    /// Were the particle–body candidates listed at the full build (else later, alone)?
    bodies_at_build: bool,
    /// Number of particle–body listings without a full rebuild.
    pub(crate) body_rebuilds: u64,
    /// Of those, listings within a step because a sphere had more mesh contacts than slots.
    #[serde(default)]
    pub(crate) slot_relists: u64,
    /// Largest particle displacement since the build [m].
    pub(crate) max_disp: f64,
    /// Skin distance [m] (current; adapts between `skin_min` and `skin_max`).
    pub(crate) skin: f64,
    /// Configured (smallest) skin [m].
    #[serde(default)]
    pub(crate) skin_min: f64,
    /// Largest adaptive skin [m].
    #[serde(default)]
    pub(crate) skin_max: f64,
    /// Step count at the last full build.
    #[serde(default)]
    built_at_step: u64,
    /// Extra reach for contacts acting across a gap (JKR) [m]; 0 otherwise.
    pub(crate) gap: f64,
    pub(crate) valid: bool,
    /// Number of builds so far.
    pub(crate) rebuilds: u64,
    #[serde(skip)]
    grid: CellGrid,
    #[serde(skip)]
    keys: Vec<u64>,
    #[serde(skip)]
    scratch: RemapScratch,
}

impl NeighbourList {
    /// Empty, invalid list with the given skin [m].
    #[must_use]
    pub fn new(skin: f64) -> Self {
        Self { skin, skin_min: skin, skin_max: ADAPTIVE_SKIN_FACTOR * skin, ..Self::default() }
    }

    /// Set the largest adaptive skin [m] (at least the configured skin; equal to it: a fixed
    /// skin).
    pub(crate) fn set_skin_max(&mut self, m: f64) {
        self.skin_max = m.max(self.skin_min);
    }

    /// Widen or narrow the skin at a full rebuild forced by displacement, from the steps since
    /// the previous full build (see the module notes).
    fn adapt_skin(&mut self, step: u64) {
        let since = step.saturating_sub(self.built_at_step);
        if since < GROW_BELOW_STEPS {
            self.skin = (1.5 * self.skin).min(self.skin_max);
        } else if since > SHRINK_ABOVE_STEPS {
            self.skin = (self.skin / 1.25).max(self.skin_min);
        }
    }

    /// Skin distance now [m].
    #[must_use]
    pub fn skin(&self) -> f64 {
        self.skin
    }

    /// Configured and largest adaptive skin [m].
    #[must_use]
    pub fn skin_range(&self) -> (f64, f64) {
        (self.skin_min, self.skin_max)
    }

    /// Extra contact reach for gap-acting laws (JKR) [m].
    #[must_use]
    pub fn gap(&self) -> f64 {
        self.gap
    }

    /// Set the gap reach [m] and whether the history carries the normal and rolling arrays;
    /// invalidates the list.
    pub(crate) fn configure(&mut self, gap: f64, extended: bool) {
        self.gap = gap;
        self.pair_hist.set_extended(extended);
        self.body_hist.set_extended(extended);
        self.valid = false;
    }

    /// Does the history carry the normal and rolling arrays?
    pub(crate) fn extended(&self) -> bool {
        self.pair_hist.extended
    }

    /// Number of builds so far.
    #[must_use]
    pub fn rebuilds(&self) -> u64 {
        self.rebuilds
    }

    /// Number of candidate pairs and particle–body candidates.
    #[must_use]
    pub fn candidates(&self) -> (usize, usize) {
        (self.pairs.len(), self.bodies.len())
    }

    /// Tangential history of particle pairs.
    #[must_use]
    pub fn pair_history(&self) -> &ContactHistory {
        &self.pair_hist
    }

    /// Tangential history of particle–body contacts.
    #[must_use]
    pub fn body_history(&self) -> &ContactHistory {
        &self.body_hist
    }

    /// Force a rebuild at the next step.
    pub(crate) fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Number of particle–body candidate listings done without a full rebuild.
    #[must_use]
    pub fn body_rebuilds(&self) -> u64 {
        self.body_rebuilds
    }

    /// Number of particle–body listings made within a step because a sphere had more mesh
    /// contacts than listed slots (module notes); counted in [`Self::body_rebuilds`] too.
    #[must_use]
    pub fn slot_relists(&self) -> u64 {
        self.slot_relists
    }

    /// List the particle–body candidates again now, within a step whose evaluation found a
    /// sphere with more mesh contacts than listed slots. Returns, for each candidate of the new
    /// list, its index in the old one (None: new, to be evaluated in this step).
    pub(crate) fn relist_bodies_now(&mut self, p: &Particles, walls: &[Wall], tools: &[Tool]) -> Vec<Option<usize>> {
        self.list_bodies(p, walls, tools);
        self.bodies_at_build = false;
        self.body_rebuilds += 1;
        self.slot_relists += 1;
        self.scratch.previous().collect()
    }

    /// Must the whole list (grid, pairs, bodies) be rebuilt?
    fn needs_full(&self, p: &Particles, tools: &[Tool]) -> bool {
        !self.valid
            || self.ref_pos.len() != p.len()
            || self.ref_tool.len() != tools.len()
            || 2.0 * self.max_disp >= self.skin
    }

    /// Must the particle–body candidates be listed again (tools moved)?
    fn needs_bodies(&self, tools: &[Tool]) -> bool {
        // Particle displacement since the bodies were listed: ≤ max_disp if at the build, else
        // ≤ 2·max_disp.
        let d = if self.bodies_at_build { self.max_disp } else { 2.0 * self.max_disp };
        tools.iter().zip(&self.ref_tool).any(|(t, (rp, rq))| d + t.displacement_bound(rp, rq) >= self.skin)
    }

    /// Does the list have to be rebuilt (in whole or its particle–body part) before computing
    /// contacts?
    pub(crate) fn needs_rebuild(&self, p: &Particles, tools: &[Tool]) -> bool {
        self.needs_full(p, tools) || self.needs_bodies(tools)
    }

    /// Rebuild candidates from the current positions and carry the history over by key: all of
    /// them, or only the particle–body ones when only tools moved (see the module notes).
    /// `step`: the world's step count (for the adaptive skin).
    pub(crate) fn rebuild(&mut self, p: &Particles, walls: &[Wall], tools: &[Tool], step: u64) {
        if !self.needs_full(p, tools) {
            self.list_bodies(p, walls, tools);
            self.bodies_at_build = false;
            self.body_rebuilds += 1;
            return;
        }
        let by_displacement = self.valid && self.ref_pos.len() == p.len() && self.ref_tool.len() == tools.len();
        if by_displacement && self.rebuilds > 0 {
            self.adapt_skin(step);
        }
        self.built_at_step = step;
        let reach = self.skin + self.gap;
        let rmax = p.radius.iter().copied().fold(0.0, f64::max);
        self.grid.build(&p.pos, 2.0 * rmax + reach);
        self.grid.candidate_pairs(&p.pos, &p.radius, reach, &mut self.pairs);
        if p.has_clumps() {
            // Spheres of one rigid clump never contact each other.
            let c = &p.clump;
            self.pairs.retain(|&[i, j]| c[i as usize] == NO_CLUMP || c[i as usize] != c[j as usize]);
        }
        self.keys.clear();
        self.keys.extend(self.pairs.iter().map(|&[i, j]| pair_key(p.id[i as usize], p.id[j as usize])));
        self.pair_hist.remap(&self.keys, &mut self.scratch);
        self.list_bodies(p, walls, tools);
        self.bodies_at_build = true;
        self.ref_pos.clear();
        self.ref_pos.extend_from_slice(&p.pos);
        self.max_disp = 0.0;
        self.valid = true;
        self.rebuilds += 1;
    }

    /// List the particle–body candidates (walls, then tools) and remap their history.
    fn list_bodies(&mut self, p: &Particles, walls: &[Wall], tools: &[Tool]) {
        let reach = self.skin + self.gap;
        self.bodies.clear();
        let nw = walls.len();
        for i in 0..p.len() {
            let c = p.pos[i];
            let r = p.radius[i] + reach;
            for (b, w) in walls.iter().enumerate() {
                if w.contact(&c, r).is_some() {
                    self.bodies.push((i as u32, b as u16));
                }
            }
            for (k, t) in tools.iter().enumerate() {
                let reach = t.bounding_radius() + r;
                if (c - t.pos_vec()).norm_squared() < reach * reach {
                    let slots = t.contact_slots(&c, r);
                    for s in 0..slots {
                        self.bodies.push((i as u32, ((nw + k) | (s << (16 - SLOT_BITS))) as u16));
                    }
                }
            }
        }
        self.keys.clear();
        self.keys.extend(self.bodies.iter().map(|&(i, b)| body_key(p.id[i as usize], b)));
        self.body_hist.remap(&self.keys, &mut self.scratch);
        self.ref_tool.clear();
        self.ref_tool.extend(tools.iter().map(|t| (t.pos_vec(), t.quat_unit())));
    }
}
