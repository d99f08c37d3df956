//! S–N (Wöhler) curves, piecewise linear in log N – log Δσ.
//!
//! On segment i, N = N_i (Δσ_i / Δσ)^{m_i}; segments meet at knees given in cycles. Below an
//! optional cut-off (endurance limit) N = ∞. The curve is stored in stress range; every stress
//! it takes or returns is a [`StressRange`] or a [`StressAmplitude`], converted by Δσ = 2σ_a.

use crate::error::{positive, FatigueError};
use crate::stress::{StressAmplitude, StressRange};

/// A piecewise log-linear S–N curve with an optional cut-off.
#[derive(Debug, Clone, PartialEq)]
pub struct SnCurve {
    /// One per segment, by increasing N; each with its slope and a point on it.
    segments: Vec<Segment>,
    /// Ranges strictly below this have infinite life (0 = no cut-off).
    cutoff: f64,
}

/// ln N = ln_cycles + m (ln_range − ln Δσ). For every segment but the first, the point is the
/// knee where it begins.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    m: f64,
    ln_range: f64,
    ln_cycles: f64,
}

impl SnCurve {
    /// Curve through `reference` at `reference_cycles`, with slopes `slopes[i]` (m_i > 0,
    /// N ∝ Δσ^{−m_i}) separated by `knees` (cycles, strictly increasing,
    /// `knees.len() == slopes.len() − 1`). The reference may lie on any segment.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] for a non-positive or non-finite stress, cycle number,
    /// slope or knee, or knees not strictly increasing; [`FatigueError::SegmentCount`] for
    /// no slope or a wrong number of knees; [`FatigueError::Overflow`] for a knee stress beyond
    /// f64.
    pub fn new(
        reference: impl Into<StressRange>,
        reference_cycles: f64,
        slopes: &[f64],
        knees: &[f64],
    ) -> Result<Self, FatigueError> {
        let ln_reference = positive("reference stress", reference.into().0)?.ln();
        let ln_reference_cycles = positive("reference cycles", reference_cycles)?.ln();
        if slopes.is_empty() || knees.len() + 1 != slopes.len() {
            return Err(FatigueError::SegmentCount {
                slopes: slopes.len(),
                knees: knees.len(),
            });
        }
        for &m in slopes {
            positive("S-N slope", m)?;
        }
        let mut ln_knees = Vec::with_capacity(knees.len());
        for &knee in knees {
            let ln_knee = positive("knee cycles", knee)?.ln();
            if ln_knees.last().is_some_and(|&before| ln_knee <= before) {
                return Err(FatigueError::InvalidParameter {
                    name: "knee cycles",
                    value: knee,
                    expected: "knees strictly increasing",
                });
            }
            ln_knees.push(ln_knee);
        }
        // Segment holding the reference, then the knee stresses outward from it.
        let home = ln_knees.iter().take_while(|&&k| k < ln_reference_cycles).count();
        let mut ln_knee_ranges = vec![0.0; ln_knees.len()];
        for k in home..ln_knees.len() {
            let (from_range, from_cycles) = if k == home {
                (ln_reference, ln_reference_cycles)
            } else {
                (ln_knee_ranges[k - 1], ln_knees[k - 1])
            };
            ln_knee_ranges[k] = from_range - (ln_knees[k] - from_cycles) / slopes[k];
        }
        for k in (0..home).rev() {
            let (from_range, from_cycles) = if k + 1 == home {
                (ln_reference, ln_reference_cycles)
            } else {
                (ln_knee_ranges[k + 1], ln_knees[k + 1])
            };
            ln_knee_ranges[k] = from_range + (from_cycles - ln_knees[k]) / slopes[k + 1];
        }
        if ln_knee_ranges.iter().any(|x| !x.is_finite()) {
            return Err(FatigueError::Overflow {
                quantity: "stress at a knee of the S-N curve (a slope is too close to zero)".into(),
            });
        }
        let segments = slopes
            .iter()
            .enumerate()
            .map(|(i, &m)| {
                let (ln_range, ln_cycles) = match i {
                    0 if home == 0 => (ln_reference, ln_reference_cycles),
                    0 => (ln_knee_ranges[0], ln_knees[0]),
                    _ => (ln_knee_ranges[i - 1], ln_knees[i - 1]),
                };
                Segment { m, ln_range, ln_cycles }
            })
            .collect();
        Ok(SnCurve { segments, cutoff: 0.0 })
    }

