//! The local (small-deformation) beam in the co-rotated element frame: 7 local deformations
//! `[ū, θ̄₁ (3), θ̄₂ (3)]` — the elongation and the two end rotations relative to the element
//! chord — to the conjugate forces `[N, m₁ (3), m₂ (3)]` and their 7×7 tangent.
//!
//! Axial and torsion are linear: `N = EA·ū/l₀`, `T = GJ·(θ̄₂ₓ − θ̄₁ₓ)/l₀`. Bending uses the
//! cubic Hermite interpolation with zero end deflections, whose curvature is linear along the
//! element: `κ(ξ) = B₁(ξ)·θ̄₁ + B₂(ξ)·θ̄₂`, `B₁ = (6ξ − 4)/l₀`, `B₂ = (6ξ − 2)/l₀` for each of the
//! local y and z components (κ = dθ/dx). The section law is evaluated at two Gauss points
//! (exact for a linear law), `m_a = Σ_g w_g l₀ B_a(ξ_g) M_g`.
//!
//! Tension–bending coupling from a free energy: with tension-dependent bending laws the
//! element's energy is `Ψ = ½EA·ū²/l₀ + l₀·Σ_g w_g·Ψ_b(T̂, κ_g, κp_g)`, T̂ = EA·ū/l₀ the law's
//! tension argument, so `N = ∂Ψ/∂ū = T̂ + EA·Σ_g w_g·∂Ψ_b/∂T` and `m_a = ∂Ψ/∂θ̄_a` as above; the
//! local tangent is the exact derivative of both (its (axial, bending) and (bending, axial)
//! blocks mirror each other while no slider slips). Without the ∂Ψ_b/∂T term the stored
//! energy ½Σk_j(T)|κ − κp_j|² changes with T with no work done, and a closed (T, κ) cycle
//! without slip absorbs or injects energy.

use crate::fem::evaluation::Want;
use crate::fem::section_law::{BendingResponse, SectionLaw, SectionState, TensionTermsResponse};
use crate::fem::state::GAUSS_POINTS;
use nalgebra::{SMatrix, SVector};

/// Gauss–Legendre abscissae on [0, 1] (weights ½ each).
pub const GAUSS_XI: [f64; GAUSS_POINTS] =
    [0.5 - 0.288_675_134_594_812_9, 0.5 + 0.288_675_134_594_812_9];

/// Stiffness data of the local element.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalProperties {
    pub length_m: f64,
    pub ea_n: f64,
    pub gj_nm2: f64,
    pub law: SectionLaw,
    /// A bend stiffener over the element: its moment and tangent add to the law's at each
    /// Gauss point ([`crate::fem::stiffener`]). None for bare pipe.
    pub stiffener: Option<std::sync::Arc<crate::fem::stiffener::ElementStiffener>>,
}

/// What the local element returns.
#[derive(Debug, Clone)]
pub struct LocalResponse {
    /// `[N, m₁x, m₁y, m₁z, m₂x, m₂y, m₂z]`.
    pub force: SVector<f64, 7>,
    pub tangent: SMatrix<f64, 7, 7>,
    /// Curvature `[κ_y, κ_z]` and moment `[M_y, M_z]` at each Gauss point.
    pub gauss_curvature_per_m: [[f64; 2]; GAUSS_POINTS],
    pub gauss_moment_nm: [[f64; 2]; GAUSS_POINTS],
}

/// The curvature interpolation coefficients `(B₁, B₂)` at ξ.
pub(crate) fn curvature_coefficients(xi: f64, l0: f64) -> (f64, f64) {
    ((6.0 * xi - 4.0) / l0, (6.0 * xi - 2.0) / l0)
}

/// Evaluate the local element for deformations `d = [ū, θ̄₁, θ̄₂]`.
pub fn local_response(
    props: &LocalProperties,
    d: &SVector<f64, 7>,
    committed: &[SectionState; GAUSS_POINTS],
    trial: &mut [SectionState; GAUSS_POINTS],
) -> LocalResponse {
    local_response_for(props, d, committed, trial, Want::Tangent)
}

/// [`local_response`] with the bending terms of the tangent only when `want` asks for them
/// (the forces, the Gauss-point results and the trial state are the same bit for bit; the
/// tangent then holds the linear axial and torsion terms alone).
pub(crate) fn local_response_for(
    props: &LocalProperties,
    d: &SVector<f64, 7>,
    committed: &[SectionState; GAUSS_POINTS],
    trial: &mut [SectionState; GAUSS_POINTS],
    want: Want,
) -> LocalResponse {
    let mut r = LocalResponse {
        force: SVector::zeros(),
        tangent: SMatrix::zeros(),
        gauss_curvature_per_m: [[0.0; 2]; GAUSS_POINTS],
        gauss_moment_nm: [[0.0; 2]; GAUSS_POINTS],
    };
    local_response_into(props, d, (committed, trial), want, &mut r);
    r
}

