//! The certainly-stuck tail of a slider state: the sliders that a small change of curvature
//! cannot make slip, summed once so that an evaluation adds them in O(1).
//!
//! # Why
//! A tension family has one slider per point of the union curvature grid (84 for the seed
//! 7-inch table). Under a sea state most sliders at most integration points stick: the
//! curvature moves by a small fraction of their slip curvature κ_j from one iteration or
//! time step to the next. A stuck slider j contributes linearly in κ,
//! `k_j·(κ − κp_j)` to the moment, `k_j·I` to the tangent, and `½·Δk_j·|κ − κp_j|²` and
//! `Δk_j·(κ − κp_j)` to the tension terms, so a set S of stuck sliders contributes
//! `K_S·κ − P_S` with `K_S = Σ_S k_j`, `P_S = Σ_S k_j·κp_j` (and `Q_S = Σ_S k_j·|κp_j|²` for the
//! energy), each interpolated in tension like the stiffnesses themselves.
//!
//! # The bound
//! The tail is built from a state (plastic curvatures κp_j) at a reference curvature κ_ref:
//! with the margin `d_j = κ_j − |κ_ref − κp_j|` (≥ 0 for an admissible state) and
//! `μ = min_{j ≥ start} d_j`, every slider j ≥ `start` sticks at any curvature with
//! `|κ − κ_ref| ≤ μ`, since `|κ − κp_j| ≤ |κ − κ_ref| + |κ_ref − κp_j| ≤ κ_j` (triangle
//! inequality). The state's plastic curvatures of the tail are then unchanged by the return,
//! so the same tail serves the trial state.
//!
//! # What it changes
//! The sums are the same terms as the slider-by-slider accumulation, added in another order
//! and through `K_S·κ − P_S` instead of `Σ k_j·(κ − κp_j)`: the results agree to rounding
//! (relative 1e-15 of the stick stiffness times the curvature), not bit for bit; the trial
//! plastic curvatures are the same bit for bit. The residual and its tangent stay consistent:
//! both come from the same sums.

use super::tension_family::TensionBracket;

/// The per-case sums of a tail: Σ k_j, Σ k_j·κp_j, Σ k_j·|κp_j|² over its sliders.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct CaseSums {
    /// Σ k_j, N·m².
    pub stiffness_nm2: f64,
    /// Σ k_j·κp_j, N·m.
    pub moment_offset_nm: [f64; 2],
    /// Σ k_j·|κp_j|², N (J/m).
    pub energy_offset: f64,
}

/// The sliders `start..` of a state, certainly stuck within `margin_per_m` of
/// `reference_curvature_per_m` (module documentation), with their sums for every tabulated
/// tension case.
#[derive(Debug, Default, PartialEq)]
pub(crate) struct StuckTail {
    /// Which build this is ([`build`] gives every tail a new one, from 1; copies keep it; 0:
    /// no tail): two states whose tails have the same id hold the same plastic curvatures
    /// over the tail, copied from the same state (the plastic curvatures of a tail are only
    /// written with it).
    pub id: u64,
    /// The first slider of the tail.
    pub start: usize,
    /// κ_ref, 1/m.
    pub reference_curvature_per_m: [f64; 2],
    /// μ = min over the tail of κ_j − |κ_ref − κp_j|, made slightly conservative, 1/m.
    pub margin_per_m: f64,
    /// The sums of each tension case, in case order.
    pub cases: Vec<CaseSums>,
}

/// `clone_from` reuses the case vector (a state is copied at every commit and revert).
impl Clone for StuckTail {
    fn clone(&self) -> Self {
        StuckTail {
            id: self.id,
            start: self.start,
            reference_curvature_per_m: self.reference_curvature_per_m,
            margin_per_m: self.margin_per_m,
            cases: self.cases.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        if self.id == source.id {
            return;
        }
        self.id = source.id;
        self.start = source.start;
        self.reference_curvature_per_m = source.reference_curvature_per_m;
        self.margin_per_m = source.margin_per_m;
        self.cases.clone_from(&source.cases);
    }
}

/// Relative safety taken off the margin, so that a slider the bound calls stuck is stuck in
/// the floating-point return too.
const MARGIN_SAFETY: f64 = 1e-9;

/// The id of the next tail built (process-wide, so that ids never repeat).
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Where the plastic curvatures of two states can differ: all `n` sliders, or only those
/// before the tail when both have the same tail (see [`StuckTail::id`]).
pub(crate) fn differing_prefix(a: Option<&StuckTail>, b: Option<&StuckTail>, n: usize) -> usize {
    match (a, b) {
        (Some(a), Some(b)) if a.id == b.id => a.start.min(n),
        _ => n,
    }
}

impl StuckTail {
    /// The tail's sums in tension bracket `b`, each mixed `(1 − w)·lo + w·hi` as the
    /// stiffnesses are.
    #[inline]
    pub fn mixed(&self, b: TensionBracket) -> CaseSums {
        let (lo, hi) = (&self.cases[b.lo], &self.cases[b.hi]);
        CaseSums {
            stiffness_nm2: b.mix(lo.stiffness_nm2, hi.stiffness_nm2),
            moment_offset_nm: [
                b.mix(lo.moment_offset_nm[0], hi.moment_offset_nm[0]),
                b.mix(lo.moment_offset_nm[1], hi.moment_offset_nm[1]),
            ],
            energy_offset: b.mix(lo.energy_offset, hi.energy_offset),
        }
    }

