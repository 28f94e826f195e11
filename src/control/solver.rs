//! Solver glue: fixed-pattern sparse matrices, the standard conic form of one
//! level, and a persistent Clarabel solver that is updated in place.
//!
//! Each level's problem is written by one assembly function through a [`Sink`]:
//! once into a [`PatternRecorder`] (which fixes the sparsity pattern and the
//! cone layout), then every step into a [`PatternFiller`] that writes the values
//! straight into the recorded slots. Because the same code writes both, the
//! order of entries is the same by construction; explicit zeros are kept, so
//! Clarabel's `update_A`/`update_P` can overwrite the values in place (this needs
//! `presolve_enable = false` and `input_sparse_dropzeros = false`).

use super::dense_ipm::{DenseIpm, DenseIpmProfile, DenseIpmSettings};
use super::null_space::NullSpaceIpm;
use super::output::SolveStatus;
use super::settings::{ControllerSettings, SolverBackend};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use serde::Serialize;

/// Receives matrix entries in a fixed order.
pub(crate) trait Sink {
    fn entry(&mut self, row: usize, col: usize, value: f64);
}

/// Records the (row, col) of every entry, in order.
#[derive(Default)]
pub(crate) struct PatternRecorder {
    pub rows: Vec<usize>,
    pub cols: Vec<usize>,
    pub values: Vec<f64>,
}

impl Sink for PatternRecorder {
    fn entry(&mut self, row: usize, col: usize, value: f64) {
        self.rows.push(row);
        self.cols.push(col);
        self.values.push(value);
    }
}

/// A CSC matrix with a fixed pattern and the slot of each recorded entry.
#[derive(Clone, Debug)]
pub(crate) struct FixedCsc {
    pub m: usize,
    pub n: usize,
    pub colptr: Vec<usize>,
    pub rowval: Vec<usize>,
    pub nzval: Vec<f64>,
    /// Entry k of the assembly order lives at `nzval[slot[k]]`.
    slot: Vec<usize>,
    #[cfg(debug_assertions)]
    entry_rc: Vec<(usize, usize)>,
}

impl FixedCsc {
    /// From recorded entries; entries must not repeat a (row, col).
    pub fn from_recorder(m: usize, n: usize, rec: &PatternRecorder) -> FixedCsc {
        let nnz = rec.rows.len();
        let mut order: Vec<usize> = (0..nnz).collect();
        order.sort_by_key(|&k| (rec.cols[k], rec.rows[k]));
        let mut colptr = vec![0usize; n + 1];
        let mut rowval = Vec::with_capacity(nnz);
        let mut nzval = Vec::with_capacity(nnz);
        let mut slot = vec![0usize; nnz];
        for (pos, &k) in order.iter().enumerate() {
            debug_assert!(rec.rows[k] < m && rec.cols[k] < n);
            if pos > 0 {
                let prev = order[pos - 1];
                debug_assert!(
                    (rec.cols[prev], rec.rows[prev]) != (rec.cols[k], rec.rows[k]),
                    "duplicate entry ({}, {})",
                    rec.rows[k],
                    rec.cols[k]
                );
            }
            colptr[rec.cols[k] + 1] += 1;
            rowval.push(rec.rows[k]);
            nzval.push(rec.values[k]);
            slot[k] = pos;
        }
        for c in 0..n {
            colptr[c + 1] += colptr[c];
        }
        FixedCsc {
            m,
            n,
            colptr,
            rowval,
            nzval,
            slot,
            #[cfg(debug_assertions)]
            entry_rc: rec.rows.iter().copied().zip(rec.cols.iter().copied()).collect(),
        }
    }

    pub fn to_clarabel(&self) -> CscMatrix<f64> {
        CscMatrix::new(self.m, self.n, self.colptr.clone(), self.rowval.clone(), self.nzval.clone())
    }

    pub fn to_json(&self) -> CscJson {
        CscJson { m: self.m, n: self.n, colptr: self.colptr.clone(), rowval: self.rowval.clone(), nzval: self.nzval.clone() }
    }

    pub fn filler(&mut self) -> PatternFiller<'_> {
        PatternFiller { csc: self, next: 0 }
    }
}

/// Writes values into the slots of a [`FixedCsc`], in the recorded order.
pub(crate) struct PatternFiller<'a> {
    csc: &'a mut FixedCsc,
    next: usize,
}