/// [`local_response_for`] written into `r` (every field overwritten: the force and tangent
/// zeroed, then the same sums in the same order, so the same numbers bit for bit), for the
/// element loop that reuses one response instead of copying ≈ 500 bytes per element.
///
/// (In the CPU's widest vector build, [`riser_shared::simd`].)
pub(crate) fn local_response_into(
    props: &LocalProperties,
    d: &SVector<f64, 7>,
    (committed, trial): (
        &[SectionState; GAUSS_POINTS],
        &mut [SectionState; GAUSS_POINTS],
    ),
    want: Want,
    r: &mut LocalResponse,
) {
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            r.force = SVector::zeros();
            r.tangent = SMatrix::zeros();
            let n = add_axial_and_torsion(props, d, &mut r.force, &mut r.tangent);
            for g in 0..GAUSS_POINTS {
                add_bending_at_gauss_point(props, d, n, g, &committed[g], &mut trial[g], want, r);
            }
        },
    )
}

/// The linear axial and torsion terms, `N = EA·ū/l₀` and `T = GJ·(θ̄₂ₓ − θ̄₁ₓ)/l₀`, into the
/// local force and tangent; returns N (the tension argument of the bending law).
fn add_axial_and_torsion(
    props: &LocalProperties,
    d: &SVector<f64, 7>,
    f: &mut SVector<f64, 7>,
    k: &mut SMatrix<f64, 7, 7>,
) -> f64 {
    let l0 = props.length_m;
    let n = props.ea_n * d[0] / l0;
    f[0] = n;
    k[(0, 0)] = props.ea_n / l0;
    let kt = props.gj_nm2 / l0;
    let twist = d[4] - d[1];
    f[1] = -kt * twist;
    f[4] = kt * twist;
    k[(1, 1)] = kt;
    k[(4, 4)] = kt;
    k[(1, 4)] = -kt;
    k[(4, 1)] = -kt;
    n
}

