//! The frame's transformation of the local forces and tangent to the global nodal variables
//! (Battini & Pacoste 2002, eqs. 38–60): `f = Bᵀ·B_aᵀ·f_l` and its consistent tangent with
//! the geometric terms of the chord and of the frame's spin map, computed on the nine
//! independent variables and rotated to global axes.

use super::{
    spin_coefficients, twist_coefficients, CorotatedFrame, Kinematics, Matrix12, Vector12,
};
use crate::fem::element::lanes::{zeros, Lane};
use crate::fem::element::spin_map::{
    b_transpose_k_b_into, b_transpose_times, subtract_skew_times_spin_map, Matrix9, SpinMap,
    Vector9,
};
use crate::fem::rotation::{inverse_tangent, inverse_tangent_and_derivative};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

impl CorotatedFrame {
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
    /// translation invariance of the frame ([`crate::fem::element::spin_map`]): bit for bit the dense
    /// 12×12 evaluation.
    ///
    /// (In the CPU's widest vector build, [`riser_shared::simd`].)
    pub(crate) fn write_global_force_and_tangent(
        &self,
        local_force: &SVector<f64, 7>,
        local_tangent: &SMatrix<f64, 7, 7>,
        force: &mut Vector12,
        tangent: &mut Matrix12,
    ) {
        self.force_tangent_and_part(local_force, local_tangent, force, tangent, |_, _| {});
    }

    /// [`Self::write_global_force_and_tangent`] of the local pair, and into `part_force`
    /// the global force of `part` alone (a part of `local_force`: the extra force of
    /// [`super::element_response_with`]), with the frame's maps taken once: `part_force`
    /// is [`Self::write_global_force`] of `part` bit for bit.
    pub(crate) fn write_global_force_tangent_and_part(
        &self,
        (local_force, local_tangent): (&SVector<f64, 7>, &SMatrix<f64, 7, 7>),
        part: &SVector<f64, 7>,
        (force, tangent): (&mut Vector12, &mut Matrix12),
        part_force: &mut Vector12,
    ) {
        self.force_tangent_and_part(
            local_force,
            local_tangent,
            force,
            tangent,
            // Inlined into the kernel's build (a closure left out of line ran in the
            // baseline build).
            #[inline(always)]
            |g, ti| self.part_force_to_global(g, ti, part, part_force),
        );
    }

    /// The global force of a local force `part` with the frame's spin map `g` and the ends'
    /// `ti` = T⁻¹, already taken for the whole: `E·Bᵀ·B_aᵀ·part` into `out`.
    #[inline(always)]
    fn part_force_to_global(
        &self,
        g: &SpinMap,
        ti: &[Matrix3<f64>; 2],
        part: &SVector<f64, 7>,
        out: &mut Vector12,
    ) {
        part_force_to_global(&self.kin, g, ti, part, out);
    }

    /// The two above: the pair's force and tangent, then `part(g, ti)` with the frame's
    /// spin map and the ends' `T⁻¹` (a closure, so that the pair alone compiles to the
    /// pair's operations only).
    #[inline(always)]
    fn force_tangent_and_part(
        &self,
        local_force: &SVector<f64, 7>,
        local_tangent: &SMatrix<f64, 7, 7>,
        force: &mut Vector12,
        tangent: &mut Matrix12,
        part: impl FnOnce(&SpinMap, &[Matrix3<f64>; 2]),
    ) {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let ends = end_spin_maps(&self.kin, local_force);
                let g = force_and_tangent_to_global(
                    &self.kin,
                    &ends,
                    (local_force, local_tangent),
                    (force, tangent),
                    &mut TangentScratch::new(),
                );
                part(&g, &ends.0);
            },
        )
    }

    /// The force of [`Self::write_global_force_and_tangent`] alone, `f = E·Bᵀ·B_aᵀ·f_l`,
    /// into `force` (every entry overwritten): the same operations in the same order, so the
    /// same numbers bit for bit, without the tangent's (the residual-only evaluation,
    /// [`crate::fem::evaluation::Want::Residual`]).
    ///
    /// (In the CPU's widest vector build, [`riser_shared::simd`].)
    pub(crate) fn write_global_force(&self, local_force: &SVector<f64, 7>, force: &mut Vector12) {
        self.force_and_part(local_force, force, |_, _| {});
    }

    /// [`Self::write_global_force`] of `local_force` into `force` and of its `part` into
    /// `part_force`, the frame's maps taken once (each bit for bit its own).
    pub(crate) fn write_global_force_and_part(
        &self,
        local_force: &SVector<f64, 7>,
        part: &SVector<f64, 7>,
        force: &mut Vector12,
        part_force: &mut Vector12,
    ) {
        self.force_and_part(
            local_force,
            force,
            // Inlined into the kernel's build, as above.
            #[inline(always)]
            |g, ti| self.part_force_to_global(g, ti, part, part_force),
        );
    }

    /// The two above (`part` as in [`Self::force_tangent_and_part`]).
    #[inline(always)]
    fn force_and_part(
        &self,
        local_force: &SVector<f64, 7>,
        force: &mut Vector12,
        part: impl FnOnce(&SpinMap, &[Matrix3<f64>; 2]),
    ) {
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let kin = &self.kin;
                let ti = [inverse_tangent(&kin.theta1), inverse_tangent(&kin.theta2)];
                let fa = spin_force(local_force, &ti);
                let g = self.spin_coefficients();
                let f_local = b_transpose_times(&g, &fa);
                force_to_global(kin, &f_local, force);
                part(&g, &ti);
            },
        )
    }
}

