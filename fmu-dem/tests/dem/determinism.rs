//! Determinism: the same run on a 1-thread and a 2-thread rayon pool is bit-identical; a run
//! saved with postcard and restored continues bit-identically; and the neighbour-list rebuild
//! schedule (skin) does not change a single bit.

use fmu_dem::{Scenario, World};

use crate::common::{small_bed_toml, state_bits};

fn falling_bed_with_roller(toml: &str) -> World {
    let s = Scenario::from_toml_str(toml).unwrap();
    let mut w = World::new(&s).unwrap();
    let roller = w.tool_index("roller").unwrap();
    // Roller descending and spinning into the falling bed.
    w.set_tool_motion(roller, [0.05, 0.05, 0.15], [1.0, 0.0, 0.0, 0.0], [0.05, 0.0, -0.3], [0.0, 5.0, 0.0]).unwrap();
    w
}

fn loads_bits(w: &World) -> Vec<u64> {
    (0..w.tools().len())
        .flat_map(|k| {
            let l = w.tool_force(k).unwrap();
            l.force_avg
                .into_iter()
                .chain(l.torque_avg)
                .chain(l.force_inst)
                .chain(l.torque_inst)
                .map(f64::to_bits)
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn one_and_two_threads_bit_identical() {
    let toml = small_bed_toml(600);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            // Settling (limited to 0.1 s) with the roller descending and spinning into the bed.
            let mut w = falling_bed_with_roller(&toml);
            w.settle(0.1).unwrap();
            w.advance(0.05).unwrap();
            (state_bits(&w), loads_bits(&w), w.time().to_bits(), w.neighbours().rebuilds())
        })
    };
    let a = run(1);
    let b = run(2);
    println!("600 particles, 0.15 s: {} neighbour rebuilds", a.3);
    assert_eq!(a.0.len(), 600 * 9);
    assert!(a.0 == b.0, "positions/velocities differ between 1 and 2 threads");
    assert_eq!(a.1, b.1);
    assert_eq!(a.2, b.2);
}

#[test]
fn save_restore_continues_bit_identically() {
    let mut w = falling_bed_with_roller(&small_bed_toml(300));
    w.advance(0.05).unwrap();
    let bytes = w.save_state().unwrap();
    let mut r = World::restore_state(&bytes).unwrap();
    assert_eq!(r.save_state().unwrap(), bytes);
    let roller = w.tool_index("roller").unwrap();
    for world in [&mut w, &mut r] {
        world.advance(0.03).unwrap();
        world
            .set_tool_motion(
                roller,
                [0.06, 0.05, 0.09],
                [0.9950041652780258, 0.0, 0.09983341664682815, 0.0],
                [0.0, 0.0, -0.1],
                [0.0, 1.0, 0.0],
            )
            .unwrap();
        world.advance(0.03).unwrap();
    }
    assert!(state_bits(&w) == state_bits(&r));
    assert_eq!(loads_bits(&w), loads_bits(&r));
    assert_eq!(w.time().to_bits(), r.time().to_bits());
    assert!(w.neighbours().pair_history().active() > 0);
    assert_eq!(w.save_state().unwrap(), r.save_state().unwrap());
    println!("state size {} bytes for {} particles", bytes.len(), w.particle_count());
}

#[test]
fn rebuild_schedule_does_not_change_results() {
    let base = small_bed_toml(300);
    let every_step = base.replace("max_speed = 20.0", "max_speed = 20.0\nskin = 0.0");
    let wide_skin = base.replace("max_speed = 20.0", "max_speed = 20.0\nskin = 0.003");
    let mut a = falling_bed_with_roller(&every_step);
    let mut b = falling_bed_with_roller(&wide_skin);
    a.advance(0.08).unwrap();
    b.advance(0.08).unwrap();
    println!("rebuilds: skin 0 -> {}, skin 3 mm -> {}", a.neighbours().rebuilds(), b.neighbours().rebuilds());
    assert!(a.neighbours().rebuilds() > 5 * b.neighbours().rebuilds());
    assert!(state_bits(&a) == state_bits(&b), "results depend on the neighbour-list schedule");
    assert_eq!(loads_bits(&a), loads_bits(&b));
}

/// The adaptive skin (neighbour.rs): a falling bed rebuilds every few steps at the narrow skin,
/// so the skin widens (up to skin_max), cutting the rebuilds, and the results are those of the
/// fixed skin, bit for bit.
#[test]
fn adaptive_skin_widens_under_fast_motion_and_keeps_the_bits() {
    let base = small_bed_toml(300);
    let fixed = base.replace("max_speed = 20.0", "max_speed = 20.0\nskin = 0.0002\nskin_max = 0.0002");
    let adaptive = base.replace("max_speed = 20.0", "max_speed = 20.0\nskin = 0.0002\nskin_max = 0.004");
    let mut a = falling_bed_with_roller(&fixed);
    let mut b = falling_bed_with_roller(&adaptive);
    a.advance(0.08).unwrap();
    b.advance(0.08).unwrap();
    let (ra, rb) = (a.neighbours().rebuilds(), b.neighbours().rebuilds());
    println!(
        "rebuilds over {} steps: fixed 0.2 mm skin {ra}, adaptive {rb} (skin now {:.2} mm, range {:?})",
        a.steps(),
        1e3 * b.neighbours().skin(),
        b.neighbours().skin_range()
    );
    assert!(ra > 2 * rb, "{ra} vs {rb}");
    assert!(b.neighbours().skin() > 0.0002 && b.neighbours().skin() <= 0.004);
    assert_eq!(a.neighbours().skin(), 0.0002);
    assert!(state_bits(&a) == state_bits(&b), "the adaptive skin changed the results");
    assert_eq!(loads_bits(&a), loads_bits(&b));
    // A largest skin below the skin is refused.
    let bad = base.replace("max_speed = 20.0", "max_speed = 20.0\nskin = 0.002\nskin_max = 0.001");
    let e = World::new(&Scenario::from_toml_str(&bad).unwrap()).err().map(|e| e.to_string());
    assert!(e.as_deref().is_some_and(|e| e.contains("skin_max")), "{e:?}");
}

#[test]
fn contact_pass_with_and_without_avx2_bit_identical() {
    // Rolling friction on, so the lane kernel's rolling branch runs too.
    let toml = small_bed_toml(400).replace("[soil_soil]\n", "[soil_soil]\nrolling_friction = 0.2\n");
    assert!(toml.contains("rolling_friction = 0.2"));
    let run = |vector: bool| {
        fmu_dem::set_vector_instructions(vector);
        let mut w = falling_bed_with_roller(&toml);
        w.settle(0.08).unwrap();
        w.advance(0.04).unwrap();
        fmu_dem::set_vector_instructions(true);
        (state_bits(&w), loads_bits(&w))
    };
    let (a, b) = (run(true), run(false));
    assert!(a.0 == b.0, "positions/velocities differ with and without AVX2");
    assert_eq!(a.1, b.1);
}
