use ptsc::model::{ActuatorKind, EqualityKind, JointKind, Model};
use std::path::Path;

pub fn run(path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let model = ptsc::mjcf::load_file(path)?;
    print!("{}", describe(&model));
    // The robot description (docs/robots.md), or why there is none.
    match ptsc::robot::Robot::load(path) {
        Ok(robot) => print!("{}", describe_robot(&robot)),
        Err(e) => println!("\nrobot description: none ({e})"),
    }
    Ok(())
}

/// What the behaviors and the simulator take from the model (and its side file).
fn describe_robot(robot: &ptsc::robot::Robot) -> String {
    use std::fmt::Write;
    let (m, d) = (&robot.model, &robot.description);
    let name = |b: usize| m.bodies[b].name.as_str();
    let mut s = String::new();
    let _ = writeln!(s, "\nrobot description (docs/robots.md):");
    let _ = writeln!(s, "  trunk {}", name(d.trunk));
    for (k, side) in ["left", "right"].iter().enumerate() {
        let f = &d.feet[k];
        let pts: Vec<String> = f.sole.iter().map(|p| format!("[{:.4} {:.4} {:.4}]", p.position.x, p.position.y, p.position.z)).collect();
        let _ = writeln!(s, "  {side} foot {} with {} sole points {}", name(f.body), f.sole.len(), pts.join(" "));
        let l = &d.legs[k];
        let _ = writeln!(s, "  {side} leg from {}: hip {}, knee {}, ankle {}", name(l.hip_body), joint_name(m, l.hip.body), joint_name(m, l.knee.body), joint_name(m, l.ankle.body));
    }
    match &d.arms {
        Some(a) => {
            let _ = writeln!(s, "  arms from {} / {}, upper arms {} / {}, {} arm dofs, {} elbows", name(a.roots[0]), name(a.roots[1]), name(a.upper_arm[0]), name(a.upper_arm[1]), a.dofs.len(), a.elbows.len());
        }
        None => {
            let _ = writeln!(s, "  no arms");
        }
    }
    let _ = writeln!(s, "  stance: {}", d.keyframe.as_ref().map_or("the crouch computed from the legs".to_string(), |(n, _)| format!("keyframe '{n}'")));
    let limits: Vec<String> = d.torque_limits.iter().map(|(lo, hi)| format!("[{lo}, {hi}]")).collect();
    let _ = writeln!(s, "  torque limits (actuator units): {}", limits.join(" "));
    let (me, sc) = (ptsc::behavior::BodyMeasures::of(m, d), ptsc::behavior::BodyScale::of(m, d));
    let _ = writeln!(
        s,
        "  measures: leg {:?} m, foot {:?} m, mass {:?} kg, arm inertia {:?} (of m L²); behaviors scaled by length {:.4}, foot {:.4}, mass {:.4} (times × {:.4})",
        me.leg_length, me.foot_length, me.mass, me.arm_inertia, sc.length, sc.foot, sc.mass, sc.length.sqrt()
    );
    s
}

fn range_text(range: Option<(f64, f64)>, unit: &str) -> String {
    range.map(|(lo, hi)| format!("[{lo:.4}, {hi:.4}]{unit}")).unwrap_or_else(|| "unlimited".into())
}

fn joint_name(model: &Model, body: usize) -> &str {
    let j = &model.bodies[body].joint;
    if j.name.is_empty() {
        &model.bodies[body].name
    } else {
        &j.name
    }
}

