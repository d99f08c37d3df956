//! Markers (points with a direction that joints, loads and sensors attach to) and coordinates.

use super::{Rotation, Vector};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A point (with an orientation) that joints, loads and sensors attach to, told by the key that
/// names where it lies: `{ground = [x, y]}`, `{body = NAME, local = [x, y]}` or
/// `{beam = NAME, arc_length = s}`. Its frame is the ground's or the body's turned by `angle` (about
/// z, or by a rotation vector in a spatial model); a spatial revolute joint turns about its z axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged, deny_unknown_fields)]
pub enum MarkerSpec {
    /// A fixed point of the ground; `angle` [rad] is its reference direction.
    Ground {
        /// Position of the point [m].
        #[serde(rename = "ground")]
        #[schemars(extend("unit" = "m"))]
        position: Vector,
        /// Reference direction [rad].
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        angle: Rotation,
    },
    /// A point of a rigid body given in body coordinates [m]; `angle` [rad] is the
    /// marker's direction relative to the body.
    Body {
        /// Name of the rigid body.
        body: String,
        /// Point in body coordinates, relative to the centre of mass [m].
        #[serde(default = "Vector::origin")]
        #[schemars(extend("unit" = "m"))]
        local: Vector,
        /// Direction relative to the body [rad].
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        angle: Rotation,
    },
    /// The centre-line point of a beam at reference arc length s [m] from its first node; its
    /// direction is the beam's tangent r′.
    Beam {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s from the beam's first point [m].
        #[serde(alias = "s")]
        #[schemars(extend("unit" = "m"))]
        arc_length: f64,
    },
}

/// Which coordinate a driver prescribes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum BodyCoordinate {
    /// x of the centre of mass [m].
    X,
    /// y of the centre of mass [m].
    Y,
    /// z of the centre of mass [m] (a spatial body's).
    Z,
    /// Orientation θ [rad] (a planar body's).
    Theta,
}

/// Which coordinate of a beam node a driver prescribes: x, y, ∂x/∂s, ∂y/∂s, and in a spatial
/// model z, ∂z/∂s.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum NodeCoordinate {
    /// Position x [m].
    X,
    /// Position y [m].
    Y,
    /// Slope ∂x/∂s (dimensionless).
    SlopeX,
    /// Slope ∂y/∂s (dimensionless).
    SlopeY,
    /// Position z [m] (spatial models).
    Z,
    /// Slope ∂z/∂s (dimensionless; spatial models).
    SlopeZ,
}

impl NodeCoordinate {
    /// Its index among a node's coordinates in a model of `dimension` (x, y, x′, y′ in the plane;
    /// x, y, z, x′, y′, z′ in space), None for z or ∂z/∂s in the plane.
    pub fn index(self, dimension: super::Dimension) -> Option<usize> {
        let spatial = dimension == 3;
        match self {
            NodeCoordinate::X => Some(0),
            NodeCoordinate::Y => Some(1),
            NodeCoordinate::Z => spatial.then_some(2),
            NodeCoordinate::SlopeX => Some(if spatial { 3 } else { 2 }),
            NodeCoordinate::SlopeY => Some(if spatial { 4 } else { 3 }),
            NodeCoordinate::SlopeZ => spatial.then_some(5),
        }
    }

    /// Whether it is a position (m), not a slope.
    pub fn is_position(self) -> bool {
        matches!(self, NodeCoordinate::X | NodeCoordinate::Y | NodeCoordinate::Z)
    }
}

/// A generalized coordinate of the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "of", rename_all = "snake_case", deny_unknown_fields)]
pub enum CoordinateSpec {
    /// A coordinate of a rigid body.
    Body {
        /// Name of the rigid body.
        body: String,
        /// Which of its coordinates.
        coordinate: BodyCoordinate,
    },
    /// Node `node` of a beam, numbered from 0 along the whole beam (a corner node is the last
    /// node of the segment before it).
    BeamNode {
        /// Name of the beam.
        beam: String,
        /// Node number along the beam, from 0.
        node: usize,
        /// Which of the node's coordinates.
        coordinate: NodeCoordinate,
    },
}
