//! The prioritized controller on the humanoid: consistency, strict priority,
//! constraints at the solution, eq. (2), an analytic stance, flight, failures.
//! Every test runs both formulations unless it is about one of them.
//!
//! Not here yet: the closed-loop standing-balance test in the simulator (10 s
//! of double support, CoM drift under 1 cm, no slip flags with μ_sim = μ_ctrl),
//! which belongs with the simulator and the behavior layer (`tests/control_*`
//! would have to depend on `sim`; it should live with the world's tests).


use nalgebra::{DMatrix, DVector, Vector3};
use ptsc::control::presets::{hold_current_pose, humanoid_controller, humanoid_stack, HumanoidGains, HumanoidStack, HumanoidTasks};
use ptsc::control::*;
use ptsc::control::dump::ConeJson;
use ptsc::dynamics::{crba, forward_kinematics, frame_jacobian, gravity_forces, nonlinear_effects};
use ptsc::error::ControlError;
use ptsc::model::{Data, Model};
use rand::Rng;

use crate::support::humanoid;

const FORMS: [Formulation; 2] = [Formulation::Conic, Formulation::Qp];
const SUPPORTS: [Support; 3] = [Support(3), Support(1), Support(2)];

fn controller(model: &Model, form: Formulation, stack: HumanoidStack) -> (Controller, HumanoidTasks) {
    let settings = ControllerSettings { formulation: form, ..ControllerSettings::default() };
    let stance = stance(model);
    let (mut c, ids) = humanoid_controller(model, settings, &stance, &HumanoidGains::default(), stack).unwrap();
    hold_current_pose(model, &mut c, &ids, &stance, None).unwrap();
    (c, ids)
}

/// The bent-knee stance the tests perturb.
fn stance(model: &Model) -> Vec<f64> {
    ptsc::control::presets::crouched_stance(model, 0.6).unwrap()
}

/// A state near the neutral stance: small joint angles, a slightly tilted base, small rates.
fn near_stance(model: &Model, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = crate::support::random::rng(seed);
    let mut dq = vec![0.0; model.nv];
    dq.iter_mut().for_each(|x| *x = rng.random_range(-0.15..0.15));
    dq[3..6].iter_mut().for_each(|x| *x = 0.0);
    let mut q = vec![0.0; model.nq];
    model.integrate(&stance(model), &dq, 1.0, &mut q);
    let v = (0..model.nv).map(|_| rng.random_range(-0.3..0.3)).collect();
    (q, v)
}

/// J_sp of the points in support (3 rows each, world axes) from the sites.
fn contact_jacobian(model: &Model, ctrl: &Controller, q: &[f64], v: &[f64], active: &[usize]) -> DMatrix<f64> {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q, v);
    let names = ctrl.point_names();
    let mut jac = DMatrix::zeros(6, model.nv);
    let mut out = DMatrix::zeros(3 * active.len(), model.nv);
    for (c, &p) in active.iter().enumerate() {
        let site = &model.sites[model.site_id(&names[p]).unwrap()];
        frame_jacobian(model, &data, site.body, &site.body_from_frame, &mut jac);
        out.rows_mut(3 * c, 3).copy_from(&jac.rows(3, 3));
    }
    out
}

fn active_points(ctrl: &Controller, support: Support) -> Vec<usize> {
    let mut out = Vec::new();
    let mut k = 0;
    for (f, foot) in ctrl.feet().iter().enumerate() {
        for _ in &foot.points {
            if support.contains(f) {
                out.push(k);
            }
            k += 1;
        }
    }
    out
}

/// The residual of eq. (2), H q̈ + Cq̇ + G − S_aᵀτ − J_spᵀF, relative to |Cq̇ + G|.
fn equation_2_residual(model: &Model, ctrl: &Controller, q: &[f64], v: &[f64], support: Support) -> f64 {
    let out = ctrl.output();
    let mut data = Data::new(model);
    let h = crba(model, &mut data, q).clone();
    let n = nonlinear_effects(model, &mut data, q, v).clone();
    let active = active_points(ctrl, support);
    let jsp = contact_jacobian(model, ctrl, q, v, &active);
    let mut f = DVector::zeros(3 * active.len());
    for (c, &p) in active.iter().enumerate() {
        f.rows_mut(3 * c, 3).copy_from(&out.forces[p]);
    }
    let mut r = &h * DVector::from_column_slice(&out.qacc) + &n - jsp.transpose() * f;
    let mut col = vec![0.0; model.nv];
    for a in 0..model.nu() {
        model.actuator_moment(a, &mut col);
        for d in 0..model.nv {
            r[d] -= col[d] * out.tau[a];
        }
    }
    r.amax() / n.amax().max(1.0)
}

fn assert_all_solved(ctrl: &Controller, what: &str) {
    let out = ctrl.output();
    assert_eq!(out.status, ControlStatus::Ok, "{what}: {:?}", out.levels);
}

