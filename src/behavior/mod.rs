//! The behavior layer (section IV, Fig. 2, 5, 8): state machines that, every
//! control step, choose the commanded task dynamics (targets and feed-forward
//! rates of the feet, the CoM and k_G), the priority levels and the support
//! set, and switch states on time, joint-angle or kinematic criteria.
//!
//! A [`BehaviorLayer`] reads the robot's state (q, q̇, t) and one binary
//! switch per foot ([`Sensors`]), nothing else: no forces, no terrain. It
//! writes a [`Commands`] record, which [`apply_commands`] hands to a
//! [`Controller`] built with [`humanoid_controller`] (one layer can drive
//! several controllers, e.g. the conic one and the QP one in the shadow).
//!
//! No upper-body motion is authored: the pose task's nominal configuration,
//! gains and weights are set once, when the controller is built, and never
//! touched by any state (`tests/behavior/arms.rs` asserts it); arm motion
//! emerges from momentum control. With [`BehaviorSettings::arms_locked`] a
//! joint task in the first priority level pins the arms instead (Fig. 9's
//! comparison).
//!
//! Conventions: the robot faces +x; sagittal angles are in the x-z plane;
//! the kick's virtual-leg angle θ is measured from the downward vertical,
//! positive forward, so a leg swinging forward turns about −y and the
//! desired angular momentum of the kick is k_G,des = [0, −γ I_yy,0 θ̇_d, 0]
//! (the paper's formula in our sign convention for θ).
//!
//! Files, one state machine each next to its figure: `balance.rs` (the
//! balance regime every behavior starts and ends in), `kick.rs` (Fig. 5),
//! `jump.rs` (Fig. 8); `layer.rs` runs them ([`BehaviorLayer`]), `shared.rs`
//! holds what they share (model indices, kinematics helpers); `settings.rs`
//! every number (how the defaults were found: `docs/tuning.md`), `spline.rs`
//! the cubics.

mod balance;
mod jump;
mod kick;
mod layer;
mod scale;
pub mod settings;
mod shared;
pub mod spline;

pub use layer::BehaviorLayer;
pub use crate::robot::{BodyMeasures, BodyScale};
pub use settings::{BehaviorSettings, JumpSettings, KickSettings, Side};

use crate::control::presets::{self, HumanoidGains, HumanoidStack, HumanoidTasks};
use crate::control::{Controller, ControllerSettings, FrameTarget, Support, TaskKind};
use crate::error::ControlError;
use crate::model::Model;
use crate::robot::RobotDescription;
use crate::spatial::{Matrix3, Vector3};

/// The behaviors of the paper (section IV).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Behavior {
    Balance,
    Kick,
    Jump,
}

crate::named_enum!(Behavior, "behavior" { Balance => "balance", Kick => "kick", Jump => "jump" });

impl Behavior {
    pub const ALL: [Behavior; 3] = [Behavior::Balance, Behavior::Kick, Behavior::Jump];
}

/// The states of every state machine. The telemetry's `state` column is an
/// index into [`STATE_NAMES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Balance = 0,
    Shift = 1,
    Lift = 2,
    Kick = 3,
    Return = 4,
    Squat = 5,
    Thrust = 6,
    Flight = 7,
    Land = 8,
}

crate::named_enum!(State, "state" {
    Balance => "Balance",
    Shift => "Shift",
    Lift => "Lift",
    Kick => "Kick",
    Return => "Return",
    Squat => "Squat",
    Thrust => "Thrust",
    Flight => "Flight",
    Land => "Land",
});

/// Names of [`State`], in index order (the telemetry's `state` column indexes it).
pub const STATE_NAMES: &[&str] = <State as crate::names::Named>::NAMES;


/// What the layer may sense: the state and the foot switches (left, right).
#[derive(Clone, Copy, Debug)]
pub struct Sensors<'a> {
    pub t: f64,
    pub q: &'a [f64],
    pub v: &'a [f64],
    /// Any sole point of that foot touching (as a foot switch gives).
    pub foot_contact: [bool; 2],
}

