//! The FMI logger: the master's callback (behind [`LogSink`], which each FMI layer implements
//! for its standard's callback) plus the enabled log categories.
use super::status::*;
use std::ffi::{CStr, CString};

/// Where the messages of an instance go: the master's logger callback of one FMI standard.
pub trait LogSink {
    /// Sends one message. `message` is plain text: no printf conversion directives.
    fn emit(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr);
}

/// Log categories declared in every modelDescription.
pub const CATEGORIES: [(&str, &str); 4] = [
    (
        "logEvents",
        "contact changes, stiffness switches, state-machine transitions",
    ),
    ("logStatusWarning", "messages returned with fmi2Warning"),
    (
        "logStatusError",
        "messages returned with fmi2Error or fmi2Fatal",
    ),
    ("logAll", "every FMI call"),
];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Error = 2,
    All = 3,
}

pub struct Logger {
    sink: Box<dyn LogSink>,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; 4],
    /// Call trace: with the environment variable `GEARFMU_CALL_LOG` set to a file path, every
    /// FMI call of this instance is appended there as `instance<TAB>function<TAB>status`, to
    /// record the call sequence of any master without touching the master.
    trace: Option<std::fs::File>,
}

/// Environment variable naming the call-trace file.
pub const CALL_LOG_ENV: &str = "GEARFMU_CALL_LOG";

impl Logger {
    pub fn new(sink: Box<dyn LogSink>, instance_name: &str, logging_on: bool) -> Self {
        let clean: String = instance_name.chars().filter(|&c| c != '\0').collect();
        Logger {
            sink,
            instance_name: CString::new(clean).unwrap_or_default(),
            logging_on,
            // loggingOn switches on all categories but the per-call trace logAll, which a
            // master asks for by name (fmi2SetDebugLogging with no categories: all of them).
            enabled: [true, true, true, false],
            trace: std::env::var_os(CALL_LOG_ENV).and_then(|p| {
                std::fs::OpenOptions::new()
                    .create(true)
                    .append(true)
                    .open(p)
                    .ok()
            }),
        }
    }

    /// Appends one call to the call trace, if there is one.
    pub fn trace(&mut self, api: &str, status: Status) {
        if let Some(f) = self.trace.as_mut() {
            use std::io::Write;
            let name = self.instance_name.to_string_lossy();
            let _ = f.write_all(format!("{name}\t{api}\t{status}\n").as_bytes());
        }
    }

    /// `fmi2SetDebugLogging`: with no categories all are switched; unknown names are an error.
    /// The names are taken one at a time (their count is the master's, nothing is sized by it).
    pub fn set(
        &mut self,
        on: bool,
        categories: impl Iterator<Item = String>,
    ) -> Result<(), String> {
        self.logging_on = on;
        let mut any = false;
        for c in categories {
            any = true;
            let i = CATEGORIES
                .iter()
                .position(|(n, _)| *n == c)
                .ok_or_else(|| format!("unknown log category '{c}'"))?;
            self.enabled[i] = on;
        }
        if !any {
            self.enabled = [on; 4];
        }
        Ok(())
    }

    pub fn enabled(&self, cat: Category) -> bool {
        self.logging_on && (self.enabled[cat as usize] || self.enabled[Category::All as usize])
    }

    /// Sends a message. The reason of a warning, discard or error is always sent (a master that
    /// switched logging off still learns why a call did not return OK); other messages
    /// only when their category is enabled.
    pub fn log(&self, status: Status, cat: Category, msg: &str) {
        let forced = cat == Category::Error || status >= WARNING;
        if !(forced || self.enabled(cat)) {
            return;
        }
        let cat_name = CString::new(CATEGORIES[cat as usize].0).unwrap_or_default();
        let text = CString::new(msg.replace('\0', " ")).unwrap_or_default();
        self.sink
            .emit(&self.instance_name, status, &cat_name, &text);
    }
}
