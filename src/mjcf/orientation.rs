//! Frame poses: `pos` plus one of MuJoCo's orientation forms (`quat`,
//! `axisangle`, `xyaxes`, `zaxis`, `euler`), and `fromto` segments. The
//! arithmetic follows MuJoCo's compiler (user_objects.cc, user_util.cc) so
//! the same file gives the same frames.

use super::attrs::Elem;
use super::compiler::Compiler;
use super::limits;
use super::schema::ORIENTATION;
use super::source::Source;
use crate::error::{clip, ModelError};
use crate::spatial::{Transform, Vector3};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion};

/// MuJoCo's mjEPS: squared norms below it count as zero.
const EPS: f64 = 1e-14;

/// `v / |v|`, or `None` if `v` is (nearly) zero.
fn normalized(v: Vector3<f64>) -> Option<Vector3<f64>> {
    let n2 = v.norm_squared();
    if n2.is_finite() {
        return (n2 >= EPS).then(|| v / n2.sqrt());
    }
    // |v|² overflows: divide by the largest component first (only a direction is wanted).
    let scaled = v / v.amax();
    Some(scaled / scaled.norm())
}

/// The unit quaternion along `q`, or `None` if `q` is (nearly) zero.
fn unit_quaternion(q: Quaternion<f64>) -> Option<UnitQuaternion<f64>> {
    let n2 = q.norm_squared();
    if n2.is_finite() {
        return (n2 >= EPS).then(|| UnitQuaternion::from_quaternion(q));
    }
    // |q|² overflows: divide by the largest component first (only a rotation is wanted).
    Some(UnitQuaternion::from_quaternion(q / q.coords.amax()))
}

/// The rotation given by the element's orientation attribute (identity if none).
pub(super) fn rotation(e: &Elem<'_>, src: &Source<'_, '_>, compiler: &Compiler) -> Result<Matrix3<f64>, ModelError> {
    let Some(attr) = e.last_of(&ORIENTATION) else { return Ok(Matrix3::identity()) };
    let fail = |m: &str| e.attr_error(src, attr, m);
    let quat = match attr.name {
        "quat" => {
            let [w, x, y, z] = e.numbers::<4>(src, "quat")?.unwrap_or([1.0, 0.0, 0.0, 0.0]);
            unit_quaternion(Quaternion::new(w, x, y, z)).ok_or_else(|| fail("the quaternion is zero"))?
        }
        "axisangle" => {
            let [x, y, z, a] = e.numbers::<4>(src, "axisangle")?.unwrap_or([0.0, 0.0, 1.0, 0.0]);
            let bound = compiler.angle_bound();
            if !bound.contains(a) {
                let written = attr.value.split_whitespace().nth(3).unwrap_or("");
                return Err(fail(&format!("the angle {}", bound.violation(format_args!("'{}'", clip(written))))));
            }
            let axis = normalized(Vector3::new(x, y, z)).ok_or_else(|| fail("the axis is zero"))?;
            let half = compiler.angle(a) / 2.0;
            UnitQuaternion::from_quaternion(Quaternion::from_parts(crate::math::cos(half), axis * crate::math::sin(half)))
        }
        "xyaxes" => {
            let v = e.numbers::<6>(src, "xyaxes")?.unwrap_or([1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
            let x = normalized(Vector3::new(v[0], v[1], v[2])).ok_or_else(|| fail("the x axis is zero"))?;
            // Gram-Schmidt: y is made orthogonal to x, as MuJoCo does. A y so large that
            // the projection could overflow is scaled first (only its direction counts).
            let mut y_raw = Vector3::new(v[3], v[4], v[5]);
            if !y_raw.norm_squared().is_finite() {
                y_raw /= y_raw.amax();
            }
            let y = normalized(y_raw - x * x.dot(&y_raw))
                .ok_or_else(|| fail("the y axis is zero or parallel to the x axis"))?;
            let z = x.cross(&y);
            let m = Matrix3::from_columns(&[x, y, z]);
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m))
        }
        "zaxis" => {
            let [x, y, z] = e.numbers::<3>(src, "zaxis")?.unwrap_or([0.0, 0.0, 1.0]);
            let v = normalized(Vector3::new(x, y, z)).ok_or_else(|| fail("the z axis is zero"))?;
            z_to_quat(v)
        }
        _ => {
            let angles = e.bounded::<3>(src, "euler", compiler.angle_bound())?.unwrap_or([0.0; 3]);
            euler_quat(angles.map(|a| compiler.angle(a)), compiler.eulerseq)
        }
    };
    Ok(quat.to_rotation_matrix().into_inner())
}

/// `pos` and orientation of the element's frame in its parent.
pub(super) fn pose(e: &Elem<'_>, src: &Source<'_, '_>, compiler: &Compiler) -> Result<Transform, ModelError> {
    let pos = e.bounded::<3>(src, "pos", &limits::LENGTH)?.unwrap_or([0.0; 3]);
    Ok(Transform::new(rotation(e, src, compiler)?, Vector3::from(pos)))
}

/// Euler angles (rad) in the compiler's sequence: a lowercase axis rotates with
/// the frame (post-multiplied), an uppercase one is fixed in the parent (pre-multiplied).
pub(super) fn euler_quat(angles: [f64; 3], seq: [u8; 3]) -> UnitQuaternion<f64> {
    let mut q = UnitQuaternion::identity();
    for (angle, axis) in angles.into_iter().zip(seq) {
        let unit = match axis.to_ascii_lowercase() {
            b'x' => Vector3::x_axis(),
            b'y' => Vector3::y_axis(),
            _ => Vector3::z_axis(),
        };
        let r = crate::math::quat_from_axis_angle(&unit, angle);
        q = if axis.is_ascii_lowercase() { q * r } else { r * q };
    }
    q
}

/// MuJoCo's `mjuu_z2quat`: the minimal rotation taking the z axis to the unit vector `v`
/// (a half turn about x when `v` points down z).
pub(super) fn z_to_quat(v: Vector3<f64>) -> UnitQuaternion<f64> {
    let cross = Vector3::new(-v.y, v.x, 0.0);
    let n2 = cross.norm_squared();
    let s = if n2 < EPS { 0.0 } else { n2.sqrt() };
    let axis = if s < 1e-10 { Vector3::x() } else { cross / s };
    let half = crate::math::atan2(s, v.z) / 2.0;
    UnitQuaternion::from_quaternion(Quaternion::from_parts(crate::math::cos(half), axis * crate::math::sin(half)))
}

/// A `fromto` segment: its frame (origin at the midpoint, z along the segment) and half-length.
pub(super) fn from_to(values: [f64; 6]) -> Option<(Transform, f64)> {
    let from = Vector3::new(values[0], values[1], values[2]);
    let to = Vector3::new(values[3], values[4], values[5]);
    // MuJoCo points z from `to` towards `from`; the shapes are symmetric, but the frame is kept identical.
    let d = from - to;
    let n2 = d.norm_squared();
    if n2 < EPS {
        return None;
    }
    let n = n2.sqrt();
    let rotation = z_to_quat(d / n).to_rotation_matrix().into_inner();
    Some((Transform::new(rotation, (from + to) / 2.0), n / 2.0))
}
