//! Commanded task dynamics from PD laws, eqs. (24)-(27), and the angle-axis
//! orientation error they use.

use crate::spatial::{Matrix3, Vector3};
use nalgebra::{Rotation3, UnitQuaternion};

/// Angle-axis error `e_θ` (rad) that rotates `actual` onto `desired`, in world
/// axes: `exp([e_θ]×) · actual = desired` with |e_θ| ≤ π (eq. 24).
pub fn orientation_error_world(actual: &Matrix3<f64>, desired: &Matrix3<f64>) -> Vector3<f64> {
    rotation_log(&(desired * actual.transpose()))
}

/// The same error in the actual frame's own axes: `actual · exp([e]×) = desired`
/// (what a ball joint or the floating base, whose ω is in body axes, needs).
pub fn orientation_error_local(actual: &Matrix3<f64>, desired: &Matrix3<f64>) -> Vector3<f64> {
    rotation_log(&(actual.transpose() * desired))
}

/// Rotation vector of a rotation matrix (robust near 0 and π, via the quaternion).
pub fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    // The shorter way round.
    let q = if q.w < 0.0 { UnitQuaternion::new_unchecked(-q.into_inner()) } else { q };
    crate::math::scaled_axis(&q)
}

/// Eq. (24): `ω̇_c = ω̇_d + K_D(ω_d − ω) + K_P e_θ` (per-axis gains).
pub fn orientation_command(
    orientation_error: &Vector3<f64>,
    angular_velocity: &Vector3<f64>,
    desired_angular_velocity: &Vector3<f64>,
    desired_angular_acceleration: &Vector3<f64>,
    kp: &Vector3<f64>,
    kd: &Vector3<f64>,
) -> Vector3<f64> {
    desired_angular_acceleration
        + kd.component_mul(&(desired_angular_velocity - angular_velocity))
        + kp.component_mul(orientation_error)
}

/// Eq. (25): `p̈_c = p̈_d + K_D(ṗ_d − ṗ) + K_P(p_d − p)` (per-axis gains).
pub fn position_command(
    position: &Vector3<f64>,
    velocity: &Vector3<f64>,
    desired_position: &Vector3<f64>,
    desired_velocity: &Vector3<f64>,
    desired_acceleration: &Vector3<f64>,
    kp: &Vector3<f64>,
    kd: &Vector3<f64>,
) -> Vector3<f64> {
    desired_acceleration
        + kd.component_mul(&(desired_velocity - velocity))
        + kp.component_mul(&(desired_position - position))
}

/// Eq. (26): `l̇_G,c = m [p̈_G,d + K_D(ṗ_G,d − ṗ_G) + K_P(p_G,d − p_G)]` (N).
#[allow(clippy::too_many_arguments)]
pub fn linear_momentum_command(
    mass: f64,
    com: &Vector3<f64>,
    com_velocity: &Vector3<f64>,
    desired_com: &Vector3<f64>,
    desired_com_velocity: &Vector3<f64>,
    desired_com_acceleration: &Vector3<f64>,
    kp: &Vector3<f64>,
    kd: &Vector3<f64>,
) -> Vector3<f64> {
    position_command(com, com_velocity, desired_com, desired_com_velocity, desired_com_acceleration, kp, kd) * mass
}

/// Eq. (27): `k̇_G,c = k̇_G,d + K_D(k_G,d − k_G)` (N·m).
pub fn angular_momentum_command(
    angular_momentum: &Vector3<f64>,
    desired_angular_momentum: &Vector3<f64>,
    desired_rate: &Vector3<f64>,
    kd: &Vector3<f64>,
) -> Vector3<f64> {
    desired_rate + kd.component_mul(&(desired_angular_momentum - angular_momentum))
}

/// The revolute-joint pose law: `q̈_c = q̈_d + K_D(q̇_d − q̇) + K_P(q_d − q)`.
pub fn joint_command(q: f64, qd: f64, q_des: f64, qd_des: f64, qdd_des: f64, kp: f64, kd: f64) -> f64 {
    qdd_des + kd * (qd_des - qd) + kp * (q_des - q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::axis_angle_rotation;

    #[test]
    fn orientation_errors_recover_the_rotation() {
        let a = axis_angle_rotation(&Vector3::new(0.0, 0.6, 0.8), 0.7);
        let axis = Vector3::new(1.0, 2.0, -2.0) / 3.0;
        let d_world = axis_angle_rotation(&axis, 0.4) * a;
        let e = orientation_error_world(&a, &d_world);
        assert!((e - axis * 0.4).norm() < 1e-12);
        let d_local = a * axis_angle_rotation(&axis, -2.5);
        let e = orientation_error_local(&a, &d_local);
        assert!((e - axis * -2.5).norm() < 1e-12);
    }
}
