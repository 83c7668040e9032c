//! The Morison load of an element integrated in pieces split at given heights: the break
//! points of a piecewise-linear current profile, where the drag per length has a kink that a
//! Gauss rule over the whole element would smear.
//!
//! Each piece [a, b] of the chord (ξ ∈ [0, 1]) is integrated by
//! [`element_load()`](super::element_load::element_load) as a chord of its own, its node
//! positions and velocities interpolated linearly from the element's, its fluid read from the
//! element's source at ξ = a + (b − a)·ξ' ([`SubChordFluid`]). The piece's nodal loads go back
//! to the element's nodes by the linear shape functions at the piece ends:
//! F = T·F_piece, ∂F/∂x = T·(∂F_piece/∂x_piece)·Tᵀ (the same for velocities and the added
//! mass), with T = [[(1−a)·I, (1−b)·I], [a·I, b·I]]. The split points are held fixed in the
//! derivatives: the sum of the pieces does not depend on where they are, so this is exact up
//! to the quadrature error.

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::chord_fluid::{ChordFluid, ChordPointFluid, ChordSurface};
use super::element_load::{
    element_load, element_load_into, ChordMotion, ElementHydroLoad, LoadOptions,
};
use super::morison::MorisonSection;
use crate::fem::evaluation::Want;

/// The part [a, b] of an element's fluid source, re-parametrised by ξ' ∈ [0, 1].
#[derive(Clone, Copy, Debug)]
struct SubChordFluid<'f, F: ChordFluid + ?Sized> {
    inner: &'f F,
    a: f64,
    b: f64,
}

impl<'f, F: ChordFluid + ?Sized> SubChordFluid<'f, F> {
    /// The part from ξ = `a` to ξ = `b` of `inner`.
    pub fn new(inner: &'f F, a: f64, b: f64) -> Self {
        SubChordFluid { inner, a, b }
    }

    fn map(&self, xi: f64) -> f64 {
        self.a + (self.b - self.a) * xi
    }
}

impl<F: ChordFluid + ?Sized> ChordFluid for SubChordFluid<'_, F> {
    fn surface(&self, xi: f64, x: &Vector3<f64>) -> ChordSurface {
        let s = self.inner.surface(self.map(xi), x);
        ChordSurface {
            d_elevation_d_xi: (self.b - self.a) * s.d_elevation_d_xi,
            ..s
        }
    }

    fn kinematics(&self, xi: f64, x: &Vector3<f64>, gradients: bool) -> ChordPointFluid {
        let k = self.inner.kinematics(self.map(xi), x, gradients);
        let span = self.b - self.a;
        ChordPointFluid {
            d_velocity_d_xi: span * k.d_velocity_d_xi,
            d_acceleration_d_xi: span * k.d_acceleration_d_xi,
            ..k
        }
    }

    fn may_have_gradients(&self) -> bool {
        self.inner.may_have_gradients()
    }
}

/// Parameters ξ ∈ (0, 1), increasing, where the chord from height `z1` to `z2` crosses one
/// of `break_heights_m` (sorted ascending), calling `f` on each.
fn for_each_cut(break_heights_m: &[f64], z1: f64, z2: f64, mut f: impl FnMut(f64)) {
    let (lo, hi) = (z1.min(z2), z1.max(z2));
    let dz = z2 - z1;
    let first = break_heights_m.partition_point(|&z| z <= lo);
    let last = break_heights_m.partition_point(|&z| z < hi);
    if first >= last {
        return;
    }
    let inside = &break_heights_m[first..last];
    let mut emit = |z: f64| {
        let xi = (z - z1) / dz;
        if xi > 1e-9 && xi < 1.0 - 1e-9 {
            f(xi);
        }
    };
    if dz > 0.0 {
        inside.iter().for_each(|&z| emit(z));
    } else {
        inside.iter().rev().for_each(|&z| emit(z));
    }
}

/// `T·m·Tᵀ` for the piece [a, b] (see the module documentation).
fn map_matrix(m: &SMatrix<f64, 6, 6>, a: f64, b: f64) -> SMatrix<f64, 6, 6> {
    let t = [[1.0 - a, 1.0 - b], [a, b]];
    let mut out = SMatrix::<f64, 6, 6>::zeros();
    for i in 0..2 {
        for j in 0..2 {
            let mut blk = Matrix3::zeros();
            for p in 0..2 {
                for q in 0..2 {
                    let c = t[i][p] * t[j][q];
                    if c != 0.0 {
                        blk += c * m.fixed_view::<3, 3>(3 * p, 3 * q);
                    }
                }
            }
            out.fixed_view_mut::<3, 3>(3 * i, 3 * j).copy_from(&blk);
        }
    }
    out
}

