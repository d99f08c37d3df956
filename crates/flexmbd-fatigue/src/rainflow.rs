//! Rainflow cycle counting, ASTM E1049-85 §5.4.4 (three-point method).
//!
//! The signal is first reduced to its turning points (peaks and valleys), then ranges are
//! extracted with the three-point rule: with X the newest range and Y the one before it,
//! Y is counted when X ≥ Y — as one cycle, or as a half cycle when Y contains the starting
//! point S (§5.4.4 step 5). What is never closed is the *residue*; [`ResiduePolicy`] says what to
//! do with it. The step-5 half cycles belong to the residue too: the residue is the whole
//! sequence of unclosed turning points, and counting each of its consecutive ranges as a half
//! cycle ([`ResiduePolicy::HalfCycles`]) gives exactly the count of §5.4.4.
//!
//! Counting is a single O(n) pass over the samples with a stack of turning points; the
//! streaming [`RainflowCounter`] and the one-shot [`count_cycles`] share it.

use crate::error::{non_negative, FatigueError};

/// A turning point: value and index of its sample in the signal.
type Point = (f64, usize);

/// A counted cycle or half cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycle {
    /// Range |σ_end − σ_start| (Pa for a stress signal).
    pub range: f64,
    /// Mean (σ_start + σ_end)/2.
    pub mean: f64,
    /// 1.0 for a closed cycle, 0.5 for a half cycle.
    pub count: f64,
    /// Index, in the signal, of the turning point where the counted range starts.
    pub start_index: usize,
    /// Index, in the signal, of the turning point where the counted range ends. Under
    /// [`ResiduePolicy::Repeat`] a cycle that wraps around the end of the history has
    /// `end_index < start_index`.
    pub end_index: usize,
}

impl Cycle {
    fn between(from: Point, to: Point, count: f64) -> Self {
        Cycle {
            range: (to.0 - from.0).abs(),
            mean: 0.5 * (from.0 + to.0),
            count,
            start_index: from.1,
            end_index: to.1,
        }
    }
}

/// What to do with the residue (the turning points left unclosed at the end of the history).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ResiduePolicy {
    /// Each range of the residue is a half cycle (ASTM E1049-85 §5.4.4 steps 5 and 6).
    #[default]
    HalfCycles,
    /// The history repeats forever: the residue is closed into a loop that starts and ends at
    /// its turning point of largest |value| (the first one if tied; ASTM E1049-85 §5.4.5), and
    /// the loop is counted in full cycles. Being a global maximum or minimum, that point closes
    /// every range. The result is the count of one repetition in the steady state: the same
    /// ranges and means, with the same total counts, as `count(y⧺y) − count(y)`. The junction
    /// of the end with the beginning is reduced, and gated, like any other reversal.
    Repeat,
    /// The residue is dropped: closed cycles only.
    Discard,
    /// Closed cycles only; the residue is handed back uncounted by
    /// [`count_cycles_with_residue`] and [`RainflowCounter::finish_with_residue`] (it is dropped
    /// by [`count_cycles`] and [`RainflowCounter::finish`]).
    Return,
}

/// Options of [`count_cycles`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RainflowOptions {
    /// Hysteresis gate in signal units (Pa): reversals smaller than this are filtered out
    /// (see [`turning_points`]); 0 turns the gate off.
    pub hysteresis: f64,
    /// Treatment of the residue.
    pub residue: ResiduePolicy,
}

/// Turning points left unclosed, in time order, as returned under [`ResiduePolicy::Return`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Residue {
    /// Values of the turning points.
    pub values: Vec<f64>,
    /// Their indices in the signal.
    pub indices: Vec<usize>,
}

/// Reversals (peaks and valleys) of a signal with plateaus collapsed, first and last samples
/// kept, and an optional hysteresis gate.
///
/// A run of equal samples is one point, located at the first sample of the run. A sample is a
/// reversal when the signal afterwards moves away from it by at least `hysteresis` (and by more
/// than zero) before going beyond it; smaller reversals are filtered out. The first sample is
/// always kept, and so is the last one unless it equals the turning point before it (the end of
/// the history is not a reversal, so the gate does not apply to it). Consecutive points always
/// alternate in direction.
///
/// Returns the values and their indices in `signal`.
///
/// # Errors
/// [`FatigueError::NonFiniteSample`] for a NaN or infinite sample,
/// [`FatigueError::SampleTooLarge`] for a sample beyond ±[`MAX_SAMPLE`],
/// [`FatigueError::InvalidParameter`] for a negative or non-finite `hysteresis`.
pub fn turning_points(signal: &[f64], hysteresis: f64) -> Result<(Vec<f64>, Vec<usize>), FatigueError> {
    let mut reversals = Reversals::new(non_negative("hysteresis", hysteresis)?);
    check_samples(signal, 0)?;
    let mut values = Vec::new();
    let mut indices = Vec::new();
    let mut keep = |(value, index): Point| {
        values.push(value);
        indices.push(index);
    };
    for (index, &x) in signal.iter().enumerate() {
        if let Some(p) = reversals.push(x, index) {
            keep(p);
        }
    }
    reversals.finish().into_iter().flatten().for_each(keep);
    Ok((values, indices))
}

