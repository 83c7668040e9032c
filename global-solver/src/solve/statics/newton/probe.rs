//! Probing an iterate whose correction was close to the tolerances: evaluated without its
//! tangent, it is judged by its simplified Newton correction (converged, a chord step next,
//! or its tangent), and probing backs off where it does not pay.

use super::criteria::simplified_error_estimate;
#[cfg(doc)]
use super::criteria::worth_probing;
use super::iterate::Iterate;
use crate::input::NewtonSettings;

/// Probing ([`worth_probing`]) backs off where it does not pay: after a probe whose iterate
/// needed its tangent after all, the next `skip` solves do not probe, `skip` doubling with
/// each such probe in a row (from 2 to [`ProbeBackoff::MAX_SKIP`]) and reset by a probe
/// that converged or took a chord step. (On the shipped bend-stiffener model the probed
/// iterates of the stiff short elements are 1e5× their residual tolerance: probing every
/// step cost 11 % there.)
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct ProbeBackoff {
    skip: u32,
    backoff: u32,
}

impl ProbeBackoff {
    const MAX_SKIP: u32 = 64;

    /// Whether this solve may probe (counting a skipped one).
    pub(super) fn allows(&mut self) -> bool {
        if self.skip > 0 {
            self.skip -= 1;
            false
        } else {
            true
        }
    }

    /// Record a probe's verdict.
    pub(super) fn record(&mut self, verdict: Probe) {
        if verdict == Probe::Tangent {
            self.backoff = (2 * self.backoff).clamp(2, Self::MAX_SKIP);
            self.skip = self.backoff;
        } else {
            self.backoff = 0;
        }
    }
}

/// The verdict on a probed iterate ([`judge_probe`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Probe {
    /// Residual and estimated error within their tolerances: the iterations end.
    Converged,
    /// Not converged yet, but chord steps with the simplified correction promise the
    /// tolerance within [`CHORD_STEPS_AHEAD`]: one comes next.
    ChordStep,
    /// Its tangent is computed and a Newton correction comes next.
    Tangent,
}

/// Judge a probed iterate `it` (evaluated without its tangent after a correction close to
/// the tolerances, [`worth_probing`]) by its simplified Newton correction, of largest
/// components `simplified` (m, rad): converged when its residual is within tolerance and
/// its error, estimated by [`simplified_error_estimate`] (`it.error` becomes that
/// estimate), within the correction tolerances; else a chord step with it when the
/// contraction Θ̄ = |δ̄|/|δ| promises the residual tolerance within [`CHORD_STEPS_AHEAD`]
/// ([`Iterate::chord_steps_pay`]); else its tangent.
pub(super) fn judge_probe(
    it: &mut Iterate,
    simplified: (f64, f64),
    settings: &NewtonSettings,
) -> Probe {
    let Some((error, theta)) = simplified_error_estimate(simplified, it.correction) else {
        return Probe::Tangent;
    };
    it.error = error;
    log::debug!(
        "Newton iteration {}: probed, simplified correction {:.3e} m {:.3e} rad (estimated \
         error {:.1e} m {:.1e} rad)",
        it.iteration,
        simplified.0,
        simplified.1,
        error.0,
        error.1
    );
    if it.within_tolerance(settings) {
        Probe::Converged
    } else if it.chord_steps_pay(theta) {
        Probe::ChordStep
    } else {
        Probe::Tangent
    }
}

/// How many chord steps ahead the residual tolerance must be in reach for chord steps to be
/// taken (a chord step costs a residual-only evaluation, ≈ 0.44 of one with the tangent on
/// the touchdown riser, and contracts linearly; a Newton step with a fresh tangent costs
/// an evaluation and a factorisation and then usually one residual-only evaluation).
pub(super) const CHORD_STEPS_AHEAD: i32 = 2;

#[cfg(test)]
mod tests {
    use super::*;

    fn iterate(residual_n: f64, correction: (f64, f64)) -> Iterate {
        Iterate {
            iteration: 1,
            alpha: 1.0,
            residual: (residual_n, 0.0),
            tolerance: (2e-2, 1e-3),
            correction,
            error: correction,
        }
    }

    /// The three verdicts, on the figures of the shipped models (BENCHMARKS.md, session
    /// 11): converged (residual within tolerance, simplified correction 3.6e-8 m after
    /// 2e-4 m); a chord step (residual 14× its tolerance, Θ̄ = 2e-3: within two chord
    /// steps); the tangent (the bend stiffener's 1.4e3 N against 5e-3 N, Θ̄ = 0.014; and a
    /// simplified correction that does not contract).
    #[test]
    fn a_probe_is_converged_a_chord_step_or_its_tangent() {
        let s = crate::input::SolverSettings::default().time_step();
        let mut it = iterate(1.2e-2, (2e-4, 3e-5));
        assert_eq!(judge_probe(&mut it, (3.6e-8, 9e-9), &s), Probe::Converged);
        let theta = 3.6e-8 / 2e-4;
        assert!(
            (it.error.0 - 3.6e-8 / (1.0 - theta)).abs() < 1e-20,
            "{:?}",
            it.error
        );
        let mut it = iterate(0.28, (5e-4, 1.5e-4));
        assert_eq!(judge_probe(&mut it, (1e-6, 3e-7), &s), Probe::ChordStep);
        let mut it = iterate(1.4e3, (2.3e-4, 4e-5));
        it.tolerance = (5e-3, 4e-3);
        assert_eq!(judge_probe(&mut it, (3.3e-6, 2.3e-7), &s), Probe::Tangent);
        let mut it = iterate(1e-2, (2e-4, 3e-5));
        assert_eq!(judge_probe(&mut it, (1.2e-4, 0.0), &s), Probe::Tangent);
    }

    /// The backoff: each failed probe in a row doubles the solves skipped (2, 4, …, 64, no
    /// further); a probe that pays resets it; `allows` counts the skipped solves down.
    #[test]
    fn probing_backs_off_where_it_fails_and_resumes_where_it_pays() {
        let mut b = ProbeBackoff::default();
        let skipped = |b: &mut ProbeBackoff| {
            let mut n = 0;
            while !b.allows() {
                n += 1;
            }
            n
        };
        assert_eq!(skipped(&mut b), 0);
        let mut seen = Vec::new();
        for _ in 0..8 {
            b.record(Probe::Tangent);
            seen.push(skipped(&mut b));
        }
        assert_eq!(seen, [2, 4, 8, 16, 32, 64, 64, 64]);
        b.record(Probe::ChordStep);
        assert_eq!(skipped(&mut b), 0);
        b.record(Probe::Tangent);
        assert_eq!(skipped(&mut b), 2, "reset by the probe that paid");
        b.record(Probe::Converged);
        b.record(Probe::Converged);
        assert!(b.allows());
    }
}
