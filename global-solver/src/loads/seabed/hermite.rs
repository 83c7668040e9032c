//! Normal seabed reaction on one beam element as a **Winkler foundation on the element's
//! cubic (Hermite) shape**, integrated with Gauss points over the penetrating part, with its
//! consistent tangent in the translations *and* rotations of both nodes.
//!
//! Shape. With the nodes x₁, x₂, the current chord length L = |x₂ − x₁| and the unit pipe
//! tangents t₁, t₂ of the nodal triads, the centreline is the cubic Hermite curve
//!
//!   x(ξ) = H₀₀ x₁ + H₀₁ x₂ + L (H₁₀ t₁ + H₁₁ t₂),   ξ ∈ [0, 1],
//!   H₀₀ = 1 − 3ξ² + 2ξ³, H₀₁ = 3ξ² − 2ξ³, H₁₀ = ξ − 2ξ² + ξ³, H₁₁ = ξ³ − ξ²
//!
//! (straight when t₁ = t₂ = e = (x₂ − x₁)/L, since H₀₁ + H₁₀ + H₁₁ = ξ). This is the
//! interpolation of the co-rotational beam's transverse deflection; the chord-wise penalty
//! of [`super::normal`] sees only the straight chord, which under a curved pipe gives the
//! deflection error (βh)²/12 of a Winkler beam (1.3 % at βh = 0.4).
//!
//! Contact. The gap of a point is its clearance from the seabed less the contact offset r
//! (the pipe's outer radius when contact is at the outer surface, 0 at the centreline):
//! g(ξ) = clearance(x(ξ)) − r. The reaction per unit length is q = c·max(−g, 0)·n with
//! c = k·D (Winkler modulus), n the seabed normal. Its virtual work ∫ q·δx L dξ gives the
//! generalised nodal forces (forces and moments, conjugate to the translations and the
//! spatial rotation increments δθ, δt_a = δθ_a × t_a):
//!
//!   F₁ = L∫H₀₀ q − e (L∫ sᵀq),  F₂ = L∫H₀₁ q + e (L∫ sᵀq),  s = H₁₀ t₁ + H₁₁ t₂,
//!   M₁ = L² t₁ × ∫H₁₀ q,        M₂ = L² t₂ × ∫H₁₁ q.
//!
//! Partial contact: the roots of g on [0, 1] are found (sampling, then bisection; over a plane
//! an element wholly clear or wholly penetrating is settled by one bound of the cubic g,
//! [`super::gap_intervals::plane_gap_bound`], with the same answer) and each
//! penetrating sub-interval is integrated with 4-point Gauss–Legendre. For a plane seabed g
//! is a cubic in ξ, every integrand is a polynomial of degree ≤ 6 and the quadrature is
//! exact; the integrand vanishes at the roots, so the motion of the contact boundary adds
//! nothing to the tangent (Leibniz), which is therefore the exact derivative. An element
//! that the bound settles as penetrating over its whole length gets the same sums in closed
//! form from the Hermite moments ([`whole_plane`]: one tangent per element, not one per Gauss
//! point). For a profile
//! seabed the same rule integrates the (non-polynomial) gap approximately, converging with
//! the element length.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

pub(crate) use super::gap_intervals::penetrating_intervals;
use super::gap_intervals::{plane_gap_bound, sampled_intervals, GapBound, Intervals};
use super::hermite_tangent::{
    add_contact_end_motion, add_gauss_point_tangent, remove_mean_moments,
};
use super::surface::{Clearance, SeabedSurface};
use crate::fem::rotation::skew;
use whole_plane::whole_plane_sums;

mod whole_plane;

/// Gauss–Legendre points on [−1, 1] and weights, 4 points (exact to degree 7).
const GAUSS4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// A point this close to the seabed counts as touching it, m: it carries no force but the
/// contact tangent.
const TOUCHING_GAP_M: f64 = 1e-9;

/// The cubic Hermite centreline of one element (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HermiteShape {
    pub x: [Vector3<f64>; 2],
    /// Unit pipe tangents at the nodes.
    pub t: [Vector3<f64>; 2],
    /// Current chord length L, m.
    pub length_m: f64,
    /// Unit chord e = (x₂ − x₁)/L.
    pub chord: Vector3<f64>,
}

