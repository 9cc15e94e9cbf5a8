//! Straw mulch as chains of rigid elements (seed 001, Section 2.3.1): a straw is `elements`
//! rigid elements of `spheres_per_element` spheres (radius 2.5 mm, centres 3 mm apart: a 17 mm
//! element), elements end to end with touching end spheres (5 × 17 = 85 mm), as the paper's
//! EDEM meta-particle. Each element is a rigid clump (`clump.rs`: mass, centre of mass and
//! inertia tensor integrated over the union of its spheres, DLM rotation, no contacts among its
//! own spheres) of the clump shape [`STRAW_ELEMENT_SHAPE`]; adjacent elements are joined by one
//! Bonding V2 bond (`bond.rs`, the `[bonds]` parameters, which may break) between the touching
//! end spheres. The bond loads on an end sphere act on its clump (force at the sphere → clump
//! force and torque about the clump's centre of mass), so a straw bends, twists and stretches
//! only at its bonds.
//!
//! Mass: an element weighs ρ × (volume of the union of its spheres); the end spheres of adjacent
//! elements only touch, so a straw weighs ρ × the union of all its spheres,
//! V_union = N V_s − Σ lens volumes, lens(d) = π (4r + d)(2r − d)²/12 for centre distance d < 2r
//! ([`StrawSpec::volume`]).
//!
//! Time step: the bond between two rigid elements is checked with the frequency of the two
//! bodies it joins (`bond::bond_omega`): dt·ω ≤ 0.5, besides dt ≤ 0.4 T_R of a straw sphere.
//!
//! Layer: a given mass per area M [kg/m²] over the region (default: the container footprint)
//! gives n = round(M · area / m_straw) straws, lying horizontally with uniformly random centre
//! (straw inside the region) and direction, drawn from `seed` (SplitMix64). Each straw goes in
//! the lowest horizontal layer where its axis stays at least 2r (1 + 2 %) from every straw
//! already in that layer (2D segment distance); layer l lies at z = base + r + drop_gap +
//! 1.1 l (2.04 r), base being the highest bed particle top in the region, so nothing overlaps
//! at placement (a straw overlapping a tool is refused). Then the straw falls and settles.

use serde::{Deserialize, Serialize};

use nalgebra::{Matrix3, UnitQuaternion};

use crate::bond::{bond_omega, BondParams, EndBody};
use crate::clump::{ClumpPlacement, ClumpShape, ShapeSphere};
use crate::error::DemError;
use crate::material::{Material, MaterialId};
use crate::rng::SplitMix64;
use crate::scenario::PairSpec;
use crate::world::{World, WorldBuilder, MAX_DT_FRACTION};
use crate::Vec3;

/// Name of the straw material in the world's table.
pub const STRAW_MATERIAL: &str = "straw";

/// Name of the clump shape of one rigid straw element.
pub const STRAW_ELEMENT_SHAPE: &str = "straw_element";

/// The `[straw]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrawSpec {
    /// Straw material (seed 001: ρ = 153 kg/m³, G = 1 MPa, ν = 0.4).
    pub material: Material,
    /// Straw–straw interaction.
    pub straw_straw: PairSpec,
    /// Straw–soil interaction.
    pub straw_soil: PairSpec,
    /// Straw–tool interaction (every tool).
    pub straw_tool: PairSpec,
    /// Straw–wall interaction (default: `straw_tool`).
    #[serde(default)]
    pub straw_wall: Option<PairSpec>,
    /// Straw mass per area [kg/m²].
    pub mass_per_area: f64,
    /// Sphere radius [m].
    #[serde(default = "d_radius")]
    pub sphere_radius: f64,
    /// Centre distance within an element [m].
    #[serde(default = "d_spacing")]
    pub sphere_spacing: f64,
    /// Spheres per element.
    #[serde(default = "d_five")]
    pub spheres_per_element: u32,
    /// Elements per straw.
    #[serde(default = "d_five")]
    pub elements: u32,
    /// Random seed of the layer.
    #[serde(default)]
    pub seed: u64,
    /// Gap between the bed surface and the lowest straw [m].
    #[serde(default)]
    pub drop_gap: f64,
    /// Region `[xmin, ymin, xmax, ymax]` [m] (default: the container footprint).
    #[serde(default)]
    pub region: Option<[f64; 4]>,
    /// Settling time after laying [s].
    #[serde(default = "d_settle")]
    pub settle_time: f64,
}

