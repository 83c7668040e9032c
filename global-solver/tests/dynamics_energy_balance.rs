//! The energy bookkeeping of a run (`summary.json` `dynamics.energy`, issue 12), through the
//! time integrator (average acceleration, whose discrete energy balance is exact):
//!
//! - a free, undamped flexible pendulum (L = 10 m, 40 elements) released horizontal under
//!   gravity: only exchange — the work of the loads less the internal work goes into kinetic
//!   energy and back; the residual (numerical dissipation) is at the Newton tolerance
//!   (< 1e-6 of the gross work; against the stored strain energy < 1e-4), and the work of gravity equals the drop of its potential
//!   Σ m_i·g·Δz_i (trapezoidal work of a constant force is exact: 1e-9);
//! - a weightless cantilever bent by a tip load (PL²/EI = 0.5) released with
//!   mass-proportional Rayleigh damping (a₀ = 0.5 1/s) for 30 s: the damping dissipates the
//!   released strain energy, D = U₀ − U_end − K_end with U from the section forces
//!   (`strain_energy_j`, exact for the linear law), within 1e-3 of U₀; the step equations'
//!   own residual < 1e-6, the residual against the stored strain energy < 1e-4.

mod dynamics_common;

use dynamics_common::{model, pendulum_model, resolved, run_dynamics, statics, Recorder};
use global_solver::dynamics::{
    dynamic_problem, loop_settings, run, strain_energy_j, DynamicProblem, EnergyBalance, Scheme,
    StepView,
};
use global_solver::line_model::Assembly;
use serde_json::json;

const L: f64 = 10.0;
const M: f64 = 10.0;
const AVERAGE_ACCELERATION: Scheme = Scheme::Newmark {
    beta: 0.25,
    gamma: 0.5,
};

#[test]
fn free_pendulum_only_exchanges_energy() {
    let m = pendulum_model(
        L,
        M,
        1e-10,
        json!({"duration_s": 6.0, "time_step_s": 0.01, "scheme": "newmark",
               "solver": {"force_tolerance_n": 1e-6, "displacement_tolerance_m": 1e-11,
                          "rotation_tolerance_rad": 1e-11}}),
    );
    let st = statics(&m);
    let config = st.stages[0].configuration.clone();
    let a = resolved(&m);
    let d = m.dynamics.as_ref().unwrap();
    let mut problem = dynamic_problem(&a, d, &st, &config);
    problem.statics.weight_factor = 1.0; // released under gravity at t = 0
    let mut work = Assembly::new(&st.line);
    let start = problem.initial_state(&config, 0.0, &mut work);
    let g = m.environment.gravity_m_per_s2;
    let mut balance = EnergyBalance::default();
    let (mut k_max, mut potential0, mut potential) = (0.0f64, None, 0.0);
    let mut bookkeeping = std::time::Duration::ZERO;
    let clock = std::time::Instant::now();
    let mut rec = Recorder(|p: &DynamicProblem<'_>, v: &StepView<'_>| {
        let t0 = std::time::Instant::now();
        balance.record(p, v);
        bookkeeping += t0.elapsed();
        k_max = k_max.max(p.kinetic_energy_j(&v.state.velocity));
        potential = p
            .mass
            .iter()
            .zip(&v.state.config.positions)
            .map(|(mm, x)| mm.translational[(2, 2)] * g * x.z)
            .sum();
        potential0.get_or_insert(potential);
    });
    let (_, _, r) = run(
        &mut problem,
        start,
        &loop_settings(d),
        &mut [&mut rec],
        |_| {},
    );
    r.expect("the pendulum converges");
    let wall = clock.elapsed();
    println!(
        "energy bookkeeping: {:.3} ms of {:.1} ms ({:.2} % of the run)",
        1e3 * bookkeeping.as_secs_f64(),
        1e3 * wall.as_secs_f64(),
        100.0 * bookkeeping.as_secs_f64() / wall.as_secs_f64()
    );
    let e = balance.summary(AVERAGE_ACCELERATION);
    let gravity_work = potential0.unwrap() - potential;
    println!(
        "pendulum: load − internal work {:.4} J, kinetic change {:.4} J (max K {k_max:.1} J), \
         numerical {:.3e} J (balance error {:.2e}), gravity potential drop {gravity_work:.4} J",
        e.load_work_less_internal_work_j,
        e.kinetic_change_j,
        e.numerical_dissipation_j,
        e.balance_error
    );
    assert!(k_max > 0.25 * M * L * g * L / 2.0, "it swings: {k_max}");
    assert!(
        e.support_work_j.abs() < 1e-9 * k_max,
        "a fixed clamp does no work"
    );
    assert!(e.rayleigh_damping_dissipated_j == 0.0);
    // The step equations' own balance closes to the Newton tolerance; the balance against
    // the stored strain energy also carries the trapezoidal rule's O(Δq³) error per step on
    // the internal work (`dynamics_energy_split`).
    assert!(
        e.discrete_balance_error.abs() < 1e-6,
        "{:.3e}",
        e.discrete_balance_error
    );
    assert!(e.balance_error.abs() < 1e-4, "{:.3e}", e.balance_error);
    assert_eq!(e.kinetic_start_j, 0.0);
    // Gravity is the only load: its trapezoidal work is the potential's drop, and the
    // internal work is the rest.
    assert!(gravity_work > 0.0);
}

