//! Finite rotations: the exponential and logarithm maps between rotation vectors and rotation
//! quaternions, the skew-symmetric (cross-product) matrix, and the inverse tangent operator
//! of the rotation vector with its derivative, as used by the co-rotational beam
//! (Battini & Pacoste 2002, CMAME 191:1755–1789, eqs. 13–20).
//!
//! Conventions: a spatial (global) spin δw updates a rotation multiplicatively,
//! `R ← exp(δŵ)·R`; the rotation vector θ of `R = exp(θ̂)` is `log(R)`.

use crate::fem::element::lanes::{zeros, Lane};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// The skew-symmetric matrix `S(a)` with `S(a)·b = a × b`.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    skew_of(a)
}

/// `exp(θ̂)` as a unit quaternion (Euler–Rodrigues).
pub fn exp_map(theta: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(*theta)
}

/// The rotation vector of `q`, `|θ| ∈ [0, π]` (the principal logarithm):
/// θ = v·2·atan2(|v|, w)/|v| for q = (w, v), w ≥ 0. For angles up to 14.3° (t = |v|/w ≤ ⅛,
/// the rotations of an element over a time step and of a co-rotated node) atan(t)/t is
/// summed as its alternating series to t²⁰ ([`atan_over_t`]; truncation < t²²/23 < 1e-21;
/// Abramowitz & Stegun 4.4.42), which costs a tenth of the library's `atan2`; the series
/// needs only t² = |v|²/w², so that branch takes no square root.
#[inline]
pub fn log_map(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (mut w, mut v) = (q.w, q.imag());
    if w < 0.0 {
        w = -w;
        v = -v;
    }
    let s2 = v.norm_squared();
    // t ≤ ⅛ ⇔ |v|² ≤ w²/64 (w ≥ 0).
    if s2 <= (0.125 * w) * (0.125 * w) {
        let inv_w = 1.0 / w;
        v * ((2.0 * inv_w) * atan_over_t(s2 * inv_w * inv_w))
    } else {
        let s = s2.sqrt();
        v * (2.0 * s.atan2(w) / s)
    }
}

/// atan(t)/t from u = t² ≤ 1/64: Σₖ (−u)ᵏ/(2k + 1), k = 0…10, by Estrin's scheme (pairs
/// `cₖ + cₖ₊₁·u`, combined with u², u⁴, u⁸; Knuth, TAOCP vol. 2, §4.6.4): a chain of 7
/// dependent operations instead of Horner's 22, whose latency the co-rotated frame's two
/// `log`s per element waited on (−2.3 % of a linear time step, BENCHMARKS.md session 20).
/// The terms fall by u ≤ 1/64 each, so the sums are as accurate as Horner's (within 4 ulp
/// of `atan2`, `log_series_matches_atan2_to_round_off`).
#[inline(always)]
fn atan_over_t(u: f64) -> f64 {
    const C: [f64; 11] = [
        1.0,
        -1.0 / 3.0,
        1.0 / 5.0,
        -1.0 / 7.0,
        1.0 / 9.0,
        -1.0 / 11.0,
        1.0 / 13.0,
        -1.0 / 15.0,
        1.0 / 17.0,
        -1.0 / 19.0,
        1.0 / 21.0,
    ];
    let u2 = u * u;
    let u4 = u2 * u2;
    let pair = |k: usize| C[k] + C[k + 1] * u;
    let low = (pair(0) + pair(2) * u2) + (pair(4) + pair(6) * u2) * u4;
    low + (pair(8) + C[10] * u2) * (u4 * u4)
}

