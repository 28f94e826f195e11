//! Other humanoids than humanoid26 (issue 18): the published robots of
//! `models/third_party/`, described by `ptsc::robot` (inferred, plus the side
//! files next to the models), balance at 200 Hz without falling, judged from
//! the simulator as for humanoid26. Short runs (3 s after a 0.5 s warm-up, H1 from neutral 5 s) to
//! keep the suite fast; the 10 s runs at 200 Hz and 1 kHz are the CLI's
//! (`ptsc run --model FILE --behavior balance`, docs/robots.md).

use ptsc::behavior::Behavior;
use ptsc::robot::{Robot, RobotError, SideFile};
use ptsc::scenario::{run, ScenarioSettings};
use ptsc::world::{InitialStance, World, WorldSettings};
use std::path::Path;
use std::sync::Arc;

fn load(file: &str) -> Robot {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/third_party").join(file);
    Robot::load(&path).unwrap_or_else(|e| panic!("{file}: {e}"))
}

fn balances(file: &str, initial_stance: InitialStance, seconds: f64, max_drift: f64) {
    let robot = load(file);
    // The robot's own behavior defaults (its side file's [behavior]), as the CLI uses them.
    let behavior = robot.behavior_defaults().unwrap();
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: 200.0, initial_stance, behavior, ..WorldSettings::default() },
        behavior: Behavior::Balance,
        balance_time: seconds,
        robot: Some(Arc::new(robot)),
        ..ScenarioSettings::default()
    };
    let (sum, _, world) = run(&s).unwrap();
    eprintln!("{file}: {sum:?}");
    assert!(!sum.fell, "{file}: fell ({} at {} s)", sum.fall_point, sum.fall_time_s);
    assert!(sum.success, "{file}: not balanced at the end: {sum:?}");
    assert!(sum.final_margin_m > 0.01, "{file}: CoM only {} m inside the support polygon", sum.final_margin_m);
    assert!(sum.max_com_drift_m < max_drift, "{file}: the CoM drifted {} m", sum.max_com_drift_m);
    // Standing on its own soles: both feet's switches closed.
    let mut world = world;
    assert_eq!(world.foot_switches(), [true, true], "{file}");
    assert!(world.status().pelvis_height > 0.5 * world.stand_height(), "{file}: trunk too low");
}

#[test]
fn unitree_g1_balances() {
    balances("unitree_g1/g1.xml", InitialStance::Neutral, 3.0, 0.02);
}

#[test]
fn robotis_op3_balances() {
    // With the scaled gains a joint still creeps at 0.36 rad/s after 6 s (the
    // criterion's 0.3 rad/s is absolute, and a quarter-size robot's similar
    // motions are twice as fast): the 10 s of the CLI.
    balances("robotis_op3/op3.xml", InitialStance::Neutral, 10.0, 0.04);
}

/// Robots nobody tuned on: Booster T1 as published, the Berkeley Humanoid
/// with its two-key side file (its feet are not named like feet).
#[test]
fn booster_t1_and_berkeley_humanoid_balance() {
    balances("booster_t1/t1.xml", InitialStance::Neutral, 3.0, 0.02);
    // It pitches its torso ~30° while settling from its home keyframe: 6 s.
    balances("berkeley_humanoid/berkeley_humanoid.xml", InitialStance::Neutral, 6.0, 0.03);
}

/// Three robots balanced through their side files only: PAL Talos (feet named
/// by number, sole corners from PAL's foot geometry), Fourier N1 (mesh feet,
/// sole corners from the mesh's bounding box) and Apptronik Apollo (its own
/// sole-corner sites, where the inferred corners at its tilted `stand` were a line).
#[test]
fn talos_n1_and_apollo_balance_with_their_side_files() {
    // Its arms swing through ~90° at the shoulders in the first 2 s from the
    // neutral pose and it is still about 3 s after the warm-up: 6 s.
    balances("pal_talos/talos_motor.xml", InitialStance::Neutral, 6.0, 0.02);
    balances("fourier_n1/n1.xml", InitialStance::Neutral, 3.0, 0.02);
    balances("apptronik_apollo/apptronik_apollo.xml", InitialStance::Neutral, 3.0, 0.04);
}

