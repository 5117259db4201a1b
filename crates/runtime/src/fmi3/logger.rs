//! The FMI 3.0 log-message callback: the instance environment, status, category and message.

use std::ffi::CStr;

use super::{LOG_CATEGORIES, fmi3InstanceEnvironment, fmi3String};
use crate::fmu::logger::{self, Sink, c_text};

pub type Callback = unsafe extern "C" fn(fmi3InstanceEnvironment, u32, fmi3String, fmi3String);

/// The importer's callback; FMI 3.0 lets it be NULL, and then nothing is logged.
#[derive(Clone)]
pub struct Fmi3Sink {
    callback: Option<Callback>,
    environment: fmi3InstanceEnvironment,
}

impl Fmi3Sink {
    pub fn new(callback: Option<Callback>, environment: fmi3InstanceEnvironment) -> Fmi3Sink {
        Fmi3Sink { callback, environment }
    }
}

impl Sink for Fmi3Sink {
    const CATEGORIES: &'static [(&'static str, &'static str)] = &LOG_CATEGORIES;
    // FMI 3.0: with logging off the callback must not be called at all.
    const ALWAYS: u8 = 0;

    fn send(&self, status: u32, category: &CStr, message: &str) {
        let Some(callback) = self.callback else { return };
        // '#' opens a value reference in an FMI 3.0 message (`#17#`); a literal one is doubled.
        let text = c_text(&message.replace('#', "##"));
        // SAFETY: the importer promised a callback that takes these C strings for the
        // lifetime of the instance; the strings outlive the call.
        unsafe { callback(self.environment, status, category.as_ptr(), text.as_ptr()) }
    }
}

pub type Logger = logger::Logger<Fmi3Sink>;
