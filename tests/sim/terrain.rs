//! Terrain queries: normals agree with the height field's gradient, the surface
//! is continuous, the presets have the documented features, seeds change only
//! the random parts, and bad terrains are rejected.

use ptsc::sim::{Block, HeightField, Plane, Rect, Terrain, LANDING_ZONE, NOMINAL_FRICTION, SLIPPERY_FRICTION};
use rand::{rngs::SmallRng, Rng, SeedableRng};

fn sample_points(seed: u64, n: usize, region: Rect) -> Vec<(f64, f64)> {
    let mut rng = SmallRng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let x = region.center[0] + rng.random_range(-1.0..1.0) * region.half_size[0];
            let y = region.center[1] + rng.random_range(-1.0..1.0) * region.half_size[1];
            (x, y)
        })
        .collect()
}

/// n = (−∂h/∂x, −∂h/∂y, 1)/‖·‖ with the gradient from central differences,
/// away from the kinks of the max() composition (where the two sides disagree).
#[test]
fn normals_match_finite_difference_gradients() {
    for seed in [1, 2, 3] {
        let terrain = Terrain::uneven(seed);
        let region = Rect::from_bounds(-0.2, 1.8, -0.7, 0.7);
        let mut checked = 0;
        for (x, y) in sample_points(seed, 4000, region) {
            let e = 1e-6;
            let hx = (terrain.height(x + e, y) - terrain.height(x - e, y)) / (2.0 * e);
            let hy = (terrain.height(x, y + e) - terrain.height(x, y - e)) / (2.0 * e);
            // One-sided differences agree away from kinks.
            let hx_fwd = (terrain.height(x + e, y) - terrain.height(x, y)) / e;
            let hy_fwd = (terrain.height(x, y + e) - terrain.height(x, y)) / e;
            if (hx - hx_fwd).abs() > 1e-3 || (hy - hy_fwd).abs() > 1e-3 {
                continue;
            }
            let (_, n) = terrain.height_and_normal(x, y);
            let want = nalgebra::Vector3::new(-hx, -hy, 1.0).normalize();
            assert!(
                (n - want).norm() < 1e-5,
                "seed {seed} at ({x}, {y}): normal {n:?} vs {want:?}"
            );
            assert!((n.norm() - 1.0).abs() < 1e-12 && n.z > 0.0);
            checked += 1;
        }
        assert!(checked > 3500, "only {checked} smooth samples");
    }
}

/// No steps in h: across 0.1 mm the height changes by at most the steepest slope
/// (a block side, 20:1, plus a tilted top's 0.22) times 0.1 mm.
#[test]
fn surface_is_continuous() {
    let terrain = Terrain::uneven(7);
    let d = 1e-4;
    for (x, y) in sample_points(9, 20000, Rect::from_bounds(-0.2, 1.8, -0.7, 0.7)) {
        let h = terrain.height(x, y);
        for (dx, dy) in [(d, 0.0), (0.0, d)] {
            let jump = (terrain.height(x + dx, y + dy) - h).abs();
            assert!(jump <= 20.25 * d + 1e-12, "jump {jump} at ({x}, {y})");
        }
    }
}

