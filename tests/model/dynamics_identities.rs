//! Identities of the dynamics algorithms on seeded random trees (all joint kinds,
//! multi-joint bodies, welded bodies, armature) and on the humanoid.


use crate::support::random::{random_state, random_tree, rel_err};
use nalgebra::{DMatrix, DVector, Vector3};
use ptsc::dynamics::*;
use ptsc::model::{Data, Model, MujocoConversion};
use ptsc::spatial::{Force, Transform};

fn models() -> Vec<Model> {
    let mut v: Vec<Model> = (0..6).map(|s| random_tree(100 + s, 4 + 3 * s as usize, s % 2 == 0)).collect();
    v.push(ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").expect("humanoid26 loads"));
    v
}

const SEEDS: u64 = 5;

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    for model in models() {
        let mut data = Data::new(&model);
        for s in 0..SEEDS {
            let (q, _, _) = random_state(&model, s);
            let h = crba(&model, &mut data, &q).clone();
            assert!(rel_err((&h - h.transpose()).as_slice(), &vec![0.0; h.len()]) == 0.0, "{}: H not symmetric", model.name);
            assert!(h.clone().cholesky().is_some(), "{}: H not positive definite", model.name);
        }
    }
}

#[test]
fn mass_matrix_columns_equal_rnea_differences() {
    for model in models() {
        let mut data = Data::new(&model);
        let (q, _, _) = random_state(&model, 3);
        let h = crba(&model, &mut data, &q).clone();
        let zero = vec![0.0; model.nv];
        let g = rnea(&model, &mut data, &q, &zero, &zero).clone();
        for k in 0..model.nv {
            let mut e = zero.clone();
            e[k] = 1.0;
            let col = rnea(&model, &mut data, &q, &zero, &e) - &g;
            let err = rel_err(col.as_slice(), h.column(k).as_slice());
            assert!(err < 1e-12, "{}: column {k} differs by {err}", model.name);
        }
    }
}

#[test]
fn kinetic_energy_is_half_vt_h_v() {
    for model in models() {
        let mut data = Data::new(&model);
        for s in 0..SEEDS {
            let (q, v, _) = random_state(&model, s);
            let h = crba(&model, &mut data, &q).clone();
            forward_kinematics(&model, &mut data, &q, &v);
            let ke = kinetic_energy(&model, &data, &v);
            let vv = DVector::from_column_slice(&v);
            let quad = 0.5 * vv.dot(&(&h * &vv));
            assert!((ke - quad).abs() < 1e-12 * quad.max(1.0), "{}: {ke} vs {quad}", model.name);
        }
    }
}

#[test]
fn rnea_inverts_aba_with_external_forces() {
    for model in models() {
        let mut data = Data::new(&model);
        for s in 0..SEEDS {
            let (q, v, tau) = random_state(&model, s);
            let mut rng = crate::support::random::rng(s + 77);
            let fext: Vec<Force> = (0..model.nbodies())
                .map(|_| Force::new(crate::support::random::random_vector(&mut rng, 5.0), crate::support::random::random_vector(&mut rng, 20.0)))
                .collect();
            let qdd = aba_with_external_forces(&model, &mut data, &q, &v, &tau, Some(&fext)).clone();
            let back = rnea_with_external_forces(&model, &mut data, &q, &v, qdd.as_slice(), Some(&fext)).clone();
            let err = rel_err(back.as_slice(), &tau);
            assert!(err < 1e-11, "{}: rnea(aba(τ)) off by {err}", model.name);
            // And H q̈ + C q̇ + G = τ with the mass matrix from CRBA (no external forces).
            let qdd = aba(&model, &mut data, &q, &v, &tau).clone();
            let h = crba(&model, &mut data, &q).clone();
            let nle = nonlinear_effects(&model, &mut data, &q, &v).clone();
            let err = rel_err((&h * &qdd + nle).as_slice(), &tau);
            assert!(err < 1e-11, "{}: H q̈ + C q̇ + G ≠ τ by {err}", model.name);
        }
    }
}

