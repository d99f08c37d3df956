use super::*;
use nalgebra::{Rotation3, Unit};

/// Hamilton's product a ⊗ b = (a₀b₀ − a·b, a₀b + b₀a + a × b).
fn product(a: &EulerParameters, b: &EulerParameters) -> EulerParameters {
    let (av, bv) = (a.fixed_rows::<3>(1).into_owned(), b.fixed_rows::<3>(1).into_owned());
    let v = bv * a[0] + av * b[0] + av.cross(&bv);
    Vector4::new(a[0] * b[0] - av.dot(&bv), v.x, v.y, v.z)
}

/// (0, w) as Euler parameters.
fn pure(w: &Vector3<f64>) -> EulerParameters {
    Vector4::new(0.0, w.x, w.y, w.z)
}

fn body() -> SpatialInertia {
    SpatialInertia {
        inertia: Matrix3::new(2e-3, 1e-4, -2e-4, 1e-4, 3e-3, 5e-5, -2e-4, 5e-5, 4e-3),
    }
}

/// A unit p and a rate of it, ṗ = ½p ⊗ (0, ω̄), from a few numbers.
fn state(k: f64) -> (EulerParameters, EulerParameters) {
    let axis = Vector3::new(0.3 + k, -0.7, 0.5 * k).normalize();
    let p = about_axis(&axis, 1.1 + k);
    let p_dot = product(&p, &pure(&Vector3::new(3.0, -1.0 + k, 2.0))) * 0.5;
    (p, p_dot)
}

#[test]
fn rotation_and_angular_velocity_are_those_of_the_axis_and_angle() {
    // A(p) of a rotation about an axis is Rodrigues' matrix, and p(t) turning at a rate φ̇ about a
    // fixed axis has ω = φ̇n and ω̄ = Aᵀω: round-off of the products
    for k in 0..5 {
        let axis = Vector3::new(1.0, -2.0 + k as f64, 0.5).normalize();
        let angle = 0.7 * k as f64 - 1.3;
        let p = about_axis(&axis, angle);
        let rodrigues = Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle).into_inner();
        assert!((rotation(&p) - rodrigues).amax() < 4e-16, "{k}");
        let rate = 2.5;
        let p_dot = Vector4::new(-(0.5 * angle).sin(), 0.0, 0.0, 0.0) * (0.5 * rate)
            + Vector4::new(0.0, axis.x, axis.y, axis.z) * ((0.5 * angle).cos() * 0.5 * rate);
        let w = SpatialInertia::angular_velocity(&p, &p_dot);
        assert!((w - axis * rate).amax() < 4e-15, "{k}: {w:?}");
        let w_body = SpatialInertia::body_angular_velocity(&p, &p_dot);
        assert!((w_body - rotation(&p).transpose() * w).amax() < 4e-15, "{k}");
    }
}

#[test]
fn kinetic_energy_is_that_of_the_mass_matrix() {
    let body = body();
    for k in 0..4 {
        let (p, p_dot) = state(k as f64 * 0.3);
        let t = body.kinetic_energy(&p, &p_dot);
        let m = body.mass_matrix(&p);
        assert!((0.5 * p_dot.dot(&(m * p_dot)) - t).abs() < 1e-14 * t, "{k}");
        assert!(
            (m * p).amax() < 1e-17,
            "M p = 0: the rotation does not see the parameters' scale"
        );
    }
}

