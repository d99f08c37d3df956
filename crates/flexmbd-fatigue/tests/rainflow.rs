use std::collections::BTreeMap;

use flexmbd_fatigue::{
    count_cycles, count_cycles_with_residue, turning_points, Cycle, FatigueError, RainflowCounter, RainflowOptions,
    ResiduePolicy, MAX_SAMPLE,
};

const POLICIES: [ResiduePolicy; 4] = [
    ResiduePolicy::HalfCycles,
    ResiduePolicy::Repeat,
    ResiduePolicy::Discard,
    ResiduePolicy::Return,
];

/// splitmix64 (Steele, Lea & Flood 2014).
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in 0..n.
    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// Random walk with uniform steps in [−1, 1): no ties.
    fn walk(&mut self, len: usize) -> Vec<f64> {
        let mut x = 10.0 * (self.uniform() - 0.5);
        (0..len)
            .map(|_| {
                x += 2.0 * self.uniform() - 1.0;
                x
            })
            .collect()
    }

    /// Integers in −3..=3: plateaus, repeated values and tied ranges.
    fn coarse(&mut self, len: usize) -> Vec<f64> {
        (0..len).map(|_| self.below(7) as f64 - 3.0).collect()
    }

    fn signal(&mut self, max_len: usize) -> Vec<f64> {
        let len = self.below(max_len + 1);
        if self.below(2) == 0 {
            self.walk(len)
        } else {
            self.coarse(len)
        }
    }
}

fn options(residue: ResiduePolicy) -> RainflowOptions {
    RainflowOptions {
        hysteresis: 0.0,
        residue,
    }
}

fn count(signal: &[f64], residue: ResiduePolicy) -> Vec<Cycle> {
    count_cycles(signal, &options(residue)).unwrap()
}

/// Total count per (range, mean), exact keys.
fn histogram(cycles: &[Cycle]) -> BTreeMap<(u64, u64), f64> {
    let mut h = BTreeMap::new();
    for c in cycles {
        *h.entry((c.range.to_bits(), (c.mean + 0.0).to_bits())).or_insert(0.0) += c.count;
    }
    h
}

fn cycle(range: f64, mean: f64, count: f64, start_index: usize, end_index: usize) -> Cycle {
    Cycle {
        range,
        mean,
        count,
        start_index,
        end_index,
    }
}

const ASTM: [f64; 9] = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];

#[test]
fn astm_example_by_hand() {
    // ASTM E1049-85 §5.4.4 and Fig. 6, worked by hand: −1→3 closes when −4 is read; −2→1,
    // 1→−3 and −3→5 contain the starting point and are half cycles; 5→−4, −4→4 and 4→−2
    // remain.
    let cycles = count(&ASTM, ResiduePolicy::HalfCycles);
    let expected = vec![
        cycle(4.0, 1.0, 1.0, 4, 5),
        cycle(3.0, -0.5, 0.5, 0, 1),
        cycle(4.0, -1.0, 0.5, 1, 2),
        cycle(8.0, 1.0, 0.5, 2, 3),
        cycle(9.0, 0.5, 0.5, 3, 6),
        cycle(8.0, 0.0, 0.5, 6, 7),
        cycle(6.0, 1.0, 0.5, 7, 8),
    ];
    assert_eq!(cycles, expected);

    // The table of the standard: ranges 3, 4, 6, 8, 9 with counts 0.5, 1.5, 0.5, 1.0, 0.5.
    let mut by_range = BTreeMap::new();
    for c in &cycles {
        *by_range.entry(c.range as i64).or_insert(0.0) += c.count;
    }
    let table: BTreeMap<i64, f64> = [(3, 0.5), (4, 1.5), (6, 0.5), (8, 1.0), (9, 0.5)].into();
    assert_eq!(by_range, table);
}

