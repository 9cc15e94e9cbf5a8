//! Block-sparse LU of the integrator's saddle-point matrices [A Gᵀ; B 0]: one node per body
//! (6 velocity unknowns) and one per constraint group (the independent rows of a joint or a
//! coupler), a block wherever an element or a constraint couples two nodes.
//!
//! Symbolic stage (once per system): a minimum-degree elimination order on the node graph with
//! one rule for the zero diagonal of the constraint blocks, which generalizes Baraff's
//! linear-time Lagrange-multiplier method (SIGGRAPH 1996; a leaf body, then its joint): a group
//! node's pivot is the Schur complement −B_g Ã⁻¹ G_gᵀ over the eliminated part, nonsingular when
//! the eliminated bodies its rows reach still have enough free coordinates. So the eliminated
//! nodes are kept in components joined by constraint edges (body–group), each with a pool of
//! free coordinates, 6 per body minus the rows of its groups; a group may be eliminated when the
//! components of its eliminated bodies pool more coordinates than it has rows (two revolutes on
//! one body cannot both go after that body alone: 6 < 10; a group that would use up the last
//! free coordinates, as a loop closure can, waits for one more body, which keeps its pivot
//! away from the ill-conditioned limit). Force-element edges
//! (body–body) do not join components: a spring does not let a joint's rows move a body. The
//! fill of every elimination is recorded; for a tree-shaped mechanism there is none beyond its
//! joints, and closed loops add small cliques.
//!
//! Numeric stage: right-looking block Gaussian elimination in that order, each pivot block
//! inverted (Gauss–Jordan with partial pivoting; blocks have at most 6 rows):
//! x_p = P⁻¹ (b_p − Σ A_pc x_c), A_rc −= A_rp P⁻¹ A_pc, over a precomputed flat plan.
//! The order and the summation are fixed, so the same matrix gives the same bits. A pivot
//! that is singular or not finite makes the factorization fail; the caller then falls back to
//! the dense solver.

use std::collections::BTreeSet;

use nalgebra::DMatrix;

/// One constraint group: its rows' positions in the list of independent rows and its bodies.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct GroupSpec {
    pub start: usize,
    pub len: usize,
    pub bodies: Vec<usize>,
}

const NONE: u32 = u32::MAX;

/// The block structure and elimination order of a saddle-point matrix.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Layout {
    nb: usize,
    /// Node sizes: bodies (6), then groups.
    size: Vec<usize>,
    /// First unknown of each node in the global vector.
    start: Vec<usize>,
    /// Elimination order.
    order: Vec<usize>,
    /// For each node: its neighbours eliminated after it (in the filled graph), in order.
    later: Vec<Vec<usize>>,
    /// Offset of block (r, c) in the value array, NONE when structurally zero.
    block: Vec<u32>,
    nvalues: usize,
    dim: usize,
    plan: std::sync::Arc<Vec<Pivot>>,
}

