//! Issue 18: the second-order (chord-length) correction of Newton steps
//! ([`DynamicProblem::correct_step_chord_lengths`]) and the error-estimate convergence test
//! change where Newton goes, not where it ends: on the 500 m touchdown riser of
//! `bench/touchdown_500m.py` (200 elements of 2.5 m, Δt 0.1 s, 20 s, the top moving 2 m in x
//! and z at 10 s after a 10 s ramp: the touchdown zone whips from ≈ 14 s), runs with and
//! without the correction end at the state of a reference run without it and with tolerances
//! 100× tighter, within the default tolerances' reach (positions 1e-4 m, 1e-6 of the top
//! tension); and the correction saves iterations. Chord steps and probes: the last three tests.

use super::observed_system::step_side_by_side;
use super::{DynamicProblem, StepState};
use crate::fem::assembly::Assembly;
use crate::solve::dynamics::integrator::{run, RunStatistics};
use crate::solve::dynamics::setup::{dynamic_problem, loop_settings};
use crate::solve::statics::NewtonSystem;
use std::path::Path;

/// The benchmark riser of `bench/touchdown_500m.py` on `elements` elements.
pub(super) fn analysis(elements: usize) -> crate::Analysis {
    let length = 500.0;
    let model = serde_json::json!({
        "title": "touchdown riser",
        "environment": {
            "gravity_m_per_s2": 9.80665, "water_density_kg_per_m3": 1025.0,
            "water_depth_m": 300.0,
            "seabed": {"shape": {"kind": "flat"}, "normal_stiffness_n_per_m3": 1.0e5},
        },
        "line_types": [{
            "name": "riser", "mass_kg_per_m": 150.0, "outer_diameter_m": 0.3,
            "inner_diameter_m": 0.0, "contents_density_kg_per_m3": 0.0,
            "ea_n": 5.0e8, "gj_nm2": 1.0e4, "bending": {"linear": {"ei_nm2": 1.0e4}},
            "hydrodynamics": {"cd_normal": 1.2, "cd_axial": 0.0, "ca_normal": 1.0},
        }],
        "lines": [{
            "name": "riser",
            "end_a": {"position_m": [0.0, 0.0, -300.0], "condition": "pinned"},
            "end_b": {"position_m": [350.0, 0.0, 0.0], "condition": "pinned"},
            "sections": [{"line_type": "riser", "length_m": length,
                          "segment_length_m": length / elements as f64}],
            "initial_shape": "catenary",
        }],
        "stages": [{"name": "weight and buoyancy", "increments": "auto"}],
        "dynamics": {
            "duration_s": 20.0, "time_step_s": 0.1, "scheme": "generalised_alpha",
            "rho_infinity": 0.4, "ramp_s": 10.0,
            "end_motions": [{"end": "B", "harmonic": [
                {"dof": "x", "amplitude_m": 2.0, "period_s": 10.0},
                {"dof": "z", "amplitude_m": 2.0, "period_s": 10.0},
            ]}],
        },
    });
    let model = serde_json::from_value(model).expect("model");
    crate::resolve(model, Path::new("touchdown.json")).expect("valid model")
}

/// Run the dynamics with the correction on or off and the time step's tolerances scaled
/// by `tighten`: the statistics, the end state and the top tension at the end.
fn run_with(
    a: &crate::Analysis,
    correction: bool,
    tighten: f64,
) -> (RunStatistics, StepState, f64) {
    let statics = crate::solve::statics::run_statics(a, |_| {});
    assert!(statics.converged(), "statics: {:?}", statics.failure);
    let d = a.model.dynamics.as_ref().expect("dynamics");
    let config = statics.stages.last().expect("stages").configuration.clone();
    let mut problem: DynamicProblem<'_> = dynamic_problem(a, d, &statics, &config);
    problem.step_correction = correction;
    let mut settings = loop_settings(d);
    let n = &mut settings.newton;
    n.relative_tolerance *= tighten;
    n.force_tolerance_n = n.force_tolerance_n.map(|t| t * tighten);
    n.moment_tolerance_nm = n.moment_tolerance_nm.map(|t| t * tighten);
    n.displacement_tolerance_m *= tighten;
    n.rotation_tolerance_rad *= tighten;
    let mut work = Assembly::new(&statics.line);
    let start = problem.initial_state(&config, 0.0, &mut work);
    let (stats, end, result) = run(&mut problem, start, &settings, &mut [], |_| {});
    result.expect("the dynamics converge");
    problem.evaluate_for(
        &end.config,
        &mut work,
        crate::fem::evaluation::Want::Residual,
    );
    let top = work.sections.last().expect("elements").effective_tension_n;
    (stats, end, top)
}

