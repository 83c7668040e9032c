//! The consistent mass of a beam element: the kinetic energy `½∫ μ·|u̇|² ds` of the element's
//! own interpolation — linear axial, cubic Hermite transverse (Przemieniecki 1968, *Theory of
//! Matrix Structural Analysis* §11; Cook et al. 2002 §11.3) — in the element's co-rotated
//! frame, rotated to global axes with that frame, `M = E·M_l·Eᵀ`.
//!
//! - Axial (structure plus contents): `μ·l/6·[2 1; 1 2]`.
//! - Transverse, in each bending plane (structure plus contents plus the normal added mass
//!   ρ_w·Ca·A of a fully submerged element): `μ·l/420·[156 22l 54 −13l; 22l 4l² 13l −3l²;
//!   54 13l 156 −22l; −13l −3l² −22l 4l²]` on `(v₁, θz₁, v₂, θz₂)` (signs of the l terms
//!   flipped for `(w, θy)`, θy = −dw/dx).
//! - Rotary inertia: the isotropic nodal `J·l/2` of the lumped mass (its Rayleigh-beam
//!   correction is of order (D/L)² to the frequencies).
//! - An element cut by the water surface (still water, or the instantaneous surface at the
//!   nodes) gets its added mass lumped (the wet shares of [`super::mass`]) on the nodal
//!   translational blocks.
//!
//! The frame is that of the configuration at the start of the step (the matrix is frozen
//! during the step's iterations, as the lumped added mass is). Consistent mass converges to
//! the Euler–Bernoulli frequencies from above at O(h⁴) (lumped: from below, O(h²)); it is the
//! better choice whenever bending modes matter (VIV-range frequencies, snap loads, coarse
//! meshes). Lumped mass is cheaper per step, has no translation–rotation coupling and suits
//! cable-dominated lines with very small EI, where the rotational DOFs carry little.

use super::mass::{height_above_surface, wet_shares, ElementMass};
use crate::fem::configuration::Configuration;
use crate::fem::element::{CorotatedFrame, Matrix12};
use crate::fem::line_model::LineModel;
use nalgebra::{Matrix3, Matrix4};

/// Hermite transverse mass on `(v₁, θ₁, v₂, θ₂)` per unit μ·l/420, with `sign` = +1 for
/// (v, θz) and −1 for (w, θy).
fn hermite_block(l: f64, sign: f64) -> Matrix4<f64> {
    let s = sign * l;
    Matrix4::new(
        156.0,
        22.0 * s,
        54.0,
        -13.0 * s,
        22.0 * s,
        4.0 * l * l,
        13.0 * s,
        -3.0 * l * l,
        54.0,
        13.0 * s,
        156.0,
        -22.0 * s,
        -13.0 * s,
        -3.0 * l * l,
        -22.0 * s,
        4.0 * l * l,
    )
}

/// The local (co-rotated axes) consistent mass of an element of length `l`: `mu_axial`,
/// `mu_transverse` kg/m, nodal rotary inertia `j_node` kg·m² (isotropic). DOFs per node
/// `[u_x, u_y, u_z, θ_x, θ_y, θ_z]`.
pub fn local_mass_matrix(l: f64, mu_axial: f64, mu_transverse: f64, j_node: f64) -> Matrix12 {
    let mut m = Matrix12::zeros();
    let a = mu_axial * l / 6.0;
    m[(0, 0)] = 2.0 * a;
    m[(6, 6)] = 2.0 * a;
    m[(0, 6)] = a;
    m[(6, 0)] = a;
    let f = mu_transverse * l / 420.0;
    // (v, θz): DOFs 1, 5, 7, 11; (w, θy): 2, 4, 8, 10.
    for (dofs, sign) in [([1usize, 5, 7, 11], 1.0), ([2, 4, 8, 10], -1.0)] {
        let h = hermite_block(l, sign);
        for i in 0..4 {
            for j in 0..4 {
                m[(dofs[i], dofs[j])] += f * h[(i, j)];
            }
        }
    }
    for k in [3, 4, 5, 9, 10, 11] {
        m[(k, k)] += j_node;
    }
    m
}

