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
            _ => unreachable!(),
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

#[test]
fn a_force_and_a_torque_on_a_spatial_body_do_the_work_of_its_wrench_and_their_tangent_matches_differences() {
    // fixed in space, and following the body (given in its frame: F = A F̄, n = A n̄)
    use crate::math::Vec3;
    use crate::system::spatial_body::{parameters_at, quadratic_forms, rotation, SpatialInertia};
    let local = Vec3::new(0.3, -0.1, 0.2);
    let (force, torque) = (Vec3::new(2.0, -1.0, 0.5), Vec3::new(-0.4, 0.7, 0.3));
    let p = nalgebra::Vector4::new(0.8, 0.3, -0.4, 0.2).normalize();
    let q: Vec<f64> = [9.0, 0.1, 0.2, 0.3].iter().copied().chain(p.iter().copied()).collect();
    let turn = rotation(&parameters_at(&q, 1));
    for follower in [false, true] {
        let load = LoadKind::SpatialBody {
            first_dof: 1,
            forms: Box::new(quadratic_forms(&local)),
            force,
            torque: if follower { local.cross(&force) + torque } else { torque },
            follower,
            function: TimeFunction::Constant { value: 1.5 },
        };
        let mut out = vec![0.0; q.len()];
        load.add_force(&q, 0.0, 2.0, &mut out);
        // F on x, and on p the torque of F about the centre plus n as 2Gᵀ(·), apart from a multiple
        // of p (the work of a change of |p|, which the normalization's row takes)
        let (f, n) = if follower {
            (turn * force * 3.0, turn * torque * 3.0)
        } else {
            (force * 3.0, torque * 3.0)
        };
        let arm = turn * local;
        let expected = SpatialInertia::torque_force(&parameters_at(&q, 1), &(arm.cross(&f) + n));
        assert!(out[0] == 0.0 && (Vec3::new(out[1], out[2], out[3]) - f).norm() < 1e-14);
        let on_p = nalgebra::Vector4::from_fn(|k, _| out[4 + k]);
        let turning = on_p - p * p.dot(&on_p);
        assert!((turning - expected).norm() < 1e-14, "{turning} {expected}");
        let h = load.stiffness(&q, 0.0, 2.0);
        let step = 1e-7;
        for j in 0..7 {
            let shifted = |d: f64| {
                let mut x = q.clone();
                x[1 + j] += d;
                let mut g = vec![0.0; q.len()];
                load.add_force(&x, 0.0, 2.0, &mut g);
                g
            };
            let (plus, minus) = (shifted(step), shifted(-step));
            for i in 0..7 {
                let fd = (plus[1 + i] - minus[1 + i]) / (2.0 * step);
                assert!((h[(i, j)] - fd).abs() < 1e-7, "({i}, {j}): {} vs {fd}", h[(i, j)]);
            }
        }
    }
}

/// A turned body for the spatial springs' tests.
fn spatial_body(name: &str, position: [f64; 3], angle: [f64; 3]) -> crate::model::RigidBodySpec {
    use crate::model::{BodyVelocity, Inertia, Rotation};
    crate::model::RigidBodySpec {
        name: name.into(),
        mass: 1.0,
        inertia: Inertia::Principal([1e-3, 2e-3, 3e-3]),
        position: position.into(),
        angle: Rotation::Spatial(angle),
        velocity: BodyVelocity::default(),
    }
}

/// The spring of a spatial cantilever's model with `bodies` and `spring`, at a state moved from
/// the start and velocities v.
fn spatial_spring(
    bodies: Vec<crate::model::RigidBodySpec>,
    spring: crate::model::SpringSpec,
) -> (crate::system::System, Vec<f64>, Vec<f64>) {
    use crate::system::tests::cantilever;
    let mut spec = cantilever(4, 1.0, 2.1e11, 3.1e-6, 7.9e-13, 7850.0);
    spec.dimension = 3;
    spec.joints.clear();
    spec.rigid_bodies = bodies;
    spec.springs.push(spring);
    let system = crate::system::System::new(&spec).unwrap();
    let mut q = system.q0.clone();
    let v: Vec<f64> = (0..q.len()).map(|i| 0.1 * ((i as f64) * 0.7).sin()).collect();
    for (i, x) in q.iter_mut().enumerate() {
        *x += 0.01 * ((i as f64) * 1.3).cos();
    }
    (system, q, v)
}

