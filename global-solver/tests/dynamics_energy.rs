//! Energy in large-rotation free motion, where total energy is a constant of the motion.
//!
//! - A flexible pendulum: a line (L = 10 m, EI = 1e4 N·m², EA = 1e7 N, m = 10 kg/m, 40
//!   elements) clamped at A, straight and horizontal, released at rest under gravity. It
//!   swings down through 90° and back, bending strongly (strain energy up to 75 % of the
//!   released potential); a sideways initial velocity (2 m/s at the tip) makes the swing
//!   three-dimensional (bending in both planes, torsion by geometric coupling). Newmark
//!   average acceleration (Δt = 0.01 s) keeps kinetic + strain + gravity energy within
//!   0.5 % of m·g·L²/2 over the swings of 30 s; the nodal rotations stay unit quaternions:
//!   the multiplicative rotation update does not drift.
//! - A weightless cantilever (same section, EA = 1e8 N) bent by a tip load PL²/EI = 5 (tip
//!   rotation ≈ 71°) and released at t = 0: the sudden release excites the unresolved axial
//!   and rotational modes. Generalised-α with ρ∞ = 0.4 dissipates them: the energy never
//!   rises (< 1e-3) and decays by more than 1 % over ten swings. (Average acceleration does
//!   not damp them, and through the geometric coupling of large rotation the trapezoidal rule
//!   is not unconditionally stable for nonlinear problems — Kuhl & Crisfield 1999, IJNME 45 —
//!   so this impulsive case is the reason generalised-α is the default.)

mod dynamics_common;

use dynamics_common::{
    model, pendulum_model, resolved, run_dynamics, statics, upward_crossings, Recorder,
};
use global_solver::dynamics::{
    dynamic_problem, loop_settings, run, strain_energy_j, DynamicProblem, StepView,
};
use global_solver::line_model::Assembly;
use serde_json::json;

const L: f64 = 10.0;
const M: f64 = 10.0;

fn with_scheme(mut d: serde_json::Value, scheme: serde_json::Value) -> serde_json::Value {
    for (k, v) in scheme.as_object().unwrap() {
        d[k] = v.clone();
    }
    d
}

/// Energy history, tip z history, largest tip |y| and largest |‖q‖ − 1| of the pendulum,
/// started with a sideways velocity `v_tip·(s/L)²` (and the matching spin) so that it
/// swings in 3D.
fn pendulum(
    scheme: serde_json::Value,
    dt: f64,
    duration: f64,
    v_tip: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>, f64, f64) {
    let m = pendulum_model(
        L,
        M,
        1e-9,
        with_scheme(json!({"duration_s": duration, "time_step_s": dt}), scheme),
    );
    let st = statics(&m);
    let config = st.stages[0].configuration.clone();
    let a = resolved(&m);
    let d = m.dynamics.as_ref().unwrap();
    let mut problem = dynamic_problem(&a, d, &st, &config);
    problem.statics.weight_factor = 1.0; // released under gravity at t = 0
    let mut work = Assembly::new(&st.line);
    let mut start = problem.initial_state(&config, 0.0, &mut work);
    for (i, s) in st.line.mesh.arc_length_m.iter().enumerate() {
        start.velocity[6 * i + 1] = v_tip * (s / L).powi(2);
        start.velocity[6 * i + 5] = 2.0 * v_tip * s / (L * L);
    }
    let g = m.environment.gravity_m_per_s2;
    let (mut t, mut e, mut z) = (Vec::new(), Vec::new(), Vec::new());
    let (mut side, mut unit) = (0.0f64, 0.0f64);
    let mut rec = Recorder(|p: &DynamicProblem<'_>, v: &StepView<'_>| {
        let potential: f64 = p
            .mass
            .iter()
            .zip(&v.state.config.positions)
            .map(|(mm, x)| mm.translational[(2, 2)] * g * x.z)
            .sum();
        t.push(v.state.time_s);
        e.push(
            p.kinetic_energy_j(&v.state.velocity)
                + strain_energy_j(p.statics.line, v.assembly)
                + potential,
        );
        z.push(v.state.config.positions.last().unwrap().z);
        side = side.max(v.state.config.positions.last().unwrap().y.abs());
        for q in &v.state.config.rotations {
            unit = unit.max((q.as_ref().norm() - 1.0).abs());
        }
    });
    let (_, _, r) = run(
        &mut problem,
        start,
        &loop_settings(d),
        &mut [&mut rec],
        |_| {},
    );
    r.expect("the pendulum converges");
    (t, e, z, side, unit)
}

