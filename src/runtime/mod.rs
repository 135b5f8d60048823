//! The ABI-neutral runtime of an FMU instance: its state machine, time, values, input
//! derivatives, FMU states and the model it drives. `fmi2` and `fmi3` are thin C
//! layers over it; it knows nothing about C, so it has no `unsafe`.

#![forbid(unsafe_code)]

pub mod fmu_state;
pub mod instance;
pub mod state;

use crate::fmu::logging::Category;
use std::fmt;

/// The status both standards return (fmi2Status and fmi3Status have the same values
/// for these five); ordered by severity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Status {
    pub fn to_c(self) -> std::ffi::c_int {
        self as std::ffi::c_int
    }
}

/// Where an instance's messages go: the importer's logger, wrapped by the ABI layer
/// (the callbacks differ between FMI 2.0 and 3.0 and are C function pointers).
pub trait LogSink {
    fn emit(&self, status: Status, category: Category, message: &str);
}

/// A sink that drops every message: for instances without a logger.
pub struct NoLog;

impl LogSink for NoLog {
    fn emit(&self, _: Status, _: Category, _: &str) {}
}

/// Which standard's C interface an instance serves: it names the functions in messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Abi {
    Fmi2,
    Fmi3,
}

impl Abi {
    pub fn prefix(self) -> &'static str {
        match self {
            Abi::Fmi2 => "fmi2",
            Abi::Fmi3 => "fmi3",
        }
    }

    /// The full name of a function both standards have (`DoStep` -> `fmi3DoStep`),
    /// formatted only when a message needs it.
    pub fn named(self, suffix: &'static str) -> FunctionName {
        FunctionName(self, suffix)
    }
}

/// A function name for messages; see [`Abi::named`].
#[derive(Clone, Copy)]
pub struct FunctionName(Abi, &'static str);

impl fmt::Display for FunctionName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", self.0.prefix(), self.1)
    }
}
