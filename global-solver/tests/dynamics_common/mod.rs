//! Helpers of the dynamics tests: run a model's statics then its dynamics through the
//! library, recording what a closure extracts at every step.
#![allow(dead_code)] // shared by several test binaries, each of which uses only some helpers

use global_solver::dynamics::{
    dynamic_problem, loop_settings, run, DynamicProblem, RunError, RunStatistics, StepObserver,
    StepState, StepView,
};
use global_solver::input::Model;
use global_solver::line_model::{Assembly, Configuration};
use global_solver::statics::{run_statics, StaticsOutcome};
use global_solver::Analysis;
use riser_shared::output::OutputError;

/// Calls a closure at every step.
pub struct Recorder<F: FnMut(&DynamicProblem<'_>, &StepView<'_>)>(pub F);

impl<F: FnMut(&DynamicProblem<'_>, &StepView<'_>)> StepObserver for Recorder<F> {
    fn on_step(&mut self, p: &DynamicProblem<'_>, v: &StepView<'_>) -> Result<(), OutputError> {
        (self.0)(p, v);
        Ok(())
    }
}

/// The flexible pendulum of the energy tests: a rod (D 0.05 m, EA 1e7 N, EI = GJ = 1e4 N·m²)
/// of `length_m` and `mass_kg_per_m` in air, fixed at the origin and lying along +x, free at
/// its tip, 40 elements; statics weightless (one stage), so the dynamics can release it under
/// gravity. `statics_tolerance` (m and rad) sets the static solve's correction tolerances;
/// `dynamics` is the model's `dynamics` block.
pub fn pendulum_model(
    length_m: f64,
    mass_kg_per_m: f64,
    statics_tolerance: f64,
    dynamics: serde_json::Value,
) -> Model {
    model(serde_json::json!({
        "environment": {"water_density_kg_per_m3": 0.0},
        "line_types": [{"name": "rod", "mass_kg_per_m": mass_kg_per_m, "outer_diameter_m": 0.05,
            "ea_n": 1.0e7, "gj_nm2": 1.0e4, "bending": {"linear": {"ei_nm2": 1.0e4}}}],
        "lines": [{"name": "pendulum",
            "end_a": {"position_m": [0.0, 0.0, 0.0], "condition": "fixed"},
            "end_b": {"position_m": [length_m, 0.0, 0.0], "condition": "free"},
            "sections": [{"line_type": "rod", "length_m": length_m,
                "segment_length_m": length_m / 40.0}]}],
        "stages": [{"name": "weightless", "increments": 1, "weight_factor": 0.0}],
        "solver": {"force_tolerance_n": 1e-5, "displacement_tolerance_m": statics_tolerance,
                   "rotation_tolerance_rad": statics_tolerance},
        "dynamics": dynamics
    }))
}

/// A model from JSON (panics on a bad model: the tests' models are fixed).
pub fn model(v: serde_json::Value) -> Model {
    let m: Model = serde_json::from_value(v).expect("test model parses");
    let violations = global_solver::input::validate(&m);
    assert!(violations.is_empty(), "{:?}", violations.as_slice());
    m
}

/// Statics of `model` (must converge).
pub fn statics(model: &Model) -> StaticsOutcome {
    let o = run_statics(&resolved(model), |_| {});
    assert!(o.converged(), "statics: {:?}", o.failure);
    o
}

/// Run the dynamics of `model` from `start_config` (default: the converged statics),
/// calling `record` at every step.
pub fn run_dynamics(
    model: &Model,
    start_config: Option<Configuration>,
    record: impl FnMut(&DynamicProblem<'_>, &StepView<'_>),
) -> (RunStatistics, StepState, Result<(), RunError>) {
    run_analysis_dynamics(&resolved(model), start_config, record)
}

/// [`run_dynamics`] of a resolved analysis.
pub fn run_analysis_dynamics(
    analysis: &Analysis,
    start_config: Option<Configuration>,
    record: impl FnMut(&DynamicProblem<'_>, &StepView<'_>),
) -> (RunStatistics, StepState, Result<(), RunError>) {
    let o = run_statics(analysis, |_| {});
    assert!(o.converged(), "statics: {:?}", o.failure);
    let st = o;
    let d = analysis.model.dynamics.as_ref().expect("a dynamics block");
    let config = start_config.unwrap_or_else(|| st.stages.last().unwrap().configuration.clone());
    let mut problem = dynamic_problem(analysis, d, &st, &config);
    let mut work = Assembly::new(&st.line);
    let start = problem.initial_state(&config, 0.0, &mut work);
    let settings = loop_settings(d);
    let mut rec = Recorder(record);
    let out = run(&mut problem, start, &settings, &mut [&mut rec], |_| {});
    if std::env::var_os("DYN_STATS").is_some() {
        eprintln!("{:?}", out.0);
    }
    out
}

/// Times of the upward zero crossings of `x(t)` about `mean` (linear interpolation).
pub fn upward_crossings(t: &[f64], x: &[f64], mean: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - mean, x[i] - mean);
        if a < 0.0 && b >= 0.0 {
            out.push(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
        }
    }
    out
}

/// Mean period from the first to the last upward crossing.
pub fn mean_period(t: &[f64], x: &[f64], mean: f64) -> f64 {
    let c = upward_crossings(t, x, mean);
    assert!(c.len() >= 3, "too few crossings: {}", c.len());
    (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64
}

/// The resolved analysis of a model built in code (table and series paths relative to the
/// working directory).
pub fn resolved(m: &Model) -> Analysis {
    global_solver::resolve(m.clone(), std::path::Path::new("")).expect("model resolves")
}
