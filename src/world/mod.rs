//! The composition root: one [`World`] owns the model, the simulator and the
//! control layer (the behavior state machines of `crate::behavior` driving the
//! PTSC controller), and advances them together with [`World::step`].
//!
//! One simulation step is Δt_sim ([`crate::sim::SimSettings::timestep`], 0.5 ms by
//! default); the control layer runs every `steps_per_control` steps (the
//! control rate, 1 kHz by default) and its actuator command is held in
//! between (zero-order hold), as on a real robot. Once per control period the
//! world also records one telemetry row (the time series the page plots and
//! the CLI writes): the paper's shoulder and torso angles (Fig. 6, 9), the
//! solve times (Fig. 7), the contact forces, the CoM.
//!
//! The control layer sees only the robot's state (q, v, t) and the binary
//! foot switches, never the terrain or the contact forces (as in the paper);
//! the world reads those from the simulator for drawing and telemetry only.
//!
//! Nothing in [`World::step`] allocates: every buffer is sized in [`World::new`].
//!
//! Files: this one (the `World`, its step and its commands), `settings.rs`
//! (what a world can be told), `options.rs` (the same as the page's flat
//! options), `brain.rs` (behaviors + controller, or nothing), `telemetry.rs`
//! (one row per control period), `views.rs` (poses, contacts, support polygon
//! and terrain for drawing), `status.rs` (the HUD's snapshot).
//!
//! ```
//! use ptsc::world::{World, WorldSettings};
//! let mut world = World::humanoid(WorldSettings::default()).unwrap();
//! world.step(200).unwrap(); // 0.1 s
//! assert!((world.time() - 0.1).abs() < 1e-9);
//! assert!(world.trigger_name("moonwalk").is_err());
//! ```

pub use crate::behavior::Behavior;
use crate::dynamics::{center_of_mass, forward_kinematics, forward_kinematics_pose};
use crate::error::Error;
use crate::geometry;
use crate::model::{Data, Model};
use crate::robot::{Robot, RobotDescription};
use crate::sim::{ContactKind, FootPoints, Simulator, SolePointSpec};
use crate::spatial::Vector3;
use std::sync::Arc;

mod brain;
mod edits;
mod inspect;
pub mod options;
mod settings;
mod status;
mod telemetry;
mod views;

/// The most simulation steps one call of [`World::step`] or [`World::advance`]
/// runs (10 s at the default 0.5 ms step): a caller, a web page above all,
/// cannot freeze itself by asking for hours of simulated time at once.
pub const MAX_STEPS_PER_CALL: usize = 20_000;
use settings::invalid;
pub use settings::{InitialStance, WorldSettings, MAX_FRICTION, MAX_TELEMETRY_CAPACITY, MIN_CONTROL_HZ};
pub use telemetry::{write_csv, TelemetryRow, TELEMETRY_FIELDS, TELEMETRY_STRIDE};
pub use options::{OptionError, DEMO_OPTIONS_TS, OPTION_NAMES};
pub use status::{LevelSummary, TaskReport, WorldStatus};
pub use edits::{LiveEdits, StackOrders, MAX_EDIT_SCALE};
pub use inspect::{ContactInspection, LevelInspection, RowBlock, StepInspection, TaskInspection, TorqueInspection};
pub use views::{TerrainGrid, CONTACT_FIELDS, CONTACT_STRIDE, PLAN_FIELDS, PLAN_HEAD_FIELDS, PLAN_STRIDE, POSE_STRIDE};
use brain::{make_brain, Brain, BrainReport};


/// Indices the world needs every step, from the robot description.
#[derive(Clone, Debug)]
struct Landmarks {
    /// The trunk: pelvis height, torso pitch.
    torso: usize,
    /// Upper arms and their shoulder → elbow axes, None for a robot without arms.
    arms: Option<([usize; 2], [(usize, f64); 2])>,
    foot: [usize; 2],
}

impl Landmarks {
    fn from_description(d: &RobotDescription) -> Landmarks {
        Landmarks {
            torso: d.trunk,
            arms: d.arms.as_ref().map(|a| (a.upper_arm, a.upper_arm_axis)),
            foot: [d.feet[0].body, d.feet[1].body],
        }
    }
}

/// The simulator's settings for a world: `settings` with [`FootPoints::Corners`]
/// (the default) replaced by the description's sole points.
fn sim_settings(description: &RobotDescription, settings: &crate::sim::SimSettings) -> crate::sim::SimSettings {
    let mut s = settings.clone();
    if s.contact_points.feet == FootPoints::Corners {
        s.contact_points.feet = FootPoints::Points(SolePointSpec::from_description(description));
    }
    s
}

/// The first touch of a body other than the feet (a fall): see [`World::first_fall`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FallRecord {
    /// Simulated time of the step (s).
    pub time: f64,
    /// The contact point (index into [`Simulator::contact_points`]) and its body.
    pub point: usize,
    pub body: usize,
    /// The state machine's state then (index into [`World::state_names`]).
    pub state: usize,
    /// Where it touched (m, world).
    pub position: [f64; 3],
}

