//! The state machines of balance, the kick (Fig. 5) and the jump (Fig. 8).

use super::settings::BehaviorSettings;
use super::spline::{Cubic, Cubic3};
use super::{Behavior, Commands, FootCommand, Sensors, State};
use crate::control::presets::{self, HumanoidStack};
use crate::control::{FrameTarget, Support};
use crate::dynamics::{ccrba, center_of_mass, forward_kinematics, forward_kinematics_pose, point_velocity};
use crate::spatial::Transform;
use crate::error::ControlError;
use crate::model::{Data, Model};
use crate::spatial::{axis_angle_rotation, Matrix3, Vector3};

const GRAVITY: f64 = 9.81;

/// Indices into the model, resolved once.
#[derive(Clone, Debug)]
struct Body {
    feet: [usize; 2],
    hips: [usize; 2],
    knee_q: [usize; 2],
    /// Corner points of each foot in its body frame.
    corners: [Vec<Vector3<f64>>; 2],
}

/// What a state remembers from its entry.
#[derive(Clone, Copy, Debug)]
struct Memory {
    /// Balance/Land: the desired CoM at entry and the goal at entry (the blend's offset).
    com_offset: Vector3<f64>,
    /// Balance: the switches the CoM goal is computed from (debounced), the
    /// last switch reading and since when it has lasted, and when the current
    /// blend toward the goal began.
    goal_mask: [bool; 2],
    candidate_mask: [bool; 2],
    candidate_since: f64,
    blend_start: f64,
    /// A CoM spline (Shift, Squat) and the CoM it ends at (held in Lift/Kick/Return).
    com_spline: Cubic3,
    com_hold: Vector3<f64>,
    /// Kick: the stance foot's sole rotation at Shift entry (its support orientation).
    stance_rot: Matrix3<f64>,
    /// Kick: the foot's place on the ground at Lift entry, its rotation, the
    /// lift spline, the arc centre (hip at kick entry), radius, angle splines.
    foot_home: Vector3<f64>,
    foot_home_rot: Matrix3<f64>,
    foot_spline: Cubic3,
    angle_spline: Cubic,
    arc_center: Vector3<f64>,
    arc_radius: f64,
    theta: [Cubic; 3],
    iyy0: f64,
    /// Jump: thrust's desired CoM at entry; takeoff CoM, velocity; foot offset splines.
    thrust_com: Vector3<f64>,
    /// Thrust: the knee angles at its entry (rad).
    thrust_knees: [f64; 2],
    takeoff_com: Vector3<f64>,
    takeoff_velocity: Vector3<f64>,
    offsets: [Cubic3; 2],
    /// Flight: each foot's rotation at takeoff, the rotation (body axes,
    /// scaled axis) from it to the landing rotation, and the blend s(t) ∈ [0, 1].
    flight_rot0: [Matrix3<f64>; 2],
    flight_axis: [Vector3<f64>; 2],
    flight_blend: Cubic,
}

/// The state machine of the current behavior. See the [module docs](super).
#[derive(Clone, Debug)]
pub struct BehaviorLayer {
    settings: BehaviorSettings,
    body: Body,
    data: Data,
    /// CoM height above the soles, and each foot's origin relative to the CoM, in the nominal pose.
    stand_height: f64,
    nominal_foot_offset: [Vector3<f64>; 2],
    nominal_foot_rot: [Matrix3<f64>; 2],
    behavior: Behavior,
    /// The behavior has run its course and balances.
    done: bool,
    /// A jump has landed since `start`: the feet now stand on ground of unknown
    /// slope, so Balance no longer turns them level (see `level_kp`).
    landed: bool,
    state: State,
    state_start: f64,
    mem: Memory,
    commands: Commands,
}

fn rest3(p: Vector3<f64>) -> Cubic3 {
    Cubic3::rest_to_rest(p, p, 1.0)
}