#[test]
fn astm_example_residue_and_repeat() {
    let (closed, residue) = count_cycles_with_residue(&ASTM, &options(ResiduePolicy::Return)).unwrap();
    assert_eq!(closed, vec![cycle(4.0, 1.0, 1.0, 4, 5)]);
    assert_eq!(residue.values, vec![-2.0, 1.0, -3.0, 5.0, -4.0, 4.0, -2.0]);
    assert_eq!(residue.indices, vec![0, 1, 2, 3, 6, 7, 8]);

    // Repeating: the loop 5, −4, 4, −2, −2, 1, −3, 5 (start at |5|, the largest value)
    // closes −2→1 (3), 4→−3 (7) and 5→−4 (9), by hand.
    let repeat = count(&ASTM, ResiduePolicy::Repeat);
    assert_eq!(
        repeat,
        vec![
            cycle(4.0, 1.0, 1.0, 4, 5),
            cycle(3.0, -0.5, 1.0, 8, 1),
            cycle(7.0, 0.5, 1.0, 7, 2),
            cycle(9.0, 0.5, 1.0, 3, 6),
        ]
    );
}

#[test]
fn turning_points_collapse_plateaus_and_keep_ends() {
    let (values, indices) = turning_points(&[1.0, 1.0, 2.0, 2.0, 2.0, 1.0, 1.0], 0.0).unwrap();
    assert_eq!(values, vec![1.0, 2.0, 1.0]);
    assert_eq!(indices, vec![0, 2, 5]);

    let (values, indices) = turning_points(&[0.0, 1.0, 2.0, 3.0], 0.0).unwrap();
    assert_eq!((values, indices), (vec![0.0, 3.0], vec![0, 3]));

    let (values, indices) = turning_points(&[0.0, 2.0, 2.0], 0.0).unwrap();
    assert_eq!((values, indices), (vec![0.0, 2.0], vec![0, 1]));

    let (values, indices) = turning_points(&ASTM, 0.0).unwrap();
    assert_eq!(values, ASTM.to_vec());
    assert_eq!(indices, (0..9).collect::<Vec<_>>());

    let (values, indices) = turning_points(&[3.0, 3.0, 3.0], 0.0).unwrap();
    assert_eq!((values, indices), (vec![3.0], vec![0]));
}

#[test]
fn hysteresis_gate_filters_small_reversals() {
    let signal = [0.0, 5.0, 4.5, 5.5, 0.0];
    assert_eq!(turning_points(&signal, 0.0).unwrap().0, signal.to_vec());
    let (values, indices) = turning_points(&signal, 1.0).unwrap();
    assert_eq!((values, indices), (vec![0.0, 5.5, 0.0], vec![0, 3, 4]));

    // A reversal exactly as large as the gate is kept; a slightly larger gate removes it.
    let signal = [0.0, 2.0, 1.0, 3.0];
    assert_eq!(turning_points(&signal, 1.0).unwrap().0, signal.to_vec());
    assert_eq!(turning_points(&signal, 1.0001).unwrap().0, vec![0.0, 3.0]);

    // 0.9 is a reversal (the signal then falls 1.4 ≥ 1) although it is only 0.9 above the
    // first sample, which is always kept.
    let (values, _) = turning_points(&[0.0, 0.9, -0.5, 1.0], 1.0).unwrap();
    assert_eq!(values, vec![0.0, 0.9, -0.5, 1.0]);

    // Nothing spans the gate: only the first and last samples remain.
    let (values, indices) = turning_points(&[0.0, 0.3, -0.2, 0.1], 1.0).unwrap();
    assert_eq!((values, indices), (vec![0.0, 0.1], vec![0, 3]));

    // The last sample is not gated: the end of the history is not a reversal.
    let (values, _) = turning_points(&[0.0, 5.0, 4.5], 1.0).unwrap();
    assert_eq!(values, vec![0.0, 5.0, 4.5]);

    // Cycles of the gated signal are those of its gated turning points.
    let gated = RainflowOptions {
        hysteresis: 1.0,
        residue: ResiduePolicy::HalfCycles,
    };
    let cycles = count_cycles(&[0.0, 5.0, 4.5, 5.5, 0.0], &gated).unwrap();
    assert_eq!(cycles, vec![cycle(5.5, 2.75, 0.5, 0, 3), cycle(5.5, 2.75, 0.5, 3, 4)]);
}