/// The whole loop: model, simulator, control layer, telemetry.
#[derive(Debug)]
pub struct World {
    model: Arc<Model>,
    settings: WorldSettings,
    sim: Simulator,
    brain: Brain,
    behavior: Behavior,
    description: Arc<RobotDescription>,
    landmarks: Landmarks,
    /// The world's own kinematics workspace (the simulator's is private).
    data: Data,
    /// Actuator command held over the control period.
    ctrl: Vec<f64>,
    steps_per_control: usize,
    /// Simulation steps since the last control update (0 = control runs next step).
    phase: usize,
    control_steps: u64,
    sim_steps: u64,
    /// Simulation steps in which at least one sole point was flagged slipping by the simulator.
    sole_slip_steps: u64,
    /// Latched: a contact point on a body other than the feet (hands, arms,
    /// knees, shanks, pelvis, head) has touched the ground since the last
    /// reset or teleport: the issue's fall. See [`World::fell`].
    body_touched: bool,
    /// The first such touch: see [`World::first_fall`].
    first_fall: Option<FallRecord>,
    /// Why the simulation stopped (a blow-up or a failed control step); set, `step` refuses until a reset.
    stopped: Option<String>,
    /// The state at t = 0 (see [`InitialStance`]).
    initial_q: Vec<f64>,
    zero_v: Vec<f64>,
    last_report: BrainReport,
    /// `telemetry_capacity × TELEMETRY_STRIDE` values, `telemetry_rows` of them filled.
    telemetry: Vec<f64>,
    telemetry_rows: usize,
    telemetry_dropped: u64,
    // Drawing buffers, filled on request.
    geom_poses: Vec<f64>,
    body_poses: Vec<f64>,
    site_positions: Vec<f64>,
    contacts: Vec<f64>,
    support: Vec<f64>,
    hull_scratch: Vec<[f64; 2]>,
    /// [`World::plan_view`]'s buffer, sized for the brain.
    plan: Vec<f64>,
}

impl World {
    /// The paper's humanoid (`models/humanoid26.xml`) in a world with these settings.
    pub fn humanoid(settings: WorldSettings) -> Result<World, Error> {
        World::for_robot(Robot::humanoid26()?, settings)
    }

    /// A world for `model`, described by the inference rules alone (no side
    /// file; see [`crate::robot`]), its position servos turned into torque sources.
    pub fn new(model: impl Into<Arc<Model>>, settings: WorldSettings) -> Result<World, Error> {
        let model: Arc<Model> = model.into();
        World::for_robot(Robot::new(Arc::unwrap_or_clone(model), None)?, settings)
    }

