//! The FMI 2.0 C ABI, generic over [`crate::model::Model`]: the exported functions,
//! instances and their state machine, logging. The only module with `unsafe`; it
//! knows nothing about suspensions.

pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod state;
pub mod types;