/// The four Hermite functions [H₀₀, H₀₁, H₁₀, H₁₁] at ξ.
pub fn hermite_functions(xi: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        3.0 * x2 - 2.0 * x3,
        xi - 2.0 * x2 + x3,
        x3 - x2,
    ]
}

impl HermiteShape {
    /// The shape through `x1`, `x2` with pipe tangents `t1`, `t2` (normalised here).
    pub fn new(x1: Vector3<f64>, x2: Vector3<f64>, t1: Vector3<f64>, t2: Vector3<f64>) -> Self {
        let d = x2 - x1;
        let length_m = d.norm();
        let chord = if length_m > 0.0 {
            d / length_m
        } else {
            Vector3::zeros()
        };
        Self {
            x: [x1, x2],
            t: [t1.normalize(), t2.normalize()],
            length_m,
            chord,
        }
    }

    /// The straight shape of the chord (t₁ = t₂ = e).
    pub fn straight(x1: Vector3<f64>, x2: Vector3<f64>) -> Self {
        let e = x2 - x1;
        let mut s = Self::new(x1, x2, e, e);
        if s.length_m == 0.0 {
            s.t = [Vector3::zeros(); 2];
        }
        s
    }

    /// The point at ξ.
    pub fn point(&self, xi: f64) -> Vector3<f64> {
        let h = hermite_functions(xi);
        h[0] * self.x[0] + h[1] * self.x[1] + self.length_m * (h[2] * self.t[0] + h[3] * self.t[1])
    }

    /// Bound of the distance between the curve and its chord, m: |H₁₀|, |H₁₁| ≤ 4/27 and
    /// L(H₁₀t₁ + H₁₁t₂) − (H₁₀ + H₁₁)(x₂ − x₁) = L(H₁₀(t₁ − e) + H₁₁(t₂ − e)).
    fn bow_bound_m(&self) -> f64 {
        4.0 / 27.0
            * self.length_m
            * ((self.t[0] - self.chord).norm() + (self.t[1] - self.chord).norm())
    }

    /// ∂x/∂ξ at ξ.
    pub(super) fn derivative(&self, xi: f64) -> Vector3<f64> {
        let x2 = xi * xi;
        let dh = [
            -6.0 * xi + 6.0 * x2,
            6.0 * xi - 6.0 * x2,
            1.0 - 4.0 * xi + 3.0 * x2,
            3.0 * x2 - 2.0 * xi,
        ];
        dh[0] * self.x[0]
            + dh[1] * self.x[1]
            + self.length_m * (dh[2] * self.t[0] + dh[3] * self.t[1])
    }