#[test]
fn dm_control_humanoid_balances() {
    balances("dm_control_humanoid/humanoid.xml", InitialStance::Neutral, 3.0, 0.02);
}

/// H1 with its side file (a lean over the soles, less k_G weight), from the
/// nominal stance and from the straight-legged neutral one (which takes H1
/// about 2 s to settle from, and leaves its pelvis pitched back by ~20°).
#[test]
fn unitree_h1_balances() {
    balances("unitree_h1/h1.xml", InitialStance::Nominal, 3.0, 0.01);
    balances("unitree_h1/h1.xml", InitialStance::Neutral, 5.0, 0.1);
}

/// What the rules infer for the shipped robots: feet, sole points from the
/// collision geoms, the trunk, arms, the stance, torque limits (servos as
/// torque sources within their force range).
#[test]
fn descriptions_of_the_shipped_robots() {
    let g1 = load("unitree_g1/g1.xml");
    let d = &g1.description;
    let name = |b: usize| g1.model.bodies[b].name.as_str();
    assert_eq!([name(d.feet[0].body), name(d.feet[1].body)], ["left_ankle_roll_link", "right_ankle_roll_link"]);
    assert_eq!(d.feet[0].sole.len(), 4, "four foot spheres");
    // The spheres' lowest points: 3 cm below the ankle-roll frame plus their 5 mm radius.
    assert!(d.feet[0].sole.iter().all(|p| (p.position.z + 0.035).abs() < 1e-9));
    assert_eq!(name(d.trunk), "pelvis");
    assert_eq!(d.keyframe.as_ref().map(|k| k.0.as_str()), Some("stand"));
    assert!(g1.model.actuators.iter().all(|a| a.kind == ptsc::model::ActuatorKind::Motor), "servos are torque sources");
    assert_eq!(d.torque_limits[3], (-139.0, 139.0), "the knee's actuatorfrcrange");
    assert_eq!(d.arms.as_ref().unwrap().dofs.len(), 14);

    let op3 = load("robotis_op3/op3.xml");
    // Two boxes per foot: eight bottom-face corners, all on the sole plane.
    assert_eq!(op3.description.feet[1].sole.len(), 8);
    assert_eq!(op3.description.torque_limits[0], (-5.0, 5.0), "the servo's forcerange");

    let h1 = load("unitree_h1/h1.xml");
    // Three capsules: the four end points on the sole plane, not the two 11 mm higher.
    assert_eq!(h1.description.feet[0].sole.len(), 4);
    assert!(h1.description.keyframe.is_none() && h1.description.lean_over_soles, "the side file's lean");
    assert_eq!(h1.behavior_defaults().unwrap().angular_momentum_weight, 0.9, "the side file's [behavior]");

    let dm = load("dm_control_humanoid/humanoid.xml");
    let d = &dm.description;
    assert_eq!(dm.model.bodies[d.feet[0].body].name, "foot_left");
    assert_eq!(d.feet[0].sole.len(), 4, "two capsules, two ends each");
    assert!(d.keyframe.is_none(), "its keys are squat, stand_on_left_leg, prone, supine: the crouch");
    // The knee flexes with negative angles here: the crouch bends it the right way.
    let q = d.nominal_stance(&dm.model, 0.3, Some(0.3));
    assert!(q[d.legs[0].knee.idx_q] < -0.29);
}

