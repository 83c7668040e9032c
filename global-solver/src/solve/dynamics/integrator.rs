//! The time loop: from the converged start state, step by step to the end time, Newton
//! iterations inside every step ([`crate::solve::statics::newton::solve`] on the
//! [`DynamicProblem`]), history committed once per converged step.
//!
//! A step that does not converge is retried from its start (configuration and history
//! restored; if a retry fails too, accelerations restarted from the equation of motion) in
//! half the substep,
//! at most `max_subdivisions` levels deep (Δt/2^k); the substeps that converge are kept and
//! the substep grows back to Δt by a safe rule ([`StepControl`]). If the smallest substep
//! still fails, the run stops: [`DynamicsFailure`] says at what time, with which substep and why, and every
//! result up to the last converged step has been passed to the observer.

use super::problem::{DynamicProblem, StepState};
use super::step_check;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::input::NewtonSettings;
use crate::solve::statics::newton::{solve, NewtonFailure};
use riser_shared::output::OutputError;

/// A converged output step, as the observers see it.
pub struct StepView<'x> {
    /// Number of the (nominal) step, 0 for the start state.
    pub step: u64,
    pub state: &'x StepState,
    /// The evaluation at the converged state: section forces of every element, residual
    /// (= support reactions at held DOFs).
    pub assembly: &'x Assembly,
}

/// Something that records results as the run goes (time-series file, envelopes, plots).
pub trait StepObserver {
    /// Called at the start state and after every converged nominal step.
    fn on_step(
        &mut self,
        problem: &DynamicProblem<'_>,
        view: &StepView<'_>,
    ) -> Result<(), OutputError>;

    /// Called after every converged substep that does not end a nominal step (subdivided
    /// steps only), for bookkeeping that integrates over the substeps (the energy balance).
    /// Default: nothing.
    fn on_substep(&mut self, _problem: &DynamicProblem<'_>, _view: &StepView<'_>) {}

    /// Whether the run should stop after the step just reported (e.g. SIGINT): polled at
    /// the end of every nominal step, after [`StepObserver::on_step`].
    fn stop_requested(&self) -> bool {
        false
    }
}

/// Where and why the time integration stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "time step from t = {time_s:.6} s to {attempted_time_s:.6} s did not converge, even \
     subdivided {subdivisions} times (Δt = {smallest_step_s:.3e} s): {reason}"
)]
pub struct DynamicsFailure {
    /// Simulated time reached (last converged state), s.
    pub time_s: f64,
    /// End of the nominal step being attempted, s.
    pub attempted_time_s: f64,
    /// Smallest substep tried, s.
    pub smallest_step_s: f64,
    pub subdivisions: u32,
    pub reason: NewtonFailure,
}

impl DynamicsFailure {
    /// Largest out-of-balance force when known, N.
    pub(crate) fn residual_n(&self) -> Option<f64> {
        Some(self.reason.force_residual_n()).filter(|r| r.is_finite())
    }
}

/// Counters of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunStatistics {
    /// Nominal steps completed.
    pub steps: u64,
    /// Converged substeps (equal to `steps` when nothing was subdivided).
    pub substeps: u64,
    /// Nominal steps that needed subdivision.
    pub subdivided_steps: u64,
    pub newton_iterations: u64,
    /// Largest Newton iteration count of a (sub)step.
    pub max_iterations: u32,
    pub simulated_time_s: f64,
    /// The problem's evaluations with and without the iteration matrix, the start state's
    /// and the failed attempts' included.
    pub evaluations: super::EvaluationCounts,
}

/// Why the run stopped early.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("{0}")]
    NotConverged(DynamicsFailure),
    /// An observer asked to stop (SIGINT/SIGTERM) at the end of a step; every step up to
    /// it was reported.
    #[error("interrupted at t = {time_s} s")]
    Interrupted { time_s: f64 },
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// Settings of the time loop.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopSettings {
    pub time_step_s: f64,
    /// The nominal steps: t_n = n·Δt, the last one shorter when Δt does not divide the
    /// duration, ending exactly at it ([`riser_shared::time_grid::TimeGrid`]).
    pub grid: riser_shared::time_grid::TimeGrid,
    pub steps: u64,
    pub max_subdivisions: u32,
    pub newton: NewtonSettings,
}

