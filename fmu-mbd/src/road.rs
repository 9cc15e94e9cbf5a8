//! Road and terrain profiles: the surface height h(s) [m] and slope h'(s) over the travel
//! distance s [m], for the ground excitation of wheels (see `force::RoadContact`). Three kinds:
//!
//! - table: (s_k, h_k) through a natural cubic spline (C²), the end heights held outside;
//! - harmonic: h = A sin(2π s/λ + φ) (a single unevenness wave, for frequency sweeps);
//! - ISO 8608 random road of class A … H: displacement PSD (one-sided, in cycles/m)
//!
//! ```text
//!   G_d(n) = G_d(n0) (n/n0)^(−w),   n0 = 0.1 cycles/m,   w = 2,
//!   G_d(n0) = 16·4^k × 10⁻⁶ m³ for class k = 0 (A) … 7 (H)   (the class means of ISO 8608:2016)
//! ```
//!
//! generated as a sum of cosines over the band [n_lo, n_hi] on the frequency grid n_i = i/L of
//! a profile length L (Cebon, Handbook of Vehicle–Road Interaction, 1999, §4; Shinozuka's
//! spectral representation):
//!
//! ```text
//!   h(s) = Σ_i A_i cos(2π n_i s + φ_i),   A_i = √(2 G_d(n_i) Δn),   Δn = 1/L,
//! ```
//!
//! with phases φ_i uniform on [0, 2π) drawn from a seed (SplitMix64, so the profile is the same
//! bits on every machine), and variance Σ A_i²/2 → ∫ G_d dn = G_d(n0) n0² (1/n_lo − 1/n_hi).
//! The sum is evaluated on a grid of N = 2^m points (spacing L/N ≤ 1/(16 n_hi)) by an inverse
//! FFT, height and slope both exact there, and interpolated between grid points by cubic
//! Hermite segments (C¹; error below (π/8)⁴/384 ≈ 6e-5 of the shortest wave's amplitude);
//! the profile repeats with period L.

use std::f64::consts::TAU;

use nalgebra::Complex;

use crate::curve::{Curve, Extrapolation, Interpolation};

/// Reference spatial frequency of ISO 8608 [cycles/m].
pub(crate) const ISO_N0: f64 = 0.1;
/// Waviness exponent of ISO 8608.
pub(crate) const ISO_WAVINESS: f64 = 2.0;

/// G_d(n0) [m³] of ISO 8608 class `k` (0 = A … 7 = H): 16·4^k × 10⁻⁶.
pub fn iso8608_gd0(k: usize) -> f64 {
    16e-6 * 4f64.powi(k as i32)
}

/// The class index 0 … 7 of a class letter A … H.
pub fn iso8608_class(letter: &str) -> Option<usize> {
    ["A", "B", "C", "D", "E", "F", "G", "H"].iter().position(|c| c.eq_ignore_ascii_case(letter))
}

/// The ISO 8608 displacement PSD G_d(n) [m³] of class `k` at spatial frequency n [cycles/m].
pub fn iso8608_psd(k: usize, n: f64) -> f64 {
    iso8608_gd0(k) * (n / ISO_N0).powf(-ISO_WAVINESS)
}

/// The settings of an ISO 8608 random profile.
#[derive(Clone, Debug, PartialEq)]
pub struct IsoSpec {
    /// Class index 0 (A) … 7 (H).
    pub class: usize,
    /// Seed of the phases.
    pub seed: u64,
    /// Band of spatial frequencies [cycles/m], 0 < n_lo < n_hi.
    pub band: (f64, f64),
    /// Profile length L [m] (the period; also sets Δn = 1/L).
    pub length: f64,
}

/// A profile's kind and data.
#[derive(Clone, Debug, PartialEq)]
pub enum ProfileKind {
    /// A table through a natural cubic spline.
    Table(Curve),
    /// A sin(2π s/λ + φ).
    Harmonic {
        /// Amplitude A [m].
        amplitude: f64,
        /// Wavelength λ [m], > 0.
        wavelength: f64,
        /// Phase φ [rad].
        phase: f64,
    },
    /// ISO 8608 random profile on its grid.
    Iso {
        /// Its settings.
        spec: IsoSpec,
        /// Grid spacing [m].
        ds: f64,
        /// Heights at the grid points [m].
        h: Vec<f64>,
        /// Slopes at the grid points [-].
        dh: Vec<f64>,
    },
}

/// A road profile h(s).
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// Kind and data.
    pub kind: ProfileKind,
}