impl Layout {
    /// The structure for `nb` bodies, the constraint `groups` (rows after the 6·nb velocity
    /// unknowns) and the body pairs coupled by force elements.
    pub fn new(nb: usize, groups: &[GroupSpec], body_pairs: &[(usize, usize)]) -> Self {
        let nv = 6 * nb;
        let n = nb + groups.len();
        let mut size = vec![6; nb];
        let mut start: Vec<usize> = (0..nb).map(|b| 6 * b).collect();
        for g in groups {
            size.push(g.len);
            start.push(nv + g.start);
        }
        let dim = nv + groups.iter().map(|g| g.len).sum::<usize>();
        let mut adj: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); n];
        let link = |a: usize, b: usize, adj: &mut Vec<BTreeSet<usize>>| {
            if a != b {
                adj[a].insert(b);
                adj[b].insert(a);
            }
        };
        for &(a, b) in body_pairs {
            link(a, b, &mut adj);
        }
        for (k, g) in groups.iter().enumerate() {
            for &b in &g.bodies {
                link(nb + k, b, &mut adj);
            }
            for &a in &g.bodies {
                for &b in &g.bodies {
                    link(a, b, &mut adj);
                }
            }
        }
        // Minimum-degree order under the coordinate-pool rule for groups.
        let mut done = vec![false; n];
        let mut comp: Vec<usize> = (0..n).collect();
        let mut pool = vec![0i64; n];
        fn root(comp: &mut [usize], mut v: usize) -> usize {
            while comp[v] != v {
                comp[v] = comp[comp[v]];
                v = comp[v];
            }
            v
        }
        let mut order = Vec::with_capacity(n);
        let mut later = vec![Vec::new(); n];
        for _ in 0..n {
            // Strictly (pool > rows) first; when nothing qualifies, any group whose pool covers
            // its rows or whose bodies are all eliminated (its pivot is then the full Schur
            // complement, nonsingular as the independent rows are).
            let mut best: Option<(usize, usize)> = None;
            for strict in [true, false] {
                for v in 0..n {
                    if done[v] {
                        continue;
                    }
                    if v >= nb {
                        let g = &groups[v - nb];
                        let mut roots: Vec<usize> =
                            g.bodies.iter().filter(|&&b| done[b]).map(|&b| root(&mut comp, b)).collect();
                        let all = roots.len() == g.bodies.len();
                        roots.sort_unstable();
                        roots.dedup();
                        let free: i64 = roots.iter().map(|&r| pool[r]).sum();
                        let rows = g.len as i64;
                        let ok = !roots.is_empty() && if strict { free > rows } else { free >= rows || all };
                        if !ok {
                            continue;
                        }
                    }
                    let deg = adj[v].len();
                    match best {
                        Some((d, _)) if d <= deg => {}
                        _ => best = Some((deg, v)),
                    }
                }
                if best.is_some() {
                    break;
                }
            }
            let (_, p) = best.expect("a body, or a group whose bodies are all eliminated, is always eligible");
            done[p] = true;
            order.push(p);
            // Join the constraint-connected eliminated neighbours into p's component.
            let linked: Vec<usize> = if p < nb {
                groups
                    .iter()
                    .enumerate()
                    .filter(|(k, g)| done[nb + k] && g.bodies.contains(&p))
                    .map(|(k, _)| nb + k)
                    .collect()
            } else {
                groups[p - nb].bodies.iter().copied().filter(|&b| done[b]).collect()
            };
            pool[p] = if p < nb { 6 } else { -(groups[p - nb].len as i64) };
            for q in linked {
                let (rp, rq) = (root(&mut comp, p), root(&mut comp, q));
                if rp != rq {
                    comp[rq] = rp;
                    pool[rp] += pool[rq];
                }
            }
            let nbrs: Vec<usize> = adj[p].iter().copied().collect();
            for &a in &nbrs {
                adj[a].remove(&p);
            }
            for &a in &nbrs {
                for &b in &nbrs {
                    if a != b {
                        adj[a].insert(b);
                    }
                }
            }
            later[p] = nbrs;
        }
        let mut pos = vec![0; n];
        for (k, &v) in order.iter().enumerate() {
            pos[v] = k;
        }
        for l in later.iter_mut() {
            l.sort_by_key(|&v| pos[v]);
        }
        // Blocks: the diagonal and, for every node, the pairs with its later neighbours (both ways).
        let mut block = vec![NONE; n * n];
        let mut nvalues = 0usize;
        let mut alloc = |r: usize, c: usize, block: &mut Vec<u32>| {
            if block[r * n + c] == NONE {
                block[r * n + c] = nvalues as u32;
                nvalues += size[r] * size[c];
            }
        };
        for v in 0..n {
            alloc(v, v, &mut block);
            for &w in &later[v] {
                alloc(v, w, &mut block);
                alloc(w, v, &mut block);
            }
        }
        let mut layout = Self { nb, size, start, order, later, block, nvalues, dim, plan: Default::default() };
        layout.plan = std::sync::Arc::new(layout.plan());
        layout
    }

    fn plan_cache(&self) -> std::sync::Arc<Vec<Pivot>> {
        self.plan.clone()
    }

    /// Length of the value array.
    pub fn nvalues(&self) -> usize {
        self.nvalues
    }

    /// Dimension of the matrix.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The node of group `g`.
    pub fn group_node(&self, g: usize) -> usize {
        self.nb + g
    }

    /// Offset and column count of block (r, c); `None` when it is structurally zero.
    pub fn block(&self, r: usize, c: usize) -> Option<(usize, usize)> {
        let n = self.size.len();
        let o = self.block[r * n + c];
        (o != NONE).then(|| (o as usize, self.size[c]))
    }

    /// The dense matrix of the values.
    pub fn to_dense(&self, values: &[f64]) -> DMatrix<f64> {
        let n = self.size.len();
        let mut m = DMatrix::zeros(self.dim, self.dim);
        for r in 0..n {
            for c in 0..n {
                if let Some((o, nc)) = self.block(r, c) {
                    for i in 0..self.size[r] {
                        for j in 0..nc {
                            m[(self.start[r] + i, self.start[c] + j)] = values[o + i * nc + j];
                        }
                    }
                }
            }
        }
        m
    }
}

