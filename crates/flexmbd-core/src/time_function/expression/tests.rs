use super::*;

fn jet(text: &str, t: f64) -> Jet {
    Expression::parse(text).unwrap().evaluate(t)
}

fn close(a: Jet, b: (f64, f64, f64)) {
    let tol = |x: f64| 1e-12 * (1.0 + x.abs());
    assert!((a.value - b.0).abs() < tol(b.0), "{a:?} {b:?}");
    assert!((a.first - b.1).abs() < tol(b.1), "{a:?} {b:?}");
    assert!((a.second - b.2).abs() < tol(b.2), "{a:?} {b:?}");
}

#[test]
fn values_and_derivatives_are_the_analytic_ones() {
    let t = 0.7_f64;
    close(jet("6*t - 45", t), (6.0 * t - 45.0, 6.0, 0.0));
    close(jet("-t^2", t), (-t * t, -2.0 * t, -2.0));
    close(jet("2^-1 + t^3/3", t), (0.5 + t.powi(3) / 3.0, t * t, 2.0 * t));
    let w = 2.0 * std::f64::consts::PI * 5.0;
    close(
        jet("0.01*sin(2*pi*5*t)", t),
        (
            0.01 * (w * t).sin(),
            0.01 * w * (w * t).cos(),
            -0.01 * w * w * (w * t).sin(),
        ),
    );
    close(jet("exp(-2*t)*cos(3*t)", t), {
        let (e, c, s) = ((-2.0 * t).exp(), (3.0 * t).cos(), (3.0 * t).sin());
        (e * c, e * (-2.0 * c - 3.0 * s), e * (4.0 * c + 12.0 * s - 9.0 * c))
    });
    close(
        jet("log(1 + t) + sqrt(t)", t),
        (
            (1.0 + t).ln() + t.sqrt(),
            1.0 / (1.0 + t) + 0.5 / t.sqrt(),
            -1.0 / (1.0 + t).powi(2) - 0.25 / t.powf(1.5),
        ),
    );
    close(
        jet("tan(t)", t),
        (t.tan(), 1.0 / t.cos().powi(2), 2.0 * t.tan() / t.cos().powi(2)),
    );
    close(
        jet("t^t", t),
        (
            t.powf(t),
            t.powf(t) * (t.ln() + 1.0),
            t.powf(t) * ((t.ln() + 1.0).powi(2) + 1.0 / t),
        ),
    );
    close(jet("abs(t - 1)", t), (0.3, -1.0, 0.0));
    close(jet("1/(2 - t)", t), (1.0 / 1.3, 1.0 / 1.69, 2.0 / 1.3f64.powi(3)));
}

#[test]
fn piecewise_picks_the_branch_of_its_piece() {
    // a smooth spin-up: θ = 750 t² up to 0.2 s, then 150 t − 15 (C¹ at the joint)
    let spin = "if(t < 0.2, 375*t^2, 150*t - 15)";
    close(jet(spin, 0.1), (3.75, 75.0, 750.0));
    close(jet(spin, 0.3), (30.0, 150.0, 0.0));
    close(jet("if(t >= 1, 1, 0)", 1.0), (1.0, 0.0, 0.0));
    close(jet("if(t <= 1, 1, 0)", 1.0), (1.0, 0.0, 0.0));
    close(jet("min(t, 0.5) + max(2*t, 1)", 0.7), (0.5 + 1.4, 2.0, 0.0));
    close(jet("min(t, 0.5)", 0.2), (0.2, 1.0, 0.0));
}

#[test]
fn bad_expressions_say_what_and_where() {
    let e = Expression::parse("6*t -").unwrap_err();
    assert_eq!(e.to_string(), "the expression ends too early at character 6");
    let e = Expression::parse("6*x").unwrap_err();
    assert!(e.message.contains("unknown name 'x'") && e.position == 2, "{e:?}");
    assert!(Expression::parse("sin(t").unwrap_err().message.contains("expected ')'"));
    assert!(Expression::parse("if(t, 1, 2)")
        .unwrap_err()
        .message
        .contains("comparison"));
    assert!(Expression::parse("2 3").unwrap_err().message.contains("unexpected '3'"));
    assert!(Expression::parse("__import__('os')")
        .unwrap_err()
        .message
        .contains("unexpected '_'"));
}
