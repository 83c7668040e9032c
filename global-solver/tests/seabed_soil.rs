//! The soil's elastic shear stiffness before Coulomb sliding
//! (`friction.{axial,lateral}_shear_stiffness_n_m2`) and the grid seabed, against closed
//! forms through the library's statics:
//!
//! - a pipe on the seabed pulled axially by an end force below sliding: the displacement
//!   along it is a bar on an elastic foundation, u(x) = F/(EA·λ)·e^{−λx}, λ = √(k_a/EA)
//!   (1 % of u(0));
//! - dragged far beyond the elastic displacement: it slides and the pull is μ_a·w·L (1e-3);
//! - a lateral point load in stick: Hetényi's beam on a lateral elastic foundation k_l
//!   (1 % of the deflection under the load);
//! - the node's force and the whole line's tangent against central differences (stick and
//!   slip, anisotropic k and μ, partial contact);
//! - a grid encoding a plane slope is the inclined plane, a grid constant in y the profile.

mod seabed_common;

mod reference;
use global_solver::statics::StaticsOutcome;
use reference::HetenyiBeam;
use seabed_common::*;
use serde_json::{json, Value};

const G: f64 = 9.80665;
const DEPTH: f64 = 200.0;
const OD: f64 = 0.25;
const MASS: f64 = 100.0;
const K_SOIL: f64 = 2.0e5;
const MU_A: f64 = 0.4;
const MU_L: f64 = 0.7;

fn weight() -> f64 {
    submerged_weight(MASS, OD, 0.0, 0.0, 1025.0, G)
}

/// The centreline height of a pipe resting on the flat seabed at its equilibrium embedment.
fn z0() -> f64 {
    -DEPTH - weight() / (K_SOIL * OD)
}

/// A straight pipe along x on the seabed at the equilibrium embedment (every node carries
/// w per unit length), with shear stiffnesses `k_a`, `k_l`, axial stiffness `ea`, bending
/// stiffness `ei`, element length `el`.
#[allow(clippy::too_many_arguments)]
fn pipe(
    length: f64,
    el: f64,
    (k_a, k_l): (f64, f64),
    (ea, ei): (f64, f64),
    (end_a, end_b): (&str, &str),
    loads: Value,
    stages: Value,
) -> Value {
    let z = z0();
    json!({
        "environment": {"water_depth_m": DEPTH, "seabed": {"contact_at": "centreline",
            "normal_stiffness_n_per_m3": K_SOIL,
            "friction": {"axial_coefficient": MU_A, "lateral_coefficient": MU_L,
                         "axial_shear_stiffness_n_m2": k_a,
                         "lateral_shear_stiffness_n_m2": k_l}}},
        "line_types": [{"name": "pipe", "mass_kg_per_m": MASS, "outer_diameter_m": OD,
            "ea_n": ea, "gj_nm2": 1e6, "bending": {"linear": {"ei_nm2": ei}}}],
        "lines": [{"name": "pipe",
            "end_a": {"position_m": [0.0, 0.0, z], "condition": end_a},
            "end_b": {"position_m": [length, 0.0, z], "condition": end_b},
            "sections": [{"line_type": "pipe", "length_m": length, "segment_length_m": el}]}],
        "loads": loads,
        "stages": stages
    })
}

fn point_load(arc_length_m: f64, force_n: [f64; 3]) -> Value {
    json!({"point_loads": [{"name": "P", "arc_length_m": arc_length_m, "force_n": force_n}]})
}

fn weight_then_load() -> Value {
    json!([{"name": "weight", "increments": 2, "point_load_factors": {"P": 0.0}},
           {"name": "load", "increments": 2, "point_load_factors": {"P": 1.0}}])
}

