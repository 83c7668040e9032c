//! Models the unit tests build in code (test-only).

use crate::fem::configuration::Configuration;
use crate::fem::line_model::{build_line_model, LineModel};
use crate::solve::statics::start_configuration;

/// A 1 500 m catenary of `elements` elements (7-inch pipe, linear bending, pinned ends) in
/// the `environment` of the model, from end A at `end_a_z_m` to end B 20 m below the
/// surface, 800 m away, at its start shape.
fn catenary(
    elements: usize,
    environment: serde_json::Value,
    end_a_z_m: f64,
) -> (LineModel, Configuration) {
    let l = 1500.0;
    let model: crate::input::Model = serde_json::from_value(serde_json::json!({
        "environment": environment,
        "line_types": [{"name": "7in", "mass_kg_per_m": 95.0, "outer_diameter_m": 0.26,
            "inner_diameter_m": 0.1778, "contents_density_kg_per_m3": 800.0,
            "ea_n": 7e8, "gj_nm2": 1e5, "bending": {"linear": {"ei_nm2": 2.5e4}}}],
        "lines": [{"name": "catenary",
            "end_a": {"position_m": [0.0, 0.0, end_a_z_m], "condition": "pinned"},
            "end_b": {"position_m": [800.0, 0.0, -20.0], "condition": "pinned"},
            "sections": [{"line_type": "7in", "length_m": l,
                          "segment_length_m": l / elements as f64}],
            "initial_shape": "catenary"}],
        "stages": [{"name": "weight", "increments": 1}]
    }))
    .expect("model");
    let analysis = crate::resolve(model, std::path::Path::new("")).expect("analysis");
    let line = build_line_model(&analysis, 0);
    let config = start_configuration(&line);
    (line, config)
}

/// A 1 500 m catenary of `elements` elements (linear bending, pinned ends, 1 200 m of
/// water), deformed away from its start shape by the smooth field of displacements and
/// rotations `amplitude·sin(0.37·i)` on DOF i (axial, torsion and bending all loaded).
pub(crate) fn deformed_catenary(elements: usize, amplitude: f64) -> (LineModel, Configuration) {
    let (line, mut config) = catenary(
        elements,
        serde_json::json!({"water_depth_m": 1200.0}),
        -1150.0,
    );
    let delta: Vec<f64> = (0..line.dof_count())
        .map(|i| amplitude * (0.37 * i as f64).sin())
        .collect();
    config.apply(&delta, 1.0);
    (line, config)
}

/// A 1 500 m catenary of `elements` elements (linear bending, pinned ends) from end A near
/// the seabed of 1 200 m of water (`shape`: the `environment.seabed.shape` of the model) to
/// end B 20 m below the surface, at its start shape (partly below the seabed where it sags).
pub(crate) fn seabed_catenary(
    elements: usize,
    shape: serde_json::Value,
) -> (LineModel, Configuration) {
    catenary(
        elements,
        serde_json::json!({"water_depth_m": 1200.0,
            "seabed": {"shape": shape, "normal_stiffness_n_per_m3": 1e5}}),
        -1199.0,
    )
}

/// `start` moved down by `dz_m` (every node; DOFs x and y kept) with its rotations perturbed
/// by `rotation_amplitude·sin(0.37·i)` on DOF i: a line lowered into (or lifted off, for
/// `dz_m` > 0) the seabed with its nodal tangents tilted, for the seabed bound checks.
pub(crate) fn lowered(
    line: &LineModel,
    start: &Configuration,
    dz_m: f64,
    rotation_amplitude: f64,
) -> Configuration {
    let mut config = start.clone();
    let delta: Vec<f64> = (0..line.dof_count())
        .map(|i| match i % 6 {
            2 => dz_m,
            0 | 1 => 0.0,
            _ => rotation_amplitude * (0.37 * i as f64).sin(),
        })
        .collect();
    config.apply(&delta, 1.0);
    config
}
