//! The dense solver with equality rows (`DenseMethod::NullSpace`, the QP's
//! levels on `SolverBackend::Dense`) against Clarabel and against closed forms.
//!
//! * Every QP level problem of the recorded kick and balance sequences, as the
//!   Clarabel controller assembled it, solved again: same status, objective
//!   within what two solvers stopping at a 1e-7 relative gap may differ by, the
//!   equality rows met to rounding.
//! * Two QP controllers (Clarabel; Dense with `dense_equality_rows`) stepped on the same states: same
//!   statuses and q̈, and the dense backend solved every level itself.
//! * Seeded equality-constrained projections (closed-form optimum); a rank-deficient
//!   E and non-finite data end in failure statuses, without a panic.

use ptsc::control::dump::{standard_forms, ConeJson, StandardForm};
use ptsc::control::presets::{apply_sequence_targets, humanoid_controller, reference_sequence, HumanoidGains, HumanoidStack, SequenceKind};
use ptsc::control::solver::{Cone, Csc, DenseIpmSettings, DenseMethod, DenseSolver, Problem};
use ptsc::control::{ControlStatus, ControllerSettings, Formulation, SolveStatus, SolverBackend};
use ptsc::model::Data;

fn objective(f: &StandardForm, x: &[f64]) -> f64 {
    let mut v = f.q.iter().zip(x).map(|(q, x)| q * x).sum::<f64>();
    for c in 0..f.p.n {
        for k in f.p.colptr[c]..f.p.colptr[c + 1] {
            let r = f.p.rowval[k];
            let w = if r == c { 0.5 } else { 1.0 };
            v += w * f.p.nzval[k] * x[r] * x[c];
        }
    }
    v
}

/// max over the zero-cone rows of |(Ax − b)_r| / max(1, |b_r|).
fn equality_residual(f: &StandardForm, x: &[f64]) -> f64 {
    let mut ax = vec![0.0; f.a.m];
    for c in 0..f.a.n {
        for k in f.a.colptr[c]..f.a.colptr[c + 1] {
            ax[f.a.rowval[k]] += f.a.nzval[k] * x[c];
        }
    }
    let mut row = 0;
    let mut worst = 0.0f64;
    for cone in &f.cones {
        let (k, eq) = match *cone {
            ConeJson::Zero(k) => (k, true),
            ConeJson::Nonneg(k) | ConeJson::Soc(k) => (k, false),
        };
        if eq {
            for r in row..row + k {
                worst = worst.max((ax[r] - f.b[r]).abs() / f.b[r].abs().max(1.0));
            }
        }
        row += k;
    }
    worst
}

#[test]
fn null_space_matches_clarabel_on_recorded_qp_levels() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let gains = HumanoidGains::default();
    let (mut compared, mut failures, mut worst_ratio, mut worst_eq, mut max_dx) = (0, 0, 0.0f64, 0.0f64, 0.0f64);
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.004).unwrap();
        let recorder = ControllerSettings { formulation: Formulation::Qp, solver: SolverBackend::Clarabel, skip_achieved_levels: false, ..ControllerSettings::default() };
        let (mut ctrl, ids) = humanoid_controller(&model, recorder, &seq[0].q, &gains, HumanoidStack::Kick).unwrap();
        let mut data = Data::new(&model);
        for s in &seq {
            apply_sequence_targets(&model, &mut ctrl, &ids, &gains, s, &mut data).unwrap();
            ctrl.step(&model, &s.q, &s.v, s.support).unwrap();
            for (k, f) in standard_forms(&ctrl).iter().enumerate() {
                if f.status != "Solved" {
                    continue;
                }
                let pr = f.problem().expect("a valid problem");
                let mut ipm = DenseSolver::new(&pr, DenseMethod::NullSpace).expect("supported");
                let st = ipm.solve(&pr, &DenseIpmSettings::default());
                if !st.is_solved() {
                    failures += 1;
                    eprintln!("{kind:?} t={} level {}: {st:?} after {} iterations", s.t, k + 1, ipm.iterations());
                    continue;
                }
                let (oc, od) = (objective(f, &f.x), objective(f, ipm.x()));
                // Both stop at a 1e-7 relative gap with residuals 1e-7 relative to the data scale.
                let bmax = f.b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let xmax = f.x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let bound = 10.0 * 1e-7 * (2.0 * oc.abs().max(1.0) + bmax + xmax);
                worst_ratio = worst_ratio.max((oc - od).abs() / bound);
                worst_eq = worst_eq.max(equality_residual(f, ipm.x()));
                // q̈ (the first nv variables) is unique at the last level, whose pose task
                // covers every joint (earlier levels leave directions free).
                let nv = model.nv;
                if k + 1 == ctrl.level_rows().len() {
                    let scale = f.x[..nv].iter().fold(1.0f64, |a, v| a.max(v.abs()));
                    max_dx = max_dx.max(f.x[..nv].iter().zip(&ipm.x()[..nv]).fold(0.0f64, |a, (p, q)| a.max((p - q).abs())) / scale);
                }
                compared += 1;
            }
        }
    }
    println!("{failures} failures; {compared} QP level problems: worst |Δobjective| / bound = {worst_ratio:.3}, equality rows to {worst_eq:.2e}, last level's max |Δq̈|∞/‖q̈‖∞ = {max_dx:.2e}");
    assert_eq!(failures, 0, "the dense solver should solve every QP level Clarabel solved");
    assert!(worst_ratio < 1.0, "objective {worst_ratio}");
    assert!(worst_eq < 1e-9, "equality rows {worst_eq:.3e}");
    assert!(max_dx < 2e-3, "q̈ {max_dx:.3e}");
    assert!(compared > 1000);
}