#[test]
fn end_force_in_stick_is_a_bar_on_an_elastic_foundation() {
    // EA = 1e6 N, k_a = 4e4 N/m² (λ = 0.2 1/m), L = 60 m (λL = 12: semi-infinite to 6e-6),
    // 0.25 m elements (λh = 0.05: the lumped springs' error (λh)²/12 = 2e-4). F = half the
    // end force at which the first node would slide (F·λ = μ_a·w), in −x at end A, both ends
    // free. Tolerance: 1 % of u(0) at every node.
    let (length, el, ea, k_a): (f64, f64, f64, f64) = (60.0, 0.25, 1.0e6, 4.0e4);
    let lambda = (k_a / ea).sqrt();
    let f = 0.5 * MU_A * weight() / lambda;
    let m = model(pipe(
        length,
        el,
        (k_a, 2.0e5),
        (ea, 1e5),
        ("free", "free"),
        point_load(0.0, [-f, 0.0, 0.0]),
        weight_then_load(),
    ));
    let o = solve(&m);
    let (before, after) = (&o.stages[0].results.nodes, &o.stages[1].results.nodes);
    let u0 = f / (ea * lambda);
    let mut worst: f64 = 0.0;
    for (a, b) in before.iter().zip(after) {
        let u = a.position_m[0] - b.position_m[0];
        let exact = u0 * (-lambda * a.arc_length_m).exp();
        worst = worst.max((u - exact).abs());
    }
    let end = before[0].position_m[0] - after[0].position_m[0];
    println!(
        "bar on an elastic foundation (λ = {lambda}, h = {el} m, F = {f:.3} N): u(0) = {end:.6e} \
         m vs F/(EAλ) = {u0:.6e} m ({:.2e}); worst node error {:.2e} of u(0); iterations per \
         increment {:?}",
        (end - u0) / u0,
        worst / u0,
        iterations_per_increment(&o)
    );
    assert!(worst < 0.01 * u0, "{}", worst / u0);
}

#[test]
fn dragged_beyond_the_elastic_range_the_pipe_slides_at_mu_w_l() {
    // End B clamped and moved 0.1 m along the pipe (the elastic range μ_a·w/k_a is 4.9 mm,
    // the stretch under μ_a·w·L 0.7 mm); end A free; 1 m elements, 60 m. The support holds
    // the whole friction: μ_a·w·L within 1e-3.
    let length = 60.0;
    let z = z0();
    let stages = json!([{"name": "weight", "increments": 2},
        {"name": "drag", "increments": 4,
         "move_ends": [{"end": "B", "to_m": [length + 0.1, 0.0, z]}]}]);
    let m = model(pipe(
        length,
        1.0,
        (4.0e4, 2.0e5),
        (5e8, 1e5),
        ("free", "fixed"),
        json!({}),
        stages,
    ));
    let o = solve(&m);
    let rx = o.stages[1].results.end_reactions[1].force_n[0];
    let expect = MU_A * weight() * length;
    println!(
        "axial drag with soil shear stiffness: pull {rx:.6} N vs μ_a·w·L = {expect:.6} N ({:.2e}); \
         iterations per increment {:?}",
        (rx - expect) / expect,
        iterations_per_increment(&o)
    );
    assert!((rx - expect).abs() < 1e-3 * expect);
}

#[test]
fn lateral_point_load_in_stick_matches_hetenyi() {
    // EI = 1e5 N·m², k_l = 1e5 N/m²: β = (k_l/(4EI))^¼ = 0.707 1/m; 40 m pipe (±14β⁻¹),
    // 0.125 m elements (βh = 0.088); P = half the load at which the node under it would
    // slide (k_l·w(0) = μ_l·w, w(0) = Pβ/(2k_l)), sideways at mid-length, both ends free.
    // Tolerance 1 % of w(0) at every node within ±4 m, 1 % on w(0).
    let (length, el, ei, k_l) = (40.0, 0.125, 1.0e5, 1.0e5);
    let h = HetenyiBeam::new(1.0, ei, k_l);
    let beta = h.beta_per_m();
    let p = 0.5 * 2.0 * MU_L * weight() / beta;
    let h = HetenyiBeam::new(p, ei, k_l);
    let m = model(pipe(
        length,
        el,
        (4.0e4, k_l),
        (5e8, ei),
        ("free", "free"),
        point_load(length / 2.0, [0.0, p, 0.0]),
        weight_then_load(),
    ));
    let o = solve(&m);
    let (before, after) = (&o.stages[0].results.nodes, &o.stages[1].results.nodes);
    let w0_ref = h.deflection_m(0.0);
    let mut worst: f64 = 0.0;
    let mut w0 = f64::NAN;
    for (a, b) in before.iter().zip(after) {
        let x = a.arc_length_m - length / 2.0;
        let w = b.position_m[1] - a.position_m[1];
        if x.abs() < 1e-9 {
            w0 = w;
        }
        if x.abs() < 4.0 {
            worst = worst.max((w - h.deflection_m(x)).abs());
        }
    }
    println!(
        "Hetényi lateral (β = {beta:.4} 1/m, h = {el} m, P = {p:.2} N): w(0) = {w0:.6e} m vs \
         {w0_ref:.6e} m ({:.2e}); worst within ±4 m {:.2e} of w(0)",
        (w0 - w0_ref) / w0_ref,
        worst / w0_ref
    );
    assert!(((w0 - w0_ref) / w0_ref).abs() < 0.01);
    assert!(worst < 0.01 * w0_ref);
}

