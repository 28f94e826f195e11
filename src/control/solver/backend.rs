//! What every solver backend is to the fallback chain: it solves a problem whose
//! values were found finite and leaves its x and iteration count to be read.
//! Called once per level solve (static dispatch: the chain holds each backend by
//! its type), never inside a backend's iterations.

use super::problem::Finite;
use super::status::SolveStatus;

pub(crate) trait Backend {
    /// What the backend needs besides the problem (tolerances, warm start, …).
    type Settings;

    /// Solves the problem's current values. A status that [`SolveStatus::is_solved`]
    /// comes with a finite [`Backend::x`].
    fn solve(&mut self, problem: Finite<'_>, settings: &Self::Settings) -> SolveStatus;

    /// Primal solution of the last solve (meaningful when it solved).
    fn x(&self) -> &[f64];

    /// Iterations of the last solve.
    fn iterations(&self) -> u32;
}
