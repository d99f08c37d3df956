//! The centre line of a beam as it is drawn: points joined by straight lines, circular arcs and
//! smooth curves through points.

use super::Vector;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One item of a beam's path. Consecutive items are joined by a straight line from the end of one
/// to the start of the next (none where they meet). Where the path's tangent turns at a joint the
/// beam has a corner, kept by a rigid weld; where it does not (a line tangent to an arc, say) the
/// beam runs on smoothly with one node there.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(
    untagged,
    deny_unknown_fields,
    expecting = "it must be a point [x, y] ([x, y, z] in a spatial model), an arc {centre, radius, start_angle, end_angle} or a smooth curve {smooth = [[x, y], …]}"
)]
pub enum PathPoint {
    /// A point [x, y] [m] of the centre line ([x, y, z] in a spatial model).
    Point(#[schemars(extend("unit" = "m"))] Vector),
    /// A circular arc.
    Arc(Arc),
    /// A smooth curve through points.
    Smooth(Smooth),
}

/// The circular arc of radius R about the centre c from the angle θ₀ to θ₁, counter-clockwise
/// where θ₁ > θ₀ and clockwise where θ₁ < θ₀, at most one full turn: the points
/// c + R (cos θ, sin θ).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Arc {
    /// Centre c [m].
    #[schemars(extend("unit" = "m"))]
    pub centre: [f64; 2],
    /// Radius R [m].
    #[schemars(extend("unit" = "m"))]
    pub radius: f64,
    /// Angle θ₀ of the arc's first point from the +x axis [rad].
    #[schemars(extend("unit" = "rad"))]
    pub start_angle: f64,
    /// Angle θ₁ of its last point [rad].
    #[schemars(extend("unit" = "rad"))]
    pub end_angle: f64,
}

/// The C² cubic spline through the points (at least two) in order, x and y cubic in the chord
/// length between them, with not-a-knot ends (the first two and the last two pieces are one
/// cubic each): it approaches a smooth curve through its points as h⁴.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Smooth {
    /// The points the curve passes through [m] ([x, y, z] in a spatial model).
    #[schemars(extend("unit" = "m"))]
    pub smooth: Vec<Vector>,
}
