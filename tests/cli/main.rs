//! The `ptsc` command line, run as a user runs it (`CARGO_BIN_EXE_ptsc`).

#[path = "../support/mod.rs"]
mod support;

mod behavior;
mod control;
mod hostile;
mod models;
mod sweeps;
