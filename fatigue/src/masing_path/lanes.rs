//! Four Masing paths advanced in lock-step, one per lane of a `[f64; LANES]` (4 doubles: one
//! AVX2 vector), over steps they share (the tension brackets and their runs), each with its
//! own driving curvature, backbones and memory.
//!
//! Along a branch every lane's step is [`MasingPath::along_branch`]'s: the tests of
//! [`MasingPath::advance`] (reversal, loop closing, the first move) and "u left the held
//! segment", and the stress start + scale·odd(intercept + slope·|u|), mixed in tension by
//! `t.mix(lo, hi)`. Written as element-wise operations over plain lane arrays (structure of
//! arrays), which the compiler turns into vector code; vectorisation never fuses or reorders
//! a lane's operations, so each lane is bit for bit the scalar path. A step where any lane
//! has an event is then finished lane by lane by the scalar code ([`lane_events`]):
//! [`MasingPath::advance`] for a memory event, [`HeldLanes::value`] for a segment change.
//! A lane with no path (a group of fewer than [`LANES`] points) is idle: a fixed state that
//! never has an event and whose output is not used.

use super::{BracketRun, HeldSegment, MasingPath, PointBackbone};
use riser_shared::hysteresis::TensionBracket;

/// Paths per lock-step group.
pub(crate) const LANES: usize = 4;

/// One lane of a group: a point's Masing path and the backbones it is evaluated on.
pub(crate) struct Lane<'a> {
    pub path: &'a mut MasingPath,
    pub backbones: &'a [PointBackbone],
}

/// The held segment of one backbone case per lane (see [`HeldSegment`]).
#[derive(Debug, Clone, Copy)]
struct HeldLanes {
    index: [usize; LANES],
    from: [f64; LANES],
    to: [f64; LANES],
    intercept: [f64; LANES],
    slope: [f64; LANES],
}

impl HeldLanes {
    /// [`HeldSegment::value`] of lane `l` on `backbone` (whose segment `self.index[l]` the
    /// lane holds): g(u) on the held segment, or on the one found from it (then held) when
    /// u has left it.
    #[inline(always)]
    fn value(&mut self, l: usize, backbone: &PointBackbone, u: f64) -> f64 {
        if u >= self.from[l] && u < self.to[l] {
            return self.intercept[l] + self.slope[l] * u;
        }
        let mut index = self.index[l];
        if u >= self.to[l] && self.to[l] < f64::INFINITY {
            // |u| grows along a branch: the search starts at the next segment, which
            // begins where this one ends (the segment found is the same from any start).
            index += 1;
        }
        let v = backbone.eval_from(u, &mut index);
        self.set(l, backbone.held(index));
        v
    }

    #[inline(always)]
    fn set(&mut self, l: usize, s: HeldSegment) {
        self.index[l] = s.index;
        self.from[l] = s.from;
        self.to[l] = s.to;
        self.intercept[l] = s.intercept;
        self.slope[l] = s.slope;
    }
}

/// What [`MasingPath::along_branch`] holds in registers, per lane, over one run of one
/// tension bracket.
#[derive(Debug, Clone, Copy)]
struct LaneState {
    direction: [f64; LANES],
    /// The path's closing point ([`MasingPath::closes_at`]), 0 before its first move.
    closes_at: [f64; LANES],
    branch_x: [f64; LANES],
    inverse_scale: [f64; LANES],
    scale: [f64; LANES],
    start_lo: [f64; LANES],
    start_hi: [f64; LANES],
    previous: [f64; LANES],
    lo: HeldLanes,
    hi: HeldLanes,
    /// Where the held segments hold |u| with u ≠ 0 (along_run's test "u left a held
    /// segment, or is ±0" as one interval, for both segments of a mixed run): the largest
    /// of their starts and the least positive number, the least of their ends
    /// ([`Self::bound_both`]).
    both_from: [f64; LANES],
    both_to: [f64; LANES],
}

