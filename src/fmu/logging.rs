//! Log categories declared in LogCategories, and which of them an instance reports.
//! The logger callback itself lives in `instance` (it is a C function pointer).

/// A declared log category.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Warning,
    Error,
    Fatal,
    Calls,
}

impl Category {
    pub const ALL: [Category; 4] = [
        Category::Warning,
        Category::Error,
        Category::Fatal,
        Category::Calls,
    ];

    /// The name as declared in modelDescription.xml (a C string for the logger).
    pub fn c_name(self) -> &'static std::ffi::CStr {
        match self {
            Category::Warning => c"logStatusWarning",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
        }
    }

    pub fn name(self) -> &'static str {
        self.c_name().to_str().unwrap_or("logAll")
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::Warning => "messages of calls that return fmi2Warning",
            Category::Error => "messages of calls that return fmi2Error",
            Category::Fatal => "messages of calls that return fmi2Fatal",
            Category::Calls => "a trace of every FMI call (debug logging)",
        }
    }

    fn bit(self) -> u8 {
        match self {
            Category::Warning => 1,
            Category::Error => 2,
            Category::Fatal => 4,
            Category::Calls => 8,
        }
    }
}

/// The name that switches every category at once.
pub const LOG_ALL: &str = "logAll";

/// Which categories an instance passes to the logger. Warnings, errors and fatal
/// errors are on from the start so that a refused call always says why; the call
/// trace is on only when logging was requested.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CategoryFilter(u8);

impl CategoryFilter {
    pub fn new(logging_on: bool) -> Self {
        let mut filter =
            CategoryFilter(Category::Warning.bit() | Category::Error.bit() | Category::Fatal.bit());
        filter.set(Category::Calls, logging_on);
        filter
    }

    pub fn enabled(self, category: Category) -> bool {
        self.0 & category.bit() != 0
    }

    pub fn set(&mut self, category: Category, on: bool) {
        if on {
            self.0 |= category.bit();
        } else {
            self.0 &= !category.bit();
        }
    }

    pub fn set_all(&mut self, on: bool) {
        for category in Category::ALL {
            self.set(category, on);
        }
    }

    /// Switch one category by its declared name; false for an unknown name.
    pub fn set_by_name(&mut self, name: &str, on: bool) -> bool {
        if name == LOG_ALL {
            self.set_all(on);
            return true;
        }
        match Category::ALL.iter().find(|c| c.name() == name) {
            Some(&category) => {
                self.set(category, on);
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filter_switches_by_name() {
        let mut filter = CategoryFilter::new(false);
        assert!(filter.enabled(Category::Error));
        assert!(!filter.enabled(Category::Calls));
        assert!(filter.set_by_name("logCalls", true));
        assert!(filter.enabled(Category::Calls));
        assert!(filter.set_by_name("logStatusError", false));
        assert!(!filter.enabled(Category::Error));
        assert!(filter.set_by_name(LOG_ALL, true));
        assert!(Category::ALL.iter().all(|&c| filter.enabled(c)));
        assert!(!filter.set_by_name("logNonsense", true));
    }
}
