//! The C types of the FMI 3.0 headers (fmi3PlatformTypes.h, fmi3FunctionTypes.h).
//! `fmi3Boolean` is a C `bool`; it is taken as a byte so that a value other than 0 or
//! 1 from an importer is read as true, never as undefined behaviour.

use std::ffi::{c_char, c_int, c_void};

pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = *mut c_void;
pub type Fmi3ValueReference = u32;
pub type Fmi3Float64 = f64;
pub type Fmi3Int32 = i32;
/// A C `bool`, as a byte.
pub type Fmi3Boolean = u8;
pub type Fmi3String = *const c_char;
pub type Fmi3Byte = u8;
/// `fmi3Status` as it crosses the ABI.
pub type Fmi3Status = c_int;

pub const FMI3_TRUE: Fmi3Boolean = 1;
pub const FMI3_FALSE: Fmi3Boolean = 0;

/// `fmi3LogMessageCallback`: not printf-style, the message is passed as it is.
pub type LogMessageCallback =
    unsafe extern "C" fn(Fmi3InstanceEnvironment, Fmi3Status, Fmi3String, Fmi3String);