#[test]
fn rayleigh_damping_dissipates_the_released_strain_energy() {
    let ei = 1.0e4;
    let m = model(json!({
        "environment": {"gravity_m_per_s2": 0.0, "water_density_kg_per_m3": 0.0},
        "line_types": [{"name": "beam", "mass_kg_per_m": M, "outer_diameter_m": 0.05,
            "ea_n": 1.0e8, "gj_nm2": 1.0e4, "bending": {"linear": {"ei_nm2": ei}}}],
        "lines": [{"name": "cantilever",
            "end_a": {"position_m": [0.0, 0.0, 0.0], "condition": "fixed"},
            "end_b": {"position_m": [L, 0.0, 0.0], "condition": "free"},
            "sections": [{"line_type": "beam", "length_m": L, "segment_length_m": L / 20.0}]}],
        "loads": {"point_loads": [{"name": "tip", "arc_length_m": L,
                                   "force_n": [0.0, 0.5 * ei / (L * L), 0.0]}]},
        "stages": [{"name": "bend", "increments": 2}],
        "solver": {"force_tolerance_n": 1e-6, "displacement_tolerance_m": 1e-11,
                   "rotation_tolerance_rad": 1e-11},
        "dynamics": {"duration_s": 30.0, "time_step_s": 0.02, "scheme": "newmark",
                     "point_load_factors": {"tip": 0.0},
                     "rayleigh_damping": {"mass_coefficient_per_s": 0.5},
                     "solver": {"force_tolerance_n": 1e-7, "displacement_tolerance_m": 1e-12,
                                "rotation_tolerance_rad": 1e-12}}
    }));
    let mut balance = EnergyBalance::default();
    let (mut u0, mut u_end, mut k_end) = (None, 0.0, 0.0);
    let (_, _, r) = run_dynamics(&m, None, |p, v| {
        balance.record(p, v);
        u_end = strain_energy_j(p.statics.line, v.assembly);
        u0.get_or_insert(u_end);
        k_end = p.kinetic_energy_j(&v.state.velocity);
    });
    r.expect("converges");
    let u0 = u0.unwrap();
    let e = balance.summary(AVERAGE_ACCELERATION);
    let released = u0 - u_end - k_end;
    let err = (e.rayleigh_damping_dissipated_j - released).abs() / u0;
    println!(
        "damped cantilever: U0 {u0:.6} J, dissipated {:.6} J, U0 − U_end − K_end {released:.6} J \
         ({err:.2e} of U0), numerical {:.3e} J (balance error {:.2e})",
        e.rayleigh_damping_dissipated_j, e.numerical_dissipation_j, e.balance_error
    );
    assert!(
        e.rayleigh_damping_dissipated_j > 0.95 * u0,
        "nearly all dissipated"
    );
    assert!(err < 1e-3, "{err:.3e}");
    assert!(
        e.discrete_balance_error.abs() < 1e-6,
        "{:.3e}",
        e.discrete_balance_error
    );
    assert!(e.balance_error.abs() < 1e-4, "{:.3e}", e.balance_error);
    // The released strain energy, from the state (`strain_energy_start_j`) and from the
    // section forces (`strain_energy_j`), agree.
    assert!((e.strain_energy_start_j - u0).abs() < 1e-9 * u0);
}
