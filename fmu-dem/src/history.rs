//! Contact history: the Mindlin spring displacement δt [m] of every contact, keyed by the
//! permanent ids of the two partners, (particle i, particle j) with i < j or (particle, body).
//! A sorted `Vec` map (deterministic order, binary search, linear merge), stored aligned with the
//! neighbour list's candidates so the contact loop indexes it directly. Sub-models that need more
//! history declare it (`extended`): the normal-law value (EEPA δpⁿ [mⁿ], hysteretic δmax [m]) and
//! the EPSD rolling spring torque [N·m], in arrays aligned the same way and empty otherwise (the
//! plain Hertz–Mindlin model carries only δt). A contact that opens has its entries reset to zero
//! (no history); entries of pairs that are no longer candidates are dropped when the neighbour
//! list is rebuilt.

use serde::{Deserialize, Serialize};

use crate::Vec3;

/// Key of a particle–particle contact: ids (i, j), i < j, packed so that integer order is
/// lexicographic order.
#[inline]
#[must_use]
pub fn pair_key(id_i: u32, id_j: u32) -> u64 {
    (u64::from(id_i) << 32) | u64::from(id_j)
}

/// Key of a particle–body contact: (particle id, body index; walls first, then tools).
#[inline]
#[must_use]
pub fn body_key(id: u32, body: u16) -> u64 {
    (u64::from(id) << 16) | u64::from(body)
}

/// Sorted map from contact key to tangential spring displacement.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactHistory {
    pub(crate) keys: Vec<u64>,
    pub(crate) spring: Vec<Vec3>,
    /// Normal-law history, aligned with `keys` when `extended`, else empty.
    pub(crate) normal: Vec<f64>,
    /// EPSD rolling spring torque [N·m], aligned with `keys` when `extended`, else empty.
    pub(crate) rolling: Vec<Vec3>,
    /// Carry the normal and rolling arrays.
    pub(crate) extended: bool,
}

/// Reused buffers of [`ContactHistory::remap`].
#[derive(Clone, Debug, Default)]
pub(crate) struct RemapScratch {
    map: Vec<u32>,
    v3: Vec<Vec3>,
    f: Vec<f64>,
}

/// Marks a new key in the remap index.
const NEW: u32 = u32::MAX;

impl RemapScratch {
    /// For each key of the last [`ContactHistory::remap`], its index among the keys before it
    /// (None: a new key).
    pub(crate) fn previous(&self) -> impl Iterator<Item = Option<usize>> + '_ {
        self.map.iter().map(|&o| (o != NEW).then_some(o as usize))
    }
}

fn gather<T: Copy>(old: &mut Vec<T>, map: &[u32], zero: T, scratch: &mut Vec<T>) {
    scratch.clear();
    scratch.extend(map.iter().map(|&o| if o == NEW { zero } else { old[o as usize] }));
    std::mem::swap(old, scratch);
}

impl ContactHistory {
    /// Reset the history of entry `k` (a contact masked by a bond).
    pub(crate) fn clear_entry(&mut self, k: usize) {
        self.spring[k] = Vec3::zeros();
        if self.extended {
            self.normal[k] = 0.0;
            self.rolling[k] = Vec3::zeros();
        }
    }

    /// Number of entries (candidates, touching or not).
    #[must_use]
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// True if empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }

    /// Spring displacement of the contact `key`, if it has a non-zero history.
    #[must_use]
    pub fn get(&self, key: u64) -> Option<Vec3> {
        self.keys.binary_search(&key).ok().map(|k| self.spring[k]).filter(|s| *s != Vec3::zeros())
    }

    /// Normal-law history (EEPA δpⁿ [mⁿ], hysteretic δmax [m]) of the contact `key`, if the
    /// history is extended and the value is non-zero.
    #[must_use]
    pub fn normal_state(&self, key: u64) -> Option<f64> {
        self.keys.binary_search(&key).ok().and_then(|k| self.normal.get(k).copied()).filter(|v| *v != 0.0)
    }

    /// EPSD rolling spring torque [N·m] of the contact `key`, if extended and non-zero.
    #[must_use]
    pub fn rolling_state(&self, key: u64) -> Option<Vec3> {
        self.keys.binary_search(&key).ok().and_then(|k| self.rolling.get(k).copied()).filter(|v| *v != Vec3::zeros())
    }

