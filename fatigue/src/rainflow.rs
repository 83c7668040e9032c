//! Rainflow cycle counting per ASTM E1049-85 (reapproved 2017), §5.4.4: the three-point
//! method with the residue counted as half cycles.
//!
//! The history is first reduced to its turning points (peaks and valleys, [`TurningPoints`]);
//! plateaus count once and the first and last samples are turning points. The counter
//! ([`Rainflow`]) keeps a stack of turning points and, after each new one, with X the range of
//! the last two points and Y the range of the two before them:
//! - X < Y: read the next turning point;
//! - X ≥ Y and Y contains the starting point S (the first point of the stack): count Y as a
//!   half cycle and discard its first point (S moves to the second);
//! - X ≥ Y otherwise: count Y as one cycle and discard both of its points.
//!
//! When the history ends every range left on the stack counts as a half cycle. Both stages
//! are streaming: samples go in one at a time, cycles come out through a callback, so a long
//! history never needs to be stored.

/// One counted cycle (or half cycle) of a history.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycle {
    /// Range (peak − valley), in the history's unit (≥ 0).
    pub range: f64,
    /// Mean (peak + valley)/2.
    pub mean: f64,
    /// 1.0 for a full cycle, 0.5 for a half cycle.
    pub count: f64,
}

/// Streaming reduction of a sampled history to its turning points.
#[derive(Debug, Clone, Default)]
pub struct TurningPoints {
    /// Extreme of the excursion under way (the candidate turning point).
    candidate: f64,
    /// +1 rising, −1 falling, 0 before the first change (or no sample yet).
    direction: f64,
    started: bool,
}

impl TurningPoints {
    pub fn new() -> Self {
        Self::default()
    }

    /// Feed one sample; `emit` receives each turning point as soon as it is known.
    #[inline(always)]
    pub fn push(&mut self, x: f64, mut emit: impl FnMut(f64)) {
        let d = x - self.candidate;
        // The common case first: the excursion continues (or a plateau).
        if d * self.direction >= 0.0 && self.direction != 0.0 {
            self.candidate = x;
            return;
        }
        if !self.started {
            self.started = true;
            self.candidate = x;
            emit(x);
            return;
        }
        if self.direction == 0.0 {
            if d != 0.0 {
                self.direction = d.signum();
            }
        } else {
            emit(self.candidate);
            self.direction = -self.direction;
        }
        self.candidate = x;
    }