#[test]
fn dense_qp_controller_matches_clarabel_qp_controller() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let gains = HumanoidGains::default();
    let (mut max_dqdd, mut max_de, mut steps, mut fallbacks, mut levels) = (0.0f64, 0.0f64, 0, 0, 0);
    for kind in [SequenceKind::Kick, SequenceKind::Balance] {
        let seq = reference_sequence(&model, kind, 0.005).unwrap();
        let make = |solver| {
            let settings = ControllerSettings { formulation: Formulation::Qp, solver, dense_equality_rows: true, ..ControllerSettings::default() };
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
                assert_eq!(la.status.is_solved(), lb.status.is_solved(), "{kind:?} t={}: {:?} vs {:?}", s.t, la.status, lb.status);
                assert_eq!(la.skipped, lb.skipped, "{kind:?} t={}", s.t);
                if !lb.skipped {
                    levels += 1;
                    fallbacks += (lb.backend != SolverBackend::Dense) as usize;
                }
            }
            let maxdiff = |x: &[f64], y: &[f64]| x.iter().zip(y).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
            let maxabs = |x: &[f64]| x.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            max_dqdd = max_dqdd.max(maxdiff(&a.qacc, &b.qacc) / maxabs(&a.qacc));
            max_de = max_de.max(maxdiff(&a.task_errors, &b.task_errors) / maxabs(&a.task_errors));
            steps += 1;
        }
    }
    println!("{steps} steps, {levels} level solves, {fallbacks} fell back to Clarabel: max |Δq̈|∞/‖q̈‖∞ = {max_dqdd:.3e}, max |Δe|∞/max(1,‖e‖∞) = {max_de:.3e}");
    assert_eq!(fallbacks, 0);
    assert!(max_dqdd < 2e-3 && max_de < 5e-3, "q̈ {max_dqdd:.3e}, e {max_de:.3e}");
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

/// min ½‖x − p‖² s.t. E x = d, x ≤ 10⁴ (never active): x* = p − Eᵀ(EEᵀ)⁻¹(Ep − d).
struct Projection {
    n: usize,
    me: usize,
    e: Vec<Vec<f64>>,
    p_colptr: Vec<usize>,
    p_rowval: Vec<usize>,
    p: Vec<f64>,
    q: Vec<f64>,
    a_colptr: Vec<usize>,
    a_rowval: Vec<usize>,
    a: Vec<f64>,
    b: Vec<f64>,
    cones: Vec<Cone>,
    expected: Vec<f64>,
}

fn projection(rng: &mut Rng, n: usize, me: usize) -> Projection {
    let e: Vec<Vec<f64>> = (0..me).map(|_| (0..n).map(|_| rng.uniform()).collect()).collect();
    let d: Vec<f64> = (0..me).map(|_| rng.uniform()).collect();
    let pt: Vec<f64> = (0..n).map(|_| 3.0 * rng.uniform()).collect();
    // A = [E; I] (zero cone, then nonneg), column by column.
    let (mut a_colptr, mut a_rowval, mut a) = (vec![0], Vec::new(), Vec::new());
    for c in 0..n {
        for (r, row) in e.iter().enumerate() {
            a_rowval.push(r);
            a.push(row[c]);
        }
        a_rowval.push(me + c);
        a.push(1.0);
        a_colptr.push(a_rowval.len());
    }
    let mut b = d.clone();
    b.extend(std::iter::repeat_n(1e4, n));
    // Closed form: solve (EEᵀ) λ = Ep − d by Gaussian elimination.
    let mut g: Vec<Vec<f64>> = (0..me).map(|i| (0..me).map(|j| (0..n).map(|c| e[i][c] * e[j][c]).sum()).collect()).collect();
    let mut r: Vec<f64> = (0..me).map(|i| (0..n).map(|c| e[i][c] * pt[c]).sum::<f64>() - d[i]).collect();
    for k in 0..me {
        for i in k + 1..me {
            let f = g[i][k] / g[k][k];
            for j in k..me {
                g[i][j] -= f * g[k][j];
            }
            r[i] -= f * r[k];
        }
    }
    let mut lam = vec![0.0; me];
    for k in (0..me).rev() {
        lam[k] = (r[k] - (k + 1..me).map(|j| g[k][j] * lam[j]).sum::<f64>()) / g[k][k];
    }
    let expected: Vec<f64> = (0..n).map(|c| pt[c] - (0..me).map(|i| e[i][c] * lam[i]).sum::<f64>()).collect();
    Projection {
        n,
        me,
        e,
        p_colptr: (0..=n).collect(),
        p_rowval: (0..n).collect(),
        p: vec![1.0; n],
        q: pt.iter().map(|v| -v).collect(),
        a_colptr,
        a_rowval,
        a,
        b,
        cones: vec![Cone::Zero(me), Cone::Nonneg(n)],
        expected,
    }
}

