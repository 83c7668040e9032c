//! Tests of the lock-step lanes against the scalar path, and of the backbone pieces they use.

use super::super::{bracket_runs, BracketRun};
use super::*;

use crate::synthetic::Lcg as Rng;

/// Three softening backbones (the cases of a tension family) of point `k`, each with
/// many knots so that histories change segments often; different per point, so that a
/// lane evaluated on another lane's backbones gives other numbers.
fn point_backbones(k: usize) -> Vec<PointBackbone> {
    let f = 1.0 + 0.07 * k as f64;
    let x: Vec<f64> = (0..12).map(|i| 0.0015 * f * i as f64).collect();
    (0..3)
        .map(|c| {
            let lim = (1.0 + 0.3 * c as f64) * 40.0e6 * f;
            let g: Vec<f64> = x
                .iter()
                .map(|&u| lim * (1.0 - (-u / (0.004 * f)).exp()))
                .collect();
            PointBackbone::new(&x, &g)
        })
        .collect()
}

/// A driving-curvature history per point: a random walk with a drifting mean (reversals,
/// nested loops closing, excursions back through the virgin curve's range), plateaus
/// (repeated samples, zero steps) of point-dependent placement, a leading stretch at 0
/// (steps before the first move), one NaN sample in point 2's history and an infinite
/// one near the end of point 3's.
fn history(k: usize, steps: usize, rng: &mut Rng) -> Vec<f64> {
    let mut x = 0.0;
    (0..steps)
        .map(|i| {
            if i >= 3 + k && i % (5 + k % 3) != 0 {
                x += (rng.uniform() - 0.5) * 0.004 + 0.002 * (i as f64 * 0.013).sin() - 0.02 * x;
            }
            match (k, i) {
                (2, 1234) => f64::NAN,
                // Near the end (what follows is NaN): an infinite driving curvature.
                (3, i) if i + 9 == steps => f64::INFINITY,
                _ => x,
            }
        })
        .collect()
}

/// The lock-step groups give each path's `advance` step by step, bit for bit, and leave
/// the same memories, for 1 to 9 paths (full groups, a remainder with idle lanes, one
/// path alone): per point its own backbones and history; brackets that change from step
/// to step (single-case and mixed runs); fed in blocks of uneven lengths.
#[test]
fn lock_step_lanes_are_advance_step_by_step() {
    let tensions = [0.0, 1.0, 2.0];
    let steps = 6000;
    let mut rng = Rng(5);
    let ts: Vec<TensionBracket> = (0..steps)
        .map(|i| {
            // Runs of a few steps to a few dozen, some clamped (lo == hi), some mixed.
            let level = ((i / 7) as f64 * 0.37).sin() * 1.3 + 1.0 + 0.2 * rng.uniform();
            TensionBracket::locate(&tensions, level)
        })
        .collect();
    assert!(ts.iter().any(|t| t.lo == t.hi) && ts.iter().any(|t| t.lo != t.hi));
    for points in 1..=9 {
        let backbones: Vec<Vec<PointBackbone>> = (0..points).map(point_backbones).collect();
        let xs: Vec<Vec<f64>> = (0..points).map(|k| history(k, steps, &mut rng)).collect();
        let mut want = vec![vec![0.0; steps]; points];
        let mut reference: Vec<MasingPath> = (0..points).map(|_| MasingPath::new(3)).collect();
        for k in 0..points {
            // What the history exercises: reversals, loop closings, segment changes.
            let (mut pushes, mut closings, mut moves) = (0, 0, 0);
            for i in 0..steps {
                let (depth, segment) = (reference[k].depth, reference[k].segment.clone());
                want[k][i] = reference[k].advance(&backbones[k], xs[k][i], &ts[i]);
                pushes += usize::from(reference[k].depth > depth);
                closings += usize::from(reference[k].depth < depth);
                moves += usize::from(reference[k].segment != segment);
            }
            assert!(
                pushes > 500 && closings > 100 && moves > 500,
                "point {k}: {pushes} reversals, {closings} closings, {moves} segment moves"
            );
        }
        let mut paths: Vec<MasingPath> = (0..points).map(|_| MasingPath::new(3)).collect();
        let mut got = vec![vec![0.0; steps]; points];
        let (mut runs, mut at, mut len) = (Vec::new(), 0, 1);
        while at < steps {
            let end = (at + len).min(steps);
            bracket_runs(&ts[at..end], &mut runs);
            for (g, group) in paths.chunks_mut(LANES).enumerate() {
                let first = g * LANES;
                let mut values: Vec<[f64; LANES]> = (at..end)
                    .map(|i| std::array::from_fn(|l| xs.get(first + l).map_or(0.0, |x| x[i])))
                    .collect();
                let mut group = group.iter_mut();
                let mut lanes: [Option<Lane<'_>>; LANES] = std::array::from_fn(|l| {
                    group.next().map(|path| Lane {
                        path,
                        backbones: &backbones[first + l],
                    })
                });
                advance_lanes(&mut lanes, &mut values, &ts[at..end], &runs);
                for (l, got) in got[first..].iter_mut().take(LANES).enumerate() {
                    for (g, v) in got[at..end].iter_mut().zip(&values) {
                        *g = v[l];
                    }
                }
            }
            (at, len) = (end, len % 97 + 13);
        }
        for k in 0..points {
            for i in 0..steps {
                assert_eq!(
                    got[k][i].to_bits(),
                    want[k][i].to_bits(),
                    "{points} points, point {k} step {i}: {} vs {}",
                    got[k][i],
                    want[k][i]
                );
            }
            // The same memory (as printed: a NaN stored after the NaN sample is not == itself).
            assert_eq!(
                format!("{:?}", paths[k]),
                format!("{:?}", reference[k]),
                "{points} points, point {k}"
            );
        }
    }
}

