//! Where an element's load takes its fluid kinematics from: a [`ChordFluid`] gives, at the
//! chord point of parameter ξ ∈ [0, 1] (ξ = 0 at node 1), the surface elevation above it and
//! the fluid velocity and acceleration there, with the derivatives the tangent needs.
//!
//! Two sources:
//! - [`DirectFluid`]: evaluates the [`SeaState`] at the point itself. Exact; used in statics
//!   (current only: a few table look-ups) and for elements that cross the surface. With
//!   gradients requested they are exact: the current's vertical shear and the stretched wave
//!   field's gradient ([`SeaState::fluid_kinematics_with_gradients`]).
//! - [`CachedChordFluid`]: **the per-time-step cache for dynamics.** The sea is evaluated once
//!   per time step at every node ([`NodeFluid`], at the predicted node positions of the step,
//!   see [`SeaState::node_fluid`]) and the Gauss points of a fully wet element interpolate the
//!   two nodal values linearly in ξ. The Newton iterations of the step then cost no
//!   trigonometry at all. Interpolation error: at most (k·L)²/8 of the kinematics' amplitude
//!   for wave number k and element length L (0.5 % for a 5 m element in a 10 s wave, 0.1 %
//!   at 2.5 m; tested); the nodes move by O(dt³) from the predicted positions. Within a step
//!   the fluid field is thus frozen, and the exact tangent of the discrete problem has no
//!   fluid-gradient term. An element with a node above
//!   the surface at the time of caching falls back to [`DirectFluid`] (one or two elements
//!   per line), so the wet length and the kinematics near the surface stay exact.
//! - [`CachedChordFluid::with_exact_current`]: as [`CachedChordFluid::new`] for the waves only
//!   ([`SeaState::node_wave_fluid`]), with the steady current evaluated exactly at each Gauss
//!   point (a table look-up, with its vertical shear in the position gradient). This is what
//!   the dynamics uses: with the waves ramped from zero, the load on a line at rest at t = 0
//!   is then exactly the current drag of the statics, so the run starts in equilibrium.

use nalgebra::{Matrix3, Vector3};

use super::sea_state::{FluidKinematics, SeaState};

/// Surface elevation above a chord point and its derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChordSurface {
    /// η above the point, m.
    pub elevation_m: f64,
    /// ∂η/∂ξ at fixed position (non-zero for interpolated nodal values), m.
    pub d_elevation_d_xi: f64,
    /// (∂η/∂x, ∂η/∂y) at fixed ξ.
    pub gradient: [f64; 2],
}

/// Fluid kinematics at a chord point and their derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChordPointFluid {
    /// Fluid velocity, m/s.
    pub velocity_m_per_s: Vector3<f64>,
    /// Fluid acceleration, m/s².
    pub acceleration_m_per_s2: Vector3<f64>,
    /// ∂velocity/∂ξ at fixed position, m/s.
    pub d_velocity_d_xi: Vector3<f64>,
    /// ∂acceleration/∂ξ at fixed position, m/s².
    pub d_acceleration_d_xi: Vector3<f64>,
    /// ∂velocity_i/∂x_j at fixed ξ, 1/s (zero unless gradients were requested).
    pub velocity_gradient: Matrix3<f64>,
    /// ∂acceleration_i/∂x_j at fixed ξ, 1/s² (zero unless gradients were requested).
    pub acceleration_gradient: Matrix3<f64>,
}

/// A source of fluid kinematics along one element chord.
pub trait ChordFluid {
    /// Surface elevation above the chord point ξ at position `x`.
    fn surface(&self, xi: f64, x: &Vector3<f64>) -> ChordSurface;
    /// Fluid kinematics at the chord point ξ at position `x`; with `gradients`, also their
    /// gradients with respect to position.
    fn kinematics(&self, xi: f64, x: &Vector3<f64>, gradients: bool) -> ChordPointFluid;
    /// Whether the kinematics may have position gradients; false when they are exact zeros
    /// everywhere ([`StillWater`]), so the tangent leaves their terms out without testing.
    #[inline]
    fn may_have_gradients(&self) -> bool {
        true
    }
}

/// The sea evaluated at the point itself.
#[derive(Clone, Copy, Debug)]
pub struct DirectFluid<'a> {
    /// The sea.
    pub sea: &'a SeaState,
    /// Time, s.
    pub time_s: f64,
}

impl<'a> DirectFluid<'a> {
    /// The sea `sea` at time `time_s`.
    pub fn new(sea: &'a SeaState, time_s: f64) -> Self {
        DirectFluid { sea, time_s }
    }
}

