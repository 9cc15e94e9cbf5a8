//! Bounding-volume hierarchy of axis-aligned boxes over a mesh's triangles (in the body frame):
//! built top-down by splitting each node's triangles at the median centroid along the longest
//! axis of their box, down to leaves of at most `LEAF` triangles; queried with a box, reporting
//! every triangle whose box overlaps it (O(log n + k) for k hits).

use crate::Vec3;

/// Largest number of triangles in a leaf.
const LEAF: usize = 4;

#[derive(Clone, Debug)]
struct Node {
    min: Vec3,
    max: Vec3,
    /// Leaf: first triangle in `order`; inner: index of the left child (right = left + 1).
    start: u32,
    /// Leaf: triangle count; inner: 0.
    count: u32,
}

/// The hierarchy.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Triangle indices, grouped by leaf.
    order: Vec<u32>,
    /// Boxes of `order`'s triangles, aligned with it.
    leaf_boxes: Vec<(Vec3, Vec3)>,
}

impl Bvh {
    /// Build over triangles given by their boxes (`min`, `max`) [m].
    #[must_use]
    pub fn build(boxes: &[(Vec3, Vec3)]) -> Self {
        let mut b = Bvh { nodes: Vec::new(), order: (0..boxes.len() as u32).collect(), leaf_boxes: Vec::new() };
        if boxes.is_empty() {
            return b;
        }
        b.nodes.push(Node { min: Vec3::zeros(), max: Vec3::zeros(), start: 0, count: 0 });
        b.split(0, 0, boxes.len(), boxes);
        b.leaf_boxes = b.order.iter().map(|&t| boxes[t as usize]).collect();
        b
    }

    fn split(&mut self, node: usize, lo: usize, hi: usize, boxes: &[(Vec3, Vec3)]) {
        let items = &mut self.order[lo..hi];
        let mut min = Vec3::repeat(f64::INFINITY);
        let mut max = Vec3::repeat(f64::NEG_INFINITY);
        for &t in items.iter() {
            let (a, b) = &boxes[t as usize];
            min = min.inf(a);
            max = max.sup(b);
        }
        self.nodes[node].min = min;
        self.nodes[node].max = max;
        if hi - lo <= LEAF {
            self.nodes[node].start = lo as u32;
            self.nodes[node].count = (hi - lo) as u32;
            return;
        }
        let ext = max - min;
        let axis = if ext.x >= ext.y && ext.x >= ext.z {
            0
        } else if ext.y >= ext.z {
            1
        } else {
            2
        };
        let mid = (hi - lo) / 2;
        let key = |t: &u32| {
            let (a, b) = &boxes[*t as usize];
            a[axis] + b[axis]
        };
        // Deterministic: ties broken by triangle index.
        items.select_nth_unstable_by(mid, |p, q| key(p).total_cmp(&key(q)).then(p.cmp(q)));
        let left = self.nodes.len();
        self.nodes.push(Node { min, max, start: 0, count: 0 });
        self.nodes.push(Node { min, max, start: 0, count: 0 });
        self.nodes[node].start = left as u32;
        self.nodes[node].count = 0;
        self.split(left, lo, lo + mid, boxes);
        self.split(left + 1, lo + mid, hi, boxes);
    }

    /// Call `f` for every triangle whose box comes closer than `r` [m] to the point `c` (the
    /// boxes a sphere overlaps; tighter than its bounding box near box corners).
    #[inline]
    pub fn query_sphere(&self, c: &Vec3, r: f64, mut f: impl FnMut(u32)) {
        let r2 = r * r;
        let near = |a: &Vec3, b: &Vec3| {
            let d = (a - c).sup(&(c - b)).sup(&Vec3::zeros());
            d.norm_squared() < r2
        };
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let n = &self.nodes[stack[top] as usize];
            if !near(&n.min, &n.max) {
                continue;
            }
            if n.count > 0 {
                for k in n.start as usize..(n.start + n.count) as usize {
                    let (a, b) = &self.leaf_boxes[k];
                    if near(a, b) {
                        f(self.order[k]);
                    }
                }
            } else {
                stack[top] = n.start;
                stack[top + 1] = n.start + 1;
                top += 2;
            }
        }
    }

    /// Call `f` for every triangle whose box overlaps the box [`lo`, `hi`].
    #[inline]
    pub fn query(&self, lo: &Vec3, hi: &Vec3, mut f: impl FnMut(u32)) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let n = &self.nodes[stack[top] as usize];
            if n.min.x > hi.x || n.min.y > hi.y || n.min.z > hi.z || n.max.x < lo.x || n.max.y < lo.y || n.max.z < lo.z
            {
                continue;
            }
            if n.count > 0 {
                for k in n.start as usize..(n.start + n.count) as usize {
                    let (a, b) = &self.leaf_boxes[k];
                    if !(a.x > hi.x || a.y > hi.y || a.z > hi.z || b.x < lo.x || b.y < lo.y || b.z < lo.z) {
                        f(self.order[k]);
                    }
                }
            } else {
                stack[top] = n.start;
                stack[top + 1] = n.start + 1;
                top += 2;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_exactly_the_overlapping_boxes() {
        // 1000 unit boxes on a 10×10×10 lattice; a query box covering 2×3×1 of them.
        let boxes: Vec<_> = (0..1000)
            .map(|i| {
                let p = Vec3::new((i % 10) as f64, ((i / 10) % 10) as f64, (i / 100) as f64) * 2.0;
                (p, p + Vec3::repeat(1.0))
            })
            .collect();
        let bvh = Bvh::build(&boxes);
        let mut hits = Vec::new();
        bvh.query(&Vec3::new(2.5, 4.5, 6.5), &Vec3::new(4.5, 8.5, 6.6), |t| hits.push(t));
        hits.sort_unstable();
        let expect: Vec<u32> = (0..1000u32)
            .filter(|&i| {
                let (a, b) = boxes[i as usize];
                a.x <= 4.5 && b.x >= 2.5 && a.y <= 8.5 && b.y >= 4.5 && a.z <= 6.6 && b.z >= 6.5
            })
            .collect();
        assert_eq!(hits, expect);
        assert_eq!(hits.len(), 6);
        // Sphere query: r = 0.8 about (3.5, 3.5, 3) reaches the four boxes of the layer z ∈
        // [2, 3] around it (0.71 away), not those of the layer above (1 away).
        let (c, r) = (Vec3::new(3.5, 3.5, 3.0), 0.8);
        let mut hits = Vec::new();
        bvh.query_sphere(&c, r, |t| hits.push(t));
        hits.sort_unstable();
        let expect: Vec<u32> = (0..1000u32)
            .filter(|&i| {
                let (a, b) = boxes[i as usize];
                (a - c).sup(&(c - b)).sup(&Vec3::zeros()).norm() < r
            })
            .collect();
        assert_eq!(hits, expect);
        assert_eq!(hits.len(), 4);
    }
}