    /// Feed the samples `xs` in order: the same turning points as [`Self::push`] one by
    /// one, with the excursion's state kept in registers over the slice.
    ///
    /// Once the direction is known the candidate is always the previous sample, so sample
    /// i continues the excursion exactly when (x_i − x_{i−1})·direction ≥ 0 (a plateau
    /// continues, a NaN never does), i.e. when x_i − x_{i−1} ≥ 0 rising and
    /// x_{i−1} − x_i ≥ 0 falling: the slice read at two offsets that the direction
    /// chooses. That test runs on 8 samples at once, without a branch ([`all_ahead`]: two
    /// 4-lane vector subtractions and compares); a chunk where every sample continues is
    /// one excursion. The others go by halves of 4 samples ([`turning_points_of_window`]):
    /// a half that continues is passed over after one more vector test, a half that holds
    /// a turning point is walked sample by sample.
    /// (Lane masks of the turning points, read off vector compares, were tried: the
    /// compiler builds them from scalar compares, which made it slower than this.)
    #[inline(always)]
    pub fn push_slice(&mut self, xs: &[f64], mut emit: impl FnMut(f64)) {
        let mut rest = xs;
        // Until the first change of direction, the general rule.
        while self.direction == 0.0 {
            let Some((&x, tail)) = rest.split_first() else {
                return;
            };
            self.push(x, &mut emit);
            rest = tail;
        }
        if self.direction.is_nan() {
            // A history that starts with a NaN has no direction: every sample is a turning
            // point (the general rule, which the offsets below cannot express).
            for &x in rest {
                self.push(x, &mut emit);
            }
            return;
        }
        let Some(&last) = rest.last() else {
            return;
        };
        // The direction (±1 from here on) as `falling` (0 rising, 1 falling), an offset:
        // sample k + 1 of a window w continues when w[k + 1 − falling] − w[k + falling] ≥ 0,
        // which is (w[k+1] − w[k])·direction ≥ 0 (x − y = −(y − x) exactly; a zero's sign
        // does not change the test). Held in an integer register, it survives the calls of
        // `emit`.
        let mut falling = usize::from(self.direction < 0.0);
        // The first sample against the candidate (the last sample of the previous slice),
        // then each sample against the one before it, a chunk at a time: the window of
        // CHUNK + 1 samples at the head of `tail` (its first is the sample before the chunk),
        // `tail` moving on by CHUNK.
        turning_points_of_window::<1>(&[self.candidate, rest[0]], &mut falling, &mut emit);
        let mut tail = rest;
        while let Some((window, _)) = tail.split_first_chunk::<{ CHUNK + 1 }>() {
            if !all_ahead::<CHUNK>(window, falling) {
                turning_points_of_window::<LANES>(&window[..=LANES], &mut falling, &mut emit);
                turning_points_of_window::<LANES>(&window[LANES..], &mut falling, &mut emit);
            }
            tail = &tail[CHUNK..];
        }
        for w in tail.windows(2) {
            turning_points_of_window::<1>(w, &mut falling, &mut emit);
        }
        self.candidate = last;
        self.direction = if falling == 1 { -1.0 } else { 1.0 };
    }

    /// End of the history: the last excursion's extreme is a turning point.
    pub fn finish(&mut self, mut emit: impl FnMut(f64)) {
        if self.started && self.direction != 0.0 {
            emit(self.candidate);
        }
        *self = Self::default();
    }
}

/// Samples whose continuation test [`TurningPoints::push_slice`] makes at once.
const CHUNK: usize = 8;

/// Lanes of a vector of doubles (AVX2): the unit in which a chunk's turning points are found.
const LANES: usize = 4;
const _: () = assert!(CHUNK == 2 * LANES);

/// Whether a sample continues the excursion: with (a, b) its pair (later, earlier) rising
/// and (earlier, later) falling, a − b ≥ 0.
#[inline(always)]
fn ahead(a: f64, b: f64) -> bool {
    a - b >= 0.0
}

/// Whether each of the `N` samples `w[1..=N]` continues the excursion (`falling` as in
/// [`TurningPoints::push_slice`]), against the sample before it: [`ahead`] of the window
/// read at the two offsets that `falling` chooses, combined without a branch (vector
/// subtractions and compares).
#[inline(always)]
fn all_ahead<const N: usize>(w: &[f64], falling: usize) -> bool {
    let a: &[f64; N] = w[1 - falling..][..N].try_into().expect("N samples");
    let b: &[f64; N] = w[falling..][..N].try_into().expect("N samples");
    let mut all = true;
    for k in 0..N {
        all &= ahead(a[k], b[k]);
    }
    all
}

/// The turning points among the `N` samples `w[1..=N]`, each tested against the sample
/// before it, under the excursion's direction `falling` (flipped at each one); `emit` gets
/// each in order. The samples are first tested together ([`all_ahead`]); only when one of
/// them fails are they walked one by one.
#[inline(always)]
fn turning_points_of_window<const N: usize>(
    w: &[f64],
    falling: &mut usize,
    emit: &mut impl FnMut(f64),
) {
    let w: &[f64] = &w[..=N];
    if all_ahead::<N>(w, *falling) {
        return;
    }
    for k in 0..N {
        if !ahead(w[k + 1 - *falling], w[k + *falling]) {
            emit(w[k]);
            *falling ^= 1;
        }
    }
}

