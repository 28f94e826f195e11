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
