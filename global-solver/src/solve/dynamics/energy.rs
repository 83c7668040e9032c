//! Mechanical energy of a line state, for conservation checks: kinetic energy of the lumped
//! mass, strain energy of linear-elastic elements, and the potential of constant nodal
//! forces (weight in air or fully submerged, dead point loads); and the energy bookkeeping of
//! a run ([`EnergyBalance`]): the work of each kind of load, the stored strain and seabed
//! energy, the dissipation by damping, hysteresis and seabed friction, and the residual.

use super::excitation::HarmonicForce;
use super::stored_energy::{
    assembled_strain_energy_j, friction_spring_energy_j, seabed_normal_energy_j,
};
use super::work_by_kind::{ForcesByKind, Kind, Reach};
use super::DynamicProblem;
use crate::fem::assembly::Assembly;
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::line_model::LineModel;
use crate::solve::linear::dot;

/// Strain energy of the elements in `a` (section forces of the evaluated state), J, for
/// linear-elastic laws: `N²·l/(2EA) + T²·l/(2GJ) + ½∫M·κ ds`, the last by Simpson's rule on
/// the end and mid values (exact: M and κ are linear along the element).
pub fn strain_energy_j(line: &LineModel, a: &Assembly) -> f64 {
    line.elements
        .iter()
        .zip(&a.sections)
        .map(|(e, s)| {
            let p = &e.local;
            let l = p.length_m;
            let axial = s.effective_tension_n.powi(2) * l / (2.0 * p.ea_n);
            let torsion = s.torque_nm.powi(2) * l / (2.0 * p.gj_nm2);
            let mk = |k: usize| {
                s.moment_nm[k][0] * s.curvature_per_m[k][0]
                    + s.moment_nm[k][1] * s.curvature_per_m[k][1]
            };
            let bending = 0.5 * l / 6.0 * (mk(0) + 4.0 * mk(1) + mk(2));
            axial + torsion + bending
        })
        .sum()
}