/// Streaming ASTM E1049-85 §5.4.4 rainflow counter over a sampled history.
#[derive(Debug, Clone, Default)]
pub struct Rainflow {
    turning: TurningPoints,
    stack: Vec<f64>,
}

impl Rainflow {
    pub fn new() -> Self {
        Self::default()
    }

    /// A counter whose stack has room for `turning_points` before it grows (a stack seldom
    /// holds more than a few dozen).
    pub fn with_capacity(turning_points: usize) -> Self {
        Rainflow {
            turning: TurningPoints::new(),
            stack: Vec::with_capacity(turning_points),
        }
    }

    /// Feed one sample; closed cycles (and the half cycles of step 5) go to `sink`.
    #[inline(always)]
    pub fn push(&mut self, x: f64, mut sink: impl FnMut(Cycle)) {
        let stack = &mut self.stack;
        self.turning
            .push(x, |tp| push_turning_point(stack, tp, &mut sink));
    }

    /// Feed the samples `xs` in order (the same cycles as [`Self::push`] one by one).
    #[inline(always)]
    pub fn push_slice(&mut self, xs: &[f64], mut sink: impl FnMut(Cycle)) {
        let stack = &mut self.stack;
        self.turning
            .push_slice(xs, |tp| push_turning_point(stack, tp, &mut sink));
    }

    /// End of the history: the last turning point, then the residue as half cycles
    /// (ASTM E1049-85 §5.4.4 step 6). The counter is reset for a new history.
    pub fn finish(&mut self, mut sink: impl FnMut(Cycle)) {
        let stack = &mut self.stack;
        self.turning
            .finish(|tp| push_turning_point(stack, tp, &mut sink));
        for w in self.stack.windows(2) {
            sink(half(w[0], w[1]));
        }
        self.stack.clear();
    }
}

fn half(a: f64, b: f64) -> Cycle {
    Cycle {
        range: (b - a).abs(),
        mean: 0.5 * (a + b),
        count: 0.5,
    }
}

/// Steps 1–5 of ASTM E1049-85 §5.4.4 for one new turning point.
///
/// The common case, X < Y at once (no cycle closes: the point is pushed), is tested here,
/// with the same X and Y as the first pass of [`reduce_with`]; that one, out of line, does
/// the rest.
#[inline(always)]
fn push_turning_point(stack: &mut Vec<f64>, tp: f64, sink: &mut impl FnMut(Cycle)) {
    if let [.., below, top] = stack[..] {
        if (tp - top).abs() < (top - below).abs() {
            stack.push(tp);
            return;
        }
    }
    reduce_with(stack, tp, sink);
}

/// [`push_turning_point`] in full: push, then count while X ≥ Y.
#[inline(never)]
fn reduce_with(stack: &mut Vec<f64>, tp: f64, sink: &mut impl FnMut(Cycle)) {
    stack.push(tp);
    while stack.len() >= 3 {
        let n = stack.len();
        let x = (stack[n - 1] - stack[n - 2]).abs();
        let y = (stack[n - 2] - stack[n - 3]).abs();
        if x < y {
            break;
        }
        if n == 3 {
            // Y contains the starting point: half a cycle, S moves on.
            sink(half(stack[0], stack[1]));
            stack.remove(0);
        } else {
            sink(Cycle {
                range: y,
                mean: 0.5 * (stack[n - 2] + stack[n - 3]),
                count: 1.0,
            });
            let last = stack[n - 1];
            stack.truncate(n - 3);
            stack.push(last);
        }
    }
}

