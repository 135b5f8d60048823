//! The FMI 3.0 C ABI over the ABI-neutral [`crate::runtime`]: Co-Simulation and Model
//! Exchange, FMU state, output, directional and adjoint derivatives, the independent
//! variable `time`. Scheduled Execution, clocks, configuration mode and intermediate
//! update are not offered: every such function is exported and refuses with a reason.
//! FMI 3.0 has no input derivatives, so its Co-Simulation holds inputs constant over a
//! step (zero-order hold); the exact first-order hold stays with FMI 2.0.

pub mod exports;
pub mod logger;
pub mod state;
pub mod types;