/// The coupling group of each local DOF in [`local_mass_matrix`]: axial `(u₁, u₂)`, bending
/// `(v, θz)`, bending `(w, θy)`, torsion of node 1, torsion of node 2. Entries between DOFs of
/// different groups are structural zeros.
const GROUP: [u8; 12] = [0, 1, 2, 3, 2, 1, 0, 1, 2, 4, 2, 1];

/// For each 3-row block `bi` and local column `c`: the one row of the block (0..3) in the
/// group of `c` (its only possibly non-zero entry in that column), or 3 for none.
const ROW_IN_BLOCK: [[u8; 12]; 4] = row_in_block();

const fn row_in_block() -> [[u8; 12]; 4] {
    let mut t = [[3u8; 12]; 4];
    let mut bi = 0;
    while bi < 4 {
        let mut c = 0;
        while c < 12 {
            let mut k = 0;
            while k < 3 {
                if GROUP[3 * bi + k] == GROUP[c] {
                    t[bi][c] = k as u8;
                }
                k += 1;
            }
            c += 1;
        }
        bi += 1;
    }
    t
}

/// Position of each local DOF in its bending group's DOF list of [`local_mass_matrix`]
/// (`(v, θz)`: 1, 5, 7, 11; `(w, θy)`: 2, 4, 8, 10); unused for the other groups.
const BENDING_POSITION: [usize; 12] = [0, 0, 0, 0, 1, 1, 0, 2, 2, 0, 3, 3];

/// The distinct entries of [`local_mass_matrix`], each computed as it computes it (the same
/// operations on the same numbers, so equal bit for bit), without the 12×12 matrix: the
/// axial `2a`, `a` (`a = μ_axial·l/6`), the two Hermite blocks `0 + f·h` (`f = μ_t·l/420`,
/// [`hermite_block`]) with `J` added on their rotational diagonal, and the torsion `0 + J`.
#[derive(Debug, Clone, Copy)]
struct LocalMass {
    axial: [f64; 2],
    bending: [Matrix4<f64>; 2],
    torsion: f64,
}

impl LocalMass {
    fn new(l: f64, mu_axial: f64, mu_transverse: f64, j_node: f64) -> Self {
        let a = mu_axial * l / 6.0;
        let f = mu_transverse * l / 420.0;
        let bending = [1.0, -1.0].map(|sign| {
            let h = hermite_block(l, sign);
            let mut b = Matrix4::from_fn(|i, j| 0.0 + f * h[(i, j)]);
            // θ₁, θ₂ are the block's entries 1 and 3.
            b[(1, 1)] += j_node;
            b[(3, 3)] += j_node;
            b
        });
        Self {
            axial: [2.0 * a, a],
            bending,
            torsion: 0.0 + j_node,
        }
    }

    /// Entry `(row, col)` of [`local_mass_matrix`] for two DOFs of the same coupling group
    /// ([`GROUP`]).
    #[inline(always)]
    fn entry(&self, row: usize, col: usize) -> f64 {
        match GROUP[col] {
            0 => self.axial[usize::from(row != col)],
            1 | 2 => {
                self.bending[usize::from(GROUP[col] - 1)]
                    [(BENDING_POSITION[row], BENDING_POSITION[col])]
            }
            _ => self.torsion,
        }
    }
}

/// The block `(R·L)·Rᵀ` of the 3×3 block `(bi, bj)` of the local mass, the product `R·L`
/// taken over the one structurally non-zero entry of each column of `L` ([`GROUP`]): the
/// terms left out are exact zeros, so the block is the dense product's numbers (up to the
/// sign of an entry that is exactly zero).
#[inline(always)]
fn rotated_block(
    local: &LocalMass,
    r: &Matrix3<f64>,
    rt: &Matrix3<f64>,
    bi: usize,
    bj: usize,
) -> Matrix3<f64> {
    let mut rl = Matrix3::zeros();
    for m in 0..3 {
        let c = 3 * bj + m;
        let k = ROW_IN_BLOCK[bi][c] as usize;
        if k < 3 {
            let l = local.entry(3 * bi + k, c);
            for i in 0..3 {
                rl[(i, m)] = r[(i, k)] * l;
            }
        }
    }
    rl * rt
}

