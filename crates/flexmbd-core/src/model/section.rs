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

/// A fibre of a section: a distance y [m] along the left normal, or one of the outer fibres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum Fibre {
    /// The fibre at y [m] from the centre line along the left normal, within the section.
    Distance(#[schemars(extend("unit" = "m"))] f64),
    /// The top or the bottom fibre of the section.
    Outer(OuterFibre),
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
}

/// Reads a number or `"top"` / `"bottom"`, and says so for anything else.
impl<'de> Deserialize<'de> for Fibre {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Fibre;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a fibre: y [m] along the left normal, \"top\" or \"bottom\"")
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
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(name), &self)),
                }
            }
        }
        deserializer.deserialize_any(Visitor)
    }
}

impl Fibre {
    /// The distance y [m] of this fibre in `section`.
    pub fn distance(self, section: &SectionSpec) -> f64 {
        match self {
            Fibre::Distance(y) => y,
            Fibre::Outer(OuterFibre::Top) => section.fibre_top,
            Fibre::Outer(OuterFibre::Bottom) => section.fibre_bottom,
        }
    }
}
