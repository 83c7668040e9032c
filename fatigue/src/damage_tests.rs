use super::*;
use crate::input::{CaseSpec, LayerAnalysis};
use crate::miner::DamageRule;
use crate::sn_curve::{MeanStressCorrection, SnCurve, SnSegment};
use crate::synthetic::{table, SyntheticLayer};
use crate::wire_stress::dominant_bending_plane_deg;
use crate::wire_stress::LayerStressFamily;
use std::path::PathBuf;

const LOG_A: f64 = 12.0;
const M: f64 = 3.0;

fn layer() -> SyntheticLayer {
    SyntheticLayer::tensile("tensile", 35.0, 0.10)
}

fn analysis(points: usize) -> FatigueAnalysis {
    let t = table(&[layer()], &[0.0, 1.0e6], 19);
    FatigueAnalysis {
        table_path: PathBuf::from("synthetic"),
        arc_length_ranges_m: Some(vec![[0.0, 15.0]]),
        points_around_circumference: points,
        layers: vec![LayerAnalysis {
            family: LayerStressFamily::from_table(&t, "tensile", 0.0, 0.0).unwrap(),
            rule: DamageRule {
                curve: SnCurve::one_slope(
                    "t",
                    SnSegment {
                        log10_a_mpa: LOG_A,
                        m: M,
                    },
                ),
                mean_stress_correction: MeanStressCorrection::None,
                ultimate_tensile_strength_pa: f64::INFINITY,
                stress_concentration_factor: 1.0,
            },
        }],
        design_life_years: 20.0,
        safety_factor: 10.0,
        cases: vec![CaseSpec {
            name: "a".into(),
            model: PathBuf::from("m.json"),
            occurrence: Occurrence::HoursPerYear(1000.0),
            run_dir: None,
        }],
    }
}

/// Nodes at 0, 10, 20 m; node i bends in plane 1 with amplitude ka·(1 + i) for `periods`
/// periods of 10 s at dt = 0.1 s (100 samples per period), starting and ending at κ = 0.
fn record(ka: f64, periods: usize, tension: f64) -> FatigueRecord {
    let mut r = FatigueRecord::new(vec![0.0, 10.0, 20.0]);
    let steps = periods * 100;
    for s in 0..=steps {
        let ph = (2.0 * std::f64::consts::PI * s as f64 / 100.0).sin();
        let k1: Vec<f64> = (0..3).map(|i| ka * (1.0 + i as f64) * ph).collect();
        r.push_step(0.1 * s as f64, &[tension; 3], &k1, &[0.0; 3]);
    }
    r
}

#[test]
fn constant_amplitude_stick_cycle_gives_n_over_capital_n_at_the_worst_corner() {
    // Stick (κa = 5 % of full slip): at φ = 0 the wire stress is the stick closed form
    // (E·cos²α·R + n + t)·κ at corner (+,+), so each cycle has range R = 2·(s + n + t)·κa.
    // The record starts and ends at κ = 0 with P whole periods: ASTM counts P − ½ cycles of R
    // and two half cycles of R/2 (rainflow test). Damage by hand: ((P − ½)/N(R) + 1/N(R/2)),
    // then × (1000 h/yr)/(duration). Tolerance 1e-6 relative (f32 storage of κ).
    let l = layer();
    let s = l.stick_slope_pa_m();
    let a = 35f64.to_radians();
    let n = 0.5 * l.young_modulus_pa * l.wire_thickness_m * a.cos() * a.cos();
    let t = 0.5 * l.young_modulus_pa * l.wire_width_m * a.sin() * a.cos();
    let ka = 0.05 * l.friction_limit_pa(0.0) / s;
    let periods = 60;
    let rec = record(ka, periods, 0.0);
    let an = analysis(16);
    let cases = [CaseHistory {
        name: "a",
        occurrence: Occurrence::HoursPerYear(1000.0),
        record: &rec,
    }];
    let res = compute_with_threads(&an, &cases, 1).unwrap();
    // Nodes 0 and 10 m are in [0, 15]: 2 × 16 points.
    assert_eq!(res.points.len(), 32);
    let p = &res.points[0];
    assert_eq!((p.arc_length_m, p.psi_deg, p.corner), (0.0, 0.0, 0));
    let ka32 = (ka as f32) as f64;
    let range = 2.0 * (s + n + t) * ka32;
    let big_n = |r: f64| 10f64.powf(LOG_A - M * (r / 1e6).log10());
    let d = (periods as f64 - 0.5) / big_n(range) + 1.0 / big_n(0.5 * range);
    let want = d * 1000.0 * 3600.0 / rec.duration_s();
    eprintln!(
        "constant amplitude: damage/yr {:.6e} vs hand {want:.6e}",
        p.damage_per_year
    );
    assert!(
        (p.damage_per_year / want - 1.0).abs() < 1e-6,
        "{} vs {want}",
        p.damage_per_year
    );
    assert!((p.max_range_pa / range - 1.0).abs() < 1e-6);
    assert!((p.life_years * want - 1.0).abs() < 1e-6);
    // The hot spot of the layer is at the node with twice the amplitude (10 m), φ = 0 or 180.
    let h = &res.hot_spots[0];
    assert_eq!(h.arc_length_m, 10.0);
    assert!(h.psi_deg == 0.0 || h.psi_deg == 180.0);
    assert!((h.utilisation - h.damage_per_year * 200.0).abs() <= 1e-12 * h.utilisation);
    // The histogram holds every counted cycle, weighted per year: P − ½ + 2·½ = P + ½ cycles.
    let cycles: f64 = h.range_histogram.iter().map(|b| b.cycles_per_year).sum();
    let want_cycles = (periods as f64 + 0.5) * 1000.0 * 3600.0 / rec.duration_s();
    assert!((cycles / want_cycles - 1.0).abs() < 1e-12);
}

