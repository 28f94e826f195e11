//! The conic formulation of one priority level (eqs. 20-23, Table I), in
//! Clarabel's standard form `Ax + s = b, s ∈ K` with `q = [0 … 0 1]` and `P = 0`
//! (the last level: ρ on F_sp's diagonal, see [`super::ControllerSettings::force_regularization`]),
//! or, with [`ConicObjective::Squared`], P and q of ½‖W_k e_k‖² and no z.
//!
//! Variables, in this order:
//!
//! | block | size | meaning |
//! |---|---|---|
//! | τ | nu | actuator commands |
//! | F_sp | 3·nc | contact point forces, world axes, point after point (x, y, z) |
//! | e | R_k | only with [`ErrorVariables::Explicit`]: errors of every task row of levels 1..=k |
//! | z | 1 | the level's objective (eq. 20; [`ConicObjective::Epigraph`] only) |
//!
//! Rows (cones), in this order:
//!
//! | cone | rows | meaning |
//! |---|---|---|
//! | zero | R_k (explicit e only) | eq. (21): Λ_tτ⁻¹τ + Λ_ts⁻¹F + e = b_t |
//! | zero | R_{k−1} ([`PriorityHold::Exact`]; with [`super::SkippedHold::Equality`] the rows of the skipped levels) | eq. (22): W e = W e* for every earlier row |
//! | nonneg | one per finite torque limit | τ ≤ τ̄, −τ ≤ −τ̲ |
//! | nonneg | one per slot ([`super::ControllerSettings::joint_limits`], at most `joint_limit_slots`, the limited hinges with the tightest bounds) | s·X_d(τ, F) ≤ u + s·X_d,h: s·q̈_d ≤ u, the braking bound of `joint_limits.rs`, q̈_d through eq. (2) (row d of X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)]) |
//! | soc | 1 + m_k | (z, W_k e_k): eq. (21)'s cone, ‖W_k e_k‖ ≤ z ([`ConicObjective::Epigraph`] only) |
//! | soc | 1 + m_j per earlier level j ([`PriorityHold::Relaxed`], not held by zero rows) | c_j (ε_j, W_j(e_j − e*_j)), c_j > 0 a row scaling |
//! | soc | 3 per contact point | (μ f_z, f_x, f_y): eq. (23), about world z |
//!
//! With eliminated errors, e = b_t − Λ_tτ⁻¹τ − Λ_ts⁻¹F is written into the cone rows
//! directly (their A rows are W Λ and their b entries W b_t).

use super::assembly::LevelData;
use super::joint_limits;
use super::settings::{ConicObjective, ErrorVariables, PriorityHold};
use super::solver::{dot4, Cone, Sink};
use nalgebra::{DMatrix, DVector};

/// Everything one level's data is made of.
pub(crate) struct ConicContext<'a> {
    /// What the QP's levels are written from too.
    pub common: LevelData<'a>,
    /// With [`ConicObjective::Squared`] and eliminated errors: [W_k Λ_k  W_k b_k] of the
    /// level being written, in its first m_k rows (columns 0..=nu + 3·nc).
    pub weighted: &'a DMatrix<f64>,
    /// [Λ_tτ⁻¹ Λ_ts⁻¹], m × (nu + 3·npoints); the first nu + 3·nc columns are used.
    pub lambda: &'a DMatrix<f64>,
    /// X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)] (nv × (nu + 3·npoints + 1)), for the joint-range rows.
    pub x: &'a DMatrix<f64>,
    /// The joint-range rows of this step, the tightest of all limited hinges'
    /// ([`super::ControllerSettings::joint_limit_slots`]).
    pub joint_slots: &'a [super::joint_limits::JointRow],
    /// b_t of eq. (17), one per stack row.
    pub b_t: &'a DVector<f64>,
    pub errors: ErrorVariables,
    /// ρ of [`super::ControllerSettings::force_regularization`] (last level only).
    pub force_regularization: f64,
    pub objective: ConicObjective,
}

