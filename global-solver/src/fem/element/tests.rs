//! Patch checks of the co-rotational element: rigid-body motions produce no internal force,
//! and the analytic tangent equals a central finite difference of the internal force.

use super::*;
use crate::fem::evaluation::Want;
use crate::fem::rotation::exp_map;
use crate::fem::section_law::SectionLaw;
use nalgebra::UnitQuaternion;

fn props() -> LocalProperties {
    LocalProperties {
        length_m: 2.0,
        ea_n: 1e7,
        gj_nm2: 4e5,
        law: SectionLaw::Linear {
            ei_y_nm2: 8e5,
            ei_z_nm2: 5e5,
        },
        stiffener: None,
    }
}

fn respond(n: &ElementNodes) -> ElementResponse {
    let mut trial = Default::default();
    element_response(n, &props(), &Default::default(), &mut trial)
}

fn reference() -> ElementNodes {
    ElementNodes {
        x1: Vector3::new(0.0, 0.0, 0.0),
        x2: Vector3::new(2.0, 0.0, 0.0),
        triad1: UnitQuaternion::identity(),
        triad2: UnitQuaternion::identity(),
    }
}

/// Rigid translation + rotation of the reference element.
fn rigid(t: Vector3<f64>, rot: Vector3<f64>) -> ElementNodes {
    let q = exp_map(&rot);
    let r = reference();
    ElementNodes {
        x1: q * r.x1 + t,
        x2: q * r.x2 + t,
        triad1: q * r.triad1,
        triad2: q * r.triad2,
    }
}

#[test]
fn rigid_body_motion_gives_zero_internal_force() {
    for (t, rot) in [
        (Vector3::new(3.0, -1.0, 7.0), Vector3::zeros()),
        (Vector3::zeros(), Vector3::new(0.0, 0.0, 1.2)),
        (Vector3::new(1.0, 2.0, 3.0), Vector3::new(0.7, -2.1, 1.4)),
        (Vector3::zeros(), Vector3::new(0.0, 3.0, 0.0)),
    ] {
        let r = respond(&rigid(t, rot));
        // Scale: EA·1e-15 for forces, EI/l·1e-15 for moments.
        assert!(r.force.norm() < 1e-6, "{t:?} {rot:?}: {}", r.force.norm());
    }
}

/// A deformed, rotated state: stretched, bent in both planes and twisted.
fn deformed() -> ElementNodes {
    let q = exp_map(&Vector3::new(0.3, -0.8, 1.1));
    ElementNodes {
        x1: Vector3::new(0.1, 0.2, -0.1),
        x2: Vector3::new(0.1, 0.2, -0.1) + q * Vector3::new(2.01, 0.0, 0.0),
        triad1: q * exp_map(&Vector3::new(0.05, 0.12, -0.2)),
        triad2: q * exp_map(&Vector3::new(-0.08, -0.15, 0.25)),
    }
}

fn perturbed(n: &ElementNodes, k: usize, h: f64) -> ElementNodes {
    let mut p = *n;
    let mut v = Vector3::zeros();
    v[k % 3] = h;
    match k / 3 {
        0 => p.x1 += v,
        1 => p.triad1 = exp_map(&v) * p.triad1,
        2 => p.x2 += v,
        _ => p.triad2 = exp_map(&v) * p.triad2,
    }
    p
}

#[test]
fn tangent_matches_finite_difference_of_internal_force() {
    for n in [
        deformed(),
        rigid(Vector3::zeros(), Vector3::new(0.4, 0.2, -0.3)),
    ] {
        let r = respond(&n);
        let scale = r.tangent.amax();
        let h = 1e-6;
        for k in 0..12 {
            let fp = respond(&perturbed(&n, k, h)).force;
            let fm = respond(&perturbed(&n, k, -h)).force;
            let fd = (fp - fm) / (2.0 * h);
            let err = (fd - r.tangent.column(k)).amax();
            assert!(
                err < 1e-6 * scale,
                "column {k}: error {err:e} (scale {scale:e})\nfd = {fd:?}\nK = {:?}",
                r.tangent.column(k)
            );
        }
    }
}

#[test]
fn small_deformation_matches_linear_beam() {
    // Tip rotation about z of a cantilever-like end: m₂z = 4EI_z/l·θ.
    let mut n = reference();
    let th = 1e-6;
    n.triad2 = exp_map(&Vector3::new(0.0, 0.0, th));
    let r = respond(&n);
    let p = props();
    let expected = 4.0 * 5e5 / p.length_m * th;
    assert!((r.force[11] - expected).abs() < 1e-6 * expected);
    assert!((r.force[5] - expected / 2.0).abs() < 1e-6 * expected);
}

