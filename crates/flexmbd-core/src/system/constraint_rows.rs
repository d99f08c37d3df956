//! The constraint rows of the assembled system as vectors: their values Φ(q, t), the products
//! Φ_q x, the time derivatives Φ_t, Φ_tt, the convective term (Φ_q q̇)_q q̇ of Φ̈, and the reactions.

use super::constraint::{ConstraintJacobian, MAX_ROWS};
use super::System;

impl System {
    /// Φ_t and Φ_tt + 2Φ_tq q̇ of every constraint row at (q, q̇, t).
    pub fn constraint_time_derivatives(&self, q: &[f64], v: &[f64], t: f64, phi_t: &mut [f64], phi_tt: &mut [f64]) {
        phi_t.fill(0.0);
        phi_tt.fill(0.0);
        for c in &self.constraints {
            if let Some((row, d1, d2)) = c.kind.time_derivatives(q, v, t) {
                phi_t[c.row + row] = d1;
                phi_tt[c.row + row] = d2;
            }
        }
    }

    /// (Φ_q q̇)_q q̇ for every constraint row at time t (the velocity-squared term of Φ̈).
    pub fn constraint_convective_term(&self, q: &[f64], v: &[f64], t: f64, out: &mut [f64]) {
        for c in &self.constraints {
            let m = c.kind.rows();
            let dofs = c.local_dofs(q);
            for i in 0..m {
                let mut unit = [0.0; MAX_ROWS];
                unit[i] = 1.0;
                let h = c.kind.hessian(q, t, &unit[..m]);
                let mut s = 0.0;
                for (r, &dr) in dofs.iter().enumerate() {
                    for (k, &dk) in dofs.iter().enumerate() {
                        s += v[dr] * h[(r, k)] * v[dk];
                    }
                }
                out[c.row + i] = s;
            }
        }
    }

    /// Φ_q x for every constraint row.
    pub fn constraint_jacobian_mul(&self, q: &[f64], t: f64, x: &[f64], out: &mut [f64]) {
        let mut phi = [0.0; MAX_ROWS];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            for i in 0..c.kind.rows() {
                out[c.row + i] = c
                    .local_dofs(q)
                    .iter()
                    .enumerate()
                    .map(|(j, &d)| jac[(i, j)] * x[d])
                    .sum();
            }
        }
    }

    /// Φ(q, t) for every constraint row.
    pub fn constraint_values(&self, q: &[f64], t: f64, out: &mut [f64]) {
        let mut phi = [0.0; MAX_ROWS];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            let m = c.kind.rows();
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            out[c.row..c.row + m].copy_from_slice(&phi[..m]);
        }
    }

    /// Reaction of every constraint on its first marker's body at time t: (F_x, F_y, M_z) in a planar model,
    /// (F_x, F_y, F_z, M_x, M_y, M_z) in a spatial one.
    pub fn reactions(&self, q: &[f64], t: f64, lambda: &[f64], out: &mut Vec<f64>) {
        for c in &self.constraints {
            let lambda = &lambda[c.row..c.row + c.kind.rows()];
            out.extend_from_slice(&c.kind.reaction(q, t, lambda)[..self.reaction_width()]);
        }
    }
}
