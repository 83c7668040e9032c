//! One time step as a [`NewtonSystem`]: the static problem (internal forces, weight,
//! point loads, seabed — everything [`StaticProblem`] assembles) plus the time-varying loads,
//! the inertia and the damping of the generalised-α / Newmark step ([`super::scheme`]).
//!
//! Divided by (1 − α_f), the step's equation is, per DOF,
//!
//! ```text
//! r(q) = f_int(q) − f_ext(t₁) + C·v₁ + (1−α_m)/(1−α_f)·M·a₁ + p_n = 0,
//! p_n  = [α_m·M·a_n + α_f·(C·v_n + f_int(q_n) − f_ext(t_n))]/(1 − α_f)
//! ```
//!
//! with v₁, a₁ from Newmark's relations in the step's increment Δq. For a rotational DOF the
//! increment is the spatial incremental rotation vector of the node, θ = log(R·R_nᵀ), taken
//! from the configuration itself (never a sum of corrections), so R₁ = exp(θ̂)·R_n exactly and
//! nothing drifts under large rotation; v, a are the spatial angular velocity and
//! acceleration. With the isotropic lumped rotary inertia J·I the rotational inertia is
//! J·α (no gyroscopic term).
//!
//! Tangent: `K + c_d·C + c_m·M` with `c_m = (1−α_m)/((1−α_f)·β·Δt²)`, `c_d = γ/(β·Δt)`; on a
//! rotational DOF the mass block is `c_m·J·T_s⁻¹(θ)` (∂θ/∂δw = T_s⁻¹(θ), exact). The
//! stiffness-proportional damping acts on the elements' co-rotated deformation rates
//! ([`super::objective_damping`]), with its exact tangent.
//!
//! At held DOFs the residual is the support reaction: there the plain end-of-step
//! `f_int − f_ext + C·v₁ + M·a₁`, with v₁, a₁ of the prescribed motion (exact derivatives).

use super::damping::RayleighDamping;
use super::excitation::{EndMotion, HarmonicForce};
use super::mass::{ElementMass, NodalMass};
use super::scheme::Coefficients;
use crate::fem::assembly::{Assembly, PARALLEL_MIN_ELEMENTS};
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::element::LocalForce;
use crate::fem::evaluation::Want;
use crate::fem::tangent_refresh::TangentPass;
use crate::solve::linear::{LineFactorisation, LineMatrix};
use crate::solve::statics::newton::NewtonScratch;
use crate::solve::statics::StaticProblem;
use nalgebra::Vector3;

mod inertia;
#[cfg(test)]
mod iteration_matrix_tests;
#[cfg(test)]
mod mass_tests;
#[cfg(test)]
mod observed_system;
mod refresh;
#[cfg(test)]
mod residual_only_tests;
mod restart;
mod start;
mod step;
#[cfg(test)]
mod step_correction_tests;
#[cfg(test)]
mod tangent_refresh_tests;

/// The converged state at the start of a step.
#[derive(Debug, PartialEq)]
pub struct StepState {
    pub time_s: f64,
    pub config: Configuration,
    /// 6 per node: translational velocity (m/s) and spatial angular velocity (rad/s).
    pub velocity: Vec<f64>,
    /// 6 per node: m/s² and rad/s².
    pub acceleration: Vec<f64>,
    /// `f_int − f_ext` at this time (every load, no inertia or damping), N and N·m.
    pub static_residual: Vec<f64>,
}

impl Clone for StepState {
    fn clone(&self) -> Self {
        Self {
            time_s: self.time_s,
            config: self.config.clone(),
            velocity: self.velocity.clone(),
            acceleration: self.acceleration.clone(),
            static_residual: self.static_residual.clone(),
        }
    }

    /// Copies into the existing vectors (no allocation once sized).
    fn clone_from(&mut self, s: &Self) {
        self.time_s = s.time_s;
        self.config.positions.clone_from(&s.config.positions);
        self.config.rotations.clone_from(&s.config.rotations);
        self.velocity.clone_from(&s.velocity);
        self.acceleration.clone_from(&s.acceleration);
        self.static_residual.clone_from(&s.static_residual);
    }
}