impl ChordFluid for DirectFluid<'_> {
    fn surface(&self, _xi: f64, x: &Vector3<f64>) -> ChordSurface {
        if !self.sea.has_waves() {
            return ChordSurface {
                elevation_m: 0.0,
                d_elevation_d_xi: 0.0,
                gradient: [0.0; 2],
            };
        }
        let s = self.sea.surface_slope(x.x, x.y, self.time_s);
        ChordSurface {
            elevation_m: s.elevation_m,
            d_elevation_d_xi: 0.0,
            gradient: s.gradient,
        }
    }

    fn kinematics(&self, _xi: f64, x: &Vector3<f64>, gradients: bool) -> ChordPointFluid {
        let (k, velocity_gradient, acceleration_gradient) = if gradients {
            self.sea.fluid_kinematics_with_gradients(x, self.time_s)
        } else {
            let k = self.sea.fluid_kinematics_continued(x, self.time_s);
            (k, Matrix3::zeros(), Matrix3::zeros())
        };
        ChordPointFluid {
            velocity_m_per_s: k.velocity_m_per_s,
            acceleration_m_per_s2: k.acceleration_m_per_s2,
            d_velocity_d_xi: Vector3::zeros(),
            d_acceleration_d_xi: Vector3::zeros(),
            velocity_gradient,
            acceleration_gradient,
        }
    }
}

/// Still water ([`SeaState::is_still_water`]: no current, no waves): the fluid at rest with
/// no gradients and the surface at z = 0 — the numbers [`DirectFluid`] gives there, bit for
/// bit, as constants the element load is compiled against (its fluid terms fold away).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StillWater;

impl ChordFluid for StillWater {
    #[inline]
    fn surface(&self, _xi: f64, _x: &Vector3<f64>) -> ChordSurface {
        ChordSurface {
            elevation_m: 0.0,
            d_elevation_d_xi: 0.0,
            gradient: [0.0; 2],
        }
    }

    #[inline]
    fn kinematics(&self, _xi: f64, _x: &Vector3<f64>, _gradients: bool) -> ChordPointFluid {
        ChordPointFluid {
            velocity_m_per_s: Vector3::zeros(),
            acceleration_m_per_s2: Vector3::zeros(),
            d_velocity_d_xi: Vector3::zeros(),
            d_acceleration_d_xi: Vector3::zeros(),
            velocity_gradient: Matrix3::zeros(),
            acceleration_gradient: Matrix3::zeros(),
        }
    }

    #[inline]
    fn may_have_gradients(&self) -> bool {
        false
    }
}

/// The sea at one node, cached for a time step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeFluid {
    /// Kinematics at the node (the field continued by the stretching rule if the node is
    /// above the surface; unused then).
    pub kinematics: FluidKinematics,
    /// Whether the node was at or below the surface when cached.
    pub wet: bool,
}

impl SeaState {
    /// The sea at a node at `x` and time `t_s`, for [`CachedChordFluid`]. Call once per node
    /// per time step, at the step's predicted node positions (e.g. the Newmark predictor
    /// x + dt·v + dt²/2·a at t + dt).
    pub fn node_fluid(&self, x: &Vector3<f64>, t_s: f64) -> NodeFluid {
        let kinematics = self.fluid_kinematics_continued(x, t_s);
        NodeFluid {
            wet: x.z <= kinematics.surface_elevation_m,
            kinematics,
        }
    }
}

/// An element's fluid from nodal values cached for the time step (see the module
/// documentation), falling back to the sea itself for an element not wholly wet when cached.
///
/// Two caches: [`CachedChordFluid::new`] interpolates the whole sea (current + waves) cached
/// by [`SeaState::node_fluid`]; [`CachedChordFluid::with_exact_current`] takes the steady
/// current exactly at each point and interpolates only the waves cached by
/// [`SeaState::node_wave_fluid`] (exact across the kinks of a current profile).
#[derive(Clone, Copy, Debug)]
pub struct CachedChordFluid<'a> {
    direct: DirectFluid<'a>,
    nodes: [FluidKinematics; 2],
    interpolate: bool,
    exact_current: bool,
}

impl<'a> CachedChordFluid<'a> {
    /// The fluid of the element between nodes with cached values `node_1`, `node_2`, in the
    /// sea `sea` at time `time_s` (the time the cache was taken at).
    pub fn new(sea: &'a SeaState, time_s: f64, node_1: &NodeFluid, node_2: &NodeFluid) -> Self {
        CachedChordFluid {
            direct: DirectFluid::new(sea, time_s),
            nodes: [node_1.kinematics, node_2.kinematics],
            interpolate: node_1.wet && node_2.wet,
            exact_current: false,
        }
    }

    /// The steady current exactly at the point plus the waves interpolated between cached
    /// nodal wave values `node_1`, `node_2` (from [`SeaState::node_wave_fluid`]), in `sea` at
    /// `time_s` (the cache's time).
    pub(crate) fn with_exact_current(
        sea: &'a SeaState,
        time_s: f64,
        node_1: &NodeFluid,
        node_2: &NodeFluid,
    ) -> Self {
        CachedChordFluid {
            exact_current: true,
            ..Self::new(sea, time_s, node_1, node_2)
        }
    }

