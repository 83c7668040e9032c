//! The two-node 3D beam element: co-rotational kinematics ([`corotational`]) around a local
//! linear Euler–Bernoulli beam with a pluggable bending law at two Gauss points ([`local`]),
//! and the recovery of the section forces an engineer reads ([`SectionForces`]); the frame's
//! tangent transformation of four elements at once runs in the lanes of [`lanes::F64x4`].

pub(crate) mod corotational;
pub(crate) mod lanes;
pub(crate) mod local;
pub(crate) mod spin_map;

pub use corotational::{
    element_response, CorotatedFrame, ElementNodes, ElementResponse, Matrix12, Vector12,
};
pub(crate) use corotational::{
    element_response_refreshed, element_response_with, element_responses_with_x4, FourLaneWork,
    LocalForce,
};
pub use local::{LocalProperties, GAUSS_XI};

use nalgebra::Vector3;

/// Section forces of one element, recovered from the local response. Moments and curvatures
/// are in the element's local axes (y, z ⟂ chord); shear is the constant shear of the local
/// beam `V = (m₁ + m₂)/l₀` (from moment equilibrium), torque `T = GJ·(θ̄₂ₓ − θ̄₁ₓ)/l₀`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionForces {
    /// Axial force of the element = effective tension (submerged-weight formulation), N.
    pub effective_tension_n: f64,
    /// `[M_y, M_z]` at end 1, mid-element and end 2, N·m (linear between the Gauss points).
    pub moment_nm: [[f64; 2]; 3],
    /// `[κ_y, κ_z]` at end 1, mid-element and end 2, 1/m.
    pub curvature_per_m: [[f64; 2]; 3],
    /// `[M_y, M_z]` at the two Gauss points ([`GAUSS_XI`]), N·m: the states the bending law
    /// went through.
    pub gauss_moment_nm: [[f64; 2]; 2],
    /// `[κ_y, κ_z]` at the two Gauss points, 1/m.
    pub gauss_curvature_per_m: [[f64; 2]; 2],
    /// Shear force magnitude, N.
    pub shear_n: f64,
    /// Torque, N·m.
    pub torque_nm: f64,
}

/// Extrapolate a quantity known at the two Gauss points to ξ (linear in ξ).
fn at_xi(g: &[[f64; 2]; 2], xi: f64) -> [f64; 2] {
    let (x0, x1) = (GAUSS_XI[0], GAUSS_XI[1]);
    let t = (xi - x0) / (x1 - x0);
    [
        g[0][0] + t * (g[1][0] - g[0][0]),
        g[0][1] + t * (g[1][1] - g[0][1]),
    ]
}

impl SectionForces {
    /// Recover the section forces from an element response.
    pub(crate) fn from_response(r: &ElementResponse, props: &LocalProperties) -> Self {
        let f = &r.local.force;
        let gm = &r.local.gauss_moment_nm;
        let gk = &r.local.gauss_curvature_per_m;
        let shear = Vector3::new(0.0, f[2] + f[5], f[3] + f[6]).norm() / props.length_m;
        SectionForces {
            effective_tension_n: f[0],
            moment_nm: [at_xi(gm, 0.0), at_xi(gm, 0.5), at_xi(gm, 1.0)],
            curvature_per_m: [at_xi(gk, 0.0), at_xi(gk, 0.5), at_xi(gk, 1.0)],
            gauss_moment_nm: *gm,
            gauss_curvature_per_m: *gk,
            shear_n: shear,
            torque_nm: f[4],
        }
    }
}

/// The magnitude of a two-component vector.
pub fn magnitude(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

#[cfg(test)]
mod tests;
