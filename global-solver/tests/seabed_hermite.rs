//! The Winkler seabed on the element's Hermite shape (`loads::seabed::hermite`):
//! - its 12 × 12 tangent (translations and spatial rotations of both nodes) against central
//!   finite differences, on a sloped seabed with a curved, partly penetrating element;
//! - Hetényi's infinite beam on an elastic foundation at β·l = 0.4 (the chord-wise penalty's
//!   (β·l)²/12 = 1.3 % error case) within 0.1 %, contact at the outer surface;
//! - the peak penetration under a touchdown riser on stiff soil (k = 1e7 N/m³) at 1 m
//!   elements against the same riser at 0.0625 m elements.

mod seabed_common;

mod reference;
use global_solver::element::exp_map;
use global_solver::seabed::{element_hermite_contact, HermiteShape, Seabed, SeabedSurface};
use global_solver::statics::StaticsOutcome;
use nalgebra::{SMatrix, SVector, Vector3};
use reference::HetenyiBeam;
use seabed_common::*;
use serde_json::json;

const G: f64 = 9.80665;

/// The element with its 12 generalised coordinates perturbed by `dq` (translations added,
/// rotations applied on the left to the tangents).
fn shape(base: &HermiteShape, dq: &SVector<f64, 12>) -> HermiteShape {
    let v = |i: usize| Vector3::new(dq[i], dq[i + 1], dq[i + 2]);
    HermiteShape::new(
        base.x[0] + v(0),
        base.x[1] + v(6),
        exp_map(&v(3)) * base.t[0],
        exp_map(&v(9)) * base.t[1],
    )
}

#[test]
fn hermite_contact_tangent_matches_finite_differences() {
    let seabed = Seabed::plane(0.0, 0.0, 100.0, 25.0, 8.0);
    let n = seabed.normal_at(0.0, 0.0);
    let on = |x: f64, y: f64| Vector3::new(x, y, seabed.height_at(x, y));
    // A 2 m element: node 1 4 cm into the soil, node 2 6 cm above it, tangents bent 0.2 rad
    // down and 0.1 rad sideways: contact over part of the element only, roots inside it.
    let (x1, x2) = (on(1.0, 0.5) - 0.04 * n, on(2.9, 1.1) + 0.06 * n);
    let e = (x2 - x1).normalize();
    let side = n.cross(&e).normalize();
    let t1 = exp_map(&(0.2 * side)) * e;
    let t2 = exp_map(&(-0.15 * side + 0.1 * n)) * e;
    let base = HermiteShape::new(x1, x2, t1, t2);
    let (d, k, offset) = (0.3, 2.0e6, 0.02);
    let eval = |dq: &SVector<f64, 12>| {
        element_hermite_contact(&seabed, &shape(&base, dq), d, k, offset, [true, false])
    };
    let c = eval(&SVector::zeros());
    assert!(c.touching && c.penetration_m[0] > 0.0 && c.penetration_m[1] < 0.0);
    let h = 1e-7;
    let mut fd = SMatrix::<f64, 12, 12>::zeros();
    let mut fd_normal = [SVector::<f64, 12>::zeros(); 2];
    for j in 0..12 {
        let mut dq = SVector::<f64, 12>::zeros();
        dq[j] = h;
        let (p, m) = (eval(&dq), eval(&-dq));
        fd.set_column(j, &((p.force - m.force) / (2.0 * h)));
        for (a, col) in fd_normal.iter_mut().enumerate() {
            col[j] = (p.nodal_normal_force_n[a] - m.nodal_normal_force_n[a]) / (2.0 * h);
        }
    }
    let err = (c.d_force - fd).amax() / c.d_force.amax();
    let err_n = (0..2)
        .map(|a| (c.d_nodal_normal_force[a] - fd_normal[a]).amax())
        .fold(0.0, f64::max)
        / c.d_nodal_normal_force[0].amax();
    // Equilibrium of the element load: the forces sum to the integrated reaction along n.
    let total = c.force.fixed_rows::<3>(0) + c.force.fixed_rows::<3>(6);
    let normal_sum = c.nodal_normal_force_n[0] + c.nodal_normal_force_n[1];
    println!(
        "Hermite contact tangent: relative error vs central differences {err:.2e} (forces), \
         {err_n:.2e} (nodal normal forces); Σ forces {:.6} N along n, Σ nodal normal {normal_sum:.6} N",
        total.dot(&n)
    );
    assert!(err < 1e-6, "{err}");
    assert!(err_n < 1e-6, "{err_n}");
    assert!((total - normal_sum * n).norm() < 1e-9 * normal_sum);
}