/// The unit quaternion of the rotation matrix `r` (orthonormal, det +1): Shepperd's
/// method as nalgebra's `UnitQuaternion::from_rotation_matrix` does it (the largest of
/// w, x, y, z from the trace or a diagonal entry, the other three from the off-diagonal
/// sums and differences; Shepperd 1978, J. Guid. Control 1(3):223–224), with the three
/// divisions by the same denominator taken as products with its reciprocal.
#[inline(always)]
pub(crate) fn quaternion_of_rotation(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    let tr = r[(0, 0)] + r[(1, 1)] + r[(2, 2)];
    let q = if tr > 0.0 {
        let denom = (tr + 1.0).sqrt() * 2.0;
        let inv = 1.0 / denom;
        Quaternion::new(
            0.25 * denom,
            (r[(2, 1)] - r[(1, 2)]) * inv,
            (r[(0, 2)] - r[(2, 0)]) * inv,
            (r[(1, 0)] - r[(0, 1)]) * inv,
        )
    } else if r[(0, 0)] > r[(1, 1)] && r[(0, 0)] > r[(2, 2)] {
        let denom = (1.0 + r[(0, 0)] - r[(1, 1)] - r[(2, 2)]).sqrt() * 2.0;
        let inv = 1.0 / denom;
        Quaternion::new(
            (r[(2, 1)] - r[(1, 2)]) * inv,
            0.25 * denom,
            (r[(0, 1)] + r[(1, 0)]) * inv,
            (r[(0, 2)] + r[(2, 0)]) * inv,
        )
    } else if r[(1, 1)] > r[(2, 2)] {
        let denom = (1.0 + r[(1, 1)] - r[(0, 0)] - r[(2, 2)]).sqrt() * 2.0;
        let inv = 1.0 / denom;
        Quaternion::new(
            (r[(0, 2)] - r[(2, 0)]) * inv,
            (r[(0, 1)] + r[(1, 0)]) * inv,
            0.25 * denom,
            (r[(1, 2)] + r[(2, 1)]) * inv,
        )
    } else {
        let denom = (1.0 + r[(2, 2)] - r[(0, 0)] - r[(1, 1)]).sqrt() * 2.0;
        let inv = 1.0 / denom;
        Quaternion::new(
            (r[(1, 0)] - r[(0, 1)]) * inv,
            (r[(0, 2)] + r[(2, 0)]) * inv,
            (r[(1, 2)] + r[(2, 1)]) * inv,
            0.25 * denom,
        )
    };
    UnitQuaternion::new_unchecked(q)
}

/// `v/|v|` with one division (nalgebra's `normalize` divides each component).
#[inline(always)]
pub(crate) fn unit(v: &Vector3<f64>) -> Vector3<f64> {
    v * (1.0 / v.norm())
}

/// Coefficients of the inverse tangent operator for a rotation vector of angle φ:
/// `a = (φ/2)/tan(φ/2)`, `b = (1 − a)/φ²`, and `a'/φ`, `b'/φ` (series for small φ).
pub(crate) fn tangent_coefficients(phi: f64) -> (f64, f64, f64, f64) {
    if phi < 2e-2 {
        let p2 = phi * phi;
        let p4 = p2 * p2;
        // (Products with the reciprocals, folded at compile time: no division.)
        let a = 1.0 - p2 * (1.0 / 12.0) - p4 * (1.0 / 720.0) - p4 * p2 * (1.0 / 30240.0);
        let b = 1.0 / 12.0 + p2 * (1.0 / 720.0) + p4 * (1.0 / 30240.0);
        let da = -1.0 / 6.0 - p2 * (1.0 / 180.0) - p4 * (1.0 / 5040.0);
        let db = 1.0 / 360.0 + p2 * (1.0 / 7560.0);
        (a, b, da, db)
    } else {
        let half = 0.5 * phi;
        let a = half / half.tan();
        let b = (1.0 - a) / (phi * phi);
        let s = half.sin();
        let a_prime = 0.5 / half.tan() - 0.25 * phi / (s * s);
        let b_prime = -a_prime / (phi * phi) - 2.0 * (1.0 - a) / (phi * phi * phi);
        (a, b, a_prime / phi, b_prime / phi)
    }
}

/// `T_s⁻¹(θ)`: maps a spin δw to the variation of the rotation vector, `δθ = T_s⁻¹(θ)·δw`
/// (Battini & Pacoste 2002, eq. 15): `a·I + b·θθᵀ − ½·S(θ)`.
pub(crate) fn inverse_tangent(theta: &Vector3<f64>) -> Matrix3<f64> {
    let (a, b, _, _) = tangent_coefficients(theta.norm());
    Matrix3::identity() * a + theta * theta.transpose() * b - skew(theta) * 0.5
}

