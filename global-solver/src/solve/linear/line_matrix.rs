//! The tangent of one line as a block-tridiagonal matrix: nodes numbered in order along the
//! line, 6 DOFs per node, each node coupled only to its two neighbours, so block row `p`
//! holds `L_p = A[p][p−1]`, `D_p = A[p][p]` and `U_p = A[p][p+1]` (6×6 each, 18 numbers per
//! row against the 34 of the equivalent band with pivoting fill-in).
//!
//! The matrix ([`LineMatrix`]) is assembled; its factorisation ([`LineFactorisation`]) is a
//! separate object that keeps its own work space between factorisations (the split of
//! faer's symbolic/numeric factorisations: the structure is fixed by the line, only the
//! numbers change from one Newton iteration to the next). Block LU, the block Thomas
//! algorithm (Golub & Van Loan, *Matrix Computations*, 4th ed., §4.5.1):
//!
//! ```text
//! S_0 = D_0,  S_p = D_p − L_p·X_{p−1},  X_p = S_p⁻¹·U_p,
//! y_p = S_p⁻¹·(b_p − L_p·y_{p−1}),  x_N = y_N,  x_p = y_p − X_p·x_{p+1}
//! ```
//!
//! each `S_p` by a hand-written 6×6 LU ([`super::lu6`]) with partial pivoting on fixed-size arrays (nalgebra's
//! fixed-size `LU` was measured 9 % slower over a whole run: BENCHMARKS.md), its column and
//! row loops written over compile-time indices so that they unroll (issue 18: ≈ 35 % fewer
//! instructions per block row than the same loops with run-time bounds; every entry is
//! computed by the same operations in the same order, so the factors are bit-identical).
//! Per block row: one 6×6 product `L_p·X_{p−1}` (216 multiply–adds), the 6×6 LU (≈ 70),
//! and the two triangular solves for the six columns of `U_p` (≈ 216). There is no pivoting
//! between blocks; when a block pivot falls below `1e-12` of its block's largest entry (an
//! indefinite or nearly singular statics tangent, a held DOF's identity row next to zero
//! blocks), the factorisation falls back to the band LU with partial pivoting
//! ([`super::banded::BandMatrix`], LAPACK `dgbtrf`), which also names the singular equation.

use super::banded::{BandMatrix, SingularMatrix};
use super::lu6::{sub_product, sub_vector, Lu6, M6, V6, ZERO};
use nalgebra::{Matrix6, SMatrix, Vector6};

/// DOFs per node (the block size).
const B: usize = 6;

/// Relative size of a block pivot below which the block LU hands over to the band LU.
pub(super) const BLOCK_PIVOT_RELATIVE: f64 = 1e-12;

/// A block-tridiagonal matrix with 6×6 blocks (see the module documentation).
#[derive(Debug, PartialEq)]
pub struct LineMatrix {
    /// `D_p`, one per node.
    diagonal: Vec<Matrix6<f64>>,
    /// `L_{p+1} = A[p+1][p]`, one per pair of neighbours.
    lower: Vec<Matrix6<f64>>,
    /// `U_p = A[p][p+1]`, one per pair of neighbours.
    upper: Vec<Matrix6<f64>>,
}

impl Clone for LineMatrix {
    fn clone(&self) -> Self {
        Self {
            diagonal: self.diagonal.clone(),
            lower: self.lower.clone(),
            upper: self.upper.clone(),
        }
    }

    /// Block by block into the storage already held (a derived `clone_from` clones anew and
    /// drops the old vectors: the kept iteration matrix of [`crate::fem::tangent_refresh`]
    /// is copied twice per time step, 116 kB at 200 elements).
    fn clone_from(&mut self, source: &Self) {
        self.diagonal.clone_from(&source.diagonal);
        self.lower.clone_from(&source.lower);
        self.upper.clone_from(&source.upper);
    }
}

impl LineMatrix {
    /// A zero matrix of `n` DOFs (a multiple of 6).
    pub fn new(n: usize) -> Self {
        assert!(n.is_multiple_of(B) && n > 0, "6-DOF nodes");
        let nodes = n / B;
        Self {
            diagonal: vec![Matrix6::zeros(); nodes],
            lower: vec![Matrix6::zeros(); nodes - 1],
            upper: vec![Matrix6::zeros(); nodes - 1],
        }
    }

    /// Number of DOFs.
    pub fn size(&self) -> usize {
        B * self.diagonal.len()
    }

    /// Number of nodes (block rows).
    pub fn node_count(&self) -> usize {
        self.diagonal.len()
    }

