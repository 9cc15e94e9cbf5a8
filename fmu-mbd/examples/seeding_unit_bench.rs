//! Step rate of the integrator on a 21-body seeding machine: one front beam (tool bar) driven
//! along x at 1.11 m/s and four copies of the seed 000 seeding unit of
//! `tests/data/seed000_unit.toml` (beam, covering connecting part, two covering discs, press
//! roller; two 16.7 N/mm springs each) 0.4 m apart: 21 bodies, 126 velocity unknowns, 106
//! constraint rows, 20 degrees of freedom. The soil is stood in for by the loads a DEM unit
//! would send: every communication step of 1 ms the discs and rollers get a vertical penalty
//! force on their lowest point (2e5 N/m, 2e3 N s/m) and a rolling drag 0.1 × that force,
//! computed from the poses and velocities the MBD unit output, then held over the step.
//!
//! `cargo run --release -p fmu-mbd --example seeding_unit_bench [seconds]`

use fmu_mbd::{Model, System};
use toml::{Table, Value};

/// Lateral positions of the units [m].
const UNITS: [f64; 4] = [-0.6, -0.2, 0.2, 0.6];

fn shift(v: &mut Value, dy: f64) {
    if let Some(a) = v.as_array_mut() {
        let y = a[1].as_float().unwrap_or(0.0);
        a[1] = Value::Float(y + dy);
    }
}

/// The machine: the unit file's front beam widened to carry all units, the other parts copied
/// per unit with the suffix `_k`.
pub fn machine_toml() -> String {
    let unit: Table = toml::from_str(include_str!("../tests/data/seed000_unit.toml")).expect("unit model");
    let mut top = Table::new();
    for key in ["gravity", "solver"] {
        top.insert(key.into(), unit[key].clone());
    }
    let bodies = unit["body"].as_array().expect("bodies");
    let mut out_bodies = Vec::new();
    let mut front = bodies[0].as_table().expect("front beam").clone();
    front.insert("mass".into(), Value::Float(40.0));
    front.insert("inertia".into(), Value::Array(vec![Value::Float(13.4), Value::Float(0.07), Value::Float(13.4)]));
    let fm = front["marker"].as_array().expect("markers").clone();
    let mut markers = vec![fm[0].clone()];
    for (k, &dy) in UNITS.iter().enumerate() {
        for m in &fm[1..] {
            let mut m = m.as_table().expect("marker").clone();
            let name = format!("{}_{k}", m["name"].as_str().expect("name"));
            m.insert("name".into(), Value::String(name));
            shift(m.get_mut("position").expect("position"), dy);
            markers.push(Value::Table(m));
        }
    }
    front.insert("marker".into(), Value::Array(markers));
    out_bodies.push(Value::Table(front));
    let mut coupled = Vec::new();
    let rename = |s: &str, k: usize| -> String {
        let (b, m) = s.split_once('.').unwrap_or((s, ""));
        match (b, m) {
            ("front_beam", "") | ("ground", _) => s.to_string(),
            ("front_beam", m) => format!("front_beam.{m}_{k}"),
            (b, "") => format!("{b}_{k}"),
            (b, m) => format!("{b}_{k}.{m}"),
        }
    };
    let mut joints = vec![unit["joint"].as_array().expect("joints")[0].clone()];
    let mut springs = Vec::new();
    for (k, &dy) in UNITS.iter().enumerate() {
        for b in &bodies[1..] {
            let mut b = b.as_table().expect("body").clone();
            let name = format!("{}_{k}", b["name"].as_str().expect("name"));
            if name.starts_with("disc") || name.starts_with("roller") {
                coupled.push(Value::String(name.clone()));
            }
            b.insert("name".into(), Value::String(name));
            shift(b.get_mut("position").expect("position"), dy);
            out_bodies.push(Value::Table(b));
        }
        for (list, src) in [
            (&mut joints, &unit["joint"].as_array().expect("joints")[1..]),
            (&mut springs, &unit["spring_damper"].as_array().expect("springs")[..]),
        ] {
            for e in src {
                let mut e = e.as_table().expect("entry").clone();
                for key in ["name", "i", "j"] {
                    let v = e[key].as_str().expect("string").to_string();
                    let new = if key == "name" { format!("{v}_{k}") } else { rename(&v, k) };
                    e.insert(key.into(), Value::String(new));
                }
                list.push(Value::Table(e));
            }
        }
    }
    top.insert("coupled".into(), Value::Array(coupled));
    top.insert("body".into(), Value::Array(out_bodies));
    top.insert("marker".into(), unit["marker"].clone());
    top.insert("joint".into(), Value::Array(joints));
    top.insert("spring_damper".into(), Value::Array(springs));
    toml::to_string(&top).expect("serializes")
}

