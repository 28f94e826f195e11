//! The control step, top to bottom: check the inputs; the dynamics quantities
//! (H, C q̇ + G, kinematics, A_G when a momentum task needs it) and the task rows;
//! the support points; the operational quantities (conic); the holds' ε of
//! eq. (22); the structure (patterns and solvers) of this support set; the level
//! solves with the hold/skip logic; and the outputs τ, F, q̈ and e, or the
//! fallback torques when the first level fails.

use super::contacts::Support;
use super::joint_limits::{self, Braking};
use super::output::{ControlOutput, ControlStatus, LevelReport, Timing};
use super::settings::{Fallback, PriorityHold};
use super::tasks::TaskKind;
use super::Controller;
use crate::dynamics::{ccrba, crba, forward_kinematics, frame_acceleration_bias, frame_jacobian, gravity_forces, nonlinear_effects};
use crate::error::{check_vector, ControlError};
use crate::model::Model;
use crate::spatial::{skew, Transform, Vector3};
use web_time::Instant;

impl Controller {
    /// One control step at state (q, q̇) with the feet in `support` on the ground.
    pub fn step(&mut self, model: &Model, q: &[f64], v: &[f64], support: Support) -> Result<&ControlOutput, ControlError> {
        let t0 = Instant::now();
        self.check_step(model, q, v, support)?;
        self.tick += 1;
        self.update_joint_rows(q, v);
        // Dynamics quantities: H, C q̇ + G, kinematics with velocities, A_G.
        let data = &mut self.data;
        crba(model, data, q);
        nonlinear_effects(model, data, q, v);
        let need_momentum = self.task_rows.iter().any(|(t, _)| {
            matches!(self.tasks[*t].kind, TaskKind::AngularMomentum { .. } | TaskKind::LinearMomentum { .. })
        });
        if need_momentum {
            ccrba(model, data, q, v);
        } else {
            forward_kinematics(model, data, q, v);
        }
        let ws = &mut self.ws;
        for &(t, ref rows) in &self.task_rows {
            let task = &self.tasks[t];
            task.evaluate(model, data, q, v, &mut ws.jac6, &mut ws.a_t, &mut ws.bias, &mut ws.rate, rows.start);
            for (k, r) in rows.clone().enumerate() {
                ws.weight[r] = task.weights[k];
            }
        }
        self.support_points(model, support);
        let nc = self.ws.active_points.len();
        let t_dyn = Instant::now();
        self.output.timing = Timing { dynamics: (t_dyn - t0).as_secs_f64(), ..Timing::default() };
        let operational_ok = if self.uses_accelerations() { true } else { self.operational_quantities(nc) };
        let t_op = Instant::now();
        self.output.timing.operational = (t_op - t_dyn).as_secs_f64();
        self.hold_epsilons();
        self.mark_implied_rows(support);
        let structure = self.structure_for(model, support, nc)?;
        self.current = Some(structure);
        for l in self.output.levels.iter_mut() {
            *l = LevelReport::default();
        }
        let solved = if operational_ok { self.solve_levels(structure, nc) } else { 0 };
        let relaxed = matches!(self.settings.priority_hold, PriorityHold::Relaxed { .. });
        for (report, &eps) in self.output.levels.iter_mut().zip(&self.ws.eps) {
            report.hold_epsilon = if relaxed { eps } else { 0.0 };
        }
        self.finish(model, q, v, nc, solved, operational_ok);
        self.output.timing.total = t0.elapsed().as_secs_f64();
        Ok(&self.output)
    }

    /// The joint-range rows' sides and bounds at (q, q̇) (`joint_limits.rs`).
    fn update_joint_rows(&mut self, q: &[f64], v: &[f64]) {
        let braking = Braking {
            margin: self.settings.joint_limit_margin,
            deceleration: self.settings.joint_limit_deceleration,
            horizon: self.settings.joint_limit_horizon,
        };
        let ws = &mut self.ws;
        for (row, j) in ws.joint_rows.iter_mut().zip(&self.limited) {
            *row = braking.row(j, q, v);
        }
        joint_limits::tightest(&ws.joint_rows, &mut ws.joint_slots);
    }

