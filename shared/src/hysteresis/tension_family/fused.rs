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
//!
//! The one exception is a committed state with a stuck tail that covers the curvature
//! (`stuck_tail` module): its certainly-stuck sliders are added from their sums, which agree
//! with the slider-by-slider terms to rounding, not bit for bit (the trial state is the
//! same). A state made by [`IwanState::from_plastic_curvatures`] or by the separate calls has
//! no tail.

use super::{EnergyTensionDerivatives, TensionBracket, TensionFamilyLaw};
use crate::hysteresis::iwan::{add_scaled, element_return, ElementReturn, IwanState};
use crate::hysteresis::response::BendingResponse;
use crate::hysteresis::stuck_tail::{self, StuckTail, TailSplit};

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
    /// but for a covering stuck tail of `committed` (module documentation); the trial state
    /// gets a stuck tail. Without `with_tangent` the tangent ∂M/∂κ and ∂M/∂T are not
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
        // In the CPU's widest vector build ([`crate::simd`]).
        crate::simd::dispatch(
            #[inline(always)]
            || {
                let (b, dw, d2w) = self.blended(tension_n);
                let coupled = b.lo != b.hi && !b.w.is_nan();
                let (bending, sums) = match (with_tangent, coupled) {
                    (true, true) => self.one_pass::<true, true>(b, dw, committed, curvature, trial),
                    (true, false) => {
                        self.one_pass::<true, false>(b, dw, committed, curvature, trial)
                    }
                    (false, true) => {
                        self.one_pass::<false, true>(b, dw, committed, curvature, trial)
                    }
                    (false, false) => {
                        self.one_pass::<false, false>(b, dw, committed, curvature, trial)
                    }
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
            },
        )
    }

    /// The slider pass: the radial return of each slider (trial state, moment and, when
    /// `TANGENT`, the tangent, as `iwan::respond_with`) and, when `COUPLED` (inside the
    /// tabulated range), the tension sums ([`TensionSums`], ∂M/∂T only when `TANGENT`).
    ///
    /// When the committed state has a stuck tail that covers `curvature`
    /// ([`super::super::stuck_tail`]), only the sliders before it are returned one by one and
    /// the tail is added from its sums (the trial state keeps its plastic curvatures and its
    /// tail); otherwise every slider is, and the trial state gets a new tail at `curvature`.
    #[inline(always)]
    fn one_pass<const TANGENT: bool, const COUPLED: bool>(
        &self,
        b: TensionBracket,
        dw: f64,
        committed: &IwanState,
        curvature: [f64; 2],
        trial: &mut IwanState,
    ) -> (BendingResponse, TensionSums) {
        let n = self.slip_curvature_per_m.len();
        let old = committed.plastic_curvature_per_m();
        assert_eq!(
            old.len(),
            n,
            "hysteresis state has the wrong number of elements for this law"
        );
        // (Not at a NaN tension: the full pass makes every entry of the tangent NaN.)
        let tail = committed
            .stuck_tail()
            .filter(|t| !b.w.is_nan() && t.covers(curvature));
        let s = self.elastic_stiffness(b);
        let mut acc = Accumulators {
            m: [s * curvature[0], s * curvature[1]],
            t: if TANGENT {
                [[s, 0.0], [0.0, s]]
            } else {
                [[0.0; 2]; 2]
            },
            sums: if COUPLED {
                let ds = self.elastic_stiffness_nm2[b.hi] - self.elastic_stiffness_nm2[b.lo];
                TensionSums::elastic(ds, dw, curvature)
            } else {
                TensionSums::elastic(0.0, 0.0, [0.0; 2])
            },
        };
        let (lo, hi) = self.stiffness_rows(b);
        let mut split = TailSplit::new(self.wanted_tail_margin_per_m());
        match tail {
            Some(tail) => {
                let end = tail.start;
                let rows = (&lo[..end], &hi[..end]);
                let same_tail = trial.stuck_tail().is_some_and(|t| t.id == tail.id);
                match trial.head_before_tail_mut().filter(|_| same_tail) {
                    // The trial state holds this tail already: only the sliders before it
                    // are written.
                    Some(new) => self.slider_pass::<TANGENT, COUPLED, false>(
                        (b, dw, curvature),
                        (&old[..end], new),
                        rows,
                        &mut acc,
                        &mut split,
                    ),
                    None => {
                        let new = trial.prepare_trial(n);
                        self.slider_pass::<TANGENT, COUPLED, false>(
                            (b, dw, curvature),
                            (&old[..end], &mut new[..end]),
                            rows,
                            &mut acc,
                            &mut split,
                        );
                        new[end..].copy_from_slice(&old[end..]);
                        trial.parts_mut().1.clone_from(tail);
                    }
                }
                acc.add_tail::<TANGENT, COUPLED>(tail, b, dw, curvature);
            }
            None => {
                let new = trial.prepare_trial(n);
                self.slider_pass::<TANGENT, COUPLED, true>(
                    (b, dw, curvature),
                    (old, new),
                    (lo, hi),
                    &mut acc,
                    &mut split,
                );
                let (plastic, trial_tail) = trial.parts_mut();
                stuck_tail::build(
                    plastic,
                    &self.element_stiffness_nm2,
                    curvature,
                    split,
                    trial_tail,
                );
            }
        }
        let bending = BendingResponse {
            moment_nm: acc.m,
            tangent_nm2: acc.t,
        };
        (bending, acc.sums)
    }

    /// The radial return of the sliders of `states` (committed, trial) with their stiffness
    /// rows `rows` (lo, hi) in bracket `b` (weight derivative `dw`) at `curvature`,
    /// accumulated into `acc`, and, when `SPLIT`, their margins into `split`.
    #[inline(always)]
    fn slider_pass<const TANGENT: bool, const COUPLED: bool, const SPLIT: bool>(
        &self,
        (b, dw, curvature): (TensionBracket, f64, [f64; 2]),
        states: (&[[f64; 2]], &mut [[f64; 2]]),
        rows: (&[f64], &[f64]),
        acc: &mut Accumulators,
        split: &mut TailSplit,
    ) {
        let (old, new) = states;
        let slip = &self.slip_curvature_per_m[..old.len()];
        let pairs = old.iter().zip(new.iter_mut());
        let stiff = rows.0.iter().zip(rows.1);
        for (j, ((&slip_j, (old, new)), (&l, &h))) in slip.iter().zip(pairs).zip(stiff).enumerate()
        {
            let kj = b.mix(l, h);
            let r = element_return(curvature, *old, slip_j);
            *new = r.plastic;
            if SPLIT {
                split.push(j, r.margin);
            }
            // The same accumulation on both branches of the return, so that the stuck one
            // (most sliders at most points) is compiled without the slip test.
            let dk = h - l;
            if r.stuck {
                acc.add_slider::<TANGENT, COUPLED, true>(kj, dk, dw, curvature, old, &r);
            } else {
                acc.add_slider::<TANGENT, COUPLED, false>(kj, dk, dw, curvature, old, &r);
            }
        }
    }
}

