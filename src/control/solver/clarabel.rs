//! The Clarabel backend: one persistent Clarabel 0.11 solver per problem (sparse
//! KKT system, QDLDL with AMD ordering), its data updated in place when the
//! pattern allows (`update_A`, `update_b`, `update_P`, `update_q`; presolve off and
//! explicit zeros kept), else rebuilt.

use super::backend::Backend;
use super::problem::{Cone, Csc, Finite, Problem};
use super::status::SolveStatus;
use crate::control::settings::ControllerSettings;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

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

/// A Clarabel solver for one problem, made at its first solve (or [`ClarabelBackend::prepare`]).
#[derive(Default)]
pub(crate) struct ClarabelBackend {
    solver: Option<DefaultSolver<f64>>,
    iterations: u32,
}

impl ClarabelBackend {
    /// Builds the solver ahead of its first solve (with `settings.persistent_solvers`),
    /// factored once on the current values; data Clarabel rejects leave it to the first solve.
    pub(crate) fn prepare(&mut self, problem: Finite<'_>, settings: &ControllerSettings) {
        if settings.persistent_solvers && self.solver.is_none() {
            self.solver = build(problem.problem(), settings).ok();
        }
    }

    /// Drops the solver: the next solve builds a fresh one (new equilibration, new factorization).
    pub(crate) fn reset(&mut self) {
        self.solver = None;
    }

    /// The size of the KKT system and of its LDLᵀ factor (None until there is a solver).
    pub(crate) fn factor(&self, problem: &Problem) -> Option<ClarabelFactor> {
        self.solver.as_ref().map(|s| {
            let info = &s.info.linsolver;
            // Clarabel keeps an SOC of dimension > 4 sparse with 2 extra rows and columns.
            let expanded = problem.cones().iter().filter(|c| matches!(c, Cone::Soc(d) if *d > 4)).count();
            ClarabelFactor { dimension: problem.a().n() + problem.a().m() + 2 * expanded, nnz_kkt: info.nnzA, nnz_l: info.nnzL }
        })
    }
}

impl Backend for ClarabelBackend {
    type Settings = ControllerSettings;

    /// Reuses the solver (values updated in place) with `settings.persistent_solvers`,
    /// else builds one for this solve.
    fn solve(&mut self, problem: Finite<'_>, settings: &ControllerSettings) -> SolveStatus {
        self.iterations = 0;
        let pr = problem.problem();
        if let Some(s) = self.solver.as_mut().filter(|_| settings.persistent_solvers) {
            let ok = s.update_A(pr.a().nzval_vec()).is_ok()
                && s.update_b(pr.b_vec()).is_ok()
                && s.update_P(pr.p().nzval_vec()).is_ok()
                && s.update_q(pr.q_vec()).is_ok();
            if !ok {
                self.solver = None;
            }
        }
        if self.solver.is_none() || !settings.persistent_solvers {
            match build(pr, settings) {
                Ok(s) => self.solver = Some(s),
                Err(_) => {
                    self.solver = None;
                    return SolveStatus::NumericalError;
                }
            }
        }
        let Some(solver) = self.solver.as_mut() else { return SolveStatus::NumericalError };
        solver.solve();
        let sol = &solver.solution;
        self.iterations = sol.iterations;
        let status = match sol.status {
            SolverStatus::Solved => SolveStatus::Solved,
            SolverStatus::AlmostSolved => SolveStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => SolveStatus::Infeasible,
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => SolveStatus::Unbounded,
            SolverStatus::MaxIterations => SolveStatus::IterationLimit,
            SolverStatus::MaxTime => SolveStatus::TimeLimit,
            SolverStatus::InsufficientProgress => SolveStatus::InsufficientProgress,
            _ => SolveStatus::NumericalError,
        };
        if status.is_solved() && !sol.x.iter().all(|x| x.is_finite()) {
            return SolveStatus::NonFiniteSolution;
        }
        status
    }

    fn x(&self) -> &[f64] {
        self.solver.as_ref().map_or(&[], |s| &s.solution.x)
    }

    fn iterations(&self) -> u32 {
        self.iterations
    }
}

/// A new solver for the problem's current values.
fn build(problem: &Problem, settings: &ControllerSettings) -> Result<DefaultSolver<f64>, clarabel::solver::SolverError> {
    let cones: Vec<SupportedConeT<f64>> = problem.cones().iter().map(clarabel_cone).collect();
    DefaultSolver::new(&csc(problem.p()), problem.q(), &csc(problem.a()), problem.b(), &cones, clarabel_settings(settings))
}

fn csc(m: &Csc) -> CscMatrix<f64> {
    CscMatrix::new(m.m(), m.n(), m.colptr().to_vec(), m.rowval().to_vec(), m.nzval().to_vec())
}

fn clarabel_cone(c: &Cone) -> SupportedConeT<f64> {
    match *c {
        Cone::Zero(k) => SupportedConeT::ZeroConeT(k),
        Cone::Nonneg(k) => SupportedConeT::NonnegativeConeT(k),
        Cone::Soc(k) => SupportedConeT::SecondOrderConeT(k),
    }
}

/// Clarabel settings from the controller's: its tolerances and iteration limit,
/// presolve off and explicit zeros kept (in-place updates), QDLDL, one thread.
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
