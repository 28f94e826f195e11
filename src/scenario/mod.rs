//! Headless scenario runs (the tests, the `ptsc run` CLI and any bench use
//! this one code path, through [`World`]): balance, then trigger a behavior,
//! run until it has finished and the robot has stood balanced for a while,
//! and summarize what the paper's figures show.
//!
//! Success is judged from the simulator's state only
//! ([`measure::check_balance_with_fall`]): no extra contact
//! point on a body other than the feet (hands, arms, knees, shanks, pelvis,
//! head; [`World::fell`]) ever touched the ground — a foot box's edge or
//! upper corner brushing a bump or a step edge is the foot, not a fall, as
//! the issue lists the extra points — and at the end the
//! robot stood balanced (CoM ground projection inside the polygon of the sole
//! points in contact, CoM and joint speeds near zero) for `hold` seconds.

pub mod measure;

use measure::{check_balance_with_fall, BalanceCriteria};
use crate::behavior::{Behavior, State};
use crate::dynamics::{ccrba, center_of_mass, forward_kinematics};
use crate::error::{Error, SimError};
use crate::model::Data;
use crate::world::{TelemetryRow, World, WorldSettings, TELEMETRY_STRIDE};

/// What to run.
#[derive(Clone, Debug)]
pub struct ScenarioSettings {
    pub world: WorldSettings,
    pub behavior: Behavior,
    /// Balancing before the trigger (s). Default 0.5.
    pub warmup: f64,
    /// How long the robot must stand balanced at the end (s). Default 2.0.
    pub hold: f64,
    /// Longest run after the trigger (s). Default 10.
    pub max_time: f64,
    /// For balance: run exactly this long after the trigger (s), judged over the last `hold`. Default 10.
    pub balance_time: f64,
    /// Thresholds of "balanced", humanoid26's: scaled to the robot
    /// ([`BalanceCriteria::scaled`]) when its behaviors are
    /// (`scale_to_robot`, the default).
    pub criteria: BalanceCriteria,
    /// Keep every telemetry row (for the CSV). Default false.
    pub record: bool,
    /// Pushes applied during the run (times after the trigger). Default none.
    pub pushes: Vec<ScenarioPush>,
    /// Start from this configuration (qpos, at rest) instead of the world's
    /// initial stance. Default none.
    pub initial_q: Option<Vec<f64>>,
    /// The robot (model and description, e.g. [`crate::robot::Robot::load`]).
    /// Default none: the embedded models/humanoid26.xml.
    pub robot: Option<std::sync::Arc<crate::robot::Robot>>,
}

/// A push on a body during a scenario: `force` (N, world axes) at the body's
/// CoM for `duration` s, starting `time` s after the trigger (rounded up to
/// the scenario's 10 ms check interval).
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioPush {
    /// The pushed body by name; "" is the robot's trunk.
    pub body: String,
    pub time: f64,
    pub force: [f64; 3],
    pub duration: f64,
}

impl Default for ScenarioSettings {
    fn default() -> Self {
        ScenarioSettings {
            world: WorldSettings::default(),
            behavior: Behavior::Balance,
            warmup: 0.5,
            hold: 2.0,
            max_time: 10.0,
            balance_time: 10.0,
            criteria: BalanceCriteria::default(),
            record: false,
            pushes: Vec::new(),
            initial_q: None,
            robot: None,
        }
    }
}

/// Median and 95th percentile (ms).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Percentiles {
    pub median: f64,
    pub p95: f64,
}

/// Left and right (deg).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct LeftRight {
    pub left: f64,
    pub right: f64,
}

