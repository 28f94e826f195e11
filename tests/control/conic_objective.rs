//! The conic level's objective in its two forms (`ControllerSettings::conic_objective`):
//! Table I's epigraph (min z, ‖W_k e_k‖ ≤ z) and the squared error ½‖W_k e_k‖²
//! have the same minimizer, so the two must plan the same step.

use ptsc::control::presets::{
    apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack,
    SequenceKind,
};
use ptsc::control::{
    ConicObjective, ControlOutput, ControlStatus, ControllerSettings, ErrorVariables, SolverBackend,
};
use ptsc::model::Data;

fn outputs(kind: SequenceKind, settings: ControllerSettings) -> Vec<ControlOutput> {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let seq = reference_sequence(&model, kind, 0.01).unwrap();
    let stack = if kind == SequenceKind::Kick {
        HumanoidStack::Kick
    } else {
        HumanoidStack::Balance
    };
    let gains = HumanoidGains::default();
    let (mut c, ids) =
        humanoid_controller(&model, settings.clone(), &seq[0].q, &gains, stack).unwrap();
    let mut data = Data::new(&model);
    seq.iter()
        .map(|s| {
            apply_sequence_targets(&model, &mut c, &ids, &gains, s, &mut data).unwrap();
            let out = c.step(&model, &s.q, &s.v, s.support).unwrap().clone();
            assert_eq!(
                out.status,
                ControlStatus::Ok,
                "{kind:?} {:?}: {:?}",
                settings.conic_objective,
                out.levels
            );
            out
        })
        .collect()
}

/// Largest difference of a level's error beyond that level's hold ε (relative to 1 + the error), and of a force (N)
/// (the planned forces are not unique in support: ρ picks among them, and the two forms weigh ρ differently).
fn differences(a: &[ControlOutput], b: &[ControlOutput]) -> (f64, f64) {
    let mut level = 0.0f64;
    let mut force = 0.0f64;
    for (x, y) in a.iter().zip(b) {
        for (lx, ly) in x.levels.iter().zip(&y.levels) {
            let d = ((lx.error_norm - ly.error_norm).abs()
                - 1.02 * lx.hold_epsilon.max(ly.hold_epsilon))
            .max(0.0)
                / (1.0 + ly.error_norm);
            level = level.max(d);
        }
        for (f, g) in x.forces.iter().zip(&y.forces) {
            force = force.max((f - g).norm());
        }
    }
    (level, force)
}

#[test]
fn the_squared_objective_plans_the_step_of_table_i() {
    // A squared objective meets the duality-gap tolerance at errors up to
    // √(2 tol_gap) where the optimum is exact (the epigraph's z at tol_gap), more
    // where the dropped constant ½‖W b‖² loosens the relative gap.
    let bound = 3.0 * (2.0 * ControllerSettings::default().tol_gap).sqrt();
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        // (The dense solver hands explicit errors' equality rows to Clarabel.)
        for (solver, errors) in [
            (SolverBackend::Clarabel, ErrorVariables::Eliminated),
            (SolverBackend::Clarabel, ErrorVariables::Explicit),
            (SolverBackend::Dense, ErrorVariables::Eliminated),
        ] {
            {
                let base = ControllerSettings {
                    solver,
                    error_variables: errors,
                    ..ControllerSettings::default()
                };
                let epigraph = outputs(
                    kind,
                    ControllerSettings {
                        conic_objective: ConicObjective::Epigraph,
                        ..base.clone()
                    },
                );
                let squared = outputs(
                    kind,
                    ControllerSettings {
                        conic_objective: ConicObjective::Squared,
                        ..base.clone()
                    },
                );
                let (level, force) = differences(&squared, &epigraph);
                eprintln!("{kind:?} {solver:?} {errors:?}: level errors apart by {level:.2e} beyond ε (relative), forces by {force:.3} N");
                assert!(
                    level < bound,
                    "{kind:?} {solver:?} {errors:?}: a level's error moved by {level}"
                );
            }
        }
    }
}

#[test]
fn the_squared_objective_with_accelerations_is_refused() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let settings = ControllerSettings {
        conic_objective: ConicObjective::Squared,
        error_variables: ErrorVariables::Accelerations,
        ..ControllerSettings::default()
    };
    let q = model.neutral();
    let err = humanoid_controller(
        &model,
        settings,
        &q,
        &HumanoidGains::default(),
        HumanoidStack::Balance,
    )
    .err()
    .expect("refused");
    assert!(err.to_string().contains("conic_objective"), "{err}");
}
