//! One error type with the context a user needs to act on it.

use thiserror::Error;

/// Errors of model checking, option checking and solving.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The model is invalid: `item` names the beam, body, joint, … and `parameter` the field.
    #[error("model item '{item}', parameter '{parameter}': {message}")]
    Model {
        /// Name of the offending model item.
        item: String,
        /// Name of the offending field of the item.
        parameter: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// The solver options are invalid.
    #[error("solver option '{option}': {message}")]
    Options {
        /// Name of the offending option.
        option: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// The solver could not continue: `message` names the criterion that failed and its value;
    /// `residual` is the last residual norm (NaN where none applies).
    #[error("solver failed at t = {time:.6e} s{}: {message}", step.map_or_else(String::new, |h| format!(" with step size h = {h:.3e} s")))]
    Solver {
        /// Time t at which the solver failed [s].
        time: f64,
        /// Step size h of the failed step [s] (None for a static or modal solution).
        step: Option<f64>,
        /// Last residual norm (NaN where none applies).
        residual: f64,
        /// The criterion that failed and its value.
        message: String,
    },
    /// The run was stopped on request (Ctrl-C).
    #[error("interrupted at t = {time:.6e} s")]
    Interrupted {
        /// Time t reached when the run stopped [s].
        time: f64,
    },
}

impl Error {
    /// A [`Error::Model`] for field `parameter` of model item `item`.
    pub fn model(item: impl Into<String>, parameter: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Model {
            item: item.into(),
            parameter: parameter.into(),
            message: message.into(),
        }
    }

    /// A [`Error::Options`] for solver option `option`.
    pub fn options(option: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Options {
            option: option.into(),
            message: message.into(),
        }
    }
}

/// Result with the crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
