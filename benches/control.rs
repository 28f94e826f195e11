//! Criterion benchmarks of the full control step (dynamics quantities and every
//! level's solve) on models/humanoid26.xml over the kick-like and the
//! double-support balance reference sequences, conic and QP in one run, each on
//! Clarabel and on the dense solver (the QP's equality rows by its null-space
//! reduction, `dense_equality_rows`), and the conic once more on Clarabel with its
//! objective squared (`ConicObjective::Squared`). `cargo bench --bench control`; after
//! criterion's own report it prints the median and 95th percentile per step of
//! each and the conic/QP ratios with one solver on both sides, as
//! `ptsc bench control` does.

use criterion::{criterion_group, criterion_main, Criterion};
use ptsc::control::presets::{
    apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, HumanoidTasks, SequenceKind,
    SequenceStep,
};
use ptsc::control::{ConicObjective, Controller, ControllerSettings, Formulation, SolverBackend};
use ptsc::model::{Data, Model};
use std::hint::black_box;
use std::time::Instant;

struct Runner {
    ctrl: Controller,
    ids: HumanoidTasks,
    gains: HumanoidGains,
    data: Data,
    next: usize,
}

impl Runner {
    fn new(model: &Model, form: Formulation, solver: SolverBackend, conic_objective: ConicObjective, seq: &[SequenceStep]) -> Runner {
        let gains = HumanoidGains::default();
        let dense_equality_rows = solver == SolverBackend::Dense;
        let settings = ControllerSettings { formulation: form, solver, dense_equality_rows, conic_objective, ..ControllerSettings::default() };
        let (ctrl, ids) = humanoid_controller(model, settings, &seq[0].q, &gains, HumanoidStack::Kick).expect("controller");
        let mut r = Runner { ctrl, ids, gains, data: Data::new(model), next: 0 };
        for _ in 0..seq.len() {
            r.step(model, seq); // builds every support set's solvers
        }
        r
    }

    /// One control step at the next state of the sequence; returns its total time (s).
    fn step(&mut self, model: &Model, seq: &[SequenceStep]) -> f64 {
        let s = &seq[self.next];
        self.next = (self.next + 1) % seq.len();
        apply_sequence_targets(model, &mut self.ctrl, &self.ids, &self.gains, s, &mut self.data).expect("targets");
        let out = self.ctrl.step(model, &s.q, &s.v, s.support).expect("step");
        black_box(&out.tau);
        out.timing.total
    }
}

fn median_p95(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(|a, b| a.total_cmp(b));
    (v[v.len() / 2], v[(v.len() * 95 / 100).min(v.len() - 1)])
}

fn bench(c: &mut Criterion) {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").expect("humanoid model");
    let mut summary = Vec::new();
    for (name, kind) in [("kick", SequenceKind::Kick), ("balance", SequenceKind::Balance)] {
        let seq = reference_sequence(&model, kind, 0.005).expect("sequence");
        let mut group = c.benchmark_group(format!("control_{name}"));
        let mut stats = Vec::new();
        let (epigraph, squared) = (ConicObjective::Epigraph, ConicObjective::Squared);
        let configs = [
            ("conic_clarabel", Formulation::Conic, SolverBackend::Clarabel, epigraph),
            ("qp_clarabel", Formulation::Qp, SolverBackend::Clarabel, epigraph),
            ("conic_dense", Formulation::Conic, SolverBackend::Dense, epigraph),
            ("qp_dense", Formulation::Qp, SolverBackend::Dense, epigraph),
            ("conic_squared_clarabel", Formulation::Conic, SolverBackend::Clarabel, squared),
        ];
        for (fname, form, solver, objective) in configs {
            let mut runner = Runner::new(&model, form, solver, objective, &seq);
            group.bench_function(fname, |b| b.iter(|| runner.step(&model, &seq)));
            // Per-step distribution over whole passes of the sequence.
            let start = Instant::now();
            let mut samples = Vec::new();
            while samples.len() < 3 * seq.len() || start.elapsed().as_secs_f64() < 1.0 {
                samples.push(runner.step(&model, &seq) * 1e6);
            }
            stats.push(median_p95(samples));
        }
        group.finish();
        summary.push((name, stats));
    }
    for (name, s) in summary {
        for (solver, c, q) in [("Clarabel", s[0], s[1]), ("dense", s[2], s[3]), ("Clarabel, conic objective squared", s[4], s[1])] {
            println!(
                "control_{name}, both on {solver}: conic median {:.1} µs p95 {:.1} µs | QP median {:.1} µs p95 {:.1} µs | conic/QP {:.3} (median), {:.3} (p95)",
                c.0, c.1, q.0, q.1, c.0 / q.0, c.1 / q.1
            );
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
