//! Paper 1's analyses: state space, eigenvalues and modes, stability, controllability,
//! observability, transfer functions and frequency response. Plain safe Rust.

#![forbid(unsafe_code)]

pub use crate::numerics::linear;
pub mod lqr;
pub mod plant;
pub mod quarter_car;
pub mod random_road;
pub mod sweep;
