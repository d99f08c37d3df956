//! Constraints that repeat one another: rows of Φ_q that are combinations of other rows, found by a
//! QR factorization with column pivoting of Φ_qᵀ, Φ_qᵀ P = Q [R₁₁ R₁₂; 0 ≈0]: the pivoted columns
//! past the numerical rank are the dependent rows, and R₁₁⁻¹R₁₂ gives the rows each combines.

use super::constraint::{ConstraintJacobian, MAX_ROWS};
use super::System;
use crate::error::Error;
use nalgebra::DMatrix;
use std::collections::BTreeMap;

/// A diagonal entry of R below this share of the largest ends the numerical rank.
const RANK_TOLERANCE: f64 = 1e-9;

impl System {
    /// Each joint with rows of Φ_q(q, t) that combine other joints' rows (in model order), with
    /// those joints; empty where Φ_q has full row rank.
    pub fn redundant_constraints(&self, q: &[f64], t: f64) -> Vec<(String, Vec<String>)> {
        let m = self.ncon;
        // only the coordinates some constraint holds, so that a long beam held at a few points stays small
        let mut column = vec![usize::MAX; self.ndof];
        let mut held = 0;
        for c in &self.constraints {
            for &d in c.local_dofs(q).iter() {
                if column[d] == usize::MAX {
                    column[d] = held;
                    held += 1;
                }
            }
        }
        let mut transposed = DMatrix::<f64>::zeros(held, m);
        let (mut phi, mut jac) = ([0.0; MAX_ROWS], ConstraintJacobian::zeros());
        let mut owner = vec![0; m];
        for (k, c) in self.constraints.iter().enumerate() {
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            for (j, &d) in c.local_dofs(q).iter().enumerate() {
                for i in 0..c.kind.rows() {
                    transposed[(column[d], c.row + i)] += jac[(i, j)];
                }
            }
            owner[c.row..c.row + c.kind.rows()].fill(k);
        }
        let qr = transposed.col_piv_qr();
        let r = qr.r();
        let mut order = DMatrix::from_fn(1, m, |_, j| j as f64);
        qr.p().permute_columns(&mut order);
        // R is held × m: more rows than held coordinates make it wide, its diagonal min(held, m) long
        let largest = (0..m.min(held)).fold(0.0f64, |a, i| a.max(r[(i, i)].abs()));
        let rank = (0..m.min(held))
            .take_while(|&i| r[(i, i)].abs() > RANK_TOLERANCE * largest)
            .count();
        if rank == m {
            return Vec::new();
        }
        let r11 = r.view((0, 0), (rank, rank)).into_owned();
        let mut found: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
        for j in rank..m {
            let row = order[j] as usize;
            let coefficients = r11
                .solve_upper_triangular(&r.view((0, j), (rank, 1)).into_owned())
                .unwrap_or_else(|| DMatrix::zeros(rank, 1));
            let scale = coefficients.amax();
            let others = found.entry(owner[row]).or_default();
            for (i, c) in coefficients.iter().enumerate() {
                let k = owner[order[i] as usize];
                if c.abs() > 1e-6 * scale && k != owner[row] && !others.contains(&k) {
                    others.push(k);
                }
            }
        }
        found
            .into_iter()
            .map(|(k, mut others)| {
                others.sort_unstable();
                let name = |k: usize| self.constraints[k].name.clone();
                (name(k), others.into_iter().map(name).collect())
            })
            .collect()
    }

    /// A [`Error::Model`] naming the redundant constraints at (q, t), if there are any.
    pub fn redundancy_error(&self, q: &[f64], t: f64) -> Option<Error> {
        let found = self.redundant_constraints(q, t);
        let (first, _) = found.first()?;
        let quoted = |names: &[String]| names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", ");
        let list = found
            .iter()
            .map(|(name, others)| {
                if others.is_empty() {
                    format!("'{name}' repeats itself")
                } else {
                    format!("'{name}' holds what {} already hold", quoted(others))
                }
            })
            .collect::<Vec<_>>()
            .join("; ");
        Some(Error::model(
            first.clone(),
            "type",
            format!("redundant constraints at t = {t} s: {list} (their rows of Φ_q are dependent); remove one of them, or let one of them free a direction the others hold"),
        ))
    }
}
