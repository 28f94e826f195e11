//! The dense backend: a primal-dual interior-point method for small conic
//! problems ([`ipm`]: Mehrotra predictor-corrector, Nesterov-Todd scaling, normal
//! equations N = P + AᵀW⁻²A over the level's n ≈ 45 variables), and for problems
//! with equality rows the reduction to their null space ([`null_space`], one
//! Householder QR per solve) that hands the rest to the same method.
//!
//! Files: `ipm` (the method), `pattern` (A by cone blocks), `cones` (cone
//! algebra), `linalg` (dense linear algebra), `null_space`, `settings`
//! (settings and profile). Everything is sized when a solver is made for one
//! problem's pattern; a solve allocates nothing.

mod cones;
mod ipm;
mod linalg;
mod null_space;
mod pattern;
mod settings;
/// The kernels before the panels, the reference of `linalg`'s bit tests.
#[cfg(test)]
mod textbook;

pub(crate) use linalg::{dot4, with_avx2};
pub use settings::{DenseIpmProfile, DenseIpmSettings};

use super::backend::Backend;
use super::problem::{Finite, Problem};
use super::status::SolveStatus;
use crate::error::UnsupportedProblem;
use ipm::DenseIpm;
use null_space::NullSpaceIpm;

/// Which dense method solves a problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DenseMethod {
    /// The interior-point method on the problem as it is (no equality rows).
    Direct,
    /// Equality rows (zero cones) removed by the null-space reduction first;
    /// needs at least one equality row and fewer than the variables.
    NullSpace,
}

/// A dense solver for one problem's pattern: the method itself, or through the
/// null-space reduction of its equality rows (the QP's levels).
pub(crate) enum DenseBackend {
    Direct(DenseIpm),
    NullSpace(NullSpaceIpm),
}

impl DenseBackend {
    pub(crate) fn new(problem: &Problem, method: DenseMethod) -> Result<DenseBackend, UnsupportedProblem> {
        let (p, a) = (problem.p(), problem.a());
        match method {
            DenseMethod::Direct => {
                DenseIpm::new(a.n(), a.m(), p.colptr(), p.rowval(), a.colptr(), a.rowval(), problem.cones()).map(DenseBackend::Direct)
            }
            DenseMethod::NullSpace => {
                NullSpaceIpm::new(a.n(), a.m(), p.colptr(), p.rowval(), a.colptr(), a.rowval(), problem.cones()).map(DenseBackend::NullSpace)
            }
        }
    }

    /// Counters and (with [`DenseIpmSettings::profile`]) times since the last reset.
    pub(crate) fn profile(&self) -> &DenseIpmProfile {
        match self {
            DenseBackend::Direct(d) => d.profile(),
            DenseBackend::NullSpace(d) => d.profile(),
        }
    }

    pub(crate) fn reset_profile(&mut self) {
        match self {
            DenseBackend::Direct(d) => d.reset_profile(),
            DenseBackend::NullSpace(d) => d.reset_profile(),
        }
    }

    /// Cholesky factorizations of N in the last solve.
    fn factorizations(&self) -> u32 {
        match self {
            DenseBackend::Direct(d) => d.factorizations(),
            DenseBackend::NullSpace(d) => d.factorizations(),
        }
    }

    /// A solve of non-finite data: [`SolveStatus::NonFiniteData`], no warm start from it.
    fn reject_non_finite(&mut self) -> SolveStatus {
        match self {
            DenseBackend::Direct(d) => d.reject_non_finite(),
            DenseBackend::NullSpace(d) => d.reject_non_finite(),
        }
    }
}

impl Backend for DenseBackend {
    type Settings = DenseIpmSettings;

    fn solve(&mut self, problem: Finite<'_>, settings: &DenseIpmSettings) -> SolveStatus {
        let pr = problem.problem();
        match self {
            DenseBackend::Direct(d) => d.solve(pr.p().nzval(), pr.q(), pr.a().nzval(), pr.b(), settings),
            DenseBackend::NullSpace(d) => d.solve(pr.p().nzval(), pr.q(), pr.a().nzval(), pr.b(), settings),
        }
    }

    fn x(&self) -> &[f64] {
        match self {
            DenseBackend::Direct(d) => d.x(),
            DenseBackend::NullSpace(d) => d.x(),
        }
    }

    fn iterations(&self) -> u32 {
        match self {
            DenseBackend::Direct(d) => d.iterations(),
            DenseBackend::NullSpace(d) => d.iterations(),
        }
    }
}

/// The dense backend on its own, for tests and diagnostics (`examples/dense_replay`):
/// made for one [`Problem`]'s pattern, it solves that problem (or a clone of it)
/// with whatever values it holds. The controller reaches it through its level
/// solver's fallback chain instead.
pub struct DenseSolver {
    backend: DenseBackend,
    pattern: u64,
}

impl DenseSolver {
    /// A solver for `problem`'s pattern. Fails if `method` does not take it
    /// ([`DenseMethod::Direct`] with equality rows, [`DenseMethod::NullSpace`]
    /// without any or with as many as variables).
    pub fn new(problem: &Problem, method: DenseMethod) -> Result<DenseSolver, UnsupportedProblem> {
        Ok(DenseSolver { backend: DenseBackend::new(problem, method)?, pattern: problem.pattern_id() })
    }

    /// Solves `problem`'s current values: [`SolveStatus::NonFiniteData`] if one is not
    /// finite, [`SolveStatus::NumericalError`] for a problem of another pattern.
    pub fn solve(&mut self, problem: &Problem, settings: &DenseIpmSettings) -> SolveStatus {
        if problem.pattern_id() != self.pattern {
            return SolveStatus::NumericalError;
        }
        match problem.finite() {
            Some(f) => self.backend.solve(f, settings),
            None => self.backend.reject_non_finite(),
        }
    }

    /// Primal solution x of the last solve (n); meaningful when its status is solved.
    pub fn x(&self) -> &[f64] {
        self.backend.x()
    }

    /// Newton steps of the last solve.
    pub fn iterations(&self) -> u32 {
        self.backend.iterations()
    }

    /// Cholesky factorizations of the last solve (iterations + 1 unless N needed more regularization).
    pub fn factorizations(&self) -> u32 {
        self.backend.factorizations()
    }
}
