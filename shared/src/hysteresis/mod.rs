//! Hysteretic bending laws built from a monotonic moment–curvature backbone.
//!
//! An unbonded flexible pipe bends stiffly while its armour wires stick to the layers around
//! them and softly once they slip; on unloading the wires stick again, so the pipe does not
//! retrace its loading path and dissipates energy every cycle (THEORY.md §1). Given the
//! backbone f of a bending table (a piecewise-linear [`Backbone`], extended as an odd
//! function), this module provides:
//!
//! - [`masing`]: the 1D Masing rules in closed form — the branch after a reversal at
//!   (κ_r, M_r) is M = M_r + 2·f((κ − κ_r)/2); closed symmetric loops; the energy dissipated
//!   per cycle W = 8·∫₀^κa f dκ − 4·κa·f(κa). For plots, energy tables and tests.
//! - [`IwanLaw`]: the same law as a state-based material model, biaxial and isotropic: an
//!   elastic spring in parallel with elastic–slider elements built from the slope drops of the
//!   backbone, each with a circular slip surface in the plane of the curvature vector, solved
//!   by an exact radial return with its consistent tangent. In 1D it obeys Masing's rules
//!   exactly (inner loops closing on the branch they left, rejoining the backbone). This is
//!   what a time-domain solver evaluates at every integration point.
//! - [`TensionFamilyLaw`]: the Iwan law of a family of backbones tabulated at several
//!   effective tensions, with stiffnesses interpolated linearly in the current tension over a
//!   common set of slip curvatures, so that the state stays admissible whatever the tension
//!   does. See [`tension_family`] for the scheme and the alternatives rejected.
//! - [`backbone_elastic_response`]: the nonlinear-elastic (no hysteresis) law, M = f(|κ|)·κ/|κ|.
//!
//! All are pure functions over plain data; `respond` never allocates once the trial state has
//! the right size.
//!
//! [`Backbone`]: crate::bending_table::Backbone

pub mod backbone_family;
pub mod iwan;
pub mod masing;
pub mod response;
mod stuck_tail;
pub mod tension_family;

#[cfg(test)]
mod iwan_tests;
#[cfg(test)]
mod tension_family_fused_tests;
#[cfg(test)]
mod tension_family_tests;
#[cfg(test)]
mod test_support;

pub use backbone_family::BackboneFamily;
pub use iwan::{IwanLaw, IwanState};
pub use masing::{
    loop_area, loop_energy_closed_form, masing_branch_moment, symmetric_masing_loop, Loop,
};
pub use response::{backbone_elastic_response, BendingResponse};
pub use tension_family::{
    blended_weight, EnergyTensionDerivatives, TensionBracket, TensionFamilyError, TensionFamilyLaw,
    TensionTermsResponse, TAIL_MARGIN_FRACTION, TENSION_BLEND_FRACTION,
};
