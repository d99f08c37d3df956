use super::*;
use crate::element::hermite::HermiteShape;
use crate::system::constraint::MAX_ROWS;
use crate::system::spatial_beam::BeamPoint;
use crate::system::spatial_body::{about_axis, rotation, EulerParameters};
use crate::system::spatial_marker::SpatialMarker;
use crate::time_function::TimeFunction;
use nalgebra::{DMatrix, Rotation3};

/// Coordinates: a beam element's twelve (0–11), then two bodies' seven each (12–18, 19–25), the
/// bodies turned generally and their p of unit length.
fn state(k: f64) -> Vec<f64> {
    let mut q: Vec<f64> = (0..12)
        .map(|i| 0.3 * (i as f64 * 0.7 + k).sin() + if i == 3 { 1.0 } else { 0.0 })
        .collect();
    for (b, axis) in [Vec3::new(0.3, -0.8, 0.5 + k), Vec3::new(-1.0, 0.2 + k, 0.4)]
        .iter()
        .enumerate()
    {
        q.extend([0.2 * b as f64, -0.1, 0.4 + k]);
        q.extend(about_axis(&axis.normalize(), 0.9 + b as f64 + k).iter());
    }
    q
}

fn body(first_dof: usize, local: Vec3, turn: Vec3) -> SpatialMarker {
    SpatialMarker::Body {
        first_dof,
        local,
        frame: Rotation3::new(turn).into_inner(),
    }
}

fn beam(xi: f64) -> SpatialMarker {
    SpatialMarker::Beam(BeamPoint {
        dofs: core::array::from_fn(|i| i),
        xi,
        shape: HermiteShape::at(xi, 0.8),
    })
}

/// The time of the evaluations [s].
const T: f64 = 0.3;

/// How a joint holds its markers' points.
#[derive(Clone, Copy)]
enum Points {
    /// They coincide.
    Held,
    /// b's slides along a's x axis, off it by (0.1, −0.2) m along a's y and z.
    Sliding,
}

/// The joint of markers a and b holding the points as `points` says and the given direction
/// pairs (indices: 0–2 a frame axis, 3 the beam's slope), driven if `driven` (f = 2t, both markers
/// with a frame), its local columns the markers'.
fn joint(
    a: &SpatialMarker,
    b: &SpatialMarker,
    points: Points,
    pairs: &[(usize, usize)],
    driven: bool,
) -> (SpatialJoint, Vec<usize>) {
    let term = |m: &SpatialMarker, k: usize| if k == 3 { m.slope().unwrap() } else { m.axis(k).unwrap() };
    let ends = [a.point(), b.point()];
    let (points, slide) = match points {
        Points::Held => (Some(ends), None),
        Points::Sliding => (
            None,
            Some(Slide {
                points: ends,
                normals: [(term(a, 1), 0.1), (term(a, 2), -0.2)],
            }),
        ),
    };
    let joint = SpatialJoint {
        points,
        slide,
        directions: pairs.iter().map(|&(i, j)| [term(a, i), term(b, j)]).collect(),
        drive: driven.then(|| Drive {
            function: TimeFunction::Linear {
                slope: 2.0,
                offset: 0.0,
            },
            x: [term(a, 0), term(b, 0)],
            y: [term(a, 1), term(b, 0)],
        }),
        columns: [a.dofs().len(), b.dofs().len()],
    };
    (joint, a.dofs().into_iter().chain(b.dofs()).collect())
}

/// Φ at the local coordinates x (placed into q at `dofs`).
fn values(j: &SpatialJoint, q: &[f64], dofs: &[usize], x: &[f64]) -> Vec<f64> {
    let mut q = q.to_vec();
    for (d, v) in dofs.iter().zip(x) {
        q[*d] = *v;
    }
    let (mut phi, mut jac) = ([0.0; MAX_ROWS], ConstraintJacobian::zeros());
    j.evaluate(&q, T, &mut phi, &mut jac);
    phi[..j.rows()].to_vec()
}

