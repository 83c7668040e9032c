//! The Morison load of the sea on the line during the dynamics: drag with the relative
//! velocity (current + waves − structure), normal and axial, and the fluid inertia
//! (Froude–Krylov + added-mass share) of the waves, on the wet part of every element
//! ([`crate::loads::hydro::element_load`]), with its exact derivatives in the Newton tangent.
//!
//! **Per time step.** [`DynamicLoad::begin_step`] evaluates the waves once at every node at
//! the step's predicted positions and end time ([`SeaState::node_wave_fluid`]: the only wave
//! evaluation of the step). In the Newton iterations each element reads the current exactly at
//! its Gauss points and interpolates the cached wave kinematics between its nodes
//! ([`CachedChordFluid::with_exact_current`]; an element with a node above the surface when cached evaluates the
//! sea itself, so a line piercing the surface gets its exact wet length). An element that
//! crosses a break point of the current profile is integrated in pieces split there
//! ([`piecewise_element_load`](crate::loads::hydro::piecewise::piecewise_element_load)), as
//! in the statics. Any other evaluation time (the start state) evaluates the sea directly;
//! still water (no current, no waves) is read as [`StillWater`], the same numbers.
//! Each element's load is written into one buffer and added to the step's equation 3×3
//! block by 3×3 block.
//!
//! **Into the step's equation** (residual f_int − f_ext): the force on the six translational
//! DOFs of the element, −∂F/∂x into the tangent, −∂F/∂v (the drag linearisation) into the
//! tangent times the scheme's velocity factor γ/(β·Δt). The added mass −ρ·Ca·A·P·ẍ is
//! **not** here: it is in the lumped mass ([`super::mass`], same ρ·Ca·A from
//! [`crate::input::LineType::morison_section`]), so `element_load` runs with the added mass
//! off. The fluid inertia ρ·A·(1 + Ca)·P·a_fluid is here.
//!
//! **Current in dynamics.** The statics' [`crate::loads::hydro::CurrentDrag`] (line at rest) is
//! switched off: this load applies the drag of the full relative velocity instead. Its current
//! is the model's profile at the last static stage's `current_factor` f (speed × √f, so the
//! drag is f times that of the profile, as in the statics; reversed for f < 0). With the same
//! Gauss points and the same splitting at break points, the load on the line at rest at
//! t = 0 with the waves still ramped to zero equals the statics' current drag, and the run
//! starts in equilibrium (checked in `tests/hydro_dynamics.rs`).
//!
//! **Buoyancy under the instantaneous surface.** With waves, the buoyancy (and the added mass,
//! [`super::mass`]) act on the wet part of every element under the wave surface, not under
//! z = 0: this load applies the buoyancy B·∫N_a over the same wet part as the Morison
//! force, with its partial-immersion derivative ([`crate::loads::hydro::buoyancy`]), and the
//! statics' weight acts in air only ([`crate::solve::statics::StaticProblem`]'s
//! `buoyancy_elsewhere`). Without waves the weight's still-water buoyancy is exact and kept.
//!
//! Still water acts too: a moving line is damped by drag (a line type with `cd_normal` = 0 and
//! `cd_axial` = 0 and no waves gets no load).

use super::problem::{DynamicLoad, LoadContext, LoadOutput};
use crate::fem::configuration::{Configuration, DOF_PER_NODE};
use crate::fem::evaluation::Want;
use crate::fem::line_model::LineModel;
use crate::input::Model;
use crate::loads::hydro::chord_fluid::{CachedChordFluid, DirectFluid, NodeFluid, StillWater};
use crate::loads::hydro::{
    piecewise_element_load_into, wet_buoyancy, ChordBuoyancy, ChordMotion, CurrentPoint,
    CurrentProfile, ElementHydroLoad, LoadOptions, MorisonSection, SeaState,
};
use nalgebra::Vector3;

/// Gauss–Legendre points per element (or per piece between current break points) in the
/// dynamics: exact for a load per length of degree ≤ 3 along the chord — the drag of a
/// unidirectional current whose speed is linear in depth on a line at rest, hence the same
/// start load as the statics' four points.
const DYNAMICS_GAUSS_POINTS: usize = 2;

