//! Time integration against exact solutions and conservation laws.

use flexmbd_core::model::*;
use flexmbd_core::solver::{simulate, DynamicOptions};
use flexmbd_core::system::System;

/// Complete elliptic integral of the first kind K(k) by the arithmetic–geometric mean.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0, (1.0 - k * k).sqrt());
    while (a - b).abs() > 1e-16 {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    std::f64::consts::PI / (2.0 * a)
}

fn pendulum(theta0: f64, arm: f64, mass: f64, inertia: f64) -> ModelSpec {
    ModelSpec {
        gravity: [0.0, -9.81].into(),
        rigid_bodies: vec![RigidBodySpec {
            name: "bob".into(),
            mass,
            inertia: inertia.into(),
            position: ([arm * theta0.sin(), -arm * theta0.cos()]).into(),
            angle: theta0.into(),
            velocity: [0.0; 3].into(),
        }],
        joints: vec![JointSpec::Revolute {
            name: "pivot".into(),
            a: MarkerSpec::Body {
                body: "bob".into(),
                local: [0.0, arm].into(),
                angle: 0.0.into(),
            },
            b: MarkerSpec::Ground {
                position: [0.0, 0.0].into(),
                angle: 0.0.into(),
            },
            angle: None,
        }],
        ..ModelSpec::default()
    }
}

/// Time of the first zero crossing of θ̇ after t = 0 (half period), linearly interpolated.
fn half_period(times: &[f64], omega: &[f64]) -> f64 {
    for i in 2..times.len() {
        if omega[i - 1] * omega[i] < 0.0 {
            return times[i - 1] - omega[i - 1] * (times[i] - times[i - 1]) / (omega[i] - omega[i - 1]);
        }
    }
    panic!("no turning point");
}

#[test]
fn large_amplitude_rigid_pendulum_period_matches_elliptic_integral() {
    let (theta0, arm, mass, inertia) = (2.0f64, 0.5, 1.2, 0.03);
    let system = System::new(&pendulum(theta0, arm, mass, inertia)).unwrap();
    let i_pivot = inertia + mass * arm * arm;
    let exact = 4.0 * (i_pivot / (mass * 9.81 * arm)).sqrt() * elliptic_k((theta0 / 2.0).sin());
    let dt = 2e-4;
    let mut opts = DynamicOptions::new(0.6 * exact, dt);
    opts.rho_inf = 1.0;
    let (res, status) = simulate(&system, &opts, &mut |_, _| true);
    status.unwrap();
    let n = res.ndof;
    let omega: Vec<f64> = (0..res.len()).map(|k| res.velocities[k * n + 2]).collect();
    let period = 2.0 * half_period(&res.times, &omega);
    let rel = (period / exact - 1.0).abs();
    println!(
        "period {period:.8} s, exact {exact:.8} s, relative error {rel:.2e}; {:?}; max violation {:.2e}",
        res.stats,
        res.constraint_violation.iter().fold(0.0f64, |a, b| a.max(*b))
    );
    assert!(rel < 1e-4);
    // the pin holds to round-off at every output
    assert!(res.constraint_violation.iter().all(|&v| v <= 1e-10));
}

#[test]
fn pendulum_converges_at_second_order_in_time() {
    // error of θ(T) against a fine-step reference, for h and h/2: ratio ≈ 4
    let system = System::new(&pendulum(1.0, 0.5, 1.0, 0.02)).unwrap();
    let angle_at_end = |dt: f64, rho: f64| {
        let mut opts = DynamicOptions::new(0.5, dt);
        opts.rho_inf = rho;
        opts.newton.relative_tolerance = 1e-12;
        opts.newton.absolute_tolerance = 1e-14;
        let (res, status) = simulate(&system, &opts, &mut |_, _| true);
        status.unwrap();
        res.coordinates[(res.len() - 1) * res.ndof + 2]
    };
    for rho in [1.0, 0.6] {
        let reference = angle_at_end(2.5e-5, rho);
        let (e1, e2) = (
            (angle_at_end(4e-3, rho) - reference).abs(),
            (angle_at_end(2e-3, rho) - reference).abs(),
        );
        let order = (e1 / e2).log2();
        println!("rho={rho}: errors {e1:.3e} {e2:.3e} order {order:.3}");
        assert!((order - 2.0).abs() < 0.15, "observed order {order}");
    }
}

#[test]
fn observer_sees_the_outputs_so_far_and_tails_reassemble_them() {
    let system = System::new(&pendulum(1.0, 0.5, 1.0, 0.02)).unwrap();
    let opts = DynamicOptions::new(0.05, 1e-3);
    let mut chunks: Vec<flexmbd_core::solver::Results> = Vec::new();
    let mut delivered = 0;
    let (res, status) = simulate(&system, &opts, &mut |_, so_far| {
        if so_far.len() >= delivered + 7 {
            chunks.push(so_far.tail(delivered));
            delivered = so_far.len();
        }
        true
    });
    status.unwrap();
    chunks.push(res.tail(delivered));
    let times: Vec<f64> = chunks.iter().flat_map(|c| c.times.clone()).collect();
    let q: Vec<f64> = chunks.iter().flat_map(|c| c.coordinates.clone()).collect();
    let reactions: Vec<f64> = chunks.iter().flat_map(|c| c.reactions.clone()).collect();
    assert!(chunks.len() > 3);
    assert_eq!(times, res.times);
    assert_eq!(q, res.coordinates);
    assert_eq!(reactions, res.reactions);
}