#[test]
fn step_correction_saves_iterations_and_ends_at_the_same_state() {
    let a = analysis(200);
    let (with, end_with, top_with) = run_with(&a, true, 1.0);
    let (without, end_without, top_without) = run_with(&a, false, 1.0);
    let (_, reference, top_reference) = run_with(&a, false, 0.01);
    let largest_gap = |s: &StepState| {
        s.config
            .positions
            .iter()
            .zip(&reference.config.positions)
            .map(|(x, r)| (x - r).norm())
            .fold(0.0, f64::max)
    };
    for (name, end, top) in [
        ("with", &end_with, top_with),
        ("without", &end_without, top_without),
    ] {
        let gap = largest_gap(end);
        let tension = (top - top_reference).abs() / top_reference.abs();
        assert!(
            gap <= 1e-4,
            "{name}: positions {gap:e} m from the reference"
        );
        assert!(
            tension <= 1e-6,
            "{name}: top tension {tension:e} from the reference"
        );
    }
    assert_eq!(with.steps, without.steps);
    assert!(
        (with.newton_iterations as f64) < 0.95 * without.newton_iterations as f64,
        "iterations with {} without {}",
        with.newton_iterations,
        without.newton_iterations
    );
}

/// The riser above stepped `steps` times side by side with and without chord steps and
/// probes ([`super::observed_system::Observed::chord_steps`]): the largest distance between
/// the two runs' end positions over the steps (m), and the tangent evaluations of each run.
fn side_by_side(steps: usize) -> (f64, [u64; 2]) {
    let a = analysis(200);
    let statics = crate::solve::statics::run_statics(&a, |_| {});
    assert!(statics.converged(), "statics: {:?}", statics.failure);
    let d = a.model.dynamics.as_ref().expect("dynamics");
    let config = statics.stages.last().expect("stages").configuration.clone();
    let settings = loop_settings(d).newton;
    let mut problems = [
        dynamic_problem(&a, d, &statics, &config),
        dynamic_problem(&a, d, &statics, &config),
    ];
    let run = step_side_by_side(
        &mut problems,
        (&config, d.time_step_s, steps),
        &settings,
        |k, system| system.chord_steps = k == 0,
    );
    (run.largest_gap_m, run.tangents)
}

/// The riser above stepped `steps` times with and without chord steps and probes
/// ([`side_by_side`]): every step's end positions within 1e-5 m (the displacement tolerance)
/// of each other, and the tangent evaluations with them at most `fraction` of those without.
fn assert_fewer_tangents(steps: usize, fraction: f64) {
    let (largest_gap, tangents) = side_by_side(steps);
    assert!(largest_gap <= 1e-5, "steps apart by {largest_gap:e} m");
    assert!(
        (tangents[0] as f64) <= fraction * tangents[1] as f64,
        "tangent evaluations with chord steps and probes {} without {}",
        tangents[0],
        tangents[1]
    );
}

/// Chord steps (a solve with the kept factorisation after an iterate evaluated without its
/// tangent that did not end the iterations) and probes save tangent evaluations and change
/// no converged step beyond the tolerances: 150 steps (15 s, into the whipping) of the
/// riser above, stepped side by side with and without them; ≤ 0.95 of the tangents
/// (184 against 332 when written).
#[test]
fn chord_steps_save_tangents_and_keep_the_steps() {
    assert_fewer_tangents(150, 0.95);
}

/// Probes ([`crate::solve::statics::newton`]): in the ramp (the first 10 s) a calm step's
/// first correction (≈ 2e-4 m, 20× the displacement tolerance) lands within the tolerances,
/// which the simplified Newton correction tells without a second tangent: with probes and
/// chord steps ≤ 0.85 of the tangents without (110 against 205 when written).
#[test]
fn probes_take_one_tangent_per_calm_step() {
    assert_fewer_tangents(100, 0.85);
}

/// Chord steps in the whipping touchdown zone (15–20 s): a chord step solved with the
/// tangent of an earlier iterate is projected onto the chord lengths that tangent's axial
/// springs balanced ([`DynamicProblem::correct_step_chord_lengths`] along the factorised
/// chords); without that, the chords' turn Δφ since that tangent left ≈ EA/l·Δφ·|δ| of axial
/// residual and the probed steps needed their tangent after all (BENCHMARKS.md, sessions
/// 12–13). Over the whole 20 s with probes and chord steps ≤ 0.66 of the tangents without
/// (268 against 461 when written; 328, and the test failing, with the chord steps projected
/// along the chords of their own start instead).
#[test]
fn chord_steps_pay_in_the_whipping_touchdown_zone() {
    assert_fewer_tangents(200, 0.66);
}