/// The summary of a run (`ptsc run --summary-json`).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct RunSummary {
    pub behavior: String,
    pub success: bool,
    /// A point on a body other than the feet (hands, knees, pelvis, head...) touched the ground ([`World::fell`]).
    pub fell: bool,
    /// The first touch that made `fell` true ([`World::first_fall`]): time after
    /// the trigger (s; negative: during the warm-up), the contact point's name,
    /// the state then; NaN and empty strings when it did not fall.
    pub fall_time_s: f64,
    pub fall_point: String,
    pub fall_state: String,
    /// Jump: the centroidal angular momentum k_G (N·m·s, world axes) in flight,
    /// sampled at the first 10 ms check with no foot switch closed (it is
    /// conserved until touchdown); NaN otherwise. Its y part sets how far the
    /// body pitches before landing.
    pub flight_angular_momentum: [f64; 3],
    /// Jump: time of the first touchdown (the first Land row) after the trigger (s); NaN otherwise.
    pub touchdown_time_s: f64,
    /// Any non-sole point touched, foot-box corners and edges included (the simulator's latch; informative).
    pub touched_non_sole: bool,
    pub final_state: String,
    /// The state machine reached its final Balance.
    pub completed: bool,
    /// Time stood balanced at the end (s).
    pub balanced_time_s: f64,
    /// Rear heel's displacement along x from the trigger to the end (m).
    pub jump_distance_m: f64,
    /// Highest CoM height after the trigger (m, world z) and its rise above the CoM height at the trigger (m).
    pub peak_com_height_m: f64,
    pub peak_com_rise_m: f64,
    /// The phase the angle statistics cover: Thrust (jump), Kick (kick), everything after the trigger (balance).
    pub key_phase: String,
    /// Largest |torso pitch| in the key phase (deg), and its signed extremes.
    pub torso_pitch_max_deg: f64,
    pub torso_pitch_min_signed_deg: f64,
    pub torso_pitch_max_signed_deg: f64,
    /// How far the torso pitches during the key phase: max − min of the pitch (deg).
    /// The squat's forward lean sets `torso_pitch_max_deg`; this is the rotation itself.
    pub torso_pitch_excursion_deg: f64,
    /// Jump: torso pitch (deg, positive forward) over Flight: its signed extremes,
    /// max − min, and the pitch at touchdown (the first Land row); NaN otherwise.
    pub flight_torso_pitch_min_deg: f64,
    pub flight_torso_pitch_max_deg: f64,
    pub flight_torso_pitch_excursion_deg: f64,
    pub touchdown_torso_pitch_deg: f64,
    /// Shoulder excursion (max − min of the sagittal shoulder angle) in the key phase (deg).
    pub shoulder_excursion_deg: LeftRight,
    /// The same over the whole run after the trigger (deg).
    pub shoulder_excursion_total_deg: LeftRight,
    pub solve_ms: Percentiles,
    /// The control rate that ran (Hz).
    pub control_hz: f64,
    pub formulation: String,
    pub terrain: String,
    pub arms_locked: bool,
    /// Simulated time (s) in total.
    pub duration_s: f64,
    /// Final balance check values.
    pub final_margin_m: f64,
    pub final_com_speed: f64,
    pub final_max_joint_speed: f64,
    /// Largest horizontal distance of the CoM from where it was at the trigger, over the run after it (m).
    pub max_com_drift_m: f64,
    /// Simulation steps of the whole run (from t = 0) in which the simulator
    /// flagged at least one sole point slipping (its per-point stick-slip flags).
    pub slip_steps: u64,
    /// The same, counted after the trigger only.
    pub slip_steps_after_trigger: u64,
    /// The same, counted from the first touchdown of a jump (its first Land
    /// state) on; 0 for the other behaviors.
    pub slip_steps_after_touchdown: u64,
    /// How far the feet slid after a jump's landing: the largest horizontal
    /// displacement of a sole corner from the first instant both foot switches
    /// are closed in Land to the end of the run (m); NaN for the other behaviors.
    pub sole_slide_after_touchdown_m: f64,
    /// The simulator's ground friction outside patches and the controller's assumed μ.
    pub ground_friction: f64,
    pub controller_friction: f64,
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

/// The x of the rearmost sole point (a heel).
fn rear_heel_x(world: &mut World) -> f64 {
    world.sole_positions().iter().map(|p| p[0]).fold(f64::INFINITY, f64::min)
}

/// Horizontal positions of the sole points, in the description's order.
fn sole_corners_xy(world: &mut World) -> Vec<[f64; 2]> {
    world.sole_positions().iter().map(|p| [p[0], p[1]]).collect()
}

