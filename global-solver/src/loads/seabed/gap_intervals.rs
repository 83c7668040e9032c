//! The penetrating parts of an element's Hermite curve: the sub-intervals of ξ ∈ [0, 1]
//! where its gap g(ξ) (clearance less the contact offset) is negative — by sampling and
//! bisection ([`sampled_intervals`]), or, over a plane seabed, by one exact bound of the
//! curve's gap ([`plane_gap_bound`]) that settles an element wholly clear or wholly
//! penetrating without sampling, with the sampling's own answer.

use nalgebra::Vector3;

use super::hermite::HermiteShape;

/// Sampling intervals used to find the roots of the gap along an element.
const SAMPLES: usize = 16;

/// The most penetrating intervals `SAMPLES` + 1 signs can give (alternating signs, the
/// first negative).
const MOST_INTERVALS: usize = SAMPLES / 2 + 1;

/// Penetrating sub-intervals (a, b) of [0, 1], in increasing order, held without allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Intervals {
    spans: [(f64, f64); MOST_INTERVALS],
    len: usize,
}

impl Intervals {
    /// No penetrating part.
    pub(crate) fn none() -> Self {
        Intervals {
            spans: [(0.0, 0.0); MOST_INTERVALS],
            len: 0,
        }
    }

    /// The whole element, [0, 1] (what the sampling finds when every sample penetrates).
    pub(crate) fn whole() -> Self {
        let mut all = Self::none();
        all.push((0.0, 1.0));
        all
    }

    fn push(&mut self, span: (f64, f64)) {
        self.spans[self.len] = span;
        self.len += 1;
    }

