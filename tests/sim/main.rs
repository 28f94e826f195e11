//! The penalty-contact simulator: its API, contacts, terrain, dynamics against
//! the model layer, the humanoid standing and falling, and its step's
//! "nothing allocates" test.

#[path = "../support/mod.rs"]
mod support;

mod api;
mod contact;
mod cross_target;
mod dynamics;
mod humanoid;
mod no_alloc;
mod terrain;
