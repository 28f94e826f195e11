//! The behavior layer (section IV, Fig. 2): one state machine per behavior —
//! balance (`balance.rs`), the kick of Fig. 5 (`kick.rs`), the jump of Fig. 8
//! (`jump.rs`) — run by one [`BehaviorLayer`]. Every control step it computes
//! the kinematics once, takes the transitions that are due, then writes the
//! current state's commands (task targets and feed-forward, support set,
//! priority stack).

use super::balance::BalanceMemory;
use super::jump::JumpMemory;
use super::kick::KickMemory;
use super::settings::BehaviorSettings;
use super::shared::{Body, Shared};
use super::{Behavior, Commands, FootCommand, Sensors, State};
use crate::control::presets::HumanoidStack;
use crate::control::Support;
use crate::dynamics::{center_of_mass, forward_kinematics, forward_kinematics_pose};
use crate::error::ControlError;
use crate::model::{Data, Model};
use crate::spatial::Vector3;

/// The state machine of the current behavior. See the [module docs](super).
#[derive(Clone, Debug)]
pub struct BehaviorLayer {
    core: Shared,
    behavior: Behavior,
    /// The behavior has run its course and balances.
    done: bool,
    state: State,
    state_start: f64,
    /// Each state machine's memory of its states' entries.
    balance: BalanceMemory,
    kick: KickMemory,
    jump: JumpMemory,
    commands: Commands,
}

impl BehaviorLayer {
    /// A layer for the model's inferred description (no side file), balancing.
    pub fn new(model: &Model, settings: BehaviorSettings) -> Result<BehaviorLayer, ControlError> {
        BehaviorLayer::for_robot(model, &crate::robot::RobotDescription::new(model, None)?, settings)
    }

