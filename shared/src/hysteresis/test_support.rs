//! Backbones and checks shared by the hysteresis tests.

use super::iwan::IwanState;
use super::response::BendingResponse;
use crate::bending_table::{Backbone, BendingTable};
use crate::input::Violations;

/// A backbone through (0, 0) with the given breakpoints (starting at 0) and segment slopes
/// (`slopes.len() == curvature.len() - 1`), checked against the bending-table rules.
pub fn backbone_from_slopes(curvature: &[f64], slopes: &[f64]) -> Backbone {
    assert_eq!(slopes.len() + 1, curvature.len());
    let mut moment = vec![0.0];
    for (i, s) in slopes.iter().enumerate() {
        let last = moment[i];
        moment.push(last + s * (curvature[i + 1] - curvature[i]));
    }
    let b = Backbone {
        curvature_per_m: curvature.to_vec(),
        moment_nm: moment,
    };
    let mut v = Violations::new();
    b.validate("test", &mut v);
    assert!(v.is_empty(), "test backbone invalid");
    b
}

/// A seven-point softening backbone typical of a 7-inch pipe: stick stiffness 2.5e6 N·m²,
/// full-slip 1e5 N·m², slip spreading from 0.6e-3 to 3.0e-3 1/m.
pub fn progressive_slip_backbone() -> Backbone {
    backbone_from_slopes(
        &[0.0, 0.6e-3, 1.0e-3, 1.3e-3, 1.7e-3, 2.2e-3, 3.0e-3],
        &[2.5e6, 1.8e6, 1.1e6, 6.0e5, 2.5e5, 1.0e5],
    )
}

/// A bilinear table read through the real file reader, to test the table path as well.
pub fn table_with_family() -> BendingTable {
    let case = |t: f64, k: [f64; 3], m: [f64; 3]| {
        format!(
            r#"{{"effective_tension_n": {t:.1}, "internal_pressure_pa": 1.0e7, "external_pressure_pa": 0.0,
                "critical_curvature_per_m": {k1}, "full_slip_curvature_per_m": {k2},
                "stick_bending_stiffness_nm2": 2.5e6, "slip_bending_stiffness_nm2": 1.0e5,
                "backbone": {{"curvature_per_m": [{}, {}, {}], "moment_nm": [{}, {}, {}]}}}}"#,
            k[0],
            k[1],
            k[2],
            m[0],
            m[1],
            m[2],
            k1 = k[1],
            k2 = k[2]
        )
    };
    // Tension raises the contact pressures, hence the slip curvature and the friction moment.
    let text = format!(
        r#"{{"format": "riser-bending-table/1", "pipe": "test", "generated_by": "test",
            "cases": [{}, {}, {}]}}"#,
        case(5.0e5, [0.0, 1.6e-3, 3.2e-3], [0.0, 4000.0, 4400.0]),
        case(0.0, [0.0, 0.8e-3, 1.6e-3], [0.0, 2000.0, 2120.0]),
        case(2.5e5, [0.0, 1.2e-3, 2.4e-3], [0.0, 3000.0, 3300.0]),
    );
    BendingTable::from_json_str(&text, std::path::Path::new("family.json")).unwrap()
}

/// Central finite-difference tangent of `respond(κ)` with step `h`, compared with its
/// analytic tangent: returns max |T_fd − T| / max |T|.
pub fn tangent_fd_error(
    mut respond: impl FnMut([f64; 2]) -> BendingResponse,
    kappa: [f64; 2],
    h: f64,
) -> f64 {
    let t = respond(kappa).tangent_nm2;
    let mut err: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for b in 0..2 {
        let mut kp = kappa;
        let mut km = kappa;
        kp[b] += h;
        km[b] -= h;
        let (mp, mm) = (respond(kp).moment_nm, respond(km).moment_nm);
        for a in 0..2 {
            let fd = (mp[a] - mm[a]) / (2.0 * h);
            err = err.max((fd - t[a][b]).abs());
            scale = scale.max(t[a][b].abs());
        }
    }
    err / scale
}

/// Smallest distance, relative to κ_j, between |κ − κp_j| and the slip curvature κ_j: how far
/// every element is from the stick/slip switch (finite differences must not straddle it).
pub fn switch_margin(slip: &[f64], state: &IwanState, kappa: [f64; 2]) -> f64 {
    slip.iter()
        .zip(state.plastic_curvature_per_m())
        .map(|(&s, p)| ((kappa[0] - p[0]).hypot(kappa[1] - p[1]) - s).abs() / s)
        .fold(f64::INFINITY, f64::min)
}

/// Largest |κ − κp_j| / κ_j over the elements: ≤ 1 when the state is admissible.
pub fn max_slip_ratio(slip: &[f64], state: &IwanState, kappa: [f64; 2]) -> f64 {
    slip.iter()
        .zip(state.plastic_curvature_per_m())
        .map(|(&s, p)| (kappa[0] - p[0]).hypot(kappa[1] - p[1]) / s)
        .fold(0.0, f64::max)
}
