//! An overhead contact line (a catenary), declared as the line's designer gives it; the core
//! expands it into ordinary beams, springs, loads and joints (see [`crate::catenary`]).

use super::section::SectionSpec;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A contact wire hung from a messenger wire by droppers, over equal spans between supports along
/// +x. Both wires are held at the first support and tensioned by a balance weight at the last
/// (a constant force T along +x, the wire free to move along x there); at the supports between,
/// the contact wire hangs on a steady arm and the messenger on its support. The droppers' lengths
/// are found so that the static equilibrium under gravity has the contact wire at the designed
/// heights: the supports' height, sagging by `presag` · 4 ξ (1 − ξ) at ξ = x/L along each span.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CatenarySpec {
    /// Unique name of the line; its items are named `NAME.contact_wire`, `NAME.messenger`,
    /// `NAME.dropper.S.J` (span S, dropper J, from 1), `NAME.steady_arm.K` and
    /// `NAME.messenger_support.K` (support K, from 0 at the first).
    pub name: String,
    /// Number of spans.
    pub spans: usize,
    /// Length of a span L [m].
    #[schemars(extend("unit" = "m"))]
    pub span_length: f64,
    /// The contact wire's point (x, y) at the first support [m].
    #[serde(default)]
    #[schemars(extend("unit" = "m"))]
    pub start: [f64; 2],
    /// System height: the messenger above the contact wire at the supports [m].
    #[schemars(extend("unit" = "m"))]
    pub encumbrance: f64,
    /// The contact wire's designed sag at mid-span below the supports' height [m] (a parabola
    /// over each span; 0: level).
    #[serde(default)]
    #[schemars(extend("unit" = "m"))]
    pub presag: f64,
    /// The contact wire.
    pub contact_wire: WireSpec,
    /// The messenger (catenary) wire.
    pub messenger: WireSpec,
    /// The droppers, the same in every span.
    pub droppers: DropperSpec,
    /// The steady arms at the supports between the first and the last.
    #[serde(default)]
    pub steady_arm: SupportSpec,
    /// The messenger's supports between the first and the last: elastic with a mass, or (None)
    /// held at their height.
    #[serde(default)]
    pub messenger_support: Option<SupportSpec>,
    /// Elements of each wire between neighbouring droppers or a support and a dropper.
    #[serde(default = "default_elements_per_interval")]
    pub elements_per_interval: usize,
    /// Length of the elements beside each dropper's clamp and support [m]; the others grow
    /// geometrically towards the middle of each interval (None: equal elements). The wire's
    /// bending at a clamp decays over √(EI/T) (0.1 m for 20 kN and 195 N·m²): elements of about
    /// half that resolve the clamp's stress.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(extend("unit" = "m"))]
    pub clamp_element_length: Option<f64>,
    /// The evaluation section: its first and last span, from 1 (None: the two central spans,
    /// EN 50318). The line records there, at every output, the contact wire's position at each
    /// support (sensor `NAME.support.K`) and its fibre stress at each dropper's clamp and steady
    /// arm (`NAME.clamp_stress.S.J.top|bottom`, `NAME.steady_arm_stress.K.top|bottom`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evaluation_spans: Option<[usize; 2]>,
}

/// A wire of the line: an ANCF beam under a tension held by a balance weight.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WireSpec {
    /// Tension T [N] (the balance weight's force).
    #[schemars(extend("unit" = "N"))]
    pub tension: f64,
    /// Young's modulus E [Pa].
    #[schemars(extend("unit" = "Pa"))]
    pub youngs_modulus: f64,
    /// Density ρ [kg/m³] (ρA is the line mass).
    #[schemars(extend("unit" = "kg/m³"))]
    pub density: f64,
    /// The cross-section (EI is its bending stiffness).
    pub section: SectionSpec,
    /// Stiffness-proportional damping β [s] (Kelvin–Voigt, σ_d = β E ε̇).
    #[serde(default)]
    #[schemars(extend("unit" = "s"))]
    pub damping_beta: f64,
    /// Mass of a dropper's clamp on this wire [kg].
    #[serde(default)]
    #[schemars(extend("unit" = "kg"))]
    pub clamp_mass: f64,
}

/// The droppers of every span: one-way springs from the contact wire up to the messenger.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DropperSpec {
    /// Distances of the droppers from the span's first support [m], increasing, inside the span.
    #[schemars(extend("unit" = "m"))]
    pub positions: Vec<f64>,
    /// Stiffness in tension k [N/m]; slack, a dropper carries nothing.
    #[schemars(extend("unit" = "N/m"))]
    pub stiffness: f64,
    /// Damping c [N·s/m] while taut.
    #[serde(default)]
    #[schemars(extend("unit" = "N·s/m"))]
    pub damping: f64,
    /// Mass of a dropper [kg], half lumped at each end.
    #[serde(default)]
    #[schemars(extend("unit" = "kg"))]
    pub mass: f64,
}

/// A support of a wire: a mass lumped on the wire and a vertical spring–damper to the ground,
/// preloaded by the force that holds the wire at its designed height.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SupportSpec {
    /// Mass lumped on the wire [kg].
    #[serde(default)]
    #[schemars(extend("unit" = "kg"))]
    pub mass: f64,
    /// Vertical stiffness [N/m] (0: the preload alone, a support free to rise).
    #[serde(default)]
    #[schemars(extend("unit" = "N/m"))]
    pub stiffness: f64,
    /// Vertical damping [N·s/m].
    #[serde(default)]
    #[schemars(extend("unit" = "N·s/m"))]
    pub damping: f64,
}

fn default_elements_per_interval() -> usize {
    4
}

impl CatenarySpec {
    /// The evaluation section's first and last span (from 1): `evaluation_spans`, or the two
    /// central spans (the one span of a one-span line).
    pub fn evaluation_spans(&self) -> [usize; 2] {
        self.evaluation_spans.unwrap_or_else(|| {
            let first = self.spans.saturating_sub(2) / 2 + 1;
            [first, (first + 1).min(self.spans)]
        })
    }
}