impl BehaviorLayer {
    /// A layer for the humanoid (`models/humanoid26.xml` naming), balancing.
    pub fn new(model: &Model, settings: BehaviorSettings) -> Result<BehaviorLayer, ControlError> {
        settings.validate().map_err(|e| ControlError::Setting { setting: "behavior", message: e.to_string() })?;
        let feet = presets::humanoid_feet(model)?;
        let knee = |n: &str| -> Result<usize, ControlError> { Ok(model.bodies[model.joint_body(n)?].joint.idx_q) };
        let body = Body {
            feet: [feet[0].body, feet[1].body],
            hips: [model.body_id("left_thigh")?, model.body_id("right_thigh")?],
            knee_q: [knee("left_knee")?, knee("right_knee")?],
            corners: [feet[0].points.clone(), feet[1].points.clone()],
        };
        let mut data = Data::new(model);
        let q = super::nominal_pose(model, &settings)?;
        let v = vec![0.0; model.nv];
        forward_kinematics(model, &mut data, &q, &v);
        center_of_mass(model, &mut data);
        let com = data.com;
        let mut sole = 0.0;
        let mut n = 0.0;
        for k in 0..2 {
            for p in &body.corners[k] {
                sole += data.world_from_body[body.feet[k]].transform_point(p).z;
                n += 1.0;
            }
        }
        let stand_height = com.z - sole / n;
        let nominal_foot_offset = [0, 1].map(|k| data.world_from_body[body.feet[k]].translation - com);
        let nominal_foot_rot = [0, 1].map(|k| data.world_from_body[body.feet[k]].rotation);
        let z = Vector3::zeros();
        let mem = Memory {
            com_offset: z,
            goal_mask: [true; 2],
            candidate_mask: [true; 2],
            candidate_since: 0.0,
            blend_start: 0.0,
            com_spline: rest3(z),
            com_hold: z,
            stance_rot: Matrix3::identity(),
            foot_home: z,
            foot_home_rot: Matrix3::identity(),
            foot_spline: rest3(z),
            angle_spline: Cubic::rest_to_rest(0.0, 0.0, 1.0),
            arc_center: z,
            arc_radius: 0.0,
            theta: [Cubic::rest_to_rest(0.0, 0.0, 1.0); 3],
            iyy0: 0.0,
            thrust_com: z,
            thrust_knees: [0.0; 2],
            takeoff_com: z,
            takeoff_velocity: z,
            offsets: [rest3(z); 2],
            flight_rot0: [Matrix3::identity(); 2],
            flight_axis: [z; 2],
            flight_blend: Cubic::rest_to_rest(0.0, 0.0, 1.0),
        };
        let commands = Commands {
            stack: HumanoidStack::Balance,
            support: Support::all(2),
            feet: [FootCommand::Hold; 2],
            com,
            com_velocity: z,
            com_acceleration: z,
            com_kp: settings.com_kp,
            com_kd: settings.com_kd,
            angular_momentum: z,
            angular_momentum_rate: z,
            angular_momentum_kd: settings.angular_momentum_kd,
        };
        Ok(BehaviorLayer {
            settings,
            body,
            data,
            stand_height,
            nominal_foot_offset,
            nominal_foot_rot,
            behavior: Behavior::Balance,
            done: true,
            landed: false,
            state: State::Balance,
            state_start: 0.0,
            mem,
            commands,
        })
    }

    pub fn settings(&self) -> &BehaviorSettings {
        &self.settings
    }
    pub fn behavior(&self) -> Behavior {
        self.behavior
    }
    pub fn state(&self) -> State {
        self.state
    }
    /// Time (s) at which the current state began.
    pub fn state_start(&self) -> f64 {
        self.state_start
    }
    /// True once the behavior has run its course and the robot is balancing.
    pub fn finished(&self) -> bool {
        self.done && self.state == State::Balance
    }
    /// The commands of the last [`BehaviorLayer::update`].
    pub fn commands(&self) -> &Commands {
        &self.commands
    }
    /// CoM height above the soles in the nominal pose (m).
    pub fn stand_height(&self) -> f64 {
        self.stand_height
    }

