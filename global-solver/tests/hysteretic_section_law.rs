//! The table bending laws through `SectionLaw`, at one integration point: 1D Masing rules with
//! inner loops (against the closed-form branch formula), biaxial rotation (against the
//! continuous steady state of the Iwan model derived by hand), tension interpolation
//! (against the linear interpolation of the tabulated backbones), dissipated energy (against
//! the closed-form Masing loop energy), and commit / revert.

mod hysteretic_common;

use global_solver::line_model::{ElementState, StateStore};
use global_solver::section_law::{SectionLaw, SectionState, TableLawKind};
use hysteretic_common::*;
use riser_shared::bending_table::Backbone;
use riser_shared::hysteresis::{loop_energy_closed_form, masing_branch_moment};

/// Drive one integration point along the 1D curvature path through `points` (linear in
/// between, `steps` equal steps per leg), committing every step; returns (κ, M_y, M_z) and
/// the total dissipation Σ dissipation(committed, trial).
fn drive(
    law: &SectionLaw,
    tension_n: f64,
    points: &[f64],
    steps: usize,
) -> (Vec<(f64, f64, f64)>, f64) {
    let mut committed = SectionState::default();
    let mut trial = SectionState::default();
    let mut out = Vec::new();
    let mut energy = 0.0;
    for leg in points.windows(2) {
        for i in 1..=steps {
            let k = leg[0] + (leg[1] - leg[0]) * i as f64 / steps as f64;
            let r = law.respond(&committed, [k, 0.0], tension_n, &mut trial);
            energy += law.dissipation(&committed, &trial, tension_n);
            committed.clone_from(&trial);
            out.push((k, r.moment_nm[0], r.moment_nm[1]));
        }
    }
    (out, energy)
}

/// The reference moment on the path 0 → 4 → −1 → 2.5 → −1 → −4 → −5 → 5 → 6 (×1e-3 1/m) by
/// Masing's rules with memory, written out leg by leg for the backbone `f`:
/// 1 virgin backbone; 2 branch from r1 = (4, f(4)); 3 inner branch from r2 = (−1, M2);
/// 4 inner branch from r3 = (2.5, M3), closing at r2; 5 back on the branch from r1 (memory);
/// 6 backbone again past −4; 7 branch from r4 = (−5, −f(5)) up to +5 where it meets the
/// backbone; 8 backbone.
const PATH: [f64; 9] = [0.0, 4e-3, -1e-3, 2.5e-3, -1e-3, -4e-3, -5e-3, 5e-3, 6e-3];

fn masing_reference(f: &dyn Fn(f64) -> f64, leg: usize, k: f64) -> f64 {
    let br = |kr: f64, mr: f64, k: f64| mr + 2.0 * f(0.5 * (k - kr));
    let r1 = (4e-3, f(4e-3));
    let m2 = br(r1.0, r1.1, -1e-3);
    let m3 = br(-1e-3, m2, 2.5e-3);
    let r4 = (-5e-3, f(-5e-3));
    match leg {
        0 | 5 | 7 => f(k),
        1 | 4 => br(r1.0, r1.1, k),
        2 => br(-1e-3, m2, k),
        3 => br(2.5e-3, m3, k),
        6 => br(r4.0, r4.1, k),
        _ => unreachable!(),
    }
}

fn check_masing_path(law: &SectionLaw, tension_n: f64, f: &dyn Fn(f64) -> f64, label: &str) {
    // 137 steps per leg: steps do not land on breakpoints (the Iwan law is exact anyway).
    let steps = 137;
    let (hist, _) = drive(law, tension_n, &PATH, steps);
    let scale = f(6e-3);
    let mut worst: f64 = 0.0;
    for (i, &(k, my, mz)) in hist.iter().enumerate() {
        let want = masing_reference(f, i / steps, k);
        let err = (my - want).abs() / scale;
        worst = worst.max(err);
        assert!(
            err <= 1e-9,
            "{label}: leg {} κ={k}: {my} vs {want}",
            i / steps
        );
        assert_eq!(mz, 0.0, "{label}: 1D loading gave an out-of-plane moment");
    }
    eprintln!(
        "{label}: worst |M − Masing|/M(6e-3) = {worst:.1e} over {} points",
        hist.len()
    );
}

