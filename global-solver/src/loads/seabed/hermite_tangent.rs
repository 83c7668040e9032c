//! The tangent pieces of the Hermite contact ([`super::hermite`]): one Gauss point's share,
//! the motion of the contact ends, and the lumped mean moments at a line end.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use super::hermite::{hermite_functions, ElementContact, HermiteShape};
use super::surface::{Clearance, SeabedSurface};
use crate::fem::rotation::skew;

/// At a line end (`line_ends[a]`), take the moment of the element-mean reaction
/// q̄ = ∫q dξ out of the consistent moment (∫H₁₀ dξ = −∫H₁₁ dξ = 1/12): M₁ −= L²/12·t₁ × q̄,
/// M₂ += L²/12·t₂ × q̄, with the derivatives. The weight ([`crate::loads::Weight`]) is lumped
/// (forces only): inside a line the consistent moments ±l²/12 of a uniform load cancel
/// between neighbouring elements, but at a line end a consistent reaction against the
/// lumped weight leaves the moment w·l²/12, which bends a pipe resting uniformly near a free
/// or pinned end (6 % of its embedment at 0.5 m elements). There the mean reaction is lumped
/// like the weight; the varying part, and every interior node, stay consistent. (With the
/// mean removed in every element, Hetényi's beam at β·l = 0.4 is 0.65 % off instead of
/// 0.01 %.)
pub(super) fn remove_mean_moments(
    shape: &HermiteShape,
    q_mean: &Vector3<f64>,
    d_q_mean: &SMatrix<f64, 3, 12>,
    line_ends: [bool; 2],
    tangent: bool,
    out: &mut ElementContact,
) {
    let l = shape.length_m;
    let dl = shape.d_length();
    let qx = skew(q_mean);
    for (a, sign) in [(0usize, 1.0), (1usize, -1.0)] {
        if !line_ends[a] {
            continue;
        }
        let row = 6 * a + 3;
        let t = shape.t[a];
        let m: Vector3<f64> = sign * l * l / 12.0 * t.cross(q_mean);
        let f = out.force.fixed_rows::<3>(row).into_owned() - m;
        out.force.fixed_rows_mut::<3>(row).copy_from(&f);
        if !tangent {
            continue;
        }
        let tx = skew(&t);
        let mut d: SMatrix<f64, 3, 12> = (sign * l * l / 12.0) * (tx * d_q_mean);
        let rot: Matrix3<f64> = (sign * l * l / 12.0) * (qx * tx);
        let cols = d.fixed_view::<3, 3>(0, row).into_owned() + rot;
        d.fixed_view_mut::<3, 3>(0, row).copy_from(&cols);
        d += (2.0 / l.max(f64::MIN_POSITIVE)) * m * dl.transpose();
        let df = out.d_force.fixed_rows::<3>(row).into_owned() - d;
        out.d_force.fixed_rows_mut::<3>(row).copy_from(&df);
    }
}

/// One Gauss point's share `wl`·(Bᵀ·∂q/∂x·B + ∂(Bᵀq)/∂q) of the tangent, into `d_force`.
/// Where the seabed normal is locally constant (∂n/∂x = 0: flat, plane, profile segment)
/// ∂q/∂x = −c·n·nᵀ and Bᵀ·∂q/∂x·B = −c·(Bᵀn)(Bᵀn)ᵀ, a rank-one product of `bt_n` = Bᵀn
/// (144 products instead of the dense 12×3·3×3·3×12; the same numbers on a flat seabed,
/// round-off apart on an inclined one); otherwise the dense product.
///
/// (In the CPU's widest vector build, [`riser_shared::simd`].)
#[allow(clippy::too_many_arguments)]
pub(super) fn add_gauss_point_tangent(
    d_force: &mut SMatrix<f64, 12, 12>,
    wl: f64,
    bm: &SMatrix<f64, 3, 12>,
    dq_dx: &Matrix3<f64>,
    cl: &Clearance,
    c: f64,
    bt_n: &SVector<f64, 12>,
    d_btq: &SMatrix<f64, 12, 12>,
) {
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            if cl.d_normal_d_x != Matrix3::zeros() {
                *d_force += wl * (bm.transpose() * dq_dx * bm + d_btq);
                return;
            }
            // Entry by entry, in the columns' storage order (the same operations as
            // `column(j) += (g·bt_n[j] + d_btq.column(j))·wl`, bit for bit).
            let g: SVector<f64, 12> = bt_n * (-c);
            let (into, from) = (d_force.as_mut_slice(), d_btq.as_slice());
            for j in 0..12 {
                let b = bt_n[j];
                for i in 0..12 {
                    let k = 12 * j + i;
                    into[k] += (g[i] * b + from[k]) * wl;
                }
            }
        },
    )
}

