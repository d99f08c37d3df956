use flexmbd_fatigue::{
    damage_equivalent_range, miner_damage, Cycle, DutyCycle, FatigueError, MeanStressCorrection, SnCurve, StressRange,
};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

fn cycle(range: f64, mean: f64, count: f64) -> Cycle {
    Cycle {
        range,
        mean,
        count,
        start_index: 0,
        end_index: 1,
    }
}

/// 100 MPa at 1e6 cycles, m = 3 down to the knee at 1e7 (46.4159 MPa), then m = 5.
fn two_slope() -> SnCurve {
    SnCurve::new(StressRange(100e6), 1e6, &[3.0, 5.0], &[1e7]).unwrap()
}

#[test]
fn miner_sum_by_hand_on_a_two_slope_curve() {
    let cycles = [
        cycle(200e6, 0.0, 1.0), // N = 1e6 (1/2)^3 = 125 000
        cycle(150e6, 0.0, 0.5), // N = 1e6 (2/3)^3 = 296 296.3
        cycle(30e6, 0.0, 1.0),  // N = 1e7 (46.41589/30)^5 = 8.865 986e7
        cycle(20e6, 0.0, 0.5),  // N = 1e7 (46.41589/20)^5 = 6.732 608e8
    ];
    let hand = [8.0e-6, 1.6875e-6, 1.127_906e-8, 7.426_542e-10];
    let result = miner_damage(&cycles, &two_slope(), &MeanStressCorrection::None).unwrap();
    assert_eq!(result.per_cycle.len(), 4);
    for (d, h) in result.per_cycle.iter().zip(hand) {
        assert!(close(*d, h, 1e-6), "{d} vs {h}");
    }
    assert!(close(result.total, 9.699_522e-6, 1e-6));
    assert!(close(result.life_repeats(), 103_097.87, 1e-6));
    // A 36 s history: 103 097.87 × 36 s = 1030.98 h.
    assert!(close(result.life_hours(36.0).unwrap(), 1030.9787, 1e-6));
    assert!(result.life_hours(0.0).is_err());
    assert!(result.life_hours(f64::NAN).is_err());
}

#[test]
fn miner_applies_the_mean_stress_correction() {
    // Goodman, σ_u = 500 MPa: Δσ = 200, σ_m = 50 → 200/0.9 = 222.2 MPa, N = 1e6 · 0.9^3.
    let goodman = MeanStressCorrection::Goodman { ultimate: 500e6 };
    let result = miner_damage(&[cycle(200e6, 50e6, 1.0)], &two_slope(), &goodman).unwrap();
    assert!(close(result.total, 1.0 / 729_000.0 * 8.0, 1e-12));
    // Mean at the ultimate: static failure, an error rather than an infinite damage.
    let result = miner_damage(&[cycle(10e6, 500e6, 0.5)], &two_slope(), &goodman);
    assert!(matches!(result, Err(FatigueError::StaticFailure { .. })), "{result:?}");
}

#[test]
fn miner_damage_of_a_range_far_beyond_any_material_is_an_overflow_error() {
    // N underflows to 0 at 1e300 Pa: the damage would be infinite.
    let result = miner_damage(&[cycle(1e300, 0.0, 1.0)], &two_slope(), &MeanStressCorrection::None);
    assert!(matches!(result, Err(FatigueError::Overflow { .. })), "{result:?}");
    // A zero count does no damage however large the range.
    let zero = miner_damage(&[cycle(1e300, 0.0, 0.0)], &two_slope(), &MeanStressCorrection::None).unwrap();
    assert_eq!(zero.total, 0.0);
}

#[test]
fn damage_equivalent_range_overflow_is_an_error() {
    let result = damage_equivalent_range(&[cycle(1e300, 0.0, 1.0)], 1.0, 1e-300);
    assert!(matches!(result, Err(FatigueError::Overflow { .. })), "{result:?}");
}