/// Runs the scenario; returns the summary, the recorded telemetry rows
/// (`TELEMETRY_STRIDE` values each, empty unless `record`) and the world.
pub fn run(settings: &ScenarioSettings) -> Result<(RunSummary, Vec<f64>, World), Error> {
    let mut world = match &settings.robot {
        Some(robot) => World::for_robot(crate::robot::Robot::clone(robot), settings.world.clone())?,
        None => World::humanoid(settings.world.clone())?,
    };
    let model = world.model().clone();
    let criteria = match settings.world.behavior.scale_to_robot {
        true => settings.criteria.scaled(&crate::robot::BodyScale::of(&model, world.description())),
        false => settings.criteria,
    };
    let mut data = Data::new(&model);
    let mut rows: Vec<f64> = Vec::new();
    if let Some(q) = &settings.initial_q {
        world.set_robot_state(q, &vec![0.0; model.nv])?;
    }
    world.advance(settings.warmup)?;
    world.take_telemetry();
    let t0 = world.time();
    let heel0 = rear_heel_x(&mut world);
    forward_kinematics(&model, &mut data, world.simulator().q(), world.simulator().v());
    center_of_mass(&model, &mut data);
    let com_z0 = data.com.z;
    let com_xy0 = [data.com.x, data.com.y];
    let slip0 = world.sole_slip_steps();
    let mut max_drift = 0.0f64;
    let mut pushed = vec![false; settings.pushes.len()];
    let mut touchdown_slip0: Option<u64> = None;
    let mut landed_corners: Option<Vec<[f64; 2]>> = None;
    world.trigger(settings.behavior)?;
    let key_state = match settings.behavior {
        Behavior::Jump => Some(State::Thrust),
        Behavior::Kick => Some(State::Kick),
        Behavior::Balance => None,
    };
    let (mut solve, mut peak_z) = (Vec::new(), f64::NEG_INFINITY);
    let mut key = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    let mut total = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    let mut flight = [f64::INFINITY, f64::NEG_INFINITY];
    let mut touchdown_pitch = f64::NAN;
    let mut touchdown_time = f64::NAN;
    let mut flight_k = [f64::NAN; 3];
    let chunk = 0.01;
    let mut prev_shoulder: [Option<f64>; 2] = [None, None];
    let mut balanced_since: Option<f64> = None;
    let check = loop {
        for (p, done) in settings.pushes.iter().zip(pushed.iter_mut()) {
            if !*done && world.time() - t0 >= p.time - 1e-9 {
                // An empty body name is the robot's trunk.
                let body = if p.body.is_empty() { world.trunk_name().to_string() } else { p.body.clone() };
                world.push(&body, p.force, p.duration, None)?;
                *done = true;
            }
        }
        world.advance(chunk)?;
        for r in world.take_telemetry().chunks_exact(TELEMETRY_STRIDE) {
            let row = TelemetryRow::read(r);
            if row.solve_ms.is_finite() {
                solve.push(row.solve_ms);
            }
            peak_z = peak_z.max(row.com_z);
            max_drift = max_drift.max(((row.com_x - com_xy0[0]).powi(2) + (row.com_y - com_xy0[1]).powi(2)).sqrt());
            // Shoulder angles are atan2 values in (−180°, 180°]: unwrap them so an
            // arm that swings over the top counts its whole excursion.
            let unwrap = |prev: &mut Option<f64>, a: f64| {
                let u = match *prev {
                    Some(p) => p + (a - p + 180.0).rem_euclid(360.0) - 180.0,
                    None => a,
                };
                *prev = Some(u);
                u
            };
            let pitch = row.torso_pitch_deg;
            let (l, rr) = (unwrap(&mut prev_shoulder[0], row.left_shoulder_deg), unwrap(&mut prev_shoulder[1], row.right_shoulder_deg));
            total = [total[0].min(l), total[1].max(l), total[2].min(rr), total[3].max(rr)];
            let state = row.state();
            if state == Some(State::Flight) {
                flight = [flight[0].min(pitch), flight[1].max(pitch)];
            }
            if state == Some(State::Land) && touchdown_pitch.is_nan() {
                touchdown_pitch = pitch;
                touchdown_time = row.time - t0;
            }
            if key_state.map_or(true, |k| state == Some(k)) {
                key = [key[0].min(pitch), key[1].max(pitch), key[2].min(l), key[3].max(l), key[4].min(rr), key[5].max(rr)];
            }
            if settings.record {
                rows.extend_from_slice(r);
            }
        }
        let t = world.time();
        if flight_k[0].is_nan() && world.state() == Some(State::Flight) && world.foot_switches() == [false, false] {
            ccrba(&model, &mut data, world.simulator().q(), world.simulator().v());
            let k = data.centroidal_momentum.angular;
            flight_k = [k.x, k.y, k.z];
        }
        if touchdown_slip0.is_none() && world.state() == Some(State::Land) {
            touchdown_slip0 = Some(world.sole_slip_steps());
        }
        if landed_corners.is_none() && world.state() == Some(State::Land) && world.foot_switches() == [true, true] {
            landed_corners = Some(sole_corners_xy(&mut world));
        }
        forward_kinematics(&model, &mut data, world.simulator().q(), world.simulator().v());
        center_of_mass(&model, &mut data);
        let check = check_balance_with_fall(world.simulator(), &data, &criteria, world.fell());
        if check.balanced && world.behavior_finished() {
            balanced_since.get_or_insert(t);
        } else {
            balanced_since = None;
        }
        let elapsed = t - t0;
        let held = balanced_since.map_or(0.0, |s| t - s);
        let done = match settings.behavior {
            Behavior::Balance => elapsed >= settings.balance_time - 1e-9,
            _ => held >= settings.hold - 1e-9 || check.fell,
        };
        if done || elapsed >= settings.max_time - 1e-9 {
            break check;
        }
    };
    let t = world.time();
    let held = balanced_since.map_or(0.0, |s| t - s);
    solve.sort_by(f64::total_cmp);
    let span = |lo: f64, hi: f64| if hi >= lo { hi - lo } else { f64::NAN };
    let ws = world.settings().clone();
    let first_fall = world.first_fall();
    let slide = landed_corners.map_or(f64::NAN, |before| {
        let after = sole_corners_xy(&mut world);
        before.iter().zip(&after).map(|(b, a)| crate::math::hypot(a[0] - b[0], a[1] - b[1])).fold(0.0, f64::max)
    });
    let summary = RunSummary {
        behavior: settings.behavior.name().to_string(),
        success: !check.fell && held >= settings.hold - 1e-9 && world.behavior_finished(),
        fell: check.fell,
        fall_time_s: first_fall.map_or(f64::NAN, |f| f.time - t0),
        fall_point: first_fall.map_or(String::new(), |f| world.simulator().contact_points()[f.point].name.clone()),
        touchdown_time_s: touchdown_time,
        flight_angular_momentum: flight_k,
        fall_state: first_fall.map_or(String::new(), |f| world.state_names().get(f.state).copied().unwrap_or("?").to_string()),
        touched_non_sole: world.touched_non_sole(),
        final_state: world.state_name().to_string(),
        completed: world.behavior_finished(),
        balanced_time_s: held,
        jump_distance_m: rear_heel_x(&mut world) - heel0,
        peak_com_height_m: peak_z,
        peak_com_rise_m: peak_z - com_z0,
        key_phase: match settings.behavior {
            Behavior::Jump => "Thrust",
            Behavior::Kick => "Kick",
            Behavior::Balance => "all",
        }
        .to_string(),
        torso_pitch_max_deg: key[0].abs().max(key[1].abs()),
        torso_pitch_min_signed_deg: key[0],
        torso_pitch_max_signed_deg: key[1],
        torso_pitch_excursion_deg: span(key[0], key[1]),
        flight_torso_pitch_min_deg: if flight[1] >= flight[0] { flight[0] } else { f64::NAN },
        flight_torso_pitch_max_deg: if flight[1] >= flight[0] { flight[1] } else { f64::NAN },
        flight_torso_pitch_excursion_deg: span(flight[0], flight[1]),
        touchdown_torso_pitch_deg: touchdown_pitch,
        shoulder_excursion_deg: LeftRight { left: span(key[2], key[3]), right: span(key[4], key[5]) },
        shoulder_excursion_total_deg: LeftRight { left: span(total[0], total[1]), right: span(total[2], total[3]) },
        solve_ms: Percentiles { median: percentile(&solve, 0.5), p95: percentile(&solve, 0.95) },
        control_hz: 1.0 / world.control_period(),
        formulation: ws.controller.formulation.name().to_string(),
        terrain: ws.terrain.name().to_string(),
        arms_locked: ws.behavior.arms_locked,
        duration_s: t,
        final_margin_m: check.margin.unwrap_or(f64::NAN),
        final_com_speed: check.com_speed,
        final_max_joint_speed: check.max_joint_speed,
        max_com_drift_m: max_drift,
        slip_steps: world.sole_slip_steps(),
        slip_steps_after_trigger: world.sole_slip_steps() - slip0,
        slip_steps_after_touchdown: touchdown_slip0.map_or(0, |s0| world.sole_slip_steps() - s0),
        sole_slide_after_touchdown_m: slide,
        ground_friction: ws.ground_friction,
        controller_friction: ws.controller.friction_coefficient,
    };
    Ok((summary, rows, world))
}