/// Rainflow count of `signal` (ASTM E1049-85 §5.4.4), residue treated per `options.residue`.
///
/// Cycles come in the order they close, followed by those counted from the residue.
///
/// # Errors
/// As [`turning_points`].
pub fn count_cycles(signal: &[f64], options: &RainflowOptions) -> Result<Vec<Cycle>, FatigueError> {
    count_cycles_with_residue(signal, options).map(|(cycles, _)| cycles)
}

/// As [`count_cycles`], also returning the residue left uncounted: non-empty only under
/// [`ResiduePolicy::Return`].
///
/// # Errors
/// As [`turning_points`].
pub fn count_cycles_with_residue(
    signal: &[f64],
    options: &RainflowOptions,
) -> Result<(Vec<Cycle>, Residue), FatigueError> {
    let mut counter = RainflowCounter::new(options.hysteresis)?;
    counter.push_chunk(signal)?;
    Ok(counter.finish_with_residue(options.residue))
}

/// Streaming rainflow counter: feed the signal in chunks of any size, then `finish`.
///
/// The result, indices included, is exactly that of [`count_cycles`] on the concatenated
/// chunks. Memory is the list of counted cycles plus the residue.
#[derive(Debug, Clone)]
pub struct RainflowCounter {
    reversals: Reversals,
    stack: Vec<Point>,
    /// Position in `stack` of the starting point S of §5.4.4; points below it are residue
    /// whose ranges were half cycles by step 5.
    start: usize,
    cycles: Vec<Cycle>,
    samples: usize,
}

impl RainflowCounter {
    /// A counter with the hysteresis gate of [`turning_points`] (0 = off).
    ///
    /// # Errors
    /// [`FatigueError::InvalidParameter`] for a negative or non-finite `hysteresis`.
    pub fn new(hysteresis: f64) -> Result<Self, FatigueError> {
        Ok(RainflowCounter {
            reversals: Reversals::new(non_negative("hysteresis", hysteresis)?),
            stack: Vec::new(),
            start: 0,
            cycles: Vec::new(),
            samples: 0,
        })
    }

    /// Appends the next samples of the signal.
    ///
    /// # Errors
    /// [`FatigueError::NonFiniteSample`] or [`FatigueError::SampleTooLarge`], with the index
    /// counted over all chunks; the chunk is then rejected whole and the counter is left unchanged.
    pub fn push_chunk(&mut self, chunk: &[f64]) -> Result<(), FatigueError> {
        check_samples(chunk, self.samples)?;
        for (offset, &x) in chunk.iter().enumerate() {
            if let Some(p) = self.reversals.push(x, self.samples + offset) {
                push_turning_point(&mut self.stack, &mut self.start, p, &mut self.cycles, false);
            }
        }
        self.samples += chunk.len();
        Ok(())
    }

    /// Ends the history and returns all cycles, the residue treated per `policy`.
    pub fn finish(self, policy: ResiduePolicy) -> Vec<Cycle> {
        self.finish_with_residue(policy).0
    }

    /// As [`finish`](Self::finish), also returning the residue left uncounted: non-empty only
    /// under [`ResiduePolicy::Return`].
    pub fn finish_with_residue(mut self, policy: ResiduePolicy) -> (Vec<Cycle>, Residue) {
        for p in self.reversals.finish().into_iter().flatten() {
            push_turning_point(&mut self.stack, &mut self.start, p, &mut self.cycles, false);
        }
        let mut cycles = self.cycles;
        let mut residue = Residue::default();
        match policy {
            ResiduePolicy::HalfCycles => {
                cycles.extend(self.stack.windows(2).map(|pair| Cycle::between(pair[0], pair[1], 0.5)))
            }
            ResiduePolicy::Repeat => count_loop(&self.stack, self.reversals.gate, &mut cycles),
            ResiduePolicy::Discard => {}
            ResiduePolicy::Return => {
                residue.values = self.stack.iter().map(|p| p.0).collect();
                residue.indices = self.stack.iter().map(|p| p.1).collect();
            }
        }
        (cycles, residue)
    }
}

/// Largest magnitude of a sample, half of `f64::MAX`: the range and the sum of any two samples
/// within ±`MAX_SAMPLE` stay finite.
pub const MAX_SAMPLE: f64 = f64::MAX / 2.0;

/// `Ok` if every sample is finite and within ±[`MAX_SAMPLE`].
fn check_samples(samples: &[f64], first_index: usize) -> Result<(), FatigueError> {
    match samples.iter().position(|x| x.is_nan() || x.abs() > MAX_SAMPLE) {
        Some(i) if samples[i].is_finite() => Err(FatigueError::SampleTooLarge {
            index: first_index + i,
            value: samples[i],
        }),
        Some(i) => Err(FatigueError::NonFiniteSample {
            index: first_index + i,
            value: samples[i],
        }),
        None => Ok(()),
    }
}