fn jacobian(j: &SpatialJoint, q: &[f64]) -> ConstraintJacobian {
    let (mut phi, mut jac) = ([0.0; MAX_ROWS], ConstraintJacobian::zeros());
    j.evaluate(q, T, &mut phi, &mut jac);
    jac
}

/// Markers a and b, how the points are held, the direction pairs and whether it is driven, of
/// [`joint`].
type Case = (SpatialMarker, SpatialMarker, Points, Vec<(usize, usize)>, bool);

/// The joints of both tests below.
fn cases() -> Vec<Case> {
    let (a, b) = (
        body(12, Vec3::new(0.1, -0.2, 0.05), Vec3::new(0.2, 0.1, -0.3)),
        body(19, Vec3::new(-0.05, 0.1, 0.2), Vec3::new(-0.4, 0.0, 0.7)),
    );
    let weld = vec![(0, 1), (1, 2), (2, 0)];
    vec![
        // a revolute joint and a weld between two bodies, off their centres, turned frames
        (a.clone(), b.clone(), Points::Held, vec![(2, 0), (2, 1)], false),
        // that revolute joint driven
        (a.clone(), b.clone(), Points::Held, vec![(2, 0), (2, 1)], true),
        (
            body(12, Vec3::new(0.1, -0.2, 0.05), Vec3::zeros()),
            body(19, Vec3::new(-0.05, 0.1, 0.2), Vec3::new(0.1, 0.2, 0.3)),
            Points::Held,
            weld.clone(),
            false,
        ),
        // a prismatic joint between the two bodies and from the ground to one
        (a.clone(), b.clone(), Points::Sliding, weld.clone(), false),
        (
            SpatialMarker::Ground {
                position: Vec3::new(0.3, -0.1, 0.2),
                frame: Rotation3::new(Vec3::new(0.3, -0.6, 0.2)).into_inner(),
            },
            b,
            Points::Sliding,
            weld,
            false,
        ),
        // a beam's point inside an element welded to a body, and hinged to one at a node
        (
            beam(0.37),
            body(12, Vec3::new(0.0, 0.3, -0.1), Vec3::zeros()),
            Points::Held,
            vec![(3, 0), (3, 1)],
            false,
        ),
        (
            body(19, Vec3::new(0.2, 0.0, 0.1), Vec3::new(0.5, -0.2, 0.0)),
            beam(1.0),
            Points::Held,
            vec![(2, 3)],
            false,
        ),
    ]
}

#[test]
fn jacobian_and_hessian_match_central_differences() {
    for (case, (a, b, points, pairs, driven)) in cases().iter().enumerate() {
        let q = state(0.1 * case as f64);
        let (j, dofs) = joint(a, b, *points, pairs, *driven);
        let n = dofs.len();
        let x: Vec<f64> = dofs.iter().map(|&d| q[d]).collect();
        let m = j.rows();
        let h = 1e-6;
        let jac = jacobian(&j, &q);
        let lambda: Vec<f64> = (0..m).map(|i| 1.0 + 0.3 * i as f64).collect();
        let hess = j.hessian(&q, T, &lambda);
        let mut fd_hess = DMatrix::zeros(n, n);
        for c in 0..n {
            let (mut up, mut down) = (x.clone(), x.clone());
            up[c] += h;
            down[c] -= h;
            let (pu, pd) = (values(&j, &q, &dofs, &up), values(&j, &q, &dofs, &down));
            for r in 0..m {
                let fd = (pu[r] - pd[r]) / (2.0 * h);
                // quadratic and quartic terms of size 1: (h²)-exact to 1e-9
                assert!(
                    (fd - jac[(r, c)]).abs() < 1e-8,
                    "case {case} row {r} column {c}: {fd} against {}",
                    jac[(r, c)]
                );
            }
            let (mut qu, mut qd) = (q.clone(), q.clone());
            qu[dofs[c]] = up[c];
            qd[dofs[c]] = down[c];
            let (ju, jd) = (jacobian(&j, &qu), jacobian(&j, &qd));
            for r in 0..n {
                fd_hess[(r, c)] = (0..m)
                    .map(|i| lambda[i] * (ju[(i, r)] - jd[(i, r)]) / (2.0 * h))
                    .sum::<f64>();
            }
        }
        let entries = j.hessian_entries();
        for r in 0..n {
            for c in 0..n {
                assert!(
                    (fd_hess[(r, c)] - hess[(r, c)]).abs() < 1e-7,
                    "case {case} Hessian ({r}, {c}): {} against {}",
                    fd_hess[(r, c)],
                    hess[(r, c)]
                );
                if hess[(r, c)] != 0.0 {
                    assert!(
                        entries.contains(&(r, c)),
                        "case {case}: ({r}, {c}) is outside the pattern"
                    );
                }
            }
        }
    }
}