#[test]
fn centroidal_momentum_matrix_gives_summed_body_momenta() {
    for model in models() {
        let mut data = Data::new(&model);
        for s in 0..SEEDS {
            let (q, v, _) = random_state(&model, s);
            let h_sum = centroidal_momentum(&model, &mut data, &q, &v).to_vector();
            ccrba(&model, &mut data, &q, &v);
            let ag_v = &data.centroidal_momentum_matrix * DVector::from_column_slice(&v);
            assert!(rel_err(ag_v.as_slice(), h_sum.as_slice()) < 1e-12, "{}", model.name);
            assert!(rel_err(data.centroidal_momentum.to_vector().as_slice(), h_sum.as_slice()) < 1e-12);
            // Linear momentum is m·ṗ_G.
            let l = data.com_velocity * model.total_mass;
            assert!(rel_err(l.as_slice(), &h_sum.as_slice()[3..6]) < 1e-12);
        }
    }
}

/// Position and orientation of a frame at configuration q.
fn frame_pose(model: &Model, data: &mut Data, q: &[f64], body: usize, frame: &Transform) -> Transform {
    forward_kinematics_pose(model, data, q);
    data.world_from_body[body] * *frame
}

/// sin θ · axis of Rb Raᵀ (world axes): the rotation vector to O(θ³), computed
/// from the skew part because acos of the trace loses half the digits at small θ.
fn rotation_difference(a: &Transform, b: &Transform) -> Vector3<f64> {
    let r = b.rotation * a.rotation.transpose();
    Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]) * 0.5
}

#[test]
fn jacobians_match_finite_differences() {
    let eps = 1e-6;
    for model in models() {
        let mut data = Data::new(&model);
        let mut jac = DMatrix::zeros(6, model.nv);
        let (q, v, _) = random_state(&model, 11);
        let (mut qp, mut qm) = (q.clone(), q.clone());
        model.integrate(&q, &v, eps, &mut qp);
        model.integrate(&q, &v, -eps, &mut qm);
        for site in &model.sites {
            forward_kinematics(&model, &mut data, &q, &v);
            frame_jacobian(&model, &data, site.body, &site.body_from_frame, &mut jac);
            let jv = &jac * DVector::from_column_slice(&v);
            let vel = point_velocity(&data, site.body, &site.body_from_frame).to_vector();
            assert!(rel_err(jv.as_slice(), vel.as_slice()) < 1e-12, "{}: J v ≠ point velocity", model.name);
            let tp = frame_pose(&model, &mut data, &qp, site.body, &site.body_from_frame);
            let tm = frame_pose(&model, &mut data, &qm, site.body, &site.body_from_frame);
            let lin = (tp.translation - tm.translation) / (2.0 * eps);
            let ang = rotation_difference(&tm, &tp) / (2.0 * eps);
            let fd = [ang.x, ang.y, ang.z, lin.x, lin.y, lin.z];
            let err = rel_err(jv.as_slice(), &fd);
            assert!(err < 1e-7, "{} site {}: J v vs finite difference {err}", model.name, site.name);
        }
    }
}

#[test]
fn jacobian_bias_matches_finite_difference_of_jv() {
    // Along q(t) = q ⊕ v t with constant v (q̈ = 0): d/dt (J v) = J̇ v.
    let eps = 1e-6;
    for model in models() {
        let mut data = Data::new(&model);
        let (q, v, _) = random_state(&model, 12);
        let (mut qp, mut qm) = (q.clone(), q.clone());
        model.integrate(&q, &v, eps, &mut qp);
        model.integrate(&q, &v, -eps, &mut qm);
        for site in &model.sites {
            let f = &site.body_from_frame;
            forward_kinematics(&model, &mut data, &qp, &v);
            let vp = point_velocity(&data, site.body, f).to_vector();
            forward_kinematics(&model, &mut data, &qm, &v);
            let vm = point_velocity(&data, site.body, f).to_vector();
            forward_kinematics(&model, &mut data, &q, &v);
            let bias = frame_acceleration_bias(&data, site.body, f).to_vector();
            let fd = (vp - vm) / (2.0 * eps);
            let err = rel_err(bias.as_slice(), fd.as_slice());
            assert!(err < 1e-6, "{} site {}: J̇q̇ vs finite difference {err}", model.name, site.name);
        }
    }
}

