//! Newton–Raphson on the consistent tangent with a safeguard backtracking line search.
//!
//! Generic over the system being solved ([`NewtonSystem`]): statics assembles internal and
//! external forces; dynamics will add the inertia and damping terms of its time-integration
//! scheme to the same [`Assembly`] and reuse this driver.
//!
//! Convergence needs both: every out-of-balance force component below its tolerance
//! ([`measure::tolerances`]: by default `relative_tolerance × load scale`, with an absolute override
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
//!
//! An iterate reached by a full correction above the tolerances but within
//! [`criteria::PROBE_FACTOR`] of them ([`criteria::ROTATION_PROBE_FACTOR`] for the
//! rotation) is **probed** when the system keeps its factorisation:
//! evaluated without its tangent, and judged by its simplified Newton correction
//! δ̄ = −K⁻¹·r with the last factorised tangent (Deuflhard's error estimate,
//! [`criteria::simplified_error_estimate`]): converged if its residual is within tolerance
//! and the estimated error within the correction tolerances; else a chord step with δ̄
//! when δ̄ contracts, else its tangent is computed. In a calm time step that is one tangent
//! per step instead of two (BENCHMARKS.md, session 11). The chord steps of a run are
//! quasi-Newton steps: Broyden updates of the kept factorisation's inverse along the run's
//! corrections ([`quasi_newton`], Deuflhard's QNERR).

use super::round_off::{residual_floor, FLOOR_FACTOR};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::evaluation::Want;
use crate::input::NewtonSettings;
use crate::solve::linear::{LineFactorisation, LineMatrix, SingularMatrix};
use serde::Serialize;

mod criteria;
mod iterate;
mod line_search;
mod measure;
mod probe;
mod quasi_newton;

use criteria::{corrections_within_tolerance, error_estimate, trial_want, worth_probing};
use iterate::Iterate;
use line_search::{line_search, line_search_needed, two_cycle};
use measure::{correction_maxima, floor_ratio, ratio_to_floor, Merit};
use probe::{judge_probe, Probe, ProbeBackoff};
use quasi_newton::ChordRun;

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
    /// A second-order correction of a Newton or chord step (cf. the second-order correction
    /// of SQP methods, Nocedal & Wright 2006, *Numerical Optimization*, §15.6): `config` is
    /// `start` plus a correction solved with the last factorised tangent (for a full Newton
    /// step the tangent at `start`, for a chord step one at an earlier iterate); the system
    /// may move it so that a stiff, constraint-like part of its residual (the chord lengths
    /// of a near-inextensible line) takes the value that tangent's linearisation predicted,
    /// removing the step's second-order error and, after a chord step, the error of the
    /// stale linearisation. Called for every step before its iterate is evaluated; an
    /// iterate is always judged where it then is, so a converged state is a root of the
    /// residual as without it. The default: none.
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
/// solve allocates and copies nothing; the buffers' contents never carry over (every buffer
/// is overwritten before it is read), the probing record does ([`ProbeBackoff`]).
#[derive(Debug, Clone, Default)]
pub struct NewtonScratch {
    trial: Option<Assembly>,
    delta: Vec<f64>,
    start: Option<Configuration>,
    floor: Vec<f64>,
    constrained: Vec<bool>,
    /// The one record that does carry over: how the last probes went.
    probes: ProbeBackoff,
    /// The corrections of the current run of chord steps ([`quasi_newton`]).
    chord_run: ChordRun,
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
/// the system's kept factorisation of the last tangent `K₀`; also the **simplified Newton
/// correction** that judges a probed iterate ([`judge_probe`]). A chord step is taken after
/// an iterate evaluated without its tangent that did not end the iterations: one whose
/// corrections met their tolerances but whose residual was not yet within tolerance, or a
/// probed one whose simplified correction contracts fast enough; and again after a chord
/// step whose contraction promises the tolerance within [`probe::CHORD_STEPS_AHEAD`] more.
/// That iterate's tangent differs from `K₀` by O(|δ|) of the small last correction, so the
/// chord step (one step of modified Newton) contracts its residual by O(|δ|) too, for a
/// solve with the kept factors instead of a tangent evaluation and a factorisation. Its
/// iterate is tested as any other (with its tangent computed if it does not end the
/// iterations), and undone if it does not reduce the residual.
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
        probes,
        chord_run,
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
    let may_probe = keeps_factorisation && probes.allows();
    // Whether `delta` already holds the next chord step's correction (a probe's simplified
    // correction, computed to judge it).
    let mut chord_in_delta = false;
    for iteration in 1..=settings.max_iterations {
        if !(fr.is_finite() && mr.is_finite()) {
            return Err(NewtonFailure::NonFinite { iteration });
        }
        let after_chord_step = std::mem::take(&mut chord_step);
        let singular = |e: SingularMatrix| NewtonFailure::Singular {
            iteration,
            equation: e.equation,
        };
        if !after_chord_step {
            correction(system, work, constrained, delta).map_err(singular)?;
            if keeps_factorisation {
                chord_run.start(delta);
            }
        } else {
            if !std::mem::take(&mut chord_in_delta) {
                chord_correction(system, work, constrained, delta).map_err(singular)?;
            }
            // The simplified correction as the run's quasi-Newton step.
            chord_run.update(delta);
        }
        if delta.iter().any(|d| !d.is_finite()) {
            return Err(NewtonFailure::NonFinite { iteration });
        }
        copy_configuration(start, config);
        let m0 = measure.merit;
        config.apply(delta, 1.0);
        let full_step = correction_maxima(delta, 1.0);
        let mut want = trial_want(error_estimate(full_step, previous), settings);
        // An iterate whose correction was not within tolerance but close (`worth_probing`)
        // is probed: evaluated without its tangent and judged by its simplified correction.
        let probe = want == Want::Tangent
            && may_probe
            && !after_chord_step
            && worth_probing(full_step, settings);
        // The step's second-order error (and a chord step's stale linearisation) is removed
        // before the iterate is evaluated; it is judged where it then is. (Also for a
        // correction within tolerance: the δ²/(2l) stretch of a 3e-5 m correction is still
        // 0.03 N of axial force on the touchdown riser, above its force tolerance.)
        system.correct_step(start, config);
        if probe {
            want = Want::Residual;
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
        let mut it = Iterate {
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
            let converged = if probe && alpha == 1.0 {
                chord_correction(system, work, constrained, delta).map_err(singular)?;
                let judged = judge_probe(&mut it, correction_maxima(delta, 1.0), settings);
                probes.record(judged);
                chord_in_delta = judged == Probe::ChordStep;
                chord_step = chord_in_delta;
                judged == Probe::Converged
            } else {
                let converged = it.within_tolerance(settings);
                // A chord step after a residual-only iterate; again after a chord step whose
                // contraction promises the tolerance within a few more.
                let again = !after_chord_step || it.chord_steps_pay(m1 / m0);
                chord_step = !converged && keeps_factorisation && again && alpha == 1.0;
                converged
            };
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
pub(crate) fn correction<S: NewtonSystem>(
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
