//! Neighbour search on a uniform cell grid: cell edge ≥ 2 r_max + skin, particles sorted by cell
//! with a counting sort (stable, so each cell lists ascending indices), candidate pairs i < j from
//! the 27 surrounding cells, emitted in ascending (i, j) order. The search over i runs in parallel
//! in fixed chunks whose outputs are concatenated in order, so the list is the same for any
//! thread count. [`cell_order`] gives the same binning as a storage order for particles.

use rayon::prelude::*;

use crate::Vec3;

/// Uniform cell grid over the particles' bounding box, with reusable buffers.
#[derive(Clone, Debug, Default)]
pub struct CellGrid {
    origin: Vec3,
    inv_cell: f64,
    dims: [usize; 3],
    cell_start: Vec<u32>,
    sorted: Vec<u32>,
    cell_of: Vec<u32>,
    cursor: Vec<u32>,
    chunks: Vec<Vec<[u32; 2]>>,
}

/// Particles per parallel chunk of the pair search.
const CHUNK: usize = 256;

impl CellGrid {
    /// Empty grid.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Grid dimensions (cells along x, y, z).
    #[must_use]
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// Bin `pos` [m] into cells of edge at least `min_cell` [m] (larger if the box is sparse, to
    /// keep the cell count within 8 per particle).
    pub fn build(&mut self, pos: &[Vec3], min_cell: f64) {
        let n = pos.len();
        let mut lo = Vec3::repeat(f64::INFINITY);
        let mut hi = Vec3::repeat(f64::NEG_INFINITY);
        for p in pos {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        if n == 0 {
            lo = Vec3::zeros();
            hi = Vec3::zeros();
        }
        let ext = hi - lo;
        let max_cells = (8 * n).max(64);
        let mut cell = min_cell.max(1e-12);
        let dims = loop {
            let d = [(ext.x / cell) as usize + 1, (ext.y / cell) as usize + 1, (ext.z / cell) as usize + 1];
            if d[0].saturating_mul(d[1]).saturating_mul(d[2]) <= max_cells {
                break d;
            }
            cell *= 1.25;
        };
        self.origin = lo;
        self.inv_cell = 1.0 / cell;
        self.dims = dims;
        let ncell = dims[0] * dims[1] * dims[2];
        self.cell_start.clear();
        self.cell_start.resize(ncell + 1, 0);
        self.cell_of.clear();
        for p in pos {
            let c = self.cell_index(p);
            self.cell_of.push(c as u32);
            self.cell_start[c + 1] += 1;
        }
        for c in 0..ncell {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.cell_start[..ncell]);
        self.sorted.clear();
        self.sorted.resize(n, 0);
        for (i, &c) in self.cell_of.iter().enumerate() {
            let k = &mut self.cursor[c as usize];
            self.sorted[*k as usize] = i as u32;
            *k += 1;
        }
    }

    #[inline]
    fn coords(&self, p: &Vec3) -> [usize; 3] {
        let r = (p - self.origin) * self.inv_cell;
        [
            (r.x as usize).min(self.dims[0] - 1),
            (r.y as usize).min(self.dims[1] - 1),
            (r.z as usize).min(self.dims[2] - 1),
        ]
    }

    #[inline]
    fn cell_index(&self, p: &Vec3) -> usize {
        let c = self.coords(p);
        (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]
    }

    /// Indices of the particles binned in cell (x, y, z).
    fn cell(&self, x: usize, y: usize, z: usize) -> &[u32] {
        let c = (z * self.dims[1] + y) * self.dims[0] + x;
        &self.sorted[self.cell_start[c] as usize..self.cell_start[c + 1] as usize]
    }

    /// All pairs i < j with |xi − xj| < ri + rj + `skin`, in ascending (i, j) order, into `out`
    /// (cleared first). Requires a [`build`](Self::build) with cell ≥ 2 r_max + skin on the same
    /// positions.
    pub fn candidate_pairs(&mut self, pos: &[Vec3], radius: &[f64], skin: f64, out: &mut Vec<[u32; 2]>) {
        let n = pos.len();
        let nchunks = n.div_ceil(CHUNK).max(1);
        let mut chunks = std::mem::take(&mut self.chunks);
        chunks.resize_with(nchunks, Vec::new);
        let grid = &*self;
        chunks.par_iter_mut().enumerate().for_each(|(k, buf)| {
            buf.clear();
            let lo = k * CHUNK;
            let hi = (lo + CHUNK).min(n);
            for i in lo..hi {
                let pi = pos[i];
                let ri = radius[i];
                let [cx, cy, cz] = grid.coords(&pi);
                let start = buf.len();
                for z in cz.saturating_sub(1)..=(cz + 1).min(grid.dims[2] - 1) {
                    for y in cy.saturating_sub(1)..=(cy + 1).min(grid.dims[1] - 1) {
                        for x in cx.saturating_sub(1)..=(cx + 1).min(grid.dims[0] - 1) {
                            for &j in grid.cell(x, y, z) {
                                let ju = j as usize;
                                if ju <= i {
                                    continue;
                                }
                                let reach = ri + radius[ju] + skin;
                                if (pos[ju] - pi).norm_squared() < reach * reach {
                                    buf.push([i as u32, j]);
                                }
                            }
                        }
                    }
                }
                buf[start..].sort_unstable_by_key(|p| p[1]);
            }
        });
        out.clear();
        for c in &chunks {
            out.extend_from_slice(c);
        }
        self.chunks = chunks;
    }
}

/// The order of `pos` by the cells of a grid of edge at least `min_cell` [m]: cells by z, then
/// y, then x (x fastest), and within a cell by index (a stable counting sort). Particles stored
/// in this order lie in memory near the particles of their own and the surrounding cells, which
/// a contact pass reads together (the binning LAMMPS's atom sort uses); the order depends only on
/// the positions, so it is deterministic.
#[must_use]
pub fn cell_order(pos: &[Vec3], min_cell: f64) -> Vec<usize> {
    let mut g = CellGrid::new();
    g.build(pos, min_cell);
    g.sorted.iter().map(|&i| i as usize).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn matches_brute_force_and_is_sorted() {
        let mut rng = SplitMix64::new(3);
        let n = 700;
        let pos: Vec<Vec3> = (0..n)
            .map(|_| Vec3::new(rng.uniform_in(0.0, 0.2), rng.uniform_in(0.0, 0.1), rng.uniform_in(0.0, 0.05)))
            .collect();
        let rad: Vec<f64> = (0..n).map(|_| rng.uniform_in(0.003, 0.006)).collect();
        let skin = 0.001;
        let mut g = CellGrid::new();
        g.build(&pos, 2.0 * 0.006 + skin);
        let mut out = Vec::new();
        g.candidate_pairs(&pos, &rad, skin, &mut out);
        let mut brute = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let reach = rad[i] + rad[j] + skin;
                if (pos[j] - pos[i]).norm_squared() < reach * reach {
                    brute.push([i as u32, j as u32]);
                }
            }
        }
        assert_eq!(out, brute);
        assert!(!out.is_empty());
    }

    #[test]
    fn cell_order_is_a_permutation_by_z_then_y_then_x_cells_stable_within_a_cell() {
        let mut rng = SplitMix64::new(11);
        let n = 500;
        let pos: Vec<Vec3> = (0..n)
            .map(|_| Vec3::new(rng.uniform_in(0.0, 0.1), rng.uniform_in(0.0, 0.1), rng.uniform_in(0.0, 0.1)))
            .collect();
        let cell = 0.02;
        let order = cell_order(&pos, cell);
        let mut seen = order.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..n).collect::<Vec<_>>());
        // The grid starts at the lowest coordinate; 0.1 m over 0.02 m cells: 6 per axis at most.
        let lo = pos.iter().fold(Vec3::repeat(f64::INFINITY), |a, p| a.inf(p));
        let key = |i: usize| {
            let c = (pos[i] - lo) / cell;
            (c.z as usize, c.y as usize, c.x as usize, i)
        };
        assert!(order.windows(2).all(|w| key(w[0]) < key(w[1])), "not ascending by (z, y, x, index)");
        // A particle's cell neighbours are near it in the order: the largest index distance of
        // a pair closer than a cell is well below n.
        let at: Vec<usize> = {
            let mut a = vec![0; n];
            for (k, &i) in order.iter().enumerate() {
                a[i] = k;
            }
            a
        };
        let far = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|&(i, j)| (pos[i] - pos[j]).norm() < cell)
            .map(|(i, j)| at[i].abs_diff(at[j]))
            .max()
            .unwrap();
        assert!(far < n / 2, "{far}");
    }
}
