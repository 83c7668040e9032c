//! Test support: the dynamic problem as a [`NewtonSystem`] with its Newton options switched
//! and its evaluations counted, for the tests that compare Newton variants on it.

use super::{DynamicProblem, EvaluationCounts};
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::fem::evaluation::Want;
use crate::solve::linear::{LineFactorisation, LineMatrix, SingularMatrix};
use crate::solve::statics::newton::{LoadScale, NewtonScratch};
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
