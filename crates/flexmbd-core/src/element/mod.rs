//! Finite elements: the planar ANCF beam element and the cubic Hermite shape functions of its
//! position field (a rigid body needs no element: see [`crate::system::RigidBody`]).

pub mod ancf_beam_2d;
pub mod hermite;
