//! Solvers: static equilibrium, generalized-α time integration (fixed or error-controlled
//! steps) and modal analysis, on the linear algebra of [`crate::linalg`].

mod corotation;
pub mod generalized_alpha;
pub mod modal;
mod newton_failure;
pub mod options;
pub mod quality;
mod recorder;
pub mod results;
mod simulate;
pub mod spikes;
pub mod start_up;
pub mod static_equilibrium;
mod step_control;

pub use modal::{modal_analysis, ModalResult};
pub use options::{DynamicOptions, NewtonOptions, StaticOptions};
pub use results::{Rejection, RejectionCause, Results, SolverStats};
pub use simulate::{check_run, simulate, simulate_from, Start};
pub use static_equilibrium::{solve_static, StaticSolution};
