//! Sensors: the quantities recorded at the output times, and the columns they produce.

use super::marker::MarkerSpec;
use super::section::Fibre;
use super::Dimension;
use crate::element::ancf_beam_2d::StressCurvature;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A quantity recorded at the output times.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    /// Unique name of the sensor, the prefix of its column names.
    pub name: String,
    /// What it measures.
    pub quantity: SensorQuantity,
    /// Time between the sensor's outputs [s]: it is recorded at the first output and then at the
    /// first output at or after each multiple of it (None: at every output of the run).
    #[serde(default)]
    #[schemars(extend("unit" = "s"))]
    pub output_interval: Option<f64>,
}

/// What a sensor measures; the columns it produces are listed in [`SensorQuantity::columns`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SensorQuantity {
    /// Position (x, y) [m] of a marker point; with `relative_to`, in the frame of that marker:
    /// R(φ)ᵀ(p − p_ref), φ the reference marker's direction (a body's angle, a beam point's
    /// tangent, a ground marker's angle), so x runs along it and y to its left.
    #[serde(alias = "relative_position")]
    Position {
        /// The observed marker.
        at: MarkerSpec,
        /// The marker whose point and direction are the frame (None: the global frame).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        relative_to: Option<MarkerSpec>,
    },
    /// Deflection [m] of a beam's centre-line point from the chord through the beam's end points:
    /// its distance from that line, positive to the left of the chord's direction (first point to
    /// last) — the mid-span deflection of a connecting rod, whatever the rod's rigid motion.
    ChordDeflection {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s [m] of the point.
        #[schemars(extend("unit" = "m"))]
        arc_length: f64,
    },
    /// Velocity (vx, vy) [m/s] of a marker point.
    Velocity {
        /// The observed marker.
        at: MarkerSpec,
    },
    /// Acceleration (ax, ay) [m/s²] of a marker point.
    Acceleration {
        /// The observed marker.
        at: MarkerSpec,
    },
    /// Section state of a beam at arc length s relative to the reference shape: axial strain ε [–]
    /// and curvature κ [1/m] (the geometric curvature (r′ × r″)/|r′|³) of the element, axial force N [N] and bending moment
    /// M [N·m] by the stress method (from equilibrium, or EAε and EIκ).
    #[serde(alias = "beam_strain")]
    Strain {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s [m].
        #[schemars(extend("unit" = "m"))]
        arc_length: f64,
        /// Where N and M come from.
        #[serde(default)]
        method: StressMethod,
    },
    /// Reaction of a joint on its first marker's body: (Fx, Fy, Mz) [N, N, N·m].
    Reaction {
        /// Name of the joint.
        joint: String,
    },
    /// State of a contact: the smallest gap between the beam's surface and the obstacle [m]
    /// (negative: the largest penetration), the normal and friction forces on the beam [N] (the
    /// friction along e_z × n, n the normal from the obstacle to the beam) and the arc length of
    /// the normal force's centre [m] (of the nearest point while apart).
    Contact {
        /// Name of the contact.
        contact: String,
    },
    /// State of a sliding joint: arc length s [m], its rate ṡ [m/s], and the forces on the marker
    /// along the beam's left normal and its tangent [N] (friction, or the force driving s(t)).
    Sliding {
        /// Name of the sliding joint.
        joint: String,
    },
    /// Fibre stress σ = N/A − yM/I [Pa] (relative to the reference shape) of a beam at arc length
    /// s [m] and fibre y [m] along the left normal, N and M by the stress method; one column named
    /// like the sensor. With `follows` the section moves with a contact's or a sliding joint's point.
    #[serde(alias = "beam_stress")]
    Stress {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s [m]; with `follows`, the distance along the beam from the point
        /// followed (0: at it, negative: behind it).
        #[schemars(extend("unit" = "m"))]
        arc_length: f64,
        /// A contact or sliding joint on this beam whose point the section follows: at every output
        /// it lies `arc_length` from the contact point (the centre of its normal force, the nearest
        /// point while apart) or the joint's s (None: fixed; NaN while off the beam).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        follows: Option<String>,
        /// The fibre: y [m] from the centre line along the left normal, within the section, or
        /// `top` / `bottom`.
        #[serde(default)]
        fibre: Fibre,
        /// Where N and M come from.
        #[serde(default)]
        method: StressMethod,
        /// Curvature of the curvature method.
        #[serde(default)]
        curvature: StressCurvature,
    },
}

/// Where the section forces N, M of the stresses come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum StressMethod {
    /// From the balance of the forces on the element up to the section, continuous across element
    /// boundaries (docs/stress.md, "Section forces from equilibrium").
    #[default]
    Equilibrium,
    /// From the element's deformation, N = EAε and M = EIκ (the curvature method).
    Curvature,
}

impl SensorQuantity {
    /// The quantity's type, as named in a model description ("position", "stress", …).
    pub fn kind(&self) -> &'static str {
        match self {
            SensorQuantity::Position { .. } => "position",
            SensorQuantity::ChordDeflection { .. } => "chord_deflection",
            SensorQuantity::Velocity { .. } => "velocity",
            SensorQuantity::Acceleration { .. } => "acceleration",
            SensorQuantity::Strain { .. } => "strain",
            SensorQuantity::Reaction { .. } => "reaction",
            SensorQuantity::Sliding { .. } => "sliding",
            SensorQuantity::Contact { .. } => "contact",
            SensorQuantity::Stress { .. } => "stress",
        }
    }

    /// The columns this sensor produces in a model of `dimension` (2 or 3): suffix of the sensor
    /// name ("" for the sensor name itself) and SI unit.
    pub fn columns(&self, dimension: Dimension) -> &'static [(&'static str, &'static str)] {
        if dimension == 3 {
            match self {
                SensorQuantity::Position { .. } => return &[("x", "m"), ("y", "m"), ("z", "m")],
                SensorQuantity::Velocity { .. } => return &[("vx", "m/s"), ("vy", "m/s"), ("vz", "m/s")],
                SensorQuantity::Acceleration { .. } => return &[("ax", "m/s²"), ("ay", "m/s²"), ("az", "m/s²")],
                SensorQuantity::Reaction { .. } => {
                    return &[
                        ("fx", "N"),
                        ("fy", "N"),
                        ("fz", "N"),
                        ("mx", "N·m"),
                        ("my", "N·m"),
                        ("mz", "N·m"),
                    ]
                }
                _ => {}
            }
        }
        match self {
            SensorQuantity::Position { .. } => &[("x", "m"), ("y", "m")],
            SensorQuantity::ChordDeflection { .. } => &[("", "m")],
            SensorQuantity::Velocity { .. } => &[("vx", "m/s"), ("vy", "m/s")],
            SensorQuantity::Acceleration { .. } => &[("ax", "m/s²"), ("ay", "m/s²")],
            SensorQuantity::Strain { .. } => &[
                ("strain", "1"),
                ("curvature", "1/m"),
                ("axial_force", "N"),
                ("bending_moment", "N·m"),
            ],
            SensorQuantity::Reaction { .. } => &[("fx", "N"), ("fy", "N"), ("mz", "N·m")],
            SensorQuantity::Contact { .. } => &[
                ("gap", "m"),
                ("normal_force", "N"),
                ("friction_force", "N"),
                ("arc_length", "m"),
            ],
            SensorQuantity::Sliding { .. } => &[
                ("arc_length", "m"),
                ("velocity", "m/s"),
                ("normal_force", "N"),
                ("tangential_force", "N"),
            ],
            SensorQuantity::Stress { .. } => &[("", "Pa")],
        }
    }
}