#[test]
fn a_body_point_turns_with_its_body() {
    // x + A(p)ū from the quadratic forms is the rotation matrix's, and its velocity and
    // acceleration are the central differences of the body turning at ω about a fixed axis,
    // p(t) = r(ωt) ⊗ p
    let q = state(0.3);
    let local = Vec3::new(0.1, -0.2, 0.3);
    let m = body(12, local, Vec3::zeros());
    let p = EulerParameters::from_column_slice(&q[15..19]);
    let expected = Vec3::new(q[12], q[13], q[14]) + rotation(&p) * local;
    assert!((m.position(&q) - expected).amax() < 1e-15);
    let (axis, rate) = (Vec3::new(0.2, 0.9, -0.4).normalize(), 3.0);
    let turned = |t: f64| {
        let r = about_axis(&axis, rate * t);
        let (rv, pv) = (r.fixed_rows::<3>(1), p.fixed_rows::<3>(1));
        let v = pv * r[0] + rv * p[0] + rv.cross(&pv);
        let mut x = q.clone();
        x[15] = r[0] * p[0] - rv.dot(&pv);
        x[16..19].copy_from_slice(v.as_slice());
        x
    };
    let h = 1e-5;
    let (up, mid, down) = (turned(h), turned(0.0), turned(-h));
    let v: Vec<f64> = up.iter().zip(&down).map(|(a, b)| (a - b) / (2.0 * h)).collect();
    let a: Vec<f64> = (up.iter().zip(&down).zip(&mid))
        .map(|((u, d), c)| (u - 2.0 * c + d) / (h * h))
        .collect();
    let fd_v = (m.position(&up) - m.position(&down)) / (2.0 * h);
    let fd_a = (m.position(&up) - m.position(&mid) * 2.0 + m.position(&down)) / (h * h);
    // central differences: (ωh)² of the rates, and the second difference's round-off 1e-16/h²
    assert!((m.velocity(&mid, &v) - fd_v).amax() < 1e-8);
    assert!((m.acceleration(&mid, &v, &a) - fd_a).amax() < 1e-5);
}

