//! The Winkler reaction of an element that penetrates a plane seabed over its whole length,
//! in closed form: the Gauss sums of [`super::hermite_contact_into`] without Gauss points.
//!
//! On a plane (normal n fixed, ∂n/∂x = 0) the penetration along the Hermite curve is itself
//! a Hermite combination, δ(ξ) = Σⱼ Hⱼ(ξ)·aⱼ with a = [δ₁, δ₂, −L·n·t₁, −L·n·t₂] (the nodal
//! penetrations and the slopes of the gap; H₀₀ + H₀₁ = 1), and the curve's derivative
//! B(ξ) = ∂x/∂[x₁, θ₁, x₂, θ₂] is Σᵢ Hᵢ(ξ)·Cᵢ with per-element 3×12 blocks Cᵢ
//! ([`HermiteShape::b_matrix`] read term by term). With q = c·δ·n, every Gauss sum is then
//! a sum of the Hermite moments mᵢ = ∫Hᵢ dξ = [½, ½, 1/12, −1/12] and
//! Mᵢⱼ = ∫HᵢHⱼ dξ (the cubic beam's mass matrix over m·L):
//! - Bᵀq and its shape derivative ∂(Bᵀq)/∂(shape) are bilinear in (H(ξ), q(ξ)) and
//!   Hᵢ(ξ)·q(ξ) = c·n·Hᵢ(ξ)·δ(ξ), so their integrals are those forms at H → P, q → c·n,
//!   with Pᵢ = ∫Hᵢ·δ dξ = Σⱼ Mᵢⱼ·aⱼ;
//! - Bᵀ(∂q/∂x)B = −c·(Bᵀn)(Bᵀn)ᵀ with Bᵀn = Σᵢ Hᵢ·βᵢ, βᵢ = Cᵢᵀn, integrates to
//!   −c·Σᵢⱼ Mᵢⱼ·βᵢβⱼᵀ;
//! - the nodal normal forces c·P₀, c·P₁ and their derivatives −c·Σᵢ Mₖᵢ·βᵢ; the contact
//!   lengths m₀, m₁; the mean reaction c·n·Σⱼ mⱼaⱼ and its derivative −c·n·(Σᵢ mᵢβᵢ)ᵀ.
//!
//! The 4-point Gauss rule of the general path is exact for these degree-6 integrands, so the
//! two agree to round-off (`whole_plane_tests`); this one builds the 12×12 tangent once per
//! element instead of once per Gauss point.

use nalgebra::{SVector, Vector3};

use super::{ElementContact, GaussSums, HermiteShape};

/// ∫₀¹ Hᵢ dξ of the Hermite functions [H₀₀, H₀₁, H₁₀, H₁₁].
const MOMENTS: [f64; 4] = [0.5, 0.5, 1.0 / 12.0, -1.0 / 12.0];

/// ∫₀¹ Hᵢ·Hⱼ dξ (the consistent mass matrix of the cubic beam, 1/420·[156, 54, 22, −13; …]
/// in the order [H₀₀, H₀₁, H₁₀, H₁₁]).
const PRODUCTS: [[f64; 4]; 4] = [
    [156.0 / 420.0, 54.0 / 420.0, 22.0 / 420.0, -13.0 / 420.0],
    [54.0 / 420.0, 156.0 / 420.0, 13.0 / 420.0, -22.0 / 420.0],
    [22.0 / 420.0, 13.0 / 420.0, 4.0 / 420.0, -3.0 / 420.0],
    [-13.0 / 420.0, -22.0 / 420.0, -3.0 / 420.0, 4.0 / 420.0],
];