    /// Basquin's law σ_a = σ′_f (2N)^b (amplitude based; N cycles, 2N reversals), one segment
    /// of slope m = −1/b through σ_a = σ′_f at N = 1/2.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless σ′_f > 0 and b < 0, both finite, and the slope
    /// −1/b finite.
    pub fn basquin(sigma_f_prime: f64, b: f64) -> Result<Self, FatigueError> {
        let m = -1.0 / b;
        if !(b.is_finite() && b < 0.0 && m.is_finite()) {
            return Err(FatigueError::InvalidParameter {
                name: "Basquin exponent b",
                value: b,
                expected: "a finite value < 0 (and not so close to 0 that -1/b overflows)",
            });
        }
        Self::new(
            StressAmplitude(positive("sigma_f_prime", sigma_f_prime)?),
            0.5,
            &[m],
            &[],
        )
    }

    /// Haibach's continuation: slope `m` down to the knee at `knee_cycles`, then 2m − 1.
    ///
    /// # Errors
    /// As [`SnCurve::new`].
    pub fn haibach(
        reference: impl Into<StressRange>,
        reference_cycles: f64,
        m: f64,
        knee_cycles: f64,
    ) -> Result<Self, FatigueError> {
        Self::new(reference, reference_cycles, &[m, 2.0 * m - 1.0], &[knee_cycles])
    }

    /// Eurocode 3, EN 1993-1-9:2005 §7.1 and Fig. 7.1, direct stress ranges. `detail_category`
    /// is Δσ_C in Pa (e.g. 71e6 for detail category 71), the range at N = 2·10⁶. Encoded:
    /// m = 3 up to N_D = 5·10⁶ (Δσ_D = (2/5)^{1/3} Δσ_C ≈ 0.737 Δσ_C), m = 5 up to
    /// N_L = 10⁸, and the cut-off limit Δσ_L = (5/100)^{1/5} Δσ_D ≈ 0.405 Δσ_C below which
    /// ranges do no damage. Partial factors γ_Mf are not applied.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless `detail_category` is finite and positive.
    pub fn eurocode3(detail_category: f64) -> Result<Self, FatigueError> {
        Self::new(StressRange(detail_category), 2e6, &[3.0, 5.0], &[5e6])?.with_endurance_limit_at(1e8)
    }

    /// IIW recommendations for fatigue design of welded joints (Hobbacher, 2nd ed. 2016,
    /// §3.2), steel, normal stress. `fat` is the FAT class in Pa (e.g. 90e6 for FAT 90), the
    /// range at N = 2·10⁶. Encoded: m = 3 up to the knee at 10⁷ cycles, then m = 22 (the
    /// variable-amplitude continuation); no cut-off. For the constant-amplitude fatigue limit
    /// add `.with_endurance_limit_at(1e7)`.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless `fat` is finite and positive.
    pub fn iiw_steel(fat: f64) -> Result<Self, FatigueError> {
        Self::new(StressRange(fat), 2e6, &[3.0, 22.0], &[1e7])
    }

    /// Sets the cut-off: ranges strictly below `stress` have N = ∞. Replaces any earlier one.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless `stress` is finite and positive.
    pub fn with_cutoff(mut self, stress: impl Into<StressRange>) -> Result<Self, FatigueError> {
        self.cutoff = positive("cut-off stress", stress.into().0)?;
        Ok(self)
    }

    /// Endurance limit at `cycles`: the cut-off is set to the range of the curve at `cycles`,
    /// so the curve ends there and N = ∞ below it.
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless `cycles` is finite and positive.
    pub fn with_endurance_limit_at(self, cycles: f64) -> Result<Self, FatigueError> {
        let limit = self.range_at(positive("endurance cycles", cycles)?)?;
        self.with_cutoff(limit)
    }

    /// Cycles to failure N(Δσ); an amplitude is converted with Δσ = 2σ_a. Infinite for a
    /// range at or below zero or below the cut-off; NaN for NaN.
    pub fn cycles_to_failure(&self, stress: impl Into<StressRange>) -> f64 {
        let range = stress.into().0;
        if range <= 0.0 || range < self.cutoff {
            return f64::INFINITY;
        }
        let ln_range = range.ln();
        let mut i = 0;
        while i + 1 < self.segments.len() && ln_range < self.segments[i + 1].ln_range {
            i += 1;
        }
        let s = self.segments[i];
        (s.ln_cycles + s.m * (s.ln_range - ln_range)).exp()
    }

    /// Range Δσ(N) of the sloped curve at `cycles` (the cut-off is not applied).
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] unless `cycles` is finite and positive.
    pub fn range_at(&self, cycles: f64) -> Result<StressRange, FatigueError> {
        let ln_cycles = positive("cycles", cycles)?.ln();
        let mut i = 0;
        while i + 1 < self.segments.len() && ln_cycles > self.segments[i + 1].ln_cycles {
            i += 1;
        }
        let s = self.segments[i];
        Ok(StressRange((s.ln_range - (ln_cycles - s.ln_cycles) / s.m).exp()))
    }
}
