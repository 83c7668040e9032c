//! Hydrodynamic loading: current, linear waves, Morison element loads and vessel motion from
//! RAOs, as pure functions over plain data.
//!
//! - [`current`]: piecewise-linear current profile in depth ([`CurrentProfile`] → [`Current`]).
//! - [`dispersion`]: ω² = g·k·tanh(k·h) ([`wave_number`]).
//! - [`airy`]: linear wave kinematics of a sum of components with Wheeler / vertical /
//!   extrapolation stretching ([`WaveField`], [`Stretching`]).
//! - [`fast_trig`]: one-reduction sine and cosine for wave phases (≈ 3× `f64::sin_cos`).
//! - [`jonswap`]: the JONSWAP spectrum (exact numerical normalisation) and its discretisation.
//! - [`waves`]: the model file's `environment.waves` ([`WavesSpec`]: Airy and JONSWAP trains,
//!   build-up ramp).
//! - [`sea_state`]: current + waves together ([`SeaState::fluid_kinematics`]).
//! - [`morison`]: Morison force per unit length with the cross-flow principle
//!   ([`MorisonCoefficients`] per line type → [`MorisonSection`]).
//! - [`buoyancy`]: the buoyancy of an element's wet part under the instantaneous surface, with
//!   its partial-immersion derivative, and the wet shares of the added mass.
//! - [`chord_fluid`]: where an element reads its kinematics: the sea directly, or the
//!   per-time-step nodal cache for dynamics ([`DirectFluid`], [`CachedChordFluid`]).
//! - [`element_load`](mod@element_load): the load on one element over its wet part, with
//!   ∂F/∂x, ∂F/∂v and the added-mass matrix ([`element_load()`](element_load::element_load)).
//! - [`piecewise`]: the same, split at the current profile's break points
//!   ([`piecewise_element_load`](piecewise::piecewise_element_load)).
//! - [`vessel`], [`vessel_motion`]: the model file's `vessel` with displacement RAOs
//!   ([`VesselSpec`]) and the hang-off motion it imposes ([`VesselMotion`]).
//! - [`statics_load`]: the current drag in statics as a [`crate::loads::ElementLoad`]
//!   ([`CurrentDrag`], registered by [`crate::solve::statics::run_line_statics`]).
//! - [`model_rules`]: the model file's rules for `environment.current`, `environment.waves`,
//!   `line_types[].hydrodynamics` and `stages[].current_factor`.
//!
//! **How the solver calls this.**
//! - Build once: `SeaState::new(depth, g, current, waves)`, one [`MorisonSection`] per line
//!   type (`MorisonSection::new(&coefficients, outer_diameter, water_density)`), and
//!   `VesselMotion::new(&vessel, &sea)` if end B follows a vessel.
//! - Statics (current only; `let calm = sea.without_waves()`): per element per Newton
//!   iteration, `element_load(&section, &ChordMotion::at_rest(x1, x2),
//!   &DirectFluid::new(&calm, 0.0), &opts)` with `opts.velocity_derivative = false` and
//!   `opts.added_mass = None`: add `force_n` to the external force, `−d_force_d_x` to the
//!   tangent. This is [`CurrentDrag`] (split at the profile's break points, scaled by the
//!   stages' `current_factor`), set as `StaticProblem::current_drag` by the statics.
//! - Dynamics ([`crate::solve::dynamics::hydrodynamic_load`]): per time step, the waves alone at
//!   every node at the predicted positions, `cache[i] = sea.node_wave_fluid(&x_predicted[i],
//!   t_next)` (the only wave evaluation of the step); per element per iteration,
//!   `piecewise_element_load(&section, &ChordMotion { position_m, velocity_m_per_s },
//!   &CachedChordFluid::with_exact_current(&sea, t_next, &cache[i], &cache[i + 1]), &opts, &breaks)` (the
//!   current exact at the Gauss points, split at the profile's break points as in the
//!   statics, the waves interpolated), added mass off (it is in the lumped mass):
//!   `force_n` to the external force, `−d_force_d_x` to the stiffness, `−d_force_d_v` to the
//!   damping; `vessel.hang_off(t_next)` for end B ([`crate::solve::dynamics::vessel_end`]).
//!
//! Conventions: z up, z = 0 the mean water level, seabed at z = −h; directions (current,
//! waves) are where the water or waves go **towards**, from global +x towards +y, in degrees
//! in the model file. Every force is the external force on the line; a solver whose residual
//! is R = f_int − f_ext adds −∂F/∂x to its stiffness and −∂F/∂v to its damping.

pub(crate) mod airy;
pub(crate) mod buoyancy;
pub(crate) mod chord_fluid;
pub(crate) mod current;
pub(crate) mod dispersion;
pub(crate) mod element_load;
pub(crate) mod fast_trig;
pub(crate) mod jonswap;
pub(crate) mod morison;
pub(crate) mod piecewise;
pub(crate) mod sea_state;
pub(crate) mod statics_load;
pub(crate) mod vessel;
pub(crate) mod vessel_motion;
pub(crate) mod waves;

pub use airy::{Stretching, WaveComponent, WaveField};
pub use buoyancy::{still_water_shares, wet_buoyancy, ChordBuoyancy};
pub use chord_fluid::{CachedChordFluid, ChordFluid, DirectFluid};
pub use current::{CurrentPoint, CurrentProfile};
pub use dispersion::wave_number;
pub use element_load::{element_load, ChordMotion, ElementHydroLoad, LoadOptions, MassMatrixForm};
pub use jonswap::JonswapSpectrum;
pub use morison::{MorisonCoefficients, MorisonSection};
pub(crate) use piecewise::piecewise_element_load_into;
pub use sea_state::SeaState;
pub use statics_load::CurrentDrag;
pub use vessel::{RaoTable, RotationRao, TranslationRao, VesselSpec};
pub use vessel_motion::{VesselMotion, SURFACE_ELEVATION_AT_VESSEL_CHANNEL, VESSEL_DOF_CHANNELS};
pub use waves::{AiryWaveSpec, JonswapSpec, WaveTrainSpec, WavesSpec};
