//! The joint-range rows (`ControllerSettings::joint_limits`, `src/control/joint_limits.rs`):
//! a pose target beyond an elbow's stop, followed by the controller's own q̈ (a
//! kinematic rollout of its plan, no simulator), crosses the stop without the
//! rows and stays inside the range with them, in both formulations and on both
//! solvers; far from every limit the rows change nothing.

use ptsc::control::presets::{crouched_stance, hold_current_pose, humanoid_controller, HumanoidGains, HumanoidStack};
use ptsc::control::{ControlStatus, ControllerSettings, Formulation, JointLimitRows, SolverBackend, Support, TaskKind};
use ptsc::model::Model;

use crate::support::humanoid;

const CONFIGS: [(Formulation, SolverBackend); 3] =
    [(Formulation::Conic, SolverBackend::Dense), (Formulation::Conic, SolverBackend::Clarabel), (Formulation::Qp, SolverBackend::Clarabel)];

/// The right elbow's qpos index and range.
fn elbow(model: &Model) -> (usize, f64, f64) {
    let joint = &model.bodies[model.joint_body("right_elbow").unwrap()].joint;
    let (lo, hi) = joint.range.unwrap();
    (joint.idx_q, lo, hi)
}

/// Follows the planned q̈ for `steps` control periods of `h` from the crouched
/// stance with the right elbow's pose target at `target`; returns the elbow's
/// smallest angle and the first step's q̈.
fn rollout(model: &Model, settings: ControllerSettings, target: f64, steps: usize, h: f64) -> (f64, Vec<f64>) {
    let mut q = crouched_stance(model, 0.6).unwrap();
    let (i, _, _) = elbow(model);
    // Both elbows off their stops (qpos0 has them straight, at the lower end).
    q[i] = 0.4;
    q[model.bodies[model.joint_body("left_elbow").unwrap()].joint.idx_q] = 0.4;
    let mut v = vec![0.0; model.nv];
    let gains = HumanoidGains::default();
    let (mut ctrl, ids) = humanoid_controller(model, settings, &q, &gains, HumanoidStack::Balance).unwrap();
    hold_current_pose(model, &mut ctrl, &ids, &q, None).unwrap();
    if let TaskKind::Pose { target_q, .. } = &mut ctrl.task_mut(ids.pose).unwrap().kind {
        target_q[i] = target;
    }
    let mut lowest = q[i];
    let mut first = Vec::new();
    for k in 0..steps {
        let out = ctrl.step(model, &q, &v, Support::all(2)).unwrap();
        assert_eq!(out.status, ControlStatus::Ok, "step {k}: {:?}", out.levels);
        let a = out.qacc.clone();
        if k == 0 {
            first = a.clone();
        }
        // Semi-implicit Euler on the plan: q̇ += h q̈, q ⊕= h q̇.
        for (x, y) in v.iter_mut().zip(&a) {
            *x += h * y;
        }
        let q0 = q.clone();
        model.integrate(&q0, &v, h, &mut q);
        lowest = lowest.min(q[i]);
    }
    (lowest, first)
}

/// The rows stop the joint `MARGIN` inside its range (the default margin is 0).
const MARGIN: f64 = 0.05;

fn settings(form: Formulation, solver: SolverBackend, rows: JointLimitRows) -> ControllerSettings {
    ControllerSettings { formulation: form, solver, joint_limits: rows, joint_limit_margin: MARGIN, ..ControllerSettings::default() }
}

#[test]
fn a_target_beyond_the_stop_is_followed_to_the_margin_only() {
    let model = humanoid();
    let (_, lo, _) = elbow(&model);
    let margin = MARGIN;
    for (form, solver) in CONFIGS {
        let (off, _) = rollout(&model, settings(form, solver, JointLimitRows::Off), -0.8, 120, 0.005);
        let (on, _) = rollout(&model, settings(form, solver, JointLimitRows::On), -0.8, 120, 0.005);
        assert!(off < lo - 0.2, "{form:?} {solver:?}: without the rows the plan crosses the stop ({off} vs {lo})");
        assert!(on > lo, "{form:?} {solver:?}: with the rows it stays inside the range ({on} vs {lo})");
        assert!(on < lo + 2.0 * margin, "{form:?} {solver:?}: and it gets near the margin ({on})");
    }
}

#[test]
fn the_rows_change_nothing_far_from_the_limits() {
    let model = humanoid();
    for (form, solver) in CONFIGS {
        let (_, off) = rollout(&model, settings(form, solver, JointLimitRows::Off), 0.5, 1, 0.005);
        let (_, on) = rollout(&model, settings(form, solver, JointLimitRows::On), 0.5, 1, 0.005);
        let diff = off.iter().zip(&on).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let scale = off.iter().map(|a| a.abs()).fold(1.0, f64::max);
        assert!(diff < 1e-4 * scale, "{form:?} {solver:?}: q̈ differs by {diff} (scale {scale})");
    }
}

#[test]
fn conic_and_qp_stop_the_joint_alike() {
    let model = humanoid();
    let (conic, _) = rollout(&model, settings(Formulation::Conic, SolverBackend::Dense, JointLimitRows::On), -0.8, 120, 0.005);
    let (qp, _) = rollout(&model, settings(Formulation::Qp, SolverBackend::Clarabel, JointLimitRows::On), -0.8, 120, 0.005);
    assert!((conic - qp).abs() < 0.01, "conic {conic} vs QP {qp}");
}

#[test]
fn bad_joint_limit_settings_are_refused() {
    let model = humanoid();
    let q = crouched_stance(&model, 0.6).unwrap();
    for s in [
        ControllerSettings { joint_limit_margin: -0.1, ..ControllerSettings::default() },
        ControllerSettings { joint_limit_deceleration: 0.0, ..ControllerSettings::default() },
        ControllerSettings { joint_limit_horizon: f64::NAN, ..ControllerSettings::default() },
    ] {
        assert!(humanoid_controller(&model, s, &q, &HumanoidGains::default(), HumanoidStack::Balance).is_err());
    }
}