/// A robot the rules cannot describe gets an error naming the side-file key
/// that fixes it; a side file with a typo is an error, not ignored.
#[test]
fn undescribable_robots_are_typed_errors() {
    let talos = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/third_party/pal_talos/talos.xml");
    let err = Robot::load(&talos).unwrap_err();
    assert!(matches!(err, RobotError::Missing { .. }), "{err}");
    assert!(err.to_string().contains("feet.left.body"), "{err}");
    let err = SideFile::parse("stanse = \"home\"", "x.robot.toml").unwrap_err().to_string();
    assert!(err.contains("stanse"), "{err}");
    let model26 = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let side = SideFile::parse("[behavior]\ncom_kpp = 1.0", "x.robot.toml").unwrap();
    let err = Robot::new(model26, Some(&side)).unwrap_err().to_string();
    assert!(err.contains("com_kpp"), "{err}");
    // A side file naming a body the model lacks.
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let side = SideFile::parse("trunk = \"chest\"", "humanoid26.robot.toml").unwrap();
    let err = Robot::new(model.clone(), Some(&side)).unwrap_err().to_string();
    assert!(err.contains("chest"), "{err}");
    // A model without feet cannot make a world with a controller.
    let arm = "<mujoco><worldbody><body name=\"b\"><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>";
    let err = World::new(ptsc::mjcf::load_str(arm, "arm.xml").unwrap(), WorldSettings::default()).unwrap_err();
    assert!(err.to_string().contains("feet"), "{err}");
    // Sole points from the side file replace the inferred ones.
    let side = SideFile::parse(
        "[feet.left]\nsole_points = [[0.0, 0.0, -0.06825], [0.2, 0.0, -0.06825], [0.1, 0.04, -0.06825]]",
        "humanoid26.robot.toml",
    )
    .unwrap();
    let r = Robot::new(model, Some(&side)).unwrap();
    assert_eq!(r.description.feet[0].sole.len(), 3);
    assert_eq!(r.description.feet[1].sole.len(), 4);
}

/// humanoid26's measures are the reference of the scaling (every factor
/// exactly 1, so its behaviors are bit for bit the unscaled ones); the other
/// robots' factors are their sizes over it, and the rule of
/// `BehaviorSettings::scaled` gives times × √λ, lengths × λ, kp ÷ λ, kd ÷ √λ,
/// angular momenta × μ λ^1.5.
#[test]
fn behaviors_scale_with_the_robot() {
    use ptsc::behavior::{BehaviorSettings, BodyMeasures, BodyScale};
    let h26 = Robot::humanoid26().unwrap();
    let m = BodyMeasures::of(&h26.model, &h26.description);
    let r = ptsc::robot::HUMANOID26_MEASURES;
    assert!((m.leg_length - r.leg_length).abs() < 1e-12 && (m.foot_length - r.foot_length).abs() < 1e-12 && m.mass == r.mass && (m.arm_inertia - r.arm_inertia).abs() < 1e-12, "{m:?}");
    assert_eq!(BodyScale::of(&h26.model, &h26.description), BodyScale::ONE);
    let b = BehaviorSettings::default();
    assert_eq!(b.scaled(&BodyScale::ONE), b, "scale 1 changes nothing");

    let op3 = load("robotis_op3/op3.xml");
    let s = BodyScale::of(&op3.model, &op3.description);
    let om = BodyMeasures::of(&op3.model, &op3.description);
    assert!((s.length - om.leg_length / r.leg_length).abs() < 1e-12 && (s.mass - om.mass / r.mass).abs() < 1e-12);
    assert!((0.2..0.35).contains(&s.length), "OP3's legs are a quarter of humanoid26's: {s:?}");

    let four = BodyScale { length: 4.0, foot: 0.5, mass: 2.0 };
    let x = b.scaled(&four);
    let close = |a: f64, e: f64| (a - e).abs() <= 1e-12 * e.abs().max(1.0);
    assert!(close(x.kick.swing_time, 2.0 * b.kick.swing_time) && close(x.settle_time, 2.0 * b.settle_time));
    assert!(close(x.kick.lift_height, 4.0 * b.kick.lift_height) && close(x.jump.squat_depth, 4.0 * b.jump.squat_depth));
    assert!(close(x.jump.squat_back, 0.5 * b.jump.squat_back), "the squat's move toward the toes goes with the foot");
    assert!(close(x.jump.thrust_vz, 2.0 * b.jump.thrust_vz) && close(x.touchdown_speed, 2.0 * b.touchdown_speed));
    assert!(close(x.com_kp, b.com_kp / 4.0) && close(x.swing_kd, b.swing_kd / 2.0));
    assert!(close(x.jump.thrust_pitch_momentum, 16.0 * b.jump.thrust_pitch_momentum));
    assert!(close(x.angular_momentum_weight, b.angular_momentum_weight / 4.0));
    assert_eq!((x.kick.theta_forward, x.jump.knee_threshold, x.kick.gamma, x.arm_weight), (b.kick.theta_forward, b.jump.knee_threshold, b.kick.gamma, b.arm_weight));
    let off = BehaviorSettings { scale_to_robot: false, ..b.clone() };
    assert_eq!(off.scaled(&four), off, "scale_to_robot = false takes the numbers as they are");
    // The verdict "balanced" scales the same way: speeds × √λ, rates ÷ √λ, the margin × λ.
    let c = ptsc::scenario::measure::BalanceCriteria::default();
    assert_eq!(c.scaled(&BodyScale::ONE), c);
    let y = c.scaled(&four);
    assert!(close(y.max_com_speed, 2.0 * c.max_com_speed) && close(y.max_joint_speed, c.max_joint_speed / 2.0) && close(y.min_margin, 4.0 * c.min_margin), "{y:?}");
}

