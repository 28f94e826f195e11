//! What the assembly of both formulations' levels shares: the step's data every
//! level is written from ([`LevelData`], held by [`super::conic::ConicContext`]
//! and [`super::qp::QpContext`]), and the rows written alike by both: the torque
//! limits and the friction cones of eq. (23). Each writer goes through a
//! [`Sink`], so that one function fixes a pattern and later fills its values.

use super::joint_limits::JointRow;
use super::settings::PriorityHold;
use super::solver::{Cone, Sink};
use nalgebra::DVector;
use std::ops::Range;

/// The step's data that both formulations' levels are written from.
pub(crate) struct LevelData<'a> {
    pub nu: usize,
    /// Contact points in support.
    pub nc: usize,
    /// Rows of each level in the stacked task vector.
    pub level_rows: &'a [Range<usize>],
    /// Diagonal of W (one weight per stack row).
    pub weight: &'a DVector<f64>,
    /// e*_j of every earlier level's rows (eq. 22).
    pub e_star: &'a DVector<f64>,
    /// ε_j per level (eq. 22, [`PriorityHold::Relaxed`]).
    pub eps: &'a [f64],
    /// Per level j, the factor its hold cone (conic) or rows (QP) are scaled by.
    pub hold_scale: &'a [f64],
    /// Torque limits τ̲, τ̄ (±∞ for none).
    pub lower: &'a [f64],
    pub upper: &'a [f64],
    /// Friction coefficient μ.
    pub mu: f64,
    pub hold: PriorityHold,
    /// With [`PriorityHold::Relaxed`]: the first this many levels (all skipped as
    /// exact, e*_j = 0) are held by equality rows W_j e_j = W_j e*_j instead of
    /// their cones ([`super::SkippedHold::Equality`]); 0 for none.
    pub equality_levels: usize,
    /// The joint-range rows of this step (`joint_limits.rs`; empty when off).
    pub joint_rows: &'a [JointRow],
}

impl LevelData<'_> {
    /// τ ≤ τ̄ and −τ ≤ −τ̲ for every finite limit (upper then lower per actuator),
    /// τ_i the variable `tau0 + i`, from row `*row` on.
    pub fn torque_limit_rows<S: Sink>(&self, a: &mut S, b: &mut Vec<f64>, row: &mut usize, tau0: usize) {
        for i in 0..self.nu {
            if self.upper[i].is_finite() {
                a.entry(*row, tau0 + i, 1.0);
                b.push(self.upper[i]);
                *row += 1;
            }
            if self.lower[i].is_finite() {
                a.entry(*row, tau0 + i, -1.0);
                b.push(-self.lower[i]);
                *row += 1;
            }
        }
    }

    /// Eq. (23): one cone (μ f_z, f_x, f_y) ∈ SOC(3) per contact point, about world z,
    /// point p's force the variables `f0 + 3p ..= f0 + 3p + 2`, from row `*row` on.
    pub fn friction_cones<S: Sink>(&self, a: &mut S, b: &mut Vec<f64>, cones: &mut Vec<Cone>, row: &mut usize, f0: usize) {
        for p in 0..self.nc {
            let f = f0 + 3 * p;
            a.entry(*row, f + 2, -self.mu);
            a.entry(*row + 1, f, -1.0);
            a.entry(*row + 2, f + 1, -1.0);
            b.extend_from_slice(&[0.0, 0.0, 0.0]);
            *row += 3;
            cones.push(Cone::Soc(3));
        }
    }
}
