//! Tension–bending coupling from a free energy (issue 12 §3), at the element level with a
//! hysteretic tension family (two backbones, the second 1.6 × stiffer, at T = 0 and 2e5 N):
//! - the co-rotational element's tangent is the central finite difference of its force, in a
//!   partly slipped state at a tension inside the bracket;
//! - a closed (ū, κ) cycle without slip does no work (the old law, without the ∂Ψ_b/∂T term
//!   in the axial force, does: shown as the contrast);
//! - a cycle with slip at fixed tension dissipates the Masing loop area; one with slip and a
//!   varying tension dissipates ≥ 0, equal to the sliders' friction work.

mod hysteretic_common;

use global_solver::element::{
    element_response, exp_map, local_response, ElementNodes, LocalProperties,
};
use global_solver::section_law::{BackboneFamily, SectionLaw, SectionState, TableLawKind};
use hysteretic_common::progressive_backbone;
use nalgebra::{SVector, Vector3};
use riser_shared::hysteresis::masing::loop_energy_closed_form;

const L0: f64 = 2.0;
const EA: f64 = 1e7;

fn family() -> BackboneFamily {
    let a = progressive_backbone();
    let mut b = a.clone();
    b.moment_nm.iter_mut().for_each(|m| *m *= 1.6);
    BackboneFamily::from_cases(vec![(0.0, a), (2e5, b)]).unwrap()
}

fn props() -> LocalProperties {
    LocalProperties {
        length_m: L0,
        ea_n: EA,
        gj_nm2: 4e5,
        law: SectionLaw::from_family(family(), TableLawKind::Hysteretic).unwrap(),
        stiffener: None,
    }
}

type States = [SectionState; 2];

#[test]
fn element_tangent_matches_finite_difference_with_a_hysteretic_tension_family() {
    let p = props();
    let q = exp_map(&Vector3::new(0.3, -0.8, 1.1));
    // ū = 0.02 m: T = 1e5 N (the linear middle of the bracket); ū = 1e-3 m: T = 5e3 N (its
    // rounded lower end, where ∂²Ψ/∂T² ≠ 0); end rotations up to 2.5e-3 rad: κ up to ≈ 3e-3
    // 1/m (partial slip).
    for stretch in [0.02, 1e-3] {
        let n = ElementNodes {
            x1: Vector3::new(0.1, 0.2, -0.1),
            x2: Vector3::new(0.1, 0.2, -0.1) + q * Vector3::new(L0 + stretch, 0.0, 0.0),
            triad1: q * exp_map(&Vector3::new(4e-4, 1.2e-3, -2.0e-3)),
            triad2: q * exp_map(&Vector3::new(-3e-4, -1.5e-3, 2.5e-3)),
        };
        let committed: States = Default::default();
        let resp = |n: &ElementNodes| {
            let mut trial: States = Default::default();
            element_response(n, &p, &committed, &mut trial)
        };
        let r = resp(&n);
        let mut t: States = Default::default();
        element_response(&n, &p, &committed, &mut t);
        let slipped = t
            .iter()
            .flat_map(|s| s.iwan().unwrap().plastic_curvature_per_m().iter())
            .filter(|k| k[0] != 0.0 || k[1] != 0.0)
            .count();
        assert!(slipped > 0, "the state must be partly slipped");
        let scale = r.tangent.amax();
        let h = 1e-8;
        let mut worst = 0.0f64;
        for k in 0..12 {
            let pert = |s: f64| {
                let mut m = n;
                let mut v = Vector3::zeros();
                v[k % 3] = s;
                match k / 3 {
                    0 => m.x1 += v,
                    1 => m.triad1 = exp_map(&v) * m.triad1,
                    2 => m.x2 += v,
                    _ => m.triad2 = exp_map(&v) * m.triad2,
                }
                m
            };
            let fd = (resp(&pert(h)).force - resp(&pert(-h)).force) / (2.0 * h);
            worst = worst.max((fd - r.tangent.column(k)).amax());
        }
        println!("element FD tangent, hysteretic tension family, ū = {stretch} m, {slipped} sliders slipped: error {worst:.2e} of {scale:.2e}");
        assert!(worst < 1e-6 * scale, "{worst:e} vs {scale:e}");
    }
    let committed: States = Default::default();
    // Without slip the local tangent is symmetric (the Hessian of Ψ).
    let mut d = SVector::<f64, 7>::zeros();
    d[0] = 0.02;
    d[2] = -2e-4;
    d[5] = 3e-4;
    let mut trial: States = Default::default();
    let lr = local_response(&p, &d, &committed, &mut trial);
    let asym = (lr.tangent - lr.tangent.transpose()).amax() / lr.tangent.amax();
    println!("local tangent without slip: asymmetry {asym:.1e}");
    assert!(asym < 1e-12, "{asym:e}");
}

