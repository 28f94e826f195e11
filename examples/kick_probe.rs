//! Diagnostic: runs the kick on a robot (its defaults) and prints, every
//! 20 ms, the state, the given joints' angles and the CoM / CoP against the
//! stance sole. `cargo run --example kick_probe -- MODEL HZ joint1,joint2,...`
use ptsc::behavior::Behavior;
use ptsc::dynamics::{center_of_mass, forward_kinematics};
use ptsc::world::{World, WorldSettings};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: kick_probe MODEL HZ JOINTS")?;
    let hz: f64 = args.next().unwrap_or("200".into()).parse()?;
    let joints: Vec<String> = args.next().unwrap_or_default().split(',').filter(|s| !s.is_empty()).map(String::from).collect();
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
    let idx: Vec<usize> = joints.iter().map(|j| m.bodies[m.joint_body(j).unwrap()].joint.idx_q).collect();
    let mut data = ptsc::model::Data::new(&m);
    if let Some(ptsc::control::TaskKind::Pose { target_q, .. }) = w.pose_task().map(|t| &t.kind) {
        let js: Vec<String> = idx.iter().map(|&i| format!("{:6.2}", target_q[i])).collect();
        println!("nominal {} stand_height {:.3}", js.join(" "), w.stand_height());
    }
    w.advance(0.5)?;
    w.trigger(Behavior::Kick)?;
    println!("t state trunk_pitch com_x cop_x heel_x toe_x {}", joints.join(" "));
    let feet = [w.description().feet[0].body, w.description().feet[1].body];
    for _ in 0..300 {
        w.advance(0.02)?;
        let q = w.simulator().q().to_vec();
        forward_kinematics(&m, &mut data, &q, w.simulator().v());
        center_of_mass(&m, &mut data);
        let st = w.status();
        // stance: left foot (index 0) for a right kick
        let soles = w.sole_positions();
        let n = soles.len() / 2;
        let left = &soles[..n];
        let hx = left.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        let tx = left.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max);
        let r = data.world_from_body[1].rotation;
        let pitch = (-r[(2, 0)]).asin().to_degrees();
        let js: Vec<String> = idx.iter().map(|&i| format!("{:6.2}", q[i])).collect();
        let _ = feet;
        println!(
            "{:.2} {:7} {:6.1} {:6.3} {:6.3} {:6.3} {:6.3} {}",
            st.time, st.state, pitch, data.com.x, st.cop.map_or(f64::NAN, |c| c[0]), hx, tx, js.join(" ")
        );
        if w.fell() || (w.behavior_finished() && st.state_time > 2.0) {
            println!("fell {} state {}", w.fell(), st.state);
            break;
        }
    }
    Ok(())
}
