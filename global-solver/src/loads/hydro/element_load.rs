//! The Morison load on one element, integrated along its chord over the wet part only, with
//! its exact derivatives for the Newton tangent and its added-mass matrix.
//!
//! **Geometry.** The chord x(ξ) = (1 − ξ)·x₁ + ξ·x₂, ξ ∈ [0, 1], length L, unit tangent t; the
//! structure's velocity is interpolated linearly, v(ξ) = (1 − ξ)·v₁ + ξ·v₂. Nodal forces are
//! the consistent linear-shape-function integrals F_a = ∫ N_a·f·L dξ (N₁ = 1 − ξ, N₂ = ξ) on
//! the 6 translational DOFs; no nodal moments (the Hermite moment terms ±q·L²/12 cancel
//! between neighbouring elements of a uniform load).
//!
//! **Wet part.** g(ξ) = z(ξ) − η(ξ) is evaluated at the two ends. Both ≤ 0: the whole chord is
//! wet; both > 0: dry, zero load. Otherwise the chord crosses the surface at the root ξ* of g
//! (safeguarded Newton, to 1e-15 in ξ) and only [0, ξ*] or [ξ*, 1] is loaded, with
//! Gauss–Legendre points on that sub-interval. The load is therefore continuous as a node
//! emerges. (A chord wholly below or above at both ends but crossing a crest in between is
//! treated by its ends; with elements short against the wavelength this does not arise.)
//!
//! **Derivatives.** `d_force_d_v` = ∂F/∂[v₁; v₂] = −Σ_g W_g·N_a·N_b·∂f/∂u — the drag
//! linearisation (symmetric; the solver adds −d_force_d_v to its damping matrix).
//! `d_force_d_x` = ∂F/∂[x₁; x₂] is the exact derivative of the *discrete* quadrature: the
//! rotation of the tangent (cross-flow components), the change of length, the motion of the
//! wet-part limit ξ*, the motion of the Gauss points through the fluid field (with the
//! source's gradients) — so it matches finite differences to their own accuracy. It is not
//! symmetric (drag is a follower load). A solver with R = f_int − f_ext adds −d_force_d_x to
//! its tangent stiffness.
//!
//! **Added mass** −M_a·ẍ is not in `force_n`: `added_mass_kg` (with M_ab = ρ·Ca·A·L·∫N_a·N_b dξ·P
//! over the wet part, *consistent*, or its row sums on the diagonal blocks, *lumped*) belongs in
//! the mass matrix. It is orientation dependent; its derivative with respect to position is
//! not given (neglected, as is usual for mass matrices within a step).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use super::chord_fluid::{ChordFluid, ChordSurface};
use super::morison::{point_force, point_load, ChordProjector, MorisonSection};
use crate::fem::evaluation::Want;

/// Largest number of Gauss points per element.
const MAX_GAUSS_POINTS: usize = 6;

/// Positions and velocities of an element's two nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChordMotion {
    /// Node positions [x₁, x₂], m.
    pub position_m: [Vector3<f64>; 2],
    /// Node velocities [v₁, v₂], m/s (zero in statics).
    pub velocity_m_per_s: [Vector3<f64>; 2],
}

impl ChordMotion {
    /// A chord at rest.
    pub fn at_rest(x1: Vector3<f64>, x2: Vector3<f64>) -> Self {
        ChordMotion {
            position_m: [x1, x2],
            velocity_m_per_s: [Vector3::zeros(); 2],
        }
    }
}

/// How the added-mass matrix is formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassMatrixForm {
    /// ∫ N_a·N_b over the wet part (couples the nodes).
    Consistent,
    /// Row sums ∫ N_a on the diagonal 3×3 blocks (each still ρ·Ca·A·P: normal only).
    Lumped,
}

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadOptions {
    /// Gauss–Legendre points on the wet part, 1 to [`MAX_GAUSS_POINTS`]. Two (the default)
    /// integrate exactly any load per length linear along the chord (uniform flow, nodally
    /// interpolated fluid inertia); drag |u|·u of a varying u is integrated approximately.
    pub gauss_points: usize,
    /// Compute ∂F/∂x.
    pub position_derivative: bool,
    /// Compute ∂F/∂v.
    pub velocity_derivative: bool,
    /// Form the added-mass matrix.
    pub added_mass: Option<MassMatrixForm>,
}