/// The friction of one node and its derivatives against central differences.
mod nodal {
    use global_solver::seabed::{
        nodal_soil_friction, FrictionAnchor, NodalFriction, Seabed, SoilShearFriction,
    };
    use nalgebra::{Matrix3, Vector3};

    const SOIL: SoilShearFriction = SoilShearFriction {
        axial_coefficient: 0.4,
        lateral_coefficient: 0.9,
        axial_shear_stiffness_n_m2: 3.0e4,
        lateral_shear_stiffness_n_m2: 2.5e5,
    };

    fn at(x: &Vector3<f64>, t: &Vector3<f64>, n: f64, l: f64, a: &FrictionAnchor) -> NodalFriction {
        let s = Seabed::plane(0.0, 0.0, 100.0, 35.0, 4.0);
        let mut trial = FrictionAnchor::default();
        nodal_soil_friction(&s, x, t, n, l, a, &SOIL, &mut trial)
    }

    fn check(offset: Vector3<f64>, sliding: bool) {
        let s = Seabed::plane(0.0, 0.0, 100.0, 35.0, 4.0);
        use global_solver::seabed::SeabedSurface;
        let x = Vector3::new(3.0, -2.0, s.height_at(3.0, -2.0) - 0.01);
        let t = Vector3::new(0.9, 0.35, 0.1);
        let (n, l) = (800.0, 0.7);
        let anchor = FrictionAnchor {
            anchor_m: Some(x - offset),
        };
        let f = at(&x, &t, n, l, &anchor);
        assert_eq!(f.sliding, sliding);
        let h = 1e-7;
        let mut dx = Matrix3::zeros();
        let mut dt = Matrix3::zeros();
        for j in 0..3 {
            let mut e = Vector3::zeros();
            e[j] = h;
            dx.set_column(
                j,
                &((at(&(x + e), &t, n, l, &anchor).force_n
                    - at(&(x - e), &t, n, l, &anchor).force_n)
                    / (2.0 * h)),
            );
            dt.set_column(
                j,
                &((at(&x, &(t + e), n, l, &anchor).force_n
                    - at(&x, &(t - e), n, l, &anchor).force_n)
                    / (2.0 * h)),
            );
        }
        let dn = (at(&x, &t, n + 1e-3, l, &anchor).force_n
            - at(&x, &t, n - 1e-3, l, &anchor).force_n)
            / 2e-3;
        let dl = (at(&x, &t, n, l + 1e-7, &anchor).force_n
            - at(&x, &t, n, l - 1e-7, &anchor).force_n)
            / 2e-7;
        let scale = f.d_force_d_x.amax();
        let ex = (f.d_force_d_x - dx).amax() / scale;
        let et = (f.d_force_d_pipe_direction - dt).amax() / f.force_n.norm();
        let en = (f.d_force_d_normal_force - dn).amax() / (f.force_n.norm() / n);
        let el = (f.d_force_d_contact_length - dl).amax() / (f.force_n.norm() / l);
        println!(
            "soil shear node ({}): |F| = {:.3} N; relative errors ∂x {ex:.1e}, ∂t {et:.1e}, \
             ∂N {en:.1e}, ∂l {el:.1e}",
            if sliding { "slip" } else { "stick" },
            f.force_n.norm()
        );
        for e in [ex, et, en, el] {
            assert!(e < 1e-6, "{e}");
        }
    }

    #[test]
    fn stick_and_slip_derivatives_match_finite_differences() {
        // N = 800 N over l = 0.7 m: stick below |F| ≈ μN (axial 320 N: u_a ≈ 15 mm, lateral
        // 720 N: u_l ≈ 4 mm).
        check(Vector3::new(0.003, 0.001, 0.0), false);
        check(Vector3::new(0.05, -0.04, 0.0), true);
    }

