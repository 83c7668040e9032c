//! Objective stiffness-proportional damping: the stiffness part `a₁·K` of Rayleigh damping
//! acting on each element's deformation rates in its co-rotated frame.
//!
//! Per element the local viscous force is `f_v = a₁·K_l·ḋ`, with `d = [ū, θ̄₁, θ̄₂]` the
//! element's local deformations ([`CorotatedFrame::deformations`]) and `K_l` its local
//! tangent at the static equilibrium the dynamics starts from (material stiffness only:
//! axial, torsion, bending and the section law's tension coupling; no geometric part, which
//! belongs to the rigid rotation of the chord). The nodal force is the co-rotational
//! transformation of `f_v` ([`CorotatedFrame::global_force_and_tangent`]), as for the elastic
//! forces (the usual choice in co-rotational codes, e.g. Crisfield 1997, *Non-linear Finite
//! Element Analysis of Solids and Structures* vol. 2, §17; Salehi & Sideris 2017).
//!
//! The deformation rate is integrated with the step's own Newmark relations on `d`:
//! `ḋ₁ = γ/(βΔt)·(d₁ − d_n) + (1 − γ/β)·ḋ_n + Δt·(1 − γ/(2β))·d̈_n`, so
//! - a rigid motion leaves `d` unchanged and produces no damping force at all (objective);
//! - on a linear (small-displacement) model `d = B·q` and `ḋ = B·v`: the damping matrix is
//!   `a₁·Bᵀ K_l B = a₁·K_material`, and the modal damping ratio of the material-stiffness
//!   modes is `ζ(ω) = a₀/(2ω) + a₁·ω/2` as before;
//! - the tangent is exact: `∂ḋ₁/∂q = γ/(βΔt)·∂d/∂q`, so `∂f/∂q` is the co-rotational
//!   tangent of the local pair `(f_v, γ/(βΔt)·a₁·K_l)`, frame variation included.
//!
//! The viscous force is handed to the assembly in the element's local frame
//! ([`ObjectiveDamping::local_forces`]) and transformed with the element's elastic force:
//! the co-rotational transformation is linear in the local force and tangent, so one
//! transformation of the sum is the sum of the two, and the frame's tangent is built once
//! per element instead of twice.
//!
//! Cable modes (stiffness from the tension, not the material) get no stiffness-proportional
//! damping: a tensioned chord that rotates rigidly dissipates nothing. Their damping is the
//! mass part `a₀·M` and the hydrodynamic drag.

use super::scheme::Coefficients;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::element::{element_response, CorotatedFrame, LocalForce, Vector12};
use crate::fem::evaluation::Want;
use crate::fem::line_model::LineModel;
use crate::fem::state::LineState;
use crate::solve::linear::{column_sum_product, LineMatrix};
use nalgebra::{SMatrix, SVector};

type Vector7 = SVector<f64, 7>;
type Matrix7 = SMatrix<f64, 7, 7>;

/// Local deformations of one element and their first two time derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DeformationState {
    pub deformation: Vector7,
    pub rate: Vector7,
    pub acceleration: Vector7,
}

/// The stiffness part of Rayleigh damping in every element's co-rotated frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectiveDamping {
    /// a₁, s.
    pub coefficient_s: f64,
    /// `a₁·K_l` per element.
    local_damping: Vec<Matrix7>,
    /// At the start of the step (the last converged state).
    committed: Vec<DeformationState>,
    /// At the last evaluation.
    trial: Vec<DeformationState>,
    /// Nodal damping force at the committed state (6 per node), N and N·m.
    committed_force: Vec<f64>,
    trial_force: Vec<f64>,
    /// Damping power `Σ f_v·ḋ` at the committed and trial states, W.
    committed_power_w: f64,
    trial_power_w: f64,
}

fn element_frame(line: &LineModel, config: &Configuration, e: usize) -> CorotatedFrame {
    CorotatedFrame::new(&line.element_nodes(config, e))
}

