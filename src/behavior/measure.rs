//! Measurements of a run, judged from the simulator's state (never from the
//! behavior's own flags): the paper's sagittal shoulder and torso angles
//! (Fig. 6, 9), the balance criterion, jump distance.

use crate::model::Data;
use crate::sim::{ContactKind, Simulator};
use crate::spatial::Vector3;

/// Torso pitch relative to the world and each shoulder's angle relative to
/// the torso, in the sagittal (x-z) plane (rad), as in Fig. 6. Torso:
/// positive leaning forward. Shoulder: 0 hanging, positive swung forward.
/// Needs body poses in `data`.
pub fn sagittal_angles(data: &Data, torso: usize, upper_arms: [usize; 2]) -> (f64, [f64; 2]) {
    let r = &data.world_from_body[torso].rotation;
    let up = r.column(2);
    let pitch = up[0].atan2(up[2]);
    let mut shoulders = [0.0; 2];
    for (k, &arm) in upper_arms.iter().enumerate() {
        // The upper arm hangs along its body's −z axis; seen from the torso.
        let down_world = -data.world_from_body[arm].rotation.column(2);
        let d = r.tr_mul(&down_world);
        shoulders[k] = d[0].atan2(-d[2]);
    }
    (pitch, shoulders)
}

/// Signed distance (m) from `p` to the boundary of the convex hull of
/// `points` (x, y), positive inside. Allocation-free for up to 64 points.
pub fn hull_margin(points: &[[f64; 2]], p: [f64; 2]) -> Option<f64> {
    const MAX: usize = 64;
    let n = points.len().min(MAX);
    if n == 0 {
        return None;
    }
    let mut pts = [[0.0f64; 2]; MAX];
    pts[..n].copy_from_slice(&points[..n]);
    let pts = &mut pts[..n];
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut hull = [[0.0f64; 2]; 2 * MAX];
    let mut h = 0;
    for &q in pts.iter() {
        while h >= 2 && cross(hull[h - 2], hull[h - 1], q) <= 1e-12 {
            h -= 1;
        }
        hull[h] = q;
        h += 1;
    }
    let lower = h + 1;
    for &q in pts.iter().rev().skip(1) {
        while h >= lower && cross(hull[h - 2], hull[h - 1], q) <= 1e-12 {
            h -= 1;
        }
        hull[h] = q;
        h += 1;
    }
    let h = (h - 1).max(1);
    let hull = &hull[..h];
    let seg = |a: [f64; 2], b: [f64; 2]| {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
        ((p[0] - a[0] - t * dx).powi(2) + (p[1] - a[1] - t * dy).powi(2)).sqrt()
    };
    if h < 3 {
        return Some(-seg(hull[0], hull[h - 1]));
    }
    let mut inside = true;
    let mut dist = f64::INFINITY;
    for i in 0..h {
        let (a, b) = (hull[i], hull[(i + 1) % h]);
        if (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) < 0.0 {
            inside = false;
        }
        dist = dist.min(seg(a, b));
    }
    Some(if inside { dist } else { -dist })
}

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
    let margin = hull_margin(&pts[..n], [com.x, com.y]);
    let com_speed = data.com_velocity.norm();
    let max_joint_speed = sim.v().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let balanced = !fell
        && margin.is_some_and(|m| m >= criteria.min_margin)
        && com_speed <= criteria.max_com_speed
        && max_joint_speed <= criteria.max_joint_speed;
    BalanceCheck { fell, margin, com_speed, max_joint_speed, balanced }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_margin_of_a_square() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]];
        assert!((hull_margin(&sq, [0.5, 0.5]).unwrap() - 0.5).abs() < 1e-12);
        assert!((hull_margin(&sq, [0.5, 0.9]).unwrap() - 0.1).abs() < 1e-12);
        assert!((hull_margin(&sq, [2.0, 0.5]).unwrap() + 1.0).abs() < 1e-12);
        assert!(hull_margin(&[], [0.0, 0.0]).is_none());
    }
}
