//! Shared helpers of the simulator tests: a box on a free joint with corner sites,
//! the humanoid, and a joint-space PD that holds a pose.
#![allow(dead_code)]

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use ptsc::model::{BodySpec, GeomShape, JointKind, JointSpec, Model, ModelBuilder};
use ptsc::sim::{BodyPoints, ContactPoints, FootPoints, SimSettings};
use ptsc::spatial::{Inertia, Transform};

pub const BOX_MASS: f64 = 10.0;
pub const BOX_HALF: [f64; 3] = [0.2, 0.15, 0.1];

/// A uniform box of `BOX_MASS` kg and half-extents `BOX_HALF` on a free joint,
/// centred at `position` with orientation `rotation`, with a site at each of
/// its 8 corners (`corner0`..`corner7`, bit k of the index = sign of axis k).
pub fn box_model(position: Vector3<f64>, rotation: Matrix3<f64>, gravity: Vector3<f64>) -> Model {
    let [a, b, c] = BOX_HALF;
    let m = BOX_MASS;
    let inertia = Matrix3::from_diagonal(&Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b)) * (m / 3.0);
    let mut builder = ModelBuilder::new("box");
    builder.set_gravity(gravity);
    let h = builder
        .add_body(
            0,
            BodySpec {
                name: "box".into(),
                parent_from_body: Transform::new(rotation, position),
                joints: vec![JointSpec::new("root", JointKind::Free)],
                inertia: Inertia::from_com(m, Vector3::zeros(), inertia),
            },
        )
        .expect("box body");
    for k in 0..8 {
        let s = |bit: usize| if k & (1 << bit) != 0 { 1.0 } else { -1.0 };
        let p = Vector3::new(s(0) * a, s(1) * b, s(2) * c);
        builder
            .add_site(h, format!("corner{k}"), Transform::from_translation(p))
            .expect("site");
    }
    builder
        .add_geom(
            h,
            "box",
            Transform::IDENTITY,
            GeomShape::Box {
                half_extents: Vector3::new(a, b, c),
            },
            [1.0; 4],
        )
        .expect("geom");
    builder.build().expect("box model")
}

/// Settings with the box's 8 corners as the (sole) contact points.
pub fn box_settings() -> SimSettings {
    let names = (0..8).map(|k| format!("corner{k}")).collect();
    SimSettings {
        contact_points: ContactPoints {
            feet: FootPoints::Sites(names),
            sole_lattice: 2,
            body: BodyPoints::None,
        },
        ..SimSettings::default()
    }
}

pub fn rotation_y(angle: f64) -> Matrix3<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::y_axis(), angle)
        .to_rotation_matrix()
        .into_inner()
}


/// Joint-space PD towards `target` on every actuated dof of humanoid26 (actuator i on dof 6 + i).
#[allow(clippy::too_many_arguments)]
pub fn hold_pose(
    model: &Model,
    target: &[f64],
    q: &[f64],
    v: &[f64],
    kp: f64,
    kd: f64,
    scratch: &mut [f64],
    ctrl: &mut [f64],
) {
    model.difference(q, target, scratch);
    for (i, u) in ctrl.iter_mut().enumerate() {
        *u = kp * scratch[6 + i] - kd * v[6 + i];
    }
}
