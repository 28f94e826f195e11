//! Ready-made task sets for a humanoid described by [`crate::robot`] (its two
//! feet and sole points, its arms, its legs' pitch joints), as in the paper's
//! section IV: foot tasks, centroidal linear and angular momentum, and a pose
//! task with low arm weights. The functions that take only a `Model` describe
//! it by the inference rules alone (no side file).

use super::{ContactFoot, Controller, ControllerSettings, PriorityStack, Task, TaskId};
use crate::error::ControlError;
use crate::model::{JointKind, Model};
use crate::robot::{BodyScale, RobotDescription};

/// The priority orders of section IV.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HumanoidStack {
    /// (1) feet, (2) centroidal momentum k_G and l_G, (3) pose: the jump's stance states and balance.
    Balance,
    /// (1) feet, (2) linear momentum l_G, (3) pose and angular momentum k_G: the kick (Fig. 5).
    Kick,
    /// (1) feet, (2) pose: flight (Fig. 8).
    Flight,
}

crate::named_enum!(HumanoidStack, "priority stack" { Balance => "balance", Kick => "kick", Flight => "flight" });

/// Ids of the humanoid's tasks in its controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HumanoidTasks {
    pub left_foot: TaskId,
    pub right_foot: TaskId,
    pub linear_momentum: TaskId,
    pub angular_momentum: TaskId,
    pub pose: TaskId,
    /// With [`HumanoidGains::lock_arms`]: the arm joints' PD to the nominal
    /// pose, in the first level with the feet, so that no lower level can move them.
    pub arms: Option<TaskId>,
}

/// Gains and weights of the humanoid preset.
#[derive(Clone, Debug, PartialEq)]
pub struct HumanoidGains {
    /// Foot PD (eqs. 24-25), used when a foot swings (1/s², 1/s). Default 100, 20.
    pub foot_kp: f64,
    pub foot_kd: f64,
    /// CoM PD (eq. 26) (1/s², 1/s). Default 40, 12.
    pub com_kp: f64,
    pub com_kd: f64,
    /// Angular momentum damping (eq. 27) (1/s). Default 10.
    pub angular_momentum_kd: f64,
    /// Pose PD (1/s², 1/s). Default 60, 15.
    pub pose_kp: f64,
    pub pose_kd: f64,
    /// Pose weight of arm joints (shoulders, elbows) relative to 1 for the rest. Default 0.1.
    pub arm_weight: f64,
    /// Pin the arms: a joint task on the shoulders and elbows (pose gains,
    /// toward the nominal pose) in the first priority level. Default false.
    pub lock_arms: bool,
}

impl Default for HumanoidGains {
    fn default() -> Self {
        HumanoidGains { foot_kp: 100.0, foot_kd: 20.0, com_kp: 40.0, com_kd: 12.0, angular_momentum_kd: 10.0, pose_kp: 60.0, pose_kd: 15.0, arm_weight: 0.1, lock_arms: false }
    }
}

/// The two feet of the humanoid, left (foot 0) then right (foot 1), from the
/// model's robot description (inferred, no side file).
pub fn humanoid_feet(model: &Model) -> Result<Vec<ContactFoot>, ControlError> {
    Ok(feet_of(&RobotDescription::new(model, None)?))
}

/// The two feet of a described robot, left (foot 0) then right (foot 1).
pub fn feet_of(description: &RobotDescription) -> Vec<ContactFoot> {
    vec![ContactFoot::from_description(description, 0), ContactFoot::from_description(description, 1)]
}

/// [`humanoid_controller_for`] with the model's inferred description (no side file).
pub fn humanoid_controller(
    model: &Model,
    settings: ControllerSettings,
    nominal: &[f64],
    gains: &HumanoidGains,
    stack: HumanoidStack,
) -> Result<(Controller, HumanoidTasks), ControlError> {
    humanoid_controller_for(model, &RobotDescription::new(model, None)?, settings, nominal, gains, stack)
}