#[test]
fn invalid_hysteresis_is_an_error() {
    for gate in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            turning_points(&ASTM, gate),
            Err(FatigueError::InvalidParameter { name: "hysteresis", .. })
        ));
        assert!(RainflowCounter::new(gate).is_err());
        let opts = RainflowOptions {
            hysteresis: gate,
            residue: ResiduePolicy::HalfCycles,
        };
        assert!(count_cycles(&ASTM, &opts).is_err());
    }
}

#[test]
fn load_unload_is_two_half_cycles_or_one_repeated_cycle() {
    let signal = [0.0, 1.0, 0.0];
    assert_eq!(
        count(&signal, ResiduePolicy::HalfCycles),
        vec![cycle(1.0, 0.5, 0.5, 0, 1), cycle(1.0, 0.5, 0.5, 1, 2)]
    );
    assert_eq!(count(&signal, ResiduePolicy::Repeat), vec![cycle(1.0, 0.5, 1.0, 1, 2)]);
    assert!(count(&signal, ResiduePolicy::Discard).is_empty());
}

#[test]
fn histories_with_zero_one_or_two_samples() {
    for policy in POLICIES {
        assert!(count(&[], policy).is_empty());
        assert!(count(&[2.5], policy).is_empty());
        assert!(count(&[2.5, 2.5], policy).is_empty());
    }
    assert_eq!(turning_points(&[], 0.0).unwrap(), (vec![], vec![]));
    assert_eq!(turning_points(&[2.5], 0.0).unwrap(), (vec![2.5], vec![0]));
    assert_eq!(
        count(&[1.0, 3.0], ResiduePolicy::HalfCycles),
        vec![cycle(2.0, 2.0, 0.5, 0, 1)]
    );
    assert_eq!(
        count(&[1.0, 3.0], ResiduePolicy::Repeat),
        vec![cycle(2.0, 2.0, 1.0, 1, 0)]
    );
    assert!(count(&[1.0, 3.0], ResiduePolicy::Discard).is_empty());
    let (closed, residue) = count_cycles_with_residue(&[1.0, 3.0], &options(ResiduePolicy::Return)).unwrap();
    assert!(closed.is_empty());
    assert_eq!((residue.values, residue.indices), (vec![1.0, 3.0], vec![0, 1]));
}

#[test]
fn non_finite_sample_is_an_error_with_its_index() {
    let signal = [0.0, 1.0, -1.0, f64::NAN, 2.0];
    match count_cycles(&signal, &RainflowOptions::default()) {
        Err(FatigueError::NonFiniteSample { index: 3, value }) => assert!(value.is_nan()),
        other => panic!("expected the NaN at index 3, got {other:?}"),
    }
    assert!(matches!(
        turning_points(&[0.0, f64::NEG_INFINITY], 0.0),
        Err(FatigueError::NonFiniteSample { index: 1, value }) if value == f64::NEG_INFINITY
    ));
    let message = count_cycles(&signal, &RainflowOptions::default())
        .unwrap_err()
        .to_string();
    assert!(message.contains("sample 3"), "{message}");

    // Streaming: the index counts over all chunks, and a rejected chunk changes nothing.
    let mut counter = RainflowCounter::new(0.0).unwrap();
    counter.push_chunk(&ASTM[..4]).unwrap();
    match counter.push_chunk(&[7.0, f64::INFINITY]) {
        Err(FatigueError::NonFiniteSample { index: 5, value }) => assert!(value.is_infinite()),
        other => panic!("expected the infinity at index 5, got {other:?}"),
    }
    counter.push_chunk(&ASTM[4..]).unwrap();
    assert_eq!(
        counter.finish(ResiduePolicy::HalfCycles),
        count(&ASTM, ResiduePolicy::HalfCycles)
    );
}