/// ∂f/∂q at rest (it leaves out how the damping force's rate J(q)q̇ turns with q) and ∂f/∂q̇
/// moving, against central differences of the force, to 1e-6 of their largest entries.
fn assert_tangents_match_differences(spring: &Spring, q: &[f64], v: &[f64]) {
    let rest = vec![0.0; q.len()];
    let (at_rest, moving) = (spring.tangents(q, &rest), spring.tangents(q, v));
    let h = 1e-7;
    let n = spring.dofs.len();
    for (j, &d) in spring.dofs.iter().enumerate() {
        let at = |dq: f64, dv: f64, v: &[f64]| {
            let (mut q2, mut v2) = (q.to_vec(), v.to_vec());
            q2[d] += dq;
            v2[d] += dv;
            spring.force(&q2, &v2).force
        };
        let (kp, km) = (at(h, 0.0, &rest), at(-h, 0.0, &rest));
        let (cp, cm) = (at(0.0, h, v), at(0.0, -h, v));
        for i in 0..n {
            let (dk, dc) = ((kp[i] - km[i]) / (2.0 * h), (cp[i] - cm[i]) / (2.0 * h));
            let (k, c) = (at_rest.stiffness[(i, j)], moving.damping[(i, j)]);
            assert!(
                (k - dk).abs() < 1e-6 * at_rest.stiffness.amax(),
                "∂f/∂q ({i}, {j}): {k} vs {dk}"
            );
            assert!(
                (c - dc).abs() < 1e-6 * moving.damping.amax(),
                "∂f/∂q̇ ({i}, {j}): {c} vs {dc}"
            );
        }
    }
}

#[test]
fn a_spatial_spring_between_a_body_and_a_beam_point_has_the_tangent_of_central_differences() {
    use crate::model::{MarkerSpec, Rotation, SpringSpec};
    let spring = SpringSpec::Translational {
        name: "s".into(),
        a: MarkerSpec::Body {
            body: "box".into(),
            local: [0.05, -0.02, 0.1].into(),
            angle: Rotation::default(),
        },
        b: MarkerSpec::Beam {
            beam: "beam".into(),
            arc_length: 0.37,
        },
        stiffness: 300.0,
        damping: 2.0,
        rest_length: Some(0.2),
        tension_only: false,
    };
    let (system, q, v) = spatial_spring(vec![spatial_body("box", [0.4, 0.3, -0.2], [0.3, -0.2, 0.5])], spring);
    assert_tangents_match_differences(&system.springs[0], &q, &v);
}

#[test]
fn a_spatial_torsion_spring_is_the_gradient_of_its_energy_with_the_tangent_of_central_differences() {
    // between two turned bodies, their markers' frames turned otherwise, pre-twisted by φ₀, and
    // from the ground to a body: at rest f = ∂V/∂q, V = ½k(φ − φ₀)²
    use crate::model::{MarkerSpec, Rotation, SpringSpec};
    let body = |name: &str, angle: [f64; 3]| MarkerSpec::Body {
        body: name.into(),
        local: [0.05, -0.02, 0.1].into(),
        angle: Rotation::Spatial(angle),
    };
    let ground = MarkerSpec::Ground {
        position: [0.1, 0.0, 0.2].into(),
        angle: Rotation::Spatial([0.2, 0.4, -0.3]),
    };
    for (a, rest_angle) in [(body("one", [0.1, -0.3, 0.2]), Some(0.4)), (ground, None)] {
        let spring = SpringSpec::Torsion {
            name: "s".into(),
            a,
            b: body("two", [-0.2, 0.1, 0.3]),
            stiffness: 30.0,
            damping: 0.5,
            rest_angle,
        };
        let bodies = vec![
            spatial_body("one", [0.4, 0.3, -0.2], [0.3, -0.2, 0.5]),
            spatial_body("two", [-0.1, 0.2, 0.3], [-0.6, 0.4, 0.1]),
        ];
        let (system, q, v) = spatial_spring(bodies, spring);
        let spring = &system.springs[0];
        assert_tangents_match_differences(spring, &q, &v);
        let rest = vec![0.0; q.len()];
        let f = spring.force(&q, &rest).force;
        let h = 1e-6;
        for (j, &d) in spring.dofs.iter().enumerate() {
            let potential = |dq: f64| {
                let mut q2 = q.clone();
                q2[d] += dq;
                spring.force(&q2, &rest).potential
            };
            let dv = (potential(h) - potential(-h)) / (2.0 * h);
            assert!((f[j] - dv).abs() < 1e-7 * f.amax(), "{j}: {} vs {dv}", f[j]);
        }
        assert!(f.amax() > 0.1, "the spring is twisted");
    }
}