/// SplitMix64 (Steele, Lea & Flood 2014): the next 64-bit output of state `x`.
fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// In-place radix-2 FFT with the sign `sign` of the exponent (+1: inverse, unscaled); the
/// length must be a power of two.
pub fn fft(a: &mut [Complex<f64>], sign: f64) {
    let n = a.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            a.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = sign * TAU / len as f64;
        let wl = Complex::new(ang.cos(), ang.sin());
        for start in (0..n).step_by(len) {
            let mut w = Complex::new(1.0, 0.0);
            for k in 0..len / 2 {
                let u = a[start + k];
                let v = a[start + k + len / 2] * w;
                a[start + k] = u + v;
                a[start + k + len / 2] = u - v;
                w *= wl;
            }
        }
        len <<= 1;
    }
}

impl Profile {
    /// A table (s [m], h [m]) through a natural cubic spline, the end heights held outside.
    pub fn table(points: &[[f64; 2]]) -> Result<Self, String> {
        let (s, h) = points.iter().map(|p| (p[0], p[1])).unzip();
        Ok(Self { kind: ProfileKind::Table(Curve::new(s, h, Interpolation::Cubic, Extrapolation::Hold)?) })
    }

    /// A sine wave of amplitude [m], wavelength [m] and phase [rad].
    pub fn harmonic(amplitude: f64, wavelength: f64, phase: f64) -> Result<Self, String> {
        if !(amplitude.is_finite() && phase.is_finite()) {
            return Err("amplitude and phase must be finite".into());
        }
        if !(wavelength.is_finite() && wavelength > 0.0) {
            return Err(format!("wavelength {wavelength} must be finite and > 0 [m]"));
        }
        Ok(Self { kind: ProfileKind::Harmonic { amplitude, wavelength, phase } })
    }

    /// An ISO 8608 random profile (see the module header).
    pub fn iso8608(spec: IsoSpec) -> Result<Self, String> {
        let (lo, hi) = spec.band;
        if spec.class > 7 {
            return Err(format!("class index {} is not one of A … H", spec.class));
        }
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
            return Err(format!("band [{lo}, {hi}] must satisfy 0 < n_lo < n_hi [cycles/m]"));
        }
        let length = spec.length;
        if !(length.is_finite() && length > 0.0) {
            return Err(format!("length {length} must be finite and > 0 [m]"));
        }
        let (i_lo, i_hi) = ((lo * length).ceil() as usize, (hi * length).floor() as usize);
        if i_hi < i_lo.max(1) {
            return Err(format!(
                "the band [{lo}, {hi}] cycles/m holds no multiple of 1/length = {} cycles/m",
                1.0 / length
            ));
        }
        let need = (16.0 * hi * length).ceil().max(2.0 * i_hi as f64 + 2.0);
        if need > (1u64 << 24) as f64 {
            return Err(format!("length × n_hi = {} needs more than 2^24 grid points", length * hi));
        }
        let n = (need as usize).next_power_of_two();
        let mut state = spec.seed;
        let dn = 1.0 / length;
        let mut x = vec![Complex::new(0.0, 0.0); n];
        let mut y = vec![Complex::new(0.0, 0.0); n];
        for i in i_lo.max(1)..=i_hi {
            let phase = TAU * (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
            let ni = i as f64 * dn;
            let a = (2.0 * iso8608_psd(spec.class, ni) * dn).sqrt();
            x[i] = Complex::from_polar(a, phase);
            y[i] = x[i] * Complex::new(0.0, TAU * ni);
        }
        fft(&mut x, 1.0);
        fft(&mut y, 1.0);
        let h = x.iter().map(|c| c.re).collect();
        let dh = y.iter().map(|c| c.re).collect();
        Ok(Self { kind: ProfileKind::Iso { ds: length / n as f64, h, dh, spec } })
    }

    /// Height h(s) [m] and slope dh/ds [-] at travel distance s [m].
    pub fn eval(&self, s: f64) -> (f64, f64) {
        let (h, d, _) = self.eval2(s);
        (h, d)
    }