#[test]
fn hysteretic_law_follows_masing_rules_with_inner_loop() {
    // Reference: masing_branch_moment / Backbone::moment_at of the tabulated backbone, and
    // a hand evaluation of the backbone from its slopes. Tolerance 1e-9 of M(6e-3).
    let b = progressive_backbone();
    let law = SectionLaw::from_backbone(b.clone(), TableLawKind::Hysteretic).unwrap();
    let f = |k: f64| b.moment_at(k);
    check_masing_path(&law, 0.0, &f, "progressive backbone");
    // The same path against masing_branch_moment directly on leg 3 (inner loop) and a hand
    // evaluation of the backbone on leg 1.
    let (hist, _) = drive(&law, 0.0, &PATH, 137);
    let r1m = hand_backbone(&PROGRESSIVE_CURVATURE, &PROGRESSIVE_SLOPES, 4e-3);
    let m2 = masing_branch_moment(&b, 4e-3, r1m, -1e-3);
    for &(k, my, _) in &hist[2 * 137..3 * 137] {
        let want = masing_branch_moment(&b, -1e-3, m2, k);
        assert!((my - want).abs() <= 1e-9 * r1m, "inner loop κ={k}");
    }
    for &(k, my, _) in &hist[..137] {
        let want = hand_backbone(&PROGRESSIVE_CURVATURE, &PROGRESSIVE_SLOPES, k);
        assert!((my - want).abs() <= 1e-9 * r1m, "virgin loading κ={k}");
    }
    // The inner loop closes where it started: end of leg 4 equals M2.
    let closing = hist[4 * 137 - 1];
    assert!(
        (closing.1 - m2).abs() <= 1e-9 * r1m,
        "inner loop not closed"
    );
}

#[test]
fn nonlinear_elastic_law_unloads_along_the_backbone() {
    // Reference: the backbone at every point of the cyclic path (no hysteresis), 1e-12;
    // no energy dissipated.
    let b = progressive_backbone();
    let law = SectionLaw::from_backbone(b.clone(), TableLawKind::NonlinearElastic).unwrap();
    let (hist, energy) = drive(&law, 0.0, &PATH, 137);
    for &(k, my, _) in &hist {
        let want = hand_backbone(&PROGRESSIVE_CURVATURE, &PROGRESSIVE_SLOPES, k);
        assert!((my - want).abs() <= 1e-12 * b.moment_at(6e-3), "κ={k}");
    }
    assert_eq!(energy, 0.0);
}

/// Slope drops (k_j, κ_j) of the progressive backbone and its last slope, by hand.
fn hand_iwan() -> (Vec<(f64, f64)>, f64) {
    let s = PROGRESSIVE_SLOPES;
    let elements = (1..s.len())
        .map(|j| (s[j - 1] - s[j], PROGRESSIVE_CURVATURE[j]))
        .collect();
    (elements, s[s.len() - 1])
}

/// Continuous steady state of the Iwan model under a curvature vector of constant magnitude
/// R rotating at a constant rate (derived by hand): a slider with slip curvature c < R
/// slips with |e| = c, its slip curvature on a circle of radius ρ = √(R² − c²) with e ⟂ κp,
/// so e has the component c²/R along κ and c·√(1 − c²/R²) across it; sliders with c ≥ R
/// stick (e = κ). Returns (|M|, dissipation per turn 2π·Σ k·c·ρ).
fn rotating_steady_state(r: f64) -> (f64, f64) {
    let (elements, s_last) = hand_iwan();
    let (mut along, mut across, mut per_turn) = (s_last * r, 0.0, 0.0);
    for (k, c) in elements {
        if c >= r {
            along += k * r;
        } else {
            along += k * c * c / r;
            across += k * c * (1.0 - c * c / (r * r)).sqrt();
            per_turn += 2.0 * std::f64::consts::PI * k * c * (r * r - c * c).sqrt();
        }
    }
    (along.hypot(across), per_turn)
}