    /// ∂x(ξ)/∂[x₁, θ₁, x₂, θ₂] (3 × 12; θ_a the spatial rotation increment of node a).
    pub(super) fn b_matrix(&self, h: &[f64; 4]) -> SMatrix<f64, 3, 12> {
        let s = h[2] * self.t[0] + h[3] * self.t[1];
        let se: Matrix3<f64> = s * self.chord.transpose();
        let mut b = SMatrix::<f64, 3, 12>::zeros();
        b.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * h[0] - se));
        b.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-self.length_m * h[2] * skew(&self.t[0])));
        b.fixed_view_mut::<3, 3>(0, 6)
            .copy_from(&(Matrix3::identity() * h[1] + se));
        b.fixed_view_mut::<3, 3>(0, 9)
            .copy_from(&(-self.length_m * h[3] * skew(&self.t[1])));
        b
    }

    /// ∂L/∂[x₁, θ₁, x₂, θ₂].
    pub(super) fn d_length(&self) -> SVector<f64, 12> {
        let mut d = SVector::<f64, 12>::zeros();
        d.fixed_rows_mut::<3>(0).copy_from(&(-self.chord));
        d.fixed_rows_mut::<3>(6).copy_from(&self.chord);
        d
    }

    /// Bᵀq at ξ (without the factor L), with the two scalars of its derivative: `sq` =
    /// (H₁₀·t₁ + H₁₁·t₂)·q and `tq` = tₐ × q.
    #[inline(always)]
    fn b_transpose_load(
        &self,
        h: &[f64; 4],
        q: &Vector3<f64>,
    ) -> (SVector<f64, 12>, f64, [Vector3<f64>; 2]) {
        let (l, e) = (self.length_m, self.chord);
        let s = h[2] * self.t[0] + h[3] * self.t[1];
        let sq = s.dot(q);
        let tq = [self.t[0].cross(q), self.t[1].cross(q)];
        let mut f = SVector::<f64, 12>::zeros();
        f.fixed_rows_mut::<3>(0).copy_from(&(h[0] * q - e * sq));
        f.fixed_rows_mut::<3>(3).copy_from(&(l * h[2] * tq[0]));
        f.fixed_rows_mut::<3>(6).copy_from(&(h[1] * q + e * sq));
        f.fixed_rows_mut::<3>(9).copy_from(&(l * h[3] * tq[1]));
        (f, sq, tq)
    }

    /// Bᵀq at ξ (the generalised nodal load of a unit-length load q at ξ, without the factor
    /// L) and, into `d`, its derivative with q held fixed (the change of B with the shape).
    /// `d` is the caller's buffer, zero on its first use for this shape: the same blocks are
    /// overwritten at every ξ and the others stay zero.
    fn b_transpose_times(
        &self,
        h: &[f64; 4],
        q: &Vector3<f64>,
        d: &mut SMatrix<f64, 12, 12>,
    ) -> SVector<f64, 12> {
        let (l, e) = (self.length_m, self.chord);
        let (f, sq, tq) = self.b_transpose_load(h, q);
        if l > 0.0 {
            // ∂e/∂x₂ = −∂e/∂x₁ = (I − eeᵀ)/L.
            let p = (Matrix3::identity() - e * e.transpose()) * (sq / l);
            let dtheta = [
                -e * (h[2] * tq[0]).transpose(),
                -e * (h[3] * tq[1]).transpose(),
            ];
            for (row, sign) in [(0usize, 1.0), (6usize, -1.0)] {
                d.fixed_view_mut::<3, 3>(row, 0).copy_from(&(sign * p));
                d.fixed_view_mut::<3, 3>(row, 6).copy_from(&(-sign * p));
                d.fixed_view_mut::<3, 3>(row, 3)
                    .copy_from(&(sign * dtheta[0]));
                d.fixed_view_mut::<3, 3>(row, 9)
                    .copy_from(&(sign * dtheta[1]));
            }
        }
        let qx = skew(q);
        for (a, (row, ha)) in [(3usize, h[2]), (9usize, h[3])].into_iter().enumerate() {
            let col = 6 * a;
            // f_θa = L·H·(t_a × q): through L, and through t_a (δ(t×q) = −[q]×δt = [q]×[t]×δθ).
            d.fixed_view_mut::<3, 3>(row, 0)
                .copy_from(&(-ha * tq[a] * e.transpose()));
            d.fixed_view_mut::<3, 3>(row, 6)
                .copy_from(&(ha * tq[a] * e.transpose()));
            d.fixed_view_mut::<3, 3>(row, col + 3)
                .copy_from(&(l * ha * qx * skew(&self.t[a])));
        }
        f
    }
}

/// Normal contact of one element, generalised to the 12 DOFs [x₁, θ₁, x₂, θ₂].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementContact {
    /// External load of the seabed: [force 1, moment 1, force 2, moment 2], N and N·m.
    pub force: SVector<f64, 12>,
    /// ∂force/∂[x₁, θ₁, x₂, θ₂].
    pub d_force: SMatrix<f64, 12, 12>,
    /// Normal force carried by each node, N (∫ c·δ·H₀₀ L dξ and ∫ c·δ·H₀₁ L dξ: the two sum to
    /// the element's whole reaction); the friction acts on it.
    pub nodal_normal_force_n: [f64; 2],
    /// ∂(nodal normal force a)/∂[x₁, θ₁, x₂, θ₂].
    pub d_nodal_normal_force: [SVector<f64, 12>; 2],
    /// Reaction per unit length at each node, k·D·max(δ_a, 0), N/m (for output).
    pub reaction_n_per_m: [f64; 2],
    /// Penetration at each node (with the offset), m (negative: clearance).
    pub penetration_m: [f64; 2],
    /// Contact length carried by each node, m: L∫H₀₀ dξ and L∫H₀₁ dξ over the penetrating
    /// part (the normal force's weights without c·δ; the two sum to the contact length);
    /// the soil's shear springs act over it.
    pub nodal_contact_length_m: [f64; 2],
    /// ∂(nodal contact length a)/∂[x₁, θ₁, x₂, θ₂] (through L and the moving contact ends).
    pub d_nodal_contact_length: [SVector<f64, 12>; 2],
    /// Some part of the element penetrates.
    pub touching: bool,
}

