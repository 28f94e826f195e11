//! Skipping levels found exact at the previous step
//! (`ControllerSettings::skip_achieved_levels`): the skipped levels stay within
//! their hold ε of zero error, the solved levels agree with a controller that
//! solves every level, and a wrong guess is caught and solved after all.

use ptsc::control::presets::{
    apply_sequence_targets, crouched_stance, hold_current_pose, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack,
    SequenceKind,
};
use ptsc::control::{ControlOutput, ControlStatus, Controller, ControllerSettings, Formulation, SolverBackend, Support};
use ptsc::model::{Data, Model};

use crate::support::humanoid;

const CONFIGS: [(Formulation, SolverBackend); 3] =
    [(Formulation::Conic, SolverBackend::Clarabel), (Formulation::Conic, SolverBackend::Dense), (Formulation::Qp, SolverBackend::Clarabel)];

fn settings(form: Formulation, solver: SolverBackend, skip: bool) -> ControllerSettings {
    ControllerSettings { formulation: form, solver, skip_achieved_levels: skip, ..ControllerSettings::default() }
}

/// Every guarantee of the relaxed hold, on the recorded kick and balance sequences.
#[test]
fn skipped_levels_keep_the_priority_guarantees() {
    let model = humanoid();
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.01).unwrap();
        let stack = if kind == SequenceKind::Kick { HumanoidStack::Kick } else { HumanoidStack::Balance };
        for (form, solver) in CONFIGS {
            let gains = HumanoidGains::default();
            let make = |skip| humanoid_controller(&model, settings(form, solver, skip), &seq[0].q, &gains, stack).unwrap();
            let (mut skipping, ids) = make(true);
            let (mut solving, _) = make(false);
            let mut data = Data::new(&model);
            let mut skipped = 0;
            let mut worst_last = 0.0f64;
            for (i, s) in seq.iter().enumerate() {
                let what = format!("{kind:?} {form:?} {solver:?} step {i}");
                apply_sequence_targets(&model, &mut skipping, &ids, &gains, s, &mut data).unwrap();
                apply_sequence_targets(&model, &mut solving, &ids, &gains, s, &mut data).unwrap();
                let a = skipping.step(&model, &s.q, &s.v, s.support).unwrap().clone();
                let b = solving.step(&model, &s.q, &s.v, s.support).unwrap().clone();
                assert_eq!(a.status, ControlStatus::Ok, "{what}: {:?}", a.levels);
                assert_eq!(b.status, ControlStatus::Ok, "{what}: {:?}", b.levels);
                let last = a.levels.len() - 1;
                assert!(!a.levels[last].skipped, "{what}: the last level is always solved");
                for (k, (la, lb)) in a.levels.iter().zip(&b.levels).enumerate() {
                    assert!(!lb.skipped, "{what}: level {k} skipped with skipping off");
                    if la.skipped {
                        skipped += 1;
                        assert_eq!(la.iterations, 0, "{what}");
                        // Held at zero error within ε_k, up to the solver's primal feasibility
                        // tolerance: ‖r_z‖ ≤ tol_feas · (‖b‖ + ‖x‖ + ‖s‖) of the whole level problem,
                        // which is at least tol_feas · ‖[τ; F]‖ (and is otherwise ε_k / 100 of
                        // this level's own scale) …
                        // The QP holds each row in a box |w_r e_r| ≤ ε_k (√m_k ε_k in norm), and its
                        // rows that eq. (12) fixes (the support feet) are not held but the same either way.
                        let x_norm = (a.tau.iter().map(|t| t * t).sum::<f64>() + a.forces.iter().map(|f| f.norm_squared()).sum::<f64>()).sqrt();
                        let feas = ControllerSettings::default().tol_feas * x_norm;
                        let bound = match form {
                            Formulation::Conic => la.hold_epsilon * 1.02 + feas,
                            Formulation::Qp => lb.error_norm + (skipping.level_rows()[k].len() as f64).sqrt() * la.hold_epsilon * 1.02,
                        };
                        assert!(la.error_norm <= bound, "{what}: level {k} error {} > {bound} (ε {})", la.error_norm, la.hold_epsilon);
                        // … which is what solving it gives: z*_k ≤ ε_k / 10 (it was exact), moved by at most ε_k,
                        // up to the solver's tolerance, which is relative to the whole problem's scale
                        // (a warm-started dense solve may stop at z* ≈ 2 ε_k, Solved: an exact level's
                        // optimum is the apex of its cone, where interior-point iterates converge slowest).
                        assert!(lb.error_norm <= 2.0 * lb.hold_epsilon + feas, "{what}: level {k} was skipped but its optimum is {} ({:?}, {} iterations)", lb.error_norm, lb.status, lb.iterations);
                    }
                }
                // The last level's optimum over feasible sets that differ by ε: equal to within a fraction of it.
                let (za, zb) = (a.levels[last].error_norm, b.levels[last].error_norm);
                let rel = (za - zb).abs() / (1.0 + zb);
                worst_last = worst_last.max(rel);
                assert!(rel < 1e-2, "{what}: last level's optimum {za} with skipping vs {zb}");
            }
            // Every level above the last is exact on these sequences (the feet, and the momentum
            // where it is a level of its own): all but the first step skip them.
            let nlevels = skipping.level_rows().len();
            assert!(skipped >= (seq.len() - 2) * (nlevels - 1) / 2, "{kind:?} {form:?} {solver:?}: only {skipped} levels skipped in {} steps", seq.len());
            eprintln!("{kind:?} {form:?} {solver:?}: {skipped} levels skipped in {} steps; last level's optimum within {worst_last:.1e} (relative)", seq.len());
        }
    }
}

