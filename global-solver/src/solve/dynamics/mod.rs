//! Time-domain analysis from the converged statics: implicit Newmark / generalised-α time
//! integration with Newton iterations inside every step, lumped mass with added mass and
//! rotary inertia, Rayleigh damping, harmonic point forces, prescribed end motions (harmonic
//! or from a time series), seabed contact and friction through the same assembly as the
//! statics.
//!
//! - [`scheme`]: the coefficients of the generalised-α family and the linear SDOF reference.
//! - [`mass`]: the lumped nodal mass; [`damping`]: Rayleigh `C = a₀M + a₁K`, the stiffness part
//!   objective, on the co-rotated deformation rates ([`objective_damping`]).
//! - [`excitation`], [`time_series`]: ramped harmonic forces and end motions, CSV series.
//! - [`hydrodynamic_load`]: the Morison load of current and waves (drag with the relative
//!   velocity, fluid inertia); [`vessel_end`]: end B carried by a vessel (RAOs);
//!   [`sea_channels`]: surface elevation and vessel motion channels.
//! - [`problem`]: one step as a [`crate::solve::statics::NewtonSystem`] (solved by the
//!   block LU of the line matrix, [`crate::solve::linear::LineFactorisation`]); [`integrator`]: the time loop with automatic subdivision;
//!   [`setup`]: building both from the model file.
//! - [`response`]: nodal quantities and probes for the outputs; [`energy`] and [`modal`]:
//!   energy and natural frequencies, for checks; [`stored_energy`] and [`work_by_kind`]: the
//!   stored energies and the forces by kind of the energy bookkeeping.

pub(crate) mod chord_projection;
pub(crate) mod consistent_mass;
pub(crate) mod damping;
pub(crate) mod energy;
pub(crate) mod excitation;
pub(crate) mod hydrodynamic_load;
pub(crate) mod integrator;
pub(crate) mod mass;
pub(crate) mod modal;
pub(crate) mod objective_damping;
pub(crate) mod problem;
pub(crate) mod scheme;
pub(crate) mod sea_channels;
pub(crate) mod setup;
pub(crate) mod step_check;
pub(crate) mod stored_energy;
pub(crate) mod time_series;
pub(crate) mod vessel_end;
pub(crate) mod work_by_kind;

pub use integrator::{
    run, DynamicsFailure, LoopSettings, RunError, RunStatistics, StepObserver, StepView,
};
pub use problem::{DynamicProblem, EvaluationCounts, StepState};
pub use scheme::{Coefficients, Scheme};
