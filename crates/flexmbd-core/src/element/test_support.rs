//! What the elements' tests share: a reproducible random sequence, a steel wire's section and a
//! planar arc's nodal data.

use super::ancf_beam_2d::{BeamIntegration, BeamProperties};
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

/// The Gauss points of the batched kernels' tests: 5 axial, 3 bending.
pub(super) const GRADED_POINTS: BeamIntegration = BeamIntegration {
    axial_points: 5,
    bending_points: 3,
};

/// The steel wire's section with damping β and a random pre-strain of up to 1e-3.
pub(super) fn graded_properties(rng: &mut Splitmix, beta: f64) -> BeamProperties {
    BeamProperties {
        damping_beta: beta,
        prestrain: 1e-3 * rng.next(),
        ..props()
    }
}

/// Random velocities of elements of the lengths `lengths` [m] with nodal vectors of `d`
/// components, one element after the other: up to l per second on positions, 1 on slopes.
pub(super) fn graded_velocities(rng: &mut Splitmix, lengths: impl Iterator<Item = f64>, d: usize) -> Vec<f64> {
    lengths
        .flat_map(|l| (0..4 * d).map(move |i| if i % (2 * d) < d { l } else { 1.0 }))
        .map(|scale| scale * rng.next())
        .collect()
}
