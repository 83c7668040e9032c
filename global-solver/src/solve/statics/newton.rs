//! Newton–Raphson on the consistent tangent with a safeguard backtracking line search.
//!
//! Generic over the system being solved ([`NewtonSystem`]): statics assembles internal and
//! external forces; dynamics will add the inertia and damping terms of its time-integration
//! scheme to the same [`Assembly`] and reuse this driver.
//!
//! Convergence needs both: every out-of-balance force component below its tolerance
//! ([`Criteria`]: by default `relative_tolerance × load scale`, with an absolute override
//! `force_tolerance_n + relative_tolerance × force scale`; likewise for moments), and the last
//! correction's largest translation ≤ `displacement_tolerance_m` and rotation ≤
//! `rotation_tolerance_rad`. A residual that cannot get below the tolerance because it sits
//! at its round-off floor ([`super::round_off`]) is accepted when it is within
//! [`FLOOR_FACTOR`] of the floor at every DOF and the corrections meet their tolerances:
//! [`Termination::RoundOffFloor`]. A residual that stops decreasing while the corrections
//! are already below tolerance, above the floor, is a stall ([`NewtonFailure::Stalled`]).
//!
//! An iterate reached by a full correction that already meets the displacement and
//! rotation tolerances is evaluated without its tangent ([`Want::Residual`]): if its
//! out-of-balance is within tolerance it ends the iterations and its tangent, which nothing
//! would factorise, is never computed; otherwise it is evaluated again in full and the
//! iterations go on as they would have (the same numbers: a residual-only evaluation
//! computes the residual as a full one does). On the touchdown riser the tangent is 56 % of
//! an evaluation and the guess fails at 0–2 % of the steps (BENCHMARKS.md, session 6).

use super::round_off::{residual_floor, FLOOR_FACTOR};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::evaluation::Want;
use crate::input::NewtonSettings;
use crate::solve::linear::{LineFactorisation, LineMatrix, SingularMatrix};
use serde::Serialize;

mod criteria;
mod measure;

use criteria::{corrections_within_tolerance, error_estimate, trial_want};
use measure::{correction_maxima, floor_ratio, ratio_to_floor, Merit};

/// What Newton iterates on.
pub trait NewtonSystem {
    /// The residual at `config` into `out` and, when `want` is [`Want::Tangent`], its
    /// tangent; `out.evaluated` records which (history laws write their trial state either
    /// way, and the residual is the same bit for bit).
    fn evaluate_for(&mut self, config: &Configuration, out: &mut Assembly, want: Want);
    /// Residual and tangent at `config` into `out` (history laws write their trial state).
    fn evaluate(&mut self, config: &Configuration, out: &mut Assembly) {
        self.evaluate_for(config, out, Want::Tangent);
    }
    /// DOFs eliminated (held or prescribed): their corrections are zero.
    fn constrained(&self) -> &[bool];
    /// A second-order correction of a full Newton step (cf. the second-order correction of
    /// SQP methods, Nocedal & Wright 2006, *Numerical Optimization*, §15.6): `config` is
    /// `start` plus the full correction; the system may move it to remove the step's
    /// second-order error in a stiff, constraint-like part of its residual (the chord
    /// lengths of a near-inextensible line). Called only for iterates evaluated with their
    /// tangent (never for one that may end the iterations), so the converged state is a
    /// root of the residual as without it. The default: none.
    fn correct_step(&mut self, _start: &Configuration, _config: &mut Configuration) {}
    /// The load scale of the current loads (total applied weight and point loads, N) and
    /// the mean element length (m), for the scale-aware default tolerances. The default:
    /// none known (the element forces and reactions alone set the scale).
    fn load_scale(&self) -> LoadScale {
        LoadScale::default()
    }
    /// Whether the iterate evaluated into `work` is already beyond any state the system
    /// can converge to, so that a diverging iteration is stopped at once instead of running
    /// its course (checked from the third iteration on). The default: never.
    fn iterate_diverged(&self, _work: &Assembly) -> bool {
        false
    }
    /// Solve `tangent·x = b` in place (`b` becomes x); the tangent may be overwritten. The
    /// default is the line matrix's block LU (band LU with partial pivoting when a block
    /// pivot is too small) with a fresh factorisation; a system solved many times keeps one.
    fn solve_linear(
        &mut self,
        tangent: &mut LineMatrix,
        b: &mut [f64],
    ) -> Result<(), SingularMatrix> {
        let mut f = LineFactorisation::new();
        f.factorise(tangent)?;
        f.solve_in_place(b)
    }
    /// The factorisation of the tangent last solved with, when the system keeps it (for a
    /// chord step, [`chord_correction`]); the default: none kept, no chord steps.
    fn kept_factorisation(&mut self) -> Option<&mut LineFactorisation> {
        None
    }
    /// The work space of the previous [`solve`] on this system, to be reused (a system
    /// solved once per time step keeps it; default: none kept, a fresh one per solve).
    fn take_newton_scratch(&mut self) -> NewtonScratch {
        NewtonScratch::default()
    }
    /// Give back the work space after a [`solve`] (default: dropped).
    fn keep_newton_scratch(&mut self, _scratch: NewtonScratch) {}
}

