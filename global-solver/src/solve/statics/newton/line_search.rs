//! Safeguard line search: the plain Newton step of a beam routinely raises the
//! out-of-balance in its first iterations (a transverse step stretches the chords) and is
//! still the fastest route, so backtracking is engaged only when the full step is
//! non-finite, or raises the scaled residual by [`LINE_SEARCH_TRIGGER`] after the third
//! iteration, or repeats the step before last (a 2-cycle). (A tenfold trigger cut the
//! pre-asymptotic steps of large-rotation stages to 1/16 and tripled the iteration count
//! of the seed cantilever.)

use super::measure::Merit;
use super::{copy_configuration, NewtonSystem};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::fem::evaluation::Want;

/// Growth of the scaled residual over one full Newton step that engages the line search.
const LINE_SEARCH_TRIGGER: f64 = 1.0e3;

/// Whether the full step of iteration `iteration` lands where the full step two iterations
/// before did (merits `m1` and `m_before_last` equal to 1e-9): Newton alternating between
/// two states (seen at stick/slip switches of the hysteretic law and in compressed cable
/// zones), which only a shorter step breaks.
pub(super) fn two_cycle(iteration: u32, m1: f64, m_before_last: f64) -> bool {
    iteration > 3 && (m1 - m_before_last).abs() <= 1e-9 * m1
}

/// Whether the full step of iteration `iteration` (merits `m0` before, `m1` after) calls
/// for the line search.
pub(super) fn line_search_needed(iteration: u32, m0: f64, m1: f64) -> bool {
    !m1.is_finite() || (iteration > 3 && m1 > LINE_SEARCH_TRIGGER * m0)
}

/// Backtracking from the full step (merits `m0` at `start`, `m1` after the full step): halve the step until
/// the merit falls below `m0` or the step is below 0.1, keep the best step seen. Leaves
/// `config` at `start + α·δ` and its evaluation in `trial` (with its tangent when a shorter
/// step was tried; else as the full step's was evaluated); returns α.
pub(super) fn line_search<S: NewtonSystem>(
    system: &mut S,
    config: &mut Configuration,
    start: &Configuration,
    delta: &[f64],
    trial: &mut Assembly,
    scaled: &Merit<'_>,
    (m0, m1): (f64, f64),
) -> f64 {
    let mut best = (m1, 1.0);
    let mut a = 1.0;
    while best.0 > m0 && a > 0.1 {
        a *= 0.5;
        copy_configuration(config, start);
        config.apply(delta, a);
        // Only the merit is read of a trial step; the step kept is evaluated in full below.
        system.evaluate_for(config, trial, Want::Residual);
        let m = scaled.of(trial);
        if m < best.0 {
            best = (m, a);
        }
    }
    if best.1 != 1.0 || a != 1.0 {
        copy_configuration(config, start);
        config.apply(delta, best.1);
        system.evaluate(config, trial);
    }
    best.1
}
