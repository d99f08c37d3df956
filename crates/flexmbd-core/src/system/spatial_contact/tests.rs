//! The spatial contact law against central differences, and its penetration of a cylinder.

use super::*;

/// A bent element of length 0.5 along x dipping below y = 0 and out of the x–y plane, moving.
fn element() -> (Vec12, Vec12, f64) {
    let e = Vec12::from_row_slice(&[0.0, 0.01, 0.0, 1.0, -0.2, 0.1, 0.5, 0.012, 0.03, 1.0, 0.25, -0.1]);
    let edot = Vec12::from_row_slice(&[0.3, -0.1, 0.05, 0.0, 0.2, 0.1, 0.25, -0.05, -0.2, 0.1, 0.0, 0.3]);
    (e, edot, 0.5)
}

fn contact(obstacle: SpatialObstacle, friction: f64) -> SpatialContact {
    SpatialContact {
        name: "c".into(),
        beam: 0,
        obstacle,
        carrier: None,
        stiffness: 2e5,
        damping: 30.0,
        friction: Some(Friction {
            coefficient: friction,
            regularization_velocity: 0.05,
        }),
        offset: 0.004,
    }
}

/// A plane under the element, tilted; a cylinder across it below its middle, its axis turned.
fn obstacles() -> [SpatialObstacle; 2] {
    let axis = Vec3::new(0.1, 0.2, 1.0).normalize();
    [
        SpatialObstacle::Plane {
            point: Vec3::new(0.0, 0.003, 0.0),
            normal: Vec3::new(0.05, 1.0, -0.1).normalize(),
        },
        SpatialObstacle::Cylinder {
            centre: Vec3::new(0.24, -0.062, 0.02),
            axis,
            radius: 0.05,
            half_length: f64::INFINITY,
        },
    ]
}

#[test]
fn the_tangent_matches_central_differences() {
    let (e, edot, l) = element();
    let h = 1e-7;
    for obstacle in obstacles() {
        // ∂Q/∂q without damping and friction (their terms at the moving ends of the interval and
        // the friction's direction are left out); ∂Q/∂q̇, exact, with both
        for (damping, friction) in [(0.0, 0.0), (30.0, 0.4)] {
            let c = SpatialContact {
                damping,
                ..contact(obstacle.clone(), friction)
            };
            let action = c
                .element_contact(&c.placement(&[], &[]), 0, l, &e, &edot, true)
                .expect("in contact");
            assert!(action.normal > 0.0 && action.points.len() >= GAUSS_POINTS);
            let force = |e: &Vec12, edot: &Vec12| {
                c.element_contact(&c.placement(&[], &[]), 0, l, e, edot, false)
                    .map_or(Vec12::zeros(), |a| a.force)
            };
            let (matrix, by_velocity) = match damping {
                0.0 => (&action.stiffness, false),
                _ => (&action.damping, true),
            };
            for j in 0..12 {
                let step = Vec12::from_fn(|i, _| if i == j { h } else { 0.0 });
                let fd = match by_velocity {
                    false => (force(&(e + step), &edot) - force(&(e - step), &edot)) / (2.0 * h),
                    true => (force(&e, &(edot + step)) - force(&e, &(edot - step))) / (2.0 * h),
                };
                // the Gauss rule is exact for a plane's polynomial load; a cylinder's it integrates
                // with an error that moves with the interval's ends (measured 9e-5 of the largest entry)
                let allowed = match obstacle {
                    SpatialObstacle::Plane { .. } => 1e-6,
                    SpatialObstacle::Cylinder { .. } => 2e-4,
                };
                // (a finite cylinder's edge, where the normal turns, is a corner: there the tangent
                // leaves out how the load's jump moves along the element)
                for i in 0..12 {
                    assert!(
                        (matrix[(i, j)] + fd[i]).abs() < allowed * matrix.amax(),
                        "{obstacle:?}, c = {damping}, μ = {friction} ({i},{j}): {} vs {}",
                        -fd[i],
                        matrix[(i, j)]
                    );
                }
            }
        }
    }
}

#[test]
fn a_cylinder_is_penetrated_below_its_mantle_or_its_end_face_whichever_is_nearer() {
    let cylinder = SpatialObstacle::Cylinder {
        centre: Vec3::zeros(),
        axis: Vec3::z(),
        radius: 0.1,
        half_length: 0.5,
    };
    // beside the mantle, 2 cm in (with the offset of 1 cm): radial
    let p = cylinder.penetration(&Vec3::new(0.09, 0.0, 0.2), 0.01);
    assert!((p.depth - 0.02).abs() < 1e-15 && (p.normal - Vec3::x()).norm() < 1e-15);
    // near the end face: axial, outwards
    let p = cylinder.penetration(&Vec3::new(0.0, 0.02, -0.505), 0.01);
    assert!((p.depth - 0.005).abs() < 1e-15 && (p.normal + Vec3::z()).norm() < 1e-15);
    // beyond the end: clear
    assert!(cylinder.penetration(&Vec3::new(0.0, 0.0, 0.52), 0.01).depth < 0.0);
    // a plane keeps the beam on its normal's side
    let plane = SpatialObstacle::Plane {
        point: Vec3::zeros(),
        normal: Vec3::y(),
    };
    assert!((plane.penetration(&Vec3::new(3.0, 0.004, -2.0), 0.01).depth - 0.006).abs() < 1e-15);
}

