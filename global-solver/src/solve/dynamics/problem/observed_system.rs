//! Test support: the dynamic problem as a [`NewtonSystem`] with its Newton options switched
//! and its evaluations counted, for the tests that compare Newton variants on it.

use super::{DynamicProblem, EvaluationCounts};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::fem::evaluation::Want;
use crate::solve::linear::{LineFactorisation, LineMatrix, SingularMatrix};
use crate::solve::statics::newton::{solve, LoadScale, NewtonScratch};
use crate::solve::statics::NewtonSystem;

/// `problem` with every tangent evaluated (`always_full`: Newton before the residual-only
/// evaluations) or as Newton asks, with or without its chord steps; its residual-only and
/// tangent evaluations since it was wrapped are the problem's own counts
/// ([`DynamicProblem::evaluation_counts`]).
pub(super) struct Observed<'p, 'a> {
    pub problem: &'p mut DynamicProblem<'a>,
    pub always_full: bool,
    pub chord_steps: bool,
    before: EvaluationCounts,
}

impl<'p, 'a> Observed<'p, 'a> {
    /// `problem` as Newton uses it, chord steps off unless asked.
    pub fn new(problem: &'p mut DynamicProblem<'a>) -> Self {
        let before = problem.evaluation_counts();
        Observed {
            problem,
            always_full: false,
            chord_steps: false,
            before,
        }
    }

    /// Residual-only evaluations since the problem was wrapped.
    pub fn residual_only(&self) -> u64 {
        self.problem.evaluation_counts().residual_only - self.before.residual_only
    }

    /// Evaluations with the tangent (in full or refreshed) since the problem was wrapped.
    pub fn tangents(&self) -> u64 {
        let [now, before] = [self.problem.evaluation_counts(), self.before];
        now.with_tangent + now.with_refreshed_tangent
            - before.with_tangent
            - before.with_refreshed_tangent
    }
}

impl NewtonSystem for Observed<'_, '_> {
    fn evaluate_for(&mut self, config: &Configuration, out: &mut Assembly, want: Want) {
        let want = if self.always_full {
            Want::Tangent
        } else {
            want
        };
        self.problem.evaluate_for(config, out, want);
    }
    fn constrained(&self) -> &[bool] {
        self.problem.constrained()
    }
    fn correct_step(&mut self, start: &Configuration, config: &mut Configuration) {
        self.problem.correct_step(start, config);
    }
    fn load_scale(&self) -> LoadScale {
        self.problem.load_scale()
    }
    fn iterate_diverged(&self, work: &Assembly) -> bool {
        self.problem.iterate_diverged(work)
    }
    fn solve_linear(
        &mut self,
        tangent: &mut LineMatrix,
        b: &mut [f64],
    ) -> Result<(), SingularMatrix> {
        self.problem.solve_linear(tangent, b)
    }
    fn kept_factorisation(&mut self) -> Option<&mut LineFactorisation> {
        if self.chord_steps {
            self.problem.kept_factorisation()
        } else {
            None
        }
    }
    fn take_newton_scratch(&mut self) -> NewtonScratch {
        self.problem.take_newton_scratch()
    }
    fn keep_newton_scratch(&mut self, scratch: NewtonScratch) {
        self.problem.keep_newton_scratch(scratch)
    }
}

/// What [`step_side_by_side`] measured: the largest distance between the two runs' nodes
/// after any step (m), and each run's Newton iterations and tangent evaluations.
pub(super) struct SideBySide {
    pub largest_gap_m: f64,
    pub iterations: [u64; 2],
    pub tangents: [u64; 2],
}

/// Step `problems` side by side `steps` times of `dt` from `config` at rest (each from its
/// own [`DynamicProblem::initial_state`]), Newton with `settings` through [`Observed`] as
/// `configure(k, …)` sets it for problem `k`.
pub(super) fn step_side_by_side(
    problems: &mut [DynamicProblem<'_>; 2],
    (config, dt, steps): (&Configuration, f64, usize),
    settings: &crate::input::NewtonSettings,
    configure: impl Fn(usize, &mut Observed<'_, '_>),
) -> SideBySide {
    let mut work = Assembly::new(problems[0].statics.line);
    let mut states = problems
        .each_mut()
        .map(|p| p.initial_state(config, 0.0, &mut work));
    let mut configs = [config.clone(), config.clone()];
    let mut out = SideBySide {
        largest_gap_m: 0.0,
        iterations: [0; 2],
        tangents: [0; 2],
    };
    for step in 1..=steps {
        for (k, p) in problems.iter_mut().enumerate() {
            p.begin_step(&states[k], dt, &mut configs[k]);
            let mut system = Observed::new(p);
            configure(k, &mut system);
            let outcome = solve(&mut system, &mut configs[k], settings, &mut work)
                .unwrap_or_else(|e| panic!("step {step}: {e}"));
            out.iterations[k] += u64::from(outcome.iterations);
            out.tangents[k] += system.tangents();
            states[k] = p.finish_step(&configs[k]);
        }
        let gap = configs[0]
            .positions
            .iter()
            .zip(&configs[1].positions)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
        out.largest_gap_m = out.largest_gap_m.max(gap);
    }
    out
}
