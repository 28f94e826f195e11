//! Joint ranges as rows of every level (not in the paper, whose controller
//! bounds torques only): per limited hinge, one bound on its acceleration q̈_d
//! that lets it stop before its nearer limit.
//!
//! The bound is a velocity damper on a braking curve (the "velocity damper" of
//! Faverjon & Tournassoud, ICRA 1987, in its braking-distance form; Del Prete,
//! "Joint position and velocity bounds in discrete-time acceleration/torque
//! control of robot manipulators", IEEE RA-L 2018, for why a position-only
//! bound is not enough). For the upper limit q̄ (the lower by q → −q), with
//! margin m, deceleration a and horizon h ([`super::ControllerSettings`]'s
//! `joint_limit_*`):
//!
//! * d = q̄ − m − q, the distance left (negative inside the margin or past the limit);
//! * v̄(x) = sign(x)(√(2a|x| + (ah)²) − ah), the braking curve: the speed from which
//!   deceleration a stops the joint within x, made linear (slope 1/h) near x = 0
//!   and, for x < 0, a return toward the range at a bounded speed;
//! * q̈ ≤ u = max((v̄(d − h q̇) − q̇)/h, −2a): reach the curve's speed within h,
//!   from the position predicted h ahead. Near d = 0 this is q̈ ≤ d/h² − 2q̇/h,
//!   a critically damped spring of time constant h; far from the limit it is
//!   loose (u ≈ √(2ad)/h).
//!
//! The floor −2a bounds what a row can ask: whatever the state (past the
//! limit, moving fast toward it) a row never demands more than 2a back from a
//! stop, which the free-floating dynamics reach with small torques for one
//! joint, so a state past a stop does not make the first level infeasible. The
//! rows are the same in every level, so each level's earlier optimum satisfies
//! them and only the first level's feasibility is at stake; if it fails the
//! controller's fallback applies as for any failed first level. Hard rows rather
//! than soft ones because of that: no slack variables and no change to the
//! objective of Table I.
//!
//! One row per joint, on the side whose bound is the tighter (s = +1: q̈ ≤ u_up;
//! s = −1: −q̈ ≤ u_lo): the pattern is the same for either side (only the values'
//! sign changes), so the rows cost half of a two-sided box; a joint's two limits
//! are never both near (m is at most a quarter of its range).

use super::solver::Sink;
use crate::model::{JointKind, Model};
use nalgebra::DMatrix;

/// A limited hinge: its coordinate, dof and range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LimitedJoint {
    pub coord: usize,
    pub dof: usize,
    pub lower: f64,
    pub upper: f64,
}

/// One row of a step: s·q̈_dof ≤ bound.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct JointRow {
    pub dof: usize,
    pub sign: f64,
    pub bound: f64,
}

/// The braking-curve parameters (validated by the controller's settings).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Braking {
    pub margin: f64,
    pub deceleration: f64,
    pub horizon: f64,
}

/// Every hinge of `model` with a range, in dof order.
pub(crate) fn limited_joints(model: &Model) -> Vec<LimitedJoint> {
    let mut out: Vec<LimitedJoint> = model.bodies[1..]
        .iter()
        .filter_map(|b| match (b.joint.kind, b.joint.range) {
            (JointKind::Hinge { .. }, Some((lower, upper))) => Some(LimitedJoint { coord: b.joint.idx_q, dof: b.joint.idx_v, lower, upper }),
            _ => None,
        })
        .collect();
    out.sort_by_key(|j| j.dof);
    out
}

impl Braking {
    /// v̄(x): the braking curve (see the module docs).
    fn curve(&self, x: f64) -> f64 {
        let ah = self.deceleration * self.horizon;
        let v = (2.0 * self.deceleration * x.abs() + ah * ah).sqrt() - ah;
        if x >= 0.0 { v } else { -v }
    }

    /// u for distance `d` to the guarded limit and velocity `v` toward it.
    fn bound(&self, d: f64, v: f64) -> f64 {
        let h = self.horizon;
        ((self.curve(d - h * v) - v) / h).max(-2.0 * self.deceleration)
    }