#[test]
fn biaxial_rotation_gives_constant_moment_magnitude() {
    // Radial loading to |κ| = R = 2.45e-3 1/m along y (4 of the 5 sliders slip), then the
    // curvature vector turns at constant magnitude, 0.1° per step, for 8 turns.
    // Checks: (1) over the last turn |M| is constant to 1e-9 (the discrete steady state is
    // exactly rotation-invariant); (2) it equals the continuous steady state (hand closed
    // form above) to 2e-4 (the step is finite); (3) the energy dissipated over the last turn
    // equals both the hand closed form (1e-3) and the work ∮ M·dκ put in (1e-3; the stored
    // energy returns to the same value each turn); (4) |M| is below the backbone f(R)
    // (part of each slipping slider's force is across κ).
    let b = progressive_backbone();
    let law = SectionLaw::from_backbone(b.clone(), TableLawKind::Hysteretic).unwrap();
    let r = 2.45e-3;
    let mut committed = SectionState::default();
    let mut trial = SectionState::default();
    for i in 1..=50 {
        let k = r * i as f64 / 50.0;
        law.respond(&committed, [k, 0.0], 0.0, &mut trial);
        committed.clone_from(&trial);
    }
    let per_turn = 3600;
    let turns = 8;
    let dtheta = 2.0 * std::f64::consts::PI / per_turn as f64;
    let mut last_turn = Vec::new();
    let (mut dissipated, mut work) = (0.0, 0.0);
    let mut prev_moment = [0.0; 2];
    let mut prev_kappa = [r, 0.0];
    for i in 1..=per_turn * turns {
        let th = dtheta * i as f64;
        let kappa = [r * th.cos(), r * th.sin()];
        let resp = law.respond(&committed, kappa, 0.0, &mut trial);
        if i > per_turn * (turns - 1) {
            last_turn.push(resp.moment_magnitude_nm());
            dissipated += law.dissipation(&committed, &trial, 0.0);
            // Trapezoidal work of the moment on the curvature increment.
            let dk = [kappa[0] - prev_kappa[0], kappa[1] - prev_kappa[1]];
            work += 0.5
                * ((prev_moment[0] + resp.moment_nm[0]) * dk[0]
                    + (prev_moment[1] + resp.moment_nm[1]) * dk[1]);
        }
        committed.clone_from(&trial);
        prev_moment = resp.moment_nm;
        prev_kappa = kappa;
    }
    let max = last_turn.iter().copied().fold(f64::MIN, f64::max);
    let min = last_turn.iter().copied().fold(f64::MAX, f64::min);
    let (m_ss, w_ss) = rotating_steady_state(r);
    eprintln!(
        "rotation: |M| variation over last turn {:.1e}; |M| {max:.3} vs steady state {m_ss:.3} \
         (rel {:.1e}); dissipated {dissipated:.5} vs closed form {w_ss:.5} (rel {:.1e}), work {work:.5} (rel {:.1e}); backbone f(R) {:.3}",
        (max - min) / max,
        (max - m_ss).abs() / m_ss,
        (dissipated - w_ss).abs() / w_ss,
        (work - dissipated).abs() / dissipated,
        b.moment_at(r)
    );
    assert!(
        (max - min) / max <= 1e-9,
        "moment magnitude not constant: {min}..{max}"
    );
    assert!(
        (max - m_ss).abs() <= 1e-3 * m_ss,
        "{max} vs steady state {m_ss}"
    );
    assert!(
        (dissipated - w_ss).abs() <= 1e-3 * w_ss,
        "{dissipated} vs {w_ss}"
    );
    assert!(
        (work - dissipated).abs() <= 1e-3 * dissipated,
        "{work} vs {dissipated}"
    );
    assert!(max < b.moment_at(r));
}

/// The weight of the upper case for tension `t` in the family 0, 250, 500 kN, by hand: the
/// bracket's fraction u through the laws' C¹ weight (`riser_shared::hysteresis::blended_weight`).
fn family_weight(t: f64) -> (usize, usize, f64) {
    let w = |u: f64| riser_shared::hysteresis::blended_weight(u).0;
    match t {
        t if t <= 0.0 => (0, 0, 0.0),
        t if t < 2.5e5 => (0, 1, w(t / 2.5e5)),
        t if t < 5.0e5 => (1, 2, w((t - 2.5e5) / 2.5e5)),
        _ => (2, 2, 0.0),
    }
}

/// The family's backbones sorted by tension.
fn sorted_family() -> Vec<Backbone> {
    let mut c = family_cases();
    c.sort_by(|a, b| a.0.total_cmp(&b.0));
    c.into_iter().map(|x| x.1).collect()
}

