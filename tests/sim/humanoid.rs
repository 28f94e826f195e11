//! The humanoid in the simulator: passive drops on every terrain, extra contact
//! points that catch a fall, standing on both feet, joint limits, saturation,
//! sole lattices.


use nalgebra::Vector3;
use ptsc::dynamics::{forward_kinematics_pose, update_sites};
use ptsc::model::{Data, Model};
use ptsc::sim::{BodyPoints, ContactKind, ContactPoints, SimSettings, Simulator, Terrain};
use crate::support::humanoid;
use crate::support::sim::*;

struct Drop {
    deepest: f64,
    lowest_clearance: f64,
    final_pelvis_height: f64,
    final_kinetic_energy: f64,
    fallen: bool,
}

/// Drops the unpowered humanoid with its soles `height` above z = 0 at (x, 0) and runs `seconds`.
fn drop_passive(model: &Model, settings: SimSettings, terrain: Terrain, x: f64, height: f64, seconds: f64) -> Drop {
    let mut sim = Simulator::new(model.clone(), settings, terrain.clone()).expect("simulator");
    let mut q = model.qpos0.clone();
    q[0] = x;
    q[2] += height;
    sim.set_state(&q, &vec![0.0; model.nv]).expect("state");
    let zero = vec![0.0; model.nu()];
    let mut data = Data::new(model);
    let head = model.site_id("head_top").expect("head_top site");
    let pelvis = model.site_id("pelvis").expect("pelvis site");
    let (mut deepest, mut lowest) = (0.0f64, f64::MAX);
    for _ in 0..(seconds / sim.timestep()).round() as usize {
        let out = sim.step(&zero).unwrap_or_else(|e| panic!("step failed: {e}"));
        deepest = deepest.max(out.max_penetration);
        assert!(sim.q().iter().chain(sim.v()).all(|x| x.is_finite()));
        forward_kinematics_pose(model, &mut data, sim.q());
        update_sites(model, &mut data);
        // The head and pelvis sites never go below the surface.
        for s in [head, pelvis] {
            let p = data.world_from_site[s].translation;
            lowest = lowest.min(p.z - terrain.height(p.x, p.y));
        }
    }
    let p = data.world_from_site[pelvis].translation;
    Drop {
        deepest,
        lowest_clearance: lowest,
        final_pelvis_height: p.z - terrain.height(p.x, p.y),
        final_kinetic_energy: sim.output().kinetic_energy,
        fallen: sim.has_fallen(),
    }
}

/// Penetration bound: the 43 kg torso landing on two points at ≈ 3 m/s
/// compresses k = 1e5 N/m springs by up to v·√(m/2k) ≈ 4.4 cm; 5 cm is far
/// less than any body's thickness, so nothing passes through.
const MAX_PENETRATION: f64 = 0.05;

#[test]
fn passive_drop_collapses_on_every_terrain_without_nan_or_tunnelling() {
    let model = humanoid();
    let cases = [
        ("flat", Terrain::flat(), 0.0),
        ("uneven seed 1", Terrain::uneven(1), 0.55),
        ("uneven seed 2", Terrain::uneven(2), 0.55),
        ("uneven seed 3", Terrain::uneven(3), 0.55),
        ("slippery", Terrain::slippery(), 0.55),
    ];
    for (name, terrain, x) in cases {
        let d = drop_passive(&model, SimSettings::default(), terrain, x, 0.2, 4.0);
        eprintln!(
            "{name}: deepest {:.4} m, lowest head/pelvis clearance {:.3} m, pelvis ends {:.3} m up, KE {:.2e} J",
            d.deepest, d.lowest_clearance, d.final_pelvis_height, d.final_kinetic_energy
        );
        assert!(d.deepest < MAX_PENETRATION, "{name}: penetration {}", d.deepest);
        assert!(
            d.lowest_clearance > 0.0,
            "{name}: head or pelvis below the surface ({})",
            d.lowest_clearance
        );
        assert!(d.fallen, "{name}: an unpowered robot must fall");
        assert!(
            d.final_pelvis_height < 0.5,
            "{name}: it collapsed (pelvis {} m up)",
            d.final_pelvis_height
        );
        assert!(
            d.final_kinetic_energy < 1.0,
            "{name}: it came to rest (KE {})",
            d.final_kinetic_energy
        );
    }
}

/// Without the body points the collapsing robot sinks through the floor; with them it is caught.
#[test]
fn extra_contact_points_catch_the_body() {
    let model = humanoid();
    let feet_only = SimSettings {
        contact_points: ContactPoints {
            body: BodyPoints::None,
            ..ContactPoints::default()
        },
        ..SimSettings::default()
    };
    let sinking = drop_passive(&model, feet_only, Terrain::flat(), 0.0, 0.05, 3.0);
    let caught = drop_passive(&model, SimSettings::default(), Terrain::flat(), 0.0, 0.05, 3.0);
    eprintln!(
        "pelvis ends at {:.3} m with sole points only, {:.3} m with body points",
        sinking.final_pelvis_height, caught.final_pelvis_height
    );
    assert!(
        sinking.lowest_clearance < -0.1,
        "feet only: the body should pass through the floor"
    );
    assert!(!sinking.fallen, "no body point exists to flag the fall");
    assert!(caught.lowest_clearance > 0.0 && caught.fallen);
}

