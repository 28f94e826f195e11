//! Diagnostic: can the robot leave the ground at all? Runs the jump's squat
//! with the controller, then replaces it by constant full torques that extend
//! every leg pitch joint (hip, knee, ankle; the other joints get zero), and
//! prints how long both feet are off the ground and the CoM's best upward
//! speed. `cargo run --release --example max_thrust -- MODEL [SCALE [NAME=VALUE ...]]`, SCALE
//! the fraction of each torque limit (default 1), the settings the squat's;
//! `NO_DAMPING=1` zeroes the joints' viscous damping in the simulator.
use ptsc::behavior::Behavior;
use ptsc::robot::PitchAxis;
use ptsc::sim::{Simulator, Terrain};
use ptsc::world::{World, WorldSettings};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: max_thrust MODEL [SCALE]")?;
    let scale: f64 = args.next().unwrap_or("1".into()).parse()?;
    let args: Vec<String> = args.collect();
    let robot = ptsc::robot::Robot::load(std::path::Path::new(&path))?;
    let mut behavior = robot.behavior_defaults()?;
    for kv in args {
        let (k, v) = kv.split_once('=').ok_or("NAME=VALUE")?;
        behavior.set(k, v.parse()?)?;
    }
    let mut w = World::for_robot(robot, WorldSettings { control_hz: 1000.0, behavior, ..WorldSettings::default() })?;
    w.advance(0.5)?;
    w.trigger(Behavior::Jump)?;
    while w.state_name() != "Thrust" {
        w.advance(w.control_period())?;
    }
    let mut m = w.model().clone();
    if std::env::var("NO_DAMPING").is_ok() {
        m.dof_damping.iter_mut().for_each(|b| *b = 0.0);
    }
    let d = w.description().clone();
    let mut sim = Simulator::new(m.clone(), w.settings().sim.clone(), Terrain::flat())?;
    sim.set_state(w.simulator().q(), w.simulator().v())?;
    let mut ctrl = vec![0.0; m.nu()];
    for l in &d.legs {
        for (j, dir) in [(&l.hip, 1.0), (&l.knee, -1.0), (&l.ankle, 1.0)] {
            if let (PitchAxis::Hinge { sign }, Some(a)) = (j.axis, m.actuators.iter().position(|a| a.body == j.body)) {
                let lim = d.torque_limits[a].1.abs().min(d.torque_limits[a].0.abs());
                ctrl[a] = scale * dir * sign * lim;
            }
        }
    }
    let feet = [d.feet[0].body, d.feet[1].body];
    let (mut air, mut best_vz, mut first) = (0usize, f64::NEG_INFINITY, f64::NAN);
    let mut data = ptsc::model::Data::new(&m);
    for i in 0..(0.4 / sim.timestep()) as usize {
        sim.step(&ctrl)?;
        let out = sim.output();
        let loaded = out.contacts.iter().zip(sim.contact_points()).any(|(c, p)| c.in_contact && feet.contains(&p.body));
        if !loaded {
            air += 1;
            if first.is_nan() {
                first = i as f64 * sim.timestep();
            }
        }
        ptsc::dynamics::forward_kinematics(&m, &mut data, sim.q(), sim.v());
        ptsc::dynamics::center_of_mass(&m, &mut data);
        let vz = ptsc::dynamics::centroidal_momentum(&m, &mut data, sim.q(), sim.v()).linear.z / m.total_mass;
        best_vz = best_vz.max(vz);
    }
    println!("{path}: scale {scale}: both feet off the ground {:.1} ms (first at {:.3} s), best CoM vz {best_vz:.3} m/s", air as f64 * sim.timestep() * 1e3, first);
    Ok(())
}