/// CPU time of this thread [s] (Linux `schedstat`; `None` elsewhere): on a shared machine the
/// wall time also counts the time other processes held the core.
fn thread_cpu_time() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse::<f64>().ok().map(|ns| ns * 1e-9)
}

fn main() -> Result<(), fmu_mbd::MbdError> {
    let seconds: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(3.0);
    let mut model = Model::from_toml_str(&machine_toml())?;
    if let Some(rtol) = std::env::args().nth(2).and_then(|s| s.parse().ok()) {
        model.solver.newton_rtol = rtol;
    }
    let mut sys = System::new(model)?;
    println!("{}", sys.dof());
    let soil: Vec<(usize, f64)> = sys
        .model()
        .coupled
        .iter()
        .map(|&b| (b, if sys.model().bodies[b].name.starts_with("disc") { 0.15 } else { 0.10 }))
        .collect();
    let h = 1e-3;
    let n = (seconds / h).round() as usize;
    let (k_soil, c_soil, f_roll) = (2e5, 2e3, 0.1);
    let t0 = std::time::Instant::now();
    let mut builds0 = 0;
    let mut timed_from = None;
    for step in 0..n {
        if step == n / 10 {
            timed_from =
                Some((std::time::Instant::now(), thread_cpu_time(), sys.state().steps, sys.state().iterations));
            builds0 = sys.state().matrix_builds;
        }
        for &(b, r) in &soil {
            let (p, _) = sys.body_pose(b);
            let (v, _) = sys.body_velocity(b);
            let pen = r - p[2];
            let fz = if pen > 0.0 { (k_soil * pen - c_soil * v[2]).max(0.0) } else { 0.0 };
            let fx = -f_roll * fz * (v[0] / 0.05).tanh();
            sys.set_external_load(b, [fx, 0.0, fz], [0.0; 3])?;
        }
        sys.advance(h)?;
    }
    let total = t0.elapsed().as_secs_f64();
    let (t1, c1, s1, i1) = timed_from.expect("timed");
    let wall = t1.elapsed().as_secs_f64();
    let cpu = match (c1, thread_cpu_time()) {
        (Some(a), Some(b)) => {
            format!("; CPU time {:.3} s: {:.0} steps per CPU second", b - a, (sys.state().steps - s1) as f64 / (b - a))
        }
        _ => String::new(),
    };
    let st = sys.state();
    let steps = (st.steps - s1) as f64;
    println!(
        "{} bodies: {} steps of {h} s (after the first {:.2} s) in {wall:.3} s wall: {:.0} steps/s{cpu} (whole run incl. the ramp: {:.0} steps/s wall); {:.2} Newton iterations per step, {} matrix builds; drift {:.1e} m; roller_0 z {:.4} m",
        sys.model().bodies.len(),
        steps,
        seconds / 10.0,
        steps / wall,
        st.steps as f64 / total,
        (st.iterations - i1) as f64 / steps,
        st.matrix_builds - builds0,
        sys.constraint_drift(),
        sys.body_pose(sys.body_index("roller_0").expect("roller_0")).0[2],
    );
    Ok(())
}
