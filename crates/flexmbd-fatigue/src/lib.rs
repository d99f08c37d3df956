//! Fatigue analysis of stress histories.
//!
//! - [`rainflow`]: rainflow cycle counting (ASTM E1049-85), one-shot or streaming, with residue
//!   policies and a hysteresis gate;
//! - [`sn_curve`]: piecewise log-linear S–N curves (Basquin, knees, Haibach, cut-off; Eurocode 3
//!   and IIW presets);
//! - [`mean_stress`]: mean-stress corrections (Goodman, Gerber, Soderberg, Morrow, SWT, Walker);
//! - [`damage`]: Palmgren–Miner damage, damage-equivalent range, life and duty cycles;
//! - [`stress`]: the [`StressRange`] / [`StressAmplitude`] types that keep the two apart.
//!
//! Stresses are in Pa throughout.
//!
//! ```
//! use flexmbd_fatigue::{
//!     count_cycles, miner_damage, MeanStressCorrection, RainflowOptions, SnCurve,
//! };
//!
//! let stress = [0.0, 120e6, -40e6, 80e6, -100e6, 60e6, 0.0];
//! let cycles = count_cycles(&stress, &RainflowOptions::default())?;
//! let curve = SnCurve::eurocode3(71e6)?;
//! let damage = miner_damage(&cycles, &curve, &MeanStressCorrection::None)?;
//! assert!(damage.total > 0.0 && damage.life_repeats().is_finite());
//! # Ok::<(), flexmbd_fatigue::FatigueError>(())
//! ```

#![warn(missing_docs)]

pub mod damage;
pub mod error;
pub mod mean_stress;
pub mod rainflow;
pub mod sn_curve;
pub mod stress;

pub use damage::{damage_equivalent_range, miner_damage, DamageResult, DutyBlock, DutyCycle};
pub use error::FatigueError;
pub use mean_stress::MeanStressCorrection;
pub use rainflow::{
    count_cycles, count_cycles_with_residue, turning_points, Cycle, RainflowCounter, RainflowOptions, Residue,
    ResiduePolicy, MAX_SAMPLE,
};
pub use sn_curve::SnCurve;
pub use stress::{StressAmplitude, StressRange};
