//! The 3D co-rotational beam (Battini & Pacoste 2002, CMAME 191:1755–1789, §3–4): a rigid
//! element frame follows the chord, the small deformations relative to it go through the
//! local element ([`super::local`]), and the consistent tangent includes the variation of the
//! frame, derived here in full (including the variation of the frame's twist that
//! Battini & Pacoste's η terms describe).
//!
//! Global variables per element: `[δu₁, δw₁, δu₂, δw₂]`, displacements and spatial spins
//! (`R ← exp(δŵ)·R`), so the tangent is the spin tangent and is not symmetric away from
//! equilibrium.
//!
//! Frame: `r₁ = (x₂ − x₁)/lₙ`, `r₃ = r₁ × q/|r₁ × q|`, `r₂ = r₃ × r₁`, with the reference
//! vector `q = ½·Σᵢ (Rgᵢ·e₂ + Rgᵢ·e₃ × r₁)`: the mean of each node's second axis and of its
//! third axis turned back by 90° about the chord. Battini & Pacoste take `q = ½·Σᵢ Rgᵢ·e₂`
//! alone; for bending about an axis `a` with components on both section axes (a circle
//! about `a`, nodal rotations `R̄·exp(±δâ)`) that mean is `R̄·[cos δ·e₂ + (1 − cos δ)·a_y·a]`,
//! whose component `(1 − cos δ)·a_y·a_z` along `e₃` twists the chord frame by ≈ δ²·a_y·a_z/2
//! away from the mean rotation `R̄`, so the element sees a spurious twist and the roll-up
//! leaves the plane. The third-axis term carries the opposite error `−(1 − cos δ)·a_y·a_z·e₃`,
//! so the sum is `(1 + cos δ)·R̄·e₂` exactly: the frame is the mean rotation for bending about
//! any axis, as in the in-plane case, and is unchanged when the section axes are relabelled
//! by a quarter turn. Local rotations `θ̄ᵢ = log(Rᵣᵀ Rgᵢ)`, elongation `ū = lₙ − l₀`.

use super::lanes::Lane;
use super::local::{local_response_into, LocalProperties, LocalResponse};
use super::spin_map::SpinMap;
use crate::fem::evaluation::Want;
use crate::fem::rotation::{inverse_tangent, log_map, quaternion_of_rotation, unit};
use crate::fem::section_law::SectionState;
use crate::fem::state::GAUSS_POINTS;
use crate::fem::tangent_refresh::KeptTangent;
use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3};

pub type Vector12 = SVector<f64, 12>;
pub type Matrix12 = SMatrix<f64, 12, 12>;

/// Current state of the two nodes of one element.
#[derive(Debug, Clone, Copy)]
pub struct ElementNodes {
    pub x1: Vector3<f64>,
    pub x2: Vector3<f64>,
    /// Nodal triads `Rgᵢ = Rᵢ·R₀` (nodal rotation times the element's initial frame).
    pub triad1: UnitQuaternion<f64>,
    pub triad2: UnitQuaternion<f64>,
}

/// Internal force, tangent and the local results of one element.
#[derive(Debug, Clone)]
pub struct ElementResponse {
    /// Internal force conjugate to `[δu₁, δw₁, δu₂, δw₂]` (global axes), N and N·m.
    pub force: Vector12,
    /// `∂force/∂[u₁, w₁, u₂, w₂]`.
    pub tangent: Matrix12,
    /// Current element frame `[r₁ r₂ r₃]`.
    pub frame: Matrix3<f64>,
    pub current_length_m: f64,
    /// Local forces `[N, m₁, m₂]` (before the spin transformation) and Gauss-point results.
    pub local: LocalResponse,
    /// The global nodal force of the extra local force alone, part of `force`
    /// ([`element_response_with`]; zero without one), N and N·m.
    pub extra_force: Vector12,
}

