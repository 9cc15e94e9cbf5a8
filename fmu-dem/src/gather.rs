//! Parallel, deterministic evaluation and summation of the pair contact loads onto particles.
//! The pair list (ascending by (i, j), i < j) is indexed per particle once per neighbour build.
//!
//! Contact pass ([`PairGather::evaluate`]): particles are split into fixed blocks (a binary
//! split of the index range down to [`BLOCK`] particles, the same for any thread count), run in
//! parallel; for particle k the pass evaluates its own pairs (k, j), j ascending, adds the force
//! F and the torque on k straight into force[k], torque[k] in that order, and writes the load on
//! the partner (−F, torque on j) into the pair's own [`PartnerLoad`] slot. A pair that does not
//! touch writes −0.0 in every component: x + (−0.0) = x exactly for every x (IEEE 754), so adding
//! it changes no bit.
//!
//! The lane pass ([`PairGather::evaluate_lanes`]) first lists a block's touching pairs by the
//! kernel's own contact test (the others get the empty load and a reset history), then evaluates
//! the listed pairs [`LANES`] at a time and sums them in list order, which is the pair order:
//! the same sums in the same order.
//!
//! Sum pass ([`PairGather::add_partners`]): particle k adds the partner loads of its pairs
//! (i, k), i ascending, in parallel over particles.
//!
//! Each particle's sum thus runs in one fixed order (own pairs by partner, then the pairs where
//! it is the partner, by the other index), independent of the thread count and of when the
//! neighbour list was rebuilt (candidates that do not touch add exactly nothing). There is no
//! per-pair record of the own-particle side and no gather pass over it: the own side is summed
//! while the contacts are evaluated.

use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use crate::lanes::{LANES, M, V};
use crate::Vec3;

/// Set to run the lane pass without AVX2, as on a CPU that lacks it ([`crate::set_vector_instructions`]).
pub(crate) static BASELINE_ONLY: AtomicBool = AtomicBool::new(false);

/// Particles per parallel task of the sum pass.
const CHUNK: usize = 1024;
/// Pairs the lane pass sorts at a time (touching ones into lanes).
const CHUNK_PAIRS: usize = 64;
/// Largest block of particles the contact pass evaluates in one task.
const BLOCK: usize = 512;

/// Loads of one touching pair (i, j) as the contact kernels return them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PairLoad {
    /// Force on particle i [N] (j gets −force).
    pub force: Vec3,
    /// Torque on i about its centre [N·m].
    pub torque_i: Vec3,
    /// Torque on j about its centre [N·m].
    pub torque_j: Vec3,
}

/// Loads of [`LANES`] consecutive pairs as a lane kernel returns them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LoadLanes {
    /// Whether each lane's pair touches (false for inactive lanes).
    pub touching: M,
    /// Force on i [N] (j gets −force).
    pub force: V,
    /// Torque on i about its centre [N·m].
    pub torque_i: V,
    /// Torque on j about its centre [N·m].
    pub torque_j: V,
}

/// A pair kernel that evaluates [`LANES`] consecutive pairs at once (`lanes.rs`).
pub(crate) trait LaneKernel<S>: Sync {
    /// Evaluate the pairs `pairs[..n]` of the list (`n` ≤ [`LANES`]; lane k is pair
    /// `pairs[k]`; lanes from `n` on are padding: they repeat a pair and write nothing) where
    /// `active`; `block` holds the block's state as in [`PairGather::evaluate`].
    fn eval(&self, block: &mut Block<S>, pairs: &[usize; LANES], n: usize, active: M) -> LoadLanes;
    /// The kernel's own contact test for pair `p`, cheap, without writing anything: pairs for
    /// which it is false are not evaluated.
    fn touches(&self, p: usize) -> bool;
    /// Keep pair `p`'s state if `keep`, else reset it (a pair found apart by [`touches`]
    /// (Self::touches)); written without a branch on `keep`.
    fn keep_or_reset(&self, block: &mut Block<S>, p: usize, keep: bool);
}

/// Load on the partner j of a pair (i, j), kept until the sum pass.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PartnerLoad {
    /// Force on j [N] (−F of the pair).
    pub force: Vec3,
    /// Torque on j about its centre [N·m].
    pub torque: Vec3,
}

impl PartnerLoad {
    /// The load of a pair that does not touch: −0.0 everywhere, the exact additive identity.
    pub(crate) const NONE: Self = Self { force: Vec3::new(-0.0, -0.0, -0.0), torque: Vec3::new(-0.0, -0.0, -0.0) };
}

impl Default for PartnerLoad {
    fn default() -> Self {
        Self::NONE
    }
}

