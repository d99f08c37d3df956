use flexmbd_fatigue::{FatigueError, SnCurve, StressAmplitude, StressRange};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn basquin_gives_back_the_life_of_its_amplitude() {
    // σ_a = σ′_f (2N)^b with σ′_f = 900 MPa, b = −0.1.
    let curve = SnCurve::basquin(900e6, -0.1).unwrap();
    for n in [10.0_f64, 1e3, 1e5, 1e7, 1e9] {
        let amplitude = 900e6 * (2.0 * n).powf(-0.1);
        assert!(close(curve.cycles_to_failure(StressAmplitude(amplitude)), n, 1e-10));
        assert!(close(curve.cycles_to_failure(StressRange(2.0 * amplitude)), n, 1e-10));
        assert!(close(curve.range_at(n).unwrap().0, 2.0 * amplitude, 1e-12));
    }
    // σ_a = σ′_f at one reversal.
    assert!(close(curve.cycles_to_failure(StressAmplitude(900e6)), 0.5, 1e-12));
}

#[test]
fn eurocode3_detail_category_71() {
    // EN 1993-1-9 Fig. 7.1: Δσ_C at 2e6, m = 3 to 5e6, m = 5 to 1e8, cut-off below Δσ_L.
    let c = 71e6;
    let curve = SnCurve::eurocode3(c).unwrap();
    assert!(close(curve.cycles_to_failure(StressRange(c)), 2e6, 1e-12));
    let d = curve.range_at(5e6).unwrap().0;
    assert!(close(d, 0.7368063 * c, 1e-7));
    let l = curve.range_at(1e8).unwrap().0;
    assert!(close(l, 0.5492803 * d, 1e-6));
    assert!(close(l, 0.4047132 * c, 1e-6));
    // m = 3 above Δσ_D, m = 5 between Δσ_D and Δσ_L.
    assert!(close(curve.cycles_to_failure(StressRange(1.5 * c)), 2e6 / 3.375, 1e-12));
    let mid = 0.5 * (d + l);
    assert!(close(
        curve.cycles_to_failure(StressRange(mid)),
        5e6 * (d / mid).powi(5),
        1e-12
    ));
    assert!(close(curve.cycles_to_failure(StressRange(l)), 1e8, 1e-9));
    assert_eq!(curve.cycles_to_failure(StressRange(0.999 * l)), f64::INFINITY);
}

#[test]
fn iiw_fat_90() {
    // IIW: FAT at 2e6, m = 3 to the knee at 1e7, m = 22 beyond, no cut-off.
    let fat = 90e6;
    let curve = SnCurve::iiw_steel(fat).unwrap();
    assert!(close(curve.cycles_to_failure(StressRange(fat)), 2e6, 1e-12));
    let knee = fat * 0.2f64.powf(1.0 / 3.0);
    assert!(close(curve.range_at(1e7).unwrap().0, knee, 1e-12));
    let low = 0.5 * knee;
    assert!(close(
        curve.cycles_to_failure(StressRange(low)),
        1e7 * 2f64.powi(22),
        1e-10
    ));
    let limited = curve.with_endurance_limit_at(1e7).unwrap();
    assert_eq!(limited.cycles_to_failure(StressRange(low)), f64::INFINITY);
}

#[test]
fn reference_may_lie_on_any_segment() {
    let slopes = [3.0, 5.0, 9.0];
    let knees = [1e6, 1e7];
    let a = SnCurve::new(StressRange(200e6), 1e5, &slopes, &knees).unwrap();
    for n in [3e6, 1e6, 5e8] {
        let b = SnCurve::new(a.range_at(n).unwrap(), n, &slopes, &knees).unwrap();
        for s in [400e6, 150e6, 60e6, 30e6, 5e6] {
            let (na, nb) = (a.cycles_to_failure(StressRange(s)), b.cycles_to_failure(StressRange(s)));
            assert!(close(nb, na, 1e-11), "reference at {n}: {nb} vs {na}");
        }
    }
    // Continuous at the knees, log-linear with the right slope on each segment.
    for (i, &knee) in knees.iter().enumerate() {
        let s = a.range_at(knee).unwrap().0;
        assert!(close(a.cycles_to_failure(StressRange(s)), knee, 1e-11));
        let above = a.cycles_to_failure(StressRange(s * 1.01));
        let below = a.cycles_to_failure(StressRange(s / 1.01));
        assert!(close(knee / above, 1.01f64.powf(slopes[i]), 1e-10));
        assert!(close(below / knee, 1.01f64.powf(slopes[i + 1]), 1e-10));
    }
}

#[test]
fn haibach_continues_with_slope_two_m_minus_one() {
    let curve = SnCurve::haibach(StressRange(100e6), 2e6, 3.0, 5e6).unwrap();
    let knee = curve.range_at(5e6).unwrap().0;
    assert!(close(
        curve.cycles_to_failure(StressRange(knee / 2.0)),
        5e6 * 32.0,
        1e-10
    ));
}