/// Inverts the n×n row-major `a` (n ≤ 8) in place: LU with partial pivoting, then the n unit
/// right-hand sides; false when singular (a pivot below 1e-13 of the largest entry, or not finite).
fn invert_small(a: &mut [f64], n: usize) -> bool {
    let scale = a[..n * n].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut lu = [0.0f64; 64];
    lu[..n * n].copy_from_slice(&a[..n * n]);
    let mut piv = [0usize; 8];
    for k in 0..n {
        let mut p = k;
        for r in k + 1..n {
            if lu[r * n + k].abs() > lu[p * n + k].abs() {
                p = r;
            }
        }
        let pv = lu[p * n + k];
        if !pv.is_finite() || pv.abs() <= 1e-13 * scale {
            return false;
        }
        piv[k] = p;
        if p != k {
            for c in 0..n {
                lu.swap(p * n + c, k * n + c);
            }
        }
        for r in k + 1..n {
            let f = lu[r * n + k] / pv;
            lu[r * n + k] = f;
            for c in k + 1..n {
                lu[r * n + c] -= f * lu[k * n + c];
            }
        }
    }
    // Solve LU X = P I column block at once (X row-major n×n in `a`).
    a[..n * n].fill(0.0);
    for k in 0..n {
        a[k * n + k] = 1.0;
    }
    for k in 0..n {
        let p = piv[k];
        if p != k {
            for c in 0..n {
                a.swap(p * n + c, k * n + c);
            }
        }
    }
    for r in 0..n {
        for k in 0..r {
            let f = lu[r * n + k];
            if f != 0.0 {
                for c in 0..n {
                    a[r * n + c] -= f * a[k * n + c];
                }
            }
        }
    }
    for r in (0..n).rev() {
        for k in r + 1..n {
            let f = lu[r * n + k];
            if f != 0.0 {
                for c in 0..n {
                    a[r * n + c] -= f * a[k * n + c];
                }
            }
        }
        let d = 1.0 / lu[r * n + r];
        for c in 0..n {
            a[r * n + c] *= d;
        }
    }
    true
}

/// One step of the elimination plan: a pivot node with its later neighbours.
#[derive(Clone, Debug, PartialEq)]
struct Pivot {
    size: usize,
    start: usize,
    diag: usize,
    /// Per later neighbour c: (size, start, offset of (p, c), offset of (c, p)).
    later: Vec<(usize, usize, usize, usize)>,
    /// Offsets of (r, c) for every pair of later neighbours, row-major over `later`.
    pairs: Vec<usize>,
}

