//! Ground excitation: road contacts under a wheel.
//! - ISO 8608 random profiles: the class values G_d(n0) of the standard (A 16 … H 262144 × 10⁻⁶
//!   m³ at n0 = 0.1 cycles/m); the generated profile's variance over its band against
//!   ∫ G_d dn = G_d(n0) n0² (1/n_lo − 1/n_hi); its PSD estimated by Welch's method (Hann
//!   windows, 50 % overlap) in octave bands against the band means of G_d(n0) (n/n0)^−2, within
//!   the statistical scatter of the estimate, and the waviness fitted from them.
//! - A 10 kg mass guided vertically on a contact spring-damper (k = 4e4 N/m, c = 200 N s/m)
//!   over a harmonic road (A = 5 mm, λ = 0.6 m) at 5 m/s: after the transient the motion is the
//!   base-excitation steady state z = z_eq + Im(H A e^{iωt}), H = (k + icω)/(k − mω² + icω),
//!   ω = 2π v/λ — with the travel distance from speed × time and from a cart driven along x.
//! - A table profile (cubic spline) at rest: static equilibrium z = h(s) + z_free − m g/k; with
//!   lift-off the contact force never pulls.

use fmu_mbd::road::{fft, iso8608_gd0, iso8608_psd, IsoSpec, Profile};
use fmu_mbd::{Model, System};
use nalgebra::Complex;

#[test]
fn iso8608_class_values_are_the_standards() {
    let table = [16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0];
    for (k, g) in table.iter().enumerate() {
        assert!((iso8608_gd0(k) - g * 1e-6).abs() < 1e-18, "class {k}");
        assert!((iso8608_psd(k, 0.2) - g * 1e-6 / 4.0).abs() < 1e-18, "waviness 2, class {k}");
    }
}

#[test]
fn iso8608_profile_has_the_class_psd() {
    let (lo, hi, length) = (0.011, 2.83, 4096.0);
    for (class, seed) in [(2usize, 1u64), (4, 2024)] {
        let p = Profile::iso8608(IsoSpec { class, seed, band: (lo, hi), length }).unwrap();
        // Samples every 0.1 m (Nyquist 5 cycles/m) over one period.
        let ds = 0.1;
        let m = (length / ds) as usize;
        let x: Vec<f64> = (0..m).map(|k| p.eval(k as f64 * ds).0).collect();
        let mean = x.iter().sum::<f64>() / m as f64;
        let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / m as f64;
        let analytic = iso8608_gd0(class) * 0.01 * (1.0 / lo - 1.0 / hi);
        assert!((var / analytic - 1.0).abs() < 0.02, "class {class}: variance {var} vs {analytic}");
        // Welch: segments of 4096 samples (409.6 m), Hann window, 50 % overlap.
        let ns = 4096;
        let w: Vec<f64> = (0..ns).map(|k| 0.5 * (1.0 - (std::f64::consts::TAU * k as f64 / ns as f64).cos())).collect();
        let u = w.iter().map(|v| v * v).sum::<f64>();
        let mut psd = vec![0.0; ns / 2];
        let mut segments = 0;
        let mut start = 0;
        while start + ns <= m {
            let mut a: Vec<Complex<f64>> = (0..ns).map(|k| Complex::new(w[k] * (x[start + k] - mean), 0.0)).collect();
            fft(&mut a, -1.0);
            for j in 1..ns / 2 {
                psd[j] += 2.0 * a[j].norm_sqr() * ds / u;
            }
            segments += 1;
            start += ns / 2;
        }
        let dn = 1.0 / (ns as f64 * ds);
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        let mut band = 0.02;
        while 2.0 * band <= hi {
            let bins: Vec<usize> =
                (1..ns / 2).filter(|&j| j as f64 * dn >= band && (j as f64 * dn) < 2.0 * band).collect();
            let est = bins.iter().map(|&j| psd[j]).sum::<f64>() / (bins.len() * segments) as f64;
            // Band mean of G_d over [band, 2 band).
            let exact = iso8608_gd0(class) * 0.01 * (1.0 / band - 0.5 / band) / band;
            // Scatter of the band mean: about 1/√(bins · segments / 2) (overlapping Hann); 3σ.
            let tol = 3.0 / ((bins.len() * segments) as f64 / 2.0).sqrt();
            eprintln!(
                "ISO 8608 class {}: band [{band:.3}, {:.3}) cycles/m, {} bins x {segments}: G {est:.3e} vs {exact:.3e} m3 ({:+.1} %, tolerance {:.0} %)",
                (b'A' + class as u8) as char,
                2.0 * band,
                bins.len(),
                100.0 * (est / exact - 1.0),
                100.0 * tol
            );
            assert!((est / exact - 1.0).abs() < tol, "band {band}: {est} vs {exact}");
            xs.push(band.ln());
            ys.push(est.ln());
            band *= 2.0;
        }
        let (mx, my) = (xs.iter().sum::<f64>() / xs.len() as f64, ys.iter().sum::<f64>() / ys.len() as f64);
        let slope = xs.iter().zip(&ys).map(|(a, b)| (a - mx) * (b - my)).sum::<f64>()
            / xs.iter().map(|a| (a - mx) * (a - mx)).sum::<f64>();
        eprintln!("ISO 8608 class {class}: variance {var:.4e} vs {analytic:.4e} m2, waviness {:.3}", -slope);
        assert!((-slope - 2.0).abs() < 0.1, "waviness {}", -slope);
    }
}