#[test]
fn cutoff_in_range_or_amplitude() {
    let curve = SnCurve::new(StressRange(100e6), 1e6, &[4.0], &[]).unwrap();
    let by_amplitude = curve.clone().with_cutoff(StressAmplitude(20e6)).unwrap();
    let by_range = curve.with_cutoff(StressRange(40e6)).unwrap();
    assert_eq!(by_amplitude, by_range);
    assert_eq!(by_range.cycles_to_failure(StressRange(39.9e6)), f64::INFINITY);
    assert!(close(
        by_range.cycles_to_failure(StressRange(40e6)),
        1e6 * 2.5f64.powi(4),
        1e-12
    ));
    assert!(close(
        by_range.cycles_to_failure(StressAmplitude(20e6)),
        1e6 * 2.5f64.powi(4),
        1e-12
    ));
}

#[test]
fn degenerate_stresses() {
    let curve = SnCurve::new(StressRange(100e6), 1e6, &[3.0], &[]).unwrap();
    assert_eq!(curve.cycles_to_failure(StressRange(0.0)), f64::INFINITY);
    assert_eq!(curve.cycles_to_failure(StressRange(-5.0)), f64::INFINITY);
    assert_eq!(curve.cycles_to_failure(StressRange(f64::INFINITY)), 0.0);
    assert!(curve.cycles_to_failure(StressRange(f64::NAN)).is_nan());
}

#[test]
fn invalid_parameters_are_errors() {
    let ok = |slopes: &[f64], knees: &[f64]| SnCurve::new(StressRange(1e8), 1e6, slopes, knees);
    assert!(ok(&[3.0, 5.0], &[1e7]).is_ok());
    for (slopes, knees) in [
        (&[-3.0][..], &[][..]),
        (&[0.0][..], &[][..]),
        (&[f64::NAN][..], &[][..]),
        (&[f64::INFINITY][..], &[][..]),
        (&[3.0, 5.0][..], &[0.0][..]),
        (&[3.0, 5.0][..], &[f64::NAN][..]),
        (&[3.0, 5.0, 7.0][..], &[1e7, 1e7][..]),
        (&[3.0, 5.0, 7.0][..], &[1e7, 1e6][..]),
    ] {
        assert!(
            matches!(ok(slopes, knees), Err(FatigueError::InvalidParameter { .. })),
            "{slopes:?} {knees:?}"
        );
    }
    for (slopes, knees) in [(&[][..], &[][..]), (&[3.0][..], &[1e7][..]), (&[3.0, 5.0][..], &[][..])] {
        assert_eq!(
            ok(slopes, knees),
            Err(FatigueError::SegmentCount {
                slopes: slopes.len(),
                knees: knees.len()
            })
        );
    }
    for s in [-1e8, 0.0, f64::NAN] {
        assert!(SnCurve::new(StressRange(s), 1e6, &[3.0], &[]).is_err());
        assert!(SnCurve::eurocode3(s).is_err());
        assert!(SnCurve::iiw_steel(s).is_err());
    }
    assert!(SnCurve::new(StressRange(1e8), 0.0, &[3.0], &[]).is_err());
    assert!(SnCurve::basquin(900e6, 0.1).is_err());
    assert!(SnCurve::basquin(900e6, 0.0).is_err());
    assert!(SnCurve::basquin(900e6, f64::NAN).is_err());
    assert!(SnCurve::basquin(-900e6, -0.1).is_err());
    let curve = ok(&[3.0], &[]).unwrap();
    assert!(curve.clone().with_cutoff(StressRange(f64::NAN)).is_err());
    assert!(curve.clone().with_endurance_limit_at(-1.0).is_err());
    assert!(curve.range_at(0.0).is_err());
    let message = ok(&[3.0, 5.0, 7.0], &[1e7, 1e6]).unwrap_err().to_string();
    assert!(message.contains("knee"), "{message}");
}

#[test]
fn basquin_exponent_so_close_to_zero_that_the_slope_overflows_is_an_error() {
    for b in [-1e-320, f64::NEG_INFINITY] {
        assert!(
            matches!(
                SnCurve::basquin(900e6, b),
                Err(FatigueError::InvalidParameter {
                    name: "Basquin exponent b",
                    ..
                })
            ),
            "b = {b}"
        );
    }
}

#[test]
fn slope_so_small_that_a_knee_stress_overflows_is_an_error() {
    let result = SnCurve::new(StressRange(100e6), 1e6, &[1e-320, 3.0], &[1e7]);
    assert!(matches!(result, Err(FatigueError::Overflow { .. })), "{result:?}");
}
