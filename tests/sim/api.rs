//! The simulator's interface: pushes, determinism, state handling, and errors
//! for bad input instead of panics.


use nalgebra::{Matrix3, Vector3};
use ptsc::error::{InputError, SimError};
use ptsc::model::{BodySpec, JointKind, JointSpec, ModelBuilder};
use ptsc::sim::{
    BodyPoints, ContactPoints, FootPoints, SimSettings, SimStatus, Simulator, SitePoint, Terrain, MAX_PUSHES,
};
use ptsc::spatial::{Inertia, Transform};
use crate::support::humanoid;
use crate::support::sim::*;

fn floating_box() -> Simulator {
    let model = box_model(Vector3::new(0.0, 0.0, 5.0), Matrix3::identity(), Vector3::zeros());
    Simulator::new(model, box_settings(), Terrain::flat()).expect("simulator")
}

/// A push of F for T seconds at the centre of mass changes the momentum by F·T
/// exactly (whole steps); a couple about a principal axis changes ω by τT/I.
#[test]
fn pushes_deliver_their_impulse_and_expire() {
    let mut sim = floating_box();
    let (force, duration) = (Vector3::new(10.0, -4.0, 2.0), 0.1);
    sim.push("box", force, duration).expect("push");
    assert_eq!(sim.pushes().len(), 1);
    assert_eq!(sim.pushes()[0].steps_left, 200);
    for _ in 0..200 {
        sim.step(&[]).expect("step");
    }
    assert!(sim.pushes().is_empty(), "the push ended after its duration");
    let v = Vector3::new(sim.v()[3], sim.v()[4], sim.v()[5]);
    let want = force * duration / BOX_MASS;
    assert!((v - want).norm() < 1e-12, "Δv {v:?} vs F·T/m {want:?}");
    assert!(
        Vector3::new(sim.v()[0], sim.v()[1], sim.v()[2]).norm() < 1e-12,
        "no spin from a push at the CoM"
    );
    // Then it coasts.
    sim.step(&[]).expect("step");
    assert!((Vector3::new(sim.v()[3], sim.v()[4], sim.v()[5]) - want).norm() < 1e-12);

    let mut sim = floating_box();
    let torque = Vector3::new(0.0, 0.0, 0.5);
    sim.push_wrench(1, Vector3::zeros(), Vector3::zeros(), torque, 0.05)
        .expect("push");
    for _ in 0..100 {
        sim.step(&[]).expect("step");
    }
    let [a, b, _] = BOX_HALF;
    let izz = BOX_MASS / 3.0 * (a * a + b * b);
    assert!(
        (sim.v()[2] - 0.5 * 0.05 / izz).abs() < 1e-12,
        "ω_z {} vs τT/I {}",
        sim.v()[2],
        0.5 * 0.05 / izz
    );
}

/// An off-centre push also spins the body: angular momentum about the CoM is r × F·T.
#[test]
fn off_centre_push_applies_its_moment() {
    let mut sim = floating_box();
    let r = Vector3::new(0.2, 0.0, 0.0);
    let f = Vector3::new(0.0, 3.0, 0.0);
    sim.push_wrench(1, r, f, Vector3::zeros(), 0.001).expect("push");
    sim.step(&[]).expect("step");
    sim.step(&[]).expect("step");
    let [a, b, _] = BOX_HALF;
    let izz = BOX_MASS / 3.0 * (a * a + b * b);
    let wz = r.cross(&f).z * 0.001 / izz;
    assert!((sim.v()[2] - wz).abs() < 1e-9, "{} vs {wz}", sim.v()[2]);
}

fn run_humanoid(steps: usize) -> (Vec<Vec<f64>>, Vec<f64>) {
    let model = humanoid();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::uneven(4)).expect("simulator");
    let mut q = model.qpos0.clone();
    q[0] = 0.5;
    q[2] += 0.1;
    sim.set_state(&q, &vec![0.0; model.nv]).expect("state");
    let (mut scratch, mut ctrl) = (vec![0.0; model.nv], vec![0.0; model.nu()]);
    let mut trajectory = Vec::new();
    let mut forces = Vec::new();
    for k in 0..steps {
        if k == 300 {
            sim.push("pelvis", Vector3::new(150.0, 60.0, 0.0), 0.2).expect("push");
        }
        let (q, v) = (sim.q().to_vec(), sim.v().to_vec());
        hold_pose(&model, &model.qpos0, &q, &v, 3000.0, 30.0, &mut scratch, &mut ctrl);
        let out = sim.step(&ctrl).expect("step");
        forces.extend(out.contacts.iter().map(|c| c.force.x + c.force.y + c.force.z));
        let mut state = sim.q().to_vec();
        state.extend_from_slice(sim.v());
        trajectory.push(state);
    }
    (trajectory, forces)
}