fn element_values(line: &LineModel, e: usize, x: &[f64]) -> Vector12 {
    let [n1, n2] = line.mesh.elements[e].nodes;
    let mut v = Vector12::zeros();
    for k in 0..6 {
        v[k] = x[DOF_PER_NODE * n1 + k];
        v[6 + k] = x[DOF_PER_NODE * n2 + k];
    }
    v
}

impl ObjectiveDamping {
    /// Damping `a₁·K_l` with the local tangents of `line` at `config` (the static
    /// equilibrium) and the committed history of `state` (left untouched); the committed
    /// deformation state is that of `config` with the nodal `velocity` and `acceleration`
    /// (6 per node), ḋ = B·v, d̈ = B·a (B·a + Ḃ·v with Ḃ·v neglected: zero at rest).
    pub fn new(
        a1: f64,
        line: &LineModel,
        config: &Configuration,
        state: &LineState,
        velocity: &[f64],
        acceleration: &[f64],
    ) -> Self {
        let mut scratch = state.clone();
        let local_damping = (0..line.elements.len())
            .map(|e| {
                let el = &line.elements[e];
                let nodes = line.element_nodes(config, e);
                let r = element_response(
                    &nodes,
                    &el.local,
                    &state.elements.committed[e].sections,
                    &mut scratch.elements.trial[e].sections,
                );
                r.local.tangent * a1
            })
            .collect();
        let mut d = Self {
            coefficient_s: a1,
            local_damping,
            committed: Vec::new(),
            trial: Vec::new(),
            committed_force: vec![0.0; line.dof_count()],
            trial_force: vec![0.0; line.dof_count()],
            committed_power_w: 0.0,
            trial_power_w: 0.0,
        };
        d.reset(line, config, velocity, acceleration);
        d
    }

    /// Set the committed state to `config` moving with `velocity`, `acceleration`.
    pub(crate) fn reset(
        &mut self,
        line: &LineModel,
        config: &Configuration,
        velocity: &[f64],
        acceleration: &[f64],
    ) {
        self.committed.clear();
        self.committed_force.iter_mut().for_each(|f| *f = 0.0);
        self.committed_power_w = 0.0;
        for e in 0..line.elements.len() {
            let frame = element_frame(line, config, e);
            let s = DeformationState {
                deformation: frame.deformations(line.elements[e].local.length_m),
                rate: frame.deformation_rates(&element_values(line, e, velocity)),
                acceleration: frame.deformation_rates(&element_values(line, e, acceleration)),
            };
            let fv = self.local_damping[e] * s.rate;
            self.committed_power_w += fv.dot(&s.rate);
            let mut force = Vector12::zeros();
            frame.write_global_force(&fv, &mut force);
            add_force(line, e, &force, &mut self.committed_force);
            self.committed.push(s);
        }
        self.trial.clone_from(&self.committed);
        self.trial_force.clone_from(&self.committed_force);
        self.trial_power_w = self.committed_power_w;
    }

