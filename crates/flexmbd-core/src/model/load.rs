//! External loads.

use super::marker::MarkerSpec;
use super::{AxialVector, Vector};
use crate::time_function::TimeFunction;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An external load; its magnitude is multiplied by `function`(t).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LoadSpec {
    /// Point force [N] at a marker: in the global frame, or with `follower` in the marker's
    /// frame (for a beam: x along the tangent, y along the left normal).
    Force {
        /// Unique name of the load.
        name: String,
        /// Point of application.
        at: MarkerSpec,
        /// Force F₀ [N], scaled by `function`.
        #[schemars(extend("unit" = "N"))]
        force: Vector,
        /// Whether F₀ is given in the marker's frame and turns with it.
        #[serde(default)]
        follower: bool,
        /// Time scale factor f(t) [1].
        #[serde(default)]
        #[schemars(extend("unit" = "1"))]
        function: TimeFunction,
    },
    /// Point moment about e_z [N·m] at a marker (work-conjugate to the marker's rotation).
    Moment {
        /// Unique name of the load.
        name: String,
        /// Point of application.
        at: MarkerSpec,
        /// Moment M₀ [N·m], scaled by `function`: about e_z, or in a spatial model [Mx, My, Mz]
        /// (on a rigid body; global frame, or the marker's with `follower`).
        #[schemars(extend("unit" = "N·m"))]
        moment: AxialVector,
        /// Whether M₀ is given in the marker's frame and turns with it (the same in a plane,
        /// where the moment is about e_z either way).
        #[serde(default)]
        follower: bool,
        /// Time scale factor f(t) [1].
        #[serde(default)]
        #[schemars(extend("unit" = "1"))]
        function: TimeFunction,
    },
    /// A force [N] (global frame) that moves along a beam: applied at the centre-line point of
    /// reference arc length s(t) = `position`(t), off the beam while s(t) lies outside [0, L] —
    /// an axle crossing a bridge, a pantograph along a wire.
    MovingForce {
        /// Unique name of the load.
        name: String,
        /// Name of the beam it moves along.
        beam: String,
        /// Arc length s(t) [m] of the point of application.
        #[schemars(extend("unit" = "m"))]
        position: TimeFunction,
        /// Force F₀ [N], global frame, scaled by `function`.
        #[schemars(extend("unit" = "N"))]
        force: [f64; 2],
        /// Time scale factor f(t) [1].
        #[serde(default)]
        #[schemars(extend("unit" = "1"))]
        function: TimeFunction,
    },
    /// Uniform load along a whole beam [N/m] per unit reference length, global frame.
    Distributed {
        /// Unique name of the load.
        name: String,
        /// Name of the loaded beam.
        beam: String,
        /// Load w₀ per unit reference length [N/m], global frame, scaled by `function`.
        #[schemars(extend("unit" = "N/m"))]
        load: Vector,
        /// Time scale factor f(t) [1].
        #[serde(default)]
        #[schemars(extend("unit" = "1"))]
        function: TimeFunction,
    },
}

impl LoadSpec {
    /// Name of the load.
    pub fn name(&self) -> &str {
        match self {
            LoadSpec::Force { name, .. }
            | LoadSpec::Moment { name, .. }
            | LoadSpec::MovingForce { name, .. }
            | LoadSpec::Distributed { name, .. } => name,
        }
    }
}
