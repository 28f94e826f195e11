//! Settings and profile counters of the dense interior-point method ([`super::DenseIpm`]).

use web_time::Instant;

/// Settings of `DenseIpm`; the defaults are Clarabel's (with the controller's tolerances).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenseIpmSettings {
    /// Absolute duality-gap tolerance (objective units). Default 1e-7.
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance (dimensionless). Default 1e-7.
    pub tol_gap_rel: f64,
    /// Relative primal and dual residual tolerance (dimensionless). Default 1e-7.
    pub tol_feas: f64,
    /// Infeasibility certificate tolerances (absolute, relative), as Clarabel's. Default 1e-8, 1e-8.
    pub tol_infeas_abs: f64,
    pub tol_infeas_rel: f64,
    /// Reduced tolerances for [`crate::control::SolveStatus::AlmostSolved`] at the iteration limit or a stall
    /// (gap absolute and relative, feasibility). Default 5e-5, 5e-5, 1e-4 (Clarabel's).
    pub reduced_tol_gap: f64,
    pub reduced_tol_feas: f64,
    /// Newton steps per solve. Default 100.
    pub max_iter: u32,
    /// Diagonal regularization of N relative to its largest diagonal entry (dimensionless);
    /// the refinement removes its effect. Default 1e-13.
    pub regularization: f64,
    /// Iterative-refinement steps per normal-equation solve (at most). Default 3.
    pub refinement_steps: u32,
    /// Fraction of the distance to the cone boundary a step may go. Default 0.99.
    pub step_fraction: f64,
    /// Refine a Newton direction only until its reduced-KKT residual is below
    /// `1e-3 · (‖r‖∞ + μ)` (an inexact Newton step: a small fraction of what the step
    /// is to remove, r the current primal and dual residuals, μ the complementarity),
    /// with the fixed floor of `refinement_steps`' tolerance below it. False refines
    /// every direction to that floor. Default true.
    pub adaptive_refinement: bool,
    /// Start from the previous solve's solution (x, z; s = b − Ax), each cone's s and z
    /// pushed into the interior by `warm_start` × its size (an SOC's at least the mean
    /// of the SOCs of its dimension, see `push_into_cone`), when the previous solve
    /// succeeded; 0 starts cold (the least-squares point) every time. Default 0.
    pub warm_start: f64,
    /// Accumulate [`DenseIpmProfile`] timers (a clock read per part and iteration). Default false.
    pub profile: bool,
    /// Debug aid: print each iteration's residuals, gap, μ and step to stderr. Default false.
    pub trace: bool,
}

/// Where a `DenseIpm`'s time goes, summed over solves since the last reset (seconds;
/// only with [`DenseIpmSettings::profile`], counters always).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DenseIpmProfile {
    pub solves: u64,
    pub iterations: u64,
    /// Normal-equation solves with N's factor (initial point, Newton directions, refinement).
    pub factor_solves: u64,
    /// Refinement corrections applied (each one factor solve plus products with A, Aᵀ).
    pub refinements: u64,
    /// Copying A into the solver's storage and the J-Grams A_bᵀJA_b.
    pub load: f64,
    /// Residuals and convergence tests.
    pub residuals: f64,
    /// NT scaling and λ.
    pub scaling: f64,
    /// Assembling N = P + AᵀW⁻²A.
    pub form_n: f64,
    /// Cholesky factorization of N.
    pub cholesky: f64,
    /// Newton directions: the first solve of each (right-hand side, factor solve, Δz).
    pub solves_time: f64,
    /// Iterative refinement of the directions.
    pub refinement: f64,
    /// Step lengths, the corrector's right-hand side and the update of the iterates.
    pub step: f64,
    /// The initial point (one factorization and solve).
    pub start: f64,
}

impl DenseIpmProfile {
    /// Adds another profile's counts and times.
    pub fn add(&mut self, o: &DenseIpmProfile) {
        self.solves += o.solves;
        self.iterations += o.iterations;
        self.factor_solves += o.factor_solves;
        self.refinements += o.refinements;
        self.load += o.load;
        self.residuals += o.residuals;
        self.scaling += o.scaling;
        self.form_n += o.form_n;
        self.cholesky += o.cholesky;
        self.solves_time += o.solves_time;
        self.refinement += o.refinement;
        self.step += o.step;
        self.start += o.start;
    }
}

/// A clock that is read only when profiling.
pub(super) struct Clock {
    on: bool,
    last: Option<Instant>,
}

impl Clock {
    pub(super) fn new(on: bool) -> Clock {
        Clock { on, last: if on { Some(Instant::now()) } else { None } }
    }
    /// Seconds since the last lap (0 when off).
    #[inline]
    pub(super) fn lap(&mut self) -> f64 {
        if !self.on {
            return 0.0;
        }
        let now = Instant::now();
        let dt = self.last.map_or(0.0, |t| (now - t).as_secs_f64());
        self.last = Some(now);
        dt
    }
}

impl Default for DenseIpmSettings {
    fn default() -> Self {
        DenseIpmSettings {
            tol_gap_abs: 1e-7,
            tol_gap_rel: 1e-7,
            tol_feas: 1e-7,
            tol_infeas_abs: 1e-8,
            tol_infeas_rel: 1e-8,
            reduced_tol_gap: 5e-5,
            reduced_tol_feas: 1e-4,
            max_iter: 100,
            regularization: 1e-13,
            refinement_steps: 3,
            step_fraction: 0.99,
            adaptive_refinement: true,
            warm_start: 0.0,
            profile: false,
            trace: false,
        }
    }
}