    #[test]
    fn slip_returns_onto_the_ellipse_and_drags_the_anchor_to_the_returned_force() {
        let s = Seabed::flat(100.0);
        let x = Vector3::new(0.0, 0.0, -100.01);
        let (n, l) = (800.0, 0.7);
        let anchor = FrictionAnchor {
            anchor_m: Some(x - Vector3::new(0.05, 0.03, 0.0)),
        };
        let mut trial = FrictionAnchor::default();
        let f = nodal_soil_friction(&s, &x, &Vector3::x(), n, l, &anchor, &SOIL, &mut trial);
        let ellipse = (f.force_n.x / (SOIL.axial_coefficient * n)).powi(2)
            + (f.force_n.y / (SOIL.lateral_coefficient * n)).powi(2);
        // The springs from the dragged anchor give the returned force.
        let u = x - trial.anchor_m.unwrap();
        let elastic = -l
            * Vector3::new(
                SOIL.axial_shear_stiffness_n_m2 * u.x,
                SOIL.lateral_shear_stiffness_n_m2 * u.y,
                0.0,
            );
        println!(
            "slip: ellipse {ellipse:.15}, elastic − returned {:.2e} N",
            (elastic - f.force_n).norm()
        );
        assert!(f.sliding && (ellipse - 1.0).abs() < 1e-12);
        assert!((elastic - f.force_n).norm() < 1e-9 * f.force_n.norm());
        // Starting from the dragged anchor the node sticks with the same force.
        let mut again = FrictionAnchor::default();
        let g = nodal_soil_friction(&s, &x, &Vector3::x(), n, l, &trial, &SOIL, &mut again);
        assert!((g.force_n - f.force_n).norm() < 1e-9 * f.force_n.norm());
    }
}

/// The whole line with soil shear friction: the assembled tangent (normal contact, friction,
/// the couplings through N, the contact length and the pipe direction) against central
/// differences, on the Hermite shape and on the chord.
mod line_level {
    use super::seabed_common::line_tangent::{
        evaluate, finite_difference_jacobian, wavy_line, NODES,
    };
    use global_solver::seabed::{ContactShape, Seabed, SeabedLoad, SoilShearFriction};

    #[test]
    fn line_tangent_with_soil_shear_friction_matches_finite_differences() {
        // A wavy line on a 5° slope, nodes 0–4 2–7 cm into the soil, 5–6 lifting off (the
        // contact ends inside element 4–5 move with the nodes), tilted tangents; anchors:
        // sticking (0–1, 1 mm away), sliding (2–3, 20 cm away), none (4).
        let seabed = Seabed::plane(0.0, 0.0, 300.0, 20.0, 5.0);
        let soil = SoilShearFriction {
            axial_coefficient: 0.4,
            lateral_coefficient: 1.1,
            axial_shear_stiffness_n_m2: 3.0e4,
            lateral_shear_stiffness_n_m2: 2.0e5,
        };
        for shape in [ContactShape::Hermite, ContactShape::Chord] {
            let mut load = SeabedLoad::new(3.0e5, Some(soil));
            load.contact_at = global_solver::seabed::ContactAt::OuterSurface;
            load.contact_shape = shape;
            let (q, t0, committed) = wavy_line(&seabed, [0.001, 0.2]);
            let base = evaluate(&seabed, &load, &q, &t0, &committed);
            let mut fd = finite_difference_jacobian(&seabed, &load, &q, &t0, &committed, 1e-7);
            if shape == ContactShape::Chord {
                // The chord contact has no rotation DOFs: compare the translations only.
                for i in 0..6 * NODES {
                    for j in 0..6 * NODES {
                        if i % 6 >= 3 || j % 6 >= 3 {
                            fd[(i, j)] = 0.0;
                        }
                    }
                }
            }
            let err = (&base.jac - &fd).amax() / base.jac.amax();
            println!(
                "line seabed tangent ({shape:?}, soil shear friction): relative error {err:.2e}"
            );
            assert!(err < 1e-6, "{shape:?} {err}");
            assert!(base.trial[3] != committed[3] && base.trial[0] == committed[0]);
        }
    }
}

/// A touchdown riser on the given seabed shape (the profile test's riser).
fn riser(shape: Value) -> StaticsOutcome {
    let depth = 300.0;
    let m = model(json!({
        "environment": {"water_depth_m": depth,
            "seabed": {"shape": shape, "normal_stiffness_n_per_m3": 1e6}},
        "line_types": [{"name": "pipe", "mass_kg_per_m": 89.4, "outer_diameter_m": 0.2566,
            "ea_n": 3.49e8, "gj_nm2": 2.46e6, "bending": {"linear": {"ei_nm2": 6.1e4}}}],
        "lines": [{"name": "riser",
            "end_a": {"position_m": [0.0, 0.0, -depth], "condition": "pinned"},
            "end_b": {"position_m": [100.0, 20.0, 50.0 - depth], "condition": "pinned"},
            "sections": [{"line_type": "pipe", "length_m": 120.0, "segment_length_m": 0.5}],
            "initial_shape": "catenary"}],
        "stages": [{"name": "weight", "increments": "auto"}]
    }));
    solve(&m)
}

