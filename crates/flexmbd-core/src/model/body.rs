//! Rigid bodies.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A planar rigid body with coordinates [x, y, θ] of its centre of mass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RigidBodySpec {
    /// Unique name of the body.
    pub name: String,
    /// Mass m [kg].
    #[schemars(extend("unit" = "kg"))]
    pub mass: f64,
    /// Moment of inertia about the centre of mass J [kg·m²], ≥ 0 (zero only for a body that
    /// cannot turn).
    #[serde(default)]
    #[schemars(extend("unit" = "kg·m²"))]
    pub inertia: f64,
    /// Centre of mass [m].
    #[schemars(extend("unit" = "m"))]
    pub position: [f64; 2],
    /// Orientation θ [rad].
    #[serde(default)]
    #[schemars(extend("unit" = "rad"))]
    pub angle: f64,
    /// Initial velocity [m/s, m/s, rad/s].
    #[serde(default)]
    #[schemars(extend("unit" = ["m/s", "m/s", "rad/s"]))]
    pub velocity: [f64; 3],
}
