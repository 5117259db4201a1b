//! The FMI 2.0 logger callback: printf-style, with the instance name in every call.

use std::ffi::{CStr, CString};

use super::{LOG_CATEGORIES, fmi2ComponentEnvironment, fmi2String};
use crate::fmu::logger::{self, Category, Sink, c_text};

pub type Callback = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, u32, fmi2String, fmi2String, ...);

#[derive(Clone)]
pub struct Fmi2Sink {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

impl Fmi2Sink {
    pub fn new(callback: Callback, environment: fmi2ComponentEnvironment, instance_name: &str) -> Fmi2Sink {
        Fmi2Sink { callback, environment, instance_name: CString::new(instance_name).unwrap_or_default() }
    }
}

impl Sink for Fmi2Sink {
    const CATEGORIES: &'static [(&'static str, &'static str)] = &LOG_CATEGORIES;
    // A failed call is explained whatever the importer switched on.
    const ALWAYS: u8 = (1 << Category::Error as u8) | (1 << Category::Fatal as u8);

    fn send(&self, status: u32, category: &CStr, message: &str) {
        // The message is a printf format string for the importer: '%' is escaped so that it
        // arrives as written.
        let text = c_text(&message.replace('%', "%%"));
        // SAFETY: the importer promised a callback that takes these C strings for the
        // lifetime of the instance; the strings outlive the call.
        unsafe { (self.callback)(self.environment, self.instance_name.as_ptr(), status, category.as_ptr(), text.as_ptr()) }
    }
}

pub type Logger = logger::Logger<Fmi2Sink>;