impl ElementContact {
    pub(crate) fn clear(reaction: [f64; 2], penetration: [f64; 2]) -> Self {
        ElementContact {
            force: SVector::zeros(),
            d_force: SMatrix::zeros(),
            nodal_normal_force_n: [0.0; 2],
            d_nodal_normal_force: [SVector::zeros(); 2],
            reaction_n_per_m: reaction,
            penetration_m: penetration,
            nodal_contact_length_m: [0.0; 2],
            d_nodal_contact_length: [SVector::zeros(); 2],
            touching: false,
        }
    }
}

/// Winkler contact of the element `shape` with `seabed`: modulus c = k·D (`normal_stiffness`
/// k, N/m³, `contact_diameter_m` D), contact at `offset_m` below the centreline along the
/// seabed normal (see the module documentation); `line_ends[a]`: node a is an end of the
/// line (see [`remove_mean_moments`]). Exactly zero when the whole element is clear.
pub fn element_hermite_contact<S: SeabedSurface + ?Sized>(
    seabed: &S,
    shape: &HermiteShape,
    contact_diameter_m: f64,
    normal_stiffness_n_per_m3: f64,
    offset_m: f64,
    line_ends: [bool; 2],
) -> ElementContact {
    let mut out = ElementContact::clear([0.0; 2], [0.0; 2]);
    let ends = [seabed.clearance(&shape.x[0]), seabed.clearance(&shape.x[1])];
    hermite_contact_into(
        seabed,
        shape,
        [&ends[0], &ends[1]],
        contact_diameter_m,
        normal_stiffness_n_per_m3,
        offset_m,
        line_ends,
        true,
        &mut out,
    );
    out
}

/// A bound of the distance between any Hermite curve on a chord and the chord, per chord
/// length: the bow bound [`HermiteShape`]'s 4/27·L·(|t₁ − e| + |t₂ − e|) is at most
/// 4/27·(2 + 2) = 0.593 for unit tangents; 0.6 leaves 0.007·L for the round-off.
pub(crate) const ANY_BOW_PER_LENGTH: f64 = 0.6;

/// The nodal reactions k·D·max(δ_a, 0) of the element x₁–x₂ of chord length `length_m`,
/// whose nodes have the clearances `ends`, when it is certainly clear of a plane seabed —
/// both ends clear by more than 0.6·L, a bound of the distance between any Hermite curve on
/// that chord and the chord (the bow bound of [`element_hermite_contact`] is at most
/// 4/27·L·(2 + 2) = 0.593·L): one bounding test, no shape built. None when the element may
/// touch (then [`element_hermite_contact`] decides, with the same result).
pub(crate) fn certainly_clear<S: SeabedSurface + ?Sized>(
    seabed: &S,
    ends: [&Clearance; 2],
    length_m: f64,
    c: f64,
    offset_m: f64,
) -> Option<[f64; 2]> {
    if !seabed.is_plane() {
        return None;
    }
    let delta = [offset_m - ends[0].gap_m, offset_m - ends[1].gap_m];
    (-delta[0].max(delta[1]) > ANY_BOW_PER_LENGTH * length_m + TOUCHING_GAP_M)
        .then(|| [c * delta[0].max(0.0), c * delta[1].max(0.0)])
}

/// The penetrating parts of the curve `shape` whose nodes have the clearances `ends`
/// (`delta`: their penetrations with the offset), and whether [`plane_gap_bound`] settled
/// them as the whole element over a plane seabed: there settled by the bound when it
/// decides, else sampled. Touching within TOUCHING_GAP_M counts
/// as contact (zero force, full tangent), so that a pipe laid exactly on the seabed is
/// supported in the tangent (as the chord contact at δ₁ = δ₂ = 0) whatever the round-off of
/// its Hermite points.
fn contact_intervals<S: SeabedSurface + ?Sized>(
    seabed: &S,
    shape: &HermiteShape,
    ends: [&Clearance; 2],
    delta: [f64; 2],
    offset_m: f64,
) -> (Intervals, bool) {
    if seabed.is_plane() {
        let node_gap = [-delta[0] - TOUCHING_GAP_M, -delta[1] - TOUCHING_GAP_M];
        match plane_gap_bound(shape, &ends[0].normal, node_gap) {
            GapBound::Clear => return (Intervals::none(), false),
            GapBound::Penetrating => return (Intervals::whole(), true),
            GapBound::Unknown => {}
        }
    }
    let gap = |xi: f64| seabed.clearance(&shape.point(xi)).gap_m - offset_m - TOUCHING_GAP_M;
    (sampled_intervals(&gap), false)
}

