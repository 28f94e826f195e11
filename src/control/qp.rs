//! The QP baseline of one priority level (eqs. 10-12), in Clarabel's standard
//! form `min ½xᵀPx + qᵀx s.t. Ax + s = b, s ∈ K`.
//!
//! Variables, in this order: q̈ (nv), τ (nu), f (3·nc, point after point, x y z, world axes).
//!
//! Rows (cones), in this order:
//!
//! | cone | rows | meaning |
//! |---|---|---|
//! | zero | nv | eq. (2): H q̈ − S_aᵀτ − J_spᵀ f = −(C q̇ + G) |
//! | zero | 6 per support foot | eq. (12): J_s q̈ = −J̇_s q̇ (foot body origin, world axes) |
//! | zero | R_{k−1} ([`PriorityHold::Exact`]) | W(A q̈) = W(ṙ*_j − Ȧq̇) for every earlier row not implied by eq. (12) |
//! | nonneg | 2·R_{k−1} ([`PriorityHold::Relaxed`]) (same rows) | ±c_j W(A q̈ − (ṙ*_j − Ȧq̇)) ≤ c_j ε_j, c_j > 0 a row scaling |
//! | nonneg | one per finite torque limit | τ ≤ τ̄, −τ ≤ −τ̲ |
//! | nonneg | one per limited hinge ([`super::ControllerSettings::joint_limits`]) | s·q̈_d ≤ u: the braking bound of `joint_limits.rs` on the nearer limit |
//! | nonneg | N per contact point | n_s·(f_x, f_y) ≤ μ cos(π/N) f_z: the pyramid inscribed in the cone, eq. (11) |
//!
//! P = A_kᵀW²A_k on the q̈ block (upper triangle, on the union of the rows'
//! structural supports), q = A_kᵀW²(Ȧ_k q̇ − ṙ_k,c). All patterns follow the
//! tree: H is nonzero only between dofs on a common root path, a Jacobian
//! only on its body's path.

use super::assembly::LevelData;
use super::joint_limits;
use super::settings::PriorityHold;
use super::solver::{Cone, Sink};
use nalgebra::{DMatrix, DVector};

pub(crate) struct QpContext<'a> {
    /// What the conic levels are written from too.
    pub common: LevelData<'a>,
    pub nv: usize,
    pub a_t: &'a DMatrix<f64>,
    pub bias: &'a DVector<f64>,
    pub rate: &'a DVector<f64>,
    pub mass_matrix: &'a DMatrix<f64>,
    pub nonlinear: &'a DVector<f64>,
    /// Dofs in row i's structural pattern of H.
    pub h_pattern: &'a [Vec<usize>],
    /// Per actuator: (dof, gear) entries of S_aᵀ.
    pub actuation: &'a [Vec<(usize, f64)>],
    /// Contact point Jacobians (linear rows), 3·nc × nv, support points only.
    pub jsp: &'a DMatrix<f64>,
    /// For each support point, its foot.
    pub point_foot: &'a [usize],
    /// The feet in support.
    pub support_feet: &'a [usize],
    /// Per foot: Jacobian at the body origin (6 × nv), its bias J̇q̇, its path dofs.
    pub foot_jac: &'a [DMatrix<f64>],
    pub foot_bias: &'a [[f64; 6]],
    pub foot_dofs: &'a [Vec<usize>],
    /// Per stack row: true if eq. (12) already fixes it (a 6-D task at the origin
    /// of a support foot), so holding it again would only add dependent rows.
    pub implied: &'a [bool],
    /// For each stack row, the dofs of its structural support.
    pub row_dofs: &'a [Vec<usize>],
    /// Sides N of the friction pyramids (eq. 11).
    pub sides: usize,
}