    /// A world for a described robot (e.g. [`Robot::load`], which reads the side file).
    pub fn for_robot(robot: Robot, settings: WorldSettings) -> Result<World, Error> {
        let Robot { model, description, .. } = robot;
        let model: Arc<Model> = Arc::new(model);
        let description = Arc::new(description);
        settings.validate()?;
        let steps_per_control = settings.steps_per_control()?;
        let landmarks = Landmarks::from_description(&description);
        let mut sim = Simulator::new(model.clone(), sim_settings(&description, &settings.sim), settings.build_terrain())?;
        let initial_q = initial_configuration(&model, &description, &settings, &sim)?;
        let zero_v = vec![0.0; model.nv];
        sim.set_state(&initial_q, &zero_v)?;
        let npoints = sim.contact_points().len();
        let brain = make_brain(&model, &description, &settings, sim.q(), sim.time())?;
        Ok(World {
            data: Data::new(&model),
            ctrl: vec![0.0; model.nu()],
            steps_per_control,
            phase: 0,
            control_steps: 0,
            sim_steps: 0,
            sole_slip_steps: 0,
            body_touched: false,
            first_fall: None,
            stopped: None,
            initial_q,
            zero_v,
            last_report: BrainReport::NONE,
            telemetry: vec![0.0; settings.telemetry_capacity * TELEMETRY_STRIDE],
            telemetry_rows: 0,
            telemetry_dropped: 0,
            geom_poses: vec![0.0; model.geoms.len() * POSE_STRIDE],
            body_poses: vec![0.0; model.nbodies() * POSE_STRIDE],
            site_positions: vec![0.0; model.sites.len() * 3],
            contacts: vec![0.0; npoints * CONTACT_STRIDE],
            support: Vec::with_capacity(2 * npoints),
            hull_scratch: Vec::with_capacity(npoints + 1),
            plan: vec![0.0; brain.plan_len()],
            brain,
            behavior: Behavior::Balance,
            description,
            landmarks,
            sim,
            settings,
            model,
        })
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The robot description the world was built with (feet, soles, trunk, arms, stance).
    pub fn description(&self) -> &RobotDescription {
        &self.description
    }

    /// The trunk body's name (the default push target).
    pub fn trunk_name(&self) -> &str {
        &self.model.bodies[self.description.trunk].name
    }

    pub fn settings(&self) -> &WorldSettings {
        &self.settings
    }

    pub fn simulator(&self) -> &Simulator {
        &self.sim
    }

    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Simulation step Δt (s).
    pub fn sim_timestep(&self) -> f64 {
        self.sim.timestep()
    }

    /// Control period (s).
    pub fn control_period(&self) -> f64 {
        self.sim.timestep() * self.steps_per_control as f64
    }

    /// The behavior last triggered (balance after a reset).
    pub fn behavior(&self) -> Behavior {
        self.behavior
    }

    /// True once an extra contact point on a body other than the feet (hands,
    /// arms, knees, shanks, pelvis, head: issue 5's fall) touched the ground
    /// since the last reset or [`World::set_robot_state`]. Points on the foot
    /// bodies that are not sole points (the foot box's upper corners, its
    /// edges) touching a bump or a step edge are not a fall: the foot is where
    /// the robot stands. The foot switches stay sole points only
    /// ([`World::foot_switches`]). The simulator's stricter latch (any
    /// non-sole point, foot bodies included) is [`World::touched_non_sole`].
    pub fn fell(&self) -> bool {
        self.body_touched
    }

    /// True once any non-sole contact point, including points on the feet
    /// that are not sole points, touched the ground since the last reset
    /// (the simulator's own latch, [`Simulator::has_fallen`]).
    pub fn touched_non_sole(&self) -> bool {
        self.sim.has_fallen()
    }

    /// The first touch of a point on a body other than the feet since the last
    /// reset or [`World::set_robot_state`] (what made [`World::fell`] true), for
    /// reports that say what failed, when and in which state.
    pub fn first_fall(&self) -> Option<FallRecord> {
        self.first_fall
    }

    /// The first contact point (index into the simulator's points) on a body
    /// other than the feet that touched in the last simulation step, if any.
    fn body_point_touching(&self) -> Option<usize> {
        let feet = self.landmarks.foot;
        self.sim
            .contact_points()
            .iter()
            .zip(&self.sim.output().contacts)
            .position(|(p, c)| c.in_contact && p.kind != ContactKind::Sole && p.body != feet[0] && p.body != feet[1])
    }

    /// Whether a controller drives the robot.
    pub fn has_controller(&self) -> bool {
        !matches!(self.brain, Brain::Passive)
    }

    /// The behaviors [`World::trigger`] accepts in this build.
    pub fn available_behaviors(&self) -> &'static [Behavior] {
        self.brain.available_behaviors()
    }

    /// True once the triggered behavior has run its course and the state
    /// machine balances (a flag of the behavior, for deciding when a run may
    /// stop; success is judged from the simulator, see `crate::scenario`).
    pub fn behavior_finished(&self) -> bool {
        match &self.brain {
            Brain::Passive => false,
            Brain::Ptsc(b) => b.layer.finished(),
        }
    }

    /// The state machine's current state (None without a controller).
    pub fn state(&self) -> Option<crate::behavior::State> {
        match &self.brain {
            Brain::Passive => None,
            Brain::Ptsc(b) => Some(b.layer.state()),
        }
    }