    /// Starts `behavior` from the state in `sensors` (its first state is Balance).
    pub fn start(&mut self, model: &Model, behavior: Behavior, sensors: &Sensors) -> Result<(), ControlError> {
        model.check_configuration(sensors.q)?;
        self.kinematics(model, sensors);
        self.behavior = behavior;
        self.done = behavior == Behavior::Balance;
        self.landed = false;
        self.commands.stack = HumanoidStack::Balance;
        // The desired CoM starts where the CoM is.
        self.commands.com = self.data.com;
        self.enter(State::Balance, sensors);
        Ok(())
    }

    fn kinematics(&mut self, model: &Model, s: &Sensors) {
        forward_kinematics(model, &mut self.data, s.q, s.v);
        center_of_mass(model, &mut self.data);
    }

    fn foot_pos(&self, k: usize) -> Vector3<f64> {
        self.data.world_from_body[self.body.feet[k]].translation
    }

    /// Mean of the corner points of the feet in `mask` (both if none): the
    /// middle of the support polygon, with the soles' mean height in z.
    fn support_middle(&self, mask: [bool; 2]) -> Vector3<f64> {
        let mask = if mask[0] || mask[1] { mask } else { [true, true] };
        let mut sum = Vector3::zeros();
        let mut n = 0.0;
        for k in 0..2 {
            if !mask[k] {
                continue;
            }
            let x = &self.data.world_from_body[self.body.feet[k]];
            for p in &self.body.corners[k] {
                sum += x.transform_point(p);
                n += 1.0;
            }
        }
        sum / n
    }

    /// The standing CoM goal over the middle of the feet in `mask`, `drop` below standing height.
    fn balance_goal(&self, mask: [bool; 2], drop: f64) -> Vector3<f64> {
        let m = self.support_middle(mask);
        Vector3::new(m.x, m.y, m.z + self.stand_height - drop)
    }

    fn kick_feet(&self) -> (usize, usize) {
        let k = self.settings.kick.foot.index();
        (k, 1 - k)
    }

