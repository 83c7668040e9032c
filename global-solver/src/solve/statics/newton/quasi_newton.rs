//! Chord steps as quasi-Newton steps: the corrections of a run of chord steps with one kept
//! factorisation, updated by Broyden's ("good") rank-one updates of the inverse in the
//! error-oriented form of Deuflhard's QNERR (Deuflhard 2004, *Newton Methods for Nonlinear
//! Problems*, §2.1; the recursion below is checked against explicitly formed Broyden
//! updates in its test).
//!
//! With H₀ = K₀⁻¹ the factorised tangent, Δx₀ the Newton correction solved with it and
//! Δx₁ … Δxₖ the chord steps since, the next step from the simplified correction
//! v = −K₀⁻¹·r(xₖ₊₁) is
//!
//! ```text
//! v ← v + Δxᵢ·(Δxᵢ₋₁·v)/|Δxᵢ₋₁|²   for i = 1 … k,
//! Δxₖ₊₁ = v/(1 − αₖ),   αₖ = Δxₖ·v/|Δxₖ|²,
//! ```
//!
//! which is −Hₖ₊₁·r(xₖ₊₁) for the Broyden update Hₖ₊₁ of Hₖ along the secant of the last
//! step: no matrix is formed, each step costs k + 1 dot products and updates of length n
//! besides the solve. A plain chord step contracts linearly with the tangent's change; the
//! update makes the second and later chord steps of a run contract faster (on the whipping
//! touchdown riser 4e-1 → 1e-4 N instead of → 1e-2 N, BENCHMARKS.md session 13).

use crate::solve::linear::dot;

/// The largest |αₖ| at which the update is applied (beyond it 1/(1 − α) amplifies the step
/// and the secant information is no longer trustworthy: the run is restarted as plain chord
/// steps, as QNERR restarts when its contraction test fails).
const LARGEST_ALPHA: f64 = 0.5;

/// The corrections of the current run (Δx₀, the Newton correction, then the chord steps),
/// their buffers kept across solves.
#[derive(Debug, Clone, Default)]
pub(super) struct ChordRun {
    steps: Vec<Vec<f64>>,
    /// |Δxᵢ|² of each.
    norms: Vec<f64>,
    len: usize,
}

impl ChordRun {
    /// A new run from the Newton correction `delta` just solved with a fresh factorisation.
    pub(super) fn start(&mut self, delta: &[f64]) {
        self.len = 0;
        self.push(delta);
    }

    fn push(&mut self, delta: &[f64]) {
        if self.steps.len() == self.len {
            self.steps.push(Vec::new());
            self.norms.push(0.0);
        }
        let s = &mut self.steps[self.len];
        s.clear();
        s.extend_from_slice(delta);
        self.norms[self.len] = dot(delta, delta);
        self.len += 1;
    }

    /// Turn the simplified correction `v` (in `delta`) into the quasi-Newton step of the
    /// run (module documentation) and record it; a run without a Newton correction, or one
    /// whose α is beyond [`LARGEST_ALPHA`], leaves `delta` the plain chord step (and ends).
    pub(super) fn update(&mut self, delta: &mut [f64]) {
        if self.len == 0
            || self.norms[..self.len]
                .iter()
                .any(|&n| n <= 0.0 || n.is_nan())
        {
            self.len = 0;
            return;
        }
        for i in 1..self.len {
            let c = dot(&self.steps[i - 1], delta) / self.norms[i - 1];
            axpy(c, &self.steps[i], delta);
        }
        let last = self.len - 1;
        let alpha = dot(&self.steps[last], delta) / self.norms[last];
        if alpha.abs() < LARGEST_ALPHA {
            let f = 1.0 / (1.0 - alpha);
            delta.iter_mut().for_each(|d| *d *= f);
            self.push(delta);
        } else {
            self.len = 0;
        }
    }
}

/// `y += c·x`.
fn axpy(c: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += c * x;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// On a linear system A·x = b with a wrong "tangent" K₀, the updated steps are
    /// −Hₖ·r with Hₖ Broyden's good inverse updates formed explicitly
    /// (Hₖ₊₁ = Hₖ + (s − Hₖy)·sᵀHₖ/(sᵀHₖy)), to round-off; and after five steps their
    /// residual is below 1/20 of five plain chord steps' with K₀ (1/92 when written).
    #[test]
    fn the_updated_chord_steps_are_broydens_good_inverse_updates() {
        let n = 6;
        let a = DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                4.0 + i as f64
            } else {
                0.3 * ((i * 7 + j * 3) % 5) as f64 - 0.5
            }
        });
        let k0 = DMatrix::from_fn(
            n,
            n,
            |i, j| if i == j { a[(i, j)] * 1.3 } else { a[(i, j)] },
        );
        let b = DVector::from_fn(n, |i, _| 1.0 + i as f64);
        let k0_inv = k0.clone().try_inverse().expect("invertible");
        let residual = |x: &DVector<f64>| &a * x - &b;
        // Explicit Broyden: x₁ = x₀ + Δx₀ with Δx₀ = −K₀⁻¹·r₀, then the updates.
        let mut x = DVector::zeros(n);
        let mut h = k0_inv.clone();
        let mut run = ChordRun::default();
        let mut dx: DVector<f64> = -(&h * residual(&x));
        run.start(dx.as_slice());
        let mut x_run = &x + &dx;
        let mut r_old = residual(&x);
        x += &dx;
        for _ in 0..4 {
            let r = residual(&x);
            let y = &r - &r_old;
            let hy = &h * &y;
            let denom = dx.dot(&hy);
            h += (&dx - &hy) * (dx.transpose() * &h) / denom;
            let next: DVector<f64> = -(&h * &r);
            let mut v: Vec<f64> = (-(&k0_inv * residual(&x_run))).as_slice().to_vec();
            run.update(&mut v);
            for (p, q) in v.iter().zip(next.iter()) {
                assert!((p - q).abs() <= 1e-10 * q.abs().max(1e-3), "{p} vs {q}");
            }
            x_run += DVector::from_vec(v);
            r_old = r;
            dx = next;
            x += &dx;
        }
        let broyden = residual(&x_run).norm();
        let mut xc = DVector::zeros(n);
        for _ in 0..5 {
            xc -= &k0_inv * residual(&xc);
        }
        let chord = residual(&xc).norm();
        assert!(
            broyden < 0.05 * chord,
            "Broyden {broyden:e}, chord {chord:e}"
        );
    }
}
