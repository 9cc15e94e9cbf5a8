//! Lane arrays: [`LANES`] f64 values (or conditions, or 3-vectors) operated on element by
//! element, so that the compiler emits vector instructions for a kernel written once on them.
//! Every operation is the IEEE 754 operation of the scalar code on each element; vector
//! operations (`V`) follow nalgebra's component order (dot = (xx + yy) + zz, nalgebra's cross),
//! so a kernel on lanes reproduces the bits of its scalar twin lane by lane.

use crate::Vec3;

/// Pairs evaluated together.
pub(crate) const LANES: usize = 4;

/// One f64 per lane.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct F(pub [f64; LANES]);

/// One condition per lane: all bits set (true) or none (false), as vector compares give them.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct M(pub [u64; LANES]);

macro_rules! lanewise {
    ($($l:ident),+ => $e:expr) => {{
        let mut r = [Default::default(); LANES];
        let mut k = 0;
        while k < LANES {
            #[allow(unused_parens)]
            let ($($l),+) = ($($l.0[k]),+);
            r[k] = $e;
            k += 1;
        }
        r
    }};
}

impl F {
    /// `src[idx[k]]` in lane k.
    #[inline(always)]
    pub(crate) fn gather(src: &[f64], idx: &[usize; LANES]) -> Self {
        Self(std::array::from_fn(|k| src[idx[k]]))
    }
    #[inline(always)]
    pub(crate) fn splat(x: f64) -> Self {
        Self([x; LANES])
    }
    #[inline(always)]
    pub(crate) fn sqrt(self) -> Self {
        let a = self;
        F(lanewise!(a => a.sqrt()))
    }
    /// `f64::max` per lane (NaN-ignoring, as the scalar kernel's `fnorm.max(0.0)`).
    #[inline(always)]
    pub(crate) fn max(self, b: F) -> Self {
        let a = self;
        F(lanewise!(a, b => a.max(b)))
    }
    #[inline(always)]
    pub(crate) fn lt(self, b: F) -> M {
        let a = self;
        M(lanewise!(a, b => mask(a < b)))
    }
    #[inline(always)]
    pub(crate) fn le(self, b: F) -> M {
        let a = self;
        M(lanewise!(a, b => mask(a <= b)))
    }
    #[inline(always)]
    pub(crate) fn gt(self, b: F) -> M {
        let a = self;
        M(lanewise!(a, b => mask(a > b)))
    }
    #[inline(always)]
    pub(crate) fn ge(self, b: F) -> M {
        let a = self;
        M(lanewise!(a, b => mask(a >= b)))
    }
    #[inline(always)]
    pub(crate) fn eq(self, b: F) -> M {
        let a = self;
        M(lanewise!(a, b => mask(a == b)))
    }
}

/// The mask of a condition.
#[inline(always)]
fn mask(c: bool) -> u64 {
    if c {
        u64::MAX
    } else {
        0
    }
}

impl M {
    /// Whether lane `k` is set.
    #[inline(always)]
    pub(crate) fn get(&self, k: usize) -> bool {
        self.0[k] != 0
    }
    /// Set lane `k` to `c`.
    #[inline(always)]
    pub(crate) fn set(&mut self, k: usize, c: bool) {
        self.0[k] = mask(c);
    }

    #[inline(always)]
    pub(crate) fn or(self, b: M) -> M {
        let a = self;
        M(lanewise!(a, b => a | b))
    }
    #[inline(always)]
    pub(crate) fn not(self) -> M {
        let a = self;
        M(lanewise!(a => !a))
    }
    #[inline(always)]
    pub(crate) fn and(self, b: M) -> M {
        let a = self;
        M(lanewise!(a, b => a & b))
    }
    /// `if m { a } else { b }` per lane.
    #[inline(always)]
    pub(crate) fn pick(self, a: F, b: F) -> F {
        let m = self;
        F(lanewise!(m, a, b => f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))))
    }
    #[inline(always)]
    pub(crate) fn pick3(self, a: V, b: V) -> V {
        V { x: self.pick(a.x, b.x), y: self.pick(a.y, b.y), z: self.pick(a.z, b.z) }
    }
    #[inline(always)]
    pub(crate) fn any(self) -> bool {
        self.0.iter().fold(0, |acc, &m| acc | m) != 0
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl std::ops::$tr for F {
            type Output = F;
            #[inline(always)]
            fn $f(self, b: F) -> F {
                let a = self;
                F(lanewise!(a, b => a $op b))
            }
        }
    };
}
binop!(Add, add, +);
binop!(Sub, sub, -);
binop!(Mul, mul, *);
binop!(Div, div, /);

impl std::ops::Neg for F {
    type Output = F;
    #[inline(always)]
    fn neg(self) -> F {
        let a = self;
        F(lanewise!(a => -a))
    }
}

/// A 3-vector per lane; the operations follow nalgebra's component order (dot = (xx + yy) + zz).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct V {
    pub x: F,
    pub y: F,
    pub z: F,
}

impl V {
    #[inline(always)]
    pub(crate) fn zeros() -> Self {
        V { x: F::splat(0.0), y: F::splat(0.0), z: F::splat(0.0) }
    }
    #[inline(always)]
    pub(crate) fn add(self, b: V) -> V {
        V { x: self.x + b.x, y: self.y + b.y, z: self.z + b.z }
    }
    #[inline(always)]
    pub(crate) fn sub(self, b: V) -> V {
        V { x: self.x - b.x, y: self.y - b.y, z: self.z - b.z }
    }
    #[inline(always)]
    pub(crate) fn neg(self) -> V {
        V { x: -self.x, y: -self.y, z: -self.z }
    }
    /// `v * s`.
    #[inline(always)]
    pub(crate) fn scale(self, s: F) -> V {
        V { x: self.x * s, y: self.y * s, z: self.z * s }
    }
    /// `v / s`, component by component (not a multiplication by 1/s).
    #[inline(always)]
    pub(crate) fn div(self, s: F) -> V {
        V { x: self.x / s, y: self.y / s, z: self.z / s }
    }
    #[inline(always)]
    pub(crate) fn dot(self, b: V) -> F {
        self.x * b.x + self.y * b.y + self.z * b.z
    }
    #[inline(always)]
    pub(crate) fn norm_squared(self) -> F {
        self.dot(self)
    }
    #[inline(always)]
    pub(crate) fn cross(self, b: V) -> V {
        V { x: self.y * b.z - self.z * b.y, y: self.z * b.x - self.x * b.z, z: self.x * b.y - self.y * b.x }
    }
    /// `src[idx[k]]` in lane k.
    #[inline(always)]
    pub(crate) fn gather(src: &[Vec3], idx: &[usize; LANES]) -> Self {
        V {
            x: F(std::array::from_fn(|k| src[idx[k]].x)),
            y: F(std::array::from_fn(|k| src[idx[k]].y)),
            z: F(std::array::from_fn(|k| src[idx[k]].z)),
        }
    }
    /// Lane `k` as a nalgebra vector.
    #[inline(always)]
    pub(crate) fn get(&self, k: usize) -> Vec3 {
        Vec3::new(self.x.0[k], self.y.0[k], self.z.0[k])
    }
    /// Set lane `k`.
    #[cfg(test)]
    pub(crate) fn set(&mut self, k: usize, v: &Vec3) {
        self.x.0[k] = v.x;
        self.y.0[k] = v.y;
        self.z.0[k] = v.z;
    }
}