/// The energy bookkeeping of a dynamic run (`summary.json` `dynamics.energy`), integrated
/// step by step with the trapezoidal rule over the steps' increments Δq (translations and
/// the incremental rotation vectors log(R₁·R₀ᵀ), as the integrator takes them):
///
/// - `support_work_j` = Σ Δq·R̄ at the held DOFs, R = M·a + C·v + f_int − f_ext the force of
///   the supports on the line (the step's residual there; imposed end motions: the reaction
///   power integrated);
/// - `load_work_less_internal_work_j` = Σ Δq·(f_ext − f_int)‾ over every DOF, all loads in
///   one figure (kept: the balance of the step's own residual);
/// - the work of each external load on its own ([`super::work_by_kind`]), Σ Δq·f̄_kind:
///   `gravity_work_j` (= −Δ of the potential Σ m·g·z), `buoyancy_work_j` (still water; with
///   waves the buoyancy under the instantaneous surface is the sea's), `point_load_work_j`
///   (point loads at their dynamic factors and the harmonic forces), `hydrodynamic_work_j`
///   (drag with the relative velocity and the fluid inertia: dissipative in still water,
///   an input with current or waves), `seabed_normal_work_j`, `seabed_friction_work_j`
///   (≤ 0), `end_spring_work_j`; their sum `external_work_j`, and `internal_work_j` =
///   Σ Δq·f̄_int (≈ ΔΨ + hysteresis);
/// - the stored energies at the start and the end ([`super::stored_energy`]): the strain
///   energy Ψ of the elements (`strain_energy_start_j`, `strain_energy_end_j`) and the
///   seabed's (`seabed_stored_start_j`, `seabed_stored_end_j`: normal penalty and friction
///   springs); `seabed_friction_dissipated_j` = −W_friction − Δ(friction spring energy);
/// - `rayleigh_damping_dissipated_j` = Σ Δq·(C·v)‾ (mass-proportional and objective
///   stiffness-proportional parts);
/// - `hysteresis_dissipated_j`: the slider friction work of the hysteretic bending law
///   between the committed states of consecutive steps
///   ([`crate::fem::section_law::element_dissipation_j`]; zero for the other laws);
/// - `kinetic_change_j` = Σ ΔK per step, K = ½·vᵀ·M·v with the step's mass (frozen over the
///   step, as the integrator holds it);
/// - `numerical_dissipation_j`, the residual of the balance
///   support + Σ_loads W = ΔK + ΔΨ + ΔU_seabed + Rayleigh + hysteresis + friction
///   dissipation + numerical (Σ_loads over every load but the seabed, whose energy is on the
///   right):
///   what the scheme itself dissipates. For average acceleration (Newmark γ = ½, β = ¼) the
///   step's equation holds at both ends of each step and Δq = Δt·(v₀ + v₁)/2, Δv =
///   Δt·(a₀ + a₁)/2, so Δq·M·(a₀ + a₁)/2 = ΔK exactly and the residual is the Newton
///   tolerance plus the trapezoidal rule's error on the internal and contact work against the
///   stored energies, O(Δq³) per step (Hughes 1987, *The Finite Element Method*, §9.3; Krenk
///   2006, *Energy conservation in Newmark based time integration algorithms*, CMAME 195);
///   generalised-α and γ > ½ dissipate the high frequencies: positive. The step equations'
///   own balance, with the trapezoidal internal work in place of ΔΨ + hysteresis, is
///   `discrete_residual_j` (zero to the Newton tolerance for average acceleration, the
///   `numerical_dissipation_j` of earlier versions). Subdivided steps are
///   integrated substep by substep when the substeps are recorded too
///   ([`super::StepObserver::on_substep`]; the dynamics writer does);
/// - `balance_error` = numerical / `gross_input_work_j`, the sum over the steps of the
///   magnitudes of the flows (support work, load less internal work, damping, hysteresis):
///   a scale that does not vanish when the flows cancel (a quasi-static hysteretic cycle
///   turns the load's work into hysteresis with little net).
///
/// Cost per step: two products with the mass matrix, the elements' strain energy (from the
/// section forces and chord lengths of the step's evaluation), the
/// seabed's penalty energy on the elements in contact and the friction at the nodes in
/// contact; the internal and seabed forces are the step's own last evaluation's
/// ([`super::work_by_kind`]), not evaluated again.
#[derive(Debug, Clone, Default)]
pub struct EnergyBalance {
    /// The last state recorded (None before the start state).
    previous: Option<EnergySnapshot>,
    totals: EnergySummary,
    /// Work space: M·v₀, M·v₁, Δq, the objective damping force and the support force now.
    mv0: Vec<f64>,
    mv1: Vec<f64>,
    dq: Vec<f64>,
    stiffness_force: Vec<f64>,
    support_now: Vec<f64>,
    /// The committed section states of the last step (lines with a hysteretic law only).
    previous_sections: Vec<crate::fem::state::ElementState>,
    /// The harmonic forces of the run (their work is the point loads').
    harmonic: Vec<HarmonicForce>,
    /// The forces by kind at the last recorded state and at this one.
    forces_before: ForcesByKind,
    forces_now: ForcesByKind,
    /// The friction springs' energy at the start state and now, J.
    friction_spring_start_j: f64,
    friction_spring_now_j: f64,
}

/// What the next step's trapezoid needs of the last one.
#[derive(Debug, Clone)]
struct EnergySnapshot {
    config: Configuration,
    velocity: Vec<f64>,
    static_residual: Vec<f64>,
    /// The support force at the held DOFs (zero elsewhere).
    support_force: Vec<f64>,
    stiffness_damping_force: Vec<f64>,
}