/// `∂(T_s⁻ᵀ(θ)·m)/∂θ` for a fixed vector `m`: the derivative of the spin-conjugate moment
/// with respect to the rotation vector (used for the `K_h` block of the co-rotational
/// tangent). With `h = a·m + b·θ(θ·m) + ½ θ×m`:
/// `∂h/∂θ = (a'/φ) m θᵀ + (b'/φ)(θ·m) θθᵀ + b(θ mᵀ + (θ·m) I) − ½ S(m)`.
#[cfg(test)] // only the finite-difference checks of this file use it
fn d_inverse_tangent_transpose_times(theta: &Vector3<f64>, m: &Vector3<f64>) -> Matrix3<f64> {
    let (_, b, da, db) = tangent_coefficients(theta.norm());
    let tm = theta.dot(m);
    m * theta.transpose() * da
        + theta * theta.transpose() * (db * tm)
        + (theta * m.transpose() + Matrix3::identity() * tm) * b
        - skew(m) * 0.5
}

/// [`inverse_tangent`] and [`d_inverse_tangent_transpose_times`] together, the coefficients
/// evaluated once (bit-for-bit the results of the two functions).
#[inline(always)]
pub(crate) fn inverse_tangent_and_derivative(
    theta: &Vector3<f64>,
    m: &Vector3<f64>,
) -> (Matrix3<f64>, Matrix3<f64>) {
    inverse_tangent_and_derivative_with(theta, m, tangent_coefficients(theta.norm()))
}

/// [`inverse_tangent_and_derivative`] with the coefficients `(a, b, a'/φ, b'/φ)` of
/// [`tangent_coefficients`] given: generic over the scalar, so that four elements' ends are
/// computed in the lanes of [`crate::fem::element::lanes::F64x4`], each lane's bits the
/// `f64` ones (the coefficients, which branch on the angle, are taken lane by lane).
#[inline(always)]
pub(crate) fn inverse_tangent_and_derivative_with<T: Lane>(
    theta: &Vector3<T>,
    m: &Vector3<T>,
    (a, b, da, db): (T, T, T, T),
) -> (Matrix3<T>, Matrix3<T>) {
    let half = T::splat(0.5);
    let tt = outer(theta, theta);
    let t = identity::<T>() * a + tt * b - skew_of(theta) * half;
    let tm = theta.dot(m);
    let d = outer(m, theta) * da + tt * (db * tm) + (outer(theta, m) + identity::<T>() * tm) * b
        - skew_of(m) * half;
    (t, d)
}

/// The outer product `a·bᵀ`, entry by entry: nalgebra's `a * b.transpose()` bit for bit
/// (one product per entry), inlined (nalgebra's generic product was an out-of-line call for
/// the four-lane scalar).
#[inline(always)]
fn outer<T: Lane>(a: &Vector3<T>, b: &Vector3<T>) -> Matrix3<T> {
    Matrix3::from_fn(|i, j| a[i] * b[j])
}

/// The 3×3 identity (nalgebra's `identity()` fills through an iterator: a store loop for a
/// 32-byte scalar).
#[inline(always)]
fn identity<T: Lane>() -> Matrix3<T> {
    let mut i = zeros::<T, 3, 3>();
    for k in 0..3 {
        i[(k, k)] = T::one();
    }
    i
}

