//! Composite rigid-body algorithm for the joint-space mass matrix (RBDA Table 6.2).
//!
//! The arithmetic is that of the textbook loop (one force column per dof,
//! carried up the chain with the parent transforms, projected on every
//! ancestor's motion subspace), in the same order to the bit; what is fast
//! about this one is what it leaves out: the world poses (see `crba`), the
//! products by the zeros of unit motion subspaces and of skew matrices
//! (`unit_angular`, `unit_linear`, `skew_mul`), and H is stored straight into
//! its column-major storage. The results are those of the textbook loop to
//! the bit, signs of zeros included (checked on random configurations of
//! humanoid26 and of the five published robots in models/third_party/).

use crate::control::solver::with_avx2;
use crate::model::{quaternion_rotation, Data, JointKind, Model};
use crate::spatial::{skew, Force, Inertia, Transform};
use nalgebra::{DMatrix, Matrix3, Vector3};

/// H(q), full and symmetric, armature on the diagonal, left in `data.mass_matrix`.
/// Also leaves the subtree inertias in `data.composite_inertia` and the
/// joint poses in `data.parent_from_body`. The world poses
/// (`data.world_from_body`) are not updated: H needs only the parent-relative
/// ones (as Pinocchio's CRBA in its local convention), and every other
/// algorithm computes its own poses (`forward_kinematics_pose` for the world
/// poses after a `crba`).
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    fill(model, data, q);
    &data.mass_matrix
}

with_avx2! {
    /// [`crba_in_place`] with everything it calls inlined: on x86-64 with AVX2 it
    /// runs 4 wide, with the same results (no FMA, nothing reassociated; see
    /// [`crate::control::solver::with_avx2`]).
    fn fill(model: &Model, data: &mut Data, q: &[f64]) => crba_in_place
}

/// The body of [`crba`].
#[inline(always)]
fn crba_in_place(model: &Model, data: &mut Data, q: &[f64]) {
    debug_assert_eq!(q.len(), model.nq);
    // The poses relative to the parents: forward_kinematics_pose's without its world composition.
    for i in 1..model.nbodies() {
        let b = &model.bodies[i];
        let j = &b.joint;
        let p = &b.parent_from_joint;
        data.parent_from_body[i] = match j.kind {
            // A rotation only, so the offset's translation stays: R_p·0 + t_p
            // is t_p (`+ 0.0`: the sign of a zero the dropped products leave),
            // and the Rodrigues square K² by `skew_mul`.
            JointKind::Hinge { axis } => {
                let (s, c) = crate::math::sin_cos(q[j.idx_q] - j.reference);
                let r = Matrix3::identity() + skew(&axis) * s + skew_mul(&axis, &axis) * (1.0 - c);
                Transform { rotation: p.rotation * r, translation: p.translation.map(|x| x + 0.0) }
            }
            JointKind::Ball => {
                let r = quaternion_rotation(&q[j.idx_q..j.idx_q + 4]);
                Transform { rotation: p.rotation * r, translation: p.translation.map(|x| x + 0.0) }
            }
            JointKind::Free => *p * j.kind.transform(&q[j.idx_q..j.idx_q + 7], j.reference),
        };
    }
    composite_inertias_and_columns(model, data);
    let nv = model.nv;
    let h = data.mass_matrix.as_mut_slice();
    for (c, arm) in model.dof_armature.iter().enumerate() {
        h[c * nv + c] += arm;
    }
}

/// H[row, col] = H[col, row] = x in the column-major nv × nv storage.
#[inline(always)]
fn put(h: &mut [f64], nv: usize, row: usize, col: usize, x: f64) {
    h[col * nv + row] = x;
    h[row * nv + col] = x;
}

/// Fills H (both triangles) and the composite inertias (poses must be current).
#[inline(always)]
fn composite_inertias_and_columns(model: &Model, data: &mut Data) {
    let n = model.nbodies();
    let nv = model.nv;
    for i in 0..n {
        data.composite_inertia[i] = model.bodies[i].inertia;
    }
    // Disjoint borrows of Data's fields: the subtree inertia is read in place,
    // not copied out (a copy of the 13-number struct to the stack, read back at
    // other offsets than it was written, stalls store forwarding).
    let (composite, parent_from_body) = (&mut data.composite_inertia, &data.parent_from_body);
    let h = data.mass_matrix.as_mut_slice();
    debug_assert_eq!(h.len(), nv * nv);
    for i in (1..n).rev() {
        let body = &model.bodies[i];
        let joint = &body.joint;
        let ic = &composite[i];
        for k in 0..joint.kind.nv() {
            let col = joint.idx_v + k;
            // Force that the subtree needs for a unit acceleration of this dof,
            // carried up the chain: H[row, col] = S_rowᵀ f (RBDA eq. 6.20).
            let mut f: Force = match joint.kind {
                // A hinge about a coordinate axis has a unit subspace too.
                JointKind::Hinge { axis } => match unit_axis(&axis) {
                    Some(a) => unit_angular(ic, a),
                    None => ic.mul_motion(&joint.kind.motion_subspace_column(k)),
                },
                JointKind::Ball => unit_angular(ic, k),
                JointKind::Free if k < 3 => unit_angular(ic, k),
                JointKind::Free => unit_linear(ic, k - 3),
            };
            let mut b = i;
            loop {
                let jb = &model.bodies[b].joint;
                let r = jb.idx_v;
                // S_bᵀ f, as JointKind::project_force computes it.
                match jb.kind {
                    JointKind::Hinge { axis } => put(h, nv, r, col, axis.dot(&f.angular)),
                    JointKind::Ball => {
                        for kk in 0..3 {
                            put(h, nv, r + kk, col, f.angular[kk]);
                        }
                    }
                    JointKind::Free => {
                        for kk in 0..3 {
                            put(h, nv, r + kk, col, f.angular[kk]);
                        }
                        for kk in 0..3 {
                            put(h, nv, r + 3 + kk, col, f.linear[kk]);
                        }
                    }
                }
                let p = model.bodies[b].parent;
                if p == 0 {
                    break;
                }
                f = parent_from_body[b].act_force(&f);
                b = p;
            }
        }
        let p = body.parent;
        let c = transformed(ic, &parent_from_body[i]);
        composite[p] += c;
    }
}

