//! Tasks: rows `r_t = A_t q̇` with their bias `Ȧ_t q̇` and a commanded rate
//! `ṙ_t,c` from a PD law (eqs. 3-5, 24-27).
//!
//! Every task has, per row, a weight (the diagonal of W, eq. 16), PD gains and
//! a feed-forward rate; the commanded rate is `ṙ_c = feedforward + PD(target,
//! state)`. With zero gains, `feedforward` is the commanded rate itself.

use super::commands::{orientation_error_local, orientation_error_world};
use crate::dynamics::{frame_acceleration_bias, frame_jacobian, point_velocity};
use crate::error::ControlError;
use crate::model::{Data, JointKind, Model};
use crate::spatial::{Matrix3, Transform, Vector3};
use nalgebra::{DMatrix, DVector};

/// Index of a task in its [`Controller`](super::Controller).
pub type TaskId = usize;

/// Desired pose and twist of a frame (world axes), for [`TaskKind::Frame`],
/// [`TaskKind::Position`] and [`TaskKind::Orientation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameTarget {
    pub rotation: Matrix3<f64>,
    pub position: Vector3<f64>,
    pub angular_velocity: Vector3<f64>,
    pub linear_velocity: Vector3<f64>,
}

impl Default for FrameTarget {
    fn default() -> Self {
        FrameTarget {
            rotation: Matrix3::identity(),
            position: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
            linear_velocity: Vector3::zeros(),
        }
    }
}

/// What a task's rows are, with the target its PD law aims at.
#[derive(Clone, Debug, PartialEq)]
pub enum TaskKind {
    /// 6 rows `[ω̇; p̈]` of a frame fixed to `body` (world axes, at the frame
    /// origin): the foot task. PD: eqs. (24)-(25).
    Frame { body: usize, body_from_frame: Transform, target: FrameTarget },
    /// 3 rows `p̈` of a point fixed to `body` (world axes). PD: eq. (25).
    Position { body: usize, body_from_frame: Transform, target: FrameTarget },
    /// 3 rows `ω̇` of `body` (world axes). PD: eq. (24).
    Orientation { body: usize, target: FrameTarget },
    /// 3 rows `k̇_G` (N·m, world axes). PD: eq. (27) toward `target` (k_G,d).
    AngularMomentum { target: Vector3<f64> },
    /// 3 rows `l̇_G` (N). PD on the CoM, eq. (26): `target_com`, `target_com_velocity`.
    LinearMomentum { target_com: Vector3<f64>, target_com_velocity: Vector3<f64> },
    /// Joint-space rows: the floating base's angular rates (torso orientation,
    /// body axes; 3 rows, if the model floats) then every dof of every other
    /// joint in model order (ball joints as body-axes angular accelerations).
    /// PD to the nominal configuration `target_q` (nq) with rates `target_v` (nv).
    Pose { dofs: Vec<usize>, target_q: Vec<f64>, target_v: Vec<f64> },
}

/// One task: its rows, weights, gains and feed-forward rate.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub name: String,
    pub kind: TaskKind,
    /// Diagonal of W (eq. 16), one per row. Default 1.
    pub weights: Vec<f64>,
    /// Proportional gains per row (1/s²). Default 0.
    pub kp: Vec<f64>,
    /// Derivative gains per row (1/s). Default 0.
    pub kd: Vec<f64>,
    /// Feed-forward rate per row, in the task's rate units (rad/s², m/s², N·m, N). Default 0.
    pub feedforward: Vec<f64>,
}

impl Task {
    fn with_kind(name: &str, kind: TaskKind, dim: usize) -> Task {
        Task {
            name: name.to_string(),
            kind,
            weights: vec![1.0; dim],
            kp: vec![0.0; dim],
            kd: vec![0.0; dim],
            feedforward: vec![0.0; dim],
        }
    }

    /// A 6-D task on the named frame (body, welded body or site); the target starts at `target`.
    pub fn frame(model: &Model, name: &str, frame: &str) -> Result<Task, ControlError> {
        let f = model.frame(frame).map_err(|e| task_error(name, e.to_string()))?;
        Ok(Self::with_kind(name, TaskKind::Frame { body: f.body, body_from_frame: f.body_from_frame, target: FrameTarget::default() }, 6))
    }

    /// A 3-D point task on the named frame's origin.
    pub fn position(model: &Model, name: &str, frame: &str) -> Result<Task, ControlError> {
        let f = model.frame(frame).map_err(|e| task_error(name, e.to_string()))?;
        Ok(Self::with_kind(name, TaskKind::Position { body: f.body, body_from_frame: f.body_from_frame, target: FrameTarget::default() }, 3))
    }

