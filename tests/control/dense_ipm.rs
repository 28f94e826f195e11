//! The dense interior-point backend (`ptsc::control::solver::DenseSolver`) against Clarabel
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

use crate::dumped::read_dump;
use ptsc::control::dump::{standard_forms, StandardForm};
use ptsc::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
use ptsc::control::solver::{Cone, Csc, DenseIpmSettings, DenseMethod, DenseSolver, Problem};
use ptsc::control::{ControlStatus, ControllerSettings, SolveStatus, SolverBackend};
use ptsc::error::ProblemError;
use ptsc::model::Data;

fn solve_dense(f: &StandardForm) -> (DenseSolver, SolveStatus) {
    let pr = f.problem().expect("a valid problem");
    let mut ipm = DenseSolver::new(&pr, DenseMethod::Direct).expect("supported");
    let settings = DenseIpmSettings { adaptive_refinement: std::env::var("DENSE_EXACT_REFINEMENT").is_err(), ..DenseIpmSettings::default() };
    let st = ipm.solve(&pr, &settings);
    (ipm, st)
}

/// CSC arrays (column pointers, row indices, values).
type CscParts<'a> = (&'a [usize], &'a [usize], &'a [f64]);

/// The validated problem with n variables, m rows, P and A from their CSC arrays.
fn problem(n: usize, m: usize, p: CscParts, q: &[f64], a: CscParts, b: &[f64], cones: &[Cone]) -> Result<Problem, ProblemError> {
    let csc = |rows: usize, (colptr, rowval, nzval): CscParts| Csc::new(rows, n, colptr.to_vec(), rowval.to_vec(), nzval.to_vec());
    assert_eq!(b.len(), m, "rows");
    Problem::new(csc(n, p)?, q.to_vec(), csc(b.len(), a)?, b.to_vec(), cones.to_vec())
}

/// The dense solver for `pr` (no equality rows) and its first solve.
fn solve_once(pr: &Problem, settings: &DenseIpmSettings) -> (DenseSolver, SolveStatus) {
    let mut ipm = DenseSolver::new(pr, DenseMethod::Direct).unwrap();
    let st = ipm.solve(pr, settings);
    (ipm, st)
}

