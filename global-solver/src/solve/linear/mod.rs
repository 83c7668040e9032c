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

/// The dot product `a·b` of two vectors of DOFs, summed in DOF order.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