/// `M = E·M_l·Eᵀ`, `E = diag(R, R, R, R)`, block by block ([`rotated_block`]). Eight of the
/// sixteen local blocks repeat another exactly or its exact negative (node 2's blocks of
/// [`local_mass_matrix`]: `L₂₂ = L₀₀`, `L₂₀ = L₀₂`, `L₃₃ = L₁₁`, `L₃₁ = L₁₃`, `L₂₃ = −L₀₁`,
/// `L₃₂ = −L₁₀`, `L₂₁ = −L₀₃`, `L₃₀ = −L₁₂`, the Hermite entries `±22l`, `±13l` and the
/// diagonal ones being the same products), and so do their rotations, bit for bit: those are
/// copied. Every entry of `g` is overwritten.
fn rotated_to_global(local: &LocalMass, r: &Matrix3<f64>, g: &mut Matrix12) {
    // Each block a monomorphic call: the group look-ups fold to constants (issue 18).
    let rt = r.transpose();
    place_block::<0, 0, 2, 2, false>(local, r, &rt, g);
    place_block::<0, 2, 2, 0, false>(local, r, &rt, g);
    place_block::<1, 1, 3, 3, false>(local, r, &rt, g);
    place_block::<1, 3, 3, 1, false>(local, r, &rt, g);
    place_block::<0, 1, 2, 3, true>(local, r, &rt, g);
    place_block::<1, 0, 3, 2, true>(local, r, &rt, g);
    place_block::<0, 3, 2, 1, true>(local, r, &rt, g);
    place_block::<1, 2, 3, 0, true>(local, r, &rt, g);
}

/// The rotated block `(BI, BJ)` ([`rotated_block`]) into `g`, and into the block `(CI, CJ)`
/// it equals (negated when `NEGATED`).
#[inline(always)]
fn place_block<
    const BI: usize,
    const BJ: usize,
    const CI: usize,
    const CJ: usize,
    const NEGATED: bool,
>(
    local: &LocalMass,
    r: &Matrix3<f64>,
    rt: &Matrix3<f64>,
    g: &mut Matrix12,
) {
    let blk = rotated_block(local, r, rt, BI, BJ);
    g.fixed_view_mut::<3, 3>(3 * BI, 3 * BJ).copy_from(&blk);
    let mut dst = g.fixed_view_mut::<3, 3>(3 * CI, 3 * CJ);
    for (d, x) in dst.iter_mut().zip(blk.iter()) {
        *d = if NEGATED { -*x } else { *x };
    }
}

/// The global consistent mass matrix of every element of `line` in `config` into `out`, in
/// still water.
pub fn consistent_mass(
    line: &LineModel,
    masses: &[ElementMass],
    config: &Configuration,
    out: &mut Vec<Matrix12>,
) {
    consistent_mass_in_sea(line, masses, config, &[], out);
}

/// [`consistent_mass`] with the added mass on the part of each element below the surface at
/// elevation `elevations_m[n]` above node n (empty: still water).
pub fn consistent_mass_in_sea(
    line: &LineModel,
    masses: &[ElementMass],
    config: &Configuration,
    elevations_m: &[f64],
    out: &mut Vec<Matrix12>,
) {
    // In the CPU's widest vector build ([`riser_shared::simd`]).
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            // Written in place (every entry of each matrix overwritten; no copies of 12×12s).
            out.resize(line.elements.len(), Matrix12::zeros());
            for (ei, (((el, me), m), g)) in line
                .elements
                .iter()
                .zip(&line.mesh.elements)
                .zip(masses)
                .zip(out.iter_mut())
                .enumerate()
            {
                let l = el.local.length_m;
                let [n1, n2] = me.nodes;
                let (x1, x2) = (config.positions[n1], config.positions[n2]);
                let (s1, s2) = if m.added_mass_kg_per_m > 0.0 {
                    wet_shares(
                        height_above_surface(elevations_m, n1, &x1),
                        height_above_surface(elevations_m, n2, &x2),
                    )
                } else {
                    (0.0, 0.0)
                };
                let fully_wet = s1 == 0.5 && s2 == 0.5;
                let mu_t = m.mass_kg_per_m
                    + if fully_wet {
                        m.added_mass_kg_per_m
                    } else {
                        0.0
                    };
                let local =
                    LocalMass::new(l, m.mass_kg_per_m, mu_t, 0.5 * m.rotary_inertia_kg_m * l);
                let r = CorotatedFrame::axes_of(&line.element_nodes(config, ei));
                rotated_to_global(&local, &r, g);
                if !fully_wet && s1 + s2 > 0.0 {
                    let t = r.column(0).into_owned();
                    let p = Matrix3::identity() - t * t.transpose();
                    let ma = m.added_mass_kg_per_m * l;
                    for (o, s) in [(0, s1), (6, s2)] {
                        let mut b = g.fixed_view_mut::<3, 3>(o, o);
                        b += p * (ma * s);
                    }
                }
            }
        },
    )
}

