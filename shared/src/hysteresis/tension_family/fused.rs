//! The tension family's response and its tension terms in one pass per integration point.
//!
//! A global solver needs, at every integration point and Newton iteration, the bending
//! response ([`TensionFamilyLaw::respond`]), the tension derivatives of the stored energy
//! ([`TensionFamilyLaw::energy_tension_derivative`]) and, for the tangent, ∂M/∂T
//! ([`TensionFamilyLaw::moment_tension_derivative`]). Called one after the other, each locates
//! the tension bracket again and walks every slider again. [`TensionFamilyLaw::respond_with_tension_terms`]
//! locates the bracket (with the weight's derivatives) once and walks the sliders once. Every
//! accumulator (the moment, the tangent, ΔΨ, its curvature gradient, ∂M/∂T) receives the
//! same terms, computed by the same operations, in the same element order as in the separate
//! calls, so the results are the same bit for bit (`tension_family_fused_tests` checks it).

use super::{EnergyTensionDerivatives, TensionBracket, TensionFamilyLaw};
use crate::hysteresis::iwan::{add_scaled, element_return, IwanState};
use crate::hysteresis::response::BendingResponse;

/// The bending response of a tension family with its tension terms
/// ([`TensionFamilyLaw::respond_with_tension_terms`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensionTermsResponse {
    /// Moment and, when asked for, the tangent ∂M/∂κ at fixed tension (else zero).
    pub bending: BendingResponse,
    /// ∂Ψ_b/∂T, ∂²Ψ_b/∂T², ∂²Ψ_b/∂T∂κ at the trial state.
    pub energy: EnergyTensionDerivatives,
    /// ∂M/∂T at fixed curvature, N·m/N, when the tangent is asked for (else zero).
    pub moment_tension: [f64; 2],
}

/// The running sums of the tension terms over the sliders: ΔΨ and its curvature gradient
/// (of the stuck sliders) with the bracket's differences ΔS, Δk_j, and
/// ∂M/∂T = (dw/dT)·[ΔS·κ + Σ_j Δk_j·(κ − κp_j)].
struct TensionSums {
    delta_psi: f64,
    grad: [f64; 2],
    dm_dt: [f64; 2],
}

impl TensionSums {
    /// The elastic spring's share: ½·ΔS·|κ|², ΔS·κ and (ΔS·dw/dT)·κ.
    #[inline]
    fn elastic(ds: f64, dw: f64, curvature: [f64; 2]) -> Self {
        let k2 = curvature[0] * curvature[0] + curvature[1] * curvature[1];
        let dsm = ds * dw;
        TensionSums {
            delta_psi: 0.5 * ds * k2,
            grad: [ds * curvature[0], ds * curvature[1]],
            dm_dt: [dsm * curvature[0], dsm * curvature[1]],
        }
    }

    /// Slider j's share, with `dk` = Δk_j, `old` its committed and `p` its trial plastic
    /// curvature: ½·Δk_j·|e|² with e = κ − κp_j, Δk_j·e when it sticks (`old == p`, the
    /// test of the separate call), (Δk_j·dw/dT)·e into ∂M/∂T when `DM_DT`. `STUCK`: the
    /// caller knows that `p` is a copy of `old` from a return with |κ − κp_j| ≤ κ_j, hence
    /// not NaN, so the test is true without being made.
    #[inline(always)]
    fn add<const DM_DT: bool, const STUCK: bool>(
        &mut self,
        dk: f64,
        dw: f64,
        curvature: [f64; 2],
        old: &[f64; 2],
        p: &[f64; 2],
    ) {
        let e = [curvature[0] - p[0], curvature[1] - p[1]];
        self.delta_psi += 0.5 * dk * (e[0] * e[0] + e[1] * e[1]);
        let slipping = !STUCK && ((old[0] != p[0]) | (old[1] != p[1]));
        if !slipping {
            self.grad[0] += dk * e[0];
            self.grad[1] += dk * e[1];
        }
        if DM_DT {
            let dkm = dk * dw;
            self.dm_dt[0] += dkm * (curvature[0] - p[0]);
            self.dm_dt[1] += dkm * (curvature[1] - p[1]);
        }
    }
}

