//! Energy of the hysteretic bending law in a cyclic dynamic run.
//!
//! The seed pure-vibration cantilever (`data/models/pure-vibration.json`: 6 m of the seed
//! 7-inch riser, clamped, weightless, 24 elements, a 1 kN / 10 s vertical tip force ramped in
//! over 20 s, 60 s at Δt = 0.02 s) with the seed table's backbone at 10 MPa bore pressure and
//! zero tension (`data/tables/seed-7in.json`, 28 Iwan sliders; one case, so the slider
//! stiffnesses do not depend on tension and the Iwan free energy
//! Ψ = ½·S·|κ|² + Σⱼ ½·kⱼ·|κ − κpⱼ|² is a function of the state alone). The clamp curvature
//! cycles at ≈ 70 κ_cr (full slip), the Gauss points further out at every level of partial
//! slip, down to stick near the tip.
//!
//! Three independent measures of the bending energy, all summed over the elements' Gauss
//! points with their weights w_g·l₀:
//! - D: the dissipation the law reports, `section_law::element_dissipation_j` between the
//!   committed states of consecutive converged steps (slider friction work Σ kⱼκⱼ|Δκpⱼ|);
//! - W: the bending work ∫ M·dκ from each Gauss point's recorded (κ, M) history by the
//!   trapezoid rule — over whole steady cycles the sum of the points' loop areas;
//! - the mechanical energy balance of the whole beam: the work of the tip force minus the
//!   change of kinetic, axial, torsional and stored bending (Ψ) energy.
//!
//! Checks: over the last three forcing cycles (30–60 s, steady state) the loop areas equal
//! the dissipation within 1 % (the change of Ψ over the window is reported: it closes the
//! loops); over the whole run from the virgin state W = D + Ψ(end) within 0.1 %; with Newmark
//! average acceleration (no numerical dissipation for a linear system) the external work
//! balance gives the dissipation within 0.1 %. Measured: 2.0e-4, 2.8e-5 and 1.1e-5.

use global_solver::dynamics::{
    dynamic_problem, loop_settings, run, DynamicProblem, StepObserver, StepView,
};
use global_solver::element::GAUSS_XI;
use global_solver::input::Model;
use global_solver::line_model::{Assembly, ElementState, GAUSS_POINTS};
use global_solver::section_law::{element_dissipation_j, SectionLaw, SectionState};
use global_solver::statics::run_statics;
use riser_shared::output::OutputError;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

const LENGTH_M: f64 = 6.0;
const FORCE_N: f64 = 1000.0;
const PERIOD_S: f64 = 10.0;
const RAMP_S: f64 = 20.0;
const DURATION_S: f64 = 60.0;

fn repo_file(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(relative)
}

/// The seed table reduced to its (10 MPa, 0 N) case.
fn one_case_seed_table() -> Value {
    let text = std::fs::read_to_string(repo_file("data/tables/seed-7in.json")).unwrap();
    let mut t: Value = serde_json::from_str(&text).unwrap();
    let cases = t["cases"].as_array().unwrap().clone();
    let case = cases
        .into_iter()
        .find(|c| {
            c["internal_pressure_pa"].as_f64() == Some(1.0e7)
                && c["effective_tension_n"].as_f64() == Some(0.0)
        })
        .expect("the seed table has a 10 MPa, 0 N case");
    t["cases"] = json!([case]);
    t
}

/// The pure-vibration model with the one-case hysteretic table and the given scheme block.
fn model(scheme: Value) -> Model {
    let path = repo_file("data/models/pure-vibration.json");
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    v["line_types"][0]["bending"] =
        json!({"table": {"inline": one_case_seed_table(), "mode": "hysteretic"}});
    assert_eq!(v["lines"][0]["sections"][0]["length_m"], json!(LENGTH_M));
    let d = &mut v["dynamics"];
    assert_eq!(d["duration_s"], json!(DURATION_S));
    assert_eq!(d["ramp_s"], json!(RAMP_S));
    assert_eq!(d["harmonic_loads"][0]["amplitude_n"], json!(FORCE_N));
    assert_eq!(d["harmonic_loads"][0]["period_s"], json!(PERIOD_S));
    for k in ["scheme", "rho_infinity"] {
        d.as_object_mut().unwrap().remove(k);
    }
    for (k, x) in scheme.as_object().unwrap() {
        d[k] = x.clone();
    }
    let m: Model = serde_json::from_value(v).unwrap();
    let violations = global_solver::input::validate(&m);
    assert!(violations.is_empty(), "{:?}", violations.as_slice());
    m
}

/// The tip force, N (z component): the documented ramp ½(1 − cos πt/ramp) times the sine.
fn tip_force_n(t: f64) -> f64 {
    let r = if t < RAMP_S {
        0.5 * (1.0 - (std::f64::consts::PI * t / RAMP_S).cos())
    } else {
        1.0
    };
    r * FORCE_N * (std::f64::consts::TAU * t / PERIOD_S).sin()
}