#[test]
fn case_shares_governing_case_and_thread_count_invariance() {
    // The same history in two cases, the second occurring twice as often: shares 1/3, 2/3,
    // the second governs, and the annual damage is 3× that of the first alone. With slip
    // (κa = 3× full slip), tension between cases, and rotated plane in the third node.
    let l = layer();
    let ka = 3.0 * l.friction_limit_pa(0.4e6) / l.stick_slope_pa_m();
    let rec = record(ka, 20, 0.4e6);
    let mut an = analysis(8);
    an.arc_length_ranges_m = None;
    let one = [CaseHistory {
        name: "a",
        occurrence: Occurrence::HoursPerYear(1000.0),
        record: &rec,
    }];
    let two = [
        CaseHistory {
            name: "a",
            occurrence: Occurrence::HoursPerYear(1000.0),
            record: &rec,
        },
        CaseHistory {
            name: "b",
            occurrence: Occurrence::HoursPerYear(2000.0),
            record: &rec,
        },
    ];
    let r1 = compute_with_threads(&an, &one, 1).unwrap();
    let r2 = compute_with_threads(&an, &two, 1).unwrap();
    for (p1, p2) in r1.points.iter().zip(&r2.points) {
        assert!(
            (p2.damage_per_year - 3.0 * p1.damage_per_year).abs() <= 1e-12 * p2.damage_per_year
        );
    }
    let h = &r2.hot_spots[0];
    assert_eq!(h.governing_case, "b");
    assert!(
        (h.case_share[0].share - 1.0 / 3.0).abs() < 1e-12
            && (h.case_share[1].share - 2.0 / 3.0).abs() < 1e-12
    );
    // Bit-identical whatever the thread count.
    let r3 = compute_with_threads(&an, &two, 3).unwrap();
    assert_eq!(r2, r3);
}

#[test]
fn records_that_cannot_be_combined_are_refused() {
    let an = analysis(8);
    let a = record(1e-4, 2, 0.0);
    let mut b = record(1e-4, 2, 0.0);
    b.arc_length_m[2] = 21.0;
    let cases = [
        CaseHistory {
            name: "a",
            occurrence: Occurrence::Probability(0.1),
            record: &a,
        },
        CaseHistory {
            name: "b",
            occurrence: Occurrence::Probability(0.1),
            record: &b,
        },
    ];
    assert!(matches!(
        compute(&an, &cases),
        Err(DamageError::NodesDiffer { .. })
    ));
    assert!(matches!(compute(&an, &[]), Err(DamageError::NoCases)));
    let mut nan = record(1e-4, 2, 0.0);
    nan.curvature_2_per_m[1][7] = f32::NAN;
    let bad = [CaseHistory {
        name: "n",
        occurrence: Occurrence::Probability(0.1),
        record: &nan,
    }];
    let msg = compute(&an, &bad).unwrap_err().to_string();
    assert!(
        msg.contains("curvature_2_per_m at node 1 (s = 10 m), step 7"),
        "{msg}"
    );
    let mut far = analysis(8);
    far.arc_length_ranges_m = Some(vec![[50.0, 60.0]]);
    assert!(matches!(
        compute(&far, &cases[..1]),
        Err(DamageError::NoLocations)
    ));
}