    /// A 3-D orientation task on the body that carries the named frame
    /// (the target rotation is that of the frame).
    pub fn orientation(model: &Model, name: &str, frame: &str) -> Result<Task, ControlError> {
        let f = model.frame(frame).map_err(|e| task_error(name, e.to_string()))?;
        Ok(Self::with_kind(name, TaskKind::Orientation { body: f.body, target: FrameTarget::default() }, 3))
    }

    /// Centroidal angular momentum k_G (3 rows).
    pub fn angular_momentum(name: &str) -> Task {
        Self::with_kind(name, TaskKind::AngularMomentum { target: Vector3::zeros() }, 3)
    }

    /// Centroidal linear momentum l_G (3 rows).
    pub fn linear_momentum(name: &str) -> Task {
        Self::with_kind(name, TaskKind::LinearMomentum { target_com: Vector3::zeros(), target_com_velocity: Vector3::zeros() }, 3)
    }

    /// The pose task: torso orientation (if the model floats) and every other joint, toward `nominal` (nq).
    pub fn pose(model: &Model, name: &str, nominal: &[f64]) -> Result<Task, ControlError> {
        model.check_configuration(nominal).map_err(|e| task_error(name, format!("nominal configuration: {e}")))?;
        let mut dofs = Vec::new();
        for b in &model.bodies[1..] {
            let j = &b.joint;
            match j.kind {
                JointKind::Free => dofs.extend(j.idx_v..j.idx_v + 3),
                _ => dofs.extend(j.idx_v..j.idx_v + j.kind.nv()),
            }
        }
        let dim = dofs.len();
        Ok(Self::with_kind(name, TaskKind::Pose { dofs, target_q: nominal.to_vec(), target_v: vec![0.0; model.nv] }, dim))
    }

    /// A pose task over some joints only: `dofs` lists whole joints' dofs in
    /// model order (a ball joint's three together), as [`Task::pose`] would.
    pub fn pose_of_dofs(model: &Model, name: &str, nominal: &[f64], dofs: Vec<usize>) -> Result<Task, ControlError> {
        let mut task = Task::pose(model, name, nominal)?;
        let TaskKind::Pose { dofs: all, .. } = &task.kind else { unreachable!("Task::pose makes a pose task") };
        let mut in_order = all.iter().filter(|d| dofs.contains(d));
        let ordered = dofs.iter().all(|d| in_order.next() == Some(d)) && in_order.next().is_none();
        // Every joint touched is there whole (the rows of a ball joint are evaluated together).
        let whole = ordered && dofs.iter().all(|&d| {
            let j = &model.bodies[model.dof_body[d]].joint;
            let n = if j.kind == JointKind::Free { 3 } else { j.kind.nv() };
            (j.idx_v..j.idx_v + n).all(|k| dofs.contains(&k))
        });
        if dofs.is_empty() || !whole {
            return Err(task_error(name, format!("dofs {dofs:?} are not whole joints in model order")));
        }
        let dim = dofs.len();
        if let TaskKind::Pose { dofs: d, .. } = &mut task.kind {
            *d = dofs;
        }
        Ok(Self::with_kind(name, task.kind, dim))
    }

    /// Number of rows.
    pub fn dim(&self) -> usize {
        match &self.kind {
            TaskKind::Frame { .. } => 6,
            TaskKind::Position { .. } | TaskKind::Orientation { .. } => 3,
            TaskKind::AngularMomentum { .. } | TaskKind::LinearMomentum { .. } => 3,
            TaskKind::Pose { dofs, .. } => dofs.len(),
        }
    }

    /// Sets the same gains on every row.
    pub fn with_gains(mut self, kp: f64, kd: f64) -> Task {
        self.kp.iter_mut().for_each(|x| *x = kp);
        self.kd.iter_mut().for_each(|x| *x = kd);
        self
    }

    /// Sets the same weight on every row.
    pub fn with_weight(mut self, w: f64) -> Task {
        self.weights.iter_mut().for_each(|x| *x = w);
        self
    }

    /// Sets the frame target (Frame, Position, Orientation tasks; ignored otherwise).
    pub fn set_frame_target(&mut self, t: FrameTarget) {
        match &mut self.kind {
            TaskKind::Frame { target, .. } | TaskKind::Position { target, .. } | TaskKind::Orientation { target, .. } => *target = t,
            _ => {}
        }
    }