    /// Half-bandwidth of the equivalent band matrix: 11.
    pub fn lower_bandwidth(&self) -> usize {
        2 * B - 1
    }

    /// Whether `(i, j)` lies in a block of the line (`|i/6 − j/6| ≤ 1`).
    pub fn in_band(&self, i: usize, j: usize) -> bool {
        let n = self.size();
        i < n && j < n && (i / B).abs_diff(j / B) <= 1
    }

    /// The block `A[p][q]` (`|p − q| ≤ 1`).
    #[inline]
    fn block(&self, p: usize, q: usize) -> &Matrix6<f64> {
        if q == p {
            &self.diagonal[p]
        } else if q == p + 1 {
            &self.upper[p]
        } else {
            debug_assert_eq!(q + 1, p, "block ({p}, {q}) outside the line");
            &self.lower[q]
        }
    }

    #[inline]
    fn block_mut(&mut self, p: usize, q: usize) -> &mut Matrix6<f64> {
        if q == p {
            &mut self.diagonal[p]
        } else if q == p + 1 {
            &mut self.upper[p]
        } else {
            assert_eq!(q + 1, p, "block ({p}, {q}) outside the line");
            &mut self.lower[q]
        }
    }

    /// Set every entry to zero (keeping the storage).
    pub fn clear(&mut self) {
        // One fill of each vector's storage (a `fill(0.0)` per 6×6 block was a call to
        // `memset` per block: 603 calls per evaluation at 200 elements).
        for blocks in [&mut self.diagonal, &mut self.lower, &mut self.upper] {
            blocks.fill(Matrix6::zeros());
        }
    }