/// The co-rotational element frame and local deformations (of one element, or of four in
/// the lanes of [`super::lanes::F64x4`]).
#[derive(Debug, Clone, Copy)]
struct Kinematics<T = f64> {
    ln: T,
    rr: Matrix3<T>,
    theta1: Vector3<T>,
    theta2: Vector3<T>,
    /// Local components of the reference vector `q`, of the nodes' second axes `q₁`, `q₂`
    /// and third axes `p₁`, `p₂`.
    q: Vector3<T>,
    qn1: Vector3<T>,
    qn2: Vector3<T>,
    pn1: Vector3<T>,
    pn2: Vector3<T>,
}

/// The chord frame of the nodes (module documentation): `lₙ`, `[r₁ r₂ r₃]`, the reference
/// vector `q` and the nodes' second and third axes `q₁`, `q₂`, `p₁`, `p₂` (global axes).
struct ChordFrame {
    ln: f64,
    rr: Matrix3<f64>,
    q: Vector3<f64>,
    axes: [Vector3<f64>; 4],
}

#[inline(always)]
fn chord_frame(n: &ElementNodes) -> ChordFrame {
    let d = n.x2 - n.x1;
    let ln = d.norm();
    let r1 = d * (1.0 / ln);
    let rg1 = n.triad1.to_rotation_matrix().into_inner();
    let rg2 = n.triad2.to_rotation_matrix().into_inner();
    let q1 = rg1.column(1).into_owned();
    let q2 = rg2.column(1).into_owned();
    let p1 = rg1.column(2).into_owned();
    let p2 = rg2.column(2).into_owned();
    let q = (q1 + q2 + p1.cross(&r1) + p2.cross(&r1)) * 0.5;
    let r3 = unit(&r1.cross(&q));
    let r2 = r3.cross(&r1);
    let rr = Matrix3::from_columns(&[r1, r2, r3]);
    ChordFrame {
        ln,
        rr,
        q,
        axes: [q1, q2, p1, p2],
    }
}

#[inline(always)]
fn kinematics(n: &ElementNodes) -> Kinematics {
    let ChordFrame {
        ln,
        rr,
        q,
        axes: [q1, q2, p1, p2],
    } = chord_frame(n);
    let rt = rr.transpose();
    let qr = quaternion_of_rotation(&rr);
    let theta1 = log_map(&(qr.inverse() * n.triad1));
    let theta2 = log_map(&(qr.inverse() * n.triad2));
    Kinematics {
        ln,
        rr,
        theta1,
        theta2,
        q: rt * q,
        qn1: rt * q1,
        qn2: rt * q2,
        pn1: rt * p1,
        pn2: rt * p2,
    }
}

/// The coefficients of the frame's twist spin (row 1 of Gᵀ) on the nodal spins and on the
/// relative transverse (local y) displacement: `ω₁ = η·ω₂ + Σᵢ spinᵢ·wᵢ +
/// translation·(δu₂ − δu₁)_y/lₙ` (see [`kinematics`] for q).
struct TwistCoefficients<T = f64> {
    spin: [[T; 3]; 2],
    translation: T,
}

#[inline(always)]
fn twist_coefficients<T: Lane>(
    q: &Vector3<T>,
    qa: &Vector3<T>,
    qb: &Vector3<T>,
    pa: &Vector3<T>,
    pb: &Vector3<T>,
) -> TwistCoefficients<T> {
    let h = T::splat(0.5) * (T::one() / q[1]);
    let spin = |qi: &Vector3<T>, pi: &Vector3<T>| [(qi[1] + pi[2]) * h, -qi[0] * h, -pi[0] * h];
    TwistCoefficients {
        spin: [spin(qa, pa), spin(qb, pb)],
        translation: (pa[0] + pb[0]) * h,
    }
}

