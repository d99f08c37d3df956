//! Errors reported for invalid input.

use std::fmt;

/// Invalid input to any function of this crate.
#[derive(Debug, Clone, PartialEq)]
pub enum FatigueError {
    /// A sample of a signal is NaN or infinite; `index` counts from the first sample ever given.
    NonFiniteSample {
        /// Position of the sample in the signal.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A sample is finite but so large that ranges or means of the signal would overflow: its
    /// magnitude exceeds [`MAX_SAMPLE`](crate::rainflow::MAX_SAMPLE).
    SampleTooLarge {
        /// Position of the sample in the signal.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A parameter lies outside its domain.
    InvalidParameter {
        /// Name of the parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The domain it must lie in.
        expected: &'static str,
    },
    /// The mean stress of a cycle reaches the strength of a mean-stress correction: the part fails
    /// statically, and the correction has no finite value.
    StaticFailure {
        /// The correction, e.g. "Goodman".
        correction: &'static str,
        /// The mean stress of the cycle (Pa).
        mean: f64,
        /// Name of the limiting strength, e.g. "ultimate strength".
        strength_name: &'static str,
        /// The limiting strength (Pa).
        strength: f64,
    },
    /// A result does not fit in an f64: the inputs lie far outside any physical range.
    Overflow {
        /// What overflowed, with the inputs that led to it.
        quantity: String,
    },
    /// An S–N curve needs at least one slope and exactly one knee fewer than slopes.
    SegmentCount {
        /// Number of slopes given.
        slopes: usize,
        /// Number of knees given.
        knees: usize,
    },
}

impl fmt::Display for FatigueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteSample { index, value } => {
                write!(f, "sample {index} of the signal is not finite ({value})")
            }
            Self::SampleTooLarge { index, value } => write!(
                f,
                "sample {index} of the signal is {value:e}, beyond ±{:.3e}: the ranges and means of such \
                 samples overflow a 64-bit float",
                crate::rainflow::MAX_SAMPLE
            ),
            Self::InvalidParameter { name, value, expected } => {
                write!(f, "invalid {name} = {value}: expected {expected}")
            }
            Self::StaticFailure {
                correction,
                mean,
                strength_name,
                strength,
            } => write!(
                f,
                "mean stress {mean:e} Pa is at or above the {strength_name} {strength:e} Pa: the part fails \
                 statically, and the {correction} correction needs a mean stress below the {strength_name}"
            ),
            Self::Overflow { quantity } => {
                write!(
                    f,
                    "the {quantity} overflows a 64-bit float: the inputs lie far outside any physical range"
                )
            }
            Self::SegmentCount { slopes, knees } => write!(
                f,
                "an S-N curve needs at least one slope and one knee fewer than slopes \
                 (got {slopes} slopes and {knees} knees)"
            ),
        }
    }
}

impl std::error::Error for FatigueError {}

/// `Ok(value)` if `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, FatigueError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FatigueError::InvalidParameter {
            name,
            value,
            expected: "a finite value > 0",
        })
    }
}

/// `Ok(value)` if `value` is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, FatigueError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(FatigueError::InvalidParameter {
            name,
            value,
            expected: "a finite value >= 0",
        })
    }
}
