//! The Masing path of one wire point: its friction (bending-induced axial) stress as a
//! function of the history of its driving curvature x, with turning-point memory.
//!
//! Masing's rules (Masing 1926; the same as the pipe's bending law, `riser_shared::hysteresis`):
//! on the virgin curve σ = g(x); after a reversal at (x_r, σ_r) the path follows
//! σ = σ_r + 2·g((x − x_r)/2); when a branch reaches the reversal point that started the
//! previous branch, the loop closes and the path continues on the branch it had left
//! (memory rule); a branch from the first reversal x₁ rejoins the virgin curve at −x₁.
//! g is odd (the backbone of the table extended as odd, its last slope continuing).
//!
//! The state is kinematic: the reversal curvatures (plus, per tabulated tension, the stress
//! there). For a tension family the stress is that of the same path on each tabulated
//! backbone, mixed linearly in the current tension: σ = (1 − w)·σ_lo + w·σ_hi. Because
//! Masing's sum is linear in g this is exactly the path on the mixed backbone
//! (1 − w)·g_lo + w·g_hi, and it is the scheme of `riser_shared::hysteresis::tension_family`
//! (stiffnesses interpolated in tension over a tension-independent kinematic state), so a
//! tension change alone never makes a point slip.

use riser_shared::hysteresis::TensionBracket;

mod lanes;
pub(crate) use lanes::{advance_lanes, Lane, LANES};

/// A piecewise-linear backbone g(u), u ≥ 0, through (0, 0); the last slope continues.
#[derive(Debug, Clone, PartialEq)]
pub struct PointBackbone {
    /// One entry per segment: [from, to, intercept, slope], g(u) = intercept + slope·u on
    /// from ≤ u < to. The first segment starts at −∞
    /// and the last ends at +∞ (its slope continues), so a search never leaves the table.
    /// Consecutive segments of the table on one line, the same intercept and slope bit for
    /// bit (a flat slipping stretch: slope 0, the same stress at every knot), are one
    /// segment here: every value is the same, and a history crosses fewer knots.
    segments: Vec<[f64; 4]>,
    /// The segments between every two samples (unmerged), for [`Self::approx_eq`].
    samples: Vec<[f64; 4]>,
}

impl PointBackbone {
    /// From samples (x₀ = 0 < x₁ < …, at least two). Samples closer than 1e-15 of the last
    /// abscissa are merged (the first kept).
    pub fn new(x: &[f64], g: &[f64]) -> Self {
        Self::from_samples(x.last().copied(), x.iter().copied().zip(g.iter().copied()))
    }

    /// [`Self::new`] from the samples (x, g) in order, `last_x` the last abscissa of the
    /// table (None: an empty table).
    pub(crate) fn from_samples(
        last_x: Option<f64>,
        samples_xg: impl ExactSizeIterator<Item = (f64, f64)>,
    ) -> Self {
        let scale = last_x.unwrap_or(1.0).abs().max(f64::MIN_POSITIVE);
        // The segment between each two kept samples (a sample is kept when it lies more
        // than 1e-15·scale past the last kept one); the first starts at −∞, the last ends
        // at +∞.
        let mut samples: Vec<[f64; 4]> = Vec::with_capacity(samples_xg.len());
        let mut kept: Option<(f64, f64)> = None;
        for (xi, gi) in samples_xg {
            match kept {
                Some((xl, gl)) => {
                    if xi - xl > 1e-15 * scale {
                        let slope = (gi - gl) / (xi - xl);
                        samples.push([xl, xi, gl - slope * xl, slope]);
                        kept = Some((xi, gi));
                    }
                }
                None => kept = Some((xi, gi)),
            }
        }
        if samples.is_empty() {
            // A degenerate (single-point) table: a flat zero backbone (the samples (0, 0)
            // and (1, 0)).
            samples.push([0.0, 1.0, 0.0, 0.0]);
        }
        let n = samples.len();
        samples[0][0] = f64::NEG_INFINITY;
        samples[n - 1][1] = f64::INFINITY;
        let mut segments: Vec<[f64; 4]> = Vec::with_capacity(n);
        for &s in &samples {
            match segments.last_mut() {
                Some(last) if same_line(last, &s) => last[1] = s[1],
                _ => segments.push(s),
            }
        }
        PointBackbone { segments, samples }
    }

