//! The hysteretic bending law of a tension family: one Iwan law whose element stiffnesses
//! follow the element's current effective tension.
//!
//! # Scheme
//! A bending table gives backbones f_c(κ) at a few effective tensions T_c (same pressures).
//! Every backbone is resampled on the union of all their curvature samples
//! ([`union_curvature_grid`]); on that common grid each case is an Iwan law with the **same**
//! slip curvatures κ_j and its own stiffnesses k_j(T_c) and elastic spring S(T_c)
//! (`iwan.rs`). At a tension T between two cases T_c ≤ T ≤ T_{c+1}, with
//! w = w(u) of u = (T − T_c)/(T_{c+1} − T_c) ([`blended_weight`]: linear in u but for the
//! rounded 10 % at each end, so that w is C¹ in T and the free energy's ∂Ψ/∂T is continuous),
//! each stiffness is interpolated as k_j(T) = (1 − w)·k_j(T_c) + w·k_j(T_{c+1}), and likewise
//! S(T); outside the tabulated range the nearest case is used (w clamped to 0 or 1, no
//! extrapolation).
//!
//! Consequences:
//! - The backbone at T is exactly (1 − w)·f_c + w·f_{c+1}, since an Iwan backbone is linear in
//!   its stiffnesses; at a tabulated tension the law is exactly that case's [`IwanLaw`].
//! - The state is the plastic curvature of each element, in curvature space, and the slip
//!   surfaces |κ − κp_j| ≤ κ_j do not depend on T. A change of tension therefore changes the
//!   moment (through k_j(T)) but can never put an element outside its slip circle: no
//!   spurious instantaneous slip, no energy dissipated by a tension change alone, no
//!   ratcheting of a pipe cycled in tension at constant curvature.
//! - Dissipation is Σ_j k_j(T)·κ_j·|Δκp_j| at the current tension.
//! - The cost per integration point is that of one Iwan law on the union grid; the state is
//!   shared by all tensions, so a tension crossing from one bracket to the next needs nothing.
//!   [`TensionFamilyLaw::respond_with_tension_terms`] cuts it further: the sliders that a
//!   small curvature change cannot make slip are summed once per tension case and added in
//!   O(1) (the stuck tail, `stuck_tail` module).
//!
//! # Use in a global analysis
//! Keep one [`IwanState`] per integration point (committed and trial); the state carries no
//! tension. At each Newton iteration call [`TensionFamilyLaw::respond`] with the element's
//! current effective tension; for a fully consistent tangent of the coupled problem add
//! ∂M/∂T·∂T/∂(axial strain) from [`TensionFamilyLaw::moment_tension_derivative`].
//! [`TensionFamilyLaw::respond_with_tension_terms`] gives the response, the stored energy's
//! tension derivatives and ∂M/∂T in one pass over the sliders, the same bit for bit.
//!
//! # Rejected alternatives
//! - *Tension-dependent slip curvatures* (interpolating the normalised backbone so that the
//!   kink moves from κ_cr(T_c) to κ_cr(T_{c+1})): a slip circle that shrinks while the tension
//!   drops would leave stuck elements outside it, forcing an instantaneous return (slip and
//!   dissipation at constant curvature, and a tangent with ∂/∂T terms of the return itself).
//! - *Interpolating the moments of two independent Iwan models* (one per bracketing case, each
//!   with its own state): for a fixed bracket it gives the same moment, but it needs a state
//!   per tabulated case at every integration point (the bracket changes as the tension varies,
//!   and a model switched in must know its history), i.e. more memory and work for no gain.
//! - The price of the chosen scheme: between two cases the interpolated backbone has the kinks
//!   of both (e.g. two bilinear cases give a trilinear curve) rather than one kink at an
//!   intermediate critical curvature. Tabulate enough tensions to cover the range of interest.
//!
//! [`union_curvature_grid`]: crate::bending_table::union_curvature_grid
//! [`IwanLaw`]: super::IwanLaw

mod fused;

pub use fused::TensionTermsResponse;