    /// `A[i][j] += v`. Panics outside the blocks of the line (an assembly bug).
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        self.block_mut(i / B, j / B)[(i % B, j % B)] += v;
    }

    /// `A[i][j₀ + c] += values[c]` for every `c` (a contiguous piece of row `i`). Panics
    /// outside the blocks of the line.
    #[inline]
    pub fn add_row_segment(&mut self, i: usize, j0: usize, values: &[f64]) {
        let (p, r) = (i / B, i % B);
        if j0.is_multiple_of(B) && values.len() == B {
            let m = self.block_mut(p, j0 / B);
            for (c, v) in values.iter().enumerate() {
                m[(r, c)] += v;
            }
        } else {
            for (c, v) in values.iter().enumerate() {
                self.add(i, j0 + c, *v);
            }
        }
    }

    /// Add the 12×12 matrix `k` of a two-node element on `nodes` (DOFs of `nodes[0]`
    /// first): four 6×6 block additions. Panics unless the nodes are neighbours (or equal).
    #[inline]
    pub fn add_element(&mut self, nodes: [usize; 2], k: &SMatrix<f64, 12, 12>) {
        let columns = &k.data.0;
        self.add_element_columns(nodes, |c| &columns[c]);
    }

    /// Add a 12×12 element matrix on `nodes` given by its columns: `column(c)` is column
    /// `c` (12 entries, the DOFs of `nodes[0]` first). Four 6×6 block additions, each entry
    /// added once; the six entries of a block column are contiguous (column-major blocks),
    /// so the additions vectorise, and the element matrix need not be one 12×12 array.
    ///
    /// (In the CPU's widest vector build, [`riser_shared::simd`].)
    #[inline]
    pub fn add_element_columns<'k>(
        &mut self,
        nodes: [usize; 2],
        column: impl Fn(usize) -> &'k [f64; 12],
    ) {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let [a, b] = nodes;
                add_block::<0, 0>(&mut self.block_mut(a, a).data.0, &column);
                add_block::<0, B>(&mut self.block_mut(a, b).data.0, &column);
                add_block::<B, 0>(&mut self.block_mut(b, a).data.0, &column);
                add_block::<B, B>(&mut self.block_mut(b, b).data.0, &column);
            },
        )
    }

    /// The 6×6 block holding the 3×3 block at DOFs `(i₀, j₀)` and the block's first row and
    /// column in it. Panics when the 3×3 block would cross two nodes or lies outside the line.
    #[inline]
    fn block3_mut(&mut self, i0: usize, j0: usize) -> (&mut Matrix6<f64>, usize, usize) {
        let (r0, c0) = (i0 % B, j0 % B);
        assert!(
            r0 <= 3 && c0 <= 3,
            "3×3 block ({i0}, {j0}) across two nodes"
        );
        (self.block_mut(i0 / B, j0 / B), r0, c0)
    }

    /// `A[i₀ + r][j₀ + c] += value(r, c)` for the 3×3 block at DOFs `(i₀, j₀)`, both the
    /// first DOF of a node's translations or rotations (`i₀ % 6`, `j₀ % 6` ∈ {0, 3}): one
    /// block look-up instead of nine. Panics outside the blocks of the line.
    #[inline]
    pub fn add_block3(&mut self, i0: usize, j0: usize, value: impl Fn(usize, usize) -> f64) {
        let (m, r0, c0) = self.block3_mut(i0, j0);
        for c in 0..3 {
            for r in 0..3 {
                m[(r0 + r, c0 + c)] += value(r, c);
            }
        }
    }

    /// `A[i₀ + r][j₀ + c] += first(r, c)`, then `+= second(r, c)`, for the 3×3 block at DOFs
    /// `(i₀, j₀)`: [`Self::add_block3`] of `first` then of `second` in one pass (each entry
    /// gets its two terms in that order, the same numbers). Panics outside the blocks.
    #[inline]
    pub fn add_block3_twice(
        &mut self,
        i0: usize,
        j0: usize,
        first: impl Fn(usize, usize) -> f64,
        second: impl Fn(usize, usize) -> f64,
    ) {
        let (m, r0, c0) = self.block3_mut(i0, j0);
        for c in 0..3 {
            for r in 0..3 {
                let entry = &mut m[(r0 + r, c0 + c)];
                *entry += first(r, c);
                *entry += second(r, c);
            }
        }
    }

    /// `A[i][j]`, zero outside the blocks.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if self.in_band(i, j) {
            self.block(i / B, j / B)[(i % B, j % B)]
        } else {
            0.0
        }
    }

    /// Replace row `i` by the identity row (a constrained DOF).
    pub fn set_identity_row(&mut self, i: usize) {
        let (p, r) = (i / B, i % B);
        self.diagonal[p].row_mut(r).fill(0.0);
        self.diagonal[p][(r, r)] = 1.0;
        if p > 0 {
            self.lower[p - 1].row_mut(r).fill(0.0);
        }
        if p + 1 < self.diagonal.len() {
            self.upper[p].row_mut(r).fill(0.0);
        }
    }

    /// `y = A·x`.
    pub fn multiply(&self, x: &[f64]) -> Vec<f64> {
        let nb = self.diagonal.len();
        let xb = |p: usize| Vector6::from_column_slice(&x[B * p..B * p + B]);
        let mut y = vec![0.0; self.size()];
        for p in 0..nb {
            let mut yp = self.diagonal[p] * xb(p);
            if p > 0 {
                yp += self.lower[p - 1] * xb(p - 1);
            }
            if p + 1 < nb {
                yp += self.upper[p] * xb(p + 1);
            }
            y[B * p..B * p + B].copy_from_slice(yp.as_slice());
        }
        y
    }

    /// The same matrix in band storage (half-bandwidth 11), for the pivoting fallback.
    pub fn to_band(&self) -> BandMatrix {
        let mut band = BandMatrix::new(self.size(), 2 * B - 1, 2 * B - 1);
        self.copy_into_band(&mut band);
        band
    }

    fn copy_into_band(&self, band: &mut BandMatrix) {
        band.clear();
        let nb = self.diagonal.len();
        for p in 0..nb {
            for q in p.saturating_sub(1)..(p + 2).min(nb) {
                let m = self.block(p, q);
                for r in 0..B {
                    let row: [f64; B] = std::array::from_fn(|c| m[(r, c)]);
                    band.add_row_segment(B * p + r, B * q, &row);
                }
            }
        }
    }
}

/// Block `(R, C)` (first row and column in the element matrix, compile-time constants so
/// that the loops unroll without bounds checks) of a 12×12 element matrix given by its
/// columns, added to the column-major 6×6 block `m` (`m[j][i]` = row i, column j).
#[allow(clippy::needless_range_loop)] // fixed index ranges: the loops unroll
#[inline(always)]
fn add_block<'k, const R: usize, const C: usize>(
    m: &mut [[f64; B]; B],
    column: &impl Fn(usize) -> &'k [f64; 12],
) {
    for j in 0..B {
        let col = column(C + j);
        for i in 0..B {
            m[j][i] += col[R + i];
        }
    }
}

/// The 6×6 block `m` by rows.
#[inline]
fn rows(m: &Matrix6<f64>) -> M6 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

/// How the last factorisation was done.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FactorisationKind {
    /// Nothing factorised yet (or the last attempt failed).
    #[default]
    None,
    /// Block LU (block Thomas).
    Block,
    /// Band LU with partial pivoting (a block pivot was too small).
    PivotedBand,
}

