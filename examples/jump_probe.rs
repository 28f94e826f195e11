//! Diagnostic: runs the jump on a robot (its defaults, `NAME=VALUE` settings
//! on top) and prints, every control step from the squat's last 0.1 s to
//! 0.3 s (`UNTIL=S`) after the flight, the state, each leg's pitch angles (hip, knee,
//! ankle; the knee as flexion), the knee and hip actuators' force over their
//! limit, the soles' vertical forces, the CoM's velocity and k_G,y.
//! `cargo run --release --example jump_probe -- MODEL HZ [NAME=VALUE ...]`
use ptsc::behavior::Behavior;
use ptsc::dynamics::centroidal_momentum;
use ptsc::robot::PitchAxis;
use ptsc::world::{World, WorldSettings};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: jump_probe MODEL HZ [NAME=VALUE ...]")?;
    let hz: f64 = args.next().unwrap_or("200".into()).parse()?;
    let sets: Vec<String> = args.collect();
    let robot = ptsc::robot::Robot::load(std::path::Path::new(&path))?;
    let mut behavior = robot.behavior_defaults()?;
    for kv in &sets {
        let (k, v) = kv.split_once('=').unwrap();
        behavior.set(k, v.parse()?)?;
    }
    let settings = WorldSettings { control_hz: hz, behavior, ..WorldSettings::default() };
    let mut w = World::for_robot(robot, settings)?;
    let m = w.model().clone();
    let d = w.description().clone();
    let mut data = ptsc::model::Data::new(&m);
    // Pitch angle of a hinge (q·sign); a ball joint prints NaN.
    let pitch = |q: &[f64], j: &ptsc::robot::PitchJoint| match j.axis {
        PitchAxis::Hinge { sign } => sign * q[j.idx_q],
        PitchAxis::Ball { .. } => f64::NAN,
    };
    let act = |body: usize| m.actuators.iter().position(|a| a.body == body);
    let knee_act: Vec<Option<usize>> = d.legs.iter().map(|l| act(l.knee.body)).collect();
    let hip_act: Vec<Option<usize>> = d.legs.iter().map(|l| act(l.hip.body)).collect();
    let ankle_act: Vec<Option<usize>> = d.legs.iter().map(|l| act(l.ankle.body)).collect();
    let frac = |out: &[f64], a: Option<usize>| a.map_or(f64::NAN, |i| out[i] / d.torque_limits[i].1.abs().max(d.torque_limits[i].0.abs()));
    w.advance(0.5)?;
    w.trigger(Behavior::Jump)?;
    println!("t state  hipL kneeL ankL | tauHip/lim tauKnee/lim tauAnk/lim (L) | fzL fzR | vx vz | kGy | sat");
    let dt = w.control_period();
    let mut flight_end = f64::INFINITY;
    let mut printing = false;
    let until: f64 = std::env::var("UNTIL").ok().and_then(|s| s.parse().ok()).unwrap_or(0.3);
    for _ in 0..(4.0 / dt) as usize {
        w.advance(dt)?;
        let st = w.status();
        let q = w.simulator().q().to_vec();
        let v = w.simulator().v().to_vec();
        let h = *centroidal_momentum(&m, &mut data, &q, &v);
        let out = w.simulator().output();
        let fz = |k: usize| {
            w.simulator()
                .contact_points()
                .iter()
                .zip(&out.contacts)
                .filter(|(p, _)| p.body == d.feet[k].body)
                .map(|(_, c)| c.force.z)
                .sum::<f64>()
        };
        if st.state == "Squat" && st.state_time > 0.6 * 0.9 * 0.5 {
            printing = true;
        }
        if st.state == "Land" && flight_end.is_infinite() {
            flight_end = st.time;
        }
        if printing && st.time < flight_end + until {
            let l = &d.legs[0];
            println!(
                "{:.3} {:6} {:6.2} {:6.2} {:6.2} | {:5.2} {:5.2} {:5.2} | {:6.1} {:6.1} | {:5.2} {:5.2} | {:6.2} | {}",
                st.time,
                st.state,
                pitch(&q, &l.hip),
                pitch(&q, &l.knee),
                pitch(&q, &l.ankle),
                frac(&out.actuator_force, hip_act[0]),
                frac(&out.actuator_force, knee_act[0]),
                frac(&out.actuator_force, ankle_act[0]),
                fz(0),
                fz(1),
                st.com_velocity[0],
                st.com_velocity[2],
                h.angular.y,
                out.saturated_actuators
            );
        }
        if w.fell() {
            println!("fell at {:.3} in {}", st.time, st.state);
            break;
        }
    }
    Ok(())
}