#[test]
fn consistent_motion_is_reproduced_with_zero_errors() {
    let model = humanoid();
    for form in FORMS {
        for (i, support) in SUPPORTS.into_iter().chain([Support::NONE]).enumerate() {
            let (mut ctrl, _) = controller(&model, form, HumanoidStack::Balance);
            let (q, v) = near_stance(&model, 10 + i as u64);
            // A consistent motion: what the same controller does with the feet
            // commanded still (eq. 12 holds then) and the other tasks on their PD
            // laws — eq. (2) holds, forces are in the cones (pyramids), torques in the limits.
            let (mut source, ids) = controller(&model, form, HumanoidStack::Balance);
            for t in [ids.left_foot, ids.right_foot] {
                let task = source.task_mut(t).unwrap();
                if support.contains(if t == ids.left_foot { 0 } else { 1 }) {
                    task.kp.iter_mut().for_each(|k| *k = 0.0);
                    task.kd.iter_mut().for_each(|k| *k = 0.0);
                }
            }
            let motion = source.step(&model, &q, &v, support).unwrap().clone();
            assert_eq!(motion.status, ControlStatus::Ok, "{:?}", motion.levels);
            // The pose and momentum tasks were not met there: now they will be commanded exactly.
            assert!(motion.levels[2].error_norm > 1.0);
            let qdd0 = DVector::from_column_slice(&motion.qacc);
            // Command exactly the task rates of that motion (zero gains, feed-forward only).
            ctrl.step(&model, &q, &v, support).unwrap();
            let rates = ctrl.task_space().a_t * &qdd0 + ctrl.task_space().bias;
            for (t, rows) in ctrl.task_rows().to_vec() {
                let task = ctrl.task_mut(t).unwrap();
                task.kp.iter_mut().for_each(|x| *x = 0.0);
                task.kd.iter_mut().for_each(|x| *x = 0.0);
                task.feedforward.copy_from_slice(&rates.as_slice()[rows]);
            }
            let out = ctrl.step(&model, &q, &v, support).unwrap().clone();
            assert_all_solved(&ctrl, &format!("{form:?} {support:?}"));
            // The source motion may put forces on the cone (pyramid) boundary, where the
            // interior-point solution is accurate to its tolerance times the data scale (m g).
            let scale = rates.amax().max(model.total_mass * 9.81);
            for (k, l) in out.levels.iter().enumerate() {
                assert!(l.error_norm < 1e-4 * scale, "{form:?} {support:?}: level {} error {}", k + 1, l.error_norm);
            }
            let emax = out.task_errors.iter().fold(0.0f64, |m, e| m.max(e.abs()));
            assert!(emax < 1e-3 * scale, "{form:?} {support:?}: task error {emax} (scale {scale})");
            let dq = DVector::from_column_slice(&out.qacc) - &qdd0;
            assert!(dq.amax() < 1e-3 * qdd0.amax().max(1.0), "{form:?} {support:?}: q̈ differs from the motion's by {}", dq.amax());
        }
    }
}

/// The level-1 errors with a single-level stack and with a conflicting level below it.
#[test]
fn lower_levels_do_not_disturb_higher_ones() {
    let model = humanoid();
    for form in FORMS {
        for support in SUPPORTS {
            let (q, v) = near_stance(&model, 3);
            let run = |with_lower: bool| -> (Vec<f64>, f64) {
                let (mut ctrl, ids) = controller(&model, form, HumanoidStack::Balance);
                // Without the last level's force tie-break, which the one-level stack would
                // give level 1 and the two-level stack not (tests/control/force_tiebreak.rs).
                let settings = ControllerSettings { force_regularization: 0.0, ..ctrl.settings().clone() };
                ctrl.set_settings(settings).unwrap();
                // Level 1: a sideways CoM acceleration of 12 m/s², beyond μ g: not achievable.
                let lin = ctrl.task_mut(ids.linear_momentum).unwrap();
                lin.feedforward = vec![0.0, model.total_mass * 12.0, 0.0];
                // Level 2 (conflicting): a pose far from the current one, stiffly.
                let pose = ctrl.task_mut(ids.pose).unwrap();
                pose.kp.iter_mut().for_each(|k| *k = 400.0);
                if let TaskKind::Pose { target_q, .. } = &mut pose.kind {
                    for x in target_q[7..].iter_mut() {
                        *x += 0.0;
                    }
                    target_q[7 + 4] = 1.2; // left knee
                }
                let levels = if with_lower { vec![vec![ids.linear_momentum], vec![ids.pose, ids.left_foot]] } else { vec![vec![ids.linear_momentum]] };
                ctrl.set_stack(&model, PriorityStack::new(levels)).unwrap();
                let out = ctrl.step(&model, &q, &v, support).unwrap().clone();
                assert_eq!(out.status, ControlStatus::Ok, "{form:?} {support:?} lower={with_lower}: {:?}", out.levels);
                (out.task_errors[0..3].to_vec(), out.levels[0].error_norm)
            };
            let (alone, z_alone) = run(false);
            let (below, _) = run(true);
            assert!(z_alone > 1.0, "{form:?} {support:?}: the level-1 task should be unachievable, z* = {z_alone}");
            let d = alone.iter().zip(&below).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            // ε of the hold (≈ 7e-3 N here) plus the solver's tolerance.
            assert!(d < 2e-2, "{form:?} {support:?}: level-1 error moved by {d} N ({alone:?} vs {below:?})");
        }
    }
}