/// `ic.mul_motion(e_k)` for the unit angular motion e_k (a ball's or a free
/// joint's angular dof) without the products by S's zeros. Every value is
/// the one `mul_motion` gives, to the bit and to the sign of a zero: `x + 0.0`
/// and `0.0 - x` are what adding and subtracting the zero products leave
/// (checked over random configurations of every bundled model).
#[inline(always)]
fn unit_angular(ic: &Inertia, k: usize) -> Force {
    let i = &ic.inertia_origin;
    let h = &ic.first_moment;
    // angular = I e_k + h × 0; linear = 0·m − h × e_k.
    let angular = Vector3::new(i[(0, k)] + 0.0, i[(1, k)] + 0.0, i[(2, k)] + 0.0);
    let linear = match k {
        0 => Vector3::new(0.0, 0.0 - h.z, h.y + 0.0),
        1 => Vector3::new(h.z + 0.0, 0.0, 0.0 - h.x),
        _ => Vector3::new(0.0 - h.y, h.x + 0.0, 0.0),
    };
    Force { angular, linear }
}

/// Which coordinate axis `axis` is, bit for bit (a −0.0 component is not
/// +0.0 here: it would flip the sign of a zero product).
#[inline(always)]
fn unit_axis(axis: &Vector3<f64>) -> Option<usize> {
    let bits = [axis.x.to_bits(), axis.y.to_bits(), axis.z.to_bits()];
    let (one, zero) = (1.0f64.to_bits(), 0.0f64.to_bits());
    (0..3).find(|&k| (0..3).all(|c| bits[c] == if c == k { one } else { zero }))
}

/// `ic.mul_motion(e_k)` for the unit linear motion e_k (a free joint's
/// linear dof), as `unit_angular`.
#[inline(always)]
fn unit_linear(ic: &Inertia, k: usize) -> Force {
    let h = &ic.first_moment;
    let m = ic.mass;
    // angular = I·0 + h × e_k; linear = e_k m − h × 0.
    let angular = match k {
        0 => Vector3::new(0.0, h.z + 0.0, 0.0 - h.y),
        1 => Vector3::new(0.0 - h.z, 0.0, h.x + 0.0),
        _ => Vector3::new(h.y + 0.0, 0.0 - h.x, 0.0),
    };
    let mut linear = Vector3::zeros();
    linear[k] = m + 0.0;
    Force { angular, linear }
}

/// skew(a) · skew(b) without the products by the skew matrices' zeros, the
/// remaining products summed in nalgebra's order.
#[inline(always)]
fn skew_mul(a: &Vector3<f64>, b: &Vector3<f64>) -> Matrix3<f64> {
    let (a0, a1, a2) = (a.x, a.y, a.z);
    let (b0, b1, b2) = (b.x, b.y, b.z);
    Matrix3::new(
        (-a2) * b2 + a1 * (-b1),
        a1 * b0,
        (-a2) * (-b0),
        (-a0) * (-b1),
        a2 * (-b2) + (-a0) * b0,
        a2 * b1,
        a0 * b2,
        (-a1) * (-b2),
        (-a1) * b1 + a0 * (-b0),
    )
}

/// `ic.transformed(x)` (the inertia in the parent's frame) with the skew
/// products by `skew_mul`: the same values to the bit.
#[inline(always)]
fn transformed(ic: &Inertia, x: &Transform) -> Inertia {
    let r = x.rotation;
    let t = x.translation;
    let h = r * ic.first_moment;
    Inertia {
        mass: ic.mass,
        first_moment: h + t * ic.mass,
        inertia_origin: r * ic.inertia_origin * r.transpose() - skew_mul(&h, &t) - skew_mul(&t, &h) - skew_mul(&t, &t) * ic.mass,
    }
}

pub(crate) fn composite_inertias(model: &Model, data: &mut Data) {
    let n = model.nbodies();
    for i in 0..n {
        data.composite_inertia[i] = model.bodies[i].inertia;
    }
    for i in (1..n).rev() {
        let p = model.bodies[i].parent;
        let c = transformed(&data.composite_inertia[i], &data.parent_from_body[i]);
        data.composite_inertia[p] += c;
    }
}