/// The buffers of one [`solve`] (the trial assembly, the correction, the configuration at the
/// start of an iteration, the round-off floor), kept by systems solved many times so that a
/// solve allocates and copies nothing; the contents never carry over (every buffer is
/// overwritten before it is read).
#[derive(Debug, Clone, Default)]
pub struct NewtonScratch {
    trial: Option<Assembly>,
    delta: Vec<f64>,
    start: Option<Configuration>,
    floor: Vec<f64>,
    constrained: Vec<bool>,
}

/// The scale of the applied loads of a system (see [`NewtonSystem::load_scale`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LoadScale {
    /// Sum of the magnitudes of the applied loads (weight, point forces), N.
    pub force_n: f64,
    /// Mean element length, m (turns a force scale into a moment scale).
    pub length_m: f64,
}

/// Which criterion ended the iterations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// Out-of-balance and corrections below their tolerances.
    Tolerance,
    /// Corrections below tolerance and the out-of-balance within [`FLOOR_FACTOR`] of its
    /// round-off floor at every DOF (the tolerance is below what the arithmetic resolves).
    RoundOffFloor,
}

/// How an increment converged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOutcome {
    pub iterations: u32,
    /// Largest out-of-balance force component on a free DOF, N.
    pub force_residual_n: f64,
    /// Largest out-of-balance moment component on a free DOF, N·m.
    pub moment_residual_nm: f64,
    pub termination: Termination,
}

/// Name of DOF `k` (0–5) of a node.
fn dof_name(k: usize) -> &'static str {
    ["ux", "uy", "uz", "θx", "θy", "θz"][k % 6]
}

/// Why an increment failed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum NewtonFailure {
    #[error("no convergence after {iterations} iterations (out-of-balance {force_residual_n:.4e} N, {moment_residual_nm:.4e} N·m)")]
    NotConverged {
        iterations: u32,
        force_residual_n: f64,
        moment_residual_nm: f64,
    },
    #[error("non-finite out-of-balance or correction at iteration {iteration} (NaN or infinity)")]
    NonFinite { iteration: u32 },
    #[error("singular tangent at iteration {iteration}: no stiffness at node {} DOF {} (equation {equation}) — a mechanism: a free end, a missing support, or zero EI/GJ with nothing else holding that DOF", equation / 6, dof_name(*equation))]
    Singular { iteration: u32, equation: usize },
    #[error("stalled after {iterations} iterations: the corrections are below tolerance but the out-of-balance stays at {force_residual_n:.4e} N (tolerance {tolerance_n:.3e} N), {ratio:.1}× its round-off floor — the tangent does not match the residual (e.g. a contact or friction switch)")]
    Stalled {
        iterations: u32,
        force_residual_n: f64,
        tolerance_n: f64,
        /// Largest ratio of the out-of-balance to its round-off floor.
        ratio: f64,
    },
    /// A converged (dynamic) step refused because its state breaks a physical bound
    /// ([`crate::solve::dynamics::step_check`]).
    #[error("converged after {iterations} iterations onto a state no riser reaches: {quantity} {index} = {value:.4e} (bound {limit:.4e})")]
    Implausible {
        iterations: u32,
        quantity: &'static str,
        index: usize,
        value: f64,
        limit: f64,
    },
    #[error("diverged: out-of-balance grew from {initial_residual_n:.4e} N to {force_residual_n:.4e} N in {iterations} iterations")]
    Diverged {
        iterations: u32,
        initial_residual_n: f64,
        force_residual_n: f64,
    },
}