/// The Morison load of the sea on one line (see the module documentation).
#[derive(Debug, Clone)]
pub struct HydrodynamicLoad {
    sea: SeaState,
    /// Morison constants per element.
    sections: Vec<MorisonSection>,
    /// Node numbers per element.
    nodes: Vec<[usize; 2]>,
    /// Heights (< 0, ascending) of the current profile's break points.
    break_heights_m: Vec<f64>,
    options: LoadOptions,
    /// Buoyancy of each whole element (ρ_w·g·A·l₀ times the weight factor), N, applied on
    /// its wet part under the instantaneous surface; empty: the weight carries the buoyancy.
    buoyancy_n: Vec<f64>,
    /// Time of the nodal wave cache (None: not cached).
    cache_time_s: Option<f64>,
    cache: Vec<NodeFluid>,
}

/// The current profile `profile` at load factor `factor` (speed × √|f|, reversed for f < 0).
fn scaled_current(profile: &CurrentProfile, factor: f64) -> CurrentProfile {
    let s = factor.abs().sqrt();
    let turn = if factor < 0.0 { 180.0 } else { 0.0 };
    CurrentProfile {
        profile: profile
            .profile
            .iter()
            .map(|p| CurrentPoint {
                depth_m: p.depth_m,
                speed_m_per_s: s * p.speed_m_per_s,
                direction_deg: p.direction_deg + turn,
            })
            .collect(),
    }
}

impl HydrodynamicLoad {
    /// The load on `line` in `sea`, with Morison constants `sections_by_type` per line type
    /// (index of `Model::line_types`).
    pub fn new(sea: SeaState, line: &LineModel, sections_by_type: &[MorisonSection]) -> Self {
        let sections = line
            .elements
            .iter()
            .map(|e| e.morison_section(sections_by_type))
            .collect();
        let nodes = line.mesh.elements.iter().map(|e| e.nodes).collect();
        let break_heights_m = sea.current_break_heights_m();
        HydrodynamicLoad {
            sea,
            sections,
            nodes,
            break_heights_m,
            options: LoadOptions {
                gauss_points: DYNAMICS_GAUSS_POINTS,
                position_derivative: true,
                velocity_derivative: true,
                added_mass: None,
            },
            buoyancy_n: Vec::new(),
            cache_time_s: None,
            cache: Vec::new(),
        }
    }

    /// Apply the buoyancy of `line`'s elements times `weight_factor` under the instantaneous
    /// surface (the weight then acts in air only).
    fn with_buoyancy(mut self, line: &LineModel, weight_factor: f64) -> Self {
        self.buoyancy_n = line
            .elements
            .iter()
            .map(|e| weight_factor * e.buoyancy_n_per_m * e.local.length_m)
            .collect();
        self
    }

    /// Whether this load applies the buoyancy.
    fn applies_buoyancy(&self) -> bool {
        !self.buoyancy_n.is_empty()
    }

    /// The buoyancy of element `e` at time `t_s` in `config` on its wet part, read from the
    /// same fluid source as [`Self::element_load`] (zero when the weight carries it).
    fn element_buoyancy(&self, e: usize, t_s: f64, config: &Configuration) -> ChordBuoyancy {
        let Some(&b) = self.buoyancy_n.get(e) else {
            return ChordBuoyancy::zero();
        };
        let [n1, n2] = self.nodes[e];
        let (x1, x2) = (&config.positions[n1], &config.positions[n2]);
        if self.cache_time_s == Some(t_s) {
            let fluid = CachedChordFluid::with_exact_current(
                &self.sea,
                t_s,
                &self.cache[n1],
                &self.cache[n2],
            );
            wet_buoyancy(b, x1, x2, &fluid)
        } else {
            wet_buoyancy(b, x1, x2, &DirectFluid::new(&self.sea, t_s))
        }
    }

