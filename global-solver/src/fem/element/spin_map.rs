//! The frame's spin map `Gᵀ` (3×12, local) by its non-zero entries, and the products with
//! `B = S − H` (see [`super::corotational`]) that the force and tangent need, computed only
//! for the 9 independent nodal variables.
//!
//! Translation invariance: the element's forces and every quantity of the frame (lₙ, the
//! reference vector q, the twist coefficients) are unchanged by a rigid translation, so the
//! gradient with respect to the translation of node 2 is minus the one with respect to node 1,
//! and by action–reaction the translational force of node 2 is minus the one of node 1. In the
//! products as written this holds entry by entry, bit for bit: `Gᵀ`'s columns 6, 7, 8 are the
//! exact negatives of its columns 0, 1, 2 (zero, `g₁`, `g₂`), and a negation commutes exactly
//! with every IEEE product and sum. The local force and tangent are therefore computed on the
//! independent variables `[δu₁, δw₁, δw₂]` (full indices [`INDEPENDENT`]) and the translation
//! of node 2 is filled by negation: 9×9 entries instead of 12×12, 9 of the 16 3×3 blocks
//! rotated to global axes.
//!
//! `Gᵀ` (Battini & Pacoste 2002, eq. 30–33, with the twist row of
//! [`super::corotational`]): row 0 (twist) `[0, g₀₁, g₀₂, s₁, 0, −g₀₁, −g₀₂, s₂]`; row 1 has
//! `g₁₂ = 1/lₙ` at column 2 and `−g₁₂` at 8; row 2 has `g₂₁ = −1/lₙ` at column 1 and `−g₂₁`
//! at 7; every other entry is zero.
//! Every product below takes the terms in the order of the dense nalgebra products it
//! replaces (the `gemm`/`tr_mul` of the previous version) and leaves out only the terms with a
//! structural zero factor, so its results are the same floating-point numbers.

use super::lanes::{zeros, Lane};
use nalgebra::{SMatrix, SVector, Vector3};

/// Vectors and matrices over the 9 independent nodal variables (of one element, or of four
/// in [`super::lanes::F64x4`]).
pub(crate) type Vector9<T = f64> = SVector<T, 9>;
pub(crate) type Matrix9<T = f64> = SMatrix<T, 9, 9>;

/// Full (12) index of each independent variable: `δu₁`, `δw₁`, `δw₂`.
#[cfg(test)] // the tests expand reduced results with it; the kernels use the block map
pub(crate) const INDEPENDENT: [usize; 9] = [0, 1, 2, 3, 4, 5, 9, 10, 11];

/// The non-zero entries of `Gᵀ` (local): `gt(0,1) = −gt(0,7)`, `gt(2,1) = −gt(2,7)`,
/// `gt(0,2) = −gt(0,8)`, `gt(1,2) = −gt(1,8)`, and the twist row's spin entries
/// `gt(0, 3+k)`, `gt(0, 9+k)`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SpinMap<T = f64> {
    pub g01: T,
    pub g21: T,
    pub g02: T,
    pub g12: T,
    /// `[gt(0, 3..6), gt(0, 9..12)]`.
    pub spin: [[T; 3]; 2],
}

impl SpinMap {
    /// The dense 3×12 `Gᵀ`.
    pub(crate) fn dense(&self) -> SMatrix<f64, 3, 12> {
        let mut gt = SMatrix::<f64, 3, 12>::zeros();
        gt[(0, 1)] = self.g01;
        gt[(0, 7)] = -self.g01;
        gt[(0, 2)] = self.g02;
        gt[(0, 8)] = -self.g02;
        for k in 0..3 {
            gt[(0, 3 + k)] = self.spin[0][k];
            gt[(0, 9 + k)] = self.spin[1][k];
        }
        gt[(1, 2)] = self.g12;
        gt[(1, 8)] = -self.g12;
        gt[(2, 1)] = self.g21;
        gt[(2, 7)] = -self.g21;
        gt
    }
}

impl<T: Lane> SpinMap<T> {
    /// `G·x` (the 12-vector `Gᵀ.tr_mul(x)`) at the independent variables.
    #[inline(always)]
    pub(crate) fn g_times(&self, x: &Vector3<T>) -> Vector9<T> {
        let mut out = zeros();
        out[1] = self.g01 * x[0] + self.g21 * x[2];
        out[2] = self.g02 * x[0] + self.g12 * x[1];
        for k in 0..3 {
            out[3 + k] = self.spin[0][k] * x[0];
            out[6 + k] = self.spin[1][k] * x[0];
        }
        out
    }
}

