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

use super::local::{local_response_into, LocalProperties, LocalResponse};
use super::spin_map::{
    b_transpose_k_b, b_transpose_times, subtract_skew_times_spin_map, Matrix9, SpinMap, Vector9,
};
use crate::fem::evaluation::Want;
use crate::fem::rotation::{inverse_tangent, inverse_tangent_and_derivative, log_map};
use crate::fem::section_law::SectionState;
use crate::fem::state::GAUSS_POINTS;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, UnitQuaternion, Vector3};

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
}

/// The co-rotational element frame and local deformations.
#[derive(Debug, Clone, Copy)]
struct Kinematics {
    ln: f64,
    rr: Matrix3<f64>,
    theta1: Vector3<f64>,
    theta2: Vector3<f64>,
    /// Local components of the reference vector `q`, of the nodes' second axes `q₁`, `q₂`
    /// and third axes `p₁`, `p₂`.
    q: Vector3<f64>,
    qn1: Vector3<f64>,
    qn2: Vector3<f64>,
    pn1: Vector3<f64>,
    pn2: Vector3<f64>,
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
    let r1 = d / ln;
    let rg1 = n.triad1.to_rotation_matrix().into_inner();
    let rg2 = n.triad2.to_rotation_matrix().into_inner();
    let q1 = rg1.column(1).into_owned();
    let q2 = rg2.column(1).into_owned();
    let p1 = rg1.column(2).into_owned();
    let p2 = rg2.column(2).into_owned();
    let q = (q1 + q2 + p1.cross(&r1) + p2.cross(&r1)) * 0.5;
    let r3 = r1.cross(&q).normalize();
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
    let qr = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rr));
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
struct TwistCoefficients {
    spin: [[f64; 3]; 2],
    translation: f64,
}

fn twist_coefficients(
    q: &Vector3<f64>,
    qa: &Vector3<f64>,
    qb: &Vector3<f64>,
    pa: &Vector3<f64>,
    pb: &Vector3<f64>,
) -> TwistCoefficients {
    let h = 0.5 / q[1];
    let spin = |qi: &Vector3<f64>, pi: &Vector3<f64>| [(qi[1] + pi[2]) * h, -qi[0] * h, -pi[0] * h];
    TwistCoefficients {
        spin: [spin(qa, pa), spin(qb, pb)],
        translation: (pa[0] + pb[0]) * h,
    }
}

/// Gradient (local, at the independent variables of [`spin_map`]) of the local component j
/// of a nodal vector vᵢ (an axis of node i's triad): `∇v_ij = G·(e_j × v̂ᵢ) + Wᵢ·(v̂ᵢ × e_j)`.
#[inline(always)]
fn grad_q(g: &SpinMap, qi: &Vector3<f64>, node: usize, j: usize) -> Vector9 {
    let e = Vector3::ith(j, 1.0);
    let mut grad = g.g_times(&e.cross(qi));
    let w = qi.cross(&e);
    let o = 3 + 3 * node;
    for c in 0..3 {
        grad[o + c] += w[c];
    }
    grad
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
    element_response_with(nodes, props, (committed, trial), want, None, r);
}

/// [`element_response_into`] with an `extra` local force of the element (a viscous force in
/// its co-rotated frame, [`LocalForce`]) transformed together with the elastic one: the
/// global force and tangent are those of the local pair `(f_l + f_x, k_l + k_x)`, which is
/// the sum of the two transformations (the transformation is linear in the local force and
/// tangent, Battini & Pacoste 2002, eq. 38–60) at the cost of one. `r.local` stays the
/// elastic response (the section forces an engineer reads).
pub(crate) fn element_response_with(
    nodes: &ElementNodes,
    props: &LocalProperties,
    (committed, trial): (
        &[SectionState; GAUSS_POINTS],
        &mut [SectionState; GAUSS_POINTS],
    ),
    want: Want,
    extra: Option<&LocalForce>,
    r: &mut ElementResponse,
) {
    // The extra force's frame is this element's at the same nodes (a function of the
    // nodes alone): reused, not rebuilt.
    let frame = match extra {
        Some(x) => x.frame,
        None => CorotatedFrame::new(nodes),
    };
    let dl = frame.deformations(props.length_m);
    local_response_into(props, &dl, (committed, trial), want, &mut r.local);
    r.frame = frame.kin.rr;
    r.current_length_m = frame.kin.ln;
    match (want, extra) {
        (Want::Tangent, None) => frame.write_global_force_and_tangent(
            &r.local.force,
            &r.local.tangent,
            &mut r.force,
            &mut r.tangent,
        ),
        (Want::Tangent, Some(x)) => frame.write_global_force_and_tangent(
            &(r.local.force + x.force),
            &(r.local.tangent + x.tangent),
            &mut r.force,
            &mut r.tangent,
        ),
        (Want::Residual, None) => frame.write_global_force(&r.local.force, &mut r.force),
        (Want::Residual, Some(x)) => {
            frame.write_global_force(&(r.local.force + x.force), &mut r.force)
        }
    }
}

