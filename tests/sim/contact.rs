//! The penalty contact model on a box with 8 corner points: static penetration,
//! resting without drift, centre of pressure, sliding and sticking on slopes,
//! per-region friction.


use nalgebra::{Matrix3, Vector3};
use ptsc::sim::{FrictionPatch, NormalModel, Rect, Simulator, Terrain};
use crate::support::sim::*;

const G: f64 = 9.81;

fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -G)
}

/// World position and velocity of the box centre (its body origin).
fn box_pose(sim: &Simulator) -> (Vector3<f64>, Vector3<f64>) {
    let q = sim.q();
    let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[3], q[4], q[5], q[6]));
    let v = sim.v();
    (Vector3::new(q[0], q[1], q[2]), r * Vector3::new(v[3], v[4], v[5]))
}

fn resting_box(normal_model: NormalModel, at: [f64; 2]) {
    let c = BOX_HALF[2];
    // Released touching the ground, so the settling transient is the static sag only.
    let model = box_model(Vector3::new(at[0], at[1], c), Matrix3::identity(), gravity());
    let mut settings = box_settings();
    settings.contact.normal_model = normal_model;
    let k = settings.contact.normal_stiffness;
    let mut sim = Simulator::new(model, settings, Terrain::flat()).expect("simulator");
    // Hunt–Crossley damping k·c·d is small at millimetre depths (ζ ≈ 0.04 here), so it settles slower.
    let settle = if normal_model == NormalModel::Linear { 2.0 } else { 6.0 };
    for _ in 0..(settle / sim.timestep()) as usize {
        sim.step(&[]).expect("step");
    }
    let expected = BOX_MASS * G / (4.0 * k);
    let out = sim.output().clone();
    assert_eq!(out.contacts_active, 4, "the bottom face rests on 4 corners");
    for c in out.contacts.iter().filter(|c| c.in_contact) {
        assert!(
            (c.penetration - expected).abs() < 1e-9 * expected.max(1.0) + 1e-12,
            "penetration {} vs m·g/(N·k) = {expected}",
            c.penetration
        );
        assert!((c.force.z - BOX_MASS * G / 4.0).abs() < 1e-6);
    }
    assert!((out.ground_wrench.linear.z - BOX_MASS * G).abs() < 1e-6);
    // The centre of pressure is under the centre of mass, on the surface.
    let cop = out.center_of_pressure.expect("CoP defined in support");
    assert!((cop - Vector3::new(at[0], at[1], 0.0)).norm() < 1e-9, "CoP {cop:?}");
    // And it stays put: 10 more seconds move it by less than a nanometre.
    let (p0, _) = box_pose(&sim);
    assert!((p0.z - (c - expected)).abs() < 1e-9);
    for _ in 0..(10.0 / sim.timestep()) as usize {
        sim.step(&[]).expect("step");
    }
    let (p1, v1) = box_pose(&sim);
    assert!((p1 - p0).norm() < 1e-9, "drift {:?}", p1 - p0);
    assert!(v1.norm() < 1e-9);
    assert!(sim.output().contacts.iter().all(|c| !c.slipping));
}

#[test]
fn box_rests_at_the_static_penetration_linear() {
    resting_box(NormalModel::Linear, [0.3, -0.2]);
}

#[test]
fn box_rests_at_the_static_penetration_hunt_crossley() {
    resting_box(NormalModel::HuntCrossley, [0.0, 0.0]);
}

/// A box on a plane inclined by θ with friction μ, released at rest with its
/// bottom face on the plane. Returns (speed along the slope at 1 s and 3 s,
/// displacement along the slope between 1 s and 10 s, any slip after 1 s).
fn box_on_slope(theta: f64, mu: f64) -> (f64, f64, f64, bool) {
    let c = BOX_HALF[2];
    let n = Vector3::new(theta.sin(), 0.0, theta.cos());
    let model = box_model(n * c, rotation_y(theta), gravity());
    let mut sim = Simulator::new(model, box_settings(), Terrain::inclined(theta, mu)).expect("simulator");
    let down = Vector3::new(theta.cos(), 0.0, -theta.sin());
    let dt = sim.timestep();
    let (mut v1, mut v3, mut p1, mut slip_late) = (0.0, 0.0, Vector3::zeros(), false);
    for k in 1..=(10.0 / dt).round() as usize {
        let out = sim.step(&[]).expect("step");
        let slipping = out.contacts.iter().any(|c| c.slipping);
        let t = k as f64 * dt;
        if t > 1.0 {
            slip_late |= slipping;
        }
        let (p, v) = box_pose(&sim);
        if (t - 1.0).abs() < dt / 2.0 {
            v1 = v.dot(&down);
            p1 = p;
        }
        if (t - 3.0).abs() < dt / 2.0 {
            v3 = v.dot(&down);
        }
        if t >= 3.0 && theta.tan() > mu {
            break;
        }
    }
    let (p10, _) = box_pose(&sim);
    (v1, v3, (p10 - p1).dot(&down), slip_late)
}