/// The spin map `Gᵀ` (3×12, local) of the frame of `kin`, `δŵ = Gᵀ·δp`, by its non-zero
/// entries.
#[inline(always)]
fn spin_coefficients<T: Lane>(kin: &Kinematics<T>) -> SpinMap<T> {
    let ln = kin.ln;
    let (q, qa, qb, pa, pb) = (kin.q, kin.qn1, kin.qn2, kin.pn1, kin.pn2);
    // Twist spin of the frame (r₃ ⟂ q): ω₁ = η·ω₂ + (r₃·δq)/q₂ with η = q₁/q₂, and
    // r₃·δq = ½Σᵢ[ωᵢₓ(qᵢ_y + pᵢ_z) − ωᵢ_y·qᵢₓ − ωᵢ_z·pᵢₓ] + ½(p₁ₓ + p₂ₓ)·(δu₂ − δu₁)_y/lₙ.
    // (The reciprocals of q₂ and lₙ taken once each; the tangent's frame-spin variation
    // reads 1/lₙ back from g₁₂.)
    let eta = q[0] * (T::one() / q[1]);
    let c = twist_coefficients(&kin.q, &qa, &qb, &pa, &pb);
    let inv_ln = T::one() / ln;
    SpinMap {
        g01: -c.translation * inv_ln,
        g21: -inv_ln,
        g02: eta * inv_ln,
        g12: inv_ln,
        spin: c.spin,
    }
}

/// Internal force and consistent tangent of the co-rotational beam.
pub fn element_response(
    nodes: &ElementNodes,
    props: &LocalProperties,
    committed: &[SectionState; GAUSS_POINTS],
    trial: &mut [SectionState; GAUSS_POINTS],
) -> ElementResponse {
    let mut r = ElementResponse::blank();
    element_response_into(nodes, props, committed, trial, Want::Tangent, &mut r);
    r
}

/// [`element_response`] written into `r`, every field overwritten (the serial assembly
/// reuses one response for all elements instead of building, zeroing and moving ≈ 1.8 kB per
/// element): the co-rotated frame, the local response at its deformations, and the global
/// force and, when `want` asks for it, the tangent written in place ([`Want::Residual`]
/// leaves `r.tangent` as it was; the force is the same bit for bit).
pub fn element_response_into(
    nodes: &ElementNodes,
    props: &LocalProperties,
    committed: &[SectionState; GAUSS_POINTS],
    trial: &mut [SectionState; GAUSS_POINTS],
    want: Want,
    r: &mut ElementResponse,
) {
    element_response_with(|| *nodes, props, (committed, trial), want, None, r);
}

/// [`element_response_into`] with an `extra` local force of the element (a viscous force in
/// its co-rotated frame, [`LocalForce`]) transformed together with the elastic one: the
/// global force and tangent are those of the local pair `(f_l + f_x, k_l + k_x)`, which is
/// the sum of the two transformations (the transformation is linear in the local force and
/// tangent, Battini & Pacoste 2002, eq. 38–60) at the cost of one. `r.local` stays the
/// elastic response (the section forces an engineer reads); `r.extra_force` is the extra
/// force's own global nodal force, from the same maps of the frame. `nodes` gives the state
/// of the element's nodes; it is called only without `extra`, whose frame is built already.
pub(crate) fn element_response_with(
    nodes: impl FnOnce() -> ElementNodes,
    props: &LocalProperties,
    (committed, trial): (
        &[SectionState; GAUSS_POINTS],
        &mut [SectionState; GAUSS_POINTS],
    ),
    want: Want,
    extra: Option<&LocalForce>,
    r: &mut ElementResponse,
) {
    let frame = frame_and_local_response(nodes, props, (committed, trial), want, extra, r);
    write_global(&frame, want, extra, r);
}

