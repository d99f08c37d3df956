//! The contact law against central differences, and the penetrated intervals.

use super::*;

fn element() -> (Vec8, Vec8, f64) {
    // a bent element of length 0.5 dipping below y = 0 in its middle, moving
    let e = Vec8::from_row_slice(&[0.0, 0.01, 1.0, -0.2, 0.5, 0.012, 1.0, 0.25]);
    let edot = Vec8::from_row_slice(&[0.3, -0.1, 0.0, 0.2, 0.25, -0.05, 0.1, 0.0]);
    (e, edot, 0.5)
}

fn contacts() -> Vec<Contact> {
    let body = Marker::Rigid {
        dofs: [8, 9, 10],
        local: Vec2::new(0.01, -0.02),
        angle: 0.1,
    };
    let base = |obstacle| Contact {
        name: "c".into(),
        beam: 0,
        obstacle,
        stiffness: 2e5,
        damping: 30.0,
        friction: Some(Friction {
            coefficient: 0.0,
            regularization_velocity: 0.05,
        }),
        offset: 0.004,
    };
    vec![
        base(Obstacle::Line {
            marker: Marker::ground(Vec2::new(0.0, -0.02), 0.0),
            angle: 0.0,
        }),
        base(Obstacle::Line {
            marker: body.clone(),
            angle: -0.1,
        }),
        base(Obstacle::Circle {
            marker: body,
            radius: 0.05,
        }),
    ]
}

fn state(contact: &Contact) -> (Vec<f64>, Vec<f64>) {
    let (e, edot, _) = element();
    let mut q: Vec<f64> = e.iter().copied().collect();
    let mut v: Vec<f64> = edot.iter().copied().collect();
    let centre = match contact.obstacle {
        Obstacle::Circle { .. } => [0.24, -0.05, 0.3],
        _ => [0.0, 0.003, 0.0],
    };
    q.extend_from_slice(&centre);
    v.extend_from_slice(&[0.05, 0.02, 0.4]);
    (q, v)
}

/// Q over the element's and the body's coordinates at (q, q̇).
fn forces(c: &Contact, q: &[f64], v: &[f64]) -> Vec<f64> {
    let o = c.obstacle_state(q, v);
    let e = Vec8::from_fn(|i, _| q[i]);
    let ed = Vec8::from_fn(|i, _| v[i]);
    c.element_contact(&o, 0, 0.5, &e, &ed, true)
        .map_or(vec![0.0; 11], |ec| {
            ec.force.iter().copied().chain(ec.body_force).collect()
        })
}

/// −∂Q/∂q without damping (with it, p = cδ̇ ≠ 0 at the moving ends of the interval adds a term the
/// matrix leaves out), −∂Q/∂q̇ with it (the interval does not depend on q̇), on a ground line with
/// friction (the slip of the surface point and the friction's couple included).
#[test]
fn the_frictionless_tangent_matches_central_differences() {
    let h = 1e-7;
    for (c, damping) in contacts().into_iter().flat_map(|c| [(c.clone(), 0.0), (c, 30.0)]) {
        // with damping, the velocity derivatives are exact with friction too (on a fixed obstacle)
        let friction = (damping != 0.0
            && matches!(
                c.obstacle,
                Obstacle::Line {
                    marker: Marker::Ground { .. },
                    ..
                }
            ))
        .then_some(Friction {
            coefficient: 0.4,
            regularization_velocity: 0.05,
        });
        let c = Contact {
            damping,
            friction: friction.or(c.friction),
            ..c
        };
        let (q, v) = state(&c);
        let o = c.obstacle_state(&q, &v);
        let ec = c
            .element_contact(
                &o,
                0,
                0.5,
                &Vec8::from_fn(|i, _| q[i]),
                &Vec8::from_fn(|i, _| v[i]),
                true,
            )
            .expect("in contact");
        assert!(ec.normal > 0.0 && ec.points.len() >= GAUSS_POINTS);
        let moving = if o.body.is_some() { 11 } else { 8 };
        for j in 0..moving {
            let checks = if damping == 0.0 {
                vec![(&q, &ec.stiffness)]
            } else {
                vec![(&v, &ec.damping)]
            };
            for (x, matrix) in checks {
                let (mut p, mut m) = (x.clone(), x.clone());
                p[j] += h;
                m[j] -= h;
                let (fp, fm) = if std::ptr::eq(x, &q) {
                    (forces(&c, &p, &v), forces(&c, &m, &v))
                } else {
                    (forces(&c, &q, &p), forces(&c, &q, &m))
                };
                for i in 0..moving {
                    let fd = -(fp[i] - fm[i]) / (2.0 * h);
                    // the Gauss rule is exact for a line's polynomial load, within 1e-5 for a circle's
                    let scale = 2e-5 * matrix.amax();
                    assert!(
                        (fd - matrix[(i, j)]).abs() < scale,
                        "{:?} ({i},{j}): {fd} vs {}",
                        c.obstacle,
                        matrix[(i, j)]
                    );
                }
            }
        }
    }
}