/// Steeper than atan(μ): Coulomb sliding, a = g(sin θ − μ cos θ). Once the
/// normal transient has decayed (ζ = 4b/(2√(4k·m)) = 0.4 at ω = 200 rad/s: e^(−ζωt) = e^(−80) at
/// 1 s) the 4 points slide with |f_t| = μ f_n exactly and Σ f_n = m g cos θ; the
/// box's small constant tilt on unequal penetrations changes neither, so only
/// round-off and the anchor lag remain: tolerance 1e-4 relative (measured 5e-13).
#[test]
fn box_slides_down_a_steep_slope_at_the_coulomb_acceleration() {
    let (theta, mu) = (35f64.to_radians(), 0.5);
    let (v1, v3, _, slipping) = box_on_slope(theta, mu);
    let a = (v3 - v1) / 2.0;
    let expected = G * (theta.sin() - mu * theta.cos());
    eprintln!("slope 35°, μ = 0.5: a = {a:.6} m/s², expected {expected:.6} (relative error {:.1e})", (a - expected).abs() / expected);
    assert!((a - expected).abs() < 1e-4 * expected, "a = {a}, expected {expected}");
    assert!(slipping, "sliding points must be flagged as slipping");
}

/// Shallower than atan(μ): the stick springs hold the box; after the touchdown
/// transient it does not creep (bound: 1 µm over 9 s, far below the stick-spring
/// deflection m g sin θ/(4 k_t) ≈ 63 µm).
#[test]
fn box_sticks_on_a_shallow_slope_and_does_not_creep() {
    let (theta, mu) = (15f64.to_radians(), 0.5);
    let (_, _, creep, slipping) = box_on_slope(theta, mu);
    eprintln!("slope 15°, μ = 0.5: creep between 1 s and 10 s = {creep:e} m");
    assert!(creep.abs() < 1e-6, "creep {creep} m");
    assert!(!slipping);
}

/// The same slope at μ above and below tan θ, by a friction patch under the box.
#[test]
fn friction_patches_change_sticking_to_sliding() {
    let theta = 20f64.to_radians(); // tan θ = 0.364
    let c = BOX_HALF[2];
    let n = Vector3::new(theta.sin(), 0.0, theta.cos());
    let mut slid = Vec::new();
    for patch_mu in [0.6, 0.3] {
        let model = box_model(n * c, rotation_y(theta), gravity());
        let mut terrain = Terrain::inclined(theta, 0.6);
        terrain.friction_patches.push(FrictionPatch {
            footprint: Rect::from_bounds(-1.0, 1.0, -1.0, 1.0),
            friction: patch_mu,
        });
        let mut sim = Simulator::new(model, box_settings(), terrain).expect("simulator");
        let start = box_pose(&sim).0;
        for _ in 0..2000 {
            sim.step(&[]).expect("step");
        }
        slid.push((box_pose(&sim).0 - start).norm());
    }
    assert!(slid[0].abs() < 1e-3, "μ = 0.6 > tan θ holds: moved {}", slid[0]);
    assert!(slid[1] > 0.05, "μ = 0.3 < tan θ slides: moved {}", slid[1]);
}

/// A box dropped flat: the ground pushes but never pulls, and the impact is absorbed.
#[test]
fn dropped_box_bounces_without_pulling_and_settles() {
    let c = BOX_HALF[2];
    let model = box_model(Vector3::new(0.0, 0.0, c + 0.5), Matrix3::identity(), gravity());
    let mut sim = Simulator::new(model, box_settings(), Terrain::flat()).expect("simulator");
    let mut deepest = 0.0f64;
    for _ in 0..(3.0 / sim.timestep()) as usize {
        let out = sim.step(&[]).expect("step");
        deepest = deepest.max(out.max_penetration);
        for c in &out.contacts {
            assert!(c.force.dot(&c.normal) >= 0.0, "a contact pulled: {:?}", c.force);
        }
    }
    // Impact at √(2 g h) = 3.1 m/s on 4 springs of 1e5 N/m: at most v·√(m/4k) = 1.6 cm.
    let v_impact = (2.0 * G * 0.5f64).sqrt();
    assert!(
        deepest < v_impact * (BOX_MASS / (4.0 * 1e5)).sqrt(),
        "penetration {deepest}"
    );
    let (_, v) = box_pose(&sim);
    assert!(v.norm() < 1e-6, "not settled: {v:?}");
}
