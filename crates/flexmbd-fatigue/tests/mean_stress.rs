use flexmbd_fatigue::{count_cycles, FatigueError, MeanStressCorrection, RainflowOptions, StressRange};

const ALL: [MeanStressCorrection; 7] = [
    MeanStressCorrection::None,
    MeanStressCorrection::Goodman { ultimate: 500e6 },
    MeanStressCorrection::Gerber { ultimate: 500e6 },
    MeanStressCorrection::Soderberg { yield_strength: 350e6 },
    MeanStressCorrection::Morrow { sigma_f_prime: 900e6 },
    MeanStressCorrection::Swt,
    MeanStressCorrection::Walker { gamma: 0.3 },
];

fn eq(correction: MeanStressCorrection, range: f64, mean: f64) -> f64 {
    correction.equivalent_range(StressRange(range), mean).unwrap().0
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs()
}

#[test]
fn fully_reversed_sine_is_unchanged_by_every_correction() {
    let amplitude = 150e6;
    // 20 periods of 100 samples, from peak to peak.
    let sine: Vec<f64> = (0..=2000)
        .map(|k| amplitude * (2.0 * std::f64::consts::PI * k as f64 / 100.0).cos())
        .collect();
    let cycles = count_cycles(&sine, &RainflowOptions::default()).unwrap();
    assert!(cycles.len() >= 20);
    for c in &cycles {
        assert!(close(c.range, 2.0 * amplitude) && c.mean.abs() < 1e-6);
        for correction in ALL {
            assert!(close(eq(correction, c.range, c.mean), c.range), "{correction:?}");
        }
    }
    // With an exactly zero mean the range comes back bit for bit.
    for correction in ALL {
        assert_eq!(eq(correction, 300e6, 0.0), 300e6, "{correction:?}");
    }
}

#[test]
fn tensile_mean_by_hand() {
    // Δσ = 200 MPa, σ_m = 100 MPa: σ_a = 100 MPa, σ_max = 200 MPa.
    let (range, mean) = (200e6, 100e6);
    // Goodman, σ_u = 500: 100/(1 − 0.2) = 125 → 250.
    assert!(close(eq(ALL[1], range, mean), 250e6));
    // Gerber: 100/(1 − 0.04) = 104.1667 → 208.333.
    assert!(close(eq(ALL[2], range, mean), 200e6 / 0.96));
    // Soderberg, σ_y = 350: 100/(1 − 2/7) = 140 → 280.
    assert!(close(eq(ALL[3], range, mean), 280e6));
    // Morrow, σ′_f = 900: 100/(1 − 1/9) = 112.5 → 225.
    assert!(close(eq(ALL[4], range, mean), 225e6));
    // SWT: √(200·100) = 141.42 → 282.84 (not √(σ_max Δσ)).
    assert!(close(eq(ALL[5], range, mean), 2.0 * 20000f64.sqrt() * 1e6));
    // Walker γ = 0.3: 200^0.7 · 100^0.3 = 162.45 → 324.90.
    assert!(close(
        eq(ALL[6], range, mean),
        2.0 * 200f64.powf(0.7) * 100f64.powf(0.3) * 1e6
    ));
    // Walker γ = 0.5 is SWT, γ = 1 is no correction.
    let half = eq(MeanStressCorrection::Walker { gamma: 0.5 }, range, mean);
    assert!(close(half, eq(MeanStressCorrection::Swt, range, mean)));
    assert!(close(
        eq(MeanStressCorrection::Walker { gamma: 1.0 }, range, mean),
        range
    ));
}

#[test]
fn compressive_mean() {
    let (range, mean) = (200e6, -60e6);
    // No benefit from compression in the strength-based corrections.
    for correction in &ALL[..5] {
        assert_eq!(eq(*correction, range, mean), range, "{correction:?}");
    }
    // SWT: σ_max = 40 MPa, √(40·100) = 63.25 → 126.49.
    assert!(close(eq(ALL[5], range, mean), 2.0 * 4000f64.sqrt() * 1e6));
    // σ_max ≤ 0: no damage.
    for correction in [ALL[5], ALL[6]] {
        assert_eq!(eq(correction, range, -100e6), 0.0);
        assert_eq!(eq(correction, range, -300e6), 0.0);
    }
}

