//! Issue 18: the dynamic step's iteration matrix `K + c_d·C + c_m·M` is the derivative of
//! its residual, every term included (elements, consistent mass, objective damping, Morison
//! drag and added mass, seabed contact and friction): the matrix times the step's first
//! Newton correction δ against the central difference of the residual along δ,
//! `D(ε) = [r(x ⊕ εδ) − r(x ⊕ −εδ)]/2ε`, the closest of ε = 0.2 … 0.005. (A missing or
//! wrong term leaves a gap independent of ε; the difference's truncation falls as ε², its
//! round-off, ≈ 1.5·10⁻⁵ N of residual on these lines, grows as 1/ε, and a seabed contact
//! interval that changes within ±εδ makes the larger ε's kinked.) So the residual left
//! after a step's first correction (1–10⁴× the tolerance on the touchdown riser's whipping
//! steps) is the response's own nonlinearity, not a missing tangent term: the step's
//! iterations are at Newton's floor for its predictor (BENCHMARKS.md, session 18).

use super::residual_only_tests::free_hang_with_morison;
use super::step_correction_tests::analysis as touchdown_riser;
use super::DynamicProblem;
use crate::fem::assembly::Assembly;
use crate::fem::evaluation::Want;
use crate::solve::dynamics::setup::{dynamic_problem, loop_settings};
use crate::solve::statics::newton::{correction, solve};
use crate::solve::statics::NewtonSystem;

/// Largest free entries `(force N, moment N·m)` of `v`.
fn largest(v: &[f64], held: &[bool]) -> (f64, f64) {
    v.iter()
        .zip(held)
        .enumerate()
        .filter(|(_, (_, &h))| !h)
        .fold((0.0f64, 0.0f64), |(f, m), (i, (x, _))| {
            if i % 6 < 3 {
                (f.max(x.abs()), m)
            } else {
                (f, m.max(x.abs()))
            }
        })
}

/// At the predicted `config` of a step: the largest free entries of `K·δ`, and the smallest
/// over ε of the largest free entries of `K·δ − D(ε)` (module documentation), for the
/// Newton correction `K·δ = −r`.
fn derivative_along_correction(
    p: &mut DynamicProblem<'_>,
    config: &crate::fem::configuration::Configuration,
    work: &mut Assembly,
) -> [(f64, f64); 2] {
    const STEPS: [f64; 6] = [0.2, 0.1, 0.05, 0.02, 0.01, 0.005];
    let held = p.constrained().to_vec();
    p.evaluate_for(config, work, Want::Tangent);
    let mut delta = vec![0.0; held.len()];
    // (Newton's own correction: the held rows become identity rows, which `largest` skips.)
    correction(p, work, &held, &mut delta).expect("regular");
    let k_delta = work.tangent.multiply(&delta);
    let mut along = |scale: f64| {
        let mut x = config.clone();
        x.apply(&delta, scale);
        p.evaluate_for(&x, work, Want::Residual);
        work.residual.clone()
    };
    let mut gap = (f64::INFINITY, f64::INFINITY);
    for e in STEPS {
        let (plus, minus) = (along(e), along(-e));
        let difference: Vec<f64> = (0..delta.len())
            .map(|i| k_delta[i] - (plus[i] - minus[i]) / (2.0 * e))
            .collect();
        let (f, m) = largest(&difference, &held);
        gap = (gap.0.min(f), gap.1.min(m));
    }
    [largest(&k_delta, &held), gap]
}

/// Step `analysis` `steps` times; at every step in `checked` the iteration matrix along the
/// first Newton correction matches the residual's central difference within `1e-4` of the
/// largest entry of `K·δ`, forces and moments each.
fn assert_consistent(analysis: &crate::Analysis, steps: usize, checked: &[usize]) {
    let statics = crate::solve::statics::run_statics(analysis, |_| {});
    assert!(statics.converged(), "statics: {:?}", statics.failure);
    let d = analysis.model.dynamics.as_ref().expect("dynamics");
    let start = statics.stages.last().expect("stages").configuration.clone();
    let mut p = dynamic_problem(analysis, d, &statics, &start);
    let settings = loop_settings(d).newton;
    let mut work = Assembly::new(&statics.line);
    let mut state = p.initial_state(&start, 0.0, &mut work);
    let mut config = start.clone();
    for step in 1..=steps {
        p.begin_step(&state, d.time_step_s, &mut config);
        if checked.contains(&step) {
            let [(kf, km), (gf, gm)] = derivative_along_correction(&mut p, &config, &mut work);
            assert!(kf > 0.0 && km > 0.0, "step {step}: no correction");
            assert!(
                gf <= 1e-4 * kf && gm <= 1e-4 * km,
                "step {step}: |K·δ − ∂r/∂δ| {gf:.3e} N {gm:.3e} N·m against |K·δ| \
                 {kf:.3e} N {km:.3e} N·m"
            );
        }
        solve(&mut p, &mut config, &settings, &mut work)
            .unwrap_or_else(|e| panic!("step {step}: {e}"));
        state = p.finish_step(&config);
    }
}

/// The touchdown riser of `bench/touchdown_500m.py` on 100 elements of 5 m (seabed normal
/// contact, Morison drag and added mass, consistent mass): in the ramp (2 s, 6 s) and in the
/// whipping touchdown zone (15 s; when written, gaps 3.9e-3 N and 3.8e-3 N·m at ε = 0.005
/// against 4.5e3 N and 1.7e4 N·m, 0.08–10 N at the larger ε).
#[test]
fn touchdown_iteration_matrix_is_the_residuals_derivative() {
    assert_consistent(&touchdown_riser(100), 150, &[20, 60, 150]);
}

/// The shipped linear free hang (`free-hang-120m.json`: laid on a flat seabed with axial and
/// lateral friction, end B lifted and moved, 2 % Rayleigh damping, 1 m heave of end B) on 2 m
/// elements with Morison drag (normal and axial) and added mass: at 0.5 s, 1.5 s and 3 s (when written, gaps 1.1e-4–2.9e-4 N and 4e-8–8e-8 N·m against 4–21 N and
/// 0.26–1.7 N·m, the round-off's at ε = 0.2–0.1).
#[test]
fn free_hang_iteration_matrix_is_the_residuals_derivative() {
    assert_consistent(
        &free_hang_with_morison("free-hang-120m.json"),
        30,
        &[5, 15, 30],
    );
}
