//! Configuration maths on the manifold, and conversion to MuJoCo's coordinates.
//!
//! Velocity convention: hinge rates; ball joints ω in body coordinates (as
//! MuJoCo); the free joint `[ω; v]` in body coordinates — ω first, and the
//! linear velocity of the body origin in *body* axes, so that the free joint's
//! motion subspace is the identity. MuJoCo's free-joint qvel is
//! `[v (world axes); ω (body axes)]`; [`MujocoConversion`] maps between the two.
//!
//! Integration is on SO(3) × R³ per joint, as MuJoCo's `mj_integratePos`:
//! `p ← p + R v Δt`, `Q ← Q ⊗ exp(ω Δt)`.

use super::{unit_quaternion, JointKind, Model};
use crate::error::{check_vector, InputError};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use rand::Rng;

fn write_quat(out: &mut [f64], q: &UnitQuaternion<f64>) {
    out[0] = q.w;
    out[1] = q.i;
    out[2] = q.j;
    out[3] = q.k;
}

fn exp_quat(omega: Vector3<f64>) -> UnitQuaternion<f64> {
    crate::math::quat_from_scaled_axis(&omega)
}

impl Model {
    /// The neutral configuration (MuJoCo's qpos0).
    pub fn neutral(&self) -> Vec<f64> {
        self.qpos0.clone()
    }

    /// `q_out = q ⊕ v·dt`. `q` and `q_out` may not alias; see [`Model::integrate_in_place`].
    pub fn integrate(&self, q: &[f64], v: &[f64], dt: f64, q_out: &mut [f64]) {
        q_out.copy_from_slice(q);
        self.integrate_in_place(q_out, v, dt);
    }

    /// `q ← q ⊕ v·dt`, without allocation.
    pub fn integrate_in_place(&self, q: &mut [f64], v: &[f64], dt: f64) {
        debug_assert_eq!(q.len(), self.nq);
        debug_assert_eq!(v.len(), self.nv);
        for b in &self.bodies[1..] {
            let (iq, iv) = (b.joint.idx_q, b.joint.idx_v);
            match b.joint.kind {
                JointKind::Hinge { .. } => q[iq] += v[iv] * dt,
                JointKind::Ball => {
                    let r = unit_quaternion(&q[iq..iq + 4]);
                    let w = Vector3::new(v[iv], v[iv + 1], v[iv + 2]) * dt;
                    write_quat(&mut q[iq..iq + 4], &(r * exp_quat(w)));
                }
                JointKind::Free => {
                    let r = unit_quaternion(&q[iq + 3..iq + 7]);
                    let lin = r * (Vector3::new(v[iv + 3], v[iv + 4], v[iv + 5]) * dt);
                    for k in 0..3 {
                        q[iq + k] += lin[k];
                    }
                    let w = Vector3::new(v[iv], v[iv + 1], v[iv + 2]) * dt;
                    write_quat(&mut q[iq + 3..iq + 7], &(r * exp_quat(w)));
                }
            }
        }
    }

    /// The velocity `v` with `integrate(q0, v, 1) = q1` (for each quaternion, the shorter rotation).
    pub fn difference(&self, q0: &[f64], q1: &[f64], v_out: &mut [f64]) {
        for b in &self.bodies[1..] {
            let (iq, iv) = (b.joint.idx_q, b.joint.idx_v);
            match b.joint.kind {
                JointKind::Hinge { .. } => v_out[iv] = q1[iq] - q0[iq],
                JointKind::Ball => {
                    let w = relative_rotation(&q0[iq..iq + 4], &q1[iq..iq + 4]);
                    v_out[iv..iv + 3].copy_from_slice(w.as_slice());
                }
                JointKind::Free => {
                    let r0 = unit_quaternion(&q0[iq + 3..iq + 7]);
                    let dp = Vector3::new(q1[iq] - q0[iq], q1[iq + 1] - q0[iq + 1], q1[iq + 2] - q0[iq + 2]);
                    let lin = r0.inverse() * dp;
                    let w = relative_rotation(&q0[iq + 3..iq + 7], &q1[iq + 3..iq + 7]);
                    v_out[iv..iv + 3].copy_from_slice(w.as_slice());
                    v_out[iv + 3..iv + 6].copy_from_slice(lin.as_slice());
                }
            }
        }
    }

    /// Makes every quaternion in q unit length (zero quaternions become the identity).
    pub fn normalize(&self, q: &mut [f64]) {
        for b in &self.bodies[1..] {
            let iq = b.joint.idx_q;
            let start = match b.joint.kind {
                JointKind::Hinge { .. } => continue,
                JointKind::Ball => iq,
                JointKind::Free => iq + 3,
            };
            let s = &mut q[start..start + 4];
            let n = s.iter().map(|x| x * x).sum::<f64>().sqrt();
            if n > 1e-300 && n.is_finite() {
                s.iter_mut().for_each(|x| *x /= n);
            } else {
                s.copy_from_slice(&[1.0, 0.0, 0.0, 0.0]);
            }
        }
    }

    /// A random valid configuration: hinges uniform in their range (or ±π), uniformly random
    /// quaternions, free-joint positions within ±1 m of the neutral one.
    pub fn random_configuration<R: Rng>(&self, rng: &mut R) -> Vec<f64> {
        let mut q = self.neutral();
        for b in &self.bodies[1..] {
            let iq = b.joint.idx_q;
            match b.joint.kind {
                JointKind::Hinge { .. } => {
                    let (lo, hi) = b.joint.range.unwrap_or((-std::f64::consts::PI, std::f64::consts::PI));
                    q[iq] = rng.random_range(lo..hi);
                }
                JointKind::Ball => write_quat(&mut q[iq..iq + 4], &random_rotation(rng)),
                JointKind::Free => {
                    for k in 0..3 {
                        q[iq + k] += rng.random_range(-1.0..1.0);
                    }
                    write_quat(&mut q[iq + 3..iq + 7], &random_rotation(rng));
                }
            }
        }
        q
    }