#[test]
fn uneven_course_has_bumps_steps_and_tilts_in_the_landing_zone() {
    for seed in [0, 1, 42] {
        let t = Terrain::uneven(seed);
        assert!(t.validate().is_ok());
        let samples = sample_points(seed, 20000, LANDING_ZONE);
        let (lo, hi) = samples.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &(x, y)| {
            let h = t.height(x, y);
            (lo.min(h), hi.max(h))
        });
        assert!(lo <= -0.005, "seed {seed}: lowest point {lo} is not a dip");
        assert!(hi >= 0.02, "seed {seed}: highest point {hi} is not a 2 cm step");
        // The step under the left foot's landing spot is 2–4 cm high and flat,
        // its front edge 0.30–0.42 m ahead.
        let step = t.blocks[0];
        assert!((0.02..=0.04).contains(&step.height) && step.slope == [0.0, 0.0]);
        let edge = step.footprint.center[0] - step.footprint.half_size[0];
        assert!((0.30..=0.42).contains(&edge), "seed {seed}: step edge at {edge}");
        let (h, n) = t.height_and_normal(0.6, 0.16);
        assert!((h - step.height).abs() < 1e-12 && (n.z - 1.0).abs() < 1e-12);
        // The ramp under the right foot is tilted by 5–10°, rises away from the
        // robot, and its lowest corner is 3 mm above the ground.
        let (_, n) = t.height_and_normal(0.55, -0.16);
        let tilt = n.z.acos().to_degrees();
        assert!((5.0..=10.0).contains(&tilt), "seed {seed}: tilt {tilt}°");
        assert!(n.x < 0.0, "seed {seed}: the ramp must rise in +x, normal {n:?}");
        let ramp = t.blocks[1];
        let corners = [(0.3001, -0.2999), (0.3001, -0.0201)];
        let lowest = corners.iter().map(|&(x, y)| t.height(x, y)).fold(f64::MAX, f64::min);
        assert!((lowest - 0.003).abs() < 1e-3, "seed {seed}: ramp's low corner at {lowest} m ({ramp:?})");
        // The bumps: interior nodes are 0.5–2 cm away from the ground, so the
        // field's slope stays under 27°.
        let f = &t.height_fields[0];
        for j in 1..f.ny - 1 {
            for i in 1..f.nx - 1 {
                let h = f.heights[j * f.nx + i].abs();
                assert!((0.005..=0.02).contains(&h));
            }
        }
        let bumps_only = Terrain { height_fields: vec![f.clone()], ..Terrain::flat() };
        for (x, y) in sample_points(seed + 9, 20000, f.footprint) {
            let (_, gx, gy) = bumps_only.height_and_gradient(x, y);
            let slope = gx.hypot(gy).atan().to_degrees();
            assert!(slope < 27.0, "seed {seed}: bump slope {slope}° at ({x}, {y})");
        }
        // Nothing within 8 cm of the standing robot's toes (x ≤ 0.29): it is flat.
        for (x, y) in sample_points(seed + 5, 1000, Rect::from_bounds(-0.3, 0.29, -0.3, 0.3)) {
            assert_eq!(t.height(x, y), 0.0);
        }
        assert_eq!(t.friction(0.55, 0.0), NOMINAL_FRICTION);
    }
    assert_eq!(Terrain::uneven(5), Terrain::uneven(5), "a seed gives one course");
    assert_ne!(Terrain::uneven(5), Terrain::uneven(6), "another seed another course");
    assert_eq!(
        Terrain::uneven(5).blocks[2],
        Terrain::uneven(6).blocks[2],
        "the platform is not random"
    );
}

#[test]
fn slippery_patch_covers_the_landing_zone() {
    let t = Terrain::slippery();
    for (x, y) in sample_points(3, 1000, LANDING_ZONE) {
        assert_eq!(t.friction(x, y), SLIPPERY_FRICTION);
        assert_eq!(t.height(x, y), 0.0);
    }
    assert_eq!(
        t.friction(0.0, 0.0),
        NOMINAL_FRICTION,
        "the standing spot is not slippery"
    );
    assert_eq!(t.friction(2.0, 0.0), NOMINAL_FRICTION);
}

#[test]
fn inclined_plane_has_the_right_normal() {
    let theta = 0.3f64;
    let t = Terrain::inclined(theta, 0.7);
    let (h, n) = t.height_and_normal(2.0, -1.0);
    assert!((h + 2.0 * theta.tan()).abs() < 1e-12);
    assert!((n - nalgebra::Vector3::new(theta.sin(), 0.0, theta.cos())).norm() < 1e-12);
    assert_eq!(t.friction(5.0, 5.0), 0.7);
}

