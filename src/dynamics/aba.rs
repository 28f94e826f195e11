//! Articulated-body algorithm for forward dynamics (RBDA Table 7.1), with
//! block-structured articulated inertias and joint-specific reductions
//! (rank-1 for hinges, rank-3 for balls).
//!
//! It is also offered in two halves, [`aba_kinematics`] (pass 1) and
//! [`aba_accelerations`] (passes 2 and 3), for a caller such as the simulator
//! that needs the poses and twists to compute the external wrenches that ABA
//! then takes as input: the first pass is shared instead of run twice.

use crate::model::{BallSolve, Data, FreeSolve, HingeSolve, JointKind, Model};
use crate::spatial::{ArticulatedInertia, Force, Matrix3, Motion, Vector3};
use nalgebra::{DVector, SMatrix, SVector};

/// q̈ = H⁻¹(τ − C q̇ − G) (armature included, damping not), left in `data.qacc`.
pub fn aba<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], tau: &[f64]) -> &'a DVector<f64> {
    aba_with_external_forces(model, data, q, v, tau, None)
}

/// As [`aba`], with external wrenches `f_ext[i]` on body `i`, in body coordinates
/// about the body origin (entry 0, the world, is ignored).
pub fn aba_with_external_forces<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    f_ext: Option<&[Force]>,
) -> &'a DVector<f64> {
    aba_kinematics(model, data, q, v);
    aba_accelerations(model, data, tau, f_ext)
}

/// ABA's pass 1: `parent_from_body`, `world_from_body`, body twists `velocity`,
/// and the velocity-product accelerations and rigid-body bias forces that
/// [`aba_accelerations`] continues from.
pub fn aba_kinematics(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    debug_assert_eq!(q.len(), model.nq);
    debug_assert_eq!(v.len(), model.nv);
    for i in 1..model.nbodies() {
        let b = &model.bodies[i];
        let j = &b.joint;
        let x = b.parent_from_joint * j.kind.transform(&q[j.idx_q..j.idx_q + j.kind.nq()], j.reference);
        data.parent_from_body[i] = x;
        data.world_from_body[i] = data.world_from_body[b.parent] * x;
        let vj = j.kind.motion(&v[j.idx_v..j.idx_v + j.kind.nv()]);
        let vel = x.inv_act_motion(&data.velocity[b.parent]) + vj;
        data.velocity[i] = vel;
        data.velocity_product[i] = vel.cross_motion(&vj);
        data.articulated_inertia[i] = ArticulatedInertia::from_rigid(&b.inertia);
        data.articulated_bias[i] = vel.cross_force(&b.inertia.mul_motion(&vel));
    }
}

