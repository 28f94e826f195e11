//! `ptsc bench frozen`: the dense solver timed on frozen level problems, the
//! levels of a stretch of the two recorded sequences of `ptsc bench control`
//! (kick and double-support balance, conic and QP) as the controller wrote them,
//! committed in `tests/fixtures/frozen/` so that a later change of the behaviors
//! or the assembly does not move the baseline. `--record DIR` writes them.
//!
//! A fixture file is one sequence × formulation: each distinct pattern (a level's
//! P and A structure and cones) once, then per step the levels the controller
//! solved (held levels it skipped are not in it), by their values. The replay
//! solves them in order with one dense solver per pattern, warm-started from the
//! step before exactly when the controller would be (the level was solved at the
//! previous step), with the controller's default dense settings
//! ([`ptsc::control::solver::dense_settings`]).

use crate::control_cmd::median_p95;
use ptsc::control::dump::ConeJson;
use ptsc::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
use ptsc::control::solver::{dense_settings, Cone, Csc, DenseMethod, DenseSolver, Problem};
use ptsc::control::{ControllerSettings, Formulation, SolverBackend};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// The stretch of each 240-step sequence (5 ms steps) that is frozen: steps
/// `FIRST..FIRST + STEPS`, in the kick's single support (0.4–0.48 s) and at the
/// same times of the balance sequence.
const FIRST: usize = 80;
const STEPS: usize = 16;

/// The sequences and formulations of the fixtures, in file-name order.
const CASES: [(&str, SequenceKind, Formulation); 4] = [
    ("kick", SequenceKind::Kick, Formulation::Conic),
    ("kick", SequenceKind::Kick, Formulation::Qp),
    ("balance", SequenceKind::Balance, Formulation::Conic),
    ("balance", SequenceKind::Balance, Formulation::Qp),
];

#[derive(Serialize, Deserialize)]
struct FrozenPattern {
    /// The level (0 = first) this pattern belongs to.
    level: usize,
    n: usize,
    m: usize,
    p_colptr: Vec<usize>,
    p_rowval: Vec<usize>,
    a_colptr: Vec<usize>,
    a_rowval: Vec<usize>,
    cones: Vec<ConeJson>,
}

impl FrozenPattern {
    fn same(&self, o: &FrozenPattern) -> bool {
        let cones = |p: &FrozenPattern| p.cones.iter().map(|&c| Cone::from(c)).collect::<Vec<_>>();
        (self.level, self.n, self.m) == (o.level, o.n, o.m)
            && (&self.p_colptr, &self.p_rowval, &self.a_colptr, &self.a_rowval) == (&o.p_colptr, &o.p_rowval, &o.a_colptr, &o.a_rowval)
            && cones(self) == cones(o)
    }
}

#[derive(Serialize, Deserialize)]
struct FrozenLevel {
    /// Index into the file's patterns.
    pattern: usize,
    p: Vec<f64>,
    q: Vec<f64>,
    a: Vec<f64>,
    b: Vec<f64>,
}

#[derive(Serialize, Deserialize)]
struct FrozenSequence {
    sequence: String,
    formulation: String,
    /// The sequence's steps frozen (`first..first + steps.len()`).
    first: usize,
    patterns: Vec<FrozenPattern>,
    steps: Vec<Vec<FrozenLevel>>,
}

fn file_name(sequence: &str, formulation: Formulation) -> String {
    format!("{sequence}_{}.json", if formulation == Formulation::Conic { "conic" } else { "qp" })
}

/// The settings the levels are recorded and replayed with: the defaults on the dense
/// solver, the QP's equality rows by the null-space reduction (as `ptsc bench control`'s qp_dense).
/// `PTSC_SKIPPED_HOLDS=equality` (a `SkippedHold` name) records the conic levels with
/// that treatment of the skipped levels' holds instead of the default.
fn settings(formulation: Formulation) -> ControllerSettings {
    let mut s = ControllerSettings { formulation, solver: SolverBackend::Dense, dense_equality_rows: formulation == Formulation::Qp, ..ControllerSettings::default() };
    if let Some(h) = std::env::var("PTSC_SKIPPED_HOLDS").ok().and_then(|v| v.parse().ok()) {
        s.skipped_holds = h;
    }
    s
}

/// `ptsc bench frozen --record DIR`: steps the controller over each sequence and
/// writes the levels it solved in the frozen stretch.
pub fn record(model: &ptsc::model::Model, dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let gains = HumanoidGains::default();
    for (name, kind, formulation) in CASES {
        let seq = reference_sequence(model, kind, 0.005)?;
        let (mut ctrl, ids) = humanoid_controller(model, settings(formulation), &seq[0].q, &gains, HumanoidStack::Kick)?;
        let mut data = ptsc::model::Data::new(model);
        let mut frozen = FrozenSequence { sequence: name.into(), formulation: format!("{formulation:?}").to_lowercase(), first: FIRST, patterns: Vec::new(), steps: Vec::new() };
        let stretch = seq.get(..FIRST + STEPS).ok_or("the recorded sequence is shorter than the frozen stretch")?;
        for (i, step) in stretch.iter().enumerate() {
            apply_sequence_targets(model, &mut ctrl, &ids, &gains, step, &mut data)?;
            let skipped: Vec<bool> = ctrl.step(model, &step.q, &step.v, step.support)?.levels.iter().map(|l| l.skipped).collect();
            if i < FIRST {
                continue;
            }
            let mut levels = Vec::new();
            for (k, form) in ptsc::control::dump::standard_forms(&ctrl).into_iter().enumerate() {
                if skipped.get(k).copied().unwrap_or(true) {
                    continue;
                }
                let pattern = FrozenPattern {
                    level: k,
                    n: form.a.n,
                    m: form.a.m,
                    p_colptr: form.p.colptr,
                    p_rowval: form.p.rowval,
                    a_colptr: form.a.colptr,
                    a_rowval: form.a.rowval,
                    cones: form.cones,
                };
                let index = match frozen.patterns.iter().position(|p| p.same(&pattern)) {
                    Some(i) => i,
                    None => {
                        frozen.patterns.push(pattern);
                        frozen.patterns.len() - 1
                    }
                };
                levels.push(FrozenLevel { pattern: index, p: form.p.nzval, q: form.q, a: form.a.nzval, b: form.b });
            }
            frozen.steps.push(levels);
        }
        let path = dir.join(file_name(name, formulation));
        std::fs::write(&path, serde_json::to_string(&frozen)?).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("{}: {} steps, {} patterns", path.display(), frozen.steps.len(), frozen.patterns.len());
    }
    Ok(())
}

