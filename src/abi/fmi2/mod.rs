//! The FMI 2.0 C ABI over the ABI-neutral [`crate::runtime`]: the exported functions,
//! their state masks, the C types and the logger. With `fmi3` the only modules with
//! `unsafe`; they know nothing about suspensions.

pub mod exports;
pub mod logger;
pub mod state;
pub mod types;
