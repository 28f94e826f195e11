//! Benchmarks run inside wasm: the control step over the recorded sequences
//! of `ptsc bench control`, timed with the page's clock, and the module's
//! memory size.

use js_sys::Float64Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::js::{js_err, string_param, to_js};

/// The result of `benchControl`: per-step times (µs) of the timed passes, in step order.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct BenchHeader {
    sequence: &'static str,
    formulation: &'static str,
    /// Steps in one pass over the sequence.
    steps: usize,
    /// Timed passes (the first, untimed pass that builds the solvers is not counted).
    timed_passes: usize,
    /// Steps whose status was not Ok (not every level solved).
    not_ok: usize,
    /// The clock the times come from.
    clock: &'static str,
}

/// Runs the same recorded control sequence as `ptsc bench control` (native)
/// through the controller and returns the controller's own per-step timings,
/// measured inside wasm with `web_time::Instant` (performance.now()):
/// `{ sequence, formulation, steps, timedPasses, notOk, clock, totalUs,
/// dynamicsUs, operationalUs, assemblyUs, solveUs }`, the last five
/// `Float64Array`s (copies) of one number per timed step.
///
/// `sequence`: "kick" or "balance"; `formulation`: a configuration of
/// `ptsc bench control`: "conic" or "qp" (Clarabel on every level), "conic_squared"
/// (Clarabel, `ConicObjective::Squared`) or
/// "conic_dense" / "qp_dense" (the dense interior-point backend; the QP's equality
/// rows by its null-space reduction, `dense_equality_rows`); `passes`: 2..=100 passes
/// over the sequence, the first untimed (as natively: default 6). Settings are
/// `ControllerSettings::default()` but the formulation and the solver backend,
/// as `ptsc bench control` without flags. The sequence (1.2 s at 200 Hz) and the
/// controller are built before the loop; inside it nothing allocates but the
/// preallocated sample buffers' pushes.
#[wasm_bindgen(js_name = benchControl, unchecked_return_type = "BenchControlResult")]
pub fn bench_control(
    #[wasm_bindgen(unchecked_param_type = "\"kick\" | \"balance\"")] sequence: JsValue,
    #[wasm_bindgen(unchecked_param_type = "string")] formulation: JsValue,
    passes: u32,
) -> Result<JsValue, JsError> {
    let (sequence, formulation) = (string_param(&sequence, "benchControl: the sequence")?, string_param(&formulation, "benchControl: the configuration")?);
    let (sequence, formulation) = (sequence.as_str(), formulation.as_str());
    use crate::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
    use crate::control::{ConicObjective, ControlStatus, ControllerSettings, Formulation, SolverBackend};
    let (sequence, kind) = match sequence {
        "kick" => ("kick", SequenceKind::Kick),
        "balance" => ("balance", SequenceKind::Balance),
        other => return Err(JsError::new(&format!("benchControl: unknown sequence '{other}'; known: kick, balance"))),
    };
    // The configurations of `ptsc bench control`: Clarabel on every level, or the dense interior-point backend.
    let (formulation, form, backend) = match formulation {
        "conic" => ("conic", Formulation::Conic, SolverBackend::Clarabel),
        "qp" => ("qp", Formulation::Qp, SolverBackend::Clarabel),
        "conic_squared" => ("conic_squared", Formulation::Conic, SolverBackend::Clarabel),
        "conic_dense" => ("conic_dense", Formulation::Conic, SolverBackend::Dense),
        "qp_dense" => ("qp_dense", Formulation::Qp, SolverBackend::Dense),
        other => return Err(JsError::new(&format!("benchControl: unknown configuration '{other}'; known: conic, qp, conic_squared, conic_dense, qp_dense"))),
    };
    if !(2..=100).contains(&passes) {
        return Err(JsError::new(&format!("benchControl: passes must be in 2..=100 (the first is untimed), got {passes}")));
    }
    let passes = passes as usize;
    let model = crate::mjcf::load_str(crate::HUMANOID26_MJCF, "models/humanoid26.xml").map_err(js_err)?;
    let seq = reference_sequence(&model, kind, 0.005).map_err(js_err)?;
    let first = seq.first().ok_or_else(|| JsError::new("benchControl: empty reference sequence"))?;
    let gains = HumanoidGains::default();
    let dense_equality_rows = formulation == "qp_dense";
    let conic_objective = if formulation == "conic_squared" { ConicObjective::Squared } else { ConicObjective::Epigraph };
    let settings = ControllerSettings { formulation: form, solver: backend, dense_equality_rows, conic_objective, ..ControllerSettings::default() };
    let (mut ctrl, ids) = humanoid_controller(&model, settings, &first.q, &gains, HumanoidStack::Kick).map_err(js_err)?;
    let mut data = crate::model::Data::new(&model);
    let n = seq.len() * (passes - 1);
    let mut parts: [Vec<f64>; 5] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut not_ok = 0;
    for pass in 0..passes {
        for step in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, step, &mut data).map_err(js_err)?;
            let out = ctrl.step(&model, &step.q, &step.v, step.support).map_err(js_err)?;
            if pass > 0 {
                let t = &out.timing;
                for (part, x) in parts.iter_mut().zip([t.total, t.dynamics, t.operational, t.assembly, t.solve]) {
                    part.push(x * 1e6);
                }
                if out.status != ControlStatus::Ok {
                    not_ok += 1;
                }
            }
        }
    }
    let header = BenchHeader {
        sequence,
        formulation,
        steps: seq.len(),
        timed_passes: passes - 1,
        not_ok,
        clock: "web_time::Instant (performance.now())",
    };
    let obj = to_js(&header)?;
    for (name, part) in ["totalUs", "dynamicsUs", "operationalUs", "assemblyUs", "solveUs"].iter().zip(&parts) {
        js_sys::Reflect::set(&obj, &(*name).into(), &Float64Array::from(part.as_slice()))
            .map_err(|_| JsError::new("benchControl: could not build the result object"))?;
    }
    Ok(obj)
}

/// Bytes of this module's linear memory (`memory.buffer.byteLength`), for
/// memory-growth checks from JS without reaching into the glue's internals.
#[wasm_bindgen(js_name = wasmMemoryBytes)]
pub fn wasm_memory_bytes() -> f64 {
    // 64 KiB pages; f64 since a u32 overflows at 4 GiB.
    core::arch::wasm32::memory_size::<0>() as f64 * 65536.0
}

