//! Diagnostic: runs a behavior on a robot and prints, every 20 ms, the state and
//! every limited hinge within 5° of (or past) an end of its range, to see which
//! joints the plan drives onto their stops (the controller's joint-range rows,
//! `src/control/joint_limits.rs`). `cargo run --release --example
//! joint_limit_probe -- MODEL HZ kick|jump on|off [NAME=VALUE ...]`
use ptsc::behavior::Behavior;
use ptsc::control::JointLimitRows;
use ptsc::model::JointKind;
use ptsc::world::{World, WorldSettings};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: joint_limit_probe MODEL HZ BEHAVIOR on|off [NAME=VALUE ...]")?;
    let hz: f64 = args.next().unwrap_or("200".into()).parse()?;
    let behavior_name = args.next().unwrap_or("kick".into());
    let rows: JointLimitRows = args.next().unwrap_or("on".into()).parse()?;
    let sets: Vec<String> = args.collect();
    let robot = ptsc::robot::Robot::load(std::path::Path::new(&path))?;
    let mut behavior = robot.behavior_defaults()?;
    let mut settings = WorldSettings { control_hz: hz, ..WorldSettings::default() };
    settings.controller.joint_limits = rows;
    // ctrl.margin, ctrl.deceleration, ctrl.horizon, ctrl.slots: the controller's joint_limit_*.
    for kv in &sets {
        let (k, v) = kv.split_once('=').ok_or("NAME=VALUE")?;
        let c = &mut settings.controller;
        match k {
            "ctrl.margin" => c.joint_limit_margin = v.parse()?,
            "ctrl.deceleration" => c.joint_limit_deceleration = v.parse()?,
            "ctrl.horizon" => c.joint_limit_horizon = v.parse()?,
            "ctrl.slots" => c.joint_limit_slots = v.parse()?,
            _ => behavior.set(k, v.parse()?)?,
        }
    }
    settings.behavior = behavior;
    let mut w = World::for_robot(robot, settings)?;
    let m = w.model().clone();
    let limited: Vec<(String, usize, f64, f64)> = m.bodies[1..]
        .iter()
        .filter_map(|b| match (b.joint.kind, b.joint.range) {
            (JointKind::Hinge { .. }, Some((lo, hi))) => Some((b.joint.name.clone(), b.joint.idx_q, lo, hi)),
            _ => None,
        })
        .collect();
    w.advance(0.5)?;
    w.trigger(if behavior_name == "jump" { Behavior::Jump } else { Behavior::Kick })?;
    let near = 5f64.to_radians();
    for _ in 0..300 {
        w.advance(0.02)?;
        let q = w.simulator().q();
        let close: Vec<String> = limited
            .iter()
            .filter_map(|(n, i, lo, hi)| {
                let (dl, dh) = (q[*i] - lo, hi - q[*i]);
                // The distance inside the nearer end (negative: past it), "lo"/"hi".
                (dl.min(dh) < near).then(|| format!("{n}:{}{:+.1}°", if dl < dh { "lo" } else { "hi" }, dl.min(dh).to_degrees()))
            })
            .collect();
        let st = w.status();
        println!("{:.2} {:8} {:?} {}", w.time(), format!("{:?}", st.state), st.levels.iter().map(|l| l.iterations).collect::<Vec<_>>(), close.join(" "));
    }
    println!("fell {} touched_non_sole {}", w.fell(), w.touched_non_sole());
    Ok(())
}