use super::backbone_family::BackboneFamily;
use super::iwan::{respond_with, slip_length, slope_drops, IwanState};
use super::response::BendingResponse;
use super::stuck_tail;
use crate::bending_table::{union_curvature_grid, Backbone, BendingTable};

/// Why a tension family could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TensionFamilyError {
    /// No cases were given.
    #[error("a tension family needs at least one (tension, backbone) case")]
    Empty,
    /// A tension is NaN or infinite.
    #[error("case {index}: effective tension {tension_n} N is not finite")]
    NonFiniteTension {
        /// Index of the case as given.
        index: usize,
        /// The offending tension, N.
        tension_n: f64,
    },
    /// Two cases have the same tension.
    #[error("two cases have the same effective tension {tension_n} N")]
    RepeatedTension {
        /// The repeated tension, N.
        tension_n: f64,
    },
    /// A backbone has fewer than two points or mismatched lengths.
    #[error("case {index}: the backbone needs at least 2 points and equal-length columns")]
    BadBackbone {
        /// Index of the case as given.
        index: usize,
    },
}

/// Tension-interpolated Iwan law (see the module doc for the scheme).
#[derive(Debug, Clone, PartialEq)]
pub struct TensionFamilyLaw {
    /// Effective tension of each case, N, strictly increasing.
    tensions_n: Vec<f64>,
    /// Slip curvature κ_j of each element (interior points of the union grid), 1/m.
    slip_curvature_per_m: Vec<f64>,
    /// k_j of each case: `element_stiffness_nm2[c * elements + j]`, N·m².
    element_stiffness_nm2: Vec<f64>,
    /// Elastic-spring stiffness of each case, N·m².
    elastic_stiffness_nm2: Vec<f64>,
    /// The least margin wanted of a stuck tail ([`TAIL_MARGIN_FRACTION`] of the smallest slip
    /// curvature), 1/m.
    wanted_tail_margin_per_m: f64,
}

/// The least margin of a stuck tail (`stuck_tail` module), as a fraction of the smallest slip
/// curvature: the sliders closer than that to their slip circle are returned one by one at
/// every evaluation; those farther are summed, and stay so until the curvature has moved by
/// the margin. Measured on the touchdown and free-hang risers (BENCHMARKS.md, session 9).
pub const TAIL_MARGIN_FRACTION: f64 = 0.1;

/// Where an effective tension falls among the tabulated ones: the lower and upper case and
/// the weight `w` of the upper one (`lo == hi`, `w = 0` outside the range or with one case).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensionBracket {
    pub lo: usize,
    pub hi: usize,
    pub w: f64,
}

impl TensionBracket {
    /// The bracket of `tension_n` in the increasing `tensions_n` (non-empty). A NaN tension
    /// gives `w = NaN`, so that the response is NaN rather than a silent fallback.
    #[inline]
    pub fn locate(tensions_n: &[f64], tension_n: f64) -> Self {
        let last = tensions_n.len() - 1;
        if tension_n.is_nan() {
            return TensionBracket {
                lo: 0,
                hi: last,
                w: f64::NAN,
            };
        }
        if tension_n <= tensions_n[0] {
            return TensionBracket {
                lo: 0,
                hi: 0,
                w: 0.0,
            };
        }
        if tension_n >= tensions_n[last] {
            return TensionBracket {
                lo: last,
                hi: last,
                w: 0.0,
            };
        }
        let hi = tensions_n.partition_point(|&x| x <= tension_n);
        let lo = hi - 1;
        TensionBracket {
            lo,
            hi,
            w: (tension_n - tensions_n[lo]) / (tensions_n[hi] - tensions_n[lo]),
        }
    }

    /// `(1 − w)·a + w·b`.
    #[inline]
    pub fn mix(&self, a: f64, b: f64) -> f64 {
        (1.0 - self.w) * a + self.w * b
    }

