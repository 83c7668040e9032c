//! Tests of the Masing path of one wire point.

use super::*;
use riser_shared::bending_table::Backbone;
use riser_shared::hysteresis::masing_branch_moment;

fn single() -> TensionBracket {
    TensionBracket {
        lo: 0,
        hi: 0,
        w: 0.0,
    }
}

/// A softening backbone (stress in Pa against curvature in 1/m).
fn shared_backbone() -> Backbone {
    Backbone {
        curvature_per_m: vec![0.0, 0.01, 0.02, 0.04],
        moment_nm: vec![0.0, 100.0e6, 150.0e6, 170.0e6],
    }
}

#[test]
fn branches_and_memory_rule_match_the_shared_masing_formula() {
    // Path 0 → 0.05 (virgin) → −0.01 → 0.03 → −0.01 → −0.06. Independent reference:
    // riser_shared's closed-form branch M_r + 2 f((κ − κ_r)/2) (THEORY.md §1) on the
    // branch the memory rule says the point is on. Tolerance 1e-9 relative (round-off).
    let sb = shared_backbone();
    let b = [PointBackbone::new(&sb.curvature_per_m, &sb.moment_nm)];
    let mut p = MasingPath::new(1);
    let t = single();
    let mut at = |x: f64| p.advance(&b, x, &t);
    let f = |k: f64| sb.moment_at(k);
    let close = |a: f64, e: f64| assert!((a - e).abs() <= 1e-9 * e.abs().max(1e6), "{a} vs {e}");
    for i in 1..=50 {
        let x = 0.001 * i as f64;
        close(at(x), f(x)); // virgin
    }
    let s1 = f(0.05);
    for i in 1..=60 {
        let x = 0.05 - 0.001 * i as f64; // down to −0.01
        close(at(x), masing_branch_moment(&sb, 0.05, s1, x));
    }
    let s2 = masing_branch_moment(&sb, 0.05, s1, -0.01);
    for i in 1..=40 {
        let x = -0.01 + 0.001 * i as f64; // up to 0.03
        close(at(x), masing_branch_moment(&sb, -0.01, s2, x));
    }
    let s3 = masing_branch_moment(&sb, -0.01, s2, 0.03);
    for i in 1..=40 {
        let x = 0.03 - 0.001 * i as f64; // back to −0.01: inner loop closes there
        close(at(x), masing_branch_moment(&sb, 0.03, s3, x));
    }
    // Beyond −0.01 the path is again the branch from 0.05 (memory rule) …
    for i in 1..=40 {
        let x = -0.01 - 0.001 * i as f64; // to −0.05
        close(at(x), masing_branch_moment(&sb, 0.05, s1, x));
    }
    // … which rejoins the virgin curve at −0.05 and follows it beyond.
    for i in 1..=10 {
        let x = -0.05 - 0.001 * i as f64;
        close(at(x), f(x));
    }
}

#[test]
fn closed_symmetric_cycle_has_range_twice_the_backbone_at_half_the_range() {
    // After a virgin load to +κa, cycles between ±κa: range 2·g(Δκ/2) = 2·g(κa).
    let sb = shared_backbone();
    let b = [PointBackbone::new(&sb.curvature_per_m, &sb.moment_nm)];
    for ka in [0.005, 0.015, 0.03, 0.08] {
        let mut p = MasingPath::new(1);
        let mut hi = f64::NEG_INFINITY;
        let mut lo = f64::INFINITY;
        for i in 0..=4000 {
            let x = ka * (2.0 * std::f64::consts::PI * i as f64 / 400.0).sin();
            let s = p.advance(&b, x, &single());
            if i > 400 {
                hi = hi.max(s);
                lo = lo.min(s);
            }
        }
        let want = 2.0 * sb.moment_at(ka);
        assert!(
            ((hi - lo) - want).abs() <= 1e-9 * want,
            "κa={ka}: {} vs {want}",
            hi - lo
        );
        assert!(p.depth() <= 2);
    }
}

/// `advance_slice` gives the friction stress of `advance` step by step, bit for bit, and
/// leaves the same memory: a random walk with reversals, nested loops closing, returns
/// to the virgin curve, repeated samples (zero steps), three backbones and brackets that
/// change from step to step, fed in slices of uneven lengths.
#[test]
fn advance_slice_is_advance_step_by_step() {
    let k = [0.0, 0.01, 0.02, 0.04];
    let bs = [
        PointBackbone::new(&k, &[0.0, 100.0e6, 150.0e6, 170.0e6]),
        PointBackbone::new(&k, &[0.0, 100.0e6, 180.0e6, 230.0e6]),
        PointBackbone::new(&k, &[0.0, 120.0e6, 200.0e6, 260.0e6]),
    ];
    let tensions = [0.0, 1.0, 2.0];
    let mut lcg = crate::synthetic::Lcg(11);
    let mut rnd = || lcg.uniform();
    let (mut xs, mut ts) = (Vec::new(), Vec::new());
    let mut x = 0.0;
    for i in 0..20_000 {
        if i % 5 != 0 {
            x += (rnd() - 0.5) * 0.01 + 0.004 * (i as f64 * 0.01).sin();
        }
        xs.push(x);
        ts.push(TensionBracket::locate(&tensions, 2.4 * rnd() - 0.2));
    }
    let mut one = MasingPath::new(3);
    let want: Vec<f64> = xs
        .iter()
        .zip(&ts)
        .map(|(&x, t)| one.advance(&bs, x, t))
        .collect();
    let mut sliced = MasingPath::new(3);
    let mut got = vec![0.0; xs.len()];
    let (mut at, mut len) = (0, 1);
    while at < xs.len() {
        let end = (at + len).min(xs.len());
        sliced.advance_slice(&bs, &xs[at..end], &ts[at..end], &mut got[at..end]);
        (at, len) = (end, len % 89 + 7);
    }
    assert!(one.depth() >= 2);
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g.to_bits(), w.to_bits(), "step {i}: {g} vs {w}");
    }
    assert_eq!(sliced, one);
}

#[test]
fn tension_mix_is_the_path_on_the_mixed_backbone() {
    // Two cases; at w = 0.3 the stress must equal the path on 0.7·g0 + 0.3·g1 exactly
    // (Masing's sum is linear in the backbone), here checked along a random walk.
    let k = [0.0, 0.01, 0.02, 0.04];
    let g0 = [0.0, 100.0e6, 150.0e6, 170.0e6];
    let g1 = [0.0, 100.0e6, 180.0e6, 230.0e6];
    let gm: Vec<f64> = g0.iter().zip(&g1).map(|(a, b)| 0.7 * a + 0.3 * b).collect();
    let two = [PointBackbone::new(&k, &g0), PointBackbone::new(&k, &g1)];
    let mixed = [PointBackbone::new(&k, &gm)];
    let (mut p2, mut p1) = (MasingPath::new(2), MasingPath::new(1));
    let t = TensionBracket {
        lo: 0,
        hi: 1,
        w: 0.3,
    };
    let mut lcg = crate::synthetic::Lcg(7);
    let mut x = 0.0;
    for _ in 0..5000 {
        x += (lcg.uniform() - 0.5) * 0.01;
        let a = p2.advance(&two, x, &t);
        let b = p1.advance(&mixed, x, &single());
        assert!((a - b).abs() <= 1e-6, "{a} vs {b}");
    }
}
