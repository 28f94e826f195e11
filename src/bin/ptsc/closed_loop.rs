//! `ptsc bench closed-loop`: the control step timed inside real closed-loop
//! runs of the kick and the jump (and a stretch of balance), conic and QP on
//! the very same states. The conic controller drives the robot; the QP
//! controller solves the same commands on the same state every control step in
//! the shadow (the world's compare mode, Fig. 7), so the two columns are
//! directly comparable, step by step.

use crate::control_cmd::median_p95;
use ptsc::behavior::Behavior;
use ptsc::control::SolverBackend;
use ptsc::world::{World, WorldSettings, TELEMETRY_FIELDS, TELEMETRY_STRIDE};

/// Column of a telemetry field.
fn column(name: &str) -> usize {
    TELEMETRY_FIELDS.iter().position(|f| *f == name).unwrap_or(usize::MAX)
}

/// Per-step conic and QP times (µs) over one behavior, from trigger to its end
/// (at most `max_time` s after the trigger), after `warmup` s of balance.
fn record(
    behavior: Behavior,
    control_hz: f64,
    solver: SolverBackend,
    warmup: f64,
    max_time: f64,
) -> Result<(Vec<f64>, Vec<f64>, bool), Box<dyn std::error::Error>> {
    // One solver for both formulations: with the dense one, the QP's equality rows by its null-space reduction.
    let mut settings = WorldSettings { control_hz, compare: true, ..WorldSettings::default() };
    settings.controller.solver = solver;
    settings.controller.dense_equality_rows = solver == SolverBackend::Dense;
    let mut world = World::humanoid(settings)?;
    world.advance(warmup)?;
    world.take_telemetry();
    if behavior != Behavior::Balance {
        world.trigger(behavior)?;
    }
    let (conic_col, qp_col) = (column("conic_ms"), column("qp_ms"));
    let (mut conic, mut qp) = (Vec::new(), Vec::new());
    let t_end = world.time() + max_time;
    while world.time() < t_end && !(behavior != Behavior::Balance && world.behavior_finished()) {
        world.advance(0.1)?;
        for row in world.take_telemetry().chunks_exact(TELEMETRY_STRIDE) {
            let (c, q) = (row[conic_col], row[qp_col]);
            if c.is_finite() && q.is_finite() {
                conic.push(c * 1e3);
                qp.push(q * 1e3);
            }
        }
    }
    Ok((conic, qp, world.fell()))
}

/// Prints `NAME MEDIAN_US P95_US` for conic and QP and their ratio, per behavior.
/// `solver` solves the levels of both formulations (the QP's on the dense solver
/// through its null-space reduction, `ControllerSettings::dense_equality_rows`).
pub fn bench(control_hz: f64, solver: SolverBackend) -> Result<(), Box<dyn std::error::Error>> {
    for (name, behavior, max_time) in [("kick", Behavior::Kick, 8.0), ("jump", Behavior::Jump, 8.0), ("balance", Behavior::Balance, 2.0)] {
        let (mut conic, mut qp, fell) = record(behavior, control_hz, solver, 0.5, max_time)?;
        let steps = conic.len();
        let (cm, cp) = median_p95(&mut conic);
        let (qm, qp95) = median_p95(&mut qp);
        let note = if fell { ", the robot fell" } else { "" };
        println!("closed_loop_conic_{name} {cm:.3} {cp:.3}  ({steps} control steps at {control_hz} Hz, {solver:?}{note})");
        println!("closed_loop_qp_{name} {qm:.3} {qp95:.3}  (same states, in the shadow)");
        println!("closed_loop_ratio_{name} {:.3} {:.3}  (conic/QP, median and p95)", cm / qm, cp / qp95);
    }
    Ok(())
}