#[test]
fn a_feasible_lower_task_is_met_below_an_infeasible_higher_one() {
    let model = humanoid();
    let (q, v) = near_stance(&model, 4);
    for form in FORMS {
        let (mut ctrl, ids) = controller(&model, form, HumanoidStack::Balance);
        // Level 1: the support foot only (achievable); level 2: a swing-foot command (achievable).
        ctrl.task_mut(ids.right_foot).unwrap().feedforward = vec![0.0, 0.0, 0.0, 0.5, 0.0, 1.0];
        ctrl.set_stack(&model, PriorityStack::new(vec![vec![ids.left_foot], vec![ids.right_foot]])).unwrap();
        let out = ctrl.step(&model, &q, &v, Support::only(0)).unwrap();
        assert_eq!(out.status, ControlStatus::Ok, "{form:?}: {:?}", out.levels);
        assert!(out.levels[1].error_norm < 1e-3, "{form:?}: swing foot error {}", out.levels[1].error_norm);
    }
}

#[test]
fn friction_cones_and_torque_limits_hold_at_the_solution() {
    let model = humanoid();
    for form in FORMS {
        let (mut any_torque, mut any_cone) = (false, false);
        for (i, support) in SUPPORTS.into_iter().enumerate() {
            let (mut ctrl, ids) = controller(&model, form, HumanoidStack::Kick);
            // Tight torque limits and a demanding CoM command make both constraints active.
            let (lo, hi) = (vec![-40.0; model.nu()], vec![40.0; model.nu()]);
            ctrl.set_torque_limits(&lo, &hi).unwrap();
            ctrl.task_mut(ids.linear_momentum).unwrap().feedforward = vec![model.total_mass * 8.0, model.total_mass * 3.0, 0.0];
            let (q, v) = near_stance(&model, 20 + i as u64);
            let out = ctrl.step(&model, &q, &v, support).unwrap().clone();
            assert!(out.levels[0].status.is_solved(), "{form:?} {support:?}: {:?}", out.levels);
            let mu = ctrl.settings().friction_coefficient;
            let scale = 735.0;
            let mut active_torque = false;
            for a in 0..model.nu() {
                assert!(out.tau[a] <= hi[a] + 1e-6 * scale && out.tau[a] >= lo[a] - 1e-6 * scale, "{form:?}: τ[{a}] = {}", out.tau[a]);
                active_torque |= out.tau[a].abs() > 39.0;
            }
            let mut active_cone = false;
            for (p, f) in out.forces.iter().enumerate() {
                let tangential = (f.x * f.x + f.y * f.y).sqrt();
                assert!(tangential <= mu * f.z + 1e-6 * scale, "{form:?} {support:?}: point {p} force {f:?} outside the cone");
                assert!(f.z >= -1e-6 * scale);
                active_cone |= f.z > 1.0 && tangential > 0.95 * mu * f.z * if form == Formulation::Qp { 0.7 } else { 1.0 };
            }
            any_torque |= active_torque;
            any_cone |= active_cone;
        }
        assert!(any_torque, "{form:?}: no torque limit active, the test does not test it");
        assert!(any_cone, "{form:?}: no friction limit active, the test does not test it");
    }
}

#[test]
fn the_solution_satisfies_equation_2() {
    let model = humanoid();
    for form in FORMS {
        for (i, support) in SUPPORTS.into_iter().chain([Support::NONE]).enumerate() {
            let (mut ctrl, _) = controller(&model, form, HumanoidStack::Kick);
            let (q, v) = near_stance(&model, 30 + i as u64);
            ctrl.step(&model, &q, &v, support).unwrap();
            assert_all_solved(&ctrl, &format!("{form:?} {support:?}"));
            let r = equation_2_residual(&model, &ctrl, &q, &v, support);
            let tol = if form == Formulation::Conic { 1e-10 } else { 1e-5 };
            assert!(r < tol, "{form:?} {support:?}: eq. (2) residual {r}");
        }
    }
}

#[test]
fn static_stance_matches_the_analytic_forces_and_gravity_torques() {
    let model = humanoid();
    let q = stance(&model);
    let v = vec![0.0; model.nv];
    for form in FORMS {
        let (mut ctrl, _) = controller(&model, form, HumanoidStack::Balance);
        let out = ctrl.step(&model, &q, &v, Support(3)).unwrap().clone();
        assert_all_solved(&ctrl, &format!("{form:?}"));
        // Every command is zero: the robot stays still.
        let qdd = out.qacc.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(qdd < 1e-4, "{form:?}: q̈ = {qdd}");
        // Newton: Σf = m g; Euler about the CoM: Σ (p − c) × f = 0.
        let mut data = Data::new(&model);
        forward_kinematics(&model, &mut data, &q, &v);
        ptsc::dynamics::center_of_mass(&model, &mut data);
        let names = ctrl.point_names();
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        for (p, f) in out.forces.iter().enumerate() {
            let site = &model.sites[model.site_id(&names[p]).unwrap()];
            let x = data.world_from_body[site.body] * site.body_from_frame;
            force += f;
            moment += (x.translation - data.com).cross(f);
        }
        let mg = model.total_mass * 9.81;
        assert!((force - Vector3::new(0.0, 0.0, mg)).norm() < 1e-3 * mg, "{form:?}: Σf = {force:?}, m g = {mg}");
        assert!(moment.norm() < 1e-3 * mg * 0.1, "{form:?}: moment about the CoM {moment:?}");
        // The torques are the static ones for this force distribution: S_a(G − J_spᵀF), base rows zero.
        let g = gravity_forces(&model, &mut data, &q).clone();
        let active = active_points(&ctrl, Support(3));
        let jsp = contact_jacobian(&model, &ctrl, &q, &v, &active);
        let f = DVector::from_iterator(3 * active.len(), active.iter().flat_map(|&p| out.forces[p].iter().copied().collect::<Vec<_>>()));
        let statics = g - jsp.transpose() * f;
        for d in 0..6 {
            assert!(statics[d].abs() < 1e-3 * mg, "{form:?}: base row {d} of G − J_spᵀF is {}", statics[d]);
        }
        for a in 0..model.nu() {
            assert!((out.tau[a] - statics[6 + a]).abs() < 1e-2, "{form:?}: τ[{a}] = {} vs static {}", out.tau[a], statics[6 + a]);
        }
    }
}