impl PatternFiller<'_> {
    /// True if exactly the recorded number of entries was written.
    pub fn complete(&self) -> bool {
        self.next == self.csc.slot.len()
    }
}

impl Sink for PatternFiller<'_> {
    #[inline]
    fn entry(&mut self, row: usize, col: usize, value: f64) {
        let k = self.next;
        #[cfg(debug_assertions)]
        debug_assert_eq!(self.csc.entry_rc.get(k), Some(&(row, col)), "assembly order changed");
        let _ = (row, col);
        if let Some(&s) = self.csc.slot.get(k) {
            self.csc.nzval[s] = value;
        }
        self.next += 1;
    }
}

/// Cone layout in row order (Clarabel's convention: in an SOC the first entry bounds the norm of the rest).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Cone {
    Zero(usize),
    Nonneg(usize),
    Soc(usize),
}

impl Cone {
    fn clarabel(&self) -> SupportedConeT<f64> {
        match *self {
            Cone::Zero(k) => SupportedConeT::ZeroConeT(k),
            Cone::Nonneg(k) => SupportedConeT::NonnegativeConeT(k),
            Cone::Soc(k) => SupportedConeT::SecondOrderConeT(k),
        }
    }
    fn json(&self) -> ConeJson {
        match *self {
            Cone::Zero(k) => ConeJson::Zero(k),
            Cone::Nonneg(k) => ConeJson::Nonneg(k),
            Cone::Soc(k) => ConeJson::Soc(k),
        }
    }
}

/// A sparse matrix as written to JSON dumps.
#[derive(Clone, Debug, Serialize)]
pub struct CscJson {
    pub m: usize,
    pub n: usize,
    pub colptr: Vec<usize>,
    pub rowval: Vec<usize>,
    pub nzval: Vec<f64>,
}

/// A cone as written to JSON dumps: `{"zero": k}`, `{"nonneg": k}` or `{"soc": k}`.
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ConeJson {
    Zero(usize),
    Nonneg(usize),
    Soc(usize),
}

/// One level's problem in Clarabel's standard form, min ½xᵀPx + qᵀx s.t.
/// Ax + s = b, s ∈ K (P upper triangular), with the solution found for it.
#[derive(Clone, Debug, Serialize)]
pub struct StandardForm {
    #[serde(rename = "P")]
    pub p: CscJson,
    pub q: Vec<f64>,
    #[serde(rename = "A")]
    pub a: CscJson,
    pub b: Vec<f64>,
    pub cones: Vec<ConeJson>,
    pub x: Vec<f64>,
    pub status: String,
}

/// Size of one level's KKT system as Clarabel factors it (its sparse LDLᵀ, QDLDL
/// with AMD ordering): what makes a formulation cheap or dear to Clarabel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClarabelFactor {
    /// n + m of the level's standard form, plus 2 per SOC of dimension > 4 (Clarabel's sparse expansion).
    pub dimension: usize,
    /// Nonzeros of the KKT matrix's upper triangle.
    pub nnz_kkt: usize,
    /// Nonzeros of the factor L (the fill-in is what costs time).
    pub nnz_l: usize,
}

/// One level's problem data with a fixed structure, and its solver.
pub(crate) struct LevelProblem {
    pub p: FixedCsc,
    pub q: Vec<f64>,
    pub a: FixedCsc,
    pub b: Vec<f64>,
    pub cones: Vec<Cone>,
    solver: Option<DefaultSolver<f64>>,
    /// The dense solver for this level's pattern (made at its first dense solve).
    dense: DenseState,
    /// Primal solution of the last solve (n).
    pub x: Vec<f64>,
    pub status: SolveStatus,
    pub iterations: u32,
    /// True if the last solve needed a second attempt: a fresh Clarabel solver after a
    /// numerical failure, or Clarabel after the dense solver failed.
    pub retried: bool,
    /// The solver that produced the last result.
    pub backend: SolverBackend,
    /// Control tick of the last dense solve that succeeded (a warm start needs the previous tick's).
    dense_solved_at: u64,
}

/// Whether a level has a dense solver.
enum DenseState {
    Untried,
    /// A pattern the dense solvers do not take: always Clarabel.
    Unsupported,
    Ready(Box<DenseSolver>),
}

/// The dense solver of a level: [`DenseIpm`] itself, or through the null-space
/// reduction of its equality rows ([`NullSpaceIpm`], the QP's levels).
enum DenseSolver {
    Plain(DenseIpm),
    NullSpace(NullSpaceIpm),
}