    /// g(u) for u ≥ 0, starting the segment search at `*seg` (updated): O(1) when the argument
    /// moves little between calls, as along a time history. An infinite u is on the last
    /// segment (whose end, +∞, it reaches).
    #[inline(always)]
    fn eval_from(&self, u: f64, seg: &mut usize) -> f64 {
        let mut i = *seg;
        let s = loop {
            let s = &self.segments[i];
            if u < s[0] {
                i -= 1;
            } else if u >= s[1] && i + 1 < self.segments.len() {
                i += 1;
            } else {
                break s;
            }
        };
        *seg = i;
        // Intercept form g = c + slope·u (c = g_i − slope·x_i).
        s[2] + s[3] * u
    }

    /// Segment `index` held by value.
    #[inline(always)]
    fn held(&self, index: usize) -> HeldSegment {
        let [from, to, intercept, slope] = self.segments[index];
        HeldSegment {
            index,
            from,
            to,
            intercept,
            slope,
        }
    }

    /// The odd extension g(x) = sign(x)·g(|x|).
    #[inline(always)]
    fn odd(&self, x: f64, seg: &mut usize) -> f64 {
        let v = self.eval_from(x.abs(), seg);
        if x < 0.0 {
            -v
        } else {
            v
        }
    }

    /// The same curve to `rel` relative (of the largest |value| and abscissa at the knots).
    pub fn approx_eq(&self, other: &PointBackbone, rel: f64) -> bool {
        if self.samples.len() != other.samples.len() {
            return false;
        }
        let knot = |s: &[f64; 4]| (s[0].max(0.0), s[2] + s[3] * s[0].max(0.0));
        let (mut xs, mut gs, mut ss) = (0.0f64, 0.0f64, 0.0f64);
        for s in &self.samples {
            let (x, g) = knot(s);
            xs = xs.max(x.abs());
            gs = gs.max(g.abs());
            ss = ss.max(s[3].abs());
        }
        self.samples.iter().zip(&other.samples).all(|(a, b)| {
            let ((xa, ga), (xb, gb)) = (knot(a), knot(b));
            (xa - xb).abs() <= rel * xs
                && (ga - gb).abs() <= rel * gs
                && (a[3] - b[3]).abs() <= rel * ss
        })
    }

    /// g(x), odd extension (for tests and reports).
    pub fn value(&self, x: f64) -> f64 {
        let mut s = 0;
        self.odd(x, &mut s)
    }
}

/// Whether two segments [from, to, intercept, slope] lie on one line, bit for bit.
fn same_line(a: &[f64; 4], b: &[f64; 4]) -> bool {
    a[2].to_bits() == b[2].to_bits() && a[3].to_bits() == b[3].to_bits()
}

/// Consecutive steps `start..end` of a history whose tension lies in the same bracket
/// (`lo`, `hi`: the cases of [`TensionBracket`], its weight varying from step to step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BracketRun {
    pub start: usize,
    pub end: usize,
    pub lo: usize,
    pub hi: usize,
}

/// The runs of one bracket of the steps `ts`, in order, into `runs` (cleared first).
pub(crate) fn bracket_runs(ts: &[TensionBracket], runs: &mut Vec<BracketRun>) {
    runs.clear();
    let mut start = 0;
    while let Some(first) = ts.get(start) {
        let (lo, hi) = (first.lo, first.hi);
        let len = ts[start..]
            .iter()
            .position(|b| (b.lo, b.hi) != (lo, hi))
            .unwrap_or(ts.len() - start);
        let end = start + len;
        runs.push(BracketRun { start, end, lo, hi });
        start = end;
    }
}

/// One segment of a [`PointBackbone`] held by value while a history stays in it:
/// g(u) = intercept + slope·u on from ≤ u < to.
#[derive(Debug, Clone, Copy)]
struct HeldSegment {
    index: usize,
    from: f64,
    to: f64,
    intercept: f64,
    slope: f64,
}

impl HeldSegment {
    /// g(u) of `backbone` (whose segment `self.index` this is): exactly
    /// [`PointBackbone::eval_from`] started at `self.index` (the same line on the same
    /// segment), moving to the segment found when u has left this one (a NaN u takes that
    /// path too, where `eval_from` keeps the segment and gives NaN).
    #[inline(always)]
    fn value(&mut self, backbone: &PointBackbone, u: f64) -> f64 {
        if u >= self.from && u < self.to {
            return self.intercept + self.slope * u;
        }
        let (moved, v) = self.moved(backbone, u);
        *self = moved;
        v
    }