impl QpContext<'_> {
    pub fn nvars(&self) -> usize {
        self.nv + self.common.nu + 3 * self.common.nc
    }

    /// Writes A (through `a`), b and cones of level k.
    pub fn assemble<S: Sink>(&self, k: usize, a: &mut S, b: &mut Vec<f64>, cones: &mut Vec<Cone>) {
        b.clear();
        cones.clear();
        let (nv, nu) = (self.nv, self.common.nu);
        let f0 = nv + nu;
        let mut row = self.dynamics_rows(a, b);
        // eq. (12).
        for &f in self.support_feet {
            let jac = &self.foot_jac[f];
            for r in 0..6 {
                for &dof in &self.foot_dofs[f] {
                    a.entry(row, dof, jac[(r, dof)]);
                }
                b.push(-self.foot_bias[f][r]);
                row += 1;
            }
        }
        let held = 0..self.common.level_rows[k].start;
        let exact = matches!(self.common.hold, PriorityHold::Exact);
        if exact {
            for r in held.clone().filter(|&r| !self.implied[r]) {
                let w = self.common.weight[r];
                for &dof in &self.row_dofs[r] {
                    a.entry(row, dof, w * self.a_t[(r, dof)]);
                }
                b.push(w * self.held_target(r));
                row += 1;
            }
        }
        cones.push(Cone::Zero(row));
        let nn_start = row;
        if !exact {
            for (j, range) in self.common.level_rows[..k].iter().enumerate() {
                for r in range.clone().filter(|&r| !self.implied[r]) {
                    let w = self.common.hold_scale[j] * self.common.weight[r];
                    let c = w * self.held_target(r);
                    for sign in [1.0, -1.0] {
                        for &dof in &self.row_dofs[r] {
                            a.entry(row, dof, sign * w * self.a_t[(r, dof)]);
                        }
                        b.push(sign * c + self.common.hold_scale[j] * self.common.eps[j]);
                        row += 1;
                    }
                }
            }
        }
        self.common.torque_limit_rows(a, b, &mut row, nv);
        joint_limits::rows_on_accelerations(self.common.joint_rows, a, b, &mut row, 0);
        let mu_face = self.common.mu * crate::math::cos(std::f64::consts::PI / self.sides as f64);
        for p in 0..self.common.nc {
            let f = f0 + 3 * p;
            for s in 0..self.sides {
                let th = std::f64::consts::TAU * s as f64 / self.sides as f64;
                a.entry(row, f, crate::math::cos(th));
                a.entry(row, f + 1, crate::math::sin(th));
                a.entry(row, f + 2, -mu_face);
                b.push(0.0);
                row += 1;
            }
        }
        if row > nn_start {
            cones.push(Cone::Nonneg(row - nn_start));
        }
        debug_assert_eq!(row, b.len());
    }

    /// The conic level k with q̈ as variables ([`super::ErrorVariables::Accelerations`]):
    /// variables (q̈, τ, F, z); rows: zero (eq. 2; exact holds), nonneg (torque
    /// limits, joint-range rows), soc (z, W_k e_k), soc per earlier level c_j(ε_j, W_j(e_j − e*_j)),
    /// soc(3) per contact point (μ f_z, f_x, f_y); e = ṙ_c − Ȧq̇ − A q̈.
    pub fn assemble_conic<S: Sink>(&self, k: usize, a: &mut S, b: &mut Vec<f64>, cones: &mut Vec<Cone>) {
        b.clear();
        cones.clear();
        let (nv, nu) = (self.nv, self.common.nu);
        let f0 = nv + nu;
        let z = f0 + 3 * self.common.nc;
        let mut row = self.dynamics_rows(a, b);
        let exact = matches!(self.common.hold, PriorityHold::Exact);
        // As in ConicContext::assemble: all earlier levels (Exact) or the skipped
        // ones (SkippedHold::Equality) by equality rows, the rest by cones.
        let eq_levels = if exact { k } else { self.common.equality_levels.min(k) };
        {
            for r in 0..self.common.level_rows[eq_levels].start {
                let w = self.common.weight[r];
                for &dof in &self.row_dofs[r] {
                    a.entry(row, dof, w * self.a_t[(r, dof)]);
                }
                b.push(w * self.held_target(r));
                row += 1;
            }
        }
        cones.push(Cone::Zero(row));
        let nn_start = row;
        self.common.torque_limit_rows(a, b, &mut row, nv);
        joint_limits::rows_on_accelerations(self.common.joint_rows, a, b, &mut row, 0);
        if row > nn_start {
            cones.push(Cone::Nonneg(row - nn_start));
        }
        // (z, W e) with W e = W(ṙ_c − Ȧq̇) − W A q̈.
        a.entry(row, z, -1.0);
        b.push(0.0);
        row += 1;
        for r in self.common.level_rows[k].clone() {
            let w = self.common.weight[r];
            for &dof in &self.row_dofs[r] {
                a.entry(row, dof, w * self.a_t[(r, dof)]);
            }
            b.push(w * (self.rate[r] - self.bias[r]));
            row += 1;
        }
        cones.push(Cone::Soc(1 + self.common.level_rows[k].len()));
        if !exact {
            for j in eq_levels..k {
                let c = self.common.hold_scale[j];
                b.push(c * self.common.eps[j]);
                row += 1;
                for r in self.common.level_rows[j].clone() {
                    let w = c * self.common.weight[r];
                    for &dof in &self.row_dofs[r] {
                        a.entry(row, dof, w * self.a_t[(r, dof)]);
                    }
                    b.push(w * self.held_target(r));
                    row += 1;
                }
                cones.push(Cone::Soc(1 + self.common.level_rows[j].len()));
            }
        }
        self.common.friction_cones(a, b, cones, &mut row, f0);
        debug_assert_eq!(row, b.len());
    }

    /// Eq. (2), H q̈ − S_aᵀτ − J_spᵀ f = −(C q̇ + G), as the first nv rows (one per
    /// dof; the rows of A and b, the caller's zero cone); returns the next row.
    fn dynamics_rows<S: Sink>(&self, a: &mut S, b: &mut Vec<f64>) -> usize {
        let (nv, nu) = (self.nv, self.common.nu);
        let f0 = nv + nu;
        let mut row = 0;
        for i in 0..nv {
            for &j in &self.h_pattern[i] {
                a.entry(row, j, self.mass_matrix[(i, j)]);
            }
            b.push(-self.nonlinear[i]);
            row += 1;
        }
        for (act, entries) in self.actuation.iter().enumerate() {
            for &(dof, gear) in entries {
                a.entry(dof, nv + act, -gear);
            }
        }
        for p in 0..self.common.nc {
            for &dof in &self.foot_dofs[self.point_foot[p]] {
                for d in 0..3 {
                    a.entry(dof, f0 + 3 * p + d, -self.jsp[(3 * p + d, dof)]);
                }
            }
        }
        row
    }

    /// A_r q̈ that holds row r at its earlier optimum: ṙ*_r − Ȧ_r q̇ = ṙ_c − e*_r − Ȧ_r q̇.
    fn held_target(&self, r: usize) -> f64 {
        self.rate[r] - self.common.e_star[r] - self.bias[r]
    }

    /// The upper-triangular pattern of P for level k: (row, col) pairs, column-major.
    pub fn p_pattern(&self, k: usize) -> Vec<(usize, usize)> {
        let nv = self.nv;
        let mut mask = vec![false; nv * nv];
        for r in self.common.level_rows[k].clone() {
            let d = &self.row_dofs[r];
            for &i in d {
                for &j in d {
                    if i <= j {
                        mask[j * nv + i] = true;
                    }
                }
            }
        }
        let mut out = Vec::new();
        for j in 0..nv {
            for i in 0..=j {
                if mask[j * nv + i] {
                    out.push((i, j));
                }
            }
        }
        // The regularization diagonal on τ and f.
        for j in nv..self.nvars() {
            out.push((j, j));
        }
        out
    }
}