/// ABA's passes 2 and 3, after [`aba_kinematics`] at the same state: q̈ into
/// `data.qacc` for generalized forces `tau` and external wrenches `f_ext`
/// (body coordinates, about the body origin; entry 0 ignored).
pub fn aba_accelerations<'a>(model: &Model, data: &'a mut Data, tau: &[f64], f_ext: Option<&[Force]>) -> &'a DVector<f64> {
    debug_assert_eq!(tau.len(), model.nv);
    let n = model.nbodies();
    if let Some(f_ext) = f_ext {
        for (p, f) in data.articulated_bias.iter_mut().zip(f_ext).skip(1) {
            *p = *p - *f;
        }
    }
    // Pass 2: articulated inertias and bias forces, leaves to root (RBDA eq. 7.43-7.44).
    for i in (1..n).rev() {
        let b = &model.bodies[i];
        let iv = b.joint.idx_v;
        let ia = data.articulated_inertia[i];
        let pa = data.articulated_bias[i];
        let (reduced, pa_reduced) = match b.joint.kind {
            JointKind::Hinge { axis } => {
                let u_ang = ia.a * axis;
                let u_lin = ia.b.tr_mul(&axis);
                let d_inv = 1.0 / (axis.dot(&u_ang) + model.dof_armature[iv]);
                let u = tau[iv] - axis.dot(&pa.angular);
                data.aba_hinge[i] = HingeSolve { u_ang, u_lin, d_inv, u };
                if b.parent == 0 {
                    continue;
                }
                // Rank 1.
                let one = |x: f64| SMatrix::<f64, 1, 1>::new(x);
                reduce(&ia, &pa, &data.velocity_product[i], &u_ang, &u_lin, &one(d_inv), &one(u))
            }
            JointKind::Ball => {
                let mut d = ia.a;
                for k in 0..3 {
                    d[(k, k)] += model.dof_armature[iv + k];
                }
                let d_inv = d.try_inverse().unwrap_or_else(Matrix3::zeros);
                let u = Vector3::new(tau[iv], tau[iv + 1], tau[iv + 2]) - pa.angular;
                let (u_ang, u_lin) = (ia.a, ia.b.transpose());
                data.aba_ball[i] = BallSolve { u_ang, u_lin, d_inv, u };
                if b.parent == 0 {
                    continue;
                }
                // Rank 3.
                reduce(&ia, &pa, &data.velocity_product[i], &u_ang, &u_lin, &d_inv, &u)
            }
            JointKind::Free => {
                let mut armature = [0.0; 6];
                armature.copy_from_slice(&model.dof_armature[iv..iv + 6]);
                let u = Force::new(
                    Vector3::new(tau[iv], tau[iv + 1], tau[iv + 2]) - pa.angular,
                    Vector3::new(tau[iv + 3], tau[iv + 4], tau[iv + 5]) - pa.linear,
                );
                data.aba_free[i] = FreeSolve { inertia: ia, armature, u };
                // The builder only allows free joints on children of the world.
                continue;
            }
        };
        let x = data.parent_from_body[i];
        let p = b.parent;
        data.articulated_inertia[p] += reduced.in_parent(&x);
        data.articulated_bias[p] += x.act_force(&pa_reduced);
    }
    // Pass 3: accelerations, root to leaves.
    data.acceleration[0] = Motion::new(Vector3::zeros(), -model.gravity);
    for i in 1..n {
        let b = &model.bodies[i];
        let iv = b.joint.idx_v;
        let a_prime = data.parent_from_body[i].inv_act_motion(&data.acceleration[b.parent]) + data.velocity_product[i];
        let a = match b.joint.kind {
            JointKind::Hinge { axis } => {
                let h = &data.aba_hinge[i];
                let qdd = h.d_inv * (h.u - h.u_ang.dot(&a_prime.angular) - h.u_lin.dot(&a_prime.linear));
                data.qacc[iv] = qdd;
                a_prime + Motion::new(axis * qdd, Vector3::zeros())
            }
            JointKind::Ball => {
                let s = &data.aba_ball[i];
                let qdd = s.d_inv * (s.u - s.u_ang.tr_mul(&a_prime.angular) - s.u_lin.tr_mul(&a_prime.linear));
                data.qacc.fixed_rows_mut::<3>(iv).copy_from(&qdd);
                a_prime + Motion::new(qdd, Vector3::zeros())
            }
            JointKind::Free => {
                // q̈ = D⁻¹(u − Iᴬ a'), D = Iᴬ + armature.
                let f = &data.aba_free[i];
                let qdd = solve_free(f, &(f.u - f.inertia.mul_motion(&a_prime)));
                data.qacc.fixed_rows_mut::<3>(iv).copy_from(&qdd.angular);
                data.qacc.fixed_rows_mut::<3>(iv + 3).copy_from(&qdd.linear);
                a_prime + qdd
            }
        };
        data.acceleration[i] = a;
    }
    &data.qacc
}

/// The articulated inertia and bias force a body passes to its parent through a
/// joint of C dofs (RBDA eq. 7.43-7.44): Iᵃ = Iᴬ − U D⁻¹ Uᵀ and
/// pᵃ = pᴬ + Iᵃ c + U D⁻¹ u, with U = [u_ang; u_lin] (6 × C) in blocks.
#[inline]
fn reduce<const C: usize>(
    ia: &ArticulatedInertia,
    pa: &Force,
    c: &Motion,
    u_ang: &SMatrix<f64, 3, C>,
    u_lin: &SMatrix<f64, 3, C>,
    d_inv: &SMatrix<f64, C, C>,
    u: &SVector<f64, C>,
) -> (ArticulatedInertia, Force) {
    let (ua, ul) = (u_ang * d_inv, u_lin * d_inv);
    let r = ArticulatedInertia { a: ia.a - ua * u_ang.transpose(), b: ia.b - ua * u_lin.transpose(), c: ia.c - ul * u_lin.transpose() };
    let p = *pa + r.mul_motion(c) + Force::new(ua * u, ul * u);
    (r, p)
}

/// Solves (Iᴬ + diag(armature)) x = rhs for a free joint by 3×3 blocks
/// (Schur complement on the linear block); Iᴬ is symmetric positive definite.
#[inline]
fn solve_free(f: &FreeSolve, rhs: &Force) -> Motion {
    let mut a = f.inertia.a;
    let mut c = f.inertia.c;
    for k in 0..3 {
        a[(k, k)] += f.armature[k];
        c[(k, k)] += f.armature[k + 3];
    }
    let b = &f.inertia.b;
    let a_inv = a.try_inverse().unwrap_or_else(Matrix3::zeros);
    let a_inv_b = a_inv * b;
    let schur = c - b.tr_mul(&a_inv_b);
    let schur_inv = schur.try_inverse().unwrap_or_else(Matrix3::zeros);
    let linear = schur_inv * (rhs.linear - a_inv_b.tr_mul(&rhs.angular));
    let angular = a_inv * (rhs.angular - b * linear);
    Motion::new(angular, linear)
}