/// A force acting on an element's local deformations `[ū, θ̄₁, θ̄₂]` besides the elastic
/// one (the stiffness-proportional damping), with its derivative with respect to them, and
/// the global nodal force it makes on its own (to keep it apart in the bookkeeping).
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
    /// [`CorotatedFrame::write_global_force`] of `force`.
    pub global_force: Vector12,
}

impl ElementResponse {
    /// A response of zeros, to be overwritten by [`element_response_into`].
    pub fn blank() -> Self {
        ElementResponse {
            force: Vector12::zeros(),
            tangent: Matrix12::zeros(),
            frame: Matrix3::identity(),
            current_length_m: 0.0,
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

    /// The element frame `[r₁ r₂ r₃]` of `nodes` alone, without the local rotations (the
    /// same numbers as the frame of `CorotatedFrame::new(nodes)`, at a fraction of the cost: no
    /// quaternion of the frame, no logarithms).
    pub fn axes_of(nodes: &ElementNodes) -> Matrix3<f64> {
        chord_frame(nodes).rr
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
        let kin = &self.kin;
        let ln = kin.ln;
        let (q, qa, qb, pa, pb) = (kin.q, kin.qn1, kin.qn2, kin.pn1, kin.pn2);
        // Twist spin of the frame (r₃ ⟂ q): ω₁ = η·ω₂ + (r₃·δq)/q₂ with η = q₁/q₂, and
        // r₃·δq = ½Σᵢ[ωᵢₓ(qᵢ_y + pᵢ_z) − ωᵢ_y·qᵢₓ − ωᵢ_z·pᵢₓ] + ½(p₁ₓ + p₂ₓ)·(δu₂ − δu₁)_y/lₙ.
        let eta = q[0] / q[1];
        let c = twist_coefficients(&kin.q, &qa, &qb, &pa, &pb);
        SpinMap {
            g01: -c.translation / ln,
            g21: -1.0 / ln,
            g02: eta / ln,
            g12: 1.0 / ln,
            spin: c.spin,
        }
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

    /// Global nodal forces `f = Bᵀ·B_aᵀ·f_l` conjugate to `[δu₁, δw₁, δu₂, δw₂]` of the local
    /// forces `f_l = [N, m₁, m₂]`, and their derivative with respect to the nodal variables
    /// when `∂f_l/∂d = k_l`: `Bᵀ(B_aᵀ k_l B_a + K_h)B` plus the geometric terms of the frame
    /// (Battini & Pacoste 2002, eq. 38–60), rotated to global axes.
    pub(crate) fn global_force_and_tangent(
        &self,
        local_force: &SVector<f64, 7>,
        local_tangent: &SMatrix<f64, 7, 7>,
    ) -> (Vector12, Matrix12) {
        let mut out = (Vector12::zeros(), Matrix12::zeros());
        self.write_global_force_and_tangent(local_force, local_tangent, &mut out.0, &mut out.1);
        out
    }

    /// [`Self::global_force_and_tangent`] written into `force` and `tangent` (every entry
    /// overwritten). Computed on the 9 independent nodal variables and completed by the
    /// translation invariance of the frame ([`super::spin_map`]): bit for bit the dense
    /// 12×12 evaluation.
    /// (The CPU's widest vector build, [`riser_shared::simd`].)
    pub(crate) fn write_global_force_and_tangent(
        &self,
        local_force: &SVector<f64, 7>,
        local_tangent: &SMatrix<f64, 7, 7>,
        force: &mut Vector12,
        tangent: &mut Matrix12,
    ) {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                self.write_global_force_and_tangent_kernel(
                    local_force,
                    local_tangent,
                    force,
                    tangent,
                )
            },
        )
    }

    /// [`Self::write_global_force_and_tangent`]'s body.
    #[inline(always)]
    fn write_global_force_and_tangent_kernel(
        &self,
        local_force: &SVector<f64, 7>,
        local_tangent: &SMatrix<f64, 7, 7>,
        force: &mut Vector12,
        tangent: &mut Matrix12,
    ) {
        let mut fa = SVector::<f64, 7>::zeros();
        let mut ka = SMatrix::<f64, 7, 7>::zeros();
        self.spin_force_and_tangent(local_force, local_tangent, &mut fa, &mut ka);
        let g = self.spin_coefficients();
        let f_local = b_transpose_times(&g, &fa);
        let mut k_local = b_transpose_k_b(&g, &ka);
        self.add_chord_geometric_stiffness(&mut k_local, &g, &f_local, fa[0]);
        self.subtract_frame_spin_variation(&mut k_local, &g, &fa);
        self.force_to_global(&f_local, force);
        self.tangent_to_global(&k_local, tangent);
    }

    /// The force of [`Self::write_global_force_and_tangent`] alone, `f = E·Bᵀ·B_aᵀ·f_l`,
    /// into `force` (every entry overwritten): the same operations in the same order, so the
    /// same numbers bit for bit, without the tangent's (the residual-only evaluation,
    /// [`Want::Residual`]).
    ///
    /// (In the CPU's widest vector build, [`riser_shared::simd`].)
    pub(crate) fn write_global_force(&self, local_force: &SVector<f64, 7>, force: &mut Vector12) {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || self.write_global_force_kernel(local_force, force),
        )
    }

