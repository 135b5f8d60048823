//! The C ABIs: FMI 2.0 ([`fmi2`]) and FMI 3.0 ([`fmi3`]) over the generic
//! [`crate::runtime`], with the pointer and state-blob helpers they share
//! ([`ffi`]). The only place `unsafe` is allowed (docs/architecture.md).

pub mod ffi;
pub mod fmi2;
pub mod fmi3;