    /// The segment holding `u` (searched from this one) and g(u) on it.
    #[cold]
    #[inline(never)]
    fn moved(self, backbone: &PointBackbone, u: f64) -> (HeldSegment, f64) {
        let mut index = self.index;
        let v = backbone.eval_from(u, &mut index);
        (backbone.held(index), v)
    }
}

/// Reversals a new [`MasingPath`] has room for before its stack grows.
const STACK_ROOM: usize = 16;

/// The turning-point memory of one point and its stress on each tabulated backbone.
#[derive(Debug, Clone, PartialEq)]
pub struct MasingPath {
    cases: usize,
    /// Reversal entries, stride `1 + cases`: the reversal's x, then its stress per case.
    stack: Vec<f64>,
    depth: usize,
    previous_x: f64,
    /// Direction of the current branch: +1, −1, or 0 before the first move.
    direction: f64,
    /// The branch under way, σ_c = σ_start,c + scale·g_c((x − x_start)/scale): the virgin
    /// curve (x_start = 0, σ_start = 0, scale 1) or the branch from the last reversal (scale 2).
    branch_x: f64,
    branch_scale: f64,
    /// 1/scale (exact: 1 or 0.5).
    inverse_scale: f64,
    branch_stress: Vec<f64>,
    /// Cached segment per case for the evaluation at the current point.
    segment: Vec<usize>,
    /// The curvature at which the branch under way closes a loop (memory rule): the reversal
    /// that started the previous branch (depth ≥ 2), −x₁ (depth 1, where the branch rejoins
    /// the virgin curve), NaN on the virgin curve (no test passes). Kept with the depth so
    /// the per-step test is one subtraction and one comparison.
    closes_at: f64,
}

/// The branch under way, borrowed from a [`MasingPath`]: σ_c = σ_start,c +
/// scale·g_c((x − x_start)/scale).
struct Branch<'a> {
    x: f64,
    inverse_scale: f64,
    scale: f64,
    stress: &'a [f64],
}

impl Branch<'_> {
    /// The stress on this branch at `x` mixed at the tension bracket `t` (backbones `t.lo`
    /// and `t.hi`, each evaluated from its cached segment, `segment_lo` and `segment_hi`;
    /// the latter untouched when `t.hi == t.lo`).
    #[inline(always)]
    fn stress_at(
        &self,
        backbones: &[PointBackbone],
        (segment_lo, segment_hi): (&mut usize, &mut usize),
        t: &TensionBracket,
        x: f64,
    ) -> f64 {
        // scale is 1 or 2: multiply by its exact inverse rather than divide.
        let u = (x - self.x) * self.inverse_scale;
        let (magnitude, negative) = (u.abs(), u < 0.0);
        let odd = |v: f64| if negative { -v } else { v };
        let lo =
            self.stress[t.lo] + self.scale * odd(backbones[t.lo].eval_from(magnitude, segment_lo));
        if t.hi == t.lo {
            return lo;
        }
        let hi =
            self.stress[t.hi] + self.scale * odd(backbones[t.hi].eval_from(magnitude, segment_hi));
        t.mix(lo, hi)
    }
}

impl MasingPath {
    /// A virgin path (straight pipe, nothing slipped) over `cases` tabulated backbones.
    pub fn new(cases: usize) -> Self {
        MasingPath {
            cases,
            // Room for a few reversals (a path seldom holds more), so that the first
            // reversals of a history do not grow the stack one by one.
            stack: Vec::with_capacity(STACK_ROOM * (1 + cases)),
            depth: 0,
            previous_x: 0.0,
            direction: 0.0,
            branch_x: 0.0,
            branch_scale: 1.0,
            inverse_scale: 1.0,
            branch_stress: vec![0.0; cases],
            segment: vec![0; cases],
            closes_at: f64::NAN,
        }
    }

    /// Number of reversals in memory.
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// The stress on the current branch at `x` mixed at the tension bracket `t`: the stress
    /// of case c, σ_start,c + scale·g_c(u) with u = (x − x_start)/scale (as in
    /// [`Self::push_reversal`]), of `t.lo` and `t.hi`, with the branch argument and its sign
    /// computed once for both.
    #[inline(always)]
    fn bracket_stress(&mut self, backbones: &[PointBackbone], t: &TensionBracket, x: f64) -> f64 {
        let branch = Branch {
            x: self.branch_x,
            inverse_scale: self.inverse_scale,
            scale: self.branch_scale,
            stress: &self.branch_stress,
        };
        let (mut lo, mut hi) = (self.segment[t.lo], self.segment[t.hi]);
        let v = branch.stress_at(backbones, (&mut lo, &mut hi), t, x);
        // hi first: when t.hi == t.lo the evaluated `lo` is the one kept.
        self.segment[t.hi] = hi;
        self.segment[t.lo] = lo;
        v
    }