    /// [`Self::write_global_force`]'s body.
    #[inline(always)]
    fn write_global_force_kernel(&self, local_force: &SVector<f64, 7>, force: &mut Vector12) {
        let kin = &self.kin;
        let ti = [inverse_tangent(&kin.theta1), inverse_tangent(&kin.theta2)];
        let fa = spin_force(local_force, &ti);
        let g = self.spin_coefficients();
        let f_local = b_transpose_times(&g, &fa);
        self.force_to_global(&f_local, force);
    }

    /// Local rotations → local spins (the `B_a` map, `T_s⁻¹` of each end rotation): the
    /// forces `f_a = B_aᵀ·f_l` and the tangent `K_a = B_aᵀ k_l B_a + K_h`, where `K_h` is the
    /// derivative of `T_s⁻ᵀ(θ̄)` at fixed end moments; written into `fa` and `ka` (zero on
    /// entry).
    #[inline(always)]
    fn spin_force_and_tangent(
        &self,
        local_force: &SVector<f64, 7>,
        local_tangent: &SMatrix<f64, 7, 7>,
        fa: &mut SVector<f64, 7>,
        ka: &mut SMatrix<f64, 7, 7>,
    ) {
        let kin = &self.kin;
        let m1 = local_force.fixed_rows::<3>(1).into_owned();
        let m2 = local_force.fixed_rows::<3>(4).into_owned();
        let (ti1, dh1) = inverse_tangent_and_derivative(&kin.theta1, &m1);
        let (ti2, dh2) = inverse_tangent_and_derivative(&kin.theta2, &m2);
        // B_a = diag(1, T₁⁻¹, T₂⁻¹): f_a = B_aᵀ f_l and B_aᵀ k_l B_a block by block.
        let ti = [ti1, ti2];
        *fa = spin_force(local_force, &ti);
        let k = local_tangent;
        ka[(0, 0)] = k[(0, 0)];
        for (a, ta) in ti.iter().enumerate() {
            let oa = 1 + 3 * a;
            let row = k.fixed_view::<1, 3>(0, oa) * ta;
            ka.fixed_view_mut::<1, 3>(0, oa).copy_from(&row);
            let col = ta.transpose() * k.fixed_view::<3, 1>(oa, 0);
            ka.fixed_view_mut::<3, 1>(oa, 0).copy_from(&col);
            for (b, tb) in ti.iter().enumerate() {
                let ob = 1 + 3 * b;
                let blk = ta.transpose() * k.fixed_view::<3, 3>(oa, ob) * tb;
                ka.fixed_view_mut::<3, 3>(oa, ob).copy_from(&blk);
            }
        }
        let kh1 = dh1 * ti1;
        let kh2 = dh2 * ti2;
        {
            let mut b = ka.fixed_view_mut::<3, 3>(1, 1);
            b += kh1;
        }
        {
            let mut b = ka.fixed_view_mut::<3, 3>(4, 4);
            b += kh2;
        }
    }