/// The frame terms of the tangent dominate here (soft axial, large skew bending and twist,
/// a node turned by 0.9 rad relative to the other): a tighter check than the one above,
/// where EA/l sets the scale.
#[test]
fn tangent_matches_finite_difference_under_large_skew_bending() {
    let p = LocalProperties {
        length_m: 2.0,
        ea_n: 1e5,
        gj_nm2: 3e5,
        law: SectionLaw::Linear {
            ei_y_nm2: 8e5,
            ei_z_nm2: 8e5,
        },
        stiffener: None,
    };
    let resp = |n: &ElementNodes| {
        let mut trial = Default::default();
        element_response(n, &p, &Default::default(), &mut trial)
    };
    let q = exp_map(&Vector3::new(-0.4, 0.7, 0.2));
    let n = ElementNodes {
        x1: Vector3::new(0.3, -0.2, 0.5),
        x2: Vector3::new(0.3, -0.2, 0.5) + q * Vector3::new(1.9, 0.1, -0.15),
        triad1: q * exp_map(&Vector3::new(0.1, -0.25, -0.4)),
        triad2: q * exp_map(&Vector3::new(-0.15, 0.3, 0.45)),
    };
    let r = resp(&n);
    let scale = r.tangent.amax();
    let h = 1e-6;
    let mut worst = 0.0f64;
    for k in 0..12 {
        let fd = (resp(&perturbed(&n, k, h)).force - resp(&perturbed(&n, k, -h)).force) / (2.0 * h);
        worst = worst.max((fd - r.tangent.column(k)).amax());
    }
    assert!(worst < 1e-8 * scale, "error {worst:e} (scale {scale:e})");
}

/// A viscous-like local force and tangent on the 7 local deformations (non-symmetric, every
/// entry set) in the frame of `nodes`, for the fused transformation checks.
fn local_extra(nodes: &ElementNodes) -> LocalForce {
    let force = nalgebra::SVector::<f64, 7>::from_fn(|i, _| 1.0e3 * (i as f64 - 2.5));
    let tangent = nalgebra::SMatrix::<f64, 7, 7>::from_fn(|i, j| {
        1.0e4 * ((i + 1) as f64) / ((j + 2) as f64) + if i == j { 5.0e5 } else { 0.0 }
    });
    LocalForce {
        frame: CorotatedFrame::new(nodes),
        force,
        tangent,
    }
}

/// The force-only transformation is the force of the full one bit for bit (the damping
/// keeps its own nodal force apart with it; residual-only evaluations use it).
#[test]
fn global_force_is_the_force_of_the_full_transformation() {
    for n in [
        deformed(),
        rigid(Vector3::new(1.0, -2.0, 0.5), Vector3::new(0.4, 0.2, -0.3)),
    ] {
        let x = local_extra(&n);
        let frame = CorotatedFrame::new(&n);
        let (f, _) = frame.global_force_and_tangent(&x.force, &x.tangent);
        let mut g = Vector12::zeros();
        frame.write_global_force(&x.force, &mut g);
        assert_eq!(g, f);
    }
}

/// An extra local force transformed with the elastic one (one transformation of the sum,
/// as the dynamics assembles the stiffness-proportional damping) gives the sum of the two
/// transformations: force and tangent to 1e-13 of their largest entries (the
/// transformation is linear in the local pair; only the rounding differs); the elastic
/// local response is unchanged, a residual-only evaluation gives the same force bit for
/// bit, and the extra force's own nodal force is its own transformation bit for bit.
#[test]
fn extra_local_force_is_transformed_as_the_sum_of_both() {
    for n in [
        deformed(),
        rigid(Vector3::zeros(), Vector3::new(0.4, 0.2, -0.3)),
    ] {
        let x = local_extra(&n);
        let elastic = respond(&n);
        let (fx, kx) = CorotatedFrame::new(&n).global_force_and_tangent(&x.force, &x.tangent);
        let fused_for = |want: Want| {
            let mut r = ElementResponse::blank();
            let mut trial = Default::default();
            element_response_with(
                || n,
                &props(),
                (&Default::default(), &mut trial),
                want,
                Some(&x),
                &mut r,
            );
            r
        };
        let fused = fused_for(Want::Tangent);
        let (f_sum, k_sum) = (elastic.force + fx, elastic.tangent + kx);
        let ef = (fused.force - f_sum).amax() / f_sum.amax();
        let ek = (fused.tangent - k_sum).amax() / k_sum.amax();
        assert!(ef < 1e-13 && ek < 1e-13, "force {ef:e}, tangent {ek:e}");
        assert!(fx.amax() > 1e-3 * f_sum.amax() && kx.amax() > 1e-3 * k_sum.amax());
        assert_eq!(fused.local.force, elastic.local.force);
        assert_eq!(fused.local.tangent, elastic.local.tangent);
        assert_eq!(fused_for(Want::Residual).force, fused.force);
        // The extra force's own nodal force, from the same maps of the frame: its force-only
        // transformation bit for bit, with and without the tangent (the assembly takes it
        // back out of the internal force and sums it as the nodal damping force).
        let mut own = Vector12::zeros();
        CorotatedFrame::new(&n).write_global_force(&x.force, &mut own);
        assert!(own.amax() > 0.0);
        assert_eq!(fused.extra_force, own);
        assert_eq!(fused_for(Want::Residual).extra_force, own);
        assert_eq!(elastic.extra_force, Vector12::zeros());
    }
}