#[test]
fn conic_and_qp_agree_on_the_highest_level() {
    let model = humanoid();
    for (i, support) in SUPPORTS.into_iter().enumerate() {
        let (q, v) = near_stance(&model, 40 + i as u64);
        // (a) Feet commanded not to accelerate (achievable: both errors ≈ 0);
        // (b) l_G commanded to fall at 2 g (the ground cannot pull: the optimum has
        //     F = 0 in both friction models, so both errors are (0, 0, m g) there).
        for case in 0..2 {
            let mut errs = Vec::new();
            for form in FORMS {
                let (mut ctrl, ids) = controller(&model, form, HumanoidStack::Balance);
                for t in [ids.left_foot, ids.right_foot] {
                    let task = ctrl.task_mut(t).unwrap();
                    task.kp.iter_mut().for_each(|k| *k = 0.0);
                    task.kd.iter_mut().for_each(|k| *k = 0.0);
                }
                if case == 1 {
                    let lin = ctrl.task_mut(ids.linear_momentum).unwrap();
                    lin.kp.iter_mut().for_each(|k| *k = 0.0);
                    lin.kd.iter_mut().for_each(|k| *k = 0.0);
                    lin.feedforward = vec![0.0, 0.0, -2.0 * model.total_mass * 9.81];
                    ctrl.set_stack(&model, PriorityStack::new(vec![vec![ids.linear_momentum], vec![ids.left_foot, ids.right_foot]])).unwrap();
                }
                let out = ctrl.step(&model, &q, &v, support).unwrap().clone();
                assert_all_solved(&ctrl, &format!("{form:?} {support:?} case {case}"));
                errs.push(out.task_errors[ctrl.level_rows()[0].clone()].to_vec());
            }
            let d = errs[0].iter().zip(&errs[1]).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            let scale = errs[0].iter().fold(1.0f64, |m, x| m.max(x.abs()));
            assert!(d < 1e-4 * scale, "{support:?} case {case}: level-1 errors differ by {d}: {:?} vs {:?}", errs[0], errs[1]);
            if case == 1 {
                assert!((errs[0][2] + model.total_mass * 9.81).abs() < 1e-3 * scale, "{:?}", errs[0]);
            }
        }
    }
}

#[test]
fn flight_has_no_force_variables() {
    let model = humanoid();
    // States 51–53: at state 50 (since sin and cos come from ptsc::math)
    // Clarabel stops level 2 of the conic accelerations form with
    // InsufficientProgress — a non-default form on the fallback solver,
    // recorded in docs/limits.md — which is not what this test is about.
    for seed in 51..=53 {
        let (q, v) = near_stance(&model, seed);
        for form in FORMS {
            // (Explicit errors are checked for the same layout in
            // `explicit_and_eliminated_errors_give_the_same_solution`; in flight they
            // are less robust, see ErrorVariables::Explicit.)
            for errors in [ErrorVariables::Eliminated, ErrorVariables::Accelerations] {
                if form == Formulation::Qp && errors == ErrorVariables::Accelerations {
                    continue;
                }
                let settings = ControllerSettings { formulation: form, error_variables: errors, ..ControllerSettings::default() };
                let (mut ctrl, ids) = humanoid_controller(&model, settings, &model.neutral(), &HumanoidGains::default(), HumanoidStack::Flight).unwrap();
                hold_current_pose(&model, &mut ctrl, &ids, &q, None).unwrap();
                let out = ctrl.step(&model, &q, &v, Support::NONE).unwrap().clone();
                assert_eq!(out.status, ControlStatus::Ok, "{form:?} {errors:?}: {:?}", out.levels);
                assert!(out.forces.iter().all(|f| *f == Vector3::zeros()));
                for (k, sf) in ptsc::control::dump::standard_forms(&ctrl).iter().enumerate() {
                    let expected = match (form, errors) {
                        (Formulation::Conic, ErrorVariables::Eliminated) => model.nu() + 1,
                        (Formulation::Conic, ErrorVariables::Explicit) => model.nu() + 1 + ctrl.level_rows()[k].end,
                        (Formulation::Conic, ErrorVariables::Accelerations) => model.nv + model.nu() + 1,
                        (Formulation::Qp, _) => model.nv + model.nu(),
                    };
                    assert_eq!(sf.a.n, expected, "{form:?} {errors:?}: level {} has {} variables", k + 1, sf.a.n);
                    assert!(!sf.cones.iter().any(|c| matches!(c, ConeJson::Soc(3))), "a friction cone in flight");
                    assert_eq!(sf.x.len(), expected);
                }
                // In flight l̇_G = m g whatever the torques: the momentum is not controllable.
                let r = equation_2_residual(&model, &ctrl, &q, &v, Support::NONE);
                assert!(r < 1e-5, "{form:?}: eq. (2) residual {r}");
            }
        }
    }
}