#[test]
fn mirror_pairs_share_a_path_and_match_separate_runs() {
    // Points φ and φ + 180° of the (antisymmetric) synthetic table are detected as mirrors;
    // running them paired (one Masing path, friction negated) gives the damage and ranges of
    // running each alone, to 1e-9 relative (round-off of cos/sin of φ + 180°).
    let l = layer();
    let ka = 2.0 * l.friction_limit_pa(0.4e6) / l.stick_slope_pa_m();
    let mut rec = record(ka, 20, 0.4e6);
    // Add an out-of-plane component so that no corner is trivially symmetric.
    for (i, v) in rec.curvature_2_per_m[0].iter_mut().enumerate() {
        *v = (0.3 * ka * (0.037 * i as f64).sin()) as f32;
    }
    let an = analysis(8);
    let fam = &an.layers[0].family;
    let plane = dominant_bending_plane_deg(&rec.curvature_1_per_m[0], &rec.curvature_2_per_m[0]);
    let models: Vec<PointStressModel> = point_angles_deg(8)
        .iter()
        .map(|&phi| PointStressModel::new(fam, phi, plane))
        .collect();
    assert!(models[4].is_mirror_of(&models[0]) && models[6].is_mirror_of(&models[2]));
    assert!(!models[1].is_mirror_of(&models[0]));
    let brackets = tension_brackets(fam, &rec.tension_n[0]);
    let rule = &an.layers[0].rule;
    let paired = run_points(&models, rule, &rec, 0, &brackets, |_, _, _| {});
    for (p, m) in models.iter().enumerate() {
        let alone = run_points(
            std::slice::from_ref(m),
            rule,
            &rec,
            0,
            &brackets,
            |_, _, _| {},
        );
        for k in 0..4 {
            let (a, b) = (paired[p].damage[k], alone[0].damage[k]);
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1e-300),
                "point {p} corner {k}: {a} vs {b}"
            );
            let (a, b) = (paired[p].max_range[k], alone[0].max_range[k]);
            assert!(
                (a - b).abs() <= 1e-9 * b,
                "point {p} corner {k}: {a} vs {b}"
            );
        }
    }
}

/// `tension_brackets` (which reuses the previous step's interior bracket when the tension is
/// still in it) gives `TensionBracket::locate` of every step bit for bit: a random walk over
/// the whole tabulated range and beyond (both clamped ends), steps exactly on each tabulated
/// tension, and NaN.
#[test]
fn tension_brackets_are_locate_of_every_step() {
    let t = table(&[layer()], &[0.0, 0.3e6, 0.5e6, 1.0e6], 19);
    let family = LayerStressFamily::from_table(&t, "tensile", 0.0, 0.0).unwrap();
    let mut lcg = crate::synthetic::Lcg(9);
    let mut x = 0.4e6f64;
    let mut history: Vec<f32> = (0..20_000)
        .map(|_| {
            x += (lcg.uniform() - 0.5) * 0.05e6;
            x = x.clamp(-0.2e6, 1.2e6);
            x as f32
        })
        .collect();
    for (i, v) in [
        0.0f32,
        0.3e6,
        0.5e6,
        1.0e6,
        f32::NAN,
        0.3e6,
        0.31e6,
        0.0,
        0.1e6,
    ]
    .into_iter()
    .enumerate()
    {
        history[1000 + 2 * i] = v;
        history[5000 + i] = v;
    }
    let got = tension_brackets(&family, &history);
    assert_eq!(got.len(), history.len());
    let (mut interior, mut clamped) = (0, 0);
    for (g, &t) in got.iter().zip(&history) {
        let want = TensionBracket::locate(&family.tensions_n, t as f64);
        assert_eq!(
            (g.lo, g.hi, g.w.to_bits()),
            (want.lo, want.hi, want.w.to_bits()),
            "tension {t}"
        );
        interior += usize::from(want.hi == want.lo + 1);
        clamped += usize::from(want.hi == want.lo);
    }
    assert!(interior > 1000 && clamped > 100, "{interior} {clamped}");
}
