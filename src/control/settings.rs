//! Controller settings: one plain struct, every field documented with its unit and default.

/// Which optimization problem realizes the priority stack.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulation {
    /// The paper's conic formulation (Table I, eqs. 14-23): per level, variables
    /// (τ, F_sp, z) (and e when [`ErrorVariables::Explicit`]), exact friction cones.
    Conic,
    /// The QP baseline (eqs. 10-12): per level, variables (q̈, τ, f) with
    /// N-sided friction pyramids and the support constraint J_s q̈ + J̇_s q̇ = 0.
    Qp,
}

crate::named_enum!(Formulation, "formulation" { Conic => "conic", Qp => "qp" });

/// How the task errors e appear in the conic problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorVariables {
    /// e is substituted by b_t − Λ_tτ⁻¹τ − Λ_ts⁻¹F (eq. 21) inside the cones:
    /// fewer variables, no equality rows; the faster form (docs/performance.md).
    Eliminated,
    /// e is a variable (one per task row that the level optimizes or holds) tied
    /// by eq. (21) as equality rows, literally as in Table I. More variables
    /// and rows, and less robust with Clarabel: on the humanoid in flight it
    /// stalls (insufficient progress) where the eliminated form solves, unless
    /// iterative refinement is on.
    Explicit,
    /// Not in the paper: q̈ is kept as a variable with eq. (2) as equality rows,
    /// and e = ṙ_c − A_t q̈ − Ȧ_t q̇ is written into the cones, so that no H⁻¹
    /// and no dense Λ block is needed: the same cones and objective as Table I,
    /// with the tree-sparse rows of the QP baseline. Variables (q̈, τ, F, z).
    /// For a sparse solver such as Clarabel the dense Λ blocks cost more in
    /// the KKT factorization than the variables they eliminate.
    Accelerations,
}

crate::named_enum!(ErrorVariables, "error-variable form" {
    Eliminated => "eliminated",
    Explicit => "explicit",
    Accelerations => "accelerations",
});

/// How a conic level states its objective, the size of its weighted error ‖W_k e_k‖.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConicObjective {
    /// min z subject to ‖W_k e_k‖ ≤ z (eqs. 20-21), literally as in Table I: a
    /// linear objective, which the paper's conic solver (MOSEK, 2013) required.
    Epigraph,
    /// min ½‖W_k e_k‖² (with eliminated errors e = b_t − Λx, P = ΛᵀW²Λ dense over
    /// (τ, F_sp); with explicit errors P = W² on e): the same minimizer, no z and
    /// no objective cone. Not the paper's literal form: Clarabel takes quadratic
    /// objectives, and for its sparse LDLᵀ the dense Λ rows cost less as one dense
    /// block of P over the level's variables than as cone rows coupling rows and
    /// variables. Every other constraint of Table I stays (the holds of eq. 22 as
    /// cones, exact friction cones (23), torque limits). About twice as fast on
    /// Clarabel (docs/performance.md). The price is the QP's accuracy class: a squared objective meets the gap
    /// tolerance at errors up to √(2 tol_gap) where the optimum is exact (the
    /// epigraph at tol_gap), so exact levels come back with ‖W e‖ ~ 1e-3 instead of
    /// ~1e-9 (tests/control/conic_objective.rs). The last level's tie-break is
    /// ρ·z*, z* that level's error at its previous solve, so that it weighs
    /// against the error as the epigraph's ρ does (∇½‖We‖² = z ∇‖We‖). Not with
    /// [`ErrorVariables::Accelerations`]. Slower on the dense solver in balance.
    Squared,
}

crate::named_enum!(ConicObjective, "conic objective" { Epigraph => "epigraph", Squared => "squared" });