    /// The sea of a validated model during its dynamics: depth, gravity, the current at the
    /// last stage's factor `current_factor`, and the waves.
    pub fn sea_of(model: &Model, current_factor: f64) -> SeaState {
        let env = &model.environment;
        let current = env
            .current
            .as_ref()
            .map(|c| scaled_current(c, current_factor));
        SeaState::new(
            env.water_depth_m.unwrap_or(f64::INFINITY),
            env.gravity_m_per_s2,
            current.as_ref(),
            env.waves.as_ref(),
        )
    }

    /// The load of a validated model on `line` during its dynamics, with the current at the
    /// last stage's factor `current_factor`; `None` when nothing can load the line (no water,
    /// or no waves and every drag coefficient zero).
    pub fn from_model(model: &Model, line: &LineModel, current_factor: f64) -> Option<Self> {
        let rho = model.environment.water_density_kg_per_m3;
        if rho <= 0.0 {
            return None;
        }
        let sea = Self::sea_of(model, current_factor);
        let sections: Vec<MorisonSection> = model
            .line_types
            .iter()
            .map(|t| t.morison_section(rho))
            .collect();
        let drag = line.elements.iter().any(|e| {
            let s = e.morison_section(&sections);
            s.normal_drag_factor > 0.0 || s.axial_drag_factor > 0.0
        });
        (drag || sea.has_waves()).then(|| Self::new(sea, line, &sections))
    }

    /// The sea.
    pub fn sea(&self) -> &SeaState {
        &self.sea
    }

    /// The load on element `e` at time `t_s` with node positions `config` and nodal velocities
    /// `velocity` (6 per node), from the cache when it was taken at `t_s`.
    pub fn element_load(
        &self,
        e: usize,
        t_s: f64,
        config: &Configuration,
        velocity: &[f64],
    ) -> ElementHydroLoad {
        let mut out = ElementHydroLoad::zero();
        self.element_load_into(e, t_s, config, velocity, Want::Tangent, &mut out);
        out
    }

    /// [`Self::element_load`] written into `out` (the per-element buffer of [`Self::apply`]),
    /// its derivatives only when `want` asks for them (zero otherwise; the force is the same).
    fn element_load_into(
        &self,
        e: usize,
        t_s: f64,
        config: &Configuration,
        velocity: &[f64],
        want: Want,
        out: &mut ElementHydroLoad,
    ) {
        let [n1, n2] = self.nodes[e];
        let v = |n: usize| {
            let o = DOF_PER_NODE * n;
            Vector3::new(velocity[o], velocity[o + 1], velocity[o + 2])
        };
        let chord = ChordMotion {
            position_m: [config.positions[n1], config.positions[n2]],
            velocity_m_per_s: [v(n1), v(n2)],
        };
        let section = &self.sections[e];
        let breaks = &self.break_heights_m;
        if self.cache_time_s == Some(t_s) {
            let fluid = CachedChordFluid::with_exact_current(
                &self.sea,
                t_s,
                &self.cache[n1],
                &self.cache[n2],
            );
            piecewise_element_load_into(section, &chord, &fluid, &self.options, breaks, want, out);
        } else if self.sea.is_still_water() {
            // The same numbers as the direct evaluation, its zeros known at compile time.
            piecewise_element_load_into(
                section,
                &chord,
                &StillWater,
                &self.options,
                breaks,
                want,
                out,
            );
        } else {
            let fluid = DirectFluid::new(&self.sea, t_s);
            piecewise_element_load_into(section, &chord, &fluid, &self.options, breaks, want, out);
        }
    }

    /// The external force of the sea on every node, N (a check: drag power, resultants).
    pub fn nodal_forces_n(
        &self,
        t_s: f64,
        config: &Configuration,
        velocity: &[f64],
    ) -> Vec<Vector3<f64>> {
        let mut f = vec![Vector3::zeros(); config.node_count()];
        for (e, nodes) in self.nodes.iter().enumerate() {
            let h = self.element_load(e, t_s, config, velocity);
            for (a, &n) in nodes.iter().enumerate() {
                f[n] += h.force_n.fixed_rows::<3>(3 * a);
            }
        }
        f
    }
}