/// `bound_both`'s interval is along_run's old test, u in both held segments (`MIXED`) or
/// in `lo`'s, and u ≠ 0: for segments that start at −∞, at 0, at a subnormal and at
/// knots, that end at knots or +∞, in either order, at u = ±0, ± the least subnormal,
/// at and around every bound, ±∞ and NaN.
#[test]
fn held_interval_is_the_held_segments_test_and_u_nonzero() {
    let tiny = f64::from_bits(1);
    let bounds = [
        f64::NEG_INFINITY,
        0.0,
        tiny,
        2.0 * tiny,
        1.0e-3,
        2.0e-3,
        3.0e-3,
    ];
    let ends = [tiny, 1.0e-3, 2.0e-3, 3.0e-3, 4.0e-3, f64::INFINITY];
    let mut us: Vec<f64> = bounds
        .iter()
        .chain(&ends)
        .filter(|b| b.is_finite())
        .flat_map(|&b| [b, b.next_up(), b.next_down()])
        .collect();
    us.extend([0.0, tiny, 5.0e-4, f64::INFINITY, f64::NAN]);
    let us: Vec<f64> = us.iter().flat_map(|&u| [u, -u]).collect();
    let segment = |from: f64, to: f64| HeldSegment {
        index: 0,
        from,
        to,
        intercept: 0.0,
        slope: 0.0,
    };
    let mut cases = 0;
    for (&f_lo, &f_hi) in bounds
        .iter()
        .flat_map(|a| bounds.iter().map(move |b| (a, b)))
    {
        for (&t_lo, &t_hi) in ends.iter().flat_map(|a| ends.iter().map(move |b| (a, b))) {
            if f_lo >= t_lo || f_hi >= t_hi {
                continue;
            }
            let mut st = LaneState::new();
            st.lo.set(2, segment(f_lo, t_lo));
            st.hi.set(2, segment(f_hi, t_hi));
            for mixed in [false, true] {
                if mixed {
                    st.bound_both::<true>(2);
                } else {
                    st.bound_both::<false>(2);
                }
                for &u in &us {
                    let m = u.abs();
                    let held = |from: f64, to: f64| m >= from && m < to;
                    let want = held(f_lo, t_lo) && (!mixed || held(f_hi, t_hi)) && u != 0.0;
                    let got = m >= st.both_from[2] && m < st.both_to[2];
                    assert_eq!(got, want, "u = {u:e}, lo [{f_lo:e}, {t_lo:e}), hi [{f_hi:e}, {t_hi:e}), mixed {mixed}");
                    cases += 1;
                }
            }
        }
    }
    assert!(cases > 10_000, "{cases}");
}

