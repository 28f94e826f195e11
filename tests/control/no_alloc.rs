//! A control step allocates nothing of its own once its solvers exist (counting
//! allocator): task assembly, dynamics quantities, Λ blocks, problem data and
//! Clarabel's in-place updates. The one exception is inside Clarabel 0.11's
//! `solve()`: its timers rebuild a nested map on every call (one allocation per
//! solve, measured below on a two-variable problem); the test allows exactly
//! that per level solved and nothing else. One test in this file: the counter is global.

use ptsc::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
use ptsc::control::{ConicObjective, ControlStatus, ControllerSettings, Formulation, JointLimitRows, SkippedHold, SolverBackend};
use ptsc::model::Data;

/// Allocations of one Clarabel `solve()` on a persistent solver after an in-place update.
fn clarabel_allocations_per_solve() -> usize {
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::*;
    let p = CscMatrix::new(2, 2, vec![0, 0, 0], vec![], vec![]);
    let a = CscMatrix::new(3, 2, vec![0, 2, 3], vec![0, 1, 2], vec![-1.0, 1.0, -1.0]);
    let mut s = DefaultSettings::default();
    s.verbose = false;
    s.presolve_enable = false;
    let mut solver = DefaultSolver::new(&p, &[0.0, 1.0], &a, &[0.0, 1.0, 0.0], &[SecondOrderConeT(3)], s).unwrap();
    solver.solve();
    let b = vec![0.0, 2.0, 0.0];
    solver.update_b(&b).unwrap();
    let before = crate::support::alloc::allocations();
    solver.solve();
    crate::support::alloc::allocations() - before
}

#[test]
fn control_steps_do_not_allocate() {
    let per_solve = clarabel_allocations_per_solve();
    assert!(per_solve <= 2, "Clarabel allocates {per_solve} times per solve: look again");
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let seq = reference_sequence(&model, SequenceKind::Kick, 0.02).unwrap();
    // The dense backend (conic) allocates nothing at all; the QP has equality rows
    // and stays with Clarabel under the dense setting, unless `dense_equality_rows`
    // (the null-space reduction), which allocates nothing either.
    // The conic with the squared objective (ConicObjective::Squared) on both solvers too.
    let configs = [
        (Formulation::Conic, SolverBackend::Clarabel, false),
        (Formulation::Conic, SolverBackend::Clarabel, true),
        (Formulation::Conic, SolverBackend::Dense, true),
        (Formulation::Qp, SolverBackend::Clarabel, false),
        (Formulation::Conic, SolverBackend::Dense, false),
        (Formulation::Qp, SolverBackend::Dense, false),
        (Formulation::Qp, SolverBackend::Dense, true),
    ];
    // And the conic on the dense solver with the skipped levels' holds as equality
    // rows (SkippedHold::Equality: its second form of each level, null-space reduced).
    let holds = configs.iter().map(|&(f, s, x)| (f, s, x, SkippedHold::Cone)).chain([(Formulation::Conic, SolverBackend::Dense, false, SkippedHold::Equality)]);
    // Each with the joint-range rows off and on (their sides and slots change from step to step).
    let holds: Vec<_> = holds.flat_map(|h| [(h, JointLimitRows::Off), (h, JointLimitRows::On)]).collect();
    for ((form, solver, flag, skipped_holds), joint_limits) in holds {
        // The flag: QP, dense_equality_rows; conic, the squared objective.
        let dense_equality_rows = flag && form == Formulation::Qp;
        let conic_objective = if flag && form == Formulation::Conic { ConicObjective::Squared } else { ConicObjective::Epigraph };
        let gains = HumanoidGains::default();
        let settings = ControllerSettings { formulation: form, solver, dense_equality_rows, conic_objective, skipped_holds, joint_limits, ..ControllerSettings::default() };
        let (mut ctrl, ids) = humanoid_controller(&model, settings, &seq[0].q, &gains, HumanoidStack::Kick).unwrap();
        let mut data = Data::new(&model);
        // Warm-up: builds the solvers of every support set in the sequence.
        for s in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, s, &mut data).unwrap();
            ctrl.step(&model, &s.q, &s.v, s.support).unwrap();
        }
        let before = crate::support::alloc::allocations();
        let mut ok = 0;
        let mut solves = 0;
        let mut clarabel_solves = 0;
        for s in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, s, &mut data).unwrap();
            let out = ctrl.step(&model, &s.q, &s.v, s.support).unwrap();
            ok += (out.status == ControlStatus::Ok) as usize;
            // Levels skipped as exact (ControllerSettings::skip_achieved_levels) are not solves.
            let solved = |l: &&ptsc::control::LevelReport| l.status != ptsc::control::SolveStatus::NotRun && !l.skipped;
            solves += out.levels.iter().filter(solved).count();
            clarabel_solves += out.levels.iter().filter(solved).filter(|l| l.backend == SolverBackend::Clarabel).count();
        }
        let allocations = crate::support::alloc::allocations() - before;
        assert_eq!(ok, seq.len(), "{form:?} {solver:?}: every step should solve");
        if solver == SolverBackend::Dense && (form == Formulation::Conic || dense_equality_rows) {
            assert_eq!(clarabel_solves, 0, "the dense backend should solve every {form:?} level");
        }
        assert_eq!(
            allocations,
            clarabel_solves * per_solve,
            "{form:?} {solver:?}: {allocations} allocations in {} steps ({solves} solves, {clarabel_solves} by Clarabel)",
            seq.len()
        );
    }
}
