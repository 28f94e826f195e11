//! The dynamic kick (Fig. 5) on flat ground: completes and returns to
//! balance, judged from the simulator. Prints the shoulder and torso angles
//! of the Kick state (Fig. 6) and whether the left shoulder moves more.

use ptsc::behavior::Behavior;
use ptsc::scenario::{run, ScenarioSettings};
use ptsc::world::WorldSettings;

fn kick_at(hz: f64) {
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: hz, ..WorldSettings::default() },
        behavior: Behavior::Kick,
        ..ScenarioSettings::default()
    };
    let (sum, _, _) = run(&s).unwrap();
    eprintln!("kick {hz} Hz: {sum:#?}");
    eprintln!(
        "kick {hz} Hz: shoulder excursion in Kick: left {:.1} deg, right {:.1} deg (left larger: {}); torso |pitch| max {:.1} deg",
        sum.shoulder_excursion_deg.left,
        sum.shoulder_excursion_deg.right,
        sum.shoulder_excursion_deg.left > sum.shoulder_excursion_deg.right,
        sum.torso_pitch_max_deg
    );
    assert!(!sum.fell, "{hz} Hz: fell: {sum:?}");
    assert!(sum.completed, "{hz} Hz: the kick did not complete: {sum:?}");
    assert!(sum.success, "{hz} Hz: did not return to balance: {sum:?}");
}

#[test]
fn kick_completes_and_returns_to_balance_at_200_hz() {
    kick_at(200.0);
}

#[test]
fn kick_completes_and_returns_to_balance_at_1_khz() {
    kick_at(1000.0);
}

/// The kick does not depend on when it is triggered (issue 5): Shift waits
/// until the balance blend is done and the CoM is still, and after Return the
/// balance goal follows the foot switches only once they are steady (a
/// returning foot that brushes the ground and bounces used to swing the CoM
/// goal between one foot and both, and the arms spun). Judged from the
/// simulator, for trigger times spread over 0.3-3 s.
fn kick_triggered_at(hz: f64, warmups: &[f64]) {
    let mut failed = Vec::new();
    for &warmup in warmups {
        let s = ScenarioSettings {
            world: WorldSettings { control_hz: hz, ..WorldSettings::default() },
            behavior: Behavior::Kick,
            warmup,
            ..ScenarioSettings::default()
        };
        let (sum, _, _) = run(&s).unwrap();
        eprintln!("kick {hz} Hz, trigger at {warmup} s: success {} fell {} held {:.2} s", sum.success, sum.fell, sum.balanced_time_s);
        if !sum.success {
            failed.push((warmup, sum.fell, sum.final_state.clone()));
        }
    }
    assert!(failed.is_empty(), "{hz} Hz: the kick failed for trigger times (s, fell, state) {failed:?}");
}

#[test]
fn kick_succeeds_whenever_it_is_triggered_at_200_hz() {
    kick_triggered_at(200.0, &[0.3, 0.4, 0.6, 0.75, 0.9, 1.1, 1.3, 1.65, 2.0, 2.4, 3.0]);
}

#[test]
fn kick_succeeds_whenever_it_is_triggered_at_1_khz() {
    kick_triggered_at(1000.0, &[0.4, 1.3, 2.5]);
}
