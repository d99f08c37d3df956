use super::*;
use crate::element::hermite::HermiteShape;

fn beam_marker() -> Marker {
    Marker::Beam {
        dofs: core::array::from_fn(|i| i),
        xi: 0.7,
        shape: HermiteShape::at(0.7, 0.3),
        reference_direction: Vec2::x(),
        reference_angle: 0.0,
    }
}

fn rigid_marker() -> Marker {
    Marker::Rigid {
        dofs: [8, 9, 10],
        local: Vec2::new(0.05, -0.02),
        angle: 0.2,
    }
}

fn state() -> Vec<f64> {
    vec![0.0, 0.01, 0.98, 0.1, 0.29, 0.05, 0.95, -0.2, 0.45, -0.1, 0.6]
}

fn load_force(load: &LoadKind, q: &[f64]) -> Vec<f64> {
    let mut f = vec![0.0; q.len()];
    load.add_force(q, 0.4, 1.0, &mut f);
    f
}

#[test]
fn load_stiffness_matches_central_differences() {
    let function = TimeFunction::Harmonic {
        amplitude: 2.0,
        frequency: 1.0,
        phase: 0.3,
        offset: 1.0,
    };
    let loads = [(beam_marker(), true), (rigid_marker(), true), (rigid_marker(), false)].map(|(marker, follower)| {
        LoadKind::Force(PointForce {
            marker,
            force: Vec2::new(3.0, -7.0),
            follower,
            function: function.clone(),
        })
    });
    let moments = [beam_marker(), rigid_marker()].map(|marker| LoadKind::Moment {
        marker,
        moment: 1.5,
        function: function.clone(),
    });
    let q = state();
    let h = 1e-6;
    for load in loads.iter().chain(&moments) {
        let dofs = match load {
            LoadKind::Force(PointForce { marker, .. }) | LoadKind::Moment { marker, .. } => marker.dofs().to_vec(),
            LoadKind::Moving(_) | LoadKind::Pattern { .. } => unreachable!(),
        };
        let k = load.stiffness(&q, 0.4, 1.0);
        for (j, &dj) in dofs.iter().enumerate() {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[dj] += h;
            qm[dj] -= h;
            let (fp, fm) = (load_force(load, &qp), load_force(load, &qm));
            for (i, &di) in dofs.iter().enumerate() {
                let fd = (fp[di] - fm[di]) / (2.0 * h);
                assert!(
                    (fd - k[(i, j)]).abs() < 1e-6,
                    "{load:?} ({i},{j}): {fd} vs {}",
                    k[(i, j)]
                );
            }
        }
    }
}

#[test]
fn spring_derivatives_match_central_differences() {
    let translational = |tension_only| SpringKind::Translational {
        a: beam_marker(),
        b: rigid_marker(),
        stiffness: 40.0,
        damping: 0.7,
        rest_length: 0.1,
        tension_only,
    };
    let springs = [
        translational(false),
        // taut: the same law and derivatives as a two-way spring
        translational(true),
        SpringKind::Rotational {
            a: beam_marker(),
            b: rigid_marker(),
            stiffness: 3.0,
            damping: 0.2,
            rest_angle: 0.1,
        },
    ];
    let q = state();
    let v: Vec<f64> = (0..q.len()).map(|i| 0.1 * (i as f64) - 0.4).collect();
    let h = 1e-6;
    for kind in springs {
        let dofs: Vec<usize> = (0..11).collect();
        let spring = Spring {
            name: "s".into(),
            kind,
            dofs: dofs.clone(),
        };
        let at = spring.tangents(&q, &v);
        // force = ∂V/∂q + damping; check the potential's gradient at zero velocity
        let zero = vec![0.0; q.len()];
        let (rest, rest_tangents) = (spring.force(&q, &zero), spring.tangents(&q, &zero));
        for j in 0..dofs.len() {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[j] += h;
            qm[j] -= h;
            let dv = (spring.force(&qp, &zero).potential - spring.force(&qm, &zero).potential) / (2.0 * h);
            assert!((dv - rest.force[j]).abs() < 1e-6, "{:?} gradient {j}", spring.kind);
            // damping matrix: the force is linear in q̇
            let (mut vp, mut vm) = (v.clone(), v.clone());
            vp[j] += h;
            vm[j] -= h;
            let (fp, fm) = (spring.force(&q, &vp).force, spring.force(&q, &vm).force);
            for i in 0..dofs.len() {
                assert!(((fp[i] - fm[i]) / (2.0 * h) - at.damping[(i, j)]).abs() < 1e-6);
            }
            // stiffness of the elastic part at zero velocity
            let (fp, fm) = (spring.force(&qp, &zero).force, spring.force(&qm, &zero).force);
            for i in 0..dofs.len() {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (fd - rest_tangents.stiffness[(i, j)]).abs() < 1e-5,
                    "{:?} ({i},{j}): {fd} vs {}",
                    spring.kind,
                    rest_tangents.stiffness[(i, j)]
                );
            }
        }
    }
}

#[test]
fn a_tension_only_spring_pulls_when_stretched_and_is_slack_when_short() {
    let spring = |rest_length: f64| Spring {
        name: "dropper".into(),
        kind: SpringKind::Translational {
            a: beam_marker(),
            b: rigid_marker(),
            stiffness: 40.0,
            damping: 0.0,
            rest_length,
            tension_only: true,
        },
        dofs: (0..11).collect(),
    };
    let (q, zero) = (state(), vec![0.0; 11]);
    let taut = spring(0.1).force(&q, &zero);
    assert!(taut.potential > 0.0 && taut.force.iter().any(|f| f.abs() > 1.0));
    let slack = spring(10.0).force(&q, &zero);
    assert!(slack.potential == 0.0 && slack.force.iter().all(|&f| f == 0.0));
    assert!(spring(10.0).tangents(&q, &zero).stiffness.iter().all(|&k| k == 0.0));
}