/// A controller for the described humanoid with the tasks of section IV and
/// `stack` as priorities. The pose task's nominal configuration is `nominal`
/// (nq); the arms' rows (every degree of freedom of the description's arms)
/// get `gains.arm_weight`, and are pinned in the first level with
/// `gains.lock_arms` (nothing to pin on a robot without arms).
pub fn humanoid_controller_for(
    model: &Model,
    description: &RobotDescription,
    settings: ControllerSettings,
    nominal: &[f64],
    gains: &HumanoidGains,
    stack: HumanoidStack,
) -> Result<(Controller, HumanoidTasks), ControlError> {
    let mut c = Controller::new(model, feet_of(description), settings)?;
    let [left_body, right_body] = description.feet.each_ref().map(|f| model.bodies[f.body].name.clone());
    let left_foot = c.add_task(model, Task::frame(model, "left_foot", &left_body)?.with_gains(gains.foot_kp, gains.foot_kd))?;
    let right_foot = c.add_task(model, Task::frame(model, "right_foot", &right_body)?.with_gains(gains.foot_kp, gains.foot_kd))?;
    let linear_momentum = c.add_task(model, Task::linear_momentum("linear_momentum").with_gains(gains.com_kp, gains.com_kd))?;
    let angular_momentum = c.add_task(model, Task::angular_momentum("angular_momentum").with_gains(0.0, gains.angular_momentum_kd))?;
    let mut pose = Task::pose(model, "pose", nominal)?.with_gains(gains.pose_kp, gains.pose_kd);
    let arm_set: &[usize] = description.arms.as_ref().map_or(&[], |a| a.dofs.as_slice());
    let is_arm = |d: usize| model.bodies[model.dof_body[d]].joint.kind != JointKind::Free && arm_set.binary_search(&d).is_ok();
    let mut arm_dofs = Vec::new();
    if let super::TaskKind::Pose { dofs, .. } = &pose.kind {
        for (r, &d) in dofs.iter().enumerate() {
            if is_arm(d) {
                pose.weights[r] = gains.arm_weight;
                arm_dofs.push(d);
            }
        }
    }
    let arms = if gains.lock_arms && !arm_dofs.is_empty() {
        let arms = Task::pose_of_dofs(model, "arms", nominal, arm_dofs)?.with_gains(gains.pose_kp, gains.pose_kd);
        Some(c.add_task(model, arms)?)
    } else {
        None
    };
    let pose = c.add_task(model, pose)?;
    let ids = HumanoidTasks { left_foot, right_foot, linear_momentum, angular_momentum, pose, arms };
    c.set_stack(model, humanoid_stack(&ids, stack))?;
    Ok((c, ids))
}

/// The priority levels of `stack` over the humanoid's tasks.
pub fn humanoid_stack(ids: &HumanoidTasks, stack: HumanoidStack) -> PriorityStack {
    with_humanoid_stack_levels(ids, stack, |levels| PriorityStack::new(levels.iter().map(|l| l.to_vec()).collect()))
}

/// Calls `f` with the levels of `stack` (highest priority first) as borrowed
/// slices, without allocating: for [`Controller::set_stack_levels`] and for
/// comparing with the current stack in the control loop.
pub fn with_humanoid_stack_levels<R>(ids: &HumanoidTasks, stack: HumanoidStack, f: impl FnOnce(&[&[TaskId]]) -> R) -> R {
    // The first level: the feet, and the arms when locked (the third entry is
    // only a placeholder when they are not, cut off by the slice).
    let feet_and_arms = [ids.left_foot, ids.right_foot, ids.arms.unwrap_or(ids.pose)];
    let feet = &feet_and_arms[..if ids.arms.is_some() { 3 } else { 2 }];
    match stack {
        HumanoidStack::Balance => f(&[feet, &[ids.angular_momentum, ids.linear_momentum], &[ids.pose]]),
        HumanoidStack::Kick => f(&[feet, &[ids.linear_momentum], &[ids.pose, ids.angular_momentum]]),
        HumanoidStack::Flight => f(&[feet, &[ids.pose]]),
    }
}

/// Aims the foot tasks at the feet's current poses with zero velocity, and the
/// CoM task at `com` (or the current CoM), from the state (q, q̇). Call after
/// building, and whenever a support phase begins.
pub fn hold_current_pose(
    model: &Model,
    controller: &mut Controller,
    ids: &HumanoidTasks,
    q: &[f64],
    com: Option<crate::spatial::Vector3<f64>>,
) -> Result<(), ControlError> {
    model.check_configuration(q)?;
    let mut data = crate::model::Data::new(model);
    crate::dynamics::forward_kinematics_pose(model, &mut data, q);
    let v = vec![0.0; model.nv];
    crate::dynamics::forward_kinematics(model, &mut data, q, &v);
    crate::dynamics::center_of_mass(model, &mut data);
    for id in [ids.left_foot, ids.right_foot] {
        let Some(task) = controller.task_mut(id) else { continue };
        if let super::TaskKind::Frame { body, body_from_frame, target } = &mut task.kind {
            let pose = data.world_from_body[*body] * *body_from_frame;
            target.rotation = pose.rotation;
            target.position = pose.translation;
            target.angular_velocity.fill(0.0);
            target.linear_velocity.fill(0.0);
        }
    }
    if let Some(task) = controller.task_mut(ids.linear_momentum) {
        if let super::TaskKind::LinearMomentum { target_com, target_com_velocity } = &mut task.kind {
            *target_com = com.unwrap_or(data.com);
            target_com_velocity.fill(0.0);
        }
    }
    Ok(())
}

