//! The iteration matrix refreshed element by element within a time step: Newton's method
//! with a deliberately approximate derivative, which converges q-linearly at a rate that
//! shrinks with the derivative's error (Kelley 1995, *Iterative Methods for Linear and
//! Nonlinear Equations*, SIAM, ch. 5, errors in the derivative; the chord method is the
//! extreme of never updating it).
//!
//! The first evaluation with the iteration matrix of a step computes every element's tangent
//! and keeps it ([`TangentPass::Keep`]). A later one in the same step evaluates every force
//! as a residual-only evaluation does, and recomputes the tangent of an element only where
//! the kept one went stale ([`KeptTangent::is_stale`]), adding the change to the kept line
//! matrix ([`TangentPass::Refresh`]); the distributed loads', the seabed's and the mass's
//! tangents stay those of the step's first iteration matrix. Convergence is still judged on
//! the residual and the corrections, so a converged step is the same equilibrium; only the
//! iterations to reach it change.
//!
//! What makes this pay is the hysteretic bending law: piecewise linear in the curvature, so
//! an element's law tangent changes only where a slider begins or stops slipping, and after
//! a step's first correction that is a few elements of a line (a median of 4 of 200 on the
//! hysteretic bench riser, BENCHMARKS.md session 17), while the law's first iterate is far
//! off because of exactly those elements.
//!
//! An element's tangent is recomputed when its local tangent, its frame or its axial force
//! moved by more than [`LAW_CHANGE`], [`FRAME_TURN_RAD`] or [`AXIAL_CHANGE`] since it was
//! kept. The three were chosen on the Newton iterations per step against the full tangent
//! (BENCHMARKS.md, session 17): on the hysteretic bench riser (200 elements, 20 s; 2.07 with
//! the full tangent), the shipped `free-hang-120m-hysteretic` (3.23) and `pure-vibration`
//! (2.13), thresholds (1e-2, 1e-4, 1e-3) gave 2.15, 3.54 and 2.30; (1e-2, 1e-5, 1e-4) 2.07,
//! 3.40 and 2.25; the chosen (1e-3, 1e-5, 1e-4) 2.07, 3.28 and 2.16, recomputing 10 %, 18 %
//! and 61 % of the elements per refreshed evaluation.

use crate::fem::element::{ElementResponse, Matrix12};
use crate::solve::linear::LineMatrix;
use nalgebra::{Matrix3, SMatrix};

/// The local tangent `[N, m₁, m₂]` of an element (7 × 7).
pub(crate) type LocalTangent = SMatrix<f64, 7, 7>;

/// Change of an entry of an element's local tangent, relative to the larger of the diagonal
/// entries of its row and its column, above which the element's tangent is recomputed. One
/// slider of the seed table's 84 per Gauss point that begins to slip changes the bending
/// tangent by ≈ 1/84 ≈ 1.2e-2 of the stick stiffness, the smallest sliders by less. The
/// axial entries count too: a table law's free-energy term `EA·∂²Ψ_b/∂T²·EA/l` changes the
/// axial stiffness where the tension crosses a tabulated tension (by 36 % on the shipped
/// `pure-vibration` cantilever near T = 0; with the bending block alone that run took its
/// subdivided steps from 22 to 588).
pub(crate) const LAW_CHANGE: f64 = 1e-3;

/// Largest change of an entry of the element frame `[r₁ r₂ r₃]` (≈ the angle the frame
/// turned, rad) above which the element's tangent is recomputed: the transformation to
/// global axes turns with it.
pub(crate) const FRAME_TURN_RAD: f64 = 1e-5;

/// Change of the axial force, relative to the element's transverse stiffness scale
/// `|N| + 12·EI/l²` (its geometric stiffness `N/l` against its bending stiffness `12·EI/l³`),
/// above which the element's tangent is recomputed.
pub(crate) const AXIAL_CHANGE: f64 = 1e-4;

/// An element's tangent as it entered the iteration matrix, with what it was computed from.
#[derive(Debug, Clone)]
pub(crate) struct KeptTangent {
    /// The element's global tangent (elastic and its extra local force), as added to the
    /// line matrix.
    pub(crate) global: Matrix12,
    /// Its elastic local tangent.
    local: LocalTangent,
    /// Its frame `[r₁ r₂ r₃]`.
    frame: Matrix3<f64>,
    /// Its axial force N, N.
    axial_force_n: f64,
}

impl KeptTangent {
    /// The tangent of the element response `r` as the assembly adds it.
    pub(crate) fn of(r: &ElementResponse) -> Self {
        Self {
            global: r.tangent,
            local: r.local.tangent,
            frame: r.frame,
            axial_force_n: r.local.force[0],
        }
    }

    /// Whether the element's tangent must be recomputed for an element now at `frame`, with
    /// elastic local tangent `local` and axial force `axial_force_n`, of unstretched length
    /// `length_m`: an entry of its local tangent changed by more than [`LAW_CHANGE`], its
    /// frame turned by more than [`FRAME_TURN_RAD`], or its axial force changed by more than
    /// [`AXIAL_CHANGE`] of its transverse stiffness scale. The bending stiffness `EI` is
    /// read off the local tangent (a diagonal bending entry `4·EI/l` of the Hermite beam).
    /// NaN anywhere is a change.
    pub(crate) fn is_stale(
        &self,
        local: &LocalTangent,
        frame: &Matrix3<f64>,
        axial_force_n: f64,
        length_m: f64,
    ) -> bool {
        let law = law_within(&self.local, local);
        let turn = (frame - self.frame).abs().max() <= FRAME_TURN_RAD;
        let bending = self.local[(2, 2)].abs().max(self.local[(3, 3)].abs());
        let scale = self.axial_force_n.abs() + 3.0 * bending / length_m;
        let axial = (axial_force_n - self.axial_force_n).abs() <= AXIAL_CHANGE * scale;
        // Written as "within" tests so that a NaN fails them.
        !(law && turn && axial)
    }
}