#[test]
fn inertia_tangent_matches_central_differences() {
    // f is quadratic in p and in ṗ, each alone: central differences have no truncation error, and
    // their round-off, ε·|f|/h ≈ 2e-11 of f's scale, is far below the bound
    let body = body();
    let h = 1e-5;
    for k in 0..4 {
        let (p, p_dot) = state(k as f64 * 0.25);
        let p_ddot = Vector4::new(0.3, -1.2, 0.8, 2.0) * (1.0 + k as f64);
        let (by_p, by_p_dot) = body.inertia_tangent(&p, &p_dot, &p_ddot);
        let scale = body.inertia_force(&p, &p_dot, &p_ddot).amax().max(1e-3);
        for c in 0..4 {
            let e = Vector4::ith(c, h);
            let dp = (body.inertia_force(&(p + e), &p_dot, &p_ddot) - body.inertia_force(&(p - e), &p_dot, &p_ddot))
                / (2.0 * h);
            let dv = (body.inertia_force(&p, &(p_dot + e), &p_ddot) - body.inertia_force(&p, &(p_dot - e), &p_ddot))
                / (2.0 * h);
            assert!((dp - by_p.column(c)).amax() < 1e-9 * scale, "{k} ∂/∂p column {c}");
            assert!((dv - by_p_dot.column(c)).amax() < 1e-9 * scale, "{k} ∂/∂ṗ column {c}");
        }
    }
}

#[test]
fn a_heavy_symmetric_top_in_steady_precession_satisfies_the_equations_of_motion() {
    // a top on a fixed point, inertia (A, A, C) about it, its centre of mass l up its axis, at a
    // constant nutation θ precessing at Ω with spin ω₃ = ψ̇ + Ω cos θ, where mgl = Ω(Cω₃ − AΩ cos θ)
    // (Goldstein §5.7): with its exact p(t), ṗ, p̈ (ZXZ angles, ṗ = ½p ⊗ (0, ω̄)) the inertia force
    // less the gravity torque's is a multiple of p, the normalization row's reaction, to round-off
    let (a, c, m, l, g): (f64, f64, f64, f64, f64) = (2.5e-3, 4e-3, 0.5, 0.05, 9.81);
    let (theta, w3): (f64, f64) = (0.6, 80.0);
    let (ac, cw) = (a * theta.cos(), c * w3);
    let omega = (cw - (cw * cw - 4.0 * ac * m * g * l).sqrt()) / (2.0 * ac);
    let spin = w3 - omega * theta.cos();
    let top = SpatialInertia {
        inertia: Matrix3::from_diagonal(&Vector3::new(a, a, c)),
    };
    let (ez, ex) = (Vector3::z(), Vector3::x());
    for t in [0.0, 0.013, 0.21, 1.7] {
        let (phi, psi) = (omega * t, spin * t);
        let p = product(
            &product(&about_axis(&ez, phi), &about_axis(&ex, theta)),
            &about_axis(&ez, psi),
        );
        let (s, co) = (psi.sin(), psi.cos());
        let w = Vector3::new(omega * theta.sin() * s, omega * theta.sin() * co, w3);
        let w_dot = Vector3::new(omega * theta.sin() * co * spin, -omega * theta.sin() * s * spin, 0.0);
        let p_dot = product(&p, &pure(&w)) * 0.5;
        let p_ddot = (product(&p_dot, &pure(&w)) + product(&p, &pure(&w_dot))) * 0.5;
        let centre = rotation(&p) * ez * l;
        let torque = centre.cross(&Vector3::new(0.0, 0.0, -m * g));
        let r = top.inertia_force(&p, &p_dot, &p_ddot) - SpatialInertia::torque_force(&p, &torque);
        let off = r - p * p.dot(&r);
        let scale = SpatialInertia::torque_force(&p, &torque).amax();
        assert!(off.amax() < 1e-13 * scale, "t = {t}: {off:?} of {scale:e}");
        // and ṗ is the rate of p(t): central differences of step 1e-6 s, exact to (ω h)² ≈ 1e-8
        let at = |t: f64| {
            let (phi, psi) = (omega * t, spin * t);
            product(
                &product(&about_axis(&ez, phi), &about_axis(&ex, theta)),
                &about_axis(&ez, psi),
            )
        };
        let h = 1e-6;
        let rate = (at(t + h) - at(t - h)) / (2.0 * h);
        assert!((rate - p_dot).amax() < 1e-8 * w3, "t = {t}: {rate:?} against {p_dot:?}");
    }
}
