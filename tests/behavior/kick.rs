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

/// The kick plans its centre of pressure inside the soles (`kick.sole_inset`):
/// the controller's contact points move that fraction of the way toward each
/// foot's centroid and back, and only the kick's commands ask for it.
#[test]
fn the_kick_plans_its_centre_of_pressure_inside_the_soles() {
    use ptsc::behavior::{humanoid_controller, nominal_pose, BehaviorLayer, BehaviorSettings, Sensors};
    use ptsc::control::ControllerSettings;
    let robot = ptsc::robot::Robot::humanoid26().unwrap();
    let model = &robot.model;
    let settings = BehaviorSettings::default();
    assert!(settings.kick.sole_inset > 0.0 && settings.kick.sole_inset < 0.5);
    let (mut c, _) = humanoid_controller(model, ControllerSettings::default(), &settings).unwrap();
    let own: Vec<_> = c.contact_points().to_vec();
    let inset = settings.kick.sole_inset;
    c.set_sole_inset(inset).unwrap();
    for (k, foot) in c.feet().iter().enumerate() {
        let centroid = foot.points.iter().fold(ptsc::spatial::Vector3::zeros(), |a, p| a + p) / foot.points.len() as f64;
        for (&(f, p), &(_, p0)) in c.contact_points().iter().zip(&own).filter(|((f, _), _)| *f == k) {
            assert_eq!(f, k);
            assert!((p - (p0 + inset * (centroid - p0))).norm() < 1e-12, "foot {k}: {p:?} from {p0:?}");
        }
    }
    c.set_sole_inset(0.0).unwrap();
    assert_eq!(c.contact_points(), own.as_slice(), "inset 0 restores the feet's own points");
    assert!(c.set_sole_inset(1.0).is_err() && c.set_sole_inset(-0.1).is_err());
    // Only the kick's commands carry the inset, from its first Balance on.
    let q = nominal_pose(model, &settings).unwrap();
    let v = vec![0.0; model.nv];
    let s = Sensors { t: 0.0, q: &q, v: &v, foot_contact: [true, true] };
    for (b, want) in [(Behavior::Kick, inset), (Behavior::Jump, 0.0), (Behavior::Balance, 0.0)] {
        let mut layer = BehaviorLayer::new(model, settings.clone()).unwrap();
        layer.start(model, b, &s).unwrap();
        assert_eq!(layer.update(model, &s).unwrap().sole_inset, want, "{b:?}");
    }
}
