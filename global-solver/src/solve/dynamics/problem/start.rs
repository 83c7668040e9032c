//! The start of the dynamics: the state at rest at t0 with the acceleration in equilibrium
//! with the loads (Géradin & Rixen 2015, §7.3), lumped or consistent mass.

use super::DynamicProblem;
use super::StepState;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::evaluation::Want;
use crate::fem::tangent_refresh::TangentPass;
use crate::solve::linear::LineMatrix;
use nalgebra::Vector3;

impl DynamicProblem<'_> {
    /// The state at the start of the dynamics: `config` at rest (velocities zero, prescribed
    /// ends moving with their motion at `t0`), with the acceleration that balances the
    /// loads at `t0`, `a = −M⁻¹·(f_int − f_ext)` at the free DOFs (zero for a static
    /// equilibrium whose loads do not change at t0).
    pub fn initial_state(
        &mut self,
        config: &Configuration,
        t0: f64,
        work: &mut Assembly,
    ) -> StepState {
        let n = self.ndof();
        self.work.previous = None;
        self.update_mass(config, t0);
        let velocity = vec![0.0; n];
        self.step.time_s = t0;
        self.evaluate_static(
            config,
            (&velocity, &[]),
            (Want::Residual, TangentPass::Full),
            work,
        );
        let residual = work.residual.clone();
        let mut acceleration = vec![0.0; n];
        let mut velocity = velocity;
        for node in 0..self.statics.line.node_count() {
            let o = DOF_PER_NODE * node;
            if let Some((_, m)) = self.end_motion(node, t0) {
                for k in 0..3 {
                    velocity[o + k] = m.velocity_m_per_s[k];
                    acceleration[o + k] = m.acceleration_m_per_s2[k];
                }
                if let Some(r) = self.end_rotation(node, t0) {
                    for k in 0..3 {
                        velocity[o + 3 + k] = r.angular_velocity_rad_per_s[k];
                        acceleration[o + 3 + k] = r.angular_acceleration_rad_per_s2[k];
                    }
                }
            }
        }
        self.equilibrium_acceleration(&residual, t0, &mut acceleration);
        if let Some(k) = &mut self.damping.stiffness_part {
            k.reset(self.statics.line, config, &velocity, &acceleration);
        }
        StepState {
            time_s: t0,
            config: config.clone(),
            velocity,
            acceleration,
            static_residual: residual,
        }
    }

    /// The accelerations in equilibrium with `force` (= f_int − f_ext + C·v) where the motion
    /// is free: M·a = −force node by node with the lumped mass (only the free translations of
    /// an end holding some, `fixed_dofs`), then solved with the consistent mass when it is
    /// used (kept lumped if that solve fails); DOFs with a prescribed motion at `t_s` keep the
    /// values already in `acceleration`. The starting acceleration of the equation of motion
    /// (Géradin & Rixen 2015, §7.3), at t = 0 and for a restarted step.
    pub(super) fn equilibrium_acceleration(
        &self,
        force: &[f64],
        t_s: f64,
        acceleration: &mut [f64],
    ) {
        for node in 0..self.statics.line.node_count() {
            let o = DOF_PER_NODE * node;
            if self.end_motion(node, t_s).is_none() && !self.translation_held(node) {
                let r = Vector3::new(force[o], force[o + 1], force[o + 2]);
                if let Some(inv) = self.mass[node].translational.try_inverse() {
                    let a = -(inv * r);
                    for k in (0..3).filter(|&k| !self.statics.constrained[o + k]) {
                        acceleration[o + k] = a[k];
                    }
                }
            }
            let j = self.mass[node].rotary;
            for k in 3..6 {
                if !self.statics.constrained[o + k] && j > 0.0 {
                    acceleration[o + k] = -force[o + k] / j;
                }
            }
        }
        if self.consistent_mass {
            let lumped = acceleration.to_vec();
            if !self.consistent_initial_acceleration(force, acceleration) {
                acceleration.copy_from_slice(&lumped);
            }
        }
    }

    /// The free accelerations `M_ff·a_f = −r_f − M_fc·a_c` with the consistent mass (the
    /// held DOFs keep `acceleration`); false when M is singular (massless rotations).
    fn consistent_initial_acceleration(&self, residual: &[f64], acceleration: &mut [f64]) -> bool {
        let n = self.ndof();
        let mut m = LineMatrix::new(n);
        for (e, me) in self.element_mass_matrices.iter().enumerate() {
            let [n1, n2] = self.statics.line.mesh.elements[e].nodes;
            let dofs = [DOF_PER_NODE * n1, DOF_PER_NODE * n2];
            for a in 0..12 {
                for b in 0..12 {
                    m.add(dofs[a / 6] + a % 6, dofs[b / 6] + b % 6, me[(a, b)]);
                }
            }
        }
        let mut rhs = vec![0.0; n];
        for i in 0..n {
            if self.statics.constrained[i] {
                m.set_identity_row(i);
                rhs[i] = acceleration[i];
            } else {
                rhs[i] = -residual[i];
            }
        }
        if crate::solve::linear::line_matrix::solve(&m, &mut rhs).is_err() {
            return false;
        }
        acceleration.copy_from_slice(&rhs);
        true
    }
}