fn d_radius() -> f64 {
    0.0025
}
fn d_spacing() -> f64 {
    0.003
}
fn d_five() -> u32 {
    5
}
fn d_settle() -> f64 {
    0.1
}

/// What [`World::lay_straw`] placed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrawReport {
    /// Straws.
    pub straws: usize,
    /// Rigid elements (clumps).
    pub elements: usize,
    /// Spheres.
    pub spheres: usize,
    /// Bonds (between elements).
    pub bonds: usize,
    /// Mass of one straw [kg].
    pub straw_mass: f64,
    /// Total straw mass [kg].
    pub total_mass: f64,
    /// Highest straw sphere top at placement [m].
    pub top: f64,
    /// Id of the first straw sphere.
    pub first_id: u32,
}

impl StrawSpec {
    /// Check ranges; errors name `straw.FIELD`.
    pub fn validate(&self) -> Result<(), DemError> {
        self.material.validate("straw.material")?;
        self.straw_straw.validate("straw.straw_straw")?;
        self.straw_soil.validate("straw.straw_soil")?;
        self.straw_tool.validate("straw.straw_tool")?;
        if let Some(w) = &self.straw_wall {
            w.validate("straw.straw_wall")?;
        }
        let pos = |k: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(DemError::param(format!("straw.{k}"), v, "must be finite and > 0"))
            }
        };
        pos("sphere_radius", self.sphere_radius)?;
        pos("sphere_spacing", self.sphere_spacing)?;
        pos("settle_time", self.settle_time)?;
        if !(self.mass_per_area.is_finite() && self.mass_per_area >= 0.0) {
            return Err(DemError::param("straw.mass_per_area", self.mass_per_area, "must be finite and >= 0 kg/m2"));
        }
        if self.sphere_spacing > 2.0 * self.sphere_radius {
            return Err(DemError::param(
                "straw.sphere_spacing",
                self.sphere_spacing,
                format!("must be at most the sphere diameter {} m", 2.0 * self.sphere_radius),
            ));
        }
        if self.spheres_per_element == 0 || self.elements == 0 {
            return Err(DemError::config("straw.elements", "elements and spheres_per_element must be >= 1"));
        }
        if !(self.drop_gap.is_finite() && self.drop_gap >= 0.0) {
            return Err(DemError::param("straw.drop_gap", self.drop_gap, "must be finite and >= 0 m"));
        }
        if let Some(r) = self.region {
            if !(r.iter().all(|v| v.is_finite()) && r[2] > r[0] && r[3] > r[1]) {
                return Err(DemError::config("straw.region", "must be finite [xmin, ymin, xmax, ymax] with max > min"));
            }
        }
        Ok(())
    }

    /// Sphere centres along the straw axis from its first sphere [m].
    #[must_use]
    pub fn offsets(&self) -> Vec<f64> {
        let mut v = Vec::new();
        let mut x = 0.0;
        for e in 0..self.elements {
            for k in 0..self.spheres_per_element {
                if e > 0 || k > 0 {
                    x += if k == 0 { 2.0 * self.sphere_radius } else { self.sphere_spacing };
                }
                v.push(x);
            }
        }
        v
    }

    /// The spheres of one rigid element along x, centred on the element's middle [m].
    #[must_use]
    pub fn element_spheres(&self) -> Vec<ShapeSphere> {
        let n = self.spheres_per_element as usize;
        (0..n)
            .map(|k| ShapeSphere {
                offset: [(k as f64 - 0.5 * (n - 1) as f64) * self.sphere_spacing, 0.0, 0.0],
                radius: self.sphere_radius,
            })
            .collect()
    }

    /// Distance between the middles of adjacent elements, (n − 1) s + 2r [m].
    #[must_use]
    pub fn element_pitch(&self) -> f64 {
        (self.spheres_per_element - 1) as f64 * self.sphere_spacing + 2.0 * self.sphere_radius
    }

    /// Volume of the union of a straw's spheres [m³].
    #[must_use]
    pub fn volume(&self) -> f64 {
        let r = self.sphere_radius;
        let vs = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        let off = self.offsets();
        let lens = |d: f64| {
            if d < 2.0 * r {
                std::f64::consts::PI * (4.0 * r + d) * (2.0 * r - d).powi(2) / 12.0
            } else {
                0.0
            }
        };
        off.len() as f64 * vs - off.windows(2).map(|w| lens(w[1] - w[0])).sum::<f64>()
    }
}