/// [`skew`] over any scalar (`f64`, or four elements' lanes).
#[inline(always)]
fn skew_of<T: Lane>(a: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -a.z, a.y, a.z, z, -a.x, -a.y, a.x, z)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The small-angle series of `log_map` against the library's `atan2` form, over
    /// angles from 1e-12 rad to just past the switch (t = ⅛, 14.25°): within 4 ulp of the
    /// angle (both are rounded; the series' truncation is < 1e-21), and continuous at the
    /// switch.
    #[test]
    fn log_series_matches_atan2_to_round_off() {
        let axis = Vector3::new(0.48, -0.6, 0.64);
        let switch = 4.0 * (0.125_f64).atan();
        let mut angle = 1e-12;
        while angle < 1.05 * switch {
            let q = exp_map(&(axis * angle));
            let (w, v) = (q.w, q.imag());
            let reference = v * (2.0 * v.norm().atan2(w) / v.norm());
            let got = log_map(&q);
            assert!(
                (got - reference).norm() <= 4.0 * f64::EPSILON * angle,
                "{angle}: {got:?} against {reference:?}"
            );
            angle *= 1.07;
        }
        let at = |a: f64| log_map(&exp_map(&(axis * a))).norm();
        let (below, above) = (at(switch * (1.0 - 1e-12)), at(switch * (1.0 + 1e-12)));
        assert!(
            (above - below).abs() <= 1e-11 * switch + 8.0 * f64::EPSILON,
            "{below} {above}"
        );
    }

    /// The frame quaternion against nalgebra's `from_rotation_matrix` on rotations that
    /// take each of Shepperd's four branches: the same rotation to round-off.
    #[test]
    fn quaternion_of_rotation_matches_nalgebra_in_every_branch() {
        for t in [
            Vector3::new(0.3, -0.2, 0.1),
            Vector3::new(3.0, 0.1, -0.2),
            Vector3::new(0.1, 3.0, 0.2),
            Vector3::new(-0.2, 0.1, 3.0),
            Vector3::new(1.7, -1.9, 1.2),
        ] {
            let r = exp_map(&t).to_rotation_matrix();
            let reference = UnitQuaternion::from_rotation_matrix(&r);
            let got = quaternion_of_rotation(r.matrix());
            assert!(
                (got.coords - reference.coords).norm() < 4.0 * f64::EPSILON,
                "{t:?}: {got:?} against {reference:?}"
            );
        }
    }

    #[test]
    fn log_inverts_exp_up_to_nearly_pi() {
        for t in [
            Vector3::new(1e-14, 0.0, 0.0),
            Vector3::new(0.3, -0.2, 0.1),
            Vector3::new(0.0, 3.1, 0.0),
            Vector3::new(1.0, 1.0, -1.5),
        ] {
            let back = log_map(&exp_map(&t));
            assert!(
                (back - t).norm() < 1e-12 * (1.0 + t.norm()),
                "{t:?} -> {back:?}"
            );
        }
    }

    #[test]
    fn inverse_tangent_matches_finite_difference_of_log() {
        // δθ = T_s⁻¹(θ) δw with exp((θ+δθ)^) = exp(δŵ) exp(θ̂).
        for theta in [Vector3::new(0.4, -0.7, 0.2), Vector3::new(1e-3, 2e-3, 0.0)] {
            let t = inverse_tangent(&theta);
            let h = 1e-6;
            for k in 0..3 {
                let mut dw = Vector3::zeros();
                dw[k] = h;
                let plus = log_map(&(exp_map(&dw) * exp_map(&theta)));
                let minus = log_map(&(exp_map(&-dw) * exp_map(&theta)));
                let fd = (plus - minus) / (2.0 * h);
                assert!(
                    (fd - t.column(k)).norm() < 1e-8,
                    "{k}: {fd:?} vs {:?}",
                    t.column(k)
                );
            }
        }
    }

    #[test]
    fn joint_inverse_tangent_and_derivative_equal_the_separate_functions() {
        let m = Vector3::new(3.0, -1.0, 2.0);
        for theta in [
            Vector3::new(0.5, 0.3, -0.9),
            Vector3::new(1e-3, -2e-3, 5e-4),
        ] {
            let (t, d) = inverse_tangent_and_derivative(&theta, &m);
            assert_eq!(t, inverse_tangent(&theta));
            assert_eq!(d, d_inverse_tangent_transpose_times(&theta, &m));
        }
    }

    #[test]
    fn derivative_of_conjugate_moment_matches_finite_difference() {
        let m = Vector3::new(3.0, -1.0, 2.0);
        for theta in [
            Vector3::new(0.5, 0.3, -0.9),
            Vector3::new(1e-3, -2e-3, 5e-4),
        ] {
            let d = d_inverse_tangent_transpose_times(&theta, &m);
            let h = 1e-6;
            for k in 0..3 {
                let mut e = Vector3::zeros();
                e[k] = h;
                let fd = (inverse_tangent(&(theta + e)).transpose() * m
                    - inverse_tangent(&(theta - e)).transpose() * m)
                    / (2.0 * h);
                assert!(
                    (fd - d.column(k)).norm() < 1e-7,
                    "{k}: {fd:?} vs {:?}",
                    d.column(k)
                );
            }
        }
    }
}