/// What a time-varying load sees.
#[derive(Debug, Clone, Copy)]
pub struct LoadContext<'x> {
    pub time_s: f64,
    pub config: &'x Configuration,
    /// 6 per node, the trial end-of-step velocities.
    pub velocity: &'x [f64],
}

/// Where a time-varying load adds its force and derivatives (residual `f_int − f_ext`).
/// When the evaluation wants no tangent ([`Want::Residual`]) the derivatives are ignored,
/// and a load may skip computing them ([`Self::want`]).
pub struct LoadOutput<'x> {
    residual: &'x mut [f64],
    tangent: &'x mut LineMatrix,
    velocity_factor: f64,
    want: Want,
}

impl LoadOutput<'_> {
    /// What the evaluation wants: the forces always, the derivatives only with
    /// [`Want::Tangent`].
    #[inline]
    pub(crate) fn want(&self) -> Want {
        self.want
    }

    /// An external force (or moment) `f` on DOF `dof`.
    pub(crate) fn add_force(&mut self, dof: usize, f: f64) {
        self.residual[dof] -= f;
    }

    /// ∂f_ext[i]/∂q[j].
    pub(crate) fn add_d_force_d_position(&mut self, i: usize, j: usize, d: f64) {
        if !self.want.tangent() {
            return;
        }
        self.tangent.add(i, j, -d);
    }

    /// ∂f_ext/∂q and ∂f_ext/∂v on the 3×3 block at DOFs `(i₀, j₀)` (a node's translations or
    /// rotations, [`LineMatrix::add_block3_twice`]): `d_x[(r, c)]` = ∂f_ext[i₀ + r]/∂q[j₀ + c],
    /// `d_v` the same for the velocities (enters the tangent times γ/(β·Δt)). One pass over
    /// the block: each entry gets −∂f/∂q then −γ/(β·Δt)·∂f/∂v, in that order. An exact zero
    /// leaves its entry as it is (as a skipped [`Self::add_d_force_d_position`]).
    #[inline]
    pub(crate) fn add_d_force_d_position_and_velocity_block3(
        &mut self,
        i0: usize,
        j0: usize,
        d_x: &nalgebra::Matrix3<f64>,
        d_v: &nalgebra::Matrix3<f64>,
    ) {
        if !self.want.tangent() {
            return;
        }
        let vf = self.velocity_factor;
        let x = d_x.map(negated_or_identity);
        let v = d_v.map(|x| negated_or_identity(vf * x));
        self.tangent
            .add_block3_twice(i0, j0, |r, c| x[(r, c)], |r, c| v[(r, c)]);
    }
}

/// `−x`, or −0 (the identity of addition: `y + (−0) = y` for every y, −0 included) when
/// `x` is a zero of either sign: `x + 0` turns −0 into +0 and leaves every other x as it is,
/// so no comparison is needed.
#[inline]
fn negated_or_identity(x: f64) -> f64 {
    -(x + 0.0)
}

/// A time-varying external load (harmonic forces here; velocity-dependent loads such as
/// drag plug in the same way).
pub trait DynamicLoad {
    fn apply(&self, ctx: &LoadContext<'_>, out: &mut LoadOutput<'_>);

    /// Called once per step with its end time and the predicted configuration, before the
    /// Newton iterations (e.g. to evaluate the waves once per step). Default: nothing.
    fn begin_step(&mut self, _time_s: f64, _predicted: &Configuration) {}
}

impl DynamicLoad for HarmonicForce {
    fn apply(&self, ctx: &LoadContext<'_>, out: &mut LoadOutput<'_>) {
        let f = self.force_n(ctx.time_s);
        for &(node, w) in &self.shares {
            for k in 0..3 {
                out.add_force(DOF_PER_NODE * node + k, w * f[k]);
            }
        }
    }
}