/// Runs `behavior` on a shipped robot (its side file's defaults, scaled to it)
/// on flat ground and returns the summary.
fn behavior_run(file: &str, behavior: Behavior, hz: f64, arms_locked: bool) -> ptsc::scenario::RunSummary {
    let robot = load(file);
    let mut b = robot.behavior_defaults().unwrap();
    b.arms_locked = arms_locked;
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: hz, behavior: b, ..WorldSettings::default() },
        behavior,
        robot: Some(Arc::new(robot)),
        ..ScenarioSettings::default()
    };
    let (sum, _, _) = run(&s).unwrap();
    eprintln!("{file} {behavior:?} {hz} Hz: {sum:?}");
    sum
}

fn stands_after(file: &str, behavior: Behavior, hz: f64) -> ptsc::scenario::RunSummary {
    let sum = behavior_run(file, behavior, hz, false);
    assert!(!sum.fell, "{file} {behavior:?} at {hz} Hz: fell ({} at {} s in {})", sum.fall_point, sum.fall_time_s, sum.fall_state);
    assert!(sum.success && sum.completed, "{file} {behavior:?} at {hz} Hz: not balanced after it: {sum:?}");
    sum
}

/// The kick on ROBOTIS OP3 (a quarter of humanoid26's size, 3 kg) and on
/// Unitree G1 (its side file's arm weight) with humanoid26's defaults scaled:
/// the whole state machine, back to Balance, standing.
#[test]
fn op3_and_g1_kick_and_stand() {
    let sum = stands_after("robotis_op3/op3.xml", Behavior::Kick, 200.0);
    assert!(sum.peak_com_rise_m < 0.02);
    let g1 = stands_after("unitree_g1/g1.xml", Behavior::Kick, 200.0);
    // Emergent arm swing: the shoulders move in the kick with the arms free.
    assert!(g1.shoulder_excursion_deg.left > 5.0 && g1.shoulder_excursion_deg.right > 5.0, "{:?}", g1.shoulder_excursion_deg);
}

#[test]
fn op3_kicks_at_1khz() {
    stands_after("robotis_op3/op3.xml", Behavior::Kick, 1000.0);
}

/// G1's standing broad jump at 200 Hz and 1 kHz: a real flight (both soles
/// off, the CoM up), forward, landing on both feet and balanced after it,
/// its arms swinging in the thrust without turning over. Its `stand`
/// keyframe has straight knees; the nominal stance bends them to
/// `nominal_knee` (with them straight the squat was a hip hinge on the knee
/// stops, and the jump fell).
#[test]
fn g1_jumps_lands_and_stands_at_200_hz_and_1_khz() {
    for hz in [200.0, 1000.0] {
        let s = stands_after("unitree_g1/g1.xml", Behavior::Jump, hz);
        assert!(s.flight_angular_momentum.iter().all(|x| x.is_finite()), "{hz} Hz: no flight: {s:?}");
        assert!(s.peak_com_rise_m > 0.02, "{hz} Hz: {s:?}");
        assert!(s.jump_distance_m > 0.2, "{hz} Hz: jumped only {} m", s.jump_distance_m);
        // Taking off, k_G about y is backward (thrust_pitch_momentum), not the
        // forward spin of an uneven takeoff.
        assert!(s.flight_angular_momentum[1] < 0.0, "{hz} Hz: {:?}", s.flight_angular_momentum);
        let sh = s.shoulder_excursion_deg;
        assert!(sh.left > 5.0 && sh.right > 5.0 && sh.left < 90.0 && sh.right < 90.0, "{hz} Hz: {sh:?}");
    }
}

