//! Arguments of the FMI C APIs turned into Rust values, for the `exports` modules of the FMI
//! layers and nothing else.
//!
//! # Safety
//!
//! The exports construct [`In`] and [`Out`] only from pointer arguments of their C functions,
//! which the FMI contract (as the layers' `exports` modules state it) makes NULL or valid: an
//! array argument of length `n > 0` points to `n` valid elements for the duration of the call
//! (writable where the function writes them), a single value argument points to one, a string
//! is NUL-terminated. These are the only places that turn such pointers into references. NULL
//! arrays of non-zero length and NULL values are detected and refused.

use std::borrow::Cow;
use std::ffi::{CStr, c_char};

use ridefmu_core::error::{Error, Result};

/// An input array or value argument of a C API.
#[derive(Clone, Copy)]
pub struct In<T>(pub *const T);

/// An output array or value argument of a C API.
#[derive(Clone, Copy)]
pub struct Out<T>(pub *mut T);

/// Whether there are values, `n > 0`, and `n` values of `T` are no more bytes than a Rust slice
/// may span: one comparison (`n - 1` wraps for 0).
#[inline(always)]
fn some_spannable<T>(n: usize) -> bool {
    n.wrapping_sub(1) < isize::MAX as usize / size_of::<T>().max(1)
}

/// Off the hot path: the message of a refused array argument.
#[cold]
#[inline(never)]
fn bad_array(null: bool, n: usize, what: &str) -> Error {
    Error::Invalid(if null { format!("{what} is NULL but its length is {n}") } else { format!("{what} has an impossible length {n}") })
}

impl<T> In<T> {
    /// The array of `n` values (none for `n == 0`, whatever the pointer), or why it cannot be
    /// one.
    #[inline(always)]
    pub fn slice<'a>(self, n: usize, what: &str) -> Result<&'a [T]> {
        let null = self.0.is_null();
        if n == 0 { Ok(&[]) } else { self.array(n).ok_or_else(|| bad_array(null, n, what)) }
    }

    /// [`In::slice`] without the reason, for a fast path that leaves refusals to the general
    /// one, and NULL and empty arrays too (whatever an empty array's pointer is, it makes no
    /// slice).
    #[inline(always)]
    pub fn array<'a>(self, n: usize) -> Option<&'a [T]> {
        // SAFETY: the module's contract: a non-NULL array argument holds `n` valid elements.
        (!self.0.is_null() && some_spannable::<T>(n)).then(|| unsafe { std::slice::from_raw_parts(self.0, n) })
    }

    pub fn get<'a>(self) -> Option<&'a T> {
        // SAFETY: the module's contract: a non-NULL pointer argument is valid.
        unsafe { self.0.as_ref() }
    }
}

impl<T> Out<T> {
    /// The array of `n` values to write (none for `n == 0`, whatever the pointer), or why it
    /// cannot be one.
    #[inline(always)]
    pub fn slice<'a>(self, n: usize, what: &str) -> Result<&'a mut [T]> {
        let null = self.0.is_null();
        if n == 0 { Ok(&mut []) } else { self.array(n).ok_or_else(|| bad_array(null, n, what)) }
    }

    /// [`Out::slice`] without the reason, for a fast path that leaves refusals to the general
    /// one, and NULL and empty arrays too (whatever an empty array's pointer is, it makes no
    /// slice).
    #[inline(always)]
    pub fn array<'a>(self, n: usize) -> Option<&'a mut [T]> {
        // SAFETY: the module's contract: a non-NULL array argument holds `n` writable elements.
        (!self.0.is_null() && some_spannable::<T>(n)).then(|| unsafe { std::slice::from_raw_parts_mut(self.0, n) })
    }

    pub fn get<'a>(self, what: &str) -> Result<&'a mut T> {
        self.value().ok_or_else(|| Error::Invalid(format!("{what} is NULL")))
    }

    /// [`Out::get`] without the reason, for a fast path that leaves refusals to the general one.
    pub fn value<'a>(self) -> Option<&'a mut T> {
        // SAFETY: the module's contract: a non-NULL pointer argument is valid and writable.
        unsafe { self.0.as_mut() }
    }
}

/// A C string argument; `None` for NULL.
pub fn text<'a>(s: *const c_char) -> Option<Cow<'a, str>> {
    // SAFETY: the module's contract: a non-NULL string is NUL-terminated.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy())
}

/// C string arguments (an array of `n` of them, each possibly NULL), as the layers pass them on.
pub fn texts<'a>(strings: *const *const c_char, n: usize, what: &str) -> Result<Vec<Option<Cow<'a, str>>>> {
    Ok(In(strings).slice(n, what)?.iter().map(|&s| text(s)).collect())
}

/// What a caught panic said, for the log.
pub fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    panic.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| panic.downcast_ref::<String>().cloned()).unwrap_or_default()
}