/// The result of [`push_sweep`] in one direction.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct PushSweep {
    /// Unit direction of the push (world axes).
    pub direction: [f64; 3],
    /// Largest impulse (N·s) recovered, and the smallest one that was not (the bracket).
    pub recovered_ns: f64,
    pub failed_ns: f64,
    /// Whether the failures in the sweep were falls (an extra contact point touched).
    pub failures_fell: Vec<bool>,
    /// Runs made.
    pub runs: usize,
}

/// How a push sweep is run.
#[derive(Clone, Debug)]
pub struct PushSweepSettings {
    /// The base scenario (its behavior is forced to balance, its pushes replaced).
    /// Default: warm-up 1.5 s, so the initial settling is over before the push.
    pub scenario: ScenarioSettings,
    /// The pushed body. Default "" : the robot's trunk (at about the CoM's height).
    pub body: String,
    /// Push duration (s). Default 0.1.
    pub duration: f64,
    /// Push start after the trigger (s). Default 0.5.
    pub time: f64,
    /// Run length after the trigger (s): the robot must stand balanced for the
    /// scenario's `hold` at its end. Default 4.
    pub run_time: f64,
    /// Impulse bracket (N·s) and bisection steps. Defaults 0, 60, 8.
    pub min_ns: f64,
    pub max_ns: f64,
    pub steps: usize,
}

