//! The inertia of the step: the mass in sea at the step's start configuration
//! ([`DynamicProblem::update_mass`]: lumped, or consistent with the added mass transverse to
//! each element), its product with a nodal vector ([`DynamicProblem::mass_times`]) and its
//! part `c_m·M` of the iteration matrix, with the rotational DOFs' `T_s⁻¹(θ)` columns
//! ([`DynamicProblem::add_mass_tangent_consistent`]; module documentation of the parent).

use super::DynamicProblem;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::rotation::inverse_tangent;
use crate::solve::dynamics::consistent_mass::consistent_mass_in_sea;
use crate::solve::dynamics::mass::{has_added_mass, lumped_mass_in_sea};
use nalgebra::{Matrix3, Vector3};

/// `Mₑ·x` of a 12×12 element matrix (column-major) and a 12-vector,
/// [`crate::solve::linear::column_sum_product`]: nalgebra's `gemv` summation order, so the
/// result is the same bit for bit, with the loops unrolled and vectorised. Not inlined:
/// inlined into [`DynamicProblem::mass_times`] its registers spilled (≈ 500 instructions per
/// element with the gathers, ≈ 310 as a call, issue 18).
///
/// (In the CPU's widest vector build, [`riser_shared::simd`].)
#[inline(never)]
fn element_product(me: &crate::fem::element::Matrix12, x: &[f64; 12]) -> [f64; 12] {
    riser_shared::simd::dispatch(
        #[inline(always)]
        || crate::solve::linear::column_sum_product(me, x),
    )
}

/// The six DOFs of the node whose first DOF is `o`.
#[inline]
fn node_dofs(x: &[f64], o: usize) -> &[f64; 6] {
    x[o..o + 6].try_into().expect("six DOFs per node")
}

/// The rotational columns of the element matrix `k` (12×12 by columns) times the inverse
/// tangents `t` of its two nodes: for node b, columns `6b+3..6b+6` become
/// `k[:, 6b+3..6b+6]·T_b`, each entry `(k₀·T₀ⱼ + k₁·T₁ⱼ) + k₂·T₂ⱼ` as nalgebra's row
/// vector times matrix sums it (bit for bit).
///
/// (In the CPU's widest vector build, [`riser_shared::simd`].)
#[allow(clippy::needless_range_loop)] // index loops: vectorised (the iterator form was not)
#[inline(never)] // inlined, its loops were not vectorised in this crate's release profile
fn rotational_columns(k: &[[f64; 12]; 12], t: [&nalgebra::Matrix3<f64>; 2]) -> [[[f64; 12]; 3]; 2] {
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            let mut rotational = [[[0.0f64; 12]; 3]; 2];
            for b in 0..2 {
                // T by columns: tn[j][m] = T[(m, j)].
                let tn = &t[b].data.0;
                let (k0, k1, k2) = (&k[6 * b + 3], &k[6 * b + 4], &k[6 * b + 5]);
                for j in 0..3 {
                    let tj = &tn[j];
                    let col = &mut rotational[b][j];
                    for r in 0..12 {
                        col[r] = k0[r] * tj[0] + k1[r] * tj[1] + k2[r] * tj[2];
                    }
                }
            }
            rotational
        },
    )
}

