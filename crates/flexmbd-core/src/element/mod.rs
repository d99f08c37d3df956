//! Finite elements: the planar ANCF beam element, the spatial ANCF cable element, the cubic
//! Hermite shape functions of their position field and their strain measures (a rigid body
//! needs no element: see [`crate::system::RigidBody`]).

pub mod ancf_beam_2d;
pub mod ancf_cable_3d;
mod gauss_points;
pub mod hermite;
pub mod lanes;
pub mod strain_measure;
#[cfg(test)]
mod test_support;

use ancf_beam_2d::ElementForces;
use nalgebra::{SMatrix, SVector};

/// What the assembly asks of a beam element with `N` nodal coordinates (8 for the planar beam, 12
/// for the spatial cable; an element with torsional coordinates would be a third), SI units.
pub trait BeamElement<const N: usize> {
    /// Consistent mass matrix M [kg on positions].
    fn mass_matrix(&self) -> SMatrix<f64, N, N>;
    /// Strain energy U(e) [J].
    fn strain_energy(&self, e: &SVector<f64, N>) -> f64;
    /// Elastic plus damping force at (e, ė), with the tangent and damping matrices on request.
    fn evaluate(&self, e: &SVector<f64, N>, e_dot: &SVector<f64, N>, tangent: bool, out: &mut ElementForces<N>);
    /// Whether it has Kelvin–Voigt damping (a damping matrix).
    fn damped(&self) -> bool;
}

/// [`BeamElement`] for an element type `$t` of `$n` coordinates by its own methods of those names.
macro_rules! beam_element {
    ($t:ty, $n:literal) => {
        impl BeamElement<$n> for $t {
            fn mass_matrix(&self) -> SMatrix<f64, $n, $n> {
                <$t>::mass_matrix(self)
            }
            fn strain_energy(&self, e: &SVector<f64, $n>) -> f64 {
                <$t>::strain_energy(self, e)
            }
            fn evaluate(
                &self,
                e: &SVector<f64, $n>,
                e_dot: &SVector<f64, $n>,
                tangent: bool,
                out: &mut ElementForces<$n>,
            ) {
                <$t>::evaluate(self, e, e_dot, tangent, out)
            }
            fn damped(&self) -> bool {
                self.properties.damping_beta != 0.0
            }
        }
    };
}

beam_element!(ancf_beam_2d::AncfBeam2d, 8);
beam_element!(ancf_cable_3d::AncfCable3d, 12);
