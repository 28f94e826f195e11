//! The world's bounds: one call cannot run for minutes, a blow-up stops the
//! simulation with a message until a reset, and a robot the controller cannot
//! drive is an error when the world is built, not a collapse.

use ptsc::world::{World, WorldSettings, MAX_STEPS_PER_CALL, MAX_TELEMETRY_CAPACITY};

#[test]
fn one_call_runs_a_bounded_number_of_steps() {
    let mut w = World::humanoid(WorldSettings::default()).unwrap();
    let err = w.step(MAX_STEPS_PER_CALL + 1).unwrap_err().to_string();
    assert!(err.contains("at most"), "{err}");
    let err = w.advance(1000.0).unwrap_err().to_string();
    assert!(err.contains("at most"), "{err}");
    assert_eq!(w.time(), 0.0, "a refused call runs nothing");
    w.advance(0.01).unwrap();
    let big = WorldSettings { telemetry_capacity: MAX_TELEMETRY_CAPACITY + 1, ..WorldSettings::default() };
    assert!(World::humanoid(big).unwrap_err().to_string().contains("telemetryCapacity"));
}

#[test]
fn a_blow_up_stops_the_world_until_a_reset() {
    let mut w = World::humanoid(WorldSettings::default()).unwrap();
    let q = w.simulator().q().to_vec();
    let mut v = vec![0.0; w.model().nv];
    v[6] = 1e4; // a joint spun far beyond the simulator's speed limit
    w.set_robot_state(&q, &v).unwrap();
    let first = w.step(10).unwrap_err().to_string();
    let again = w.step(1).unwrap_err().to_string();
    assert!(again.contains("stopped") && again.contains(&first), "{again}");
    let message = w.status().message.unwrap_or_default();
    assert!(message.contains("stopped"), "the status says so: {message}");
    w.reset();
    w.step(10).unwrap();
    assert!(!w.status().message.unwrap_or_default().contains("stopped"));
}

#[test]
fn the_controller_needs_a_floating_base() {
    // The pelvis on a hinge to the world instead of a free joint.
    let fixed = ptsc::HUMANOID26_MJCF.replace(r#"<freejoint name="root"/>"#, r#"<joint name="root" axis="0 1 0"/>"#);
    let model = ptsc::mjcf::load_str(&fixed, "fixed.xml").unwrap();
    let err = World::new(model.clone(), WorldSettings::default()).unwrap_err().to_string();
    assert!(err.contains("free joint"), "{err}");
    // Passive, it is a model like any other.
    World::new(model, WorldSettings { run_controller: false, ..WorldSettings::default() }).unwrap().step(10).unwrap();
}