fn balance(model: &Model, form: Formulation, solver: SolverBackend, skip: bool) -> (Controller, ptsc::control::presets::HumanoidTasks, Vec<f64>) {
    let q = crouched_stance(model, 0.6).unwrap();
    let (mut c, ids) = humanoid_controller(model, settings(form, solver, skip), &q, &HumanoidGains::default(), HumanoidStack::Balance).unwrap();
    hold_current_pose(model, &mut c, &ids, &q, None).unwrap();
    (c, ids, q)
}

/// A level exact at one step and not at the next (a CoM acceleration beyond μg
/// appears): the level below fails with the level held at zero, so the skipped
/// level is solved after all, the step ends as with skipping off, and the level
/// is not skipped again while it is not exact.
#[test]
fn a_wrong_guess_is_solved_after_all() {
    let model = humanoid();
    for (form, solver) in CONFIGS {
        let (mut skipping, ids, q) = balance(&model, form, solver, true);
        let (mut solving, _, _) = balance(&model, form, solver, false);
        let v = vec![0.0; model.nv];
        let both = Support::all(2);
        let step = |c: &mut Controller| -> ControlOutput { c.step(&model, &q, &v, both).unwrap().clone() };
        step(&mut skipping);
        let second = step(&mut skipping);
        let what = format!("{form:?} {solver:?}");
        assert!(second.levels[0].skipped && second.levels[1].skipped, "{what}: the feet and the momentum should be skipped in a quiet stance: {:?}", second.levels);
        for c in [&mut skipping, &mut solving] {
            c.task_mut(ids.linear_momentum).unwrap().feedforward = vec![0.0, model.total_mass * 12.0, 0.0];
        }
        for round in 0..2 {
            let a = step(&mut skipping);
            let b = step(&mut solving);
            let what = format!("{what} round {round}");
            assert_eq!(a.status, b.status, "{what}: {:?} vs {:?}", a.levels, b.levels);
            assert_eq!(a.status, ControlStatus::Ok, "{what}: {:?}", a.levels);
            assert!(!a.levels[1].skipped && a.levels[1].iterations > 0, "{what}: the momentum level must be solved: {:?}", a.levels[1]);
            assert!(a.levels[1].error_norm > 1.0, "{what}: the CoM command should be out of reach, z* = {}", a.levels[1].error_norm);
            for k in 1..a.levels.len() {
                let (za, zb) = (a.levels[k].error_norm, b.levels[k].error_norm);
                assert!((za - zb).abs() <= 1e-3 * (1.0 + zb), "{what}: level {} error {za} vs {zb}", k + 1);
            }
            for (x, y) in a.qacc.iter().zip(&b.qacc) {
                assert!((x - y).abs() <= 1e-2 * (1.0 + y.abs()), "{what}: q̈ {x} vs {y}");
            }
        }
    }
}