fn guided_mass(road: &str, cart: bool) -> String {
    let base = r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "wheel"
mass = 10.0
inertia = [0.1, 0.1, 0.1]
position = [0.0, 0.0, 0.3]
"#;
    if cart {
        format!(
            r#"{base}velocity = [5.0, 0.0, 0.0]
[[body]]
name = "cart"
mass = 50.0
inertia = [1.0, 1.0, 1.0]
position = [0.0, 0.0, 0.3]
velocity = [5.0, 0.0, 0.0]
  [[body.marker]]
  name = "slide"
  z_axis = [1.0, 0.0, 0.0]
[[marker]]
name = "rail"
body = "ground"
position = [0.0, 0.0, 0.3]
z_axis = [1.0, 0.0, 0.0]
[[joint]]
name = "drive"
type = "prismatic"
i = "ground.rail"
j = "cart.slide"
driver = {{ speed = 5.0 }}
[[joint]]
name = "guide"
type = "prismatic"
i = "cart"
j = "wheel"
[[road]]
travel = "cart"
{road}
"#
        )
    } else {
        format!(
            "{base}[[joint]]\nname = \"guide\"\ntype = \"prismatic\"\ni = \"ground\"\nj = \"wheel\"\n[[road]]\nspeed = 5.0\n{road}\n"
        )
    }
}

const HARMONIC: &str = "name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 200.0\nfree_height = 0.3\nprofile = { type = \"harmonic\", amplitude = 0.005, wavelength = 0.6 }\n";

#[test]
fn mass_on_a_harmonic_road_follows_the_base_excitation_steady_state() {
    let (m, k, c, a, v, lambda, g): (f64, f64, f64, f64, f64, f64, f64) = (10.0, 4e4, 200.0, 0.005, 5.0, 0.6, 9.81);
    let w = std::f64::consts::TAU * v / lambda;
    let h = Complex::new(k, c * w) / Complex::new(k - m * w * w, c * w);
    let z_eq = 0.3 - m * g / k;
    // Travel by speed, by a driven cart, and by speed with the energy-consistent option (whose
    // balance counts the work the moving profile does through the contact).
    for (cart, consistent) in [(false, false), (true, false), (false, true)] {
        let mut text = guided_mass(&format!("{HARMONIC}lift_off = false\n"), cart);
        if consistent {
            text.push_str("\n[solver]\nenergy_consistent = true\n");
        }
        let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
        let (wheel, road) = (sys.body_index("wheel").unwrap(), sys.road_index("road").unwrap());
        let mut err: f64 = 0.0;
        let mut amp: f64 = 0.0;
        for step in 1..=2000 {
            sys.advance(1e-3).unwrap();
            let t = sys.time();
            assert!((sys.road_distance(road) - v * t).abs() < 1e-9, "distance {} at {t}", sys.road_distance(road));
            if step > 1500 {
                let z = sys.body_pose(wheel).0[2];
                let ss = z_eq + (h * Complex::from_polar(a, w * t)).im;
                err = err.max((z - ss).abs());
                amp = amp.max((z - z_eq).abs());
            }
        }
        eprintln!(
            "harmonic road (travel by {}{}): |H| = {:.4}, amplitude {amp:.4e} m vs {:.4e} m, max |z − z_ss| = {err:.2e} m",
            if cart { "cart" } else { "speed" },
            if consistent { ", energy-consistent" } else { "" },
            h.norm(),
            h.norm() * a
        );
        assert!(err < 0.01 * h.norm() * a, "steady state off by {err} m (amplitude {})", h.norm() * a);
    }
}