impl Default for LoadOptions {
    /// 2 Gauss points, both derivatives, consistent added mass.
    fn default() -> Self {
        LoadOptions {
            gauss_points: 2,
            position_derivative: true,
            velocity_derivative: true,
            added_mass: Some(MassMatrixForm::Consistent),
        }
    }
}

/// The hydrodynamic load on one element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementHydroLoad {
    /// External force on [node 1 x, y, z, node 2 x, y, z]: drag and fluid inertia, N.
    pub force_n: SVector<f64, 6>,
    /// ∂force/∂[x₁; x₂], N/m (zero unless requested).
    pub d_force_d_x: SMatrix<f64, 6, 6>,
    /// ∂force/∂[v₁; v₂], N·s/m (zero unless requested).
    pub d_force_d_v: SMatrix<f64, 6, 6>,
    /// Added-mass matrix on the translational DOFs, kg (zero unless requested).
    pub added_mass_kg: SMatrix<f64, 6, 6>,
    /// The wet part [ξ₀, ξ₁] of the chord ([0, 0] when dry).
    pub wet_interval: [f64; 2],
    /// Wet length, m.
    pub wet_length_m: f64,
}

impl ElementHydroLoad {
    /// No load (a dry element).
    pub fn zero() -> Self {
        ElementHydroLoad {
            force_n: SVector::zeros(),
            d_force_d_x: SMatrix::zeros(),
            d_force_d_v: SMatrix::zeros(),
            added_mass_kg: SMatrix::zeros(),
            wet_interval: [0.0, 0.0],
            wet_length_m: 0.0,
        }
    }
}

