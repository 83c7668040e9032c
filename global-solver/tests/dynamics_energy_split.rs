//! The energy bookkeeping split by kind (`summary.json` `dynamics.energy`, issue 12), each
//! figure against an independent reference:
//!
//! - a free flexible pendulum (L = 10 m, 40 elements) released horizontal: the work of
//!   gravity equals M·g·(−Δz) of the centre of mass (lumped masses) to 1e-9; the internal
//!   work equals the change of the stored strain energy, and the split balance closes;
//! - a cantilever (20 elements) under a static tip force F: the stored strain energy is
//!   F²L³/(6EI) (= ½·F·δ) to 1e-4;
//! - a straight line (10 m, D = 0.1 m) pulled sideways through still water by a constant
//!   force F: at terminal speed v = √(2F/(ρ·Cd·D·L)) the drag's work over a window of
//!   length Δt is −F·v·Δt (1e-6) and equals minus the point loads' work;
//! - a pipe on a frictional seabed pulled along its axis beyond μ·N: the friction
//!   dissipates Σ_nodes μ_a·N_i·(s_i − d), s_i the distance node i slid and d the
//!   mobilisation distance (1e-4), and stores ½·μ_a·N·d in the mobilised springs.

mod dynamics_common;

use dynamics_common::{model, pendulum_model, resolved, run_dynamics, statics, Recorder};
use global_solver::dynamics::{dynamic_problem, loop_settings};
use global_solver::dynamics::{run, DynamicProblem, Scheme, StepView};
use global_solver::dynamics::{EnergyBalance, EnergySummary};
use global_solver::line_model::Assembly;
use serde_json::json;

const AVERAGE_ACCELERATION: Scheme = Scheme::Newmark {
    beta: 0.25,
    gamma: 0.5,
};

fn print(label: &str, e: &EnergySummary) {
    println!("{label}: {}", serde_json::to_string(e).unwrap());
}

#[test]
fn gravity_work_is_the_drop_of_the_centre_of_mass() {
    let (l, mass, g) = (10.0, 10.0, 9.80665);
    // g is the default (standard) gravity of the model.
    let m = pendulum_model(
        l,
        mass,
        1e-10,
        json!({"duration_s": 3.0, "time_step_s": 0.01, "scheme": "newmark",
               "solver": {"force_tolerance_n": 1e-6, "displacement_tolerance_m": 1e-11,
                          "rotation_tolerance_rad": 1e-11}}),
    );
    assert_eq!(m.environment.gravity_m_per_s2, g);
    let st = statics(&m);
    let config = st.stages[0].configuration.clone();
    let a = resolved(&m);
    let d = m.dynamics.as_ref().unwrap();
    let mut problem = dynamic_problem(&a, d, &st, &config);
    problem.statics.weight_factor = 1.0; // released under gravity at t = 0
    let mut work = Assembly::new(&st.line);
    let start = problem.initial_state(&config, 0.0, &mut work);
    // Lumped nodal masses: half of each element to each of its nodes.
    let line = &st.line;
    let mut nodal = vec![0.0; line.node_count()];
    for (e, me) in line.elements.iter().zip(&line.mesh.elements) {
        for n in me.nodes {
            nodal[n] += 0.5 * mass * e.local.length_m;
        }
    }
    let total: f64 = nodal.iter().sum();
    let centre_z = |c: &global_solver::line_model::Configuration| {
        nodal
            .iter()
            .zip(&c.positions)
            .map(|(m, x)| m * x.z)
            .sum::<f64>()
            / total
    };
    let z0 = centre_z(&config);
    let mut balance = EnergyBalance::default();
    let mut z_end = z0;
    let mut rec = Recorder(|p: &DynamicProblem<'_>, v: &StepView<'_>| {
        balance.record(p, v);
        z_end = centre_z(&v.state.config);
    });
    let (_, _, r) = run(
        &mut problem,
        start,
        &loop_settings(d),
        &mut [&mut rec],
        |_| {},
    );
    r.expect("the pendulum converges");
    let e = balance.summary(AVERAGE_ACCELERATION);
    print("pendulum", &e);
    let drop = total * g * (z0 - z_end);
    let err = (e.gravity_work_j - drop).abs() / drop;
    println!(
        "gravity work {:.9} J vs M·g·Δz {drop:.9} J ({err:.2e})",
        e.gravity_work_j
    );
    assert!(drop > 0.1 * total * g * l / 2.0, "it falls: {drop}");
    assert!(err < 1e-9, "{err:.2e}");
    assert!(
        (e.external_work_j - e.gravity_work_j).abs() < 1e-12 * drop,
        "gravity is the only load"
    );
    let internal = (e.internal_work_j - e.strain_energy_change_j).abs();
    println!(
        "internal work {:.6e} J vs ΔΨ {:.6e} J; balance error {:.2e} (discrete {:.2e})",
        e.internal_work_j, e.strain_energy_change_j, e.balance_error, e.discrete_balance_error
    );
    assert!(internal < 1e-4 * e.gravity_work_j, "{internal:.3e}");
    assert!(e.balance_error.abs() < 1e-4, "{:.2e}", e.balance_error);
    assert!(e.discrete_balance_error.abs() < 1e-6);
}