fn largest_distance(a: &StaticsOutcome, b: &StaticsOutcome) -> f64 {
    let (a, b) = (
        &a.stages[0].configuration.positions,
        &b.stages[0].configuration.positions,
    );
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
}

#[test]
fn grid_encoding_a_plane_is_the_inclined_plane() {
    // A plane rising 2° towards azimuth 30° (depth 300 at the origin), sampled on an uneven
    // 4 × 3 grid covering the riser's footprint: the bilinear grid is the plane exactly.
    // Measured against the inclined plane node by node; tolerance 1e-9 m.
    let (sp, cp) = 30f64.to_radians().sin_cos();
    let t = 2f64.to_radians().tan();
    let xs = [-40.0, 10.0, 70.0, 160.0];
    let ys = [-30.0, 15.0, 60.0];
    let depth: Vec<Vec<f64>> = ys
        .iter()
        .map(|y| xs.iter().map(|x| 300.0 - t * (x * cp + y * sp)).collect())
        .collect();
    let plane = riser(json!({"kind": "plane", "slope_direction_deg": 30, "slope_angle_deg": 2}));
    let grid = riser(json!({"kind": "grid", "x_m": xs, "y_m": ys, "depth_m": depth}));
    let worst = largest_distance(&plane, &grid);
    println!("plane-encoding grid vs inclined plane: largest node distance {worst:.2e} m");
    assert!(worst < 1e-9, "{worst}");
}

#[test]
fn grid_constant_across_is_the_profile() {
    // A profile along x with a dip and a rise; the grid repeats it on three rows of y.
    // Depth 300 m at the anchor (x = 0); the touchdown zone crosses a 0.6 m dip.
    let points = [
        [-50.0, 300.2],
        [0.0, 300.0],
        [30.0, 300.6],
        [60.0, 299.8],
        [200.0, 299.0],
    ];
    let xs: Vec<f64> = points.iter().map(|p| p[0]).collect();
    let row: Vec<f64> = points.iter().map(|p| p[1]).collect();
    let profile = riser(json!({"kind": "profile", "points_m": points}));
    let grid = riser(json!({"kind": "grid", "x_m": xs, "y_m": [-40.0, 5.0, 70.0],
        "depth_m": [row.clone(), row.clone(), row]}));
    let worst = largest_distance(&profile, &grid);
    // The clearances agree to round-off (unit test `grid_constant_across_is_the_profile`
    // in `surface.rs`, 1e-12); the equilibria differ by the round-off floor of the residual
    // over the soft lateral mode of a frictionless line (measured 2.7e-9 m, the same with
    // 1000× tighter Newton tolerances). Tolerance 1e-8 m, as the profile against the plane.
    println!("grid constant in y vs profile: largest node distance {worst:.2e} m");
    assert!(worst < 1e-8, "{worst}");
}

#[test]
fn a_model_with_both_mobilisations_is_refused_with_the_json_path() {
    let mut m = pipe(
        60.0,
        1.0,
        (4.0e4, 2.0e5),
        (5e8, 1e5),
        ("free", "fixed"),
        json!({}),
        json!([{"name": "weight", "increments": 1}]),
    );
    m["environment"]["seabed"]["friction"]["mobilisation_distance_m"] = json!(0.01);
    let model: global_solver::input::Model = serde_json::from_value(m.clone()).unwrap();
    let v = global_solver::input::validate(&model);
    let all: Vec<String> = v.as_slice().iter().map(|x| x.to_string()).collect();
    assert_eq!(all.len(), 1, "{all:?}");
    assert!(
        all[0].starts_with("environment.seabed.friction.mobilisation_distance_m: give either"),
        "{all:?}"
    );
    // Neither: refused at `…friction`; a lone shear stiffness: the missing one is named.
    let friction = &mut m["environment"]["seabed"]["friction"];
    let obj = friction.as_object_mut().unwrap();
    obj.remove("mobilisation_distance_m");
    obj.remove("lateral_shear_stiffness_n_m2");
    let model: global_solver::input::Model = serde_json::from_value(m).unwrap();
    let v = global_solver::input::validate(&model);
    let all: Vec<String> = v.as_slice().iter().map(|x| x.to_string()).collect();
    assert!(
        all.iter()
            .any(|s| s
                .starts_with("environment.seabed.friction.lateral_shear_stiffness_n_m2: missing")),
        "{all:?}"
    );
}
