//! The engines that step a plant exactly, knowing no vehicle: [`mechanical`]
//! networks of masses, springs and dampers, their [`linear`] realisation (exact
//! steps, outputs, statistics, FMU state), the [`piecewise`] switched elements
//! stepped with event location, and the [`weighting`] filters of ISO 2631-1.

#![forbid(unsafe_code)]

pub mod linear;
pub mod mechanical;
pub mod piecewise;
pub mod weighting;
