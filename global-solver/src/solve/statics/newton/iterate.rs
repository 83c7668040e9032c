//! What one Newton iteration reached, and the tests read off it alone.

use super::criteria::{corrections_within_tolerance, CONTRACTION_FOR_ESTIMATE};
use super::probe::CHORD_STEPS_AHEAD;
use crate::input::NewtonSettings;

/// What one iteration reached: the step length α, the largest out-of-balance (force N,
/// moment N·m) and its tolerances, the largest correction (m, rad).
pub(super) struct Iterate {
    pub(super) iteration: u32,
    pub(super) alpha: f64,
    pub(super) residual: (f64, f64),
    pub(super) tolerance: (f64, f64),
    pub(super) correction: (f64, f64),
    /// The estimated error of the iterate ([`super::criteria::error_estimate`], or a
    /// probe's [`super::criteria::simplified_error_estimate`]), m and rad.
    pub(super) error: (f64, f64),
}

impl Iterate {
    /// Corrections and out-of-balance within their tolerances: the first criterion of
    /// [`super::termination`].
    pub(super) fn within_tolerance(&self, settings: &NewtonSettings) -> bool {
        corrections_within_tolerance(self.error, settings) && self.residual_within_tolerance()
    }

    /// Whether chord steps contracting the residual by `rho` per step (below
    /// [`CONTRACTION_FOR_ESTIMATE`], ½) bring its largest out-of-balance within tolerance in
    /// [`CHORD_STEPS_AHEAD`] steps.
    pub(super) fn chord_steps_pay(&self, rho: f64) -> bool {
        let ((fr, mr), (tf, tm)) = (self.residual, self.tolerance);
        let excess = (fr / tf).max(mr / tm);
        rho < CONTRACTION_FOR_ESTIMATE && excess * rho.powi(CHORD_STEPS_AHEAD) <= 1.0
    }

    /// The largest out-of-balance force and moment within their tolerances.
    pub(super) fn residual_within_tolerance(&self) -> bool {
        let ((fr, mr), (tf, tm)) = (self.residual, self.tolerance);
        fr <= tf && mr <= tm
    }

    /// Diagnostics: one debug line per iteration (`-vv`).
    pub(super) fn log(&self) {
        if log::log_enabled!(log::Level::Debug) {
            let Iterate {
                iteration,
                alpha,
                residual: (fr, mr),
                tolerance: (tf, tm),
                correction: (du, dw),
                error: (eu, ew),
            } = *self;
            log::debug!(
                "Newton iteration {iteration}: step {alpha}, residual {fr:.3e} N {mr:.3e} N·m \
                 (tolerance {tf:.1e}, {tm:.1e}), largest correction {du:.3e} m {dw:.3e} rad \
                 (estimated error {eu:.1e} m {ew:.1e} rad)"
            );
        }
    }
}
