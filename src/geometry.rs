//! Planar and sagittal geometry shared by the world (the page's support
//! polygon and telemetry) and the scenario's measurements: the convex hull of
//! the sole points in contact, the CoM's signed margin to it, and the paper's
//! sagittal torso and shoulder angles (Fig. 6, 9). Nothing here allocates.

use crate::model::Data;

/// At most this many points enter a hull (the first ones in x order beyond it).
pub const MAX_HULL_POINTS: usize = 256;

/// Replaces the front of `pts` by its convex hull, counter-clockwise from the
/// point of lowest x (Andrew's monotone chain; collinear points dropped), and
/// returns the hull's length. One or two points are left as they are (two
/// coincident points count as one). Works on a stack copy: no allocation.
pub fn convex_hull_in_place(pts: &mut [[f64; 2]]) -> usize {
    let n = pts.len();
    if n < 3 {
        if n == 2 && (pts[0][0] - pts[1][0]).abs() + (pts[0][1] - pts[1][1]).abs() < 1e-12 {
            return 1;
        }
        return n;
    }
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    if n > MAX_HULL_POINTS {
        return convex_hull_in_place(&mut pts[..MAX_HULL_POINTS]);
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut sorted = [[0.0f64; 2]; MAX_HULL_POINTS];
    sorted[..n].copy_from_slice(pts);
    // The chain, with room for the first point repeated at its end.
    let mut chain = [[0.0f64; 2]; MAX_HULL_POINTS + 1];
    let mut h = 0;
    for &p in &sorted[..n] {
        while h >= 2 && cross(chain[h - 2], chain[h - 1], p) <= 1e-12 {
            h -= 1;
        }
        chain[h] = p;
        h += 1;
    }
    let lower = h + 1;
    for &p in sorted[..n - 1].iter().rev() {
        while h >= lower && cross(chain[h - 2], chain[h - 1], p) <= 1e-12 {
            h -= 1;
        }
        chain[h] = p;
        h += 1;
    }
    let h = h - 1; // the first point again
    pts[..h].copy_from_slice(&chain[..h]);
    h
}

/// Signed distance (m) from `p` to the boundary of the convex polygon `poly`
/// (counter-clockwise), positive inside; for one or two points, minus the
/// distance to them. None for an empty polygon.
pub fn polygon_margin(poly: &[[f64; 2]], p: [f64; 2]) -> Option<f64> {
    let seg = |a: [f64; 2], b: [f64; 2]| {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
        ((p[0] - a[0] - t * dx).powi(2) + (p[1] - a[1] - t * dy).powi(2)).sqrt()
    };
    match poly.len() {
        0 => None,
        1 => Some(-seg(poly[0], poly[0])),
        2 => Some(-seg(poly[0], poly[1])),
        n => {
            let mut inside = true;
            let mut dist = f64::INFINITY;
            for i in 0..n {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                let c = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
                if c < 0.0 {
                    inside = false;
                }
                dist = dist.min(seg(a, b));
            }
            Some(if inside { dist } else { -dist })
        }
    }
}

/// Torso pitch relative to the world and each shoulder's angle relative to
/// the torso, in the sagittal (x-z) plane (rad), as in Fig. 6. Torso:
/// positive leaning forward. Shoulder: 0 hanging, positive swung forward;
/// NaN for a robot without arms. `arms`: the upper-arm bodies and, for each,
/// the signed axis of its body frame that points from the shoulder to the
/// elbow (column, ±1; see [`crate::robot::Arms`]). Needs body poses in `data`.
pub fn sagittal_angles(data: &Data, torso: usize, arms: Option<([usize; 2], [(usize, f64); 2])>) -> (f64, [f64; 2]) {
    let r = &data.world_from_body[torso].rotation;
    // The torso's up axis in world coordinates: pitch is its lean in x-z.
    let up = r.column(2);
    let pitch = crate::math::atan2(up[0], up[2]);
    let mut shoulders = [f64::NAN; 2];
    if let Some((upper_arms, axes)) = arms {
        for (k, &arm) in upper_arms.iter().enumerate() {
            // The upper arm along its shoulder → elbow axis; seen from the torso.
            let (column, sign) = axes[k];
            let axis = data.world_from_body[arm].rotation.column(column);
            let down_world = if sign < 0.0 { -axis } else { axis.into_owned() };
            let d = r.tr_mul(&down_world);
            // (An arm held out sideways at neutral, OP3's, is measured by the body
            // axis the description chose for it: its length has no sagittal angle.)
            shoulders[k] = crate::math::atan2(d[0], -d[2]);
        }
    }
    (pitch, shoulders)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull_margin(points: &[[f64; 2]], p: [f64; 2]) -> Option<f64> {
        let mut pts = points.to_vec();
        let n = convex_hull_in_place(&mut pts);
        polygon_margin(&pts[..n], p)
    }

    #[test]
    fn margin_of_a_square() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.5, 0.5]];
        assert!((hull_margin(&sq, [0.5, 0.5]).unwrap() - 0.5).abs() < 1e-12);
        assert!((hull_margin(&sq, [0.5, 0.9]).unwrap() - 0.1).abs() < 1e-12);
        assert!((hull_margin(&sq, [2.0, 0.5]).unwrap() + 1.0).abs() < 1e-12);
        assert!(hull_margin(&[], [0.0, 0.0]).is_none());
    }

    #[test]
    fn hull_of_two_feet_is_their_outline() {
        // Two rectangles' corners plus interior points.
        let mut pts = vec![
            [0.0, 0.1], [0.2, 0.1], [0.0, 0.2], [0.2, 0.2],
            [0.0, -0.1], [0.2, -0.1], [0.0, -0.2], [0.2, -0.2],
            [0.1, 0.0], [0.1, 0.15],
        ];
        let n = convex_hull_in_place(&mut pts);
        pts.truncate(n);
        assert_eq!(pts.len(), 4, "{pts:?}");
        let m = polygon_margin(&pts, [0.1, 0.0]).unwrap();
        assert!((m - 0.1).abs() < 1e-12, "margin {m}");
        let out = polygon_margin(&pts, [0.5, 0.0]).unwrap();
        assert!((out + 0.3).abs() < 1e-12, "margin {out}");
        // Counter-clockwise: positive signed area.
        let area: f64 = (0..pts.len())
            .map(|i| {
                let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
                a[0] * b[1] - a[1] * b[0]
            })
            .sum();
        assert!(area > 0.0);
    }

    #[test]
    fn collinear_and_coincident_points() {
        let mut line = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.0]];
        assert_eq!(convex_hull_in_place(&mut line), 2);
        assert_eq!(convex_hull_in_place(&mut [[0.3, 0.3], [0.3, 0.3]]), 1);
    }
}