#[test]
fn same_inputs_give_bit_identical_trajectories() {
    let (a, fa) = run_humanoid(1500);
    let (b, fb) = run_humanoid(1500);
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        let same = x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits());
        assert!(same, "trajectories differ at step {k}");
    }
    assert!(fa.iter().zip(&fb).all(|(p, q)| p.to_bits() == q.to_bits()));
    // A clone continues exactly as the original.
    let model = humanoid();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::slippery()).expect("simulator");
    let zero = vec![0.0; model.nu()];
    for _ in 0..500 {
        sim.step(&zero).expect("step");
    }
    let mut twin = sim.clone();
    for _ in 0..500 {
        sim.step(&zero).expect("step");
        twin.step(&zero).expect("step");
    }
    assert!(sim.q().iter().zip(twin.q()).all(|(p, q)| p.to_bits() == q.to_bits()));
}

#[test]
fn bad_commands_are_errors_and_leave_the_state_alone() {
    let model = humanoid();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).expect("simulator");
    let zero = vec![0.0; model.nu()];
    for _ in 0..10 {
        sim.step(&zero).expect("step");
    }
    let (q, v, t) = (sim.q().to_vec(), sim.v().to_vec(), sim.time());
    let mut nan = zero.clone();
    nan[3] = f64::NAN;
    let err = sim.step(&nan).unwrap_err();
    assert!(err.to_string().contains("entry 3"), "{err}");
    let mut inf = zero.clone();
    inf[0] = f64::INFINITY;
    assert!(sim.step(&inf).is_err());
    let err = sim.step(&[0.0; 3]).unwrap_err();
    assert!(
        matches!(
            err,
            SimError::Input(InputError::Dimension {
                expected: 20,
                got: 3,
                ..
            })
        ),
        "{err:?}"
    );
    assert_eq!(sim.q(), &q[..]);
    assert_eq!(sim.v(), &v[..]);
    assert_eq!(sim.time(), t);
    // Errors join the crate error.
    let joined: ptsc::Error = err.into();
    assert!(joined.to_string().contains("expected length 20"));
}

#[test]
fn bad_states_pushes_and_settings_are_rejected() {
    let model = humanoid();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).expect("simulator");
    let v = vec![0.0; model.nv];
    let mut q = model.qpos0.clone();
    q[3] = 2.0; // quaternion of norm √4
    assert!(sim.set_state(&q, &v).unwrap_err().to_string().contains("quaternion"));
    let mut q = model.qpos0.clone();
    q[10] = f64::NAN;
    assert!(sim.set_state(&q, &v).is_err());
    assert!(sim.set_state(&model.qpos0[..5], &v).is_err());
    let mut bad_v = v.clone();
    bad_v[7] = f64::NAN;
    assert!(sim.set_state(&model.qpos0, &bad_v).is_err());
    assert!(sim.set_time(f64::NAN).is_err());

    let err = sim.push("nose", Vector3::x(), 0.1).unwrap_err();
    assert!(
        matches!(err, SimError::Input(InputError::UnknownName { .. })),
        "{err:?}"
    );
    assert!(sim.push("pelvis", Vector3::new(f64::NAN, 0.0, 0.0), 0.1).is_err());
    assert!(sim.push("pelvis", Vector3::x(), -1.0).is_err());
    assert!(
        sim.push_wrench(0, Vector3::zeros(), Vector3::x(), Vector3::zeros(), 0.1)
            .is_err(),
        "the world cannot be pushed"
    );
    assert!(sim
        .push_wrench(99, Vector3::zeros(), Vector3::x(), Vector3::zeros(), 0.1)
        .is_err());
    for _ in 0..MAX_PUSHES {
        sim.push("pelvis", Vector3::x(), 1.0).expect("push");
    }
    assert!(matches!(
        sim.push("pelvis", Vector3::x(), 1.0),
        Err(SimError::TooManyPushes { .. })
    ));
    sim.clear_pushes();
    assert!(sim.pushes().is_empty());

    let bad = |s: SimSettings| {
        Simulator::new(model.clone(), s, Terrain::flat())
            .unwrap_err()
            .to_string()
    };
    assert!(bad(SimSettings {
        timestep: -1.0,
        ..SimSettings::default()
    })
    .contains("timestep"));
    assert!(bad(SimSettings {
        timestep: f64::NAN,
        ..SimSettings::default()
    })
    .contains("timestep"));
    let mut s = SimSettings::default();
    s.contact.normal_stiffness = -5.0;
    assert!(bad(s).contains("normal_stiffness"));
    let s = SimSettings {
        contact_points: ContactPoints {
            feet: FootPoints::Sites(vec!["left_toe_typo".into()]),
            ..ContactPoints::default()
        },
        ..SimSettings::default()
    };
    assert!(bad(s).contains("left_toe_typo"));
    let s = SimSettings {
        contact_points: ContactPoints {
            body: BodyPoints::Sites(vec![SitePoint {
                site: "left_hand".into(),
                radius: -1.0,
            }]),
            ..ContactPoints::default()
        },
        ..SimSettings::default()
    };
    assert!(bad(s).contains("radius"));
    let s = SimSettings {
        contact_points: ContactPoints {
            sole_lattice: 1,
            ..ContactPoints::default()
        },
        ..SimSettings::default()
    };
    assert!(bad(s).contains("sole_lattice"));
    let mut terrain = Terrain::flat();
    terrain.friction = f64::NAN;
    assert!(Simulator::new(model.clone(), SimSettings::default(), terrain).is_err());
}

