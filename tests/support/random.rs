//! Shared test helpers: seeded random trees with every joint kind, random states.
#![allow(dead_code)]

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use ptsc::model::{BodySpec, JointKind, JointSpec, Model, ModelBuilder};
use ptsc::spatial::{Inertia, Transform};
use rand::{rngs::SmallRng, Rng, SeedableRng};

pub fn rng(seed: u64) -> SmallRng {
    SmallRng::seed_from_u64(seed)
}

pub fn random_vector(rng: &mut SmallRng, scale: f64) -> Vector3<f64> {
    Vector3::new(rng.random_range(-scale..scale), rng.random_range(-scale..scale), rng.random_range(-scale..scale))
}

pub fn random_rotation(rng: &mut SmallRng) -> Matrix3<f64> {
    UnitQuaternion::from_scaled_axis(random_vector(rng, 3.0)).to_rotation_matrix().into_inner()
}

pub fn random_unit(rng: &mut SmallRng) -> Vector3<f64> {
    loop {
        let v = random_vector(rng, 1.0);
        if v.norm() > 0.1 {
            return v.normalize();
        }
    }
}

/// A physically valid random inertia (principal moments obeying the triangle inequality).
pub fn random_inertia(rng: &mut SmallRng) -> Inertia {
    let mass = rng.random_range(0.5..5.0);
    let (a, b, c): (f64, f64, f64) = (rng.random_range(0.05..0.4), rng.random_range(0.05..0.4), rng.random_range(0.05..0.4));
    // Box-like principal moments are always physical.
    let d = Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b) * (mass / 12.0);
    let r = random_rotation(rng);
    Inertia::from_com(mass, random_vector(rng, 0.2), r * Matrix3::from_diagonal(&d) * r.transpose())
}

/// A random tree: a free-floating root and `n` more MJCF bodies with hinge, ball,
/// two-hinge and welded (no joint) attachments, with armature.
pub fn random_tree(seed: u64, n: usize, armature: bool) -> Model {
    let mut rng = rng(seed);
    let mut b = ModelBuilder::new(format!("random{seed}"));
    let root = b
        .add_body(0, BodySpec {
            name: "root".into(),
            parent_from_body: Transform::new(random_rotation(&mut rng), random_vector(&mut rng, 1.0)),
            joints: vec![JointSpec::new("root", JointKind::Free)],
            inertia: random_inertia(&mut rng),
        })
        .expect("root");
    let mut handles = vec![root];
    for k in 0..n {
        let parent = handles[rng.random_range(0..handles.len())];
        let joint = |name: String, rng: &mut SmallRng, ball: bool| {
            let mut j = JointSpec::new(name, if ball { JointKind::Ball } else { JointKind::Hinge { axis: random_unit(rng) } });
            j.anchor = random_vector(rng, 0.1);
            if armature {
                j.armature = rng.random_range(0.0..0.1);
            }
            j
        };
        let joints = match k % 4 {
            0 => vec![joint(format!("j{k}"), &mut rng, false)],
            1 => vec![joint(format!("j{k}"), &mut rng, true)],
            2 => vec![joint(format!("j{k}a"), &mut rng, false), joint(format!("j{k}b"), &mut rng, false)],
            _ => vec![],
        };
        let h = b
            .add_body(parent, BodySpec {
                name: format!("b{k}"),
                parent_from_body: Transform::new(random_rotation(&mut rng), random_vector(&mut rng, 0.5)),
                joints,
                inertia: random_inertia(&mut rng),
            })
            .expect("body");
        b.add_site(h, format!("s{k}"), Transform::from_translation(random_vector(&mut rng, 0.2))).expect("site");
        handles.push(h);
    }
    b.build().expect("random tree builds")
}

pub fn random_state(model: &Model, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = rng(seed);
    let q = model.random_configuration(&mut rng);
    let v = (0..model.nv).map(|_| rng.random_range(-2.0..2.0)).collect();
    let a = (0..model.nv).map(|_| rng.random_range(-2.0..2.0)).collect();
    (q, v, a)
}

/// Largest absolute entry difference, scaled by the larger magnitude (at least 1).
pub fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().chain(b).fold(1.0f64, |m, x| m.max(x.abs()));
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}
