//! Debug aids for the dense interior-point solver on dumped level problems
//! (`PTSC_DENSE_DUMP`, `ptsc control --dump`): one problem traced and timed
//! against Clarabel, or every dump in a directory with both solvers' statuses.
//!
//!     cargo run --release --example dense_replay -- FILE.json      (DENSE_TRACE=1 traces)
//!     cargo run --release --example dense_replay -- DIR
//!
//! `DENSE_REFINE=N` sets the refinement steps.

#[path = "../tests/control/dumped.rs"]
mod dumped;

use dumped::read_dump;
use ptsc::control::solver::DenseIpmSettings;
use ptsc::control::SolveStatus;

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: dense_replay FILE.json | DIR");
        std::process::exit(2);
    };
    let path = std::path::PathBuf::from(path);
    if path.is_dir() {
        replay_directory(&path)
    } else {
        replay_problem(&path)
    }
}

fn dense_settings_from_env() -> DenseIpmSettings {
    let mut settings = DenseIpmSettings { trace: std::env::var("DENSE_TRACE").is_ok(), ..DenseIpmSettings::default() };
    if let Ok(r) = std::env::var("DENSE_REFINE") {
        settings.refinement_steps = r.parse().unwrap();
    }
    settings
}

/// One problem: traced (DENSE_TRACE), timed over 1000 solves, beside Clarabel.
fn replay_problem(path: &std::path::Path) {
    let d = read_dump(path);
    let mut ipm = d.dense();
    let mut settings = dense_settings_from_env();
    let st = ipm.solve(&d.problem, &settings);
    settings.trace = false;
    let t0 = std::time::Instant::now();
    for _ in 0..1000 {
        ipm.solve(&d.problem, &settings);
    }
    println!("{} factorizations", ipm.factorizations());
    println!("{:.1} µs per solve, {:.2} µs per iteration", t0.elapsed().as_secs_f64() * 1e3, t0.elapsed().as_secs_f64() * 1e3 / ipm.iterations() as f64);
    let (cst, cit, cx) = d.clarabel();
    let n = d.n;
    println!("{st:?} after {} its: z dense {:.9e}; Clarabel {cst:?} after {cit} its, z {:.9e}; previous step's z {:.9e}", ipm.iterations(), ipm.x()[n - 1], cx[n - 1], d.x[n - 1]);
}

/// Every dump in a directory, dense and Clarabel statuses counted.
fn replay_directory(dir: &std::path::Path) {
    let settings = dense_settings_from_env();
    let mut counts = std::collections::BTreeMap::new();
    let (mut its_d, mut its_c) = (0u64, 0u64);
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        let d = read_dump(&path);
        let mut ipm = d.dense();
        let st = ipm.solve(&d.problem, &settings);
        let (cst, cit, _) = d.clarabel();
        its_d += ipm.iterations() as u64;
        its_c += cit as u64;
        if st != SolveStatus::Solved {
            println!("{}: dense {st:?} after {} its, Clarabel {cst:?} after {cit}", path.display(), ipm.iterations());
        }
        *counts.entry(format!("dense {st:?} / Clarabel {cst:?}")).or_insert(0) += 1;
    }
    println!("{counts:#?}\niterations dense {its_d}, Clarabel {its_c}");
}
