//! The controller: the prioritized stack (eq. (22)), the conic and QP levels,
//! operational-space quantities, the solvers (Clarabel, the dense interior-point
//! method, the null-space reduction), level skipping, and the control step's
//! "nothing allocates" tests.

#[path = "../support/mod.rs"]
mod support;

mod conic_objective;
mod dense_ipm;
mod dumped;
mod force_tiebreak;
mod joint_limits;
mod no_alloc;
mod null_space;
mod operational;
mod skip_levels;
mod stack;
mod stack_switch_no_alloc;