/// `Bᵀ·f` at the independent variables: `Sᵀf − G·(f₁..₃ + f₄..₆)` (`S` selects `ū` as
/// `−e₀ + e₆` and the nodal spins).
#[inline(always)]
pub(crate) fn b_transpose_times<T: Lane>(g: &SpinMap<T>, f: &SVector<T, 7>) -> Vector9<T> {
    // The sum of the two moment blocks entry by entry (nalgebra's sum of two views copies
    // the first through an iterator: a store loop for a 32-byte scalar).
    let ms = Vector3::new(f[1] + f[4], f[2] + f[5], f[3] + f[6]);
    let mut out = zeros();
    out[0] = -f[0];
    out[1] = -(g.g01 * ms[0] + g.g21 * ms[2]);
    out[2] = -(g.g02 * ms[0] + g.g12 * ms[1]);
    for k in 0..3 {
        out[3 + k] = f[1 + k] - g.spin[0][k] * ms[0];
        out[6 + k] = f[4 + k] - g.spin[1][k] * ms[0];
    }
    out
}

/// [`b_transpose_k_b_into`] into a new matrix (the tests' form).
#[cfg(test)] // the kernels write into their scratch
pub(crate) fn b_transpose_k_b<T: Lane>(g: &SpinMap<T>, k: &SMatrix<T, 7, 7>) -> Matrix9<T> {
    let mut out = zeros();
    b_transpose_k_b_into(g, k, &mut out);
    out
}

/// `Bᵀ·K·B` (independent rows and columns) for a 7×7 `K` without forming `B`, into `out`:
/// `Y = K·B = K·S − (K₋,₁..₃ + K₋,₄..₆)·Gᵀ`, then `Bᵀ·Y = Sᵀ·Y − G·(Y₁..₃,₋ + Y₄..₆,₋)`, each
/// column (row) of `Gᵀ` by its non-zero entries: about 340 flops instead of the 1 400 of the
/// dense 12-column products. Column by column: each column of `Y` is formed
/// ([`k_times_b_column`]) and turned into the same column of `Bᵀ·Y` at once, so `Y` is never
/// stored (nor zeroed) as a 7×9 matrix; every entry is the same expression as in the
/// matrix form. Every entry of `out` is written, so a caller's buffer is neither zeroed nor
/// copied (for the four-lane scalar that copy was 2.6 kB per group of elements).
#[inline(always)]
pub(crate) fn b_transpose_k_b_into<T: Lane>(
    g: &SpinMap<T>,
    k: &SMatrix<T, 7, 7>,
    out: &mut Matrix9<T>,
) {
    // K₋,₁..₃ + K₋,₄..₆ entry by entry (as in `b_transpose_times`).
    let mut ksum = zeros::<T, 7, 3>();
    for c in 0..3 {
        for r in 0..7 {
            ksum[(r, c)] = k[(r, 1 + c)] + k[(r, 4 + c)];
        }
    }
    for c in 0..9 {
        let y = k_times_b_column(g, k, &ksum, c);
        let ysum = [y[1] + y[4], y[2] + y[5], y[3] + y[6]];
        out[(0, c)] = -y[0];
        out[(1, c)] = -(g.g01 * ysum[0] + g.g21 * ysum[2]);
        out[(2, c)] = -(g.g02 * ysum[0] + g.g12 * ysum[1]);
        for i in 0..3 {
            out[(3 + i, c)] = y[1 + i] - g.spin[0][i] * ysum[0];
            out[(6 + i, c)] = y[4 + i] - g.spin[1][i] * ysum[0];
        }
    }
}

/// Column `c` (an independent variable) of `Y = K·B = K·S − (K₋,₁..₃ + K₋,₄..₆)·Gᵀ`, with
/// `ksum = K₋,₁..₃ + K₋,₄..₆`: `S` selects `−ū` at column 0 and the nodal spins at 3..9, and
/// `Gᵀ`'s column `c` has its non-zero entries only.
#[inline(always)]
fn k_times_b_column<T: Lane>(
    g: &SpinMap<T>,
    k: &SMatrix<T, 7, 7>,
    ksum: &SMatrix<T, 7, 3>,
    c: usize,
) -> [T; 7] {
    let mut y = [T::zero(); 7];
    match c {
        0 => {
            for (r, y) in y.iter_mut().enumerate() {
                *y = -k[(r, 0)];
            }
        }
        1 => {
            for (r, y) in y.iter_mut().enumerate() {
                *y = -(g.g01 * ksum[(r, 0)] + g.g21 * ksum[(r, 2)]);
            }
        }
        2 => {
            for (r, y) in y.iter_mut().enumerate() {
                *y = -(g.g02 * ksum[(r, 0)] + g.g12 * ksum[(r, 1)]);
            }
        }
        _ => {
            let s = g.spin[(c - 3) / 3][(c - 3) % 3];
            let kc = k.column(c - 2);
            for (r, y) in y.iter_mut().enumerate() {
                *y = kc[r] - s * ksum[(r, 0)];
            }
        }
    }
    y
}

