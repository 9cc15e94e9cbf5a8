//! Parallel, deterministic summation of the pair contact loads onto particles: the pair list
//! (ascending by (i, j), i < j) is indexed per particle once per neighbour build, so particle k
//! can add its own contacts alone: first the pairs (i, k), i ascending (−F, torque on j), then
//! the pairs (k, j), j ascending (+F, torque on i). That is exactly the order in which a
//! sequential loop over the list adds into particle k, so the sums are bit-identical to it and
//! independent of the thread count.

use rayon::prelude::*;

use crate::forces::PairOut;
use crate::Vec3;

/// Particles per parallel task.
const CHUNK: usize = 1024;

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

    /// force[k], torque[k] = the sums of particle k's touching pair contacts (overwritten).
    pub(crate) fn sum_pairs(&self, out: &[PairOut], force: &mut [Vec3], torque: &mut [Vec3]) {
        force.par_chunks_mut(CHUNK).zip(torque.par_chunks_mut(CHUNK)).enumerate().for_each(|(c, (fs, ts))| {
            for (off, (f, t)) in fs.iter_mut().zip(ts.iter_mut()).enumerate() {
                let k = c * CHUNK + off;
                let (mut fk, mut tk) = (Vec3::zeros(), Vec3::zeros());
                let (s0, s1) = (self.second[k] as usize, self.second[k + 1] as usize);
                for &p in &self.second_idx[s0..s1] {
                    let o = &out[p as usize];
                    if o.touching {
                        fk -= o.force;
                        tk += o.torque_j;
                    }
                }
                for o in &out[self.first[k] as usize..self.first[k + 1] as usize] {
                    if o.touching {
                        fk += o.force;
                        tk += o.torque_i;
                    }
                }
                *f = fk;
                *t = tk;
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_equal_the_sequential_loop_bit_for_bit() {
        // 300 particles, pairs of a pseudo-random pattern, some not touching.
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
        let out: Vec<PairOut> = (0..pairs.len())
            .map(|p| {
                let x = p as f64;
                PairOut {
                    touching: p % 7 != 3,
                    force: Vec3::new(x.sin(), (0.3 * x).cos(), 1e-3 * x),
                    torque_i: Vec3::new(1e-4 * x, x.cos(), -x.sin()),
                    torque_j: Vec3::new((2.0 * x).sin(), 0.1, 1.0 / (1.0 + x)),
                }
            })
            .collect();
        let (mut f0, mut t0) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
        for (&[i, j], o) in pairs.iter().zip(&out) {
            if o.touching {
                let (i, j) = (i as usize, j as usize);
                f0[i] += o.force;
                f0[j] -= o.force;
                t0[i] += o.torque_i;
                t0[j] += o.torque_j;
            }
        }
        let mut g = PairGather::default();
        g.update(&pairs, n, 1);
        let (mut f1, mut t1) = (vec![Vec3::repeat(9.0); n], vec![Vec3::repeat(9.0); n]);
        g.sum_pairs(&out, &mut f1, &mut t1);
        let bits =
            |v: &[Vec3]| v.iter().flat_map(|x| x.iter().map(|c| c.to_bits()).collect::<Vec<_>>()).collect::<Vec<_>>();
        assert_eq!(bits(&f0), bits(&f1));
        assert_eq!(bits(&t0), bits(&t1));
    }
}