    /// Whether the Gauss points interpolate the nodal values (true) or evaluate the sea.
    pub fn interpolates(&self) -> bool {
        self.interpolate
    }
}

impl ChordFluid for CachedChordFluid<'_> {
    fn surface(&self, xi: f64, x: &Vector3<f64>) -> ChordSurface {
        if !self.interpolate {
            return self.direct.surface(xi, x);
        }
        let (a, b) = (
            self.nodes[0].surface_elevation_m,
            self.nodes[1].surface_elevation_m,
        );
        ChordSurface {
            elevation_m: a + xi * (b - a),
            d_elevation_d_xi: b - a,
            gradient: [0.0; 2],
        }
    }

    fn kinematics(&self, xi: f64, x: &Vector3<f64>, gradients: bool) -> ChordPointFluid {
        if !self.interpolate {
            return self.direct.kinematics(xi, x, gradients);
        }
        let [a, b] = &self.nodes;
        let dv = b.velocity_m_per_s - a.velocity_m_per_s;
        let da = b.acceleration_m_per_s2 - a.acceleration_m_per_s2;
        let mut velocity = a.velocity_m_per_s + xi * dv;
        let mut velocity_gradient = Matrix3::zeros();
        if self.exact_current {
            let current = self.direct.sea.current_velocity(x.z);
            velocity += current.velocity_m_per_s;
            if gradients {
                velocity_gradient.set_column(2, &current.d_velocity_d_z);
            }
        }
        ChordPointFluid {
            velocity_m_per_s: velocity,
            acceleration_m_per_s2: a.acceleration_m_per_s2 + xi * da,
            d_velocity_d_xi: dv,
            d_acceleration_d_xi: da,
            velocity_gradient,
            acceleration_gradient: Matrix3::zeros(),
        }
    }
}

impl SeaState {
    /// The waves alone (no current) at a node at `x` and time `t_s`, for
    /// [`CachedChordFluid::with_exact_current`]. Call once per node per time step at the predicted positions.
    pub(crate) fn node_wave_fluid(&self, x: &Vector3<f64>, t_s: f64) -> NodeFluid {
        let kinematics = self.wave_kinematics_continued(x, t_s);
        NodeFluid {
            wet: x.z <= kinematics.surface_elevation_m,
            kinematics,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fem::evaluation::Want;
    use crate::loads::hydro::element_load::element_load_into;
    use crate::loads::hydro::{ChordMotion, ElementHydroLoad, LoadOptions, MorisonSection};

    /// [`StillWater`] is [`DirectFluid`] in still water bit for bit: its fluid at points above
    /// and below z = 0, and the load (force and derivatives) of wet, dry and piercing
    /// elements computed from it.
    #[test]
    fn still_water_is_the_direct_fluid_of_a_sea_at_rest_bit_for_bit() {
        let sea = SeaState::still_water(300.0);
        assert!(sea.is_still_water());
        let direct = DirectFluid::new(&sea, 3.7);
        for x in [Vector3::new(1.0, -2.0, -40.0), Vector3::new(0.0, 5.0, 2.0)] {
            for gradients in [false, true] {
                let (a, b) = (
                    direct.kinematics(0.3, &x, gradients),
                    StillWater.kinematics(0.3, &x, gradients),
                );
                assert_eq!(format!("{a:?}"), format!("{b:?}"));
            }
            let (a, b) = (direct.surface(0.3, &x), StillWater.surface(0.3, &x));
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
        }
        let section = MorisonSection::new(&Default::default(), 0.3, 1025.0);
        let options = LoadOptions {
            added_mass: None,
            ..LoadOptions::default()
        };
        let chords = [
            (Vector3::new(0.0, 0.0, -50.0), Vector3::new(2.4, 0.3, -48.1)),
            (Vector3::new(0.0, 0.0, -1.0), Vector3::new(1.0, 0.2, 1.5)),
            (Vector3::new(0.0, 0.0, 1.0), Vector3::new(1.0, 0.2, 2.0)),
        ];
        for (x1, x2) in chords {
            let chord = ChordMotion {
                position_m: [x1, x2],
                velocity_m_per_s: [Vector3::new(0.4, -0.2, 0.1), Vector3::new(-0.3, 0.5, 0.0)],
            };
            for want in [Want::Tangent, Want::Residual] {
                let (mut a, mut b) = (ElementHydroLoad::zero(), ElementHydroLoad::zero());
                element_load_into(&section, &chord, &direct, &options, want, &mut a);
                element_load_into(&section, &chord, &StillWater, &options, want, &mut b);
                let bits = |h: &ElementHydroLoad| {
                    let m = h.force_n.iter().chain(&h.d_force_d_x).chain(&h.d_force_d_v);
                    m.map(|x| x.to_bits()).collect::<Vec<_>>()
                };
                assert_eq!(bits(&a), bits(&b));
                assert_eq!(a.wet_length_m.to_bits(), b.wet_length_m.to_bits());
            }
        }
    }
}
