//! The finite-element model of a line: rotations ([`rotation`]), the co-rotational beam
//! element ([`element`]) with its bending law ([`section_law`]), the mesh and the line model
//! built from the input ([`mesh`], [`line_model`]), the configuration and history state
//! ([`configuration`], [`state`]), a bend stiffener on the line ([`stiffener`]) and the global assembly of internal and external forces
//! ([`assembly`]), of the residual alone or with its tangent ([`evaluation`]), whose elements'
//! tangents a time step may keep and refresh where they went stale ([`tangent_refresh`]).

pub(crate) mod assembly;
pub(crate) mod configuration;
pub(crate) mod element;
pub(crate) mod end_springs;
pub(crate) mod evaluation;
pub(crate) mod line_model;
pub(crate) mod mesh;
pub(crate) mod regularisation;
pub(crate) mod rotation;
pub(crate) mod section_law;
pub(crate) mod state;
pub(crate) mod stiffener;
pub(crate) mod stress_free_shape;
pub(crate) mod tangent_refresh;
#[cfg(test)]
pub(crate) mod test_models;
