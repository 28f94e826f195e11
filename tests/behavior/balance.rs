//! Balance (issue 5): the humanoid stands 10 s at 200 Hz and at 1 kHz control,
//! judged from the simulator's state: no extra contact point (hands, knees,
//! pelvis, head) touches, and at the end the CoM ground projection is inside
//! the polygon of the sole points in contact, with the CoM and every joint
//! nearly at rest, for the last 2 s. With μ_sim = μ_ctrl the CoM does not
//! drift and the simulator flags no sole point slipping; pushes on the pelvis
//! of a few N·s are recovered and a large one is detected as a fall.

use ptsc::behavior::{Behavior, BehaviorSettings};
use ptsc::control::ControllerSettings;
use ptsc::scenario::{push_run, run, PushSweepSettings, ScenarioSettings};
use ptsc::world::{InitialStance, WorldSettings};

fn balance_at(hz: f64) {
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: hz, ..WorldSettings::default() },
        behavior: Behavior::Balance,
        balance_time: 10.0,
        ..ScenarioSettings::default()
    };
    let (sum, _, _) = run(&s).unwrap();
    eprintln!("{hz} Hz: {sum:?}");
    assert!(!sum.fell, "{hz} Hz: an extra contact point touched the ground");
    assert!((sum.control_hz - hz).abs() < 1e-6);
    assert!(sum.success, "{hz} Hz: not balanced for the last 2 s: {sum:?}");
    assert!(sum.final_margin_m > 0.02, "{hz} Hz: CoM only {} m inside the support polygon", sum.final_margin_m);
    assert!(sum.final_com_speed < 0.01, "{hz} Hz: CoM speed {}", sum.final_com_speed);
}

#[test]
fn balances_ten_seconds_at_200_hz() {
    balance_at(200.0);
}

#[test]
fn balances_ten_seconds_at_1_khz() {
    balance_at(1000.0);
}

/// The controller's standing test: double support for 10 s with the
/// simulator's ground friction equal to the controller's (μ_sim = μ_ctrl =
/// 0.6), from the nominal stance, after 1.5 s in which the CoM settles over
/// the middle of the feet. Over the 10 s the CoM stays within 1 cm of where it
/// was, and the simulator's own per-point stick-slip flags never fire on a
/// sole point. (The first ~10 ms of the run, while the preloaded contact
/// springs settle, flag a few toe points slipping at zero normal force as
/// they unload; the whole-run count is printed and bounded.)
fn stands_without_slip_at(hz: f64, arms_locked: bool) -> ptsc::scenario::RunSummary {
    let s = ScenarioSettings {
        world: WorldSettings {
            control_hz: hz,
            behavior: BehaviorSettings { arms_locked, ..BehaviorSettings::default() },
            ground_friction: 0.6,
            controller: ControllerSettings { friction_coefficient: 0.6, ..ControllerSettings::default() },
            initial_stance: InitialStance::Nominal,
            ..WorldSettings::default()
        },
        behavior: Behavior::Balance,
        warmup: 1.5,
        balance_time: 10.0,
        ..ScenarioSettings::default()
    };
    let (sum, _, _) = run(&s).unwrap();
    eprintln!(
        "{hz} Hz, arms locked {arms_locked}, mu_sim = mu_ctrl = 0.6: success {} drift {:.2e} m, slip steps after the settle {}, whole run {}, pelvis pitch {:.2}..{:.2} deg",
        sum.success, sum.max_com_drift_m, sum.slip_steps_after_trigger, sum.slip_steps, sum.torso_pitch_min_signed_deg, sum.torso_pitch_max_signed_deg
    );
    assert_eq!(sum.ground_friction, sum.controller_friction);
    assert!(sum.success && !sum.fell, "{hz} Hz: not balanced: {sum:?}");
    assert!(sum.max_com_drift_m < 0.01, "{hz} Hz: CoM drifted {} m", sum.max_com_drift_m);
    assert_eq!(sum.slip_steps_after_trigger, 0, "{hz} Hz: the simulator flagged sole points slipping: {sum:?}");
    assert!(sum.slip_steps <= 40, "{hz} Hz: {} slip steps in the settle", sum.slip_steps);
    sum
}

#[test]
fn stands_ten_seconds_without_drift_or_slip_at_200_hz() {
    stands_without_slip_at(200.0, false);
}

#[test]
fn stands_ten_seconds_without_drift_or_slip_at_1_khz() {
    stands_without_slip_at(1000.0, false);
}

/// The same with the arms locked. They leave the pose task no freedom in
/// double support (feet and arms take 20 of the 26 DoF, centroidal momentum
/// the rest), so the pelvis is kept upright through momentum
/// (`locked_upright_momentum_gain`): without it the pelvis drifted 10–16° back,
/// the knees straightened and the feet rocked heel to toe for the whole 10 s
/// (2300 slip steps after the settle at 200 Hz).
#[test]
fn stands_ten_seconds_upright_without_slip_with_the_arms_locked() {
    for hz in [200.0, 1000.0] {
        let sum = stands_without_slip_at(hz, true);
        assert!(sum.torso_pitch_max_deg < 2.0, "{hz} Hz: pelvis pitched {} deg", sum.torso_pitch_max_deg);
    }
}

/// 0.1 s pushes on the pelvis while balancing (200 Hz). `ptsc run --behavior
/// balance --push-sweep` finds the largest recovered impulse by bisection
/// (about 19 N·s forward, 26 backward, 29 sideways at 200 Hz); here a modest
/// push in each direction must be recovered (no extra contact point touching,
/// balanced at the end) and a huge one must be seen as a fall.
#[test]
fn pushes_on_the_pelvis_are_recovered_and_a_huge_one_is_a_fall() {
    for hz in [200.0, 1000.0] {
        let sweep = PushSweepSettings {
            scenario: ScenarioSettings {
                world: WorldSettings { control_hz: hz, ..WorldSettings::default() },
                ..PushSweepSettings::default().scenario
            },
            ..PushSweepSettings::default()
        };
        for (name, dir, ns) in [("forward", [1.0, 0.0, 0.0], 12.0), ("backward", [-1.0, 0.0, 0.0], 15.0), ("sideways", [0.0, 1.0, 0.0], 15.0)] {
            let r = push_run(&sweep, dir, ns).unwrap();
            eprintln!("{hz} Hz: push {name} {ns} N·s: success {} fell {} held {:.2}", r.success, r.fell, r.balanced_time_s);
            assert!(r.success && !r.fell, "{hz} Hz: a {ns} N·s push {name} was not recovered: {r:?}");
        }
        let r = push_run(&sweep, [1.0, 0.0, 0.0], 60.0).unwrap();
        eprintln!("{hz} Hz: push forward 60 N·s: success {} fell {}", r.success, r.fell);
        assert!(!r.success && r.fell, "{hz} Hz: a 60 N·s push forward was not detected as a fall: {r:?}");
    }
}