#[test]
fn max_height_near_bounds_the_surface() {
    let t = Terrain::uneven(3);
    let mut rng = SmallRng::seed_from_u64(4);
    for _ in 0..200 {
        let (x, y, r) = (
            rng.random_range(-0.5..2.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(0.0..0.5),
        );
        let bound = t.max_height_near(x, y, r);
        for _ in 0..50 {
            let (a, d) = (rng.random_range(0.0..std::f64::consts::TAU), rng.random_range(0.0..=r));
            assert!(t.height(x + d * a.cos(), y + d * a.sin()) <= bound + 1e-12);
        }
    }
}

#[test]
fn bad_terrains_are_rejected_with_a_message() {
    let mut t = Terrain::flat();
    t.friction = -0.1;
    assert!(t.validate().unwrap_err().to_string().contains("friction"));
    let mut t = Terrain::flat();
    t.ground = Plane {
        height: f64::NAN,
        slope: [0.0, 0.0],
    };
    assert!(t.validate().is_err());
    let mut t = Terrain::flat();
    t.blocks.push(Block {
        footprint: Rect::from_bounds(0.0, 0.0, 0.0, 1.0),
        height: 0.1,
        slope: [0.0, 0.0],
        side_slope: 20.0,
    });
    assert!(t.validate().unwrap_err().to_string().contains("block 0"));
    let mut t = Terrain::flat();
    t.height_fields.push(HeightField {
        footprint: Rect::from_bounds(0.0, 1.0, 0.0, 1.0),
        nx: 3,
        ny: 3,
        heights: vec![0.1; 9],
    });
    assert!(t.validate().unwrap_err().to_string().contains("border node"));
    let mut t = Terrain::flat();
    t.height_fields.push(HeightField {
        footprint: Rect::from_bounds(0.0, 1.0, 0.0, 1.0),
        nx: 3,
        ny: 3,
        heights: vec![0.0; 8],
    });
    assert!(t.validate().is_err());
}

/// Contact depth: planes give the exact sphere depth; inside a block the nearest
/// face wins, so a point that entered through a side is pushed back out of it;
/// a sphere high above a block's side is not in contact.
#[test]
fn penetration_uses_the_nearest_face() {
    use nalgebra::Vector3;
    let flat = Terrain::flat();
    let (d, n) = flat.penetration(&Vector3::new(0.3, 0.2, -0.004), 0.0);
    assert!((d - 0.004).abs() < 1e-15 && n == Vector3::z());
    let (d, _) = flat.penetration(&Vector3::new(0.0, 0.0, 0.05), 0.06);
    assert!((d - 0.01).abs() < 1e-15);
    let theta = 0.4f64;
    let inclined = Terrain::inclined(theta, 1.0);
    // A sphere centred 0.1 m from the plane along its normal, radius 0.12: 2 cm deep.
    let normal = Vector3::new(theta.sin(), 0.0, theta.cos());
    let (d, n) = inclined.penetration(&(Vector3::new(1.0, 0.0, -theta.tan()) + normal * 0.1), 0.12);
    assert!((d - 0.02).abs() < 1e-12 && (n - normal).norm() < 1e-12);

    let mut t = Terrain::flat();
    t.blocks.push(Block {
        footprint: Rect::from_bounds(0.0, 0.4, -0.2, 0.2),
        height: 0.06,
        slope: [0.0, 0.0],
        side_slope: 20.0,
    });
    // On top, 1 mm deep.
    let (d, n) = t.penetration(&Vector3::new(0.2, 0.0, 0.059), 0.0);
    assert!((d - 0.001).abs() < 1e-12 && (n.z - 1.0).abs() < 1e-12);
    // 2 mm inside the +x side, 4 cm below the top: pushed out along +x, not up.
    let (d, n) = t.penetration(&Vector3::new(0.398, 0.0, 0.02), 0.0);
    assert!(n.x > 0.99, "normal {n:?}");
    assert!(d > 0.0 && d < 0.01, "depth {d}");
    // Outside the side, at ground level: only the ground counts.
    assert!(t.penetration(&Vector3::new(0.45, 0.0, 0.001), 0.0).0 < 0.0);
    // A head-sized sphere 1 m above the block's edge.
    assert!(t.penetration(&Vector3::new(0.4005, 0.0, 1.1), 0.11).0 < 0.0);
}
