//! Points and vectors of a model: [x, y] in a planar model, [x, y, z] in a spatial one, where
//! [x, y] stands for [x, y, 0] (the planar model's plane is z = 0 of the spatial one).

use schemars::JsonSchema;
use serde::{de, Deserialize, Deserializer, Serialize};

/// The number of space dimensions of a model: 2 (planar, the x–y plane) or 3 (spatial).
pub type Dimension = u8;

/// A point or vector, SI units of what it holds: [x, y], or [x, y, z] in a spatial model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum Vector {
    /// [x, y]; in a spatial model [x, y, 0].
    Planar([f64; 2]),
    /// [x, y, z] (spatial models only).
    Spatial([f64; 3]),
}

impl Vector {
    /// Its components as given.
    pub fn components(&self) -> &[f64] {
        match self {
            Vector::Planar(v) => v,
            Vector::Spatial(v) => v,
        }
    }

    /// [x, y, z], z = 0 for a planar vector.
    pub fn spatial(&self) -> [f64; 3] {
        match *self {
            Vector::Planar([x, y]) => [x, y, 0.0],
            Vector::Spatial(v) => v,
        }
    }

    /// [x, y], None for a vector with three components.
    pub fn planar(&self) -> Option<[f64; 2]> {
        match *self {
            Vector::Planar(v) => Some(v),
            Vector::Spatial(_) => None,
        }
    }
}

impl From<[f64; 2]> for Vector {
    fn from(v: [f64; 2]) -> Self {
        Vector::Planar(v)
    }
}

impl From<[f64; 3]> for Vector {
    fn from(v: [f64; 3]) -> Self {
        Vector::Spatial(v)
    }
}

/// A list of two or three numbers (an error at the field that holds it otherwise).
impl<'de> Deserialize<'de> for Vector {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let components = Vec::<f64>::deserialize(deserializer)?;
        match components[..] {
            [x, y] => Ok(Vector::Planar([x, y])),
            [x, y, z] => Ok(Vector::Spatial([x, y, z])),
            _ => Err(de::Error::invalid_length(
                components.len(),
                &"a vector [x, y] or, in a spatial model (dimension = 3), [x, y, z]",
            )),
        }
    }
}

/// An angular velocity [rad/s]: a number, ω about +z (counter-clockwise in the x–y plane), or in a
/// spatial model a vector [ωx, ωy, ωz].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum AngularVelocity {
    /// ω about +z.
    AboutZ(f64),
    /// [ωx, ωy, ωz] (spatial models only).
    Spatial([f64; 3]),
}

impl Default for AngularVelocity {
    fn default() -> Self {
        AngularVelocity::AboutZ(0.0)
    }
}

impl AngularVelocity {
    /// [ωx, ωy, ωz]: (0, 0, ω) for a number.
    pub fn spatial(&self) -> [f64; 3] {
        match *self {
            AngularVelocity::AboutZ(w) => [0.0, 0.0, w],
            AngularVelocity::Spatial(w) => w,
        }
    }
}

/// A number or a list of three numbers (an error at the field that holds it otherwise).
impl<'de> Deserialize<'de> for AngularVelocity {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Given {
            Number(f64),
            Components(Vec<f64>),
        }
        let expected = "an angular velocity ω about z or, in a spatial model, [ωx, ωy, ωz]";
        match Given::deserialize(deserializer).map_err(|_| de::Error::custom(format!("it must be {expected}")))? {
            Given::Number(w) => Ok(AngularVelocity::AboutZ(w)),
            Given::Components(c) => match c[..] {
                [x, y, z] => Ok(AngularVelocity::Spatial([x, y, z])),
                _ => Err(de::Error::invalid_length(c.len(), &expected)),
            },
        }
    }
}
