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
    /// [0, 0].
    pub fn origin() -> Self {
        Vector::Planar([0.0; 2])
    }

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

/// An axial vector (an angular velocity [rad/s], a moment [N·m], in the unit of its field): a
/// number, about +z (counter-clockwise in the x–y plane), or in a spatial model a vector [x, y, z].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum AxialVector {
    /// About +z.
    AboutZ(f64),
    /// [x, y, z] (spatial models only).
    Spatial([f64; 3]),
}

impl Default for AxialVector {
    fn default() -> Self {
        AxialVector::AboutZ(0.0)
    }
}

impl AxialVector {
    /// [x, y, z]: (0, 0, a) for a number a.
    pub fn spatial(&self) -> [f64; 3] {
        match *self {
            AxialVector::AboutZ(w) => [0.0, 0.0, w],
            AxialVector::Spatial(w) => w,
        }
    }
}

/// A value given as a number or as a list of numbers.
pub(super) enum Given {
    /// A number.
    Number(f64),
    /// A list of numbers.
    Components(Vec<f64>),
}

impl Given {
    /// The number or the list of numbers `deserializer` holds, else the error that it must be `expected`.
    pub(super) fn read<'de, D: Deserializer<'de>>(deserializer: D, expected: &str) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Number(f64),
            Components(Vec<f64>),
        }
        match Raw::deserialize(deserializer).map_err(|_| de::Error::custom(format!("it must be {expected}")))? {
            Raw::Number(x) => Ok(Given::Number(x)),
            Raw::Components(c) => Ok(Given::Components(c)),
        }
    }
}

/// A number or a list of three numbers (an error at the field that holds it otherwise).
impl<'de> Deserialize<'de> for AxialVector {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let expected = "a number about z or, in a spatial model, [x, y, z]";
        match Given::read(deserializer, expected)? {
            Given::Number(w) => Ok(AxialVector::AboutZ(w)),
            Given::Components(c) => match c[..] {
                [x, y, z] => Ok(AxialVector::Spatial([x, y, z])),
                _ => Err(de::Error::invalid_length(c.len(), &expected)),
            },
        }
    }
}

/// An orientation [rad]: a number, the angle θ about +z (counter-clockwise in the x–y plane), or
/// in a spatial model the rotation vector φ = θn, a rotation by |φ| about the unit axis φ/|φ|.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum Rotation {
    /// θ about +z.
    AboutZ(f64),
    /// The rotation vector [φx, φy, φz] (spatial models only).
    Spatial([f64; 3]),
}

impl Default for Rotation {
    fn default() -> Self {
        Rotation::AboutZ(0.0)
    }
}

impl Rotation {
    /// The rotation vector [φx, φy, φz]: (0, 0, θ) for a number.
    pub fn spatial(&self) -> [f64; 3] {
        match *self {
            Rotation::AboutZ(theta) => [0.0, 0.0, theta],
            Rotation::Spatial(phi) => phi,
        }
    }

    /// θ about z, None for a rotation vector.
    pub fn planar(&self) -> Option<f64> {
        match *self {
            Rotation::AboutZ(theta) => Some(theta),
            Rotation::Spatial(_) => None,
        }
    }
}

/// A number or a list of three numbers (an error at the field that holds it otherwise).
impl<'de> Deserialize<'de> for Rotation {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let expected = "an angle θ about z or, in a spatial model, a rotation vector [φx, φy, φz]";
        match Given::read(deserializer, expected)? {
            Given::Number(theta) => Ok(Rotation::AboutZ(theta)),
            Given::Components(c) => match c[..] {
                [x, y, z] => Ok(Rotation::Spatial([x, y, z])),
                _ => Err(de::Error::invalid_length(c.len(), &expected)),
            },
        }
    }
}

impl From<f64> for Rotation {
    fn from(theta: f64) -> Self {
        Rotation::AboutZ(theta)
    }
}
