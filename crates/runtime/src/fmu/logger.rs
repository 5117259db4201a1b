//! The importer's logger, whatever the FMI version: the categories the importer switched on and
//! the message text as a C string. Each FMI layer supplies its callback as a [`Sink`].

use std::ffi::{CStr, CString};

/// What a message is about; its bit is its place in a layer's category list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Warning = 0,
    Error = 1,
    Fatal = 2,
    Calls = 3,
}

pub const ALL_CATEGORIES: u8 = 0b1111;
/// What logging on switches on when no category is named (`loggingOn` at instantiation, an
/// empty category list): everything but the call log, a line per call, which an importer that
/// turns logging on for its warnings (libcosim does) would drown in. It is asked for by name,
/// `logCalls` or `logAll`.
pub const DEFAULT_CATEGORIES: u8 = ALL_CATEGORIES & !(1 << Category::Calls as u8);

/// The importer's callback of one FMI version.
pub trait Sink {
    /// The `LogCategories` of the modelDescription, (name, description), in [`Category`] order;
    /// the last one stands for all of them.
    const CATEGORIES: &'static [(&'static str, &'static str)];
    /// Categories logged whether or not the importer switched them on.
    const ALWAYS: u8;
    /// Hands a message to the importer (the category is one of [`Sink::CATEGORIES`]).
    fn send(&self, status: u32, category: &CStr, message: &str);
}

/// A message as a C string: an interior NUL would cut it short, so it is spelled out.
pub fn c_text(message: &str) -> CString {
    CString::new(message.replace('\0', "\\0")).unwrap_or_default()
}

#[derive(Clone)]
pub struct Logger<S> {
    pub sink: S,
    pub enabled: u8,
}

impl<S: Sink> Logger<S> {
    pub fn new(sink: S, enabled: u8) -> Logger<S> {
        Logger { sink, enabled }
    }

    pub fn logs_calls(&self) -> bool {
        self.enabled & (1 << Category::Calls as u8) != 0
    }

    pub fn log(&self, status: u32, category: Category, message: &str) {
        if (self.enabled | S::ALWAYS) & (1 << category as u8) == 0 {
            return;
        }
        self.sink.send(status, &c_text(S::CATEGORIES[category as usize].0), message);
    }

    /// The categories a `SetDebugLogging` call names, as bits; none named means
    /// [`DEFAULT_CATEGORIES`].
    pub fn categories(names: &[Option<&str>]) -> Result<u8, String> {
        if names.is_empty() {
            return Ok(DEFAULT_CATEGORIES);
        }
        let mut bits = 0;
        for category in names {
            let name = category.ok_or("a category name is NULL")?;
            bits |= match S::CATEGORIES.iter().position(|(c, _)| *c == name) {
                Some(i) if i == S::CATEGORIES.len() - 1 => ALL_CATEGORIES,
                Some(i) => 1 << i,
                None => {
                    let known: Vec<&str> = S::CATEGORIES.iter().map(|(c, _)| *c).collect();
                    return Err(format!("unknown log category \"{name}\" (known: {})", known.join(", ")));
                }
            };
        }
        Ok(bits)
    }

    /// Switches the named categories on or off.
    pub fn switch(&mut self, on: bool, names: &[Option<&str>]) -> Result<(), String> {
        let bits = Self::categories(names)?;
        if on {
            self.enabled |= bits;
        } else {
            self.enabled &= !bits;
        }
        Ok(())
    }
}
