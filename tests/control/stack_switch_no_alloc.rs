//! Switching the priority stack back to one seen before allocates nothing
//! (house rule 2): the controller keeps each stack's row layout, buffers and
//! solvers, and [`Controller::set_stack_levels`] takes the levels borrowed. With
//! the dense backend a whole pass of the kick's and the jump's stack switches and
//! steps allocates zero times once every (stack, support) has been seen, or from
//! the first step on after `Controller::prebuild`. One test in this file: the
//! allocation counter is global.

use ptsc::control::presets::{hold_current_pose, humanoid_controller, humanoid_stack, HumanoidGains, HumanoidStack};
use ptsc::control::{ControlStatus, ControllerSettings, Formulation, SolverBackend, Support, TaskId};

#[test]
fn switching_back_to_a_cached_stack_does_not_allocate() {
    let model = ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let q = ptsc::control::presets::crouched_stance(&model, 0.6).unwrap();
    let v = vec![0.0; model.nv];
    let settings = ControllerSettings { formulation: Formulation::Conic, solver: SolverBackend::Dense, ..ControllerSettings::default() };
    let (mut ctrl, ids) = humanoid_controller(&model, settings.clone(), &q, &HumanoidGains::default(), HumanoidStack::Balance).unwrap();
    hold_current_pose(&model, &mut ctrl, &ids, &q, None).unwrap();
    let stacks = [HumanoidStack::Balance, HumanoidStack::Kick, HumanoidStack::Flight].map(|s| humanoid_stack(&ids, s));
    let levels: Vec<Vec<&[TaskId]>> = stacks.iter().map(|s| s.levels.iter().map(|l| l.as_slice()).collect()).collect();
    // The kick (balance, shift, lift, kick, return, balance) then the jump (squat, thrust, flight, land).
    let (balance, kick, flight) = (0, 1, 2);
    let schedule = [
        (balance, Support::all(2)),
        (kick, Support::all(2)),
        (kick, Support::only(0)),
        (kick, Support::only(0)),
        (kick, Support::all(2)),
        (balance, Support::all(2)),
        (balance, Support::all(2)),
        (flight, Support(0)),
        (balance, Support::all(2)),
    ];
    let pass = |ctrl: &mut ptsc::control::Controller| {
        let mut ok = 0;
        for &(stack, support) in &schedule {
            ctrl.set_stack_levels(&model, &levels[stack]).unwrap();
            for _ in 0..3 {
                let out = ctrl.step(&model, &q, &v, support).unwrap();
                ok += (out.status == ControlStatus::Ok && out.levels.iter().all(|l| l.backend == SolverBackend::Dense)) as usize;
            }
        }
        ok
    };
    // Warm-up: builds every stack's layout and every (stack, support) structure.
    assert_eq!(pass(&mut ctrl), 3 * schedule.len(), "warm-up: every step solved by the dense backend");
    let before = crate::support::alloc::allocations();
    let ok = pass(&mut ctrl);
    let allocations = crate::support::alloc::allocations() - before;
    assert_eq!(ok, 3 * schedule.len(), "every step solved by the dense backend");
    assert_eq!(allocations, 0, "{allocations} allocations in a pass of {} stack switches and {} steps", schedule.len(), 3 * schedule.len());
    // A controller that prebuilt every (stack, support) allocates nothing from its first step on.
    let (mut fresh, _) = humanoid_controller(&model, settings, &q, &HumanoidGains::default(), HumanoidStack::Balance).unwrap();
    hold_current_pose(&model, &mut fresh, &ids, &q, None).unwrap();
    let supports = [Support::all(2), Support::only(0), Support::only(1), Support(0)];
    for l in &levels {
        fresh.set_stack_levels(&model, l).unwrap();
        fresh.prebuild(&model, &supports).unwrap();
    }
    let before = crate::support::alloc::allocations();
    let ok = pass(&mut fresh);
    let allocations = crate::support::alloc::allocations() - before;
    assert_eq!(ok, 3 * schedule.len(), "prebuilt: every step solved by the dense backend");
    assert_eq!(allocations, 0, "prebuilt: {allocations} allocations in the first pass");
    // set_stack with an owned stack allocates only what the caller built.
    let owned = humanoid_stack(&ids, HumanoidStack::Kick);
    let before = crate::support::alloc::allocations();
    ctrl.set_stack(&model, owned).unwrap();
    ctrl.step(&model, &q, &v, Support::all(2)).unwrap();
    assert_eq!(crate::support::alloc::allocations() - before, 0, "set_stack of a cached stack");
}