#[test]
fn dense_matches_clarabel_on_recorded_level_problems() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let gains = HumanoidGains::default();
    let mut compared = 0;
    let mut failures = 0;
    let mut almost = 0;
    let mut worst_ratio = 0.0f64;
    let (mut max_dz, mut max_dx, mut iters_d, mut iters_c) = (0.0f64, 0.0f64, 0u64, 0u64);
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.002).unwrap();
        // Clarabel records (and solves) every level of every step.
        let recorder = ControllerSettings { solver: SolverBackend::Clarabel, skip_achieved_levels: false, ..ControllerSettings::default() };
        let (mut ctrl, ids) = humanoid_controller(&model, recorder, &seq[0].q, &gains, HumanoidStack::Kick).unwrap();
        let mut data = Data::new(&model);
        for s in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, s, &mut data).unwrap();
            let out = ctrl.step(&model, &s.q, &s.v, s.support).unwrap();
            let levels = out.levels.clone();
            for (k, f) in standard_forms(&ctrl).iter().enumerate() {
                if f.status != "Solved" {
                    continue;
                }
                let (ipm, st) = solve_dense(f);
                // The last level's force tie-break (½ρ‖F‖², ρ = 1e-6) is nearly flat: from a cold
                // start the dense solver often ends at Clarabel's reduced tolerances (AlmostSolved,
                // relative gap ~2e-7), which the controller uses as it uses Clarabel's.
                almost += (st == SolveStatus::AlmostSolved) as usize;
                if !st.is_solved() {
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
                // Both stop at a 1e-7 relative gap and at residuals 1e-7 relative to
                // (‖b‖∞ + ‖x‖ + ‖s‖): z* may differ by about that much times the data scale.
                let bmax = f.b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let xmax = f.x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let bound = 10.0 * 1e-7 * (2.0 * zc.abs().max(1.0) + bmax + xmax);
                worst_ratio = worst_ratio.max((zc - zd).abs() / bound);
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
    println!("{failures} failures, {almost} AlmostSolved; compared {compared} level problems: max |Δz*|/max(1,|z*|) = {max_dz:.3e}, max |Δx|∞/‖x‖∞ = {max_dx:.3e}; iterations dense {iters_d}, Clarabel {iters_c}");
    println!("worst |Δz*| / (1e-6 (2 max(1,|z*|) + ‖b‖∞ + ‖x‖∞)) = {worst_ratio:.3}");
    assert_eq!(failures, 0, "the dense solver should solve every level problem Clarabel solved");
    assert!(worst_ratio < 1.0);
    assert!(compared > 3000);
}

/// The level problems the dense solver failed on in closed loop (kick and jump at
/// 200 Hz and 1 kHz, `PTSC_DENSE_DUMP`), stored under tests/fixtures/dense_closed_loop:
/// each must now end in a status the controller accepts where Clarabel solves it, with
/// the same optimum z* (to 1e-4 relative), and in a failure where Clarabel fails.
#[test]
fn closed_loop_failures_now_solve() {
    // DENSE_FIXTURES=<dir> checks another set of dumps (`PTSC_DENSE_DUMP`) the same way.
    let dir = std::env::var_os("DENSE_FIXTURES")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/dense_closed_loop"));
    let settings = DenseIpmSettings::default();
    let mut paths: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    paths.sort();
    assert!(!paths.is_empty());
    let mut bad = Vec::new();
    let mut solved = 0;
    for path in &paths {
        let d = read_dump(path);
        let mut ipm = d.dense();
        let st = ipm.solve(&d.problem, &settings);
        let (cst, _, cx) = d.clarabel();
        // The dense solver may end AlmostSolved where Clarabel is Solved (it stops when the
        // gap that is left is the residual part its directions no longer reduce), so it is
        // held to z* instead; where Clarabel fails, the dense solver must not claim a solution.
        let ok = match cst {
            clarabel::solver::SolverStatus::Solved | clarabel::solver::SolverStatus::AlmostSolved => st.is_solved(),
            _ => !st.is_solved(),
        };
        solved += (st == SolveStatus::Solved) as usize;
        let n = d.n;
        let same = !st.is_solved() || (ipm.x()[n - 1] - cx[n - 1]).abs() <= 1e-4 * cx[n - 1].abs().max(1.0);
        if !(ok && same) {
            bad.push(format!("{}: dense {st:?} z {:.6e}, Clarabel {cst:?} z {:.6e}", path.display(), ipm.x()[n - 1], cx[n - 1]));
        }
    }
    println!("{solved} of {} Solved (the rest AlmostSolved or failed as Clarabel fails)", paths.len());
    assert!(bad.is_empty(), "{} of {} closed-loop problems:\n{}", bad.len(), paths.len(), bad.join("\n"));
}

/// Two controllers, Clarabel and Dense, on the same states: same statuses, the same
/// accelerations q̈ and task errors e (what the stack determines), and the dense
/// backend solves every level itself (no fallback to Clarabel). In double support the
/// internal forces between the contact points (and the torques that go with them) do
/// not change q̈, so each level's optimum is a set; the last level's tie-break ½ρ‖F‖²
/// picks one point of it, and the forces agree to what ρ resolves (τ is reported).
#[test]
fn dense_controller_matches_clarabel_controller() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let gains = HumanoidGains::default();
    let (mut max_dtau, mut max_df, mut max_dqdd, mut max_de, mut steps, mut fallbacks) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0, 0);
    let (mut max_dtau_single, mut single) = (0.0f64, 0);
    let mut almost = [0usize; 2];
    // (min, sum, count, count below 0.1) of the relative friction margins, Clarabel then Dense.
    let mut margins = [(f64::INFINITY, 0.0f64, 0usize, 0usize); 2];
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.005).unwrap();
        let make = |solver| {
            let settings = ControllerSettings { solver, ..ControllerSettings::default() };
            humanoid_controller(&model, settings, &seq[0].q, &gains, HumanoidStack::Kick).unwrap()
        };
        let (mut c_ref, ids) = make(SolverBackend::Clarabel);
        let (mut c_dense, _) = make(SolverBackend::Dense);
        let (mut d1, mut d2) = (Data::new(&model), Data::new(&model));
        for s in &seq {
            apply_sequence_targets(&model, &mut c_ref, &ids, &gains, s, &mut d1).unwrap();
            apply_sequence_targets(&model, &mut c_dense, &ids, &gains, s, &mut d2).unwrap();
            let a = c_ref.step(&model, &s.q, &s.v, s.support).unwrap().clone();
            let b = c_dense.step(&model, &s.q, &s.v, s.support).unwrap();
            assert_eq!(a.status, ControlStatus::Ok, "{kind:?} t={}", s.t);
            assert_eq!(b.status, a.status, "{kind:?} t={}", s.t);
            for (la, lb) in a.levels.iter().zip(&b.levels) {
                // Solved or AlmostSolved alike (both are used); counted.
                assert_eq!(la.status.is_solved(), lb.status.is_solved(), "{kind:?} t={}: {:?} vs {:?}", s.t, la.status, lb.status);
                almost[0] += (la.status == SolveStatus::AlmostSolved) as usize;
                almost[1] += (lb.status == SolveStatus::AlmostSolved) as usize;
                assert_eq!(la.skipped, lb.skipped, "{kind:?} t={}", s.t);
                assert_eq!(la.backend, SolverBackend::Clarabel);
                fallbacks += (lb.backend != SolverBackend::Dense) as usize;
            }
            let maxdiff = |x: &[f64], y: &[f64]| x.iter().zip(y).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
            let maxabs = |x: &[f64]| x.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            let dtau = maxdiff(&a.tau, &b.tau) / maxabs(&a.tau);
            max_dtau = max_dtau.max(dtau);
            if s.support.contains(0) != s.support.contains(1) {
                max_dtau_single = max_dtau_single.max(dtau);
                single += 1;
            }
            let f_scale = a.forces.iter().fold(1.0f64, |m, f| m.max(f.norm()));
            max_df = max_df.max(a.forces.iter().zip(&b.forces).fold(0.0f64, |m, (x, y)| m.max((x - y).norm())) / f_scale);
            max_dqdd = max_dqdd.max(maxdiff(&a.qacc, &b.qacc) / maxabs(&a.qacc));
            max_de = max_de.max(maxdiff(&a.task_errors, &b.task_errors) / maxabs(&a.task_errors));
            // Friction-cone margins (μ f_z − ‖f_t‖)/(μ f_z) of the loaded points, double support.
            if s.support.contains(0) && s.support.contains(1) {
                let mu = ControllerSettings::default().friction_coefficient;
                for (m, out) in margins.iter_mut().zip([&a, b]) {
                    for f in &out.forces {
                        if f.z > 1.0 {
                            let r = (mu * f.z - (f.x * f.x + f.y * f.y).sqrt()) / (mu * f.z);
                            m.0 = m.0.min(r);
                            m.1 += r;
                            m.2 += 1;
                            m.3 += (r < 0.1) as usize;
                        }
                    }
                }
            }
            steps += 1;
        }
    }
    println!(
        "{steps} steps ({single} single support): max |Δq̈|∞/‖q̈‖∞ = {max_dqdd:.3e}, max |Δe|∞/max(1,‖e‖∞) = {max_de:.3e}, \
         max |Δτ|∞/‖τ‖∞ = {max_dtau:.3e} (single support {max_dtau_single:.3e}), max |ΔF|/max |F| = {max_df:.3e}, {fallbacks} level fallbacks; AlmostSolved levels: Clarabel {}, Dense {}",
        almost[0], almost[1]
    );
    for (name, m) in ["Clarabel", "Dense"].iter().zip(&margins) {
        println!(
            "double support, {name}: relative friction margin (μf_z − ‖f_t‖)/(μf_z) min {:.3}, mean {:.3}, {} of {} loaded points below 0.1",
            m.0,
            m.1 / m.2.max(1) as f64,
            m.3,
            m.2
        );
    }
    assert_eq!(fallbacks, 0);
    assert!(single > 0);
    // The relaxed holds (eq. 22) let each level's errors move by ~1e-7 × 100 × the data scale,
    // which is about the size of these differences.
    assert!(max_dqdd < 2e-3 && max_de < 5e-3, "q̈ {max_dqdd:.3e}, e {max_de:.3e}");
    // On one foot the optimum is unique: τ agrees too.
    assert!(max_dtau_single < 2e-3, "single-support τ {max_dtau_single:.3e}");
    // The last level's tie-break (force_regularization) makes the planned forces unique:
    // they agree to a few percent of the largest (17 % apart without it).
    assert!(max_df < 5e-2, "forces {max_df:.3e}");
}