/// A held node whose position follows a prescribed motion.
pub struct MovingEnd<'a> {
    pub node: usize,
    /// Static position, m.
    pub static_position_m: Vector3<f64>,
    pub motion: Box<dyn EndMotion + 'a>,
}

/// The first guess of a step's increment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Predictor {
    /// Δq = Δt·v_n + ½Δt²·a_n + ⅙Δt³·j_n, the Taylor series to third order with the jerk
    /// of the last step, j_n = (a_n − a_{n−1})/(t_n − t_{n−1}) (constant acceleration on
    /// the first step, with no history). Not the default: on the 500 m touchdown riser
    /// (`bench/touchdown_500m.py`, 60 s at Δt 0.1 s) it takes 6.5 % fewer Newton
    /// iterations than constant acceleration at 200 elements (2441 against 2611), 2 % at
    /// 100, but on the shipped hysteretic `pure-vibration` example 8 % more, with 102
    /// subdivided steps instead of 27 (BENCHMARKS.md).
    ExtrapolatedAcceleration,
    /// Δq = Δt·v_n + ½Δt²·a_n: third-order accurate on smooth motion; the default of the
    /// dissipative schemes.
    ConstantAcceleration,
    /// Δq = Δt·v_n: the default of non-dissipative schemes (average acceleration keeps
    /// the accelerations of unresolved stiff modes, e.g. axial, ringing at full amplitude
    /// forever, which makes a_n useless for extrapolation).
    ConstantVelocity,
    /// Δq = 0.
    ConstantDisplacement,
}

impl Predictor {
    /// The default for a scheme: constant acceleration when it damps high frequencies
    /// (γ > ½ or α_m, α_f ≠ 0), constant velocity otherwise.
    fn for_scheme(c: &Coefficients) -> Self {
        if c.gamma > 0.5 + 1e-12 || c.alpha_m != 0.0 || c.alpha_f != 0.0 {
            Predictor::ConstantAcceleration
        } else {
            Predictor::ConstantVelocity
        }
    }

    /// The predicted increment of one DOF with velocity `v`, acceleration `a` and, when
    /// known, the jerk `j` of the last step.
    pub fn increment(self, c: &Coefficients, dt: f64, v: f64, a: f64, j: Option<f64>) -> f64 {
        match self {
            Predictor::ExtrapolatedAcceleration => {
                c.predictor(dt, v, a) + j.map_or(0.0, |j| dt * dt * dt * j / 6.0)
            }
            Predictor::ConstantAcceleration => c.predictor(dt, v, a),
            Predictor::ConstantVelocity => dt * v,
            Predictor::ConstantDisplacement => 0.0,
        }
    }
}

/// A line in dynamics.
pub struct DynamicProblem<'a> {
    pub predictor: Predictor,
    /// Correct every Newton and chord step to the chord lengths of the linearisation it was
    /// solved with (the default; off only to measure what it saves).
    pub step_correction: bool,
    /// Offer Newton its chord steps ([`NewtonSystem::kept_factorisation`]): on unless a
    /// section law is hysteretic — there a slider that begins to slip changes the tangent
    /// by far more than the small last correction suggests (on the shipped hysteretic
    /// examples chord steps cost iterations and subdivided steps).
    ///
    /// [`NewtonSystem::kept_factorisation`]: crate::solve::statics::NewtonSystem::kept_factorisation
    pub chord_steps: bool,
    /// Refresh the iteration matrix element by element after a step's first one
    /// ([`crate::fem::tangent_refresh`]): on when a section law is hysteretic (where chord
    /// steps are off) and the line is below [`PARALLEL_MIN_ELEMENTS`] elements (its element
    /// loop serial, so that a run is the same at any thread count).
    pub tangent_refresh: bool,
    /// Internal forces, weight, point loads at their dynamic factors, seabed, history state.
    pub statics: StaticProblem<'a>,
    pub coefficients: Coefficients,
    pub damping: RayleighDamping,
    pub element_masses: Vec<ElementMass>,
    pub loads: Vec<Box<dyn DynamicLoad + 'a>>,
    pub moving_ends: Vec<MovingEnd<'a>>,
    /// Lumped mass of the current step (the weight's distribution and, with lumped mass,
    /// the inertia).
    pub mass: Vec<NodalMass>,
    /// Use the consistent (Hermite) element mass ([`super::consistent_mass`]) for the
    /// inertia; otherwise the lumped `mass`.
    pub consistent_mass: bool,
    /// Global consistent mass of every element at the start of the step.
    element_mass_matrices: Vec<crate::fem::element::Matrix12>,
    /// The sea whose instantaneous surface bounds the wet part carrying added mass (None:
    /// still water, z = 0).
    pub wave_surface: Option<crate::loads::hydro::SeaState>,
    step: Step,
    work: Work,
    evaluations: EvaluationCounts,
}

