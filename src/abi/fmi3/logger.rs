//! The importer's fmi3LogMessageCallback, as a [`LogSink`] for the runtime.

use super::types::{Fmi3InstanceEnvironment, LogMessageCallback};
use crate::fmu::logging::Category;
use crate::runtime::{LogSink, Status};
use std::ffi::CString;

/// The callback and its environment, copied at instantiation.
pub struct Logger {
    callback: Option<LogMessageCallback>,
    environment: Fmi3InstanceEnvironment,
}

impl Logger {
    pub fn new(callback: Option<LogMessageCallback>, environment: Fmi3InstanceEnvironment) -> Self {
        Logger {
            callback,
            environment,
        }
    }
}

impl LogSink for Logger {
    fn emit(&self, status: Status, category: Category, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the importer gave this callback for this environment; both strings
        // are NUL-terminated and live until the call returns.
        unsafe {
            callback(
                self.environment,
                status.to_c(),
                category.c_name().as_ptr(),
                text.as_ptr(),
            );
        }
    }
}