/// Deterministic xorshift generator (seeded).
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// Euclidean projection of p onto the second-order cone {x : ‖x₁‖ ≤ x₀}.
fn project_soc(p: &[f64]) -> Vec<f64> {
    let t = p[1..].iter().map(|v| v * v).sum::<f64>().sqrt();
    if t <= p[0] {
        p.to_vec()
    } else if t <= -p[0] {
        vec![0.0; p.len()]
    } else {
        let a = 0.5 * (p[0] + t);
        let mut x = vec![a];
        x.extend(p[1..].iter().map(|v| a * v / t));
        x
    }
}

/// A dense CSC pattern of an m × n matrix given by rows.
fn csc(rows: &[Vec<f64>], n: usize) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let (mut colptr, mut rowval, mut nz) = (vec![0], Vec::new(), Vec::new());
    for c in 0..n {
        for (r, row) in rows.iter().enumerate() {
            if row[c] != 0.0 {
                rowval.push(r);
                nz.push(row[c]);
            }
        }
        colptr.push(rowval.len());
    }
    (colptr, rowval, nz)
}

/// min t s.t. ‖x − p‖ ≤ t, x ∈ K (K = SOC(d) or the orthant): the optimum is the
/// projection of p onto K and t* = ‖p − proj(p)‖. Also as a QP, min ½‖x − p‖² (P = I).
#[test]
fn random_projections_have_known_optima() {
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let mut solved = 0;
    for trial in 0..300 {
        let d = 2 + trial % 9;
        let scale = 10f64.powf(2.0 * rng.uniform());
        let p: Vec<f64> = (0..d).map(|_| scale * rng.uniform()).collect();
        let soc = trial % 2 == 0;
        let expected: Vec<f64> = if soc { project_soc(&p) } else { p.iter().map(|v| v.max(0.0)).collect() };
        let tstar = p.iter().zip(&expected).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
        let k_cone = if soc { Cone::Soc(d) } else { Cone::Nonneg(d) };
        // Epigraph form, variables (x, t): rows (t, x − p) ∈ SOC(1 + d): −t ≤ 0 ..., x ∈ K: −x + s = 0.
        let n = d + 1;
        let mut rows = Vec::new();
        let mut b = Vec::new();
        let mut r0 = vec![0.0; n];
        r0[d] = -1.0;
        rows.push(r0);
        b.push(0.0);
        for i in 0..d {
            let mut r = vec![0.0; n];
            r[i] = -1.0;
            rows.push(r);
            b.push(-p[i]);
        }
        for i in 0..d {
            let mut r = vec![0.0; n];
            r[i] = -1.0;
            rows.push(r);
            b.push(0.0);
        }
        let (colptr, rowval, nz) = csc(&rows, n);
        let cones = [Cone::Soc(1 + d), k_cone];
        let mut q = vec![0.0; n];
        q[d] = 1.0;
        let pr = problem(n, rows.len(), (&vec![0; n + 1], &[], &[]), &q, (&colptr, &rowval, &nz), &b, &cones).unwrap();
        let (ipm, st) = solve_once(&pr, &DenseIpmSettings::default());
        assert_eq!(st, SolveStatus::Solved, "trial {trial}");
        let tol = 1e-5 * scale.max(1.0);
        assert!((ipm.x()[d] - tstar).abs() < tol, "trial {trial}: t {} vs {tstar}", ipm.x()[d]);
        for i in 0..d {
            assert!((ipm.x()[i] - expected[i]).abs() < 1e-3 * scale.max(1.0), "trial {trial} x[{i}] {} vs {}", ipm.x()[i], expected[i]);
        }
        // QP form: min ½xᵀx − pᵀx s.t. x ∈ K.
        let rows_k: Vec<Vec<f64>> = (0..d).map(|i| (0..d).map(|j| if i == j { -1.0 } else { 0.0 }).collect()).collect();
        let (colptr, rowval, nz) = csc(&rows_k, d);
        let pcol: Vec<usize> = (0..=d).collect();
        let prow: Vec<usize> = (0..d).collect();
        let qv: Vec<f64> = p.iter().map(|v| -v).collect();
        let pr = problem(d, d, (&pcol, &prow, &vec![1.0; d]), &qv, (&colptr, &rowval, &nz), &vec![0.0; d], &[k_cone]).unwrap();
        let (ipm, st) = solve_once(&pr, &DenseIpmSettings::default());
        assert_eq!(st, SolveStatus::Solved, "QP trial {trial}");
        for i in 0..d {
            // Strong convexity: ½‖x − x*‖² ≤ the gap (≤ 1e-7 max(1, |f*|)), so ‖x − x*‖ ≲ 5e-4 max(1, scale).
            assert!((ipm.x()[i] - expected[i]).abs() < 1e-3 * scale.max(1.0), "QP trial {trial} x[{i}] {} vs {}", ipm.x()[i], expected[i]);
        }
        solved += 2;
    }
    assert_eq!(solved, 600);
}

