//! Mean-stress correction: a cycle of range Δσ and mean σ_m is mapped to the fully reversed
//! (σ_m = 0) range of equal damage.
//!
//! All formulas are written in amplitudes, σ_a = Δσ/2 and σ_max = σ_m + σ_a, giving the
//! equivalent fully reversed amplitude σ_ar; the result is the range 2σ_ar. A zero range (no
//! cycle) maps to zero whatever the mean, and a fully reversed cycle (σ_m = 0) is returned
//! unchanged, exactly, by every correction.

use crate::error::{non_negative, positive, FatigueError};
use crate::stress::StressRange;

/// Mean-stress correction model; strengths in Pa.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum MeanStressCorrection {
    /// σ_ar = σ_a.
    #[default]
    None,
    /// Goodman: σ_ar = σ_a / (1 − σ_m/σ_u).
    Goodman {
        /// Ultimate tensile strength σ_u.
        ultimate: f64,
    },
    /// Gerber: σ_ar = σ_a / (1 − (σ_m/σ_u)²).
    Gerber {
        /// Ultimate tensile strength σ_u.
        ultimate: f64,
    },
    /// Soderberg: σ_ar = σ_a / (1 − σ_m/σ_y).
    Soderberg {
        /// Yield strength σ_y.
        yield_strength: f64,
    },
    /// Morrow: σ_ar = σ_a / (1 − σ_m/σ′_f).
    Morrow {
        /// Fatigue strength coefficient σ′_f.
        sigma_f_prime: f64,
    },
    /// Smith–Watson–Topper: σ_ar = √(σ_max σ_a).
    Swt,
    /// Walker: σ_ar = σ_max^{1−γ} σ_a^γ; γ = 0.5 is SWT, γ = 1 is no correction.
    Walker {
        /// Walker exponent γ, 0 ≤ γ ≤ 1.
        gamma: f64,
    },
}

impl MeanStressCorrection {
    /// Equivalent fully reversed range of a cycle of `range` and `mean` (Pa).
    ///
    /// Goodman, Gerber, Soderberg and Morrow take no benefit from a compressive mean: σ_m < 0
    /// is treated as σ_m = 0 (σ_ar = σ_a; in particular Gerber's parabola, even in σ_m, is not
    /// allowed to penalise compression). A tensile mean at or beyond their limiting strength is
    /// static failure, reported as an error. SWT and Walker use σ_max, so compressive means do
    /// reduce the range; σ_max ≤ 0 (a cycle entirely in compression) gives zero (no damage).
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] for a negative or non-finite range, a non-finite
    /// mean or invalid parameters (see [`validate`](Self::validate));
    /// [`FatigueError::StaticFailure`] for a cycle of non-zero range whose mean reaches the
    /// limiting strength; [`FatigueError::Overflow`] if the equivalent range exceeds f64.
    pub fn equivalent_range(&self, range: StressRange, mean: f64) -> Result<StressRange, FatigueError> {
        self.validate()?;
        let range = non_negative("stress range", range.0)?;
        if !mean.is_finite() {
            return Err(FatigueError::InvalidParameter {
                name: "mean stress",
                value: mean,
                expected: "a finite value",
            });
        }
        if range == 0.0 || mean == 0.0 {
            // No cycle, or a fully reversed one: exact even where σ_a = Δσ/2 rounds to zero.
            return Ok(StressRange(range));
        }
        let tensile = mean.max(0.0);
        // Goodman to Morrow scale σ_a by a factor, so they scale Δσ by it.
        let equivalent = match *self {
            Self::None => range,
            Self::Goodman { ultimate } => {
                range / (1.0 - below_strength("Goodman", tensile, "ultimate strength", ultimate)?)
            }
            Self::Gerber { ultimate } => {
                range / (1.0 - below_strength("Gerber", tensile, "ultimate strength", ultimate)?.powi(2))
            }
            Self::Soderberg { yield_strength } => {
                range / (1.0 - below_strength("Soderberg", tensile, "yield strength", yield_strength)?)
            }
            Self::Morrow { sigma_f_prime } => {
                range / (1.0 - below_strength("Morrow", tensile, "fatigue strength coefficient", sigma_f_prime)?)
            }
            Self::Swt => 2.0 * walker(0.5 * range, mean, 0.5),
            Self::Walker { gamma } => 2.0 * walker(0.5 * range, mean, gamma),
        };
        if equivalent.is_finite() {
            Ok(StressRange(equivalent))
        } else {
            Err(FatigueError::Overflow {
                quantity: format!("equivalent range of the cycle of range {range:e} Pa and mean {mean:e} Pa"),
            })
        }
    }

    /// Checks the parameters: strengths finite and > 0, Walker's γ in [0, 1].
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] naming the parameter.
    pub fn validate(&self) -> Result<(), FatigueError> {
        match *self {
            Self::None | Self::Swt => Ok(()),
            Self::Goodman { ultimate } | Self::Gerber { ultimate } => positive("ultimate strength", ultimate).map(drop),
            Self::Soderberg { yield_strength } => positive("yield strength", yield_strength).map(drop),
            Self::Morrow { sigma_f_prime } => positive("sigma_f_prime", sigma_f_prime).map(drop),
            Self::Walker { gamma } if (0.0..=1.0).contains(&gamma) => Ok(()),
            Self::Walker { gamma } => Err(FatigueError::InvalidParameter {
                name: "Walker gamma",
                value: gamma,
                expected: "0 <= gamma <= 1",
            }),
        }
    }
}

/// σ_m/σ_limit of a tensile mean below the limiting strength; static failure at or above it.
fn below_strength(
    correction: &'static str,
    tensile_mean: f64,
    strength_name: &'static str,
    strength: f64,
) -> Result<f64, FatigueError> {
    if tensile_mean < strength {
        Ok(tensile_mean / strength)
    } else {
        Err(FatigueError::StaticFailure {
            correction,
            mean: tensile_mean,
            strength_name,
            strength,
        })
    }
}

/// σ_max^{1−γ} σ_a^γ, written σ_a (σ_max/σ_a)^{1−γ} so that σ_m = 0 is exact (as the product
/// of powers when σ_max/σ_a overflows, e.g. for an amplitude that rounds to zero); zero for
/// σ_max ≤ 0.
fn walker(amplitude: f64, mean: f64, gamma: f64) -> f64 {
    let maximum = mean + amplitude;
    let ratio = maximum / amplitude;
    if maximum <= 0.0 {
        0.0
    } else if ratio.is_finite() {
        amplitude * ratio.powf(1.0 - gamma)
    } else {
        maximum.powf(1.0 - gamma) * amplitude.powf(gamma)
    }
}