impl Layout {
    fn plan(&self) -> Vec<Pivot> {
        self.order
            .iter()
            .map(|&p| {
                let later: Vec<(usize, usize, usize, usize)> = self.later[p]
                    .iter()
                    .map(|&c| {
                        (
                            self.size[c],
                            self.start[c],
                            self.block(p, c).expect("allocated").0,
                            self.block(c, p).expect("allocated").0,
                        )
                    })
                    .collect();
                let mut pairs = Vec::new();
                for &r in &self.later[p] {
                    for &c in &self.later[p] {
                        pairs.push(self.block(r, c).expect("filled").0);
                    }
                }
                Pivot {
                    size: self.size[p],
                    start: self.start[p],
                    diag: self.block(p, p).expect("diagonal").0,
                    later,
                    pairs,
                }
            })
            .collect()
    }
}

/// The block LU factors of a matrix with a [`Layout`]: the inverses of the pivot blocks P⁻¹,
/// the blocks A_rp below them and W_pc = P⁻¹ A_pc beside them.
#[derive(Clone, Debug)]
pub(crate) struct BlockLu {
    values: Vec<f64>,
    plan: std::sync::Arc<Vec<Pivot>>,
}

/// y (m) −= a (m×n, row-major) · x (n), with fixed-size kernels for the common 6- and 5-wide blocks.
#[inline]
fn mat_vec_sub(y: &mut [f64], a: &[f64], x: &[f64], m: usize, n: usize) {
    #[inline(always)]
    fn fixed<const M: usize, const N: usize>(y: &mut [f64], a: &[f64], x: &[f64]) {
        let a = &a[..M * N];
        let x: &[f64; N] = x.try_into().expect("vector size");
        for i in 0..M {
            let mut s = 0.0;
            for j in 0..N {
                s += a[i * N + j] * x[j];
            }
            y[i] -= s;
        }
    }
    match (m, n) {
        (6, 6) => fixed::<6, 6>(y, a, x),
        (6, 5) => fixed::<6, 5>(y, a, x),
        (5, 6) => fixed::<5, 6>(y, a, x),
        (5, 5) => fixed::<5, 5>(y, a, x),
        _ => {
            for i in 0..m {
                let mut s = 0.0;
                for j in 0..n {
                    s += a[i * n + j] * x[j];
                }
                y[i] -= s;
            }
        }
    }
}

/// dst (m×n) −= a (m×k) · b (k×n), row-major.
#[inline]
fn sub_mul(dst: &mut [f64], a: &[f64], b: &[f64], m: usize, k: usize, n: usize) {
    for i in 0..m {
        let d = &mut dst[i * n..i * n + n];
        for l in 0..k {
            let f = a[i * k + l];
            if f != 0.0 {
                let br = &b[l * n..l * n + n];
                for j in 0..n {
                    d[j] -= f * br[j];
                }
            }
        }
    }
}

impl BlockLu {
    /// Factors `values` (in the layout's block storage); `None` when a pivot block is singular.
    pub fn new(layout: &Layout, values: &[f64]) -> Option<Self> {
        let plan = layout.plan_cache();
        let mut v = values.to_vec();
        let mut arp = [0.0f64; 64];
        let mut wpc = [0.0f64; 64];
        let mut pinv = [0.0f64; 64];
        for pv in plan.iter() {
            let sp = pv.size;
            if sp > 8 {
                return None;
            }
            let dp = &mut v[pv.diag..pv.diag + sp * sp];
            if !invert_small(dp, sp) {
                return None;
            }
            pinv[..sp * sp].copy_from_slice(dp);
            // W_pc = P⁻¹ A_pc, stored in place of A_pc.
            for &(sc, _, opc, _) in &pv.later {
                wpc[..sp * sc].copy_from_slice(&v[opc..opc + sp * sc]);
                let dst = &mut v[opc..opc + sp * sc];
                dst.fill(0.0);
                sub_mul(dst, &pinv[..sp * sp], &wpc[..sp * sc], sp, sp, sc);
                for x in dst.iter_mut() {
                    *x = -*x;
                }
            }
            // A_rc −= A_rp W_pc.
            let nl = pv.later.len();
            for (ri, &(sr, _, _, orp)) in pv.later.iter().enumerate() {
                arp[..sr * sp].copy_from_slice(&v[orp..orp + sr * sp]);
                for (ci, &(sc, _, opc, _)) in pv.later.iter().enumerate() {
                    wpc[..sp * sc].copy_from_slice(&v[opc..opc + sp * sc]);
                    let orc = pv.pairs[ri * nl + ci];
                    sub_mul(&mut v[orc..orc + sr * sc], &arp[..sr * sp], &wpc[..sp * sc], sr, sp, sc);
                }
            }
        }
        if v.iter().any(|x| !x.is_finite()) {
            return None;
        }
        Some(Self { values: v, plan })
    }

