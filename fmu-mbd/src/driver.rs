//! Joint drivers: a prescribed joint coordinate s(t) [m or rad] as a rheonomic constraint, given
//! either as a position function s(t) = f(t) or as a velocity function ṡ(t) = scale · f(t)
//! integrated exactly, s(t) = s_ref + scale · (F(t) − F(t_ref)) with F' = f (so a run-time change
//! of the scale keeps s continuous).
//!
//! Motion functions f(t) (Adams/Solver definitions; Δ = (t − t0)/(t1 − t0) clamped to [0, 1]):
//! - constant: f = h;
//! - ramp: f = h0 + (h1 − h0) Δ (linear between t0 and t1, held outside: a velocity ramp is a
//!   uniform acceleration);
//! - STEP: f = h0 + (h1 − h0) Δ² (3 − 2Δ) (cubic, slope zero at both ends);
//! - STEP5: f = h0 + (h1 − h0) Δ³ (10 − 15Δ + 6Δ²) (quintic, slope and curvature zero at both ends);
//! - table: a [`Curve`] through (t_k, f_k), linear or cubic, held or extended linearly outside;
//! - road: f = h(s0 + v t), a road profile (see `road`) passed at speed v (position drivers: the
//!   base motion of a shaker rig).
//!
//! The legacy driver of the model format (`driver = { speed, ramp }`) is a velocity driver with
//! f = STEP5(t, t0, 0, t1, 1) (or f = 1 without a ramp) and scale = speed.

use crate::curve::Curve;
use crate::road::Profile;

/// Adams STEP5(x, x0, h0, x1, h1) = h0 + (h1 − h0) Δ³ (10 − 15Δ + 6Δ²), Δ = (x − x0)/(x1 − x0)
/// clamped to [0, 1].
pub fn step5(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    h0 + (h1 - h0) * Shape::Step5.value(((x - x0) / (x1 - x0)).clamp(0.0, 1.0))
}

/// Adams STEP(x, x0, h0, x1, h1) = h0 + (h1 − h0) Δ² (3 − 2Δ), Δ clamped to [0, 1].
pub fn step(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    h0 + (h1 - h0) * Shape::Step.value(((x - x0) / (x1 - x0)).clamp(0.0, 1.0))
}

/// The transition shape of a ramp, STEP or STEP5 on Δ ∈ [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// Δ.
    Linear,
    /// Δ² (3 − 2Δ).
    Step,
    /// Δ³ (10 − 15Δ + 6Δ²).
    Step5,
}

impl Shape {
    fn value(self, d: f64) -> f64 {
        match self {
            Self::Linear => d,
            Self::Step => d * d * (3.0 - 2.0 * d),
            Self::Step5 => d * d * d * (10.0 + d * (-15.0 + 6.0 * d)),
        }
    }

    /// First and second derivatives with respect to Δ.
    fn derivs(self, d: f64) -> (f64, f64) {
        match self {
            Self::Linear => (1.0, 0.0),
            Self::Step => (6.0 * d * (1.0 - d), 6.0 - 12.0 * d),
            Self::Step5 => (30.0 * d * d * (1.0 - d) * (1.0 - d), 60.0 * d * (1.0 - d) * (1.0 - 2.0 * d)),
        }
    }

    /// ∫₀^Δ shape (equal to ½ at Δ = 1 for all three).
    fn integral(self, d: f64) -> f64 {
        match self {
            Self::Linear => 0.5 * d * d,
            Self::Step => d * d * d * (1.0 - 0.5 * d),
            Self::Step5 => d * d * d * d * (2.5 + d * (-3.0 + d)),
        }
    }
}

/// A motion function f(t).
#[derive(Clone, Debug, PartialEq)]
pub enum MotionFn {
    /// f = value.
    Constant(f64),
    /// From h0 at t0 to h1 at t1 [s] by the shape, held outside.
    Transition {
        /// Shape of the transition.
        shape: Shape,
        /// Start and end times [s], t1 > t0.
        t: (f64, f64),
        /// Values before and after [m, rad, m/s or rad/s].
        h: (f64, f64),
    },
    /// A table of (t [s], f).
    Table(Curve),
    /// A road profile passed at constant speed: f = h(offset + speed · t) [m] (position drivers
    /// only: a shaker-rig base motion).
    Road {
        /// The profile h(s).
        profile: Profile,
        /// Travel speed [m/s].
        speed: f64,
        /// Travel distance at t = 0 [m].
        offset: f64,
    },
}

impl MotionFn {
    /// f(t), ḟ(t), f̈(t).
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        match self {
            Self::Constant(v) => (*v, 0.0, 0.0),
            Self::Transition { shape, t: (t0, t1), h: (h0, h1) } => {
                if t <= *t0 {
                    (*h0, 0.0, 0.0)
                } else if t >= *t1 {
                    (*h1, 0.0, 0.0)
                } else {
                    let w = t1 - t0;
                    let d = (t - t0) / w;
                    let (s1, s2) = shape.derivs(d);
                    (h0 + (h1 - h0) * shape.value(d), (h1 - h0) * s1 / w, (h1 - h0) * s2 / (w * w))
                }
            }
            Self::Table(c) => c.eval(t),
            Self::Road { profile, speed, offset } => {
                let (h, d, dd) = profile.eval2(offset + speed * t);
                (h, d * speed, dd * speed * speed)
            }
        }
    }

    /// An antiderivative F(t) with F' = f (continuous for all t).
    pub fn antiderivative(&self, t: f64) -> f64 {
        match self {
            Self::Constant(v) => v * t,
            Self::Transition { shape, t: (t0, t1), h: (h0, h1) } => {
                let w = t1 - t0;
                let base = h0 * (t - t0);
                if t <= *t0 {
                    base
                } else if t >= *t1 {
                    base + (h1 - h0) * (0.5 * w + (t - t1))
                } else {
                    base + (h1 - h0) * w * shape.integral((t - t0) / w)
                }
            }
            Self::Table(c) => c.integral(t),
            // Not used (road drivers prescribe positions): Simpson's rule over [0, t].
            Self::Road { .. } => {
                let n = 256;
                let w = t / n as f64;
                (0..=n)
                    .map(|k| {
                        let c = if k == 0 || k == n {
                            1.0
                        } else if k % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                        c * self.eval(k as f64 * w).0
                    })
                    .sum::<f64>()
                    * w
                    / 3.0
            }
        }
    }
}

