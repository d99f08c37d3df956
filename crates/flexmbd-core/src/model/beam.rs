//! Flexible beams: their path, stress-free shape and initial velocity.

use super::path::PathPoint;
use super::section::SectionSpec;
use super::{AxialVector, Vector};
use crate::element::ancf_beam_2d::{AxialStrain, BeamIntegration, CurvatureMeasure};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A flexible beam along a path of points, arcs and smooth curves, meshed with planar ANCF
/// elements.
///
/// The beam starts along its path `points`. Collinear straight lines are merged; each straight
/// line, arc or smooth curve (segment) gets `elements` × its share of the length elements
/// (rounded, at least one; the longest takes the remainder), with its nodes on the curve and the
/// nodal slopes along its tangent. Where the path runs on smoothly the segments share a node;
/// at a corner they are welded rigidly (a corner keeps its angle). The stress-free shape is the
/// start shape unless `reference_shape` says otherwise. Markers address a beam point by its arc
/// length s along the path from its first point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    /// Unique name of the beam.
    pub name: String,
    /// The centre line the beam starts along: points [m], arcs and smooth curves, in order.
    pub points: Vec<PathPoint>,
    /// The mesh: a number of elements for the whole beam, shared over its segments by length (at
    /// least one each), or one count per segment of the path in order, collinear lines not merged
    /// (a graded mesh: finer where the stress changes fast).
    pub elements: Elements,
    /// Name of the material (shown in reports; E and ρ are the beam's own fields).
    #[serde(default)]
    pub material: Option<String>,
    /// Young's modulus E [Pa].
    #[schemars(extend("unit" = "Pa"))]
    pub youngs_modulus: f64,
    /// Density ρ [kg/m³].
    #[schemars(extend("unit" = "kg/m³"))]
    pub density: f64,
    /// The cross-section.
    pub section: SectionSpec,
    /// Stiffness-proportional damping β [s] (Kelvin–Voigt, σ_d = β E ε̇).
    #[serde(default)]
    #[schemars(extend("unit" = "s"))]
    pub damping_beta: f64,
    /// Axial strain measure of the elements.
    #[serde(default)]
    pub axial_strain: AxialStrain,
    /// Curvature measure of the elements' bending energy.
    #[serde(default)]
    pub curvature: CurvatureMeasure,
    /// Gauss points of the axial and bending terms.
    #[serde(default)]
    pub integration: BeamIntegration,
    /// Initial velocity of the nodes (None: at rest).
    #[serde(default)]
    pub velocity: Option<BeamVelocity>,
    /// Axial strain of the mesh's shape relative to the beam's natural (stress-free) length [1]:
    /// a tensioned wire or belt (positive), in the element's strain measure.
    #[serde(default)]
    #[schemars(extend("unit" = "1"))]
    pub prestrain: f64,
    /// The beam's natural length L₀ [m] instead of `prestrain`: the mesh of length L is stretched
    /// by L/L₀, whose strain (in the element's measure) is the pre-strain.
    #[serde(default)]
    #[schemars(extend("unit" = "m"))]
    pub natural_length: Option<f64>,
    /// The beam's stress-free shape: its start shape, straight, or another path of the same
    /// length. A start shape that differs from it carries the strain and stress it implies from
    /// the first output on.
    #[serde(default)]
    pub reference_shape: ReferenceShape,
    /// The coordinates (x, y, ∂x/∂s, ∂y/∂s) [m, m, 1, 1] each node starts at, one row per node in
    /// the order of the mesh (None: the path's nodes): a part that starts deformed, as in an
    /// equilibrium found before. The path still gives the stress-free shape (with `reference_shape`
    /// and the pre-strain) and the arc lengths.
    #[serde(default)]
    #[schemars(extend("unit" = "m"))]
    pub node_coordinates: Option<Vec<[f64; 4]>>,
    /// Masses lumped at points of the centre line: clamps, fittings, the ends of droppers. Each adds
    /// m SᵀS to its element's mass matrix and its weight m g, and the section forces jump by its
    /// inertia and weight there.
    #[serde(default)]
    pub point_masses: Vec<PointMass>,
}

/// A mass lumped at a point of a beam's centre line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PointMass {
    /// Arc length s of the point along the beam's path [m].
    #[schemars(extend("unit" = "m"))]
    pub arc_length: f64,
    /// Mass m [kg].
    #[schemars(extend("unit" = "kg"))]
    pub mass: f64,
}

/// How many elements a beam is meshed with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(
    untagged,
    expecting = "it must be a whole number of elements, or a list of them, one per segment"
)]
pub enum Elements {
    /// Elements along the whole beam, shared over its segments by length.
    Total(usize),
    /// Elements of each segment (line, arc or smooth curve) of the path, in order.
    PerSegment(Vec<usize>),
}

impl Elements {
    /// Elements along the whole beam.
    pub fn total(&self) -> f64 {
        match self {
            Elements::Total(n) => *n as f64,
            Elements::PerSegment(counts) => counts.iter().map(|&n| n as f64).sum(),
        }
    }
}

impl From<usize> for Elements {
    fn from(n: usize) -> Self {
        Elements::Total(n)
    }
}

/// A beam's stress-free (reference) shape, element by element at the same arc lengths as the
/// start shape: bending and stretching are measured from it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(
    untagged,
    expecting = "it must be \"start\", \"straight\" or a path of points, arcs and smooth curves"
)]
pub enum ReferenceShape {
    /// A named shape.
    Named(NamedShape),
    /// A path as the beam's `points` (points [m], arcs, smooth curves), as long as the start path;
    /// its corners must be the start path's, with the same angles.
    Path(Vec<PathPoint>),
}

impl Default for ReferenceShape {
    fn default() -> Self {
        ReferenceShape::Named(NamedShape::Start)
    }
}

/// The stress-free shapes that have a name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum NamedShape {
    /// The start shape: a beam is stress-free as drawn.
    Start,
    /// The path's arc length laid straight: a straight strip, cable or wire bent into its start
    /// shape.
    Straight,
}

/// Initial velocity of a beam's nodes. The start-up projects every velocity onto the joints and
/// drivers; a field that already meets them (e.g. the rigid motion of a mechanism at t = 0) is
/// kept as given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BeamVelocity {
    /// The velocity field of a rigid motion: ṙ = v + ω × (r − c) at every centre-line point r
    /// of the start shape, and ṙ′ = ω × r′ for its slopes (in the plane ω = ω ẑ).
    RigidBody {
        /// Velocity v of the point c [m/s].
        #[schemars(extend("unit" = "m/s"))]
        translation: Vector,
        /// Angular velocity ω [rad/s]: about z, counter-clockwise positive, or [ωx, ωy, ωz] in space.
        #[serde(default)]
        #[schemars(extend("unit" = "rad/s"))]
        angular: AxialVector,
        /// The point c [m] that moves with v (None: the beam's first point).
        #[serde(default)]
        #[schemars(extend("unit" = "m"))]
        about: Option<Vector>,
    },
    /// [ẋ, ẏ, ẋ′, ẏ′] of every node [m/s, m/s, 1/s, 1/s], in the order of the mesh (a corner's
    /// node once for each segment it ends or starts).
    Nodes {
        /// One row per node.
        #[schemars(extend("unit" = ["m/s", "m/s", "1/s", "1/s"]))]
        values: Vec<[f64; 4]>,
    },
}