#[test]
fn ranges_ignore_an_added_constant_and_scale_with_a_factor() {
    let mut rng = SplitMix64(11);
    for _ in 0..200 {
        let len = rng.below(300);
        let signal = rng.walk(len);
        let base = count(&signal, ResiduePolicy::HalfCycles);
        let shift = 1e3 * (rng.uniform() - 0.5);
        let shifted: Vec<f64> = signal.iter().map(|x| x + shift).collect();
        let factor = 0.01 + 100.0 * rng.uniform();
        let scaled: Vec<f64> = signal.iter().map(|x| x * factor).collect();
        let moved = count(&shifted, ResiduePolicy::HalfCycles);
        let stretched = count(&scaled, ResiduePolicy::HalfCycles);
        assert_eq!(moved.len(), base.len());
        assert_eq!(stretched.len(), base.len());
        for ((b, m), s) in base.iter().zip(&moved).zip(&stretched) {
            assert_eq!(
                (m.start_index, m.end_index, m.count),
                (b.start_index, b.end_index, b.count)
            );
            assert_eq!(
                (s.start_index, s.end_index, s.count),
                (b.start_index, b.end_index, b.count)
            );
            assert!((m.range - b.range).abs() <= 1e-9 * (1.0 + shift.abs()));
            assert!((m.mean - (b.mean + shift)).abs() <= 1e-9 * (1.0 + shift.abs()));
            assert!((s.range - factor * b.range).abs() <= 1e-12 * factor * (1.0 + b.range));
            assert!((s.mean - factor * b.mean).abs() <= 1e-12 * factor * (1.0 + b.mean.abs()));
        }
    }
}

#[test]
fn streaming_equals_one_shot_for_any_chunking() {
    let mut rng = SplitMix64(2024);
    for _ in 0..400 {
        let signal = rng.signal(200);
        let hysteresis = if rng.below(2) == 0 { 0.0 } else { 2.0 * rng.uniform() };
        for policy in POLICIES {
            let opts = RainflowOptions {
                hysteresis,
                residue: policy,
            };
            let one_shot = count_cycles_with_residue(&signal, &opts).unwrap();
            let mut counter = RainflowCounter::new(hysteresis).unwrap();
            let mut rest = &signal[..];
            while !rest.is_empty() {
                let (chunk, tail) = rest.split_at(rng.below(rest.len().min(12) + 1));
                counter.push_chunk(chunk).unwrap();
                rest = tail;
            }
            assert_eq!(counter.finish_with_residue(policy), one_shot);
        }
    }
}

#[test]
fn residue_policies_are_consistent() {
    let mut rng = SplitMix64(7);
    for _ in 0..300 {
        let signal = rng.signal(100);
        let (closed, residue) = count_cycles_with_residue(&signal, &options(ResiduePolicy::Return)).unwrap();
        assert!(closed.iter().all(|c| c.count == 1.0));
        assert_eq!(count(&signal, ResiduePolicy::Discard), closed);
        assert_eq!(count(&signal, ResiduePolicy::Return), closed);
        let mut halves = closed.clone();
        for k in 1..residue.values.len() {
            let (a, b) = (residue.values[k - 1], residue.values[k]);
            halves.push(cycle(
                (b - a).abs(),
                0.5 * (a + b),
                0.5,
                residue.indices[k - 1],
                residue.indices[k],
            ));
        }
        assert_eq!(count(&signal, ResiduePolicy::HalfCycles), halves);
        for policy in [ResiduePolicy::HalfCycles, ResiduePolicy::Repeat] {
            let (_, residue) = count_cycles_with_residue(&signal, &options(policy)).unwrap();
            assert!(residue.values.is_empty() && residue.indices.is_empty());
        }
    }
}