impl DynamicLoad for HydrodynamicLoad {
    fn begin_step(&mut self, time_s: f64, predicted: &Configuration) {
        if !self.sea.has_waves() {
            // Current only: the direct evaluation is a table look-up.
            return;
        }
        self.cache.clear();
        self.cache.extend(
            predicted
                .positions
                .iter()
                .map(|x| self.sea.node_wave_fluid(x, time_s)),
        );
        self.cache_time_s = Some(time_s);
    }

    fn apply(&self, ctx: &LoadContext<'_>, out: &mut LoadOutput<'_>) {
        let mut h = ElementHydroLoad::zero();
        for (e, nodes) in self.nodes.iter().enumerate() {
            if self.applies_buoyancy() {
                let b = self.element_buoyancy(e, ctx.time_s, ctx.config);
                for (a, &node) in nodes.iter().enumerate() {
                    let row = DOF_PER_NODE * node + 2;
                    out.add_force(row, b.force_z_n[a]);
                    for (d, &other) in b.d_force_z_d_x[a].iter().zip(nodes) {
                        for (k, &dk) in d.iter().enumerate() {
                            if dk != 0.0 {
                                out.add_d_force_d_position(row, DOF_PER_NODE * other + k, dk);
                            }
                        }
                    }
                }
            }
            self.element_load_into(e, ctx.time_s, ctx.config, ctx.velocity, out.want(), &mut h);
            if h.wet_length_m == 0.0 {
                continue;
            }
            add_element_load(out, *nodes, &h);
        }
    }
}

/// The force of `h` on the translations of the element's `nodes` and its derivatives, into
/// `out`: the derivatives 3×3 block by 3×3 block, ∂F/∂x and ∂F/∂v of a block in one pass
/// (each entry gets its two terms in that order, as added entry by entry). The exact zeros
/// of the derivatives change no entry: a line moving in a plane has four in every 3×3 block,
/// a dry-side or still element more.
fn add_element_load(out: &mut LoadOutput<'_>, nodes: [usize; 2], h: &ElementHydroLoad) {
    let first = nodes.map(|n| DOF_PER_NODE * n);
    for (a, f) in h.force_n.iter().enumerate() {
        out.add_force(first[a / 3] + a % 3, *f);
    }
    if !out.want().tangent() {
        return;
    }
    for (ra, &i0) in first.iter().enumerate() {
        for (cb, &j0) in first.iter().enumerate() {
            let block = |m: &nalgebra::SMatrix<f64, 6, 6>| {
                m.fixed_view::<3, 3>(3 * ra, 3 * cb).into_owned()
            };
            let (d_x, d_v) = (block(&h.d_force_d_x), block(&h.d_force_d_v));
            out.add_d_force_d_position_and_velocity_block3(i0, j0, &d_x, &d_v);
        }
    }
}

/// Add the sea to the dynamic problem of a validated model on `line` starting from `config`:
/// the Morison load (which replaces the statics' current drag; with waves also the buoyancy
/// and the added mass under the instantaneous surface) and, with a `vessel`, end B following
/// the vessel's motion.
pub(crate) fn attach<'a>(
    model: &Model,
    line: &LineModel,
    config: &Configuration,
    factor: f64,
    problem: &mut super::problem::DynamicProblem<'a>,
) {
    let sea = HydrodynamicLoad::sea_of(model, factor);
    if let Some(mut load) = HydrodynamicLoad::from_model(model, line, factor) {
        problem.statics.current_drag = None;
        if sea.has_waves() {
            // The wet part under the waves carries buoyancy and added mass.
            load = load.with_buoyancy(line, problem.statics.weight_factor);
            problem.statics.buoyancy_elsewhere = true;
            problem.wave_surface = Some(sea.clone());
        }
        problem.loads.push(Box::new(load));
    }
    if let Some(end) = super::vessel_end::vessel_end(model, line, config, &sea) {
        problem.moving_ends.push(end);
    }
}