    /// Name of the state machine's current state.
    pub fn state_name(&self) -> &'static str {
        self.brain.state_names().get(self.brain.state()).copied().unwrap_or("?")
    }

    /// CoM height above the soles in the behaviors' nominal pose (m), NaN without a controller.
    pub fn stand_height(&self) -> f64 {
        match &self.brain {
            Brain::Passive => f64::NAN,
            Brain::Ptsc(b) => b.layer.stand_height(),
        }
    }

    /// The behaviors' priority stacks as the controller runs them (live edits
    /// applied) and as the behaviors define them; None without a controller.
    pub fn stack_orders(&self) -> Option<StackOrders> {
        self.brain.stack_orders()
    }

    /// The controller's pose task (for checks that no state touches it), None without a controller.
    pub fn pose_task(&self) -> Option<&crate::control::Task> {
        match &self.brain {
            Brain::Passive => None,
            Brain::Ptsc(b) => b.controller.task(b.tasks.pose),
        }
    }

    /// Names of the state machine's states; telemetry's `state` column indexes this list.
    pub fn state_names(&self) -> &'static [&'static str] {
        self.brain.state_names()
    }

    /// Advances `n` simulation steps. On a simulator error (a blow-up) the state
    /// stays at the last good step and the error says when and why.
    pub fn step(&mut self, n: usize) -> Result<(), Error> {
        if n > MAX_STEPS_PER_CALL {
            return Err(invalid(format!(
                "step: at most {MAX_STEPS_PER_CALL} simulation steps per call (a page must not freeze), got {n}; call again for more"
            )));
        }
        if let Some(why) = &self.stopped {
            return Err(invalid(format!("the simulation has stopped ({why}); reset it or change a setting that resets it")));
        }
        let result = self.run_steps(n);
        if let Err(e) = &result {
            self.stopped = Some(e.to_string());
        }
        result
    }

    fn run_steps(&mut self, n: usize) -> Result<(), Error> {
        for _ in 0..n {
            if self.phase == 0 {
                self.control_update()?;
            }
            self.sim.step(&self.ctrl)?;
            self.sim_steps += 1;
            if self.sole_slipping() {
                self.sole_slip_steps += 1;
            }
            if !self.body_touched {
                if let Some(point) = self.body_point_touching() {
                    self.body_touched = true;
                    let c = &self.sim.output().contacts[point];
                    self.first_fall = Some(FallRecord {
                        time: self.sim.time(),
                        point,
                        body: self.sim.contact_points()[point].body,
                        state: self.brain.state(),
                        position: [c.position.x, c.position.y, c.position.z],
                    });
                }
            }
            self.phase += 1;
            if self.phase >= self.steps_per_control {
                self.phase = 0;
            }
        }
        Ok(())
    }

    /// Advances by `seconds` of simulated time (rounded to whole steps); returns the steps taken.
    pub fn advance(&mut self, seconds: f64) -> Result<usize, Error> {
        if !(seconds.is_finite() && seconds >= 0.0) {
            return Err(invalid(format!("advance: seconds must be finite and ≥ 0, got {seconds}")));
        }
        let n = (seconds / self.sim.timestep()).round();
        if n > MAX_STEPS_PER_CALL as f64 {
            return Err(invalid(format!(
                "advance: at most {MAX_STEPS_PER_CALL} simulation steps per call ({:.3} s at this timestep), got {seconds:?} s; call again for more",
                MAX_STEPS_PER_CALL as f64 * self.sim.timestep()
            )));
        }
        let n = n as usize;
        self.step(n)?;
        Ok(n)
    }

    /// One control period: the brain computes the command from the state; the
    /// world records a telemetry row for the state it acted on.
    fn control_update(&mut self) -> Result<(), Error> {
        let t = self.sim.time();
        let foot_contact = if self.sim_steps == 0 { None } else { Some(self.foot_switches()) };
        self.last_report = self.brain.control(&self.model, t, self.sim.q(), self.sim.v(), foot_contact, &mut self.ctrl)?;
        self.control_steps += 1;
        self.record_telemetry();
        Ok(())
    }

    /// Whether the simulator flagged any sole point slipping in the last step.
    pub fn sole_slipping(&self) -> bool {
        let out = self.sim.output();
        self.sim.contact_points().iter().zip(&out.contacts).any(|(p, c)| p.kind == ContactKind::Sole && c.in_contact && c.slipping)
    }

    /// Simulation steps since the last reset in which the simulator flagged at
    /// least one sole point slipping (its own per-point stick-slip flags).
    pub fn sole_slip_steps(&self) -> u64 {
        self.sole_slip_steps
    }

    /// The binary foot switches: any sole point of that foot touching (from the last step's contacts).
    pub fn foot_switches(&self) -> [bool; 2] {
        let mut on = [false; 2];
        let out = self.sim.output();
        for (p, c) in self.sim.contact_points().iter().zip(&out.contacts) {
            if p.kind == ContactKind::Sole && c.in_contact {
                for (k, &foot) in self.landmarks.foot.iter().enumerate() {
                    if p.body == foot {
                        on[k] = true;
                    }
                }
            }
        }
        on
    }

    fn record_telemetry(&mut self) {
        if self.telemetry_rows >= self.settings.telemetry_capacity {
            self.telemetry_dropped += 1;
            return;
        }
        let model = &*self.model;
        forward_kinematics(model, &mut self.data, self.sim.q(), self.sim.v());
        center_of_mass(model, &mut self.data);
        let (torso_pitch, shoulders) = geometry::sagittal_angles(&self.data, self.landmarks.torso, self.landmarks.arms);
        let (mut fz_left, mut fz_right, mut fz_other) = (0.0, 0.0, 0.0);
        let out = self.sim.output();
        for (p, c) in self.sim.contact_points().iter().zip(&out.contacts) {
            if !c.in_contact {
                continue;
            }
            if p.kind != ContactKind::Sole {
                fz_other += c.force.z;
            } else if p.body == self.landmarks.foot[0] {
                fz_left += c.force.z;
            } else if p.body == self.landmarks.foot[1] {
                fz_right += c.force.z;
            } else {
                fz_other += c.force.z;
            }
        }
        let cop = out.center_of_pressure;
        let com = self.data.com;
        let comv = self.data.com_velocity;
        let r = &self.last_report;
        let row = TelemetryRow {
            time: self.sim.time(),
            state: self.brain.state() as f64,
            solve_ms: r.solve_ms,
            conic_ms: r.conic_ms,
            qp_ms: r.qp_ms,
            iterations: r.iterations,
            torso_pitch_deg: torso_pitch.to_degrees(),
            left_shoulder_deg: shoulders[0].to_degrees(),
            right_shoulder_deg: shoulders[1].to_degrees(),
            left_foot_fz: fz_left,
            right_foot_fz: fz_right,
            other_fz: fz_other,
            com_x: com.x,
            com_y: com.y,
            com_z: com.z,
            com_vx: comv.x,
            com_vy: comv.y,
            com_vz: comv.z,
            pelvis_z: self.data.world_from_body[self.landmarks.torso].translation.z,
            cop_x: cop.map_or(f64::NAN, |p| p.x),
            cop_y: cop.map_or(f64::NAN, |p| p.y),
        };
        let o = self.telemetry_rows * TELEMETRY_STRIDE;
        row.write(&mut self.telemetry[o..o + TELEMETRY_STRIDE]);
        self.telemetry_rows += 1;
    }

    /// The telemetry rows recorded since the last call (`rows × TELEMETRY_STRIDE`
    /// values), and forgets them: the next step writes from the start again.
    pub fn take_telemetry(&mut self) -> &[f64] {
        let n = self.telemetry_rows;
        self.telemetry_rows = 0;
        &self.telemetry[..n * TELEMETRY_STRIDE]
    }

    /// Telemetry rows lost since the last reset because the buffer was full.
    pub fn telemetry_dropped(&self) -> u64 {
        self.telemetry_dropped
    }

    /// Switches behavior. Errors (never panics) if the behavior does not exist in this build.
    pub fn trigger(&mut self, behavior: Behavior) -> Result<(), Error> {
        let t = self.sim.time();
        self.brain.trigger(behavior, &self.model, self.sim.q(), self.sim.v(), t)?;
        self.behavior = behavior;
        Ok(())
    }

    /// [`World::trigger`] by name ("balance", "kick", "jump").
    pub fn trigger_name(&mut self, name: &str) -> Result<(), Error> {
        let b = name.parse::<Behavior>()?;
        self.trigger(b)
    }

    /// Pushes `body` with `force` (N, world axes) for `duration` s, at `point`
    /// (world coordinates, m, at the current pose) or at the body's CoM.
    pub fn push(&mut self, body: &str, force: [f64; 3], duration: f64, point: Option<[f64; 3]>) -> Result<(), Error> {
        let b = self.model.body_id(body)?;
        if b == 0 {
            return Err(invalid("push: the world body cannot be pushed".to_string()));
        }
        if !force.iter().all(|x| x.is_finite()) {
            return Err(invalid(format!("push: force must be 3 finite numbers (N), got {force:?}")));
        }
        if !(duration.is_finite() && duration > 0.0 && duration <= 10.0) {
            return Err(invalid(format!("push: duration must be in (0, 10] s, got {duration}")));
        }
        let norm = (force[0] * force[0] + force[1] * force[1] + force[2] * force[2]).sqrt();
        if norm > 1e5 {
            return Err(invalid(format!("push: |force| = {norm:.0} N is above the 100 kN sanity limit")));
        }
        let local = match point {
            None => self.model.bodies[b].inertia.com(),
            Some(p) => {
                if !p.iter().all(|x| x.is_finite()) {
                    return Err(invalid(format!("push: point must be 3 finite numbers (m), got {p:?}")));
                }
                forward_kinematics_pose(&self.model, &mut self.data, self.sim.q());
                self.data.world_from_body[b].inverse_transform_point(&Vector3::new(p[0], p[1], p[2]))
            }
        };
        self.sim.push_wrench(b, local, Vector3::from(force), Vector3::zeros(), duration)?;
        Ok(())
    }

    /// Back to the initial stance at t = 0: simulator, control layer, telemetry.
    pub fn reset(&mut self) {
        self.sim.reset();
        // The initial state was checked when it was built; it cannot fail here.
        let _ = self.sim.set_state(&self.initial_q, &self.zero_v);
        // Re-aim the controller at the initial stance. This cannot fail for a state
        // that built the world; if it ever did, the robot goes passive and says so.
        if self.has_controller() && self.brain.trigger(Behavior::Balance, &self.model, self.sim.q(), self.sim.v(), 0.0).is_err() {
            self.brain = Brain::Passive;
        }
        self.behavior = Behavior::Balance;
        self.ctrl.iter_mut().for_each(|u| *u = 0.0);
        self.phase = 0;
        self.control_steps = 0;
        self.sim_steps = 0;
        self.sole_slip_steps = 0;
        self.body_touched = false;
        self.first_fall = None;
        self.stopped = None;
        self.last_report = BrainReport::NONE;
        self.telemetry_rows = 0;
        self.telemetry_dropped = 0;
    }

    /// Teleports the robot to (q, v) (MuJoCo's qpos layout; the contact anchors
    /// are forgotten) and restarts the control layer balancing from there. The
    /// time and the telemetry go on. Errors (and changes nothing) if `q` or `v`
    /// is malformed.
    pub fn set_robot_state(&mut self, q: &[f64], v: &[f64]) -> Result<(), Error> {
        self.sim.set_state(q, v)?;
        self.body_touched = false;
        self.first_fall = None;
        if self.has_controller() {
            let t = self.sim.time();
            self.brain.trigger(Behavior::Balance, &self.model, self.sim.q(), self.sim.v(), t)?;
        }
        self.behavior = Behavior::Balance;
        self.phase = 0;
        Ok(())
    }

    /// Replaces the settings. Changes that need a new simulator (terrain, its
    /// seed and friction, the slippery patch's friction on the slippery
    /// terrain, the simulator's own settings) rebuild it and reset;
    /// the others apply from the next control step. Returns whether it reset.
    /// On error nothing changes.
    pub fn set_settings(&mut self, settings: WorldSettings) -> Result<bool, Error> {
        settings.validate()?;
        let steps_per_control = settings.steps_per_control()?;
        let rebuild = settings.sim != self.settings.sim
            || settings.terrain != self.settings.terrain
            || settings.terrain_seed != self.settings.terrain_seed
            // The patch's friction matters only where there is a patch: changing it
            // on the other terrains is kept for later and resets nothing.
            || (settings.slippery_friction != self.settings.slippery_friction && settings.terrain == crate::sim::TerrainKind::Slippery)
            || settings.ground_friction != self.settings.ground_friction
            || settings.initial_stance != self.settings.initial_stance
            || (settings.initial_stance == InitialStance::Nominal
                && (settings.behavior.nominal_knee != self.settings.behavior.nominal_knee
                    || settings.behavior.nominal_elbow != self.settings.behavior.nominal_elbow));
        let recapacity = settings.telemetry_capacity != self.settings.telemetry_capacity;
        let rebrain = settings.run_controller != self.settings.run_controller
            || settings.controller != self.settings.controller
            || settings.compare != self.settings.compare
            || settings.behavior != self.settings.behavior;
        // Build everything that can fail before changing anything.
        let initial_q = if rebuild {
            let sim = Simulator::new(self.model.clone(), sim_settings(&self.description, &settings.sim), settings.build_terrain())?;
            Some(initial_configuration(&self.model, &self.description, &settings, &sim)?)
        } else {
            None
        };
        let brain = if rebrain {
            Some(make_brain(&self.model, &self.description, &settings, self.sim.q(), self.sim.time())?)
        } else {
            None
        };
        // Live edits alone: applied to the running controller from the next step (no rebuild).
        let edits = if !rebrain && settings.edits != self.settings.edits {
            Some(self.brain.resolve_edits(&self.model, &self.description, &settings)?)
        } else {
            None
        };
        if rebuild {
            let sim = Simulator::new(self.model.clone(), sim_settings(&self.description, &settings.sim), settings.build_terrain())?;
            let n = sim.contact_points().len();
            self.sim = sim;
            if let Some(q) = initial_q {
                self.initial_q = q;
            }
            self.contacts = vec![0.0; n * CONTACT_STRIDE];
            self.support = Vec::with_capacity(2 * n);
            self.hull_scratch = Vec::with_capacity(n + 1);
        }
        if let Some(b) = brain {
            self.brain = b;
            self.behavior = Behavior::Balance;
            self.plan.resize(self.brain.plan_len(), 0.0);
        }
        if let Some(e) = edits {
            self.brain.install_edits(e);
        }
        if recapacity {
            self.telemetry = vec![0.0; settings.telemetry_capacity * TELEMETRY_STRIDE];
            self.telemetry_rows = 0;
        }
        self.steps_per_control = steps_per_control;
        self.phase = 0;
        self.settings = settings;
        if rebuild {
            self.reset();
        }
        Ok(rebuild)
    }

}

