//! suspension-fmu: vehicle-suspension plants behind the FMI 2.0 and 3.0 C ABIs.
//!
//! The layers, bottom up (docs/architecture.md; tests/layers.rs enforces them):
//! [`numerics`] and [`solver`] (exact steps, events); [`fmu`], the contract every
//! plant keeps (variable table, roles, GUID, [`fmu::Model`]); [`plant`], the engines
//! that know no vehicle; [`vehicle`], the kit of corners, bodies, effects and roads;
//! [`models`], one folder per FMU and the registry; [`systems`] of several FMUs;
//! [`runtime`], the generic instance; [`simulation`], native runs of it;
//! [`description`] and [`pack`], which derive the
//! model description and write the archives; [`abi`], the C ABIs, the only `unsafe`;
//! [`analysis`] and [`cli`], the tools.

#![deny(unsafe_op_in_unsafe_fn)]
// The variable tables are read row by row by a recursive macro (fmu::variable).
#![recursion_limit = "512"]
// `unsafe` only in the C ABI layers (docs/architecture.md; tests/layers.rs checks it).
#![deny(unsafe_code)]

#[allow(unsafe_code)]
pub mod abi;
pub mod analysis;
pub mod cli;
pub mod description;
pub mod fmu;
pub mod models;
pub mod numerics;
pub mod pack;
pub mod plant;
pub mod runtime;
pub mod simulation;
pub mod solver;
pub mod systems;
pub mod vehicle;
