//! The sea a line sits in: steady current plus linear waves (with their build-up ramp) over a
//! flat seabed, as fluid velocity, acceleration and surface elevation at any point and time.
//!
//! Velocity = current(z) + r(t)·u_wave; acceleration = r(t)·∂u_wave/∂t + r'(t)·u_wave (the
//! exact time derivative at a fixed point of linear theory; the current is steady and the
//! convective term is dropped, as in linear theory); elevation = r(t)·η. Points above the
//! instantaneous surface are in still air: zero velocity and acceleration.

use nalgebra::{Matrix3, Vector3};

use super::airy::{SurfaceSlope, WaveField};
use super::current::{Current, CurrentProfile, CurrentVelocity};
use super::waves::{Ramp, WavesSpec};

/// Fluid kinematics at one point and time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidKinematics {
    /// Water particle velocity (current + waves), m/s.
    pub velocity_m_per_s: Vector3<f64>,
    /// Water particle acceleration, m/s².
    pub acceleration_m_per_s2: Vector3<f64>,
    /// Instantaneous surface elevation above the point's (x, y), m (0 without waves).
    pub surface_elevation_m: f64,
}

/// Current and waves over a flat seabed.
#[derive(Clone, Debug, PartialEq)]
pub struct SeaState {
    water_depth_m: f64,
    current: Option<Current>,
    waves: Option<WaveField>,
    ramp: Ramp,
}

impl SeaState {
    /// The sea of depth `water_depth_m` with an optional current profile and waves as written
    /// in the model file (call after their `validate`).
    pub fn new(
        water_depth_m: f64,
        gravity_m_per_s2: f64,
        current: Option<&CurrentProfile>,
        waves: Option<&WavesSpec>,
    ) -> Self {
        SeaState {
            water_depth_m,
            current: current.map(CurrentProfile::build),
            waves: waves.map(|w| w.build(water_depth_m, gravity_m_per_s2)),
            ramp: waves.map_or(Ramp { duration_s: 0.0 }, WavesSpec::ramp),
        }
    }

    /// Still water of depth `water_depth_m`.
    pub fn still_water(water_depth_m: f64) -> Self {
        SeaState {
            water_depth_m,
            current: None,
            waves: None,
            ramp: Ramp { duration_s: 0.0 },
        }
    }

    /// The sea from already built parts.
    pub fn from_parts(
        water_depth_m: f64,
        current: Option<Current>,
        waves: Option<WaveField>,
        ramp: Ramp,
    ) -> Self {
        SeaState {
            water_depth_m,
            current,
            waves,
            ramp,
        }
    }

    /// The same sea without its waves (statics: current only, flat surface at z = 0).
    pub fn without_waves(&self) -> Self {
        SeaState {
            water_depth_m: self.water_depth_m,
            current: self.current.clone(),
            waves: None,
            ramp: self.ramp,
        }
    }

    /// Water depth, m.
    pub fn water_depth_m(&self) -> f64 {
        self.water_depth_m
    }

    /// The wave field, if any.
    pub fn waves(&self) -> Option<&WaveField> {
        self.waves.as_ref()
    }

    /// The build-up ramp of the waves.
    pub fn ramp(&self) -> Ramp {
        self.ramp
    }

    /// Whether there are waves (a surface that moves).
    pub(crate) fn has_waves(&self) -> bool {
        self.waves
            .as_ref()
            .is_some_and(|w| !w.components().is_empty())
    }

    /// Whether the sea is still water: no current and no waves (the fluid at rest
    /// everywhere, the surface at z = 0; [`super::chord_fluid::StillWater`]).
    pub(crate) fn is_still_water(&self) -> bool {
        self.current.is_none() && self.waves.is_none()
    }

    /// Heights (< 0, ascending) of the current profile's break points (none without
    /// current).
    pub(crate) fn current_break_heights_m(&self) -> Vec<f64> {
        self.current
            .as_ref()
            .map_or_else(Vec::new, Current::break_heights_m)
    }

    /// Current velocity and its vertical gradient at height `z_m` (zero without current).
    pub(crate) fn current_velocity(&self, z_m: f64) -> CurrentVelocity {
        match &self.current {
            Some(c) => c.velocity(z_m),
            None => CurrentVelocity {
                velocity_m_per_s: Vector3::zeros(),
                d_velocity_d_z: Vector3::zeros(),
            },
        }
    }

    /// A bound on |η| at any place and time, m: the sum of the component amplitudes (the
    /// ramp factor is at most 1); 0 without waves.
    pub(crate) fn elevation_bound_m(&self) -> f64 {
        self.waves.as_ref().map_or(0.0, |w| {
            w.components().iter().map(|c| c.amplitude_m.abs()).sum()
        })
    }