impl NewtonFailure {
    /// The largest out-of-balance force when known, N.
    pub fn force_residual_n(&self) -> f64 {
        match *self {
            NewtonFailure::NotConverged {
                force_residual_n, ..
            }
            | NewtonFailure::Stalled {
                force_residual_n, ..
            }
            | NewtonFailure::Diverged {
                force_residual_n, ..
            } => force_residual_n,
            _ => f64::NAN,
        }
    }
}

/// The correction `K₀·δ = −r` of a **chord step** into `delta` (zero at held DOFs), with
/// the system's kept factorisation of the last tangent `K₀`: taken (once in a row) after an
/// iterate whose corrections met their tolerances was evaluated without its tangent and
/// its residual was not yet within tolerance. That iterate's tangent differs from `K₀` by
/// O(|δ|) of the small last correction, so the chord step (one step of modified Newton)
/// contracts its residual by O(|δ|) too, for a solve with the kept factors instead of a
/// tangent evaluation and a factorisation. Its iterate is tested as any other (with its
/// tangent computed if it does not end the iterations).
fn chord_correction<S: NewtonSystem>(
    system: &mut S,
    work: &Assembly,
    constrained: &[bool],
    delta: &mut [f64],
) -> Result<(), SingularMatrix> {
    negated_residual(work, constrained, delta);
    system
        .kept_factorisation()
        .expect("chord steps only for systems that keep their factorisation")
        .solve_in_place(delta)
}

/// `dst = src` without reallocating (the derived `Clone::clone_from` of [`Configuration`]
/// would allocate).
fn copy_configuration(dst: &mut Configuration, src: &Configuration) {
    dst.positions.clone_from(&src.positions);
    dst.rotations.clone_from(&src.rotations);
}

/// Growth of the scaled residual over one full Newton step that engages the line search.
const LINE_SEARCH_TRIGGER: f64 = 1.0e3;

/// Iterate from `config` to equilibrium. On return `work` holds the evaluation at the final
/// configuration (its residual at held DOFs = support reactions). On failure `config` is left
/// at the last iterate; the caller restores the committed configuration.
pub fn solve<S: NewtonSystem>(
    system: &mut S,
    config: &mut Configuration,
    settings: &NewtonSettings,
    work: &mut Assembly,
) -> Result<NewtonOutcome, NewtonFailure> {
    let mut scratch = system.take_newton_scratch();
    let result = solve_with(system, config, settings, work, &mut scratch);
    system.keep_newton_scratch(scratch);
    result
}

