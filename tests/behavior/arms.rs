//! No upper-body motion is authored (issue 5): the pose task — the arms' one
//! nominal pose, its gains and its weights — is the same in every state of
//! every behavior; `arms_locked` adds a first-level arm task and leaves the
//! pose task as it is.

use ptsc::behavior::{humanoid_controller, Behavior, BehaviorSettings};
use ptsc::control::presets::{humanoid_stack, HumanoidStack};
use ptsc::control::{ControllerSettings, TaskKind};
use ptsc::scenario::{run, ScenarioSettings};
use ptsc::world::{World, WorldSettings};
use std::collections::BTreeSet;

#[test]
fn the_pose_task_is_constant_in_every_state() {
    let mut w = World::humanoid(WorldSettings { control_hz: 200.0, ..WorldSettings::default() }).unwrap();
    let pose0 = w.pose_task().unwrap().clone();
    let mut seen = BTreeSet::new();
    for b in [Behavior::Kick, Behavior::Jump] {
        w.reset();
        w.advance(0.2).unwrap();
        w.trigger(b).unwrap();
        for _ in 0..450 {
            w.advance(0.01).unwrap();
            seen.insert(w.state_name());
            assert_eq!(w.pose_task().unwrap(), &pose0, "{b:?}: the pose task changed in state {}", w.state_name());
        }
    }
    for s in ["Balance", "Shift", "Lift", "Kick", "Return", "Squat", "Thrust", "Flight", "Land"] {
        assert!(seen.contains(s), "state {s} never ran: {seen:?}");
    }
    // The arm rows have the low weight; arms_locked does not change the pose task.
    let arm_rows = |w: &World| -> Vec<f64> {
        let t = w.pose_task().unwrap();
        let TaskKind::Pose { dofs, .. } = &t.kind else { panic!("not a pose task") };
        let m = w.model();
        dofs.iter()
            .zip(&t.weights)
            .filter(|(&d, _)| {
                let name = &m.bodies[m.dof_body[d]].joint.name;
                name.contains("shoulder") || name.contains("elbow")
            })
            .map(|(_, &wt)| wt)
            .collect()
    };
    let d = BehaviorSettings::default();
    assert!(arm_rows(&w).iter().all(|&x| x == d.arm_weight));
    let locked = World::humanoid(WorldSettings { behavior: BehaviorSettings { arms_locked: true, ..BehaviorSettings::default() }, ..WorldSettings::default() }).unwrap();
    let rows = arm_rows(&locked);
    assert_eq!(rows.len(), 8);
    assert!(rows.iter().all(|&x| x == d.arm_weight));
}

/// `arms_locked` pins the arms with a joint task (both shoulders, both
/// elbows: 8 rows) in the first level of every stack, with the feet.
#[test]
fn locked_arms_are_a_first_level_task_in_every_stack() {
    let model = ptsc::mjcf::load_file(std::path::Path::new("models/humanoid26.xml")).unwrap();
    let settings = BehaviorSettings { arms_locked: true, ..BehaviorSettings::default() };
    let (mut c, ids) = humanoid_controller(&model, ControllerSettings::default(), &settings).unwrap();
    let arms = ids.arms.expect("an arm task when locked");
    assert_eq!(c.task(arms).unwrap().dim(), 8);
    for stack in [HumanoidStack::Balance, HumanoidStack::Kick, HumanoidStack::Flight] {
        c.set_stack(&model, humanoid_stack(&ids, stack)).unwrap();
        let levels = &c.stack().levels;
        assert!(levels[0].contains(&arms) && levels[0].contains(&ids.left_foot), "{stack:?}: {levels:?}");
        assert!(levels[1..].iter().all(|l| !l.contains(&arms)));
    }
    let (_, free) = humanoid_controller(&model, ControllerSettings::default(), &BehaviorSettings::default()).unwrap();
    assert!(free.arms.is_none());
}

/// Locked, the arms stay at their nominal pose through the jump's thrust
/// (free, they swing through 20° or more: `behavior_jump`).
#[test]
fn locked_arms_do_not_swing_in_the_thrust() {
    for hz in [200.0, 1000.0] {
        let s = ScenarioSettings {
            world: WorldSettings {
                control_hz: hz,
                behavior: BehaviorSettings { arms_locked: true, ..BehaviorSettings::default() },
                ..WorldSettings::default()
            },
            behavior: Behavior::Jump,
            ..ScenarioSettings::default()
        };
        let sum = run(&s).unwrap().0;
        let e = sum.shoulder_excursion_deg;
        assert!(e.left < 3.0 && e.right < 3.0, "{hz} Hz: locked shoulders moved {e:?} in thrust");
    }
}

/// A joint-subset pose task must be made of whole joints: half a ball joint, a
/// dof out of range or a wrong order is an error, never a panic later.
#[test]
fn pose_of_dofs_rejects_partial_joints() {
    use ptsc::control::Task;
    let model = ptsc::mjcf::load_file(std::path::Path::new("models/humanoid26.xml")).unwrap();
    let q = model.neutral();
    let shoulder = model.joint_body("left_shoulder").unwrap();
    let v = model.bodies[shoulder].joint.idx_v;
    assert_eq!(Task::pose_of_dofs(&model, "arm", &q, vec![v, v + 1, v + 2]).unwrap().dim(), 3);
    for bad in [vec![v, v + 1], vec![v + 2, v + 1, v], vec![model.nv + 3], vec![]] {
        assert!(Task::pose_of_dofs(&model, "arm", &q, bad.clone()).is_err(), "{bad:?} accepted");
    }
}
