//! What an iterate measures: its largest out-of-balance force and moment (free DOFs and
//! support reactions), their tolerances, the round-off floor ratio, the scaled residual norm
//! of the line search and the largest corrections.

use super::{LoadScale, NewtonSettings, DOF_PER_NODE, FLOOR_FACTOR};
use crate::fem::assembly::Assembly;

/// Largest residual components (force, moment) over the free DOFs (`[0]`, a non-finite
/// component counting as infinite) and over the held DOFs (`[1]`, the support reactions),
/// in one pass.
pub(super) fn residual_maxima(r: &[f64], constrained: &[bool]) -> [(f64, f64); 2] {
    // Lane-wise maxima over the nodes (the order of a maximum does not matter), each DOF
    // into the free or the held lanes (the other gets 0, which changes no maximum ≥ 0).
    let mut free = [0.0f64; DOF_PER_NODE];
    let mut held = [0.0f64; DOF_PER_NODE];
    let mut add = |k: usize, v: f64, c: bool| {
        let a = if v.is_finite() {
            v.abs()
        } else {
            f64::INFINITY
        };
        free[k] = free[k].max(if c { 0.0 } else { a });
        held[k] = held[k].max(if c { a } else { 0.0 });
    };
    for_each_dof(r, constrained, &mut add);
    let split = |m: [f64; DOF_PER_NODE]| (m[0].max(m[1]).max(m[2]), m[3].max(m[4]).max(m[5]));
    [split(free), split(held)]
}

/// The out-of-balance tolerances (force N, moment N·m) of the current assembly: with an
/// absolute override `tolerance + relative × element force scale` (the criterion before
/// the scale-aware default); by default `relative × F` with the load scale
/// `F = max(applied loads, support reactions, largest element nodal force)` and
/// `relative × max(F·l̄, largest element moment)` for moments (l̄ the mean element length:
/// a force error f over an element does work like a moment error f·l̄). `reactions`: the
/// largest support reaction components ([`residual_maxima`]).
pub(super) fn tolerances(
    s: &NewtonSettings,
    a: &Assembly,
    (rf, rm): (f64, f64),
    load: LoadScale,
) -> (f64, f64) {
    let scale_f = load.force_n.max(rf).max(a.force_scale_n);
    let scale_m = (scale_f * load.length_m).max(rm).max(a.moment_scale_nm);
    let tf = match s.force_tolerance_n {
        Some(t) => t + s.relative_tolerance * a.force_scale_n,
        None => s.relative_tolerance * scale_f,
    };
    let tm = match s.moment_tolerance_nm {
        Some(t) => t + s.relative_tolerance * a.moment_scale_nm,
        None => s.relative_tolerance * scale_m,
    };
    (tf, tm)
}

/// What the iterations read of one assembly: the largest free out-of-balance (force N,
/// moment N·m), its tolerances and the scaled residual norm, from one pass for the maxima
/// and one for the norm.
#[derive(Debug, Clone, Copy)]
pub(super) struct Measure {
    pub(super) residual: (f64, f64),
    pub(super) tolerance: (f64, f64),
    pub(super) merit: f64,
}

impl Measure {
    fn of(a: &Assembly, constrained: &[bool], s: &NewtonSettings, load: LoadScale) -> Self {
        let [free, held] = residual_maxima(&a.residual, constrained);
        let tolerance = tolerances(s, a, held, load);
        Measure {
            residual: free,
            tolerance,
            merit: scaled_norm(&a.residual, constrained, tolerance),
        }
    }
}

/// Largest ratio over the free DOFs of the out-of-balance to its tolerance raised to the
/// round-off floor: ≤ 1 means every DOF is within tolerance or at its floor.
pub(super) fn floor_ratio(r: &[f64], floor: &[f64], constrained: &[bool], tf: f64, tm: f64) -> f64 {
    let mut worst = 0.0f64;
    for (i, ((&v, &f), &c)) in r.iter().zip(floor).zip(constrained).enumerate() {
        if !c {
            let t = if i % 6 < 3 { tf } else { tm };
            worst = worst.max(v.abs() / t.max(FLOOR_FACTOR * f));
        }
    }
    worst
}

