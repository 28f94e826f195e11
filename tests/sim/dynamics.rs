//! The simulator's integrator without contacts: one step (ABA split around
//! the push wrenches, damping, joint limits) against v + Δt·`dynamics::aba_with_external_forces`, free fall against the analytic
//! trajectory, and energy and momentum conservation with their first-order
//! error scaling.


use nalgebra::{Matrix3, Vector3};
use ptsc::dynamics::{aba_with_external_forces, centroidal_momentum, forward_kinematics, kinetic_energy};
use ptsc::model::{Data, Model};
use ptsc::sim::{BodyPoints, ContactPoints, FootPoints, SimSettings, Simulator, Terrain};
use ptsc::spatial::Force;
use rand::Rng;
use crate::support::humanoid;
use crate::support::sim::*;

fn no_contacts(timestep: f64) -> SimSettings {
    SimSettings {
        timestep,
        contact_points: ContactPoints { feet: FootPoints::None, sole_lattice: 2, body: BodyPoints::None },
        ..SimSettings::default()
    }
}

/// Random trees with zero gravity (a copy with gravity replaced).
fn without_gravity(mut model: Model) -> Model {
    model.gravity = Vector3::zeros();
    model
}

#[test]
fn one_step_equals_v_plus_dt_times_aba_with_the_push_wrenches() {
    let mut models: Vec<Model> = (0..5).map(|s| crate::support::random::random_tree(300 + s, 3 + 3 * s as usize, s % 2 == 1)).collect();
    models.push(humanoid());
    for model in &models {
        for seed in 0..4 {
            let (q, v, _) = crate::support::random::random_state(model, seed);
            let mut rng = crate::support::random::rng(seed + 11);
            let dt = 1e-3;
            let mut sim = Simulator::new(model.clone(), no_contacts(dt), Terrain::flat()).expect("simulator");
            sim.set_state(&q, &v).expect("valid state");
            // Pushes on random bodies at random points, as the external wrenches.
            let mut data = Data::new(model);
            forward_kinematics(model, &mut data, &q, &v);
            let mut f_ext = vec![Force::ZERO; model.nbodies()];
            for _ in 0..3 {
                let b = rng.random_range(1..model.nbodies());
                let (p, f, t) = (crate::support::random::random_vector(&mut rng, 0.3), crate::support::random::random_vector(&mut rng, 20.0), crate::support::random::random_vector(&mut rng, 5.0));
                sim.push_wrench(b, p, f, t, 1.0).expect("push");
                let r = data.world_from_body[b].rotation;
                let fb = r.transpose() * f;
                f_ext[b] += Force::new(p.cross(&fb) + r.transpose() * t, fb);
            }
            // Joint damping and limits are generalized forces the simulator adds itself.
            let mut tau: Vec<f64> = (0..model.nv).map(|k| -model.dof_damping[k] * v[k]).collect();
            for b in &model.bodies[1..] {
                if let (ptsc::model::JointKind::Hinge { .. }, Some((lo, hi))) = (b.joint.kind, b.joint.range) {
                    let x = q[b.joint.idx_q];
                    let s = &sim.settings().joint_limits;
                    if x < lo {
                        tau[b.joint.idx_v] += (s.stiffness * (lo - x) - s.damping * v[b.joint.idx_v]).max(0.0);
                    } else if x > hi {
                        tau[b.joint.idx_v] += (s.stiffness * (hi - x) - s.damping * v[b.joint.idx_v]).min(0.0);
                    }
                }
            }
            let qacc = aba_with_external_forces(model, &mut data, &q, &v, &tau, Some(&f_ext)).clone();
            let zero_ctrl = vec![0.0; model.nu()];
            sim.step(&zero_ctrl).expect("step");
            let want: Vec<f64> = v.iter().zip(qacc.iter()).map(|(v, a)| v + dt * a).collect();
            let err = crate::support::random::rel_err(sim.v(), &want);
            assert!(err < 1e-11, "{} seed {seed}: v⁺ differs from v + Δt·ABA by {err}", model.name);
            let mut q_want = q.clone();
            model.integrate_in_place(&mut q_want, &want, dt);
            let err_q = crate::support::random::rel_err(sim.q(), &q_want);
            assert!(err_q < 1e-12, "{} seed {seed}: q⁺ differs by {err_q}", model.name);
        }
    }
}

#[test]
fn free_fall_of_a_box_matches_the_discrete_and_analytic_parabolas() {
    let g = 9.81;
    let model = box_model(Vector3::new(0.0, 0.0, 10.0), Matrix3::identity(), Vector3::new(0.0, 0.0, -g));
    let dt = 1e-3;
    let mut sim = Simulator::new(model.clone(), no_contacts(dt), Terrain::flat()).expect("simulator");
    let (vx, vz) = (1.5, 3.0);
    let mut q = model.qpos0.clone();
    q[2] = 10.0;
    let mut v = vec![0.0; 6];
    v[3] = vx;
    v[5] = vz;
    sim.set_state(&q, &v).expect("state");
    let n = 1500;
    for k in 1..=n {
        sim.step(&[]).expect("step");
        let t = k as f64 * dt;
        // Semi-implicit Euler is exact up to the known O(Δt) term: z_k = z0 + v0 t − ½ g t² − ½ g Δt t.
        let z_discrete = 10.0 + vz * t - 0.5 * g * t * t - 0.5 * g * dt * t;
        assert!((sim.q()[2] - z_discrete).abs() < 1e-9, "step {k}: z {} vs {}", sim.q()[2], z_discrete);
        assert!((sim.q()[0] - vx * t).abs() < 1e-9);
        let z_exact = 10.0 + vz * t - 0.5 * g * t * t;
        assert!((sim.q()[2] - z_exact).abs() <= 0.5 * g * dt * t + 1e-9);
    }
    assert!((sim.time() - n as f64 * dt).abs() < 1e-12);
}

