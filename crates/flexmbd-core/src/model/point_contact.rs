//! A point of a body pressing a beam where it runs along it: a pantograph's head on a contact wire.

use super::marker::MarkerSpec;
use crate::time_function::TimeFunction;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A point p pressing a beam at the beam's point r(s) at reference arc length s(t), the point under
/// it as it runs along the beam. While the penetration δ = offset − (r(s) − p)·d is positive the
/// force F = max(0, kδ + cδ̇) [N] pushes the beam along the unit direction d and the point against
/// it; apart, nothing (a loss of contact).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PointContactSpec {
    /// Unique name of the contact (a contact sensor names it).
    pub name: String,
    /// The pressing point.
    pub at: MarkerSpec,
    /// Name of the beam pressed.
    pub beam: String,
    /// Reference arc length s(t) [m] of the beam's point under the pressing point.
    #[schemars(extend("unit" = "m"))]
    pub position: TimeFunction,
    /// Contact stiffness k [N/m].
    #[schemars(extend("unit" = "N/m"))]
    pub stiffness: f64,
    /// Contact damping c [N·s/m], while pressing.
    #[serde(default)]
    #[schemars(extend("unit" = "N·s/m"))]
    pub damping: f64,
    /// Distance from the beam's centre line to the surface pressed [m] (None: the section's
    /// outer fibre, max(y_top, −y_bottom)).
    #[serde(default)]
    #[schemars(extend("unit" = "m"))]
    pub offset: Option<f64>,
    /// Unit direction d the point pushes the beam in (default upwards, [0, 1]).
    #[serde(default = "upwards")]
    #[schemars(extend("unit" = "1"))]
    pub direction: [f64; 2],
}

fn upwards() -> [f64; 2] {
    [0.0, 1.0]
}
