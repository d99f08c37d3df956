//! Scalar functions of time f(t) that scale loads and prescribe motion, with f′ and f″, and their
//! exact integrals (a motor's angle from its angular velocity).

mod expression;

use crate::spline;

pub use expression::{Expression, Jet, ParseError};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::sync::{Arc, OnceLock};

/// What a time function computes once from its parameters (a parsed expression, a spline's
/// moments) and keeps; plain data compare and serialize without it.
#[derive(Clone, Debug)]
pub struct Prepared<T>(OnceLock<T>);

impl<T> Default for Prepared<T> {
    fn default() -> Self {
        Prepared(OnceLock::new())
    }
}

impl<T> PartialEq for Prepared<T> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl<T> Prepared<T> {
    fn get(&self, make: impl FnOnce() -> T) -> &T {
        self.0.get_or_init(make)
    }
}

/// A function of time supplied by the caller (a Python callable): t ↦ (f, f′, f″).
#[derive(Clone)]
pub struct ExternalFunction(pub Arc<dyn Fn(f64) -> (f64, f64, f64) + Send + Sync>);

impl std::fmt::Debug for ExternalFunction {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ExternalFunction")
    }
}

/// A scalar function of time t [s]; its unit is that of what it scales or prescribes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TimeFunction {
    /// f(t) = value.
    Constant {
        /// The constant value.
        #[serde(default = "one")]
        value: f64,
    },
    /// f(t) = offset + slope · t, for all t (a drive at constant speed: θ = ω t).
    Linear {
        /// Rate of change df/dt [unit/s].
        slope: f64,
        /// Value at t = 0.
        #[serde(default)]
        offset: f64,
    },
    /// f(t) = initial + ∫₀ᵗ rate(τ) dτ, integrated exactly: a motor's angle (or a position) that
    /// follows a prescribed angular (or linear) velocity. `rate` is not itself an integral.
    Integral {
        /// The rate f′(t), e.g. an angular velocity [rad/s].
        rate: Box<TimeFunction>,
        /// Value at t = 0.
        #[serde(default)]
        initial: f64,
    },
    /// Linear from `start_value` at `start_time` to `end_value` at `end_time`, constant outside.
    Ramp {
        /// Time at which the ramp starts [s].
        #[schemars(extend("unit" = "s"))]
        start_time: f64,
        /// Time at which the ramp ends [s], after `start_time`.
        #[schemars(extend("unit" = "s"))]
        end_time: f64,
        /// Value up to `start_time`.
        #[serde(default)]
        start_value: f64,
        /// Value from `end_time` on.
        #[serde(default = "one")]
        end_value: f64,
    },
    /// f(t) = offset + amplitude · sin(2π frequency t + phase); frequency in Hz, phase in rad.
    Harmonic {
        /// Amplitude of the sine.
        amplitude: f64,
        /// Frequency [Hz].
        #[schemars(extend("unit" = "Hz"))]
        frequency: f64,
        /// Phase at t = 0 [rad].
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        phase: f64,
        /// Constant offset (mean value).
        #[serde(default)]
        offset: f64,
    },
    /// An expression in t (see [`Expression`]), e.g. `"6*t - 45"` or
    /// `"if(t < 0.2, 375*t^2, 150*t - 15)"`, with exact f′ and f″.
    Expression {
        /// The expression.
        text: String,
        /// Parsed when first evaluated.
        #[serde(skip)]
        parsed: Prepared<Result<Expression, ParseError>>,
    },
    /// The C² cubic spline through (times[i], values[i]) with zero end slopes, constant beyond
    /// the ends (see [`crate::spline`]): measured or tabulated data with finite second derivatives.
    Spline {
        /// Sample times [s], strictly increasing, at least two.
        #[schemars(extend("unit" = "s"))]
        times: Vec<f64>,
        /// Values at `times`, one per time.
        values: Vec<f64>,
        /// The second derivatives at the samples, computed when first evaluated.
        #[serde(skip)]
        moments: Prepared<Vec<f64>>,
    },
    /// The caller's function number `index` (a Python callable), evaluated wherever it is used:
    /// a model description names it, and [`TimeFunction::bind`] gives it its function.
    Callable {
        /// Which of the caller's functions.
        index: usize,
        /// The function, once bound.
        #[serde(skip)]
        bound: Prepared<ExternalFunction>,
    },
    /// Piecewise linear through (times[i], values[i]), constant beyond the ends.
    Tabulated {
        /// Sample times [s], strictly increasing.
        #[schemars(extend("unit" = "s"))]
        times: Vec<f64>,
        /// Values at `times`, one per time.
        values: Vec<f64>,
    },
}

