//! The command-line tools on top of the library.

pub mod args;
pub mod bench;
pub mod compare;
pub mod harmonic;
pub mod modes;
pub mod plot;
pub mod random;
pub mod report;
pub mod ride;
pub mod simulate;
pub mod sweep;
pub mod table;

/// Scientific notation with a signed two-digit exponent, as engineers read it: `1.035e+00`.
pub fn sci(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$e}");
    match s.split_once('e') {
        Some((mantissa, exponent)) => {
            let e: i32 = exponent.parse().unwrap_or(0);
            format!("{mantissa}e{}{:02}", if e < 0 { '-' } else { '+' }, e.abs())
        }
        None => s,
    }
}