#[test]
fn table_road_at_rest_and_lift_off() {
    let (m, k, g) = (10.0, 4e4, 9.81);
    let table = "name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 400.0\nfree_height = 0.3\noffset = 1.25\nprofile = { type = \"table\", points = [[0.0, 0.0], [1.0, 0.01], [2.0, 0.02], [3.0, 0.03]] }\n";
    let text = guided_mass(table, false).replace("speed = 5.0", "speed = 0.0");
    let mut sys = System::new(Model::from_toml_str(&text).unwrap()).unwrap();
    sys.advance(2.0).unwrap();
    let z = sys.body_pose(0).0[2];
    let expect = 0.0125 + 0.3 - m * g / k;
    assert!((z - expect).abs() < 1e-9, "rest height {z} vs {expect}");
    assert!((sys.road_force(0) - m * g).abs() < 1e-6, "contact force {}", sys.road_force(0));
    // With lift-off over the harmonic road (the dynamic force exceeds the weight): no pull.
    let mut sys = System::new(Model::from_toml_str(&guided_mass(HARMONIC, false)).unwrap()).unwrap();
    let mut airborne = 0;
    for _ in 0..2000 {
        sys.advance(1e-3).unwrap();
        let f = sys.road_force(0);
        assert!(f >= 0.0, "the road pulls: {f} N");
        airborne += usize::from(f == 0.0);
    }
    assert!(airborne > 0, "the wheel never left the road");
}

#[test]
fn road_errors_name_the_entry_and_field() {
    for (road, field, words) in [
        ("name = \"r\"\nat = \"wheel\"\nstiffness = 1.0\nprofile = { type = \"iso8608\", class = \"Q\" }\n", "class", "A … H"),
        ("name = \"r\"\nat = \"wheel\"\nstiffness = 1.0\nprofile = { type = \"bumpy\" }\n", "type", "iso8608"),
        ("name = \"r\"\nat = \"ground\"\nstiffness = 1.0\nprofile = { type = \"harmonic\", amplitude = 0.01, wavelength = 1.0 }\n", "at", "ground"),
        ("name = \"r\"\nat = \"wheel\"\nstiffness = -1.0\nprofile = { type = \"harmonic\", amplitude = 0.01, wavelength = 1.0 }\n", "stiffness", "≥ 0"),
        ("name = \"r\"\nat = \"wheel\"\nstiffness = 1.0\nprofile = { type = \"harmonic\", amplitude = 0.01, wavelength = 0.0 }\n", "wavelength", "> 0"),
        ("name = \"r\"\nat = \"wheel\"\nstiffness = 1.0\nprofile = { type = \"harmonic\", amplitude = 0.01, wavelength = 1.0, class = \"A\" }\n", "class", "harmonic"),
        ("name = \"r\"\nat = \"wheel\"\nstiffness = 1.0\ndirection = [0.0, 0.0, 1.0]\nprofile = { type = \"harmonic\", amplitude = 0.01, wavelength = 1.0 }\n", "direction", "horizontal"),
        ("name = \"r\"\nat = \"wheel\"\nstiffness = 1.0\nprofile = { type = \"iso8608\", class = \"B\", band = [2.0, 1.0] }\n", "band", "n_lo < n_hi"),
    ] {
        let e = Model::from_toml_str(&guided_mass(road, false)).unwrap_err().to_string();
        assert!(e.contains("road 'r'") && e.contains(field) && e.contains(words), "{road}: {e}");
    }
    let e =
        Model::from_toml_str(&guided_mass(HARMONIC, false).replace("speed = 5.0", "travel = \"wheel\"\nspeed = 5.0"))
            .unwrap_err()
            .to_string();
    assert!(e.contains("either travel"), "{e}");
}