    pub(crate) fn as_slice(&self) -> &[(f64, f64)] {
        &self.spans[..self.len]
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// The sub-intervals of [0, 1] where `gap` < 0, from the signs at `SAMPLES` + 1 points, each
/// sign change refined by bisection to round-off.
pub(crate) fn penetrating_intervals<G: Fn(f64) -> f64 + ?Sized>(
    gap: &G,
    out: &mut Vec<(f64, f64)>,
) {
    out.clear();
    out.extend_from_slice(sampled_intervals(gap).as_slice());
}

/// [`penetrating_intervals`] without allocation.
pub(crate) fn sampled_intervals<G: Fn(f64) -> f64 + ?Sized>(gap: &G) -> Intervals {
    let mut out = Intervals::none();
    let mut prev = (0.0, gap(0.0));
    let mut start = (prev.1 < 0.0).then_some(0.0);
    for i in 1..=SAMPLES {
        let xi = i as f64 / SAMPLES as f64;
        let g = gap(xi);
        if (g < 0.0) != (prev.1 < 0.0) {
            let root = bisect(gap, prev, (xi, g));
            match start.take() {
                Some(a) => out.push((a, root)),
                None => start = Some(root),
            }
        }
        prev = (xi, g);
    }
    if let Some(a) = start {
        out.push((a, 1.0));
    }
    out
}

/// A root of `gap` between `a` and `b` (signs differ), to round-off.
fn bisect<G: Fn(f64) -> f64 + ?Sized>(gap: &G, a: (f64, f64), b: (f64, f64)) -> f64 {
    let (mut lo, mut hi) = (a, b);
    for _ in 0..60 {
        let mid = 0.5 * (lo.0 + hi.0);
        if mid <= lo.0 || mid >= hi.0 {
            break;
        }
        let g = gap(mid);
        if (g < 0.0) == (lo.1 < 0.0) {
            lo = (mid, g);
        } else {
            hi = (mid, g);
        }
    }
    // Linear interpolation in the last bracket.
    if hi.1 != lo.1 {
        lo.0 + (hi.0 - lo.0) * lo.1 / (lo.1 - hi.1)
    } else {
        0.5 * (lo.0 + hi.0)
    }
}

/// What the plane bound of [`plane_gap_bound`] says of a curve's gap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum GapBound {
    /// g ≥ 0 everywhere: every sample is clear, the sampling finds no interval.
    Clear,
    /// g < 0 everywhere: every sample penetrates, the sampling finds [0, 1].
    Penetrating,
    /// The bound does not decide: sample.
    Unknown,
}

/// Allowance for the round-off of the sampled gaps (a few ulps of the coordinates), m: far
/// above it, and far below any contact scale.
fn round_off_allowance_m(shape: &HermiteShape) -> f64 {
    let reach = shape.x[0].amax() + shape.x[1].amax() + shape.length_m;
    1e-10 + 1e-12 * reach
}

/// The sign of the gap of the curve `shape` over a plane seabed of unit normal `normal`,
/// from its gaps `node_gap_m` at the nodes, when one bound decides it. Over a plane the gap
/// is linear in position, so along the curve (see [`HermiteShape`]), with g₁, g₂ the nodal
/// gaps and H₀₀ + H₀₁ = 1,
///
///   g(ξ) = H₀₀ g₁ + H₀₁ g₂ + L (H₁₀ n·t₁ + H₁₁ n·t₂),
///
/// and since H₀₀, H₀₁ ∈ [0, 1] and |H₁₀|, |H₁₁| ≤ 4/27 on [0, 1], g lies within
/// B = 4/27·L·(|n·t₁| + |n·t₂|) of [min(g₁, g₂), max(g₁, g₂)] (a pipe nearly parallel to
/// the seabed has a small B whatever its bend). Decided only beyond a round-off allowance,
/// so the sampled gaps have the bound's sign: the answer is the sampling's.
pub(crate) fn plane_gap_bound(
    shape: &HermiteShape,
    normal: &Vector3<f64>,
    node_gap_m: [f64; 2],
) -> GapBound {
    let bow = 4.0 / 27.0
        * shape.length_m
        * (normal.dot(&shape.t[0]).abs() + normal.dot(&shape.t[1]).abs());
    let margin = round_off_allowance_m(shape);
    if node_gap_m[0].min(node_gap_m[1]) - bow > margin {
        GapBound::Clear
    } else if node_gap_m[0].max(node_gap_m[1]) + bow < -margin {
        GapBound::Penetrating
    } else {
        GapBound::Unknown
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loads::seabed::surface::{Seabed, SeabedSurface};

    /// A deterministic sequence in [0, 1) (no new dependency).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Wherever the plane bound decides, the sampling finds exactly its answer (no interval,
    /// or [0, 1] bit for bit): elements of 0.5 to 5 m over a flat and an inclined seabed, at
    /// nodal gaps around their reach, bent towards and away from the seabed by up to 60°, so
    /// that many are partly in contact just beyond the bound.
    #[test]
    fn the_plane_bound_agrees_with_the_sampling() {
        let mut rng = Lcg(7);
        let (mut clear, mut penetrating, mut partial) = (0, 0, 0);
        for seabed in [
            Seabed::flat(300.0),
            Seabed::plane(50.0, 20.0, 120.0, 35.0, 12.0),
        ] {
            for _ in 0..20_000 {
                let base = Vector3::new(400.0 * rng.next(), 40.0 * rng.next(), 0.0);
                let on = Vector3::new(base.x, base.y, seabed.height_at(base.x, base.y));
                let n = seabed.normal_at(base.x, base.y);
                let length = 0.5 + 4.5 * rng.next();
                let azimuth = std::f64::consts::TAU * rng.next();
                let along = Vector3::new(azimuth.cos(), azimuth.sin(), 0.0);
                let e = (along - along.dot(&n) * n).normalize();
                let rise = length * (0.4 * rng.next() - 0.2);
                let x1 = on + (0.6 * length * (2.0 * rng.next() - 1.0)) * n;
                let x2 = x1 + length * e + rise * n;
                let tilt = |r: f64| (std::f64::consts::FRAC_PI_3 * (2.0 * r - 1.0)).sin_cos();
                let ((s1, c1), (s2, c2)) = (tilt(rng.next()), tilt(rng.next()));
                let shape = HermiteShape::new(x1, x2, c1 * e + s1 * n, c2 * e + s2 * n);
                let offset = 0.15 * rng.next();
                let gap = |xi: f64| seabed.clearance(&shape.point(xi)).gap_m - offset - 1e-9;
                let node_gap = [gap(0.0), gap(1.0)];
                let sampled = sampled_intervals(&gap);
                match plane_gap_bound(&shape, &n, node_gap) {
                    GapBound::Clear => {
                        clear += 1;
                        assert_eq!(sampled, Intervals::none(), "{shape:?}");
                    }
                    GapBound::Penetrating => {
                        penetrating += 1;
                        assert_eq!(sampled, Intervals::whole(), "{shape:?}");
                    }
                    GapBound::Unknown => {
                        partial +=
                            usize::from(!matches!(sampled.len, 0) && sampled != Intervals::whole())
                    }
                }
            }
        }
        assert!(
            clear > 2000 && penetrating > 2000 && partial > 2000,
            "{clear} {penetrating} {partial}"
        );
    }

    /// Intervals without allocation are the allocating ones.
    #[test]
    fn sampled_intervals_are_penetrating_intervals() {
        let gap = |xi: f64| (9.0 * xi).sin() + 0.2;
        let mut v = Vec::new();
        penetrating_intervals(&gap, &mut v);
        assert_eq!(v.as_slice(), sampled_intervals(&gap).as_slice());
        assert_eq!(v.len(), 1);
    }
}