impl Projection {
    /// The problem with this projection's values (None if they do not fit its pattern).
    fn problem_with(&self, p: &[f64], a: &[f64], b: &[f64]) -> Option<Problem> {
        let pm = Csc::new(self.n, self.n, self.p_colptr.clone(), self.p_rowval.clone(), p.to_vec()).ok()?;
        let am = Csc::new(self.me + self.n, self.n, self.a_colptr.clone(), self.a_rowval.clone(), a.to_vec()).ok()?;
        Problem::new(pm, self.q.clone(), am, b.to_vec(), self.cones.clone()).ok()
    }
    fn problem(&self) -> Problem {
        self.problem_with(&self.p, &self.a, &self.b).unwrap()
    }
    fn solver(&self, pr: &Problem) -> DenseSolver {
        DenseSolver::new(pr, DenseMethod::NullSpace).unwrap()
    }
}

#[test]
fn random_equality_projections_have_known_optima() {
    let mut rng = Rng(0x5eed_2026);
    for trial in 0..200 {
        let n = 3 + trial % 9;
        let me = 1 + trial % (n - 1);
        let pr = projection(&mut rng, n, me);
        let problem = pr.problem();
        let mut ipm = pr.solver(&problem);
        let st = ipm.solve(&problem, &DenseIpmSettings::default());
        assert_eq!(st, SolveStatus::Solved, "trial {trial} (n {n}, me {me})");
        for c in 0..n {
            assert!((ipm.x()[c] - pr.expected[c]).abs() < 1e-5, "trial {trial} x[{c}] {} vs {}", ipm.x()[c], pr.expected[c]);
        }
        for (i, row) in pr.e.iter().enumerate() {
            let ex: f64 = row.iter().zip(ipm.x()).map(|(a, x)| a * x).sum();
            assert!((ex - pr.b[i]).abs() < 1e-10, "trial {trial} row {i}");
        }
    }
}

#[test]
fn rank_deficient_and_non_finite_data_fail_cleanly() {
    let mut rng = Rng(7);
    let mut pr = projection(&mut rng, 6, 3);
    // Row 2 := row 0 + row 1 (in A's values: column c holds E[0..3][c] at slots c·4 + 0..3).
    for c in 0..pr.n {
        let base = c * (pr.me + 1);
        pr.a[base + 2] = pr.a[base] + pr.a[base + 1];
    }
    pr.b[2] = pr.b[0] + pr.b[1];
    let mut problem = pr.problem();
    let mut ipm = pr.solver(&problem);
    assert_eq!(ipm.solve(&problem, &DenseIpmSettings::default()), SolveStatus::NumericalError);
    let mut bad = pr.b.clone();
    bad[0] = f64::NAN;
    problem.set_values(&pr.p, &pr.q, &pr.a, &bad).unwrap();
    assert_eq!(ipm.solve(&problem, &DenseIpmSettings::default()), SolveStatus::NonFiniteData);
    // Wrong lengths are refused: such values never reach a solver.
    assert!(problem.set_values(&pr.p, &pr.q, &pr.a[1..], &pr.b).is_err());
    assert!(pr.problem_with(&pr.p, &pr.a[1..], &pr.b).is_none());
    // Equality rows only (no cone left for the reduced problem): min ½‖x‖² s.t. x₀ + x₁ = 1.
    let csc = |m, colptr: &[usize], rowval: &[usize], nzval: &[f64]| Csc::new(m, 2, colptr.to_vec(), rowval.to_vec(), nzval.to_vec()).unwrap();
    let eq = Problem::new(csc(2, &[0, 1, 2], &[0, 1], &[1.0, 1.0]), vec![0.0, 0.0], csc(1, &[0, 1, 2], &[0, 0], &[1.0, 1.0]), vec![1.0], vec![Cone::Zero(1)]).unwrap();
    let mut eq_only = DenseSolver::new(&eq, DenseMethod::NullSpace).unwrap();
    let st = eq_only.solve(&eq, &DenseIpmSettings::default());
    assert!(st.is_solved(), "{st:?}");
    assert!((eq_only.x()[0] - 0.5).abs() < 1e-6 && (eq_only.x()[1] - 0.5).abs() < 1e-6, "{:?}", eq_only.x());
    // More equality rows than variables is refused at construction.
    let over = Problem::new(csc(2, &[0, 0, 0], &[], &[]), vec![0.0, 0.0], csc(3, &[0, 3, 6], &[0, 1, 2, 0, 1, 2], &[0.0; 6]), vec![0.0; 3], vec![Cone::Zero(3)]).unwrap();
    assert!(DenseSolver::new(&over, DenseMethod::NullSpace).is_err());
}