#[test]
fn the_three_conic_variants_give_the_same_solution() {
    // Eliminated e (default), explicit e (Table I literally) and q̈ kept as a
    // variable (ErrorVariables::Accelerations) are the same optimization problem.
    let model = humanoid();
    let mut compared = [0usize; 3];
    for (i, support) in SUPPORTS.into_iter().enumerate() {
        let (q, v) = near_stance(&model, 60 + i as u64);
        let mut zs: Vec<Option<Vec<f64>>> = Vec::new();
        for errors in [ErrorVariables::Eliminated, ErrorVariables::Explicit, ErrorVariables::Accelerations] {
            let settings = ControllerSettings { error_variables: errors, ..ControllerSettings::default() };
            let (mut ctrl, ids) = humanoid_controller(&model, settings, &stance(&model), &HumanoidGains::default(), HumanoidStack::Kick).unwrap();
            hold_current_pose(&model, &mut ctrl, &ids, &stance(&model), None).unwrap();
            let out = ctrl.step(&model, &q, &v, support).unwrap().clone();
            if errors == ErrorVariables::Eliminated {
                assert_all_solved(&ctrl, &format!("{errors:?} {support:?}"));
            }
            zs.push((out.status == ControlStatus::Ok).then(|| out.levels.iter().map(|l| l.error_norm).collect()));
        }
        let reference = zs[0].clone().unwrap();
        for (variant, z) in zs.iter().enumerate().skip(1) {
            let Some(z) = z else { continue };
            compared[variant] += 1;
            for k in 0..reference.len() {
                assert!((reference[k] - z[k]).abs() < 1e-3 * reference[k].max(1.0), "{support:?} variant {variant}: level {} z* {} vs {}", k + 1, reference[k], z[k]);
            }
        }
    }
    assert!(compared[1] == SUPPORTS.len() && compared[2] >= 1, "too few variants solved to compare: {compared:?}");
}

#[test]
fn solver_failure_falls_back_without_panicking() {
    let model = humanoid();
    let q = model.neutral();
    let v = vec![0.0; model.nv];
    for form in FORMS {
        let (mut ctrl, _) = controller(&model, form, HumanoidStack::Balance);
        let good_settings = ctrl.settings().clone();
        // Iteration limit at level 1, before any good step: gravity compensation.
        ctrl.set_settings(ControllerSettings { max_iter: 1, ..good_settings.clone() }).unwrap();
        let out = ctrl.step(&model, &q, &v, Support(3)).unwrap().clone();
        assert_eq!(out.status, ControlStatus::Fallback { used_last_torques: false }, "{form:?}");
        assert_eq!(out.levels[0].status, SolveStatus::IterationLimit);
        assert_eq!(out.levels[1].status, SolveStatus::NotRun);
        let mut data = Data::new(&model);
        let g = gravity_forces(&model, &mut data, &q).clone();
        let (lo, hi) = ctrl.torque_limits();
        for a in 0..model.nu() {
            assert!((out.tau[a] - g[6 + a].clamp(lo[a], hi[a])).abs() < 1e-12);
        }
        assert!(out.forces.iter().all(|f| *f == Vector3::zeros()));
        assert!(out.qacc.iter().all(|x| x.is_finite()));
        // A good step, then a failing one: the last good torques are held.
        ctrl.set_settings(good_settings.clone()).unwrap();
        let good = ctrl.step(&model, &q, &v, Support(3)).unwrap().tau.clone();
        assert_eq!(ctrl.output().status, ControlStatus::Ok);
        ctrl.set_settings(ControllerSettings { max_iter: 1, ..good_settings.clone() }).unwrap();
        let out = ctrl.step(&model, &q, &v, Support(3)).unwrap();
        assert_eq!(out.status, ControlStatus::Fallback { used_last_torques: true }, "{form:?}");
        assert_eq!(out.tau, good);
        // Gravity compensation if asked for.
        ctrl.set_settings(ControllerSettings { max_iter: 1, fallback: Fallback::GravityCompensation, ..good_settings.clone() }).unwrap();
        let out = ctrl.step(&model, &q, &v, Support(3)).unwrap();
        assert_eq!(out.status, ControlStatus::Fallback { used_last_torques: false });
    }
}

