//! global-solver: 3D global static and dynamic analysis of risers.
//!
//! Large-rotation co-rotational beam elements (6 DOF per node, cubic Hermite bending),
//! Newton–Raphson statics with staged loading, penalty seabed contact with Coulomb friction,
//! Newmark / generalised-α dynamics, hysteretic bending from `riser-bending-table/1` files,
//! and Morison hydrodynamic loading.
//!
//! The interface, in the order of the method (input → resolved analysis → solve → results):
//! - [`input`]: the model file (serde + schemars types, [`input::validate()`], [`input::json_schema`]);
//!   [`load`] / [`resolve`] turn it into an [`Analysis`]; [`run`] solves it into an [`Outcome`],
//!   reporting to an [`Observer`]; [`practical_bounds`] and [`demand`] are checked before a run.
//! - [`writers`]: the files of a run directory (the observer [`writers::ResultFiles`], `summary.json`).
//! - [`compare`]: comparing runs' `timeseries.csv`; [`catenary`]: closed-form catenaries (the
//!   start shape).
//! - The physics pieces, for the tests that check them against closed forms: [`element`]
//!   (co-rotational beam, rotations), [`section_law`], [`line_model`] (mesh, configuration,
//!   state, assembly), [`seabed`], [`hydro`], [`statics`], [`dynamics`].
//!
//! Everything else is `pub(crate)`: the compiler reports what nothing uses.

pub mod catenary;
pub mod compare;
pub mod input;

pub(crate) mod analysis;
pub(crate) mod app;
pub(crate) mod fem;
pub(crate) mod loads;
pub(crate) mod output;
pub(crate) mod post;
pub(crate) mod run_checks;
pub(crate) mod solve;

#[cfg(test)]
mod simd_tests;

pub use analysis::{load, resolve, Analysis};
pub use app::{run, DynamicsOutcome, NoObserver, Observer, Outcome};
pub use run_checks::{demand, practical_bounds};

/// The co-rotational beam element (`fem/element/`) and the rotations it is built on
/// (`fem/rotation.rs`).
pub mod element {
    pub use crate::fem::element::local::local_response;
    pub use crate::fem::element::{element_response, ElementNodes, LocalProperties, GAUSS_XI};
    pub use crate::fem::rotation::{exp_map, log_map};
}

/// The bending law at the Gauss points (`fem/section_law/`), built from the model's
/// bending-law specs.
pub mod section_law {
    pub use crate::fem::section_law::{
        element_dissipation_j, BackboneFamily, SectionLaw, SectionState, TableLawKind,
    };
    pub use crate::input::bending_law::build_section_laws;
}

/// The finite-element model of a line: mesh and stress-free shape, configuration (the DOFs),
/// history state at the Gauss points, assembly of internal forces and tangent (`fem/`).
pub mod line_model {
    pub use crate::fem::assembly::{assemble, Assembly};
    pub use crate::fem::configuration::{Configuration, DOF_PER_NODE};
    pub use crate::fem::evaluation::Want;
    pub use crate::fem::line_model::{build_line_model, frame_from_axis};
    pub use crate::fem::state::{ElementState, LineState, StateStore, GAUSS_POINTS};
    pub use crate::fem::stress_free_shape::{lay_along, CurveError, SplineCurve};
    pub use crate::loads::Weight;
}

/// Seabed contact (`loads/seabed/`): the surface, normal penalty contact integrated exactly
/// along the element, Coulomb friction.
pub mod seabed {
    pub use crate::loads::seabed::{
        assemble_line_seabed, element_hermite_contact, element_normal_contact, nodal_friction,
        penetration_integrals, ChordContact, ContactAt, ContactElement, FrictionAnchor,
        FrictionParams, HermiteShape, NodalFriction, NodeDofs, Seabed, SeabedAssembly, SeabedLoad,
        SeabedScratch, SeabedSurface,
    };
    pub use crate::loads::seabed::{nodal_soil_friction, ContactShape, SoilShearFriction};
}

/// Hydrodynamics (`loads/hydro/`): current, Airy and JONSWAP waves, Morison loads, vessel RAOs.
pub mod hydro {
    pub use crate::loads::hydro::airy::wheeler_stretched_z;
    pub use crate::loads::hydro::chord_fluid::{ChordPointFluid, ChordSurface};
    pub use crate::loads::hydro::dispersion::{dispersion_residual, wavelength};
    pub use crate::loads::hydro::fast_trig::sin_cos;
    pub use crate::loads::hydro::jonswap::{goda_normalisation, spreading_sectors};
    pub use crate::loads::hydro::waves::{Ramp, SpacingSpec, SpreadingSpec};
    pub use crate::loads::hydro::{
        element_load, wave_number, AiryWaveSpec, CachedChordFluid, ChordFluid, ChordMotion,
        CurrentDrag, CurrentPoint, CurrentProfile, DirectFluid, JonswapSpec, JonswapSpectrum,
        LoadOptions, MassMatrixForm, MorisonCoefficients, MorisonSection, RaoTable, RotationRao,
        SeaState, Stretching, TranslationRao, VesselMotion, VesselSpec, WaveComponent, WaveField,
        WaveTrainSpec, WavesSpec,
    };
}

/// Staged statics (`solve/statics/`): the Newton system of a stage, the staged run, its
/// outcome and the static results of a line.
pub mod statics {
    pub use crate::post::results::LineResults;
    pub use crate::solve::linear::{BandMatrix, LineFactorisation, LineMatrix};
    pub use crate::solve::statics::equilibrium_check::negative_pivots;
    pub use crate::solve::statics::initial_shape::catenary_points;
    pub use crate::solve::statics::symmetric_band::SymmetricBand;
    pub use crate::solve::statics::{
        run_line_statics, run_statics, start_configuration, NewtonSystem, StageFailureReason,
        StageOutcome, StaticProblem, StaticsOutcome,
    };
}

/// Time-domain analysis (`solve/dynamics/`): the step problem, the time loop, mass, damping,
/// energy and natural frequencies.
pub mod dynamics {
    pub use crate::solve::dynamics::energy::{strain_energy_j, EnergyBalance, EnergySummary};
    pub use crate::solve::dynamics::hydrodynamic_load::HydrodynamicLoad;
    pub use crate::solve::dynamics::mass::{
        element_masses, lumped_mass, lumped_mass_in_sea, total_mass_kg, NodalMass,
    };
    pub use crate::solve::dynamics::modal::{
        natural_frequencies, natural_frequencies_with_mass_matrix,
    };
    pub use crate::solve::dynamics::objective_damping::ObjectiveDamping;
    pub use crate::solve::dynamics::scheme::linear_sdof_step;
    pub use crate::solve::dynamics::setup::{dynamic_problem, loop_settings, static_problem};
    pub use crate::solve::dynamics::{
        run, Coefficients, DynamicProblem, EvaluationCounts, LoopSettings, RunError, RunStatistics,
        Scheme, StepObserver, StepState, StepView,
    };

    /// The consistent mass matrix of the element (`solve/dynamics/consistent_mass.rs`).
    pub mod consistent_mass {
        pub use crate::solve::dynamics::consistent_mass::{
            assembled, consistent_mass, consistent_mass_in_sea, local_mass_matrix,
        };
    }
}

/// The files of a run directory (`output/`): the observer writing them all, `summary.json`,
/// the fatigue record.
pub mod writers {
    pub use crate::output::fatigue_record::{FatigueRecordInfo, RECORD_FILE};
    pub use crate::output::{summary, OutputOptions, ResultFiles, Summary};
    pub use crate::post::fatigue_record::FatigueRecorder;
}