/// `[T₁⁻¹, T₂⁻¹]` and `[H₁, H₂]` of the end rotations of `kin` at the end moments of
/// `local_force`: [`inverse_tangent_and_derivative`] of each end (scalar: its coefficients
/// branch on the angle).
#[inline(always)]
pub(super) fn end_spin_maps(
    kin: &Kinematics,
    local_force: &SVector<f64, 7>,
) -> ([Matrix3<f64>; 2], [Matrix3<f64>; 2]) {
    let m1 = local_force.fixed_rows::<3>(1).into_owned();
    let m2 = local_force.fixed_rows::<3>(4).into_owned();
    let (ti1, dh1) = inverse_tangent_and_derivative(&kin.theta1, &m1);
    let (ti2, dh2) = inverse_tangent_and_derivative(&kin.theta2, &m2);
    ([ti1, ti2], [dh1, dh2])
}

/// The global force and tangent of the local pair through the frame of `kin`, with the
/// ends' `(T⁻¹, H)` of [`end_spin_maps`], into `force` and `tangent` (every entry
/// overwritten); returns the frame's spin map. Generic over the scalar: one element in
/// `f64`, four in the lanes of [`crate::fem::element::lanes::F64x4`] with each lane's bits
/// those of `f64`.
#[inline(always)]
pub(super) fn force_and_tangent_to_global<T: Lane>(
    kin: &Kinematics<T>,
    (ti, dh): &([Matrix3<T>; 2], [Matrix3<T>; 2]),
    (local_force, local_tangent): (&SVector<T, 7>, &SMatrix<T, 7, 7>),
    (force, tangent): (&mut SVector<T, 12>, &mut SMatrix<T, 12, 12>),
    scratch: &mut TangentScratch<T>,
) -> SpinMap<T> {
    let TangentScratch { ka, k_local } = scratch;
    let mut fa = zeros::<T, 7, 1>();
    spin_force_and_tangent((ti, dh), local_force, local_tangent, &mut fa, ka);
    let g = spin_coefficients(kin);
    let f_local = b_transpose_times(&g, &fa);
    b_transpose_k_b_into(&g, ka, k_local);
    add_chord_geometric_stiffness(kin, k_local, &g, &f_local, fa[0]);
    subtract_frame_spin_variation(kin, k_local, &g, &fa);
    force_to_global(kin, &f_local, force);
    tangent_to_global(kin, k_local, tangent);
    g
}

/// The intermediate matrices of [`force_and_tangent_to_global`], the spin tangent `K_a`
/// (7×7) and the local tangent on the independent variables (9×9): every entry is written
/// before it is read, so a caller's scratch is reused as it is (four elements' are 1.5 and
/// 2.6 kB).
pub(super) struct TangentScratch<T> {
    ka: SMatrix<T, 7, 7>,
    k_local: Matrix9<T>,
}

impl<T: Lane> TangentScratch<T> {
    /// Zeroed scratch.
    #[inline(always)]
    pub(super) fn new() -> Self {
        TangentScratch {
            ka: zeros(),
            k_local: zeros(),
        }
    }
}

