//! Flexible beams and their initial velocity.

use super::section::SectionSpec;
use crate::element::ancf_beam_2d::{AxialStrain, BeamIntegration, CurvatureMeasure};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A flexible beam along a polyline, meshed with planar ANCF elements.
///
/// The reference (stress-free) centre line runs through `points` [m]. Collinear points are merged;
/// each remaining straight run (segment) gets `elements` × its share of the length elements
/// (rounded, at least one; the longest takes the remainder), and at an interior corner the
/// segments are welded rigidly (a corner keeps its angle; the element's slope is continuous).
/// Markers address a beam point by its reference arc length s from the first point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    /// Unique name of the beam.
    pub name: String,
    /// Points of the reference centre line [m], at least two.
    #[schemars(extend("unit" = "m"))]
    pub points: Vec<[f64; 2]>,
    /// Number of elements along the whole beam, at least one per polyline segment.
    pub elements: usize,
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
}

/// Initial velocity of a beam's nodes. The start-up projects every velocity onto the joints and
/// drivers; a field that already meets them (e.g. the rigid motion of a mechanism at t = 0) is
/// kept as given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BeamVelocity {
    /// The velocity field of a rigid motion: ṙ = v + ω ẑ × (r − c) at every centre-line point r
    /// of the reference shape, and ṙ′ = ω ẑ × r′ for its slopes.
    RigidBody {
        /// Velocity v of the point c [m/s].
        #[schemars(extend("unit" = "m/s"))]
        translation: [f64; 2],
        /// Angular velocity ω [rad/s], counter-clockwise positive.
        #[serde(default)]
        #[schemars(extend("unit" = "rad/s"))]
        angular: f64,
        /// The point c [m] that moves with v.
        #[serde(default)]
        #[schemars(extend("unit" = "m"))]
        about: [f64; 2],
    },
    /// [ẋ, ẏ, ẋ′, ẏ′] of every node [m/s, m/s, 1/s, 1/s], in the order of the mesh (a corner's
    /// node once for each segment it ends or starts).
    Nodes {
        /// One row per node.
        #[schemars(extend("unit" = ["m/s", "m/s", "1/s", "1/s"]))]
        values: Vec<[f64; 4]>,
    },
}
