//! Morison's equation for a slender line, per unit length, with the cross-flow (independence)
//! principle: normal and axial components are treated separately.
//!
//! With t the unit tangent, u = u_fluid − u_structure the relative velocity, u_n = u − (t·u)·t
//! its normal part, a_f the fluid acceleration and P = I − t·tᵀ:
//!
//! - normal drag   f_dn = ½·ρ·Cd_n·D·|u_n|·u_n
//! - axial drag    f_da = ½·ρ·Cd_a·(π·D)·|t·u|·(t·u)·t — skin friction on the wetted
//!   perimeter (the OrcaFlex convention for line axial drag);
//! - fluid inertia f_i  = ρ·A·(1 + Ca)·P·a_f — the Froude–Krylov force ρ·A·P·a_f of the
//!   undisturbed wave pressure gradient plus the added-mass share ρ·A·Ca·P·a_f;
//! - added mass    −ρ·A·Ca·P·ẍ_structure, which belongs in the mass matrix (see
//!   [`super::element_load`](mod@super::element_load)), not in the force.
//!
//! D is the drag diameter, A = π·D_a²/4 with D_a the added-mass (displacement) diameter. Only
//! normal added mass and fluid inertia are modelled: the axial pressure force on a continuous
//! line is carried by the effective-tension formulation and axial added mass of a slender line
//! is negligible. Hydrostatic buoyancy is part of the line's effective weight, not of this
//! module.

use nalgebra::{Matrix3, Vector3};
use riser_shared::input::Violations;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Default normal drag coefficient (smooth cylinder, subcritical).
const DEFAULT_CD_NORMAL: f64 = 1.2;
/// Default axial (skin-friction) drag coefficient.
const DEFAULT_CD_AXIAL: f64 = 0.008;
/// Default normal added-mass coefficient (potential flow round a circular cylinder).
const DEFAULT_CA_NORMAL: f64 = 1.0;
/// Upper bound accepted for any coefficient (catches unit slips).
const MAX_COEFFICIENT: f64 = 10.0;

/// Hydrodynamic coefficients of a line type, as written in the model file.
#[derive(Serialize, Deserialize, JsonSchema, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MorisonCoefficients {
    /// Normal drag coefficient Cd_n on the drag diameter. Default 1.2.
    #[serde(default = "default_cd_normal")]
    pub cd_normal: f64,
    /// Axial drag coefficient Cd_a on the wetted perimeter π·D. Default 0.008.
    #[serde(default = "default_cd_axial")]
    pub cd_axial: f64,
    /// Normal added-mass coefficient Ca (fluid inertia uses Cm = 1 + Ca). Default 1.0.
    #[serde(default = "default_ca_normal")]
    pub ca_normal: f64,
    /// Drag diameter, m. Default: the line type's outer diameter.
    #[serde(default)]
    pub drag_diameter_m: Option<f64>,
    /// Diameter of the displaced area for added mass and fluid inertia, m. Default: the line
    /// type's outer diameter.
    #[serde(default)]
    pub added_mass_diameter_m: Option<f64>,
}

fn default_cd_normal() -> f64 {
    DEFAULT_CD_NORMAL
}
fn default_cd_axial() -> f64 {
    DEFAULT_CD_AXIAL
}
fn default_ca_normal() -> f64 {
    DEFAULT_CA_NORMAL
}

impl Default for MorisonCoefficients {
    fn default() -> Self {
        MorisonCoefficients {
            cd_normal: DEFAULT_CD_NORMAL,
            cd_axial: DEFAULT_CD_AXIAL,
            ca_normal: DEFAULT_CA_NORMAL,
            drag_diameter_m: None,
            added_mass_diameter_m: None,
        }
    }
}

