//! The behaviors run in the world (controller + simulator) through
//! `ptsc::scenario`: balance and push recovery, the kick (Fig. 5–6), the jump
//! (Fig. 8–9), the arms (emergent swing, locked arms), and the world's
//! "nothing allocates" test.

#[path = "../support/mod.rs"]
mod support;

mod arms;
mod balance;
mod jump;
mod kick;
mod manifest;
mod names;
mod robots;
mod world_limits;
mod world_no_alloc;