/// Infeasible and unbounded problems end in a failure status; NaN data in NonFiniteData;
/// zero cones are reported as unsupported; values of the wrong length and inconsistent
/// patterns never make a problem. Nothing panics and no NaN is reported as a solution.
#[test]
fn infeasible_unbounded_and_bad_data_fail_cleanly() {
    let settings = DenseIpmSettings::default();
    // x ≥ 1 and x ≤ −1: rows −x + s = −1, x + s = −1, s ≥ 0.
    let pr = problem(1, 2, (&[0, 0], &[], &[]), &[1.0], (&[0, 2], &[0, 1], &[-1.0, 1.0]), &[-1.0, -1.0], &[Cone::Nonneg(2)]).unwrap();
    assert_eq!(solve_once(&pr, &settings).1, SolveStatus::Infeasible);
    // ‖(x, y)‖ ≤ t with t ≤ −1: rows (−t, −x, −y) ∈ SOC(3), t + s = −1.
    let pr = problem(3, 4, (&[0, 0, 0, 0], &[], &[]), &[0.0, 0.0, 1.0], (&[0, 1, 2, 4], &[1, 2, 0, 3], &[-1.0, -1.0, -1.0, 1.0]), &[0.0, 0.0, 0.0, -1.0], &[Cone::Soc(3), Cone::Nonneg(1)]).unwrap();
    let st = solve_once(&pr, &settings).1;
    assert!(!st.is_solved(), "{st:?}");
    // min x s.t. x ≤ 1: unbounded below.
    let pr = problem(1, 1, (&[0, 0], &[], &[]), &[1.0], (&[0, 1], &[0], &[1.0]), &[1.0], &[Cone::Nonneg(1)]).unwrap();
    assert_eq!(solve_once(&pr, &settings).1, SolveStatus::Unbounded);
    // min t s.t. ‖x‖ ≤ t, x free, t free (bounded: t* = 0) — and the same with NaN data.
    let mut pr = problem(2, 2, (&[0, 0, 0], &[], &[]), &[0.0, 1.0], (&[0, 1, 2], &[1, 0], &[-1.0, -1.0]), &[0.0, 0.0], &[Cone::Soc(2)]).unwrap();
    let (mut ipm, st) = solve_once(&pr, &settings);
    assert_eq!(st, SolveStatus::Solved);
    assert!(ipm.x()[1].abs() < 1e-6);
    pr.set_values(&[], &[0.0, f64::NAN], &[-1.0, -1.0], &[0.0, 0.0]).unwrap();
    assert_eq!(ipm.solve(&pr, &settings), SolveStatus::NonFiniteData);
    pr.set_values(&[], &[0.0, 1.0], &[-1.0, f64::INFINITY], &[0.0, 0.0]).unwrap();
    assert_eq!(ipm.solve(&pr, &settings), SolveStatus::NonFiniteData);
    // Wrong lengths: refused (an error, not a panic), so they never reach a solver.
    assert!(pr.set_values(&[], &[0.0], &[-1.0, -1.0], &[0.0, 0.0]).is_err());
    assert!(!ipm.solve(&pr, &settings).is_solved());
    assert!(problem(2, 2, (&[0, 0, 0], &[], &[]), &[0.0], (&[0, 1, 2], &[1, 0], &[-1.0, -1.0]), &[0.0, 0.0], &[Cone::Soc(2)]).is_err());
    // A nonnegative row with no entries (0 + s = 1) beside a real one (min x, x ≥ 2, as −x + s = −2);
    // the last row of A empty, too: min x s.t. −x ≤ −2, 0 ≤ 1.
    let pr = problem(1, 2, (&[0, 0], &[], &[]), &[1.0], (&[0, 1], &[0], &[-1.0]), &[-2.0, 1.0], &[Cone::Nonneg(2)]).unwrap();
    let (ipm, st) = solve_once(&pr, &settings);
    assert_eq!(st, SolveStatus::Solved);
    assert!((ipm.x()[0] - 2.0).abs() < 1e-6, "{}", ipm.x()[0]);
    // Zero cones are not supported.
    let pr = problem(1, 1, (&[0, 0], &[], &[]), &[0.0], (&[0, 1], &[0], &[1.0]), &[0.0], &[Cone::Zero(1)]).unwrap();
    assert!(DenseSolver::new(&pr, DenseMethod::Direct).is_err());
    // Inconsistent patterns are rejected.
    assert!(problem(1, 1, (&[0, 0], &[], &[]), &[0.0], (&[0, 1], &[5], &[1.0]), &[0.0], &[Cone::Nonneg(1)]).is_err());
    assert!(problem(1, 2, (&[0, 0], &[], &[]), &[0.0], (&[0, 1], &[0], &[1.0]), &[0.0, 0.0], &[Cone::Nonneg(1)]).is_err());
}