#[test]
fn hermite_contact_of_a_clear_element_is_zero() {
    let seabed = Seabed::flat(50.0);
    let s = HermiteShape::new(
        Vector3::new(0.0, 0.0, -49.0),
        Vector3::new(1.0, 0.0, -49.0),
        Vector3::new(1.0, 0.0, -0.3),
        Vector3::new(1.0, 0.0, 0.3),
    );
    // Centreline 1 m above the seabed, a 0.3 rad sag: the curve dips 1·(0.3·4/27)·… ≈ 7 cm.
    let c = element_hermite_contact(&seabed, &s, 0.3, 1e6, 0.15, [false; 2]);
    assert!(!c.touching);
    assert_eq!(c.force, SVector::<f64, 12>::zeros());
    // 0.9 m down: the middle of the sagging element touches, the nodes do not.
    let low = HermiteShape::new(
        s.x[0] - Vector3::new(0.0, 0.0, 0.83),
        s.x[1] - Vector3::new(0.0, 0.0, 0.83),
        s.t[0],
        s.t[1],
    );
    let c = element_hermite_contact(&seabed, &low, 0.3, 1e6, 0.15, [false; 2]);
    assert!(c.touching && c.penetration_m[0] < 0.0 && c.penetration_m[1] < 0.0);
    assert!(c.force[2] > 0.0 && c.force[8] > 0.0);
}

/// Hetényi's beam (a 80 m pipe on the seabed, a point load at mid-length) with `elements`
/// elements and the contact integrated on `contact_shape`: (relative error of the deflection
/// under the load, of the moment under the load, β·l).
fn hetenyi(elements: usize, contact_shape: &str) -> (f64, f64, f64) {
    const DEPTH: f64 = 100.0;
    const OD: f64 = 0.3;
    const MASS: f64 = 180.0;
    const K_SOIL: f64 = 1.0e6;
    const EI: f64 = 1.0e6;
    const LENGTH: f64 = 80.0;
    const LOAD: f64 = 10.0e3;
    let el = LENGTH / elements as f64;
    let w = submerged_weight(MASS, OD, 0.0, 0.0, 1025.0, G);
    let kf = K_SOIL * OD;
    let d0 = w / kf;
    // Contact at the outer surface: the centreline rests OD/2 above the seabed, less d0.
    let z = -DEPTH + OD / 2.0 - d0;
    let m = model(json!({
        "environment": {"water_depth_m": DEPTH, "seabed": {"normal_stiffness_n_per_m3": K_SOIL,
            "contact_at": "outer_surface", "contact_shape": contact_shape}},
        "line_types": [{"name": "pipe", "mass_kg_per_m": MASS, "outer_diameter_m": OD,
            "ea_n": 5e9, "gj_nm2": 1e6, "bending": {"linear": {"ei_nm2": EI}}}],
        "lines": [{"name": "pipe",
            "end_a": {"position_m": [0.0, 0.0, z], "condition": "free"},
            "end_b": {"position_m": [LENGTH, 0.0, z], "condition": "fixed"},
            "sections": [{"line_type": "pipe", "length_m": LENGTH, "segment_length_m": el}]}],
        "loads": {"point_loads": [{"name": "P", "arc_length_m": LENGTH / 2.0,
            "force_n": [0.0, 0.0, -LOAD]}]},
        "stages": [{"name": "weight and load", "increments": 2}]
    }));
    let o = solve(&m);
    let h = HetenyiBeam::new(LOAD, EI, kf);
    let nodes = &o.stages[0].results.nodes;
    let mid = o.line.mesh.node_at(LENGTH / 2.0);
    let w0 = z - nodes[mid].position_m[2];
    let m0 = nodes[mid].bending_moment_nm;
    (
        (w0 - h.deflection_m(0.0)) / h.deflection_m(0.0),
        (m0 - h.bending_moment_nm(0.0)) / h.bending_moment_nm(0.0),
        h.beta_per_m() * el,
    )
}

#[test]
fn hetenyi_beam_at_beta_l_0_4_within_0_1_percent() {
    // β = (k·D/4EI)^¼ = 0.5233 1/m; 104 elements of 0.769 m: β·l = 0.402. Tolerance 0.1 % on
    // the deflection under the load (the chord-wise contact is (β·l)²/12 ≈ 1.3 % off, checked
    // so that the test can tell the two apart). The nodal moment under the load is recovered
    // by extrapolating the two Gauss points of the elements to the kink of the moment
    // diagram, which is O((β·l)²) (−2.6 % here, with either contact; 0.5 % at β·l = 0.13 in
    // `seabed_hetenyi_beam`): bounded at 3 %, a check of the recovery, not of the contact.
    let (dw, dm, bl) = hetenyi(104, "hermite");
    let (dw_chord, dm_chord, _) = hetenyi(104, "chord");
    println!(
        "Hetényi at β·l = {bl:.3}: Hermite contact: deflection error {dw:+.2e}, moment error \
         {dm:+.2e}; chord contact: deflection error {dw_chord:+.2e} ((β·l)²/12 = {:.2e}), \
         moment error {dm_chord:+.2e}",
        bl * bl / 12.0
    );
    assert!(dw.abs() < 1e-3, "{dw}");
    assert!(dm.abs() < 3e-2, "{dm}");
    assert!(dw_chord.abs() > 0.5 * bl * bl / 12.0, "{dw_chord}");
}