    /// The geometric terms of the chord's rotation (all local, independent rows and columns):
    /// `N·D − Q·Gᵀ`, with `D` the transverse projector `(I − r₁r₁ᵀ)/lₙ` of the relative
    /// displacement and `Q` the skew matrices of the nodal force blocks `n = Pᵀm̄ = f_local − r·N`.
    #[inline(always)]
    fn add_chord_geometric_stiffness(
        &self,
        k_local: &mut Matrix9,
        g: &SpinMap,
        f_local: &Vector9,
        n: f64,
    ) {
        let ln = self.kin.ln;
        for c in 1..3 {
            k_local[(c, c)] += 1.0 * n / ln;
        }
        let nv = [
            Vector3::new(f_local[0] + n, f_local[1], f_local[2]),
            f_local.fixed_rows::<3>(3).into_owned(),
            f_local.fixed_rows::<3>(6).into_owned(),
        ];
        subtract_skew_times_spin_map(k_local, g, &nv);
    }

    /// The variation of the frame's spin map at fixed moments: `K −= A` with
    /// `A = ∂(G·m_s)/∂p`, `m_s = m̄₁ + m̄₂`, including the variation of the twist row of `Gᵀ`
    /// through the reference vector q (see [`kinematics`]); independent rows and columns.
    #[inline(always)]
    fn subtract_frame_spin_variation(
        &self,
        k_local: &mut Matrix9,
        g: &SpinMap,
        fa: &SVector<f64, 7>,
    ) {
        let kin = &self.kin;
        let ln = kin.ln;
        let ms = Vector3::new(fa[1] + fa[4], fa[2] + fa[5], fa[3] + fa[6]);
        // ∇(1/lₙ) = −r/lₙ² with r = ∇lₙ = (−e₀ + e₆) (local).
        let mut d_inv_ln = Vector9::zeros();
        d_inv_ln[0] = 1.0 / (ln * ln);
        let (q, qa, qb, pa, pb) = (kin.q, kin.qn1, kin.qn2, kin.pn1, kin.pn2);
        let eta = q[0] / q[1];
        // Gradients of the local components qᵢₓ, qᵢ_y, pᵢₓ, pᵢ_z.
        let gq = [
            [grad_q(g, &qa, 0, 0), grad_q(g, &qa, 0, 1)],
            [grad_q(g, &qb, 1, 0), grad_q(g, &qb, 1, 1)],
        ];
        let gp = [
            [grad_q(g, &pa, 0, 0), grad_q(g, &pa, 0, 2)],
            [grad_q(g, &pb, 1, 0), grad_q(g, &pb, 1, 2)],
        ];
        let c = twist_coefficients(&q, &qa, &qb, &pa, &pb);
        let (q_y, t, s) = (q[1], c.translation, c.spin);
        // Column by column (every entry in registers), each in the order of the vector
        // expressions ∇qₓ = ½(∇q₁ₓ + ∇q₂ₓ), ∇q_y = ½(∇q₁_y + ∇q₂_y + ∇p₁_z + ∇p₂_z),
        // ∇(num/q_y) = (∇num − ∇q_y·num/q_y)/q_y, and the rows of A:
        //   row 2 = (∇η/lₙ + ∇(1/lₙ)·η)·m_sx + ∇(1/lₙ)·m_sy,
        //   row 1 = −(∇t/lₙ + ∇(1/lₙ)·t)·m_sx − ∇(1/lₙ)·m_sz  (t = c.translation),
        //   spin rows ∇(spin coefficient)·m_sx; rows 8 and 7 (node 2's translation) are the
        // negatives of rows 2 and 1 and follow from them in `to_global`.
        for col in 0..9 {
            let dil = d_inv_ln[col];
            let (gq1x, gq1y) = (gq[0][0][col], gq[0][1][col]);
            let (gq2x, gq2y) = (gq[1][0][col], gq[1][1][col]);
            let (gp1x, gp1z) = (gp[0][0][col], gp[0][1][col]);
            let (gp2x, gp2z) = (gp[1][0][col], gp[1][1][col]);
            let dqx = (gq1x + gq2x) * 0.5;
            let dqy = (gq1y + gq2y + gp1z + gp2z) * 0.5;
            let d_ratio = |dnum: f64, value: f64| (dnum - dqy * value) / q_y;
            let d_eta = d_ratio(dqx, eta);
            let d_trans = d_ratio((gp1x + gp2x) * 0.5, t);
            let row2 = (d_eta / ln + dil * eta) * ms[0] + dil * ms[1];
            let row1 = (d_trans / ln + dil * t) * (-ms[0]) - dil * ms[2];
            let spin = [
                d_ratio((gq1y + gp1z) * 0.5, s[0][0]) * ms[0],
                d_ratio(gq1x * -0.5, s[0][1]) * ms[0],
                d_ratio(gp1x * -0.5, s[0][2]) * ms[0],
                d_ratio((gq2y + gp2z) * 0.5, s[1][0]) * ms[0],
                d_ratio(gq2x * -0.5, s[1][1]) * ms[0],
                d_ratio(gp2x * -0.5, s[1][2]) * ms[0],
            ];
            k_local[(2, col)] -= row2;
            k_local[(1, col)] -= row1;
            for (i, v) in spin.iter().enumerate() {
                k_local[(3 + i, col)] -= v;
            }
        }
    }