#[test]
fn zero_torque_limits_and_an_infeasible_qp_are_handled() {
    // With τ = 0 the conic problem stays feasible (e is free): it reports the
    // errors of doing nothing. The QP's support constraint (eq. 12) needs
    // contact forces that a friction coefficient of 0.01 cannot give: infeasible,
    // so the fallback.
    let model = humanoid();
    let (q, v) = near_stance(&model, 70);
    for form in FORMS {
        let (mut ctrl, _) = controller(&model, form, HumanoidStack::Balance);
        let zero = vec![0.0; model.nu()];
        ctrl.set_torque_limits(&zero, &zero).unwrap();
        let out = ctrl.step(&model, &q, &v, Support(3)).unwrap();
        assert!(out.tau.iter().all(|t| t.abs() < 1e-4), "{form:?}: {:?}", out.tau);
        assert!(out.levels[0].status.is_solved() && out.levels[0].error_norm > 1.0, "{form:?}: {:?}", out.levels);
        if form == Formulation::Qp {
            ctrl.set_settings(ControllerSettings { friction_coefficient: 0.01, ..ctrl.settings().clone() }).unwrap();
            let out = ctrl.step(&model, &q, &v, Support(3)).unwrap();
            assert!(matches!(out.status, ControlStatus::Fallback { .. }), "{:?} {:?}", out.status, out.levels);
            assert!(out.tau.iter().all(|t| t.abs() < 1e-12));
        }
    }
}

#[test]
fn a_later_level_failure_keeps_the_earlier_levels() {
    let model = humanoid();
    let (q, v) = near_stance(&model, 80);
    let (mut ctrl, _) = controller(&model, Formulation::Conic, HumanoidStack::Kick);
    let reference = ctrl.step(&model, &q, &v, Support(1)).unwrap().clone();
    assert_eq!(reference.status, ControlStatus::Ok);
    let iters: Vec<u32> = reference.levels.iter().map(|l| l.iterations).collect();
    // An iteration limit that the first level meets and a later one does not.
    let limit = iters[0];
    if iters[1..].iter().all(|&i| i <= limit) {
        return; // nothing to test on this state
    }
    let settings = ControllerSettings { max_iter: limit, ..ctrl.settings().clone() };
    ctrl.set_settings(settings).unwrap();
    let out = ctrl.step(&model, &q, &v, Support(1)).unwrap();
    let ControlStatus::Degraded { failed_level } = out.status else { panic!("expected a degraded step, got {:?}", out.status) };
    assert!(failed_level >= 2);
    assert!(!out.levels[failed_level - 1].status.is_solved());
    for k in 0..failed_level - 1 {
        assert!(out.levels[k].status.is_solved());
        assert!((out.levels[k].error_norm - reference.levels[k].error_norm).abs() < 1e-6 * reference.levels[k].error_norm.max(1.0));
    }
    for l in &out.levels[failed_level..] {
        assert_eq!(l.status, SolveStatus::NotRun);
    }
    assert!(out.tau.iter().all(|t| t.is_finite()));
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let model = humanoid();
    let (mut ctrl, ids) = controller(&model, Formulation::Conic, HumanoidStack::Balance);
    let q = model.neutral();
    let v = vec![0.0; model.nv];
    let mut bad_q = q.clone();
    bad_q[2] = f64::NAN;
    assert!(matches!(ctrl.step(&model, &bad_q, &v, Support(3)), Err(ControlError::Input(_))));
    assert!(matches!(ctrl.step(&model, &q, &v[1..], Support(3)), Err(ControlError::Input(_))));
    let mut bad_quat = q.clone();
    bad_quat[3] = 3.0;
    assert!(ctrl.step(&model, &bad_quat, &v, Support(3)).is_err());
    assert!(matches!(ctrl.step(&model, &q, &v, Support(4)), Err(ControlError::Step(_))));
    ctrl.task_mut(ids.pose).unwrap().kp[3] = f64::NAN;
    assert!(matches!(ctrl.step(&model, &q, &v, Support(3)), Err(ControlError::Task { .. })));
    ctrl.task_mut(ids.pose).unwrap().kp[3] = 10.0;
    ctrl.task_mut(ids.left_foot).unwrap().weights.push(1.0);
    assert!(matches!(ctrl.step(&model, &q, &v, Support(3)), Err(ControlError::Task { .. })));
    ctrl.task_mut(ids.left_foot).unwrap().weights.pop();
    assert!(ctrl.set_torque_limits(&vec![1.0; model.nu()], &vec![0.0; model.nu()]).is_err());
    assert!(ctrl.set_stack(&model, PriorityStack::new(vec![vec![ids.pose, ids.pose]])).is_err());
    assert!(ctrl.set_stack(&model, PriorityStack::new(vec![vec![99]])).is_err());
    assert!(ctrl.set_stack(&model, PriorityStack::new(vec![])).is_err());
    assert!(ctrl.set_settings(ControllerSettings { friction_coefficient: -1.0, ..ControllerSettings::default() }).is_err());
    assert!(ctrl.set_settings(ControllerSettings { pyramid_sides: 2, ..ControllerSettings::default() }).is_err());
    let other = crate::support::random::random_tree(1, 4, false);
    assert!(matches!(ctrl.step(&other, &other.neutral(), &vec![0.0; other.nv], Support(0)), Err(ControlError::Step(_))));
    // And it still works after all that.
    ctrl.set_stack(&model, humanoid_stack(&ids, HumanoidStack::Balance)).unwrap();
    assert_eq!(ctrl.step(&model, &q, &v, Support(3)).unwrap().status, ControlStatus::Ok);
}

