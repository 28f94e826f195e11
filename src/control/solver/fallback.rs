//! The fallback chain of one level, in one place: which backend solves it, and
//! what happens when that fails.
//!
//! * The values are checked once: non-finite data end in
//!   [`SolveStatus::NonFiniteData`] before any backend sees them.
//! * [`SolverBackend::Dense`]: the level's dense solver (made at its first solve:
//!   the null-space reduction for a level with equality rows when
//!   [`ControllerSettings::dense_equality_rows`], none for such a level otherwise),
//!   warm-started from the previous control tick's solution; a status that is not
//!   `Solved` or `AlmostSolved` falls through to Clarabel (reported as `retried`,
//!   its iterations added).
//! * Clarabel: the persistent solver, updated in place; a numerical failure gets
//!   one more try with a fresh solver (a persistent solver keeps the
//!   equilibration of its first problem), reported as `retried`.

use super::backend::Backend;
use super::clarabel::{ClarabelBackend, ClarabelFactor};
use super::dense::{DenseBackend, DenseIpmProfile, DenseIpmSettings, DenseMethod};
use super::problem::{Finite, Problem};
use super::status::SolveStatus;
use crate::control::settings::{ControllerSettings, SolverBackend};

/// One level's problem, its solvers and the outcome of its last solve.
pub(crate) struct LevelSolver {
    pub problem: Problem,
    clarabel: ClarabelBackend,
    /// The dense solver for this level's pattern (made at its first dense solve).
    dense: DenseState,
    /// Primal solution of the last solve that solved (n).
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
    /// The dense solver takes this level's equality rows (null-space reduction)
    /// whatever [`ControllerSettings::dense_equality_rows`] says: the conic holds of
    /// skipped levels ([`crate::control::SkippedHold::Equality`]).
    null_space: bool,
}

/// Whether a level has a dense solver.
enum DenseState {
    Untried,
    /// A pattern the dense solvers do not take (or are not to take): always Clarabel.
    Unsupported,
    Ready(Box<DenseBackend>),
}

impl DenseState {
    fn make(problem: &Problem, settings: &ControllerSettings, null_space: bool) -> DenseState {
        let method = if problem.has_equality_rows() {
            if !(settings.dense_equality_rows || null_space) {
                return DenseState::Unsupported;
            }
            DenseMethod::NullSpace
        } else {
            DenseMethod::Direct
        };
        DenseBackend::new(problem, method).map_or(DenseState::Unsupported, |d| DenseState::Ready(Box::new(d)))
    }
}

impl LevelSolver {
    pub fn new(problem: Problem) -> LevelSolver {
        let n = problem.n();
        LevelSolver {
            problem,
            clarabel: ClarabelBackend::default(),
            dense: DenseState::Untried,
            x: vec![0.0; n],
            status: SolveStatus::NotRun,
            iterations: 0,
            retried: false,
            backend: SolverBackend::Clarabel,
            dense_solved_at: 0,
            null_space: false,
        }
    }

    /// A level whose equality rows the dense solver reduces away (see `null_space`).
    pub fn with_null_space(mut self) -> LevelSolver {
        self.null_space = true;
        self
    }

    /// A placeholder (no allocation) while a level is taken out of its structure.
    pub fn empty() -> LevelSolver {
        LevelSolver::new(Problem::empty())
    }

    /// Builds this level's solvers ahead of its first solve, so that the first
    /// step on this structure allocates nothing: the dense solver (with
    /// [`SolverBackend::Dense`]) and the Clarabel solver, which is the dense one's
    /// fallback, factored once on the data assembled at construction. Data that
    /// Clarabel rejects leave it to be built at the first solve that needs it.
    pub fn prepare(&mut self, settings: &ControllerSettings) {
        if settings.solver == SolverBackend::Dense && matches!(self.dense, DenseState::Untried) {
            self.dense = DenseState::make(&self.problem, settings, self.null_space);
        }
        if let Some(finite) = self.problem.finite() {
            self.clarabel.prepare(finite, settings);
        }
    }

    /// Solves the problem's current values with the backend of `settings.solver` and
    /// the fallbacks of the [module docs](self). `tick` numbers the control steps: the
    /// dense solver warm-starts only from the solution of the step just before (see
    /// [`ControllerSettings::dense_warm_start`]). `on_dense_failure` sees the problem,
    /// the last x before this solve, the dense status and iterations of a dense solve
    /// that failed, before Clarabel takes the level over (the `PTSC_DENSE_DUMP` writer).
    pub fn solve(&mut self, settings: &ControllerSettings, tick: u64, mut on_dense_failure: impl FnMut(&Problem, &[f64], SolveStatus, u32)) -> SolveStatus {
        let Some(finite) = self.problem.finite() else {
            self.status = SolveStatus::NonFiniteData;
            self.iterations = 0;
            self.retried = false;
            self.backend = settings.solver;
            return self.status;
        };
        let (mut dense_iterations, mut attempted) = (0, false);
        if settings.solver == SolverBackend::Dense {
            if matches!(self.dense, DenseState::Untried) {
                self.dense = DenseState::make(&self.problem, settings, self.null_space);
            }
            if let DenseState::Ready(d) = &mut self.dense {
                let st = dense_settings(settings, self.dense_solved_at + 1 == tick);
                let status = d.solve(finite, &st);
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
                on_dense_failure(&self.problem, &self.x, status, dense_iterations);
            }
        }
        self.backend = SolverBackend::Clarabel;
        let (status, iterations, retried) = solve_clarabel(&mut self.clarabel, finite, settings);
        if status.is_solved() {
            self.x.copy_from_slice(self.clarabel.x());
        }
        self.status = status;
        self.iterations = iterations + dense_iterations;
        self.retried = retried | attempted;
        status
    }

    /// The size of Clarabel's KKT system for this level and of its LDLᵀ factor
    /// (None until this level has a Clarabel solver).
    pub fn clarabel_factor(&self) -> Option<ClarabelFactor> {
        self.clarabel.factor(&self.problem)
    }

    /// The dense solver's profile (None if this level has none); `reset` zeroes it.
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
}

/// The dense solver's settings for a level of a controller with `settings`: its
/// tolerances, iteration limit and profiling, and its warm start when `warm` (the
/// level was solved by the dense solver at the step just before).
pub fn dense_settings(settings: &ControllerSettings, warm: bool) -> DenseIpmSettings {
    DenseIpmSettings {
        tol_gap_abs: settings.tol_gap,
        tol_gap_rel: settings.tol_gap,
        tol_feas: settings.tol_feas,
        max_iter: settings.max_iter,
        profile: settings.solver_profile,
        warm_start: if warm { settings.dense_warm_start } else { 0.0 },
        ..DenseIpmSettings::default()
    }
}

/// Clarabel, and with a persistent solver one more try with a fresh one after a
/// numerical failure: (status, iterations of both tries, whether it retried).
fn solve_clarabel(clarabel: &mut ClarabelBackend, problem: Finite<'_>, settings: &ControllerSettings) -> (SolveStatus, u32, bool) {
    let status = clarabel.solve(problem, settings);
    if settings.persistent_solvers && status.is_numerical() {
        let first = clarabel.iterations();
        clarabel.reset();
        let status = clarabel.solve(problem, settings);
        return (status, clarabel.iterations() + first, true);
    }
    (status, clarabel.iterations(), false)
}