/// Add the piece [a, b]'s load `piece` to the element's `total`.
fn add_piece(total: &mut ElementHydroLoad, piece: &ElementHydroLoad, a: f64, b: f64) {
    let t = [[1.0 - a, 1.0 - b], [a, b]];
    for (i, row) in t.iter().enumerate() {
        let f =
            row[0] * piece.force_n.fixed_rows::<3>(0) + row[1] * piece.force_n.fixed_rows::<3>(3);
        let mut seg = total.force_n.fixed_rows_mut::<3>(3 * i);
        seg += f;
    }
    total.d_force_d_x += map_matrix(&piece.d_force_d_x, a, b);
    total.d_force_d_v += map_matrix(&piece.d_force_d_v, a, b);
    total.added_mass_kg += map_matrix(&piece.added_mass_kg, a, b);
    if piece.wet_length_m > 0.0 {
        let [p0, p1] = piece.wet_interval;
        let (w0, w1) = (a + (b - a) * p0, a + (b - a) * p1);
        if total.wet_length_m == 0.0 {
            total.wet_interval = [w0, w1];
        } else {
            total.wet_interval = [total.wet_interval[0].min(w0), total.wet_interval[1].max(w1)];
        }
        total.wet_length_m += piece.wet_length_m;
    }
}

/// The load of the piece [a, b] of the element `chord`, on the piece's own two nodes.
fn piece_load<F: ChordFluid + ?Sized>(
    section: &MorisonSection,
    chord: &ChordMotion,
    fluid: &F,
    options: &LoadOptions,
    a: f64,
    b: f64,
) -> ElementHydroLoad {
    let [x1, x2] = chord.position_m;
    let [v1, v2] = chord.velocity_m_per_s;
    let (d, dv) = (x2 - x1, v2 - v1);
    let piece_chord = ChordMotion {
        position_m: [x1 + a * d, x1 + b * d],
        velocity_m_per_s: [v1 + a * dv, v1 + b * dv],
    };
    element_load(
        section,
        &piece_chord,
        &SubChordFluid::new(fluid, a, b),
        options,
    )
}

/// The Morison load on the element `chord` (see
/// [`element_load()`](super::element_load::element_load)), integrated separately on the
/// pieces between the heights `break_heights_m` (sorted ascending) that the chord crosses.
/// Without a crossing this is `element_load` itself.
pub fn piecewise_element_load<F: ChordFluid + ?Sized>(
    section: &MorisonSection,
    chord: &ChordMotion,
    fluid: &F,
    options: &LoadOptions,
    break_heights_m: &[f64],
) -> ElementHydroLoad {
    let (z1, z2) = (chord.position_m[0].z, chord.position_m[1].z);
    let mut cuts = false;
    for_each_cut(break_heights_m, z1, z2, |_| cuts = true);
    if !cuts {
        return element_load(section, chord, fluid, options);
    }
    let mut total = ElementHydroLoad::zero();
    let mut start = None::<f64>;
    for_each_cut(break_heights_m, z1, z2, |xi| {
        let a = start.unwrap_or(0.0);
        add_piece(
            &mut total,
            &piece_load(section, chord, fluid, options, a, xi),
            a,
            xi,
        );
        start = Some(xi);
    });
    match start {
        None => element_load(section, chord, fluid, options),
        Some(a) => {
            add_piece(
                &mut total,
                &piece_load(section, chord, fluid, options, a, 1.0),
                a,
                1.0,
            );
            total
        }
    }
}

/// [`piecewise_element_load`] written into `out`: an element in one piece (no break point
/// crossed, the usual case) is integrated straight into `out`, nothing zeroed, summed or
/// moved.
pub(crate) fn piecewise_element_load_into<F: ChordFluid + ?Sized>(
    section: &MorisonSection,
    chord: &ChordMotion,
    fluid: &F,
    options: &LoadOptions,
    break_heights_m: &[f64],
    want: Want,
    out: &mut ElementHydroLoad,
) {
    let (z1, z2) = (chord.position_m[0].z, chord.position_m[1].z);
    let mut cuts = false;
    for_each_cut(break_heights_m, z1, z2, |_| cuts = true);
    if cuts {
        *out = piecewise_element_load(section, chord, fluid, options, break_heights_m);
    } else {
        element_load_into(section, chord, fluid, options, want, out);
    }
}
