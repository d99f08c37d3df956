//! Joints, drivers and friction.

use super::marker::{CoordinateSpec, MarkerSpec};
use crate::time_function::TimeFunction;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A kinematic joint between two markers (algebraic constraint with Lagrange multipliers).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum JointSpec {
    /// Pin: the two marker points coincide (in a spatial model it turns about marker a's z axis);
    /// with `angle`, a driven joint (a motor): b turns from a by f(t) [rad] from the start,
    /// counter-clockwise about the axis.
    Revolute {
        /// Unique name of the joint.
        name: String,
        /// First marker; the reaction is reported on its body.
        a: MarkerSpec,
        /// Second marker.
        b: MarkerSpec,
        /// The angle f(t) b turns from a since the start [rad], f(0) = 0 (None: free).
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        angle: Option<TimeFunction>,
    },
    /// Weld (a clamp when one side is ground): points coincide and the relative orientation
    /// keeps its initial value; for a beam marker the slope direction is held, its stretch is free.
    #[serde(alias = "fixed")]
    Weld {
        /// Unique name of the joint.
        name: String,
        /// First marker; the reaction is reported on its body.
        a: MarkerSpec,
        /// Second marker.
        b: MarkerSpec,
    },
    /// Slider: b moves along the axis of a (direction `axis_angle` [rad] in a's frame), the
    /// relative orientation is held. Markers on rigid bodies or ground.
    Prismatic {
        /// Unique name of the joint.
        name: String,
        /// Marker whose axis b slides along.
        a: MarkerSpec,
        /// Marker that slides.
        b: MarkerSpec,
        /// Direction of the axis in a's frame [rad].
        #[serde(default)]
        #[schemars(extend("unit" = "rad"))]
        axis_angle: f64,
    },
    /// Clamp: the marker's point and direction are held where they are initially.
    Clamp {
        /// Unique name of the joint.
        name: String,
        /// The clamped marker.
        at: MarkerSpec,
    },
    /// Pin to the ground: the marker's point is held where it is initially.
    PinToGround {
        /// Unique name of the joint.
        name: String,
        /// The pinned marker.
        at: MarkerSpec,
    },
    /// Sliding joint: the marker's point (ground or rigid body) stays on the beam's centre line at
    /// a reference arc length s [m] that is a coordinate of its own, free (starting at the point
    /// of the beam nearest the marker) or prescribed as `position` s(t); the reaction is normal to
    /// the beam unless there is friction along it.
    Sliding {
        /// Unique name of the joint.
        name: String,
        /// The point held on the beam (ground or rigid body).
        at: MarkerSpec,
        /// Name of the beam.
        beam: String,
        /// Prescribed arc length s(t) [m] (None: free).
        #[serde(default)]
        #[schemars(extend("unit" = "m"))]
        position: Option<TimeFunction>,
        /// Coulomb friction along the beam (None: frictionless).
        #[serde(default)]
        friction: Option<Friction>,
    },
    /// Prescribed motion q_i(t) = f(t) of one coordinate (m or rad, or 1 for slopes).
    Prescribed {
        /// Unique name of the joint.
        name: String,
        /// The prescribed coordinate.
        coordinate: CoordinateSpec,
        /// Its value f(t) (m or rad, or 1 for slopes).
        #[schemars(extend("unit" = "of the coordinate"))]
        function: TimeFunction,
    },
}

impl JointSpec {
    /// Name of the joint.
    pub fn name(&self) -> &str {
        match self {
            JointSpec::Revolute { name, .. }
            | JointSpec::Weld { name, .. }
            | JointSpec::Prismatic { name, .. }
            | JointSpec::Clamp { name, .. }
            | JointSpec::PinToGround { name, .. }
            | JointSpec::Sliding { name, .. }
            | JointSpec::Prescribed { name, .. } => name,
        }
    }
}

/// Coulomb friction μ, regularized below a sliding speed v_ε: the friction force is
/// μ |N| w/√(w² + v_ε²) against the sliding speed w, fully developed once |w| ≫ v_ε.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Friction {
    /// Friction coefficient μ [1].
    #[schemars(extend("unit" = "1"))]
    pub coefficient: f64,
    /// Regularization velocity v_ε [m/s].
    #[serde(default = "default_regularization_velocity")]
    #[schemars(extend("unit" = "m/s"))]
    pub regularization_velocity: f64,
}

/// v_ε = 1 mm/s: slow against the sliding of belts, cables and strips, fast enough that a
/// step of a millisecond resolves the transition.
fn default_regularization_velocity() -> f64 {
    1e-3
}