impl Default for PushSweepSettings {
    fn default() -> Self {
        PushSweepSettings {
            scenario: ScenarioSettings { warmup: 1.5, ..ScenarioSettings::default() },
            body: String::new(),
            duration: 0.1,
            time: 0.5,
            run_time: 4.0,
            min_ns: 0.0,
            max_ns: 60.0,
            steps: 8,
        }
    }
}

/// Balancing, one push of `impulse` N·s along `direction` (unit): the summary of that run.
pub fn push_run(sweep: &PushSweepSettings, direction: [f64; 3], impulse: f64) -> Result<RunSummary, Error> {
    let f = impulse / sweep.duration;
    let s = ScenarioSettings {
        behavior: Behavior::Balance,
        balance_time: sweep.run_time,
        pushes: vec![ScenarioPush {
            body: sweep.body.clone(),
            time: sweep.time,
            force: [f * direction[0], f * direction[1], f * direction[2]],
            duration: sweep.duration,
        }],
        ..sweep.scenario.clone()
    };
    Ok(run(&s)?.0)
}

/// One run of a sweep: (success, fell). A run whose simulation blew up (a
/// push big enough to throw the robot, e.g. a light unactuated finger past the
/// simulator's `max_speed`) is a failure that fell, not the end of the sweep;
/// any other error (bad settings) still ends it.
fn push_outcome(sweep: &PushSweepSettings, direction: [f64; 3], impulse: f64) -> Result<(bool, bool), Error> {
    match push_run(sweep, direction, impulse) {
        Ok(r) => Ok((r.success, r.fell)),
        Err(Error::Sim(SimError::BlewUp { .. })) => Ok((false, true)),
        Err(e) => Err(e),
    }
}

/// Bisection for the largest impulse (N·s) along `direction` after which the
/// robot, balancing, does not fall (no extra contact point touches) and ends
/// balanced (judged from the simulator, see [`run`]). Assumes a bigger push
/// is never easier; the bracket's upper end is checked to fail.
pub fn push_sweep(sweep: &PushSweepSettings, direction: [f64; 3]) -> Result<PushSweep, Error> {
    let (mut lo, mut hi) = (sweep.min_ns, sweep.max_ns);
    let mut out = PushSweep { direction, ..PushSweep::default() };
    let (top_success, top_fell) = push_outcome(sweep, direction, hi)?;
    out.runs += 1;
    if top_success {
        out.recovered_ns = hi;
        out.failed_ns = f64::INFINITY;
        return Ok(out);
    }
    out.failures_fell.push(top_fell);
    for _ in 0..sweep.steps {
        let mid = 0.5 * (lo + hi);
        let (success, fell) = push_outcome(sweep, direction, mid)?;
        out.runs += 1;
        if success {
            lo = mid;
        } else {
            out.failures_fell.push(fell);
            hi = mid;
        }
    }
    out.recovered_ns = lo;
    out.failed_ns = hi;
    Ok(out)
}
