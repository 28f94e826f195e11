//! The last level's tie-break ½ρ‖F_sp‖² (`ControllerSettings::force_regularization`):
//! in double support a level's optimum is a set (internal forces between the
//! contact points do not change q̈), and where in it an interior-point method
//! stops depends on its path. With ρ > 0 the optimum is unique, so the two
//! solvers plan the same forces, while every level's error stays what ρ = 0 gives.

use ptsc::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
use ptsc::control::{ControlOutput, ControlStatus, ControllerSettings, SolverBackend};
use ptsc::model::Data;

fn outputs(kind: SequenceKind, solver: SolverBackend, rho: f64) -> Vec<ControlOutput> {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let seq = reference_sequence(&model, kind, 0.01).unwrap();
    let stack = if kind == SequenceKind::Kick { HumanoidStack::Kick } else { HumanoidStack::Balance };
    let gains = HumanoidGains::default();
    let settings = ControllerSettings { solver, force_regularization: rho, ..ControllerSettings::default() };
    let (mut c, ids) = humanoid_controller(&model, settings, &seq[0].q, &gains, stack).unwrap();
    let mut data = Data::new(&model);
    seq.iter()
        .map(|s| {
            apply_sequence_targets(&model, &mut c, &ids, &gains, s, &mut data).unwrap();
            let out = c.step(&model, &s.q, &s.v, s.support).unwrap().clone();
            assert_eq!(out.status, ControlStatus::Ok, "{kind:?} {solver:?} ρ = {rho}: {:?}", out.levels);
            out
        })
        .collect()
}

fn max_force_difference(a: &[ControlOutput], b: &[ControlOutput]) -> f64 {
    a.iter().zip(b).flat_map(|(x, y)| x.forces.iter().zip(&y.forces).map(|(f, g)| (f - g).norm())).fold(0.0, f64::max)
}

#[test]
fn the_tie_break_makes_the_planned_forces_unique_without_moving_the_task_errors() {
    let rho = ControllerSettings::default().force_regularization;
    assert!(rho > 0.0);
    for kind in [SequenceKind::Balance, SequenceKind::Kick] {
        let free = (outputs(kind, SolverBackend::Clarabel, 0.0), outputs(kind, SolverBackend::Dense, 0.0));
        let tied = (outputs(kind, SolverBackend::Clarabel, rho), outputs(kind, SolverBackend::Dense, rho));
        let spread_free = max_force_difference(&free.0, &free.1);
        let spread_tied = max_force_difference(&tied.0, &tied.1);
        // Every level's error: as without the tie-break, beyond that level's hold ε
        // (the tie-break moves along the optimal set, and within the holds' slack).
        let mut worst = 0.0f64;
        for (t, f) in tied.0.iter().zip(&free.0) {
            for (lt, lf) in t.levels.iter().zip(&f.levels) {
                // The hold lets the levels below use ε_k of this level's error (the tie-break does).
                let d = ((lt.error_norm - lf.error_norm).abs() - 1.02 * lt.hold_epsilon).max(0.0) / (1.0 + lf.error_norm);
                worst = worst.max(d);
            }
        }
        eprintln!("{kind:?}: force spread Clarabel vs dense {spread_free:.3} N with ρ = 0, {spread_tied:.3} N with ρ = {rho}; level errors moved beyond their ε by {worst:.2e} (relative)");
        assert!(spread_tied < 5.0 && spread_tied < spread_free / 5.0, "{kind:?}: the solvers plan forces {spread_tied} N apart with the tie-break");
        assert!(worst < 1e-4, "{kind:?}: the tie-break moved a level's error by {worst} (relative)");
    }
}