#[test]
fn no_damage_below_the_cutoff() {
    let curve = two_slope().with_endurance_limit_at(1e7).unwrap();
    let result = miner_damage(&[cycle(40e6, 0.0, 1.0)], &curve, &MeanStressCorrection::None).unwrap();
    assert_eq!(result.per_cycle, vec![0.0]);
    assert_eq!(result.life_repeats(), f64::INFINITY);
    let empty = miner_damage(&[], &curve, &MeanStressCorrection::None).unwrap();
    assert_eq!((empty.total, empty.per_cycle.len()), (0.0, 0));
    assert_eq!(empty.life_repeats(), f64::INFINITY);
}

#[test]
fn damage_equivalent_range_by_hand() {
    let cycles = [cycle(100e6, 0.0, 1.0), cycle(50e6, 0.0, 0.5)];
    // (1 · 100³ + 0.5 · 50³) / 1.0625 = 100³.
    let eq = damage_equivalent_range(&cycles, 3.0, 1.0625).unwrap().0;
    assert!(close(eq, 100e6, 1e-12));
    // (1 062 500 / 1)^(1/3) = 102.041 378 MPa.
    let eq = damage_equivalent_range(&cycles, 3.0, 1.0).unwrap().0;
    assert!(close(eq, 102.041_377_5e6, 1e-9));
    // n_eq cycles of Δσ_eq do the Miner damage of the cycles on a single-slope curve.
    let curve = SnCurve::new(StressRange(80e6), 2e6, &[3.0], &[]).unwrap();
    let d = miner_damage(&cycles, &curve, &MeanStressCorrection::None)
        .unwrap()
        .total;
    let n_eq = 2e6;
    let eq = damage_equivalent_range(&cycles, 3.0, n_eq).unwrap();
    assert!(close(n_eq / curve.cycles_to_failure(eq), d, 1e-12));
    // Large ranges and slopes do not overflow.
    let eq = damage_equivalent_range(&[cycle(1e300, 0.0, 1.0)], 22.0, 1.0).unwrap().0;
    assert!(close(eq, 1e300, 1e-12));
    assert_eq!(damage_equivalent_range(&[], 3.0, 1.0).unwrap().0, 0.0);
    assert!(damage_equivalent_range(&cycles, 0.0, 1.0).is_err());
    assert!(damage_equivalent_range(&cycles, 3.0, -1.0).is_err());
    assert!(damage_equivalent_range(&[cycle(-1.0, 0.0, 1.0)], 3.0, 1.0).is_err());
}

#[test]
fn duty_cycle_combines_blocks() {
    let mut duty = DutyCycle::new();
    // 1000 lifts of damage 1e-4 each: 0.1.
    duty.add_repeats(1e-4, 1000.0).unwrap();
    // 3 h of a 10 s history of damage 2e-6: 1080 repeats, 2.16e-3.
    duty.add_exposure(2e-6, 10.0, 3.0 * 3600.0).unwrap();
    // An unused block with infinite damage adds nothing.
    duty.add_repeats(f64::INFINITY, 0.0).unwrap();
    assert_eq!(duty.blocks().len(), 3);
    assert!(close(duty.blocks()[1].repeats, 1080.0, 1e-15));
    assert!(close(duty.damage(), 0.10216, 1e-12));
    assert!(close(duty.life_repeats(), 1.0 / 0.10216, 1e-12));
    // One duty cycle a day: life in hours = 24 / D.
    assert!(close(duty.life_hours(86_400.0).unwrap(), 24.0 / 0.10216, 1e-12));
    assert_eq!(DutyCycle::new().life_repeats(), f64::INFINITY);

    assert!(duty.add_repeats(-1e-3, 1.0).is_err());
    assert!(duty.add_repeats(f64::NAN, 1.0).is_err());
    assert!(duty.add_repeats(1e-3, -1.0).is_err());
    assert!(duty.add_exposure(1e-3, 0.0, 10.0).is_err());
    assert!(duty.add_exposure(1e-3, 10.0, f64::INFINITY).is_err());
    assert!(duty.life_hours(-1.0).is_err());
    assert_eq!(duty.blocks().len(), 3);
}