/// The factorisation of a [`LineMatrix`] with its work space (reused between
/// factorisations: no allocation once sized).
#[derive(Debug, Clone, Default)]
pub struct LineFactorisation {
    kind: FactorisationKind,
    /// LU of every `S_p`.
    lu: Vec<Lu6>,
    /// `X_p = S_p⁻¹·U_p`.
    x: Vec<M6>,
    /// `L_p` by rows (copied: the solve needs them after the matrix may have changed).
    lower: Vec<M6>,
    /// `y_p` during a solve.
    y: Vec<V6>,
    band: Option<BandMatrix>,
}

impl LineFactorisation {
    /// A factorisation with no storage yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// How the last factorisation was done (the unit tests' check of the fallback).
    #[cfg(test)]
    pub(crate) fn kind(&self) -> FactorisationKind {
        self.kind
    }

    /// Factorise `a`: block LU, or the band LU with partial pivoting when a block pivot is
    /// too small. `Err` only when the band LU finds the matrix singular.
    pub fn factorise(&mut self, a: &LineMatrix) -> Result<(), SingularMatrix> {
        self.kind = FactorisationKind::None;
        if self.factorise_blocks(a) {
            self.kind = FactorisationKind::Block;
            return Ok(());
        }
        let band = self.band.get_or_insert_with(|| a.to_band());
        if band.size() != a.size() {
            *band = a.to_band();
        } else {
            a.copy_into_band(band);
        }
        band.factorise()?;
        self.kind = FactorisationKind::PivotedBand;
        Ok(())
    }

    /// The block Thomas elimination; false on a small or non-finite block pivot (in the
    /// CPU's widest vector build, [`riser_shared::simd`]).
    fn factorise_blocks(&mut self, a: &LineMatrix) -> bool {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let nb = a.node_count();
                self.lu.resize(nb, Lu6::default());
                self.x.resize(nb.saturating_sub(1), ZERO);
                self.lower.resize(nb.saturating_sub(1), ZERO);
                for p in 0..nb {
                    let lu = &mut self.lu[p];
                    lu.lu = rows(&a.diagonal[p]);
                    if p > 0 {
                        self.lower[p - 1] = rows(&a.lower[p - 1]);
                        sub_product(&mut lu.lu, &self.lower[p - 1], &self.x[p - 1]);
                    }
                    if !lu.factorise() {
                        return false;
                    }
                    if p + 1 < nb {
                        lu.solve_matrix(&rows(&a.upper[p]), &mut self.x[p]);
                    }
                }
                true
            },
        )
    }

    /// Solve `A·x = b` in place (`b` becomes x) with the last factorisation. `Err` when the
    /// result is not finite.
    pub fn solve_in_place(&mut self, b: &mut [f64]) -> Result<(), SingularMatrix> {
        match self.kind {
            FactorisationKind::None => panic!("factorise before solving"),
            FactorisationKind::PivotedBand => {
                self.band.as_ref().expect("factorised").solve_in_place(b);
            }
            FactorisationKind::Block => self.solve_blocks(b),
        }
        match b.iter().position(|v| !v.is_finite()) {
            Some(equation) => Err(SingularMatrix { equation }),
            None => Ok(()),
        }
    }

    /// The block forward and back substitutions (in the CPU's widest vector build,
    /// [`riser_shared::simd`]).
    fn solve_blocks(&mut self, b: &mut [f64]) {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let nb = self.lu.len();
                self.y.resize(nb, [0.0; B]);
                for p in 0..nb {
                    let mut y: V6 = b[B * p..B * p + B].try_into().expect("six entries");
                    if p > 0 {
                        sub_vector(&mut y, &self.lower[p - 1], &self.y[p - 1]);
                    }
                    self.y[p] = self.lu[p].solve(&y);
                }
                let mut next = self.y[nb - 1];
                b[B * (nb - 1)..].copy_from_slice(&next);
                for p in (0..nb - 1).rev() {
                    let mut xp = self.y[p];
                    sub_vector(&mut xp, &self.x[p], &next);
                    b[B * p..B * p + B].copy_from_slice(&xp);
                    next = xp;
                }
            },
        )
    }
}

/// Factorise `a` and solve `a·x = b` in place with a fresh factorisation (for one-off
/// solves; repeated solves keep a [`LineFactorisation`]).
pub fn solve(a: &LineMatrix, b: &mut [f64]) -> Result<(), SingularMatrix> {
    let mut f = LineFactorisation::new();
    f.factorise(a)?;
    f.solve_in_place(b)
}

#[cfg(test)]
#[path = "line_matrix_tests.rs"]
mod tests;