    /// A layer for the described humanoid, balancing, with `settings` scaled
    /// to the robot ([`BehaviorSettings::scaled`]).
    pub fn for_robot(model: &Model, description: &crate::robot::RobotDescription, settings: BehaviorSettings) -> Result<BehaviorLayer, ControlError> {
        settings.validate().map_err(|e| ControlError::Setting { setting: "behavior", message: e.to_string() })?;
        let settings = settings.scaled(&super::BodyScale::of(model, description));
        let legs = &description.legs;
        let body = Body {
            feet: [description.feet[0].body, description.feet[1].body],
            hips: [legs[0].hip_body, legs[1].hip_body],
            knee_q: [legs[0].knee.idx_q, legs[1].knee.idx_q],
            knee_sign: [0, 1].map(|k| match legs[k].knee.axis {
                crate::robot::PitchAxis::Hinge { sign } => sign,
                crate::robot::PitchAxis::Ball { .. } => 1.0,
            }),
            corners: [description.feet[0].points(), description.feet[1].points()],
        };
        let mut data = Data::new(model);
        let q = super::nominal_pose_for(model, description, &settings);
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
            sole_inset: 0.0,
        };
        Ok(BehaviorLayer {
            core: Shared { settings, body, data, stand_height, nominal_foot_offset, nominal_foot_rot },
            behavior: Behavior::Balance,
            done: true,
            state: State::Balance,
            state_start: 0.0,
            balance: BalanceMemory::new(),
            kick: KickMemory::new(),
            jump: JumpMemory::new(),
            commands,
        })
    }

    /// The settings the layer runs: the ones it was given, scaled to the robot.
    pub fn settings(&self) -> &BehaviorSettings {
        &self.core.settings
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
        self.core.stand_height
    }

    /// Starts `behavior` from the state in `sensors` (its first state is Balance).
    pub fn start(&mut self, model: &Model, behavior: Behavior, sensors: &Sensors) -> Result<(), ControlError> {
        model.check_configuration(sensors.q)?;
        self.kinematics(model, sensors);
        self.behavior = behavior;
        self.done = behavior == Behavior::Balance;
        self.jump.landed = false;
        self.commands.stack = HumanoidStack::Balance;
        // The desired CoM starts where the CoM is.
        self.commands.com = self.core.data.com;
        self.enter(model, State::Balance, sensors);
        Ok(())
    }

    fn kinematics(&mut self, model: &Model, s: &Sensors) {
        forward_kinematics(model, &mut self.core.data, s.q, s.v);
        center_of_mass(model, &mut self.core.data);
    }

    /// One control step: transitions, then this state's commands.
    pub fn update(&mut self, model: &Model, s: &Sensors) -> Result<&Commands, ControlError> {
        self.kinematics(model, s);
        for _ in 0..4 {
            match self.next_state(s) {
                Some(next) => {
                    if next == State::Balance {
                        self.done = true;
                    }
                    self.enter(model, next, s);
                }
                None => break,
            }
        }
        self.command(s);
        Ok(&self.commands)
    }

    /// The transition due now, if any: the behavior's own once it has left
    /// Balance; none once it has run its course.
    fn next_state(&self, s: &Sensors) -> Option<State> {
        let tau = s.t - self.state_start;
        match self.state {
            State::Balance if self.done => None,
            State::Balance => match self.behavior {
                Behavior::Kick => KickMemory::leave_balance(&self.core, tau),
                Behavior::Jump => JumpMemory::leave_balance(&self.core, tau),
                Behavior::Balance => None,
            },
            State::Shift | State::Lift | State::Kick | State::Return => KickMemory::next_state(&self.core, self.state, s, tau),
            State::Squat | State::Thrust | State::Flight | State::Land => self.jump.next_state(&self.core, self.state, s, tau),
        }
    }

    fn enter(&mut self, model: &Model, state: State, s: &Sensors) {
        let previous = self.state;
        self.state = state;
        self.state_start = s.t;
        match state {
            State::Balance => self.balance.enter(&self.core, s, previous, &self.commands),
            State::Shift | State::Lift | State::Kick | State::Return => {
                self.kick.enter(model, &mut self.core, state, s, &self.commands)
            }
            State::Squat | State::Thrust | State::Flight | State::Land => self.jump.enter(&self.core, state, s, &self.commands),
        }
    }

    /// The commands every state starts from (the balance regime's CoM and k_G
    /// gains, k_G,d = 0, both feet held), then the current state's.
    fn command(&mut self, s: &Sensors) {
        let tau = s.t - self.state_start;
        let st = &self.core.settings;
        let z = Vector3::zeros();
        let c = &mut self.commands;
        c.com_kp = st.com_kp;
        c.com_kd = st.com_kd;
        c.angular_momentum = z;
        c.angular_momentum_rate = z;
        c.angular_momentum_kd = st.angular_momentum_kd;
        c.feet = [FootCommand::Hold; 2];
        // The kick keeps its planned centre of pressure off the soles' edges
        // from its first Balance to its last (`kick.sole_inset`).
        c.sole_inset = if self.behavior == Behavior::Kick { st.kick.sole_inset } else { 0.0 };
        let switches = Support(u32::from(s.foot_contact[0]) | (u32::from(s.foot_contact[1]) << 1));
        match self.state {
            State::Balance => self.balance.command(&self.core, s, switches, self.behavior, self.jump.landed, c),
            State::Shift | State::Lift | State::Kick | State::Return => self.kick.command(&self.core, self.state, tau, c),
            State::Squat | State::Thrust | State::Flight | State::Land => {
                self.jump.command(&self.core, &self.balance, self.state, s, tau, switches, c)
            }
        }
    }

    /// Kinematic helper for tests and reports: world positions of every foot
    /// corner point at configuration `q` (left foot's first).
    pub fn foot_corners(&mut self, model: &Model, q: &[f64], out: &mut Vec<Vector3<f64>>) {
        let core = &mut self.core;
        forward_kinematics_pose(model, &mut core.data, q);
        out.clear();
        for k in 0..2 {
            let x = core.data.world_from_body[core.body.feet[k]];
            for p in &core.body.corners[k] {
                out.push(x.transform_point(p));
            }
        }
    }
}