    /// The bracket of `tension_n` with the C¹ weight of the bending laws, `w =`
    /// [`blended_weight`]`(u)`, u = (T − T_lo)/(T_hi − T_lo), and the weight's derivatives
    /// `(dw/dT, d²w/dT²)` (zero outside the tabulated range, NaN for a NaN tension).
    #[inline]
    pub fn locate_blended(tensions_n: &[f64], tension_n: f64) -> (Self, f64, f64) {
        let b = Self::locate(tensions_n, tension_n);
        if b.w.is_nan() {
            return (b, f64::NAN, f64::NAN);
        }
        if b.lo == b.hi {
            return (b, 0.0, 0.0);
        }
        let dt = tensions_n[b.hi] - tensions_n[b.lo];
        let (w, dw, d2w) = blended_weight(b.w);
        (TensionBracket { w, ..b }, dw / dt, d2w / (dt * dt))
    }
}

/// Width of each rounded end of the bending laws' tension weight, as a fraction of the bracket.
pub const TENSION_BLEND_FRACTION: f64 = 0.1;

/// The weight of the upper case of a bracket at u ∈ [0, 1] (the fraction of the bracket),
/// with its derivatives `(w, dw/du, d²w/du²)`: linear in the middle, `(u − δ/2)/(1 − δ)`, and
/// rounded by a parabola over δ = [`TENSION_BLEND_FRACTION`] at each end, `u²/(2δ(1 − δ))`
/// and its mirror, so that w is C¹ with `dw/du = 0` at the tabulated tensions. It equals the
/// linear weight at u = 0, ½ and 1 and differs from it by at most δ(1 − 2δ)/(2(1 − δ)) =
/// 0.044 (at u = δ and 1 − δ). Why: with a free energy Ψ_b(T, κ) the axial
/// force carries EA·∂Ψ_b/∂T (issue 12 §3); with the linear weight ∂Ψ_b/∂T jumps at every
/// tabulated tension and at the ends of the range (where the nearest case is used), and a
/// line at T ≈ T_min (laid on the seabed, the lowest tabulated tension 0) cannot reach
/// equilibrium: the seed hysteretic free hang stalled at a 4.2 N out-of-balance flipping
/// between the two sides of T = 0. The C¹ weight makes the axial force continuous.
#[inline]
pub fn blended_weight(u: f64) -> (f64, f64, f64) {
    let d = TENSION_BLEND_FRACTION;
    let c = 1.0 / (1.0 - d);
    if u <= 0.0 {
        (0.0, 0.0, 0.0)
    } else if u < d {
        (u * u * c / (2.0 * d), u * c / d, c / d)
    } else if u <= 1.0 - d {
        ((u - 0.5 * d) * c, c, 0.0)
    } else if u < 1.0 {
        let v = 1.0 - u;
        (1.0 - v * v * c / (2.0 * d), v * c / d, -c / d)
    } else {
        (1.0, 0.0, 0.0)
    }
}

/// The tension derivatives of the stored bending energy per unit length Ψ_b(T, κ, κp) at a
/// trial state (see [`TensionFamilyLaw::energy_tension_derivative`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyTensionDerivatives {
    /// ∂Ψ_b/∂T (J/m per N).
    pub dpsi_dt: f64,
    /// ∂²Ψ_b/∂T² (J/m per N²).
    pub d2psi_dt2: f64,
    /// ∂(∂Ψ_b/∂T)/∂κ along the trial response (J/m per N per 1/m), the mirror of ∂M/∂T.
    pub d2psi_dt_dkappa: [f64; 2],
}

impl EnergyTensionDerivatives {
    /// All zero (laws without tension dependence).
    pub const ZERO: Self = EnergyTensionDerivatives {
        dpsi_dt: 0.0,
        d2psi_dt2: 0.0,
        d2psi_dt_dkappa: [0.0; 2],
    };
    /// All NaN (a NaN tension).
    pub const NAN: Self = EnergyTensionDerivatives {
        dpsi_dt: f64::NAN,
        d2psi_dt2: f64::NAN,
        d2psi_dt_dkappa: [f64::NAN; 2],
    };
}