#[test]
fn centroidal_bias_matches_finite_difference() {
    let eps = 1e-6;
    for model in models() {
        let mut data = Data::new(&model);
        let (q, v, _) = random_state(&model, 13);
        let (mut qp, mut qm) = (q.clone(), q.clone());
        model.integrate(&q, &v, eps, &mut qp);
        model.integrate(&q, &v, -eps, &mut qm);
        let hp = centroidal_momentum(&model, &mut data, &qp, &v).to_vector();
        let hm = centroidal_momentum(&model, &mut data, &qm, &v).to_vector();
        ccrba(&model, &mut data, &q, &v);
        let fd = (hp - hm) / (2.0 * eps);
        let err = rel_err(data.centroidal_momentum_bias.to_vector().as_slice(), fd.as_slice());
        assert!(err < 1e-6, "{}: Ȧ_G q̇ vs finite difference {err}", model.name);
    }
}

/// One RK4 step on the manifold: q ⊕ Σ bᵢ vᵢ dt with stage velocities.
fn rk4_step(model: &Model, data: &mut Data, q: &mut Vec<f64>, v: &mut Vec<f64>, tau: &[f64], dt: f64) {
    let nv = model.nv;
    let eval = |data: &mut Data, q0: &[f64], v0: &[f64], dq: &[f64], dv: &[f64], h: f64| {
        let mut qs = q0.to_vec();
        model.integrate(q0, &dq.iter().map(|x| x * h).collect::<Vec<_>>(), 1.0, &mut qs);
        let vs: Vec<f64> = v0.iter().zip(dv).map(|(a, b)| a + b * h).collect();
        let acc = aba(model, data, &qs, &vs, tau).as_slice().to_vec();
        (vs, acc)
    };
    let zero = vec![0.0; nv];
    let (k1v, k1a) = eval(data, q, v, &zero, &zero, 0.0);
    let (k2v, k2a) = eval(data, q, v, &k1v, &k1a, dt / 2.0);
    let (k3v, k3a) = eval(data, q, v, &k2v, &k2a, dt / 2.0);
    let (k4v, k4a) = eval(data, q, v, &k3v, &k3a, dt);
    let dq: Vec<f64> = (0..nv).map(|i| (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]) / 6.0).collect();
    let mut qn = q.clone();
    model.integrate(q, &dq, dt, &mut qn);
    *q = qn;
    for i in 0..nv {
        v[i] += dt * (k1a[i] + 2.0 * k2a[i] + 2.0 * k3a[i] + k4a[i]) / 6.0;
    }
}

/// Energy and centroidal angular-momentum errors after 0.5 s of torque-free motion in zero gravity.
fn drift(model: &Model, dt: f64) -> (f64, f64) {
    let mut data = Data::new(model);
    let (mut q, v, _) = random_state(model, 21);
    let mut v: Vec<f64> = v.iter().map(|x| 0.5 * x).collect();
    let tau = vec![0.0; model.nv];
    let energy = |data: &mut Data, q: &[f64], v: &[f64]| {
        forward_kinematics(model, data, q, v);
        kinetic_energy(model, data, v)
    };
    let e0 = energy(&mut data, &q, &v);
    let k0 = centroidal_momentum(model, &mut data, &q, &v).angular;
    let steps = (0.5 / dt).round() as usize;
    for _ in 0..steps {
        rk4_step(model, &mut data, &mut q, &mut v, &tau, dt);
    }
    let e1 = energy(&mut data, &q, &v);
    let k1 = centroidal_momentum(model, &mut data, &q, &v).angular;
    ((e1 - e0).abs() / e0, (k1 - k0).norm() / k0.norm().max(1e-9))
}

#[test]
fn zero_gravity_motion_conserves_energy_and_angular_momentum() {
    // The RK4 of `rk4_step` combines its stages in the tangent space at the
    // start of the step (no dexp correction), which is exact in Rⁿ but second
    // order on SO(3): the drift is C·dt², so halving dt must divide it by about 4.
    for mut model in models().into_iter().take(3) {
        model.gravity = Vector3::zeros();
        let (e1, k1) = drift(&model, 2e-3);
        let (e2, k2) = drift(&model, 1e-3);
        assert!(e1 < 1e-5 && k1 < 1e-5, "{}: drift {e1} {k1}", model.name);
        assert!(e2 < e1 / 3.0 || e2 < 1e-12, "{}: energy drift not 2nd order: {e1} -> {e2}", model.name);
        assert!(k2 < k1 / 3.0 || k2 < 1e-12, "{}: momentum drift not 2nd order: {k1} -> {k2}", model.name);
    }
}