    /// The support set's feet, their Jacobians and biases at the body origin, and
    /// the linear Jacobians J_sp of their corner points (world axes).
    fn support_points(&mut self, model: &Model, support: Support) {
        let data = &self.data;
        let ws = &mut self.ws;
        // Support feet and their corner points.
        ws.active_points.clear();
        ws.point_foot.clear();
        ws.support_feet.clear();
        for (f, foot) in self.feet.iter().enumerate() {
            if !support.contains(f) {
                continue;
            }
            ws.support_feet.push(f);
            frame_jacobian(model, data, foot.body, &Transform::IDENTITY, &mut ws.foot_jac[f]);
            let acc = frame_acceleration_bias(data, foot.body, &Transform::IDENTITY);
            ws.foot_bias[f][..3].copy_from_slice(acc.angular.as_slice());
            ws.foot_bias[f][3..].copy_from_slice(acc.linear.as_slice());
        }
        for (p, &(f, point)) in self.points.iter().enumerate() {
            if !support.contains(f) {
                continue;
            }
            let c = ws.active_points.len();
            ws.active_points.push(p);
            ws.point_foot.push(f);
            // v_p = v_o + ω × d = J_lin q̇ − [d]× J_ang q̇, d = R r (world).
            let d = data.world_from_body[self.feet[f].body].rotation * point;
            let dx = skew(&d);
            let jf = &ws.foot_jac[f];
            for &col in &self.foot_dofs[f] {
                let w = Vector3::new(jf[(0, col)], jf[(1, col)], jf[(2, col)]);
                let lin = Vector3::new(jf[(3, col)], jf[(4, col)], jf[(5, col)]) - dx * w;
                for k in 0..3 {
                    ws.jsp[(3 * c + k, col)] = lin[k];
                }
            }
            for col in 0..self.nv {
                if !self.foot_masks[f][col] {
                    for k in 0..3 {
                        ws.jsp[(3 * c + k, col)] = 0.0;
                    }
                }
            }
        }
    }

    pub(super) fn check_step(&mut self, model: &Model, q: &[f64], v: &[f64], support: Support) -> Result<(), ControlError> {
        if model.nq != self.nq || model.nv != self.nv || model.nu() != self.nu || model.name != self.model_name {
            return Err(ControlError::Step(format!("the model '{}' is not the one this controller was built for ('{}')", model.name, self.model_name)));
        }
        if self.level_rows.is_empty() {
            return Err(ControlError::Stack("no stack set (call set_stack)".into()));
        }
        model.check_configuration(q)?;
        check_vector("v", v, model.nv)?;
        let nfeet = self.feet.len();
        if nfeet < 32 && support.0 >> nfeet != 0 {
            return Err(ControlError::Step(format!("support {:#b} names a foot beyond the {nfeet} feet", support.0)));
        }
        if self.tasks_dirty {
            for &(t, ref rows) in &self.task_rows {
                let task = &self.tasks[t];
                task.validate(model)?;
                if task.dim() != rows.len() {
                    return Err(ControlError::Task { task: task.name.clone(), message: "its dimension changed after set_stack".into() });
                }
            }
            self.tasks_dirty = false;
        }
        Ok(())
    }

    /// Rows that eq. (12) fixes (QP): 6-D tasks at the origin of a support foot.
    pub(super) fn mark_implied_rows(&mut self, support: Support) {
        for &(t, ref rows) in &self.task_rows {
            let implied = match &self.tasks[t].kind {
                TaskKind::Frame { body, body_from_frame, .. } => {
                    *body_from_frame == Transform::IDENTITY
                        && self.feet.iter().enumerate().any(|(f, foot)| foot.body == *body && support.contains(f))
                }
                _ => false,
            };
            for r in rows.clone() {
                self.ws.implied[r] = implied;
            }
        }
    }

