//! The iteration matrix of a time step refreshed element by element after the step's first
//! ([`crate::fem::tangent_refresh`]; [`DynamicProblem::tangent_refresh`]): which evaluations
//! refresh, the element pass each evaluation runs, and the kept matrix.

use super::DynamicProblem;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::Configuration;
use crate::fem::element::LocalForce;
use crate::fem::evaluation::Want;
use crate::fem::tangent_refresh::{ElementTangents, TangentPass};
use crate::solve::linear::LineMatrix;

/// The iteration matrix of the step so far and the element tangents in it.
#[derive(Debug, Clone, Default)]
pub(super) struct RefreshWork {
    tangents: ElementTangents,
    matrix: Option<LineMatrix>,
    /// Whether `matrix` and `tangents` are this step's (reset at every step's start).
    current: bool,
}

impl RefreshWork {
    /// Forget the kept matrix: the next evaluation with the tangent computes it in full.
    pub(super) fn start_step(&mut self) {
        self.current = false;
    }
}

impl DynamicProblem<'_> {
    /// Whether an evaluation for `want` refreshes the step's kept iteration matrix (a later
    /// evaluation with the tangent in a step, with the refresh on).
    pub(super) fn refreshes(&self, want: Want) -> bool {
        want == Want::Tangent && self.tangent_refresh && self.work.refresh.current
    }

    /// [`Self::evaluate_static`] with the element pass for `want`: refreshing the kept
    /// tangents where stale (`refresh`; the rest of the assembly residual-only), keeping
    /// them (a full tangent with the refresh on) or neither; counts the elements refreshed.
    pub(super) fn evaluate_elements_and_loads(
        &mut self,
        config: &Configuration,
        (velocity, damping): (&[f64], &[LocalForce]),
        (want, refresh): (Want, bool),
        out: &mut Assembly,
    ) {
        let mut kept = std::mem::take(&mut self.work.refresh);
        let pass = match (&mut kept.matrix, refresh) {
            (Some(matrix), true) => (
                Want::Residual,
                TangentPass::Refresh {
                    kept: &mut kept.tangents,
                    matrix,
                },
            ),
            _ if want.tangent() && self.tangent_refresh => {
                (want, TangentPass::Keep(&mut kept.tangents))
            }
            _ => (want, TangentPass::Full),
        };
        self.evaluate_static(config, (velocity, damping), pass, out);
        // Both are counted since the problem was built.
        self.evaluations.refreshed_elements = kept.tangents.refreshed();
        self.work.refresh = kept;
    }

    /// The iteration matrix into `out` once its residual is complete: the kept matrix with
    /// its refreshed elements (`refresh`), or with the tangent (`want`) the mass blocks
    /// `mass_factor`·M ([`Self::add_mass_tangent`]) added and, with the refresh on, the
    /// matrix kept for the step's later evaluations.
    pub(super) fn finish_iteration_matrix(
        &mut self,
        (want, refresh): (Want, bool),
        mass_factor: f64,
        out: &mut Assembly,
    ) {
        if refresh {
            if let Some(matrix) = &self.work.refresh.matrix {
                out.tangent.clone_from(matrix);
            }
            out.evaluated = Want::Tangent;
            return;
        }
        if !want.tangent() {
            return;
        }
        self.add_mass_tangent(mass_factor, out);
        if self.tangent_refresh {
            let kept = &mut self.work.refresh;
            match &mut kept.matrix {
                Some(m) => m.clone_from(&out.tangent),
                None => kept.matrix = Some(out.tangent.clone()),
            }
            kept.current = true;
        }
    }
}