/// [`element_hermite_contact`] written into `out`, of the element whose nodes have the
/// clearances `ends`: the line assembly keeps the contacts of the touching elements in its
/// own buffers instead of moving them. The reactions, penetrations and `touching` are always
/// set; the rest only when touching (else it keeps an earlier contact's values), and the
/// derivatives only with `tangent` (the forces, nodal normal forces and contact lengths are
/// the same bit for bit either way).
#[allow(clippy::too_many_arguments)] // the contact's inputs, each one thing
pub(crate) fn hermite_contact_into<S: SeabedSurface + ?Sized>(
    seabed: &S,
    shape: &HermiteShape,
    ends: [&Clearance; 2],
    contact_diameter_m: f64,
    normal_stiffness_n_per_m3: f64,
    offset_m: f64,
    line_ends: [bool; 2],
    tangent: bool,
    out: &mut ElementContact,
) {
    // In the CPU's widest vector build ([`riser_shared::simd`]).
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            let c = normal_stiffness_n_per_m3 * contact_diameter_m;
            let delta = [offset_m - ends[0].gap_m, offset_m - ends[1].gap_m];
            out.reaction_n_per_m = [c * delta[0].max(0.0), c * delta[1].max(0.0)];
            out.penetration_m = delta;
            out.touching = false;
            // A plane seabed: the curve is within the bow bound of its chord, whose gap is linear.
            if seabed.is_plane() && -delta[0].max(delta[1]) > shape.bow_bound_m() + TOUCHING_GAP_M {
                return;
            }
            let (intervals, whole_plane) = contact_intervals(seabed, shape, ends, delta, offset_m);
            if intervals.is_empty() {
                return;
            }
            out.touching = true;
            let at_line_end = line_ends.contains(&true);
            let mut sums = GaussSums::zeros();
            let flags = (at_line_end, tangent);
            if whole_plane {
                let n = &ends[0].normal;
                whole_plane_sums(shape, delta, n, c, flags, &mut sums, out);
            } else {
                let point = GaussPointContact {
                    seabed,
                    shape,
                    c,
                    offset_m,
                    at_line_end,
                };
                point.sums(intervals.as_slice(), tangent, &mut sums, out);
            }
            sums.finish(shape, line_ends, tangent, out);
            if tangent {
                add_contact_end_motion(seabed, shape, intervals.as_slice(), out);
            }
        },
    )
}

/// The Gauss sums of one element's contact, before the factor L.
struct GaussSums {
    /// Σ w·Bᵀq.
    load: SVector<f64, 12>,
    /// Σ w·c·δ·H₀₀, Σ w·c·δ·H₀₁, and their derivatives.
    nodal: [f64; 2],
    d_nodal: [SVector<f64, 12>; 2],
    /// q̄ = ∫q dξ and its derivative, for the lumped part of the moments at a line end.
    q_mean: Vector3<f64>,
    d_q_mean: SMatrix<f64, 3, 12>,
    /// ∂(Bᵀq)/∂(shape) at the current Gauss point (see [`HermiteShape::b_transpose_times`]).
    d_btq: SMatrix<f64, 12, 12>,
}

impl GaussSums {
    fn zeros() -> Self {
        GaussSums {
            load: SVector::zeros(),
            nodal: [0.0; 2],
            d_nodal: [SVector::zeros(); 2],
            q_mean: Vector3::zeros(),
            d_q_mean: SMatrix::zeros(),
            d_btq: SMatrix::zeros(),
        }
    }