impl DenseSolver {
    fn new(level: &LevelProblem, settings: &ControllerSettings) -> Option<DenseSolver> {
        let cones: Vec<ConeJson> = level.cones.iter().map(|c| c.json()).collect();
        let (p, a) = (&level.p, &level.a);
        if cones.iter().any(|c| matches!(c, ConeJson::Zero(k) if *k > 0)) {
            if !settings.dense_equality_rows {
                return None;
            }
            NullSpaceIpm::new(a.n, a.m, &p.colptr, &p.rowval, &a.colptr, &a.rowval, &cones).ok().map(DenseSolver::NullSpace)
        } else {
            DenseIpm::new(a.n, a.m, &p.colptr, &p.rowval, &a.colptr, &a.rowval, &cones).ok().map(DenseSolver::Plain)
        }
    }
    fn solve(&mut self, p: &[f64], q: &[f64], a: &[f64], b: &[f64], st: &DenseIpmSettings) -> SolveStatus {
        match self {
            DenseSolver::Plain(d) => d.solve(p, q, a, b, st),
            DenseSolver::NullSpace(d) => d.solve(p, q, a, b, st),
        }
    }
    fn x(&self) -> &[f64] {
        match self {
            DenseSolver::Plain(d) => d.x(),
            DenseSolver::NullSpace(d) => d.x(),
        }
    }
    fn iterations(&self) -> u32 {
        match self {
            DenseSolver::Plain(d) => d.iterations(),
            DenseSolver::NullSpace(d) => d.iterations(),
        }
    }
    fn profile(&self) -> &DenseIpmProfile {
        match self {
            DenseSolver::Plain(d) => d.profile(),
            DenseSolver::NullSpace(d) => d.profile(),
        }
    }
    fn reset_profile(&mut self) {
        match self {
            DenseSolver::Plain(d) => d.reset_profile(),
            DenseSolver::NullSpace(d) => d.reset_profile(),
        }
    }
}

impl LevelProblem {
    pub fn new(p: FixedCsc, q: Vec<f64>, a: FixedCsc, b: Vec<f64>, cones: Vec<Cone>) -> LevelProblem {
        let n = a.n;
        LevelProblem {
            p,
            q,
            a,
            b,
            cones,
            solver: None,
            dense: DenseState::Untried,
            x: vec![0.0; n],
            status: SolveStatus::NotRun,
            iterations: 0,
            retried: false,
            backend: SolverBackend::Clarabel,
            dense_solved_at: 0,
        }
    }