/// The qpos index of joint `name`, checked to be of `kind` (`"ball"` or
/// `"hinge"`): a model whose joints differ gets an error saying what was
/// expected, not a write past or into other joints' qpos.
pub fn joint_qpos(model: &Model, name: &str, kind: &'static str) -> Result<usize, ControlError> {
    let joint = &model.bodies[model.joint_body(name)?].joint;
    let ok = match kind {
        "ball" => matches!(joint.kind, JointKind::Ball),
        _ => matches!(joint.kind, JointKind::Hinge { .. }),
    };
    if !ok {
        return Err(ControlError::Setting {
            setting: "model",
            message: format!("joint '{name}' was expected to be a {kind} joint, but it is {:?}", joint.kind),
        });
    }
    Ok(joint.idx_q)
}

/// A standing configuration with bent knees (`knee` rad, ≥ 0), from the
/// model's inferred description: see [`crouched_stance_for`].
pub fn crouched_stance(model: &Model, knee: f64) -> Result<Vec<f64>, ControlError> {
    crouched_stance_for(model, &RobotDescription::new(model, None)?, knee)
}

/// A standing configuration with bent knees (`knee` rad, ≥ 0): each leg's hip
/// pitched by −knee/2 and its ankle by −knee/2 about the world y axis, so the
/// feet stay flat, and the base lowered until the lowest sole point touches
/// z = 0; the arms as in the neutral configuration. It ignores the
/// description's keyframe (benchmarks and tests want the same crouch on every
/// robot). Straight legs make the two feet's support constraints (eq. 12)
/// nearly dependent, which the QP baseline's equality rows do not tolerate
/// well; a crouch avoids it.
pub fn crouched_stance_for(model: &Model, description: &RobotDescription, knee: f64) -> Result<Vec<f64>, ControlError> {
    if !(knee.is_finite() && (0.0..=2.5).contains(&knee)) {
        return Err(ControlError::Setting { setting: "knee", message: format!("must be in [0, 2.5] rad, got {knee}") });
    }
    let crouch = RobotDescription { keyframe: None, ..description.clone() };
    Ok(crouch.nominal_stance(model, knee, None))
}

/// Which synthetic motion [`reference_sequence`] records.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SequenceKind {
    /// 1.2 s: 0.25 s double support, 0.7 s on the left foot while the right leg
    /// swings forward and back (hip and knee), then double support again.
    Kick,
    /// 1.2 s of double support with a slow sway of every joint.
    Balance,
}

/// One state of a reference sequence, with the targets the humanoid's tasks get there.
#[derive(Clone, Debug)]
pub struct SequenceStep {
    pub t: f64,
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    pub support: super::Support,
    /// Desired CoM (world).
    pub com_target: crate::spatial::Vector3<f64>,
}

/// A kinematic reference sequence for benchmarks and tests, sampled at `dt`:
/// joint trajectories around [`crouched_stance`] (the base stays put), with
/// velocities from central differences. It is not a simulation: the states
/// are what a kick or a balance would pass through, not its closed-loop
/// outcome; the feet targets are the feet's own poses along it, and during
/// single support the CoM target sits over the stance foot, 8 cm to the left,
/// which the momentum level cannot reach at once (as in a real weight shift).
pub fn reference_sequence(model: &Model, kind: SequenceKind, dt: f64) -> Result<Vec<SequenceStep>, ControlError> {
    reference_sequence_for(model, &RobotDescription::new(model, None)?, kind, dt)
}