    /// τ, forces, q̈ and errors from the last solved level (or the fallback).
    pub(super) fn finish(&mut self, model: &Model, q: &[f64], v: &[f64], nc: usize, solved: usize, operational_ok: bool) {
        let _ = v;
        let nlevels = self.level_rows.len();
        let nu = self.nu;
        let out = &mut self.output;
        out.forces.iter_mut().for_each(|f| *f = Vector3::zeros());
        if solved > 0 {
            out.status = if solved == nlevels { ControlStatus::Ok } else { ControlStatus::Degraded { failed_level: solved + 1 } };
            for i in 0..nu {
                out.tau[i] = self.ws.sol[i];
            }
            for (c, &p) in self.ws.active_points.iter().enumerate() {
                out.forces[p] = Vector3::new(self.ws.sol[nu + 3 * c], self.ws.sol[nu + 3 * c + 1], self.ws.sol[nu + 3 * c + 2]);
            }
            self.last_good_tau.copy_from_slice(&out.tau);
            self.has_last_good_tau = true;
        } else {
            let hold = self.settings.fallback == Fallback::HoldLastTorques && self.has_last_good_tau;
            out.status = ControlStatus::Fallback { used_last_torques: hold };
            if hold {
                out.tau.copy_from_slice(&self.last_good_tau);
            } else {
                gravity_forces(model, &mut self.data, q);
                for (a, entries) in self.actuation.columns.iter().enumerate() {
                    let (num, den) = entries.iter().fold((0.0, 0.0), |(n, d), &(dof, g)| (n + g * self.data.gravity_forces[dof], d + g * g));
                    out.tau[a] = if den > 0.0 { num / den } else { 0.0 };
                }
            }
            for a in 0..nu {
                out.tau[a] = out.tau[a].clamp(self.actuation.lower[a], self.actuation.upper[a]);
                if !out.tau[a].is_finite() {
                    out.tau[a] = 0.0;
                }
            }
            self.ws.sol.fill(0.0);
            self.ws.sol.rows_mut(0, nu).copy_from_slice(&out.tau);
        }
        // q̈ from eq. (2), errors e = ṙ_c − (A q̈ + Ȧq̇) (eq. 14).
        let accelerations = self.uses_accelerations();
        let ws = &mut self.ws;
        let nv = self.nv;
        let have_x = operational_ok && !accelerations;
        let nc_used = if solved > 0 { nc } else { 0 };
        if have_x {
            let ncols = nu + 3 * nc;
            for i in 0..nv {
                let mut s = -ws.x[(i, ncols)];
                for c in 0..nu + 3 * nc_used {
                    s += ws.x[(i, c)] * ws.sol[c];
                }
                ws.qdd[i] = s;
            }
        } else if accelerations && solved > 0 {
            // The QP's own q̈ (set by solve_qp_level).
        } else {
            // H⁻¹(S_aᵀτ − (Cq̇+G)) if H factors, else zero.
            if ws.chol.factor(&self.data.mass_matrix) {
                for i in 0..nv {
                    ws.qdd[i] = -self.data.nonlinear_effects[i];
                }
                for (a, entries) in self.actuation.columns.iter().enumerate() {
                    for &(d, g) in entries {
                        ws.qdd[d] += g * ws.sol[a];
                    }
                }
                ws.chol.solve_in_place(ws.qdd.as_mut_slice());
            } else {
                ws.qdd.fill(0.0);
            }
        }
        let out = &mut self.output;
        out.qacc.copy_from_slice(ws.qdd.as_slice());
        for r in 0..ws.a_t.nrows() {
            let mut acc = ws.bias[r];
            for c in 0..nv {
                acc += ws.a_t[(r, c)] * ws.qdd[c];
            }
            out.task_errors[r] = ws.rate[r] - acc;
        }
        let _ = nlevels;
    }
}