/// CoM of the humanoid in free fall with random joint motion: it follows the
/// parabola, with an error that halves with the step (first order).
#[test]
fn free_fall_com_of_a_moving_humanoid_is_first_order_accurate() {
    let model = humanoid();
    let (mut q, v, _) = crate::support::random::random_state(&model, 5);
    q[2] += 20.0; // far above the ground
    let duration = 0.5;
    let mut errors = Vec::new();
    for dt in [1e-3, 5e-4, 2.5e-4] {
        let mut sim = Simulator::new(model.clone(), no_contacts(dt), Terrain::flat()).expect("simulator");
        sim.set_state(&q, &v).expect("state");
        let mut data = Data::new(&model);
        centroidal_momentum(&model, &mut data, &q, &v);
        let (c0, cdot0) = (data.com, data.com_velocity);
        let zero = vec![0.0; model.nu()];
        let mut worst = 0.0f64;
        for k in 1..=(duration / dt).round() as usize {
            sim.step(&zero).expect("step");
            let t = k as f64 * dt;
            centroidal_momentum(&model, &mut data, sim.q(), sim.v());
            let want = c0 + cdot0 * t + model.gravity * (0.5 * t * t);
            worst = worst.max((data.com - want).norm());
        }
        errors.push(worst);
    }
    eprintln!("free-fall CoM max error for Δt = 1, 0.5, 0.25 ms: {errors:?} m");
    // First order: error(Δt)/error(Δt/2) ≈ 2, and small in absolute terms.
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((1.6..2.5).contains(&ratio), "CoM errors {errors:?}: ratio {ratio} is not first order");
    }
    assert!(errors[0] < 0.5 * 9.81 * 1e-3 * duration * 3.0, "CoM error {errors:?} too large at Δt = 1 ms");
}

/// Energy and momentum of random trees without gravity, contact or damping.
///
/// Bound: with v⁺ = v + Δt·a and q⁺ = q ⊕ Δt·v⁺, the first-order change of
/// E = ½vᵀHv vanishes (vᵀH a = −vᵀC v and ½vᵀḢv cancel since Ḣ − 2C is
/// skew), so each step changes E by O(Δt²): |ΔE_step| ≤ c·Δt²·E·Ω², with Ω the
/// largest rate in v. Over a time T the error is at most c·T·Δt·E·Ω² (first
/// order); the test checks the scaling err(Δt)/err(Δt/2) ≈ 2 and the bound with
/// c = 10. Momentum changes by the same order.
#[test]
fn energy_and_momentum_without_gravity_are_conserved_to_first_order() {
    for seed in 0..4u64 {
        let model = without_gravity(crate::support::random::random_tree(400 + seed, 6, seed % 2 == 0));
        let (q, v, _) = crate::support::random::random_state(&model, seed);
        let v: Vec<f64> = v.iter().map(|x| x * 0.5).collect();
        let omega = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let duration = 1.0;
        let mut energy_errors = Vec::new();
        let mut momentum_errors = Vec::new();
        let mut data = Data::new(&model);
        forward_kinematics(&model, &mut data, &q, &v);
        let e0 = kinetic_energy(&model, &data, &v);
        let h0 = spatial_momentum(&model, &mut data, &q, &v);
        for dt in [1e-3, 5e-4, 2.5e-4] {
            let mut sim = Simulator::new(model.clone(), no_contacts(dt), Terrain::flat()).expect("simulator");
            sim.set_state(&q, &v).expect("state");
            let (mut de, mut dh) = (0.0f64, 0.0f64);
            for _ in 0..(duration / dt).round() as usize {
                sim.step(&[]).expect("step");
                forward_kinematics(&model, &mut data, sim.q(), sim.v());
                de = de.max((kinetic_energy(&model, &data, sim.v()) - e0).abs());
                let h = spatial_momentum(&model, &mut data, sim.q(), sim.v());
                dh = dh.max((h - h0).to_vector().norm());
            }
            energy_errors.push(de / e0);
            momentum_errors.push(dh / h0.to_vector().norm());
            let bound = 10.0 * duration * dt * omega * omega;
            assert!(de / e0 <= bound, "seed {seed}, Δt {dt}: relative energy error {} above the bound {bound}", de / e0);
        }
        eprintln!("seed {seed}: Ω = {omega:.2} rad/s, relative energy errors {energy_errors:?}, momentum {momentum_errors:?}");
        for (what, errs) in [("energy", &energy_errors), ("momentum", &momentum_errors)] {
            for w in errs.windows(2) {
                let ratio = w[0] / w[1];
                assert!((1.5..2.6).contains(&ratio), "seed {seed}: {what} errors {errs:?} do not scale to first order");
            }
        }
    }
}

/// Spatial momentum about the world origin, world axes.
fn spatial_momentum(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> Force {
    forward_kinematics(model, data, q, v);
    let mut h = Force::ZERO;
    for i in 1..model.nbodies() {
        h += data.world_from_body[i].act_force(&model.bodies[i].inertia.mul_motion(&data.velocity[i]));
    }
    h
}
