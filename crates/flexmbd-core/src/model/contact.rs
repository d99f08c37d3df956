//! Contacts of a beam's surface with rigid obstacles and with beams' surfaces.

use super::joint::Friction;
use super::marker::MarkerSpec;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Unilateral contact of a beam's surface (at `offset` from its centre line) with an obstacle:
/// a penalty line load p = max(0, kδ + cδ̇) per unit length where the penetration δ is positive,
/// with Coulomb friction along the surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Unique name of the contact.
    pub name: String,
    /// Name of the beam.
    pub beam: String,
    /// The obstacle.
    pub obstacle: ObstacleSpec,
    /// Penalty stiffness k per unit length of beam [N/m²]: the line load per metre of penetration.
    #[schemars(extend("unit" = "N/m²"))]
    pub stiffness: f64,
    /// Penalty damping c per unit length of beam [N·s/m²].
    #[serde(default)]
    #[schemars(extend("unit" = "N·s/m²"))]
    pub damping: f64,
    /// Coulomb friction (None: frictionless).
    #[serde(default)]
    pub friction: Option<Friction>,
    /// Distance of the contacting surface from the centre line [m] (None: the section's surface,
    /// its outer fibre farthest from the centre line).
    #[serde(default)]
    #[schemars(extend("unit" = "m"))]
    pub offset: Option<f64>,
}

/// An obstacle: rigid, on the ground or on a rigid body, or the surface of a beam.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObstacleSpec {
    /// A circle (a roller, a pulley, a pin; radius 0 for a point) about the marker's point; in a
    /// spatial model the solid cylinder of that section about the marker's z axis (a guide, a
    /// drum, a bar), of `length` along it centred on the marker's point.
    Circle {
        /// The centre.
        at: MarkerSpec,
        /// Radius R [m].
        #[schemars(extend("unit" = "m"))]
        radius: f64,
        /// Length L [m] of a spatial model's cylinder, > 0 (None: unbounded); a planar circle has
        /// none.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        #[schemars(extend("unit" = "m"))]
        length: Option<f64>,
    },
    /// A straight line (a flat, a stop, a wall) through the marker's point at `angle` [rad] from the
    /// marker's direction; the solid lies on its right, the beam is kept on its left. In a spatial
    /// model the plane through that line and the marker's z axis (a floor, a wall).
    Line {
        /// A point of the line and the reference direction.
        at: MarkerSpec,
        /// Direction of the line relative to the marker's [rad].
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        angle: f64,
    },
    /// The surface of a beam: another one, or the contact's own beam (self-contact). The contact's
    /// beam is the one whose surface points are tested: each presses on the nearest point of this
    /// beam's surface, which takes the opposite force there; the beam's ends are rounded. In
    /// self-contact each point is tested against the part of the beam that begins π(h + h_o)/2
    /// beyond it (the arc of a fold whose runs just touch): each pair of touching points once.
    Beam {
        /// Name of the beam.
        beam: String,
        /// Distance of its surface from its centre line [m] (None: its section's outer fibre).
        #[serde(default)]
        #[schemars(extend("unit" = "m"))]
        offset: Option<f64>,
    },
}
