//! suspension-fmu: vehicle-suspension plants behind the FMI 2.0 and 3.0 C ABIs.
//!
//! Layers: [`fmi2`] and [`fmi3`] (C ABIs, over [`runtime`]: instance and state
//! machine) drive a [`model::Model`]; models step
//! exactly with [`solver`]; [`description`] derives modelDescription.xml and the GUID
//! from a model's variable table; [`pack`] writes the `.fmu` archive.

#![deny(unsafe_op_in_unsafe_fn)]
// The variable tables are read row by row by a recursive macro (model::variable).
#![recursion_limit = "512"]
// `unsafe` only in the C ABI layers (docs/architecture.md; tests/layers.rs checks it).
#![deny(unsafe_code)]

pub mod analysis;
pub mod cli;
pub mod description;
#[allow(unsafe_code)]
pub mod ffi;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
pub mod interface;
pub mod model;
pub mod numerics;
pub mod pack;
pub mod runtime;
pub mod solver;
pub mod system;