impl TensionFamilyLaw {
    /// [`Self::respond`], [`Self::energy_tension_derivative`] and, when `with_tangent`,
    /// [`Self::moment_tension_derivative`] in one pass over the sliders, the same bit for bit
    /// (module documentation). Without `with_tangent` the tangent ∂M/∂κ and ∂M/∂T are not
    /// computed (left zero): a residual-only evaluation needs the moment, the trial state and
    /// ∂Ψ_b/∂T alone.
    pub fn respond_with_tension_terms(
        &self,
        committed: &IwanState,
        curvature: [f64; 2],
        tension_n: f64,
        trial: &mut IwanState,
        with_tangent: bool,
    ) -> TensionTermsResponse {
        let (b, dw, d2w) = self.blended(tension_n);
        let coupled = b.lo != b.hi && !b.w.is_nan();
        let (bending, sums) = match (with_tangent, coupled) {
            (true, true) => self.one_pass::<true, true>(b, dw, committed, curvature, trial),
            (true, false) => self.one_pass::<true, false>(b, dw, committed, curvature, trial),
            (false, true) => self.one_pass::<false, true>(b, dw, committed, curvature, trial),
            (false, false) => self.one_pass::<false, false>(b, dw, committed, curvature, trial),
        };
        let (energy, moment_tension) = if b.w.is_nan() {
            (EnergyTensionDerivatives::NAN, [f64::NAN; 2])
        } else if !coupled {
            (EnergyTensionDerivatives::ZERO, [0.0; 2])
        } else {
            let s = sums;
            let energy = EnergyTensionDerivatives {
                dpsi_dt: dw * s.delta_psi,
                d2psi_dt2: d2w * s.delta_psi,
                d2psi_dt_dkappa: [dw * s.grad[0], dw * s.grad[1]],
            };
            (energy, s.dm_dt)
        };
        TensionTermsResponse {
            bending,
            energy,
            moment_tension: if with_tangent {
                moment_tension
            } else {
                [0.0; 2]
            },
        }
    }

    /// The slider pass: the radial return of each slider (trial state, moment and, when
    /// `TANGENT`, the tangent, as `iwan::respond_with`) and, when `COUPLED` (inside the
    /// tabulated range), the tension sums ([`TensionSums`], ∂M/∂T only when `TANGENT`).
    #[inline(always)]
    fn one_pass<const TANGENT: bool, const COUPLED: bool>(
        &self,
        b: TensionBracket,
        dw: f64,
        committed: &IwanState,
        curvature: [f64; 2],
        trial: &mut IwanState,
    ) -> (BendingResponse, TensionSums) {
        let slip = &self.slip_curvature_per_m;
        let n = slip.len();
        assert_eq!(
            committed.plastic_curvature_per_m.len(),
            n,
            "hysteresis state has the wrong number of elements for this law"
        );
        trial.match_len(n);
        let s = self.elastic_stiffness(b);
        let mut m = [s * curvature[0], s * curvature[1]];
        let mut t = if TANGENT {
            [[s, 0.0], [0.0, s]]
        } else {
            [[0.0; 2]; 2]
        };
        let mut sums = if COUPLED {
            let ds = self.elastic_stiffness_nm2[b.hi] - self.elastic_stiffness_nm2[b.lo];
            TensionSums::elastic(ds, dw, curvature)
        } else {
            TensionSums::elastic(0.0, 0.0, [0.0; 2])
        };
        let (lo, hi) = self.stiffness_rows(b);
        let pairs = committed
            .plastic_curvature_per_m
            .iter()
            .zip(trial.plastic_curvature_per_m.iter_mut());
        for ((&slip_j, (old, new)), (&l, &h)) in slip.iter().zip(pairs).zip(lo.iter().zip(hi)) {
            let kj = b.mix(l, h);
            let r = element_return(curvature, *old, slip_j);
            *new = r.plastic;
            // The same accumulation on both branches of the return, so that the stuck one
            // (most sliders at most points) is compiled without the slip test.
            let mut accumulate = |stuck: bool| {
                m[0] += kj * r.elastic[0];
                m[1] += kj * r.elastic[1];
                if TANGENT {
                    add_scaled(&mut t, kj, &r.tangent);
                }
                if COUPLED {
                    if stuck {
                        sums.add::<TANGENT, true>(h - l, dw, curvature, old, &r.plastic);
                    } else {
                        sums.add::<TANGENT, false>(h - l, dw, curvature, old, &r.plastic);
                    }
                }
            };
            if r.stuck {
                accumulate(true);
            } else {
                accumulate(false);
            }
        }
        let bending = BendingResponse {
            moment_nm: m,
            tangent_nm2: t,
        };
        (bending, sums)
    }
}
