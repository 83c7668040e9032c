//! Both builds of the dispatched kernels ([`riser_shared::simd`]) give the same bits: shipped models run a few
//! seconds with every kernel in its dispatched build (AVX2 on a CPU that has it) and again
//! with every kernel in its baseline build, and every converged state, residual and section
//! force of every step is compared by its bits.

use crate::input::Model;
use crate::solve::dynamics::{DynamicProblem, StepView};
use crate::Observer;
use riser_shared::output::OutputError;
use riser_shared::simd::{baseline, dispatches_to_avx2};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn model_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../data/models/{name}.json"))
}

/// The shipped model `name` cut to `duration_s`, without its plots and loops.
fn model(name: &str, duration_s: f64) -> Model {
    let text = std::fs::read_to_string(model_path(name)).expect("model file");
    let mut v: Value = serde_json::from_str(&text).expect("model JSON");
    let d = v["dynamics"].as_object_mut().expect("a dynamic model");
    d.insert("duration_s".into(), Value::from(duration_s));
    d.remove("moment_curvature_loops");
    serde_json::from_value(v).expect("model parses")
}

/// The bits of every step's positions, velocities, residual and section forces.
#[derive(Default)]
struct Bits(Vec<u64>);

impl Observer for Bits {
    fn on_step(
        &mut self,
        _problem: &DynamicProblem<'_>,
        view: &StepView<'_>,
    ) -> Result<(), OutputError> {
        let s = view.state;
        let positions = s.config.positions.iter().flat_map(|p| p.iter());
        let numbers = positions
            .chain(&s.velocity)
            .chain(&s.acceleration)
            .chain(&view.assembly.residual)
            .chain(
                view.assembly
                    .sections
                    .iter()
                    .flat_map(|f| f.moment_nm.iter().flatten()),
            )
            .chain(
                view.assembly
                    .sections
                    .iter()
                    .map(|f| &f.effective_tension_n),
            );
        self.0.extend(numbers.map(|x| x.to_bits()));
        Ok(())
    }
}

/// The bits of a run of `name` over `duration_s`.
fn run_bits(name: &str, duration_s: f64) -> Vec<u64> {
    let analysis = crate::resolve(model(name, duration_s), &model_path(name)).expect("resolves");
    let mut bits = Bits::default();
    let outcome = crate::run(&analysis, &mut bits).expect("run");
    assert!(outcome.converged(), "{name} did not converge");
    bits.0
}

/// Every kernel in both builds on the models that reach them: Morison loads in waves and
/// current, seabed contact with friction, consistent mass, the line matrix (the lazy wave);
/// the hysteretic table law (the free hang); the bend stiffener's elements.
#[test]
fn the_dispatched_and_baseline_builds_give_the_same_bits() {
    println!(
        "dispatched build: {}",
        if dispatches_to_avx2() {
            "AVX2"
        } else {
            "baseline (no AVX2 on this CPU: both runs are the baseline build)"
        }
    );
    for (name, duration_s) in [
        ("lazy-wave-irregular", 3.0),
        ("free-hang-120m-hysteretic", 2.0),
        ("free-hang-120m-stiffener", 2.0),
    ] {
        let dispatched = run_bits(name, duration_s);
        let reference = baseline(|| run_bits(name, duration_s));
        assert!(
            dispatched.len() > 1000,
            "{name}: {} numbers",
            dispatched.len()
        );
        let first = dispatched.iter().zip(&reference).position(|(a, b)| a != b);
        assert_eq!(
            (dispatched.len(), first),
            (reference.len(), None),
            "{name}: the builds differ (at number {first:?})"
        );
    }
}