/// How a level holds the errors of the levels above it (eq. 22).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PriorityHold {
    /// `S_c,k e_k = S_c,k e*` exactly (zero-cone rows; QP: equality rows on the
    /// task accelerations). Sound only when every earlier optimum is interior
    /// to the other constraints: an interior-point solver returns e* only to its
    /// tolerance, and where an earlier level is limited by friction or torque
    /// limits the exact equality leaves the next level without a strictly
    /// feasible point.
    Exact,
    /// `‖W_j (e_j − e*_j)‖ ≤ ε` for every earlier level j, one second-order
    /// cone per level, each around that level's *own* optimum (so the slack does
    /// not accumulate down the stack); the QP uses the box |W_j(ṙ_j − ṙ*_j)| ≤ ε.
    ///
    /// ε_j = `tolerance_multiple · tol_feas · S_j`. The reason: Clarabel's
    /// feasibility tolerance is relative to the data's magnitude, so it returns
    /// e* only to about `tol_feas · S`; a hold thinner than that is, to the
    /// solver, an inconsistent equality, and levels whose optimum is exact
    /// (z* = 0, at the apex of their cone) then end in numerical errors.
    ///
    /// * Conic: S_j = max(1, ‖W_j b_j‖∞), the magnitude of level j's own rows
    ///   of b_t (eq. 17), in that level's units (m/s², rad/s², N, N·m).
    /// * QP: S = max(1, ‖Cq̇ + G‖∞, max |finite torque limit|, ‖W ṙ_c‖∞), one
    ///   ε for every level (the QP's rows are accelerations, and its data scale
    ///   is set by eq. (2)).
    ///
    /// The default multiple, 100, is the smallest tried that solves every
    /// support phase of the humanoid (docs/performance.md).
    Relaxed { tolerance_multiple: f64 },
}

impl PriorityHold {
    /// The default relaxation: 100 × the feasibility tolerance × the data scale.
    pub const DEFAULT: PriorityHold = PriorityHold::Relaxed { tolerance_multiple: 100.0 };
}

/// How a solved level holds the earlier levels that
/// [`ControllerSettings::skip_achieved_levels`] skipped as exact (e*_j = 0,
/// eq. 22 with [`PriorityHold::Relaxed`]), conic formulation only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SkippedHold {
    /// Each as its own thin cone ‖c_j W_j e_j‖ ≤ c_j ε_j, like every other hold.
    Cone,
    /// When every earlier level was skipped: their rows as equalities W_j e_j = 0
    /// (zero-cone rows), which the dense solver removes by the null-space reduction
    /// as it does the QP's eq. (2) and (12). Why: the data of a skipped level's rows
    /// move by far more from step to step than its hold's width, so a warm start
    /// begins far outside that thin cone and spends its iterations pushing back
    /// into it; an equality has no interior to return to. The solution moves by at
    /// most the hold's ε_j (the cone allowed ‖W_j e_j‖ ≤ ε_j, the equality allows 0).
    /// If a level was not skipped, all holds stay cones.
    Equality,
}

crate::named_enum!(SkippedHold, "skipped hold" { Cone => "cone", Equality => "equality" });

/// What the controller outputs when the first level cannot be solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fallback {
    /// The last torques of a step whose first level solved (clipped to the
    /// limits); gravity compensation if there is none yet.
    HoldLastTorques,
    /// The actuated part of G(q) (the torques that would hold the joints
    /// against gravity with the base fixed), clipped to the limits.
    GravityCompensation,
}

/// Which interior-point solver solves each level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverBackend {
    /// Clarabel 0.11 (sparse KKT, LDLᵀ), one persistent solver per level. The reference.
    Clarabel,
    /// The crate's dense interior-point method ([`super::solver`]): normal
    /// equations N = P + AᵀW⁻²A over the level's n ≈ 45 variables, the structure
    /// of each cone exploited. A level with equality rows (the QP,
    /// [`ErrorVariables::Explicit`], [`ErrorVariables::Accelerations`],
    /// [`PriorityHold::Exact`]) is solved by Clarabel unless
    /// [`ControllerSettings::dense_equality_rows`], and so is a level the dense
    /// solver does not solve (reported in [`super::LevelReport::backend`] and `retried`).
    Dense,
}

crate::named_enum!(SolverBackend, "solver" { Clarabel => "clarabel", Dense => "dense" });

/// Whether every level bounds the joint accelerations so that each limited
/// hinge stays inside its `range` (`control/joint_limits.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointLimitRows {
    /// No joint-range rows: the controller bounds torques only (the paper).
    Off,
    /// One braking-bound row per limited hinge in every level (not in the paper).
    On,
}

crate::named_enum!(JointLimitRows, "joint limits" { Off => "off", On => "on" });

