//! `ptsc run ...` (headless simulations with a summary) and `ptsc bench sim`.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use ptsc::dynamics::{center_of_mass, forward_kinematics_pose, update_sites};
use ptsc::model::{Data, JointKind, Model};
use ptsc::sim::{ContactKind, SimSettings, Simulator, Terrain, TerrainKind};
use std::time::Instant;

/// The drop test's inputs (`ptsc run --behavior passive`).
pub struct RunArgs {
    pub terrain: TerrainKind,
    /// Seed of the uneven course's random parts.
    pub seed: u64,
    /// Simulated time (s).
    pub duration: f64,
    /// Forward position (m) of the robot when dropped; the default is the middle of
    /// the landing zone, where the uneven and slippery presets put their features.
    pub x: f64,
    /// Height of the soles above z = 0 when dropped (m).
    pub drop_height: f64,
    pub model: Model,
}

/// Runs a headless simulation and prints its summary; an error if it blew up.
pub fn run(args: &RunArgs) -> Result<(), Box<dyn std::error::Error>> {
    if !(args.duration.is_finite() && args.duration > 0.0 && args.duration <= 3600.0) {
        return Err(format!("--duration must be in (0, 3600] s, got {:?}", args.duration).into());
    }
    if !(args.x.is_finite() && args.x.abs() <= 1000.0) {
        return Err(format!("--x must be in [-1000, 1000] m, got {:?}", args.x).into());
    }
    if !(args.drop_height.is_finite() && (0.0..=100.0).contains(&args.drop_height)) {
        return Err(format!("--drop-height must be in [0, 100] m, got {:?}", args.drop_height).into());
    }
    let model = args.model.clone();
    let terrain = Terrain::preset(args.terrain, args.seed);
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), terrain.clone())?;
    let mut q = model.neutral();
    let root_free = model.has_floating_base();
    if root_free {
        q[0] += args.x;
        q[2] += args.drop_height;
    }
    sim.set_state(&q, &vec![0.0; model.nv])?;
    let ctrl = vec![0.0; model.nu()];
    let steps = (args.duration / sim.timestep()).round() as usize;
    let names: Vec<String> = sim.contact_points().iter().map(|p| p.name.clone()).collect();
    let kinds: Vec<ContactKind> = sim.contact_points().iter().map(|p| p.kind).collect();
    let mut summary = Summary::default();
    let wall = Instant::now();
    let mut failure = None;
    for _ in 0..steps {
        let out = match sim.step(&ctrl) {
            Ok(out) => out,
            Err(e) => {
                failure = Some(e);
                break;
            }
        };
        summary.record(out, &names, &kinds);
    }
    let wall = wall.elapsed().as_secs_f64();

    let mut data = Data::new(&model);
    forward_kinematics_pose(&model, &mut data, sim.q());
    update_sites(&model, &mut data);
    center_of_mass(&model, &mut data);
    let terrain_name = match args.terrain {
        TerrainKind::Uneven => format!("uneven (seed {})", args.seed),
        kind => kind.name().into(),
    };
    println!("ptsc run: behavior Passive, terrain {terrain_name}, model {}", model.name);
    println!(
        "  simulated       {:.3} s in {} steps of {} ms; {} contact points",
        sim.time(),
        summary.steps,
        sim.timestep() * 1e3,
        names.len()
    );
    println!(
        "  dropped         soles {:.3} m up at x = {:.3} m",
        args.drop_height, args.x
    );
    match summary.first_touch {
        Some(t) => println!("  first touch     t = {t:.3} s"),
        None => println!("  first touch     never"),
    }
    match &summary.first_fall {
        Some((t, name)) => println!("  fallen          yes, t = {t:.3} s (first body point down: {name})"),
        None => println!("  fallen          no"),
    }
    println!(
        "  max penetration {:.4} m ({})",
        summary.max_penetration, summary.deepest_point
    );
    println!(
        "  max ground force {:.0} N at t = {:.3} s",
        summary.max_force, summary.max_force_time
    );
    println!("  slipping        at most {} points at once", summary.max_slipping);
    let com = data.com;
    println!(
        "  final CoM       ({:.3}, {:.3}, {:.3}) m, {:.3} m above the terrain",
        com.x,
        com.y,
        com.z,
        com.z - terrain.height(com.x, com.y)
    );
    if let Ok(pelvis) = model.site_id("pelvis") {
        let p = data.world_from_site[pelvis].translation;
        println!(
            "  final pelvis    {:.3} m above the terrain",
            p.z - terrain.height(p.x, p.y)
        );
    }
    let last = sim.output();
    println!(
        "  final energy    kinetic {:.3e} J, potential {:.3} J; {} points in contact ({} sole)",
        last.kinetic_energy, last.potential_energy, last.contacts_active, last.sole_contacts_active
    );
    println!(
        "  wall time       {:.1} ms ({:.0}× real time, {:.2} µs per step)",
        wall * 1e3,
        sim.time() / wall.max(1e-9),
        wall * 1e6 / summary.steps.max(1) as f64
    );
    match failure {
        Some(e) => {
            println!("  status          BLEW UP: {e}");
            Err(Box::new(e))
        }
        None => {
            println!("  status          ok (finite state throughout)");
            Ok(())
        }
    }
}