/// The global force of a local force `part` with the frame's spin map `g` and the ends'
/// `ti` = T⁻¹, already taken for the whole: `E·Bᵀ·B_aᵀ·part` into `out`.
#[inline(always)]
pub(super) fn part_force_to_global<T: Lane>(
    kin: &Kinematics<T>,
    g: &SpinMap<T>,
    ti: &[Matrix3<T>; 2],
    part: &SVector<T, 7>,
    out: &mut SVector<T, 12>,
) {
    let fp = b_transpose_times(g, &spin_force(part, ti));
    force_to_global(kin, &fp, out);
}

/// Local rotations → local spins (the `B_a` map, `T_s⁻¹` of each end rotation): the
/// forces `f_a = B_aᵀ·f_l` and the tangent `K_a = B_aᵀ k_l B_a + K_h`, where `K_h = H·T⁻¹`
/// is the derivative of `T_s⁻ᵀ(θ̄)` at fixed end moments; written into `fa` and `ka` (every
/// entry overwritten: a reused scratch needs no zeroing), with `ti` = `[T₁⁻¹, T₂⁻¹]` and
/// `dh` = `[H₁, H₂]`.
#[inline(always)]
fn spin_force_and_tangent<T: Lane>(
    (ti, dh): (&[Matrix3<T>; 2], &[Matrix3<T>; 2]),
    local_force: &SVector<T, 7>,
    local_tangent: &SMatrix<T, 7, 7>,
    fa: &mut SVector<T, 7>,
    ka: &mut SMatrix<T, 7, 7>,
) {
    // B_a = diag(1, T₁⁻¹, T₂⁻¹): f_a = B_aᵀ f_l and B_aᵀ k_l B_a block by block.
    *fa = spin_force(local_force, ti);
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
    for (e, (h, t)) in dh.iter().zip(ti).enumerate() {
        let kh = h * t;
        let o = 1 + 3 * e;
        for j in 0..3 {
            for i in 0..3 {
                ka[(o + i, o + j)] += kh[(i, j)];
            }
        }
    }
}

/// The geometric terms of the chord's rotation (all local, independent rows and columns):
/// `N·D − Q·Gᵀ`, with `D` the transverse projector `(I − r₁r₁ᵀ)/lₙ` of the relative
/// displacement and `Q` the skew matrices of the nodal force blocks `n = Pᵀm̄ = f_local − r·N`.
#[inline(always)]
fn add_chord_geometric_stiffness<T: Lane>(
    kin: &Kinematics<T>,
    k_local: &mut Matrix9<T>,
    g: &SpinMap<T>,
    f_local: &Vector9<T>,
    n: T,
) {
    let ln = kin.ln;
    for c in 1..3 {
        k_local[(c, c)] += T::one() * n / ln;
    }
    let nv = [
        Vector3::new(f_local[0] + n, f_local[1], f_local[2]),
        rows3(f_local.as_slice(), 3),
        rows3(f_local.as_slice(), 6),
    ];
    subtract_skew_times_spin_map(k_local, g, &nv);
}