impl MorisonCoefficients {
    /// Record every broken rule under `path` (e.g. `line_types[0].hydrodynamics`).
    pub fn validate(&self, path: &str, v: &mut Violations) {
        for (name, c) in [
            ("cd_normal", self.cd_normal),
            ("cd_axial", self.cd_axial),
            ("ca_normal", self.ca_normal),
        ] {
            v.in_closed_range(format!("{path}.{name}"), c, 0.0, MAX_COEFFICIENT);
        }
        for (name, d) in [
            ("drag_diameter_m", self.drag_diameter_m),
            ("added_mass_diameter_m", self.added_mass_diameter_m),
        ] {
            if let Some(d) = d {
                v.positive(format!("{path}.{name}"), d);
            }
        }
    }
}

/// The per-unit-length Morison constants of one line type in water of one density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MorisonSection {
    /// Drag diameter D, m.
    pub drag_diameter_m: f64,
    /// Displaced area A, m².
    pub displaced_area_m2: f64,
    /// ½·ρ·Cd_n·D, kg/m².
    pub normal_drag_factor: f64,
    /// ½·ρ·Cd_a·π·D, kg/m².
    pub axial_drag_factor: f64,
    /// ρ·A·(1 + Ca), fluid inertia per unit length, kg/m.
    pub fluid_inertia_per_m: f64,
    /// ρ·A·Ca, normal added mass per unit length, kg/m.
    pub added_mass_per_m: f64,
}

impl MorisonSection {
    /// Constants of a line of outer diameter `outer_diameter_m` with `coefficients` in water
    /// of density `water_density_kg_per_m3`.
    pub fn new(
        coefficients: &MorisonCoefficients,
        outer_diameter_m: f64,
        water_density_kg_per_m3: f64,
    ) -> Self {
        let rho = water_density_kg_per_m3;
        let d = coefficients.drag_diameter_m.unwrap_or(outer_diameter_m);
        let da = coefficients
            .added_mass_diameter_m
            .unwrap_or(outer_diameter_m);
        let area = 0.25 * PI * da * da;
        MorisonSection {
            drag_diameter_m: d,
            displaced_area_m2: area,
            normal_drag_factor: 0.5 * rho * coefficients.cd_normal * d,
            axial_drag_factor: 0.5 * rho * coefficients.cd_axial * PI * d,
            fluid_inertia_per_m: rho * area * (1.0 + coefficients.ca_normal),
            added_mass_per_m: rho * area * coefficients.ca_normal,
        }
    }
}

/// The Morison force per unit length at one point and its first derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLoad {
    /// Drag plus fluid inertia, N/m.
    pub force_n_per_m: Vector3<f64>,
    /// ∂force/∂u (u the relative velocity): the local drag linearisation, symmetric
    /// positive semi-definite, N·s/m². The structure's velocity enters with a minus sign.
    pub d_force_d_relative_velocity: Matrix3<f64>,
    /// ∂force/∂t for an unconstrained tangent t (multiply by P/L for node positions), N/m.
    pub d_force_d_tangent: Matrix3<f64>,
    /// ∂force/∂a_fluid = ρ·A·(1 + Ca)·P, kg/m.
    pub d_force_d_fluid_acceleration: Matrix3<f64>,
}

/// The parts of [`point_load`] that depend on the tangent alone, the same at every Gauss
/// point of an element: the tangent t, the normal projector P = I − t·tᵀ and the fluid
/// inertia's derivative ρ·A·(1 + Ca)·P.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ChordProjector {
    /// Unit tangent t.
    pub(crate) tangent: Vector3<f64>,
    /// P = I − t·tᵀ.
    pub(crate) normal_projector: Matrix3<f64>,
    /// ρ·A·(1 + Ca)·P, kg/m.
    pub(crate) d_force_d_fluid_acceleration: Matrix3<f64>,
}

impl ChordProjector {
    /// The projectors of a chord of section `section` along the unit tangent `tangent`.
    pub(crate) fn new(section: &MorisonSection, tangent: &Vector3<f64>) -> Self {
        let t = tangent;
        let p = Matrix3::identity() - t * t.transpose();
        ChordProjector {
            tangent: *t,
            normal_projector: p,
            d_force_d_fluid_acceleration: section.fluid_inertia_per_m * p,
        }
    }
}

