//! Joint kinds and their motion subspaces.
//!
//! Every joint frame coincides with its body's frame (the builder puts the
//! body origin at the joint anchor), so each motion subspace S is constant in
//! body coordinates and S is the same for every configuration: Ṡ = 0.

use crate::spatial::{axis_angle_rotation, Motion, Transform, Vector3};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion};

/// The kind of a joint, with what defines its motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// Floating base: q = [position (world); quaternion w,x,y,z], v = [ω; v] in body coordinates.
    Free,
    /// Spherical: q = quaternion w,x,y,z, v = ω in body coordinates.
    Ball,
    /// Revolute about a unit `axis` in body coordinates: q = angle (rad), v = angular rate.
    Hinge { axis: Vector3<f64> },
}

impl JointKind {
    /// Number of configuration coordinates.
    pub const fn nq(&self) -> usize {
        match self {
            JointKind::Free => 7,
            JointKind::Ball => 4,
            JointKind::Hinge { .. } => 1,
        }
    }

    /// Number of velocity coordinates (degrees of freedom).
    pub const fn nv(&self) -> usize {
        match self {
            JointKind::Free => 6,
            JointKind::Ball => 3,
            JointKind::Hinge { .. } => 1,
        }
    }

    /// Column `k` of the motion subspace S (body coordinates).
    #[inline]
    pub fn motion_subspace_column(&self, k: usize) -> Motion {
        let mut m = Motion::ZERO;
        match self {
            JointKind::Hinge { axis } => m.angular = *axis,
            JointKind::Ball => m.angular[k] = 1.0,
            JointKind::Free => {
                if k < 3 {
                    m.angular[k] = 1.0
                } else {
                    m.linear[k - 3] = 1.0
                }
            }
        }
        m
    }

    /// S · v for this joint's slice of the velocity vector.
    #[inline]
    pub fn motion(&self, v: &[f64]) -> Motion {
        match self {
            JointKind::Hinge { axis } => Motion::new(axis * v[0], Vector3::zeros()),
            JointKind::Ball => Motion::new(Vector3::new(v[0], v[1], v[2]), Vector3::zeros()),
            JointKind::Free => {
                Motion::new(Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]))
            }
        }
    }

    /// The joint transform `joint_from_body` for this joint's slice of q
    /// (q relative to the hinge's reference angle already).
    #[inline]
    pub fn transform(&self, q: &[f64], hinge_ref: f64) -> Transform {
        match self {
            JointKind::Hinge { axis } => {
                Transform::from_rotation(axis_angle_rotation(axis, q[0] - hinge_ref))
            }
            JointKind::Ball => Transform::from_rotation(quaternion_rotation(&q[0..4])),
            JointKind::Free => Transform::new(
                quaternion_rotation(&q[3..7]),
                Vector3::new(q[0], q[1], q[2]),
            ),
        }
    }
}

/// Rotation matrix of a quaternion stored w, x, y, z (normalized on the way).
#[inline]
pub fn quaternion_rotation(q: &[f64]) -> Matrix3<f64> {
    unit_quaternion(q).to_rotation_matrix().into_inner()
}

/// Unit quaternion from w, x, y, z.
#[inline]
pub fn unit_quaternion(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// A joint of the model: the joint of body `body`.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// Index of its first coordinate in q.
    pub idx_q: usize,
    /// Index of its first coordinate in v.
    pub idx_v: usize,
    /// Limits (rad) for hinges with `limited` ranges, else `None`.
    pub range: Option<(f64, f64)>,
    /// Viscous damping (N·m·s/rad), per degree of freedom.
    pub damping: f64,
    /// Rotor inertia added to the diagonal of H (kg·m²), per degree of freedom.
    pub armature: f64,
    /// Hinge reference angle: the angle at which the body has its MJCF pose (MuJoCo's `ref`).
    pub reference: f64,
    /// Joint spring (hinge only, N·m/rad): τ = stiffness · (springref − q). 0 = none.
    pub stiffness: f64,
    /// The spring's rest angle (rad, MuJoCo's `springref`).
    pub springref: f64,
    /// Dry friction (N·m) per degree of freedom (MuJoCo's `frictionloss`). 0 = none.
    pub frictionloss: f64,
    /// Bounds on the total actuator force on each of its degrees of freedom
    /// (MuJoCo's `actuatorfrcrange`), `None` if unbounded.
    pub actuator_force_range: Option<(f64, f64)>,
}

impl JointKind {
    /// Sᵀ f for this joint, written to `out` (length nv of the joint).
    #[inline]
    pub fn project_force(&self, f: &crate::spatial::Force, out: &mut [f64]) {
        match self {
            JointKind::Hinge { axis } => out[0] = axis.dot(&f.angular),
            JointKind::Ball => out[..3].copy_from_slice(f.angular.as_slice()),
            JointKind::Free => {
                out[..3].copy_from_slice(f.angular.as_slice());
                out[3..6].copy_from_slice(f.linear.as_slice());
            }
        }
    }
}