    /// Height h(s) [m], slope [-] and curvature d²h/ds² [1/m] (piecewise linear between the
    /// grid points of an ISO profile).
    pub fn eval2(&self, s: f64) -> (f64, f64, f64) {
        match &self.kind {
            ProfileKind::Table(c) => c.eval(s),
            ProfileKind::Harmonic { amplitude, wavelength, phase } => {
                let k = TAU / wavelength;
                let (sn, cs) = (k * s + phase).sin_cos();
                (amplitude * sn, amplitude * k * cs, -amplitude * k * k * sn)
            }
            ProfileKind::Iso { spec, ds, h, dh } => {
                let n = h.len();
                let u = s.rem_euclid(spec.length) / ds;
                let k = (u.floor() as usize).min(n - 1);
                let t = (u - k as f64).clamp(0.0, 1.0);
                let k1 = (k + 1) % n;
                let (h0, h1, m0, m1) = (h[k], h[k1], dh[k] * ds, dh[k1] * ds);
                // Cubic Hermite basis on t ∈ [0, 1].
                let t2 = t * t;
                let t3 = t2 * t;
                let v = (2.0 * t3 - 3.0 * t2 + 1.0) * h0
                    + (t3 - 2.0 * t2 + t) * m0
                    + (-2.0 * t3 + 3.0 * t2) * h1
                    + (t3 - t2) * m1;
                let d = (6.0 * t2 - 6.0 * t) * h0
                    + (3.0 * t2 - 4.0 * t + 1.0) * m0
                    + (-6.0 * t2 + 6.0 * t) * h1
                    + (3.0 * t2 - 2.0 * t) * m1;
                let dd = (12.0 * t - 6.0) * h0 + (6.0 * t - 4.0) * m0 + (6.0 - 12.0 * t) * h1 + (6.0 * t - 2.0) * m1;
                (v, d / ds, dd / (ds * ds))
            }
        }
    }

    /// The variance of an ISO 8608 profile over its band as generated, Σ A_i²/2 [m²] (None for
    /// other kinds), and the analytic ∫ G_d dn over the band.
    pub fn iso_variance(&self) -> Option<(f64, f64)> {
        let ProfileKind::Iso { spec, .. } = &self.kind else { return None };
        let (lo, hi) = spec.band;
        let dn = 1.0 / spec.length;
        let (i_lo, i_hi) = ((lo * spec.length).ceil() as usize, (hi * spec.length).floor() as usize);
        let generated = (i_lo.max(1)..=i_hi).map(|i| iso8608_psd(spec.class, i as f64 * dn) * dn).sum();
        let analytic = iso8608_gd0(spec.class) * ISO_N0 * ISO_N0 * (1.0 / lo - 1.0 / hi);
        Some((generated, analytic))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fft_matches_the_direct_sum() {
        let n = 16;
        let a: Vec<Complex<f64>> = (0..n).map(|k| Complex::new((k as f64 * 0.7).sin(), (k as f64).cos())).collect();
        let mut f = a.clone();
        fft(&mut f, 1.0);
        for (j, fj) in f.iter().enumerate() {
            let direct: Complex<f64> =
                a.iter().enumerate().map(|(k, x)| x * Complex::from_polar(1.0, TAU * (j * k) as f64 / n as f64)).sum();
            assert!((fj - direct).norm() < 1e-12, "bin {j}");
        }
    }

    #[test]
    fn iso_profile_matches_its_cosine_sum_between_grid_points_and_repeats() {
        let spec = IsoSpec { class: 2, seed: 7, band: (0.05, 2.0), length: 64.0 };
        let p = Profile::iso8608(spec.clone()).unwrap();
        // Direct sum with the same phases.
        let mut state = spec.seed;
        let terms: Vec<(f64, f64, f64)> = ((0.05f64 * 64.0).ceil() as usize..=(2.0f64 * 64.0).floor() as usize)
            .map(|i| {
                let phase = TAU * (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
                let n = i as f64 / 64.0;
                ((2.0 * iso8608_psd(2, n) / 64.0).sqrt(), n, phase)
            })
            .collect();
        let amp = terms.iter().map(|t| t.0).fold(0.0, f64::max);
        for k in 0..200 {
            let s = k as f64 * 0.3137;
            let h: f64 = terms.iter().map(|(a, n, ph)| a * (TAU * n * s + ph).cos()).sum();
            let d: f64 = terms.iter().map(|(a, n, ph)| -a * TAU * n * (TAU * n * s + ph).sin()).sum();
            let (ph, pd) = p.eval(s);
            assert!((ph - h).abs() < 1e-3 * amp, "height at {s}: {ph} vs {h}");
            assert!((pd - d).abs() < 2e-2 * amp * TAU * 2.0, "slope at {s}: {pd} vs {d}");
            assert!((p.eval(s + 64.0).0 - ph).abs() < 1e-12 && (p.eval(s - 128.0).0 - ph).abs() < 1e-12);
        }
        let again = Profile::iso8608(spec.clone()).unwrap();
        assert_eq!(again, p);
        let other = Profile::iso8608(IsoSpec { seed: 8, ..spec }).unwrap();
        assert!((other.eval(3.0).0 - p.eval(3.0).0).abs() > 0.0);
    }
}
