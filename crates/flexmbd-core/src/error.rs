//! One error type with the context a user needs to act on it.

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The model is invalid: `item` names the beam, body, joint, … and `parameter` the field.
    #[error("model item '{item}', parameter '{parameter}': {message}")]
    Model {
        item: String,
        parameter: String,
        message: String,
    },
    /// The solver options are invalid.
    #[error("solver option '{option}': {message}")]
    Options { option: String, message: String },
    /// The solver could not continue: `message` names the criterion that failed and its value;
    /// `residual` is the last residual norm (NaN where none applies).
    #[error("solver failed at t = {time:.6e} s with step size h = {step:.3e} s: {message}")]
    Solver {
        time: f64,
        step: f64,
        residual: f64,
        message: String,
    },
    /// The run was stopped on request (Ctrl-C).
    #[error("interrupted at t = {time:.6e} s")]
    Interrupted { time: f64 },
}

impl Error {
    pub fn model(item: impl Into<String>, parameter: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Model {
            item: item.into(),
            parameter: parameter.into(),
            message: message.into(),
        }
    }

    pub fn options(option: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Options {
            option: option.into(),
            message: message.into(),
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;