/// The Gauss sums of `shape` wholly penetrating the plane of normal `normal` (nodal
/// penetrations `delta`, with the offset; Winkler modulus `c`) into `sums`, the contact
/// lengths (before the factor L) into `out` and, with `tangent`, L·∫(Bᵀ·∂q/∂x·B +
/// ∂(Bᵀq)/∂(shape)) dξ into `out.d_force`: what the Gauss points of the general path
/// accumulate, for [`GaussSums::finish`].
pub(super) fn whole_plane_sums(
    shape: &HermiteShape,
    delta: [f64; 2],
    normal: &Vector3<f64>,
    c: f64,
    (at_line_end, tangent): (bool, bool),
    sums: &mut GaussSums,
    out: &mut ElementContact,
) {
    let l = shape.length_m;
    let a = [
        delta[0],
        delta[1],
        -l * normal.dot(&shape.t[0]),
        -l * normal.dot(&shape.t[1]),
    ];
    let p: [f64; 4] = std::array::from_fn(|i| (0..4).map(|j| PRODUCTS[i][j] * a[j]).sum());
    let qn = c * normal;
    let (load, _, _) = shape.b_transpose_load(&p, &qn);
    sums.load = load;
    for k in 0..2 {
        sums.nodal[k] = c * p[k];
        out.nodal_contact_length_m[k] = MOMENTS[k];
    }
    if at_line_end {
        let mean: f64 = (0..4).map(|j| MOMENTS[j] * a[j]).sum();
        sums.q_mean = mean * qn;
    }
    if !tangent {
        return;
    }
    let beta = normal_columns(shape, normal);
    shape.b_transpose_times(&p, &qn, &mut sums.d_btq);
    // Σⱼ Mᵢⱼ·βⱼ for each i.
    let mut mixed = [SVector::<f64, 12>::zeros(); 4];
    for (m, row) in mixed.iter_mut().zip(&PRODUCTS) {
        for (b, &w) in beta.iter().zip(row) {
            *m += w * b;
        }
    }
    // L·(∂(Bᵀq) − c·Σᵢ βᵢ·(Σⱼ Mᵢⱼβⱼ)ᵀ), column by column (each column a sum of four
    // 12-vectors, in registers; no 12×12 temporary).
    let columns = out.d_force.as_mut_slice().chunks_exact_mut(12);
    for (col, (into, from)) in columns
        .zip(sums.d_btq.as_slice().chunks_exact(12))
        .enumerate()
    {
        let w = [mixed[0][col], mixed[1][col], mixed[2][col], mixed[3][col]];
        for (row, (d, f)) in into.iter_mut().zip(from).enumerate() {
            let rank = beta[0][row] * w[0]
                + beta[1][row] * w[1]
                + beta[2][row] * w[2]
                + beta[3][row] * w[3];
            *d = l * (f - c * rank);
        }
    }
    for (d, m) in sums.d_nodal.iter_mut().zip(&mixed) {
        *d = -c * m;
    }
    if at_line_end {
        let mean: SVector<f64, 12> = (0..4).map(|i| MOMENTS[i] * beta[i]).sum();
        sums.d_q_mean = -qn * mean.transpose();
    }
}

/// βᵢ = Cᵢᵀ·n, the columns of Bᵀn = Σᵢ Hᵢ·βᵢ: with B = H₀₀[I, 0, 0, 0] + H₀₁[0, 0, I, 0]
/// + H₁₀[−t₁eᵀ, −L[t₁]ₓ, t₁eᵀ, 0] + H₁₁[−t₂eᵀ, 0, t₂eᵀ, −L[t₂]ₓ].
fn normal_columns(shape: &HermiteShape, n: &Vector3<f64>) -> [SVector<f64, 12>; 4] {
    let (l, e) = (shape.length_m, shape.chord);
    let mut beta = [SVector::<f64, 12>::zeros(); 4];
    beta[0].fixed_rows_mut::<3>(0).copy_from(n);
    beta[1].fixed_rows_mut::<3>(6).copy_from(n);
    for (a, (b, rot)) in beta[2..].iter_mut().zip([3usize, 9]).enumerate() {
        let t = shape.t[a];
        let tn = t.dot(n);
        b.fixed_rows_mut::<3>(0).copy_from(&(-tn * e));
        b.fixed_rows_mut::<3>(6).copy_from(&(tn * e));
        b.fixed_rows_mut::<3>(rot).copy_from(&(l * t.cross(n)));
    }
    beta
}