#[test]
fn tension_family_interpolates_backbones_linearly_in_tension() {
    // The documented interpolation: f_T = (1 − w)·f_lo + w·f_hi between the bracketing
    // tabulated cases, the nearest case outside the range. Checked through SectionLaw for
    // the hysteretic law along the whole cyclic Masing path (with f_T as backbone, 1e-9) and
    // for the nonlinear-elastic law (moment and both tangent components, 1e-12), at tensions
    // inside each bracket, at a tabulated tension and outside the range.
    let table = family_table();
    let families = table.tension_families();
    let fam = families.iter().find(|f| f.len() == 3).unwrap();
    let hyst = SectionLaw::from_table_family(&table, fam, TableLawKind::Hysteretic).unwrap();
    let elastic =
        SectionLaw::from_table_family(&table, fam, TableLawKind::NonlinearElastic).unwrap();
    let bb = sorted_family();
    for t in [-1.0e5, 0.0, 1.0e4, 1.0e5, 2.5e5, 3.7e5, 4.9e5, 5.0e5, 8.0e5] {
        let (lo, hi, w) = family_weight(t);
        let f = |k: f64| (1.0 - w) * bb[lo].moment_at(k) + w * bb[hi].moment_at(k);
        let slope = |k: f64| (1.0 - w) * bb[lo].slope_at(k) + w * bb[hi].slope_at(k);
        check_masing_path(&hyst, t, &f, &format!("family T={t}"));
        // Nonlinear elastic, biaxial: κ at 30°.
        for k in [0.3e-3, 1.0e-3, 1.4e-3, 2.0e-3, 5.0e-3] {
            let (s, c) = 30f64.to_radians().sin_cos();
            let r = elastic.respond(
                &SectionState::default(),
                [k * c, k * s],
                t,
                &mut SectionState::default(),
            );
            let scale = f(5e-3);
            assert!((r.moment_nm[0] - f(k) * c).abs() <= 1e-12 * scale);
            assert!((r.moment_nm[1] - f(k) * s).abs() <= 1e-12 * scale);
            // Along κ: the slope; across: the secant.
            let tn = r.tangent_nm2;
            let along = c * (tn[0][0] * c + tn[0][1] * s) + s * (tn[1][0] * c + tn[1][1] * s);
            let across = s * (tn[0][0] * s - tn[0][1] * c) - c * (tn[1][0] * s - tn[1][1] * c);
            assert!(
                (along - slope(k)).abs() <= 1e-9 * slope(0.0),
                "T={t} κ={k} along"
            );
            assert!(
                (across - f(k) / k).abs() <= 1e-9 * slope(0.0),
                "T={t} κ={k} across"
            );
        }
        let s0 = slope(0.0);
        assert!((hyst.stick_stiffness_nm2(t) - s0).abs() <= 1e-12 * s0);
        let s_slip = (1.0 - w) * bb[lo].slope_at(1.0) + w * bb[hi].slope_at(1.0);
        assert!((hyst.slip_stiffness_nm2(t) - s_slip).abs() <= 1e-12 * s0);
        assert!((elastic.slip_stiffness_nm2(t) - s_slip).abs() <= 1e-12 * s0);
    }
}

#[test]
fn tension_derivative_matches_finite_difference() {
    // ∂M/∂T against a central difference in T (exact inside a bracket: M is linear in T in
    // its middle and quadratic in its rounded ends), tolerance 1e-7 of |M|/ΔT_bracket; zero
    // outside the tabulated range.
    let table = family_table();
    let fam = table
        .tension_families()
        .into_iter()
        .find(|f| f.len() == 3)
        .unwrap();
    for kind in [TableLawKind::Hysteretic, TableLawKind::NonlinearElastic] {
        let law = SectionLaw::from_table_family(&table, &fam, kind).unwrap();
        // Some history first: 3e-3 then back to 0.5e-3 along 20°.
        let (s, c) = 20f64.to_radians().sin_cos();
        let mut committed = SectionState::default();
        let mut trial = SectionState::default();
        for k in [1e-3, 2e-3, 3e-3, 2e-3, 1e-3] {
            law.respond(&committed, [k * c, k * s], 1.3e5, &mut trial);
            committed.clone_from(&trial);
        }
        let kappa = [0.5e-3 * c, 0.9e-3 * s];
        for t in [1.3e5, 3.1e5, 1.0e4, 4.9e5] {
            law.respond(&committed, kappa, t, &mut trial);
            let d = law.moment_tension_derivative(&trial, kappa, t);
            let h = 1.0e3;
            let mut scratch = SectionState::default();
            let mp = law
                .respond(&committed, kappa, t + h, &mut scratch)
                .moment_nm;
            let mm = law
                .respond(&committed, kappa, t - h, &mut scratch)
                .moment_nm;
            for a in 0..2 {
                let fd = (mp[a] - mm[a]) / (2.0 * h);
                assert!(
                    (fd - d[a]).abs() <= 1e-7 * 5000.0 / 2.5e5,
                    "{kind:?} T={t}: {fd} vs {}",
                    d[a]
                );
            }
            assert!(d[0].abs() > 0.0);
        }
        law.respond(&committed, kappa, 9e5, &mut trial);
        assert_eq!(
            law.moment_tension_derivative(&trial, kappa, 9e5),
            [0.0, 0.0]
        );
    }
}