#[test]
fn a_finite_cylinder_presses_as_the_unbounded_one_away_from_its_ends_and_with_its_end_face_beyond_them() {
    let (e, edot, l) = element();
    let [_, unbounded] = obstacles();
    let SpatialObstacle::Cylinder {
        centre, axis, radius, ..
    } = unbounded.clone()
    else {
        unreachable!()
    };
    let finite = |half_length: f64, shift: f64| SpatialObstacle::Cylinder {
        centre: centre + axis * shift,
        axis,
        radius,
        half_length,
    };
    let force = |o: SpatialObstacle| {
        let c = contact(o, 0.4);
        c.element_contact(&c.placement(&[], &[]), 0, l, &e, &edot, false)
            .map(|a| (a.force, a.normal))
    };
    let (reference, _) = force(unbounded).unwrap();
    let (long, _) = force(finite(0.5, 0.0)).unwrap();
    assert!((long - reference).norm() < 1e-12 * reference.norm());
    // its end face under the cable: the load is smaller, and continuous as the face moves across
    let (mut last, mut jump) = (None::<f64>, 0.0f64);
    for k in 0..=40 {
        let shift = -0.02 - 0.03 * f64::from(k) / 40.0;
        let normal = force(finite(0.03, shift)).map_or(0.0, |(_, n)| n);
        if let Some(previous) = last {
            jump = jump.max((normal - previous).abs());
        }
        last = Some(normal);
    }
    let (_, full) = force(finite(0.5, 0.0)).unwrap();
    assert!(
        jump < 0.1 * full,
        "the normal force steps by {jump} N of {full} N as the face moves 0.75 mm"
    );
}

#[test]
fn a_cylinder_along_z_presses_a_planar_element_as_the_planar_circle() {
    use crate::math::{Vec2, Vec8};
    use crate::system::contact::{Contact, Obstacle};
    use crate::system::marker::Marker;
    let e = Vec8::from_row_slice(&[0.0, 0.01, 1.0, -0.2, 0.5, 0.012, 1.0, 0.25]);
    let edot = Vec8::from_row_slice(&[0.3, -0.1, 0.0, 0.2, 0.25, -0.05, 0.1, 0.0]);
    let lift = |x: &Vec8| Vec12::from_fn(|i, _| if i % 3 == 2 { 0.0 } else { x[2 * (i / 3) + i % 3] });
    let planar = Contact {
        name: "c".into(),
        beam: 0,
        obstacle: Obstacle::Circle {
            marker: Marker::ground(Vec2::new(0.24, -0.05), 0.0),
            radius: 0.05,
        },
        stiffness: 2e5,
        damping: 30.0,
        friction: None,
        offset: 0.004,
    };
    let spatial = SpatialContact {
        friction: None,
        ..contact(
            SpatialObstacle::Cylinder {
                centre: Vec3::new(0.24, -0.05, 0.0),
                axis: Vec3::z(),
                radius: 0.05,
                half_length: f64::INFINITY,
            },
            0.0,
        )
    };
    let q: Vec<f64> = e.iter().copied().collect();
    let o = planar.obstacle_state(&q, &q);
    let a = planar.element_contact(&o, 0, 0.5, &e, &edot, true).unwrap();
    let b = spatial
        .element_contact(&spatial.placement(&[], &[]), 0, 0.5, &lift(&e), &lift(&edot), true)
        .unwrap();
    // the same force and derivatives, the z components zero
    assert!((lift(&a.force) - b.force).norm() < 1e-12 * a.force.norm());
    let pick = |k: usize| (k % 3 < 2).then_some(2 * (k / 3) + k % 3);
    for i in 0..12 {
        for j in 0..12 {
            let (kp, cp) = match (pick(i), pick(j)) {
                (Some(pi), Some(pj)) => (a.stiffness[(pi, pj)], a.damping[(pi, pj)]),
                _ => (0.0, 0.0),
            };
            assert!(
                (b.stiffness[(i, j)] - kp).abs() < 1e-10 * a.stiffness.amax(),
                "({i}, {j})"
            );
            assert!((b.damping[(i, j)] - cp).abs() < 1e-10 * a.damping.amax(), "({i}, {j})");
        }
    }
}