/// The energy block of `summary.json` (see [`EnergyBalance`]), J.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct EnergySummary {
    pub kinetic_start_j: f64,
    pub kinetic_end_j: f64,
    pub kinetic_change_j: f64,
    pub support_work_j: f64,
    pub load_work_less_internal_work_j: f64,
    pub rayleigh_damping_dissipated_j: f64,
    pub hysteresis_dissipated_j: f64,
    pub numerical_dissipation_j: f64,
    pub gross_input_work_j: f64,
    pub balance_error: f64,
    /// What `numerical_dissipation_j` should be for the scheme.
    pub expected: String,
    pub gravity_work_j: f64,
    pub buoyancy_work_j: f64,
    pub point_load_work_j: f64,
    pub hydrodynamic_work_j: f64,
    pub seabed_normal_work_j: f64,
    pub seabed_friction_work_j: f64,
    pub end_spring_work_j: f64,
    /// Σ of the works above.
    pub external_work_j: f64,
    /// Σ Δq·f̄_int, ≈ the change of strain energy plus the hysteresis.
    pub internal_work_j: f64,
    pub strain_energy_start_j: f64,
    pub strain_energy_end_j: f64,
    pub strain_energy_change_j: f64,
    /// Normal penalty and friction springs.
    pub seabed_stored_start_j: f64,
    pub seabed_stored_end_j: f64,
    pub seabed_stored_change_j: f64,
    /// −W_friction − Δ(friction spring energy), ≥ 0.
    pub seabed_friction_dissipated_j: f64,
    /// The residual of the step equations' own work balance, support + (load − internal)
    /// − ΔK − Rayleigh: zero to the Newton tolerance for average acceleration (the
    /// trapezoidal internal work in place of ΔΨ + hysteresis).
    pub discrete_residual_j: f64,
    /// `discrete_residual_j` / `gross_input_work_j`.
    pub discrete_balance_error: f64,
}

impl EnergyBalance {
    /// A balance that also accounts the work of the run's harmonic forces `harmonic` as
    /// point-load work (without them it is part of `hydrodynamic_work_j`).
    pub(crate) fn with_harmonic_forces(harmonic: Vec<HarmonicForce>) -> Self {
        EnergyBalance {
            harmonic,
            ..Default::default()
        }
    }

    /// Account for the converged state of `view` (call at the start state, after every
    /// nominal step and after every substep of a subdivided one, as a
    /// [`super::StepObserver`] is called). `view.assembly` must be the evaluation at
    /// `view.state.config`, as the time loop passes it (Newton's last evaluation is at the
    /// converged configuration): its internal force, seabed force and section forces are
    /// the bookkeeping's.
    pub fn record(&mut self, p: &DynamicProblem<'_>, view: &super::StepView<'_>) {
        let s = view.state;
        let n = s.velocity.len();
        let a0 = p.damping.mass_coefficient_per_s;
        let held = &p.statics.constrained;
        match &p.damping.stiffness_part {
            Some(k) => {
                self.stiffness_force.clear();
                self.stiffness_force.extend_from_slice(k.committed_force());
            }
            // Zero from its first sizing: swapped only with the snapshot's, zero too.
            None => self.stiffness_force.resize(n, 0.0),
        }
        self.forces_now
            .evaluate(p, &s.config, s.time_s, view.assembly, &self.harmonic);
        self.record_stored(p, &s.config, view.assembly);
        self.mv1.resize(n, 0.0);
        p.mass_times(&s.velocity, &mut self.mv1);
        let k1 = 0.5 * dot(&s.velocity, &self.mv1);
        // The support force: the step's residual at the held DOFs; at the start state (whose
        // evaluation has no inertia) M·a + C·v + f_int − f_ext.
        // (Every entry written: the buffer is the one of two steps ago.)
        let mut support_force = std::mem::take(&mut self.support_now);
        support_force.resize(n, 0.0);
        if let Some(prev) = &self.previous {
            for (i, f) in support_force.iter_mut().enumerate() {
                *f = if held[i] {
                    view.assembly.residual[i]
                } else {
                    0.0
                };
            }
            self.mv0.resize(n, 0.0);
            p.mass_times(&prev.velocity, &mut self.mv0);
            let k0 = 0.5 * dot(&prev.velocity, &self.mv0);
            increments(&prev.config, &s.config, &mut self.dq);
            let (load, damping) = step_balance(
                &self.dq,
                [&prev.static_residual, &s.static_residual],
                [&self.mv0, &self.mv1],
                a0,
                [&prev.stiffness_damping_force, &self.stiffness_force],
            );
            let support: f64 = (0..n)
                .filter(|&i| held[i])
                .map(|i| self.dq[i] * 0.5 * (prev.support_force[i] + support_force[i]))
                .sum();
            let t = &mut self.totals;
            t.support_work_j += support;
            t.load_work_less_internal_work_j += load;
            t.rayleigh_damping_dissipated_j += damping;
            t.kinetic_change_j += k1 - k0;
            t.gross_input_work_j += support.abs() + load.abs() + damping.abs();
            self.record_work_by_kind(load);
        } else {
            let mut ma = vec![0.0; n];
            p.mass_times(&s.acceleration, &mut ma);
            for (i, f) in support_force.iter_mut().enumerate() {
                *f = if held[i] {
                    ma[i] + a0 * self.mv1[i] + self.stiffness_force[i] + s.static_residual[i]
                } else {
                    0.0
                };
            }
            self.totals.kinetic_start_j = k1;
        }
        std::mem::swap(&mut self.forces_before, &mut self.forces_now);
        self.totals.kinetic_end_j = k1;
        self.record_hysteresis(p, view);
        match &mut self.previous {
            Some(prev) => {
                prev.config.positions.clone_from(&s.config.positions);
                prev.config.rotations.clone_from(&s.config.rotations);
                prev.velocity.clone_from(&s.velocity);
                prev.static_residual.clone_from(&s.static_residual);
                self.support_now = std::mem::replace(&mut prev.support_force, support_force);
                std::mem::swap(&mut prev.stiffness_damping_force, &mut self.stiffness_force);
            }
            None => {
                self.previous = Some(EnergySnapshot {
                    config: s.config.clone(),
                    velocity: s.velocity.clone(),
                    static_residual: s.static_residual.clone(),
                    support_force,
                    stiffness_damping_force: self.stiffness_force.clone(),
                })
            }
        }
    }

