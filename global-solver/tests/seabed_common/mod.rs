//! Helpers of the end-to-end seabed tests: model construction and result extraction.
#![allow(dead_code)] // shared by several test binaries, each of which uses only some helpers

pub mod line_tangent;

use global_solver::input::Model;
use global_solver::statics::{run_statics, StaticsOutcome};

/// Parse and validate a model given as JSON.
pub fn model(value: serde_json::Value) -> Model {
    let m: Model = serde_json::from_value(value).expect("model parses");
    let v = global_solver::input::validate(&m);
    assert!(v.is_empty(), "{:?}", v.as_slice());
    m
}

/// Run the static stages and insist that they converge.
pub fn solve(m: &Model) -> StaticsOutcome {
    let o = run_statics(&resolved(m), |_| {});
    assert!(o.converged(), "{:?}", o.failure);
    o
}

/// Mean Newton iterations per increment over the stages.
pub fn iterations_per_increment(o: &StaticsOutcome) -> Vec<f64> {
    o.stages
        .iter()
        .map(|s| s.report.iterations as f64 / s.report.increments.max(1) as f64)
        .collect()
}

/// Submerged weight per length of a line type, N/m: (m + ρ_c·A_i − ρ_w·A_o)·g.
pub fn submerged_weight(mass: f64, od: f64, id: f64, rho_c: f64, rho_w: f64, g: f64) -> f64 {
    let a = |d: f64| std::f64::consts::FRAC_PI_4 * d * d;
    (mass + rho_c * a(id) - rho_w * a(od)) * g
}

/// Trapezoidal integral of y(s) over the samples (s, y).
pub fn trapezoid(s: &[f64], y: &[f64]) -> f64 {
    s.windows(2)
        .zip(y.windows(2))
        .map(|(s, y)| 0.5 * (y[0] + y[1]) * (s[1] - s[0]))
        .sum()
}

/// The resolved analysis of a model built in code (table and series paths relative to the
/// working directory).
fn resolved(m: &Model) -> global_solver::Analysis {
    global_solver::resolve(m.clone(), std::path::Path::new("")).expect("model resolves")
}