/// How many times a [`DynamicProblem`] was evaluated since it was built, with its iteration
/// matrix and without it (every evaluation: the start state's, the Newton iterates', the
/// line searches', and those of the attempts a failed step undid). The cost of a run is
/// about one tangent evaluation plus its factorisation per `with_tangent` and ≈ 0.44 of
/// that per `residual_only` (BENCHMARKS.md, session 11).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EvaluationCounts {
    /// Evaluations with the iteration matrix ([`Want::Tangent`]) computed in full.
    pub with_tangent: u64,
    /// Evaluations with the iteration matrix refreshed where an element's tangent went
    /// stale ([`DynamicProblem::tangent_refresh`]): a residual-only evaluation plus the
    /// tangents of `refreshed_elements` elements in all.
    pub with_refreshed_tangent: u64,
    /// Elements whose tangent the refreshed evaluations recomputed, in all.
    pub refreshed_elements: u64,
    /// Evaluations of the residual alone ([`Want::Residual`]).
    pub residual_only: u64,
    /// Elements of the line.
    pub line_elements: u64,
}

impl EvaluationCounts {
    /// The share of the line's elements whose tangent a refreshed evaluation recomputed, on
    /// average (0 without refreshed evaluations).
    pub fn refreshed_element_fraction(&self) -> f64 {
        let refreshes = self.with_refreshed_tangent * self.line_elements;
        if refreshes == 0 {
            return 0.0;
        }
        self.refreshed_elements as f64 / refreshes as f64
    }
}

/// Data of the step being solved.
#[derive(Debug, Clone, Default)]
struct Step {
    dt: f64,
    time_s: f64,
    start: Option<StepState>,
    /// p_n (zero at held DOFs).
    constant_part: Vec<f64>,
}

/// Per-evaluation work space.
#[derive(Debug, Clone, Default)]
struct Work {
    v1: Vec<f64>,
    a1: Vec<f64>,
    theta: Vec<Vector3<f64>>,
    /// `T_s⁻¹(θ)` of every node at the last evaluation (consistent mass tangent).
    inverse_tangents: Vec<nalgebra::Matrix3<f64>>,
    /// `f·Mₑ` of every element for the tangent's mass factor `scaled_mass_factor` (None:
    /// to be rebuilt, the element masses changed).
    scaled_mass: Vec<crate::fem::element::Matrix12>,
    scaled_mass_factor: Option<f64>,
    inertia: Vec<f64>,
    /// M·a_n and C·v_n at the start of the step (generalised-α's constant part).
    start_forces: [Vec<f64>; 2],
    /// `f_int − f_ext` of the last evaluation.
    static_residual: Vec<f64>,
    factorisation: LineFactorisation,
    newton: Option<NewtonScratch>,
    /// Time (s) and acceleration of the converged state before the step's start (the
    /// jerk of [`Predictor::ExtrapolatedAcceleration`]).
    previous: Option<(f64, Vec<f64>)>,
    /// The predictor's chord-length correction: its per-run data and buffers.
    chords: ChordWork,
    /// The elements' local damping forces of the last evaluation (stiffness part of the
    /// Rayleigh damping; empty without it).
    damping_local: Vec<LocalForce>,
    /// The step's iteration matrix and the element tangents it was built from
    /// ([`DynamicProblem::tangent_refresh`]).
    refresh: refresh::RefreshWork,
}

