//! The importer's fmi2CallbackLogger, as a [`LogSink`] for the runtime.

use super::types::{CallbackFunctions, CallbackLogger, Fmi2ComponentEnvironment};
use crate::fmu::logging::Category;
use crate::runtime::{LogSink, Status};
use std::ffi::CString;

/// The logger, its environment and the instance name, copied at fmi2Instantiate
/// (the importer's struct and name are only valid during that call).
pub struct Logger {
    callback: Option<CallbackLogger>,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
}

impl Logger {
    pub fn new(callbacks: Option<&CallbackFunctions>, instance_name: &str) -> Self {
        Logger {
            callback: callbacks.and_then(|c| c.logger),
            environment: callbacks.map_or(std::ptr::null_mut(), |c| c.component_environment),
            instance_name: CString::new(instance_name.replace('\0', " ")).unwrap_or_default(),
        }
    }
}

impl LogSink for Logger {
    /// Pass `message` to the importer's logger as the argument of "%s".
    fn emit(&self, status: Status, category: Category, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the importer gave this logger for this environment; every pointer
        // passed is a NUL-terminated string that lives until the call returns.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status.to_c(),
                category.c_name().as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}
