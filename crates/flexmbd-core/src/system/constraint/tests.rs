use super::*;
use crate::element::hermite::HermiteShape;

fn beam_marker(first: usize, xi: f64) -> Marker {
    Marker::Beam {
        dofs: core::array::from_fn(|i| first + i),
        xi,
        shape: HermiteShape::at(xi, 0.25),
        reference_direction: Vec2::x(),
        reference_angle: 0.0,
    }
}

fn rigid_marker(first: usize) -> Marker {
    Marker::Rigid {
        dofs: [first, first + 1, first + 2],
        local: Vec2::new(-0.05, 0.02),
        angle: 0.3,
    }
}

fn cases() -> Vec<ConstraintKind> {
    let ground = Marker::ground(Vec2::new(0.1, 0.2), 0.2);
    vec![
        ConstraintKind::Revolute {
            a: beam_marker(0, 1.0),
            b: rigid_marker(8),
            drive: None,
        },
        ConstraintKind::Revolute {
            a: rigid_marker(8),
            b: beam_marker(0, 0.3),
            drive: Some(super::AngleDrive {
                function: TimeFunction::Linear {
                    slope: 2.0,
                    offset: 0.0,
                },
                offset: 0.3,
            }),
        },
        ConstraintKind::Fixed {
            a: beam_marker(0, 0.6),
            b: rigid_marker(8),
            relative_rotation: rotation(0.4),
        },
        ConstraintKind::Fixed {
            a: rigid_marker(8),
            b: beam_marker(0, 0.0),
            relative_rotation: rotation(-0.2),
        },
        ConstraintKind::Fixed {
            a: beam_marker(0, 0.0),
            b: ground.clone(),
            relative_rotation: rotation(0.1),
        },
        ConstraintKind::Prismatic {
            a: rigid_marker(8),
            b: ground,
            axis_angle: 0.7,
            relative_rotation: rotation(0.1),
            offset: 0.01,
        },
        ConstraintKind::Prismatic {
            a: rigid_marker(8),
            b: Marker::Rigid {
                dofs: [0, 1, 2],
                local: Vec2::new(0.1, 0.0),
                angle: 0.0,
            },
            axis_angle: -0.3,
            relative_rotation: rotation(0.0),
            offset: 0.0,
        },
        ConstraintKind::Prescribed {
            dof: 10,
            function: TimeFunction::Harmonic {
                amplitude: 0.2,
                frequency: 1.5,
                phase: 0.0,
                offset: 0.0,
            },
        },
    ]
}

fn local_dofs(kind: &ConstraintKind) -> Vec<usize> {
    match kind {
        ConstraintKind::Revolute { a, b, .. }
        | ConstraintKind::Fixed { a, b, .. }
        | ConstraintKind::Prismatic { a, b, .. } => a.dofs().iter().chain(b.dofs()).copied().collect(),
        ConstraintKind::Prescribed { dof, .. } => vec![*dof],
        ConstraintKind::Sliding(_) | ConstraintKind::Spatial(_) | ConstraintKind::UnitParameters { .. } => {
            unreachable!("tested in their modules")
        }
    }
}

