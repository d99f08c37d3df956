use super::*;

fn check_derivatives(f: &TimeFunction, t: f64) {
    let h = 1e-6;
    let (_, d1, d2) = f.evaluate(t);
    let fd1 = (f.value(t + h) - f.value(t - h)) / (2.0 * h);
    let fd2 = (f.evaluate(t + h).1 - f.evaluate(t - h).1) / (2.0 * h);
    assert!((d1 - fd1).abs() < 1e-6 * (1.0 + d1.abs()), "{f:?} t={t}");
    assert!((d2 - fd2).abs() < 1e-5 * (1.0 + d2.abs()), "{f:?} t={t}");
}

#[test]
fn derivatives_match_differences_away_from_kinks() {
    let fs = [
        TimeFunction::Constant { value: 2.0 },
        TimeFunction::Ramp {
            start_time: 0.1,
            end_time: 0.5,
            start_value: 1.0,
            end_value: -3.0,
        },
        TimeFunction::Harmonic {
            amplitude: 0.3,
            frequency: 2.0,
            phase: 0.4,
            offset: 1.0,
        },
        TimeFunction::Tabulated {
            times: vec![0.0, 0.2, 1.0],
            values: vec![0.0, 1.0, -1.0],
        },
    ];
    for f in &fs {
        assert!(f.validate().is_ok());
        for t in [0.05, 0.3, 0.7, 1.5] {
            check_derivatives(f, t);
        }
    }
    assert_eq!(fs[3].value(0.1), 0.5);
    assert!((fs[1].value(0.3) + 1.0).abs() < 1e-15);
}

/// ∫₀ᵗ f by composite Simpson's rule on pieces that do not straddle a kink.
fn simpson(f: &TimeFunction, t: f64, kinks: &[f64]) -> f64 {
    let mut edges = vec![0.0];
    edges.extend(kinks.iter().copied().filter(|&k| k > 0.0 && k < t));
    edges.push(t);
    edges
        .windows(2)
        .map(|w| {
            let (a, b, n) = (w[0], w[1], 2000);
            let h = (b - a) / n as f64;
            let inner: f64 = (1..n)
                .map(|i| f.value(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
                .sum();
            h / 3.0 * (f.value(a) + inner + f.value(b))
        })
        .sum()
}

#[test]
fn integrals_are_exact_and_their_derivatives_are_the_rate() {
    let rates = [
        (TimeFunction::Constant { value: 150.0 }, vec![]),
        (
            TimeFunction::Linear {
                slope: -2.0,
                offset: 3.0,
            },
            vec![],
        ),
        (
            TimeFunction::Ramp {
                start_time: 0.1,
                end_time: 0.5,
                start_value: 1.0,
                end_value: -3.0,
            },
            vec![0.1, 0.5],
        ),
        (
            TimeFunction::Ramp {
                start_time: -0.2,
                end_time: 0.35,
                start_value: 0.0,
                end_value: 150.0,
            },
            vec![0.35],
        ),
        (
            TimeFunction::Harmonic {
                amplitude: 0.3,
                frequency: 2.0,
                phase: 0.4,
                offset: 1.0,
            },
            vec![],
        ),
        (
            TimeFunction::Tabulated {
                times: vec![0.2, 0.5, 1.0],
                values: vec![2.0, 1.0, -1.0],
            },
            vec![0.2, 0.5, 1.0],
        ),
    ];
    for (rate, kinks) in rates {
        let f = TimeFunction::Integral {
            rate: Box::new(rate.clone()),
            initial: 0.7,
        };
        assert!(f.validate().is_ok());
        assert_eq!(f.value(0.0), 0.7);
        for t in [0.05, 0.3, 0.7, 1.5] {
            let exact = simpson(&rate, t, &kinks);
            assert!(
                (f.value(t) - 0.7 - exact).abs() < 1e-10 * (1.0 + exact.abs()),
                "{rate:?} t={t}"
            );
            check_derivatives(&f, t);
        }
    }
    let nested = TimeFunction::Integral {
        rate: Box::new(TimeFunction::Integral {
            rate: Box::new(TimeFunction::Constant { value: 1.0 }),
            initial: 0.0,
        }),
        initial: 0.0,
    };
    assert!(nested
        .validate()
        .unwrap_err()
        .contains("not an integral, expression, spline or callable"));
}

#[test]
fn a_linear_function_never_stops() {
    let f = TimeFunction::Linear {
        slope: 150.0,
        offset: 0.5,
    };
    assert_eq!(f.evaluate(1e3), (0.5 + 150.0 * 1e3, 150.0, 0.0));
}

#[test]
fn invalid_parameters_are_reported() {
    let bad = TimeFunction::Tabulated {
        times: vec![0.0, 0.0],
        values: vec![1.0, 2.0],
    };
    assert!(bad.validate().unwrap_err().contains("increasing"));
    let bad = TimeFunction::Constant { value: f64::NAN };
    assert!(bad.validate().unwrap_err().contains("finite"));
}
