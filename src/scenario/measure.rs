//! The balance verdict of a run, judged from the simulator's state (never from
//! the behavior's own flags). The sagittal angles and the support polygon are
//! in [`crate::geometry`].

use crate::geometry;
use crate::model::Data;
use crate::sim::{ContactKind, Simulator};
use crate::spatial::Vector3;

/// Thresholds of "balanced".
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BalanceCriteria {
    /// CoM speed below this (m/s). Default 0.05.
    pub max_com_speed: f64,
    /// Every joint and base rate below this (rad/s or m/s). Default 0.3.
    pub max_joint_speed: f64,
    /// CoM projection at least this far inside the support polygon (m). Default 0.005.
    pub min_margin: f64,
}

impl Default for BalanceCriteria {
    fn default() -> Self {
        BalanceCriteria { max_com_speed: 0.05, max_joint_speed: 0.3, min_margin: 0.005 }
    }
}

impl BalanceCriteria {
    /// These thresholds, given for humanoid26, for a robot of scale `s`, by
    /// the Froude rule the behaviors' settings follow (docs/robots.md): the
    /// CoM speed × √λ, the rates ÷ √λ (the base's linear rates with them: the
    /// CoM speed bounds those), the margin × λ. Exactly these on humanoid26.
    pub fn scaled(&self, s: &crate::robot::BodyScale) -> BalanceCriteria {
        let root = s.length.sqrt();
        BalanceCriteria {
            max_com_speed: self.max_com_speed * root,
            max_joint_speed: self.max_joint_speed / root,
            min_margin: self.min_margin * s.length,
        }
    }
}

/// The balance verdict of one instant, from the simulator alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BalanceCheck {
    /// A fall: an extra contact point has touched the ground since the start
    /// (with [`check_balance`], any non-sole point, the simulator's latch; with
    /// [`check_balance_with_fall`], the caller's verdict, e.g. `World::fell`:
    /// points on bodies other than the feet).
    pub fell: bool,
    /// Signed distance of the CoM ground projection to the support polygon's
    /// boundary (m, positive inside); the polygon is the hull of the sole
    /// points in contact, at their actual positions. None without contact.
    pub margin: Option<f64>,
    pub com_speed: f64,
    pub max_joint_speed: f64,
    pub balanced: bool,
}

/// Judges the simulator's current state. `data` must hold the kinematics
/// (poses, velocities, CoM) of the simulator's state.
pub fn check_balance(sim: &Simulator, data: &Data, criteria: &BalanceCriteria) -> BalanceCheck {
    check_balance_with_fall(sim, data, criteria, sim.has_fallen())
}

/// [`check_balance`] with the fall verdict given by the caller (the scenario
/// passes `World::fell`: issue 5's extra points, on bodies other than the feet).
pub fn check_balance_with_fall(sim: &Simulator, data: &Data, criteria: &BalanceCriteria, fell: bool) -> BalanceCheck {
    let mut pts = [[0.0f64; 2]; 64];
    let mut n = 0;
    for (p, c) in sim.contact_points().iter().zip(&sim.output().contacts) {
        if p.kind == ContactKind::Sole && c.in_contact && n < 64 {
            pts[n] = [c.position.x, c.position.y];
            n += 1;
        }
    }
    let com: Vector3<f64> = data.com;
    // Sorted first, so that two points enter the margin in x order.
    let pts = &mut pts[..n];
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let h = geometry::convex_hull_in_place(pts);
    let margin = geometry::polygon_margin(&pts[..h], [com.x, com.y]);
    let com_speed = data.com_velocity.norm();
    let max_joint_speed = sim.v().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let balanced = !fell
        && margin.is_some_and(|m| m >= criteria.min_margin)
        && com_speed <= criteria.max_com_speed
        && max_joint_speed <= criteria.max_joint_speed;
    BalanceCheck { fell, margin, com_speed, max_joint_speed, balanced }
}