/// With a stiff joint PD holding the neutral pose the robot stands on all 8 sole corners.
#[test]
fn humanoid_stands_on_eight_corners() {
    let model = humanoid();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).expect("simulator");
    let (mut scratch, mut ctrl) = (vec![0.0; model.nv], vec![0.0; model.nu()]);
    let weight = model.total_mass * 9.81;
    for k in 0..4000 {
        let (q, v) = (sim.q().to_vec(), sim.v().to_vec());
        hold_pose(&model, &model.qpos0, &q, &v, 5000.0, 20.0, &mut scratch, &mut ctrl);
        let out = sim.step(&ctrl).expect("step");
        if k > 1000 {
            assert_eq!(out.sole_contacts_active, 8, "step {k}");
            assert_eq!(out.contacts_active, 8);
            assert!(!out.fallen);
            let cop = out.center_of_pressure.expect("CoP");
            assert!(
                (-0.05..=0.216).contains(&cop.x) && cop.y.abs() <= 0.1425,
                "CoP {cop:?} outside the feet"
            );
            assert!((out.ground_wrench.linear.z - weight).abs() < 0.05 * weight);
            assert!(out.max_penetration < 3e-3);
        }
    }
    let out = sim.output();
    assert!(
        (out.ground_wrench.linear.z - weight).abs() < 0.01 * weight,
        "{} vs {weight}",
        out.ground_wrench.linear.z
    );
    assert!(!sim.has_fallen());
}

/// A 3 × 3 lattice per sole: 18 sole points, all in contact, carrying the weight.
#[test]
fn sole_lattice_adds_points_that_share_the_load() {
    let model = humanoid();
    let settings = SimSettings {
        contact_points: ContactPoints {
            sole_lattice: 3,
            ..ContactPoints::default()
        },
        ..SimSettings::default()
    };
    let mut sim = Simulator::new(model.clone(), settings, Terrain::flat()).expect("simulator");
    let soles = sim
        .contact_points()
        .iter()
        .filter(|p| p.kind == ContactKind::Sole)
        .count();
    assert_eq!(soles, 18);
    let (mut scratch, mut ctrl) = (vec![0.0; model.nv], vec![0.0; model.nu()]);
    for _ in 0..2000 {
        let (q, v) = (sim.q().to_vec(), sim.v().to_vec());
        hold_pose(&model, &model.qpos0, &q, &v, 5000.0, 20.0, &mut scratch, &mut ctrl);
        sim.step(&ctrl).expect("step");
    }
    let out = sim.output();
    assert_eq!(out.sole_contacts_active, 18);
    assert!((out.ground_wrench.linear.z - model.total_mass * 9.81).abs() < 0.02 * model.total_mass * 9.81);
}

/// Knees commanded to hyperextend with far more than the motor gives: the command
/// saturates at the ctrlrange (250 N·m) and the limit holds the knee at
/// q ≈ −250/k = −0.025 rad (no gravity, no contact: only the torques act).
#[test]
fn knee_limit_and_torque_saturation_hold_against_a_huge_command() {
    let mut model = humanoid();
    model.gravity = Vector3::zeros();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).expect("simulator");
    let mut q = model.qpos0.clone();
    q[2] += 5.0;
    sim.set_state(&q, &vec![0.0; model.nv]).expect("state");
    let knee_actuator = model
        .actuators
        .iter()
        .position(|a| a.name == "left_knee")
        .expect("left_knee motor");
    let knee = model.joint_body("left_knee").expect("joint");
    let iq = model.bodies[knee].joint.idx_q;
    let mut ctrl = vec![0.0; model.nu()];
    ctrl[knee_actuator] = -1e4;
    let k = sim.settings().joint_limits.stiffness;
    let mut lowest = 0.0f64;
    for _ in 0..4000 {
        let out = sim.step(&ctrl).expect("step");
        assert_eq!(out.actuator_force[knee_actuator], -250.0);
        assert_eq!(out.saturated_actuators, 1);
        lowest = lowest.min(sim.q()[iq]);
    }
    let settled = sim.q()[iq];
    assert!(
        (settled + 250.0 / k).abs() < 2e-3,
        "knee settles at {settled}, expected {}",
        -250.0 / k
    );
    assert!(lowest > -0.05, "overshoot to {lowest} rad");
    assert_eq!(sim.output().joints_at_limit, 1);
}