#[test]
fn cantilever_strain_energy_is_f2_l3_over_6ei() {
    let (l, ei) = (10.0_f64, 1.0e4);
    let f = 1e-3 * ei / (l * l); // δ/L = 3.3e-4: geometrically linear to 1e-7
    let m = model(json!({
        "environment": {"gravity_m_per_s2": 0.0, "water_density_kg_per_m3": 0.0},
        "line_types": [{"name": "beam", "mass_kg_per_m": 10.0, "outer_diameter_m": 0.05,
            "ea_n": 1.0e8, "gj_nm2": 1.0e4, "bending": {"linear": {"ei_nm2": ei}}}],
        "lines": [{"name": "cantilever",
            "end_a": {"position_m": [0.0, 0.0, 0.0], "condition": "fixed"},
            "end_b": {"position_m": [l, 0.0, 0.0], "condition": "free"},
            "sections": [{"line_type": "beam", "length_m": l, "segment_length_m": l / 20.0}]}],
        "loads": {"point_loads": [{"name": "tip", "arc_length_m": l,
                                   "force_n": [0.0, f, 0.0]}]},
        "stages": [{"name": "bend", "increments": 1}],
        "solver": {"force_tolerance_n": 1e-9, "displacement_tolerance_m": 1e-13,
                   "rotation_tolerance_rad": 1e-13},
        "dynamics": {"duration_s": 0.04, "time_step_s": 0.02, "scheme": "newmark"}
    }));
    let mut balance = EnergyBalance::default();
    let mut tip = 0.0;
    let (_, _, r) = run_dynamics(&m, None, |p, v| {
        balance.record(p, v);
        tip = v.state.config.positions[p.statics.line.node_count() - 1].y;
    });
    r.expect("converges");
    let e = balance.summary(AVERAGE_ACCELERATION);
    print("cantilever", &e);
    let exact = f * f * l.powi(3) / (6.0 * ei);
    let err = (e.strain_energy_start_j - exact).abs() / exact;
    let half_f_delta = 0.5 * f * tip;
    println!(
        "strain energy {:.9e} J vs F²L³/(6EI) {exact:.9e} J ({err:.2e}); ½Fδ {half_f_delta:.9e} J",
        e.strain_energy_start_j
    );
    assert!(err < 1e-4, "{err:.2e}");
    assert!((e.strain_energy_start_j - half_f_delta).abs() < 1e-4 * exact);
    // At rest under its load: nothing changes.
    assert!((e.strain_energy_end_j - e.strain_energy_start_j).abs() < 1e-6 * exact);
}