    /// Checks that a configuration has the right length, finite entries and non-zero quaternions.
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), InputError> {
        check_vector("q", q, self.nq)?;
        for b in &self.bodies[1..] {
            let start = match b.joint.kind {
                JointKind::Hinge { .. } => continue,
                JointKind::Ball => b.joint.idx_q,
                JointKind::Free => b.joint.idx_q + 3,
            };
            let n: f64 = q[start..start + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
            if (n - 1.0).abs() > 1e-6 {
                return Err(InputError::Invalid(format!(
                    "q: quaternion of joint '{}' has norm {n}, expected 1",
                    b.joint.name
                )));
            }
        }
        Ok(())
    }
}

/// log(q0⁻¹ q1) as a rotation vector (the shorter way round).
fn relative_rotation(q0: &[f64], q1: &[f64]) -> Vector3<f64> {
    let d = unit_quaternion(q0).inverse() * unit_quaternion(q1);
    let d = if d.w < 0.0 { UnitQuaternion::new_unchecked(-d.into_inner()) } else { d };
    crate::math::scaled_axis(&d)
}

fn random_rotation<R: Rng>(rng: &mut R) -> UnitQuaternion<f64> {
    // Shoemake's uniform random rotation.
    let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    UnitQuaternion::from_quaternion(Quaternion::new(
        a * crate::math::sin(tau * u2),
        a * crate::math::cos(tau * u2),
        b * crate::math::sin(tau * u3),
        b * crate::math::cos(tau * u3),
    ))
}

/// Conversion between this crate's velocity coordinates and MuJoCo's qvel.
///
/// Only free joints differ: ours `[ω_b; v_b]`, MuJoCo's `[R v_b; ω_b]`. The map
/// `v_mj = T(q) v` is orthogonal, so generalized forces convert with the same
/// T (`τ_mj = T τ`), the mass matrix as `T H Tᵀ`, and accelerations pick up the
/// term Ṫ: `v̇_b = Rᵀ a_world − ω_b × v_b`.
pub struct MujocoConversion;

impl MujocoConversion {
    /// MuJoCo qvel (or any generalized force, qfrc) from ours. `q` is the configuration.
    pub fn to_mujoco(model: &Model, q: &[f64], ours: &[f64], mj: &mut [f64]) {
        mj.copy_from_slice(ours);
        for b in &model.bodies[1..] {
            if b.joint.kind == JointKind::Free {
                let (iq, iv) = (b.joint.idx_q, b.joint.idx_v);
                let r = unit_quaternion(&q[iq + 3..iq + 7]);
                let w = Vector3::new(ours[iv], ours[iv + 1], ours[iv + 2]);
                let lin = r * Vector3::new(ours[iv + 3], ours[iv + 4], ours[iv + 5]);
                mj[iv..iv + 3].copy_from_slice(lin.as_slice());
                mj[iv + 3..iv + 6].copy_from_slice(w.as_slice());
            }
        }
    }

    /// Our velocity (or generalized force) from MuJoCo's qvel (or qfrc).
    pub fn from_mujoco(model: &Model, q: &[f64], mj: &[f64], ours: &mut [f64]) {
        ours.copy_from_slice(mj);
        for b in &model.bodies[1..] {
            if b.joint.kind == JointKind::Free {
                let (iq, iv) = (b.joint.idx_q, b.joint.idx_v);
                let r = unit_quaternion(&q[iq + 3..iq + 7]);
                let lin = r.inverse() * Vector3::new(mj[iv], mj[iv + 1], mj[iv + 2]);
                ours[iv..iv + 3].copy_from_slice(&mj[iv + 3..iv + 6]);
                ours[iv + 3..iv + 6].copy_from_slice(lin.as_slice());
            }
        }
    }

    /// Our acceleration from MuJoCo's qacc, given our velocity `v` at configuration `q`.
    pub fn acceleration_from_mujoco(model: &Model, q: &[f64], v: &[f64], mj_qacc: &[f64], ours: &mut [f64]) {
        Self::from_mujoco(model, q, mj_qacc, ours);
        for b in &model.bodies[1..] {
            if b.joint.kind == JointKind::Free {
                let iv = b.joint.idx_v;
                let w = Vector3::new(v[iv], v[iv + 1], v[iv + 2]);
                let lin = Vector3::new(v[iv + 3], v[iv + 4], v[iv + 5]);
                let c = w.cross(&lin);
                for k in 0..3 {
                    ours[iv + 3 + k] -= c[k];
                }
            }
        }
    }

    /// MuJoCo's qacc from our acceleration, given our velocity `v` at configuration `q`.
    pub fn acceleration_to_mujoco(model: &Model, q: &[f64], v: &[f64], ours: &[f64], mj_qacc: &mut [f64], scratch: &mut [f64]) {
        scratch.copy_from_slice(ours);
        for b in &model.bodies[1..] {
            if b.joint.kind == JointKind::Free {
                let iv = b.joint.idx_v;
                let w = Vector3::new(v[iv], v[iv + 1], v[iv + 2]);
                let lin = Vector3::new(v[iv + 3], v[iv + 4], v[iv + 5]);
                let c = w.cross(&lin);
                for k in 0..3 {
                    scratch[iv + 3 + k] += c[k];
                }
            }
        }
        Self::to_mujoco(model, q, scratch, mj_qacc);
    }
}