/// `SkippedHold::Equality` against `SkippedHold::Cone` on the recorded kick and
/// balance sequences (the same targets each step, both solvers): the levels
/// skipped as exact are held at zero error instead of within ε_k of it, so the
/// held errors differ by at most ε_k (up to the solver's feasibility tolerance),
/// the last level's optimum moves by no more than a feasible set ε wider allows,
/// and the dense solver solves the equality form itself (null-space reduction).
#[test]
fn equality_holds_of_skipped_levels_match_their_cones_within_epsilon() {
    use ptsc::control::SkippedHold;
    let model = humanoid();
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.01).unwrap();
        let stack = if kind == SequenceKind::Kick { HumanoidStack::Kick } else { HumanoidStack::Balance };
        for solver in [SolverBackend::Dense, SolverBackend::Clarabel] {
            let gains = HumanoidGains::default();
            let make = |hold| {
                let s = ControllerSettings { solver, skipped_holds: hold, ..ControllerSettings::default() };
                humanoid_controller(&model, s, &seq[0].q, &gains, stack).unwrap()
            };
            let (mut cone, ids) = make(SkippedHold::Cone);
            let (mut equality, _) = make(SkippedHold::Equality);
            let mut data = Data::new(&model);
            let (mut held, mut worst_last, mut worst_tau) = (0, 0.0f64, 0.0f64);
            for (i, s) in seq.iter().enumerate() {
                let what = format!("{kind:?} {solver:?} step {i}");
                apply_sequence_targets(&model, &mut cone, &ids, &gains, s, &mut data).unwrap();
                apply_sequence_targets(&model, &mut equality, &ids, &gains, s, &mut data).unwrap();
                let a = equality.step(&model, &s.q, &s.v, s.support).unwrap().clone();
                let b = cone.step(&model, &s.q, &s.v, s.support).unwrap().clone();
                assert_eq!(a.status, ControlStatus::Ok, "{what}: {:?}", a.levels);
                assert_eq!(b.status, ControlStatus::Ok, "{what}: {:?}", b.levels);
                let last = a.levels.len() - 1;
                let x_norm = (a.tau.iter().map(|t| t * t).sum::<f64>() + a.forces.iter().map(|f| f.norm_squared()).sum::<f64>()).sqrt();
                let feas = ControllerSettings::default().tol_feas * x_norm;
                let all_skipped = a.levels[..last].iter().all(|l| l.skipped);
                for (k, (la, lb)) in a.levels.iter().zip(&b.levels).enumerate().take(last) {
                    if all_skipped {
                        held += 1;
                        // Held exactly (to the solver's tolerance), against within ε_k by the cone.
                        assert!(la.error_norm <= 1e-2 * la.hold_epsilon + feas, "{what}: level {k} error {} with an equality hold (ε {})", la.error_norm, la.hold_epsilon);
                        assert!((la.error_norm - lb.error_norm).abs() <= la.hold_epsilon * 1.02 + feas, "{what}: level {k} {} vs {}", la.error_norm, lb.error_norm);
                    }
                }
                if all_skipped && solver == SolverBackend::Dense {
                    assert!(a.levels[last].backend == SolverBackend::Dense && !a.levels[last].retried, "{what}: the equality form fell back: {:?}", a.levels[last]);
                }
                let (za, zb) = (a.levels[last].error_norm, b.levels[last].error_norm);
                let rel = (za - zb).abs() / (1.0 + zb);
                worst_last = worst_last.max(rel);
                assert!(rel < 1e-2, "{what}: last level's optimum {za} with equality holds vs {zb}");
                let dtau = a.tau.iter().zip(&b.tau).fold(0.0f64, |m, (x, y)| m.max((x - y).abs() / (1.0 + y.abs())));
                worst_tau = worst_tau.max(dtau);
            }
            assert!(held >= (seq.len() - 2) * (a_levels(&equality) - 1) / 2, "{kind:?} {solver:?}: only {held} equality holds in {} steps", seq.len());
            eprintln!("{kind:?} {solver:?}: {held} levels held by equalities; last level's optimum within {worst_last:.1e}, τ within {worst_tau:.1e} (relative)");
        }
    }
}

fn a_levels(c: &Controller) -> usize {
    c.level_rows().len()
}