    fn enter(&mut self, state: State, s: &Sensors) {
        let t = s.t;
        let previous = self.state;
        self.state = state;
        self.state_start = t;
        let com_d = self.commands.com;
        let ks = self.settings.kick.clone();
        let js = self.settings.jump.clone();
        match state {
            State::Balance => {
                // The CoM goal starts over the feet in contact; after the kick,
                // over the stance foot alone: the kicking foot, whose switch has
                // just closed, joins the goal after `contact_debounce` like any
                // later touchdown, so the CoM is not sent over a foot that only
                // grazes the ground.
                let mut mask = s.foot_contact;
                if previous == State::Return {
                    mask[self.kick_feet().0] = false;
                }
                let goal = self.balance_goal(mask, 0.0);
                self.mem.com_offset = com_d - goal;
                self.mem.goal_mask = mask;
                self.mem.candidate_mask = s.foot_contact;
                self.mem.candidate_since = t;
                self.mem.blend_start = t;
            }
            State::Land => self.landed = true,
            State::Shift => {
                let (_, stance) = self.kick_feet();
                let middle = self.balance_goal([true, true], 0.0);
                let mut only = [false; 2];
                only[stance] = true;
                let foot = self.support_middle(only);
                self.mem.stance_rot = self.data.world_from_body[self.body.feet[stance]].rotation;
                let mut target = middle + ks.shift_fraction * (foot - middle);
                target.z = middle.z;
                // From the desired CoM's position and velocity now, so the
                // command stays continuous even if the balance blend is still moving.
                let vel = self.commands.com_velocity;
                self.mem.com_spline = Cubic3::new(com_d, vel, target, Vector3::zeros(), ks.shift_time);
                self.mem.com_hold = target;
            }
            State::Lift => {
                let (kick, _) = self.kick_feet();
                let home = self.foot_pos(kick);
                self.mem.foot_home = home;
                self.mem.foot_home_rot = self.data.world_from_body[self.body.feet[kick]].rotation;
                let top = home + Vector3::new(-ks.lift_back, 0.0, ks.lift_height);
                self.mem.foot_spline = Cubic3::rest_to_rest(home, top, ks.lift_time);
                // The arc: centred at the hip now; the foot ends the lift on it,
                // its sole tangent to it.
                let hip = self.data.world_from_body[self.body.hips[kick]].translation;
                let d = top - hip;
                let theta0 = d.x.atan2(-d.z);
                self.mem.arc_center = hip;
                self.mem.arc_radius = (d.x * d.x + d.z * d.z).sqrt();
                self.mem.angle_spline = Cubic::rest_to_rest(0.0, theta0, ks.lift_time);
                self.mem.theta = [
                    Cubic::rest_to_rest(theta0, ks.theta_back, ks.windup_time),
                    Cubic::rest_to_rest(ks.theta_back, ks.theta_forward, ks.swing_time),
                    Cubic::rest_to_rest(ks.theta_forward, theta0, ks.recover_time),
                ];
            }
            // I_yy,0 is recorded in `update`, which has the model for ccrba.
            State::Kick => {}
            State::Return => {
                let theta0 = self.mem.theta[0].p0;
                let r = self.mem.arc_radius;
                let start = self.mem.arc_center + Vector3::new(r * theta0.sin(), 0.0, -r * theta0.cos());
                let mut end = self.mem.foot_home;
                end.z -= 0.005; // aim just below the ground so the switch closes
                self.mem.foot_spline = Cubic3::rest_to_rest(start, end, ks.return_time);
                self.mem.angle_spline = Cubic::rest_to_rest(theta0, 0.0, ks.return_time);
            }
            State::Squat => {
                let mut target = self.balance_goal([true, true], js.squat_depth);
                target.x -= js.squat_back;
                self.mem.com_spline = Cubic3::rest_to_rest(com_d, target, js.squat_time);
                self.mem.com_hold = target;
            }
            State::Thrust => {
                self.mem.thrust_com = self.mem.com_hold + Vector3::new(js.thrust_dx, 0.0, js.thrust_dz);
                self.mem.thrust_knees = self.body.knee_q.map(|i| s.q[i]);
            }
            State::Flight => {
                let c0 = self.data.com;
                let v0 = self.data.com_velocity;
                self.mem.takeoff_com = c0;
                self.mem.takeoff_velocity = v0;
                // Predicted flight time: the CoM falls back to its landing height.
                let sole = self.support_middle([true, true]).z;
                let land_z = sole + self.stand_height - js.land_lift;
                let drop = c0.z - land_z;
                let disc = (v0.z * v0.z + 2.0 * GRAVITY * drop).max(0.0);
                let tf = ((v0.z + disc.sqrt()) / GRAVITY).max(0.1);
                for k in 0..2 {
                    // From the foot's offset and velocity relative to the CoM at
                    // takeoff (a rest start would ask the level-1 foot task to stop
                    // the still-extending, nearly straight legs at once), to rest at
                    // the landing offset.
                    let o0 = self.foot_pos(k) - c0;
                    let od0 = point_velocity(&self.data, self.body.feet[k], &Transform::IDENTITY).linear - v0;
                    let forward = js.land_forward + js.land_velocity_gain * v0.x;
                    let o1 = self.nominal_foot_offset[k] + Vector3::new(forward, 0.0, js.land_lift);
                    self.mem.offsets[k] = Cubic3::new(o0, od0, o1, Vector3::zeros(), js.tuck_fraction * tf);
                    // The sole turns smoothly from its takeoff rotation (often on
                    // the toes) to flat: snapping it flat while the toes still
                    // touch kicks the body into a spin.
                    let r0 = self.data.world_from_body[self.body.feet[k]].rotation;
                    let rel = r0.transpose() * self.nominal_foot_rot[k];
                    self.mem.flight_rot0[k] = r0;
                    self.mem.flight_axis[k] = nalgebra::Rotation3::from_matrix_unchecked(rel).scaled_axis();
                }
                self.mem.flight_blend = Cubic::rest_to_rest(0.0, 1.0, js.tuck_fraction * tf);
            }
        }
    }

