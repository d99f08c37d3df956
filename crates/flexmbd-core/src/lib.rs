//! flexmbd-core: planar flexible multibody dynamics with the absolute nodal coordinate
//! formulation (ANCF). All quantities are SI (m, kg, s, N, Pa, rad).

#![warn(missing_docs)]
// Index loops over element and constraint coordinates mirror the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod catenary;
pub mod composite;
pub mod element;
pub mod error;
pub mod geometry;
pub mod linalg;
pub mod math;
pub mod memory;
pub mod model;
pub mod pantograph;
pub mod solver;
pub mod spline;
pub mod system;
pub mod time_function;

pub use error::{Error, Result};
