//! Helpers shared by every test binary (`tests/<layer>/main.rs` includes this
//! module with `#[path = "../support/mod.rs"] mod support;`): the humanoid,
//! seeded random trees and states, the simulator's test bodies, and the
//! counting allocator of the "nothing allocates in the loop" tests.
#![allow(dead_code)]

pub mod alloc;
pub mod cross_target;
pub mod random;
pub mod sim;
pub mod textbook_crba;

use ptsc::model::Model;

/// The project's humanoid, `models/humanoid26.xml` (embedded in the crate).
pub fn humanoid() -> Model {
    ptsc::mjcf::load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").expect("models/humanoid26.xml loads")
}

/// humanoid26 with a 1 mg finger on a 10⁶ N·m/rad spring at its left hand,
/// which explicit integration cannot hold at any time step: every run of it
/// blows up at once (the sweeps' "a blow-up is a failure" tests).
pub fn stiff_finger_humanoid26() -> String {
    let h = ptsc::HUMANOID26_MJCF;
    let at = h.find("<site name=\"left_hand\"").expect("humanoid26 has a left_hand site");
    let end = at + h[at..].find('\n').unwrap();
    let finger = r#"<body name="left_finger" pos="0 0 -0.45"><joint name="left_finger" axis="0 1 0" stiffness="1e6"/><geom type="sphere" size="0.01" mass="1e-6"/></body>"#;
    format!("{}\n{finger}{}", &h[..end], &h[end..])
}