/// Add the straw material and its interactions with the soil and every body material.
pub(crate) fn add_materials(
    b: &mut WorldBuilder,
    spec: &StrawSpec,
    soil: MaterialId,
    wall: MaterialId,
    tools: &[MaterialId],
) -> Result<MaterialId, DemError> {
    let straw = b.add_material(STRAW_MATERIAL, spec.material)?;
    let wall_pair = spec.straw_wall.unwrap_or(spec.straw_tool);
    let mut pairs = vec![(straw, spec.straw_straw), (soil, spec.straw_soil), (wall, wall_pair)];
    pairs.extend(tools.iter().map(|&t| (t, spec.straw_tool)));
    for (other, p) in pairs {
        b.set_interaction(straw, other, p.interaction())?;
        b.set_contact_laws(straw, other, p.laws())?;
    }
    Ok(straw)
}

/// Distance between 2D segments [p0, p1] and [q0, q1] [m].
fn segment_distance(p0: [f64; 2], p1: [f64; 2], q0: [f64; 2], q1: [f64; 2]) -> f64 {
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let (d1, d2) = (cross(q0, q1, p0), cross(q0, q1, p1));
    let (d3, d4) = (cross(p0, p1, q0), cross(p0, p1, q1));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return 0.0;
    }
    let pt_seg = |x: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        let (ab, ax) = ([b[0] - a[0], b[1] - a[1]], [x[0] - a[0], x[1] - a[1]]);
        let l2 = ab[0] * ab[0] + ab[1] * ab[1];
        let t = if l2 > 0.0 { ((ax[0] * ab[0] + ax[1] * ab[1]) / l2).clamp(0.0, 1.0) } else { 0.0 };
        ((ax[0] - t * ab[0]).powi(2) + (ax[1] - t * ab[1]).powi(2)).sqrt()
    };
    pt_seg(p0, q0, q1).min(pt_seg(p1, q0, q1)).min(pt_seg(q0, p0, p1)).min(pt_seg(q1, p0, p1))
}