    /// One control step: transitions, then this state's commands.
    pub fn update(&mut self, model: &Model, s: &Sensors) -> Result<&Commands, ControlError> {
        self.kinematics(model, s);
        for _ in 0..4 {
            match self.next_state(s) {
                Some(next) => {
                    if next == State::Kick {
                        ccrba(model, &mut self.data, s.q, s.v);
                        self.mem.iyy0 = self.data.centroidal_inertia[(1, 1)];
                    }
                    if next == State::Balance {
                        self.done = true;
                    }
                    self.enter(next, s);
                }
                None => break,
            }
        }
        self.command(s);
        Ok(&self.commands)
    }

    fn next_state(&self, s: &Sensors) -> Option<State> {
        let tau = s.t - self.state_start;
        let ks = &self.settings.kick;
        let js = &self.settings.jump;
        let (kick, _) = self.kick_feet();
        match (self.behavior, self.state) {
            (_, State::Balance) if self.done => None,
            (Behavior::Kick, State::Balance) if tau >= ks.balance_time => {
                // Settled: the balance blend done and the CoM nearly still (or waited long enough).
                let settled = tau >= self.settings.settle_time && self.data.com_velocity.norm() < ks.settle_speed;
                (settled || tau >= ks.balance_time + ks.settle_timeout).then_some(State::Shift)
            }
            (Behavior::Jump, State::Balance) if tau >= js.balance_time => Some(State::Squat),
            (_, State::Shift) if tau >= ks.shift_time => Some(State::Lift),
            (_, State::Lift) if tau >= ks.lift_time => Some(State::Kick),
            (_, State::Kick) if tau >= ks.windup_time + ks.swing_time + ks.recover_time => Some(State::Return),
            (_, State::Return)
                if (s.foot_contact[kick] && tau >= 0.5 * ks.return_time) || tau >= ks.return_time + ks.return_timeout =>
            {
                Some(State::Balance)
            }
            (_, State::Squat) if tau >= js.squat_time => Some(State::Thrust),
            (_, State::Thrust) => {
                // Straighter than the threshold, and extended by the minimum since
                // the squat (a squat that bent the knees less than the threshold
                // would otherwise end Thrust in its first step).
                let knees = (0..2).all(|k| {
                    let q = s.q[self.body.knee_q[k]];
                    q < js.knee_threshold && q < self.mem.thrust_knees[k] - js.thrust_min_extension
                });
                let airborne = !s.foot_contact[0] && !s.foot_contact[1];
                (knees || airborne || tau >= js.thrust_timeout).then_some(State::Flight)
            }
            // Touchdown counts once the CoM is coming down: a toe that clips the
            // edge of a step on the way up does not end the flight (Land then
            // would hold the feet still in mid-air).
            (_, State::Flight)
                if tau >= js.min_flight_time
                    && self.data.com_velocity.z <= 0.0
                    && (s.foot_contact[0] || s.foot_contact[1]) =>
            {
                Some(State::Land)
            }
            (_, State::Land) if tau >= js.land_time => Some(State::Balance),
            _ => None,
        }
    }

    /// Balance: adopts a new switch reading for the CoM goal once it has lasted
    /// `debounce` s, and restarts the blend from the desired CoM of this
    /// instant to the new goal (over `settle`), so the goal never jumps.
    fn debounce_goal(&mut self, s: &Sensors, debounce: f64, settle: f64) {
        if s.foot_contact != self.mem.candidate_mask {
            self.mem.candidate_mask = s.foot_contact;
            self.mem.candidate_since = s.t;
        }
        let cand = self.mem.candidate_mask;
        if cand != self.mem.goal_mask && (cand[0] || cand[1]) && s.t - self.mem.candidate_since >= debounce - 1e-9 {
            // The desired CoM now, on the current blend.
            let old = self.balance_goal(self.mem.goal_mask, 0.0);
            let (b, _, _) = Cubic::rest_to_rest(1.0, 0.0, settle).eval(s.t - self.mem.blend_start);
            let com_d = old + self.mem.com_offset * b;
            self.mem.goal_mask = cand;
            self.mem.com_offset = com_d - self.balance_goal(cand, 0.0);
            self.mem.blend_start = s.t;
        }
    }