    /// Checks dimensions, finiteness and signs of everything a user can set.
    pub fn validate(&self, model: &Model) -> Result<(), ControlError> {
        let m = self.dim();
        for (what, v) in [("weights", &self.weights), ("kp", &self.kp), ("kd", &self.kd), ("feedforward", &self.feedforward)] {
            if v.len() != m {
                return Err(task_error(&self.name, format!("{what} has length {}, expected {m}", v.len())));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(task_error(&self.name, format!("{what}[{i}] is not finite")));
            }
        }
        if let Some(i) = self.weights.iter().position(|&w| w < 0.0) {
            return Err(task_error(&self.name, format!("weights[{i}] is negative")));
        }
        let finite3 = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        let check_target = |t: &FrameTarget| {
            if t.rotation.iter().all(|x| x.is_finite()) && finite3(&t.position) && finite3(&t.angular_velocity) && finite3(&t.linear_velocity) {
                Ok(())
            } else {
                Err(task_error(&self.name, "target has a non-finite entry".into()))
            }
        };
        match &self.kind {
            TaskKind::Frame { body, target, .. } | TaskKind::Position { body, target, .. } | TaskKind::Orientation { body, target } => {
                if *body == 0 || *body >= model.nbodies() {
                    return Err(task_error(&self.name, format!("body index {body} is not a moving body of the model")));
                }
                check_target(target)?;
            }
            TaskKind::AngularMomentum { target } => {
                if !finite3(target) {
                    return Err(task_error(&self.name, "target has a non-finite entry".into()));
                }
            }
            TaskKind::LinearMomentum { target_com, target_com_velocity } => {
                if !finite3(target_com) || !finite3(target_com_velocity) {
                    return Err(task_error(&self.name, "target has a non-finite entry".into()));
                }
            }
            TaskKind::Pose { dofs, target_q, target_v } => {
                model.check_configuration(target_q).map_err(|e| task_error(&self.name, format!("target_q: {e}")))?;
                crate::error::check_vector("target_v", target_v, model.nv).map_err(|e| task_error(&self.name, e.to_string()))?;
                if let Some(d) = dofs.iter().find(|&&d| d >= model.nv) {
                    return Err(task_error(&self.name, format!("dof {d} out of range")));
                }
            }
        }
        Ok(())
    }

    /// The dofs that row `r` can touch: `None` for all of them.
    pub(crate) fn row_support(&self, r: usize) -> RowSupport {
        match &self.kind {
            TaskKind::Frame { body, .. } | TaskKind::Position { body, .. } | TaskKind::Orientation { body, .. } => RowSupport::Path(*body),
            TaskKind::AngularMomentum { .. } | TaskKind::LinearMomentum { .. } => RowSupport::All,
            TaskKind::Pose { dofs, .. } => RowSupport::Dof(dofs[r]),
        }
    }