fn describe(model: &Model) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "model '{}': nq = {}, nv = {}, nu = {}, bodies = {} (plus world)", model.name, model.nq, model.nv, model.nu(), model.nbodies() - 1);
    let _ = writeln!(s, "total mass {:.3} kg, gravity {:?} m/s², timestep {} s", model.total_mass, model.gravity.as_slice(), model.timestep);
    let _ = writeln!(s, "\ntree (body  joint[kind, dofs]  range  passive  mass):");
    for i in 1..model.nbodies() {
        let mut depth = 0;
        let mut p = model.bodies[i].parent;
        while p != 0 {
            depth += 1;
            p = model.bodies[p].parent;
        }
        let b = &model.bodies[i];
        let j = &b.joint;
        let kind = match j.kind {
            JointKind::Free => "free".to_string(),
            JointKind::Ball => "ball".to_string(),
            JointKind::Hinge { axis } => format!("hinge {:.3} {:.3} {:.3}", axis.x, axis.y, axis.z),
        };
        let range = j.range.map(|(lo, hi)| format!(" range [{:.1}°, {:.1}°]", lo.to_degrees(), hi.to_degrees())).unwrap_or_default();
        let mut passive = String::new();
        if j.damping != 0.0 {
            let _ = write!(passive, " damping {}", j.damping);
        }
        if j.armature != 0.0 {
            let _ = write!(passive, " armature {}", j.armature);
        }
        if j.stiffness != 0.0 {
            let _ = write!(passive, " stiffness {} (springref {:.1}°)", j.stiffness, j.springref.to_degrees());
        }
        if j.frictionloss != 0.0 {
            let _ = write!(passive, " frictionloss {}", j.frictionloss);
        }
        if let Some(r) = j.actuator_force_range {
            let _ = write!(passive, " actuator force {}", range_text(Some(r), " N·m"));
        }
        let _ = writeln!(
            s,
            "{:indent$}{}  {}[{}, v{}..{}]{}{}  {:.3} kg",
            "",
            b.name,
            j.name,
            kind,
            j.idx_v,
            j.idx_v + j.kind.nv(),
            range,
            passive,
            b.inertia.mass,
            indent = 2 * depth + 2
        );
    }
    let _ = writeln!(s, "\nactuators (name  type  joint  gear  ctrl range  force limit):");
    for a in &model.actuators {
        let gear = a.gear[0].abs().max(a.gear[1].abs()).max(a.gear[2].abs());
        let (kind, limit) = match a.kind {
            ActuatorKind::Motor => (
                "motor".to_string(),
                a.force_range
                    .or(a.ctrl_range.map(|(lo, hi)| (lo * gear, hi * gear)))
                    .map(|(lo, hi)| format!("[{lo}, {hi}] N·m"))
                    .unwrap_or_else(|| "unlimited".into()),
            ),
            ActuatorKind::Position { kp, kv } => (
                format!("position kp {kp} kv {kv:.4}"),
                a.force_range.map(|(lo, hi)| format!("[{lo}, {hi}] N·m")).unwrap_or_else(|| "unlimited".into()),
            ),
        };
        let _ = writeln!(
            s,
            "  {}  {}  {}  {:?}  {}  {}",
            a.name,
            kind,
            joint_name(model, a.body),
            a.gear,
            range_text(a.ctrl_range, ""),
            limit
        );
    }
    if !model.equalities.is_empty() {
        let _ = writeln!(s, "\nequality constraints:");
        for e in &model.equalities {
            let active = if e.active { "" } else { " (inactive)" };
            match &e.kind {
                EqualityKind::Joint { joint1, joint2, polycoef } => {
                    let second = joint2.map(|b| joint_name(model, b).to_string()).unwrap_or_else(|| "-".into());
                    let _ = writeln!(
                        s,
                        "  '{}' joint coupling {} = poly({}), polycoef {:?}, solref {:?}{active}  simulated",
                        e.name,
                        joint_name(model, *joint1),
                        second,
                        polycoef,
                        e.solref
                    );
                }
                EqualityKind::NotSimulated { element, description } => {
                    let _ = writeln!(s, "  '{}' {element} {description}{active}  NOT simulated", e.name);
                }
            }
        }
    }
    if !model.tendons.is_empty() {
        let _ = writeln!(s, "\nfixed tendons (name  joints  length range):");
        for t in &model.tendons {
            let joints: Vec<String> = t.joints.iter().map(|(b, c)| format!("{c}·{}", joint_name(model, *b))).collect();
            let _ = writeln!(s, "  {}  {}  {}", t.name, joints.join(" + "), range_text(t.range, ""));
        }
    }
    let sites: Vec<String> = (0..model.sites.len()).map(|k| ptsc::dynamics::report::site_key(model, k)).collect();
    let _ = writeln!(s, "\nsites: {}", if sites.is_empty() { "(none)".to_string() } else { sites.join(", ") });
    if !model.warnings.is_empty() {
        let _ = writeln!(s, "\nwarnings (read but not simulated):");
        for w in &model.warnings {
            let _ = writeln!(s, "  - {w}");
        }
    }
    let timestep = ptsc::sim::SimSettings::default().timestep;
    let adjustments = ptsc::sim::adjustments(model, timestep);
    if !adjustments.is_empty() {
        let _ = writeln!(s, "\nsimulator adjustments at its default Δt = {timestep} s (for stability; docs/mjcf-subset.md):");
        for a in &adjustments {
            let _ = writeln!(s, "  - {a}");
        }
    }
    s
}
