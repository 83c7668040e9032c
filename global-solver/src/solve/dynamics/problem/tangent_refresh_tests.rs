//! Issue 18: the iteration matrix refreshed element by element after a step's first one
//! ([`crate::fem::tangent_refresh`]) reaches the steps of the full tangent within the
//! displacement tolerance, with most of the step's tangent evaluations refreshed instead of
//! computed in full and about as many Newton iterations.
//!
//! Model: [`super::residual_only_tests::analysis`] — the shipped hysteretic free hang on 2 m
//! elements with Morison drag and added mass, seabed contact with friction and objective
//! damping (every term of the iteration matrix that a refresh leaves stale).

use super::observed_system::step_side_by_side;
use super::residual_only_tests::{analysis, static_start};
use crate::input::NewtonSettings;
use crate::solve::dynamics::setup::{dynamic_problem, loop_settings};

/// 30 steps (3 s) side by side with and without the refresh: every step's end positions
/// within the displacement tolerance (1e-5 m) of each other; at least 0.6 of the step's
/// later tangent evaluations refreshed, with less than half the elements recomputed; at
/// most 1.1 times the Newton iterations (when written: 39 refreshed and 30 full tangent
/// evaluations against 67 full, 69 against 67 iterations, 11 % of the elements recomputed
/// per refresh).
#[test]
fn refreshed_iteration_matrices_reach_the_full_tangents_steps() {
    let analysis = analysis();
    let (statics, config) = static_start(&analysis);
    let d = analysis.model.dynamics.as_ref().expect("dynamics");
    let settings: NewtonSettings = loop_settings(d).newton;
    let mut problems = [
        dynamic_problem(&analysis, d, &statics, &config),
        dynamic_problem(&analysis, d, &statics, &config),
    ];
    assert!(problems[0].tangent_refresh, "on for a hysteretic law");
    problems[1].tangent_refresh = false;
    let run = step_side_by_side(
        &mut problems,
        (&config, d.time_step_s, 30),
        &settings,
        |_, _| {},
    );
    let (largest_gap, iterations) = (run.largest_gap_m, run.iterations);
    let [with, without] = problems.each_ref().map(|p| p.evaluation_counts());
    assert!(largest_gap <= 1e-5, "steps apart by {largest_gap:e} m");
    assert_eq!(without.with_refreshed_tangent, 0);
    let later = with.with_tangent + with.with_refreshed_tangent - 30;
    assert!(
        with.with_refreshed_tangent as f64 >= 0.6 * later as f64,
        "{} refreshed of {later} later tangent evaluations",
        with.with_refreshed_tangent
    );
    let fraction = with.refreshed_element_fraction();
    assert!(fraction > 0.0 && fraction < 0.5, "{fraction}");
    assert!(
        iterations[0] as f64 <= 1.1 * iterations[1] as f64,
        "iterations with the refresh {} without {}",
        iterations[0],
        iterations[1]
    );
}