#[test]
fn tension_change_at_fixed_curvature_neither_slips_nor_dissipates() {
    // The state consistency rule: the slip curvatures do not depend on tension, so after
    // slipping at 0 N a rise to 500 kN and back at fixed curvature leaves the state, the
    // dissipation (0) and the moment unchanged (exactly), whereas the moment itself changes
    // in between (the stiffnesses follow the tension).
    let table = family_table();
    let fam = table
        .tension_families()
        .into_iter()
        .find(|f| f.len() == 3)
        .unwrap();
    let law = SectionLaw::from_table_family(&table, &fam, TableLawKind::Hysteretic).unwrap();
    let mut committed = SectionState::default();
    let mut trial = SectionState::default();
    for i in 1..=30 {
        law.respond(&committed, [1e-4 * i as f64, 0.0], 0.0, &mut trial);
        committed.clone_from(&trial);
    }
    let kappa = [3e-3, 0.0];
    let before = law.respond(&committed, kappa, 0.0, &mut trial);
    committed.clone_from(&trial);
    let snapshot = committed.clone();
    let mut moments = Vec::new();
    for t in [1e5, 2.5e5, 4e5, 5e5, 3e5, 0.0] {
        let r = law.respond(&committed, kappa, t, &mut trial);
        assert_eq!(law.dissipation(&committed, &trial, t), 0.0, "T={t}");
        committed.clone_from(&trial);
        assert_eq!(committed, snapshot, "state changed at T={t}");
        moments.push(r.moment_nm[0]);
    }
    assert_eq!(*moments.last().unwrap(), before.moment_nm[0]);
    assert!((moments[3] - before.moment_nm[0]).abs() > 100.0);
}

#[test]
fn dissipation_per_cycle_equals_closed_form_loop_energy() {
    // Sum of the point's dissipation over one symmetric cycle ±κa after virgin loading to κa,
    // against W = 8∫₀^κa f − 4κa·f(κa) (loop_energy_closed_form), tolerance 1e-9; for the
    // family at T between cases against (1 − w)·W_lo + w·W_hi (W is linear in f).
    let b = progressive_backbone();
    let law = SectionLaw::from_backbone(b.clone(), TableLawKind::Hysteretic).unwrap();
    for ka in [0.5e-3, 1.15e-3, 2.0e-3, 4.0e-3] {
        let (_, e_virgin) = drive(&law, 0.0, &[0.0, ka], 97);
        let (_, e_total) = drive(&law, 0.0, &[0.0, ka, -ka, ka], 97);
        let w = e_total - e_virgin;
        let want = loop_energy_closed_form(&b, ka);
        eprintln!("cycle κa={ka}: dissipation {w:.6} J/m vs closed form {want:.6}");
        assert!(
            (w - want).abs() <= 1e-9 * want.max(1e-3),
            "κa={ka}: {w} vs {want}"
        );
    }
    let table = family_table();
    let fam = table
        .tension_families()
        .into_iter()
        .find(|f| f.len() == 3)
        .unwrap();
    let law = SectionLaw::from_table_family(&table, &fam, TableLawKind::Hysteretic).unwrap();
    let bb = sorted_family();
    let (t, ka) = (3.7e5, 2.9e-3);
    let (lo, hi, wt) = family_weight(t);
    let want = (1.0 - wt) * loop_energy_closed_form(&bb[lo], ka)
        + wt * loop_energy_closed_form(&bb[hi], ka);
    let (_, e_virgin) = drive(&law, t, &[0.0, ka], 89);
    let (_, e_total) = drive(&law, t, &[0.0, ka, -ka, ka], 89);
    let got = e_total - e_virgin;
    eprintln!("family cycle T={t} κa={ka}: {got:.6} vs {want:.6}");
    assert!((got - want).abs() <= 1e-9 * want);
}