/// The part of ∂(nodal contact length)/∂q from the motion of the contact ends: at a root
/// ξ_r of the gap g(ξ) inside the element, ∂ξ_r/∂q = −Bᵀn/(nᵀx′(ξ_r)) (g(ξ_r) = 0 held), and
/// (Leibniz) ∂l_k = L·H_k(b)·∂b − L·H_k(a)·∂a for a penetrating interval (a, b).
pub(super) fn add_contact_end_motion<S: SeabedSurface + ?Sized>(
    seabed: &S,
    shape: &HermiteShape,
    intervals: &[(f64, f64)],
    out: &mut ElementContact,
) {
    let l = shape.length_m;
    for &(a, b) in intervals {
        for (xi, sign) in [(a, -1.0), (b, 1.0)] {
            if xi <= 0.0 || xi >= 1.0 {
                continue;
            }
            let n = seabed.clearance(&shape.point(xi)).normal;
            let slope = n.dot(&shape.derivative(xi));
            if slope.abs() < f64::MIN_POSITIVE.sqrt() {
                continue;
            }
            let h = hermite_functions(xi);
            let d_xi: SVector<f64, 12> = -(shape.b_matrix(&h).transpose() * n) / slope;
            for (k, hk) in [h[0], h[1]].into_iter().enumerate() {
                out.d_nodal_contact_length[k] += (sign * l * hk) * d_xi;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flat-normal branch of [`add_gauss_point_tangent`] is, bit for bit, the column
    /// form it replaced, `column(j) += (g·bt_n[j] + d_btq.column(j))·wl`, including the signs
    /// of zeros (entries of Bᵀn and of ∂(Bᵀq) that vanish in a plane problem).
    #[test]
    fn entrywise_gauss_point_tangent_is_the_column_form() {
        let mut seed = 11u64;
        let mut next = || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            // A quarter of the entries ±0.
            match (seed >> 3) % 8 {
                0 => 0.0,
                1 => -0.0,
                _ => 2.0 * u - 1.0,
            }
        };
        let cl = Clearance {
            gap_m: -0.1,
            normal: Vector3::z(),
            d_normal_d_x: Matrix3::zeros(),
        };
        for _ in 0..200 {
            let bt_n = SVector::<f64, 12>::from_fn(|_, _| next());
            let d_btq = SMatrix::<f64, 12, 12>::from_fn(|_, _| next());
            let start = SMatrix::<f64, 12, 12>::from_fn(|_, _| next());
            let (wl, c) = (0.3 + next().abs(), 3e4 * (1.0 + next().abs()));
            let mut expected = start;
            let g: SVector<f64, 12> = bt_n * (-c);
            for j in 0..12 {
                let col = (g * bt_n[j] + d_btq.column(j)) * wl;
                let mut into = expected.column_mut(j);
                into += col;
            }
            let mut got = start;
            let bm = SMatrix::<f64, 3, 12>::zeros();
            add_gauss_point_tangent(&mut got, wl, &bm, &Matrix3::zeros(), &cl, c, &bt_n, &d_btq);
            for (a, b) in got.iter().zip(expected.iter()) {
                assert_eq!(a.to_bits(), b.to_bits(), "{a} {b}");
            }
        }
    }
}