/// [`element_response_with`] in an evaluation that refreshes the iteration matrix where it
/// went stale ([`crate::fem::tangent_refresh`]): the local response with its tangent, then
/// the global force, and the global tangent only when `kept` is stale for the element now.
/// Then it returns the change of the element's global tangent against `kept` and keeps the
/// new one; otherwise `None` (and `r.tangent` is not written).
pub(crate) fn element_response_refreshed(
    nodes: impl FnOnce() -> ElementNodes,
    props: &LocalProperties,
    (committed, trial): (
        &[SectionState; GAUSS_POINTS],
        &mut [SectionState; GAUSS_POINTS],
    ),
    extra: Option<&LocalForce>,
    kept: &mut KeptTangent,
    r: &mut ElementResponse,
) -> Option<Matrix12> {
    let states = (committed, trial);
    let frame = frame_and_local_response(nodes, props, states, Want::Tangent, extra, r);
    let stale = kept.is_stale(&r.local.tangent, &r.frame, r.local.force[0], props.length_m);
    let want = if stale { Want::Tangent } else { Want::Residual };
    write_global(&frame, want, extra, r);
    stale.then(|| {
        let change = r.tangent - kept.global;
        *kept = KeptTangent::of(r);
        change
    })
}

/// The element frame at `nodes()` and the local response for `want` into `r` (with the
/// frame and chord length): the first half of [`element_response_with`]. The extra force's
/// frame is this element's at the same nodes (a function of the nodes alone): reused, not
/// rebuilt, and `nodes` not called.
#[inline(always)]
fn frame_and_local_response(
    nodes: impl FnOnce() -> ElementNodes,
    props: &LocalProperties,
    states: (
        &[SectionState; GAUSS_POINTS],
        &mut [SectionState; GAUSS_POINTS],
    ),
    want: Want,
    extra: Option<&LocalForce>,
    r: &mut ElementResponse,
) -> CorotatedFrame {
    let frame = match extra {
        Some(x) => x.frame,
        None => CorotatedFrame::new(&nodes()),
    };
    let dl = frame.deformations(props.length_m);
    local_response_into(props, &dl, states, want, &mut r.local);
    r.frame = frame.kin.rr;
    r.current_length_m = frame.kin.ln;
    frame
}

/// The global force (and the tangent when `want` asks for it) of the local response in
/// `r.local` with the `extra` local force, through `frame`, into `r`.
#[inline]
fn write_global(
    frame: &CorotatedFrame,
    want: Want,
    extra: Option<&LocalForce>,
    r: &mut ElementResponse,
) {
    match (want, extra) {
        (Want::Tangent, None) => frame.write_global_force_and_tangent(
            &r.local.force,
            &r.local.tangent,
            &mut r.force,
            &mut r.tangent,
        ),
        (Want::Tangent, Some(x)) => frame.write_global_force_tangent_and_part(
            (&(r.local.force + x.force), &(r.local.tangent + x.tangent)),
            &x.force,
            (&mut r.force, &mut r.tangent),
            &mut r.extra_force,
        ),
        (Want::Residual, None) => frame.write_global_force(&r.local.force, &mut r.force),
        (Want::Residual, Some(x)) => frame.write_global_force_and_part(
            &(r.local.force + x.force),
            &x.force,
            &mut r.force,
            &mut r.extra_force,
        ),
    }
    if extra.is_none() {
        r.extra_force = Vector12::zeros();
    }
}

/// A force acting on an element's local deformations `[ū, θ̄₁, θ̄₂]` besides the elastic
/// one (the stiffness-proportional damping), with its derivative with respect to them (its
/// global nodal force on its own, kept apart in the bookkeeping, is
/// [`ElementResponse::extra_force`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct LocalForce {
    /// The element's co-rotated frame at the nodes of the evaluation, in which `force`
    /// acts ([`CorotatedFrame::new`] of them): [`element_response_with`] transforms with it
    /// instead of building the same frame again.
    pub frame: CorotatedFrame,
    /// `[N, m₁, m₂]` (N, N·m).
    pub force: SVector<f64, 7>,
    /// Its derivative with respect to the local deformations (zero when only the residual
    /// is wanted).
    pub tangent: SMatrix<f64, 7, 7>,
}

impl ElementResponse {
    /// A response of zeros, to be overwritten by [`element_response_into`].
    pub fn blank() -> Self {
        ElementResponse {
            force: Vector12::zeros(),
            tangent: Matrix12::zeros(),
            frame: Matrix3::identity(),
            current_length_m: 0.0,
            extra_force: Vector12::zeros(),
            local: LocalResponse {
                force: nalgebra::SVector::zeros(),
                tangent: nalgebra::SMatrix::zeros(),
                gauss_curvature_per_m: Default::default(),
                gauss_moment_nm: Default::default(),
            },
        }
    }
}