#[derive(Default)]
struct Summary {
    steps: usize,
    first_touch: Option<f64>,
    first_fall: Option<(f64, String)>,
    max_penetration: f64,
    deepest_point: String,
    max_force: f64,
    max_force_time: f64,
    max_slipping: usize,
}

impl Summary {
    fn record(&mut self, out: &ptsc::sim::StepOutput, names: &[String], kinds: &[ContactKind]) {
        self.steps += 1;
        if self.first_touch.is_none() && out.contacts_active > 0 {
            self.first_touch = Some(out.time);
        }
        let mut slipping = 0;
        for ((c, name), kind) in out.contacts.iter().zip(names).zip(kinds) {
            if !c.in_contact {
                continue;
            }
            slipping += c.slipping as usize;
            if c.penetration > self.max_penetration {
                self.max_penetration = c.penetration;
                self.deepest_point.clone_from(name);
            }
            if *kind == ContactKind::Body && self.first_fall.is_none() {
                self.first_fall = Some((out.time, name.clone()));
            }
        }
        self.max_slipping = self.max_slipping.max(slipping);
        let f = out.ground_wrench.linear.norm();
        if f > self.max_force {
            self.max_force = f;
            self.max_force_time = out.time;
        }
    }
}

/// `ptsc bench sim`: one step of the humanoid standing on both feet, all 8 sole
/// corners in contact, held by a joint PD (about 0.05 µs of the time).
pub fn bench(model: &Model, report: impl Fn(&str, &mut dyn FnMut())) -> Result<(), Box<dyn std::error::Error>> {
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat())?;
    let mut hold = StandingHold::new(model);
    let mut ctrl = vec![0.0; model.nu()];
    for _ in 0..2000 {
        hold.ctrl(model, sim.q(), sim.v(), &mut ctrl);
        sim.step(&ctrl)?;
    }
    let corners = sim
        .contact_points()
        .iter()
        .filter(|p| p.kind == ContactKind::Sole)
        .count();
    if sim.output().sole_contacts_active != corners {
        return Err(format!(
            "bench sim: only {} of {corners} sole points in contact",
            sim.output().sole_contacts_active
        )
        .into());
    }
    let mut failed = false;
    report("sim_step", &mut || {
        hold.ctrl(model, sim.q(), sim.v(), &mut ctrl);
        failed |= sim.step(std::hint::black_box(&ctrl)).is_err();
    });
    if failed || sim.output().sole_contacts_active != corners {
        return Err("bench sim: the robot did not stay standing on all sole corners".into());
    }
    Ok(())
}

/// A stiff joint-space PD towards the neutral pose on every actuated degree of
/// freedom, cheap enough not to distort the step's timing (no allocation, one
/// quaternion product per ball joint).
pub struct StandingHold {
    /// Per actuator: body, dof within the joint, gear.
    slots: Vec<(usize, usize, f64)>,
    target: Vec<f64>,
    kp: f64,
    kd: f64,
    /// Per body: joint error (rotation vector for balls, angle for hinges in `[0]`).
    error: Vec<Vector3<f64>>,
}

impl StandingHold {
    pub fn new(model: &Model) -> StandingHold {
        let slots = model
            .actuators
            .iter()
            .map(|a| {
                let k = a.gear.iter().position(|g| *g != 0.0).unwrap_or(0);
                (a.body, k, a.gear[k])
            })
            .collect();
        StandingHold {
            slots,
            target: model.neutral(),
            kp: 5000.0,
            kd: 20.0,
            error: vec![Vector3::zeros(); model.nbodies()],
        }
    }

    pub fn ctrl(&mut self, model: &Model, q: &[f64], v: &[f64], ctrl: &mut [f64]) {
        for (i, b) in model.bodies.iter().enumerate().skip(1) {
            let iq = b.joint.idx_q;
            self.error[i] = match b.joint.kind {
                JointKind::Hinge { .. } => Vector3::new(self.target[iq] - q[iq], 0.0, 0.0),
                JointKind::Ball => {
                    let quat = |s: &[f64]| UnitQuaternion::from_quaternion(Quaternion::new(s[0], s[1], s[2], s[3]));
                    let e = quat(&q[iq..iq + 4]).inverse() * quat(&self.target[iq..iq + 4]);
                    e.imag() * (2.0 * e.w.signum())
                }
                JointKind::Free => Vector3::zeros(),
            };
        }
        for (u, &(body, k, gear)) in ctrl.iter_mut().zip(&self.slots) {
            let dof = model.bodies[body].joint.idx_v + k;
            *u = (self.kp * self.error[body][k] - self.kd * v[dof]) / if gear != 0.0 { gear } else { 1.0 };
        }
    }
}