#[test]
fn repeat_equals_twice_the_history_minus_once() {
    let mut rng = SplitMix64(99);
    for _ in 0..2000 {
        let y = rng.signal(40);
        let twice: Vec<f64> = y.iter().chain(&y).copied().collect();
        let mut expected = histogram(&count(&twice, ResiduePolicy::HalfCycles));
        for (key, n) in histogram(&count(&y, ResiduePolicy::HalfCycles)) {
            let left = expected.get_mut(&key).expect("count(y) within count(y y)");
            *left -= n;
            if *left == 0.0 {
                expected.remove(&key);
            }
        }
        let repeat = count(&y, ResiduePolicy::Repeat);
        assert!(repeat.iter().all(|c| c.count == 1.0));
        assert_eq!(histogram(&repeat), expected, "y = {y:?}");
    }
}

#[test]
fn repeat_equals_the_rotated_closed_history() {
    // ASTM E1049-85 §5.4.5 applied to the whole history: start at the largest |value|, close
    // the loop, count full cycles.
    let mut rng = SplitMix64(5);
    for _ in 0..1000 {
        let y = rng.signal(60);
        let (points, _) = turning_points(&y, 0.0).unwrap();
        let mut expected = Vec::new();
        if let Some(origin) =
            (0..points.len()).reduce(|best, i| if points[i].abs() > points[best].abs() { i } else { best })
        {
            let mut closed: Vec<f64> = points[origin..].to_vec();
            closed.extend_from_slice(&points[..origin]);
            closed.push(points[origin]);
            let (closed, _) = turning_points(&closed, 0.0).unwrap();
            let mut stack: Vec<f64> = Vec::new();
            for x in closed {
                stack.push(x);
                while stack.len() >= 3 {
                    let n = stack.len();
                    let (a, b, c) = (stack[n - 3], stack[n - 2], stack[n - 1]);
                    if (c - b).abs() < (b - a).abs() {
                        break;
                    }
                    expected.push(cycle((b - a).abs(), 0.5 * (a + b), 1.0, 0, 0));
                    stack.drain(n - 3..n - 1);
                }
            }
            assert_eq!(stack.len(), 1);
        }
        assert_eq!(
            histogram(&count(&y, ResiduePolicy::Repeat)),
            histogram(&expected),
            "y = {y:?}"
        );
    }
}

#[test]
fn cycle_indices_point_at_the_turning_points() {
    let mut rng = SplitMix64(3);
    for _ in 0..200 {
        let signal = rng.signal(150);
        for policy in POLICIES {
            for c in count(&signal, policy) {
                let (a, b) = (signal[c.start_index], signal[c.end_index]);
                assert_eq!(c.range, (b - a).abs());
                assert_eq!(c.mean, 0.5 * (a + b));
            }
        }
    }
}

#[test]
fn samples_whose_range_overflows_are_an_error_not_an_infinite_range() {
    // 1e308 − (−1e308) is beyond f64: refused, naming the sample.
    let signal = [0.0, 1e308, -1e308, 0.0];
    match count_cycles(&signal, &RainflowOptions::default()) {
        Err(FatigueError::SampleTooLarge { index: 1, value }) => assert_eq!(value, 1e308),
        other => panic!("expected the sample at index 1 to be refused, got {other:?}"),
    }
    let message = count_cycles(&signal, &RainflowOptions::default())
        .unwrap_err()
        .to_string();
    assert!(message.contains("sample 1") && message.contains("1e308"), "{message}");
    // The largest allowed samples give finite ranges and means under every policy.
    for policy in POLICIES {
        let cycles = count(&[0.0, MAX_SAMPLE, -MAX_SAMPLE, MAX_SAMPLE, 0.0], policy);
        assert!(
            cycles.iter().all(|c| c.range.is_finite() && c.mean.is_finite()),
            "{cycles:?}"
        );
    }
    let mut counter = RainflowCounter::new(0.0).unwrap();
    assert!(matches!(
        counter.push_chunk(&[1.0, -f64::MAX]),
        Err(FatigueError::SampleTooLarge { index: 1, .. })
    ));
}