#[test]
fn average_acceleration_conserves_energy_of_a_swinging_flexible_pendulum() {
    let (t, e, z, side, unit) = pendulum(json!({"scheme": "newmark"}), 0.01, 30.0, 2.0);
    let scale = M * L * 9.80665 * L / 2.0; // the potential released falling to vertical
    let worst = e
        .iter()
        .map(|x| (x - e[0]).abs() / scale)
        .fold(0.0, f64::max);
    let swings = upward_crossings(&t, &z, -0.5 * L).len();
    let lowest = z.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "pendulum: max |E − E0| = {worst:.3e} of m·g·L²/2 over {} s, {swings} swings, lowest tip \
         z {lowest:.3} m, largest sideways tip excursion {side:.3} m, max |‖q‖ − 1| {unit:.1e}",
        t.last().unwrap()
    );
    assert!(swings >= 6, "{swings}");
    assert!(lowest < -0.8 * L, "swings through large rotation: {lowest}");
    assert!(worst < 5e-3, "{worst:e}");
    assert!(side > 0.1 * L, "a 3D swing: {side}");
    assert!(unit < 1e-12);
}

#[test]
fn generalised_alpha_dissipates_the_energy_of_a_released_cantilever() {
    let ei = 1.0e4;
    let m = model(json!({
        "environment": {"gravity_m_per_s2": 0.0, "water_density_kg_per_m3": 0.0},
        "line_types": [{"name": "beam", "mass_kg_per_m": M, "outer_diameter_m": 0.05,
            "ea_n": 1.0e8, "gj_nm2": 1.0e4, "bending": {"linear": {"ei_nm2": ei}}}],
        "lines": [{"name": "cantilever",
            "end_a": {"position_m": [0.0, 0.0, 0.0], "condition": "fixed"},
            "end_b": {"position_m": [L, 0.0, 0.0], "condition": "free"},
            "sections": [{"line_type": "beam", "length_m": L, "segment_length_m": L / 40.0}]}],
        "loads": {"point_loads": [{"name": "tip", "arc_length_m": L,
                                   "force_n": [0.0, 5.0 * ei / (L * L), 0.0]}]},
        "stages": [{"name": "bend", "increments": 10}],
        "solver": {"force_tolerance_n": 1e-4, "displacement_tolerance_m": 1e-8,
                   "rotation_tolerance_rad": 1e-9},
        "dynamics": {"duration_s": 60.0, "time_step_s": 0.05, "scheme": "generalised_alpha", "mass": "lumped",
                     "rho_infinity": 0.4, "point_load_factors": {"tip": 0.0}}
    }));
    let (mut e, mut y) = (Vec::new(), Vec::new());
    let (_, _, r) = run_dynamics(&m, None, |p, v| {
        e.push(p.kinetic_energy_j(&v.state.velocity) + strain_energy_j(p.statics.line, v.assembly));
        y.push(v.state.config.positions.last().unwrap().y);
    });
    r.expect("converges");
    let e0 = e[0];
    // The first step releases the tip load suddenly (Newton needs ~18 iterations from the
    // predictor, and which root of the nonlinear step it lands on depends on the tangent's
    // out-of-plane block): its energy rise is bounded separately; after it, none.
    let first = (e[1] - e0) / e0;
    let rise = e[2..]
        .iter()
        .map(|x| (x - e0) / e0)
        .fold(f64::NEG_INFINITY, f64::max);
    let last = e.last().unwrap() / e0;
    let lowest = y.iter().cloned().fold(f64::INFINITY, f64::min);
    println!("generalised-α ρ∞ = 0.4: E_end/E0 = {last:.6}, first step {first:.3e}, largest rise after it {rise:.3e}, tip y {:.3} → {lowest:.3} m", y[0]);
    assert!(lowest < -0.5 * L, "it swings through: {lowest}");
    assert!(first < 2e-3, "release step: {first:e}");
    assert!(rise < 1e-3, "no energy gain: {rise:e}");
    assert!(last < 0.99, "energy decays: {last}");
}
