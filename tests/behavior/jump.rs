//! The standing broad jump (Fig. 8) on flat ground: lands and balances,
//! judged from the simulator. Reports the jump distance (rear heel), the peak
//! CoM rise, the shoulder swing during Thrust, and torso pitch with free and
//! locked arms (Fig. 9).

use ptsc::behavior::{Behavior, BehaviorSettings};
use ptsc::scenario::{run, RunSummary, ScenarioSettings};
use ptsc::world::{WorldSettings, TELEMETRY_STRIDE};

fn jump(hz: f64, arms_locked: bool) -> RunSummary {
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: hz, behavior: BehaviorSettings { arms_locked, ..BehaviorSettings::default() }, ..WorldSettings::default() },
        behavior: Behavior::Jump,
        ..ScenarioSettings::default()
    };
    let (sum, _, _) = run(&s).unwrap();
    eprintln!("jump {hz} Hz arms_locked={arms_locked}: {sum:#?}");
    sum
}

fn check(sum: &RunSummary) {
    assert!(!sum.fell, "fell: {sum:?}");
    assert!(sum.success, "did not land and balance: {sum:?}");
    assert!(sum.jump_distance_m >= 0.3, "jumped only {} m", sum.jump_distance_m);
}

#[test]
fn jump_lands_and_balances_at_1_khz_and_arms_swing() {
    let s = jump(1000.0, false);
    check(&s);
    assert!(s.shoulder_excursion_deg.left >= 20.0 && s.shoulder_excursion_deg.right >= 20.0, "{s:?}");
}

/// The whole loop is deterministic: the same scenario run twice in one
/// process gives bit-identical telemetry (solve times aside).
#[test]
fn the_jump_is_deterministic() {
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: 200.0, ..WorldSettings::default() },
        behavior: Behavior::Jump,
        record: true,
        ..ScenarioSettings::default()
    };
    let (a, ra, _) = run(&s).unwrap();
    let (b, rb, _) = run(&s).unwrap();
    assert_eq!(ra.len(), rb.len());
    let strip = |r: &[f64]| -> Vec<u64> {
        r.chunks_exact(TELEMETRY_STRIDE).flat_map(|row| row.iter().enumerate().filter(|(i, _)| !(2..=4).contains(i)).map(|(_, x)| x.to_bits())).collect()
    };
    assert!(strip(&ra) == strip(&rb), "two identical runs differ");
    assert_eq!(a.jump_distance_m.to_bits(), b.jump_distance_m.to_bits());
}

#[test]
fn jump_lands_and_balances_at_200_hz_and_arms_swing() {
    let hz = 200.0;
    let free = jump(hz, false);
    check(&free);
    let locked = jump(hz, true);
    eprintln!(
        "jump: distance {:.3} m, CoM rise {:.3} m; shoulders in Thrust {:.1}/{:.1} deg; torso |pitch| max in Thrust: free {:.1} deg, locked {:.1} deg; torso pitch excursion in Thrust: free {:.1} deg, locked {:.1} deg",
        free.jump_distance_m,
        free.peak_com_rise_m,
        free.shoulder_excursion_deg.left,
        free.shoulder_excursion_deg.right,
        free.torso_pitch_max_deg,
        locked.torso_pitch_max_deg,
        free.torso_pitch_excursion_deg,
        locked.torso_pitch_excursion_deg
    );
    assert!(free.shoulder_excursion_deg.left >= 20.0 && free.shoulder_excursion_deg.right >= 20.0, "{free:?}");
    // The squat's lean dominates |pitch| max; compare the rotation during thrust.
    assert!(locked.torso_pitch_excursion_deg > free.torso_pitch_excursion_deg, "locked {locked:?} free {free:?}");
}

/// Fig. 9 at 1 kHz too: with the arms pinned the torso rotates more during
/// thrust. Judged on the medians over five trigger times (0.5 … 0.9 s of
/// balance first), each jumped once free and once locked: at 1 kHz one run's
/// thrust is sensitive enough that a rounding-level change in the solver (a
/// blocked Cholesky, the same factor to rounding) moves the free excursion
/// between 4° and 7° (`ptsc robustness --behavior jump --terrain flat
/// --compare-arms --control-hz 1000`: locked more in 93 of 100 perturbed runs).
#[test]
fn locked_arms_pitch_the_torso_more_in_thrust_at_1_khz() {
    let excursion = |locked: bool, warmup: f64| {
        let s = ScenarioSettings {
            world: WorldSettings {
                control_hz: 1000.0,
                behavior: BehaviorSettings { arms_locked: locked, ..BehaviorSettings::default() },
                ..WorldSettings::default()
            },
            behavior: Behavior::Jump,
            warmup,
            ..ScenarioSettings::default()
        };
        run(&s).unwrap().0.torso_pitch_excursion_deg
    };
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let warmups = [0.5, 0.6, 0.7, 0.8, 0.9];
    let free: Vec<f64> = warmups.iter().map(|&w| excursion(false, w)).collect();
    let locked: Vec<f64> = warmups.iter().map(|&w| excursion(true, w)).collect();
    eprintln!("1 kHz torso pitch excursion in Thrust (trigger at {warmups:?} s): free {free:.2?} deg, locked {locked:.2?} deg");
    assert!(free.iter().chain(&locked).all(|x| x.is_finite()), "a run without a thrust: free {free:?} locked {locked:?}");
    let (mf, ml) = (median(free), median(locked));
    assert!(ml > mf, "median excursion locked {ml:.2} deg, free {mf:.2} deg");
}