impl World {
    /// The straw element shape (added to the clump shapes on first use), after checking the
    /// time step against the Rayleigh time of a straw sphere (dt ≤ 0.4 T_R) and against the
    /// bond between two rigid elements (dt·ω ≤ 0.5, `bond::bond_omega`); returns its index.
    fn straw_element_shape(&mut self, spec: &StrawSpec, bonds: &BondParams) -> Result<u32, DemError> {
        spec.validate()?;
        bonds.validate("bonds")?;
        let mat = self.materials.find(STRAW_MATERIAL).ok_or_else(|| {
            DemError::config("straw", "the world has no straw material (build it from a scenario with [straw])")
        })?;
        let r = spec.sphere_radius;
        let material = self.materials.material(mat);
        let t_r = material.rayleigh_time(r);
        let dt = self.config.dt;
        if dt > MAX_DT_FRACTION * t_r {
            return Err(DemError::TimeStepTooLarge {
                dt,
                fraction: dt / t_r,
                rayleigh: t_r,
                radius: r,
                limit: MAX_DT_FRACTION,
                max_dt: MAX_DT_FRACTION * t_r,
            });
        }
        let spheres = spec.element_spheres();
        let existing = self.clumps.shape_index(STRAW_ELEMENT_SHAPE);
        let shape = match existing {
            Some(k) => {
                let sh = &self.clumps.shapes()[k];
                if sh.spheres != spheres || sh.material != mat.0 {
                    return Err(DemError::config(
                        "straw",
                        format!(
                            "the clump shape `{STRAW_ELEMENT_SHAPE}` exists with other spheres or another material"
                        ),
                    ));
                }
                sh.clone()
            }
            None => ClumpShape::new(STRAW_ELEMENT_SHAPE, &spheres, material.density, mat.0)?,
        };
        if spec.elements > 1 {
            let omega = element_bond_omega(spec, bonds, &shape);
            if dt * omega > 0.5 {
                return Err(DemError::param(
                    "bonds.normal_stiffness",
                    bonds.normal_stiffness,
                    format!(
                        "the bond between two rigid straw elements (ω = {omega:.4e} rad/s) needs dt <= 0.5/ω = {:.4e} s; dt is {dt:.4e} s",
                        0.5 / omega
                    ),
                ));
            }
        }
        match existing {
            Some(k) => Ok(k as u32),
            None => self.clumps.add_shape(shape),
        }
    }

