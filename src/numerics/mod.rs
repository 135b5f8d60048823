//! Numerical building blocks shared by the runtime (models, solver) and the analyses:
//! eigenvalues, ranks, polynomials and frequency responses of linear systems, and the
//! matrix exponential. Depends on nothing else in the crate.

#![forbid(unsafe_code)]

pub mod expm;
pub mod linear;
pub mod roots;