/// One fixture file read back: a problem and a dense solver per pattern, the steps' values.
struct Replay {
    name: String,
    problems: Vec<(Problem, DenseSolver, usize)>,
    steps: Vec<Vec<FrozenLevel>>,
    samples: Vec<f64>,
    iterations: u64,
    solves: u64,
    failed: usize,
}

impl Replay {
    fn read(path: &Path) -> Result<Replay, Box<dyn std::error::Error>> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e} (record them with `ptsc bench frozen --record DIR`)", path.display()))?;
        let frozen: FrozenSequence = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut problems = Vec::new();
        for p in &frozen.patterns {
            let (np, na) = (p.p_rowval.len(), p.a_rowval.len());
            let problem = Problem::new(
                Csc::new(p.n, p.n, p.p_colptr.clone(), p.p_rowval.clone(), vec![0.0; np])?,
                vec![0.0; p.n],
                Csc::new(p.m, p.n, p.a_colptr.clone(), p.a_rowval.clone(), vec![0.0; na])?,
                vec![0.0; p.m],
                p.cones.iter().map(|&c| c.into()).collect(),
            )?;
            let method = if problem.has_equality_rows() { DenseMethod::NullSpace } else { DenseMethod::Direct };
            let solver = DenseSolver::new(&problem, method).map_err(|e| format!("{}: pattern of level {}: {e}", path.display(), p.level + 1))?;
            problems.push((problem, solver, p.level));
        }
        if frozen.steps.iter().flatten().any(|l| l.pattern >= problems.len()) {
            return Err(format!("{}: a level names a pattern the file does not have", path.display()).into());
        }
        let name = format!("frozen_{}_{}", frozen.formulation, frozen.sequence);
        Ok(Replay { name, problems, steps: frozen.steps, samples: Vec::new(), iterations: 0, solves: 0, failed: 0 })
    }

    /// One pass over the steps: the solves of each step timed together (µs) when `timed`.
    fn pass(&mut self, settings: &ControllerSettings, timed: bool) -> Result<(), Box<dyn std::error::Error>> {
        // Step index + 1 at which each pattern was last solved (0: not in this pass).
        let mut solved_at = vec![0usize; self.problems.len()];
        for (i, levels) in self.steps.iter().enumerate() {
            let mut step_time = 0.0;
            for level in levels {
                let (problem, solver, _) = &mut self.problems[level.pattern];
                problem.set_values(&level.p, &level.q, &level.a, &level.b)?;
                let st = dense_settings(settings, solved_at[level.pattern] == i && i > 0);
                let t = Instant::now();
                let status = solver.solve(problem, &st);
                step_time += t.elapsed().as_secs_f64();
                if status.is_solved() {
                    solved_at[level.pattern] = i + 1;
                } else if timed {
                    self.failed += 1;
                }
                if timed {
                    self.iterations += solver.iterations() as u64;
                    self.solves += 1;
                }
            }
            if timed {
                self.samples.push(step_time * 1e6);
            }
        }
        Ok(())
    }
}

/// `ptsc bench frozen`: every fixture of `dir` replayed `passes` times (the first
/// untimed), the files taking turns; prints per file the median and p95 per step
/// (µs), then the conic/QP ratio of each sequence.
pub fn bench(dir: &Path, passes: usize) -> Result<(), Box<dyn std::error::Error>> {
    let mut replays = Vec::new();
    for (name, _, formulation) in CASES {
        replays.push((formulation, Replay::read(&dir.join(file_name(name, formulation)))?));
    }
    for (formulation, r) in &mut replays {
        r.pass(&settings(*formulation), false)?;
    }
    for _ in 1..passes.max(2) {
        for (formulation, r) in &mut replays {
            r.pass(&settings(*formulation), true)?;
        }
    }
    let mut medians = Vec::new();
    for (_, r) in replays {
        let (steps, failed, its, solves) = (r.steps.len(), r.failed, r.iterations, r.solves.max(1));
        let mut samples = r.samples;
        let (median, p95) = median_p95(&mut samples);
        println!("{} {median:.3} {p95:.3}  ({steps} steps, {:.2} iterations per solve, {failed} solves not solved)", r.name, its as f64 / solves as f64);
        medians.push((r.name, median, p95));
    }
    for pair in medians.chunks(2) {
        if let [c, q] = pair {
            let sequence = c.0.trim_start_matches("frozen_conic_");
            println!("frozen_ratio_{sequence} {:.3} {:.3}  (conic/QP per step, median and p95)", c.1 / q.1, c.2 / q.2);
        }
    }
    Ok(())
}