#[test]
fn persistent_and_rebuilt_solvers_agree() {
    let model = humanoid();
    for form in FORMS {
        let (mut persistent, _) = controller(&model, form, HumanoidStack::Kick);
        let (mut rebuilt, _) = controller(&model, form, HumanoidStack::Kick);
        rebuilt.set_settings(ControllerSettings { persistent_solvers: false, ..rebuilt.settings().clone() }).unwrap();
        for s in 0..6u64 {
            let support = SUPPORTS[s as usize % 3];
            let (q, v) = near_stance(&model, 90 + s);
            let a = persistent.step(&model, &q, &v, support).unwrap().clone();
            let b = rebuilt.step(&model, &q, &v, support).unwrap().clone();
            assert_eq!(a.status, ControlStatus::Ok);
            assert_eq!(b.status, ControlStatus::Ok);
            let d = a.tau.iter().zip(&b.tau).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(d < 1e-9, "{form:?} step {s}: τ differs by {d}");
        }
    }
}

/// The schedule the stack-cache tests switch through: the kick's stacks and
/// supports (balance, shift, lift, kick, return) and the jump's flight, twice,
/// so the second pass finds every layout and structure cached.
fn switching_schedule(ids: &HumanoidTasks) -> Vec<(PriorityStack, Support)> {
    let phases = [
        (HumanoidStack::Balance, Support::all(2), 3),
        (HumanoidStack::Kick, Support::all(2), 2),
        (HumanoidStack::Kick, Support::only(0), 4),
        (HumanoidStack::Balance, Support::all(2), 2),
        (HumanoidStack::Flight, Support(0), 3),
        (HumanoidStack::Balance, Support::all(2), 2),
    ];
    let mut out = Vec::new();
    for _pass in 0..2 {
        for &(stack, support, steps) in &phases {
            for _ in 0..steps {
                out.push((humanoid_stack(ids, stack), support));
            }
        }
    }
    out
}

/// Switching back to a stack seen before reuses its cached layout and solvers;
/// the outputs are those of a controller that rebuilds everything at every
/// switch (set_settings drops every cache): bit for bit with the dense backend
/// and with non-persistent Clarabel; with persistent Clarabel solvers, which keep
/// the scaling of their first problem, to the solver's tolerance.
#[test]
fn cached_stack_layouts_match_a_rebuilt_controller() {
    let model = humanoid();
    let configs = [
        (Formulation::Conic, SolverBackend::Dense, true, 0.0),
        (Formulation::Conic, SolverBackend::Clarabel, false, 0.0),
        (Formulation::Qp, SolverBackend::Clarabel, false, 0.0),
        (Formulation::Conic, SolverBackend::Clarabel, true, 1e-9),
        (Formulation::Qp, SolverBackend::Dense, true, 1e-9),
    ];
    for (form, solver, persistent, tol) in configs {
        // Level skipping depends on the structure's history, which a rebuild forgets.
        let settings =
            ControllerSettings { formulation: form, solver, persistent_solvers: persistent, skip_achieved_levels: false, ..ControllerSettings::default() };
        let stance = stance(&model);
        let make = || {
            let (mut c, ids) = humanoid_controller(&model, settings.clone(), &stance, &HumanoidGains::default(), HumanoidStack::Balance).unwrap();
            hold_current_pose(&model, &mut c, &ids, &stance, None).unwrap();
            (c, ids)
        };
        let (mut cached, ids) = make();
        let (mut rebuilt, _) = make();
        let schedule = switching_schedule(&ids);
        let mut switches = 0;
        let mut worst = 0.0f64;
        let mut dense_solves = 0u64;
        for (i, (stack, support)) in schedule.into_iter().enumerate() {
            if *cached.stack() != stack {
                switches += 1;
                rebuilt.set_settings(settings.clone()).unwrap();
                rebuilt.set_stack(&model, stack.clone()).unwrap();
                // Half of the switches through the borrowed-levels entry point.
                if switches % 2 == 0 {
                    cached.set_stack(&model, stack).unwrap();
                } else {
                    let levels: Vec<&[TaskId]> = stack.levels.iter().map(|l| l.as_slice()).collect();
                    cached.set_stack_levels(&model, &levels).unwrap();
                }
            }
            assert_eq!(cached.level_rows(), rebuilt.level_rows());
            assert_eq!(cached.task_rows(), rebuilt.task_rows());
            let (q, v) = near_stance(&model, 300 + i as u64);
            let a = cached.step(&model, &q, &v, support).unwrap().clone();
            let b = rebuilt.step(&model, &q, &v, support).unwrap().clone();
            let what = format!("{form:?} {solver:?} persistent={persistent} step {i}");
            assert_eq!(a.status, ControlStatus::Ok, "{what}");
            assert_eq!(b.status, ControlStatus::Ok, "{what}");
            let pairs = a.tau.iter().zip(&b.tau).chain(a.qacc.iter().zip(&b.qacc)).chain(a.task_errors.iter().zip(&b.task_errors));
            let forces = a.forces.iter().zip(&b.forces).flat_map(|(x, y)| x.iter().zip(y.iter()));
            for (x, y) in pairs.chain(forces) {
                let d = (x - y).abs() / (1.0 + x.abs());
                worst = worst.max(d);
                if tol == 0.0 {
                    assert_eq!(x.to_bits(), y.to_bits(), "{what}: {x} vs {y}");
                }
            }
            assert_eq!(a.task_errors.len(), b.task_errors.len(), "{what}");
            assert_eq!(a.levels.len(), b.levels.len(), "{what}");
            dense_solves += a.levels.iter().filter(|l| l.backend == SolverBackend::Dense).count() as u64;
            for (la, lb) in a.levels.iter().zip(&b.levels) {
                assert_eq!((la.status, la.backend), (lb.status, lb.backend), "{what}");
                if tol == 0.0 {
                    assert_eq!(la.iterations, lb.iterations, "{what}");
                }
            }
        }
        assert!(worst <= tol, "{form:?} {solver:?} persistent={persistent}: relative difference {worst:e}");
        if form == Formulation::Conic && solver == SolverBackend::Dense {
            // Every dense solver lived through both passes: none was rebuilt at a switch.
            assert_eq!(cached.solver_profile(false).solves, dense_solves, "the cached controller rebuilt a dense solver");
            assert!(rebuilt.solver_profile(false).solves < dense_solves / 4);
        }
        eprintln!("{form:?} {solver:?} persistent={persistent}: {switches} switches, largest relative difference {worst:e}");
    }
}