/// OP3's jump (Squat → Thrust → Flight → Land → Balance, standing after it),
/// and the arms-locked comparison of Fig. 9: free, its shoulders swing in the
/// thrust; pinned, they do not.
#[test]
fn op3_jumps_with_and_without_arm_swing() {
    let free = stands_after("robotis_op3/op3.xml", Behavior::Jump, 200.0);
    assert!(free.touchdown_time_s.is_finite(), "the jump reached Land");
    let locked = behavior_run("robotis_op3/op3.xml", Behavior::Jump, 200.0, true);
    assert!(locked.success, "{locked:?}");
    let (f, l) = (free.shoulder_excursion_deg, locked.shoulder_excursion_deg);
    assert!(f.left > 5.0 && f.right > 5.0, "free arms swing in the thrust: {f:?}");
    assert!(l.left < 1.0 && l.right < 1.0, "locked arms do not: {l:?}");
}

/// The dm_control humanoid kicks and stands at 200 Hz and 1 kHz (its side
/// file's smaller γ: the controller does not know its narrow joint ranges).
#[test]
fn dm_control_humanoid_kicks_and_stands_at_200_hz_and_1_khz() {
    for hz in [200.0, 1000.0] {
        let sum = stands_after("dm_control_humanoid/humanoid.xml", Behavior::Kick, hz);
        let e = sum.shoulder_excursion_deg;
        assert!(e.left > 5.0 && e.right > 5.0, "its arms swing in the kick at {hz} Hz: {e:?}");
    }
}

/// The jump on a shipped robot (its defaults, `sets` on top, flat ground):
/// its summary, and the longest stretch with both soles' vertical forces zero
/// in the telemetry (s; one row per control period).
fn jump_airborne(file: &str, hz: f64, sets: &[(&str, f64)]) -> (ptsc::scenario::RunSummary, f64) {
    let robot = load(file);
    let mut b = robot.behavior_defaults().unwrap();
    for &(k, v) in sets {
        b.set(k, v).unwrap();
    }
    let s = ScenarioSettings {
        world: WorldSettings { control_hz: hz, behavior: b, ..WorldSettings::default() },
        behavior: Behavior::Jump,
        robot: Some(Arc::new(robot)),
        record: true,
        ..ScenarioSettings::default()
    };
    let (sum, rows, _) = run(&s).unwrap();
    let (mut run_len, mut longest) = (0usize, 0usize);
    for r in rows.chunks_exact(ptsc::world::TELEMETRY_STRIDE).map(ptsc::world::TelemetryRow::read) {
        run_len = if r.left_foot_fz == 0.0 && r.right_foot_fz == 0.0 { run_len + 1 } else { 0 };
        longest = longest.max(run_len);
    }
    let airborne = longest as f64 / hz;
    eprintln!("{file} jump {hz} Hz {sets:?}: airborne {:.0} ms, {sum:?}", airborne * 1e3);
    (sum, airborne)
}

