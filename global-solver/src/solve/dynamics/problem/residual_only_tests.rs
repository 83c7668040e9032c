//! Issue 18: a residual-only evaluation ([`Want::Residual`]) computes the full evaluation's
//! residual bit for bit, and Newton with residual-only final evaluations reaches the same
//! iterates in the same number of iterations as Newton evaluating every tangent.
//!
//! Model: the shipped hysteretic free hang (`data/models/free-hang-120m-hysteretic.json`:
//! seed 7-inch table law in hysteretic mode, laid on a flat seabed with axial and lateral
//! friction, end B lifted and moved, 2 % Rayleigh damping, 1 m heave of end B) on 2 m
//! elements, with Morison drag and added mass in still water (Cd 1.2, Ca 1): seabed contact,
//! friction, Morison, the hysteretic law and the objective damping in one line. (A steady
//! current is not added: the weightless first stage with a free end does not converge under
//! it, with or without this change.)

use super::observed_system::Observed;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::fem::evaluation::Want;
use crate::input::NewtonSettings;
use crate::solve::dynamics::setup::{dynamic_problem, loop_settings};
use crate::solve::statics::newton::solve;
use crate::solve::statics::NewtonSystem;
use std::path::PathBuf;

/// The bit patterns of everything an evaluation hands on besides its tangent: residual,
/// internal and seabed force, section forces, frames, chord lengths, scales, seabed outputs.
fn evaluation_bits(a: &Assembly) -> Vec<u64> {
    let mut bits: Vec<u64> = [&a.residual, &a.internal_force, &a.seabed_force]
        .iter()
        .flat_map(|v| v.iter().map(|x| x.to_bits()))
        .collect();
    for s in &a.sections {
        bits.push(s.effective_tension_n.to_bits());
        bits.push(s.shear_n.to_bits());
        bits.push(s.torque_nm.to_bits());
        bits.extend(s.moment_nm.iter().flatten().map(|x| x.to_bits()));
        bits.extend(s.curvature_per_m.iter().flatten().map(|x| x.to_bits()));
        bits.extend(s.gauss_moment_nm.iter().flatten().map(|x| x.to_bits()));
    }
    bits.extend(a.frames.iter().flat_map(|f| f.iter().map(|x| x.to_bits())));
    bits.extend(a.chord_length_m.iter().map(|x| x.to_bits()));
    bits.push(a.force_scale_n.to_bits());
    bits.push(a.moment_scale_nm.to_bits());
    bits.extend(a.seabed.reaction_n_per_m().iter().map(|x| x.to_bits()));
    bits.extend(a.seabed.normal_force_n().iter().map(|x| x.to_bits()));
    bits.extend(a.seabed.contact_length_m().iter().map(|x| x.to_bits()));
    bits
}

fn config_bits(c: &Configuration) -> Vec<u64> {
    let p = c
        .positions
        .iter()
        .flat_map(|x| x.iter().map(|v| v.to_bits()));
    let r = c
        .rotations
        .iter()
        .flat_map(|q| q.coords.iter().map(|v| v.to_bits()));
    p.chain(r).collect()
}

/// The test model (module documentation) as an analysis (also [`super::mass_tests`]'s).
pub(super) fn analysis() -> crate::Analysis {
    free_hang_with_morison("free-hang-120m-hysteretic.json")
}

/// The shipped free hang `data/models/<name>` on 2 m elements with Morison drag (Cd 1.2
/// normal, 0.008 axial) and added mass (Ca 1), 3 s of dynamics.
pub(super) fn free_hang_with_morison(name: &str) -> crate::Analysis {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../data/models")
        .join(name);
    let text = std::fs::read_to_string(&file).expect("shipped model");
    let mut m: serde_json::Value = serde_json::from_str(&text).expect("json");
    m["line_types"][0]["hydrodynamics"] =
        serde_json::json!({"cd_normal": 1.2, "cd_axial": 0.008, "ca_normal": 1.0});
    m["lines"][0]["sections"][0]["segment_length_m"] = serde_json::json!(2.0);
    m["dynamics"]["duration_s"] = serde_json::json!(3.0);
    let model = serde_json::from_value(m).expect("model");
    crate::resolve(model, &file).expect("valid model")
}