    /// The damping force at the end of a step of length `dt` from the committed state to
    /// `config`, per element in its co-rotated frame, into `out` (one per element): the
    /// local viscous force `f_v = a₁·K_l·ḋ₁`, its derivative `γ/(βΔt)·a₁·K_l` with respect to
    /// the local deformations (when `want` asks for the tangent; zero otherwise). Remembers
    /// the element rates and the power as the trial state. The assembly transforms `f_v`
    /// with the element's elastic force
    /// ([`crate::fem::assembly::assemble_with_local_forces`]), so the frame's tangent is
    /// built once per element, and sums its nodal force apart
    /// ([`crate::fem::assembly::Assembly::extra_force`]): the trial nodal damping force is
    /// that, given back by [`Self::set_trial_force`].
    pub(crate) fn local_forces(
        &mut self,
        line: &LineModel,
        config: &Configuration,
        (c, dt): (&Coefficients, f64),
        want: Want,
        out: &mut Vec<LocalForce>,
    ) {
        // In the CPU's widest vector build ([`riser_shared::simd`]).
        riser_shared::simd::dispatch(
            #[inline(always)]
            || {
                let c_d = c.gamma / (c.beta * dt);
                self.trial_power_w = 0.0;
                out.clear();
                for e in 0..line.elements.len() {
                    let frame = element_frame(line, config, e);
                    let s0 = &self.committed[e];
                    let d = frame.deformations(line.elements[e].local.length_m);
                    let mut s = DeformationState {
                        deformation: d,
                        rate: Vector7::zeros(),
                        acceleration: Vector7::zeros(),
                    };
                    for k in 0..7 {
                        let dq = d[k] - s0.deformation[k];
                        s.rate[k] = c.velocity(dt, dq, s0.rate[k], s0.acceleration[k]);
                        s.acceleration[k] = c.acceleration(dt, dq, s0.rate[k], s0.acceleration[k]);
                    }
                    let cl = &self.local_damping[e];
                    // nalgebra's product bit for bit, in this kernel's build (the operator
                    // was an out-of-line call in the baseline build).
                    let fv = Vector7::from(column_sum_product(cl, &s.rate.into()));
                    self.trial_power_w += fv.dot(&s.rate);
                    out.push(LocalForce {
                        frame,
                        force: fv,
                        tangent: if want.tangent() {
                            cl * c_d
                        } else {
                            Matrix7::zeros()
                        },
                    });
                    self.trial[e] = s;
                }
            },
        )
    }

    /// The damping force of a step (as [`Self::local_forces`]) transformed on its own and
    /// added to `out`'s residual and tangent, for a caller that assembles it apart from the
    /// elements.
    pub fn add_to(
        &mut self,
        line: &LineModel,
        config: &Configuration,
        c: &Coefficients,
        dt: f64,
        out: &mut Assembly,
    ) {
        let mut local = Vec::with_capacity(line.elements.len());
        self.local_forces(line, config, (c, dt), Want::Tangent, &mut local);
        self.trial_force.iter_mut().for_each(|f| *f = 0.0);
        for (e, x) in local.iter().enumerate() {
            let (force, tangent) = x.frame.global_force_and_tangent(&x.force, &x.tangent);
            add_force(line, e, &force, &mut out.residual);
            add_force(line, e, &force, &mut self.trial_force);
            add_tangent(line, e, &tangent, &mut out.tangent);
        }
    }

    /// The nodal damping force of the last evaluation, `nodal` (6 per node: the assembly's
    /// [`crate::fem::assembly::Assembly::extra_force`] of the local forces of
    /// [`Self::local_forces`]).
    pub(crate) fn set_trial_force(&mut self, nodal: &[f64]) {
        self.trial_force.copy_from_slice(nodal);
    }

    /// The nodal damping force at the last evaluation (6 per node).
    pub(crate) fn trial_force(&self) -> &[f64] {
        &self.trial_force
    }

    /// The last evaluation becomes the start of the next step.
    pub fn commit(&mut self) {
        self.committed.clone_from(&self.trial);
        self.committed_force.clone_from(&self.trial_force);
        self.committed_power_w = self.trial_power_w;
    }

    /// Nodal damping force at the committed state (6 per node).
    pub fn committed_force(&self) -> &[f64] {
        &self.committed_force
    }

    /// Power dissipated by the damping at the committed state, `Σ_e f_v·ḋ ≥ 0`, W.
    pub fn committed_power_w(&self) -> f64 {
        self.committed_power_w
    }
}

fn add_force(line: &LineModel, e: usize, force: &Vector12, out: &mut [f64]) {
    let [n1, n2] = line.mesh.elements[e].nodes;
    for k in 0..6 {
        out[DOF_PER_NODE * n1 + k] += force[k];
        out[DOF_PER_NODE * n2 + k] += force[6 + k];
    }
}

fn add_tangent(
    line: &LineModel,
    e: usize,
    k: &crate::fem::element::Matrix12,
    out: &mut LineMatrix,
) {
    out.add_element(line.mesh.elements[e].nodes, k);
}