/// `K −= Q·Gᵀ` at the independent rows and columns, where `Q` stacks the skew matrices of the
/// nodal force blocks `v` (`Q_b·g = v_b × g`): the 3×3 block of row block `b` and the column of
/// `Gᵀ` at each independent variable, term by term in the order of the dense product.
#[inline(always)]
pub(crate) fn subtract_skew_times_spin_map<T: Lane>(
    k: &mut Matrix9<T>,
    g: &SpinMap<T>,
    v: &[Vector3<T>; 3],
) {
    for (b, v) in v.iter().enumerate() {
        let (i0, i1, i2) = (3 * b, 3 * b + 1, 3 * b + 2);
        let (vx, vy, vz) = (v[0], v[1], v[2]);
        // Column 1: g = (g01, 0, g21).
        k[(i0, 1)] -= vy * g.g21;
        k[(i1, 1)] -= vz * g.g01;
        k[(i1, 1)] += vx * g.g21;
        k[(i2, 1)] += vy * g.g01;
        // Column 2: g = (g02, g12, 0).
        k[(i0, 2)] += vz * g.g12;
        k[(i1, 2)] -= vz * g.g02;
        k[(i2, 2)] += vy * g.g02;
        k[(i2, 2)] -= vx * g.g12;
        // Spin columns: g = (s, 0, 0).
        for n in 0..2 {
            for j in 0..3 {
                let c = 3 + 3 * n + j;
                let s = g.spin[n][j];
                k[(i1, c)] -= vz * s;
                k[(i2, c)] += vy * s;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fem::rotation::skew;

    fn sample() -> SpinMap {
        SpinMap {
            g01: 0.37,
            g21: -0.5,
            g02: -0.21,
            g12: 0.5,
            spin: [[0.45, -0.12, 0.07], [0.52, 0.09, -0.11]],
        }
    }

    /// The previous `Bᵀ·K·B`, with `Y = K·B` stored as a 7×9 matrix.
    fn b_transpose_k_b_stored(g: &SpinMap, k: &SMatrix<f64, 7, 7>) -> Matrix9 {
        let ksum = k.fixed_columns::<3>(1) + k.fixed_columns::<3>(4);
        let mut y = SMatrix::<f64, 7, 9>::zeros();
        for r in 0..7 {
            y[(r, 0)] = -k[(r, 0)];
            y[(r, 1)] = -(g.g01 * ksum[(r, 0)] + g.g21 * ksum[(r, 2)]);
            y[(r, 2)] = -(g.g02 * ksum[(r, 0)] + g.g12 * ksum[(r, 1)]);
            for i in 0..3 {
                y[(r, 3 + i)] = k[(r, 1 + i)] - g.spin[0][i] * ksum[(r, 0)];
                y[(r, 6 + i)] = k[(r, 4 + i)] - g.spin[1][i] * ksum[(r, 0)];
            }
        }
        let ysum = y.fixed_rows::<3>(1) + y.fixed_rows::<3>(4);
        let mut out = Matrix9::zeros();
        for c in 0..9 {
            out[(0, c)] = -y[(0, c)];
            out[(1, c)] = -(g.g01 * ysum[(0, c)] + g.g21 * ysum[(2, c)]);
            out[(2, c)] = -(g.g02 * ysum[(0, c)] + g.g12 * ysum[(1, c)]);
            for i in 0..3 {
                out[(3 + i, c)] = y[(1 + i, c)] - g.spin[0][i] * ysum[(0, c)];
                out[(6 + i, c)] = y[(4 + i, c)] - g.spin[1][i] * ysum[(0, c)];
            }
        }
        out
    }

    /// Issue 18: `Bᵀ·K·B` column by column is the stored-`Y` version bit for bit (signed
    /// zeros included: `K` has exact zeros of both signs).
    #[test]
    fn column_by_column_b_transpose_k_b_is_the_stored_version_bit_for_bit() {
        let g = sample();
        let k = SMatrix::<f64, 7, 7>::from_fn(|r, c| match (r * 7 + c) % 9 {
            0 => 0.0,
            4 => -0.0,
            n => ((n * 13 + r) as f64 * 0.613).sin() * 10f64.powi((r + c) as i32 % 5),
        });
        let expected = b_transpose_k_b_stored(&g, &k);
        let got = b_transpose_k_b(&g, &k);
        for r in 0..9 {
            for c in 0..9 {
                assert_eq!(
                    got[(r, c)].to_bits(),
                    expected[(r, c)].to_bits(),
                    "({r}, {c})"
                );
            }
        }
    }

    /// The products equal the dense 12-column ones of the previous version (same numbers,
    /// to the last bit), and the dropped translation columns are the negatives of node 1's.
    #[test]
    fn reduced_products_equal_the_dense_ones() {
        let g = sample();
        let gt = g.dense();
        let mut k = SMatrix::<f64, 7, 7>::zeros();
        for r in 0..7 {
            for c in 0..7 {
                k[(r, c)] = ((r * 7 + c) as f64 * 0.731).sin() * 10f64.powi((r + c) as i32 % 4);
            }
        }
        // Dense Bᵀ·K·B and Bᵀ·f as in the previous version.
        let mut y = SMatrix::<f64, 7, 12>::zeros();
        let ksum = k.fixed_columns::<3>(1) + k.fixed_columns::<3>(4);
        for r in 0..7 {
            y[(r, 0)] = -k[(r, 0)];
            y[(r, 6)] = k[(r, 0)];
            for i in 0..3 {
                y[(r, 3 + i)] = k[(r, 1 + i)];
                y[(r, 9 + i)] = k[(r, 4 + i)];
            }
        }
        y.gemm(-1.0, &ksum, &gt, 1.0);
        let ysum = y.fixed_rows::<3>(1) + y.fixed_rows::<3>(4);
        let mut dense = SMatrix::<f64, 12, 12>::zeros();
        for c in 0..12 {
            dense[(0, c)] = -y[(0, c)];
            dense[(6, c)] = y[(0, c)];
            for i in 0..3 {
                dense[(3 + i, c)] = y[(1 + i, c)];
                dense[(9 + i, c)] = y[(4 + i, c)];
            }
        }
        dense.gemm_tr(-1.0, &gt, &ysum, 1.0);
        // Q·Gᵀ.
        let nv: Vec<Vector3<f64>> = (0..4)
            .map(|b| Vector3::new(0.3 * b as f64 - 0.4, 1.7 - b as f64, 0.2 + 0.5 * b as f64))
            .collect();
        let mut qm = SMatrix::<f64, 12, 3>::zeros();
        for (b, v) in nv.iter().enumerate() {
            qm.fixed_view_mut::<3, 3>(3 * b, 0).copy_from(&skew(v));
        }
        let mut with_q = dense;
        with_q.gemm(-1.0, &qm, &gt, 1.0);
        let reduced = b_transpose_k_b(&g, &k);
        let mut reduced_q = reduced;
        subtract_skew_times_spin_map(&mut reduced_q, &g, &[nv[0], nv[1], nv[3]]);
        for (ri, &r) in INDEPENDENT.iter().enumerate() {
            for (ci, &c) in INDEPENDENT.iter().enumerate() {
                assert_eq!(reduced[(ri, ci)], dense[(r, c)], "BᵀKB ({r}, {c})");
                assert_eq!(reduced_q[(ri, ci)], with_q[(r, c)], "Q·Gᵀ ({r}, {c})");
            }
        }
        for r in 0..12 {
            for c in 0..3 {
                assert_eq!(dense[(r, 6 + c)], -dense[(r, c)]);
                assert_eq!(dense[(6 + c, r)], -dense[(c, r)]);
            }
        }
        let f = SVector::<f64, 7>::from_fn(|i, _| (i as f64 * 1.3).cos() * 100.0);
        let ms = f.fixed_rows::<3>(1) + f.fixed_rows::<3>(4);
        let mut fd = Vector9::zeros();
        let full = {
            let mut out = SVector::<f64, 12>::zeros();
            out[0] = -f[0];
            out[6] = f[0];
            for i in 0..3 {
                out[3 + i] = f[1 + i];
                out[9 + i] = f[4 + i];
            }
            out -= gt.tr_mul(&ms);
            out
        };
        for (ri, &r) in INDEPENDENT.iter().enumerate() {
            fd[ri] = full[r];
        }
        assert_eq!(b_transpose_times(&g, &f), fd);
        let x = Vector3::new(0.3, -1.1, 2.4);
        let gx = gt.tr_mul(&x);
        let reduced_gx = g.g_times(&x);
        for (ri, &r) in INDEPENDENT.iter().enumerate() {
            assert_eq!(reduced_gx[ri], gx[r]);
        }
    }
}