    /// The row of joint `j` at (q, q̇): the tighter of its two sides.
    pub fn row(&self, j: &LimitedJoint, q: &[f64], v: &[f64]) -> JointRow {
        let (x, rate) = (q[j.coord], v[j.dof]);
        let m = self.margin.min(0.25 * (j.upper - j.lower));
        let up = self.bound(j.upper - m - x, rate);
        let lo = self.bound(x - (j.lower + m), -rate);
        if up <= lo { JointRow { dof: j.dof, sign: 1.0, bound: up } } else { JointRow { dof: j.dof, sign: -1.0, bound: lo } }
    }
}

/// Fills `slots` (its length kept, at most `rows`') with the rows of `rows`
/// whose bounds are the smallest (the tightest): each row in turn replaces the
/// loosest slot if it is tighter. No allocation; k·n comparisons for a few tens.
pub(crate) fn tightest(rows: &[JointRow], slots: &mut [JointRow]) {
    let k = slots.len();
    for (i, r) in rows.iter().enumerate() {
        if i < k {
            slots[i] = *r;
            continue;
        }
        let (worst, loosest) = slots.iter().enumerate().fold((0, f64::NEG_INFINITY), |(w, l), (j, s)| if s.bound > l { (j, s.bound) } else { (w, l) });
        if r.bound < loosest {
            slots[worst] = *r;
        }
    }
}

/// s·q̈_d ≤ u with q̈ the variables `qdd0 + d` (the QP, and the conic form with
/// accelerations), from row `*row` on.
pub(crate) fn rows_on_accelerations<S: Sink>(rows: &[JointRow], a: &mut S, b: &mut Vec<f64>, row: &mut usize, qdd0: usize) {
    for r in rows {
        a.entry(*row, qdd0 + r.dof, r.sign);
        b.push(r.bound);
        *row += 1;
    }
}

/// s·q̈_d ≤ u with q̈ = X[:, ..nx]·(τ, F) − X[:, nx] eliminated (the conic form,
/// eq. 2 solved by X = H⁻¹[S_aᵀ J_spᵀ (Cq̇+G)], `operational.rs`); (τ, F) the
/// variables 0..nx, from row `*row` on. Row d of X is dense over them.
pub(crate) fn rows_on_forces<S: Sink>(rows: &[JointRow], x: &DMatrix<f64>, nx: usize, a: &mut S, b: &mut Vec<f64>, row: &mut usize) {
    for r in rows {
        for c in 0..nx {
            a.entry(*row, c, r.sign * x[(r.dof, c)]);
        }
        b.push(r.bound + r.sign * x[(r.dof, nx)]);
        *row += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const B: Braking = Braking { margin: 0.02, deceleration: 400.0, horizon: 0.01 };

    /// Past a limit, or rushing at it, the row asks for a return at most 2a hard;
    /// at rest inside the range it allows acceleration toward the limit; at rest
    /// past it, it asks for a return.
    #[test]
    fn the_bound_is_bounded_below_and_returns_from_past_the_limit() {
        for d in [-0.5, -0.05, -0.001, 0.0, 0.001, 0.1, 1.0] {
            for v in [-20.0, -1.0, 0.0, 1.0, 20.0] {
                let u = B.bound(d, v);
                assert!(u.is_finite() && u >= -2.0 * B.deceleration, "d {d} v {v}: u {u}");
            }
        }
        assert!(B.bound(0.1, 0.0) > 100.0);
        assert!(B.bound(-0.01, 0.0) < 0.0);
        assert_eq!(B.bound(0.0, 0.0), 0.0);
        // The joint's nearer side: a joint near its lower end gets s = −1.
        let j = LimitedJoint { coord: 0, dof: 0, lower: -1.0, upper: 1.0 };
        assert_eq!(B.row(&j, &[-0.97], &[0.0]).sign, -1.0);
        assert_eq!(B.row(&j, &[0.97], &[0.0]).sign, 1.0);
    }

    #[test]
    fn the_tightest_rows_fill_the_slots() {
        let rows: Vec<JointRow> = [5.0, 1.0, 7.0, -3.0, 2.0].iter().enumerate().map(|(dof, &bound)| JointRow { dof, sign: 1.0, bound }).collect();
        let mut slots = [JointRow::default(); 2];
        tightest(&rows, &mut slots);
        let mut dofs: Vec<usize> = slots.iter().map(|r| r.dof).collect();
        dofs.sort_unstable();
        assert_eq!(dofs, [1, 3]);
    }
}