/// The default of a factor: 1.
fn one() -> f64 {
    1.0
}

impl Default for TimeFunction {
    fn default() -> Self {
        TimeFunction::Constant { value: 1.0 }
    }
}

impl TimeFunction {
    /// (f(t), f′(t), f″(t)); at a kink the right-hand derivative is returned.
    pub fn evaluate(&self, t: f64) -> (f64, f64, f64) {
        match self {
            TimeFunction::Constant { value } => (*value, 0.0, 0.0),
            TimeFunction::Linear { slope, offset } => (offset + slope * t, *slope, 0.0),
            TimeFunction::Expression { text, parsed } => match parsed.get(|| Expression::parse(text)) {
                Ok(e) => {
                    let j = e.evaluate(t);
                    (j.value, j.first, j.second)
                }
                Err(_) => (f64::NAN, f64::NAN, f64::NAN), // refused by validate
            },
            TimeFunction::Spline { times, values, moments } => {
                let m = moments.get(|| spline::moments(times, values, spline::Ends::Flat));
                let j = spline::evaluate(times, values, m, t);
                (j.value, j.first, j.second)
            }
            TimeFunction::Integral { rate, initial } => {
                let (f, df, _) = rate.evaluate(t);
                let integral = |t| rate.antiderivative(t).unwrap_or(f64::NAN); // refused by validate
                (initial + (integral(t) - integral(0.0)), f, df)
            }
            TimeFunction::Callable { bound, .. } => match bound.0.get() {
                Some(f) => (f.0)(t),
                None => (f64::NAN, f64::NAN, f64::NAN), // refused by validate
            },
            TimeFunction::Ramp {
                start_time,
                end_time,
                start_value,
                end_value,
            } => {
                if t < *start_time {
                    (*start_value, 0.0, 0.0)
                } else if t >= *end_time {
                    (*end_value, 0.0, 0.0)
                } else {
                    let slope = (end_value - start_value) / (end_time - start_time);
                    (start_value + slope * (t - start_time), slope, 0.0)
                }
            }
            TimeFunction::Harmonic {
                amplitude,
                frequency,
                phase,
                offset,
            } => {
                let w = 2.0 * std::f64::consts::PI * frequency;
                let (s, c) = (w * t + phase).sin_cos();
                (offset + amplitude * s, amplitude * w * c, -amplitude * w * w * s)
            }
            TimeFunction::Tabulated { times, values } => {
                let n = times.len();
                if t <= times[0] {
                    return (values[0], 0.0, 0.0);
                }
                if t >= times[n - 1] {
                    return (values[n - 1], 0.0, 0.0);
                }
                let i = times.partition_point(|&ti| ti <= t) - 1;
                let slope = (values[i + 1] - values[i]) / (times[i + 1] - times[i]);
                (values[i] + slope * (t - times[i]), slope, 0.0)
            }
        }
    }

    /// Binds every callable in this function to `functions[index]`; the index must exist.
    pub fn bind(&self, functions: &[ExternalFunction]) -> Result<(), String> {
        match self {
            TimeFunction::Callable { index, bound } => {
                let f = functions.get(*index).ok_or_else(|| {
                    format!(
                        "callable time function {index} does not exist ({} given)",
                        functions.len()
                    )
                })?;
                let _ = bound.0.set(f.clone());
                Ok(())
            }
            TimeFunction::Integral { rate, .. } => rate.bind(functions),
            _ => Ok(()),
        }
    }

    /// f(t).
    pub fn value(&self, t: f64) -> f64 {
        self.evaluate(t).0
    }