    /// The tail's sums across bracket `b`, `hi − lo` (for the tension derivatives).
    #[inline]
    pub fn across(&self, b: TensionBracket) -> CaseSums {
        let (lo, hi) = (&self.cases[b.lo], &self.cases[b.hi]);
        CaseSums {
            stiffness_nm2: hi.stiffness_nm2 - lo.stiffness_nm2,
            moment_offset_nm: [
                hi.moment_offset_nm[0] - lo.moment_offset_nm[0],
                hi.moment_offset_nm[1] - lo.moment_offset_nm[1],
            ],
            energy_offset: hi.energy_offset - lo.energy_offset,
        }
    }

    /// Whether every slider of the tail certainly sticks at `curvature` (false for a NaN one).
    #[inline]
    pub fn covers(&self, curvature: [f64; 2]) -> bool {
        let d = [
            curvature[0] - self.reference_curvature_per_m[0],
            curvature[1] - self.reference_curvature_per_m[1],
        ];
        d[0] * d[0] + d[1] * d[1] <= self.margin_per_m * self.margin_per_m
    }
}

/// Where the tail of a state starts, found in the slider pass: the sliders with a margin
/// `d_j < μ_min` (or a NaN one) go before it; `margin` is the least margin after the last of
/// them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TailSplit {
    /// The wanted least margin μ_min, 1/m.
    wanted: f64,
    /// One past the last slider with `d_j < wanted`.
    pub start: usize,
    /// min d_j over the sliders since then (+∞ when none).
    pub margin: f64,
}

impl TailSplit {
    pub fn new(wanted_margin_per_m: f64) -> Self {
        TailSplit {
            wanted: wanted_margin_per_m,
            start: 0,
            margin: f64::INFINITY,
        }
    }

    /// Account for slider `j` with margin `d` (κ_j − |κ − κp_j| of its trial state: 0 on the
    /// slip circle).
    #[inline(always)]
    pub fn push(&mut self, j: usize, d: f64) {
        if d >= self.wanted {
            self.margin = self.margin.min(d);
        } else {
            self.start = j + 1;
            self.margin = f64::INFINITY;
        }
    }
}

/// Build the tail of a state `plastic` (κp_j) with stiffness rows `stiffness_nm2`
/// (`[c * n + j]`, n = `plastic.len()`) at `curvature` from its slider pass `split`, into
/// `out` (reusing its allocation); none (`id` 0) when the tail would be empty.
pub(crate) fn build(
    plastic: &[[f64; 2]],
    stiffness_nm2: &[f64],
    curvature: [f64; 2],
    split: TailSplit,
    out: &mut StuckTail,
) {
    let n = plastic.len();
    let finite = curvature[0].is_finite() && curvature[1].is_finite();
    if split.start >= n || !finite || !split.margin.is_finite() {
        out.id = 0;
        return;
    }
    let tail = out;
    tail.id = NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    tail.start = split.start;
    tail.reference_curvature_per_m = curvature;
    tail.margin_per_m = split.margin * (1.0 - MARGIN_SAFETY);
    tail.cases.clear();
    let p = &plastic[split.start..];
    for row in stiffness_nm2.chunks_exact(n) {
        let mut s = CaseSums::default();
        for (&k, q) in row[split.start..].iter().zip(p) {
            s.stiffness_nm2 += k;
            s.moment_offset_nm[0] += k * q[0];
            s.moment_offset_nm[1] += k * q[1];
            s.energy_offset += k * (q[0] * q[0] + q[1] * q[1]);
        }
        tail.cases.push(s);
    }
}