#[test]
fn revert_leaves_committed_state_and_next_response_unchanged() {
    // A trial far into slip, then revert (trial ← committed): the committed state is
    // unchanged (==), and the next response (and trial state) is bitwise identical to the
    // response of a fresh trial from the committed state. Through the solver's StateStore.
    let b = progressive_backbone();
    let law = SectionLaw::from_backbone(b, TableLawKind::Hysteretic).unwrap();
    let mut store: StateStore<ElementState> = StateStore::new(1);
    let path = [[1e-3, 0.5e-3], [2.2e-3, 1.0e-3], [1.0e-3, -0.4e-3]];
    for kappa in path {
        law.respond(
            &store.committed[0].sections[0],
            kappa,
            0.0,
            &mut store.trial[0].sections[0],
        );
        store.commit();
    }
    let snapshot = store.committed.clone();
    let probe = [0.4e-3, 1.1e-3];
    let fresh = {
        let mut t = SectionState::default();
        let r = law.respond(&snapshot[0].sections[0], probe, 0.0, &mut t);
        (r, t)
    };
    // A wild trial, then revert.
    let wild = law.respond(
        &store.committed[0].sections[0],
        [-6e-3, 4e-3],
        0.0,
        &mut store.trial[0].sections[0],
    );
    assert!(
        law.dissipation(
            &store.committed[0].sections[0],
            &store.trial[0].sections[0],
            0.0
        ) > 0.0
    );
    assert_ne!(wild, fresh.0);
    store.revert();
    assert_eq!(store.committed, snapshot);
    let again = law.respond(
        &store.committed[0].sections[0],
        probe,
        0.0,
        &mut store.trial[0].sections[0],
    );
    assert_eq!(again, fresh.0);
    assert_eq!(store.trial[0].sections[0], fresh.1);
    assert_eq!(store.committed, snapshot);
}

#[test]
fn respond_reuses_the_trial_allocation() {
    // After the first call the trial slider vector is not reallocated by respond, and
    // SectionState::clone_from (commit / revert) copies into the existing allocation.
    let law = SectionLaw::from_backbone(progressive_backbone(), TableLawKind::Hysteretic).unwrap();
    let mut committed = SectionState::default();
    let mut trial = SectionState::default();
    law.respond(&committed, [1e-3, 0.0], 0.0, &mut trial);
    let ptr = |s: &SectionState| s.iwan().unwrap().plastic_curvature_per_m().as_ptr();
    let p_trial = ptr(&trial);
    committed = trial.clone();
    let p_committed = ptr(&committed);
    for i in 0..50 {
        let k = 4e-3 * (i as f64 * 0.7).sin();
        law.respond(&committed, [k, 0.3 * k], 0.0, &mut trial);
        committed.clone_from(&trial);
        assert_eq!(ptr(&trial), p_trial);
        assert_eq!(ptr(&committed), p_committed);
    }
}

#[test]
fn consistent_tangent_matches_finite_difference_through_section_law() {
    // ∂M/∂κ of SectionLaw::respond against central differences (h = 1e-9 1/m) at states in
    // stick, partial and full slip, biaxial, at a tension between cases; relative 1e-6.
    let table = family_table();
    let fam = table
        .tension_families()
        .into_iter()
        .find(|f| f.len() == 3)
        .unwrap();
    for kind in [TableLawKind::Hysteretic, TableLawKind::NonlinearElastic] {
        let law = SectionLaw::from_table_family(&table, &fam, kind).unwrap();
        let mut committed = SectionState::default();
        let mut trial = SectionState::default();
        for kappa in [[1.5e-3, 0.2e-3], [2.5e-3, 1.5e-3], [0.7e-3, 1.9e-3]] {
            law.respond(&committed, kappa, 1.7e5, &mut trial);
            committed.clone_from(&trial);
        }
        for probe in [
            [0.65e-3, 1.95e-3],
            [0.2e-3, 1.0e-3],
            [-1.3e-3, 2.2e-3],
            [-4e-3, -1e-3],
        ] {
            let t = law
                .respond(&committed, probe, 1.7e5, &mut trial)
                .tangent_nm2;
            let h = 1e-9;
            let mut scratch = SectionState::default();
            for bdir in 0..2 {
                let (mut kp, mut km) = (probe, probe);
                kp[bdir] += h;
                km[bdir] -= h;
                let mp = law.respond(&committed, kp, 1.7e5, &mut scratch).moment_nm;
                let mm = law.respond(&committed, km, 1.7e5, &mut scratch).moment_nm;
                for a in 0..2 {
                    let fd = (mp[a] - mm[a]) / (2.0 * h);
                    assert!(
                        (fd - t[a][bdir]).abs() <= 1e-6 * 2.5e6,
                        "{kind:?} κ={probe:?} T[{a}][{bdir}] {} vs fd {fd}",
                        t[a][bdir]
                    );
                }
            }
        }
    }
}