    /// An antiderivative G(t) with G′ = f, continuous in t (piecewise functions are integrated
    /// piece by piece, constant extensions included); None for the functions without a closed-form
    /// integral (integrals, expressions, splines, callables), which an integral's rate cannot be.
    fn antiderivative(&self, t: f64) -> Option<f64> {
        Some(match self {
            TimeFunction::Constant { value } => value * t,
            TimeFunction::Linear { slope, offset } => offset * t + 0.5 * slope * t * t,
            TimeFunction::Integral { .. }
            | TimeFunction::Expression { .. }
            | TimeFunction::Spline { .. }
            | TimeFunction::Callable { .. } => return None,
            TimeFunction::Ramp {
                start_time,
                end_time,
                start_value,
                end_value,
            } => {
                let slope = (end_value - start_value) / (end_time - start_time);
                let ramp = |u: f64| start_value * u + 0.5 * slope * u * u; // ∫ from start_time, u = τ − start_time
                if t < *start_time {
                    start_value * (t - start_time)
                } else if t < *end_time {
                    ramp(t - start_time)
                } else {
                    ramp(end_time - start_time) + end_value * (t - end_time)
                }
            }
            TimeFunction::Harmonic {
                amplitude,
                frequency,
                phase,
                offset,
            } => {
                let w = 2.0 * std::f64::consts::PI * frequency;
                if w == 0.0 {
                    (offset + amplitude * phase.sin()) * t
                } else {
                    offset * t - amplitude / w * (w * t + phase).cos()
                }
            }
            TimeFunction::Tabulated { times, values } => {
                // G(times[0]) = 0; trapezoids up to the segment of t, then the part of that segment
                let n = times.len();
                if t <= times[0] {
                    return Some(values[0] * (t - times[0]));
                }
                let mut area = 0.0;
                for i in 0..n - 1 {
                    let (t0, t1, v0, v1) = (times[i], times[i + 1], values[i], values[i + 1]);
                    if t < t1 {
                        let slope = (v1 - v0) / (t1 - t0);
                        return Some(area + v0 * (t - t0) + 0.5 * slope * (t - t0) * (t - t0));
                    }
                    area += 0.5 * (v0 + v1) * (t1 - t0);
                }
                area + values[n - 1] * (t - times[n - 1])
            }
        })
    }

    /// Checks the parameters; the message says what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        let finite = |fields: &[(&str, f64)]| match fields.iter().find(|(_, v)| !v.is_finite()) {
            Some((name, v)) => Err(format!("{name} = {v} must be a finite number")),
            None => Ok(()),
        };
        match self {
            TimeFunction::Constant { value } => finite(&[("value", *value)]),
            TimeFunction::Linear { slope, offset } => finite(&[("slope", *slope), ("offset", *offset)]),
            TimeFunction::Integral { rate, initial } => {
                finite(&[("initial", *initial)])?;
                if rate.antiderivative(0.0).is_none() {
                    return Err("rate must be a constant, linear, ramp, harmonic or tabulated function, whose integral is exact (not an integral, expression, spline or callable)".into());
                }
                rate.validate().map_err(|e| format!("rate: {e}"))
            }
            TimeFunction::Ramp {
                start_time,
                end_time,
                start_value,
                end_value,
            } => {
                finite(&[
                    ("start_time", *start_time),
                    ("end_time", *end_time),
                    ("start_value", *start_value),
                    ("end_value", *end_value),
                ])?;
                if end_time <= start_time {
                    return Err(format!(
                        "end_time = {end_time} must be greater than start_time = {start_time}"
                    ));
                }
                Ok(())
            }
            TimeFunction::Harmonic {
                amplitude,
                frequency,
                phase,
                offset,
            } => finite(&[
                ("amplitude", *amplitude),
                ("frequency", *frequency),
                ("phase", *phase),
                ("offset", *offset),
            ]),
            TimeFunction::Expression { text, parsed } => match parsed.get(|| Expression::parse(text)) {
                Ok(_) => Ok(()),
                Err(e) => Err(format!("expression '{text}': {e}")),
            },
            TimeFunction::Spline { times, values, .. } => {
                if times.len() < 2 {
                    return Err(format!("a spline needs at least two samples, got {}", times.len()));
                }
                TimeFunction::Tabulated {
                    times: times.clone(),
                    values: values.clone(),
                }
                .validate()
            }
            TimeFunction::Callable { index, bound } => match bound.0.get() {
                Some(_) => Ok(()),
                None => Err(format!("callable time function {index} has no function bound to it")),
            },
            TimeFunction::Tabulated { times, values } => {
                if times.is_empty() || times.len() != values.len() {
                    return Err(format!(
                        "times ({}) and values ({}) must be non-empty and of equal length",
                        times.len(),
                        values.len()
                    ));
                }
                for (i, (&t, &v)) in times.iter().zip(values).enumerate() {
                    finite(&[(&format!("times[{i}]"), t), (&format!("values[{i}]"), v)])?;
                }
                if times.windows(2).any(|w| w[1] <= w[0]) {
                    return Err("times must be strictly increasing".into());
                }
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests;