/// [`solve`] with the buffers of `scratch` (sized on first use).
fn solve_with<S: NewtonSystem>(
    system: &mut S,
    config: &mut Configuration,
    settings: &NewtonSettings,
    work: &mut Assembly,
    scratch: &mut NewtonScratch,
) -> Result<NewtonOutcome, NewtonFailure> {
    let NewtonScratch {
        trial,
        delta,
        start,
        floor,
        constrained,
    } = scratch;
    constrained.clear();
    constrained.extend_from_slice(system.constrained());
    let constrained: &[bool] = constrained;
    let load = system.load_scale();
    system.evaluate(config, work);
    let mut stall = StallWatch::default();
    let n = work.residual.len();
    if !trial
        .as_ref()
        .is_some_and(|t| t.residual.len() == n && t.tangent.size() == work.tangent.size())
    {
        *trial = Some(work.clone());
    }
    let trial_work = trial.as_mut().expect("sized above");
    delta.clear();
    delta.resize(n, 0.0);
    // Configuration at the start of the iteration (for the line search; overwritten before
    // it is read).
    let start = start.get_or_insert_with(|| config.clone());
    let scaled = Merit {
        constrained,
        settings,
        load,
    };
    // The measure of `work` (carried over from the trial it was, not measured twice).
    let mut measure = scaled.measure(work);
    let (mut fr, mut mr) = measure.residual;
    let initial_fr = fr;
    // The merits of the last two full-step trials (a 2-cycle repeats the one before last).
    let mut trial_merits = [f64::NAN; 2];
    // The largest corrections of the previous iteration (none before the first).
    let mut previous: Option<(f64, f64)> = None;
    // Chord steps ([`chord_correction`]): possible when the system keeps its factorisation;
    // whether the next correction is one.
    let (keeps_factorisation, mut chord_step) = (system.kept_factorisation().is_some(), false);
    for iteration in 1..=settings.max_iterations {
        if !(fr.is_finite() && mr.is_finite()) {
            return Err(NewtonFailure::NonFinite { iteration });
        }
        let after_chord_step = std::mem::take(&mut chord_step);
        if after_chord_step {
            chord_correction(system, work, constrained, delta)
        } else {
            correction(system, work, constrained, delta)
        }
        .map_err(|e| NewtonFailure::Singular {
            iteration,
            equation: e.equation,
        })?;
        if delta.iter().any(|d| !d.is_finite()) {
            return Err(NewtonFailure::NonFinite { iteration });
        }
        copy_configuration(start, config);
        let m0 = measure.merit;
        config.apply(delta, 1.0);
        let full_step = correction_maxima(delta, 1.0);
        let want = trial_want(error_estimate(full_step, previous), settings);
        if want == Want::Tangent {
            // Not at an iterate that may end the iterations: its correction must not add
            // to the error the tolerances bound.
            system.correct_step(start, config);
        }
        system.evaluate_for(config, trial_work, want);
        let mut trial_measure = scaled.measure(trial_work);
        let m1 = trial_measure.merit;
        let reduced = m1 < m0; // false for a NaN merit
        if after_chord_step && !reduced {
            // The chord step did not reduce the residual (the tangent changed more than the
            // small correction suggested, e.g. sliders of a hysteretic law that began to
            // slip): back to its start, which gets its tangent and a Newton correction.
            copy_configuration(config, start);
            system.evaluate_for(config, work, Want::Tangent);
            log::debug!(
                "Newton iteration {iteration}: chord step undone (merit {m1:.3e} ≥ {m0:.3e})"
            );
            continue;
        }
        let cycling = two_cycle(iteration, m1, trial_merits[0]);
        trial_merits = [trial_merits[1], m1];
        let alpha = if settings.line_search && (cycling || line_search_needed(iteration, m0, m1)) {
            let alpha = line_search(system, config, start, delta, trial_work, &scaled, (m0, m1));
            trial_measure = scaled.measure(trial_work);
            alpha
        } else {
            1.0
        };
        std::mem::swap(work, trial_work);
        measure = trial_measure;
        (fr, mr) = measure.residual;
        if iteration >= EARLY_DIVERGENCE_FROM && system.iterate_diverged(work) {
            return Err(NewtonFailure::Diverged {
                iterations: iteration,
                initial_residual_n: initial_fr,
                force_residual_n: fr,
            });
        }
        // The step taken (1·δ exactly: the full step's maxima).
        let taken = if alpha == 1.0 {
            full_step
        } else {
            correction_maxima(delta, alpha)
        };
        let it = Iterate {
            iteration,
            alpha,
            residual: (fr, mr),
            tolerance: measure.tolerance,
            correction: taken,
            error: error_estimate(taken, previous),
        };
        previous = Some(it.correction);
        it.log();
        if work.evaluated == Want::Residual {
            // The iterate was evaluated without its tangent because it could end the
            // iterations (`trial_want`): it does, or its tangent is computed now.
            let converged = it.within_tolerance(settings);
            chord_step = !converged && keeps_factorisation && !after_chord_step && alpha == 1.0;
            log_residual_only(iteration, converged, chord_step);
            if converged {
                return Ok(NewtonOutcome {
                    iterations: iteration,
                    force_residual_n: fr,
                    moment_residual_nm: mr,
                    termination: Termination::Tolerance,
                });
            }
            if chord_step {
                // Its corrections are within tolerance, its residual not (yet): the next
                // correction with the last factorisation; the termination tests (round-off
                // floor, stall) wait for an iterate with its tangent.
                continue;
            }
            system.evaluate_for(config, work, Want::Tangent);
        }
        match termination(&it, settings, work, config, constrained, floor, &mut stall) {
            Ok(Some(termination)) => {
                return Ok(NewtonOutcome {
                    iterations: iteration,
                    force_residual_n: fr,
                    moment_residual_nm: mr,
                    termination,
                })
            }
            Ok(None) => {}
            Err(failure) => return Err(failure),
        }
    }
    Err(exhausted(settings, (fr, mr), initial_fr))
}

