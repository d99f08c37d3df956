//! Memory a model and a run need, estimated before anything is allocated, so that a size that
//! cannot fit is refused with the estimate instead of exhausting the machine part-way.

use crate::error::{Error, Result};

/// Peak memory of a simulation per beam element [bytes]: element data, the sparse iteration
/// matrix and its LU factors (measured: 3.0 kB after assembly, 5.5 kB during a run, at 2·10⁵
/// elements), rounded up.
pub const BYTES_PER_ELEMENT: f64 = 6.0e3;

/// Bytes of memory the operating system can still give (Linux `MemAvailable`), if known.
pub fn available() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024.0)
}

/// Refuses `bytes` of memory for `what` when more than the machine has available; `item` and
/// `parameter` name what to change.
pub fn check(item: &str, parameter: &str, what: &str, bytes: f64) -> Result<()> {
    match available() {
        Some(free) if bytes > free => Err(Error::model(
            item,
            parameter,
            format!(
                "{what} would need about {} of memory, more than the {} available",
                human(bytes),
                human(free)
            ),
        )),
        _ => Ok(()),
    }
}

/// Refuses a model of `elements` beam elements that cannot fit in memory.
pub fn check_elements(item: &str, elements: f64) -> Result<()> {
    check(
        item,
        "elements",
        &format!("{elements:.0} elements (about {BYTES_PER_ELEMENT:.0} bytes each)"),
        elements * BYTES_PER_ELEMENT,
    )
}

/// Refuses a run whose outputs cannot be held in memory: `outputs` rows of `values_per_row`
/// numbers, kept by the solver and once more when handed over.
pub fn check_outputs(outputs: f64, values_per_row: usize) -> Result<()> {
    let bytes = 2.0 * 8.0 * outputs * values_per_row as f64;
    match available() {
        Some(free) if bytes > free => Err(Error::options(
            "output_interval",
            format!(
                "{outputs:.0} outputs of {values_per_row} values would need about {} of memory, more than the {} available; raise output_interval, shorten t_end or record_state = false",
                human(bytes),
                human(free)
            ),
        )),
        _ => Ok(()),
    }
}

/// A byte count with a binary unit.
fn human(bytes: f64) -> String {
    let units = ["bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut value = bytes;
    let mut k = 0;
    while value >= 1024.0 && k + 1 < units.len() {
        value /= 1024.0;
        k += 1;
    }
    format!("{value:.1} {}", units[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hundred_million_elements_are_refused_with_the_estimate() {
        if available().is_none() {
            return; // not knowable on this system: nothing is refused
        }
        let e = check_elements("beam 'wire'", 1e8).unwrap_err().to_string();
        assert!(e.contains("558.8 GiB"), "{e}");
        assert!(check_elements("beam 'wire'", 1e3).is_ok());
    }

    #[test]
    fn byte_counts_read_in_binary_units() {
        assert_eq!(human(512.0), "512.0 bytes");
        assert_eq!(human(6.0e11), "558.8 GiB");
        assert_eq!(human(3.0 * 1024f64.powi(4)), "3.0 TiB");
    }
}