/// The command for one foot task.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FootCommand {
    /// Zero spatial acceleration (a foot in support, or one told not to accelerate).
    Hold,
    /// Follow a trajectory: PD (eqs. 24-25) to `target` plus the feed-forward
    /// accelerations `[ω̇_d; p̈_d]` (world axes).
    Track { target: FrameTarget, feedforward: [f64; 6], kp: f64, kd: f64 },
    /// A foot in support whose sole is kept at `rotation` (world axes): zero
    /// linear acceleration, as [`FootCommand::Hold`], plus an orientation PD
    /// (gains `kp` 1/s², `kd` 1/s) to `rotation`. Holding a support foot with
    /// zero acceleration alone has no restoring term: a foot that begins to
    /// roll onto its edge (the penalty contact is compliant; the controller's
    /// contact model is rigid) keeps the tilt it reached, and the CoM over it
    /// then lies outside the edge the foot stands on.
    Support { rotation: Matrix3<f64>, kp: f64, kd: f64 },
}

/// Commanded task dynamics of one control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Commands {
    pub stack: HumanoidStack,
    pub support: Support,
    pub feet: [FootCommand; 2],
    /// Desired CoM position, velocity, acceleration (eq. 26) and its PD gains.
    pub com: Vector3<f64>,
    pub com_velocity: Vector3<f64>,
    pub com_acceleration: Vector3<f64>,
    pub com_kp: f64,
    pub com_kd: f64,
    /// Desired k_G and k̇_G (eq. 27) and the damping gain.
    pub angular_momentum: Vector3<f64>,
    pub angular_momentum_rate: Vector3<f64>,
    pub angular_momentum_kd: f64,
    /// The fraction of the way the controller's contact points of each foot
    /// are moved toward their centroid ([`Controller::set_sole_inset`]).
    pub sole_inset: f64,
}

/// The preset gains for a controller driven by this layer.
pub fn humanoid_gains(settings: &BehaviorSettings) -> HumanoidGains {
    HumanoidGains {
        foot_kp: settings.swing_kp,
        foot_kd: settings.swing_kd,
        com_kp: settings.com_kp,
        com_kd: settings.com_kd,
        angular_momentum_kd: settings.angular_momentum_kd,
        pose_kp: settings.pose_kp,
        pose_kd: settings.pose_kd,
        arm_weight: settings.arm_weight,
        lock_arms: settings.arms_locked,
    }
}

/// The nominal pose of every behavior (nq), from the robot description: its
/// keyframe stance, or the neutral pose with the knees bent by `nominal_knee`
/// (hips and ankles compensating, feet flat) and the elbows by
/// `nominal_elbow`; in both cases the lowest sole point on z = 0
/// ([`RobotDescription::nominal_stance`]). It never changes while a behavior runs.
pub fn nominal_pose_for(model: &Model, description: &RobotDescription, settings: &BehaviorSettings) -> Vec<f64> {
    description.nominal_stance(model, settings.nominal_knee, Some(settings.nominal_elbow))
}

/// [`nominal_pose_for`] with the model's inferred description (no side file).
pub fn nominal_pose(model: &Model, settings: &BehaviorSettings) -> Result<Vec<f64>, ControlError> {
    Ok(nominal_pose_for(model, &RobotDescription::new(model, None)?, settings))
}

/// [`humanoid_controller_for`] with the model's inferred description (no side file).
pub fn humanoid_controller(
    model: &Model,
    controller: ControllerSettings,
    settings: &BehaviorSettings,
) -> Result<(Controller, HumanoidTasks), ControlError> {
    humanoid_controller_for(model, &RobotDescription::new(model, None)?, controller, settings)
}

