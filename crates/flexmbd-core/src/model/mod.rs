//! What the user declares: beams, rigid bodies, markers, joints, loads, springs, contacts and
//! sensors. Plain data (serde), SI units throughout; [`crate::system::System::new`] validates it
//! and builds the rows the solvers assemble.
//!
//! These types are the one definition of a model description: its JSON Schema
//! ([`model_schema`]) is derived from them, with each field's doc and its SI unit (`"unit"`,
//! `"1"` for a dimensionless number).

mod beam;
mod body;
mod catenary;
mod contact;
mod joint;
mod load;
mod marker;
mod pantograph;
mod path;
mod point_contact;
mod section;
mod sensor;
mod spring;
mod vector;

pub use beam::{BeamSpec, BeamVelocity, Elements, NamedShape, PointMass, ReferenceShape};
pub use body::{BodyVelocity, Inertia, RigidBodySpec};
pub use catenary::{CatenarySpec, DropperSpec, SupportSpec, WireSpec};
pub use contact::{ContactSpec, ObstacleSpec};
pub use joint::{Friction, JointSpec};
pub use load::LoadSpec;
pub use marker::{BodyCoordinate, CoordinateSpec, MarkerSpec, NodeCoordinate};
pub use pantograph::PantographSpec;
pub use path::{Arc, PathPoint, Smooth};
pub use point_contact::PointContactSpec;
pub use section::{Fibre, OuterFibre, SectionSpec};
pub use sensor::{SensorQuantity, SensorSpec, StressMethod};
pub use spring::SpringSpec;
pub use vector::{AxialVector, Dimension, Rotation, Vector};

use crate::time_function::TimeFunction;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A complete model, planar (the x–y plane) or spatial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// Space dimensions: 2 (planar, the x–y plane) or 3 (spatial: points and vectors [x, y, z],
    /// where [x, y] stands for [x, y, 0]).
    #[serde(default = "planar")]
    #[schemars(range(min = 2, max = 3), extend("unit" = "1"))]
    pub dimension: Dimension,
    /// Gravitational acceleration [m/s²].
    #[serde(default = "default_gravity")]
    #[schemars(extend("unit" = "m/s²"))]
    pub gravity: Vector,
    /// Overhead contact lines, each expanded into beams, springs, loads and joints named after it
    /// (its items come first in their collections), its droppers' lengths found by statics.
    #[serde(default)]
    pub catenaries: Vec<CatenarySpec>,
    /// Pantographs running along contact wires, each expanded into bodies, drivers, springs, a
    /// load and a point contact named after it.
    #[serde(default)]
    pub pantographs: Vec<PantographSpec>,
    /// Flexible beams.
    #[serde(default)]
    pub beams: Vec<BeamSpec>,
    /// Rigid bodies.
    #[serde(default)]
    pub rigid_bodies: Vec<RigidBodySpec>,
    /// Joints and prescribed motions.
    #[serde(default)]
    pub joints: Vec<JointSpec>,
    /// External loads.
    #[serde(default)]
    pub loads: Vec<LoadSpec>,
    /// Spring–dampers.
    #[serde(default)]
    pub springs: Vec<SpringSpec>,
    /// Contacts between beams and rigid obstacles.
    #[serde(default)]
    pub contacts: Vec<ContactSpec>,
    /// Points pressing beams where they run along them (pantograph heads on contact wires).
    #[serde(default)]
    pub point_contacts: Vec<PointContactSpec>,
    /// Quantities recorded at every output time.
    #[serde(default)]
    pub sensors: Vec<SensorSpec>,
}

impl ModelSpec {
    /// Every time function of the model (drivers, sliding joints, loads).
    pub fn time_functions(&self) -> Vec<&TimeFunction> {
        let mut out = Vec::new();
        for j in &self.joints {
            match j {
                JointSpec::Prescribed { function, .. } => out.push(function),
                JointSpec::Sliding {
                    position: Some(function),
                    ..
                } => out.push(function),
                _ => {}
            }
        }
        for l in &self.loads {
            match l {
                LoadSpec::Force { function, .. }
                | LoadSpec::Moment { function, .. }
                | LoadSpec::Distributed { function, .. } => out.push(function),
                LoadSpec::MovingForce { position, function, .. } => out.extend([position, function]),
            }
        }
        out.extend(self.point_contacts.iter().map(|c| &c.position));
        out
    }
}

/// The standard gravity g = 9.81 m/s², downwards (−y).
pub fn default_gravity() -> Vector {
    Vector::Planar([0.0, -9.81])
}

fn planar() -> Dimension {
    2
}

/// An empty planar model without gravity.
impl Default for ModelSpec {
    fn default() -> Self {
        ModelSpec {
            dimension: planar(),
            gravity: Vector::Planar([0.0; 2]),
            catenaries: Vec::new(),
            pantographs: Vec::new(),
            beams: Vec::new(),
            rigid_bodies: Vec::new(),
            joints: Vec::new(),
            loads: Vec::new(),
            springs: Vec::new(),
            contacts: Vec::new(),
            point_contacts: Vec::new(),
            sensors: Vec::new(),
        }
    }
}

/// The types whose numbers have the unit of the field that holds them (a point, a force, an
/// angle, an inertia, an angular velocity), which their schemas leave out.
pub const FIELD_UNIT_TYPES: [&str; 4] = ["Vector", "AxialVector", "Rotation", "Inertia"];

/// The JSON Schema (draft 2020-12) of a model description: every item kind, field, default and
/// doc, and each number's SI unit under `"unit"`.
pub fn model_schema() -> serde_json::Value {
    schemars::schema_for!(ModelSpec).to_value()
}

#[cfg(test)]
mod tests;