    /// Number of contacts with a non-zero history.
    #[must_use]
    pub fn active(&self) -> usize {
        self.spring.iter().filter(|s| **s != Vec3::zeros()).count()
    }

    /// Switch the normal and rolling arrays on (zero-filled) or off.
    pub(crate) fn set_extended(&mut self, on: bool) {
        self.extended = on;
        let n = if on { self.keys.len() } else { 0 };
        self.normal.resize(n, 0.0);
        self.rolling.resize(n, Vec3::zeros());
    }

    /// Give every entry the key `rekey(key)` returns, with its spring displacement and rolling
    /// spring torque negated where the flag is set (the pair's two particles swap roles:
    /// i becomes the one with the larger id), and sort the entries by the new keys.
    pub(crate) fn rekey(&mut self, rekey: impl Fn(u64) -> (u64, bool)) {
        let mut order: Vec<(u64, bool, usize)> = self
            .keys
            .iter()
            .enumerate()
            .map(|(k, &key)| {
                let (new, flip) = rekey(key);
                (new, flip, k)
            })
            .collect();
        order.sort_unstable_by_key(|e| e.0);
        debug_assert!(order.windows(2).all(|w| w[0].0 < w[1].0), "keys not unique");
        let sign = |flip: bool, v: Vec3| if flip { -v } else { v };
        self.keys = order.iter().map(|e| e.0).collect();
        self.spring = order.iter().map(|e| sign(e.1, self.spring[e.2])).collect();
        if self.extended {
            self.normal = order.iter().map(|e| self.normal[e.2]).collect();
            self.rolling = order.iter().map(|e| sign(e.1, self.rolling[e.2])).collect();
        }
    }

    /// Replace the key set by `new_keys` (sorted ascending), carrying over the values of every
    /// key present in both (linear merge) and starting the others at zero. `scratch` is reused.
    pub(crate) fn remap(&mut self, new_keys: &[u64], scratch: &mut RemapScratch) {
        debug_assert!(new_keys.windows(2).all(|w| w[0] < w[1]), "keys not sorted");
        scratch.map.clear();
        scratch.map.reserve(new_keys.len());
        let mut o = 0;
        for &k in new_keys {
            while o < self.keys.len() && self.keys[o] < k {
                o += 1;
            }
            scratch.map.push(if o < self.keys.len() && self.keys[o] == k { o as u32 } else { NEW });
        }
        gather(&mut self.spring, &scratch.map, Vec3::zeros(), &mut scratch.v3);
        if self.extended {
            gather(&mut self.normal, &scratch.map, 0.0, &mut scratch.f);
            gather(&mut self.rolling, &scratch.map, Vec3::zeros(), &mut scratch.v3);
        }
        self.keys.clear();
        self.keys.extend_from_slice(new_keys);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remap_carries_common_keys() {
        let mut h =
            ContactHistory { keys: vec![1, 5, 9], spring: vec![Vec3::x(), Vec3::y(), Vec3::z()], ..Default::default() };
        let mut s = RemapScratch::default();
        h.remap(&[0, 5, 9, 12], &mut s);
        assert_eq!(h.spring, vec![Vec3::zeros(), Vec3::y(), Vec3::z(), Vec3::zeros()]);
        assert!(h.normal.is_empty() && h.rolling.is_empty());
        h.set_extended(true);
        h.normal[1] = 2.0;
        h.rolling[2] = Vec3::x();
        h.remap(&[5, 9, 12], &mut s);
        assert_eq!(h.normal, vec![2.0, 0.0, 0.0]);
        assert_eq!(h.rolling, vec![Vec3::zeros(), Vec3::x(), Vec3::zeros()]);
        assert_eq!(h.normal_state(5), Some(2.0));
        assert_eq!(h.rolling_state(9), Some(Vec3::x()));
        assert_eq!(h.get(9), Some(Vec3::z()));
        assert_eq!(h.get(0), None);
        assert!(pair_key(1, 2) < pair_key(2, 0));
        assert!(body_key(1, 7) < body_key(2, 0));
    }
}
