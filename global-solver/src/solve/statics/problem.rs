//! The static problem of one line: internal forces, weight and buoyancy, current drag, point
//! loads, and any further distributed loads plugged in as [`ElementLoad`]s.

use super::newton::{LoadScale, NewtonSystem};
use crate::fem::assembly::{assemble_with_local_forces, Assembly};
use crate::fem::configuration::Configuration;
use crate::fem::element::LocalForce;
use crate::fem::evaluation::Want;
use crate::fem::line_model::LineModel;
use crate::fem::state::LineState;
use crate::fem::tangent_refresh::TangentPass;
use crate::loads::hydro::CurrentDrag;
use crate::loads::{ElementLoad, Weight};

/// One line in statics with its current load factors and history state.
pub struct StaticProblem<'a> {
    pub line: &'a LineModel,
    pub state: LineState,
    pub constrained: Vec<bool>,
    pub weight_factor: f64,
    pub point_load_factors: Vec<f64>,
    /// Distributed loads besides weight and current drag.
    pub extra_loads: Vec<Box<dyn ElementLoad + 'a>>,
    /// Morison drag of the steady current on the line at rest (None without a current),
    /// scaled by `current_factor`.
    pub current_drag: Option<CurrentDrag>,
    pub current_factor: f64,
    /// The buoyancy is applied by another load (the dynamics with waves: under the
    /// instantaneous surface); the weight then acts in air only.
    pub buoyancy_elsewhere: bool,
}

impl<'a> StaticProblem<'a> {
    /// All load factors zero, no history.
    pub fn new(line: &'a LineModel) -> Self {
        Self {
            line,
            state: LineState::new(line.node_count(), line.elements.len()),
            constrained: line.constrained_dofs(),
            weight_factor: 0.0,
            point_load_factors: vec![0.0; line.point_loads.len()],
            extra_loads: Vec::new(),
            current_drag: None,
            current_factor: 0.0,
            buoyancy_elsewhere: false,
        }
    }
}

impl StaticProblem<'_> {
    /// Friction anchors for the nodes touching the seabed at the start of an increment
    /// ([`crate::fem::assembly::seed_friction_anchors`]).
    pub(crate) fn seed_friction_anchors(&mut self, config: &Configuration) {
        crate::fem::assembly::seed_friction_anchors(
            self.line,
            &config.positions,
            &mut self.state.nodes,
        );
    }
}

impl StaticProblem<'_> {
    /// [`NewtonSystem::evaluate_for`] with a further local force per element (the dynamics'
    /// stiffness-proportional damping; empty for none), assembled with the elements'
    /// elastic forces ([`assemble_with_local_forces`]), the elements' tangents kept or
    /// refreshed as `pass` says.
    pub(crate) fn evaluate_with_local_forces(
        &mut self,
        config: &Configuration,
        local_forces: &[LocalForce],
        out: &mut Assembly,
        (want, pass): (Want, TangentPass<'_>),
    ) {
        let weight = Weight {
            factor: self.weight_factor,
            buoyancy: !self.buoyancy_elsewhere,
        };
        let mut loads: Vec<&dyn ElementLoad> = vec![&weight];
        if let Some(drag) = &mut self.current_drag {
            drag.factor = self.current_factor;
        }
        if let Some(drag) = self.current_drag.as_ref().filter(|d| d.factor != 0.0) {
            loads.push(drag);
        }
        loads.extend(self.extra_loads.iter().map(|b| b.as_ref()));
        assemble_with_local_forces(
            (want, pass),
            self.line,
            config,
            &mut self.state,
            &self.point_load_factors,
            &loads,
            local_forces,
            out,
        );
    }
}

impl NewtonSystem for StaticProblem<'_> {
    fn evaluate_for(&mut self, config: &Configuration, out: &mut Assembly, want: Want) {
        self.evaluate_with_local_forces(config, &[], out, (want, TangentPass::Full));
    }

    fn constrained(&self) -> &[bool] {
        &self.constrained
    }

    /// The weight (the larger of in air and submerged, per element) times its factor plus
    /// the point forces times theirs; the mean element length.
    fn load_scale(&self) -> LoadScale {
        let line = self.line;
        let weight: f64 = line
            .elements
            .iter()
            .map(|e| {
                let w = e.weight_in_air_n_per_m;
                w.abs().max((w - e.buoyancy_n_per_m).abs()) * e.local.length_m
            })
            .sum();
        let points: f64 = line
            .point_loads
            .iter()
            .zip(&self.point_load_factors)
            .map(|(p, f)| (f * p.force_n.norm()).abs())
            .sum();
        let n = line.elements.len().max(1) as f64;
        LoadScale {
            force_n: self.weight_factor.abs() * weight + points,
            length_m: line.length_m() / n,
        }
    }
}
