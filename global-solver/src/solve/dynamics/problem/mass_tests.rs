//! Issue 18: the consistent mass product [`DynamicProblem::mass_times`] and the step's
//! kinematics ([`DynamicProblem::kinematics`]) equal, bit for bit, the forms they replaced
//! (the dense nalgebra element product gathered DOF by DOF; the per-node, per-DOF Newmark
//! loop with the prescribed motion looked up at every node), over the steps of a line with
//! added mass, a held end and a moving end.
//!
//! Model: the shipped hysteretic free hang (`data/models/free-hang-120m-hysteretic.json`,
//! end B moved) on 2 m elements with Morison added mass (Ca 1), as in
//! [`super::residual_only_tests`].

use super::residual_only_tests::{analysis, static_start};
use super::DynamicProblem;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::element::Vector12;
use crate::fem::rotation::log_map;
use crate::solve::dynamics::setup::{dynamic_problem, loop_settings};
use crate::solve::statics::newton::solve;
use nalgebra::Vector3;

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn vector_bits(v: &[Vector3<f64>]) -> Vec<u64> {
    v.iter()
        .flat_map(|x| x.iter().map(|c| c.to_bits()))
        .collect()
}

/// The product as it was: each element's 12 DOFs gathered one by one, nalgebra's
/// `Matrix12 * Vector12`, the result added DOF by DOF with the two nodes interleaved.
fn dense_mass_times(p: &DynamicProblem, x: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; x.len()];
    for (e, me) in p.element_mass_matrices.iter().enumerate() {
        let [n1, n2] = p.statics.line.mesh.elements[e].nodes;
        let (o1, o2) = (DOF_PER_NODE * n1, DOF_PER_NODE * n2);
        let mut xe = [0.0; 12];
        xe[..6].copy_from_slice(&x[o1..o1 + 6]);
        xe[6..].copy_from_slice(&x[o2..o2 + 6]);
        let y = me * Vector12::from_column_slice(&xe);
        for k in 0..6 {
            out[o1 + k] += y[k];
            out[o2 + k] += y[6 + k];
        }
    }
    out
}

/// The kinematics as they were computed: node by node, each DOF free or held in turn, the
/// prescribed motion looked up at every node. Returns (v₁, a₁, θ).
#[allow(clippy::needless_range_loop)] // the old loop, kept as it was
fn per_dof_kinematics(
    p: &DynamicProblem,
    config: &Configuration,
) -> (Vec<f64>, Vec<f64>, Vec<Vector3<f64>>) {
    let n = p.ndof();
    let start = p.step.start.as_ref().expect("begin_step first");
    let (c, dt, t1) = (p.coefficients, p.step.dt, p.step.time_s);
    let (mut v1, mut a1) = (vec![0.0; n], vec![0.0; n]);
    let mut thetas = vec![Vector3::zeros(); config.node_count()];
    for node in 0..config.node_count() {
        let o = DOF_PER_NODE * node;
        let du = config.positions[node] - start.config.positions[node];
        let theta = log_map(&(config.rotations[node] * start.config.rotations[node].inverse()));
        thetas[node] = theta;
        let end = p.moving_ends.iter().find(|e| e.node == node);
        let prescribed = end.map(|e| e.motion.at(t1));
        let turning = end
            .filter(|_| p.statics.constrained[o + 3])
            .and_then(|e| e.motion.rotation_at(t1));
        for k in 0..6 {
            let i = o + k;
            let dq = if k < 3 { du[k] } else { theta[k - 3] };
            if p.statics.constrained[i] {
                let (v, a) = match (&prescribed, k < 3) {
                    (Some(m), true) => (m.velocity_m_per_s[k], m.acceleration_m_per_s2[k]),
                    (Some(_), false) => turning.map_or((0.0, 0.0), |r| {
                        (
                            r.angular_velocity_rad_per_s[k - 3],
                            r.angular_acceleration_rad_per_s2[k - 3],
                        )
                    }),
                    _ => (0.0, 0.0),
                };
                v1[i] = v;
                a1[i] = a;
            } else {
                v1[i] = c.velocity(dt, dq, start.velocity[i], start.acceleration[i]);
                a1[i] = c.acceleration(dt, dq, start.velocity[i], start.acceleration[i]);
            }
        }
    }
    (v1, a1, thetas)
}

/// The kinematics at `config` against [`per_dof_kinematics`], bit for bit.
fn assert_kinematics_match(p: &mut DynamicProblem, config: &Configuration, what: &str) {
    p.kinematics(config);
    let (v1, a1, theta) = per_dof_kinematics(p, config);
    assert_eq!(bits(&p.work.v1), bits(&v1), "{what}: v₁");
    assert_eq!(bits(&p.work.a1), bits(&a1), "{what}: a₁");
    assert_eq!(vector_bits(&p.work.theta), vector_bits(&theta), "{what}: θ");
}

#[test]
fn mass_product_and_kinematics_equal_the_per_dof_forms_bit_for_bit() {
    let analysis = analysis();
    let (statics, config) = static_start(&analysis);
    let d = analysis.model.dynamics.as_ref().expect("dynamics");
    let line = &statics.line;
    let mut p = dynamic_problem(&analysis, d, &statics, &config);
    assert!(p.consistent_mass && !p.moving_ends.is_empty());
    let mut a = Assembly::new(line);
    let mut s = p.initial_state(&config, 0.0, &mut a);
    let settings = loop_settings(d).newton;
    let mut c = config.clone();
    let n = p.ndof();
    let x: Vec<f64> = (0..n)
        .map(|i| (0.7 * i as f64).sin() * 10f64.powi(i as i32 % 5 - 2))
        .collect();
    let mut moved = false;
    for step in 1..=10 {
        p.begin_step(&s, d.time_step_s, &mut c);
        for v in [&x, &s.velocity, &s.acceleration] {
            let mut y = vec![f64::NAN; n];
            p.mass_times(v, &mut y);
            assert_eq!(bits(&y), bits(&dense_mass_times(&p, v)), "step {step}: M·x");
        }
        assert_kinematics_match(&mut p, &c, &format!("step {step}, predicted"));
        solve(&mut p, &mut c, &settings, &mut a).expect("step converges");
        assert_kinematics_match(&mut p, &c, &format!("step {step}, converged"));
        moved |= p.work.theta.iter().any(|t| t.norm() > 1e-6);
        s = p.finish_step(&c);
    }
    assert!(moved, "the nodes turn");
}