/// Per-pair mutable state a contact kernel carries (history arrays aligned with the pair list),
/// split along with the pair list for the parallel blocks.
pub(crate) trait PairState: Send + Sized {
    /// The first `mid` entries and the rest.
    fn split_at(self, mid: usize) -> (Self, Self);
}

impl<T: Send> PairState for &mut [T] {
    fn split_at(self, mid: usize) -> (Self, Self) {
        self.split_at_mut(mid)
    }
}

impl<A: PairState, B: PairState> PairState for (A, B) {
    fn split_at(self, mid: usize) -> (Self, Self) {
        let (a0, a1) = self.0.split_at(mid);
        let (b0, b1) = self.1.split_at(mid);
        ((a0, b0), (a1, b1))
    }
}

/// Per-particle index of a pair list.
#[derive(Clone, Debug, Default)]
pub(crate) struct PairGather {
    /// (neighbour build count, pair count, particle count) the index was made for.
    built_for: Option<(u64, usize, usize)>,
    /// Pairs (k, j) of particle k: `first[k]..first[k + 1]` in the pair list.
    first: Vec<u32>,
    /// Pairs (i, k) of particle k: `second_idx[second[k]..second[k + 1]]`, ascending.
    second: Vec<u32>,
    second_idx: Vec<u32>,
}

impl PairGather {
    /// Index `pairs` for `n` particles unless already done for this build (`build` is the
    /// neighbour list's rebuild counter).
    pub(crate) fn update(&mut self, pairs: &[[u32; 2]], n: usize, build: u64) {
        let key = (build, pairs.len(), n);
        if self.built_for == Some(key) {
            return;
        }
        self.first.clear();
        self.first.resize(n + 1, 0);
        self.second.clear();
        self.second.resize(n + 1, 0);
        for &[i, j] in pairs {
            self.first[i as usize + 1] += 1;
            self.second[j as usize + 1] += 1;
        }
        for k in 0..n {
            self.first[k + 1] += self.first[k];
            self.second[k + 1] += self.second[k];
        }
        self.second_idx.clear();
        self.second_idx.resize(pairs.len(), 0);
        let mut fill: Vec<u32> = self.second[..n].to_vec();
        for (p, &[_, j]) in pairs.iter().enumerate() {
            let slot = &mut fill[j as usize];
            self.second_idx[*slot as usize] = p as u32;
            *slot += 1;
        }
        self.built_for = Some(key);
    }

    /// Contact pass: `eval(state, p, i, j)` evaluates pair `p` = (i, j) of `pairs` (`state`
    /// holds the entries of this block's pairs, indexed by `p` − `offset`, the block's first
    /// pair; see [`Block`]) and returns its loads, or `None` if it does not touch. Pairs with
    /// `skip[p]` (bonded pairs; `skip` empty: none) are not evaluated and count as not touching.
    /// Overwrites `force[k]`, `torque[k]` with the sums of particle k's own pairs and fills
    /// `partner` (one entry per pair). Returns the number of touching pairs.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate<S, F>(
        &self,
        pairs: &[[u32; 2]],
        skip: &[bool],
        state: S,
        partner: &mut [PartnerLoad],
        force: &mut [Vec3],
        torque: &mut [Vec3],
        eval: &F,
    ) -> usize
    where
        S: PairState,
        F: Fn(&mut Block<S>, usize, usize, usize) -> Option<PairLoad> + Sync,
    {
        let leaf = |t: &Task<'_>, lo, hi, b, out: BlockOut<'_>| t.leaf_scalar(lo, hi, b, out, eval);
        self.pass(Task { gather: self, pairs, skip }, state, BlockOut { partner, force, torque }, &leaf)
    }

    /// Contact pass as [`evaluate`](Self::evaluate), with a kernel that evaluates [`LANES`]
    /// pairs at once. Each particle's own pairs are summed in the same order, so the result has
    /// the bits of [`evaluate`](Self::evaluate) with the kernel's scalar twin. The pass runs
    /// with AVX2 where the CPU has it (checked at run time), else on the baseline target; the
    /// lanes give the same bits either way.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate_lanes<S, K>(
        &self,
        pairs: &[[u32; 2]],
        skip: &[bool],
        state: S,
        partner: &mut [PartnerLoad],
        force: &mut [Vec3],
        torque: &mut [Vec3],
        kernel: &K,
    ) -> usize
    where
        S: PairState,
        K: LaneKernel<S>,
    {
        let avx2 = avx2_in_use();
        let leaf = |t: &Task<'_>, lo, hi, b, out: BlockOut<'_>| {
            #[cfg(target_arch = "x86_64")]
            if avx2 {
                // SAFETY: `has_avx2` found the feature on this CPU.
                return unsafe { t.leaf_lanes_avx2(lo, hi, b, out, kernel) };
            }
            t.leaf_lanes(lo, hi, b, out, kernel)
        };
        self.pass(Task { gather: self, pairs, skip }, state, BlockOut { partner, force, torque }, &leaf)
    }

    /// Both contact passes: the blocks of `task`, each evaluated by `leaf`.
    fn pass<S, L>(&self, task: Task<'_>, state: S, out: BlockOut<'_>, leaf: &L) -> usize
    where
        S: PairState,
        L: Fn(&Task<'_>, usize, usize, Block<S>, BlockOut<'_>) -> usize + Sync,
    {
        let n = out.force.len();
        let pairs = task.pairs.len();
        debug_assert_eq!(self.built_for.map(|b| (b.1, b.2)), Some((pairs, n)), "index not updated");
        debug_assert!(out.partner.len() == pairs && out.torque.len() == n);
        task.run(0, n, Block { state, offset: 0 }, out, leaf)
    }

    /// Sum pass: add to `force[k]`, `torque[k]` the partner loads of the pairs (i, k), i
    /// ascending.
    pub(crate) fn add_partners(&self, partner: &[PartnerLoad], force: &mut [Vec3], torque: &mut [Vec3]) {
        force.par_chunks_mut(CHUNK).zip(torque.par_chunks_mut(CHUNK)).enumerate().for_each(|(c, (fs, ts))| {
            for (off, (f, t)) in fs.iter_mut().zip(ts.iter_mut()).enumerate() {
                let k = c * CHUNK + off;
                let (s0, s1) = (self.second[k] as usize, self.second[k + 1] as usize);
                let (mut fk, mut tk) = (*f, *t);
                for &p in &self.second_idx[s0..s1] {
                    let o = &partner[p as usize];
                    fk += o.force;
                    tk += o.torque;
                }
                *f = fk;
                *t = tk;
            }
        });
    }
}

