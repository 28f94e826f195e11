//! The outcome of one solve, whichever backend ran it.

/// Outcome of one level's solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolveStatus {
    /// Not attempted (an earlier level failed, or no step yet).
    NotRun,
    Solved,
    /// Solved to Clarabel's reduced tolerances; its solution is used.
    AlmostSolved,
    Infeasible,
    Unbounded,
    IterationLimit,
    TimeLimit,
    NumericalError,
    /// Clarabel stopped for lack of progress (usually ill-conditioning).
    InsufficientProgress,
    /// The problem data had a NaN or infinity (not handed to the solver).
    NonFiniteData,
    /// The solver returned a non-finite solution.
    NonFiniteSolution,
}

impl SolveStatus {
    /// A failure of the numerics rather than of the problem (worth a retry with a fresh solver).
    pub fn is_numerical(&self) -> bool {
        matches!(self, SolveStatus::NumericalError | SolveStatus::InsufficientProgress | SolveStatus::NonFiniteSolution)
    }

    /// True if the level's solution is used.
    pub fn is_solved(&self) -> bool {
        matches!(self, SolveStatus::Solved | SolveStatus::AlmostSolved)
    }
}