    /// Make the branch under way the one from the top of the stack (or the virgin curve).
    fn set_branch_from_stack(&mut self) {
        self.closes_at = self.closing_point();
        if self.depth == 0 {
            self.branch_x = 0.0;
            self.branch_scale = 1.0;
            self.inverse_scale = 1.0;
            self.branch_stress.iter_mut().for_each(|s| *s = 0.0);
        } else {
            let e = (self.depth - 1) * (1 + self.cases);
            self.branch_x = self.stack[e];
            self.branch_scale = 2.0;
            self.inverse_scale = 0.5;
            self.branch_stress
                .copy_from_slice(&self.stack[e + 1..e + 1 + self.cases]);
        }
    }

    /// Record a reversal at `x`: its curvature and the stress there on every backbone; the
    /// new branch starts there.
    fn push_reversal(&mut self, backbones: &[PointBackbone], x: f64) {
        let stride = 1 + self.cases;
        let at = self.depth * stride;
        if self.stack.len() < at + stride {
            self.stack.resize(at + stride, 0.0);
        }
        // Every case's stress on the branch under way, σ_start,c + scale·g_c(u); scale is 1
        // or 2: multiply by its exact inverse rather than divide.
        let u = (x - self.branch_x) * self.inverse_scale;
        let row = &mut self.stack[at..at + stride];
        row[0] = x;
        for (((out, start), segment), backbone) in row[1..]
            .iter_mut()
            .zip(self.branch_stress.iter_mut())
            .zip(self.segment.iter_mut())
            .zip(backbones)
        {
            let v = *start + self.branch_scale * backbone.odd(u, segment);
            // The new branch starts here (what set_branch_from_stack would copy from the
            // row) ...
            (*out, *start) = (v, v);
            // ... at u = 0: its segment searches start from the first segment (the segment
            // found, hence every value, is the same from any start).
            *segment = 0;
        }
        self.depth += 1;
        // The rest of set_branch_from_stack for the row just written.
        self.closes_at = self.closing_point();
        self.branch_x = x;
        self.branch_scale = 2.0;
        self.inverse_scale = 0.5;
    }

    #[inline]
    fn reversal_x(&self, i: usize) -> f64 {
        self.stack[i * (1 + self.cases)]
    }

    /// [`Self::closes_at`] for the current depth. At depth 1 the test x − (−x₁) is, in IEEE
    /// arithmetic, the same number as x + x₁ (a subtraction is the addition of the negation).
    #[inline]
    fn closing_point(&self) -> f64 {
        match self.depth {
            0 => f64::NAN,
            1 => -self.reversal_x(0),
            d => self.reversal_x(d - 2),
        }
    }

    /// Move the point to driving curvature `x` and return its friction stress at the tension
    /// bracket `t` (`backbones[t.lo]`, `backbones[t.hi]`).
    #[inline(always)]
    pub fn advance(&mut self, backbones: &[PointBackbone], x: f64, t: &TensionBracket) -> f64 {
        self.advance_memory(backbones, x);
        self.bracket_stress(backbones, t, x)
    }

    /// [`Self::advance`]'s move of the memory to `x` (a reversal, the first move, loop
    /// closings), without the stress.
    #[inline(always)]
    pub(crate) fn advance_memory(&mut self, backbones: &[PointBackbone], x: f64) {
        let d = x - self.previous_x;
        if d * self.direction < 0.0 {
            self.push_reversal(backbones, self.previous_x);
            self.direction = -self.direction;
        } else if self.direction == 0.0 && d != 0.0 {
            self.direction = d.signum();
        }
        // Depth 0: closes_at is NaN and the test fails.
        if d != 0.0 && self.direction * (x - self.closes_at) >= 0.0 {
            self.apply_memory_rule(x);
        }
        self.previous_x = x;
    }

    /// [`Self::advance`] over the driving curvatures `xs` at the brackets `ts`, the friction
    /// stress of each step into `out` (same length): the same values, bit for bit
    /// (the crate's `advance_runs` over the runs of `ts`).
    pub fn advance_slice(
        &mut self,
        backbones: &[PointBackbone],
        xs: &[f64],
        ts: &[TensionBracket],
        out: &mut [f64],
    ) {
        let mut runs = Vec::new();
        bracket_runs(ts, &mut runs);
        self.advance_runs(backbones, xs, ts, &runs, out);
    }