/// What a driver prescribes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Prescribed {
    /// The joint coordinate s(t) = f(t) [m or rad].
    Position,
    /// Its rate ṡ(t) = scale · f(t) [m/s or rad/s].
    Velocity,
}

/// Prescribed motion of a joint coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct Driver {
    /// The motion function.
    pub motion: MotionFn,
    /// Whether f is the position or the velocity.
    pub of: Prescribed,
    /// Multiplier of a velocity function (the legacy driver's speed [m/s or rad/s]; 1 by
    /// default for the other velocity drivers); 1 for position drivers.
    pub scale: f64,
    /// Velocity drivers: joint coordinate at the start time [m or rad]; `None`: as measured at
    /// the given initial poses.
    pub initial: Option<f64>,
    /// Written in the legacy form `{ speed, ramp }` (its parameter is `NAME.speed`).
    pub legacy: bool,
}

impl Driver {
    /// The legacy driver: constant speed [m/s or rad/s] reached from 0 by STEP5 over `ramp` [s].
    pub fn constant_speed(speed: f64, ramp: Option<(f64, f64)>, initial: Option<f64>) -> Self {
        let motion = match ramp {
            None => MotionFn::Constant(1.0),
            Some(t) => MotionFn::Transition { shape: Shape::Step5, t, h: (0.0, 1.0) },
        };
        Self { motion, of: Prescribed::Velocity, scale: speed, initial, legacy: true }
    }

    /// Target coordinate s(t) and its rate ṡ(t), for a velocity driver re-based at (t_ref, s_ref).
    pub fn target(&self, t: f64, s_ref: f64, t_ref: f64) -> (f64, f64) {
        match self.of {
            Prescribed::Position => {
                let (f, d, _) = self.motion.eval(t);
                (f, d)
            }
            Prescribed::Velocity => {
                let g = self.motion.antiderivative(t) - self.motion.antiderivative(t_ref);
                (s_ref + self.scale * g, self.scale * self.motion.eval(t).0)
            }
        }
    }

    /// Prescribed acceleration s̈(t) [m/s2 or rad/s2].
    pub fn acceleration(&self, t: f64) -> f64 {
        match self.of {
            Prescribed::Position => self.motion.eval(t).2,
            Prescribed::Velocity => self.scale * self.motion.eval(t).1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{Extrapolation, Interpolation};

    #[test]
    fn shapes_match_adams_and_integrate_exactly() {
        assert_eq!(step5(0.5, 0.0, 0.0, 1.0, 2.0), 1.0);
        assert_eq!(step(0.25, 0.0, 0.0, 1.0, 1.0), 0.15625);
        assert_eq!(step(2.0, 0.0, 1.0, 1.0, 3.0), 3.0);
        for shape in [Shape::Linear, Shape::Step, Shape::Step5] {
            let f = MotionFn::Transition { shape, t: (1.0, 3.0), h: (0.5, 2.0) };
            let n = 40_000;
            let h = 5.0 / n as f64;
            let integral: f64 = (0..n).map(|k| f.eval((k as f64 + 0.5) * h).0 * h).sum();
            assert!((integral - (f.antiderivative(5.0) - f.antiderivative(0.0))).abs() < 1e-8, "{shape:?}");
            for t in [1.3, 2.0, 2.9] {
                let (a, b) = (f.eval(t + 1e-6), f.eval(t - 1e-6));
                assert!(((a.0 - b.0) / 2e-6 - f.eval(t).1).abs() < 1e-6, "{shape:?} slope");
                assert!(((a.1 - b.1) / 2e-6 - f.eval(t).2).abs() < 1e-4, "{shape:?} curvature");
            }
        }
    }

    #[test]
    fn legacy_profile_is_the_step5_velocity() {
        let d = Driver::constant_speed(2.0, Some((1.0, 3.0)), None);
        let (s, v) = d.target(4.0, 0.0, 0.0);
        assert!((s - 2.0 * 2.0).abs() < 1e-14 && v == 2.0);
        let (s, _) = d.target(0.5, 0.1, 0.0);
        assert_eq!(s, 0.1);
    }

    #[test]
    fn table_velocity_driver_integrates_the_trapezoids() {
        let c =
            Curve::new(vec![0.0, 0.6, 0.7], vec![0.0, 0.0, 1.25], Interpolation::Linear, Extrapolation::Hold).unwrap();
        let d =
            Driver { motion: MotionFn::Table(c), of: Prescribed::Velocity, scale: 1.0, initial: None, legacy: false };
        let (s, v) = d.target(1.0, 0.0, 0.0);
        assert!((s - (0.0625 + 0.375)).abs() < 1e-14 && v == 1.25);
    }
}