/// ASTM E1049-85 §5.4.4 steps 2–5 after reading the turning point `p`.
///
/// `stack[start..]` is the working sequence beginning at S; a range containing S is left on
/// the stack as residue by moving S up (its half cycle is counted with the residue). In a
/// `repeating` loop, which starts and ends at a global extreme, every range closes a full cycle.
#[inline]
fn push_turning_point(stack: &mut Vec<Point>, start: &mut usize, p: Point, cycles: &mut Vec<Cycle>, repeating: bool) {
    stack.push(p);
    while stack.len() - *start >= 3 {
        let n = stack.len();
        let (a, b, c) = (stack[n - 3], stack[n - 2], stack[n - 1]);
        if (c.0 - b.0).abs() < (b.0 - a.0).abs() {
            break;
        }
        if n - 3 == *start && !repeating {
            *start += 1;
        } else {
            cycles.push(Cycle::between(a, b, 1.0));
            stack[n - 3] = c;
            stack.truncate(n - 2);
        }
    }
}

/// Counts the residue as a repeating history: the loop from its point of largest |value| back
/// to that point, in full cycles (ASTM E1049-85 §5.4.5).
fn count_loop(residue: &[Point], gate: f64, cycles: &mut Vec<Cycle>) {
    let mut origin = 0;
    for (i, p) in residue.iter().enumerate() {
        if p.0.abs() > residue[origin].0.abs() {
            origin = i;
        }
    }
    let Some(&closing) = residue.get(origin) else {
        return;
    };
    // The junction of the end with the beginning may not be a reversal: reduce the loop again.
    let mut reversals = Reversals::new(gate);
    let mut stack = Vec::with_capacity(residue.len() + 1);
    let mut start = 0;
    let loop_points = residue[origin..]
        .iter()
        .chain(&residue[..origin])
        .chain(std::iter::once(&closing));
    for &(x, index) in loop_points {
        if let Some(p) = reversals.push(x, index) {
            push_turning_point(&mut stack, &mut start, p, cycles, true);
        }
    }
    for p in reversals.finish().into_iter().flatten() {
        push_turning_point(&mut stack, &mut start, p, cycles, true);
    }
}

/// Direction of the signal since the last kept turning point.
#[derive(Debug, Clone, Copy)]
enum Trend {
    /// No sample yet.
    Empty,
    /// Only the first sample is kept; the signal has not yet spanned the gate.
    Undecided { first: Point, high: Point, low: Point },
    /// Rising; `peak` is the highest sample since the last kept point.
    Rising { peak: Point },
    /// Falling; `valley` is the lowest sample since the last kept point.
    Falling { valley: Point },
}

/// Online turning-point detector behind [`turning_points`].
#[derive(Debug, Clone)]
struct Reversals {
    gate: f64,
    trend: Trend,
    /// Last sample, located at the first sample of its run of equal values.
    last: Point,
}

impl Reversals {
    fn new(gate: f64) -> Self {
        Reversals {
            gate,
            trend: Trend::Empty,
            last: (0.0, 0),
        }
    }

    /// Reads sample `x` at `index`; returns the turning point it confirms, if any.
    #[inline]
    fn push(&mut self, x: f64, index: usize) -> Option<Point> {
        let p = (x, index);
        if x != self.last.0 {
            self.last = p;
        }
        match &mut self.trend {
            Trend::Empty => {
                self.last = p;
                self.trend = Trend::Undecided {
                    first: p,
                    high: p,
                    low: p,
                };
                Some(p)
            }
            Trend::Undecided { first, high, low } => {
                let (first, high_before, low_before) = (*first, *high, *low);
                if x > high_before.0 {
                    *high = p;
                    if x - low_before.0 >= self.gate {
                        self.trend = Trend::Rising { peak: p };
                        return (low_before.1 != first.1).then_some(low_before);
                    }
                } else if x < low_before.0 {
                    *low = p;
                    if high_before.0 - x >= self.gate {
                        self.trend = Trend::Falling { valley: p };
                        return (high_before.1 != first.1).then_some(high_before);
                    }
                }
                None
            }
            Trend::Rising { peak } => {
                let top = *peak;
                if x > top.0 {
                    *peak = p;
                } else if x < top.0 && top.0 - x >= self.gate {
                    self.trend = Trend::Falling { valley: p };
                    return Some(top);
                }
                None
            }
            Trend::Falling { valley } => {
                let bottom = *valley;
                if x < bottom.0 {
                    *valley = p;
                } else if x > bottom.0 && x - bottom.0 >= self.gate {
                    self.trend = Trend::Rising { peak: p };
                    return Some(bottom);
                }
                None
            }
        }
    }

    /// Turning points pending at the end of the history: the last extreme and the last sample.
    fn finish(&self) -> [Option<Point>; 2] {
        let pending = match self.trend {
            Trend::Empty => return [None, None],
            Trend::Undecided { first, .. } => return [None, self.distinct_last(first)],
            Trend::Rising { peak: p } | Trend::Falling { valley: p } => p,
        };
        [Some(pending), self.distinct_last(pending)]
    }

    fn distinct_last(&self, previous: Point) -> Option<Point> {
        (self.last.0 != previous.0).then_some(self.last)
    }
}