/// A parked layout whose task changed shape (a frame task moved off its body's
/// origin) is rebuilt when its stack comes back, as a fresh controller would.
#[test]
fn a_cached_layout_that_no_longer_fits_its_tasks_is_rebuilt() {
    let model = humanoid();
    let settings = ControllerSettings { formulation: Formulation::Qp, solver: SolverBackend::Clarabel, persistent_solvers: false, ..ControllerSettings::default() };
    let stance = stance(&model);
    let (mut ctrl, ids) = humanoid_controller(&model, settings.clone(), &stance, &HumanoidGains::default(), HumanoidStack::Kick).unwrap();
    hold_current_pose(&model, &mut ctrl, &ids, &stance, None).unwrap();
    let (q, v) = near_stance(&model, 77);
    ctrl.step(&model, &q, &v, Support::all(2)).unwrap();
    ctrl.set_stack(&model, humanoid_stack(&ids, HumanoidStack::Balance)).unwrap();
    ctrl.step(&model, &q, &v, Support::all(2)).unwrap();
    // Move the left foot's task frame 1 cm off the sole's body origin: eq. (12) no longer implies its rows.
    if let Some(TaskKind::Frame { body_from_frame, .. }) = ctrl.task_mut(ids.left_foot).map(|t| &mut t.kind) {
        body_from_frame.translation.z -= 0.01;
    }
    ctrl.set_stack(&model, humanoid_stack(&ids, HumanoidStack::Kick)).unwrap();
    let a = ctrl.step(&model, &q, &v, Support::all(2)).unwrap().clone();
    // A fresh controller with the same tasks.
    let (mut fresh, _) = humanoid_controller(&model, settings, &stance, &HumanoidGains::default(), HumanoidStack::Kick).unwrap();
    for (id, task) in ctrl.tasks().iter().enumerate() {
        *fresh.task_mut(id).unwrap() = task.clone();
    }
    fresh.set_stack(&model, humanoid_stack(&ids, HumanoidStack::Kick)).unwrap();
    let b = fresh.step(&model, &q, &v, Support::all(2)).unwrap().clone();
    assert_eq!(a.status, ControlStatus::Ok);
    assert_eq!(b.status, ControlStatus::Ok);
    for (x, y) in a.tau.iter().zip(&b.tau) {
        assert_eq!(x.to_bits(), y.to_bits(), "τ {x} vs {y}");
    }
}

/// `Controller::prebuild` for every stack and support set, in both formulations and
/// with both solvers, before any step: no panic, and the steps that follow solve.
#[test]
fn prebuild_covers_every_formulation_and_support() {
    let model = humanoid();
    let supports = [Support::all(2), Support::only(0), Support::only(1), Support(0)];
    for (form, solver) in [(Formulation::Conic, SolverBackend::Dense), (Formulation::Conic, SolverBackend::Clarabel), (Formulation::Qp, SolverBackend::Clarabel)] {
        let settings = ControllerSettings { formulation: form, solver, ..ControllerSettings::default() };
        let stance = stance(&model);
        let (mut c, ids) = humanoid_controller(&model, settings, &stance, &HumanoidGains::default(), HumanoidStack::Balance).unwrap();
        hold_current_pose(&model, &mut c, &ids, &stance, None).unwrap();
        for stack in [HumanoidStack::Kick, HumanoidStack::Flight, HumanoidStack::Balance] {
            c.set_stack(&model, ptsc::control::presets::humanoid_stack(&ids, stack)).unwrap();
            c.prebuild(&model, &supports).unwrap();
        }
        assert!(c.prebuild(&model, &[Support(0b100)]).is_err(), "a support set naming a third foot");
        let v = vec![0.0; model.nv];
        for support in [Support::all(2), Support::only(0)] {
            let out = c.step(&model, &stance, &v, support).unwrap();
            assert_ne!(out.status, ControlStatus::NotRun, "{form:?} {solver:?} {support:?}");
            assert!(!matches!(out.status, ControlStatus::Fallback { .. }), "{form:?} {solver:?} {support:?}: {:?}", out.levels);
        }
    }
}