    /// Surface elevation η(x, y, t), m (with the ramp).
    pub fn surface_elevation(&self, x_m: f64, y_m: f64, t_s: f64) -> f64 {
        match &self.waves {
            Some(w) => self.ramp.factors(t_s).0 * w.surface_elevation(x_m, y_m, t_s),
            None => 0.0,
        }
    }

    /// Surface elevation, its horizontal gradient and its rate (with the ramp).
    pub fn surface_slope(&self, x_m: f64, y_m: f64, t_s: f64) -> SurfaceSlope {
        match &self.waves {
            Some(w) => {
                let (r, dr, _) = self.ramp.factors(t_s);
                let s = w.surface_slope(x_m, y_m, t_s);
                SurfaceSlope {
                    elevation_m: r * s.elevation_m,
                    gradient: [r * s.gradient[0], r * s.gradient[1]],
                    rate_m_per_s: r * s.rate_m_per_s + dr * s.elevation_m,
                }
            }
            None => SurfaceSlope {
                elevation_m: 0.0,
                gradient: [0.0; 2],
                rate_m_per_s: 0.0,
            },
        }
    }

    /// Fluid velocity, acceleration and surface elevation at `x` and time `t_s`; still air
    /// (zero velocity and acceleration) above the surface.
    pub fn fluid_kinematics(&self, x: &Vector3<f64>, t_s: f64) -> FluidKinematics {
        let k = self.fluid_kinematics_continued(x, t_s);
        if x.z > k.surface_elevation_m {
            FluidKinematics {
                velocity_m_per_s: Vector3::zeros(),
                acceleration_m_per_s2: Vector3::zeros(),
                surface_elevation_m: k.surface_elevation_m,
            }
        } else {
            k
        }
    }

    /// As [`SeaState::fluid_kinematics`] but without the air test: above the surface this is
    /// the water field continued by the stretching rule (for finite differences across it).
    pub(crate) fn fluid_kinematics_continued(&self, x: &Vector3<f64>, t_s: f64) -> FluidKinematics {
        let mut k = self.wave_kinematics_continued(x, t_s);
        k.velocity_m_per_s += self.current_velocity(x.z).velocity_m_per_s;
        k
    }

    /// The wave part alone of [`SeaState::fluid_kinematics_continued`] (no current): the
    /// ramped wave velocity and acceleration at `x` (continued above the surface by the
    /// stretching rule) and the ramped surface elevation above it.
    pub(crate) fn wave_kinematics_continued(&self, x: &Vector3<f64>, t_s: f64) -> FluidKinematics {
        let mut out = FluidKinematics {
            velocity_m_per_s: Vector3::zeros(),
            acceleration_m_per_s2: Vector3::zeros(),
            surface_elevation_m: 0.0,
        };
        if let Some(w) = &self.waves {
            let (r, dr, _) = self.ramp.factors(t_s);
            if r > 0.0 {
                let k = w.kinematics_with_surface_scale(x, t_s, r);
                out.velocity_m_per_s = r * k.velocity_m_per_s;
                out.acceleration_m_per_s2 = r * k.acceleration_m_per_s2 + dr * k.velocity_m_per_s;
                out.surface_elevation_m = r * k.surface_elevation_m;
            }
        }
        out
    }

    /// As [`SeaState::fluid_kinematics_continued`], with the exact spatial gradients of the
    /// velocity and acceleration, (i, j) = ∂(component i)/∂x_j: the current's vertical shear
    /// plus r·∇u_wave, and r·∇a_wave + r'·∇u_wave for the acceleration.
    pub fn fluid_kinematics_with_gradients(
        &self,
        x: &Vector3<f64>,
        t_s: f64,
    ) -> (FluidKinematics, Matrix3<f64>, Matrix3<f64>) {
        let current = self.current_velocity(x.z);
        let mut velocity = current.velocity_m_per_s;
        let mut grad_v = Matrix3::zeros();
        grad_v.set_column(2, &current.d_velocity_d_z);
        let mut acceleration = Vector3::zeros();
        let mut grad_a = Matrix3::zeros();
        let mut eta = 0.0;
        if let Some(w) = &self.waves {
            let (r, dr, _) = self.ramp.factors(t_s);
            if r > 0.0 {
                let (k, g) = w.kinematics_and_gradients(x, t_s, r);
                velocity += r * k.velocity_m_per_s;
                acceleration = r * k.acceleration_m_per_s2 + dr * k.velocity_m_per_s;
                eta = r * k.surface_elevation_m;
                grad_v += r * g.velocity_per_s;
                grad_a = r * g.acceleration_per_s2 + dr * g.velocity_per_s;
            }
        }
        (
            FluidKinematics {
                velocity_m_per_s: velocity,
                acceleration_m_per_s2: acceleration,
                surface_elevation_m: eta,
            },
            grad_v,
            grad_a,
        )
    }
}