/// Gauss–Legendre abscissae and weights on [−1, 1], n = 1..6 (upper half; symmetric), as
/// tabulated (Abramowitz & Stegun table 25.4).
#[allow(clippy::excessive_precision)]
const GAUSS: [&[(f64, f64)]; MAX_GAUSS_POINTS] = [
    &[(0.0, 2.0)],
    &[(0.577_350_269_189_625_8, 1.0)],
    &[(0.0, 8.0 / 9.0), (0.774_596_669_241_483_4, 5.0 / 9.0)],
    &[
        (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
        (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    ],
    &[
        (0.0, 0.568_888_888_888_888_9),
        (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (0.906_179_845_938_664_0, 0.236_926_885_056_189_1),
    ],
    &[
        (0.238_619_186_083_196_9, 0.467_913_934_572_691_0),
        (0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
        (0.932_469_514_203_152_1, 0.171_324_492_379_170_3),
    ],
];

/// The same points, unordered, without allocating.
fn gauss_iter(n: usize) -> impl Iterator<Item = (f64, f64)> {
    GAUSS[n.clamp(1, MAX_GAUSS_POINTS) - 1]
        .iter()
        .flat_map(|&(x, w)| {
            let count = if x == 0.0 { 1 } else { 2 };
            [(0.5 * (1.0 + x), 0.5 * w), (0.5 * (1.0 - x), 0.5 * w)]
                .into_iter()
                .take(count)
        })
}

/// The wet part of a chord and the derivatives of its limits with respect to the node
/// positions: `d_xi_d_x[end][node]` = ∂ξ_end/∂x_node.
pub(crate) struct WetPart {
    pub(crate) xi: [f64; 2],
    pub(crate) d_xi_d_x: [[Vector3<f64>; 2]; 2],
}

/// Find the wet part of the chord x₁–x₂ (None when dry).
pub(crate) fn wet_part<F: ChordFluid + ?Sized>(
    fluid: &F,
    x1: &Vector3<f64>,
    x2: &Vector3<f64>,
) -> Option<WetPart> {
    let d = x2 - x1;
    let g_at = |xi: f64| {
        let x = x1 + xi * d;
        let s = fluid.surface(xi, &x);
        let g = x.z - s.elevation_m;
        let dg = d.z - s.d_elevation_d_xi - s.gradient[0] * d.x - s.gradient[1] * d.y;
        (g, dg, s)
    };
    let (g0, _, _) = g_at(0.0);
    let (g1, _, _) = g_at(1.0);
    let zero = [[Vector3::zeros(); 2]; 2];
    if g0 <= 0.0 && g1 <= 0.0 {
        return Some(WetPart {
            xi: [0.0, 1.0],
            d_xi_d_x: zero,
        });
    }
    if g0 > 0.0 && g1 > 0.0 {
        return None;
    }
    // Bracket [lo, hi] with g(lo) ≤ 0 < g(hi) in the orientation of the crossing.
    let wet_at_start = g0 <= 0.0;
    let (mut a, mut b) = (0.0_f64, 1.0_f64); // g(a) has the sign of g0
    let mut xi = (g0 / (g0 - g1)).clamp(0.0, 1.0);
    let mut dg = 0.0;
    let mut surface = ChordSurface {
        elevation_m: 0.0,
        d_elevation_d_xi: 0.0,
        gradient: [0.0; 2],
    };
    for _ in 0..100 {
        let (g, dg_now, s) = g_at(xi);
        (dg, surface) = (dg_now, s);
        if g == 0.0 {
            break;
        }
        if (g < 0.0) == (g0 <= 0.0) {
            a = xi;
        } else {
            b = xi;
        }
        let (lo, hi) = (a.min(b), a.max(b));
        let newton = xi - g / dg;
        let next = if newton.is_finite() && newton >= lo && newton <= hi {
            newton
        } else {
            0.5 * (a + b)
        };
        let step = (next - xi).abs();
        xi = next;
        if step <= 1e-15 || hi - lo <= 1e-15 {
            break;
        }
    }
    // ∂ξ*/∂x_b = −N_b(ξ*)·(e_z − ∇η)/g'(ξ*).
    let mut d_root = [Vector3::zeros(); 2];
    if dg.abs() > 1e-12 * d.norm() {
        let grad = Vector3::new(-surface.gradient[0], -surface.gradient[1], 1.0);
        d_root = [-(1.0 - xi) * grad / dg, -xi * grad / dg];
    }
    let mut d_xi_d_x = zero;
    if wet_at_start {
        d_xi_d_x[1] = d_root;
        Some(WetPart {
            xi: [0.0, xi],
            d_xi_d_x,
        })
    } else {
        d_xi_d_x[0] = d_root;
        Some(WetPart {
            xi: [xi, 1.0],
            d_xi_d_x,
        })
    }
}

/// The Morison load on the element `chord` of section `section` in the fluid `fluid` (see the
/// module documentation).
pub fn element_load<F: ChordFluid + ?Sized>(
    section: &MorisonSection,
    chord: &ChordMotion,
    fluid: &F,
    options: &LoadOptions,
) -> ElementHydroLoad {
    let mut out = ElementHydroLoad::zero();
    element_load_into(section, chord, fluid, options, Want::Tangent, &mut out);
    out
}

/// [`element_load()`] written into `out` (every field set): the dynamics keeps one load
/// buffer instead of moving a 117-number result per element. With [`Want::Residual`] the
/// derivatives are not formed and keep what `out` held (the fluid is still evaluated as
/// `options` says, so the force is the same bit for bit).
///
/// (In the CPU's widest vector build, [`riser_shared::simd`].)
pub(crate) fn element_load_into<F: ChordFluid + ?Sized>(
    section: &MorisonSection,
    chord: &ChordMotion,
    fluid: &F,
    options: &LoadOptions,
    want: Want,
    out: &mut ElementHydroLoad,
) {
    riser_shared::simd::dispatch(
        #[inline(always)]
        || {
            if want.tangent() {
                *out = ElementHydroLoad::zero();
            } else {
                // Every field of ElementHydroLoad::zero() but the derivatives.
                out.force_n = SVector::zeros();
                out.added_mass_kg = SMatrix::zeros();
                out.wet_interval = [0.0, 0.0];
                out.wet_length_m = 0.0;
            }
            let [x1, x2] = &chord.position_m;
            let [v1, v2] = &chord.velocity_m_per_s;
            let d = x2 - x1;
            let length = d.norm();
            if length <= 0.0 {
                return;
            }
            let Some(wet) = wet_part(fluid, x1, x2) else {
                return;
            };
            let t = d * (1.0 / length);
            let projector = ChordProjector::new(section, &t);
            let p = projector.normal_projector;
            let [xi0, xi1] = wet.xi;
            let span = xi1 - xi0;
            out.wet_interval = wet.xi;
            out.wet_length_m = span * length;
            let dv_struct = v2 - v1;
            // The wet part is the whole chord: its limits do not move with the nodes.
            let whole_chord = wet
                .d_xi_d_x
                .iter()
                .flatten()
                .all(|v| *v == Vector3::zeros());
            for (r, w) in gauss_iter(options.gauss_points) {
                let xi = xi0 + span * r;
                let n = [1.0 - xi, xi];
                let x = x1 + xi * d;
                let vs = v1 + xi * dv_struct;
                let fl = fluid.kinematics(xi, &x, options.position_derivative);
                let u = fl.velocity_m_per_s - vs;
                let wg = w * span * length;
                if !want.tangent() {
                    let f = point_force(section, &t, &u, &fl.acceleration_m_per_s2);
                    for (a, n_a) in n.iter().enumerate() {
                        let mut seg = out.force_n.fixed_rows_mut::<3>(3 * a);
                        seg += wg * n_a * f;
                    }
                    continue;
                }
                let pl = point_load(section, &projector, &u, &fl.acceleration_m_per_s2);
                let f = pl.force_n_per_m;
                for (a, n_a) in n.iter().enumerate() {
                    let mut seg = out.force_n.fixed_rows_mut::<3>(3 * a);
                    seg += wg * n_a * f;
                }
                if options.velocity_derivative {
                    for a in 0..2 {
                        for b in 0..2 {
                            let mut blk = out.d_force_d_v.fixed_view_mut::<3, 3>(3 * a, 3 * b);
                            blk -= wg * n[a] * n[b] * pl.d_force_d_relative_velocity;
                        }
                    }
                }
                if options.position_derivative {
                    let gauss = GaussPointLoad {
                        r,
                        w,
                        wg,
                        n,
                        fluid: &fl,
                        fluid_gradients: fluid.may_have_gradients(),
                        load: &pl,
                    };
                    let chord = ChordGeometry {
                        d: &d,
                        t: &t,
                        p: &p,
                        length,
                        span,
                        dv_struct: &dv_struct,
                    };
                    if whole_chord {
                        add_position_derivative_whole_chord(&gauss, &chord, &mut out.d_force_d_x);
                    } else {
                        add_position_derivative(&gauss, &chord, &wet, &mut out.d_force_d_x);
                    }
                }
            }
            if let Some(form) = options.added_mass {
                out.added_mass_kg = added_mass_matrix(section, length, &p, wet.xi, form);
            }
        },
    )
}

/// ∂d/∂x_b, and N_b'(ξ).
const SIGMA: [f64; 2] = [-1.0, 1.0];

/// One Gauss point of the wet part: its abscissa `r` on the wet part and weight `w` (on
/// [0, 1]), the weight `wg = w·span·L` of the chord integral, the shape functions N_a, the
/// fluid there (whether its source may have position gradients at all) and the Morison load
/// per length.
struct GaussPointLoad<'a> {
    r: f64,
    w: f64,
    wg: f64,
    n: [f64; 2],
    fluid: &'a super::chord_fluid::ChordPointFluid,
    fluid_gradients: bool,
    load: &'a super::morison::PointLoad,
}

/// The chord x₂ − x₁ = d, its unit tangent t, the normal projector P, its length L, the span
/// of the wet part in ξ and the difference of the nodal structure velocities.
struct ChordGeometry<'a> {
    d: &'a Vector3<f64>,
    t: &'a Vector3<f64>,
    p: &'a Matrix3<f64>,
    length: f64,
    span: f64,
    dv_struct: &'a Vector3<f64>,
}

/// Add one Gauss point's share of ∂F/∂[x₁; x₂] (module documentation): the rotation of the
/// tangent, the change of length and weight, the motion of the wet-part limits and of the
/// Gauss point through the fluid field.
fn add_position_derivative(
    g: &GaussPointLoad,
    c: &ChordGeometry,
    wet: &WetPart,
    out: &mut SMatrix<f64, 6, 6>,
) {
    let (r, w, wg, n, fl, pl) = (g.r, g.w, g.wg, g.n, g.fluid, g.load);
    let f = pl.force_n_per_m;
    let d_t = pl.d_force_d_tangent * c.p * (1.0 / c.length);
    for b in 0..2 {
        let dxi_g = (1.0 - r) * wet.d_xi_d_x[0][b] + r * wet.d_xi_d_x[1][b];
        let dw =
            w * ((wet.d_xi_d_x[1][b] - wet.d_xi_d_x[0][b]) * c.length + c.span * SIGMA[b] * c.t);
        let dx_g = n[b] * Matrix3::identity() + c.d * dxi_g.transpose();
        let du =
            fl.velocity_gradient * dx_g + (fl.d_velocity_d_xi - c.dv_struct) * dxi_g.transpose();
        let da = fl.acceleration_gradient * dx_g + fl.d_acceleration_d_xi * dxi_g.transpose();
        let df = SIGMA[b] * d_t
            + pl.d_force_d_relative_velocity * du
            + pl.d_force_d_fluid_acceleration * da;
        for a in 0..2 {
            let blk_val =
                n[a] * f * dw.transpose() + wg * SIGMA[a] * f * dxi_g.transpose() + wg * n[a] * df;
            let mut blk = out.fixed_view_mut::<3, 3>(3 * a, 3 * b);
            blk += blk_val;
        }
    }
}

/// [`add_position_derivative`] when the wet part is the whole chord (its limits fixed): the
/// terms of the moving limits are exact zeros and are left out, which gives the same numbers
/// with about half the operations.
#[inline(always)]
fn add_position_derivative_whole_chord(
    g: &GaussPointLoad,
    c: &ChordGeometry,
    out: &mut SMatrix<f64, 6, 6>,
) {
    let (w, wg, n, fl, pl) = (g.w, g.wg, g.n, g.fluid, g.load);
    let f = pl.force_n_per_m;
    let d_t = pl.d_force_d_tangent * c.p * (1.0 / c.length);
    // A uniform fluid (still water, a uniform current, the cached waves) has no gradients:
    // their terms are exact zeros and are left out (the same numbers); a source without
    // gradients anywhere is not even tested.
    let velocity_gradient = g.fluid_gradients && fl.velocity_gradient != Matrix3::zeros();
    let acceleration_gradient = g.fluid_gradients && fl.acceleration_gradient != Matrix3::zeros();
    if !velocity_gradient && !acceleration_gradient {
        // Then node 1's block is exactly minus node 2's (σ₁ = −σ₂ = −1 only flips the signs
        // of dw and df), so each is formed once: the same numbers with half the operations.
        let dw = w * (c.span * c.t);
        for (a, &n_a) in n.iter().enumerate() {
            let blk_val = n_a * f * dw.transpose() + wg * n_a * d_t;
            let mut blk = out.fixed_view_mut::<3, 3>(3 * a, 3);
            blk += blk_val;
            let mut blk = out.fixed_view_mut::<3, 3>(3 * a, 0);
            blk -= blk_val;
        }
        return;
    }
    for b in 0..2 {
        let dw = w * (c.span * SIGMA[b] * c.t);
        let mut df = SIGMA[b] * d_t;
        if velocity_gradient {
            df += pl.d_force_d_relative_velocity * (fl.velocity_gradient * n[b]);
        }
        if acceleration_gradient {
            df += pl.d_force_d_fluid_acceleration * (fl.acceleration_gradient * n[b]);
        }
        for (a, &n_a) in n.iter().enumerate() {
            let blk_val = n_a * f * dw.transpose() + wg * n_a * df;
            let mut blk = out.fixed_view_mut::<3, 3>(3 * a, 3 * b);
            blk += blk_val;
        }
    }
}

/// Added-mass matrix ρ·Ca·A·L·∫_{ξ₀}^{ξ₁} N_a·N_b dξ·P (consistent) or its lumped form, kg.
pub fn added_mass_matrix(
    section: &MorisonSection,
    length_m: f64,
    normal_projector: &Matrix3<f64>,
    wet_interval: [f64; 2],
    form: MassMatrixForm,
) -> SMatrix<f64, 6, 6> {
    let [a, b] = wet_interval;
    let (a2, b2, a3, b3) = (a * a, b * b, a * a * a, b * b * b);
    let i11 = ((1.0 - a).powi(3) - (1.0 - b).powi(3)) / 3.0;
    let i22 = (b3 - a3) / 3.0;
    let i12 = 0.5 * (b2 - a2) - (b3 - a3) / 3.0;
    let ints = match form {
        MassMatrixForm::Consistent => [[i11, i12], [i12, i22]],
        MassMatrixForm::Lumped => [[i11 + i12, 0.0], [0.0, i12 + i22]],
    };
    let scale = section.added_mass_per_m * length_m;
    let mut m = SMatrix::<f64, 6, 6>::zeros();
    for (r, row) in ints.iter().enumerate() {
        for (c, integral) in row.iter().enumerate() {
            m.fixed_view_mut::<3, 3>(3 * r, 3 * c)
                .copy_from(&(scale * integral * normal_projector));
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loads::hydro::{DirectFluid, SeaState};

    /// A residual-only evaluation into a buffer that holds another element's load gives the
    /// force, wet part and added mass of a tangent evaluation into a clean buffer, bit for bit.
    #[test]
    fn a_residual_into_a_used_buffer_is_the_tangents_force() {
        let sea = SeaState::still_water(100.0);
        let fluid = DirectFluid::new(&sea, 0.0);
        let section = MorisonSection::new(&Default::default(), 0.3, 1025.0);
        let options = LoadOptions::default();
        let moving = |x1: Vector3<f64>, x2: Vector3<f64>| ChordMotion {
            position_m: [x1, x2],
            velocity_m_per_s: [Vector3::new(0.4, -0.2, 0.1), Vector3::new(-0.3, 0.5, 0.2)],
        };
        let used = moving(Vector3::new(0.0, 0.0, -9.0), Vector3::new(1.0, 0.5, -7.0));
        for chord in [
            moving(Vector3::new(0.0, 0.0, -5.0), Vector3::new(2.0, 0.1, -4.0)),
            moving(Vector3::new(0.0, 0.0, -1.0), Vector3::new(1.0, 0.0, 2.0)),
            moving(Vector3::new(0.0, 0.0, 1.0), Vector3::new(1.0, 0.0, 2.0)),
        ] {
            let mut buffer = ElementHydroLoad::zero();
            element_load_into(
                &section,
                &used,
                &fluid,
                &options,
                Want::Tangent,
                &mut buffer,
            );
            element_load_into(
                &section,
                &chord,
                &fluid,
                &options,
                Want::Residual,
                &mut buffer,
            );
            let tangent = element_load(&section, &chord, &fluid, &options);
            let bits = |h: &ElementHydroLoad| {
                let values = h
                    .force_n
                    .iter()
                    .chain(&h.added_mass_kg)
                    .chain(&h.wet_interval);
                let mut v: Vec<u64> = values.map(|x| x.to_bits()).collect();
                v.push(h.wet_length_m.to_bits());
                v
            };
            assert_eq!(bits(&buffer), bits(&tangent));
        }
    }
}
