//! Step-size control of generalized-α from a local error estimate.
//!
//! The local error of the coordinates over a step of size h is the Newmark truncation term
//! e = (β − 1/6) h³ q⃛ (Zienkiewicz & Xie 1991, Earthq. Eng. Struct. Dyn. 20:871–887; the
//! estimator of the variable-step HHT and generalized-α methods, Negrut, Rampalli, Ottarsson,
//! Sajdak 2007, J. Comput. Nonlinear Dyn. 2:73–85). q⃛ is taken as 6 × the third divided
//! difference of the last four positions: the positions of the index-3 formulation are smooth,
//! while its accelerations carry the O(h) correction of the velocities at every change of step,
//! which would make an estimate from q̈_{n+1} − q̈_n stop falling with h. The error is measured per
//! unit step — scaled by t_end/h, the number of such steps the run would take — so that the error
//! accumulated over the run, not that of one step, follows the tolerance:
//!
//! ε = (t_end / h) · sqrt(mean_i (e_i / w_i)²),  w_i = tol · (|q_i| + s),
//!
//! with s = max_i |q_i(0)|, the size of the model (m), as the absolute floor. A step is
//! accepted when ε ≤ 1; the next step is h · min(2, max(0.2, 0.9 ε^(−1/2))) (ε ∝ h²), kept
//! unchanged when that grows it by less than 20 % so that modified Newton can keep its matrix.
//! The first three steps, before four positions exist, are accepted at the initial step.

use super::generalized_alpha::GeneralizedAlpha;

/// Largest growth of the step from one step to the next.
const GROWTH_LIMIT: f64 = 2.0;
/// Largest reduction of the step after a rejection.
const REDUCTION_LIMIT: f64 = 0.2;
/// Factor on a step whose error estimate is not finite.
pub(super) const REDUCTION: f64 = 0.5;
/// Safety factor on the predicted optimal step.
const SAFETY: f64 = 0.9;
/// Smallest growth worth a new iteration matrix.
const GROWTH_THRESHOLD: f64 = 1.2;

/// The error estimate and the step-size rule of one run, with the last three accepted positions.
#[derive(Clone, Debug)]
pub(super) struct StepControl {
    tolerance: f64,
    floor: f64,
    t_end: f64,
    /// β − 1/6 of the method.
    truncation: f64,
    /// Times and positions of the last accepted states, oldest first (at most three).
    history: Vec<(f64, Vec<f64>)>,
}

impl StepControl {
    /// The control of a run to `t_end` [s] at relative `tolerance`, starting from coordinates `q0`.
    pub(super) fn new(tolerance: f64, t_end: f64, q0: &[f64], method: &GeneralizedAlpha) -> Self {
        StepControl {
            tolerance,
            floor: q0.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE),
            t_end,
            truncation: method.beta - 1.0 / 6.0,
            history: vec![(0.0, q0.to_vec())],
        }
    }

    /// Keeps the accepted state at time `t` with positions `q`.
    pub(super) fn accept(&mut self, t: f64, q: &[f64]) {
        if self.history.len() == 3 {
            let mut oldest = self.history.remove(0);
            oldest.0 = t;
            oldest.1.copy_from_slice(q);
            self.history.push(oldest);
        } else {
            self.history.push((t, q.to_vec()));
        }
    }

    /// The scaled error ε of a step of size h ending at time `t` with positions `q`; 0 while fewer
    /// than three earlier positions are known.
    pub(super) fn error(&self, h: f64, t: f64, q: &[f64]) -> f64 {
        let [(t0, q0), (t1, q1), (t2, q2)] = match self.history.as_slice() {
            [a, b, c] => [a, b, c],
            _ => return 0.0,
        };
        let (t0, t1, t2) = (*t0, *t1, *t2);
        // q⃛ ≈ 6 q[t0, t1, t2, t] (Newton's divided differences)
        let c = 6.0 * self.truncation * h * h * h;
        let sum: f64 = (0..q.len())
            .map(|i| {
                let d01 = (q1[i] - q0[i]) / (t1 - t0);
                let d12 = (q2[i] - q1[i]) / (t2 - t1);
                let d23 = (q[i] - q2[i]) / (t - t2);
                let d012 = (d12 - d01) / (t2 - t0);
                let d123 = (d23 - d12) / (t - t1);
                let d0123 = (d123 - d012) / (t - t0);
                let e = c * d0123 / (self.tolerance * (q[i].abs() + self.floor));
                e * e
            })
            .sum();
        (self.t_end / h) * (sum / q.len().max(1) as f64).sqrt()
    }

    /// The factor on the step size after a step with scaled error ε: below 1 when ε > 1 (the
    /// step is rejected), 1 when the step may stay as it is.
    pub(super) fn factor(&self, error: f64) -> f64 {
        let optimal = if error > 0.0 {
            SAFETY / error.sqrt()
        } else {
            GROWTH_LIMIT
        };
        let factor = optimal.clamp(REDUCTION_LIMIT, GROWTH_LIMIT);
        if error <= 1.0 && (1.0..GROWTH_THRESHOLD).contains(&factor) {
            1.0
        } else if error <= 1.0 {
            factor.max(SAFETY) // an accepted step never shrinks the next one by more than the safety factor
        } else {
            factor.min(SAFETY)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn control() -> StepControl {
        StepControl::new(1e-4, 1.0, &[0.5, -2.0], &GeneralizedAlpha::new(0.9))
    }

    #[test]
    fn the_error_is_the_truncation_term_of_a_cubic_motion() {
        // q = t³: q⃛ = 6 exactly, from any four times
        let mut c = control();
        let cubic = |t: f64| [0.5 + t * t * t, -2.0 + 2.0 * t * t * t];
        assert_eq!(c.error(1e-3, 1e-3, &cubic(1e-3)), 0.0); // too few positions yet
        for t in [1e-3, 2.5e-3, 3e-3] {
            c.accept(t, &cubic(t));
        }
        let (h, t) = (2e-3, 5e-3);
        let q = cubic(t);
        let g = GeneralizedAlpha::new(0.9);
        let e = [
            (g.beta - 1.0 / 6.0) * h * h * h * 6.0,
            (g.beta - 1.0 / 6.0) * h * h * h * 12.0,
        ];
        let w = [1e-4 * (q[0].abs() + 2.0), 1e-4 * (q[1].abs() + 2.0)];
        let expected = (1.0 / h) * (((e[0] / w[0]).powi(2) + (e[1] / w[1]).powi(2)) / 2.0).sqrt();
        let got = c.error(h, t, &q);
        assert!((got - expected).abs() <= 1e-6 * expected, "{got} vs {expected}");
        // a quadratic motion has no truncation error
        let mut c = control();
        for t in [1e-3, 2.5e-3, 3e-3] {
            c.accept(t, &[t * t, 1.0 + t]);
        }
        assert!(c.error(h, t, &[t * t, 1.0 + t]) < 1e-6);
    }

    #[test]
    fn the_factor_rejects_keeps_and_grows() {
        let c = control();
        assert!(c.factor(4.0) < 1.0 && c.factor(4.0) >= REDUCTION_LIMIT);
        assert_eq!(c.factor(1e6), REDUCTION_LIMIT);
        assert_eq!(c.factor(0.7), 1.0); // 0.9/√0.7 = 1.08: not worth a new matrix
        assert!((c.factor(0.25) - 1.8).abs() < 1e-12);
        assert_eq!(c.factor(0.0), GROWTH_LIMIT);
        assert!(c.factor(0.95) < 1.0 && c.factor(0.95) >= SAFETY);
    }
}