    /// The stored energies at `config` (strain, seabed) with the evaluation `a` there: the
    /// start values at the first call, the end values at every call.
    fn record_stored(&mut self, p: &DynamicProblem<'_>, config: &Configuration, a: &Assembly) {
        let line = p.statics.line;
        let state = &p.statics.state;
        let strain = assembled_strain_energy_j(line, a, &state.elements.committed);
        let friction = friction_spring_energy_j(line, config, &state.nodes.committed, &a.seabed);
        let seabed =
            seabed_normal_energy_j(line, config, Some(a.seabed.contact_length_m())) + friction;
        let t = &mut self.totals;
        if self.previous.is_none() {
            t.strain_energy_start_j = strain;
            t.seabed_stored_start_j = seabed;
            self.friction_spring_start_j = friction;
        }
        t.strain_energy_end_j = strain;
        t.seabed_stored_end_j = seabed;
        self.friction_spring_now_j = friction;
    }

    /// The trapezoidal work of every kind of force over the step `self.dq`, between the
    /// forces of the last state (`forces_before`) and of this one (`forces_now`), and the
    /// sea's as the remainder (module [`super::work_by_kind`]): with `load` = −Σ Δq·r̄ the
    /// step's load less internal work, W_sea = W_int + load − Σ_kinds W_kind.
    ///
    /// Only the DOFs where either force may be non-zero ([`Reach`]) are summed: the terms
    /// left out are ±0 (finite Δq).
    fn record_work_by_kind(&mut self, load: f64) {
        let work = |k: Kind| -> f64 {
            let reach = self.forces_before.reach(k).max(self.forces_now.reach(k));
            trapezoidal_work(
                &self.dq,
                self.forces_before.of(k),
                self.forces_now.of(k),
                reach,
            )
        };
        let w = [
            Kind::Gravity,
            Kind::Buoyancy,
            Kind::PointLoads,
            Kind::SeabedNormal,
            Kind::SeabedFriction,
            Kind::EndSprings,
        ]
        .map(work);
        let internal = work(Kind::Internal);
        let t = &mut self.totals;
        t.gravity_work_j += w[0];
        t.buoyancy_work_j += w[1];
        t.point_load_work_j += w[2];
        t.seabed_normal_work_j += w[3];
        t.seabed_friction_work_j += w[4];
        t.end_spring_work_j += w[5];
        t.internal_work_j += internal;
        t.hydrodynamic_work_j += internal + load - w.iter().sum::<f64>();
    }

    /// The bending hysteresis dissipated since the last recorded state.
    fn record_hysteresis(&mut self, p: &DynamicProblem<'_>, view: &super::StepView<'_>) {
        let line = p.statics.line;
        if !line.elements.iter().any(|e| e.local.law.is_hysteretic()) {
            return;
        }
        let states = &p.statics.state.elements.committed;
        if self.previous.is_some() {
            for (i, e) in line.elements.iter().enumerate() {
                if e.local.law.is_hysteretic() {
                    let d = crate::fem::section_law::element_dissipation_j(
                        &e.local.law,
                        e.local.length_m,
                        &self.previous_sections[i].sections,
                        &states[i].sections,
                        view.assembly.sections[i].effective_tension_n,
                    );
                    self.totals.hysteresis_dissipated_j += d;
                    self.totals.gross_input_work_j += d.abs();
                }
            }
        }
        self.previous_sections.clone_from(states);
    }

