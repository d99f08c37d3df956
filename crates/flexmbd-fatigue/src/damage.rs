//! Palmgren–Miner linear damage accumulation, damage-equivalent range and life.

use crate::error::{non_negative, positive, FatigueError};
use crate::mean_stress::MeanStressCorrection;
use crate::rainflow::Cycle;
use crate::sn_curve::SnCurve;
use crate::stress::StressRange;

/// Miner damage of a stress history.
#[derive(Debug, Clone, PartialEq)]
pub struct DamageResult {
    /// D = Σ n_i / N_i; failure is predicted at D = 1.
    pub total: f64,
    /// n_i / N_i of each cycle, in the order of the cycles given.
    pub per_cycle: Vec<f64>,
}

impl DamageResult {
    /// Life in repeats of the history, 1/D (infinite for D = 0).
    pub fn life_repeats(&self) -> f64 {
        self.total.recip()
    }

    /// Life in hours, (1/D) T/3600, for a history lasting `history_duration` seconds.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless the duration is finite and positive.
    pub fn life_hours(&self, history_duration: f64) -> Result<f64, FatigueError> {
        Ok(self.life_repeats() * positive("history duration", history_duration)? / 3600.0)
    }
}

/// Palmgren–Miner damage D = Σ n_i / N(Δσ_eq,i), with n_i the cycle count (1 or 1/2) and
/// Δσ_eq,i the range of cycle i after the mean-stress `correction`.
///
/// # Errors
/// [`FatigueError::InvalidParameter`] for a cycle with a negative or non-finite range or count,
/// a non-finite mean, or invalid correction parameters; the errors of
/// [`MeanStressCorrection::equivalent_range`]; [`FatigueError::Overflow`] for a damage beyond f64
/// (a range so large that N underflows to zero).
pub fn miner_damage(
    cycles: &[Cycle],
    curve: &SnCurve,
    correction: &MeanStressCorrection,
) -> Result<DamageResult, FatigueError> {
    let per_cycle = cycles
        .iter()
        .enumerate()
        .map(|(i, cycle)| {
            let count = non_negative("cycle count", cycle.count)?;
            let range = correction.equivalent_range(StressRange(cycle.range), cycle.mean)?;
            let damage = if count == 0.0 {
                0.0
            } else {
                count / curve.cycles_to_failure(range)
            };
            finite(damage, || {
                format!("damage of cycle {i} (equivalent range {:e} Pa, count {count})", range.0)
            })
        })
        .collect::<Result<Vec<f64>, FatigueError>>()?;
    let total = finite(per_cycle.iter().fold(0.0, |d, n| d + n), || "total damage".into())?;
    Ok(DamageResult { total, per_cycle })
}

/// `Ok(value)` if finite, else [`FatigueError::Overflow`] for the quantity `what` describes.
fn finite(value: f64, what: impl FnOnce() -> String) -> Result<f64, FatigueError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(FatigueError::Overflow { quantity: what() })
    }
}

/// Damage-equivalent range Δσ_eq = (Σ n_i Δσ_i^m / N_eq)^{1/m}: the constant range that, applied
/// `n_eq` times, does the damage of `cycles` on a single-slope curve of slope `m`. Mean stress
/// is not corrected.
///
/// # Errors
/// [`FatigueError::InvalidParameter`] unless `m` and `n_eq` are finite and positive and every
/// range and count finite and non-negative; [`FatigueError::Overflow`] for a result beyond f64.
pub fn damage_equivalent_range(cycles: &[Cycle], m: f64, n_eq: f64) -> Result<StressRange, FatigueError> {
    let m = positive("S-N slope", m)?;
    let n_eq = positive("equivalent cycles", n_eq)?;
    let mut largest = 0.0_f64;
    for cycle in cycles {
        non_negative("cycle count", cycle.count)?;
        largest = largest.max(non_negative("stress range", cycle.range)?);
    }
    if largest == 0.0 {
        return Ok(StressRange(0.0));
    }
    // Scaled by the largest range so that Δσ^m cannot overflow.
    let sum: f64 = cycles.iter().map(|c| c.count * (c.range / largest).powf(m)).sum();
    let range = finite(largest * (sum / n_eq).powf(m.recip()), || {
        "damage-equivalent range".into()
    })?;
    Ok(StressRange(range))
}

/// One block of a [`DutyCycle`]: a history repeated a number of times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DutyBlock {
    /// Miner damage of one repeat of the history.
    pub damage_per_repeat: f64,
    /// Repeats of the history per duty cycle.
    pub repeats: f64,
}

/// A duty cycle made of blocks of repeated histories; its damage is D = Σ_b D_b r_b.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DutyCycle {
    blocks: Vec<DutyBlock>,
}

impl DutyCycle {
    /// An empty duty cycle.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a history of damage `damage_per_repeat` repeated `repeats` times.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] for a negative or NaN damage (infinite is allowed)
    /// or a negative or non-finite number of repeats.
    pub fn add_repeats(&mut self, damage_per_repeat: f64, repeats: f64) -> Result<(), FatigueError> {
        if damage_per_repeat.is_nan() || damage_per_repeat < 0.0 {
            return Err(FatigueError::InvalidParameter {
                name: "damage per repeat",
                value: damage_per_repeat,
                expected: "a value >= 0",
            });
        }
        self.blocks.push(DutyBlock {
            damage_per_repeat,
            repeats: non_negative("repeats", repeats)?,
        });
        Ok(())
    }

    /// Adds a history of damage `damage_per_repeat` and duration `history_duration` (s)
    /// applied for `exposure_time` (s) per duty cycle: exposure_time / history_duration repeats.
    ///
    /// # Errors
    /// As [`add_repeats`](Self::add_repeats), and unless the duration is finite and positive
    /// and the exposure finite and non-negative.
    pub fn add_exposure(
        &mut self,
        damage_per_repeat: f64,
        history_duration: f64,
        exposure_time: f64,
    ) -> Result<(), FatigueError> {
        let repeats = non_negative("exposure time", exposure_time)? / positive("history duration", history_duration)?;
        self.add_repeats(damage_per_repeat, repeats)
    }

    /// The blocks, in the order added.
    pub fn blocks(&self) -> &[DutyBlock] {
        &self.blocks
    }

    /// Damage of one duty cycle, D = Σ_b D_b r_b (a block with no repeats adds nothing).
    pub fn damage(&self) -> f64 {
        self.blocks
            .iter()
            .filter(|b| b.repeats > 0.0)
            .fold(0.0, |d, b| d + b.damage_per_repeat * b.repeats)
    }

    /// Life in duty cycles, 1/D (infinite for D = 0).
    pub fn life_repeats(&self) -> f64 {
        self.damage().recip()
    }

    /// Life in hours, (1/D) T/3600, for a duty cycle lasting `duty_cycle_duration` seconds.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless the duration is finite and positive.
    pub fn life_hours(&self, duty_cycle_duration: f64) -> Result<f64, FatigueError> {
        Ok(self.life_repeats() * positive("duty cycle duration", duty_cycle_duration)? / 3600.0)
    }
}