fn jump_on(hz: f64, terrain: ptsc::sim::TerrainKind, seed: u64) -> RunSummary {
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: hz, terrain, terrain_seed: seed, ..WorldSettings::default() },
        behavior: Behavior::Jump,
        ..ScenarioSettings::default()
    };
    run(&s).unwrap().0
}

/// Landing on the slippery patch (μ_sim = 0.4 where the controller assumes
/// 0.6), same controller and settings as on flat ground: the simulator flags
/// the soles slipping after touchdown (more than on flat ground), and the
/// robot recovers and balances. The arms' motion is not authored; it is printed.
fn slippery_landing(hz: f64) {
    let slip = jump_on(hz, ptsc::sim::TerrainKind::Slippery, 1);
    let flat = jump_on(hz, ptsc::sim::TerrainKind::Flat, 1);
    eprintln!(
        "slippery jump {hz} Hz: success {} distance {:.3} m, slip steps after touchdown {} (flat: {}), shoulders whole run {:.1}/{:.1} deg (flat {:.1}/{:.1}), in thrust {:.1}/{:.1} deg",
        slip.success,
        slip.jump_distance_m,
        slip.slip_steps_after_touchdown,
        flat.slip_steps_after_touchdown,
        slip.shoulder_excursion_total_deg.left,
        slip.shoulder_excursion_total_deg.right,
        flat.shoulder_excursion_total_deg.left,
        flat.shoulder_excursion_total_deg.right,
        slip.shoulder_excursion_deg.left,
        slip.shoulder_excursion_deg.right
    );
    eprintln!(
        "slippery jump {hz} Hz: soles slid {:.1} mm after both feet were down (flat: {:.1} mm)",
        1e3 * slip.sole_slide_after_touchdown_m,
        1e3 * flat.sole_slide_after_touchdown_m
    );
    assert!(slip.success && !slip.fell, "{hz} Hz: did not recover from the slippery landing: {slip:?}");
    assert!(slip.sole_slide_after_touchdown_m > 1e-3, "{hz} Hz: the soles did not slide on the patch: {slip:?}");
    assert!(
        slip.slip_steps_after_touchdown > flat.slip_steps_after_touchdown,
        "{hz} Hz: the feet did not slip more on the patch ({}) than on flat ground ({})",
        slip.slip_steps_after_touchdown,
        flat.slip_steps_after_touchdown
    );
}

#[test]
fn jump_lands_on_the_slippery_patch_slips_and_recovers_at_200_hz() {
    slippery_landing(200.0);
}

#[test]
fn jump_lands_on_the_slippery_patch_slips_and_recovers_at_1_khz() {
    slippery_landing(1000.0);
}

fn uneven(hz: f64, seed: u64) {
    let s = jump_on(hz, ptsc::sim::TerrainKind::Uneven, seed);
    eprintln!(
        "uneven seed {seed} {hz} Hz: success {} fell {} (any non-sole point {}) distance {:.3} m, touchdown pitch {:.1} deg",
        s.success, s.fell, s.touched_non_sole, s.jump_distance_m, s.touchdown_torso_pitch_deg
    );
    assert!(s.success && !s.fell, "uneven seed {seed} at {hz} Hz: {s:?}");
}

/// Jump onto the uneven course, same controller and settings as on flat
/// ground: seed 2 lands and balances at both rates (it fell at 200 Hz before
/// the thrust's backward k_G command cut the flight pitch from ~20° to ~6°).
#[test]
fn jump_onto_uneven_ground_seed_2_at_200_hz() {
    uneven(200.0, 2);
}

#[test]
fn jump_onto_uneven_ground_seed_2_at_1_khz() {
    uneven(1000.0, 2);
}

/// Two more courses at both rates (the sweep `ptsc robustness --behavior jump`
/// runs 100 random ones).
#[test]
fn jump_onto_uneven_ground_seeds_1_and_3() {
    let mut failed = Vec::new();
    for hz in [200.0, 1000.0] {
        for seed in [1, 3] {
            let s = jump_on(hz, ptsc::sim::TerrainKind::Uneven, seed);
            eprintln!("uneven seed {seed} {hz} Hz: success {} fell {} distance {:.3}", s.success, s.fell, s.jump_distance_m);
            if !s.success {
                failed.push((hz, seed));
            }
        }
    }
    assert!(failed.is_empty(), "failed (Hz, seed): {failed:?}");
}