/// The dm_control humanoid's jump lands and stands at 200 Hz and 1 kHz, with
/// both soles off the ground. Its knees are weak (0.24 m g L): its takeoff
/// does not carry the CoM back up to the landing height, and the jump's rule
/// for such a takeoff (the feet tuck `land_lift` from where they are instead
/// of the legs extending to the nominal offset) keeps the soles from pressing
/// back into the ground in Flight, which had pitched it forward and made it
/// fall after the landing. A short hop, not yet a broad jump (docs/robots.md).
#[test]
fn dm_control_humanoid_jumps_lands_and_stands_at_200_hz_and_1_khz() {
    for hz in [200.0, 1000.0] {
        let (s, airborne) = jump_airborne("dm_control_humanoid/humanoid.xml", hz, &[]);
        assert!(!s.fell && s.success && s.completed, "{hz} Hz: {s:?}");
        assert!(s.touchdown_time_s.is_finite() && s.flight_angular_momentum.iter().all(|x| x.is_finite()), "{hz} Hz: no flight: {s:?}");
        assert!(airborne >= 0.04, "{hz} Hz: both soles off the ground only {:.0} ms", airborne * 1e3);
        // It takes off without the forward spin (+6 N·m·s) that the soles
        // pressing back into the ground gave it.
        assert!(s.flight_angular_momentum[1].abs() < 2.0, "{hz} Hz: {:?}", s.flight_angular_momentum);
    }
}

/// Unitree H1's jump lands and stands at 200 Hz and 1 kHz (at 1 kHz it fell
/// in the Balance after the landing before the weak-takeoff rule above).
#[test]
fn unitree_h1_jumps_lands_and_stands_at_200_hz_and_1_khz() {
    for hz in [200.0, 1000.0] {
        let (s, airborne) = jump_airborne("unitree_h1/h1.xml", hz, &[]);
        assert!(!s.fell && s.success && s.completed, "{hz} Hz: {s:?}");
        assert!(airborne >= 0.1 && s.jump_distance_m > 0.1, "{hz} Hz: airborne {airborne} s, {} m", s.jump_distance_m);
    }
}

/// OP3's servos are modelled with a viscous damping of 1.084 N·m·s/rad on
/// every joint (a no-load speed of 5 / 1.084 = 4.6 rad/s), which the
/// controller does not know: at the defaults its jump is a hop with the soles
/// never both off the ground (docs/robots.md). A deeper squat, a takeoff at
/// bent knees and a higher tuck (these settings, in humanoid26's units) give
/// it a flight of both soles, and it lands and stands at 200 Hz and 1 kHz.
#[test]
fn op3_leaves_the_ground_with_a_deep_squat_and_stands() {
    let sets = [("jump.squat_depth", 0.4), ("jump.knee_threshold", 1.5), ("jump.land_lift", 0.15)];
    for hz in [200.0, 1000.0] {
        let (s, airborne) = jump_airborne("robotis_op3/op3.xml", hz, &sets);
        assert!(!s.fell && s.success && s.completed, "{hz} Hz: {s:?}");
        assert!(airborne >= 0.02, "{hz} Hz: both soles off the ground only {:.0} ms", airborne * 1e3);
    }
}

/// A push sweep one of whose runs blows the simulation up goes on and counts
/// the run as a failure that fell (a light unactuated finger past the
/// simulator's `max_speed`, as Talos's once did at 60 N·s): here a robot whose
/// every run blows up.
#[test]
fn a_push_sweep_counts_a_blow_up_as_a_failure() {
    let model = ptsc::mjcf::load_str(&crate::support::stiff_finger_humanoid26(), "stiff_finger.xml").unwrap();
    let robot = Robot::new(model, None).unwrap();
    let sweep = ptsc::scenario::PushSweepSettings {
        scenario: ScenarioSettings { world: WorldSettings { control_hz: 200.0, ..WorldSettings::default() }, robot: Some(Arc::new(robot)), ..ScenarioSettings::default() },
        steps: 1,
        ..ptsc::scenario::PushSweepSettings::default()
    };
    let backward = [-1.0, 0.0, 0.0];
    let top = ptsc::scenario::push_run(&sweep, backward, sweep.max_ns);
    assert!(matches!(top, Err(ptsc::error::Error::Sim(ptsc::error::SimError::BlewUp { .. }))), "the run should blow up: {top:?}");
    let r = ptsc::scenario::push_sweep(&sweep, backward).expect("the sweep goes on past a blow-up");
    assert_eq!(r.runs, 2);
    assert_eq!(r.failures_fell, vec![true, true], "each blow-up is a failure that fell");
    assert_eq!((r.recovered_ns, r.failed_ns), (0.0, 30.0));
}
