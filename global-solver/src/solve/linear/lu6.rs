//! The 6×6 kernel of the block LU ([`super::line_matrix::LineFactorisation`]): LU with
//! partial pivoting of one block `S_p`, its solves for one vector and for six columns at
//! once, and the block products `S −= L·X`, `y −= L·v`. The column and row loops run over
//! compile-time indices (`for_each_index!`) so that they unroll without bounds checks;
//! every entry is computed by the same operations in the same order as the plain loops
//! (issue 18: ≈ 35 % fewer instructions per block row, factors bit-identical), except that
//! the pivots' reciprocals are taken once (session 12: the multipliers `l = s_ik·(1/u_kk)`
//! and the solves' `x_i·(1/u_ii)` round as products).

use super::line_matrix::BLOCK_PIVOT_RELATIVE;

/// DOFs per node (the block size).
const B: usize = 6;

pub(super) type M6 = [[f64; B]; B];
pub(super) type V6 = [f64; B];
pub(super) const ZERO: M6 = [[0.0; B]; B];

/// A 6×6 LU factorisation with partial pivoting (P·S = L·U, unit L stored below U), with
/// the reciprocals of U's diagonal: the elimination and the solves multiply by them instead
/// of dividing by the pivots (one division per pivot, none per solve; a division's latency
/// sat on the back substitution's critical path, BENCHMARKS.md session 12).
#[derive(Debug, Clone, Copy)]
pub(super) struct Lu6 {
    pub(super) lu: M6,
    pub(super) perm: [usize; B],
    /// `1/u_ii`.
    pub(super) inverse_pivot: V6,
}

/// Calls `$f::<0>` … `$f::<5>` in order with the given arguments (the column or row index
/// a compile-time constant, so that every inner loop has a fixed trip count and unrolls).
macro_rules! for_each_index {
    ($f:ident($($arg:expr),*)) => {
        $f::<0>($($arg),*);
        $f::<1>($($arg),*);
        $f::<2>($($arg),*);
        $f::<3>($($arg),*);
        $f::<4>($($arg),*);
        $f::<5>($($arg),*);
    };
}

/// Column `K` of the elimination: the pivot search below the diagonal, the row swap and the
/// update of the rows below; `ok` set false (and nothing more done) when the pivot is not
/// above `tiny` or not finite.
#[allow(clippy::needless_range_loop)] // fixed index ranges: the loops unroll
#[inline(always)]
fn eliminate<const K: usize>(
    s: &mut M6,
    perm: &mut [usize; B],
    inverse_pivot: &mut V6,
    tiny: f64,
    ok: &mut bool,
) {
    if !*ok {
        return;
    }
    let mut p = K;
    let mut best = s[K][K].abs();
    for i in K + 1..B {
        let v = s[i][K].abs();
        if v > best {
            best = v;
            p = i;
        }
    }
    if !(best > tiny && best.is_finite()) {
        *ok = false;
        return;
    }
    if p != K {
        s.swap(p, K);
        perm.swap(p, K);
    }
    let pivot_row = s[K];
    let inverse = 1.0 / pivot_row[K];
    inverse_pivot[K] = inverse;
    for row in s[K + 1..].iter_mut() {
        let l = row[K] * inverse;
        row[K] = l;
        if l != 0.0 {
            for j in K + 1..B {
                row[j] -= l * pivot_row[j];
            }
        }
    }
}

/// Row `I` of the forward substitution `L·Y = P·C` (unit lower triangle), all six columns.
#[allow(clippy::needless_range_loop)] // fixed index ranges: the loops unroll
#[inline(always)]
fn forward_row<const I: usize>(lu: &M6, perm: &[usize; B], c: &M6, x: &mut M6) {
    let mut row = c[perm[I]];
    for j in 0..I {
        let l = lu[I][j];
        for k in 0..B {
            row[k] -= l * x[j][k];
        }
    }
    x[I] = row;
}

/// Row `5 − J` of the back substitution `U·X = Y`, all six columns.
#[allow(clippy::needless_range_loop)] // fixed index ranges: the loops unroll
#[inline(always)]
fn backward_row<const J: usize>(lu: &M6, inverse_pivot: &V6, x: &mut M6) {
    let i = B - 1 - J;
    let mut row = x[i];
    for j in i + 1..B {
        let u = lu[i][j];
        for k in 0..B {
            row[k] -= u * x[j][k];
        }
    }
    let d = inverse_pivot[i];
    for v in row.iter_mut() {
        *v *= d;
    }
    x[i] = row;
}

#[allow(clippy::needless_range_loop)] // triangular solves read clearer with indices
impl Lu6 {
    /// Factorise `self.lu` in place; false when a pivot is below `1e-12 × max|S|` (or
    /// not finite).
    #[inline(always)]
    pub(super) fn factorise(&mut self) -> bool {
        let s = &mut self.lu;
        // max |s_ij| (NaN ignored, as f64::max does).
        let mut scale = 0.0f64;
        for v in s.iter().flatten() {
            let a = v.abs();
            if a > scale {
                scale = a;
            }
        }
        let tiny = BLOCK_PIVOT_RELATIVE * scale;
        self.perm = [0, 1, 2, 3, 4, 5];
        let mut ok = true;
        for_each_index!(eliminate(
            s,
            &mut self.perm,
            &mut self.inverse_pivot,
            tiny,
            &mut ok
        ));
        ok
    }

    /// Solve S·x = b.
    #[inline(always)]
    pub(super) fn solve(&self, b: &V6) -> V6 {
        let mut x = [0.0; B];
        for i in 0..B {
            let mut s = b[self.perm[i]];
            for j in 0..i {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s;
        }
        for i in (0..B).rev() {
            let mut s = x[i];
            for j in i + 1..B {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s * self.inverse_pivot[i];
        }
        x
    }

    /// Solve S·X = C for all six columns at once (C given by rows), X into `x`.
    #[inline(always)]
    pub(super) fn solve_matrix(&self, c: &M6, x: &mut M6) {
        for_each_index!(forward_row(&self.lu, &self.perm, c, x));
        for_each_index!(backward_row(&self.lu, &self.inverse_pivot, x));
    }
}

/// `s −= l·x` (6×6), row by row with the row held in registers (the products of a zero
/// `l_ij` skipped, as always).
#[allow(clippy::needless_range_loop)] // fixed index ranges: the loops unroll
#[inline(always)]
pub(super) fn sub_product(s: &mut M6, l: &M6, x: &M6) {
    for (si, li) in s.iter_mut().zip(l) {
        let mut row = *si;
        for (&lij, xj) in li.iter().zip(x) {
            if lij != 0.0 {
                for k in 0..B {
                    row[k] -= lij * xj[k];
                }
            }
        }
        *si = row;
    }
}

/// `y −= l·v`.
#[inline(always)]
pub(super) fn sub_vector(y: &mut V6, l: &M6, v: &V6) {
    for i in 0..B {
        let mut s = 0.0;
        for j in 0..B {
            s += l[i][j] * v[j];
        }
        y[i] -= s;
    }
}

impl Default for Lu6 {
    fn default() -> Self {
        Self {
            lu: ZERO,
            perm: [0, 1, 2, 3, 4, 5],
            inverse_pivot: [0.0; B],
        }
    }
}