    /// One straw of `spec`: its elements as clumps of shape `shape`, the first sphere centred
    /// at `start` [m], the axis along the unit vector `dir`, at rest, bonded with `bonds`;
    /// returns the id of its first sphere (sphere k of element e has id first + e·n + k).
    fn place_straw(
        &mut self,
        spec: &StrawSpec,
        bonds: &BondParams,
        shape: u32,
        start: Vec3,
        dir: Vec3,
    ) -> Result<u32, DemError> {
        let q = UnitQuaternion::rotation_between(&Vec3::x(), &dir)
            .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vec3::z_axis(), std::f64::consts::PI));
        let centroid = self.clumps.shapes()[shape as usize].centroid;
        let per = spec.spheres_per_element;
        let half = 0.5 * (per - 1) as f64 * spec.sphere_spacing;
        let first = self.next_id;
        for e in 0..spec.elements {
            let middle = start + dir * (half + e as f64 * spec.element_pitch());
            let pl = ClumpPlacement {
                shape,
                scale: 1.0,
                pos: (middle + q * centroid).into(),
                quat: [q.w, q.i, q.j, q.k],
                vel: [0.0; 3],
                omega: [0.0; 3],
            };
            self.clumps.push(&mut self.particles, &pl, &mut self.next_id)?;
        }
        for e in 1..spec.elements {
            let a = first + e * per - 1;
            self.bonds.add(&self.particles, &self.clumps, a, a + 1, *bonds)?;
        }
        self.neighbours.invalidate();
        Ok(first)
    }

    /// Add one straw of `spec` (rigid elements bonded with `bonds`, see the module
    /// documentation) with its first sphere centred at `start` [m] and its axis along `dir`
    /// (normalised); returns the id of its first sphere (sphere k of element e: first + e·n + k).
    /// Needs the straw material; checks the time step as [`World::lay_straw`].
    pub fn add_straw(
        &mut self,
        spec: &StrawSpec,
        bonds: &BondParams,
        start: [f64; 3],
        dir: [f64; 3],
    ) -> Result<u32, DemError> {
        let d = Vec3::from(dir);
        let Some(d) = d.try_normalize(0.0).filter(|d| d.iter().all(|v| v.is_finite())) else {
            return Err(DemError::config("straw.dir", "must be a finite non-zero vector"));
        };
        if !start.iter().all(|v| v.is_finite()) {
            return Err(DemError::config("straw.start", "must be finite"));
        }
        let shape = self.straw_element_shape(spec, bonds)?;
        self.place_straw(spec, bonds, shape, Vec3::from(start), d)
    }

    /// Lay the straw layer of `spec` on the current bed surface, bonded with `bonds` between
    /// elements (see the module documentation). Needs the straw material (a scenario with
    /// `[straw]`). Refuses a time step above 0.4 T_R of a straw sphere, or above 0.5/ω of the
    /// bond between two rigid elements.
    pub fn lay_straw(&mut self, spec: &StrawSpec, bonds: &BondParams) -> Result<StrawReport, DemError> {
        let shape = self.straw_element_shape(spec, bonds)?;
        let r = spec.sphere_radius;
        let off = spec.offsets();
        let n_sph = off.len();
        let region = spec.region.unwrap_or_else(|| self.footprint());
        if !region.iter().all(|v| v.is_finite()) {
            return Err(DemError::config("straw.region", "needed when the world has no container"));
        }
        let area = (region[2] - region[0]) * (region[3] - region[1]);
        let straw_mass = self.clumps.shapes()[shape as usize].mass() * spec.elements as f64;
        let count = (spec.mass_per_area * area / straw_mass).round() as usize;
        // Base: the highest bed particle top in the region (or the floor).
        let in_region = |x: &Vec3| x.x >= region[0] && x.x <= region[2] && x.y >= region[1] && x.y <= region[3];
        let p = &self.particles;
        let base = (0..p.len())
            .filter(|&i| in_region(&p.pos[i]))
            .map(|i| p.pos[i].z + p.radius[i])
            .fold(self.container.map_or(f64::NEG_INFINITY, |c| c.min[2]), f64::max);
        if !base.is_finite() {
            return Err(DemError::config("straw", "no bed particles and no container floor to lay the straw on"));
        }
        let mut layers: Vec<Vec<([f64; 2], [f64; 2])>> = Vec::new();
        let half = 0.5 * off[n_sph - 1];
        let mut rng = SplitMix64::new(spec.seed);
        let clear = 2.0 * r * 1.02;
        let mut top = f64::NEG_INFINITY;
        let first_id = self.next_id;
        let mut straws = Vec::with_capacity(count);
        for s in 0..count {
            let theta = rng.uniform_in(0.0, std::f64::consts::PI);
            let dir = [theta.cos(), theta.sin()];
            let (hx, hy) = (half * dir[0].abs() + r, half * dir[1].abs() + r);
            if region[0] + hx > region[2] - hx || region[1] + hy > region[3] - hy {
                return Err(DemError::config(
                    "straw.region",
                    format!("a straw of length {} m does not fit in the region {region:?}", off[n_sph - 1] + 2.0 * r),
                ));
            }
            let c = [rng.uniform_in(region[0] + hx, region[2] - hx), rng.uniform_in(region[1] + hy, region[3] - hy)];
            let p0 = [c[0] - half * dir[0], c[1] - half * dir[1]];
            let p1 = [c[0] + half * dir[0], c[1] + half * dir[1]];
            let l = layers
                .iter()
                .position(|layer| layer.iter().all(|&(q0, q1)| segment_distance(p0, p1, q0, q1) >= clear))
                .unwrap_or(layers.len());
            if l == layers.len() {
                layers.push(Vec::new());
            }
            layers[l].push((p0, p1));
            let mut z = base + r + l as f64 * 1.1 * clear;
            z += spec.drop_gap;
            if z + r > self.config.domain.max[2] {
                return Err(DemError::config(
                    "straw.mass_per_area",
                    format!("straw {s} needs z = {z:.4} m, above the domain top {:.4} m", self.config.domain.max[2]),
                ));
            }
            top = top.max(z + r);
            for &o in &off {
                let pos = [p0[0] + o * dir[0], p0[1] + o * dir[1], z];
                if let Some(t) = self.tools.iter().find(|t| t.contact(&Vec3::from(pos), r).is_some()) {
                    return Err(DemError::config(
                        "straw",
                        format!(
                            "straw {s} at z = {z:.4} m overlaps tool `{}`; move the tool clear before laying the straw",
                            t.name
                        ),
                    ));
                }
            }
            straws.push((Vec3::new(p0[0], p0[1], z), Vec3::new(dir[0], dir[1], 0.0)));
        }
        for (start, dir) in straws {
            self.place_straw(spec, bonds, shape, start, dir)?;
        }
        self.refresh_impact_limits();
        let per_straw = spec.elements as usize;
        Ok(StrawReport {
            straws: count,
            elements: count * per_straw,
            spheres: count * n_sph,
            bonds: count * (per_straw - 1),
            straw_mass,
            total_mass: straw_mass * count as f64,
            top,
            first_id,
        })
    }
}