/// The variation of the frame's spin map at fixed moments: `K −= A` with
/// `A = ∂(G·m_s)/∂p`, `m_s = m̄₁ + m̄₂`, including the variation of the twist row of `Gᵀ`
/// through the reference vector q (see [`super::kinematics`]); independent rows and columns.
#[inline(always)]
fn subtract_frame_spin_variation<T: Lane>(
    kin: &Kinematics<T>,
    k_local: &mut Matrix9<T>,
    g: &SpinMap<T>,
    fa: &SVector<T, 7>,
) {
    let ln = kin.ln;
    let ms = Vector3::new(fa[1] + fa[4], fa[2] + fa[5], fa[3] + fa[6]);
    // ∇(1/lₙ) = −r/lₙ² with r = ∇lₙ = (−e₀ + e₆) (local).
    let mut d_inv_ln = zeros::<T, 9, 1>();
    d_inv_ln[0] = T::one() / (ln * ln);
    let (q, qa, qb, pa, pb) = (kin.q, kin.qn1, kin.qn2, kin.pn1, kin.pn2);
    let eta = q[0] * (T::one() / q[1]);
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
    let (t, s) = (c.translation, c.spin);
    // The divisions by q_y and lₙ as products with their reciprocals, taken once (ten
    // divisions per column were a fifth of the element's tangent, BENCHMARKS.md
    // session 12); a spin row's factor m_sx/q_y once for the six of them.
    // (1/lₙ is the spin map's g₁₂.)
    let (inv_qy, inv_ln) = (T::one() / q[1], g.g12);
    let spin_factor = ms[0] * inv_qy;
    let (half, minus_half) = (T::splat(0.5), T::splat(-0.5));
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
        let dqx = (gq1x + gq2x) * half;
        let dqy = (gq1y + gq2y + gp1z + gp2z) * half;
        // (∇num − ∇q_y·num/q_y) before the factor 1/q_y.
        let d_num = |dnum: T, value: T| dnum - dqy * value;
        let d_eta = d_num(dqx, eta) * inv_qy;
        let d_trans = d_num((gp1x + gp2x) * half, t) * inv_qy;
        let row2 = (d_eta * inv_ln + dil * eta) * ms[0] + dil * ms[1];
        let row1 = (d_trans * inv_ln + dil * t) * (-ms[0]) - dil * ms[2];
        let spin = [
            d_num((gq1y + gp1z) * half, s[0][0]) * spin_factor,
            d_num(gq1x * minus_half, s[0][1]) * spin_factor,
            d_num(gp1x * minus_half, s[0][2]) * spin_factor,
            d_num((gq2y + gp2z) * half, s[1][0]) * spin_factor,
            d_num(gq2x * minus_half, s[1][1]) * spin_factor,
            d_num(gp2x * minus_half, s[1][2]) * spin_factor,
        ];
        k_local[(2, col)] -= row2;
        k_local[(1, col)] -= row1;
        for (i, v) in spin.iter().enumerate() {
            k_local[(3 + i, col)] -= *v;
        }
    }
}

/// Rotate local nodal forces (independent variables) to global axes: `f = E f_local`
/// with `E = diag(R_r, R_r, R_r, R_r)`; node 2's translation block is the negative of
/// node 1's.
#[inline(always)]
pub(super) fn force_to_global<T: Lane>(
    kin: &Kinematics<T>,
    f_local: &Vector9<T>,
    force: &mut SVector<T, 12>,
) {
    let rr = kin.rr;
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
fn tangent_to_global<T: Lane>(
    kin: &Kinematics<T>,
    k_local: &Matrix9<T>,
    tangent: &mut SMatrix<T, 12, 12>,
) {
    let rr = kin.rr;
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

/// Gradient (local, at the independent variables of [`crate::fem::element::spin_map`]) of
/// the local component j of a nodal vector vᵢ (an axis of node i's triad):
/// `∇v_ij = G·(e_j × v̂ᵢ) + Wᵢ·(v̂ᵢ × e_j)`.
#[inline(always)]
fn grad_q<T: Lane>(g: &SpinMap<T>, qi: &Vector3<T>, node: usize, j: usize) -> Vector9<T> {
    let mut e = zeros::<T, 3, 1>();
    e[j] = T::one();
    let mut grad = g.g_times(&e.cross(qi));
    let w = qi.cross(&e);
    let o = 3 + 3 * node;
    for c in 0..3 {
        grad[o + c] += w[c];
    }
    grad
}

/// The local spin forces `f_a = B_aᵀ·f_l` of the local forces `f_l = [N, m₁, m₂]`,
/// `B_a = diag(1, T₁⁻¹, T₂⁻¹)` with `ti` the inverse tangents of the two end rotations.
#[inline(always)]
fn spin_force<T: Lane>(local_force: &SVector<T, 7>, ti: &[Matrix3<T>; 2]) -> SVector<T, 7> {
    let m1 = rows3(local_force.as_slice(), 1);
    let m2 = rows3(local_force.as_slice(), 4);
    let mut fa = zeros::<T, 7, 1>();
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
fn put_block<T: Lane>(
    tangent: &mut SMatrix<T, 12, 12>,
    fi: usize,
    fj: usize,
    blk: &Matrix3<T>,
    negative: bool,
) {
    let mut dst = tangent.fixed_view_mut::<3, 3>(3 * fi, 3 * fj);
    if negative {
        for (d, x) in dst.iter_mut().zip(blk.iter()) {
            *d = -*x;
        }
    } else {
        dst.copy_from(blk);
    }
}

/// Entries `o..o + 3` of `v` as a 3-vector (nalgebra's `into_owned` of a view copies through
/// an iterator, a store loop for a 32-byte scalar).
#[inline(always)]
fn rows3<T: Lane>(v: &[T], o: usize) -> Vector3<T> {
    Vector3::new(v[o], v[o + 1], v[o + 2])
}
