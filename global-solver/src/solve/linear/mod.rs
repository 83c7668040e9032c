//! Linear solvers for the Newton corrections.
//!
//! A single line numbered node by node gives a block-tridiagonal matrix (6×6 blocks, 6 DOF
//! per node and two-node elements): [`line_matrix::LineMatrix`], factorised by block LU
//! ([`line_matrix::LineFactorisation`], O(n) per factorisation, i.e. linear in the number of
//! elements), with the band LU with partial pivoting ([`banded::BandMatrix`]) as the fallback
//! when a block pivot is too small. Neither relies on symmetry (the spin tangent is
//! unsymmetric away from equilibrium, friction makes it unsymmetric everywhere).

pub(crate) mod banded;
pub(crate) mod line_matrix;
mod lu6;

pub use banded::{BandMatrix, SingularMatrix};
pub use line_matrix::{LineFactorisation, LineMatrix};

/// `A·x` of a fixed-size square matrix (column-major) and a vector, as a sum over the
/// columns in order, `y = Σⱼ A[:, j]·xⱼ` (the first column's products, then each further
/// column's added): the summation order of nalgebra's fixed-size `Matrix * Vector`
/// (`gemv`), so the result is the same bit for bit, with the loops unrolled and vectorised
/// in the build it is inlined into.
#[inline(always)]
pub(crate) fn column_sum_product<const N: usize>(
    a: &nalgebra::SMatrix<f64, N, N>,
    x: &[f64; N],
) -> [f64; N] {
    let m = a.as_slice();
    let mut y = [0.0; N];
    for (yi, mi) in y.iter_mut().zip(&m[..N]) {
        *yi = mi * x[0];
    }
    for (j, &xj) in x.iter().enumerate().skip(1) {
        for (yi, mi) in y.iter_mut().zip(&m[N * j..N * j + N]) {
            *yi += mi * xj;
        }
    }
    y
}

/// The dot product `a·b` of two vectors of DOFs, summed in DOF order.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::column_sum_product;
    use nalgebra::{SMatrix, SVector};
    use rand::{Rng, SeedableRng};

    /// Issue 18: the column-sum product is nalgebra's fixed-size `Matrix * Vector` bit for
    /// bit (7×7, the damping's local product, and 12×12, the element mass product), on
    /// random entries over seven decades with exact zeros of both signs.
    #[test]
    fn column_sum_product_is_nalgebras_product_bit_for_bit() {
        fn check<const N: usize>(rng: &mut impl Rng) {
            let entry = |rng: &mut dyn rand::RngCore| match rng.random_range(0..10) {
                0 => 0.0,
                1 => -0.0,
                _ => rng.random_range(-1.0..1.0) * 10f64.powi(rng.random_range(-3..4)),
            };
            let a = SMatrix::<f64, N, N>::from_fn(|_, _| entry(rng));
            let x: [f64; N] = std::array::from_fn(|_| entry(rng));
            let reference = a * SVector::<f64, N>::from(x);
            let y = column_sum_product(&a, &x);
            for k in 0..N {
                assert_eq!(y[k].to_bits(), reference[k].to_bits(), "{N}×{N}, entry {k}");
            }
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(18);
        for _ in 0..300 {
            check::<7>(&mut rng);
            check::<12>(&mut rng);
        }
    }
}