#[test]
fn iso_road_parameters_sweep_class_and_seed() {
    let iso = "name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 200.0\nfree_height = 0.3\nprofile = { type = \"iso8608\", class = \"C\", seed = 3, length = 200.0 }\n";
    let mut model = Model::from_toml_str(&guided_mass(iso, false)).unwrap();
    let names: Vec<_> = model.param_names().into_iter().map(|p| (p.name, p.unit)).collect();
    for (n, u) in
        [("road.class", None), ("road.seed", None), ("road.speed", Some("m/s")), ("road.stiffness", Some("N/m"))]
    {
        assert!(names.contains(&(n.to_string(), u)), "{n} missing from {names:?}");
    }
    assert!(!model.is_tunable("road.class") && !model.is_tunable("road.seed") && model.is_tunable("road.damping"));
    assert_eq!(model.param("road.class").unwrap(), 3.0);
    let h_c = model.roads[0].profile.eval(17.0).0;
    model.set_param("road.class", 5.0).unwrap();
    // Class E has 4² times the PSD of class C: the same phases, 4 times the heights.
    assert!((model.roads[0].profile.eval(17.0).0 - 4.0 * h_c).abs() < 1e-12 * h_c.abs().max(1e-3));
    model.set_param("road.seed", 4.0).unwrap();
    assert!((model.roads[0].profile.eval(17.0).0 - 4.0 * h_c).abs() > 1e-6);
    assert!(model.set_param("road.class", 9.0).is_err() && model.set_param("road.seed", 1.5).is_err());
    model.set_param("road.speed", 2.0).unwrap();
    let mut sys = System::new(model).unwrap();
    sys.advance(0.5).unwrap();
    assert!((sys.road_distance(0) - 1.0).abs() < 1e-12);
}