/// A catenary riser (EI = 6.1e4 N·m², OD 0.2566 m) from an anchor on stiff soil (k = 1e7)
/// to a pinned hang-off, with `el` m elements.
fn stiff_soil_riser(el: f64, contact_shape: &str) -> StaticsOutcome {
    let m = model(json!({
        "environment": {"water_depth_m": 300.0,
            "seabed": {"normal_stiffness_n_per_m3": 1e7, "contact_at": "centreline",
                "contact_shape": contact_shape}},
        "line_types": [{"name": "pipe", "mass_kg_per_m": 89.4, "outer_diameter_m": 0.2566,
            "inner_diameter_m": 0.1778, "contents_density_kg_per_m3": 800.0,
            "ea_n": 3.49e8, "gj_nm2": 2.46e6, "bending": {"linear": {"ei_nm2": 6.1e4}}}],
        "lines": [{"name": "riser",
            "end_a": {"position_m": [0.0, 0.0, -300.0], "condition": "pinned"},
            "end_b": {"position_m": [100.0, 0.0, -250.0], "condition": "pinned"},
            "sections": [{"line_type": "pipe", "length_m": 120.0, "segment_length_m": el}],
            "initial_shape": "catenary"}],
        "stages": [{"name": "weight", "increments": "auto"}]
    }));
    solve(&m)
}

/// Largest penetration below z = −300 m, along the Hermite shape of every element, m.
fn peak_penetration(o: &StaticsOutcome) -> f64 {
    let st = o.stages.last().unwrap();
    let (line, config) = (&o.line, &st.configuration);
    let mut worst: f64 = 0.0;
    for (me, e) in line.mesh.elements.iter().zip(&line.elements) {
        let t = me
            .nodes
            .map(|n| config.rotations[n] * (e.frame * Vector3::x()));
        let [a, b] = me.nodes;
        let s = HermiteShape::new(config.positions[a], config.positions[b], t[0], t[1]);
        for i in 0..=20 {
            worst = worst.max(-300.0 - s.point(i as f64 / 20.0).z);
        }
    }
    worst
}

#[test]
fn peak_penetration_near_touchdown_is_right_on_a_1_m_mesh() {
    // k = 1e7 N/m³: the soil-side decay length (4EI/(k·D))^¼ = 0.40 m, shorter than the
    // 1 m elements. Reference: the Hermite contact at 0.0625 m elements (converged: the
    // 0.125 m mesh is within 0.1 % of it). Tolerance 1.5 % at 1 m elements (measured +0.97 %;
    // the chord contact, printed for comparison, is off by tens of per cent).
    let fine = peak_penetration(&stiff_soil_riser(0.0625, "hermite"));
    let half = peak_penetration(&stiff_soil_riser(0.125, "hermite"));
    let coarse = peak_penetration(&stiff_soil_riser(1.0, "hermite"));
    let chord_run = stiff_soil_riser(1.0, "chord");
    let chord = peak_penetration(&chord_run);
    let chord_nodal = chord_run.stages[0]
        .results
        .nodes
        .iter()
        .map(|n| -300.0 - n.position_m[2])
        .fold(0.0, f64::max);
    let rel = |v: f64| (v - fine) / fine;
    println!(
        "peak penetration: 0.0625 m mesh {fine:.6e} m; 0.125 m {:+.2e}; 1 m Hermite {:+.2e}, \
         1 m chord {:+.2e} (at its nodes {:+.2e})",
        rel(half),
        rel(coarse),
        rel(chord),
        rel(chord_nodal)
    );
    assert!(rel(half).abs() < 1e-3);
    assert!(rel(coarse).abs() < 1.5e-2, "{}", rel(coarse));
}

/// The whole-line assembly with Hermite contact and friction, 6 DOFs per node.
mod line_level {
    use super::seabed_common::line_tangent::{evaluate, finite_difference_jacobian, wavy_line};
    use global_solver::seabed::{FrictionParams, Seabed, SeabedLoad};

    #[test]
    fn line_tangent_with_hermite_contact_and_friction_matches_finite_differences() {
        // A wavy line on a 5° slope, nodes 0–4 2–7 cm into the soil, 5–6 lifting off, with
        // tangents tilted out of the chord; anchors: sticking (0–1), sliding (2–3), none (4).
        let seabed = Seabed::plane(0.0, 0.0, 300.0, 20.0, 5.0);
        let mut load = SeabedLoad::new(
            3.0e5,
            Some(FrictionParams {
                axial_coefficient: 0.4,
                lateral_coefficient: 1.1,
                mobilisation_distance_m: 0.02,
            }),
        );
        load.contact_at = global_solver::seabed::ContactAt::OuterSurface;
        let (q, t0, committed) = wavy_line(&seabed, [0.01, 0.05]);
        let base = evaluate(&seabed, &load, &q, &t0, &committed);
        let fd = finite_difference_jacobian(&seabed, &load, &q, &t0, &committed, 1e-7);
        let err = (&base.jac - &fd).amax() / base.jac.amax();
        println!("line seabed tangent (Hermite, friction, 6 DOF/node): relative error {err:.2e}");
        assert!(err < 1e-6, "{err}");
        assert!(base.trial[3] != committed[3] && base.trial[0] == committed[0]);
    }
}