#[test]
fn jacobian_and_hessian_match_central_differences() {
    let q = vec![0.0, 0.01, 0.98, 0.1, 0.24, 0.05, 0.95, -0.2, 0.3, -0.1, 0.6];
    let lambda = [0.7, -1.1, 2.3];
    let h = 1e-6;
    for kind in cases() {
        let dofs = local_dofs(&kind);
        let m = kind.rows();
        let (mut phi, mut jac) = (vec![0.0; 3], ConstraintJacobian::zeros());
        kind.evaluate(&q, 0.3, &mut phi, &mut jac);
        let hess = kind.hessian(&q, 0.3, &lambda[..m]);
        // the Hessian vanishes outside the entries the pattern holds for it
        if let Some(entries) = kind.hessian_entries() {
            for (r, c) in (0..dofs.len()).flat_map(|r| (0..dofs.len()).map(move |c| (r, c))) {
                assert!(entries.contains(&(r, c)) || hess[(r, c)] == 0.0, "{kind:?} ({r},{c})");
            }
        }
        for (j, &dof) in dofs.iter().enumerate() {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[dof] += h;
            qm[dof] -= h;
            let (mut fp, mut fm) = (vec![0.0; 3], vec![0.0; 3]);
            let (mut jp, mut jm) = (ConstraintJacobian::zeros(), ConstraintJacobian::zeros());
            kind.evaluate(&qp, 0.3, &mut fp, &mut jp);
            kind.evaluate(&qm, 0.3, &mut fm, &mut jm);
            for i in 0..m {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (fd - jac[(i, j)]).abs() < 1e-8,
                    "{kind:?} row {i} col {j}: {fd} vs {}",
                    jac[(i, j)]
                );
            }
            // column j of Σλ∇²Φ = ∂(Φ_qᵀλ)/∂q_j
            for k in 0..dofs.len() {
                let fd: f64 = (0..m).map(|i| lambda[i] * (jp[(i, k)] - jm[(i, k)]) / (2.0 * h)).sum();
                assert!(
                    (fd - hess[(k, j)]).abs() < 1e-7,
                    "{kind:?} hessian ({k},{j}): {fd} vs {}",
                    hess[(k, j)]
                );
            }
        }
    }
}

#[test]
fn driver_time_derivatives_match_the_function() {
    let kind = &cases()[7];
    let (_, phi_t, phi_tt) = kind.time_derivatives(&[], &[], 0.2).unwrap();
    let w = 2.0 * std::f64::consts::PI * 1.5;
    assert!((phi_t + 0.2 * w * (w * 0.2).cos()).abs() < 1e-12);
    assert!((phi_tt - 0.2 * w * w * (w * 0.2).sin()).abs() < 1e-12);
}

#[test]
fn reactions_are_the_generalized_constraint_forces() {
    // The reaction (F, M) on marker a's body must reproduce −Φ_qᵀλ on the rigid body's
    // coordinates: F on (x, y) and M + (p_a − R) × F on θ.
    let q = vec![0.0, 0.01, 0.98, 0.1, 0.24, 0.05, 0.95, -0.2, 0.3, -0.1, 0.6];
    let lambda = [0.7, -1.1, 2.3];
    for kind in cases().into_iter().filter(|k| {
        matches!(
            k,
            ConstraintKind::Fixed {
                a: Marker::Rigid { .. },
                ..
            } | ConstraintKind::Prismatic { .. }
                | ConstraintKind::Revolute { drive: Some(_), .. }
        )
    }) {
        let m = kind.rows();
        let (mut phi, mut jac) = (vec![0.0; 3], ConstraintJacobian::zeros());
        kind.evaluate(&q, 0.0, &mut phi, &mut jac);
        let generalized: Vec<f64> = (0..3)
            .map(|c| -(0..m).map(|i| jac[(i, c)] * lambda[i]).sum::<f64>())
            .collect();
        let r = kind.reaction(&q, 0.0, &lambda[..m]);
        let a = match &kind {
            ConstraintKind::Fixed { a, .. }
            | ConstraintKind::Prismatic { a, .. }
            | ConstraintKind::Revolute { a, .. } => a,
            _ => unreachable!(),
        };
        let arm = a.kinematics(&q).position - Vec2::new(q[8], q[9]);
        assert!(
            (generalized[0] - r[0]).abs() < 1e-12 && (generalized[1] - r[1]).abs() < 1e-12,
            "{kind:?}"
        );
        let moment = r[2] + cross(arm, Vec2::new(r[0], r[1]));
        assert!(
            (generalized[2] - moment).abs() < 1e-12,
            "{kind:?}: {} vs {moment}",
            generalized[2]
        );
    }
}
