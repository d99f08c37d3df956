//! Finite elements: the planar ANCF beam element, the spatial ANCF cable element, the cubic
//! Hermite shape functions of their position field and their strain measures (a rigid body
//! needs no element: see [`crate::system::RigidBody`]).

pub mod ancf_beam_2d;
pub mod ancf_cable_3d;
mod gauss_points;
pub mod hermite;
pub mod strain_measure;
#[cfg(test)]
mod test_support;