/// Whether every entry of the local tangent is within [`LAW_CHANGE`] of the larger diagonal
/// entry of its row and column of what it was (false with a NaN).
fn law_within(before: &LocalTangent, now: &LocalTangent) -> bool {
    let diagonal = now.diagonal().abs();
    (0..7).all(|j| {
        (0..7).all(|i| {
            let scale = diagonal[i].max(diagonal[j]);
            (now[(i, j)] - before[(i, j)]).abs() <= LAW_CHANGE * scale
        })
    })
}

/// The kept tangents of a line's elements, one per element in element order.
#[derive(Debug, Clone, Default)]
pub(crate) struct ElementTangents {
    kept: Vec<KeptTangent>,
    /// Elements whose tangent the refresh passes recomputed, in all.
    refreshed: u64,
}

impl ElementTangents {
    /// Start keeping a new set (element 0 first).
    pub(crate) fn clear(&mut self) {
        self.kept.clear();
    }

    /// Keep the next element's tangent (elements in order from the last [`Self::clear`]).
    pub(crate) fn push(&mut self, kept: KeptTangent) {
        self.kept.push(kept);
    }

    /// The kept tangent of element `e`.
    pub(crate) fn of_mut(&mut self, e: usize) -> &mut KeptTangent {
        &mut self.kept[e]
    }

    /// Count one element whose tangent a refresh recomputed.
    pub(crate) fn count_refreshed(&mut self) {
        self.refreshed += 1;
    }

    /// Elements recomputed by the refresh passes, in all.
    pub(crate) fn refreshed(&self) -> u64 {
        self.refreshed
    }
}

/// How an assembly with the iteration matrix treats the elements' tangents.
pub(crate) enum TangentPass<'a> {
    /// Every element's tangent from scratch, nothing kept.
    Full,
    /// Every element's tangent from scratch, kept in order.
    Keep(&'a mut ElementTangents),
    /// The assembly is a residual-only one; the elements whose kept tangent is stale get
    /// their tangent recomputed, kept, and its change added to `matrix`.
    Refresh {
        kept: &'a mut ElementTangents,
        matrix: &'a mut LineMatrix,
    },
}

impl TangentPass<'_> {
    /// Whether this pass reads or writes kept tangents (the element loop is then serial).
    pub(crate) fn keeps(&self) -> bool {
        !matches!(self, TangentPass::Full)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kept(local: LocalTangent) -> KeptTangent {
        let mut r = ElementResponse::blank();
        r.local.tangent = local;
        r.local.force[0] = 1.0e5;
        KeptTangent::of(&r)
    }

    fn beam_tangent(ei: f64, l: f64) -> LocalTangent {
        let mut k = LocalTangent::zeros();
        k[(0, 0)] = 5e8 / l;
        for (a, b) in [(2, 5), (3, 6)] {
            k[(a, a)] = 4.0 * ei / l;
            k[(b, b)] = 4.0 * ei / l;
            k[(a, b)] = 2.0 * ei / l;
            k[(b, a)] = 2.0 * ei / l;
        }
        k
    }

    /// The same tangent, frame and force is fresh; each of the three changes beyond its
    /// threshold makes it stale, and below it does not.
    #[test]
    fn staleness_follows_each_of_the_three_rules() {
        let (ei, l) = (1.0e4, 2.5);
        let k = beam_tangent(ei, l);
        let kt = kept(k);
        let r = Matrix3::identity();
        assert!(!kt.is_stale(&k, &r, 1.0e5, l));

        // A slider that slips: a bending entry drops by 0.2 % (stale), by 0.05 % (fresh);
        // the axial stiffness by 0.2 % (stale).
        let scaled = |i: usize, j: usize, f: f64| {
            let mut m = k;
            m[(i, j)] *= f;
            m
        };
        assert!(kt.is_stale(&scaled(2, 2, 0.998), &r, 1.0e5, l));
        assert!(!kt.is_stale(&scaled(2, 2, 0.9995), &r, 1.0e5, l));
        assert!(kt.is_stale(&scaled(0, 0, 0.998), &r, 1.0e5, l));
        // An off-diagonal bending entry against the larger diagonal entry of its row and
        // column (4·EI/l): 2·EI/l down by 0.2 % is 0.1 % of it, at the threshold; by 0.4 %
        // beyond it.
        assert!(kt.is_stale(&scaled(2, 5, 0.996), &r, 1.0e5, l));
        assert!(!kt.is_stale(&scaled(2, 5, 0.999), &r, 1.0e5, l));

        // A frame turned by 2e-5 rad about the third axis (stale), by 5e-6 (fresh).
        let turn = |a: f64| *nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), a).matrix();
        assert!(kt.is_stale(&k, &turn(2e-5), 1.0e5, l));
        assert!(!kt.is_stale(&k, &turn(5e-6), 1.0e5, l));

        // The axial force: scale |N| + 12·EI/l² = 1e5 + 19 200 N, so 1e-4 of it ≈ 11.9 N.
        assert!(kt.is_stale(&k, &r, 1.0e5 + 13.0, l));
        assert!(!kt.is_stale(&k, &r, 1.0e5 + 10.0, l));

        // A NaN anywhere is stale.
        assert!(kt.is_stale(&scaled(3, 6, f64::NAN), &r, 1.0e5, l));
        assert!(kt.is_stale(&k, &r, f64::NAN, l));
    }

    use nalgebra::Vector3;
}
