//! Four elements in the lanes of one value: [`F64x4`], a scalar for nalgebra's fixed-size
//! matrices whose every operation acts on four `f64` at once, lane by lane.
//!
//! A kernel written generically over its scalar ([`Lane`]) and run on `F64x4` computes four
//! elements with the instructions of one: each lane performs exactly the IEEE operations, in
//! the same order, as the `f64` instantiation of the same code (nalgebra's fixed-size
//! products are generic code with no scalar-specific path; Rust neither contracts `a·b + c`
//! nor reassociates), so every lane gives the bits the element gives on its own. In the
//! AVX2 build of a kernel ([`riser_shared::simd`]) the lane operations compile to 256-bit
//! vector instructions, in the baseline build to pairs of 128-bit ones.

use nalgebra::SMatrix;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Lanes per value.
pub(crate) const LANES: usize = 4;

/// Four `f64`, one per element, operated on lane by lane.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct F64x4(pub [f64; LANES]);

/// A scalar the element's kernels are generic over: `f64` (one element) or [`F64x4`] (four).
pub(crate) trait Lane:
    nalgebra::Scalar
    + Copy
    + num_traits::Zero
    + num_traits::One
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// The constant `x` in every lane.
    fn splat(x: f64) -> Self;
}

impl Lane for f64 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
}

impl Lane for F64x4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F64x4([x; LANES])
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt, $assign:ident, $assign_method:ident) => {
        impl $trait for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $method(self, rhs: F64x4) -> F64x4 {
                let (a, b) = (self.0, rhs.0);
                F64x4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
        impl $assign for F64x4 {
            #[inline(always)]
            fn $assign_method(&mut self, rhs: F64x4) {
                *self = *self $op rhs;
            }
        }
    };
}

lane_op!(Add, add, +, AddAssign, add_assign);
lane_op!(Sub, sub, -, SubAssign, sub_assign);
lane_op!(Mul, mul, *, MulAssign, mul_assign);
lane_op!(Div, div, /, DivAssign, div_assign);

impl Neg for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn neg(self) -> F64x4 {
        let a = self.0;
        F64x4([-a[0], -a[1], -a[2], -a[3]])
    }
}

impl num_traits::Zero for F64x4 {
    #[inline(always)]
    fn zero() -> Self {
        F64x4([0.0; LANES])
    }
    fn is_zero(&self) -> bool {
        self.0.iter().all(|x| *x == 0.0)
    }
}

impl num_traits::One for F64x4 {
    #[inline(always)]
    fn one() -> Self {
        F64x4([1.0; LANES])
    }
}

/// The zero matrix, from an array literal: nalgebra's `zeros()` fills its storage through
/// an iterator, which compiles to a store loop for a 32-byte scalar (two thirds of the
/// four-lane kernel's time, where it is a `memset` for `f64`).
#[inline(always)]
pub(crate) fn zeros<T: Lane, const R: usize, const C: usize>() -> SMatrix<T, R, C> {
    SMatrix::from_data(nalgebra::ArrayStorage([[T::zero(); R]; C]))
}

/// The fixed-size matrix of lanes whose lane `k` is `m[k]`, entry by entry, into `out`
/// (held by the caller: neither zeroed nor copied per call).
#[inline(always)]
pub(crate) fn pack_into<const R: usize, const C: usize>(
    out: &mut SMatrix<F64x4, R, C>,
    m: [&SMatrix<f64, R, C>; LANES],
) {
    let s = m.map(|m| m.as_slice());
    for (i, o) in out.as_mut_slice().iter_mut().enumerate() {
        *o = F64x4([s[0][i], s[1][i], s[2][i], s[3][i]]);
    }
}

/// Lane `k` of a fixed-size matrix of lanes into `out[k]`, for every lane.
#[inline(always)]
pub(crate) fn unpack<const R: usize, const C: usize>(
    m: &SMatrix<F64x4, R, C>,
    out: [&mut SMatrix<f64, R, C>; LANES],
) {
    let [o0, o1, o2, o3] = out.map(|o| o.as_mut_slice());
    for (i, v) in m.as_slice().iter().enumerate() {
        let [a, b, c, d] = v.0;
        o0[i] = a;
        o1[i] = b;
        o2[i] = c;
        o3[i] = d;
    }
}
