//! What a control step returns: torques, forces, accelerations, per-level
//! errors, solver statuses and a timing breakdown (the telemetry the page plots).

use super::settings::SolverBackend;
use super::solver::SolveStatus;
use crate::spatial::Vector3;

/// Overall outcome of a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlStatus {
    /// No step yet.
    NotRun,
    /// Every level solved.
    Ok,
    /// Level `failed_level` (1-based) failed; the solution of the levels above it is used.
    Degraded { failed_level: usize },
    /// The first level failed; the torques are the fallback (see [`super::Fallback`]).
    Fallback { used_last_torques: bool },
}

/// Report of one priority level.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelReport {
    pub status: SolveStatus,
    pub iterations: u32,
    /// ‖W_k e_k‖ at this level's solution (its objective z*), in weighted task-rate units.
    pub error_norm: f64,
    /// Wall time of this level's solve (s), including the update of the solver's data.
    pub solve_time: f64,
    /// True if the first attempt failed and a second one produced this report: a
    /// fresh Clarabel solver after a numerical failure of the persistent one, or
    /// Clarabel after the dense solver did not solve the level.
    pub retried: bool,
    /// The solver whose result this is (with [`SolverBackend::Dense`] selected, a level
    /// with equality rows (unless [`super::ControllerSettings::dense_equality_rows`]) or
    /// one the dense solver failed on is Clarabel's).
    pub backend: SolverBackend,
    /// Not solved on its own: it was exact at the previous step and the next solved
    /// level held it at zero error (see [`super::ControllerSettings::skip_achieved_levels`]).
    pub skipped: bool,
    /// ε_k of eq. (22): how far the levels below may move this level's errors,
    /// ‖W_k(e_k − e*_k)‖ ≤ ε_k (0 with exact holds), in its weighted units.
    pub hold_epsilon: f64,
}

impl Default for LevelReport {
    fn default() -> Self {
        LevelReport { status: SolveStatus::NotRun, iterations: 0, error_norm: 0.0, solve_time: 0.0, retried: false, backend: SolverBackend::Clarabel, skipped: false, hold_epsilon: 0.0 }
    }
}

/// Time spent in the parts of a step (s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timing {
    /// H, C q̇ + G, A_G, Jacobians and biases, task rows and commands.
    pub dynamics: f64,
    /// The LᵀL factorization, H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)], Λ_tτ⁻¹, Λ_ts⁻¹, b_t (conic) or nothing (QP).
    pub operational: f64,
    /// Writing every level's problem data.
    pub assembly: f64,
    /// Clarabel (update and solve), summed over levels.
    pub solve: f64,
    /// The whole step.
    pub total: f64,
}

/// The result of a control step. Buffers are sized once; a step overwrites them.
#[derive(Clone, Debug)]
pub struct ControlOutput {
    pub status: ControlStatus,
    /// Actuator commands τ (nu), in the model's actuator order (N·m for the humanoid's motors).
    pub tau: Vec<f64>,
    /// q̈ from eq. (2) with τ and the contact forces (nv).
    pub qacc: Vec<f64>,
    /// Contact force at every contact point of every foot (world axes, N; zero off support).
    pub forces: Vec<Vector3<f64>>,
    /// Task errors e = ṙ_c − (A q̈ + Ȧ q̇) of every task row in the stack, in stack order (eq. 14).
    pub task_errors: Vec<f64>,
    /// One report per level.
    pub levels: Vec<LevelReport>,
    pub timing: Timing,
}

impl ControlOutput {
    pub(crate) fn new(nu: usize, nv: usize, npoints: usize) -> ControlOutput {
        ControlOutput {
            status: ControlStatus::NotRun,
            tau: vec![0.0; nu],
            qacc: vec![0.0; nv],
            forces: vec![Vector3::zeros(); npoints],
            task_errors: Vec::new(),
            levels: Vec::new(),
            timing: Timing::default(),
        }
    }

    /// Total normal force (N), summed over all contact points.
    pub fn total_normal_force(&self) -> f64 {
        self.forces.iter().map(|f| f.z).sum()
    }
}