/// Settings of the prioritized task-space controller.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSettings {
    /// Conic (paper) or QP (baseline). Default [`Formulation::Conic`].
    pub formulation: Formulation,
    /// Eliminated or explicit task errors in the conic formulation. Default [`ErrorVariables::Eliminated`].
    pub error_variables: ErrorVariables,
    /// Conic formulation: the objective's form. Default [`ConicObjective::Epigraph`] (Table I).
    pub conic_objective: ConicObjective,
    /// Coefficient of friction the controller plans with, μ_ctrl (dimensionless). Default 0.6.
    pub friction_coefficient: f64,
    /// Number of sides N of the QP's friction pyramid (≥ 3), inscribed in the cone. Default 4, as in the paper.
    pub pyramid_sides: usize,
    /// How a level holds the earlier levels' errors, eq. (22). Default [`PriorityHold::DEFAULT`].
    pub priority_hold: PriorityHold,
    /// Clarabel's absolute and relative duality-gap tolerance. Default 1e-7.
    pub tol_gap: f64,
    /// Clarabel's primal/dual feasibility tolerance. Default 1e-7.
    pub tol_feas: f64,
    /// Iteration limit per level solve. Default 100.
    pub max_iter: u32,
    /// Clarabel's data equilibration (scaling). With persistent solvers the
    /// scaling found at the first solve is reused. Default false.
    pub equilibrate: bool,
    /// Clarabel's iterative refinement of each KKT solve. Default false.
    pub iterative_refinement: bool,
    /// Clarabel's static KKT regularization constant (its default is 1e-8):
    /// the QP's objective is flat in τ and f, and straight legs make eq. (12)'s
    /// rows nearly dependent, which 1e-8 does not always carry
    /// (docs/performance.md). Default 1e-6.
    pub static_regularization: f64,
    /// What to output when the first level fails. Default [`Fallback::HoldLastTorques`].
    pub fallback: Fallback,
    /// QP only: weight of ½ρ(‖τ‖² + ‖f‖²) added to every level's objective
    /// (1/(N·m)², 1/N², relative to the task rates' squared units). The QP's
    /// objective does not involve τ or f, and where it is flat in q̈ too (a level
    /// the support constraint already satisfies) the KKT system is singular
    /// but for Clarabel's static regularization (`static_regularization`, which
    /// is what makes those solves reliable; ρ alone does not). ρ > 0 makes each level strictly convex in τ and f
    /// and biases them by O(ρ|τ|). Default 0 (the paper's QP).
    pub qp_regularization: f64,
    /// Keep one Clarabel solver per (support, stack, level) and update it in
    /// place each step (fixed sparsity patterns); false rebuilds every solver
    /// every step (the slow reference path). Default true.
    pub persistent_solvers: bool,
    /// Which solver solves the levels (the tolerances and `max_iter` apply to both;
    /// the Clarabel-only fields to Clarabel). Default [`SolverBackend::Dense`], the
    /// faster (docs/performance.md); with the last level's tie-break
    /// (`force_regularization`) making the planned forces unique, the behaviors
    /// run alike with either. Clarabel stays the reference:
    /// it solves every level the dense solver does not (equality rows, or a failed
    /// dense solve), and the conic/QP ratio is measured with Clarabel on both sides
    /// (and, for comparison, with the dense solver on both: `dense_equality_rows`).
    pub solver: SolverBackend,
    /// Conic formulation (eliminated or explicit errors): ½ρ‖F_sp‖² added to the *last* level's objective
    /// (ρ in (objective units)/N²; the objective z is the level's weighted task
    /// error norm), a tie-break. Why: in double support a level's optimum is a set
    /// (internal forces between the contact points, with the torques that balance
    /// them, do not change q̈), and where in it an interior-point method stops
    /// depends on its path, so two solvers may plan different forces. ρ > 0 makes
    /// the optimum unique, the least-norm forces of the optimal set
    /// (tests/control/force_tiebreak.rs; figures in docs/performance.md). ρ = 0 is the paper's problem. The earlier
    /// levels are unchanged. Default 1e-6.
    pub force_regularization: f64,
    /// Skip the solve of a level that the previous step with the same stack and
    /// support set solved to zero error (z*_k ≤ ε_k / 10, an exactly achievable
    /// level such as the feet in support or the momentum in double support):
    /// its rows are held at zero error, ‖W_k e_k‖ ≤ ε_k, by the next level that
    /// is solved, and that level's feasibility proves the skipped level's optimum
    /// is within ε_k of zero. This is the guarantee of [`PriorityHold::Relaxed`]
    /// (‖W_k e_k‖ ≤ z*_k + ε_k) or a tighter one. If that solve fails, the skipped
    /// levels are solved after all and it is solved again, and they are not
    /// skipped again until a solve finds them exact. The last level is always
    /// solved; skipped levels report 0 iterations and [`super::LevelReport::skipped`].
    /// Applies to both formulations (the QP holds the commanded task rates
    /// instead of the achieved ones), with relaxed holds only. Default true.
    pub skip_achieved_levels: bool,
    /// Conic formulation: the holds of the levels skipped as exact, cones or
    /// equality rows (see [`SkippedHold`]). Default [`SkippedHold::Cone`].
    pub skipped_holds: SkippedHold,
    /// Dense solver only: start each level's solve from that level's solution at the
    /// previous step (the problems change little from one control step to the next),
    /// with every cone's s pushed off its boundary by this fraction of its own size
    /// (at least of the typical size of its kind, so that an unloaded contact point's
    /// friction cone leaves its apex) and z by a tenth of that; 0 starts cold (the
    /// least-squares point) every time. A warm start that fails falls back to Clarabel
    /// like any dense failure (figures in docs/performance.md). Default 0.3.
    pub dense_warm_start: f64,
    /// Dense solver only: solve levels with equality rows (zero cones: every QP level)
    /// with the dense solver too, after reducing them to the rows' null space
    /// ([`super::solver`], one Householder QR per solve); a rank-deficient E falls
    /// back to Clarabel. For the one-solver comparison of `ptsc bench control` and
    /// `ptsc bench closed-loop --solver dense` (the paper ran both formulations on one
    /// solver). Faster than Clarabel on the QP but less accurate there: with the
    /// QP's squared objective the 1e-7 gap is met at weighted task errors ~1e-4
    /// (docs/performance.md). Default false.
    pub dense_equality_rows: bool,
    /// Accumulate the dense solver's per-part timers ([`super::Controller::solver_profile`]);
    /// costs a clock read per part and iteration. Default false.
    pub solver_profile: bool,
    /// Joint-range rows in every level (`control/joint_limits.rs`): per limited
    /// hinge, s·q̈ ≤ the braking bound of its nearer limit. Default [`JointLimitRows::Off`]:
    /// humanoid26's squat rests its ankles on their stops, and with the rows its
    /// jump sweeps fail far more often (docs/robots.md, "Joint ranges in the controller").
    pub joint_limits: JointLimitRows,
    /// How far inside each end of a joint's range the rows stop it, m (rad;
    /// at most a quarter of the range is used). Default 0: at the stop itself
    /// (a margin holds humanoid26's squatting ankles off the stops it leans on).
    pub joint_limit_margin: f64,
    /// The deceleration a the braking curve assumes, rad/s²: a joint moving at
    /// q̇ toward its limit is slowed to √(2 a d) at distance d, and no row asks
    /// for more than 2a back from a limit (so a state past one stays feasible).
    /// Of the order of what the joints do in a jump (a knee extends at up to
    /// ~10 rad/s): a small a brakes them long before their stops. Default 400.
    pub joint_limit_deceleration: f64,
    /// The horizon h over which a row asks for the velocity of the braking
    /// curve, s (the rows act as a critically damped spring of time constant h
    /// at the limit). Default 0.01.
    pub joint_limit_horizon: f64,
    /// The conic formulation's joint-range rows (eliminated or explicit errors): at
    /// most this many, given each step to the limited hinges whose bounds are the
    /// tightest. There q̈ = X(τ, F) − X_h is eliminated, so every row is dense over
    /// the level's variables and costs the dense solver a rank-one update of its
    /// normal equations per iteration; a joint far from its limits has a loose
    /// bound that no optimum touches. The QP (and the conic form with
    /// accelerations), whose rows are one entry each on q̈, keeps one row per
    /// limited hinge. Default 6.
    pub joint_limit_slots: usize,
}

impl Default for ControllerSettings {
    fn default() -> Self {
        ControllerSettings {
            formulation: Formulation::Conic,
            error_variables: ErrorVariables::Eliminated,
            conic_objective: ConicObjective::Epigraph,
            friction_coefficient: 0.6,
            pyramid_sides: 4,
            priority_hold: PriorityHold::DEFAULT,
            tol_gap: 1e-7,
            tol_feas: 1e-7,
            max_iter: 100,
            equilibrate: false,
            iterative_refinement: false,
            static_regularization: 1e-6,
            fallback: Fallback::HoldLastTorques,
            qp_regularization: 0.0,
            persistent_solvers: true,
            solver: SolverBackend::Dense,
            force_regularization: 1e-6,
            skip_achieved_levels: true,
            skipped_holds: SkippedHold::Cone,
            dense_warm_start: 0.3,
            dense_equality_rows: false,
            solver_profile: false,
            joint_limits: JointLimitRows::Off,
            joint_limit_margin: 0.0,
            joint_limit_deceleration: 400.0,
            joint_limit_horizon: 0.01,
            joint_limit_slots: 6,
        }
    }
}