/// The co-rotated frame of one element in its current configuration: the map from the
/// global nodal variables to the 7 local deformations `[ū, θ̄₁, θ̄₂]`, and back from local
/// forces (any local force: elastic, viscous) to global nodal forces with their consistent
/// tangent, including the variation of the frame (Battini & Pacoste 2002, eq. 38–60).
#[derive(Debug, Clone, Copy)]
pub struct CorotatedFrame {
    kin: Kinematics,
}

impl CorotatedFrame {
    /// The frame of `nodes` (in the CPU's widest vector build, [`riser_shared::simd`]).
    pub fn new(nodes: &ElementNodes) -> Self {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || Self {
                kin: kinematics(nodes),
            },
        )
    }

    /// The local deformations `[ū, θ̄₁, θ̄₂]` of an element of unstretched length `l0`.
    pub(crate) fn deformations(&self, l0: f64) -> SVector<f64, 7> {
        let mut dl = SVector::<f64, 7>::zeros();
        dl[0] = self.kin.ln - l0;
        dl.fixed_rows_mut::<3>(1).copy_from(&self.kin.theta1);
        dl.fixed_rows_mut::<3>(4).copy_from(&self.kin.theta2);
        dl
    }

    /// The rates of the local deformations, `ḋ = B_a·B·Eᵀ·v`, for the global nodal rates
    /// `v = [u̇₁, ω₁, u̇₂, ω₂]` (translational velocities and spatial angular velocities).
    /// Zero for any rigid-body velocity field.
    pub(crate) fn deformation_rates(&self, v: &Vector12) -> SVector<f64, 7> {
        let rt = self.kin.rr.transpose();
        let mut vl = Vector12::zeros();
        for blk in 0..4 {
            let x = rt * v.fixed_rows::<3>(3 * blk);
            vl.fixed_rows_mut::<3>(3 * blk).copy_from(&x);
        }
        let mut rates = self.deformation_map() * vl;
        let t1 = inverse_tangent(&self.kin.theta1) * rates.fixed_rows::<3>(1);
        let t2 = inverse_tangent(&self.kin.theta2) * rates.fixed_rows::<3>(4);
        rates.fixed_rows_mut::<3>(1).copy_from(&t1);
        rates.fixed_rows_mut::<3>(4).copy_from(&t2);
        rates
    }

    /// The spin map `Gᵀ` (3×12, local) of the frame, `δŵ = Gᵀ·δp`, by its non-zero entries.
    fn spin_coefficients(&self) -> SpinMap {
        spin_coefficients(&self.kin)
    }

    /// The dense spin map `Gᵀ` (3×12, local).
    fn spin_map(&self) -> SMatrix<f64, 3, 12> {
        self.spin_coefficients().dense()
    }

    /// `B` (7×12, local): the local deformation rates from the local nodal rates, before
    /// the `T_s⁻¹` factors.
    fn deformation_map(&self) -> SMatrix<f64, 7, 12> {
        let gt = self.spin_map();
        // B (7×12, local): δū = r·δp, δw̄ᵢ = (Wᵢ − Gᵀ) δp.
        let mut b = SMatrix::<f64, 7, 12>::zeros();
        b[(0, 0)] = -1.0;
        b[(0, 6)] = 1.0;
        for i in 0..3 {
            b[(1 + i, 3 + i)] = 1.0;
            b[(4 + i, 9 + i)] = 1.0;
        }
        for i in 0..3 {
            for c in 0..12 {
                b[(1 + i, c)] -= gt[(i, c)];
                b[(4 + i, c)] -= gt[(i, c)];
            }
        }
        b
    }
}

mod four_elements;
mod global_transform;

pub(crate) use four_elements::{element_responses_with_x4, FourLaneWork};