    /// The totals so far, with the residual and what it should be for `scheme`.
    pub fn summary(&self, scheme: super::Scheme) -> EnergySummary {
        let mut t = self.totals.clone();
        t.strain_energy_change_j = t.strain_energy_end_j - t.strain_energy_start_j;
        t.seabed_stored_change_j = t.seabed_stored_end_j - t.seabed_stored_start_j;
        t.seabed_friction_dissipated_j =
            -t.seabed_friction_work_j - (self.friction_spring_now_j - self.friction_spring_start_j);
        let loads_off_seabed = t.gravity_work_j
            + t.buoyancy_work_j
            + t.point_load_work_j
            + t.hydrodynamic_work_j
            + t.end_spring_work_j;
        t.external_work_j = loads_off_seabed + t.seabed_normal_work_j + t.seabed_friction_work_j;
        t.discrete_residual_j = t.support_work_j + t.load_work_less_internal_work_j
            - t.kinetic_change_j
            - t.rayleigh_damping_dissipated_j;
        t.numerical_dissipation_j = t.support_work_j + loads_off_seabed
            - t.kinetic_change_j
            - t.strain_energy_change_j
            - t.seabed_stored_change_j
            - t.rayleigh_damping_dissipated_j
            - t.hysteresis_dissipated_j
            - t.seabed_friction_dissipated_j;
        let gross = t.gross_input_work_j;
        let relative = |x: f64| {
            if gross > 0.0 {
                x / gross
            } else {
                0.0
            }
        };
        t.balance_error = relative(t.numerical_dissipation_j);
        t.discrete_balance_error = relative(t.discrete_residual_j);
        let average_acceleration = matches!(
            scheme,
            super::Scheme::Newmark { beta, gamma } if (gamma - 0.5).abs() < 1e-12 && (beta - 0.25).abs() < 1e-12
        );
        t.expected = if average_acceleration {
            "zero up to the Newton tolerance (average acceleration conserves the discrete energy)"
        } else {
            "positive: the scheme's numerical damping of the high frequencies"
        }
        .into();
        t
    }
}

/// The trapezoidal work `Σ Δq·½(f₀ + f₁)` of a force `f0` → `f1` over the increments `dq`,
/// over the DOFs where either force may be non-zero (`reach`; see
/// [`EnergyBalance::record_work_by_kind`] for why the others can be left out).
fn trapezoidal_work(dq: &[f64], f0: &[f64], f1: &[f64], reach: Reach) -> f64 {
    match reach {
        Reach::Nowhere => 0.0,
        Reach::Vertical => {
            let term = |i: usize| dq[i] * 0.5 * (f0[i] + f1[i]);
            (2..dq.len()).step_by(DOF_PER_NODE).map(term).sum()
        }
        Reach::Anywhere => 0.5 * lane_sum(dq, [f0, f1], |d, [a, b]| d * (a + b)),
    }
}

/// The step's load less internal work `−Σ Δq·r̄` and the damping dissipation
/// `Σ Δq·(C·v)‾`, with r the static residuals `r`, `mv` the products M·v and `kv` the
/// objective stiffness-proportional damping forces at the two ends of the step
/// (C·v = a₀·M·v + kv; [`EnergyBalance`]), by the trapezoidal rule.
fn step_balance(
    dq: &[f64],
    r: [&[f64]; 2],
    mv: [&[f64]; 2],
    a0: f64,
    kv: [&[f64]; 2],
) -> (f64, f64) {
    let load = -0.5 * lane_sum(dq, r, |d, [a, b]| d * (a + b));
    let damping = 0.5
        * lane_sum(dq, [mv[0], mv[1], kv[0], kv[1]], |d, [m0, m1, k0, k1]| {
            d * (a0 * (m0 + m1) + k0 + k1)
        });
    (load, damping)
}