/// Advance `problem` from `start` through `settings.steps` nominal steps, calling every
/// observer at the start state and after each nominal step. `on_progress(simulated_time)`
/// is called after each step (e.g. a progress bar).
pub fn run(
    problem: &mut DynamicProblem<'_>,
    start: StepState,
    settings: &LoopSettings,
    observers: &mut [&mut dyn StepObserver],
    mut on_progress: impl FnMut(&RunStatistics),
) -> (RunStatistics, StepState, Result<(), RunError>) {
    let mut stats = RunStatistics::default();
    let mut work = Assembly::new(problem.statics.line);
    let mut config = start.config.clone();
    // The start state's evaluation (section forces; no observer reads a tangent) for the
    // observers.
    problem.begin_step(&start, settings.time_step_s, &mut config);
    config.clone_from(&start.config);
    crate::solve::statics::NewtonSystem::evaluate_for(
        problem,
        &config,
        &mut work,
        crate::fem::evaluation::Want::Residual,
    );
    problem.abandon_step();
    stats.evaluations = problem.evaluation_counts();
    let mut current = start;
    let view = StepView {
        step: 0,
        state: &current,
        assembly: &work,
    };
    for o in observers.iter_mut() {
        if let Err(e) = o.on_step(problem, &view) {
            return (stats, current, Err(e.into()));
        }
    }
    stats.simulated_time_s = current.time_s;
    let t0 = current.time_s;
    let mut control = StepControl::default();
    for step in 1..=settings.steps {
        let target = t0 + settings.grid.time_s(step);
        let advanced = advance(
            problem,
            &mut current,
            target,
            settings,
            &mut control,
            &mut config,
            &mut work,
            &mut stats,
            observers,
        );
        stats.evaluations = problem.evaluation_counts();
        if let Err(f) = advanced {
            return (stats, current, Err(RunError::NotConverged(f)));
        }
        stats.steps = step;
        stats.simulated_time_s = current.time_s;
        let view = StepView {
            step,
            state: &current,
            assembly: &work,
        };
        for o in observers.iter_mut() {
            if let Err(e) = o.on_step(problem, &view) {
                return (stats, current, Err(e.into()));
            }
        }
        on_progress(&stats);
        if step < settings.steps && observers.iter().any(|o| o.stop_requested()) {
            let time_s = current.time_s;
            return (stats, current, Err(RunError::Interrupted { time_s }));
        }
    }
    (stats, current, Ok(()))
}

/// The substep size of the time loop: level k means substeps of Δt/2^k.
///
/// A failed substep is retried from the last converged state (configuration, history and
/// damping state restored; from the second failed attempt on, accelerations restarted,
/// [`DynamicProblem::restarted`]) at the next level, at most `max_subdivisions` levels deep. The level is kept across nominal
/// steps (right after a snap the next nominal step needs the small substep as much as the
/// last one did) and halved back towards the nominal Δt by a safe rule: one level up after
/// [`GROWTH_AFTER`] converged substeps in a row at the level, each within
/// [`EASY_ITERATIONS`] Newton iterations. Substeps never cross a nominal time: the outputs
/// stay on the nominal grid. A run that never fails never leaves level 0, and its steps are
/// exactly those of the plain loop.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct StepControl {
    level: u32,
    /// Converged easy substeps in a row at the current level.
    easy: u32,
}

/// Converged easy substeps in a row after which the substep doubles.
const GROWTH_AFTER: u32 = 4;

/// Newton iterations of an easy substep (the converged steps of the shipped examples take
/// 2–4).
const EASY_ITERATIONS: u32 = 6;

impl StepControl {
    /// Substep size at the current level, s.
    fn substep_s(&self, nominal_s: f64) -> f64 {
        nominal_s / f64::from(1u32 << self.level)
    }

    /// A substep converged in `iterations`: maybe grow back.
    fn converged(&mut self, iterations: u32) {
        if self.level == 0 {
            return;
        }
        if iterations <= EASY_ITERATIONS {
            self.easy += 1;
        } else {
            self.easy = 0;
        }
        if self.easy >= GROWTH_AFTER {
            self.level -= 1;
            self.easy = 0;
        }
    }

    /// A substep failed: one level down; false when that is beyond `max_level`.
    fn failed(&mut self, max_level: u32) -> bool {
        self.easy = 0;
        if self.level >= max_level {
            return false;
        }
        self.level += 1;
        true
    }
}