/// Diagnostics (`-vv`): whether a residual-only evaluation ended the iterations or its
/// tangent had to be computed.
fn log_residual_only(iteration: u32, converged: bool, chord_step: bool) {
    if log::log_enabled!(log::Level::Debug) {
        let what = if converged {
            "converged"
        } else if chord_step {
            "not converged, chord step next"
        } else {
            "not converged, tangent computed"
        };
        log::debug!("Newton iteration {iteration}: residual-only evaluation {what}");
    }
}

/// The Newton correction `K·δ = −r` into `delta` (zero at held DOFs, whose tangent rows
/// become identity rows), by the system's linear solve.
fn correction<S: NewtonSystem>(
    system: &mut S,
    work: &mut Assembly,
    constrained: &[bool],
    delta: &mut [f64],
) -> Result<(), SingularMatrix> {
    negated_residual(work, constrained, delta);
    for (i, _) in constrained.iter().enumerate().filter(|(_, &c)| c) {
        work.tangent.set_identity_row(i);
    }
    system.solve_linear(&mut work.tangent, delta)
}

/// The right-hand side `−r` of a correction into `delta`, zero at the held DOFs.
fn negated_residual(work: &Assembly, constrained: &[bool], delta: &mut [f64]) {
    for ((d, &r), &c) in delta.iter_mut().zip(&work.residual).zip(constrained) {
        *d = if c { 0.0 } else { -r };
    }
}

/// Safeguard line search: the plain Newton step of a beam routinely raises the
/// out-of-balance in its first iterations (a transverse step stretches the chords) and is
/// still the fastest route, so backtracking is engaged only when the full step is
/// non-finite, or raises the scaled residual by [`LINE_SEARCH_TRIGGER`] after the third
/// iteration. (A tenfold trigger cut the pre-asymptotic steps of large-rotation stages to
/// 1/16 and tripled the iteration count of the seed cantilever.)
/// Whether the full step of iteration `iteration` lands where the full step two iterations
/// before did (merits `m1` and `m_before_last` equal to 1e-9): Newton alternating between
/// two states (seen at stick/slip switches of the hysteretic law and in compressed cable
/// zones), which only a shorter step breaks.
fn two_cycle(iteration: u32, m1: f64, m_before_last: f64) -> bool {
    iteration > 3 && (m1 - m_before_last).abs() <= 1e-9 * m1
}

fn line_search_needed(iteration: u32, m0: f64, m1: f64) -> bool {
    !m1.is_finite() || (iteration > 3 && m1 > LINE_SEARCH_TRIGGER * m0)
}