/// The control layer for these settings, aimed at the stance `q`.
/// The configuration at t = 0 for these settings. The nominal stance starts
/// preloaded: sunk into the ground, and pitched by a fraction of a degree, so
/// that the contact springs of its sole points carry the weight with the
/// centre of pressure under the CoM from the first step. Started just
/// touching, the robot drops for a few ms while the controller's torques
/// already assume support, rocks onto its heels, and the soles skid.
fn initial_configuration(
    model: &Model,
    description: &RobotDescription,
    settings: &WorldSettings,
    sim: &Simulator,
) -> Result<Vec<f64>, Error> {
    let mut q = match settings.initial_stance {
        InitialStance::Neutral => {
            // A model whose neutral configuration does not stand on its soles
            // (H1's floats 2 cm up, a file may sink it in) is moved vertically
            // onto the ground; one that does (humanoid26) is left exactly as it is.
            let mut q = model.neutral();
            if model.has_floating_base() {
                let mut data = Data::new(model);
                forward_kinematics_pose(model, &mut data, &q);
                let lowest = (0..2).flat_map(|k| description.sole_world(&data, k).map(|p| p.z).collect::<Vec<_>>()).fold(f64::INFINITY, f64::min);
                if lowest.is_finite() && lowest.abs() > 1e-6 {
                    q[2] -= lowest;
                }
            }
            return Ok(q);
        }
        InitialStance::Nominal => crate::behavior::nominal_pose_for(model, description, &settings.behavior),
    };
    let k = settings.sim.contact.normal_stiffness;
    if !model.has_floating_base() || k <= 0.0 {
        return Ok(q);
    }
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, &q, &vec![0.0; model.nv]);
    center_of_mass(model, &mut data);
    let cx = data.com.x;
    let xs: Vec<f64> = sim
        .contact_points()
        .iter()
        .filter(|p| p.kind == ContactKind::Sole)
        .map(|p| data.world_from_body[p.body].transform_point(&p.position).x - cx)
        .collect();
    let n = xs.len() as f64;
    if n < 2.0 {
        return Ok(q);
    }
    // Penetrations d_i = a + b x_i (x_i from the CoM): Σ k d_i = m g, Σ k d_i x_i = 0.
    let (s1, s2) = (xs.iter().sum::<f64>(), xs.iter().map(|x| x * x).sum::<f64>());
    let det = n * s2 - s1 * s1;
    if det.abs() < 1e-12 {
        return Ok(q);
    }
    let w = model.total_mass * 9.81 / k;
    let (a, b) = (w * s2 / det, -w * s1 / det);
    // A rotation θ about the world y axis through the root lowers a point at x by θ (x − x_root).
    let root_x = q[0] - cx;
    let theta = b;
    q[2] -= a + b * root_x;
    let base = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[3], q[4], q[5], q[6]));
    let tilted = crate::math::quat_from_axis_angle(&nalgebra::Vector3::y(), theta) * base;
    let c = tilted.quaternion().coords; // x, y, z, w
    q[3..7].copy_from_slice(&[c[3], c[0], c[1], c[2]]);
    Ok(q)
}



