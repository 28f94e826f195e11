//! Spatial vector algebra (Featherstone), with small `Copy` types.
//!
//! Spatial vectors are ordered `[angular; linear]`, as in the paper
//! (h_G = [k_G; l_G]). A [`Transform`] is named by its frames: a value called
//! `parent_from_child` maps coordinates in the child frame to the parent frame,
//! `p_parent = rotation * p_child + translation`.

mod articulated;
mod inertia;
mod motion;
mod transform;

pub use articulated::ArticulatedInertia;
pub use inertia::Inertia;
pub use motion::{Force, Motion};
pub use transform::Transform;

pub use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// The skew-symmetric matrix `[v]×` with `[v]× w = v × w`.
#[inline]
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Rotation matrix about a unit `axis` by `angle` (Rodrigues).
#[inline]
pub fn axis_angle_rotation(axis: &Vector3<f64>, angle: f64) -> Matrix3<f64> {
    let (s, c) = crate::math::sin_cos(angle);
    let k = skew(axis);
    Matrix3::identity() + k * s + k * k * (1.0 - c)
}