/// [`reference_sequence`] for the described humanoid (a side file's feet, say):
/// the same joint motions (angles), the CoM target's shift toward the stance
/// foot in proportion to the leg length (8 cm on humanoid26, [`BodyScale`]).
pub fn reference_sequence_for(model: &Model, description: &RobotDescription, kind: SequenceKind, dt: f64) -> Result<Vec<SequenceStep>, ControlError> {
    if !(dt.is_finite() && dt > 0.0 && dt < 0.1) {
        return Err(ControlError::Setting { setting: "dt", message: format!("must be in (0, 0.1) s, got {dt}") });
    }
    let shift = 0.08 * BodyScale::of(model, description).length;
    let description = description.clone();
    let stance = crouched_stance_for(model, &description, 0.6)?;
    let [_, right_leg] = &description.legs;
    let config = |t: f64| -> Vec<f64> {
        let mut q = stance.clone();
        match kind {
            SequenceKind::Kick => {
                let u = ((t - 0.25) / 0.7).clamp(0.0, 1.0);
                let swing = crate::math::sin(std::f64::consts::PI * u);
                let pitch = -0.15 - 0.7 * swing * (2.0 * u).min(1.0);
                crate::robot::write_pitch(&mut q, &right_leg.hip, pitch);
                crate::robot::write_pitch(&mut q, &right_leg.knee, 0.6 + 0.9 * swing * (1.0 - u));
            }
            SequenceKind::Balance => {
                let mut dq = vec![0.0; model.nv];
                for (k, x) in dq.iter_mut().enumerate().skip(6) {
                    *x = 0.05 * crate::math::sin(2.0 * std::f64::consts::PI * (0.7 + 0.13 * k as f64) * t);
                }
                let base = q.clone();
                model.integrate(&base, &dq, 1.0, &mut q);
            }
        }
        q
    };
    let mut data = crate::model::Data::new(model);
    let feet = feet_of(&description);
    let steps = (1.2 / dt).round() as usize;
    let mut out = Vec::with_capacity(steps);
    let h = 1e-4;
    for i in 0..steps {
        let t = i as f64 * dt;
        let q = config(t);
        let (qm, qp) = (config(t - h), config(t + h));
        let mut v = vec![0.0; model.nv];
        model.difference(&qm, &qp, &mut v);
        v.iter_mut().for_each(|x| *x /= 2.0 * h);
        let single = kind == SequenceKind::Kick && (0.25..0.95).contains(&t);
        let support = if single { super::Support::only(0) } else { super::Support::all(2) };
        crate::dynamics::forward_kinematics(model, &mut data, &q, &v);
        crate::dynamics::center_of_mass(model, &mut data);
        let mut com_target = data.com;
        if single {
            let left = &feet[0];
            let c: crate::spatial::Vector3<f64> = left.points.iter().map(|p| data.world_from_body[left.body].transform_point(p)).sum::<crate::spatial::Vector3<f64>>()
                / left.points.len() as f64;
            com_target.y = c.y.min(com_target.y + shift);
        }
        out.push(SequenceStep { t, q, v, support, com_target });
    }
    Ok(out)
}

/// Sets the humanoid's targets for one step of a reference sequence: feet at
/// their poses along it (support feet: commanded not to accelerate, eqs. 24-25
/// with zero gains), the CoM at `com_target`, the pose at the step's own
/// configuration.
pub fn apply_sequence_targets(
    model: &Model,
    controller: &mut Controller,
    ids: &HumanoidTasks,
    gains: &HumanoidGains,
    step: &SequenceStep,
    data: &mut crate::model::Data,
) -> Result<(), ControlError> {
    crate::dynamics::forward_kinematics(model, data, &step.q, &step.v);
    for (f, id) in [ids.left_foot, ids.right_foot].into_iter().enumerate() {
        let Some(task) = controller.task_mut(id) else { continue };
        let support = step.support.contains(f);
        let (kp, kd) = if support { (0.0, 0.0) } else { (gains.foot_kp, gains.foot_kd) };
        task.kp.iter_mut().for_each(|k| *k = kp);
        task.kd.iter_mut().for_each(|k| *k = kd);
        if let super::TaskKind::Frame { body, body_from_frame, target } = &mut task.kind {
            let pose = data.world_from_body[*body] * *body_from_frame;
            let vel = crate::dynamics::point_velocity(data, *body, body_from_frame);
            target.rotation = pose.rotation;
            target.position = pose.translation;
            target.angular_velocity = vel.angular;
            target.linear_velocity = vel.linear;
        }
    }
    if let Some(task) = controller.task_mut(ids.linear_momentum) {
        if let super::TaskKind::LinearMomentum { target_com, target_com_velocity } = &mut task.kind {
            *target_com = step.com_target;
            target_com_velocity.fill(0.0);
        }
    }
    if let Some(task) = controller.task_mut(ids.pose) {
        if let super::TaskKind::Pose { target_q, .. } = &mut task.kind {
            target_q.copy_from_slice(&step.q);
        }
    }
    Ok(())
}