/// A backbone whose table has flat (slipping) stretches and a stretch on one line with
/// the same slope and intercept: its merged segments give every value of the unmerged
/// table bit for bit (at the knots, between them, on both sides of each, past the last,
/// and at ∞ and NaN), searched from every segment; and the flat stretches are merged.
#[test]
fn merged_segments_give_the_table_s_values() {
    let x = [0.0, 1.0e-3, 2.0e-3, 3.0e-3, 4.0e-3, 5.0e-3, 6.0e-3, 7.0e-3];
    let g = [0.0, 10.0e6, 20.0e6, 25.0e6, 25.0e6, 25.0e6, 25.0e6, 27.0e6];
    let b = PointBackbone::new(&x, &g);
    assert_eq!(b.samples.len(), 7);
    assert!(b.segments.len() <= 5, "{} segments", b.segments.len());
    let on_table = |u: f64| -> f64 {
        let s = b
            .samples
            .iter()
            .find(|s| u >= s[0] && u < s[1])
            .unwrap_or(&b.samples[b.samples.len() - 1]);
        s[2] + s[3] * u
    };
    let mut us: Vec<f64> = x
        .iter()
        .flat_map(|&k| [k, k.next_up(), k.next_down().max(0.0), k + 3.7e-4])
        .collect();
    us.extend([0.02, 1.0, f64::INFINITY, f64::NAN]);
    for &u in &us {
        for start in 0..b.segments.len() {
            let mut seg = start;
            let v = b.eval_from(u, &mut seg);
            assert_eq!(v.to_bits(), on_table(u).to_bits(), "u = {u}, from {start}");
        }
    }
}

/// `bracket_runs` is the grouping of the steps into maximal runs of one bracket (the
/// old step-by-step rule: a step extends the last run when its (lo, hi) is the run's):
/// runs of every length from 1, first and last steps alone, an empty history.
#[test]
fn bracket_runs_are_the_maximal_runs_of_one_bracket() {
    let tensions = [0.0, 1.0, 2.0, 3.0];
    let mut rng = Rng(11);
    let ts: Vec<TensionBracket> = (0..3000)
        .map(|i| {
            let level = if i % 97 < 3 {
                -1.0
            } else {
                3.4 * rng.uniform()
            };
            TensionBracket::locate(&tensions, if i % 5 == 0 { level } else { 1.5 })
        })
        .collect();
    for len in [0, 1, 2, 17, 3000] {
        let ts = &ts[..len];
        let mut want: Vec<BracketRun> = Vec::new();
        for (i, b) in ts.iter().enumerate() {
            match want.last_mut() {
                Some(r) if (r.lo, r.hi) == (b.lo, b.hi) => r.end = i + 1,
                _ => want.push(BracketRun {
                    start: i,
                    end: i + 1,
                    lo: b.lo,
                    hi: b.hi,
                }),
            }
        }
        let mut got = vec![want.first().copied().unwrap_or(BracketRun {
            start: 9,
            end: 9,
            lo: 9,
            hi: 9,
        })];
        bracket_runs(ts, &mut got);
        assert_eq!(got, want, "{len} steps");
    }
    assert!(
        ts.windows(2)
            .filter(|w| (w[0].lo, w[0].hi) != (w[1].lo, w[1].hi))
            .count()
            > 500
    );
}
