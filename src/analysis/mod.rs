//! Seed 1's analyses: state space, eigenvalues and modes, stability, controllability,
//! observability, transfer functions and frequency response. Plain safe Rust.

pub mod linear;
pub mod quarter_car;