    fn track(&self, target: FrameTarget, acc: Vector3<f64>, ang_acc: Vector3<f64>) -> FootCommand {
        FootCommand::Track {
            target,
            feedforward: [ang_acc.x, ang_acc.y, ang_acc.z, acc.x, acc.y, acc.z],
            kp: self.settings.swing_kp,
            kd: self.settings.swing_kd,
        }
    }

    fn command(&mut self, s: &Sensors) {
        let tau = s.t - self.state_start;
        let st = self.settings.clone();
        let (ks, js) = (&st.kick, &st.jump);
        let z = Vector3::zeros();
        let c = &mut self.commands;
        c.com_kp = st.com_kp;
        c.com_kd = st.com_kd;
        c.angular_momentum = z;
        c.angular_momentum_rate = z;
        c.angular_momentum_kd = st.angular_momentum_kd;
        c.feet = [FootCommand::Hold; 2];
        let switches = Support(u32::from(s.foot_contact[0]) | (u32::from(s.foot_contact[1]) << 1));
        let (kick, stance) = self.kick_feet();
        match self.state {
            State::Balance | State::Land => {
                let land = self.state == State::Land;
                let drop = if land { js.land_depth } else { 0.0 };
                if !land {
                    self.debounce_goal(s, st.contact_debounce, st.settle_time);
                }
                let mask = if land { s.foot_contact } else { self.mem.goal_mask };
                let goal = self.balance_goal(mask, drop);
                // Balance blends from the desired CoM at entry (or at the last
                // support change) to the goal; Land aims at the goal.
                let blend = Cubic::rest_to_rest(1.0, 0.0, st.settle_time).eval(s.t - self.mem.blend_start);
                let (b, bd, bdd) = if land { (0.0, 0.0, 0.0) } else { blend };
                let off = self.mem.com_offset;
                let c = &mut self.commands;
                c.com = goal + off * b;
                c.com_velocity = off * bd;
                c.com_acceleration = off * bdd;
                c.support = switches;
                if land {
                    c.com_kp = js.land_kp;
                    c.com_kd = js.land_kd;
                    c.com_velocity = z;
                    c.com_acceleration = z;
                }
                // Locked arms leave the pose no freedom in double support: the
                // pelvis is turned upright through momentum in every Balance (see
                // `locked_upright_momentum_gain`); free arms only after a landing.
                let upright_gain = if st.arms_locked {
                    st.locked_upright_momentum_gain
                } else if land || self.landed {
                    st.upright_momentum_gain
                } else {
                    0.0
                };
                if upright_gain != 0.0 {
                    // ẑ_p × ẑ: the axis (times the sine of the angle) that turns the pelvis upright.
                    let (w, x, y, zq) = (s.q[3], s.q[4], s.q[5], s.q[6]);
                    let up = Vector3::new(2.0 * (x * zq + w * y), 2.0 * (y * zq - w * x), 1.0 - 2.0 * (x * x + y * y));
                    c.angular_momentum = upright_gain * up.cross(&Vector3::z());
                }
                // A foot in the air (in Balance: the kick's foot that brushed
                // the ground and bounced, a foot lifted by a push; in Land: the
                // foot that has not yet come down, or that bounced off a bump)
                // is lowered, flat, until its switch closes, rather than held
                // where it is.
                for k in 0..2 {
                    if !s.foot_contact[k] {
                        let target = FrameTarget {
                            rotation: self.nominal_foot_rot[k],
                            position: self.foot_pos(k),
                            angular_velocity: z,
                            linear_velocity: Vector3::new(0.0, 0.0, -st.touchdown_speed),
                        };
                        self.commands.feet[k] = self.track(target, z, z);
                    }
                }
                if !land {
                    // A foot on the ground is turned level (about the horizontal
                    // axis that tilts its sole's normal to vertical; its yaw is
                    // kept): a foot left tilted by the start (perturbed joint
                    // angles) or by a push stands on an edge, and held with zero
                    // acceleration it would stay there.
                    for k in 0..2 {
                        if self.behavior == Behavior::Kick && s.foot_contact[k] && !self.landed && st.level_kp > 0.0 {
                            let r = self.data.world_from_body[self.body.feet[k]].rotation;
                            let n: Vector3<f64> = r.column(2).into();
                            let axis = n.cross(&Vector3::z());
                            let sin = axis.norm();
                            let excess = sin.atan2(n.z) - st.level_tilt;
                            if sin > 1e-9 && excess > 0.0 {
                                // Toward the edge of the dead band, so the command is continuous.
                                let rotation = axis_angle_rotation(&(axis / sin), excess) * r;
                                self.commands.feet[k] = FootCommand::Support { rotation, kp: st.level_kp, kd: st.level_kd };
                            }
                        }
                    }
                }
            }
            State::Shift | State::Squat => {
                let (p, v, a) = self.mem.com_spline.eval(tau);
                let c = &mut self.commands;
                c.com = p;
                c.com_velocity = v;
                c.com_acceleration = a;
                c.support = if self.state == State::Shift { Support::all(2) } else { switches };
                if self.state == State::Shift {
                    c.feet[stance] = FootCommand::Support { rotation: self.mem.stance_rot, kp: st.support_kp, kd: st.support_kd };
                }
            }
            State::Lift | State::Kick | State::Return => {
                let hold = self.mem.com_hold;
                let home_rot = self.mem.foot_home_rot;
                let y = Vector3::y();
                let (target, acc, ang_acc, theta_dot, theta_ddot) = match self.state {
                    State::Lift | State::Return => {
                        let (p, v, a) = self.mem.foot_spline.eval(tau);
                        let (th, thd, thdd) = self.mem.angle_spline.eval(tau);
                        let target = FrameTarget {
                            rotation: axis_angle_rotation(&y, -th) * home_rot,
                            position: p,
                            angular_velocity: -thd * y,
                            linear_velocity: v,
                        };
                        (target, a, -thdd * y, 0.0, 0.0)
                    }
                    _ => {
                        // The arc: θ_d from three cubics; polar to Cartesian.
                        let t1 = ks.windup_time;
                        let t2 = t1 + ks.swing_time;
                        let (th, thd, thdd) = if tau < t1 {
                            self.mem.theta[0].eval(tau)
                        } else if tau < t2 {
                            self.mem.theta[1].eval(tau - t1)
                        } else {
                            self.mem.theta[2].eval(tau - t2)
                        };
                        let r = self.mem.arc_radius;
                        let (sn, cs) = th.sin_cos();
                        let radial = Vector3::new(sn, 0.0, -cs); // hip → foot
                        let tangent = Vector3::new(cs, 0.0, sn); // d(radial)/dθ
                        let p = self.mem.arc_center + r * radial;
                        let v = r * thd * tangent;
                        // p̈ = r θ̈ e_θ − r θ̇² e_r (polar to Cartesian, r constant).
                        let a = r * thdd * tangent - r * thd * thd * radial;
                        let target = FrameTarget {
                            rotation: axis_angle_rotation(&y, -th) * home_rot,
                            position: p,
                            angular_velocity: -thd * y,
                            linear_velocity: v,
                        };
                        (target, a, -thdd * y, thd, thdd)
                    }
                };
                let cmd = self.track(target, acc, ang_acc);
                let iyy = self.mem.iyy0;
                let c = &mut self.commands;
                c.com = hold;
                c.com_velocity = z;
                c.com_acceleration = z;
                c.support = Support::only(stance);
                c.feet[kick] = cmd;
                c.feet[stance] = FootCommand::Support { rotation: self.mem.stance_rot, kp: st.support_kp, kd: st.support_kd };
                if self.state == State::Kick {
                    // k_G,des = [0, γ I_yy,0 θ̇_d, 0] with a leg swinging forward turning about −y.
                    c.angular_momentum = Vector3::new(0.0, -ks.gamma * iyy * theta_dot, 0.0);
                    c.angular_momentum_rate = Vector3::new(0.0, -ks.gamma * iyy * theta_ddot, 0.0);
                }
            }
            State::Thrust => {
                let v = Vector3::new(js.thrust_vx, 0.0, js.thrust_vz);
                let p = self.mem.thrust_com + v * tau;
                let c = &mut self.commands;
                c.com = p;
                c.com_velocity = v;
                c.com_acceleration = z;
                c.com_kp = js.thrust_kp;
                c.com_kd = js.thrust_kd;
                c.support = switches;
                c.angular_momentum = Vector3::new(0.0, js.thrust_pitch_momentum, 0.0);
            }
            State::Flight => {
                let g = Vector3::new(0.0, 0.0, -GRAVITY);
                let c0 = self.mem.takeoff_com + self.mem.takeoff_velocity * tau + 0.5 * g * tau * tau;
                let v0 = self.mem.takeoff_velocity + g * tau;
                let mut cmds = [FootCommand::Hold; 2];
                let (sb, sbd, sbdd) = self.mem.flight_blend.eval(tau);
                for (k, cmd) in cmds.iter_mut().enumerate() {
                    let (o, od, odd) = self.mem.offsets[k].eval(tau);
                    let (r0, w) = (self.mem.flight_rot0[k], self.mem.flight_axis[k]);
                    let wn = w.norm();
                    let rotation = if wn > 1e-12 { r0 * axis_angle_rotation(&(w / wn), sb * wn) } else { r0 };
                    let (omega, alpha) = (r0 * w * sbd, r0 * w * sbdd);
                    let target = FrameTarget { rotation, position: c0 + o, angular_velocity: omega, linear_velocity: v0 + od };
                    *cmd = FootCommand::Track {
                        target,
                        feedforward: [alpha.x, alpha.y, alpha.z, g.x + odd.x, g.y + odd.y, g.z + odd.z],
                        kp: js.flight_kp,
                        kd: js.flight_kd,
                    };
                }
                let c = &mut self.commands;
                c.feet = cmds;
                c.support = Support::NONE;
                c.com = c0;
                c.com_velocity = v0;
                c.com_acceleration = g;
            }
        }
        // The priorities. Balance, and the jump's stance states (Squat, Thrust,
        // Land): (1) feet, (2) centroidal momentum, (3) pose (Fig. 8); flight:
        // (1) feet, (2) pose; after a landing: `jump.landed_stack`. The kick's
        // states: (1) feet, (2) linear momentum, (3) pose and angular momentum
        // (Fig. 5), its Balance before and after on the balance priorities
        // (with only the linear momentum above the pose, perturbed kicks that
        // came back to Balance on the kick's stack tipped over while the CoM
        // moved back to the middle).
        self.commands.stack = match (self.behavior, self.state) {
            (_, State::Flight) => HumanoidStack::Flight,
            (Behavior::Jump, State::Balance) if self.landed => js.landed_stack,
            (Behavior::Kick, State::Shift | State::Lift | State::Kick | State::Return) => HumanoidStack::Kick,
            _ => HumanoidStack::Balance,
        };
    }

    /// Kinematic helper for tests and reports: world positions of every foot
    /// corner point at configuration `q` (left foot's first).
    pub fn foot_corners(&mut self, model: &Model, q: &[f64], out: &mut Vec<Vector3<f64>>) {
        forward_kinematics_pose(model, &mut self.data, q);
        out.clear();
        for k in 0..2 {
            let x = self.data.world_from_body[self.body.feet[k]];
            for p in &self.body.corners[k] {
                out.push(x.transform_point(p));
            }
        }
    }
}