/// Morison force per unit length on a line along the tangent of `chord` (its projectors
/// formed once per element) in a relative velocity `relative_velocity` (fluid minus
/// structure) and fluid acceleration `fluid_acceleration`, with its exact derivatives (see
/// the module documentation for the terms).
#[inline(always)]
pub(crate) fn point_load(
    section: &MorisonSection,
    chord: &ChordProjector,
    relative_velocity: &Vector3<f64>,
    fluid_acceleration: &Vector3<f64>,
) -> PointLoad {
    let tangent = &chord.tangent;
    let t = tangent;
    let u = relative_velocity;
    let s = t.dot(u);
    let u_n = u - s * t;
    let un = u_n.norm();
    let p = &chord.normal_projector;
    let cn = section.normal_drag_factor;
    let ca = section.axial_drag_factor;
    let mf = section.fluid_inertia_per_m;
    // ∂(|u_n|·u_n)/∂u_n = |u_n|·I + u_n·u_nᵀ/|u_n| (→ 0 as u_n → 0).
    let j_n = if un > 0.0 {
        cn * scaled_identity_plus(un, &(u_n * (u_n.transpose() * (1.0 / un))))
    } else {
        Matrix3::zeros()
    };
    let ta = t.dot(fluid_acceleration);
    let mut d_u = j_n * p;
    // (0 − x, not −x: a unary minus on an nalgebra matrix is a slow element-wise loop.)
    let mut d_t = Matrix3::zeros() - j_n * scaled_identity_plus(s, &(t * u.transpose()));
    // Axial drag (left out when its factor is zero: its terms are exact zeros then).
    if ca != 0.0 {
        d_u += 2.0 * ca * s.abs() * t * t.transpose();
        d_t += ca * scaled_identity_plus(s.abs() * s, &(2.0 * s.abs() * t * u.transpose()));
    }
    // Fluid inertia (left out in a fluid at rest or in uniform motion: exact zeros then).
    if *fluid_acceleration != Vector3::zeros() {
        d_t -= mf * scaled_identity_plus(ta, &(t * fluid_acceleration.transpose()));
    }
    PointLoad {
        force_n_per_m: point_force(section, tangent, relative_velocity, fluid_acceleration),
        d_force_d_relative_velocity: d_u,
        d_force_d_tangent: d_t,
        d_force_d_fluid_acceleration: chord.d_force_d_fluid_acceleration,
    }
}

/// `c·I + m` (or `m + c·I`) as nalgebra forms it, entry by entry `c·δᵢⱼ + mᵢⱼ`, without
/// the nine products of `c·I`: `c·1 = c` on the diagonal, `c·0` (a zero of c's sign) off it.
#[inline]
fn scaled_identity_plus(c: f64, m: &Matrix3<f64>) -> Matrix3<f64> {
    let zero = c * 0.0;
    Matrix3::from_fn(|i, j| {
        if i == j {
            c + m[(i, j)]
        } else {
            zero + m[(i, j)]
        }
    })
}

