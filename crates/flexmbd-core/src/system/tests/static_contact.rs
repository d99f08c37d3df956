//! Statics with contact: a slack rope clamped at both ends settles onto a circle beneath it, and
//! whatever the number of load steps it meets the circle on its way down instead of passing
//! through it to hang below (its first Newton step, at no tension, is metres long). And a point
//! held twice, whose constraints are named.

use super::*;
use std::f64::consts::PI;

/// Rope: E = 1e7 Pa, ρ = 1000 kg/m³, d = 10 mm, clamped at (±1, 0); the circle (R = 0.75 m) just
/// touches its lower surface at mid-span; k = 1e6 N/m².
const RADIUS: f64 = 0.75;
const HALF_DEPTH: f64 = 0.005;
const STIFFNESS: f64 = 1e6;

fn rope(n: usize) -> ModelSpec {
    let d = 2.0 * HALF_DEPTH;
    let (area, inertia) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    let mut spec = cantilever(n, 2.0, 1e7, area, inertia, 1000.0);
    spec.gravity = [0.0, -9.81].into();
    spec.beams[0].section.fibre_top = HALF_DEPTH;
    spec.beams[0].section.fibre_bottom = -HALF_DEPTH;
    spec.beams[0].points = vec![
        PathPoint::Point([-1.0, 0.0].into()),
        PathPoint::Point([1.0, 0.0].into()),
    ];
    spec.joints = [("left", 0.0, -1.0), ("right", 2.0, 1.0)]
        .into_iter()
        .map(|(name, s, x)| JointSpec::Weld {
            name: name.into(),
            a: MarkerSpec::Beam {
                beam: "beam".into(),
                arc_length: s,
            },
            b: MarkerSpec::Ground {
                position: [x, 0.0].into(),
                angle: 0.0.into(),
            },
        })
        .collect();
    spec.contacts.push(ContactSpec {
        name: "drum".into(),
        beam: "beam".into(),
        obstacle: ObstacleSpec::Circle {
            at: MarkerSpec::Ground {
                position: [0.0, -RADIUS - HALF_DEPTH].into(),
                angle: 0.0.into(),
            },
            radius: RADIUS,
            length: None,
        },
        stiffness: STIFFNESS,
        damping: 0.0,
        friction: None,
        offset: None,
    });
    spec
}

#[test]
fn statics_do_not_pass_the_rope_through_the_circle() {
    let n = 40;
    let mid = |steps| {
        let (system, sol) = solve(&rope(n), steps);
        let b = &system.beams[0];
        let mut reactions = Vec::new();
        system.reactions(&sol.coordinates, 0.0, &sol.multipliers, &mut reactions);
        (sol.coordinates[b.first_dof + 4 * (n / 2) + 1], -reactions[0])
    };
    let (y, tension) = mid(1);
    // on the circle the rope's tension T presses it with T/(R + h) per metre, its weight with ρAg:
    // the penetration δ = (T/(R + h) + ρAg)/k, with T the clamps' horizontal pull (the weight's share
    // along the wrapped ±0.14 rad changes T by ~0.3 %); 40 elements are 1.3 % from it, 80 0.2 %
    let weight = 1000.0 * PI * 1e-4 / 4.0 * 9.81;
    let penetration = (tension / (RADIUS + HALF_DEPTH) + weight) / STIFFNESS;
    assert!((-y / penetration - 1.0).abs() < 0.02, "{y} {penetration}");
    for steps in [2, 10, 1000] {
        let (other, _) = mid(steps);
        assert!(
            (other - y).abs() < 1e-12,
            "{steps} load steps: mid-span at {other} m, 1 step {y} m"
        );
    }
}

#[test]
fn a_point_clamped_twice_is_named_as_redundant() {
    let mut spec = cantilever(4, 1.0, 2.1e11, 1e-4, 1e-9, 7850.0);
    let again = spec.joints[0].clone();
    if let JointSpec::Weld { name, .. } = &mut spec.joints[0] {
        *name = "first".into();
    }
    spec.joints.push(again);
    let system = System::new(&spec).unwrap();
    let found = system.redundant_constraints(&system.q0, 0.0);
    assert_eq!(found, vec![("clamp".to_string(), vec!["first".to_string()])]);
    let single = System::new(&cantilever(4, 1.0, 2.1e11, 1e-4, 1e-9, 7850.0)).unwrap();
    assert!(single.redundant_constraints(&single.q0, 0.0).is_empty());
}

#[test]
fn a_body_welded_twice_is_named_as_redundant() {
    // six rows on the body's three coordinates: Φ_qᵀ is wider than tall (its QR's R was taken square)
    let mut spec = cantilever(2, 1.0, 2.1e11, 1e-4, 1e-9, 7850.0);
    spec.rigid_bodies.push(RigidBodySpec {
        name: "block".into(),
        mass: 1.0,
        inertia: 1e-3.into(),
        position: [0.0, 1.0].into(),
        angle: 0.0.into(),
        velocity: [0.0; 3].into(),
    });
    for name in ["once", "twice"] {
        spec.joints.push(JointSpec::Weld {
            name: name.into(),
            a: MarkerSpec::Body {
                body: "block".into(),
                local: [0.0, 0.0].into(),
                angle: 0.0.into(),
            },
            b: MarkerSpec::Ground {
                position: [0.0, 1.0].into(),
                angle: 0.0.into(),
            },
        });
    }
    let system = System::new(&spec).unwrap();
    let found = system.redundant_constraints(&system.q0, 0.0);
    assert_eq!(found, vec![("twice".to_string(), vec!["once".to_string()])]);
}
