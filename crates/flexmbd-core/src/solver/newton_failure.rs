//! Why a Newton iteration of a time step failed, named with the criterion and its value for the
//! solver's error message.

/// The criterion a Newton iteration failed on.
#[derive(Clone, Copy, Debug, Default)]
pub(super) enum NewtonFailure {
    #[default]
    None,
    /// The residual became NaN or infinite.
    NotFinite,
    /// The iteration matrix could not be factorized.
    Singular,
    /// The scaled correction grew with a current iteration matrix.
    Diverged { error: f64, rate: f64 },
    /// The corrections stayed above the tolerance (estimated remaining error, must be ≤ 0.1).
    Increments { error: f64, rate: f64 },
    /// The corrections were small but a constraint residual stayed above its tolerance [m].
    Constraints { residual: f64, tolerance: f64 },
}

impl std::fmt::Display for NewtonFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NewtonFailure::None => write!(f, "no failure"),
            NewtonFailure::NotFinite => write!(f, "the residual became NaN or infinite"),
            NewtonFailure::Singular => write!(f, "the iteration matrix is singular"),
            NewtonFailure::Diverged { error, rate } => write!(
                f,
                "the iteration diverged: the correction grew by a factor {rate:.3} per iteration to {error:.3e} times the tolerance with a current iteration matrix"
            ),
            NewtonFailure::Increments { error, rate } => write!(
                f,
                "the last correction was {error:.3e} times the tolerance (relative_tolerance·|q| + absolute_tolerance), contracting by a factor {rate:.3} per iteration, not small enough to accept"
            ),
            NewtonFailure::Constraints { residual, tolerance } => write!(
                f,
                "the corrections converged but a constraint residual stayed at {residual:.3e}, above constraint_tolerance = {tolerance:.3e}"
            ),
        }
    }
}