/// The force of [`point_load`] alone, N/m: normal drag `c_n·|u_n|·u_n`, axial drag
/// `c_a·|s|·s·t` (s = t·u) and fluid inertia `ρA(1 + Ca)·(a − (t·a)·t)` (module
/// documentation).
#[inline] // into point_load too, whose s, u_n and |u_n| it then shares
pub(crate) fn point_force(
    section: &MorisonSection,
    tangent: &Vector3<f64>,
    relative_velocity: &Vector3<f64>,
    fluid_acceleration: &Vector3<f64>,
) -> Vector3<f64> {
    let t = tangent;
    let u = relative_velocity;
    let s = t.dot(u);
    let u_n = u - s * t;
    let un = u_n.norm();
    let cn = section.normal_drag_factor;
    let ca = section.axial_drag_factor;
    let mf = section.fluid_inertia_per_m;
    let mut force = cn * un * u_n;
    if ca != 0.0 {
        force += ca * s.abs() * s * t;
    }
    if *fluid_acceleration != Vector3::zeros() {
        let ta = t.dot(fluid_acceleration);
        force += mf * (fluid_acceleration - ta * t);
    }
    force
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`point_load`] as it was before its projectors were formed once per element and its
    /// `c·I` sums entry by entry (its u_n·u_nᵀ/|u_n| formed with 1/|u_n| as
    /// [`point_load`] now forms it): the reference of the bit-for-bit test.
    fn point_load_reference(
        section: &MorisonSection,
        t: &Vector3<f64>,
        u: &Vector3<f64>,
        a: &Vector3<f64>,
    ) -> PointLoad {
        let s = t.dot(u);
        let u_n = u - s * t;
        let un = u_n.norm();
        let p = Matrix3::identity() - t * t.transpose();
        let (cn, ca, mf) = (
            section.normal_drag_factor,
            section.axial_drag_factor,
            section.fluid_inertia_per_m,
        );
        let j_n = if un > 0.0 {
            cn * (un * Matrix3::identity() + u_n * (u_n.transpose() * (1.0 / un)))
        } else {
            Matrix3::zeros()
        };
        let ta = t.dot(a);
        let mut d_u = j_n * p;
        let mut d_t = Matrix3::zeros() - j_n * (s * Matrix3::identity() + t * u.transpose());
        if ca != 0.0 {
            d_u += 2.0 * ca * s.abs() * t * t.transpose();
            d_t += ca * (2.0 * s.abs() * t * u.transpose() + s.abs() * s * Matrix3::identity());
        }
        if *a != Vector3::zeros() {
            d_t -= mf * (ta * Matrix3::identity() + t * a.transpose());
        }
        PointLoad {
            force_n_per_m: point_force(section, t, u, a),
            d_force_d_relative_velocity: d_u,
            d_force_d_tangent: d_t,
            d_force_d_fluid_acceleration: mf * p,
        }
    }

    fn bits<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<u64> {
        m.iter().map(|x| x.to_bits()).collect()
    }

    /// The per-element projectors and the entry-by-entry `c·I` sums give the old numbers bit
    /// for bit: axial drag on and off, fluid at rest and accelerating, a relative velocity
    /// along the tangent (|u_n| = 0), against it (s < 0, signed zeros off the diagonal).
    #[test]
    fn point_load_on_a_chord_is_the_reference_bit_for_bit() {
        let coefficients = MorisonCoefficients::default();
        let with_axial = MorisonSection::new(&coefficients, 0.3, 1025.0);
        let without_axial = MorisonSection {
            axial_drag_factor: 0.0,
            ..with_axial
        };
        let t = Vector3::new(0.6, -0.48, 0.64).normalize();
        let cases = [
            (Vector3::new(0.3, -1.1, 0.25), Vector3::zeros()),
            (Vector3::new(-0.7, 0.2, -1.3), Vector3::new(0.4, -0.1, 0.9)),
            (-2.5 * t, Vector3::zeros()),
            (Vector3::new(0.0, 0.0, -0.2), Vector3::new(0.0, 1e-3, 0.0)),
            (Vector3::zeros(), Vector3::zeros()),
        ];
        for section in [with_axial, without_axial] {
            let chord = ChordProjector::new(&section, &t);
            for (u, a) in &cases {
                let new = point_load(&section, &chord, u, a);
                let old = point_load_reference(&section, &t, u, a);
                assert_eq!(bits(&new.force_n_per_m), bits(&old.force_n_per_m));
                let pairs = [
                    (
                        new.d_force_d_relative_velocity,
                        old.d_force_d_relative_velocity,
                    ),
                    (new.d_force_d_tangent, old.d_force_d_tangent),
                    (
                        new.d_force_d_fluid_acceleration,
                        old.d_force_d_fluid_acceleration,
                    ),
                ];
                for (n, o) in pairs {
                    assert_eq!(bits(&n), bits(&o), "u = {u:?}, a = {a:?}");
                }
            }
        }
    }
}
