//! What the elements' tests share: a reproducible random sequence, a steel wire's section and a
//! planar arc's nodal data.

use super::ancf_beam_2d::BeamProperties;
use crate::math::Vec8;

/// Deterministic uniform numbers in [−1, 1) (splitmix64), so the tests are reproducible.
pub(super) struct Splitmix(pub u64);

impl Splitmix {
    pub(super) fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A steel wire of 1 mm diameter (E = 207 GPa, ρ = 7957.7 kg/m³), undamped, without pre-tension.
pub(super) fn props() -> BeamProperties {
    BeamProperties {
        axial_stiffness: 2.07e11 * 785.4e-9,
        bending_stiffness: 2.07e11 * 4.909e-14,
        mass_per_length: 7957.7 * 785.4e-9,
        damping_beta: 0.0,
        prestrain: 0.0,
    }
}

/// Hermite data of a circular arc of radius `r` starting at the origin along +x, turning left.
pub(super) fn arc(l: f64, r: f64) -> Vec8 {
    let phi = l / r;
    Vec8::from_column_slice(&[
        0.0,
        0.0,
        1.0,
        0.0,
        r * phi.sin(),
        r * (1.0 - phi.cos()),
        phi.cos(),
        phi.sin(),
    ])
}