    /// Rotate local nodal forces (independent variables) to global axes: `f = E f_local`
    /// with `E = diag(R_r, R_r, R_r, R_r)`; node 2's translation block is the negative of
    /// node 1's.
    #[inline(always)]
    fn force_to_global(&self, f_local: &Vector9, force: &mut Vector12) {
        let rr = self.kin.rr;
        let u1 = rr * f_local.fixed_rows::<3>(0);
        force.fixed_rows_mut::<3>(0).copy_from(&u1);
        force
            .fixed_rows_mut::<3>(3)
            .copy_from(&(rr * f_local.fixed_rows::<3>(3)));
        for r in 0..3 {
            force[6 + r] = -u1[r];
        }
        force
            .fixed_rows_mut::<3>(9)
            .copy_from(&(rr * f_local.fixed_rows::<3>(6)));
    }

    /// Rotate the local tangent (independent variables) to global axes: `K = E K_local Eᵀ`
    /// with `E = diag(R_r, R_r, R_r, R_r)`; node 2's translation block row and column are
    /// the negatives of node 1's.
    #[inline(always)]
    fn tangent_to_global(&self, k_local: &Matrix9, tangent: &mut Matrix12) {
        let rr = self.kin.rr;
        let rt = rr.transpose();
        // Full block of each independent block: u₁, w₁, w₂; u₂ = −u₁ by translation invariance.
        const FULL: [usize; 3] = [0, 1, 3];
        for (bi, &fi) in FULL.iter().enumerate() {
            for (bj, &fj) in FULL.iter().enumerate() {
                let blk = rr * k_local.fixed_view::<3, 3>(3 * bi, 3 * bj) * rt;
                put_block(tangent, fi, fj, &blk, false);
                if bi == 0 {
                    put_block(tangent, 2, fj, &blk, true);
                }
                if bj == 0 {
                    put_block(tangent, fi, 2, &blk, true);
                }
                if bi == 0 && bj == 0 {
                    put_block(tangent, 2, 2, &blk, false);
                }
            }
        }
    }
}

/// The local spin forces `f_a = B_aᵀ·f_l` of the local forces `f_l = [N, m₁, m₂]`,
/// `B_a = diag(1, T₁⁻¹, T₂⁻¹)` with `ti` the inverse tangents of the two end rotations.
#[inline(always)]
fn spin_force(local_force: &SVector<f64, 7>, ti: &[Matrix3<f64>; 2]) -> SVector<f64, 7> {
    let m1 = local_force.fixed_rows::<3>(1).into_owned();
    let m2 = local_force.fixed_rows::<3>(4).into_owned();
    let mut fa = SVector::<f64, 7>::zeros();
    fa[0] = local_force[0];
    fa.fixed_rows_mut::<3>(1)
        .copy_from(&(ti[0].transpose() * m1));
    fa.fixed_rows_mut::<3>(4)
        .copy_from(&(ti[1].transpose() * m2));
    fa
}

/// Write `blk` (or `−blk`) into the 3×3 block `(fi, fj)` of `tangent` (scalar negations: a
/// unary minus on an nalgebra matrix compiles to a slow element-wise loop, BENCHMARKS.md
/// session 4).
#[inline(always)]
fn put_block(tangent: &mut Matrix12, fi: usize, fj: usize, blk: &Matrix3<f64>, negative: bool) {
    let mut dst = tangent.fixed_view_mut::<3, 3>(3 * fi, 3 * fj);
    if negative {
        for (d, x) in dst.iter_mut().zip(blk.iter()) {
            *d = -*x;
        }
    } else {
        dst.copy_from(blk);
    }
}
