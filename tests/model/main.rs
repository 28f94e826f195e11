//! The model layer: rigid-body dynamics identities (rnea(aba(τ)) = τ, energy,
//! finite differences, MuJoCo's conventions), the MJCF loader, and the
//! dynamics' "nothing allocates" test.

#[path = "../support/mod.rs"]
mod support;

mod crba_reference;
mod dynamics_identities;
mod dynamics_no_alloc;
// proptest is a native dev-dependency (wasm-pack builds every test target for wasm32).
#[cfg(not(target_arch = "wasm32"))]
mod fuzz;
mod mjcf_hostile;
mod mjcf_loader;
mod mjcf_robots;
mod one_libm;
