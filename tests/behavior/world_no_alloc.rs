//! `World::step` allocates nothing once the world is built (house rule 2), with
//! the controller balancing and without it, in both formulations and in compare
//! mode: the loop the page runs every frame.

use ptsc::control::{ControllerSettings, Formulation, JointLimitRows, SolverBackend};
use ptsc::world::{World, WorldSettings};

fn allocations_in(world: &mut World, steps: usize) -> usize {
    let before = crate::support::alloc::allocations();
    world.step(steps).unwrap();
    // The per-frame views the page reads, too.
    world.take_telemetry();
    world.geom_poses();
    world.contact_view();
    world.support_polygon();
    world.plan_view();
    crate::support::alloc::allocations() - before
}

fn check(name: &str, settings: WorldSettings) {
    let mut world = World::humanoid(settings).unwrap();
    // Warm up: the controller builds its solvers at the first step of each
    // support set, and the robot settles onto both feet from the neutral pose.
    world.step(2000).unwrap();
    world.take_telemetry();
    let n = allocations_in(&mut world, 200);
    assert_eq!(n, 0, "{name}: {n} allocations in 200 steps (0.1 s)");
}

/// Live edits (the page's "Edit live" panel) applied to a running world: no
/// reset, and once applied (the new task order's layout and solvers built at
/// its first steps) stepping allocates nothing.
fn check_live_edits(settings: WorldSettings) {
    let mut world = World::humanoid(settings).unwrap();
    world.step(2000).unwrap();
    let mut s = world.settings().clone();
    s.edits.com_gain = 2.0;
    s.edits.angular_momentum_gain = 0.5;
    s.edits.pose_weight = 1.5;
    s.edits.arm_weight = 0.5;
    s.edits.task_weights.insert("angular_momentum".into(), 0.5);
    let names = |l: &[&str]| l.iter().map(|n| n.to_string()).collect::<Vec<_>>();
    s.edits.stack_levels.insert("balance".into(), vec![names(&["left_foot", "right_foot"]), names(&["linear_momentum"]), names(&["angular_momentum", "pose"])]);
    let t = world.time();
    assert!(!world.set_settings(s).unwrap(), "a live edit does not reset the world");
    assert_eq!(world.time(), t);
    world.step(1000).unwrap();
    world.take_telemetry();
    let moved = world.status().levels.iter().position(|l| l.tasks.iter().any(|t| t.name == "angular_momentum"));
    assert_eq!(moved, Some(2), "angular_momentum runs in level 3 with the pose");
    let n = allocations_in(&mut world, 200);
    assert_eq!(n, 0, "live edits: {n} allocations in 200 steps (0.1 s)");
    assert!(!world.fell(), "the edited controller keeps the robot up");
}

/// The world's own loop: simulator, telemetry, views (no controller); then
/// the whole loop balancing with the controller on the dense backend, which
/// allocates nothing per solve. One test: the counter is process-wide.
///
/// Not asserted: a whole kick. Switching between stacks and support sets the
/// controller has seen allocates nothing (tests/control/stack_switch_no_alloc.rs),
/// but in a closed-loop kick or jump the dense solver now and then (measured:
/// 0–2 times a run) ends a level without a solution and that level falls back
/// to Clarabel, whose first use builds a solver (266 allocations) and which
/// allocates in every solve.
#[test]
fn world_step_does_not_allocate() {
    let dense = ControllerSettings { solver: SolverBackend::Dense, ..ControllerSettings::default() };
    check("passive", WorldSettings { run_controller: false, ..WorldSettings::default() });
    check("conic, dense", WorldSettings { controller: dense.clone(), control_hz: 200.0, ..WorldSettings::default() });
    check_live_edits(WorldSettings { controller: dense.clone(), control_hz: 200.0, ..WorldSettings::default() });
    let rows = ControllerSettings { joint_limits: JointLimitRows::On, ..dense.clone() };
    check("conic, dense, joint-range rows", WorldSettings { controller: rows, control_hz: 200.0, ..WorldSettings::default() });
    // Compare mode on one dense solver: the QP in the shadow, its equality rows by the null-space reduction.
    let one_solver = ControllerSettings { dense_equality_rows: true, ..dense };
    let both = WorldSettings { controller: one_solver.clone(), compare: true, control_hz: 200.0, ..WorldSettings::default() };
    check("conic + shadow qp, dense", both.clone());
    check("qp, dense", WorldSettings { controller: ControllerSettings { formulation: Formulation::Qp, ..one_solver }, ..both });
}

/// With Clarabel: measured 4 allocations per control step, all inside
/// Clarabel's own solve (its timers), none in the world or the controller glue.
#[test]
#[ignore = "Clarabel allocates inside its solve (timers); the world and the controller add none"]
fn world_step_with_clarabel_does_not_allocate() {
    check("conic", WorldSettings::default());
    let qp = ControllerSettings { formulation: Formulation::Qp, ..ControllerSettings::default() };
    check("qp", WorldSettings { controller: qp, ..WorldSettings::default() });
    check("conic + shadow qp", WorldSettings { compare: true, ..WorldSettings::default() });
}