impl TensionFamilyLaw {
    /// Build from (effective tension N, backbone) cases, in any order. The backbones must be
    /// valid (as checked on loading a bending table); the cases are checked as a family by
    /// [`BackboneFamily::from_cases`].
    pub fn from_cases<'a>(
        cases: impl IntoIterator<Item = (f64, &'a Backbone)>,
    ) -> Result<Self, TensionFamilyError> {
        let family =
            BackboneFamily::from_cases(cases.into_iter().map(|(t, b)| (t, b.clone())).collect())?;
        Ok(Self::from_family(&family))
    }

    /// The Iwan law of a validated family: each case's backbone resampled on the union of the
    /// curvature grids and decomposed into slip elements (one set of slip curvatures, a
    /// stiffness per case and element).
    pub fn from_family(family: &BackboneFamily) -> Self {
        let cases: Vec<(f64, &Backbone)> = family
            .tensions_n()
            .iter()
            .copied()
            .zip(family.backbones())
            .collect();
        let grid = union_curvature_grid(cases.iter().map(|c| c.1));
        let mut slip = Vec::new();
        let mut stiff = Vec::with_capacity(cases.len() * grid.len());
        let mut elastic = Vec::with_capacity(cases.len());
        for (i, &(_, b)) in cases.iter().enumerate() {
            let (curv, k, s_last) = slope_drops(&b.resampled(&grid));
            if i == 0 {
                slip = curv;
            }
            stiff.extend(k);
            elastic.push(s_last);
        }
        // Drop the elements that have no stiffness in any case.
        let n = slip.len();
        let keep: Vec<usize> = (0..n)
            .filter(|&j| (0..cases.len()).any(|c| stiff[c * n + j] != 0.0))
            .collect();
        let element_stiffness_nm2 = (0..cases.len())
            .flat_map(|c| keep.iter().map(move |&j| (c, j)))
            .map(|(c, j)| stiff[c * n + j])
            .collect();
        let slip_curvature_per_m: Vec<f64> = keep.iter().map(|&j| slip[j]).collect();
        let smallest_slip = slip_curvature_per_m
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        TensionFamilyLaw {
            tensions_n: cases.iter().map(|c| c.0).collect(),
            slip_curvature_per_m,
            element_stiffness_nm2,
            elastic_stiffness_nm2: elastic,
            wanted_tail_margin_per_m: TAIL_MARGIN_FRACTION * smallest_slip,
        }
    }

    /// Build from the cases `family` (indices into `table.cases`, e.g. one entry of
    /// [`BendingTable::tension_families`]).
    pub fn from_table_family(
        table: &BendingTable,
        family: &[usize],
    ) -> Result<Self, TensionFamilyError> {
        Self::from_cases(family.iter().map(|&i| {
            let c = &table.cases[i];
            (c.effective_tension_n, &c.backbone)
        }))
    }

    /// Tabulated effective tensions, N, increasing.
    pub fn tensions_n(&self) -> &[f64] {
        &self.tensions_n
    }

    /// Number of slider elements (shared by every tension).
    pub fn element_count(&self) -> usize {
        self.slip_curvature_per_m.len()
    }

    /// The least margin wanted of a stuck tail, 1/m ([`TAIL_MARGIN_FRACTION`]).
    pub(crate) fn wanted_tail_margin_per_m(&self) -> f64 {
        self.wanted_tail_margin_per_m
    }

    /// Slip curvature κ_j of each element, 1/m (independent of tension).
    pub fn slip_curvatures_per_m(&self) -> &[f64] {
        &self.slip_curvature_per_m
    }

    /// The virgin state (no slip anywhere).
    pub fn initial_state(&self) -> IwanState {
        IwanState::virgin(self.element_count())
    }

    fn bracket(&self, tension_n: f64) -> TensionBracket {
        self.blended(tension_n).0
    }

    /// The bracket with the C¹ weight and its derivatives in T
    /// ([`TensionBracket::locate_blended`]).
    fn blended(&self, tension_n: f64) -> (TensionBracket, f64, f64) {
        TensionBracket::locate_blended(&self.tensions_n, tension_n)
    }