/// Backtracking from the full step (merits `m0` at `start`, `m1` after the full step): halve the step until
/// the merit falls below `m0` or the step is below 0.1, keep the best step seen. Leaves
/// `config` at `start + α·δ` and its evaluation in `trial` (with its tangent when a shorter
/// step was tried; else as the full step's was evaluated); returns α.
fn line_search<S: NewtonSystem>(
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

/// What one iteration reached: the step length α, the largest out-of-balance (force N,
/// moment N·m) and its tolerances, the largest correction (m, rad).
struct Iterate {
    iteration: u32,
    alpha: f64,
    residual: (f64, f64),
    tolerance: (f64, f64),
    correction: (f64, f64),
    /// The estimated error of the iterate ([`error_estimate`]), m and rad.
    error: (f64, f64),
}

impl Iterate {
    /// Corrections and out-of-balance within their tolerances: the first criterion of
    /// [`termination`].
    fn within_tolerance(&self, settings: &NewtonSettings) -> bool {
        corrections_within_tolerance(self.error, settings) && self.residual_within_tolerance()
    }

    /// The largest out-of-balance force and moment within their tolerances.
    fn residual_within_tolerance(&self) -> bool {
        let ((fr, mr), (tf, tm)) = (self.residual, self.tolerance);
        fr <= tf && mr <= tm
    }

    /// Diagnostics: one debug line per iteration (`-vv`).
    fn log(&self) {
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

/// Termination after an iteration: converged (`Ok(Some)`) when the corrections are below
/// their tolerances and the out-of-balance is within tolerance, or within
/// [`FLOOR_FACTOR`] of its round-off floor at every DOF; a stall (`Err`) when the
/// corrections stay small for [`STALL_ITERATIONS`] without the residual halving; else go
/// on (`Ok(None)`).
fn termination(
    it: &Iterate,
    settings: &NewtonSettings,
    work: &Assembly,
    config: &Configuration,
    constrained: &[bool],
    floor: &mut Vec<f64>,
    stall: &mut StallWatch,
) -> Result<Option<Termination>, NewtonFailure> {
    let ((fr, _), (tf, tm)) = (it.residual, it.tolerance);
    if !corrections_within_tolerance(it.error, settings) {
        stall.reset();
        return Ok(None);
    }
    let termination = if it.residual_within_tolerance() {
        Some(Termination::Tolerance)
    } else {
        residual_floor(
            &work.tangent,
            config,
            work.force_scale_n,
            work.moment_scale_nm,
            floor,
        );
        (floor_ratio(&work.residual, floor, constrained, tf, tm) <= 1.0)
            .then_some(Termination::RoundOffFloor)
    };
    if termination.is_some() {
        return Ok(termination);
    }
    if stall.stalled(fr) {
        return Err(NewtonFailure::Stalled {
            iterations: it.iteration,
            force_residual_n: fr,
            tolerance_n: tf,
            ratio: ratio_to_floor(&work.residual, floor, constrained),
        });
    }
    Ok(None)
}

/// Why the iterations ran out: a non-finite residual, divergence (growth by
/// [`DIVERGENCE_GROWTH`] from `initial_fr`), or not converged.
fn exhausted(settings: &NewtonSettings, (fr, mr): (f64, f64), initial_fr: f64) -> NewtonFailure {
    if !(fr.is_finite() && mr.is_finite()) {
        return NewtonFailure::NonFinite {
            iteration: settings.max_iterations,
        };
    }
    if fr > DIVERGENCE_GROWTH * initial_fr.max(f64::MIN_POSITIVE) {
        return NewtonFailure::Diverged {
            iterations: settings.max_iterations,
            initial_residual_n: initial_fr,
            force_residual_n: fr,
        };
    }
    NewtonFailure::NotConverged {
        iterations: settings.max_iterations,
        force_residual_n: fr,
        moment_residual_nm: mr,
    }
}

/// First iteration after which [`NewtonSystem::iterate_diverged`] is asked (the first
/// corrections of a large step may pass through states far from the solution).
const EARLY_DIVERGENCE_FROM: u32 = 3;

/// Growth of the out-of-balance over the iterations of an increment that counts as
/// divergence rather than slow convergence.
const DIVERGENCE_GROWTH: f64 = 10.0;

/// Iterations in a row with corrections below tolerance and no halving of the residual that
/// make a stall.
const STALL_ITERATIONS: u32 = 10;

/// Watches for a stall: corrections below tolerance while the residual does not decrease.
#[derive(Debug, Default)]
struct StallWatch {
    best: Option<f64>,
    count: u32,
}

impl StallWatch {
    fn reset(&mut self) {
        *self = Self::default();
    }

    /// Record the residual of an iteration with small corrections; true once it has not
    /// halved over [`STALL_ITERATIONS`] such iterations.
    fn stalled(&mut self, fr: f64) -> bool {
        match self.best {
            Some(b) if fr > 0.5 * b => self.count += 1,
            _ => {
                self.best = Some(fr);
                self.count = 0;
            }
        }
        self.count >= STALL_ITERATIONS
    }
}