/// The statics of `analysis` (asserted converged) and its last stage's configuration, the
/// start of the dynamics.
pub(super) fn static_start(
    analysis: &crate::Analysis,
) -> (crate::solve::statics::StaticsOutcome, Configuration) {
    let statics = crate::solve::statics::run_statics(analysis, |_| {});
    assert!(statics.converged(), "statics: {:?}", statics.failure);
    let config = statics.stages.last().expect("stages").configuration.clone();
    (statics, config)
}

#[test]
fn residual_only_evaluations_change_no_residual_iterate_or_iteration_count() {
    let analysis = analysis();
    let (statics, config) = static_start(&analysis);
    let d = analysis.model.dynamics.as_ref().expect("dynamics");
    let line = &statics.line;
    let mut lazy = dynamic_problem(&analysis, d, &statics, &config);
    let mut full = dynamic_problem(&analysis, d, &statics, &config);
    assert!(!lazy.loads.is_empty(), "the Morison load acts");
    assert!(
        lazy.damping.stiffness_part.is_some(),
        "objective damping acts"
    );
    let (mut a, mut b) = (Assembly::new(line), Assembly::new(line));
    let mut s_lazy = lazy.initial_state(&config, 0.0, &mut a);
    let mut s_full = full.initial_state(&config, 0.0, &mut b);
    assert_eq!(s_lazy, s_full);
    let settings: NewtonSettings = loop_settings(d).newton;
    let (mut c_lazy, mut c_full) = (config.clone(), config.clone());
    let (mut w_lazy, mut w_full) = (Assembly::new(line), Assembly::new(line));
    let (mut residual_only, mut iterations, mut compared) = (0, 0, 0);
    for step in 1..=30 {
        lazy.begin_step(&s_lazy, d.time_step_s, &mut c_lazy);
        full.begin_step(&s_full, d.time_step_s, &mut c_full);
        // One evaluation of each kind at the predicted configuration: the same bits, the
        // same trial history (section-law sliders, friction anchors, damping state).
        lazy.evaluate_for(&c_lazy, &mut a, Want::Residual);
        let trial_after_residual = lazy.statics.state.clone();
        let damping_after_residual = format!("{:?}", lazy.damping.stiffness_part);
        lazy.evaluate_for(&c_lazy, &mut b, Want::Tangent);
        assert_eq!((a.evaluated, b.evaluated), (Want::Residual, Want::Tangent));
        let (ra, rb) = (evaluation_bits(&a), evaluation_bits(&b));
        let differing = ra.iter().zip(&rb).filter(|(x, y)| x != y).count();
        assert_eq!((ra.len(), differing), (rb.len(), 0), "step {step}");
        assert_eq!(
            trial_after_residual.elements.trial,
            lazy.statics.state.elements.trial
        );
        assert_eq!(
            trial_after_residual.nodes.trial,
            lazy.statics.state.nodes.trial
        );
        assert_eq!(
            damping_after_residual,
            format!("{:?}", lazy.damping.stiffness_part)
        );
        compared += 1;
        // Newton with and without the residual-only evaluations.
        let mut l = Observed::new(&mut lazy);
        let ol = solve(&mut l, &mut c_lazy, &settings, &mut w_lazy).expect("lazy step");
        residual_only += l.residual_only();
        let mut f = Observed::new(&mut full);
        f.always_full = true;
        let of = solve(&mut f, &mut c_full, &settings, &mut w_full).expect("full step");
        assert_eq!(ol, of, "step {step}: Newton outcome");
        assert_eq!(config_bits(&c_lazy), config_bits(&c_full), "step {step}");
        assert_eq!(
            evaluation_bits(&w_lazy),
            evaluation_bits(&w_full),
            "step {step}"
        );
        iterations += ol.iterations;
        s_lazy = lazy.finish_step(&c_lazy);
        s_full = full.finish_step(&c_full);
        assert_eq!(s_lazy, s_full, "step {step}");
    }
    // The comparison is not empty: the line rests on the seabed (with friction), the
    // residual-only path was taken, and the steps iterated.
    assert!(
        a.seabed_force.iter().any(|f| f.abs() > 1.0),
        "seabed contact"
    );
    assert!(
        lazy.statics
            .state
            .nodes
            .committed
            .iter()
            .any(|n| n.friction_anchor_m.is_some()),
        "friction anchors"
    );
    assert!(
        residual_only >= 30 && iterations > 30,
        "{residual_only} {iterations}"
    );
    assert_eq!(compared, 30);
}