#[test]
fn mean_at_or_beyond_the_strength_is_static_failure() {
    for (correction, limit) in [(ALL[1], 500e6), (ALL[2], 500e6), (ALL[3], 350e6), (ALL[4], 900e6)] {
        for mean in [limit, 2.0 * limit] {
            match correction.equivalent_range(StressRange(10e6), mean) {
                Err(FatigueError::StaticFailure {
                    mean: m, strength: s, ..
                }) => assert_eq!((m, s), (mean, limit)),
                other => panic!("{correction:?} at mean {mean}: expected static failure, got {other:?}"),
            }
        }
        assert!(eq(correction, 10e6, 0.999 * limit).is_finite());
    }
    let message = ALL[1]
        .equivalent_range(StressRange(10e6), 600e6)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("6e8 Pa") && message.contains("ultimate strength 5e8 Pa") && message.contains("Goodman"),
        "{message}"
    );
    // A zero range is no cycle, whatever the mean.
    for correction in ALL {
        assert_eq!(eq(correction, 0.0, 1e9), 0.0);
    }
}

#[test]
fn invalid_parameters_are_errors() {
    let range = StressRange(100e6);
    for correction in [
        MeanStressCorrection::Goodman { ultimate: 0.0 },
        MeanStressCorrection::Gerber { ultimate: -1.0 },
        MeanStressCorrection::Soderberg {
            yield_strength: f64::NAN,
        },
        MeanStressCorrection::Morrow {
            sigma_f_prime: f64::INFINITY,
        },
        MeanStressCorrection::Walker { gamma: 1.5 },
        MeanStressCorrection::Walker { gamma: f64::NAN },
    ] {
        assert!(matches!(
            correction.equivalent_range(range, 0.0),
            Err(FatigueError::InvalidParameter { .. })
        ));
    }
    let none = MeanStressCorrection::None;
    assert!(none.equivalent_range(StressRange(-1.0), 0.0).is_err());
    assert!(none.equivalent_range(StressRange(f64::NAN), 0.0).is_err());
    assert!(none.equivalent_range(range, f64::NAN).is_err());
}

#[test]
fn goodman_just_below_the_ultimate_strength_overflows_to_an_error_not_infinity() {
    // 1 − σ_m/σ_u ≈ 1e-16 and a huge range: the equivalent range exceeds f64.
    let goodman = MeanStressCorrection::Goodman { ultimate: 1.0 };
    let result = goodman.equivalent_range(StressRange(1e300), 1.0 - f64::EPSILON / 2.0);
    assert!(matches!(result, Err(FatigueError::Overflow { .. })), "{result:?}");
}

#[test]
fn walker_with_a_tiny_amplitude_and_a_large_mean_stays_finite() {
    // σ_max/σ_a overflows, σ_max^(1−γ) σ_a^γ does not.
    let amplitude = 1e-300;
    let range = eq(MeanStressCorrection::Swt, 2.0 * amplitude, 1e10);
    assert!(close(range, 2.0 * (1e10_f64 * amplitude).sqrt()), "{range}");
    // The smallest range has an amplitude that rounds to zero: γ = 0 gives σ_ar = σ_max, not NaN.
    let tiny = f64::from_bits(1);
    assert_eq!(eq(MeanStressCorrection::Walker { gamma: 0.0 }, tiny, 1e6), 2e6);
    assert_eq!(eq(MeanStressCorrection::Swt, tiny, 1e6), 0.0);
}

#[test]
fn fully_reversed_smallest_range_is_unchanged() {
    // σ_a = Δσ/2 rounds to zero for the smallest subnormal range; the range must still come back exactly.
    let tiny = f64::from_bits(1);
    for correction in ALL {
        assert_eq!(eq(correction, tiny, 0.0), tiny, "{correction:?}");
    }
    assert_eq!(eq(MeanStressCorrection::None, tiny, 1e6), tiny);
}
