//! Solvers: static equilibrium, generalized-α time integration and modal analysis, on the
//! sparse linear algebra of [`crate::linalg`].

pub mod generalized_alpha;
pub mod modal;
mod newton_failure;
pub mod options;
pub mod quality;
mod recorder;
pub mod results;
pub mod static_equilibrium;

pub use generalized_alpha::{check_run, simulate};
pub use modal::{modal_analysis, ModalResult};
pub use options::{DynamicOptions, NewtonOptions, StaticOptions};
pub use results::{Results, SolverStats};
pub use static_equilibrium::{solve_static, StaticSolution};