/// Work ∮ f·dd of the local element along `path(φ)`, φ ∈ [0, 2π·cycles], committing the
/// history at every step; also the work of the axial force without its energy term, and the
/// summed slider dissipation. Returns (per cycle, last cycle): (work, old work, dissipation).
fn cycle_work(path: impl Fn(f64) -> SVector<f64, 7>, cycles: usize) -> (f64, f64, f64) {
    let p = props();
    let steps = 4000 * cycles;
    let mut committed: States = Default::default();
    let mut prev = path(0.0);
    let mut f_prev = {
        let mut t: States = Default::default();
        local_response(&p, &prev, &committed, &mut t).force
    };
    let (mut w, mut w_old, mut diss) = (0.0, 0.0, 0.0);
    for i in 1..=steps {
        let phi = std::f64::consts::TAU * cycles as f64 * i as f64 / steps as f64;
        let d = path(phi);
        let mut trial: States = Default::default();
        let r = local_response(&p, &d, &committed, &mut trial);
        let last_cycle = i > steps - 4000;
        if last_cycle {
            let dd = d - prev;
            let fm = (r.force + f_prev) * 0.5;
            w += fm.dot(&dd);
            // The old axial force EA·ū/l₀.
            let n_old = EA * 0.5 * (d[0] + prev[0]) / L0;
            w_old += fm.dot(&dd) - (fm[0] - n_old) * dd[0];
            for g in 0..2 {
                diss += 0.5 * L0 * p.law.dissipation(&committed[g], &trial[g], EA * d[0] / L0);
            }
        }
        committed = trial;
        prev = d;
        f_prev = r.force;
    }
    (w, w_old, diss)
}

/// Uniform curvature κ_y = 2θ/l₀ (θ̄₁ = −θ, θ̄₂ = θ about local y) and elongation ū.
fn state(u: f64, kappa: f64) -> SVector<f64, 7> {
    let mut d = SVector::<f64, 7>::zeros();
    d[0] = u;
    d[2] = -kappa * L0 / 2.0;
    d[5] = kappa * L0 / 2.0;
    d
}

#[test]
fn closed_tension_curvature_cycle_without_slip_does_no_work() {
    // T from 5e4 to 1.5e5 N and κ within ±0.5e-3 (first slip at 0.6e-3), out of phase.
    let path = |phi: f64| state(0.02 + 0.01 * phi.cos(), 0.25e-3 + 0.25e-3 * phi.sin());
    let (w, w_old, diss) = cycle_work(path, 1);
    // Energy scale: the bending energy ½·k·κ²·l₀ at the largest curvature and stiffness.
    let scale = 0.5 * 2.5e6 * 1.6 * 0.5e-3f64.powi(2) * L0;
    println!("closed cycle without slip: work {w:.3e} J, old law {w_old:.3e} J, dissipation {diss:.1e} J (energy scale {scale:.3e} J)");
    assert_eq!(diss, 0.0);
    assert!(w.abs() < 1e-6 * scale, "{w:e}");
    assert!(w_old.abs() > 1e-2 * scale, "the contrast: {w_old:e}");
    // Across the lowest tabulated tension: T from −1e4 to 3e4 N (below the range, through
    // T = 0 and the rounded end of the bracket), κ within ±0.5e-3.
    let path = |phi: f64| state(0.002 + 0.004 * phi.cos(), 0.25e-3 + 0.25e-3 * phi.sin());
    let (w, _, diss) = cycle_work(path, 1);
    println!("closed cycle without slip through T = 0: work {w:.3e} J, dissipation {diss:.1e} J");
    assert_eq!(diss, 0.0);
    assert!(w.abs() < 1e-6 * scale, "{w:e}");
}

#[test]
fn slip_cycles_dissipate_the_masing_loop_area_and_never_generate_energy() {
    let amplitude = 2.2e-3;
    // Fixed tension T = 1e5 N (ū = 0.02 m), second cycle (steady Masing loop).
    let (w, _, diss) = cycle_work(|phi| state(0.02, amplitude * phi.sin()), 2);
    let at_t = family().backbone_at(1e5);
    let masing = loop_energy_closed_form(&at_t, amplitude) * L0;
    println!("slip cycle at T = 1e5 N: work {w:.6e} J, slider dissipation {diss:.6e} J, Masing loop area {masing:.6e} J");
    assert!((w / masing - 1.0).abs() < 1e-3, "{w} vs {masing}");
    assert!((diss / masing - 1.0).abs() < 1e-6, "{diss} vs {masing}");
    // Slip with the tension cycling in phase and out of phase: work = dissipation ≥ 0.
    for lag in [0.0, 1.0, 2.5] {
        let (w, _, diss) = cycle_work(
            |phi| state(0.02 + 0.01 * (phi + lag).sin(), amplitude * phi.sin()),
            2,
        );
        println!("slip cycle with tension lag {lag} rad: work {w:.6e} J, dissipation {diss:.6e} J");
        assert!(diss > 0.0 && w > 0.0);
        assert!((w / diss - 1.0).abs() < 1e-3, "lag {lag}: {w} vs {diss}");
    }
}