    /// The contact's forces, nodal normal forces and contact lengths (the sums times L, the
    /// mean moments at a line end taken out) and, with `tangent`, their derivatives (with
    /// those through L), into `out`.
    fn finish(
        &self,
        shape: &HermiteShape,
        line_ends: [bool; 2],
        tangent: bool,
        out: &mut ElementContact,
    ) {
        let l = shape.length_m;
        let dl = shape.d_length();
        out.force = l * self.load;
        if tangent {
            out.d_force += self.load * dl.transpose();
        }
        if line_ends.contains(&true) {
            remove_mean_moments(shape, &self.q_mean, &self.d_q_mean, line_ends, tangent, out);
        }
        for k in 0..2 {
            out.nodal_normal_force_n[k] = l * self.nodal[k];
            let lk = out.nodal_contact_length_m[k];
            out.nodal_contact_length_m[k] = l * lk;
            if tangent {
                out.d_nodal_normal_force[k] = l * self.d_nodal[k] + self.nodal[k] * dl;
                out.d_nodal_contact_length[k] = lk * dl;
            }
        }
    }
}

/// The Winkler reaction of one element at its Gauss points: modulus `c`, contact at
/// `offset_m` below the centreline.
struct GaussPointContact<'a, S: SeabedSurface + ?Sized> {
    seabed: &'a S,
    shape: &'a HermiteShape,
    c: f64,
    offset_m: f64,
    at_line_end: bool,
}

impl<S: SeabedSurface + ?Sized> GaussPointContact<'_, S> {
    /// The Gauss sums over the penetrating `intervals` (4 points each) into `sums`, the
    /// contact lengths into `out` and, with `tangent`, the tangent into `out.d_force`
    /// (both zeroed first).
    fn sums(
        &self,
        intervals: &[(f64, f64)],
        tangent: bool,
        sums: &mut GaussSums,
        out: &mut ElementContact,
    ) {
        out.nodal_contact_length_m = [0.0; 2];
        if tangent {
            out.d_force = SMatrix::zeros();
        }
        for &(a, b) in intervals {
            let half = 0.5 * (b - a);
            for &(z, w0) in &GAUSS4 {
                self.add(a + half * (1.0 + z), w0 * half, tangent, sums, out);
            }
        }
    }

    /// The reaction q = c·δ·n at ξ, with weight `w`, into `sums` (its share of the tangent,
    /// with `tangent`, into `out.d_force`; its contact length into `out`). Nothing where the
    /// point is clear by more than TOUCHING_GAP_M.
    fn add(&self, xi: f64, w: f64, tangent: bool, sums: &mut GaussSums, out: &mut ElementContact) {
        let (shape, c, offset_m) = (self.shape, self.c, self.offset_m);
        let h = hermite_functions(xi);
        let x = shape.point(xi);
        let cl = self.seabed.clearance(&x);
        let pen = (offset_m - cl.gap_m).max(0.0);
        if offset_m - cl.gap_m < -TOUCHING_GAP_M {
            return;
        }
        let q = c * pen * cl.normal;
        if !tangent {
            let (btq, _, _) = shape.b_transpose_load(&h, &q);
            if self.at_line_end {
                sums.q_mean += w * q;
            }
            sums.load += w * btq;
            for (k, hk) in [h[0], h[1]].into_iter().enumerate() {
                sums.nodal[k] += w * c * pen * hk;
                out.nodal_contact_length_m[k] += w * hk;
            }
            return;
        }
        let bm = shape.b_matrix(&h);
        // ∂q/∂x = c(−n nᵀ + δ ∂n/∂x).
        let dq_dx: Matrix3<f64> = c * (pen * cl.d_normal_d_x - cl.normal * cl.normal.transpose());
        // ∂δ/∂q = −nᵀB.
        let bt_n: SVector<f64, 12> = bm.transpose() * cl.normal;
        let btq = shape.b_transpose_times(&h, &q, &mut sums.d_btq);
        if self.at_line_end {
            sums.q_mean += w * q;
            sums.d_q_mean += (w * dq_dx) * bm;
        }
        sums.load += w * btq;
        let wl = w * shape.length_m;
        add_gauss_point_tangent(
            &mut out.d_force,
            wl,
            &bm,
            &dq_dx,
            &cl,
            c,
            &bt_n,
            &sums.d_btq,
        );
        let d_pen: SVector<f64, 12> = -bt_n;
        for (k, hk) in [h[0], h[1]].into_iter().enumerate() {
            sums.nodal[k] += w * c * pen * hk;
            sums.d_nodal[k] += (w * c * hk) * d_pen;
            out.nodal_contact_length_m[k] += w * hk;
        }
    }
}

#[cfg(test)]
#[path = "hermite_tests.rs"]
mod tests;

#[cfg(test)]
#[path = "hermite/whole_plane_tests.rs"]
mod whole_plane_tests;