/// Largest ratio over the free DOFs of the out-of-balance to its round-off floor.
pub(super) fn ratio_to_floor(r: &[f64], floor: &[f64], constrained: &[bool]) -> f64 {
    r.iter()
        .zip(floor)
        .zip(constrained)
        .filter(|(_, &c)| !c)
        .fold(0.0f64, |m, ((v, f), _)| {
            m.max(v.abs() / f.max(f64::MIN_POSITIVE))
        })
}

/// The scaled residual norm of the line search, `√Σ (r_i / tol_i)²` over the free DOFs, with
/// the tolerances `(tf, tm)` of forces and moments (infinite when the sum overflows).
pub(super) fn scaled_norm(r: &[f64], constrained: &[bool], (tf, tm): (f64, f64)) -> f64 {
    // The tolerances' reciprocals, taken once (a division per DOF was most of this pass).
    let (inv_tf, inv_tm) = (1.0 / tf.max(1e-30), 1.0 / tm.max(1e-30));
    let inverse_tolerance = [inv_tf, inv_tf, inv_tf, inv_tm, inv_tm, inv_tm];
    let mut sum = 0.0;
    // In DOF order (a sum's order matters); a held DOF adds 0 (sum ≥ 0 is unchanged).
    let mut add = |k: usize, v: f64, c: bool| {
        let term = (v * inverse_tolerance[k]).powi(2);
        sum += if c { 0.0 } else { term };
    };
    for_each_dof(r, constrained, &mut add);
    if sum.is_finite() {
        sum.sqrt()
    } else {
        f64::INFINITY
    }
}

/// Calls `f(k, rᵢ, heldᵢ)` for every DOF i in order, k = i mod 6 its component (node by
/// node: no division per DOF).
#[inline(always)]
pub(super) fn for_each_dof(r: &[f64], constrained: &[bool], f: &mut impl FnMut(usize, f64, bool)) {
    let (rn, cn) = (
        r.chunks_exact(DOF_PER_NODE),
        constrained.chunks_exact(DOF_PER_NODE),
    );
    let (rr, cr) = (rn.remainder(), cn.remainder());
    for (node, c) in rn.zip(cn) {
        for k in 0..DOF_PER_NODE {
            f(k, node[k], c[k]);
        }
    }
    for (k, (&v, &c)) in rr.iter().zip(cr).enumerate() {
        f(k, v, c);
    }
}

/// The scaled residual norm of the line search: `√Σ (r_i / tol_i)²` over the free DOFs,
/// with the tolerances of [`tolerances`] at that assembly.
pub(super) struct Merit<'s> {
    pub(super) constrained: &'s [bool],
    pub(super) settings: &'s NewtonSettings,
    pub(super) load: LoadScale,
}

impl Merit<'_> {
    pub(super) fn of(&self, a: &Assembly) -> f64 {
        self.measure(a).merit
    }

    /// The maxima, tolerances and merit of `a`.
    pub(super) fn measure(&self, a: &Assembly) -> Measure {
        Measure::of(a, self.constrained, self.settings, self.load)
    }
}

/// Largest translation and rotation of the correction `alpha·delta`.
pub(super) fn correction_maxima(delta: &[f64], alpha: f64) -> (f64, f64) {
    // Lane-wise over the nodes (the order of a maximum does not matter).
    let mut lanes = [0.0f64; DOF_PER_NODE];
    let nodes = delta.chunks_exact(DOF_PER_NODE);
    for (k, d) in nodes.remainder().iter().enumerate() {
        lanes[k] = lanes[k].max((alpha * d).abs());
    }
    for node in nodes {
        for k in 0..DOF_PER_NODE {
            lanes[k] = lanes[k].max((alpha * node[k]).abs());
        }
    }
    (
        lanes[0].max(lanes[1]).max(lanes[2]),
        lanes[3].max(lanes[4]).max(lanes[5]),
    )
}
