use super::*;
use crate::model::{
    BeamSpec, Elements, JointSpec, MarkerSpec, ModelSpec, PathPoint, PointContactSpec, RigidBodySpec, SectionSpec,
};
use crate::system::{MatrixCoefficients, System};

/// A 2 m wire of 4 elements, pinned at both ends and pre-strained, and a 1 kg head under it whose
/// point presses it 2 mm deep at s(t) = 0.7 + 3t, with damping.
fn head_under_wire() -> ModelSpec {
    let beam = BeamSpec {
        name: "wire".into(),
        points: vec![PathPoint::Point([0.0, 0.0].into()), PathPoint::Point([2.0, 0.0].into())],
        elements: Elements::Total(4),
        material: None,
        youngs_modulus: 1.2e11,
        density: 9000.0,
        section: SectionSpec {
            area: 1.5e-4,
            second_moment: 1.6e-9,
            fibre_top: 0.006,
            fibre_bottom: -0.006,
        },
        damping_beta: 0.0,
        axial_strain: Default::default(),
        curvature: Default::default(),
        integration: Default::default(),
        velocity: None,
        prestrain: 1e-3,
        natural_length: None,
        reference_shape: Default::default(),
        node_coordinates: None,
        point_masses: Vec::new(),
    };
    let pin = |name: &str, s: f64| JointSpec::PinToGround {
        name: name.into(),
        at: MarkerSpec::Beam {
            beam: "wire".into(),
            arc_length: s,
        },
    };
    ModelSpec {
        gravity: [0.0, -9.81].into(),
        beams: vec![beam],
        rigid_bodies: vec![RigidBodySpec {
            name: "head".into(),
            mass: 1.0,
            inertia: 1e-3.into(),
            position: [0.85, -0.004].into(),
            angle: 0.1.into(),
            velocity: [0.0; 3].into(),
        }],
        joints: vec![pin("left", 0.0), pin("right", 2.0)],
        point_contacts: vec![PointContactSpec {
            name: "shoe".into(),
            at: MarkerSpec::Body {
                body: "head".into(),
                local: [0.0, 0.0].into(),
                angle: 0.0.into(),
            },
            beam: "wire".into(),
            position: TimeFunction::Linear {
                slope: 3.0,
                offset: 0.7,
            },
            stiffness: 5e4,
            damping: 30.0,
            offset: None,
            direction: [0.0, 1.0],
        }],
        ..ModelSpec::default()
    }
}

/// K x against the central difference of the residual along x, for the coordinates (stiffness)
/// or the velocities (damping), over the coordinates' rows (the matrix holds Φ_q in the
/// constraints' rows whatever the coefficients).
fn directional_error(system: &System, q: &[f64], v: &[f64], t: f64, damping: bool) -> f64 {
    let c = MatrixCoefficients {
        mass: 0.0,
        damping: if damping { 1.0 } else { 0.0 },
        stiffness: if damping { 0.0 } else { 1.0 },
    };
    let lambda = vec![0.0; system.ncon];
    let mut values = vec![0.0; system.pattern.nnz()];
    system.iteration_matrix(q, v, &lambda, t, 1.0, c, &mut values, &mut Vec::new());
    let mut x = vec![0.0; system.dim()];
    for (i, xi) in x.iter_mut().take(system.ndof).enumerate() {
        *xi = 1e-3 * (0.7 * i as f64 + 0.3).sin();
    }
    let mut kx = vec![0.0; system.dim()];
    system.pattern.mul_add(&values, &x, &mut kx);
    let eps = 1e-4;
    let residual = |sign: f64| {
        let mut r = vec![0.0; system.dim()];
        let (mut qs, mut vs) = (q.to_vec(), v.to_vec());
        let shifted = if damping { &mut vs } else { &mut qs };
        for (s, xi) in shifted.iter_mut().zip(&x) {
            *s += sign * eps * xi;
        }
        system.residual(&qs, &vs, None, &lambda, t, 1.0, &mut r);
        r
    };
    let (rp, rm) = (residual(1.0), residual(-1.0));
    let n = system.ndof;
    let scale = kx[..n].iter().fold(0.0f64, |m, a| m.max(a.abs()));
    kx[..n]
        .iter()
        .zip(rp.iter().zip(&rm))
        .map(|(k, (p, m))| (k - (p - m) / (2.0 * eps)).abs())
        .fold(0.0, f64::max)
        / scale
}

#[test]
fn the_point_contacts_tangents_are_the_derivatives_of_its_forces() {
    let system = System::new(&head_under_wire()).unwrap();
    let t = 0.05;
    let v: Vec<f64> = (0..system.ndof).map(|i| 0.01 * (1.3 * i as f64).cos()).collect();
    let touch = system.point_contacts[0].touch(&system.q0, &v, t).unwrap();
    assert!(touch.force > 50.0 && touch.xi > 0.1 && touch.xi < 0.9, "{touch:?}");
    for damping in [false, true] {
        let e = directional_error(&system, &system.q0, &v, t, damping);
        assert!(e < 1e-6, "damping {damping}: {e:e}");
    }
}

#[test]
fn the_point_contacts_forces_balance_and_vanish_apart() {
    let mut spec = head_under_wire();
    let system = System::new(&spec).unwrap();
    let c = &system.point_contacts[0];
    let touch = c
        .touch(&system.q0, &system.q0.iter().map(|_| 0.0).collect::<Vec<_>>(), 0.05)
        .unwrap();
    let f = c.forces(&system.q0, &touch);
    // the head's y against the four translational weights of the element's y
    let on_wire: f64 = (0..4)
        .map(|i| f[3 + 2 * i + 1] * if i % 2 == 0 { 1.0 } else { 0.0 })
        .sum();
    assert!((f[1] + on_wire).abs() < 1e-9 * f[1].abs(), "{f:?}");
    assert!((f[1] - touch.force).abs() < 1e-12 * touch.force);
    spec.rigid_bodies[0].position = [0.85, -0.02].into();
    let apart = System::new(&spec).unwrap();
    let zeros = vec![0.0; apart.ndof];
    let touch = apart.point_contacts[0].touch(&apart.q0, &zeros, 0.05).unwrap();
    assert!(touch.force == 0.0 && (touch.gap - 0.014).abs() < 1e-6, "{touch:?}");
}
