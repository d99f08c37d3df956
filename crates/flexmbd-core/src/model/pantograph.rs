//! A pantograph running along a contact wire, declared as a lumped-mass chain; the core expands it
//! into ordinary bodies, drivers, springs, a load and a point contact (see [`crate::pantograph`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A pantograph of lumped masses m₁ (the head) … m_N stacked below a contact wire, running along it
/// at constant speed: spring–damper i joins mass i to mass i + 1 and the last to the base, which
/// rides along with them; the uplift F₀ + a v² + b v + c (the static force and the aerodynamic
/// term) lifts the lowest mass, its weight and the masses above it compensated, and the head
/// presses the wire through a point contact. It starts in its own equilibrium against the wire's
/// start shape; a static solve of the whole model lets the wire take the uplift.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PantographSpec {
    /// Unique name; its items are `NAME.mass.I` (I from 1, the head), `NAME.base`, `NAME.spring.I`,
    /// `NAME.uplift` and `NAME.contact`, and it records the sensors `NAME.contact` (the contact
    /// force and point) and `NAME.head` (the head's position).
    pub name: String,
    /// Name of the contact wire (a beam running along +x).
    pub wire: String,
    /// Arc length along the wire of the head's point at t = 0 [m].
    #[schemars(extend("unit" = "m"))]
    pub start: f64,
    /// Running speed v [m/s].
    #[schemars(extend("unit" = "m/s"))]
    pub speed: f64,
    /// Masses m₁ … m_N [kg], the head first.
    #[schemars(extend("unit" = "kg"))]
    pub masses: Vec<f64>,
    /// Stiffnesses k₁ … k_N [N/m] of the springs below each mass.
    #[schemars(extend("unit" = "N/m"))]
    pub stiffnesses: Vec<f64>,
    /// Dampings c₁ … c_N [N·s/m] of the springs below each mass.
    #[schemars(extend("unit" = "N·s/m"))]
    pub dampings: Vec<f64>,
    /// Static uplift force F₀ [N]: the contact force at standstill.
    #[schemars(extend("unit" = "N"))]
    pub static_force: f64,
    /// Aerodynamic uplift a v² + b v + c, given as (a, b, c) [N·s²/m², N·s/m, N].
    #[serde(default)]
    #[schemars(extend("unit" = ["N·s²/m²", "N·s/m", "N"]))]
    pub aerodynamic: [f64; 3],
    /// Stiffness of the contact between the head and the wire [N/m].
    #[serde(default = "default_contact_stiffness")]
    #[schemars(extend("unit" = "N/m"))]
    pub contact_stiffness: f64,
    /// Damping of the contact [N·s/m].
    #[serde(default)]
    #[schemars(extend("unit" = "N·s/m"))]
    pub contact_damping: f64,
}

fn default_contact_stiffness() -> f64 {
    5e4
}