#[test]
fn drag_work_at_terminal_speed_is_minus_force_times_distance() {
    let (l, od, cd, rho, force) = (10.0_f64, 0.1, 1.2, 1025.0, 1000.0);
    // The force spread over the nodes by their tributary lengths (1 m elements): the line
    // translates without bending, every point at the same speed.
    let nodes = 11;
    let loads: Vec<serde_json::Value> = (0..nodes)
        .map(|i| {
            let share = if i == 0 || i == nodes - 1 { 0.05 } else { 0.1 };
            json!({"name": format!("p{i}"), "arc_length_m": i as f64,
                   "force_n": [0.0, share * force, 0.0]})
        })
        .collect();
    let at_rest: serde_json::Map<String, serde_json::Value> =
        (0..nodes).map(|i| (format!("p{i}"), json!(0.0))).collect();
    let m = model(json!({
        "environment": {"gravity_m_per_s2": 0.0, "water_density_kg_per_m3": rho,
                        "water_depth_m": 100.0},
        "line_types": [{"name": "pipe", "mass_kg_per_m": 10.0, "outer_diameter_m": od,
            "ea_n": 1.0e8, "gj_nm2": 1.0e6, "bending": {"linear": {"ei_nm2": 1.0e7}},
            "hydrodynamics": {"cd_normal": cd, "cd_axial": 0.0, "ca_normal": 1.0}}],
        "lines": [{"name": "pipe",
            "end_a": {"position_m": [0.0, 0.0, -50.0], "condition": "fixed"},
            "end_b": {"position_m": [l, 0.0, -50.0], "condition": "free"},
            "sections": [{"line_type": "pipe", "length_m": l, "segment_length_m": 1.0}]}],
        "loads": {"point_loads": loads},
        "stages": [{"name": "rest", "increments": 1, "point_load_factors": at_rest}],
        "dynamics": {"duration_s": 8.0, "time_step_s": 0.02, "scheme": "newmark",
                     "solver": {"force_tolerance_n": 1e-7, "displacement_tolerance_m": 1e-12,
                                "rotation_tolerance_rad": 1e-12}}
    }));
    let st = statics(&m);
    let config = st.stages[0].configuration.clone();
    let a = resolved(&m);
    let d = m.dynamics.as_ref().unwrap();
    let mut problem = dynamic_problem(&a, d, &st, &config);
    // Released: nothing held, the three forces on.
    problem
        .statics
        .constrained
        .iter_mut()
        .for_each(|c| *c = false);
    problem.statics.point_load_factors = vec![1.0; nodes];
    let mut work = Assembly::new(&st.line);
    let start = problem.initial_state(&config, 0.0, &mut work);
    let window_start = 4.0;
    let mut balance = EnergyBalance::default();
    let (mut at_window, mut t_window, mut t_end) = (None, 0.0, 0.0);
    let mut rec = Recorder(|p: &DynamicProblem<'_>, v: &StepView<'_>| {
        balance.record(p, v);
        if at_window.is_none() && v.state.time_s >= window_start - 1e-9 {
            at_window = Some(balance.summary(AVERAGE_ACCELERATION));
            t_window = v.state.time_s;
        }
        t_end = v.state.time_s;
    });
    let (_, end, r) = run(
        &mut problem,
        start,
        &loop_settings(d),
        &mut [&mut rec],
        |_| {},
    );
    r.expect("converges");
    let e = balance.summary(AVERAGE_ACCELERATION);
    print("dragged line", &e);
    let w0 = at_window.unwrap();
    let v_terminal = (2.0 * force / (rho * cd * od * l)).sqrt();
    let v_end = end.velocity[6 * 5 + 1];
    let dt = t_end - t_window;
    let drag = e.hydrodynamic_work_j - w0.hydrodynamic_work_j;
    let point = e.point_load_work_j - w0.point_load_work_j;
    let reference = -force * v_terminal * dt;
    let err = (drag - reference).abs() / reference.abs();
    println!(
        "terminal speed {v_end:.9} m/s vs {v_terminal:.9}; drag work over {dt} s {drag:.6} J vs \
         −F·v·Δt {reference:.6} J ({err:.2e}); point loads {point:.6} J"
    );
    // A node's instantaneous speed keeps a little of the start's ringing (undamped axial and
    // bending modes); the work is over the whole window.
    assert!((v_end - v_terminal).abs() < 1e-3 * v_terminal);
    assert!(err < 1e-6, "{err:.2e}");
    assert!(
        (drag + point).abs() < 1e-6 * point,
        "power in = power dissipated"
    );
    assert!(e.hydrodynamic_work_j < 0.0 && e.balance_error.abs() < 1e-4);
}

