//! The solver layer: one conic problem in Clarabel's standard form in, its
//! solution out, whichever backend solves it.
//!
//! * `problem`: the validated [`Problem`] (P, q, A, b, cones; patterns fixed,
//!   checked once when it is made), the `Sink` that writes its matrices (the
//!   pattern recorded once, then the values filled in place), and [`Finite`],
//!   the once-per-solve finiteness check that the backends take.
//! * `backend`: what a backend is to the fallback chain.
//! * `clarabel`: the Clarabel backend (persistent, updated in place).
//! * `dense`: the crate's dense interior-point method and its null-space
//!   reduction for equality rows (private; [`DenseSolver`] is its public face for
//!   tests and diagnostics).
//! * `fallback`: a level's solvers and the fallback chain (dense → Clarabel →
//!   a fresh Clarabel), the one place that decides who solves.
//!
//! Nothing here knows about tasks, levels' meaning or JSON: the controller's
//! assembly writes problems, `control::dump` turns them into JSON at the edge.

mod backend;
mod clarabel;
mod dense;
mod fallback;
mod problem;
mod status;

pub use clarabel::ClarabelFactor;
pub use dense::{DenseIpmProfile, DenseIpmSettings, DenseMethod, DenseSolver};
pub use fallback::dense_settings;
pub use problem::{Cone, Csc, Finite, Problem};
pub use status::SolveStatus;

pub(crate) use dense::{dot4, with_avx2};
pub(crate) use fallback::LevelSolver;
pub(crate) use problem::{PatternRecorder, Sink};