/// A step that would run away is refused: the error says why, the status is
/// flagged, the last good state is kept, and a reset recovers.
#[test]
fn a_blow_up_is_reported_and_the_last_good_state_kept() {
    let mut sim = floating_box();
    sim.step(&[]).expect("step");
    let (q, v) = (sim.q().to_vec(), sim.v().to_vec());
    sim.push("box", Vector3::new(1e9, 0.0, 0.0), 1.0).expect("push");
    let err = sim.step(&[]).unwrap_err();
    assert!(
        matches!(
            err,
            SimError::BlewUp {
                reason: "velocity above max_speed",
                ..
            }
        ),
        "{err:?}"
    );
    assert_eq!(sim.output().status, SimStatus::BlewUp);
    assert_eq!(sim.q(), &q[..]);
    assert_eq!(sim.v(), &v[..]);
    assert!(sim.step(&[]).is_err(), "still refused while the push acts");
    sim.reset();
    assert_eq!(sim.time(), 0.0);
    assert!(sim.pushes().is_empty());
    sim.step(&[]).expect("a reset recovers");
    assert_eq!(sim.output().status, SimStatus::Ok);
}

/// Torques saturate at ctrlrange × gear, MuJoCo's motor semantics, and the
/// joint-limit penalty never pulls a joint towards its limit.
#[test]
fn saturation_and_one_sided_limits_on_a_pendulum() {
    let mut builder = ModelBuilder::new("pendulum");
    builder.set_gravity(Vector3::zeros());
    let mut joint = JointSpec::new("hinge", JointKind::Hinge { axis: Vector3::y() });
    joint.range = Some((-0.5, 0.5));
    let inertia = Inertia::from_com(2.0, Vector3::new(0.0, 0.0, -0.3), Matrix3::identity() * 0.01);
    builder
        .add_body(
            0,
            BodySpec {
                name: "arm".into(),
                parent_from_body: Transform::IDENTITY,
                joints: vec![joint],
                inertia,
            },
        )
        .expect("body");
    builder
        .add_motor("motor", "hinge", [2.0, 0.0, 0.0], Some((-10.0, 10.0)), None)
        .expect("motor");
    let model = builder.build().expect("model");
    let iyy = 0.01 + 2.0 * 0.09;
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).expect("simulator");
    let out = sim.step(&[1e6]).expect("step");
    assert_eq!(out.actuator_force[0], 10.0);
    assert_eq!(out.saturated_actuators, 1);
    // Generalized force gear·force = 20 N·m: one step of α = 20/I.
    assert!((sim.v()[0] - 20.0 / iyy * sim.timestep()).abs() < 1e-12);
    // Held against the upper limit it settles at hi + τ/k.
    for _ in 0..20000 {
        sim.step(&[10.0]).expect("step");
    }
    let k = sim.settings().joint_limits.stiffness;
    assert!(
        (sim.q()[0] - (0.5 + 20.0 / k)).abs() < 1e-9,
        "{} vs {}",
        sim.q()[0],
        0.5 + 20.0 / k
    );
    assert_eq!(sim.output().joints_at_limit, 1);
    // Beyond the limit but moving back fast: spring + damping would pull outwards; the
    // penalty is clamped to zero, so the joint coasts (no gravity, no motor).
    sim.set_state(&[0.51], &[-20.0]).expect("state");
    sim.step(&[0.0]).expect("step");
    assert_eq!(sim.v()[0], -20.0, "the limit must not pull the joint back towards it");
}

#[test]
fn set_state_teleports_and_reset_restores_neutral() {
    let model = humanoid();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).expect("simulator");
    let zero = vec![0.0; model.nu()];
    for _ in 0..1000 {
        sim.step(&zero).expect("step");
    }
    assert!(sim.has_fallen() || sim.output().contacts_active > 0);
    let mut q = model.qpos0.clone();
    q[2] += 1.0;
    q[3] = 0.9999999; // slightly off unit: accepted and re-normalized
    sim.set_state(&q, &vec![0.0; model.nv]).expect("state");
    let n: f64 = sim.q()[3..7].iter().map(|x| x * x).sum::<f64>();
    assert!((n - 1.0).abs() < 1e-15);
    assert!(!sim.has_fallen());
    sim.step(&zero).expect("step");
    assert_eq!(sim.output().contacts_active, 0, "1 m up, nothing touches");
    sim.reset();
    assert_eq!(sim.q(), &model.qpos0[..]);
    assert_eq!(sim.time(), 0.0);
    sim.set_time(2.5).expect("time");
    sim.step(&zero).expect("step");
    assert!((sim.time() - 2.5 - sim.timestep()).abs() < 1e-15);
    assert_eq!(sim.output().time, 2.5, "outputs describe the start of the step");
}