    /// Writes this task's rows of A_t, Ȧ_t q̇ and ṙ_c starting at `row`.
    /// Needs, in `data`: poses, velocities and bias accelerations (forward
    /// kinematics with velocities) and, for momentum tasks, `ccrba`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate(
        &self,
        model: &Model,
        data: &Data,
        q: &[f64],
        v: &[f64],
        jac6: &mut DMatrix<f64>,
        a_t: &mut DMatrix<f64>,
        bias: &mut DVector<f64>,
        rate: &mut DVector<f64>,
        row: usize,
    ) {
        let m = self.dim();
        let mut pd = [0.0f64; 6];
        let put3 = |pd: &mut [f64; 6], at: usize, x: &Vector3<f64>, y: &Vector3<f64>| {
            for k in 0..3 {
                pd[at + k] = x[k] + y[k];
            }
        };
        match &self.kind {
            TaskKind::Frame { body, body_from_frame, target } | TaskKind::Position { body, body_from_frame, target } => {
                frame_jacobian(model, data, *body, body_from_frame, jac6);
                let acc = frame_acceleration_bias(data, *body, body_from_frame);
                let vel = point_velocity(data, *body, body_from_frame);
                let pose = data.world_from_body[*body] * *body_from_frame;
                let first = if m == 6 { 0 } else { 3 };
                for r in 0..m {
                    for c in 0..model.nv {
                        a_t[(row + r, c)] = jac6[(first + r, c)];
                    }
                }
                let (kp, kd) = (&self.kp, &self.kd);
                let lin_at = if m == 6 { 3 } else { 0 };
                if m == 6 {
                    let e_rot = orientation_error_world(&pose.rotation, &target.rotation);
                    let p = Vector3::new(kp[0] * e_rot.x, kp[1] * e_rot.y, kp[2] * e_rot.z);
                    let d = (target.angular_velocity - vel.angular).component_mul(&Vector3::new(kd[0], kd[1], kd[2]));
                    put3(&mut pd, 0, &p, &d);
                    for k in 0..3 {
                        bias[row + k] = acc.angular[k];
                    }
                }
                let e_pos = target.position - pose.translation;
                let e_vel = target.linear_velocity - vel.linear;
                let p = Vector3::new(kp[lin_at] * e_pos.x, kp[lin_at + 1] * e_pos.y, kp[lin_at + 2] * e_pos.z);
                let d = Vector3::new(kd[lin_at] * e_vel.x, kd[lin_at + 1] * e_vel.y, kd[lin_at + 2] * e_vel.z);
                put3(&mut pd, lin_at, &p, &d);
                for k in 0..3 {
                    bias[row + lin_at + k] = acc.linear[k];
                }
            }
            TaskKind::Orientation { body, target } => {
                frame_jacobian(model, data, *body, &Transform::IDENTITY, jac6);
                let acc = frame_acceleration_bias(data, *body, &Transform::IDENTITY);
                let vel = point_velocity(data, *body, &Transform::IDENTITY);
                for r in 0..3 {
                    for c in 0..model.nv {
                        a_t[(row + r, c)] = jac6[(r, c)];
                    }
                    bias[row + r] = acc.angular[r];
                }
                let e_rot = orientation_error_world(&data.world_from_body[*body].rotation, &target.rotation);
                let e_vel = target.angular_velocity - vel.angular;
                for k in 0..3 {
                    pd[k] = self.kp[k] * e_rot[k] + self.kd[k] * e_vel[k];
                }
            }
            TaskKind::AngularMomentum { target } => {
                let ag = &data.centroidal_momentum_matrix;
                for r in 0..3 {
                    for c in 0..model.nv {
                        a_t[(row + r, c)] = ag[(r, c)];
                    }
                    bias[row + r] = data.centroidal_momentum_bias.angular[r];
                    // eq. (27): K_D (k_G,d − k_G); k̇_G,d is the feed-forward.
                    pd[r] = self.kd[r] * (target[r] - data.centroidal_momentum.angular[r]);
                }
            }
            TaskKind::LinearMomentum { target_com, target_com_velocity } => {
                let ag = &data.centroidal_momentum_matrix;
                let mass = model.total_mass;
                for r in 0..3 {
                    for c in 0..model.nv {
                        a_t[(row + r, c)] = ag[(r + 3, c)];
                    }
                    bias[row + r] = data.centroidal_momentum_bias.linear[r];
                    // eq. (26): m [K_D (ṗ_d − ṗ) + K_P (p_d − p)]; m p̈_d is the feed-forward.
                    pd[r] = mass
                        * (self.kd[r] * (target_com_velocity[r] - data.com_velocity[r])
                            + self.kp[r] * (target_com[r] - data.com[r]));
                }
            }
            TaskKind::Pose { dofs, target_q, target_v } => {
                for r in 0..m {
                    for c in 0..model.nv {
                        a_t[(row + r, c)] = 0.0;
                    }
                    a_t[(row + r, dofs[r])] = 1.0;
                    bias[row + r] = 0.0;
                }
                // PD per joint; rows follow `dofs`, grouped by joint.
                let mut r = 0;
                while r < m {
                    let dof = dofs[r];
                    let body = model.dof_body[dof];
                    let j = &model.bodies[body].joint;
                    let (iq, iv) = (j.idx_q, j.idx_v);
                    match j.kind {
                        JointKind::Hinge { .. } => {
                            let e = target_q[iq] - q[iq];
                            let val = self.kp[r] * e + self.kd[r] * (target_v[iv] - v[iv]);
                            rate[row + r] = self.feedforward[r] + val;
                            r += 1;
                        }
                        JointKind::Ball | JointKind::Free => {
                            let qi = if j.kind == JointKind::Free { iq + 3 } else { iq };
                            let actual = crate::model::quaternion_rotation(&q[qi..qi + 4]);
                            let desired = crate::model::quaternion_rotation(&target_q[qi..qi + 4]);
                            // eq. (24) in the joint's own (body) axes, where its ω lives.
                            let e = orientation_error_local(&actual, &desired);
                            for k in 0..3 {
                                let val = self.kp[r + k] * e[k] + self.kd[r + k] * (target_v[iv + k] - v[iv + k]);
                                rate[row + r + k] = self.feedforward[r + k] + val;
                            }
                            r += 3;
                        }
                    }
                }
                return;
            }
        }
        for r in 0..m {
            rate[row + r] = self.feedforward[r] + pd[r];
        }
    }
}

/// Which dofs a task row depends on (for fixed sparsity patterns).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RowSupport {
    /// Every dof.
    All,
    /// The dofs on the path from the root to this body.
    Path(usize),
    /// A single dof.
    Dof(usize),
}

fn task_error(task: &str, message: String) -> ControlError {
    ControlError::Task { task: task.to_string(), message }
}