/// Iwan free energy per unit length at curvature `k` with slider state `s`, J/m.
fn free_energy(law: &SectionLaw, s: &SectionState, k: [f64; 2], tension_n: f64) -> f64 {
    let SectionLaw::Hysteretic(h) = law else {
        panic!("hysteretic law expected")
    };
    let kj = h.iwan.element_stiffnesses_nm2(tension_n);
    let elastic = h.iwan.initial_stiffness_nm2(tension_n) - kj.iter().sum::<f64>();
    let mut psi = 0.5 * elastic * (k[0] * k[0] + k[1] * k[1]);
    let zero = vec![[0.0; 2]; kj.len()];
    let plastic = s.iwan().map_or(&zero[..], |i| i.plastic_curvature_per_m());
    for (k_j, p) in kj.iter().zip(plastic) {
        let e = [k[0] - p[0], k[1] - p[1]];
        psi += 0.5 * k_j * (e[0] * e[0] + e[1] * e[1]);
    }
    psi
}

/// Cumulative energies at one converged step, J.
#[derive(Debug, Clone, Copy, Default)]
struct Energies {
    time_s: f64,
    /// Σ w·l₀·∫M·dκ (trapezoid on the recorded Gauss-point histories).
    bending_work: f64,
    /// Σ w·l₀·dissipation reported by the law.
    dissipation: f64,
    /// Σ w·l₀·Ψ (current).
    stored_bending: f64,
    /// Axial and torsional strain energy (current).
    axial_torsion: f64,
    kinetic: f64,
    /// Work of the tip force (cumulative, trapezoid).
    external_work: f64,
}

/// Records [`Energies`] at every step.
struct EnergyRecorder {
    history: Vec<Energies>,
    /// Previous Gauss-point (κ, M), per element and point.
    previous_gauss: Vec<[([f64; 2], [f64; 2]); GAUSS_POINTS]>,
    previous_state: Vec<ElementState>,
    previous_tip: (f64, f64),
    /// Largest clamp curvature magnitude seen, 1/m.
    max_clamp_curvature: f64,
}

impl StepObserver for EnergyRecorder {
    fn on_step(&mut self, p: &DynamicProblem<'_>, v: &StepView<'_>) -> Result<(), OutputError> {
        let line = p.statics.line;
        let states = &p.statics.state.elements.committed;
        let mut e = self.history.last().copied().unwrap_or_default();
        e.time_s = v.state.time_s;
        e.stored_bending = 0.0;
        e.axial_torsion = 0.0;
        let first = self.history.is_empty();
        for (i, (el, sf)) in line.elements.iter().zip(&v.assembly.sections).enumerate() {
            let props = &el.local;
            let l0 = props.length_m;
            let t = sf.effective_tension_n;
            e.axial_torsion += t * t * l0 / (2.0 * props.ea_n)
                + sf.torque_nm * sf.torque_nm * l0 / (2.0 * props.gj_nm2);
            let mut gauss = [([0.0; 2], [0.0; 2]); GAUSS_POINTS];
            for (g, xi) in GAUSS_XI.iter().enumerate() {
                // The section forces are linear in ξ through the Gauss-point values.
                let at = |v: &[[f64; 2]; 3]| {
                    [
                        v[0][0] + xi * (v[2][0] - v[0][0]),
                        v[0][1] + xi * (v[2][1] - v[0][1]),
                    ]
                };
                let (k, m) = (at(&sf.curvature_per_m), at(&sf.moment_nm));
                gauss[g] = (k, m);
                e.stored_bending +=
                    0.5 * l0 * free_energy(&props.law, &states[i].sections[g], k, t);
                if !first {
                    let (k0, m0) = self.previous_gauss[i][g];
                    e.bending_work += 0.5
                        * l0
                        * (0.5 * (m0[0] + m[0]) * (k[0] - k0[0])
                            + 0.5 * (m0[1] + m[1]) * (k[1] - k0[1]));
                }
            }
            if !first {
                e.dissipation += element_dissipation_j(
                    &props.law,
                    l0,
                    &self.previous_state[i].sections,
                    &states[i].sections,
                    t,
                );
            }
            if first {
                self.previous_gauss.push(gauss);
            } else {
                self.previous_gauss[i] = gauss;
            }
        }
        if clamp_curvature(v) > self.max_clamp_curvature {
            self.max_clamp_curvature = clamp_curvature(v);
        }
        self.previous_state.clone_from(states);
        let tip = line.node_count() - 1;
        let z = v.state.config.positions[tip].z;
        let f = tip_force_n(v.state.time_s);
        if !first {
            let (z0, f0) = self.previous_tip;
            e.external_work += 0.5 * (f0 + f) * (z - z0);
        }
        self.previous_tip = (z, f);
        e.kinetic = p.kinetic_energy_j(&v.state.velocity);
        self.history.push(e);
        Ok(())
    }
}