impl ConicContext<'_> {
    /// Number of variables of level k.
    pub fn nvars(&self, k: usize) -> usize {
        let base = self.common.nu + 3 * self.common.nc + self.epigraph() as usize;
        match self.errors {
            ErrorVariables::Eliminated | ErrorVariables::Accelerations => base,
            ErrorVariables::Explicit => base + self.common.level_rows[k].end,
        }
    }

    fn epigraph(&self) -> bool {
        self.objective == ConicObjective::Epigraph
    }

    /// ρ of the tie-break on level k: on the last level only.
    fn rho(&self, k: usize) -> f64 {
        if k + 1 == self.common.level_rows.len() { self.force_regularization } else { 0.0 }
    }

    /// Writes level k's objective: P's upper triangle (through `p`, in a fixed
    /// order) and q. Epigraph: q = [0 … 0 1] (min z) and ½ρ‖F_sp‖² on the last
    /// level. Squared: ½‖W_k e_k‖² + ½ρ‖F_sp‖²; with eliminated errors
    /// e = b_t − Λx gives P = ΛᵀW²Λ + ρ, q = −ΛᵀW²b_t (the constant is dropped).
    pub fn objective<S: Sink>(&self, k: usize, p: &mut S, q: &mut [f64]) {
        q.iter_mut().for_each(|v| *v = 0.0);
        let (nu, nx) = (self.common.nu, self.common.nu + 3 * self.common.nc);
        let rho = self.rho(k);
        let is_force = |c: usize| (nu..nx).contains(&c);
        let rows = self.common.level_rows[k].clone();
        match (self.objective, self.errors) {
            (ConicObjective::Epigraph, _) => {
                if rho > 0.0 {
                    (nu..nx).for_each(|c| p.entry(c, c, rho));
                }
                q[self.nvars(k) - 1] = 1.0;
            }
            (ConicObjective::Squared, ErrorVariables::Explicit) => {
                for c in nu..nx {
                    p.entry(c, c, rho);
                }
                for r in rows {
                    let w = self.common.weight[r];
                    p.entry(nx + r, nx + r, w * w);
                }
            }
            (ConicObjective::Squared, _) => {
                // V = [W_k Λ_k  W_k b_k] (column-major, contiguous columns):
                // P_ij = V_iᵀV_j, q_j = −V_jᵀ(W_k b_k).
                let stride = self.weighted.nrows();
                let v = self.weighted.as_slice();
                let col = |c: usize| &v[c * stride..c * stride + rows.len()];
                let wb = col(nx);
                for j in 0..nx {
                    let cj = col(j);
                    for i in 0..=j {
                        let mut s = dot4(col(i), cj);
                        if i == j && is_force(j) {
                            s += rho;
                        }
                        p.entry(i, j, s);
                    }
                    q[j] = -dot4(cj, wb);
                }
            }
        }
    }

    /// Writes level k's A (through `a`), b and cones (b and cones are cleared first).
    pub fn assemble<S: Sink>(&self, k: usize, a: &mut S, b: &mut Vec<f64>, cones: &mut Vec<Cone>) {
        b.clear();
        cones.clear();
        let nx = self.common.nu + 3 * self.common.nc;
        let explicit = self.errors == ErrorVariables::Explicit;
        let e_col = |r: usize| nx + r;
        let exact = matches!(self.common.hold, PriorityHold::Exact);
        // Earlier levels held by equality rows: all of them (Exact), or the first
        // `equality_levels` (skipped as exact, SkippedHold::Equality); the rest by cones.
        let eq_levels = if exact { k } else { self.common.equality_levels.min(k) };
        let held = 0..self.common.level_rows[eq_levels].start;
        let mut row = 0;
        // Zero rows.
        let zero_start = row;
        if explicit {
            // eq. (21) for every row up to this level.
            for r in 0..self.common.level_rows[k].end {
                for c in 0..nx {
                    a.entry(row, c, self.lambda[(r, c)]);
                }
                a.entry(row, e_col(r), 1.0);
                b.push(self.b_t[r]);
                row += 1;
            }
        }
        {
            // eq. (22), exactly, on the weighted errors.
            for r in held.clone() {
                let w = self.common.weight[r];
                if explicit {
                    a.entry(row, e_col(r), w);
                    b.push(w * self.common.e_star[r]);
                } else {
                    for c in 0..nx {
                        a.entry(row, c, w * self.lambda[(r, c)]);
                    }
                    b.push(w * (self.b_t[r] - self.common.e_star[r]));
                }
                row += 1;
            }
        }
        if row > zero_start {
            cones.push(Cone::Zero(row - zero_start));
        }
        // Torque limits.
        let nn_start = row;
        self.common.torque_limit_rows(a, b, &mut row, 0);
        joint_limits::rows_on_forces(self.joint_slots, self.x, nx, a, b, &mut row);
        if row > nn_start {
            cones.push(Cone::Nonneg(row - nn_start));
        }
        // The level's own cone: (z, W_k e_k) (the epigraph of eq. 20-21).
        if self.epigraph() {
            let z = self.nvars(k) - 1;
            a.entry(row, z, -1.0);
            b.push(0.0);
            row += 1;
            for r in self.common.level_rows[k].clone() {
                self.error_row(a, b, row, r, explicit, nx, 0.0, 1.0);
                row += 1;
            }
            cones.push(Cone::Soc(1 + self.common.level_rows[k].len()));
        }
        // Earlier levels, each within ε_j of its own optimum.
        if !exact {
            for j in eq_levels..k {
                let c = self.common.hold_scale[j];
                b.push(c * self.common.eps[j]);
                row += 1;
                for r in self.common.level_rows[j].clone() {
                    self.error_row(a, b, row, r, explicit, nx, self.common.e_star[r], c);
                    row += 1;
                }
                cones.push(Cone::Soc(1 + self.common.level_rows[j].len()));
            }
        }
        // Friction cones, eq. (23): (μ f_z, f_x, f_y).
        self.common.friction_cones(a, b, cones, &mut row, self.common.nu);
        debug_assert_eq!(row, b.len());
    }

    /// One cone row holding `c · w_r (e_r − center)`.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn error_row<S: Sink>(&self, a: &mut S, b: &mut Vec<f64>, row: usize, r: usize, explicit: bool, nx: usize, center: f64, c: f64) {
        let w = c * self.common.weight[r];
        if explicit {
            a.entry(row, nx + r, -w);
            b.push(-w * center);
        } else {
            for c in 0..nx {
                a.entry(row, c, w * self.lambda[(r, c)]);
            }
            b.push(w * (self.b_t[r] - center));
        }
    }
}
