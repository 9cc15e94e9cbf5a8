//! Angle of repose on a fixed base (a "plate" test): cohesionless spheres poured by a cylinder
//! factory onto the centre of a horizontal disc of radius R_p (a cylinder tool) made rough
//! (soil–plate μs = 1, μr = 0.5, so the first layer holds as glued grains would); what rolls off
//! the rim falls and is removed. The heap's slope is the least-squares line through the
//! highest sphere tops (z + r) in radial bins of width one diameter over 0.25 R_p ≤ ρ ≤ 0.85 R_p,
//! angle = atan(−slope). Used by the bulk test and the `repose` example.

use crate::domain::Aabb;
use crate::error::DemError;
use crate::factory::{FactorySpec, Region};
use crate::material::{InteractionPair, Material};
use crate::size_dist::SizeDistribution;
use crate::tool::{Tool, ToolShape};
use crate::world::{TimeStep, World, WorldBuilder};

/// The case: sphere and plate sizes, material and friction, poured count and times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReposeCase {
    /// Sphere radius [m] (5 % normal spread).
    pub radius: f64,
    /// Plate radius [m].
    pub plate_radius: f64,
    /// Spheres poured.
    pub count: u64,
    /// Sliding friction (soil–soil and soil–plate) [1].
    pub friction: f64,
    /// Rolling friction (CDT) [1].
    pub rolling_friction: f64,
    /// Restitution [1].
    pub restitution: f64,
    /// Pouring time [s].
    pub pour_time: f64,
    /// Settling time after the pour [s].
    pub settle_time: f64,
}

impl Default for ReposeCase {
    fn default() -> Self {
        Self {
            radius: 0.003,
            plate_radius: 0.04,
            count: 700,
            friction: 0.5,
            rolling_friction: 0.1,
            restitution: 0.3,
            pour_time: 0.7,
            settle_time: 0.5,
        }
    }
}

/// Result of a repose run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReposeResult {
    /// Angle of repose [deg].
    pub angle_deg: f64,
    /// Spheres left on the plate.
    pub on_plate: usize,
    /// Heap height at the centre (highest top within one diameter of the axis) [m].
    pub height: f64,
}

/// Run the case.
pub fn run(case: &ReposeCase) -> Result<ReposeResult, DemError> {
    let soil = Material { density: 2500.0, youngs_modulus: 5e6, poisson: 0.3 };
    let steel = Material { density: 7850.0, youngs_modulus: 2e11, poisson: 0.3 };
    let mut b = WorldBuilder::new();
    let s = b.add_material("soil", soil)?;
    let p = b.add_material("plate", steel)?;
    let pair = InteractionPair {
        restitution: case.restitution,
        friction: case.friction,
        rolling_friction: case.rolling_friction,
    };
    b.set_interaction(s, s, pair)?;
    // A rough base: the first layer sticks to the plate (as glued grains would hold it), so
    // the heap's slope is set by the soil–soil contacts.
    b.set_interaction(s, p, InteractionPair { restitution: case.restitution, friction: 1.0, rolling_friction: 0.5 })?;
    // Disc: cylinder axis (local y) turned to z; top face at z = 0.
    let h = 0.005;
    let q = std::f64::consts::FRAC_1_SQRT_2;
    b.add_tool(Tool::new(
        "plate",
        ToolShape::Cylinder { radius: case.plate_radius, half_length: h },
        p,
        [0.0, 0.0, -h],
        [q, q, 0.0, 0.0],
    )?);
    let r = case.radius;
    let mut f = FactorySpec::spheres(
        "pour",
        Region::Cylinder { base: [0.0, 0.0, 0.6 * case.plate_radius], radius: 5.0 * r, height: 30.0 * r },
        r,
        case.count,
        s,
    );
    f.size = SizeDistribution::Normal { mean: r, std_dev: 0.05 * r };
    f.rate = Some(case.count as f64 / case.pour_time);
    f.velocity = [0.0, 0.0, -0.3];
    f.interval = 0.01;
    b.add_factory(f);
    let l = 4.0 * case.plate_radius;
    b.domain(Aabb::new([-l, -l, -0.02], [l, l, 1.0])).time_step(TimeStep::FractionOfRayleigh(0.25));
    let mut w = b.build()?;
    w.advance(case.pour_time + case.settle_time)?;
    Ok(measure(&w, case))
}

fn measure(w: &World, case: &ReposeCase) -> ReposeResult {
    let p = w.particles();
    let d = 2.0 * case.radius;
    let nb = (case.plate_radius / d).ceil() as usize;
    let mut top = vec![f64::NEG_INFINITY; nb];
    let mut on_plate = 0;
    for i in 0..p.len() {
        let x = p.positions()[i];
        let rho = x.x.hypot(x.y);
        if x.z > -case.radius && rho < case.plate_radius {
            on_plate += 1;
            let k = ((rho / d) as usize).min(nb - 1);
            top[k] = top[k].max(x.z + p.radii()[i]);
        }
    }
    let (mut n, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (k, &t) in top.iter().enumerate() {
        let rho = (k as f64 + 0.5) * d;
        if t.is_finite() && rho >= 0.25 * case.plate_radius && rho <= 0.85 * case.plate_radius {
            n += 1.0;
            sx += rho;
            sy += t;
            sxx += rho * rho;
            sxy += rho * t;
        }
    }
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    ReposeResult { angle_deg: (-slope).atan().to_degrees(), on_plate, height: top[0].max(0.0) }
}