impl DynamicProblem<'_> {
    /// The mass in `config` at time `t_s` (the added mass on the part below the surface; the
    /// waves are evaluated only at nodes within reach of the surface, |z| ≤ Σ amplitudes).
    pub(super) fn update_mass(&mut self, config: &Configuration, t_s: f64) {
        let elevations: Vec<f64> = match &self.wave_surface {
            Some(sea) if has_added_mass(&self.element_masses) => {
                let reach = sea.elevation_bound_m();
                config
                    .positions
                    .iter()
                    .map(|x| {
                        if x.z.abs() <= reach {
                            sea.surface_elevation(x.x, x.y, t_s)
                        } else {
                            0.0 // wet (or dry) whatever the wave
                        }
                    })
                    .collect()
            }
            _ => Vec::new(),
        };
        let line = self.statics.line;
        if self.mass.is_empty() || has_added_mass(&self.element_masses) {
            let mut m = std::mem::take(&mut self.mass);
            lumped_mass_in_sea(line, &self.element_masses, config, &elevations, &mut m);
            self.mass = m;
        }
        if self.consistent_mass {
            let mut m = std::mem::take(&mut self.element_mass_matrices);
            consistent_mass_in_sea(line, &self.element_masses, config, &elevations, &mut m);
            self.element_mass_matrices = m;
            self.work.scaled_mass_factor = None;
        }
    }

    /// Kinetic energy `½·vᵀ·M·v` with the step's mass (consistent or lumped), J.
    pub fn kinetic_energy_j(&self, velocity: &[f64]) -> f64 {
        let mut mv = vec![0.0; velocity.len()];
        self.mass_times(velocity, &mut mv);
        0.5 * velocity.iter().zip(&mv).map(|(a, b)| a * b).sum::<f64>()
    }

    /// `out = M·x` with the step's mass (consistent or lumped).
    pub fn mass_times(&self, x: &[f64], out: &mut [f64]) {
        if self.consistent_mass {
            out.iter_mut().for_each(|v| *v = 0.0);
            let elements = &self.statics.line.mesh.elements;
            for (me, el) in self.element_mass_matrices.iter().zip(elements) {
                let [o1, o2] = el.nodes.map(|n| DOF_PER_NODE * n);
                let (x1, x2) = (node_dofs(x, o1), node_dofs(x, o2));
                let y = element_product(
                    me,
                    &std::array::from_fn(|k| if k < 6 { x1[k] } else { x2[k - 6] }),
                );
                // The two nodes differ: each entry gets the same additions in the same order.
                for (o, v) in out[o1..o1 + 6].iter_mut().zip(&y[..6]) {
                    *o += v;
                }
                for (o, v) in out[o2..o2 + 6].iter_mut().zip(&y[6..]) {
                    *o += v;
                }
            }
            return;
        }
        for (node, m) in self.mass.iter().enumerate() {
            let o = DOF_PER_NODE * node;
            let v = m.translational * Vector3::new(x[o], x[o + 1], x[o + 2]);
            out[o..o + 3].copy_from_slice(v.as_slice());
            for k in 3..6 {
                out[o + k] = m.rotary * x[o + k];
            }
        }
    }

    /// The mass (and mass-proportional damping) blocks of the iteration matrix, `f` times
    /// the mass tangent, into `out`.
    pub(super) fn add_mass_tangent(&mut self, f: f64, out: &mut Assembly) {
        if self.consistent_mass {
            self.add_mass_tangent_consistent(f, out);
            return;
        }
        for (node, m) in self.mass.iter().enumerate() {
            let o = DOF_PER_NODE * node;
            let mt = m.translational * f;
            let theta = self.work.theta[node];
            let mr: Matrix3<f64> = if m.rotary > 0.0 {
                inverse_tangent(&theta) * (f * m.rotary)
            } else {
                Matrix3::zeros()
            };
            for i in 0..3 {
                for j in 0..3 {
                    if mt[(i, j)] != 0.0 {
                        out.tangent.add(o + i, o + j, mt[(i, j)]);
                    }
                    if mr[(i, j)] != 0.0 {
                        out.tangent.add(o + 3 + i, o + 3 + j, mr[(i, j)]);
                    }
                }
            }
        }
    }

    /// `f·M·D` of every element into the tangent, D = diag(I, T_s⁻¹(θ)) per node (∂θ/∂δw
    /// of the rotational increments, [`inverse_tangent`] of the last evaluation's θ, once
    /// per node): the 12×12 `f·Mₑ` (kept over the step: the mass and `f` are constant in
    /// it), its three rotational columns of each node times that node's `T_s⁻¹` in
    /// nalgebra's order (row times matrix), added column by column into the line matrix.
    #[inline(never)] // inlined into `evaluate`, its loops were not vectorised (+80 % instructions)
    pub(super) fn add_mass_tangent_consistent(&mut self, f: f64, out: &mut Assembly) {
        let w = &mut self.work;
        if w.scaled_mass_factor != Some(f) {
            // In place (`me * f` entry by entry, without a temporary 12×12 per element).
            let masses = &self.element_mass_matrices;
            w.scaled_mass
                .resize(masses.len(), crate::fem::element::Matrix12::zeros());
            for (km, me) in w.scaled_mass.iter_mut().zip(masses) {
                for (k, m) in km.as_mut_slice().iter_mut().zip(me.as_slice()) {
                    *k = m * f;
                }
            }
            w.scaled_mass_factor = Some(f);
        }
        let t = &mut w.inverse_tangents;
        t.clear();
        t.extend(w.theta.iter().map(inverse_tangent));
        for (e, km) in w.scaled_mass.iter().enumerate() {
            let nodes = self.statics.line.mesh.elements[e].nodes;
            let k = &km.data.0;
            let rotational = rotational_columns(k, [&t[nodes[0]], &t[nodes[1]]]);
            out.tangent.add_element_columns(nodes, |c| {
                let (b, j) = (c / 6, c % 6);
                if j < 3 {
                    &k[c]
                } else {
                    &rotational[b][j - 3]
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fem::element::{Matrix12, Vector12};
    use rand::{Rng, SeedableRng};

    fn random_matrix12(rng: &mut impl Rng) -> Matrix12 {
        Matrix12::from_fn(|_, _| rng.random_range(-1.0..1.0) * 10f64.powi(rng.random_range(-3..4)))
    }

    /// Issue 18: the unrolled element product sums as nalgebra's `Matrix12 * Vector12`
    /// does (the outputs stay byte-identical): equal bit for bit on random matrices.
    #[test]
    #[allow(clippy::needless_range_loop)] // entries compared by index
    fn element_product_is_nalgebras_product_bit_for_bit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(18);
        for _ in 0..200 {
            let m = random_matrix12(&mut rng);
            let x: [f64; 12] = std::array::from_fn(|_| rng.random_range(-5.0..5.0));
            let reference = m * Vector12::from_column_slice(&x);
            let y = element_product(&m, &x);
            for k in 0..12 {
                assert_eq!(y[k].to_bits(), reference[k].to_bits(), "entry {k}");
            }
        }
    }

    /// Issue 18: the rotational columns of the consistent mass tangent equal, bit for bit,
    /// the row-vector-times-matrix form they replace (`RowVector3 · T_s⁻¹` per row).
    #[test]
    #[allow(clippy::needless_range_loop)] // entries compared by index
    fn rotational_columns_match_the_row_times_matrix_form_bit_for_bit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..100 {
            let k = random_matrix12(&mut rng);
            let t: [nalgebra::Matrix3<f64>; 2] = std::array::from_fn(|_| {
                let theta = Vector3::from_fn(|_, _| rng.random_range(-2.0..2.0));
                inverse_tangent(&theta)
            });
            let mut reference = k;
            for (b, tb) in t.iter().enumerate() {
                for r in 0..12 {
                    let row = nalgebra::RowVector3::new(
                        reference[(r, 6 * b + 3)],
                        reference[(r, 6 * b + 4)],
                        reference[(r, 6 * b + 5)],
                    ) * tb;
                    for c in 0..3 {
                        reference[(r, 6 * b + 3 + c)] = row[c];
                    }
                }
            }
            let rotational = rotational_columns(&k.data.0, [&t[0], &t[1]]);
            for b in 0..2 {
                for j in 0..3 {
                    for r in 0..12 {
                        assert_eq!(
                            rotational[b][j][r].to_bits(),
                            reference[(r, 6 * b + 3 + j)].to_bits()
                        );
                    }
                }
            }
        }
    }
}