    /// [`Self::advance`] over the driving curvatures `xs` at the brackets `ts`, whose runs of
    /// one bracket are `runs` ([`bracket_runs`]), the friction stress of each step into `out`:
    /// the same values, bit for bit. Along a branch (no reversal, no loop closing) in one
    /// bracket, the branch, the bracket's two backbones, their start stresses and current
    /// segments stay in registers, and each step is one test and two backbone lines; the
    /// steps that change the memory (and those before the first move) take
    /// [`Self::advance`] itself.
    #[inline(always)]
    pub(crate) fn advance_runs(
        &mut self,
        backbones: &[PointBackbone],
        xs: &[f64],
        ts: &[TensionBracket],
        runs: &[BracketRun],
        out: &mut [f64],
    ) {
        let n = xs.len().min(ts.len()).min(out.len());
        let (xs, ts, out) = (&xs[..n], &ts[..n], &mut out[..n]);
        for run in runs {
            let end = run.end.min(n);
            let mut i = run.start;
            while i < end {
                if self.direction != 0.0 {
                    i = if run.lo == run.hi {
                        self.along_branch::<false>(backbones, run, &xs[..end], &ts[..end], i, out)
                    } else {
                        self.along_branch::<true>(backbones, run, &xs[..end], &ts[..end], i, out)
                    };
                }
                if i < end {
                    out[i] = self.advance(backbones, xs[i], &ts[i]);
                    i += 1;
                }
            }
        }
    }

    /// The steps from `i` on (up to the end of `xs`, all in the bracket of `run`) that stay
    /// on the branch under way, their stress into `out`; returns the index of the first step
    /// that would change the memory (a reversal or a loop closing: exactly the tests of
    /// [`Self::advance`] with a direction set), or the end. `MIXED`: the bracket has two
    /// cases (`run.lo != run.hi`). The stress is [`Branch::stress_at`]'s expression, each
    /// backbone evaluated on its held segment ([`HeldSegment::value`]).
    #[inline(always)]
    fn along_branch<const MIXED: bool>(
        &mut self,
        backbones: &[PointBackbone],
        run: &BracketRun,
        xs: &[f64],
        ts: &[TensionBracket],
        mut i: usize,
        out: &mut [f64],
    ) -> usize {
        let (direction, closes_at) = (self.direction, self.closes_at);
        let (branch_x, inverse_scale, scale) =
            (self.branch_x, self.inverse_scale, self.branch_scale);
        let (g_lo, g_hi) = (&backbones[run.lo], &backbones[run.hi]);
        let (start_lo, start_hi) = (self.branch_stress[run.lo], self.branch_stress[run.hi]);
        let mut lo = g_lo.held(self.segment[run.lo]);
        let mut hi = g_hi.held(self.segment[run.hi]);
        let mut previous = self.previous_x;
        let n = xs.len().min(ts.len()).min(out.len());
        while i < n {
            let x = xs[i];
            let d = x - previous;
            // `advance`'s tests with direction ≠ 0: a reversal or a loop closing (a NaN
            // closes_at never closes).
            if d * direction < 0.0 || (d != 0.0 && direction * (x - closes_at) >= 0.0) {
                break;
            }
            previous = x;
            let u = (x - branch_x) * inverse_scale;
            let (magnitude, negative) = (u.abs(), u < 0.0);
            let odd = |v: f64| if negative { -v } else { v };
            let s_lo = start_lo + scale * odd(lo.value(g_lo, magnitude));
            out[i] = if MIXED {
                let s_hi = start_hi + scale * odd(hi.value(g_hi, magnitude));
                ts[i].mix(s_lo, s_hi)
            } else {
                s_lo
            };
            i += 1;
        }
        // hi first: when run.hi == run.lo the evaluated `lo` is the one kept.
        self.segment[run.hi] = hi.index;
        self.segment[run.lo] = lo.index;
        self.previous_x = previous;
        i
    }

    /// Close every loop the branch under way has run through (called when the first closes):
    /// a branch reaching the reversal that started the previous one pops both reversals; one
    /// from the first reversal reaching −x₁ rejoins the virgin curve.
    #[inline]
    fn apply_memory_rule(&mut self, x: f64) {
        let dir = self.direction;
        while dir * (x - self.closes_at) >= 0.0 {
            self.depth = self.depth.saturating_sub(2);
            self.closes_at = self.closing_point();
        }
        self.set_branch_from_stack();
    }
}

#[cfg(test)]
mod tests;
