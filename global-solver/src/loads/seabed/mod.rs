//! Seabed contact: the seabed surface, the penalty normal reaction on an element chord and
//! Coulomb friction at the nodes, as pure element-level functions.
//!
//! - [`surface`]: the seabed geometry ([`Seabed`]: flat, an inclined plane, a profile or a
//!   bilinear grid) behind the
//!   [`SeabedSurface`] trait (clearance of a point measured normal to the surface).
//! - [`spec`]: the model-file description ([`SeabedSpec`]), its validation and [`SeabedSpec::build`].
//! - [`hermite`]: the Winkler foundation k·D·δ on the element's cubic Hermite shape, with
//!   partial contact and the consistent tangent in translations and rotations
//!   ([`element_hermite_contact`]; the default).
//! - [`normal`]: the normal penalty k·D·δ per unit length integrated exactly along a chord,
//!   with its exact derivative ([`element_normal_contact`]).
//! - [`friction`]: anisotropic Coulomb friction with an elastic mobilisation distance,
//!   return-mapped, with exact tangents ([`nodal_friction`]); [`SeabedFriction`] chooses it
//!   or the soil shear stiffness.
//! - [`soil_shear`]: the soil's elastic axial and lateral shear stiffness per unit contact
//!   length until the elliptical Coulomb limit, return-mapped ([`nodal_soil_friction`]).
//! - [`line`]: both on a whole line in one call, with the friction couplings through the
//!   normal force and the pipe direction ([`assemble_line_seabed`]).
//!
//! Sign convention: every function returns the *external* force that the seabed applies to
//! the line and its derivative with respect to the node positions. A solver whose residual
//! is `R = f_int − f_ext` adds `−d_force_d_x` to its tangent stiffness.

pub(crate) mod element_contact;
pub(crate) mod friction;
pub(crate) mod gap_intervals;
pub(crate) mod hermite;
pub(crate) mod hermite_tangent;
pub(crate) mod line;
pub(crate) mod normal;
pub(crate) mod soil_shear;
pub(crate) mod surface;

pub use friction::{nodal_friction, FrictionAnchor, FrictionParams, NodalFriction, SeabedFriction};
pub use hermite::{element_hermite_contact, HermiteShape};
pub use line::{
    assemble_line_seabed, ContactAt, ContactElement, ContactShape, NodeDofs, SeabedAssembly,
    SeabedLoad, SeabedScratch,
};
pub use normal::{element_normal_contact, penetration_integrals, ChordContact};
pub use soil_shear::{nodal_soil_friction, SoilShearFriction};
pub use surface::{Seabed, SeabedSurface};