/// What the chord-length correction ([`super::chord_projection`]) needs: the bending
/// stiffness Σ12·EI/l³ each node moves against and the element node pairs (fixed over the
/// run, computed on first use), and the per-step weights, targets and compliances.
#[derive(Debug, Clone, Default)]
struct ChordWork {
    node_bending_stiffness: Vec<f64>,
    elements: Vec<[usize; 2]>,
    inverse_mass: Vec<f64>,
    target_m: Vec<f64>,
    compliance_m_per_n: Vec<f64>,
    /// The chord lengths of a Newton step's linearisation (the second-order correction's
    /// targets, [`DynamicProblem::correct_step_chord_lengths`]).
    step_target_m: Vec<f64>,
    /// The node positions of the last evaluation with the tangent (the kept
    /// factorisation's configuration: a chord step's linearisation).
    tangent_positions: Vec<Vector3<f64>>,
    scratch: super::chord_projection::ProjectionScratch,
}

impl<'a> DynamicProblem<'a> {
    /// A problem around `statics` (its load factors and history as they should be during
    /// the dynamics).
    pub fn new(
        statics: StaticProblem<'a>,
        coefficients: Coefficients,
        damping: RayleighDamping,
        element_masses: Vec<ElementMass>,
    ) -> Self {
        let predictor = Predictor::for_scheme(&coefficients);
        let hysteretic = statics
            .line
            .elements
            .iter()
            .any(|e| e.local.law.is_hysteretic());
        let elements = statics.line.elements.len();
        Self {
            predictor,
            step_correction: true,
            chord_steps: !hysteretic,
            tangent_refresh: hysteretic && elements < PARALLEL_MIN_ELEMENTS,
            statics,
            coefficients,
            damping,
            element_masses,
            loads: Vec::new(),
            moving_ends: Vec::new(),
            mass: Vec::new(),
            consistent_mass: false,
            element_mass_matrices: Vec::new(),
            wave_surface: None,
            step: Step::default(),
            work: Work::default(),
            evaluations: EvaluationCounts {
                line_elements: elements as u64,
                ..EvaluationCounts::default()
            },
        }
    }

    /// The evaluations so far ([`EvaluationCounts`]).
    pub fn evaluation_counts(&self) -> EvaluationCounts {
        self.evaluations
    }

    fn ndof(&self) -> usize {
        self.statics.line.dof_count()
    }

    /// Whether all of node `n`'s translations are held.
    fn translation_held(&self, n: usize) -> bool {
        (0..3).all(|k| self.statics.constrained[DOF_PER_NODE * n + k])
    }

    /// The prescribed motion of node `n` at `t`, if it has one.
    fn end_motion(
        &self,
        n: usize,
        t: f64,
    ) -> Option<(Vector3<f64>, super::excitation::PointMotion)> {
        self.moving_ends
            .iter()
            .find(|e| e.node == n)
            .map(|e| (e.static_position_m, e.motion.at(t)))
    }

    /// The prescribed rotation of node `n` at `t` when it is clamped and its motion turns it.
    fn end_rotation(&self, n: usize, t: f64) -> Option<super::excitation::PointRotation> {
        if !self.statics.constrained[DOF_PER_NODE * n + 3] {
            return None;
        }
        self.moving_ends
            .iter()
            .find(|e| e.node == n)
            .and_then(|e| e.motion.rotation_at(t))
    }

