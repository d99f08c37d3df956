//! Spring–dampers between two markers.

use super::marker::MarkerSpec;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Spring–dampers between two markers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SpringSpec {
    /// Axial spring–damper: force k (L − L₀) + c L̇ along the line between the points;
    /// k [N/m], c [N·s/m], L₀ [m] (initial distance when absent). With `tension_only` it only
    /// pulls: max(0, k (L − L₀) + c L̇) while L > L₀, nothing while slack (a dropper, a cable).
    Translational {
        /// Unique name of the spring.
        name: String,
        /// First end.
        a: MarkerSpec,
        /// Second end.
        b: MarkerSpec,
        /// Stiffness k [N/m].
        #[schemars(extend("unit" = "N/m"))]
        stiffness: f64,
        /// Damping c [N·s/m].
        #[serde(default)]
        #[schemars(extend("unit" = "N·s/m"))]
        damping: f64,
        /// Rest length L₀ [m]; the initial distance when absent.
        #[serde(default)]
        #[schemars(extend("unit" = "m"))]
        rest_length: Option<f64>,
        /// Whether it only pulls, and goes slack when shorter than L₀.
        #[serde(default)]
        tension_only: bool,
    },
    /// Torsional spring–damper: moment k (φ_b − φ_a − φ₀) + c (φ̇_b − φ̇_a);
    /// k [N·m/rad], c [N·m·s/rad], φ₀ [rad] (initial relative angle when absent).
    #[serde(alias = "rotational")]
    Torsion {
        /// Unique name of the spring.
        name: String,
        /// First end.
        a: MarkerSpec,
        /// Second end.
        b: MarkerSpec,
        /// Stiffness k [N·m/rad].
        #[schemars(extend("unit" = "N·m/rad"))]
        stiffness: f64,
        /// Damping c [N·m·s/rad].
        #[serde(default)]
        #[schemars(extend("unit" = "N·m·s/rad"))]
        damping: f64,
        /// Rest angle φ₀ [rad]; the initial relative angle when absent.
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        rest_angle: Option<f64>,
    },
}

impl SpringSpec {
    /// Name of the spring.
    pub fn name(&self) -> &str {
        match self {
            SpringSpec::Translational { name, .. } | SpringSpec::Torsion { name, .. } => name,
        }
    }
}