#[test]
fn a_drives_time_derivatives_are_those_of_its_row_along_a_motion() {
    // g(t) = Φ(q(t), t) along q(t) = q + vτ + ½aτ² (τ = t − T): ġ = Φ_q v + Φ_t and
    // g̈ = Φ_q a + vᵀ∇²Φ v + Φ_tt + 2Φ_tq v, against central differences in t
    let a = body(12, Vec3::new(0.1, -0.2, 0.05), Vec3::new(0.2, 0.1, -0.3));
    let b = body(19, Vec3::new(-0.05, 0.1, 0.2), Vec3::new(-0.4, 0.0, 0.7));
    let (j, dofs) = joint(&a, &b, Points::Held, &[(2, 0), (2, 1)], true);
    let q = state(0.2);
    let v: Vec<f64> = (0..q.len()).map(|i| 0.5 * (1.3 * i as f64).cos()).collect();
    let acc: Vec<f64> = (0..q.len()).map(|i| 0.7 * (0.4 * i as f64).sin()).collect();
    let row = j.rows() - 1;
    let g = |t: f64| {
        let tau = t - T;
        let x: Vec<f64> = (0..q.len())
            .map(|i| q[i] + v[i] * tau + 0.5 * acc[i] * tau * tau)
            .collect();
        let (mut phi, mut jac) = ([0.0; MAX_ROWS], ConstraintJacobian::zeros());
        j.evaluate(&x, t, &mut phi, &mut jac);
        phi[row]
    };
    let h = 1e-4;
    let (g1, g2) = (
        (g(T + h) - g(T - h)) / (2.0 * h),
        (g(T + h) - 2.0 * g(T) + g(T - h)) / (h * h),
    );
    let jac = jacobian(&j, &q);
    let along = |x: &[f64]| dofs.iter().enumerate().map(|(c, &d)| jac[(row, c)] * x[d]).sum::<f64>();
    let mut unit = [0.0; MAX_ROWS];
    unit[row] = 1.0;
    let hess = j.hessian(&q, T, &unit[..j.rows()]);
    let vhv: f64 = (0..dofs.len())
        .flat_map(|r| (0..dofs.len()).map(move |c| (r, c)))
        .map(|(r, c)| v[dofs[r]] * hess[(r, c)] * v[dofs[c]])
        .sum();
    let (_, phi_t, phi_tt) = j.time_derivatives(&q, &v, T).unwrap();
    // central differences of step h: (h²)-exact to 1e-7
    assert!(
        (g1 - along(&v) - phi_t).abs() < 1e-7,
        "{g1} against {}",
        along(&v) + phi_t
    );
    assert!(
        (g2 - along(&acc) - vhv - phi_tt).abs() < 1e-5,
        "{g2} against {}",
        along(&acc) + vhv + phi_tt
    );
}

#[test]
fn a_joints_reaction_is_the_wrench_of_its_multipliers_on_marker_a() {
    // a virtual motion of a's body, δx and a turn δπ about its centre, moves a's point by
    // δx + δπ × (r_a − x): the constraint force's work −λ·δΦ is F·δr_a + M·δπ
    let (dx, turn) = (Vec3::new(0.3, -0.5, 0.2), Vec3::new(-0.4, 0.7, 0.6));
    for (case, (a, b, points, pairs, driven)) in cases().iter().enumerate() {
        let SpatialMarker::Body { first_dof, .. } = *a else {
            continue;
        };
        let q = state(0.1 * case as f64);
        let (j, _) = joint(a, b, *points, pairs, *driven);
        let lambda: Vec<f64> = (0..j.rows()).map(|i| 0.7 - 0.4 * i as f64).collect();
        let moved = |e: f64| {
            let mut x = q.clone();
            for k in 0..3 {
                x[first_dof + k] += e * dx[k];
            }
            let r = about_axis(&turn.normalize(), e * turn.norm());
            let p = EulerParameters::from_column_slice(&q[first_dof + 3..first_dof + 7]);
            let (rv, pv) = (r.fixed_rows::<3>(1), p.fixed_rows::<3>(1));
            x[first_dof + 3] = r[0] * p[0] - rv.dot(&pv);
            x[first_dof + 4..first_dof + 7].copy_from_slice((pv * r[0] + rv * p[0] + rv.cross(&pv)).as_slice());
            x
        };
        let h = 1e-6;
        let (up, down) = (values(&j, &moved(h), &[], &[]), values(&j, &moved(-h), &[], &[]));
        let work: f64 = (0..j.rows()).map(|i| -lambda[i] * (up[i] - down[i]) / (2.0 * h)).sum();
        let wrench = j.reaction(&q, T, &lambda);
        let (force, moment) = (
            Vec3::from_column_slice(&wrench[..3]),
            Vec3::from_column_slice(&wrench[3..]),
        );
        let lever = a.position(&q) - Vec3::from_column_slice(&q[first_dof..first_dof + 3]);
        let expected = force.dot(&(dx + turn.cross(&lever))) + moment.dot(&turn);
        // central differences of terms of size 1: (h²)-exact to 1e-9
        assert!((work - expected).abs() < 1e-8, "case {case}: {work} against {expected}");
    }
}