/// The FMU exposes the excitation for sweeps: class, seed and speed as fixed parameters (set
/// before initialization), stiffness and damping tunable, the road height, force and distance
/// as outputs; the model description is generated from them.
#[test]
fn fmu_unit_has_the_road_variables() {
    use fmu_core::{Unit, Variability};
    use fmu_mbd::MbdUnit;
    let iso = "name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 200.0\nfree_height = 0.3\nprofile = { type = \"iso8608\", class = \"C\", seed = 3, length = 200.0 }\n";
    let mut u = MbdUnit::from_model(Model::from_toml_str(&guided_mass(iso, false)).unwrap()).unwrap();
    let var = |u: &MbdUnit, n: &str| u.variables().by_name(n).unwrap_or_else(|| panic!("no variable {n}")).clone();
    for (n, unit, variability) in [
        ("road.class", None, Variability::Fixed),
        ("road.seed", None, Variability::Fixed),
        ("road.speed", Some("m/s"), Variability::Fixed),
        ("road.offset", Some("m"), Variability::Fixed),
        ("road.stiffness", Some("N/m"), Variability::Tunable),
        ("road.damping", Some("N.s/m"), Variability::Tunable),
    ] {
        let v = var(&u, n);
        assert_eq!((v.unit, v.variability), (unit, variability), "{n}");
    }
    assert!(var(&u, "road.class").description.contains("ISO 8608"));
    for n in ["road.height", "road.force", "road.distance"] {
        assert_eq!(var(&u, n).causality, fmu_core::Causality::Output, "{n}");
    }
    let md = fmu_core::ModelDescription::generate(&MbdUnit::info(), u.variables()).to_xml();
    assert!(md.contains("name=\"road.class\""));
    u.set_real(var(&u, "road.speed").vr, 2.0).unwrap();
    u.set_real(var(&u, "road.class").vr, 4.0).unwrap();
    u.setup(0.0, None).unwrap();
    u.initialize().unwrap();
    for k in 0..10 {
        u.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert!((u.get_real(var(&u, "road.distance").vr).unwrap() - 0.2).abs() < 1e-12);
    let height = u.get_real(var(&u, "road.height").vr).unwrap();
    let sys = u.system().unwrap();
    assert_eq!(sys.model().param("road.class").unwrap(), 4.0);
    assert!((height - sys.model().roads[0].profile.eval(0.2).0).abs() < 1e-15);
}

/// A run over an ISO road, saved and restored (with a changed class restored back), continues
/// bit-identically.
#[test]
fn iso_road_state_restores_bit_identically() {
    let iso = "name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 200.0\nfree_height = 0.3\nprofile = { type = \"iso8608\", class = \"D\", seed = 11, length = 100.0 }\n";
    let mut sys = System::new(Model::from_toml_str(&guided_mass(iso, false)).unwrap()).unwrap();
    sys.advance(0.3).unwrap();
    let saved = sys.save_state().unwrap();
    sys.advance(0.2).unwrap();
    let a = sys.body_pose(0).0;
    sys.set_param("road.class", 6.0).unwrap();
    sys.restore_state(&saved).unwrap();
    assert_eq!(sys.model().param("road.class").unwrap(), 4.0);
    sys.advance(0.2).unwrap();
    let b = sys.body_pose(0).0;
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
}

/// The prescribed-motion form (a shaker rig): a base driven vertically by a road driver,
/// z_b = h(v t), carries the 10 kg mass on a spring-damper; the mass follows the same
/// base-excitation steady state as over the road contact.
#[test]
fn road_driver_shakes_the_base_like_the_analytic_steady_state() {
    let (m, k, c, a, v, lambda, g): (f64, f64, f64, f64, f64, f64, f64) = (10.0, 4e4, 200.0, 0.005, 5.0, 0.6, 9.81);
    let w = std::f64::consts::TAU * v / lambda;
    let h = Complex::new(k, c * w) / Complex::new(k - m * w * w, c * w);
    let text = r#"
gravity = [0.0, 0.0, -9.81]
[[body]]
name = "base"
mass = 1.0
inertia = [0.01, 0.01, 0.01]
[[body]]
name = "wheel"
mass = 10.0
inertia = [0.1, 0.1, 0.1]
position = [0.0, 0.0, 0.3]
[[joint]]
name = "rig"
type = "prismatic"
i = "ground"
j = "base"
driver = { type = "road", of = "position", speed = 5.0, profile = { type = "harmonic", amplitude = 0.005, wavelength = 0.6 } }
[[joint]]
name = "guide"
type = "prismatic"
i = "ground"
j = "wheel"
[[spring_damper]]
name = "suspension"
i = "base"
j = "wheel"
stiffness = 4e4
damping = 200.0
free_length = 0.3
"#;
    let mut sys = System::new(Model::from_toml_str(text).unwrap()).unwrap();
    let z_eq = 0.3 - m * g / k;
    let mut err: f64 = 0.0;
    for step in 1..=2000 {
        sys.advance(1e-3).unwrap();
        let t = sys.time();
        assert!((sys.joint_coordinate(0) - a * (w * t).sin()).abs() < 1e-9, "base off its profile at {t}");
        if step > 1500 {
            let ss = z_eq + (h * Complex::from_polar(a, w * t)).im;
            err = err.max((sys.body_pose(1).0[2] - ss).abs());
        }
    }
    eprintln!("road driver (shaker rig): max |z − z_ss| = {err:.2e} m of amplitude {:.4e} m", h.norm() * a);
    assert!(err < 0.01 * h.norm() * a, "steady state off by {err} m");
    let bad = text.replace("of = \"position\", speed", "of = \"velocity\", speed");
    let e = Model::from_toml_str(&bad).unwrap_err().to_string();
    assert!(e.contains("joint 'rig'") && e.contains("prescribes the position"), "{e}");
}

/// `road.scale` multiplies the profile: an ISO 8608 class C road at scale 2 is class D (4 times
/// the PSD, twice the heights, the same phases), so the wheel moves the same; at scale 0 the
/// road is flat and the wheel rests at z_free − m g/k.
#[test]
fn road_scale_multiplies_the_profile_one_iso_class_per_factor_two() {
    let iso = |class: &str| {
        format!("name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 200.0\nfree_height = 0.3\nprofile = {{ type = \"iso8608\", class = \"{class}\", seed = 3, length = 200.0 }}\n")
    };
    let run = |class: &str, scale: f64, t: f64| {
        let mut model = Model::from_toml_str(&guided_mass(&iso(class), false)).unwrap();
        assert_eq!(model.param("road.scale").unwrap(), 1.0);
        model.set_param("road.scale", scale).unwrap();
        let mut sys = System::new(model).unwrap();
        sys.advance(t).unwrap();
        (sys.road_height(0), sys.body_pose(0).0[2])
    };
    let (hc, zc) = run("C", 2.0, 0.4);
    let (hd, zd) = run("D", 1.0, 0.4);
    assert!(hd.abs() > 1e-4, "class D height {hd}");
    assert!((hc - hd).abs() < 1e-12 && (zc - zd).abs() < 1e-9, "C x 2: {hc} {zc}; D: {hd} {zd}");
    let (h0, z0) = run("D", 0.0, 3.0);
    let expect = 0.3 - 10.0 * 9.81 / 4e4;
    assert!(h0 == 0.0 && (z0 - expect).abs() < 1e-6, "flat: {h0}, rest {z0} vs {expect}");
}

/// `road.grain` = d makes the surface a row of touching spheres of diameter d under a wheel of
/// radius `road.wheel_radius` = R: the wheel centre sits R + d/2 from the nearest sphere's
/// centre, so the road height is 0 on a sphere top and √((R+ρ)² − ρ²) − (R+ρ) midway between
/// two (ρ = d/2), and a mass at rest there sinks by that much more; a quarter of the way the
/// first harmonic of the path is half way down.
#[test]
fn road_grain_is_the_path_of_a_wheel_over_a_row_of_spheres() {
    let (d, r) = (0.02f64, 0.25f64);
    let flat = "name = \"road\"\nat = \"wheel\"\nstiffness = 4e4\ndamping = 400.0\nfree_height = 0.3\nprofile = { type = \"table\", points = [[0.0, 0.0], [1.0, 0.0]] }\n";
    let dip = ((r + d / 2.0).powi(2) - (d / 2.0).powi(2)).sqrt() - (r + d / 2.0);
    for (offset, want) in [(3.0 * d, 0.0), (3.5 * d, dip), (3.25 * d, 0.5 * dip)] {
        let text = guided_mass(&flat.replace("free_height", &format!("offset = {offset}\nfree_height")), false)
            .replace("speed = 5.0", "speed = 0.0");
        let mut model = Model::from_toml_str(&text).unwrap();
        assert_eq!((model.param("road.grain").unwrap(), model.param("road.wheel_radius").unwrap()), (0.0, 0.3));
        model.set_param("road.grain", d).unwrap();
        model.set_param("road.wheel_radius", r).unwrap();
        assert!(model.set_param("road.grain", -0.01).is_err());
        let mut sys = System::new(model).unwrap();
        sys.advance(2.0).unwrap();
        assert!((sys.road_height(0) - want).abs() < 1e-12, "at {offset}: {} vs {want}", sys.road_height(0));
        let z = sys.body_pose(0).0[2];
        let expect = want + 0.3 - 10.0 * 9.81 / 4e4;
        assert!((z - expect).abs() < 1e-9, "rest at {offset}: {z} vs {expect}");
    }
}