/// Δt·λ_max(H⁻¹D) for the damper matrix D = Σ Jᵢᵀ b Jᵢ of the sole corners of one
/// foot (all four touching), at the neutral pose: the explicit-damping bound is 2.
fn foot_damping_step_ratio(model: &Model, b: f64, dt: f64) -> f64 {
    let mut data = Data::new(model);
    let h = ptsc::dynamics::crba(model, &mut data, &model.qpos0).clone();
    let l = h.cholesky().expect("H is positive definite").l();
    let foot = model.body_id("left_foot").expect("left_foot");
    let mut d = nalgebra::DMatrix::<f64>::zeros(model.nv, model.nv);
    let mut jac = nalgebra::DMatrix::zeros(6, model.nv);
    for s in model
        .sites
        .iter()
        .filter(|s| s.body == foot && ptsc::sim::FOOT_CORNER_SUFFIXES.iter().any(|x| s.name.ends_with(x)))
    {
        ptsc::dynamics::frame_jacobian(model, &data, foot, &s.body_from_frame, &mut jac);
        let lin = jac.rows(3, 3);
        d += lin.transpose() * lin * b;
    }
    let x = l.solve_lower_triangular(&d).expect("solve");
    let a = l.solve_lower_triangular(&x.transpose()).expect("solve");
    dt * ((&a + a.transpose()) * 0.5).symmetric_eigenvalues().max()
}

/// The default contact damping is inside the explicit-damping bound for a foot
/// on its corners, and the value a naive choice would take (1000) is outside it.
#[test]
fn default_damping_is_within_the_explicit_stability_bound() {
    let model = humanoid();
    let s = SimSettings::default();
    let ratio = foot_damping_step_ratio(
        &model,
        s.contact.normal_damping.max(s.contact.tangential_damping),
        s.timestep,
    );
    let naive = foot_damping_step_ratio(&model, 1000.0, s.timestep);
    eprintln!("Δt·λ_max(H⁻¹D) of a foot on 4 corners: {ratio:.3} at b = 400, {naive:.3} at b = 1000 (bound 2)");
    assert!(ratio < 1.2, "{ratio}");
    assert!(naive > 2.0, "{naive}");
    // The automatic cap leaves the feet alone and scales only light bodies.
    let sim = Simulator::new(model.clone(), s, Terrain::flat()).expect("simulator");
    for p in sim.contact_points() {
        let name = &model.bodies[p.body].name;
        if p.kind == ContactKind::Sole || name.contains("thigh") || name.contains("shank") || name == "pelvis" {
            assert_eq!(p.damping_scale, 1.0, "{}", p.name);
        }
        assert!(p.damping_scale > 0.0 && p.damping_scale <= 1.0);
    }
}

/// A stiff-jointed robot landing from 0.3 m: the 0.5 ms default step gives the
/// same landing as 0.25 and 0.1 ms steps (pelvis within 2 mm, peak penetration within 5 %).
#[test]
fn landing_converges_in_the_step_size() {
    let model = humanoid();
    let mut runs = Vec::new();
    for dt in [0.0005, 0.00025, 0.0001] {
        let settings = SimSettings {
            timestep: dt,
            ..SimSettings::default()
        };
        let mut sim = Simulator::new(model.clone(), settings, Terrain::flat()).expect("simulator");
        let mut q = model.qpos0.clone();
        q[2] += 0.3;
        sim.set_state(&q, &vec![0.0; model.nv]).expect("state");
        let (mut scratch, mut ctrl) = (vec![0.0; model.nv], vec![0.0; model.nu()]);
        let mut deepest = 0.0f64;
        let mut samples = Vec::new();
        for k in 1..=(0.6 / dt).round() as usize {
            let (q, v) = (sim.q().to_vec(), sim.v().to_vec());
            hold_pose(&model, &model.qpos0, &q, &v, 5000.0, 20.0, &mut scratch, &mut ctrl);
            deepest = deepest.max(sim.step(&ctrl).expect("step").max_penetration);
            if k % (0.1 / dt).round() as usize == 0 {
                samples.push(Vector3::new(sim.q()[0], sim.q()[1], sim.q()[2]));
            }
        }
        runs.push((deepest, samples));
    }
    let (ref_deepest, ref_samples) = &runs[2];
    for (deepest, samples) in &runs[..2] {
        assert!(
            (deepest - ref_deepest).abs() < 0.05 * ref_deepest,
            "peak penetration {deepest} vs {ref_deepest}"
        );
        for (a, b) in samples.iter().zip(ref_samples) {
            assert!((a - b).norm() < 2e-3, "pelvis {a:?} vs {b:?}");
        }
    }
    eprintln!(
        "landing from 0.3 m: peak penetration {:.4} / {:.4} / {:.4} m at Δt = 0.5 / 0.25 / 0.1 ms",
        runs[0].0, runs[1].0, runs[2].0
    );
}