/// `Σᵢ term(dqᵢ, [fᵢ…])` over the DOFs, in four partial sums over i mod 4 added at the end
/// (the additions of consecutive terms do not wait on each other; the order is fixed, so
/// the sum is the same on every run).
fn lane_sum<const K: usize>(
    dq: &[f64],
    f: [&[f64]; K],
    term: impl Fn(f64, [f64; K]) -> f64,
) -> f64 {
    const LANES: usize = 4;
    let n = dq.len();
    assert!(f.iter().all(|v| v.len() == n), "one entry per DOF");
    let mut acc = [0.0; LANES];
    let whole = n - n % LANES;
    for i in (0..whole).step_by(LANES) {
        for (k, a) in acc.iter_mut().enumerate() {
            *a += term(dq[i + k], f.map(|v| v[i + k]));
        }
    }
    let tail: f64 = (whole..n).map(|i| term(dq[i], f.map(|v| v[i]))).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// The step's increments, 6 per node: Δx and the spatial rotation vector log(R₁·R₀ᵀ).
fn increments(from: &Configuration, to: &Configuration, dq: &mut Vec<f64>) {
    // Every entry is written below: sized, not zeroed.
    dq.resize(DOF_PER_NODE * to.node_count(), 0.0);
    for n in 0..to.node_count() {
        let o = DOF_PER_NODE * n;
        let dx = to.positions[n] - from.positions[n];
        let th = crate::fem::rotation::log_map(&(to.rotations[n] * from.rotations[n].inverse()));
        dq[o..o + 3].copy_from_slice(dx.as_slice());
        dq[o + 3..o + 6].copy_from_slice(th.as_slice());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The work summed over a kind's reach only, added to running totals, equals the sum over
    /// every DOF: bit for bit for forces zero (+0.0 and −0.0) off the z DOFs or everywhere,
    /// to round-off (1e-14 of the sum of the terms' magnitudes: the four partial sums of
    /// [`lane_sum`]) for forces anywhere; increments of both signs, 42 DOFs (two past the
    /// last whole group of four), totals starting at +0.0 and accumulated over several steps.
    #[test]
    fn work_over_the_reach_is_the_full_sum() {
        let n = 6 * 7;
        let full = |dq: &[f64], f0: &[f64], f1: &[f64]| -> f64 {
            dq.iter()
                .zip(f0.iter().zip(f1))
                .map(|(d, (a, b))| d * 0.5 * (a + b))
                .sum()
        };
        let (mut reach_total, mut full_total, mut scale) = ([0.0; 3], [0.0; 3], 0.0);
        for step in 0..5 {
            let dq: Vec<f64> = (0..n)
                .map(|i| (0.7 * (i + step) as f64).sin() * 1e-3)
                .collect();
            let wave = |i: usize, s: usize| 1e3 * (0.31 * (i * 3 + s) as f64).cos();
            let vertical = |s: usize| -> Vec<f64> {
                (0..n)
                    .map(|i| match i % 6 {
                        2 => wave(i, s),
                        1 => -0.0,
                        _ => 0.0,
                    })
                    .collect()
            };
            let zeros: Vec<f64> = (0..n)
                .map(|i| if i % 2 == 0 { 0.0 } else { -0.0 })
                .collect();
            let any: Vec<Vec<f64>> = (0..2)
                .map(|s| (0..n).map(|i| wave(i, s + step)).collect())
                .collect();
            let cases = [
                (vertical(step), vertical(step + 1), Reach::Vertical),
                (zeros.clone(), zeros.clone(), Reach::Nowhere),
                (any[0].clone(), any[1].clone(), Reach::Anywhere),
            ];
            for (c, (f0, f1, reach)) in cases.iter().enumerate() {
                reach_total[c] += trapezoidal_work(&dq, f0, f1, *reach);
                full_total[c] += full(&dq, f0, f1);
                if *reach == Reach::Anywhere {
                    scale += (0..n).map(|i| (dq[i] * (f0[i] + f1[i])).abs()).sum::<f64>();
                    let error = (reach_total[c] - full_total[c]).abs();
                    assert!(error <= 1e-14 * scale, "{error} of {scale}");
                } else {
                    assert_eq!(
                        reach_total[c].to_bits(),
                        full_total[c].to_bits(),
                        "{reach:?}"
                    );
                }
            }
        }
        assert!(reach_total[0] != 0.0 && reach_total[2] != 0.0);
    }
}