#[test]
fn pendulum_matches_analytic_dynamics() {
    use ptsc::model::{BodySpec, JointKind, JointSpec, ModelBuilder};
    use ptsc::spatial::{Inertia, Matrix3};
    let (m, l, ic) = (2.0, 0.7, 0.03);
    let mut b = ModelBuilder::new("pendulum");
    b.add_body(0, BodySpec {
        name: "bob".into(),
        parent_from_body: Transform::IDENTITY,
        joints: vec![JointSpec::new("hinge", JointKind::Hinge { axis: Vector3::y() })],
        inertia: Inertia::from_com(m, Vector3::new(0.0, 0.0, -l), Matrix3::identity() * ic),
    })
    .unwrap();
    let model = b.build().unwrap();
    let mut data = Data::new(&model);
    for theta in [0.0, 0.3, -1.2, 2.5] {
        let h = crba(&model, &mut data, &[theta])[(0, 0)];
        assert!((h - (m * l * l + ic)).abs() < 1e-13);
        // Rotation about +y by θ moves the bob (at -z) towards -x: torque of gravity = -m g l sin θ,
        // so G = +m g l sin θ.
        let g = gravity_forces(&model, &mut data, &[theta])[0];
        assert!((g - m * 9.81 * l * theta.sin()).abs() < 1e-12, "θ={theta}: G={g}");
        let qdd = aba(&model, &mut data, &[theta], &[0.4], &[0.0])[0];
        assert!((qdd + m * 9.81 * l * theta.sin() / (m * l * l + ic)).abs() < 1e-12);
    }
}

#[test]
fn free_body_falls_and_obeys_euler_equations() {
    let model = random_tree(5, 0, false);
    let mut data = Data::new(&model);
    let (q, v, _) = random_state(&model, 1);
    let qdd = aba(&model, &mut data, &q, &v, &vec![0.0; 6]).clone();
    // CoM acceleration is g; rotation obeys I ω̇ + ω × I ω = 0 about the CoM.
    let inertia = model.bodies[1].inertia;
    let c = inertia.com();
    let (w, vl) = (Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]));
    let (wd, al) = (Vector3::new(qdd[0], qdd[1], qdd[2]), Vector3::new(qdd[3], qdd[4], qdd[5]));
    let ic = inertia.inertia_com();
    let euler = ic * wd + w.cross(&(ic * w));
    assert!(euler.norm() < 1e-10, "Euler: {euler}");
    // Acceleration of the CoM in body coordinates: v̇ + ω × v + ω̇ × c + ω × (ω × c) (the first two: body origin).
    let acc_com_body = al + w.cross(&vl) + wd.cross(&c) + w.cross(&w.cross(&c));
    forward_kinematics_pose(&model, &mut data, &q);
    let acc_world = data.world_from_body[1].rotation * acc_com_body;
    assert!((acc_world - model.gravity).norm() < 1e-10, "CoM acceleration {acc_world}");
}

#[test]
fn integrate_and_difference_are_inverse() {
    for model in models() {
        for s in 0..SEEDS {
            let (q0, v, _) = random_state(&model, s);
            let mut q1 = q0.clone();
            model.integrate(&q0, &v, 0.3, &mut q1);
            let mut d = vec![0.0; model.nv];
            model.difference(&q0, &q1, &mut d);
            let expect: Vec<f64> = v.iter().map(|x| x * 0.3).collect();
            assert!(rel_err(&d, &expect) < 1e-12, "{}", model.name);
            model.check_configuration(&q1).unwrap();
        }
    }
}

#[test]
fn mujoco_velocity_conversion_round_trips_and_preserves_power() {
    for model in models() {
        let (q, v, tau) = random_state(&model, 4);
        let mut mj = vec![0.0; model.nv];
        let mut back = vec![0.0; model.nv];
        MujocoConversion::to_mujoco(&model, &q, &v, &mut mj);
        MujocoConversion::from_mujoco(&model, &q, &mj, &mut back);
        assert!(rel_err(&back, &v) < 1e-14);
        let mut tau_mj = vec![0.0; model.nv];
        MujocoConversion::to_mujoco(&model, &q, &tau, &mut tau_mj);
        let p: f64 = v.iter().zip(&tau).map(|(a, b)| a * b).sum();
        let pm: f64 = mj.iter().zip(&tau_mj).map(|(a, b)| a * b).sum();
        assert!((p - pm).abs() < 1e-12 * p.abs().max(1.0));
    }
}