#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Formulation;
    use crate::sim::TerrainKind;

    #[test]
    fn control_rate_must_divide_the_simulation_rate() {
        let mut s = WorldSettings::default();
        for (hz, steps) in [(200.0, 10), (1000.0, 2), (2000.0, 1)] {
            s.control_hz = hz;
            assert_eq!(s.steps_per_control().unwrap(), steps);
        }
        for hz in [0.0, -5.0, f64::NAN, 3000.0, 300.0] {
            s.control_hz = hz;
            let err = s.steps_per_control().unwrap_err().to_string();
            assert!(err.contains("controlHz"), "{hz}: {err}");
        }
    }

    #[test]
    fn bad_settings_are_errors_with_the_option_name() {
        let bad = [
            WorldSettings { slippery_friction: -1.0, ..WorldSettings::default() },
            {
                let mut s = WorldSettings::default();
                s.controller.friction_coefficient = 0.0;
                s
            },
            WorldSettings { telemetry_capacity: 0, ..WorldSettings::default() },
        ];
        for (s, word) in bad.iter().zip(["muSlippery", "muController", "telemetryCapacity"]) {
            let err = World::humanoid(s.clone()).unwrap_err().to_string();
            assert!(err.contains(word), "{err}");
        }
    }

    #[test]
    fn passive_robot_falls_and_reports_it() {
        let mut w = World::humanoid(WorldSettings { run_controller: false, ..WorldSettings::default() }).unwrap();
        w.step(20).unwrap();
        let s = w.status();
        assert_eq!(s.sole_contacts_active, 8, "standing on both soles at the start");
        assert_eq!(s.com_in_support, Some(true));
        assert!(!s.fell);
        // Telemetry: one row per control step (2 sim steps at 1 kHz).
        let rows = w.take_telemetry().len() / TELEMETRY_STRIDE;
        assert_eq!(rows, 10);
        assert!(w.take_telemetry().is_empty(), "taken rows are forgotten");
        w.advance(3.0).unwrap();
        let s = w.status();
        assert!(s.fell, "a passive robot must fall within 3 s");
        assert!(s.pelvis_height < 0.6, "pelvis at {}", s.pelvis_height);
        w.reset();
        let s = w.status();
        assert!(!s.fell && s.time == 0.0);
        assert!((s.pelvis_height - 0.9275).abs() < 1e-9);
    }

    #[test]
    fn unknown_behaviors_are_errors_not_panics() {
        let mut passive = World::humanoid(WorldSettings { run_controller: false, ..WorldSettings::default() }).unwrap();
        let mut w = World::humanoid(WorldSettings::default()).unwrap();
        for name in ["balance", "kick", "jump"] {
            let err = passive.trigger_name(name).unwrap_err().to_string();
            assert!(err.contains("not available yet"), "{err}");
        }
        for b in Behavior::ALL {
            let available = w.available_behaviors().contains(&b);
            match w.trigger(b) {
                Ok(()) => assert!(available, "{b:?} triggered but not listed as available"),
                Err(e) => {
                    assert!(!available, "{b:?} listed as available but: {e}");
                    assert!(e.to_string().contains("not available yet"), "{e}");
                }
            }
        }
        let err = w.trigger_name("dance").unwrap_err().to_string();
        assert!(err.contains("unknown behavior 'dance'"), "{err}");
    }

    #[test]
    fn the_controller_keeps_the_robot_standing() {
        for formulation in [Formulation::Conic, Formulation::Qp] {
            let mut settings = WorldSettings::default();
            settings.controller.formulation = formulation;
            let mut w = World::humanoid(settings).unwrap();
            assert!(w.has_controller());
            w.advance(2.0).unwrap();
            let s = w.status();
            assert!(!s.fell, "{formulation:?}: fell");
            assert!(s.pelvis_height > 0.85, "{formulation:?}: pelvis at {}", s.pelvis_height);
            assert_eq!(s.com_in_support, Some(true), "{formulation:?}");
            assert!(s.last_solve_ms.is_finite() && s.last_solve_ms > 0.0);
            assert_eq!(s.levels.len(), 3, "feet, momentum, pose");
        }
        // The pushes reach the robot through the world: a 20 N·s push forward moves
        // the CoM, and the balancing robot recovers without falling.
        let mut w = World::humanoid(WorldSettings::default()).unwrap();
        w.advance(0.5).unwrap();
        w.push("pelvis", [200.0, 0.0, 0.0], 0.1, None).unwrap();
        w.advance(0.1).unwrap();
        assert!(w.status().com_velocity[0] > 0.05, "the push moved the CoM");
        w.advance(2.0).unwrap();
        let s = w.status();
        assert!(!s.fell && s.pelvis_height > 0.75, "after the push, pelvis at {}", s.pelvis_height);
    }

    #[test]
    fn pushes_are_validated_and_move_the_robot() {
        let mut w = World::humanoid(WorldSettings::default()).unwrap();
        assert!(w.push("nobody", [1.0, 0.0, 0.0], 0.1, None).unwrap_err().to_string().contains("nobody"));
        assert!(w.push("pelvis", [f64::NAN, 0.0, 0.0], 0.1, None).is_err());
        assert!(w.push("pelvis", [1.0, 0.0, 0.0], -1.0, None).is_err());
        let x0 = w.status().com[0];
        w.push("pelvis", [400.0, 0.0, 0.0], 0.1, Some([0.0, 0.0, 1.2])).unwrap();
        w.advance(0.1).unwrap();
        assert!(w.status().com_velocity[0] > 0.05, "a forward push moves the CoM forward");
        assert!(w.status().com[0] > x0);
    }

    #[test]
    fn terrain_change_rebuilds_and_resets() {
        let mut w = World::humanoid(WorldSettings::default()).unwrap();
        w.step(10).unwrap();
        let s = WorldSettings { terrain: TerrainKind::Slippery, slippery_friction: 0.3, ..w.settings().clone() };
        assert!(w.set_settings(s).unwrap());
        assert_eq!(w.time(), 0.0);
        let g = w.terrain_grid(-1.0, 2.0, -1.0, 1.0, 0.05).unwrap();
        assert_eq!(g.heights.len(), g.nx * g.ny);
        assert!(g.mu.iter().any(|&m| (m - 0.3).abs() < 1e-12), "the patch's μ is the setting");
        let s = WorldSettings { control_hz: 500.0, ..w.settings().clone() };
        assert!(!w.set_settings(s).unwrap(), "a rate change does not reset");
        assert!((w.control_period() - 0.002).abs() < 1e-12);
        let s = WorldSettings { control_hz: 333.0, ..w.settings().clone() };
        assert!(w.set_settings(s).is_err());
        assert!((w.control_period() - 0.002).abs() < 1e-12, "a rejected change changes nothing");
    }

    #[test]
    fn patch_friction_resets_only_on_the_slippery_terrain() {
        let mut w = World::humanoid(WorldSettings::default()).unwrap();
        w.step(10).unwrap();
        let s = WorldSettings { slippery_friction: 0.2, ..w.settings().clone() };
        assert!(!w.set_settings(s).unwrap(), "no patch on flat ground: nothing to rebuild");
        assert!(w.time() > 0.0);
        let s = WorldSettings { terrain: TerrainKind::Slippery, ..w.settings().clone() };
        assert!(w.set_settings(s).unwrap());
        let g = w.terrain_grid(-1.0, 2.0, -1.0, 1.0, 0.05).unwrap();
        assert!(g.mu.iter().any(|&m| (m - 0.2).abs() < 1e-12), "the value set on flat ground is the patch's");
        w.step(10).unwrap();
        let s = WorldSettings { slippery_friction: 0.5, ..w.settings().clone() };
        assert!(w.set_settings(s).unwrap(), "on the slippery terrain the patch is rebuilt");
    }

    #[test]
    fn geom_poses_match_the_model_at_rest() {
        let mut w = World::humanoid(WorldSettings::default()).unwrap();
        let model = w.model().clone();
        let poses = w.geom_poses().to_vec();
        let head = model.geoms.iter().position(|g| g.name == "head").unwrap();
        let z = poses[head * POSE_STRIDE + 11];
        assert!((z - (0.9275 + 0.70875)).abs() < 1e-9, "head at {z}");
        // Rotations are orthonormal.
        for k in 0..model.geoms.len() {
            let r = &poses[k * POSE_STRIDE..k * POSE_STRIDE + 9];
            let c0 = [r[0], r[1], r[2]];
            let n: f64 = c0.iter().map(|x| x * x).sum();
            assert!((n - 1.0).abs() < 1e-9);
        }
    }
}