/// The idle lane's segment: all of u, zero stress; never left by a number.
const IDLE_SEGMENT: HeldSegment = HeldSegment {
    index: 0,
    from: f64::NEG_INFINITY,
    to: f64::INFINITY,
    intercept: 0.0,
    slope: 0.0,
};

impl LaneState {
    /// A state with every lane idle (until [`Self::load`]).
    fn new() -> Self {
        let held = HeldLanes {
            index: [0; LANES],
            from: [0.0; LANES],
            to: [0.0; LANES],
            intercept: [0.0; LANES],
            slope: [0.0; LANES],
        };
        let mut st = LaneState {
            direction: [0.0; LANES],
            closes_at: [0.0; LANES],
            branch_x: [0.0; LANES],
            inverse_scale: [0.0; LANES],
            scale: [0.0; LANES],
            start_lo: [0.0; LANES],
            start_hi: [0.0; LANES],
            previous: [0.0; LANES],
            lo: held,
            hi: held,
            both_from: [0.0; LANES],
            both_to: [0.0; LANES],
        };
        (0..LANES).for_each(|l| st.set_idle(l));
        st
    }

    /// Lane `l` idle: a state that never has an event at x = 0 (a branch from −1 at scale 1
    /// with a direction set and no closing point, on [`IDLE_SEGMENT`]).
    fn set_idle(&mut self, l: usize) {
        self.direction[l] = 1.0;
        self.closes_at[l] = f64::NAN;
        self.branch_x[l] = -1.0;
        self.inverse_scale[l] = 1.0;
        self.scale[l] = 1.0;
        self.start_lo[l] = 0.0;
        self.start_hi[l] = 0.0;
        self.previous[l] = 0.0;
        self.lo.set(l, IDLE_SEGMENT);
        self.hi.set(l, IDLE_SEGMENT);
        self.bound_both::<true>(l);
    }

    /// Lane `l`'s `both_from`, `both_to` from its held segments (`MIXED`: both, else `lo`
    /// alone; on loading, `hi` is `lo` when the run has one case): |u| ≥ max(from_lo,
    /// from_hi, 5e-324) and |u| < min(to_lo, to_hi) exactly when |u| lies in both and
    /// u ≠ 0 (|u| > 0 is |u| ≥ the least subnormal; no bound is a NaN; a NaN u is in none).
    #[inline(always)]
    fn bound_both<const MIXED: bool>(&mut self, l: usize) {
        let (mut from, mut to) = (self.lo.from[l], self.lo.to[l]);
        if MIXED {
            let (f, t) = (self.hi.from[l], self.hi.to[l]);
            from = if from > f { from } else { f };
            to = if to < t { to } else { t };
        }
        let least = f64::from_bits(1);
        self.both_from[l] = if from > least { from } else { least };
        self.both_to[l] = to;
    }