#[test]
fn the_penetrated_interval_ends_where_the_penetration_vanishes() {
    let c = &contacts()[0];
    let (q, v) = state(c);
    let o = c.obstacle_state(&q, &v);
    let (e, _, l) = element();
    let intervals = c.penetrated(&o, &e, l);
    assert_eq!(intervals.len(), 1);
    let (a, b) = intervals[0];
    assert!(a > 0.0 && b < 1.0);
    for x in [a, b] {
        assert!(c.penetration(&o, &e, l, x).0.abs() < 1e-14);
    }
    assert!(c.penetration(&o, &e, l, 0.5 * (a + b)).0 > 0.0);
    let (gap, xi) = c.element_gap(&o, &e, l);
    assert!(gap < 0.0 && xi > a && xi < b);
}

/// The element of [`element`] pressing on a straight element of another beam beneath it, both
/// moving: Q over the two elements' coordinates.
fn pair_forces(c: &Contact, q: &[f64], v: &[f64]) -> (Vec<f64>, Option<beam_surface::PairContact>) {
    let state = |k: usize, length: f64| {
        beam_surface::ElementState::new(
            k,
            Vec8::from_fn(|i, _| q[8 * k + i]),
            Vec8::from_fn(|i, _| v[8 * k + i]),
            length,
            0.0,
        )
    };
    let pairs = c.pair_contacts(&state(0, 0.5), &[state(1, 0.7)], true);
    assert!(pairs.len() <= 1);
    let pair = pairs.into_iter().next();
    let forces = pair.as_ref().map_or(vec![0.0; 16], |p| {
        p.force.iter().chain(p.other_force.iter()).copied().collect()
    });
    (forces, pair)
}

#[test]
fn the_tangent_between_two_beams_matches_central_differences() {
    let (e, edot, _) = element();
    let mut q: Vec<f64> = e.iter().copied().collect();
    q.extend_from_slice(&[-0.1, -0.022, 1.0, 0.01, 0.6, -0.021, 1.0, -0.02]);
    let mut v: Vec<f64> = edot.iter().copied().collect();
    v.extend_from_slice(&[0.1, 0.05, 0.0, -0.1, 0.0, 0.02, 0.1, 0.2]);
    let h = 1e-7;
    for damping in [0.0, 30.0] {
        let c = Contact {
            obstacle: Obstacle::Beam { beam: 1, offset: 0.003 },
            damping,
            friction: None,
            ..contacts()[0].clone()
        };
        let (forces, pair) = pair_forces(&c, &q, &v);
        let pair = pair.expect("in contact");
        assert!(pair.normal > 0.0);
        // the forces balance: Σ over x and y of both elements' position coordinates
        for axis in 0..2 {
            let sum: f64 = [0, 4, 8, 12].iter().map(|&k| forces[k + axis]).sum();
            assert!(sum.abs() < 1e-12 * pair.normal, "{sum}");
        }
        let matrix = if damping == 0.0 { &pair.stiffness } else { &pair.damping };
        for j in 0..16 {
            let (mut p, mut m) = if damping == 0.0 {
                (q.clone(), q.clone())
            } else {
                (v.clone(), v.clone())
            };
            p[j] += h;
            m[j] -= h;
            let (fp, fm) = if damping == 0.0 {
                (pair_forces(&c, &p, &v).0, pair_forces(&c, &m, &v).0)
            } else {
                (pair_forces(&c, &q, &p).0, pair_forces(&c, &q, &m).0)
            };
            for i in 0..16 {
                let fd = -(fp[i] - fm[i]) / (2.0 * h);
                // the nearest point's motion ∂ξ_o/∂q is left out: terms of the order of the
                // obstacle's curvature and the penetration
                let scale = 1e-3 * matrix.amax();
                assert!(
                    (fd - matrix[(i, j)]).abs() < scale,
                    "c = {damping} ({i},{j}): {fd} vs {}",
                    matrix[(i, j)]
                );
            }
        }
    }
}