/// Bending at Gauss point `g` (at tension `n`): the curvature `κ = B₁θ̄₁ + B₂θ̄₂`, the law's
/// moment (with the stiffener's), and their contributions `w_g·l₀·B_a·M` to the end moments
/// and `w_g·l₀·B_a·B_b·∂M/∂κ` (with `∂M/∂T·EA/l₀` on the axial column) to the tangent, and
/// the free energy's axial term `EA·w_g·∂Ψ_b/∂T` with its derivatives (module documentation).
/// Records the Gauss point's curvature and moment in `r`. The tangent terms only when
/// `want` asks for them.
#[allow(clippy::too_many_arguments)] // the Gauss point's inputs, each one thing
fn add_bending_at_gauss_point(
    props: &LocalProperties,
    d: &SVector<f64, 7>,
    n: f64,
    g: usize,
    committed: &SectionState,
    trial: &mut SectionState,
    want: Want,
    r: &mut LocalResponse,
) {
    // Bending components: local y at indices (2, 5), z at (3, 6).
    let idx = [[2usize, 3usize], [5, 6]];
    let l0 = props.length_m;
    let (b1, b2) = curvature_coefficients(GAUSS_XI[g], l0);
    let kappa = [b1 * d[2] + b2 * d[5], b1 * d[3] + b2 * d[6]];
    // The law's moment (and tangent), ∂Ψ_b/∂T with its derivatives and ∂M/∂T in one pass.
    let TensionTermsResponse {
        bending: pipe,
        energy: psi_t,
        moment_tension: dm_dt,
    } = props
        .law
        .respond_with_tension_terms(committed, kappa, n, trial, want.tangent());
    let BendingResponse {
        moment_nm,
        tangent_nm2,
    } = crate::fem::stiffener::with_stiffener(props.stiffener.as_deref(), g, kappa, pipe);
    if !want.tangent() {
        r.gauss_curvature_per_m[g] = kappa;
        r.gauss_moment_nm[g] = moment_nm;
        let f = &mut r.force;
        f[0] += props.ea_n * 0.5 * psi_t.dpsi_dt;
        let (w, b) = (0.5 * l0, [b1, b2]);
        for (a, ia) in idx.iter().enumerate() {
            for c in 0..2 {
                f[ia[c]] += w * b[a] * moment_nm[c];
            }
        }
        return;
    }
    // Tension–bending coupling of table laws: ∂M/∂T·∂T/∂d₀ with T = EA·d₀/l₀ (zero for
    // the linear law). It makes the local tangent unsymmetric; the band LU handles it.
    // The free energy's axial term: N += EA·w_g·∂Ψ_b/∂T, with its derivatives in ū and κ.
    r.gauss_curvature_per_m[g] = kappa;
    r.gauss_moment_nm[g] = moment_nm;
    let (f, k) = (&mut r.force, &mut r.tangent);
    f[0] += props.ea_n * 0.5 * psi_t.dpsi_dt;
    k[(0, 0)] += props.ea_n * 0.5 * psi_t.d2psi_dt2 * props.ea_n / l0;
    let w = 0.5 * l0;
    let b = [b1, b2];
    for (a, ia) in idx.iter().enumerate() {
        for c in 0..2 {
            k[(0, ia[c])] += props.ea_n * 0.5 * b[a] * psi_t.d2psi_dt_dkappa[c];
        }
    }
    for (a, ia) in idx.iter().enumerate() {
        for c in 0..2 {
            f[ia[c]] += w * b[a] * moment_nm[c];
            k[(ia[c], 0)] += w * b[a] * dm_dt[c] * props.ea_n / l0;
            for (bb, ib) in idx.iter().enumerate() {
                for e in 0..2 {
                    k[(ia[c], ib[e])] += w * b[a] * b[bb] * tangent_nm2[c][e];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2 m element with linear bending, different stiffnesses about its two axes.
    fn linear_props() -> LocalProperties {
        LocalProperties {
            length_m: 2.0,
            ea_n: 1e6,
            gj_nm2: 5e3,
            law: SectionLaw::Linear {
                ei_y_nm2: 1e4,
                ei_z_nm2: 3e4,
            },
            stiffener: None,
        }
    }

    /// Issue 18: writing into a used response (NaN everywhere) gives the fresh response of
    /// [`local_response_for`] bit for bit, for the tangent and the residual-only evaluation
    /// (every field overwritten, the sums started from zero).
    #[test]
    fn response_written_in_place_is_the_fresh_response_bit_for_bit() {
        let props = linear_props();
        let d = SVector::<f64, 7>::from_fn(|i, _| (i as f64 * 0.7 - 1.1) * 1e-3);
        let bits = |r: &LocalResponse| -> Vec<u64> {
            let mut v: Vec<u64> = r
                .force
                .iter()
                .chain(r.tangent.iter())
                .map(|x| x.to_bits())
                .collect();
            v.extend(
                r.gauss_curvature_per_m
                    .iter()
                    .flatten()
                    .map(|x| x.to_bits()),
            );
            v.extend(r.gauss_moment_nm.iter().flatten().map(|x| x.to_bits()));
            v
        };
        for want in [Want::Tangent, Want::Residual] {
            let committed = Default::default();
            let mut trial_fresh = Default::default();
            let fresh = local_response_for(&props, &d, &committed, &mut trial_fresh, want);
            let mut used = LocalResponse {
                force: SVector::from_element(f64::NAN),
                tangent: SMatrix::from_element(f64::NAN),
                gauss_curvature_per_m: [[f64::NAN; 2]; GAUSS_POINTS],
                gauss_moment_nm: [[f64::NAN; 2]; GAUSS_POINTS],
            };
            let mut trial = Default::default();
            local_response_into(&props, &d, (&committed, &mut trial), want, &mut used);
            assert_eq!(bits(&used), bits(&fresh), "{want:?}");
        }
    }

    #[test]
    fn linear_law_gives_classical_beam_stiffness() {
        let props = linear_props();
        let mut trial = Default::default();
        let r = local_response(&props, &SVector::zeros(), &Default::default(), &mut trial);
        let (l, eiy, eiz) = (2.0, 1e4, 3e4);
        assert!((r.tangent[(2, 2)] - 4.0 * eiy / l).abs() < 1e-9);
        assert!((r.tangent[(2, 5)] - 2.0 * eiy / l).abs() < 1e-9);
        assert!((r.tangent[(3, 6)] - 2.0 * eiz / l).abs() < 1e-9);
        assert!((r.tangent[(6, 6)] - 4.0 * eiz / l).abs() < 1e-9);
        assert!(r.tangent[(2, 3)].abs() < 1e-12);
    }
}