/// Advance `current` to `target` (one nominal step, in substeps as [`StepControl`] says).
#[allow(clippy::too_many_arguments)]
fn advance(
    problem: &mut DynamicProblem<'_>,
    current: &mut StepState,
    target: f64,
    settings: &LoopSettings,
    control: &mut StepControl,
    config: &mut Configuration,
    work: &mut Assembly,
    stats: &mut RunStatistics,
    observers: &mut [&mut dyn StepObserver],
) -> Result<(), DynamicsFailure> {
    let mut subdivided = control.level > 0;
    // Failed attempts from `current` so far, and whether its accelerations are already the
    // restarted ones.
    let mut failures = 0u32;
    let mut restarted = false;
    let eps = 1e-9 * settings.time_step_s;
    while current.time_s < target - eps {
        let h = control.substep_s(settings.time_step_s);
        let dt = h.min(target - current.time_s);
        // Land exactly on the target.
        let dt = if target - (current.time_s + dt) < eps {
            target - current.time_s
        } else {
            dt
        };
        problem.begin_step(current, dt, config);
        let res = solve(problem, config, &settings.newton, work).and_then(|o| {
            match step_check::implausible_step(
                problem.statics.line,
                work,
                problem.largest_step_rotation(),
                o.iterations,
            ) {
                Some(refused) => Err(refused),
                None => Ok(o),
            }
        });
        match res {
            Ok(o) => {
                let mut next = problem.finish_step(config);
                if next.time_s > target - eps {
                    next.time_s = target;
                }
                *current = next;
                if current.time_s < target - eps {
                    let view = StepView {
                        step: stats.steps + 1,
                        state: current,
                        assembly: work,
                    };
                    observers
                        .iter_mut()
                        .for_each(|o| o.on_substep(problem, &view));
                }
                failures = 0;
                restarted = false;
                stats.substeps += 1;
                stats.newton_iterations += u64::from(o.iterations);
                stats.max_iterations = stats.max_iterations.max(o.iterations);
                control.converged(o.iterations);
                if log::log_enabled!(log::Level::Debug) {
                    let (v, nv) = largest(&current.velocity, 0);
                    let (w, nw) = largest(&current.velocity, 3);
                    log::debug!(
                        "step to {:.6} s (Δt {dt:.3e} s) converged in {} iterations: \
                         |v| ≤ {v:.3e} m/s (node {nv}), |ω| ≤ {w:.3e} rad/s (node {nw})",
                        current.time_s,
                        o.iterations
                    );
                }
            }
            Err(reason) => {
                problem.abandon_step();
                config.clone_from(&current.config);
                if log::log_enabled!(log::Level::Debug) {
                    let (v, nv) = largest(&current.velocity, 0);
                    let (w, nw) = largest(&current.velocity, 3);
                    let (a, na) = largest(&current.acceleration, 0);
                    let (al, nal) = largest(&current.acceleration, 3);
                    log::debug!(
                        "step {:.6} s → {:.6} s (Δt {dt:.3e} s) failed: {reason}; start state: \
                         |v| ≤ {v:.3e} m/s (node {nv}), |ω| ≤ {w:.3e} rad/s (node {nw}), \
                         |a| ≤ {a:.3e} m/s² (node {na}), |α| ≤ {al:.3e} rad/s² (node {nal})",
                        current.time_s,
                        current.time_s + dt
                    );
                }
                if !control.failed(settings.max_subdivisions) {
                    return Err(DynamicsFailure {
                        time_s: current.time_s,
                        attempted_time_s: target,
                        smallest_step_s: dt,
                        subdivisions: control.level,
                        reason,
                    });
                }
                // The first retry keeps the converged state's own acceleration: restarting it
                // from equilibrium changes the integrator's state (a kick the hysteresis keeps,
                // the hysteretic free hang's round-off amplification). Only when the retry
                // fails too is the acceleration suspect (after a snap it rings at ≈ 1e6 m/s²)
                // and restarted.
                failures += 1;
                if failures >= 2 && !restarted {
                    *current = problem.restarted(current);
                    restarted = true;
                }
                subdivided = true;
            }
        }
    }
    if subdivided {
        stats.subdivided_steps += 1;
    }
    Ok(())
}

/// Largest magnitude of the translational (`first` 0) or rotational (3) vectors of a nodal
/// field (6 per node), and its node: for the diagnosis of a failed step.
fn largest(field: &[f64], first: usize) -> (f64, usize) {
    field
        .chunks(6)
        .enumerate()
        .map(|(n, c)| {
            (
                (c[first].powi(2) + c[first + 1].powi(2) + c[first + 2].powi(2)).sqrt(),
                n,
            )
        })
        .fold((0.0, 0), |m, x| if x.0 > m.0 { x } else { m })
}
