//! Cross-sections of beams and the fibres a stress is asked for.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A beam's cross-section: its area, its second moment of area about the bending axis and its
/// outer fibres, measured from the centre line along the beam's left normal.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    /// Area A [m²], > 0.
    #[schemars(extend("unit" = "m²"))]
    pub area: f64,
    /// Second moment of area I [m⁴], > 0.
    #[schemars(extend("unit" = "m⁴"))]
    pub second_moment: f64,
    /// The top fibre y_top [m], > 0: the outer fibre on the side the left normal points to.
    #[schemars(extend("unit" = "m"))]
    pub fibre_top: f64,
    /// The bottom fibre y_bottom [m], < 0.
    #[schemars(extend("unit" = "m"))]
    pub fibre_bottom: f64,
}

impl SectionSpec {
    /// The distance of the section's surface from the centre line, max(y_top, −y_bottom) [m]: where
    /// a contact touches unless it says otherwise.
    pub fn surface(&self) -> f64 {
        self.fibre_top.max(-self.fibre_bottom)
    }
}

/// A fibre of a section, a point (y, z) [m] of its frame: y along the section's first axis (the
/// left normal of a planar beam), z along its second (e_z in a plane). A planar beam's fibres have
/// z = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum Fibre {
    /// The fibre at y [m] from the centre line along the section's first axis, z = 0.
    Distance(#[schemars(extend("unit" = "m"))] f64),
    /// The top or the bottom fibre of the section, or where its surface's stress is largest.
    Outer(OuterFibre),
    /// The fibre at (y, z) [m] of a spatial beam's section.
    Point(#[schemars(extend("unit" = "m"))] [f64; 2]),
    /// The fibre of a spatial beam's surface at the angle φ [rad] from the section's y axis
    /// towards its z axis: (c cos φ, c sin φ), c the surface's distance from the centre line.
    Around {
        /// φ [rad].
        #[schemars(extend("unit" = "rad"))]
        angle: f64,
    },
}

/// The top fibre.
impl Default for Fibre {
    fn default() -> Self {
        Fibre::Outer(OuterFibre::Top)
    }
}

/// One of a section's outer fibres.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum OuterFibre {
    /// The fibre y_top > 0.
    Top,
    /// The fibre y_bottom < 0.
    Bottom,
    /// Wherever on the section's surface the stress is largest at the time (it moves around the
    /// section as the plane of bending turns): the larger of the top and bottom fibres' stresses of
    /// a planar beam, N/A + |M| c/I on a spatial beam's round surface of radius c.
    Largest,
}

/// `{angle = φ}`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Around {
    angle: f64,
}

/// Reads a number, `"top"` / `"bottom"` / `"largest"`, [y, z] or {angle = φ}, and says so for
/// anything else.
impl<'de> Deserialize<'de> for Fibre {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Fibre;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "a fibre: y [m] along the section's first axis, \"top\", \"bottom\", \"largest\", [y, z] [m] or {angle = φ [rad]} (spatial beams)",
                )
            }
            fn visit_f64<E>(self, y: f64) -> Result<Fibre, E> {
                Ok(Fibre::Distance(y))
            }
            fn visit_i64<E>(self, y: i64) -> Result<Fibre, E> {
                Ok(Fibre::Distance(y as f64))
            }
            fn visit_u64<E>(self, y: u64) -> Result<Fibre, E> {
                Ok(Fibre::Distance(y as f64))
            }
            fn visit_str<E: serde::de::Error>(self, name: &str) -> Result<Fibre, E> {
                match name {
                    "top" => Ok(Fibre::Outer(OuterFibre::Top)),
                    "bottom" => Ok(Fibre::Outer(OuterFibre::Bottom)),
                    "largest" => Ok(Fibre::Outer(OuterFibre::Largest)),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(name), &self)),
                }
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, seq: A) -> Result<Fibre, A::Error> {
                <[f64; 2]>::deserialize(serde::de::value::SeqAccessDeserializer::new(seq)).map(Fibre::Point)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<Fibre, A::Error> {
                Around::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    .map(|a| Fibre::Around { angle: a.angle })
            }
        }
        deserializer.deserialize_any(Visitor)
    }
}

impl SectionSpec {
    /// The point (y, z) [m] of `fibre` in this section, None for the largest stress.
    pub fn fibre_point(&self, fibre: Fibre) -> Option<[f64; 2]> {
        match fibre {
            Fibre::Distance(y) => Some([y, 0.0]),
            Fibre::Outer(OuterFibre::Top) => Some([self.fibre_top, 0.0]),
            Fibre::Outer(OuterFibre::Bottom) => Some([self.fibre_bottom, 0.0]),
            Fibre::Outer(OuterFibre::Largest) => None,
            Fibre::Point(p) => Some(p),
            Fibre::Around { angle } => {
                let (s, c) = angle.sin_cos();
                Some([self.surface() * c, self.surface() * s])
            }
        }
    }
}
