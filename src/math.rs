//! The transcendental functions ptsc computes with, from one implementation
//! on every target: the `libm` crate (Rust's port of musl's libm).
//!
//! Why: `f64::sin` is the C library's natively (glibc, whose last bits
//! differ between versions, or macOS's, or Windows') and Rust's libm port in
//! wasm. The controller's interior-point solver and the contact simulation
//! amplify a last-bit difference into a different run — a kick that stands
//! natively fell on the page. With these, the native build and the wasm
//! package compute the same bits (`tests/fixtures/cross_target.json`, checked
//! natively and in `wasm-pack test`), and so do machines with different C
//! libraries. `+ − × ÷` and `sqrt` are IEEE-754 correctly rounded everywhere
//! and need nothing. A test (`tests/model/one_libm.rs`) keeps `.sin()` and
//! its kin, and nalgebra's rotations that call them, out of `src/`.

use nalgebra::{Quaternion, Rotation3, UnitQuaternion, Vector3};

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// The angle of (x, y) from the x axis, in (−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// √(x² + y²) without overflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// The rotation by `angle` about the unit vector `axis` (nalgebra's
/// `UnitQuaternion::from_axis_angle`, with this module's sine and cosine).
pub fn quat_from_axis_angle(axis: &Vector3<f64>, angle: f64) -> UnitQuaternion<f64> {
    let (s, c) = sin_cos(0.5 * angle);
    UnitQuaternion::new_unchecked(Quaternion::from_parts(c, axis * s))
}

/// The rotation by |v| about v/|v|, the identity for v = 0 (nalgebra's
/// `UnitQuaternion::from_scaled_axis`).
pub fn quat_from_scaled_axis(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    let angle = v.norm();
    if angle > 0.0 {
        quat_from_axis_angle(&(v / angle), angle)
    } else {
        UnitQuaternion::identity()
    }
}

/// The rotation vector of `q`: axis × angle, the angle in [0, π] (nalgebra's
/// `UnitQuaternion::scaled_axis`).
pub fn scaled_axis(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let v = if q.w >= 0.0 { q.vector().into_owned() } else { -q.vector() };
    let n = v.norm();
    if n > 0.0 {
        v * (2.0 * atan2(n, q.w.abs()) / n)
    } else {
        Vector3::zeros()
    }
}

/// The rotation vector of a rotation matrix (through its quaternion, which
/// takes square roots only).
pub fn rotation_scaled_axis(r: &Rotation3<f64>) -> Vector3<f64> {
    scaled_axis(&UnitQuaternion::from_rotation_matrix(r))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_agree_with_nalgebra_to_rounding() {
        for (k, v) in [Vector3::new(0.3, -0.5, 0.9), Vector3::new(1e-9, 0.0, 0.0), Vector3::new(0.0, 3.0, 0.1), Vector3::zeros()].iter().enumerate() {
            let ours = quat_from_scaled_axis(v);
            let theirs = UnitQuaternion::from_scaled_axis(*v);
            assert!((ours.coords - theirs.coords).norm() < 1e-15, "case {k}: {ours:?} vs {theirs:?}");
            assert!((scaled_axis(&ours) - theirs.scaled_axis()).norm() < 1e-14, "case {k}");
            assert!((rotation_scaled_axis(&theirs.to_rotation_matrix()) - theirs.scaled_axis()).norm() < 1e-12, "case {k}");
        }
        let q = quat_from_axis_angle(&Vector3::y(), 2.5);
        assert!((scaled_axis(&q) - Vector3::new(0.0, 2.5, 0.0)).norm() < 1e-15);
        // Beyond π the quaternion's sign flips and the angle stays in [0, π].
        let q = quat_from_axis_angle(&Vector3::z(), 4.0);
        assert!((scaled_axis(&q) - Vector3::new(0.0, 0.0, 4.0 - 2.0 * std::f64::consts::PI)).norm() < 1e-14);
        assert_eq!(sin_cos(0.7), (sin(0.7), cos(0.7)));
    }
}
