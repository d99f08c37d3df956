//! How far the consistent start-up moved the given initial state: the projection of the initial
//! velocities onto the joints and drivers, Φ_q Δv = −(Φ_q v₀ + Φ_t), with Δv of least kinetic
//! energy (M Δv + Φ_qᵀ μ = 0). A large Δv means the model was started far from the motion its
//! drives impose — e.g. a crank driven at full speed from t = 0 with its rod at rest — and the
//! start then gives the parts an impulse that no real mechanism sees.

use crate::system::System;

/// A velocity correction larger than this fraction of the largest initial velocity (after the
/// projection) is reported.
pub const VELOCITY_CORRECTION_WARNING: f64 = 0.01;
/// Corrections up to this size [m/s, rad/s, 1/s] are round-off, whatever the velocities.
pub const VELOCITY_CORRECTION_FLOOR: f64 = 1e-9;

/// The largest change the start-up made to an initial velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StartUpCorrection {
    /// max |Δv_i| [m/s, rad/s or 1/s].
    pub largest: f64,
    /// The coordinate i where it occurred.
    pub coordinate: usize,
    /// max |v_i| after the projection [m/s, rad/s or 1/s].
    pub scale: f64,
}

impl StartUpCorrection {
    /// The correction Δv applied to the initial velocities `v` (after the projection).
    pub fn new(correction: &[f64], v: &[f64]) -> Self {
        let (coordinate, largest) = correction
            .iter()
            .map(|d| d.abs())
            .enumerate()
            .fold((0, 0.0), |best, (i, d)| if d > best.1 { (i, d) } else { best });
        let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        StartUpCorrection {
            largest,
            coordinate,
            scale,
        }
    }

    /// A warning when the correction exceeds [`VELOCITY_CORRECTION_WARNING`] of the velocities
    /// and [`VELOCITY_CORRECTION_FLOOR`].
    pub fn warning(&self, system: &System) -> Option<String> {
        if self.largest <= VELOCITY_CORRECTION_WARNING * self.scale || self.largest <= VELOCITY_CORRECTION_FLOOR {
            return None;
        }
        Some(format!(
            "start-up: the initial velocities did not meet the joints and drivers at t = 0; the projection changed {} by {:.4e} (the largest initial velocity is {:.4e}), an impulse that excites vibrations and stresses a smooth start does not have; give the bodies and beams the initial velocities of the drives' motion (add_rigid_body(velocity=…), add_beam(velocity=…, angular_velocity=…, about=…)) or start the drives smoothly (a ramp of the speed)",
            system.coordinate_name(self.coordinate),
            self.largest,
            self.scale
        ))
    }
}