    /// A placeholder (no allocation) while a level is taken out of its structure.
    pub fn empty() -> LevelProblem {
        let e = FixedCsc { m: 0, n: 0, colptr: Vec::new(), rowval: Vec::new(), nzval: Vec::new(), slot: Vec::new(), #[cfg(debug_assertions)] entry_rc: Vec::new() };
        LevelProblem {
            p: e.clone(),
            q: Vec::new(),
            a: e,
            b: Vec::new(),
            cones: Vec::new(),
            solver: None,
            dense: DenseState::Untried,
            x: Vec::new(),
            status: SolveStatus::NotRun,
            iterations: 0,
            retried: false,
            backend: SolverBackend::Clarabel,
            dense_solved_at: 0,
        }
    }

    /// Solves with the current values, with the backend of `settings.solver`.
    /// Dense: the level's [`DenseIpm`] (made at the first solve; [`NullSpaceIpm`] if the
    /// level has equality rows and `settings.dense_equality_rows`, else Clarabel); if the
    /// dense solver does not end in `Solved` or `AlmostSolved`, Clarabel solves it (the latter reported as `retried`; `backend` says which solver's
    /// result this is). Clarabel: reuses the solver (values updated in place) when
    /// `settings.persistent_solvers`, else rebuilds it.
    /// Builds this level's solvers ahead of its first solve, so that the first
    /// step on this structure allocates nothing: the dense solver (with
    /// [`SolverBackend::Dense`]) and the Clarabel solver, which is the dense one's
    /// fallback, factored once on the data assembled at construction. Data that
    /// Clarabel rejects leave it to be built at the first solve that needs it.
    pub fn prepare(&mut self, settings: &ControllerSettings) {
        if settings.solver == SolverBackend::Dense && matches!(self.dense, DenseState::Untried) {
            self.dense = DenseSolver::new(self, settings).map_or(DenseState::Unsupported, |d| DenseState::Ready(Box::new(d)));
        }
        let finite = self.a.nzval.iter().chain(&self.b).chain(&self.p.nzval).chain(&self.q).all(|x| x.is_finite());
        if settings.persistent_solvers && self.solver.is_none() && finite {
            let cones: Vec<SupportedConeT<f64>> = self.cones.iter().map(|c| c.clarabel()).collect();
            self.solver = DefaultSolver::new(&self.p.to_clarabel(), &self.q, &self.a.to_clarabel(), &self.b, &cones, clarabel_settings(settings)).ok();
        }
    }

    /// `tick` numbers the control steps: the dense solver warm-starts only from the
    /// solution of the step just before (see [`ControllerSettings::dense_warm_start`]).
    pub fn solve(&mut self, settings: &ControllerSettings, tick: u64) -> SolveStatus {
        if settings.solver == SolverBackend::Dense {
            if !(self.a.nzval.iter().chain(&self.b).chain(&self.p.nzval).chain(&self.q).all(|x| x.is_finite())) {
                self.status = SolveStatus::NonFiniteData;
                self.iterations = 0;
                self.retried = false;
                self.backend = SolverBackend::Dense;
                return self.status;
            }
            if matches!(self.dense, DenseState::Untried) {
                self.dense = DenseSolver::new(self, settings).map_or(DenseState::Unsupported, |d| DenseState::Ready(Box::new(d)));
            }
            let mut dense_iterations = 0;
            let mut attempted = false;
            if let DenseState::Ready(d) = &mut self.dense {
                let st = DenseIpmSettings {
                    tol_gap_abs: settings.tol_gap,
                    tol_gap_rel: settings.tol_gap,
                    tol_feas: settings.tol_feas,
                    max_iter: settings.max_iter,
                    profile: settings.solver_profile,
                    warm_start: if self.dense_solved_at + 1 == tick { settings.dense_warm_start } else { 0.0 },
                    ..DenseIpmSettings::default()
                };
                let status = d.solve(&self.p.nzval, &self.q, &self.a.nzval, &self.b, &st);
                // AlmostSolved (reduced tolerances, after the full ones could not be met) is
                // accepted as the controller accepts Clarabel's AlmostSolved.
                if status.is_solved() {
                    self.dense_solved_at = tick;
                    self.x.copy_from_slice(d.x());
                    self.iterations = d.iterations();
                    self.status = status;
                    self.retried = false;
                    self.backend = SolverBackend::Dense;
                    return status;
                }
                dense_iterations = d.iterations();
                attempted = true;
                self.dump_dense_failure(status, dense_iterations);
            }
            let status = self.solve_clarabel(settings);
            self.iterations += dense_iterations;
            self.retried |= attempted;
            return status;
        }
        self.solve_clarabel(settings)
    }

    /// Debug aid: with `PTSC_DENSE_DUMP=<dir>` (native only), a level problem the dense
    /// solver did not solve is written to `<dir>/dense_fail_<k>.json` in the
    /// [`StandardForm`] format (`status` = the dense status, `x` = the last x before
    /// this solve). Reads the environment only on a failure (which falls back to Clarabel).
    #[cfg(not(target_arch = "wasm32"))]
    fn dump_dense_failure(&self, status: SolveStatus, iterations: u32) {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let Some(dir) = std::env::var_os("PTSC_DENSE_DUMP") else { return };
        let k = COUNT.fetch_add(1, Ordering::Relaxed);
        let mut f = self.standard_form();
        f.status = format!("{status:?} after {iterations} iterations");
        if let Ok(text) = serde_json::to_string(&f) {
            let _ = std::fs::write(std::path::Path::new(&dir).join(format!("dense_fail_{k}.json")), text);
        }
    }
    #[cfg(target_arch = "wasm32")]
    fn dump_dense_failure(&self, _status: SolveStatus, _iterations: u32) {}

    fn solve_clarabel(&mut self, settings: &ControllerSettings) -> SolveStatus {
        self.backend = SolverBackend::Clarabel;
        let status = self.solve_once(settings);
        // A persistent solver keeps the equilibration (scaling) of its first
        // problem; when a later problem fails numerically with it, a fresh
        // solver (new scaling, new factorization) gets one more try.
        if settings.persistent_solvers && status.is_numerical() {
            self.solver = None;
            let iterations = self.iterations;
            let status = self.solve_once(settings);
            self.iterations += iterations;
            self.retried = true;
            return status;
        }
        self.retried = false;
        status
    }

    fn solve_once(&mut self, settings: &ControllerSettings) -> SolveStatus {
        self.status = SolveStatus::NumericalError;
        self.iterations = 0;
        if !(self.a.nzval.iter().chain(&self.b).chain(&self.p.nzval).chain(&self.q).all(|x| x.is_finite())) {
            self.status = SolveStatus::NonFiniteData;
            return self.status;
        }
        let reuse = settings.persistent_solvers && self.solver.is_some();
        if reuse {
            let s = self.solver.as_mut().expect("checked");
            let ok = s.update_A(&self.a.nzval).is_ok()
                && s.update_b(&self.b).is_ok()
                && s.update_P(&self.p.nzval).is_ok()
                && s.update_q(&self.q).is_ok();
            if !ok {
                self.solver = None;
            }
        }
        if self.solver.is_none() || !settings.persistent_solvers {
            let cones: Vec<SupportedConeT<f64>> = self.cones.iter().map(|c| c.clarabel()).collect();
            match DefaultSolver::new(&self.p.to_clarabel(), &self.q, &self.a.to_clarabel(), &self.b, &cones, clarabel_settings(settings)) {
                Ok(s) => self.solver = Some(s),
                Err(_) => {
                    self.solver = None;
                    return self.status;
                }
            }
        }
        let Some(solver) = self.solver.as_mut() else { return self.status };
        solver.solve();
        let sol = &solver.solution;
        self.iterations = sol.iterations;
        self.status = match sol.status {
            SolverStatus::Solved => SolveStatus::Solved,
            SolverStatus::AlmostSolved => SolveStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => SolveStatus::Infeasible,
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => SolveStatus::Unbounded,
            SolverStatus::MaxIterations => SolveStatus::IterationLimit,
            SolverStatus::MaxTime => SolveStatus::TimeLimit,
            SolverStatus::InsufficientProgress => SolveStatus::InsufficientProgress,
            _ => SolveStatus::NumericalError,
        };
        if self.status.is_solved() {
            if sol.x.iter().all(|x| x.is_finite()) {
                self.x.copy_from_slice(&sol.x);
            } else {
                self.status = SolveStatus::NonFiniteSolution;
            }
        }
        self.status
    }

    /// The size of Clarabel's KKT system for this level and of its LDLᵀ factor
    /// (None until this level has a Clarabel solver).
    pub fn clarabel_factor(&self) -> Option<ClarabelFactor> {
        self.solver.as_ref().map(|s| {
            let info = &s.info.linsolver;
            // Clarabel keeps an SOC of dimension > 4 sparse with 2 extra rows and columns.
            let expanded = self.cones.iter().filter(|c| matches!(c, Cone::Soc(d) if *d > 4)).count();
            ClarabelFactor { dimension: self.a.n + self.a.m + 2 * expanded, nnz_kkt: info.nnzA, nnz_l: info.nnzL }
        })
    }

    /// The dense solver's profile (None if this level has none).
    pub fn dense_profile(&mut self, reset: bool) -> Option<DenseIpmProfile> {
        match &mut self.dense {
            DenseState::Ready(d) => {
                let p = *d.profile();
                if reset {
                    d.reset_profile();
                }
                Some(p)
            }
            _ => None,
        }
    }

    /// The problem and its last solution in JSON form.
    pub fn standard_form(&self) -> StandardForm {
        StandardForm {
            p: self.p.to_json(),
            q: self.q.clone(),
            a: self.a.to_json(),
            b: self.b.clone(),
            cones: self.cones.iter().map(|c| c.json()).collect(),
            x: self.x.clone(),
            status: format!("{:?}", self.status),
        }
    }
}

/// Clarabel settings from the controller's.
pub(crate) fn clarabel_settings(s: &ControllerSettings) -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        max_iter: s.max_iter,
        tol_gap_abs: s.tol_gap,
        tol_gap_rel: s.tol_gap,
        tol_feas: s.tol_feas,
        equilibrate_enable: s.equilibrate,
        iterative_refinement_enable: s.iterative_refinement,
        static_regularization_constant: s.static_regularization,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        direct_solve_method: "qdldl".to_string(),
        max_threads: 1,
        ..DefaultSettings::default()
    }
}
