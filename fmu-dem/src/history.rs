//! Tangential contact history: the Mindlin spring displacement δt [m] of every contact, keyed by
//! the permanent ids of the two partners, (particle i, particle j) with i < j or (particle,
//! body). A sorted `Vec` map (deterministic order, binary search, linear merge), stored aligned
//! with the neighbour list's candidates so the contact loop indexes it directly. A contact that
//! opens has its entry reset to zero (no history); entries of pairs that are no longer candidates
//! are dropped when the neighbour list is rebuilt.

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
}

impl ContactHistory {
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

    /// Number of contacts with a non-zero history.
    #[must_use]
    pub fn active(&self) -> usize {
        self.spring.iter().filter(|s| **s != Vec3::zeros()).count()
    }

    /// Replace the key set by `new_keys` (sorted ascending), carrying over the value of every key
    /// present in both (linear merge) and starting the others at zero. `scratch` is reused.
    pub(crate) fn remap(&mut self, new_keys: &[u64], scratch: &mut Vec<Vec3>) {
        debug_assert!(new_keys.windows(2).all(|w| w[0] < w[1]), "keys not sorted");
        scratch.clear();
        scratch.reserve(new_keys.len());
        let mut o = 0;
        for &k in new_keys {
            while o < self.keys.len() && self.keys[o] < k {
                o += 1;
            }
            if o < self.keys.len() && self.keys[o] == k {
                scratch.push(self.spring[o]);
            } else {
                scratch.push(Vec3::zeros());
            }
        }
        self.keys.clear();
        self.keys.extend_from_slice(new_keys);
        std::mem::swap(&mut self.spring, scratch);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn remap_carries_common_keys() {
        let mut h = ContactHistory { keys: vec![1, 5, 9], spring: vec![Vec3::x(), Vec3::y(), Vec3::z()] };
        let mut s = Vec::new();
        h.remap(&[0, 5, 9, 12], &mut s);
        assert_eq!(h.spring, vec![Vec3::zeros(), Vec3::y(), Vec3::z(), Vec3::zeros()]);
        assert_eq!(h.get(9), Some(Vec3::z()));
        assert_eq!(h.get(0), None);
        assert!(pair_key(1, 2) < pair_key(2, 0));
        assert!(body_key(1, 7) < body_key(2, 0));
    }
}