/// All cycles of a whole history (convenience over [`Rainflow`]).
pub fn count_cycles(history: &[f64]) -> Vec<Cycle> {
    let mut rf = Rainflow::new();
    let mut out = Vec::new();
    for &x in history {
        rf.push(x, |c| out.push(c));
    }
    rf.finish(|c| out.push(c));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Total count per range, sorted by range.
    fn by_range(cycles: &[Cycle]) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = Vec::new();
        let mut c: Vec<Cycle> = cycles.to_vec();
        c.sort_by(|a, b| a.range.total_cmp(&b.range));
        for cy in c {
            match out.last_mut() {
                Some((r, n)) if *r == cy.range => *n += cy.count,
                _ => out.push((cy.range, cy.count)),
            }
        }
        out
    }

    #[test]
    fn astm_e1049_worked_example_exactly() {
        // ASTM E1049-85 §5.4.4, Fig. 6 (history) and Table 4 (cycle counts): the load history
        // −2, 1, −3, 5, −1, 3, −4, 4, −2 counts to ranges 3 (0.5), 4 (1.5), 6 (0.5), 8 (1.0),
        // 9 (0.5). Exact: small integers, no round-off.
        let c = count_cycles(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
        assert_eq!(
            by_range(&c),
            vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
        );
        // The one full cycle is −1 → 3 (mean 1); the half cycles by hand (Fig. 6 steps):
        // −2/1, 1/−3, −3/5, 5/−4, −4/4, 4/−2.
        let full: Vec<_> = c.iter().filter(|c| c.count == 1.0).collect();
        assert_eq!(full.len(), 1);
        assert_eq!((full[0].range, full[0].mean), (4.0, 1.0));
        let mut halves: Vec<(f64, f64)> = c
            .iter()
            .filter(|c| c.count == 0.5)
            .map(|c| (c.range, c.mean))
            .collect();
        halves.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        assert_eq!(
            halves,
            vec![
                (3.0, -0.5),
                (4.0, -1.0),
                (6.0, 1.0),
                (8.0, 0.0),
                (8.0, 1.0),
                (9.0, 0.5)
            ]
        );
    }

    #[test]
    fn intermediate_samples_and_plateaus_do_not_change_the_count() {
        // The same history sampled densely (linear ramps between turning points, repeated
        // values on the peaks) must give the same cycles: turning-point reduction.
        let tp = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let mut dense = Vec::new();
        for w in tp.windows(2) {
            for i in 0..8 {
                dense.push(w[0] + (w[1] - w[0]) * i as f64 / 8.0);
            }
            dense.push(w[1]);
        }
        dense.push(-2.0);
        assert_eq!(
            by_range(&count_cycles(&dense)),
            by_range(&count_cycles(&tp))
        );
    }

    #[test]
    fn constant_amplitude_series() {
        // 100 periods of a sine of amplitude 3 about mean 10, 40 samples per period, starting
        // and ending at the mean. Turning points: 10, then 200 alternating 13/7, then 10; the
        // ranges between them are 3, 199 × 6, 3. Every range counts once in total (a full
        // cycle takes two ranges, a half cycle one): range 6 → 99.5 cycles, range 3 → two
        // halves (means 11.5 and 8.5). Tolerance 1e-9 on ranges (round-off of sin).
        let n = 100 * 40;
        let h: Vec<f64> = (0..=n)
            .map(|i| 10.0 + 3.0 * (2.0 * std::f64::consts::PI * i as f64 / 40.0).sin())
            .collect();
        let c = count_cycles(&h);
        let total_6: f64 = c
            .iter()
            .filter(|c| (c.range - 6.0).abs() < 1e-9)
            .map(|c| c.count)
            .sum();
        assert_eq!(total_6, 99.5);
        for cy in c.iter().filter(|c| (c.range - 6.0).abs() < 1e-9) {
            assert!((cy.mean - 10.0).abs() < 1e-9);
        }
        let mut other: Vec<_> = c.iter().filter(|c| (c.range - 6.0).abs() >= 1e-9).collect();
        other.sort_by(|a, b| a.mean.total_cmp(&b.mean));
        assert_eq!(other.len(), 2);
        for (cy, mean) in other.iter().zip([8.5, 11.5]) {
            assert!((cy.range - 3.0).abs() < 1e-9 && cy.count == 0.5);
            assert!((cy.mean - mean).abs() < 1e-9);
        }
    }

    #[test]
    fn time_reversal_gives_the_same_cycles() {
        // A pseudo-random history (fixed LCG) and its time reversal: rainflow counting is
        // invariant under reversal (the closed loops are the same hysteresis loops).
        let mut lcg = crate::synthetic::Lcg(12345);
        let h: Vec<f64> = (0..2000).map(|_| (lcg.uniform() - 0.5) * 100.0).collect();
        let rev: Vec<f64> = h.iter().rev().copied().collect();
        let a = by_range(&count_cycles(&h));
        let b = by_range(&count_cycles(&rev));
        assert_eq!(a.len(), b.len());
        for ((ra, na), (rb, nb)) in a.iter().zip(&b) {
            assert_eq!(ra, rb);
            assert_eq!(na, nb);
        }
    }

    /// `push_slice` (with its chunked test of whole excursions) gives the cycles of `push`
    /// sample by sample, in the same order and bit for bit, on a history of long smooth
    /// excursions (chunks that pass), short wiggles, plateaus (values rounded to a coarse
    /// grid) and one NaN, fed in slices of uneven lengths.
    #[test]
    fn push_slice_counts_the_cycles_of_push_one_by_one() {
        let mut lcg = crate::synthetic::Lcg(3);
        let mut rnd = || lcg.uniform();
        let mut history: Vec<f64> = (0..20_000)
            .map(|i| {
                let t = i as f64 * 0.05;
                let x = t.sin() + 0.3 * (3.1 * t).sin() + 0.05 * rnd();
                if i % 7 == 0 {
                    (x * 8.0).round() / 8.0
                } else {
                    x
                }
            })
            .collect();
        history[12_345] = f64::NAN;
        let mut want = Vec::new();
        let mut one = Rainflow::new();
        for &x in &history {
            one.push(x, |c| want.push(c));
        }
        one.finish(|c| want.push(c));
        let mut got = Vec::new();
        let mut sliced = Rainflow::new();
        let mut rest = &history[..];
        let mut len = 1;
        while !rest.is_empty() {
            let (head, tail) = rest.split_at(len.min(rest.len()));
            sliced.push_slice(head, |c| got.push(c));
            rest = tail;
            len = len % 97 + 13;
        }
        sliced.finish(|c| got.push(c));
        assert!(want.len() > 1000, "{} cycles", want.len());
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert_eq!(
                (g.range.to_bits(), g.mean.to_bits(), g.count),
                (w.range.to_bits(), w.mean.to_bits(), w.count)
            );
        }
    }

    /// Cycles of `history` by `push` one by one and by `push_slice` in uneven slices.
    fn pushed_and_sliced(history: &[f64]) -> (Vec<Cycle>, Vec<Cycle>) {
        let mut want = Vec::new();
        let mut one = Rainflow::new();
        for &x in history {
            one.push(x, |c| want.push(c));
        }
        one.finish(|c| want.push(c));
        let mut got = Vec::new();
        let mut sliced = Rainflow::new();
        let mut rest = history;
        let mut len = 3;
        while !rest.is_empty() {
            let (head, tail) = rest.split_at(len.min(rest.len()));
            sliced.push_slice(head, |c| got.push(c));
            rest = tail;
            len = len % 61 + 5;
        }
        sliced.finish(|c| got.push(c));
        (got, want)
    }

    /// `push_slice` (turning points read off the chunk masks) is `push` bit for bit on
    /// histories full of plateaus (a slow signal rounded to a coarse grid: long runs of equal
    /// samples, on the peaks and inside excursions, across chunk boundaries, where the
    /// product difference × direction is +0 or −0), on one whose turning points come every
    /// sample (several per chunk), and on histories that start with a plateau or a NaN.
    #[test]
    fn push_slice_is_push_on_plateaus_zigzags_and_a_leading_nan() {
        let plateaus: Vec<f64> = (0..5_000)
            .map(|i| {
                let t = i as f64 * 0.02;
                ((t.sin() + 0.4 * (2.7 * t).sin() + 0.2 * (7.3 * t).sin()) * 6.0).round() / 4.0
            })
            .collect();
        let zigzag: Vec<f64> = (0..2_000)
            .map(|i| {
                if i % 2 == 0 {
                    i as f64 * 0.01
                } else {
                    -(i as f64) * 0.02
                }
            })
            .collect();
        let mut leading_plateau = vec![1.5; 13];
        leading_plateau.extend(&plateaus[..900]);
        let mut leading_nan = vec![f64::NAN, 2.0];
        leading_nan.extend(&zigzag[..300]);
        for history in [plateaus, zigzag, leading_plateau, leading_nan] {
            let (got, want) = pushed_and_sliced(&history);
            assert!(want.len() > 10, "{} cycles", want.len());
            assert_eq!(got.len(), want.len());
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(
                    (g.range.to_bits(), g.mean.to_bits(), g.count),
                    (w.range.to_bits(), w.mean.to_bits(), w.count)
                );
            }
        }
    }

    /// The walk of a chunk that holds turning points ([`turning_points_of_window`]): every
    /// one of the 2⁸ patterns of direction changes inside a chunk of 8 samples (so turning
    /// points in every lane of both 4-lane halves, at a half's first lane, whose turning
    /// point is the sample before the half, and several in one half), each with
    /// plateaus (zero steps) and, in one variant, a NaN, fed in slices of every length 1–19
    /// (every alignment of chunks to the history): the cycles of `push` one by one, bit for
    /// bit. A wrong lane, offset or direction in the walk makes a pattern fail.
    #[test]
    fn push_slice_is_push_for_every_turning_point_pattern_in_a_chunk() {
        for pattern in 0u32..256 {
            for variant in 0..3 {
                // A rising start, then three chunks whose steps flip sign where the
                // pattern's bits are set (steps of uneven size, some of them zero).
                let mut history = vec![0.0, 1.0];
                let mut step = 1.0;
                for i in 0..24 {
                    if pattern >> (i % 8) & 1 == 1 {
                        step = -step;
                    }
                    let size = match (variant, i % 5) {
                        (1, 2) => 0.0,
                        _ => 1.0 + (i % 3) as f64 * 0.25,
                    };
                    history.push(history[history.len() - 1] + step * size);
                }
                if variant == 2 {
                    history[2 + (pattern as usize % 24)] = f64::NAN;
                }
                let mut want = Vec::new();
                let mut one = Rainflow::new();
                for &x in &history {
                    one.push(x, |c| want.push(c));
                }
                one.finish(|c| want.push(c));
                for len in 1..20 {
                    let mut got = Vec::new();
                    let mut sliced = Rainflow::new();
                    for slice in history.chunks(len) {
                        sliced.push_slice(slice, |c| got.push(c));
                    }
                    sliced.finish(|c| got.push(c));
                    let bits = |v: &[Cycle]| -> Vec<(u64, u64, f64)> {
                        v.iter()
                            .map(|c| (c.range.to_bits(), c.mean.to_bits(), c.count))
                            .collect()
                    };
                    assert_eq!(
                        bits(&got),
                        bits(&want),
                        "pattern {pattern:08b}, variant {variant}, slices of {len}"
                    );
                }
            }
        }
    }

    #[test]
    fn empty_and_single_sample_histories_have_no_cycles() {
        assert!(count_cycles(&[]).is_empty());
        assert!(count_cycles(&[3.0]).is_empty());
        assert!(count_cycles(&[3.0, 3.0, 3.0]).is_empty());
        assert_eq!(count_cycles(&[0.0, 2.0]), vec![half(0.0, 2.0)]);
    }
}
