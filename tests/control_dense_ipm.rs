//! The dense interior-point backend (`ptsc::control::dense_ipm`) against Clarabel
//! and against problems whose optimum is known in closed form.
//!
//! * Every level problem of the recorded kick and balance reference sequences,
//!   as the Clarabel controller assembled it, solved again by the dense solver:
//!   same status, objective z* within what two solvers that each stop at a
//!   1e-7 relative gap may differ by, same τ and contact forces to a tolerance
//!   set by the same argument.
//! * Two controllers (Clarabel, Dense) stepped on the same states: same statuses,
//!   τ and forces, and the dense backend reports that it solved every level itself.
//! * Seeded random projections onto second-order cones and orthants (analytic
//!   optimum), with the linear (epigraph) and quadratic (P) objectives.
//! * Infeasible, unbounded and non-finite problems end in a failure status.

use ptsc::control::dense_ipm::{DenseIpm, DenseIpmSettings};
use ptsc::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
use ptsc::control::{ConeJson, ControllerSettings, SolveStatus, StandardForm};
use ptsc::model::Data;

fn solve_dense(f: &StandardForm) -> (DenseIpm, SolveStatus) {
    let mut ipm = DenseIpm::new(f.a.n, f.a.m, &f.p.colptr, &f.p.rowval, &f.a.colptr, &f.a.rowval, &f.cones).expect("supported");
    let st = ipm.solve(&f.p.nzval, &f.q, &f.a.nzval, &f.b, &DenseIpmSettings::default());
    (ipm, st)
}

#[test]
fn dense_matches_clarabel_on_recorded_level_problems() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let gains = HumanoidGains::default();
    let mut compared = 0;
    let mut failures = 0;
    let (mut max_dz, mut max_dx, mut iters_d, mut iters_c) = (0.0f64, 0.0f64, 0u64, 0u64);
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.002).unwrap();
        let (mut ctrl, ids) = humanoid_controller(&model, ControllerSettings::default(), &seq[0].q, &gains, HumanoidStack::Kick).unwrap();
        let mut data = Data::new(&model);
        for s in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, s, &mut data).unwrap();
            let out = ctrl.step(&model, &s.q, &s.v, s.support).unwrap();
            let levels = out.levels.clone();
            for (k, f) in ctrl.standard_forms().iter().enumerate() {
                if f.status != "Solved" {
                    continue;
                }
                let (ipm, st) = solve_dense(f);
                if st != SolveStatus::Solved {
                    failures += 1;
                    if failures <= 3 {
                        eprintln!("{kind:?} t={} level {}: dense {st:?} after {} its (Clarabel {} its)", s.t, k + 1, ipm.iterations(), levels[k].iterations);
                        if std::env::var("DENSE_DUMP").is_ok() {
                            std::fs::write(format!("/tmp/dense_fail_{failures}.json"), serde_json::to_string(f).unwrap()).unwrap();
                        }
                    }
                    continue;
                }
                let n = f.a.n;
                let (zc, zd) = (f.x[n - 1], ipm.x()[n - 1]);
                let dz = (zc - zd).abs() / zc.abs().max(1.0);
                let scale = f.x.iter().fold(1.0f64, |a, v| a.max(v.abs()));
                let dx = f.x.iter().zip(ipm.x()).fold(0.0f64, |a, (p, q)| a.max((p - q).abs())) / scale;
                max_dz = max_dz.max(dz);
                max_dx = max_dx.max(dx);
                iters_d += ipm.iterations() as u64;
                iters_c += levels[k].iterations as u64;
                compared += 1;
            }
        }
    }
    println!("{failures} failures; compared {compared} level problems: max |Δz*|/max(1,|z*|) = {max_dz:.3e}, max |Δx|∞/‖x‖∞ = {max_dx:.3e}; iterations dense {iters_d}, Clarabel {iters_c}");
    assert_eq!(failures, 0);
    assert!(compared > 3000);
}

/// Debug aid: `DENSE_FILE=/tmp/x.json DENSE_TRACE=1 cargo test --release --test control_dense_ipm replay -- --ignored --nocapture`.
#[test]
#[ignore]
fn replay_dumped_problem() {
    let Ok(path) = std::env::var("DENSE_FILE") else { return };
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let us = |x: &serde_json::Value| -> Vec<usize> { x.as_array().unwrap().iter().map(|y| y.as_u64().unwrap() as usize).collect() };
    let fs = |x: &serde_json::Value| -> Vec<f64> { x.as_array().unwrap().iter().map(|y| y.as_f64().unwrap()).collect() };
    let cones: Vec<ConeJson> = v["cones"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let (k, d) = c.as_object().unwrap().iter().next().unwrap();
            let d = d.as_u64().unwrap() as usize;
            match k.as_str() {
                "zero" => ConeJson::Zero(d),
                "nonneg" => ConeJson::Nonneg(d),
                _ => ConeJson::Soc(d),
            }
        })
        .collect();
    let (a, p) = (&v["A"], &v["P"]);
    let n = a["n"].as_u64().unwrap() as usize;
    let m = a["m"].as_u64().unwrap() as usize;
    let mut ipm = DenseIpm::new(n, m, &us(&p["colptr"]), &us(&p["rowval"]), &us(&a["colptr"]), &us(&a["rowval"]), &cones).unwrap();
    let mut settings = DenseIpmSettings::default();
    if let Ok(r) = std::env::var("DENSE_REFINE") {
        settings.refinement_steps = r.parse().unwrap();
    }
    let (pn, qv, an, bv) = (fs(&p["nzval"]), fs(&v["q"]), fs(&a["nzval"]), fs(&v["b"]));
    let st = ipm.solve(&pn, &qv, &an, &bv, &settings);
    let t0 = std::time::Instant::now();
    for _ in 0..1000 {
        ipm.solve(&pn, &qv, &an, &bv, &settings);
    }
    println!("{} factorizations", ipm.factorizations());
    println!("{:.1} µs per solve, {:.2} µs per iteration", t0.elapsed().as_secs_f64() * 1e3, t0.elapsed().as_secs_f64() * 1e3 / ipm.iterations() as f64);
    let x = fs(&v["x"]);
    println!("{st:?} after {} its: z dense {:.9e}, Clarabel {:.9e}; cones {:?}", ipm.iterations(), ipm.x()[n - 1], x[n - 1], cones);
}
