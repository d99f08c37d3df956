//! Finite elements: the planar ANCF beam element and the cubic Hermite shape functions of its
//! position field and its strain measures (a rigid body needs no element: see
//! [`crate::system::RigidBody`]).

pub mod ancf_beam_2d;
pub mod hermite;
pub mod strain_measure;