    /// The stiffness rows k_j(T_lo) and k_j(T_hi) of the bracket's two cases, N·m², each
    /// `element_count()` long (cut once per call, so that the slider loops zip them without an
    /// index or bounds check per element).
    #[inline]
    fn stiffness_rows(&self, b: TensionBracket) -> (&[f64], &[f64]) {
        let n = self.element_count();
        let row = |c: usize| &self.element_stiffness_nm2[c * n..(c + 1) * n];
        (row(b.lo), row(b.hi))
    }

    /// k_j(T) = (1 − w)·k_j(T_lo) + w·k_j(T_hi) of each element, in element order.
    #[inline]
    fn element_stiffnesses(&self, b: TensionBracket) -> impl Iterator<Item = f64> + '_ {
        let (lo, hi) = self.stiffness_rows(b);
        lo.iter().zip(hi).map(move |(&l, &h)| b.mix(l, h))
    }

    /// Δk_j = k_j(T_hi) − k_j(T_lo) of each element, in element order.
    #[inline]
    fn stiffness_differences(&self, b: TensionBracket) -> impl Iterator<Item = f64> + '_ {
        let (lo, hi) = self.stiffness_rows(b);
        lo.iter().zip(hi).map(|(&l, &h)| h - l)
    }

    #[inline]
    fn elastic_stiffness(&self, b: TensionBracket) -> f64 {
        b.mix(
            self.elastic_stiffness_nm2[b.lo],
            self.elastic_stiffness_nm2[b.hi],
        )
    }

    /// Stiffness k_j(T) of each element at effective tension `tension_n`, N·m² (allocates;
    /// for reports and tests).
    pub fn element_stiffnesses_nm2(&self, tension_n: f64) -> Vec<f64> {
        self.element_stiffnesses(self.bracket(tension_n)).collect()
    }

    /// Initial (all-stick) bending stiffness at effective tension `tension_n`, N·m².
    pub fn initial_stiffness_nm2(&self, tension_n: f64) -> f64 {
        let b = self.bracket(tension_n);
        self.elastic_stiffness(b) + self.element_stiffnesses(b).sum::<f64>()
    }

    /// Trial response at curvature vector `curvature` (1/m) and effective tension `tension_n`
    /// (N) from the `committed` state; writes the trial state into `trial` (no allocation once
    /// it has the right size). The tangent ∂M/∂κ is the exact consistent tangent at fixed
    /// tension; see [`Self::moment_tension_derivative`] for ∂M/∂T.
    pub fn respond(
        &self,
        committed: &IwanState,
        curvature: [f64; 2],
        tension_n: f64,
        trial: &mut IwanState,
    ) -> BendingResponse {
        let b = self.bracket(tension_n);
        respond_with(
            self.elastic_stiffness(b),
            &self.slip_curvature_per_m,
            self.element_stiffnesses(b),
            committed,
            curvature,
            trial,
        )
    }

    /// ∂M/∂T at fixed curvature for the response that produced `trial` (call after
    /// [`Self::respond`] with the same `curvature` and `tension_n`), N·m/N. The state does not
    /// depend on T, so this is (dw/dT)·[Σ_j Δk_j·e_j + ΔS·κ] with e_j = κ − κp_j and Δ the
    /// difference of the bracket's cases ([`blended_weight`]: zero at the tabulated tensions
    /// and outside the range).
    pub fn moment_tension_derivative(
        &self,
        trial: &IwanState,
        curvature: [f64; 2],
        tension_n: f64,
    ) -> [f64; 2] {
        let (b, dw, _) = self.blended(tension_n);
        if b.lo == b.hi || b.w.is_nan() {
            let z = if b.w.is_nan() { f64::NAN } else { 0.0 };
            return [z, z];
        }
        let n = self.element_count();
        let ds = (self.elastic_stiffness_nm2[b.hi] - self.elastic_stiffness_nm2[b.lo]) * dw;
        let mut d = [ds * curvature[0], ds * curvature[1]];
        let plastic = &trial.plastic_curvature_per_m()[..n];
        for (dk, p) in self.stiffness_differences(b).zip(plastic) {
            let dk = dk * dw;
            d[0] += dk * (curvature[0] - p[0]);
            d[1] += dk * (curvature[1] - p[1]);
        }
        d
    }

    /// The tension derivatives of the stored bending energy per unit length
    /// `Ψ(T, κ, κp) = ½·S(T)·|κ|² + ½·Σ_j k_j(T)·|κ − κp_j|²` at the trial state (call after
    /// [`Self::respond`] with the same curvature and tension). With the stiffnesses mixed by
    /// the weight w(T) of the bracket, `Ψ = Ψ_lo + w·ΔΨ` (ΔΨ the same expression with the
    /// differences ΔS, Δk_j), so `∂Ψ/∂T = w'·ΔΨ`, `∂²Ψ/∂T² = w''·ΔΨ`. The curvature
    /// derivative is taken along the trial response (κp of the sliders that slip in this
    /// trial follows κ with |κ − κp_j| = κ_j fixed, so they contribute nothing to it). The
    /// axial force of a free energy Ψ(ε, κ, κp) gets ∂Ψ/∂T·∂T/∂ε.
    pub fn energy_tension_derivative(
        &self,
        committed: &IwanState,
        trial: &IwanState,
        curvature: [f64; 2],
        tension_n: f64,
    ) -> EnergyTensionDerivatives {
        let (b, dw, d2w) = self.blended(tension_n);
        if b.w.is_nan() {
            return EnergyTensionDerivatives::NAN;
        }
        if b.lo == b.hi {
            return EnergyTensionDerivatives::ZERO;
        }
        let n = self.element_count();
        let ds = self.elastic_stiffness_nm2[b.hi] - self.elastic_stiffness_nm2[b.lo];
        let k2 = curvature[0] * curvature[0] + curvature[1] * curvature[1];
        let mut delta_psi = 0.5 * ds * k2;
        let mut grad = [ds * curvature[0], ds * curvature[1]];
        let plastic = &trial.plastic_curvature_per_m()[..n];
        let (lo, hi) = self.stiffness_rows(b);
        // A slider slips in this trial if its plastic curvature moved (`c != p` of the arrays,
        // without the short circuit: same value); those past the end of a shorter committed
        // state count as stuck.
        let before = committed.plastic_curvature_per_m();
        let m = before.len().min(n);
        let rows = lo[..m].iter().zip(&hi[..m]).zip(&plastic[..m]);
        for (((&l, &h), p), c) in rows.zip(&before[..m]) {
            let slipping = (c[0] != p[0]) | (c[1] != p[1]);
            add_energy_term(h - l, curvature, p, !slipping, &mut delta_psi, &mut grad);
        }
        let rows = lo[m..].iter().zip(&hi[m..]).zip(&plastic[m..]);
        for ((&l, &h), p) in rows {
            add_energy_term(h - l, curvature, p, true, &mut delta_psi, &mut grad);
        }
        EnergyTensionDerivatives {
            dpsi_dt: dw * delta_psi,
            d2psi_dt2: d2w * delta_psi,
            d2psi_dt_dkappa: [dw * grad[0], dw * grad[1]],
        }
    }

    /// The stored bending energy per unit length of `state` at curvature `curvature` and
    /// effective tension `tension_n`, `Ψ_b = ½·S(T)·|κ|² + ½·Σ_j k_j(T)·|κ − κp_j|²`, J/m
    /// (module documentation). The sliders of the state's stuck tail enter through its sums,
    /// `½·(K·|κ|² − 2·κ·P + Q)` (an identity at any curvature, `stuck_tail` module), the
    /// others one by one.
    pub fn stored_energy_per_m(
        &self,
        state: &IwanState,
        curvature: [f64; 2],
        tension_n: f64,
    ) -> f64 {
        // In the CPU's widest vector build ([`crate::simd`]).
        crate::simd::dispatch(
            #[inline(always)]
            || {
                let b = self.bracket(tension_n);
                let k2 = curvature[0] * curvature[0] + curvature[1] * curvature[1];
                let plastic = state.plastic_curvature_per_m();
                let n = self.element_count().min(plastic.len());
                let tail = state
                    .stuck_tail()
                    .filter(|t| t.start <= n && t.cases.len() == self.tensions_n.len());
                let end = tail.map_or(n, |t| t.start);
                let (lo, hi) = self.stiffness_rows(b);
                let mut sliders = 0.0;
                for ((&l, &h), p) in lo[..end].iter().zip(&hi[..end]).zip(&plastic[..end]) {
                    let e = [curvature[0] - p[0], curvature[1] - p[1]];
                    sliders += b.mix(l, h) * (e[0] * e[0] + e[1] * e[1]);
                }
                if let Some(t) = tail {
                    let s = t.mixed(b);
                    let p = s.moment_offset_nm;
                    sliders += s.stiffness_nm2 * k2
                        - 2.0 * (curvature[0] * p[0] + curvature[1] * p[1])
                        + s.energy_offset;
                }
                0.5 * (self.elastic_stiffness(b) * k2 + sliders)
            },
        )
    }

    /// Energy dissipated per unit length between `committed` and `trial` at effective tension
    /// `tension_n`: Σ_j k_j(T)·κ_j·|Δκp_j|, J/m.
    ///
    /// The sliders whose plastic curvature did not move (most of them) are passed over: their
    /// term is +0, which changes no partial sum of these non-negative terms, so the total is
    /// the full sum's bit for bit.
    pub fn dissipation(&self, committed: &IwanState, trial: &IwanState, tension_n: f64) -> f64 {
        let b = self.bracket(tension_n);
        let n = self.element_count();
        // Two states with the same stuck tail differ only before it.
        let n = stuck_tail::differing_prefix(committed.stuck_tail(), trial.stuck_tail(), n);
        let before = &committed.plastic_curvature_per_m()[..n];
        let after = &trial.plastic_curvature_per_m()[..n];
        let (lo, hi) = self.stiffness_rows(b);
        let mut total = 0.0;
        for (j, (a, c)) in before.iter().zip(after).enumerate() {
            if a != c {
                let k = b.mix(lo[j], hi[j]);
                total += k * self.slip_curvature_per_m[j] * slip_length(c[0] - a[0], c[1] - a[1]);
            }
        }
        total
    }

    /// The monotonic backbone at effective tension `tension_n`, sampled at 0, every slip
    /// curvature and twice the last one (allocates; for plots and reports). It is the
    /// interpolation in tension (weight [`blended_weight`]) of the two bracketing tabulated
    /// backbones.
    pub fn backbone_at(&self, tension_n: f64) -> Backbone {
        let b = self.bracket(tension_n);
        let s = self.elastic_stiffness(b);
        let k: Vec<f64> = self.element_stiffnesses(b).collect();
        let mut curvature_per_m = vec![0.0];
        curvature_per_m.extend_from_slice(&self.slip_curvature_per_m);
        // One point beyond the last slip curvature so that the last segment has the final
        // slope S(T), which the backbone rule continues.
        let end = curvature_per_m
            .last()
            .map_or(1.0, |&x| if x > 0.0 { 2.0 * x } else { 1.0 });
        curvature_per_m.push(end);
        let moment_nm = curvature_per_m
            .iter()
            .map(|&x| {
                s * x
                    + k.iter()
                        .zip(&self.slip_curvature_per_m)
                        .map(|(&kj, &cj)| kj * x.min(cj))
                        .sum::<f64>()
            })
            .collect();
        Backbone {
            curvature_per_m,
            moment_nm,
        }
    }
}

/// One slider's share of ΔΨ = ½·Δk_j·|κ − κp_j|² and, for a `stuck` one, of its curvature
/// gradient Δk_j·(κ − κp_j) ([`TensionFamilyLaw::energy_tension_derivative`]).
#[inline]
fn add_energy_term(
    dk: f64,
    curvature: [f64; 2],
    p: &[f64; 2],
    stuck: bool,
    delta_psi: &mut f64,
    grad: &mut [f64; 2],
) {
    let e = [curvature[0] - p[0], curvature[1] - p[1]];
    *delta_psi += 0.5 * dk * (e[0] * e[0] + e[1] * e[1]);
    if stuck {
        grad[0] += dk * e[0];
        grad[1] += dk * e[1];
    }
}
