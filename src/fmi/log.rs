//! The logger bridge: every message of the layer and the model goes through a [`Logger`], which
//! filters by category (fmi2SetDebugLogging / fmi3SetDebugLogging) and hands the survivors to a
//! sink. In the C ABI the sink calls the importer's callback (FMI 2.0: the variadic logger as
//! `logger(env, name, status, category, "%s", msg)`; FMI 3.0: `logMessage(env, status,
//! category, msg)`); tests use a Rust closure as the sink.

use std::ffi::CString;

use super::LAYER_LOG_CATEGORIES;
use super::model::{Log, Severity};
use super::status::Status;

/// Where accepted messages go: `(status, category, message)`.
pub type LogSink = Box<dyn Fn(Status, &str, &str) + Send>;

pub const CATEGORY_ERROR: &str = "logStatusError";
pub const CATEGORY_WARNING: &str = "logStatusWarning";
pub const CATEGORY_FATAL: &str = "logStatusFatal";
pub const CATEGORY_CALLS: &str = "logCalls";

pub struct Logger {
    sink: LogSink,
    categories: Vec<String>,
    enabled: Vec<bool>,
    /// The last "all categories" setting; decides for categories a model uses undeclared.
    default_on: bool,
}

impl Logger {
    pub fn new(sink: LogSink, model_categories: &[(String, String)], logging_on: bool) -> Self {
        let categories: Vec<String> = LAYER_LOG_CATEGORIES
            .iter()
            .map(|(name, _)| name.to_string())
            .chain(model_categories.iter().map(|(name, _)| name.clone()))
            .collect();
        let enabled = vec![logging_on; categories.len()];
        Logger {
            sink,
            categories,
            enabled,
            default_on: logging_on,
        }
    }

    pub fn enabled(&self, category: &str) -> bool {
        match self.categories.iter().position(|c| c == category) {
            Some(i) => self.enabled[i],
            None => self.default_on,
        }
    }

    /// Errors and fatal errors are always delivered; anything else only if its category is on.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        if status >= Status::Error || self.enabled(category) {
            (self.sink)(status, category, message);
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, CATEGORY_ERROR, message);
    }

    pub fn fatal(&self, message: &str) {
        self.log(Status::Fatal, CATEGORY_FATAL, message);
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`: an empty list means every category. All
    /// names are checked before anything changes.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            match self.categories.iter().position(|c| c == name) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "unknown log category \"{name}\" (known: {})",
                        self.categories.join(", ")
                    ));
                }
            }
        }
        if categories.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            self.default_on = on;
        } else {
            indices.into_iter().for_each(|i| self.enabled[i] = on);
        }
        Ok(())
    }
}

/// The [`Log`] handed to a model: forwards to the [`Logger`] and remembers the worst status,
/// so that an entry point can return a warning when the model warned.
pub struct ModelLog<'a> {
    logger: &'a Logger,
    pub worst: Status,
}

impl<'a> ModelLog<'a> {
    pub fn new(logger: &'a Logger) -> Self {
        ModelLog {
            logger,
            worst: Status::OK,
        }
    }
}

impl Log for ModelLog<'_> {
    fn log(&mut self, severity: Severity, category: &str, message: &str) {
        let status = match severity {
            Severity::Info => Status::OK,
            Severity::Warning => Status::Warning,
        };
        self.worst = self.worst.max(status);
        self.logger.log(status, category, message);
    }
}

/// A C string for the logger; interior NULs (which C cannot carry) become '?'.
pub fn to_cstring(text: &str) -> CString {
    CString::new(text.replace('\0', "?")).expect("interior NULs were replaced")
}

/// A pointer the importer gave us only to pass back to its own callbacks. The importer
/// promises (FMI 2.0 and 3.0) to accept calls from whichever thread it calls the instance on.
pub struct Environment(pub *mut std::ffi::c_void);
// SAFETY: the pointer is only passed back to the importer's callback, never dereferenced here.
unsafe impl Send for Environment {}
impl Environment {
    pub fn get(&self) -> *mut std::ffi::c_void {
        self.0
    }
}