    /// Solves in place: `x` holds the right-hand side on entry, the solution on return.
    pub fn solve(&self, _layout: &Layout, x: &mut [f64]) {
        let v = &self.values;
        let mut z = [0.0f64; 8];
        for pv in self.plan.iter() {
            let (sp, s0) = (pv.size, pv.start);
            let mut xp = [0.0f64; 8];
            xp[..sp].copy_from_slice(&x[s0..s0 + sp]);
            z[..sp].fill(0.0);
            mat_vec_sub(&mut z[..sp], &v[pv.diag..pv.diag + sp * sp], &xp[..sp], sp, sp);
            for zi in z[..sp].iter_mut() {
                *zi = -*zi;
            }
            x[s0..s0 + sp].copy_from_slice(&z[..sp]);
            for &(sr, r0, _, orp) in &pv.later {
                mat_vec_sub(&mut x[r0..r0 + sr], &v[orp..orp + sr * sp], &z[..sp], sr, sp);
            }
        }
        for pv in self.plan.iter().rev() {
            let (sp, s0) = (pv.size, pv.start);
            let mut acc = [0.0f64; 8];
            for &(sc, c0, opc, _) in &pv.later {
                mat_vec_sub(&mut acc[..sp], &v[opc..opc + sp * sc], &x[c0..c0 + sc], sp, sc);
            }
            for i in 0..sp {
                x[s0 + i] += acc[i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain ground–b0–b1–b2 with a loop group closing b2 to b0: the block solve equals the
    /// dense one.
    #[test]
    fn block_solve_matches_dense() {
        let groups = vec![
            GroupSpec { start: 0, len: 5, bodies: vec![0] },
            GroupSpec { start: 5, len: 5, bodies: vec![0, 1] },
            GroupSpec { start: 10, len: 5, bodies: vec![1, 2] },
            GroupSpec { start: 15, len: 2, bodies: vec![2, 0] },
        ];
        let layout = Layout::new(3, &groups, &[(0, 2)]);
        let mut values = vec![0.0; layout.nvalues()];
        let mut seed = 1u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let n = 3 + groups.len();
        for r in 0..n {
            for c in 0..n {
                let structural = match (r < 3, c < 3) {
                    (true, true) => true,
                    (false, true) => groups[r - 3].bodies.contains(&c),
                    (true, false) => groups[c - 3].bodies.contains(&r),
                    (false, false) => false,
                };
                if let (true, Some((o, nc))) = (structural, layout.block(r, c)) {
                    let nr = if r < 3 { 6 } else { groups[r - 3].len };
                    for i in 0..nr {
                        for j in 0..nc {
                            values[o + i * nc + j] = rnd() + if r == c && i == j && r < 3 { 4.0 } else { 0.0 };
                        }
                    }
                }
            }
        }
        let dense = layout.to_dense(&values);
        let b: Vec<f64> = (0..layout.dim()).map(|_| rnd()).collect();
        let lu = BlockLu::new(&layout, &values).expect("factors");
        let mut x = b.clone();
        lu.solve(&layout, &mut x);
        let r = &dense * nalgebra::DVector::from_vec(x) - nalgebra::DVector::from_vec(b);
        assert!(r.amax() < 1e-11, "residual {}", r.amax());
    }
}