/// The running moment, tangent and tension sums of a slider pass.
struct Accumulators {
    m: [f64; 2],
    t: [[f64; 2]; 2],
    sums: TensionSums,
}

impl Accumulators {
    /// Add slider j with stiffness `kj` (difference across the bracket `dk`), committed
    /// plastic curvature `old` and return `r`: `kj·e_j` to the moment, `kj·∂e_j/∂κ` to the
    /// tangent (`TANGENT`) and its tension sums (`COUPLED`). The same accumulation on both
    /// branches of the return, so that the stuck one (`STUCK`: most sliders at most points)
    /// is compiled without the slip test.
    #[inline(always)]
    fn add_slider<const TANGENT: bool, const COUPLED: bool, const STUCK: bool>(
        &mut self,
        kj: f64,
        dk: f64,
        dw: f64,
        curvature: [f64; 2],
        old: &[f64; 2],
        r: &ElementReturn,
    ) {
        self.m[0] += kj * r.elastic[0];
        self.m[1] += kj * r.elastic[1];
        if TANGENT {
            add_scaled(&mut self.t, kj, &r.tangent);
        }
        if COUPLED {
            self.sums
                .add::<TANGENT, STUCK>(dk, dw, curvature, old, &r.plastic);
        }
    }

    /// Add a stuck tail at `curvature` in bracket `b`: `K·κ − P` to the moment, `K·I` to the
    /// tangent, and, when `COUPLED`, `½·(ΔK·|κ|² − 2·κ·ΔP + ΔQ)` to ΔΨ, `ΔK·κ − ΔP` to its
    /// gradient and `dw/dT` times that to ∂M/∂T (`stuck_tail` module documentation).
    #[inline(always)]
    fn add_tail<const TANGENT: bool, const COUPLED: bool>(
        &mut self,
        tail: &StuckTail,
        b: TensionBracket,
        dw: f64,
        curvature: [f64; 2],
    ) {
        let s = tail.mixed(b);
        let k = s.stiffness_nm2;
        for ((m, &c), &p) in self.m.iter_mut().zip(&curvature).zip(&s.moment_offset_nm) {
            *m += k * c - p;
        }
        if TANGENT {
            self.t[0][0] += k;
            self.t[1][1] += k;
        }
        if COUPLED {
            let d = tail.across(b);
            let (dk, dp, dq) = (d.stiffness_nm2, d.moment_offset_nm, d.energy_offset);
            let k2 = curvature[0] * curvature[0] + curvature[1] * curvature[1];
            let kp = curvature[0] * dp[0] + curvature[1] * dp[1];
            self.sums.delta_psi += 0.5 * (dk * k2 - 2.0 * kp + dq);
            let g = [dk * curvature[0] - dp[0], dk * curvature[1] - dp[1]];
            self.sums.grad[0] += g[0];
            self.sums.grad[1] += g[1];
            if TANGENT {
                self.sums.dm_dt[0] += dw * g[0];
                self.sums.dm_dt[1] += dw * g[1];
            }
        }
    }
}