    /// `out = C·v_n` at the start of the step: `a₀·M·v_n` plus the objective stiffness
    /// damping force of the committed state.
    fn damping_force_at_start(&self, v: &[f64], out: &mut [f64]) {
        let a0 = self.damping.mass_coefficient_per_s;
        if a0 != 0.0 {
            self.mass_times(v, out);
            out.iter_mut().for_each(|x| *x *= a0);
        } else {
            out.iter_mut().for_each(|x| *x = 0.0);
        }
        if let Some(k) = &self.damping.stiffness_part {
            for (o, f) in out.iter_mut().zip(k.committed_force()) {
                *o += f;
            }
        }
    }

    /// `f_int − f_ext` at `config` (static problem and time-varying loads at the step's end
    /// time) into `out`, with the loads' stiffness and damping contributions in the tangent
    /// when `want` asks for it, the elements' tangents kept or refreshed as `pass` says.
    fn evaluate_static(
        &mut self,
        config: &Configuration,
        (velocity, damping): (&[f64], &[LocalForce]),
        (want, pass): (Want, TangentPass<'_>),
        out: &mut Assembly,
    ) {
        self.statics
            .evaluate_with_local_forces(config, damping, out, (want, pass));
        let ctx = LoadContext {
            time_s: self.step.time_s,
            config,
            velocity,
        };
        let mut lo = LoadOutput {
            residual: &mut out.residual,
            tangent: &mut out.tangent,
            velocity_factor: self.coefficients.gamma
                / (self.coefficients.beta * self.step.dt.max(f64::MIN_POSITIVE)),
            want,
        };
        for l in &self.loads {
            l.apply(&ctx, &mut lo);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::dynamics::scheme::Scheme;

    /// On the cubic motion q = t³ (v = 3t², a = 6t, jerk 6, the jerk from a_{n−1} at
    /// t_n − 0.1 s exact since a is linear), the extrapolated predictor reproduces the
    /// increment (t_n + Δt)³ − t_n³ to round-off; constant acceleration misses Δt³.
    #[test]
    fn extrapolated_acceleration_predicts_a_cubic_motion_exactly() {
        let c = Scheme::GeneralisedAlpha { rho_infinity: 0.4 }.coefficients();
        let (t, dt, t_prev) = (1.3f64, 0.07f64, 1.2f64);
        let (v, a) = (3.0 * t * t, 6.0 * t);
        let jerk = (a - 6.0 * t_prev) / (t - t_prev);
        let exact = (t + dt).powi(3) - t.powi(3);
        let p = Predictor::for_scheme(&c);
        assert_eq!(p, Predictor::ConstantAcceleration);
        let extrapolated = Predictor::ExtrapolatedAcceleration.increment(&c, dt, v, a, Some(jerk));
        assert!(
            (extrapolated - exact).abs() < 1e-14,
            "{extrapolated} vs {exact}"
        );
        let constant = p.increment(&c, dt, v, a, Some(jerk));
        assert!((constant - exact - (-dt.powi(3))).abs() < 1e-14);
        // Without history it is constant acceleration.
        assert_eq!(
            Predictor::ExtrapolatedAcceleration.increment(&c, dt, v, a, None),
            constant
        );
    }

    /// `−(x + 0)` is the former comparison `if −x ≠ 0 { −x } else { −0 }` bit for bit, for
    /// zeros of both signs, subnormals, infinities and ordinary numbers, alone and after a
    /// product by the velocity factor.
    #[test]
    fn negated_or_identity_is_the_comparison_bit_for_bit() {
        let reference = |v: f64| if v != 0.0 { v } else { -0.0 };
        let xs = [
            0.0,
            -0.0,
            1.5,
            -2.25e-3,
            5e-324,
            -5e-324,
            f64::MAX,
            f64::INFINITY,
            -1e300,
        ];
        for x in xs {
            assert_eq!(
                negated_or_identity(x).to_bits(),
                reference(-x).to_bits(),
                "{x}"
            );
            for vf in [200.0, 1e-30, 3.0] {
                let (new, old) = (negated_or_identity(vf * x), reference(-vf * x));
                assert_eq!(new.to_bits(), old.to_bits(), "{vf} · {x}");
            }
        }
    }
}
