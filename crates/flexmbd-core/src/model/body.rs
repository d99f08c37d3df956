//! Rigid bodies.

use super::vector::Given;
use super::{Rotation, Vector};
use schemars::JsonSchema;
use serde::{de, Deserialize, Deserializer, Serialize};

/// A rigid body: in a planar model coordinates [x, y, θ] of its centre of mass, in a spatial one
/// the centre of mass and the Euler parameters of its orientation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RigidBodySpec {
    /// Unique name of the body.
    pub name: String,
    /// Mass m [kg].
    #[schemars(extend("unit" = "kg"))]
    pub mass: f64,
    /// Inertia about the centre of mass in the body frame [kg·m²]: J about z, ≥ 0 (zero only for a
    /// body that cannot turn), or in a spatial model [Jxx, Jyy, Jzz] or
    /// [Jxx, Jyy, Jzz, Jxy, Jyz, Jzx], the entries of the tensor (J_xy = −∫xy dm).
    #[serde(default)]
    #[schemars(extend("unit" = "kg·m²"))]
    pub inertia: Inertia,
    /// Centre of mass [m].
    #[schemars(extend("unit" = "m"))]
    pub position: Vector,
    /// Orientation of the body frame [rad]: θ about z, or a rotation vector in a spatial model.
    #[serde(default)]
    #[schemars(extend("unit" = "rad"))]
    pub angle: Rotation,
    /// Initial velocity of the centre of mass and angular velocity: [vx, vy, ω] (ω about z), or in
    /// a spatial model [vx, vy, vz, ωx, ωy, ωz], in m/s and rad/s.
    #[serde(default)]
    pub velocity: BodyVelocity,
}

/// A body's inertia about its centre of mass in the body frame [kg·m²].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum Inertia {
    /// J about z.
    AboutZ(f64),
    /// The principal moments [Jxx, Jyy, Jzz] (spatial models only).
    Principal([f64; 3]),
    /// The tensor's entries [Jxx, Jyy, Jzz, Jxy, Jyz, Jzx] (spatial models only).
    Tensor([f64; 6]),
}

impl Default for Inertia {
    fn default() -> Self {
        Inertia::AboutZ(0.0)
    }
}

impl Inertia {
    /// The tensor's entries [Jxx, Jyy, Jzz, Jxy, Jyz, Jzx], None for J about z alone.
    pub fn tensor(&self) -> Option<[f64; 6]> {
        match *self {
            Inertia::AboutZ(_) => None,
            Inertia::Principal([x, y, z]) => Some([x, y, z, 0.0, 0.0, 0.0]),
            Inertia::Tensor(j) => Some(j),
        }
    }
}

/// A number or a list of three or six numbers (an error at the field that holds it otherwise).
impl<'de> Deserialize<'de> for Inertia {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let expected = "an inertia J about z or, in a spatial model, [Jxx, Jyy, Jzz] or [Jxx, Jyy, Jzz, Jxy, Jyz, Jzx]";
        match Given::read(deserializer, expected)? {
            Given::Number(j) => Ok(Inertia::AboutZ(j)),
            Given::Components(c) => match c[..] {
                [x, y, z] => Ok(Inertia::Principal([x, y, z])),
                [..] if c.len() == 6 => Ok(Inertia::Tensor(core::array::from_fn(|i| c[i]))),
                _ => Err(de::Error::invalid_length(c.len(), &expected)),
            },
        }
    }
}

/// A body's initial velocity in m/s and rad/s: [vx, vy, ω] with ω about z (in a spatial model
/// vz = 0), or [vx, vy, vz, ωx, ωy, ωz] in a spatial model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum BodyVelocity {
    /// [vx, vy, ω].
    #[schemars(extend("unit" = ["m/s", "m/s", "rad/s"]))]
    Planar([f64; 3]),
    /// [vx, vy, vz, ωx, ωy, ωz] (spatial models only).
    #[schemars(extend("unit" = ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"]))]
    Spatial([f64; 6]),
}

impl Default for BodyVelocity {
    fn default() -> Self {
        BodyVelocity::Planar([0.0; 3])
    }
}

impl BodyVelocity {
    /// (v, ω), each [x, y, z]: ((vx, vy, 0), (0, 0, ω)) for the planar form.
    pub fn spatial(&self) -> ([f64; 3], [f64; 3]) {
        match *self {
            BodyVelocity::Planar([x, y, w]) => ([x, y, 0.0], [0.0, 0.0, w]),
            BodyVelocity::Spatial([x, y, z, a, b, c]) => ([x, y, z], [a, b, c]),
        }
    }
}

/// A list of three or six numbers (an error at the field that holds it otherwise).
impl<'de> Deserialize<'de> for BodyVelocity {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let expected = "a velocity [vx, vy, ω] or, in a spatial model, [vx, vy, vz, ωx, ωy, ωz]";
        let c = Vec::<f64>::deserialize(deserializer)?;
        match c[..] {
            [x, y, w] => Ok(BodyVelocity::Planar([x, y, w])),
            [..] if c.len() == 6 => Ok(BodyVelocity::Spatial(core::array::from_fn(|i| c[i]))),
            _ => Err(de::Error::invalid_length(c.len(), &expected)),
        }
    }
}

impl From<f64> for Inertia {
    fn from(j: f64) -> Self {
        Inertia::AboutZ(j)
    }
}

impl From<[f64; 3]> for BodyVelocity {
    fn from(v: [f64; 3]) -> Self {
        BodyVelocity::Planar(v)
    }
}