/// Curvature magnitude at the clamp end of the first element, 1/m.
fn clamp_curvature(v: &StepView<'_>) -> f64 {
    let k = v.assembly.sections[0].curvature_per_m[0];
    k[0].hypot(k[1])
}

/// Run `model` and return the energy history and the largest clamp curvature.
fn energies(model: &Model) -> (Vec<Energies>, f64) {
    let a = resolved(model);
    let st = run_statics(&a, |_| {});
    assert!(st.converged(), "{:?}", st.failure);
    let config = st.stages.last().unwrap().configuration.clone();
    let d = model.dynamics.as_ref().unwrap();
    let mut problem = dynamic_problem(&a, d, &st, &config);
    let mut work = Assembly::new(&st.line);
    let start = problem.initial_state(&config, 0.0, &mut work);
    let mut rec = EnergyRecorder {
        history: Vec::new(),
        previous_gauss: Vec::new(),
        previous_state: Vec::new(),
        previous_tip: (0.0, 0.0),
        max_clamp_curvature: 0.0,
    };
    let (stats, _, result) = run(
        &mut problem,
        start,
        &loop_settings(d),
        &mut [&mut rec],
        |_| {},
    );
    result.unwrap();
    assert!((stats.simulated_time_s - DURATION_S).abs() < 1e-9);
    (rec.history, rec.max_clamp_curvature)
}

/// The recorded energies at the step closest to `t`.
fn at(h: &[Energies], t: f64) -> Energies {
    *h.iter()
        .min_by(|a, b| (a.time_s - t).abs().total_cmp(&(b.time_s - t).abs()))
        .unwrap()
}

#[test]
fn loop_areas_equal_the_dissipation_in_a_cyclic_run() {
    let m = model(json!({"scheme": "generalised_alpha", "rho_infinity": 0.9}));
    let (h, max_clamp) = energies(&m);
    let kappa_cr = 6.835e-4;
    assert!(
        max_clamp > 20.0 * kappa_cr,
        "the clamp must cycle well beyond slip: {max_clamp}"
    );
    // Whole run from the virgin state: W = D + Ψ(end) (Ψ(0) = 0: straight, unslipped).
    let end = *h.last().unwrap();
    let closure = end.bending_work - end.stored_bending;
    let whole_err = (closure - end.dissipation).abs() / end.dissipation;
    // Steady window of three forcing cycles: Σ loop areas against the dissipation.
    let (a, b) = (at(&h, 30.0), at(&h, 60.0));
    let loops = b.bending_work - a.bending_work;
    let dissipated = b.dissipation - a.dissipation;
    let stored_change = b.stored_bending - a.stored_bending;
    let window_err = (loops - dissipated).abs() / dissipated;
    println!(
        "hysteretic pure vibration: max clamp curvature {max_clamp:.4e} 1/m ({:.0} κ_cr); whole \
         run W = {:.3} J, D = {:.3} J, Ψ(end) = {:.3} J, |W − Ψ − D|/D = {whole_err:.2e}; \
         30–60 s: Σ loop areas {loops:.3} J, dissipation {dissipated:.3} J ({:.3} J per \
         cycle), ΔΨ {stored_change:.3e} J, |loops − D|/D = {window_err:.2e}",
        max_clamp / kappa_cr,
        end.bending_work,
        end.dissipation,
        end.stored_bending,
        dissipated / 3.0,
    );
    assert!(dissipated > 0.0);
    assert!(whole_err < 1e-3, "{whole_err}");
    assert!(window_err < 1e-2, "{window_err}");
}

#[test]
fn external_work_balance_gives_the_bending_dissipation() {
    // Newmark average acceleration: no numerical dissipation of a linear system, so the
    // work of the tip force goes into kinetic, elastic and stored bending energy and the
    // hysteresis. Δt = 0.01 s keeps the energy error of the nonlinear (slipping) steps small.
    let mut m = model(json!({"scheme": "newmark"}));
    m.dynamics.as_mut().unwrap().time_step_s = 0.01;
    let (h, _) = energies(&m);
    let end = *h.last().unwrap();
    let stored = end.kinetic + end.axial_torsion + end.stored_bending;
    let balance = end.external_work - stored;
    let err = (balance - end.dissipation).abs() / end.dissipation;
    println!(
        "Newmark energy balance over 60 s: external work {:.3} J, kinetic {:.3} J, axial + \
         torsion {:.3e} J, stored bending {:.3} J, → dissipated {balance:.3} J; law's \
         dissipation {:.3} J; relative difference {err:.2e}",
        end.external_work, end.kinetic, end.axial_torsion, end.stored_bending, end.dissipation
    );
    assert!(err < 1e-3, "{err}");
}

/// The resolved analysis of a model built in code (table and series paths relative to the
/// working directory).
fn resolved(m: &Model) -> global_solver::Analysis {
    global_solver::resolve(m.clone(), std::path::Path::new("")).expect("model resolves")
}