/// Highest frequency [rad/s] of the bond between two rigid elements of `shape` lying end to
/// end along x (the same for every orientation of the pair).
#[must_use]
pub fn element_bond_omega(spec: &StrawSpec, bonds: &BondParams, shape: &ClumpShape) -> f64 {
    let r = shape.frame.to_rotation_matrix().into_inner();
    let inertia = r * Matrix3::from_diagonal(&shape.principal) * r.transpose();
    let pitch = spec.element_pitch();
    let body = |x: f64| EndBody { mass: shape.mass(), inertia, centre: Vec3::new(x, 0.0, 0.0) + shape.centroid };
    let half = 0.5 * (spec.spheres_per_element - 1) as f64 * spec.sphere_spacing;
    let rs = spec.sphere_radius;
    bond_omega(
        bonds,
        Vec3::new(half, 0.0, 0.0),
        rs,
        &body(0.0),
        Vec3::new(pitch - half, 0.0, 0.0),
        rs,
        Some(&body(pitch)),
    )
}

impl World {
    /// Lay the scenario's `[straw]` layer (if any) on the current bed and let it settle for
    /// `straw.settle_time`; returns what was laid.
    pub fn lay_scenario_straw(&mut self, s: &crate::scenario::Scenario) -> Result<Option<StrawReport>, DemError> {
        let (Some(st), Some(b)) = (&s.straw, &s.bonds) else { return Ok(None) };
        let rep = self.lay_straw(st, &b.params())?;
        self.settle(st.settle_time)?;
        Ok(Some(rep))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_001_straw_geometry_and_mass() {
        let s: StrawSpec = toml::from_str(
            r#"
            material = { density = 153.0, youngs_modulus = 2.8e6, poisson = 0.4 }
            straw_straw = { restitution = 0.21, friction = 0.19 }
            straw_soil = { restitution = 0.6, friction = 0.55 }
            straw_tool = { restitution = 0.3, friction = 0.3 }
            mass_per_area = 0.6
            "#,
        )
        .unwrap();
        s.validate().unwrap();
        let off = s.offsets();
        assert_eq!(off.len(), 25);
        // Element length 17 mm (4 × 3 + 5), straw length 85 mm.
        assert!((off[5] - off[0] - 0.017).abs() < 1e-12);
        assert!((off[24] + 2.0 * s.sphere_radius - 0.085).abs() < 1e-12);
        // Union volume by hand: 25 spheres minus 20 lenses at d = 3 mm.
        let r: f64 = 0.0025;
        let lens = std::f64::consts::PI * (4.0 * r + 0.003) * (2.0 * r - 0.003).powi(2) / 12.0;
        let v = 25.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3) - 20.0 * lens;
        assert!((s.volume() - v).abs() < 1e-18);
        assert!(segment_distance([0.0, 0.0], [1.0, 0.0], [0.5, -1.0], [0.5, 1.0]) == 0.0);
        assert!((segment_distance([0.0, 0.0], [1.0, 0.0], [2.0, 1.0], [3.0, 1.0]) - 2f64.sqrt()).abs() < 1e-15);
    }
}