/// The element matrices of [`consistent_mass`] assembled into a dense global matrix (for
/// eigen-analyses and checks).
pub fn assembled(line: &LineModel, matrices: &[Matrix12]) -> nalgebra::DMatrix<f64> {
    let n = line.dof_count();
    let mut m = nalgebra::DMatrix::zeros(n, n);
    for (e, me) in matrices.iter().enumerate() {
        let [n1, n2] = line.mesh.elements[e].nodes;
        let dofs = [6 * n1, 6 * n2];
        for a in 0..12 {
            for b in 0..12 {
                m[(dofs[a / 6] + a % 6, dofs[b / 6] + b % 6)] += me[(a, b)];
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sparse rotation to global axes gives the dense product `R·L·Rᵀ` of every block.
    #[test]
    fn rotation_to_global_equals_the_dense_block_products() {
        let local = local_mass_matrix(2.5, 3.0, 4.5, 0.7);
        let r = nalgebra::Rotation3::from_scaled_axis(nalgebra::Vector3::new(0.3, -1.1, 0.6))
            .into_inner();
        let mut g = Matrix12::from_element(f64::NAN);
        rotated_to_global(&LocalMass::new(2.5, 3.0, 4.5, 0.7), &r, &mut g);
        for bi in 0..4 {
            for bj in 0..4 {
                let dense = r * local.fixed_view::<3, 3>(3 * bi, 3 * bj) * r.transpose();
                assert_eq!(
                    g.fixed_view::<3, 3>(3 * bi, 3 * bj),
                    dense,
                    "block {bi} {bj}"
                );
            }
        }
    }

    /// Issue 18: the distinct entries are [`local_mass_matrix`]'s bit for bit, on every pair
    /// of DOFs of one coupling group (and those of different groups are its zeros).
    #[test]
    fn local_entries_are_the_local_matrix_bit_for_bit() {
        for (l, mu_a, mu_t, j) in [
            (2.5, 3.0, 4.5, 0.7),
            (0.37, 41.3, 97.1, 1e-3),
            (7.0, 1.0, 1.0, 0.0),
        ] {
            let dense = local_mass_matrix(l, mu_a, mu_t, j);
            let local = LocalMass::new(l, mu_a, mu_t, j);
            for row in 0..12 {
                for col in 0..12 {
                    if GROUP[row] == GROUP[col] {
                        assert_eq!(local.entry(row, col).to_bits(), dense[(row, col)].to_bits());
                    } else {
                        assert_eq!(dense[(row, col)], 0.0);
                    }
                }
            }
        }
    }

    /// Rigid translation: total mass; rigid rotation about the midpoint: the rod's ∫μx² ds.
    #[test]
    fn local_mass_has_the_rigid_body_inertias() {
        let (l, mu) = (2.0, 3.0);
        let m = local_mass_matrix(l, mu, mu, 0.0);
        let mut u = nalgebra::SVector::<f64, 12>::zeros();
        u[1] = 1.0;
        u[7] = 1.0;
        assert!(((u.transpose() * m * u)[0] - mu * l).abs() < 1e-12);
        // Rotation ω = 1 about z through the midpoint: v = ±l/2, θz = 1.
        let mut r = nalgebra::SVector::<f64, 12>::zeros();
        r[1] = -l / 2.0;
        r[7] = l / 2.0;
        r[5] = 1.0;
        r[11] = 1.0;
        let i = mu * l.powi(3) / 12.0;
        assert!(((r.transpose() * m * r)[0] - i).abs() < 1e-12);
        // (w, θy) plane: θy = −dw/dx.
        let mut r = nalgebra::SVector::<f64, 12>::zeros();
        r[2] = -l / 2.0;
        r[8] = l / 2.0;
        r[4] = -1.0;
        r[10] = -1.0;
        assert!(((r.transpose() * m * r)[0] - i).abs() < 1e-12);
    }
}