    /// The state of every lane at the start of `run`.
    fn load(&mut self, lanes: &[Option<Lane<'_>>; LANES], run: &BracketRun) {
        for (l, lane) in lanes.iter().enumerate() {
            self.load_lane(l, lane.as_ref(), run);
        }
    }

    /// The parts of every lane's state that depend on the bracket (the start stresses and
    /// held segments of `run.lo` and `run.hi`), at the start of `run`, when the rest is
    /// already its path's: after the previous run (with [`Self::store_segments`]), since
    /// the branch, direction and closing point change only at memory events, where
    /// [`lane_events`] reloads the lane whole. Idle lanes keep their state.
    fn load_bracket(&mut self, lanes: &[Option<Lane<'_>>; LANES], run: &BracketRun) {
        for (l, lane) in lanes.iter().enumerate() {
            let Some(Lane { path: p, backbones }) = lane else {
                continue;
            };
            self.load_bracket_lane(l, p, backbones, run);
        }
    }

    /// Lane `l`'s bracket parts (start stresses, held segments and their interval) from its
    /// path `p` on `backbones`.
    #[inline(always)]
    fn load_bracket_lane(
        &mut self,
        l: usize,
        p: &MasingPath,
        backbones: &[PointBackbone],
        run: &BracketRun,
    ) {
        self.start_lo[l] = p.branch_stress[run.lo];
        self.start_hi[l] = p.branch_stress[run.hi];
        self.lo.set(l, backbones[run.lo].held(p.segment[run.lo]));
        self.hi.set(l, backbones[run.hi].held(p.segment[run.hi]));
        self.bound_both::<true>(l);
    }

    /// Lane `l`'s held segments back into its path (hi first, as [`Self::store_lane`]).
    #[inline(always)]
    fn store_segments(&self, l: usize, path: &mut MasingPath, run: &BracketRun) {
        path.segment[run.hi] = self.hi.index[l];
        path.segment[run.lo] = self.lo.index[l];
    }

    /// Lane `l` from its path (or idle: [`Self::set_idle`]).
    #[inline(always)]
    fn load_lane(&mut self, l: usize, lane: Option<&Lane<'_>>, run: &BracketRun) {
        let Some(Lane { path: p, backbones }) = lane else {
            self.set_idle(l);
            return;
        };
        self.direction[l] = p.direction;
        // Before the first move 0, so that the closing test is 0·(x − 0) ≥ 0 (any finite x):
        // along_run flags every move then (see `closing`).
        self.closes_at[l] = if p.direction == 0.0 { 0.0 } else { p.closes_at };
        self.branch_x[l] = p.branch_x;
        self.inverse_scale[l] = p.inverse_scale;
        self.scale[l] = p.branch_scale;
        self.previous[l] = p.previous_x;
        self.load_bracket_lane(l, p, backbones, run);
    }

    /// Lane `l`'s moving parts back into its path (as [`MasingPath::along_branch`] leaves
    /// them: hi first, so that when `run.hi == run.lo` the evaluated `lo` is the one kept).
    #[inline(always)]
    fn store_lane(&self, l: usize, path: &mut MasingPath, run: &BracketRun) {
        self.store_segments(l, path, run);
        path.previous_x = self.previous[l];
    }

    /// [`MasingPath::advance`]'s memory tests of lane `l` at `x` (the first move, a
    /// reversal, a loop closing; a NaN closes_at never closes), as in
    /// [`MasingPath::along_branch`] plus the first move.
    #[inline(always)]
    fn memory_event(&self, l: usize, x: f64) -> bool {
        let d = x - self.previous[l];
        let dir = self.direction[l];
        (d * dir < 0.0) | ((d != 0.0) & ((dir == 0.0) | (dir * (x - self.closes_at[l]) >= 0.0)))
    }
}

/// [`MasingPath::advance`] of each lane's path over its driving curvatures at the brackets
/// `ts`, whose runs of one bracket are `runs` ([`super::bracket_runs`]), in place: on entry
/// `values[i][lane]` is the lane's driving curvature at step i, on return its friction
/// stress, the same, bit for bit, as the lane's own [`MasingPath::advance_runs`]. Idle
/// lanes (`None`) are left with unused values.
#[inline(always)]
pub(crate) fn advance_lanes(
    lanes: &mut [Option<Lane<'_>>; LANES],
    values: &mut [[f64; LANES]],
    ts: &[TensionBracket],
    runs: &[BracketRun],
) {
    let n = values.len().min(ts.len());
    let mut st = LaneState::new();
    let mut loaded = false;
    for run in runs {
        let end = run.end.min(n);
        if run.start >= end {
            continue;
        }
        if loaded {
            st.load_bracket(lanes, run);
        } else {
            st.load(lanes, run);
            loaded = true;
        }
        let (values, ts) = (&mut values[run.start..end], &ts[run.start..end]);
        if run.lo == run.hi {
            along_run::<false>(&mut st, lanes, run, values, ts);
        } else {
            along_run::<true>(&mut st, lanes, run, values, ts);
        }
        for (l, lane) in lanes.iter_mut().enumerate() {
            if let Some(lane) = lane {
                st.store_segments(l, lane.path, run);
            }
        }
    }
    // The last step's driving curvature (the rest of the state is in the paths already).
    if loaded {
        for (l, lane) in lanes.iter_mut().enumerate() {
            if let Some(lane) = lane {
                lane.path.previous_x = st.previous[l];
            }
        }
    }
}

/// The lock-step loop over the steps of one run (`MIXED`: its bracket has two cases), the
/// driving curvatures `values` replaced by the stresses: per step every lane's event tests
/// and stress in lane arithmetic, then the lanes with an event redone by [`lane_events`].
#[inline(always)]
fn along_run<const MIXED: bool>(
    st: &mut LaneState,
    lanes: &mut [Option<Lane<'_>>; LANES],
    run: &BracketRun,
    values: &mut [[f64; LANES]],
    ts: &[TensionBracket],
) {
    // The last step's driving curvatures, in `st` only while the scalar code runs.
    let mut previous = st.previous;
    for (value, t) in values.iter_mut().zip(ts) {
        let x = *value;
        let (w, v) = (t.w, 1.0 - t.w);
        let mut s = [0.0; LANES];
        let mut event = [0u64; LANES];
        let mut memory = [0u64; LANES];
        for l in 0..LANES {
            // The tests as all-ones/zero masks (element-wise bit operations, no branches).
            // A memory event: memory_event's tests, the first move through `closes_at` = 0.
            let d = x[l] - previous[l];
            let dir = st.direction[l];
            let reversal = mask(d * dir < 0.0);
            // advance's closing test without its `d != 0`: a step that does not move
            // (x equal to the last) repeats the last step's test, which left the path with
            // dir·(x − closes_at) < 0 or NaN, so it is false again; only before the first
            // move (dir = 0, closes_at = 0) is it true, and lane_events then takes advance,
            // which leaves the path as it is.
            let closing = mask(dir * (x[l] - st.closes_at[l]) >= 0.0);
            let u = (x[l] - st.branch_x[l]) * st.inverse_scale[l];
            let magnitude = u.abs();
            // odd(v) = if u < 0 { −v } else { v }, as u's sign bit moved onto v: the same for
            // every u but ±0, which is an event (as is a NaN or infinite u: it lies in no
            // segment). u's sign bit alone: u with |u|'s bits cleared (no constant).
            let sign = u.to_bits() ^ magnitude.to_bits();
            let odd = |v: f64| f64::from_bits(v.to_bits() ^ sign);
            // In the held segment(s), with u ≠ 0.
            let in_held = mask(magnitude >= st.both_from[l]) & mask(magnitude < st.both_to[l]);
            let s_lo =
                st.start_lo[l] + st.scale[l] * odd(st.lo.intercept[l] + st.lo.slope[l] * magnitude);
            if MIXED {
                let s_hi = st.start_hi[l]
                    + st.scale[l] * odd(st.hi.intercept[l] + st.hi.slope[l] * magnitude);
                // t.mix(s_lo, s_hi).
                s[l] = v * s_lo + w * s_hi;
                event[l] = reversal | closing | !in_held;
            } else {
                s[l] = s_lo;
                event[l] = reversal | closing | !in_held;
            }
            memory[l] = reversal | closing;
        }
        *value = s;
        if (event[0] | event[1] | event[2] | event[3]) != 0 {
            st.previous = previous;
            let bits = |m: [u64; LANES]| {
                m.iter()
                    .enumerate()
                    .fold(0, |b, (l, &e)| b | (u32::from(e != 0) << l))
            };
            match bits(memory) {
                0 => lane_moves::<MIXED>(st, lanes, run, (x, t), bits(event), value),
                memory => {
                    lane_events::<MIXED>(st, lanes, run, (x, t), (bits(event), memory), value)
                }
            }
        }
        previous = x;
    }
    st.previous = previous;
}

/// All ones if `c`, else zero.
#[inline(always)]
fn mask(c: bool) -> u64 {
    0u64.wrapping_sub(u64::from(c))
}

/// A step at the driving curvatures `x` and bracket `t` where the lanes of `events` (bit l:
/// lane l) have an event, those of `memory` a memory event, finished lane by lane: a lane
/// with a memory event (or its first move) is synchronised into its path and takes
/// [`MasingPath::advance`], then is reloaded; a lane that left a held segment (or is at
/// u = ±0) takes [`segment_step`]. Their stresses replace those in `s`.
#[cold]
#[inline(never)]
fn lane_events<const MIXED: bool>(
    st: &mut LaneState,
    lanes: &mut [Option<Lane<'_>>; LANES],
    run: &BracketRun,
    (x, t): ([f64; LANES], &TensionBracket),
    (mut events, memory): (u32, u32),
    s: &mut [f64; LANES],
) {
    while events != 0 {
        let l = events.trailing_zeros() as usize;
        events &= events - 1;
        let Some(lane) = &mut lanes[l] else { continue };
        let x = x[l];
        // along_run's memory test is `memory_event`'s but before the first move, where it
        // misses a non-finite x.
        if (memory >> l) & 1 != 0 || (st.direction[l] == 0.0 && st.memory_event(l, x)) {
            // advance: the memory moved, the lane reloaded, then advance's stress from the
            // reloaded segments (the path's), as along a branch.
            st.store_lane(l, lane.path, run);
            lane.path.advance_memory(lane.backbones, x);
            st.load_lane(l, Some(lane), run);
        }
        s[l] = segment_step::<MIXED>(st, l, lane.backbones, run, (x, t));
    }
}

/// [`lane_events`] of a step with no memory event (`events` only segment changes), in a
/// smaller function: [`segment_step`] for each lane, unless one is before its first move
/// (then [`lane_events`] for it and the rest).
#[cold]
#[inline(never)]
fn lane_moves<const MIXED: bool>(
    st: &mut LaneState,
    lanes: &mut [Option<Lane<'_>>; LANES],
    run: &BracketRun,
    (x, t): ([f64; LANES], &TensionBracket),
    mut events: u32,
    s: &mut [f64; LANES],
) {
    while events != 0 {
        let l = events.trailing_zeros() as usize;
        let Some(lane) = &lanes[l] else {
            events &= events - 1;
            continue;
        };
        if st.direction[l] == 0.0 {
            return lane_events::<MIXED>(st, lanes, run, (x, t), (events, 0), s);
        }
        events &= events - 1;
        s[l] = segment_step::<MIXED>(st, l, lane.backbones, run, (x[l], t));
    }
}

/// [`MasingPath::along_branch`]'s step of lane `l` (no memory event) at `x`: each backbone
/// of the bracket on its held segment, moved when u has left it ([`HeldLanes::value`]).
#[inline(always)]
fn segment_step<const MIXED: bool>(
    st: &mut LaneState,
    l: usize,
    backbones: &[PointBackbone],
    run: &BracketRun,
    (x, t): (f64, &TensionBracket),
) -> f64 {
    let u = (x - st.branch_x[l]) * st.inverse_scale[l];
    let (magnitude, negative) = (u.abs(), u < 0.0);
    let odd = |v: f64| if negative { -v } else { v };
    let s_lo = st.start_lo[l] + st.scale[l] * odd(st.lo.value(l, &backbones[run.lo], magnitude));
    if MIXED {
        let g_hi = &backbones[run.hi];
        let s_hi = st.start_hi[l] + st.scale[l] * odd(st.hi.value(l, g_hi, magnitude));
        st.bound_both::<true>(l);
        t.mix(s_lo, s_hi)
    } else {
        st.bound_both::<false>(l);
        s_lo
    }
}

#[cfg(test)]
mod tests;