/// The per-pair state of one block of the contact pass: entry `p − offset` belongs to pair `p`.
pub(crate) struct Block<S> {
    /// The block's slice(s) of the per-pair state.
    pub state: S,
    /// Index of the block's first pair in the pair list.
    pub offset: usize,
}

/// What one block of the contact pass writes: its particles' own-pair sums (`force`, `torque`)
/// and its pairs' partner loads.
struct BlockOut<'a> {
    partner: &'a mut [PartnerLoad],
    force: &'a mut [Vec3],
    torque: &'a mut [Vec3],
}

impl BlockOut<'_> {
    /// The first `pairs` pairs and `particles` particles, and the rest.
    fn split(self, pairs: usize, particles: usize) -> (Self, Self) {
        let (p0, p1) = self.partner.split_at_mut(pairs);
        let (f0, f1) = self.force.split_at_mut(particles);
        let (t0, t1) = self.torque.split_at_mut(particles);
        (BlockOut { partner: p0, force: f0, torque: t0 }, BlockOut { partner: p1, force: f1, torque: t1 })
    }
}

/// What every block of one contact pass shares.
struct Task<'a> {
    gather: &'a PairGather,
    pairs: &'a [[u32; 2]],
    skip: &'a [bool],
}

impl Task<'_> {
    /// Particles `lo..hi` (`out` holds their sums and their pairs' partner loads, `block` their
    /// pairs' state), halved until at most [`BLOCK`] and run in parallel.
    fn run<S, L>(&self, lo: usize, hi: usize, block: Block<S>, out: BlockOut<'_>, leaf: &L) -> usize
    where
        S: PairState,
        L: Fn(&Self, usize, usize, Block<S>, BlockOut<'_>) -> usize + Sync,
    {
        let first = &self.gather.first;
        if hi - lo > BLOCK {
            let mid = lo + (hi - lo) / 2;
            let cut = (first[mid] - first[lo]) as usize;
            let (s0, s1) = block.state.split_at(cut);
            let (o0, o1) = out.split(cut, mid - lo);
            let b0 = Block { state: s0, offset: block.offset };
            let b1 = Block { state: s1, offset: block.offset + cut };
            let (a, b) = rayon::join(|| self.run(lo, mid, b0, o0, leaf), || self.run(mid, hi, b1, o1, leaf));
            return a + b;
        }
        leaf(self, lo, hi, block, out)
    }

    /// One block, pair by pair.
    fn leaf_scalar<S, F>(&self, lo: usize, hi: usize, block: Block<S>, out: BlockOut<'_>, eval: &F) -> usize
    where
        F: Fn(&mut Block<S>, usize, usize, usize) -> Option<PairLoad>,
    {
        let BlockOut { partner, force, torque } = out;
        let first = &self.gather.first;
        let mut block = block;
        let offset = block.offset;
        let mut touching = 0;
        for k in lo..hi {
            let (mut fk, mut tk) = (Vec3::zeros(), Vec3::zeros());
            for p in first[k] as usize..first[k + 1] as usize {
                let load = if self.skip.get(p).copied().unwrap_or(false) {
                    None
                } else {
                    eval(&mut block, p, k, self.pairs[p][1] as usize)
                };
                partner[p - offset] = match load {
                    Some(l) => {
                        touching += 1;
                        fk += l.force;
                        tk += l.torque_i;
                        PartnerLoad { force: -l.force, torque: l.torque_j }
                    }
                    None => PartnerLoad::NONE,
                };
            }
            force[k - lo] = fk;
            torque[k - lo] = tk;
        }
        touching
    }

    /// One block, [`LANES`] pairs at a time (the pairs run on across particles); the loads are
    /// then summed pair by pair as in [`leaf_scalar`](Self::leaf_scalar).
    #[inline(always)]
    fn leaf_lanes<S, K: LaneKernel<S>>(
        &self,
        lo: usize,
        hi: usize,
        block: Block<S>,
        out: BlockOut<'_>,
        kernel: &K,
    ) -> usize {
        let BlockOut { partner, force, torque } = out;
        let first = &self.gather.first;
        let (start, end) = (first[lo] as usize, first[hi] as usize);
        let mut block = block;
        let offset = block.offset;
        let mut touching = 0;
        let mut k = lo;
        let (mut fk, mut tk) = (Vec3::zeros(), Vec3::zeros());
        // Per chunk of pairs: the touching ones are listed (in pair order, without branches),
        // the others get the empty partner load and a reset state; the listed ones are then
        // evaluated LANES at a time and summed in that order, which is the pair order.
        let mut sel = [0usize; CHUNK_PAIRS];
        let mut c0 = start;
        while c0 < end {
            let c1 = (c0 + CHUNK_PAIRS).min(end);
            let mut m = 0;
            for p in c0..c1 {
                let skipped = self.skip.get(p).copied().unwrap_or(false);
                let touch = !skipped && kernel.touches(p);
                kernel.keep_or_reset(&mut block, p, touch || skipped);
                partner[p - offset] = PartnerLoad::NONE;
                sel[m] = p;
                m += usize::from(touch);
            }
            for l0 in (0..m).step_by(LANES) {
                let n = (m - l0).min(LANES);
                let q: [usize; LANES] = std::array::from_fn(|l| sel[l0 + if l < n { l } else { 0 }]);
                let mut active = M::default();
                for l in 0..n {
                    active.set(l, true);
                }
                let out = kernel.eval(&mut block, &q, n, active);
                for (l, &p) in q.iter().enumerate().take(n) {
                    let i = self.pairs[p][0] as usize;
                    while k < i {
                        force[k - lo] = fk;
                        torque[k - lo] = tk;
                        (fk, tk) = (Vec3::zeros(), Vec3::zeros());
                        k += 1;
                    }
                    if out.touching.get(l) {
                        touching += 1;
                        let f = out.force.get(l);
                        fk += f;
                        tk += out.torque_i.get(l);
                        partner[p - offset] = PartnerLoad { force: -f, torque: out.torque_j.get(l) };
                    }
                }
            }
            c0 = c1;
        }
        while k < hi {
            force[k - lo] = fk;
            torque[k - lo] = tk;
            (fk, tk) = (Vec3::zeros(), Vec3::zeros());
            k += 1;
        }
        touching
    }

    /// [`leaf_lanes`](Self::leaf_lanes) compiled with AVX2 (4 f64 per vector instruction).
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn leaf_lanes_avx2<S, K: LaneKernel<S>>(
        &self,
        lo: usize,
        hi: usize,
        block: Block<S>,
        out: BlockOut<'_>,
        kernel: &K,
    ) -> usize {
        self.leaf_lanes(lo, hi, block, out, kernel)
    }
}

/// Whether the lane pass runs with AVX2: not switched off and the CPU has it.
pub(crate) fn avx2_in_use() -> bool {
    !BASELINE_ONLY.load(Ordering::Relaxed) && has_avx2()
}

/// Whether the CPU has AVX2 (cached by the standard library after the first query).
fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 300 particles, pairs of a pseudo-random pattern, some not touching; pair p's loads.
    fn case() -> (usize, Vec<[u32; 2]>, impl Fn(usize) -> Option<PairLoad> + Sync) {
        let n = 300;
        let mut pairs = Vec::new();
        let mut s = 12345u64;
        for i in 0..n as u32 {
            for j in i + 1..(i + 12).min(n as u32) {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                if s >> 61 != 0 {
                    pairs.push([i, j]);
                }
            }
        }
        let load = |p: usize| {
            let x = p as f64;
            (p % 7 != 3).then(|| PairLoad {
                force: Vec3::new(x.sin(), (0.3 * x).cos(), 1e-3 * x),
                torque_i: Vec3::new(1e-4 * x, x.cos(), -x.sin()),
                torque_j: Vec3::new((2.0 * x).sin(), 0.1, 1.0 / (1.0 + x)),
            })
        };
        (n, pairs, load)
    }

    fn bits(v: &[Vec3]) -> Vec<u64> {
        v.iter().flat_map(|x| x.iter().map(|c| c.to_bits()).collect::<Vec<_>>()).collect()
    }

    /// Both passes on `threads` threads; the spring state records which pair saw which index.
    fn run(
        threads: usize,
        n: usize,
        pairs: &[[u32; 2]],
        skip: &[bool],
        load: &(impl Fn(usize) -> Option<PairLoad> + Sync),
    ) -> (Vec<Vec3>, Vec<Vec3>, usize, Vec<f64>) {
        let mut g = PairGather::default();
        g.update(pairs, n, 1);
        let (mut f, mut t) = (vec![Vec3::repeat(9.0); n], vec![Vec3::repeat(9.0); n]);
        let mut partner = vec![PartnerLoad::default(); pairs.len()];
        let mut seen = vec![-1.0; pairs.len()];
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let touching = pool.install(|| {
            let eval = |b: &mut Block<&mut [f64]>, p: usize, i: usize, j: usize| {
                assert_eq!(pairs[p], [i as u32, j as u32]);
                b.state[p - b.offset] = p as f64;
                load(p)
            };
            let c = g.evaluate(pairs, skip, &mut seen[..], &mut partner, &mut f, &mut t, &eval);
            g.add_partners(&partner, &mut f, &mut t);
            c
        });
        (f, t, touching, seen)
    }

    #[test]
    fn sums_equal_the_sequential_definition_bit_for_bit_on_any_thread_count() {
        let (n, pairs, load) = case();
        // The definition, sequentially: own pairs (k, j) by j, then pairs (i, k) by i.
        let (mut f0, mut t0) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
        for k in 0..n {
            for (p, &[i, _]) in pairs.iter().enumerate() {
                if i as usize == k {
                    if let Some(l) = load(p) {
                        f0[k] += l.force;
                        t0[k] += l.torque_i;
                    }
                }
            }
            for (p, &[_, j]) in pairs.iter().enumerate() {
                if j as usize == k {
                    if let Some(l) = load(p) {
                        f0[k] -= l.force;
                        t0[k] += l.torque_j;
                    }
                }
            }
        }
        let touching = (0..pairs.len()).filter(|&p| load(p).is_some()).count();
        for threads in [1, 2, 3] {
            let (f1, t1, c, seen) = run(threads, n, &pairs, &[], &load);
            assert_eq!(bits(&f0), bits(&f1), "{threads} threads");
            assert_eq!(bits(&t0), bits(&t1), "{threads} threads");
            assert_eq!(c, touching);
            // Every pair evaluated once, with its own state entry.
            assert!(seen.iter().enumerate().all(|(p, &s)| s == p as f64));
        }
    }

    #[test]
    fn skipped_pairs_are_not_evaluated_and_add_nothing() {
        let (n, pairs, load) = case();
        let skip: Vec<bool> = (0..pairs.len()).map(|p| p % 5 == 1).collect();
        let masked = |p: usize| if skip[p] { None } else { load(p) };
        let (f0, t0, c0, _) = run(1, n, &pairs, &[], &masked);
        let (f1, t1, c1, seen) = run(2, n, &pairs, &skip, &load);
        assert_eq!(bits(&f0), bits(&f1));
        assert_eq!(bits(&t0), bits(&t1));
        assert_eq!(c0, c1);
        assert!(seen.iter().enumerate().all(|(p, &s)| (s == p as f64) != skip[p]));
    }

    #[test]
    fn negative_zero_is_the_additive_identity() {
        for x in [0.0, -0.0, 1.5, -2.0e-300, f64::MIN_POSITIVE, f64::INFINITY] {
            assert_eq!((x + -0.0f64).to_bits(), x.to_bits());
        }
    }
}