#[test]
fn seabed_friction_dissipates_mu_n_times_the_slide() {
    let (g, depth, od, mass, k_soil, length) = (9.80665, 200.0, 0.25, 100.0, 2.0e5, 60.0);
    let (mu_a, mu_l, mobilisation) = (0.4, 0.7, 0.01);
    // In air: w = m·g per length, resting at the equilibrium embedment w/(k·D).
    let w = mass * g;
    let z = -depth - w / (k_soil * od);
    let m = model(json!({
        "environment": {"water_depth_m": depth, "water_density_kg_per_m3": 0.0,
            "gravity_m_per_s2": g,
            "seabed": {"contact_at": "centreline", "normal_stiffness_n_per_m3": k_soil,
            "friction": {"axial_coefficient": mu_a, "lateral_coefficient": mu_l,
                         "mobilisation_distance_m": mobilisation}}},
        "line_types": [{"name": "pipe", "mass_kg_per_m": mass, "outer_diameter_m": od,
            "ea_n": 5e8, "gj_nm2": 1e6, "bending": {"linear": {"ei_nm2": 1e5}}}],
        "lines": [{"name": "pipe",
            "end_a": {"position_m": [0.0, 0.0, z], "condition": "free"},
            "end_b": {"position_m": [length, 0.0, z], "condition": "free"},
            "sections": [{"line_type": "pipe", "length_m": length, "segment_length_m": 1.0}]}],
        "loads": {"point_loads": [{"name": "pull", "arc_length_m": 0.0,
            "force_n": [-1.5 * mu_a * w * length, 0.0, 0.0]}]},
        "stages": [{"name": "weight", "increments": 2, "point_load_factors": {"pull": 0.0}}],
        "dynamics": {"duration_s": 3.0, "time_step_s": 0.01, "scheme": "newmark",
                     "point_load_factors": {"pull": 1.0},
                     "solver": {"force_tolerance_n": 1e-6, "displacement_tolerance_m": 1e-11,
                                "rotation_tolerance_rad": 1e-11}}
    }));
    let mut balance = EnergyBalance::default();
    let (mut x0, mut x1) = (None, Vec::new());
    let (_, _, r) = run_dynamics(&m, None, |p, v| {
        balance.record(p, v);
        let x: Vec<f64> = v.state.config.positions.iter().map(|x| x.x).collect();
        x0.get_or_insert_with(|| x.clone());
        x1 = x;
        let _ = p;
    });
    r.expect("converges");
    let e = balance.summary(AVERAGE_ACCELERATION);
    print("sliding pipe", &e);
    let x0 = x0.unwrap();
    let n = x0.len();
    // Nodal normal forces: w times the tributary length (1 m elements, half at the ends).
    let reference: f64 = (0..n)
        .map(|i| {
            let tributary = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
            mu_a * w * tributary * ((x0[i] - x1[i]).abs() - mobilisation)
        })
        .sum();
    let err = (e.seabed_friction_dissipated_j - reference).abs() / reference;
    let spring = 0.5 * mu_a * w * length * mobilisation;
    println!(
        "friction dissipated {:.6} J vs Σ μ·N·(s − d) {reference:.6} J ({err:.2e}); slid {:.4} m; \
         friction work {:.6} J; stored in the springs ½μNd = {spring:.6} J",
        e.seabed_friction_dissipated_j,
        x0[0] - x1[0],
        e.seabed_friction_work_j
    );
    assert!(x0[0] - x1[0] > 10.0 * mobilisation, "it slides");
    assert!(err < 1e-4, "{err:.2e}");
    assert!(e.balance_error.abs() < 1e-4, "{:.2e}", e.balance_error);
}