/// A controller for the described humanoid whose pose task aims at
/// [`nominal_pose_for`] with the gains of [`humanoid_gains`] of the settings
/// scaled to the robot ([`BehaviorSettings::scaled`]), with the balance stack
/// to start with.
pub fn humanoid_controller_for(
    model: &Model,
    description: &RobotDescription,
    controller: ControllerSettings,
    settings: &BehaviorSettings,
) -> Result<(Controller, HumanoidTasks), ControlError> {
    let settings = &settings.scaled(&BodyScale::of(model, description));
    let nominal = nominal_pose_for(model, description, settings);
    let (mut c, ids) = presets::humanoid_controller_for(
        model,
        description,
        controller,
        &nominal,
        &humanoid_gains(settings),
        HumanoidStack::Balance,
    )?;
    if let Some(task) = c.task_mut(ids.angular_momentum) {
        task.weights.iter_mut().for_each(|w| *w = settings.angular_momentum_weight);
    }
    // Every stack the behaviors use, with every support set, is built now, so that no
    // step allocates later (wasm memory never shrinks); the balance stack is left on.
    let supports = [Support::all(2), Support::only(0), Support::only(1), Support::NONE];
    for stack in [HumanoidStack::Kick, HumanoidStack::Flight, HumanoidStack::Balance] {
        set_stack(model, &mut c, &ids, stack)?;
        c.prebuild(model, &supports)?;
    }
    Ok((c, ids))
}

/// Switches `controller` to `stack` unless it is on it already; no allocation
/// for a stack seen before.
fn set_stack(model: &Model, controller: &mut Controller, ids: &HumanoidTasks, stack: HumanoidStack) -> Result<(), ControlError> {
    presets::with_humanoid_stack_levels(ids, stack, |want| {
        let current = &controller.stack().levels;
        let same = current.len() == want.len() && current.iter().zip(want).all(|(a, b)| a.as_slice() == *b);
        if same {
            Ok(())
        } else {
            controller.set_stack_levels(model, want)
        }
    })
}


/// Writes `commands` into the controller's foot, momentum tasks and stack
/// (the pose task is never touched). Changes the stack only when it differs;
/// a stack the controller has seen before is switched to without allocating.
pub fn apply_commands(
    model: &Model,
    controller: &mut Controller,
    ids: &HumanoidTasks,
    commands: &Commands,
) -> Result<(), ControlError> {
    set_stack(model, controller, ids, commands.stack)?;
    controller.set_sole_inset(commands.sole_inset)?;
    for (k, id) in [ids.left_foot, ids.right_foot].into_iter().enumerate() {
        let Some(task) = controller.task_mut(id) else { continue };
        match commands.feet[k] {
            FootCommand::Hold => {
                task.kp.iter_mut().for_each(|x| *x = 0.0);
                task.kd.iter_mut().for_each(|x| *x = 0.0);
                task.feedforward.iter_mut().for_each(|x| *x = 0.0);
            }
            FootCommand::Support { rotation, kp, kd } => {
                let z = Vector3::zeros();
                task.set_frame_target(FrameTarget { rotation, position: z, angular_velocity: z, linear_velocity: z });
                for r in 0..6 {
                    task.kp[r] = if r < 3 { kp } else { 0.0 };
                    task.kd[r] = if r < 3 { kd } else { 0.0 };
                }
                task.feedforward.iter_mut().for_each(|x| *x = 0.0);
            }
            FootCommand::Track { target, feedforward, kp, kd } => {
                task.set_frame_target(target);
                task.kp.iter_mut().for_each(|x| *x = kp);
                task.kd.iter_mut().for_each(|x| *x = kd);
                task.feedforward.copy_from_slice(&feedforward);
            }
        }
    }
    if let Some(task) = controller.task_mut(ids.linear_momentum) {
        if let TaskKind::LinearMomentum { target_com, target_com_velocity } = &mut task.kind {
            *target_com = commands.com;
            *target_com_velocity = commands.com_velocity;
        }
        task.kp.iter_mut().for_each(|x| *x = commands.com_kp);
        task.kd.iter_mut().for_each(|x| *x = commands.com_kd);
        for r in 0..3 {
            task.feedforward[r] = model.total_mass * commands.com_acceleration[r];
        }
    }
    if let Some(task) = controller.task_mut(ids.angular_momentum) {
        if let TaskKind::AngularMomentum { target } = &mut task.kind {
            *target = commands.angular_momentum;
        }
        task.kp.iter_mut().for_each(|x| *x = 0.0);
        task.kd.iter_mut().for_each(|x| *x = commands.angular_momentum_kd);
        for r in 0..3 {
            task.feedforward[r] = commands.angular_momentum_rate[r];
        }
    }
    Ok(())
}
